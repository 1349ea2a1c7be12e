//! fmi3Get{VariableType} and fmi3Set{VariableType}: the types the FMU has variables of (Float64, UInt32, UInt64, Boolean, String) and the others (only empty calls succeed).
//!
//! # Safety (all functions)
//!
//! See [`super`].

#![allow(non_snake_case)]

use super::*;

/// One fmi3Get{T} and one fmi3Set{T}: the pointer checks, then `$get(instance, vrs, out)`
/// and `$set(instance, vrs, values)`.
macro_rules! accessors {
    ($get:ident, $set:ident, $t:ty, $doc:expr,
     |$gi:pat_param, $gv:ident, $go:ident| $gbody:expr,
     |$si:pat_param, $sv:ident, $sx:ident| $sbody:expr) => {
        #[doc = concat!(stringify!($get), ": ", $doc)]
        ///
        /// # Safety
        /// See the module documentation.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            unsafe {
                with_instance(instance, stringify!($get), mask::GET, |c| {
                    let $gv = slice(valueReferences, nValueReferences, "valueReferences")?;
                    let $go = slice_mut(values, nValues, "values")?;
                    let $gi = &mut c.instance;
                    $gbody
                })
            }
        }

        #[doc = concat!(stringify!($set), ": ", $doc)]
        ///
        /// # Safety
        /// See the module documentation.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            unsafe {
                with_instance(instance, stringify!($set), mask::SET, |c| {
                    let $sv = slice(valueReferences, nValueReferences, "valueReferences")?;
                    let $sx = slice(values, nValues, "values")?;
                    let $si = &mut c.instance;
                    $sbody
                })
            }
        }
    };
}

/// The accessors of a type the FMU has variables of.
macro_rules! typed {
    ($get:ident, $set:ident, $t:ty) => {
        accessors!(
            $get,
            $set,
            $t,
            "scalars and arrays (row-major; `nValues` is the total number of values); setting \
             is all or nothing, fmi3Discard for a value outside its range.",
            |inst, vrs, out| inst.get(vrs, out),
            |inst, vrs, vals| inst.set(vrs, vals)
        );
    };
}

/// The accessors of a type the FMU has no variables of: only an empty call succeeds.
macro_rules! no_variables {
    ($get:ident, $set:ident, $t:ty, $what:literal) => {
        accessors!(
            $get,
            $set,
            $t,
            concat!(
                "the FMU has no ",
                $what,
                " variables (only `nValueReferences = 0` succeeds)."
            ),
            |_, vrs, _out| Instance::none_of_type(vrs, $what),
            |_, vrs, _vals| Instance::none_of_type(vrs, $what)
        );
    };
}

typed!(fmi3GetFloat64, fmi3SetFloat64, fmi3Float64);
typed!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32);
typed!(fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64);
typed!(fmi3GetBoolean, fmi3SetBoolean, fmi3Boolean);
no_variables!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32");
no_variables!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8");
no_variables!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8");
no_variables!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16");
no_variables!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16");
no_variables!(fmi3GetInt32, fmi3SetInt32, fmi3Int32, "Int32");
no_variables!(fmi3GetInt64, fmi3SetInt64, fmi3Int64, "Int64");
accessors!(
    fmi3GetString,
    fmi3SetString,
    fmi3String,
    "the String parameter beam_file (a text got stays valid until the next call on the \
     instance; a text set must be non-NULL and UTF-8).",
    |inst, vrs, out| inst.get_text(vrs, out),
    |inst, vrs, vals| inst.set_text(vrs, &texts(vals.as_ptr(), vals.len(), "values")?)
);

fmi3_function! {
    /// fmi3GetBinary: the FMU has no Binary variables (only `nValueReferences = 0` succeeds).
    fn fmi3GetBinary(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        valueSizes: *mut usize,
        values: *mut fmi3Binary,
        nValues: usize,
    ) allowed GET;
    |_| {
        let vrs = slice(valueReferences, nValueReferences, "valueReferences")?;
        slice_mut(valueSizes, nValues, "valueSizes")?;
        slice_mut(values, nValues, "values")?;
        Instance::none_of_type(vrs, "Binary")
    }
}

fmi3_function! {
    /// fmi3SetBinary: the FMU has no Binary variables (only `nValueReferences = 0` succeeds).
    fn fmi3SetBinary(
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        valueSizes: *const usize,
        values: *const fmi3Binary,
        nValues: usize,
    ) allowed SET;
    |_| {
        let vrs = slice(valueReferences, nValueReferences, "valueReferences")?;
        slice(valueSizes, nValues, "valueSizes")?;
        slice(values, nValues, "values")?;
        Instance::none_of_type(vrs, "Binary")
    }
}
