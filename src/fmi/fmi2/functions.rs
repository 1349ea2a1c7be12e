//! The lifecycle, value-access and status entry points of the FMI 2.0 Co-Simulation FMU, and
//! the ones it does not provide. Each is declared once with [`fmi2_function!`] (see
//! [`super::frame`] for the frame and the safety contract); the FMU-state functions are in
//! [`super::fmu_state`]. The status policy is in `docs/fmu.md`.
//!
//! # Safety (all functions)
//!
//! See [`super::frame`].

#![allow(non_snake_case)]

use super::frame::{Component, INSTANCE_TAG, component, fmi2_function};
use crate::fmi::ffi::{States, Tagged, c_str, out, panic_text, slice, slice_mut, texts};
use crate::fmi::instance::Instance;
use crate::fmi::logging::{Logger, Status, discard, error};
use crate::fmi::model_description::guid;
use crate::fmi::variables::VarType;
use fmi_sys::fmi2::*;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr;

/// The FMU-state functions, so that this module lists all 34.
pub use super::fmu_state::*;

// ---------------------------------------------------------------------------------------
// Common functions
// ---------------------------------------------------------------------------------------

/// fmi2GetTypesPlatform: "default".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    fmi2TypesPlatform.as_ptr().cast()
}
const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);

/// fmi2GetVersion: "2.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    fmi2Version.as_ptr().cast()
}
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);

fmi2_function! {
    /// fmi2SetDebugLogging: switches the named categories (all if `nCategories` is 0).
    fn fmi2SetDebugLogging(
        loggingOn: fmi2Boolean,
        nCategories: usize,
        categories: *const fmi2String,
    ) allowed SET_DEBUG_LOGGING;
    |inst, _| {
        let raw = slice(categories, nCategories, "categories")?;
        let mut names = Vec::with_capacity(raw.len());
        for &p in raw {
            if p.is_null() {
                return Err(error("a category name is NULL"));
            }
            names.push(CStr::from_ptr(p));
        }
        inst.log.set(loggingOn != 0, &names)?;
        Ok(Status::Ok)
    }
}
/// fmi2Instantiate: a new Co-Simulation instance, or NULL (after a log line) when the
/// instance name is NULL or empty, the type is Model Exchange (or unknown), or the GUID is
/// NULL, empty or does not match this binary. NULL `functions` or a NULL logger also give
/// NULL, silently (there is nothing to log to); FMI 2.0 requires the logger. The memory
/// callbacks may be NULL: this FMU never calls them. `fmuResourceLocation` is where a
/// relative `beam_file` is looked up when it is a `file:` URI; anything else (NULL too) is
/// accepted, and a relative `beam_file` is then refused when it is loaded.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = visible;
    let made = catch_unwind(|| {
        // SAFETY: per the contract, `functions` is NULL or valid.
        let f = unsafe { functions.as_ref() }?;
        f.logger?;
        // SAFETY: per the contract, the instance name is NULL or NUL-terminated.
        let name = unsafe { c_str(instanceName) }
            .map(CString::from)
            .unwrap_or_default();
        let log = Logger::new(
            f.logger,
            f.componentEnvironment,
            name.clone(),
            loggingOn != 0,
        );
        let fail = |msg: String| {
            log.error(&format!("fmi2Instantiate: {msg}"));
            None
        };
        if name.is_empty() {
            return fail("instanceName is NULL or empty".into());
        }
        #[cfg(any(test, feature = "fault-injection"))]
        if name.as_bytes() == b"fault-injection: panic in fmi2Instantiate" {
            panic!("fault injection in fmi2Instantiate");
        }
        if fmuType == fmi2Type_fmi2ModelExchange {
            return fail(
                "fmuType is fmi2ModelExchange; FlexibleArm is a Co-Simulation FMU only".into(),
            );
        }
        if fmuType != fmi2Type_fmi2CoSimulation {
            return fail(format!(
                "fmuType = {fmuType} is unknown; FlexibleArm is a Co-Simulation FMU only \
                 (fmi2CoSimulation = {fmi2Type_fmi2CoSimulation})"
            ));
        }
        // SAFETY: per the contract, the GUID is NULL or NUL-terminated.
        let given = unsafe { c_str(fmuGUID) }.map(|g| g.to_string_lossy().into_owned());
        match given {
            Some(g) if g == guid() => {}
            Some(g) if g.is_empty() => return fail("fmuGUID is empty".into()),
            Some(g) => {
                return fail(format!(
                    "GUID {g} does not match this binary's GUID {}",
                    guid()
                ));
            }
            None => return fail("fmuGUID is NULL".into()),
        }
        // SAFETY: per the contract, the location is NULL or NUL-terminated.
        let resources = unsafe { c_str(fmuResourceLocation) }
            .and_then(|u| u.to_str().ok())
            .and_then(crate::fmi::instance::resource_dir_from_uri);
        let instance = Instance::new(log).with_resources(resources);
        instance.log.trace(|| "fmi2Instantiate".into());
        let states = States::default();
        Some(Tagged::into_raw(
            INSTANCE_TAG,
            Component { instance, states },
        ))
    });
    match made {
        Ok(c) => c.unwrap_or(ptr::null_mut()),
        Err(payload) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: as above.
                if let Some(f) = unsafe { functions.as_ref() } {
                    let name = unsafe { c_str(instanceName) }
                        .map(CString::from)
                        .unwrap_or_default();
                    Logger::new(f.logger, f.componentEnvironment, name, false).error(&format!(
                        "fmi2Instantiate: internal error ({})",
                        panic_text(payload.as_ref())
                    ));
                }
            }));
            ptr::null_mut()
        }
    }
}

const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);

/// fmi2FreeInstance: frees the instance (NULL is ignored). FMU states it handed out are the
/// master's to free before.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: per the contract.
    if unsafe { component(c) }.is_none() {
        return;
    }
    #[cfg(any(test, feature = "fault-injection"))]
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` is live (checked above).
        if let Some(comp) = unsafe { component(c) } {
            comp.instance.fault_point("fmi2FreeInstance");
        }
    }));
    // SAFETY: `c` is a live component made by `Tagged::into_raw` in fmi2Instantiate.
    let _ = catch_unwind(|| unsafe { Tagged::<Component>::free(c) });
}
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);

fmi2_function! {
    /// fmi2SetupExperiment: tolerance (recorded), start time (FMU time = start time +
    /// simulator time) and stop time (fmi2DoStep refuses to pass it).
    fn fmi2SetupExperiment(
        toleranceDefined: fmi2Boolean,
        tolerance: fmi2Real,
        startTime: fmi2Real,
        stopTimeDefined: fmi2Boolean,
        stopTime: fmi2Real,
    ) allowed SETUP_EXPERIMENT;
    |inst, _| inst.setup_experiment(
        (toleranceDefined != 0).then_some(tolerance),
        startTime,
        (stopTimeDefined != 0).then_some(stopTime),
    )
}

fmi2_function! {
    /// fmi2EnterInitializationMode.
    fn fmi2EnterInitializationMode() allowed ENTER_INITIALIZATION_MODE;
    |inst, _| inst.enter_initialization_mode()
}

fmi2_function! {
    /// fmi2ExitInitializationMode: builds the simulator; fmi2Error naming the parameter when
    /// a combined condition fails (the instance stays in initialization mode).
    fn fmi2ExitInitializationMode() allowed EXIT_INITIALIZATION_MODE;
    |inst, _| inst.exit_initialization_mode()
}

fmi2_function! {
    /// fmi2Terminate.
    fn fmi2Terminate() allowed TERMINATE;
    |inst, _| inst.terminate()
}

fmi2_function! {
    /// fmi2Reset: back to the instantiated state with default parameters.
    fn fmi2Reset() allowed RESET;
    |inst, _| inst.reset()
}

// ---------------------------------------------------------------------------------------
// Getting and setting values
// ---------------------------------------------------------------------------------------

fmi2_function! {
    /// fmi2GetReal.
    fn fmi2GetReal(vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real)
        allowed GET;
    |inst, _| {
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        inst.get(vrs, VarType::Real, |i, x| out[i] = x)
    }
}

fmi2_function! {
    /// fmi2GetInteger.
    fn fmi2GetInteger(vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer)
        allowed GET;
    |inst, _| {
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        inst.get(vrs, VarType::Integer, |i, x| {
            out[i] = x.clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as fmi2Integer
        })
    }
}

fmi2_function! {
    /// fmi2GetBoolean.
    fn fmi2GetBoolean(vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean)
        allowed GET;
    |inst, _| {
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        inst.get(vrs, VarType::Boolean, |i, x| {
            out[i] = if x != 0.0 { fmi2True } else { fmi2False } as fmi2Boolean
        })
    }
}

fmi2_function! {
    /// fmi2GetString: the String parameter beam_file (the text stays valid until the next
    /// call on the instance).
    fn fmi2GetString(vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String)
        allowed GET;
    |inst, _| {
        let vrs = slice(vr, nvr, "vr")?;
        let out = slice_mut(value, nvr, "value")?;
        inst.get_text(vrs, |i, text| out[i] = text.as_ptr())
    }
}

fmi2_function! {
    /// fmi2SetReal: parameters (before fmi2ExitInitializationMode; tunable ones also while
    /// stepping) and the inputs.
    fn fmi2SetReal(vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real)
        allowed SET;
    |inst, _| {
        let vrs = slice(vr, nvr, "vr")?;
        let vals = slice(value, nvr, "value")?;
        inst.set(vrs, VarType::Real, |i| vals[i])
    }
}

fmi2_function! {
    /// fmi2SetInteger: the Integer parameters (elements, impact_modes).
    fn fmi2SetInteger(vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer)
        allowed SET;
    |inst, _| {
        let vrs = slice(vr, nvr, "vr")?;
        let vals = slice(value, nvr, "value")?;
        inst.set(vrs, VarType::Integer, |i| f64::from(vals[i]))
    }
}

fmi2_function! {
    /// fmi2SetBoolean: the Boolean input impact_trigger (any non-zero value is true).
    fn fmi2SetBoolean(vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean)
        allowed SET;
    |inst, _| {
        let vrs = slice(vr, nvr, "vr")?;
        let vals = slice(value, nvr, "value")?;
        inst.set(vrs, VarType::Boolean, |i| f64::from(u8::from(vals[i] != 0)))
    }
}

fmi2_function! {
    /// fmi2SetString: the String parameter beam_file (before fmi2ExitInitializationMode;
    /// each string non-NULL and UTF-8).
    fn fmi2SetString(vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String)
        allowed SET;
    |inst, _| {
        let vrs = slice(vr, nvr, "vr")?;
        let vals = texts(value, nvr, "value")?;
        inst.set_text(vrs, &vals)
    }
}

// ---------------------------------------------------------------------------------------
// Not provided: derivatives, asynchronous steps
// ---------------------------------------------------------------------------------------

fmi2_function! {
    /// fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative="false").
    fn fmi2GetDirectionalDerivative(
        vUnknown_ref: *const fmi2ValueReference,
        nUnknown: usize,
        vKnown_ref: *const fmi2ValueReference,
        nKnown: usize,
        dvKnown: *const fmi2Real,
        dvUnknown: *mut fmi2Real,
    ) allowed GET_DIRECTIONAL_DERIVATIVE;
    |_, _| {
        let _ = (vUnknown_ref, nUnknown, vKnown_ref, nKnown, dvKnown, dvUnknown);
        Err(error("not provided (providesDirectionalDerivative=\"false\")"))
    }
}

fmi2_function! {
    /// fmi2SetRealInputDerivatives: not supported (canInterpolateInputs="false").
    fn fmi2SetRealInputDerivatives(
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *const fmi2Real,
    ) allowed SET_REAL_INPUT_DERIVATIVES;
    |_, _| {
        let _ = (vr, nvr, order, value);
        Err(error(
            "not supported (canInterpolateInputs=\"false\"): hub_torque is held over each \
             communication step",
        ))
    }
}

fmi2_function! {
    /// fmi2GetRealOutputDerivatives: not provided (maxOutputDerivativeOrder="0").
    fn fmi2GetRealOutputDerivatives(
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *mut fmi2Real,
    ) allowed GET_REAL_OUTPUT_DERIVATIVES;
    |_, _| {
        let _ = (vr, nvr, order, value);
        Err(error("not provided (maxOutputDerivativeOrder=\"0\")"))
    }
}

fmi2_function! {
    /// fmi2DoStep: advances from `currentCommunicationPoint` (the FMU time, up to round-off)
    /// by `communicationStepSize`, synchronously, landing exactly on their sum.
    fn fmi2DoStep(
        currentCommunicationPoint: fmi2Real,
        communicationStepSize: fmi2Real,
        noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    ) allowed DO_STEP;
    |inst, _| {
        let _ = noSetFMUStatePriorToCurrentPoint;
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    }
}

fmi2_function! {
    /// fmi2CancelStep: fmi2DoStep is synchronous (canRunAsynchronuously="false"), so there
    /// is never a step to cancel; the state mask rejects every call.
    fn fmi2CancelStep() allowed CANCEL_STEP;
    |_, _| Err(error("fmi2DoStep is synchronous: there is no step to cancel"))
}

fmi2_function! {
    /// fmi2GetStatus: fmi2DoStepStatus and fmi2PendingStatus exist only for asynchronous
    /// steps, so the status cannot be provided: fmi2Discard, as the standard prescribes.
    fn fmi2GetStatus(s: fmi2StatusKind, value: *mut fmi2Status) allowed GET_STATUS;
    |_, _| {
        out(value, "value")?;
        Err(discard(format!(
            "status kind {s} is not available: fmi2DoStep is synchronous"
        )))
    }
}

fmi2_function! {
    /// fmi2GetRealStatus: fmi2LastSuccessfulTime gives the FMU time; other kinds
    /// fmi2Discard.
    fn fmi2GetRealStatus(s: fmi2StatusKind, value: *mut fmi2Real) allowed GET_STATUS;
    |inst, _| {
        let value = out(value, "value")?;
        if s != fmi2StatusKind_fmi2LastSuccessfulTime {
            return Err(discard(format!("status kind {s} is not a Real status")));
        }
        *value = inst.time();
        Ok(Status::Ok)
    }
}

fmi2_function! {
    /// fmi2GetIntegerStatus: no Integer status exists: fmi2Discard.
    fn fmi2GetIntegerStatus(s: fmi2StatusKind, value: *mut fmi2Integer) allowed GET_STATUS;
    |_, _| {
        out(value, "value")?;
        Err(discard(format!("status kind {s} is not available")))
    }
}

fmi2_function! {
    /// fmi2GetBooleanStatus: fmi2Terminated is always false (the FMU never asks to stop);
    /// other kinds fmi2Discard.
    fn fmi2GetBooleanStatus(s: fmi2StatusKind, value: *mut fmi2Boolean) allowed GET_STATUS;
    |_, _| {
        let value = out(value, "value")?;
        if s != fmi2StatusKind_fmi2Terminated {
            return Err(discard(format!("status kind {s} is not a Boolean status")));
        }
        *value = fmi2False as fmi2Boolean;
        Ok(Status::Ok)
    }
}

fmi2_function! {
    /// fmi2GetStringStatus: fmi2PendingStatus exists only for asynchronous steps:
    /// fmi2Discard.
    fn fmi2GetStringStatus(s: fmi2StatusKind, value: *mut fmi2String) allowed GET_STATUS;
    |_, _| {
        out(value, "value")?;
        Err(discard(format!(
            "status kind {s} is not available: fmi2DoStep is synchronous"
        )))
    }
}

/// Test-only (cargo feature `fault-injection`, never in the packaged FMU): arms instance `c`
/// so that the next call of the FMI function named `function` panics inside its
/// `catch_unwind` frame ("fmi2DoStep/after-advance": after the simulator advanced, before the
/// FMU time moved). Returns fmi2Error for a NULL or foreign `c` or a NULL name.
///
/// # Safety
/// See the module documentation.
#[cfg(feature = "fault-injection")]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn flexarm_inject_panic(
    c: fmi2Component,
    function: fmi2String,
) -> fmi2Status {
    // SAFETY: per the contract.
    let (Some(comp), Some(name)) = (unsafe { component(c) }, unsafe { c_str(function) }) else {
        return fmi2Status_fmi2Error;
    };
    comp.instance.panic_in = Some(name.to_string_lossy().into_owned());
    fmi2Status_fmi2OK
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::fmi2::frame::with_component;
    use crate::fmi::fmi2::state_machine::mask;
    use crate::fmi::instance::Mode;
    use crate::fmi::variables::{VR_HUB_TORQUE, VR_OUTPUTS};
    use std::sync::Mutex;

    type Sink = Mutex<Vec<String>>;

    /// The master's logger with the fixed arguments the FMU passes (see
    /// [`crate::fmi::fmi2::master::variadic_logger`]).
    unsafe extern "C" fn logger(
        env: fmi2ComponentEnvironment,
        _name: fmi2String,
        _status: fmi2Status,
        _category: fmi2String,
        _format: fmi2String,
        message: fmi2String,
    ) {
        // SAFETY: env is a live Sink; message is NUL-terminated.
        unsafe {
            let sink = &*(env as *const Sink);
            let text = CStr::from_ptr(message).to_string_lossy().into_owned();
            sink.lock().unwrap().push(text);
        }
    }

    fn callbacks(sink: &Sink) -> fmi2CallbackFunctions {
        crate::fmi::fmi2::master::callbacks(
            Some(logger),
            sink as *const Sink as *mut std::ffi::c_void,
        )
    }

    fn new_named(name: &CStr, sink: &Sink) -> fmi2Component {
        let f = callbacks(sink);
        let g = CString::new(guid()).unwrap();
        // SAFETY: valid arguments; the callbacks are copied, the sink outlives the instance.
        unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                g.as_ptr(),
                ptr::null(),
                &f,
                0,
                0,
            )
        }
    }

    fn new_instance(sink: &Sink) -> fmi2Component {
        let c = new_named(c"t", sink);
        assert!(!c.is_null());
        c
    }

    fn mode(c: fmi2Component) -> Option<Mode> {
        // SAFETY: c is live in every caller.
        unsafe { component(c) }.map(|k| k.instance.mode())
    }

    fn arm(c: fmi2Component, function: &str) {
        // SAFETY: c is live in every caller.
        unsafe { component(c) }.unwrap().instance.panic_in = Some(function.into());
    }

    fn hub_angle(c: fmi2Component) -> u64 {
        let mut x = f64::NAN;
        // SAFETY: valid arrays of one element.
        assert_eq!(
            unsafe { fmi2GetReal(c, &VR_OUTPUTS, 1, &mut x) },
            fmi2Status_fmi2OK
        );
        x.to_bits()
    }

    #[test]
    fn a_panic_becomes_an_error_not_an_abort() {
        let sink = Sink::default();
        let c = new_instance(&sink);
        // SAFETY: c is live until freed below.
        unsafe {
            let st = with_component(c, "fmi2Test", mask::FREE_INSTANCE, |_, _| panic!("boom"));
            assert_eq!(st, fmi2Status_fmi2Error);
            assert_eq!(mode(c), Some(Mode::Error));
            assert!(sink.lock().unwrap()[0].contains("fmi2Test: internal error (boom)"));
            // the error state still allows a reset
            assert_eq!(fmi2Reset(c), fmi2Status_fmi2OK);
            assert_eq!(mode(c), Some(Mode::Instantiated));
            fmi2FreeInstance(c);
        }
    }

    /// The test-only fault points, through the extern "C" entry points: a panic inside
    /// fmi2DoStep (before and after the simulator advanced), fmi2GetReal, fmi2SetFMUstate,
    /// fmi2Instantiate and fmi2FreeInstance becomes fmi2Error (NULL for fmi2Instantiate);
    /// fmi2SetFMUstate of an earlier state then continues bit-identically.
    #[test]
    fn panics_in_entry_points_are_caught_and_recoverable() {
        let sink = Sink::default();
        let reference = new_instance(&sink);
        let c = new_instance(&sink);
        // SAFETY: c and reference are live until freed at the end; arrays are valid.
        unsafe {
            for x in [reference, c] {
                assert_eq!(
                    fmi2SetupExperiment(x, 0, 0.0, 0.0, 0, 0.0),
                    fmi2Status_fmi2OK
                );
                assert_eq!(fmi2EnterInitializationMode(x), fmi2Status_fmi2OK);
                assert_eq!(fmi2ExitInitializationMode(x), fmi2Status_fmi2OK);
                assert_eq!(fmi2SetReal(x, &VR_HUB_TORQUE, 1, &0.05), fmi2Status_fmi2OK);
                assert_eq!(fmi2DoStep(x, 0.0, 0.01, 1), fmi2Status_fmi2OK);
            }
            let mut saved: fmi2FMUstate = ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut saved), fmi2Status_fmi2OK);
            assert_eq!(fmi2DoStep(reference, 0.01, 0.01, 1), fmi2Status_fmi2OK);
            let want = hub_angle(reference);
            for point in [
                "fmi2DoStep",
                "fmi2DoStep/after-advance",
                "fmi2GetReal",
                "fmi2SetFMUstate",
            ] {
                sink.lock().unwrap().clear();
                arm(c, point);
                let st = if point == "fmi2GetReal" {
                    let mut x = 0.0;
                    fmi2GetReal(c, &VR_OUTPUTS, 1, &mut x)
                } else if point == "fmi2SetFMUstate" {
                    fmi2SetFMUstate(c, saved)
                } else {
                    fmi2DoStep(c, 0.01, 0.01, 1)
                };
                assert_eq!(st, fmi2Status_fmi2Error, "{point}");
                assert_eq!(mode(c), Some(Mode::Error), "{point}");
                let log = sink.lock().unwrap().clone();
                assert_eq!(log.len(), 1, "{log:?}");
                assert!(log[0].contains("internal error"), "{log:?}");
                assert_eq!(fmi2DoStep(c, 0.01, 0.01, 1), fmi2Status_fmi2Error);
                assert_eq!(fmi2SetFMUstate(c, saved), fmi2Status_fmi2OK, "{point}");
                assert_eq!(mode(c), Some(Mode::StepComplete));
                assert_eq!(fmi2DoStep(c, 0.01, 0.01, 1), fmi2Status_fmi2OK);
                assert_eq!(hub_angle(c), want, "{point}: continues bit-identically");
                assert_eq!(fmi2SetFMUstate(c, saved), fmi2Status_fmi2OK);
            }
            assert_eq!(fmi2FreeFMUstate(c, &mut saved), fmi2Status_fmi2OK);
            arm(c, "fmi2FreeInstance");
            fmi2FreeInstance(c);
            fmi2FreeInstance(reference);
        }
        sink.lock().unwrap().clear();
        let made = new_named(c"fault-injection: panic in fmi2Instantiate", &sink);
        assert!(made.is_null());
        assert_eq!(
            *sink.lock().unwrap(),
            ["fmi2Instantiate: internal error (fault injection in fmi2Instantiate)"]
        );
    }

    #[test]
    fn a_null_logger_or_callbacks_give_null() {
        let g = CString::new(guid()).unwrap();
        let f = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: ptr::null_mut(),
        };
        // SAFETY: valid strings; NULL or valid callbacks.
        unsafe {
            for cb in [&f as *const _, ptr::null()] {
                let c = fmi2Instantiate(
                    c"t".as_ptr(),
                    fmi2Type_fmi2CoSimulation,
                    g.as_ptr(),
                    ptr::null(),
                    cb,
                    0,
                    0,
                );
                assert!(c.is_null());
            }
        }
    }

    fn live_states(c: fmi2Component) -> usize {
        // SAFETY: c is live in every caller.
        unsafe { component(c) }.unwrap().states.len()
    }

    /// fmi2FreeFMUstate(c, s) with the state itself instead of a pointer to it frees the
    /// state with fmi2OK and one warning line; the state is then gone from the instance, and
    /// a second such call is an fmi2Error without touching the freed memory.
    #[test]
    fn a_state_passed_instead_of_its_address_is_freed_with_a_warning() {
        let sink = Sink::default();
        let c = new_instance(&sink);
        // SAFETY: c is live until freed; the states are ours.
        unsafe {
            let mut a: fmi2FMUstate = ptr::null_mut();
            let mut b: fmi2FMUstate = ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut a), fmi2Status_fmi2OK);
            assert_eq!(fmi2GetFMUstate(c, &mut b), fmi2Status_fmi2OK);
            assert_eq!(live_states(c), 2);
            let st = fmi2FreeFMUstate(c, a.cast());
            assert_eq!(st, fmi2Status_fmi2OK);
            assert_eq!(live_states(c), 1, "the state is really freed");
            let log = sink.lock().unwrap().clone();
            assert_eq!(log.len(), 1, "{log:?}");
            assert!(log[0].starts_with("fmi2FreeFMUstate: "), "{log:?}");
            assert!(
                log[0].contains("instead of fmi2FreeFMUstate(c, &s)"),
                "{log:?}"
            );
            assert_eq!(
                mode(c),
                Some(Mode::Instantiated),
                "a warning changes no state"
            );
            assert_eq!(fmi2SetFMUstate(c, a), fmi2Status_fmi2Error, "freed");
            assert_eq!(fmi2Reset(c), fmi2Status_fmi2OK);
            assert_eq!(
                fmi2SetFMUstate(c, b),
                fmi2Status_fmi2OK,
                "the other one lives"
            );
            assert_eq!(fmi2FreeFMUstate(c, &mut b), fmi2Status_fmi2OK);
            assert!(b.is_null());
            assert_eq!(live_states(c), 0);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn foreign_pointers_are_rejected() {
        let sink = Sink::default();
        let c = new_instance(&sink);
        let mut not_a_state = [0u64; 4];
        // SAFETY: c is live; the fake state is readable memory without our tag.
        unsafe {
            let st = fmi2SetFMUstate(c, not_a_state.as_mut_ptr().cast());
            assert_eq!(st, fmi2Status_fmi2Error);
            assert!(sink.lock().unwrap()[0].contains("not created by this FMU"));
            assert_eq!(live_states(c), 0);
            fmi2FreeInstance(c);
        }
        assert_eq!(
            unsafe { fmi2Reset(not_a_state.as_mut_ptr().cast()) },
            fmi2Status_fmi2Error
        );
    }
}
