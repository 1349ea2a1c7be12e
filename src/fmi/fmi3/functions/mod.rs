//! The exported C functions of `fmi3Functions.h`: all of them, so that any FMI 3.0 importer
//! resolves every symbol. Co-Simulation works; the Model Exchange and Scheduled Execution
//! entry points, clocks, derivatives and variable dependencies return fmi3Error with a log
//! line (fmi3InstantiateModelExchange and fmi3InstantiateScheduledExecution return NULL).
//!
//! Each entry point checks its pointers, checks the instance's state against the function's
//! allowed-state mask ([`super::instance::mask`]; a wrong order logs "fmi3X: Illegal call
//! sequence ..." and returns fmi3Error) and runs its body under `catch_unwind`. Statuses as
//! in the FMI 2.0 interface (see `docs/fmu.md`): fmi3Discard for a value outside its
//! variable's range in fmi3Set{VariableType} (nothing set), fmi3Error for everything else,
//! which puts the instance into the error state; every non-OK return logs exactly one line
//! "fmi3X: problem". A NULL or foreign instance gives fmi3Error without a log line.
//!
//! Every signature is checked at compile time against fmi-sys's `fmi3XxxTYPE` aliases,
//! generated from the official `fmi3FunctionTypes.h` (by `fmi3_function!` for the
//! functions it declares, the `const _` block at the end for the others).
//!
//! # Safety (all functions)
//!
//! The caller is an FMI 3.0 importer: `instance` is NULL or a pointer returned by
//! [`fmi3InstantiateCoSimulation`] and not yet passed to [`fmi3FreeInstance`], used from one
//! thread at a time; array arguments point to at least the stated number of elements;
//! strings are NUL-terminated; FMU states are NULL or pointers this instance returned and has
//! not freed.

#![allow(non_snake_case)]

/// Declares an entry point that takes an instance: doc comment, `fn fmi3Xxx(args) allowed
/// MASK; |component| body`. Writes the exported function, its frame ([`with_instance`]) and
/// the check of its signature against `fmi3XxxTYPE`.
macro_rules! fmi3_function {
    (
        $(#[doc = $doc:literal])*
        fn $name:ident($($arg:ident: $ty:ty),* $(,)?) allowed $mask:ident;
        |$c:pat_param| $body:expr
    ) => {
        paste::paste! {
            $(#[doc = $doc])*
            ///
            /// # Safety
            /// See the module documentation.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name(instance: fmi3Instance $(, $arg: $ty)*) -> fmi3Status {
                // SAFETY: the master's contract (module documentation) covers `instance` and
                // every pointer the body dereferences.
                unsafe { with_instance(instance, stringify!($name), mask::$mask, |$c| $body) }
            }
            const _: [<$name TYPE>] = Some($name);
        }
    };
}

mod refused;
mod state;
mod step;
mod values;

pub use refused::*;
pub use state::*;
pub use step::*;
pub use values::*;

use super::instance::{Instance, Options, Snapshot, mask};
use super::model_description::instantiation_token;
use crate::fmi::ffi::{
    Outcome, States, Tagged, c_str, guarded, out, slice, slice_mut, state_passed_itself, texts,
};
use crate::fmi::logging::{Failure, Logger, Status, error};
use crate::fmi::serialize::Codec;
use crate::fmi::state_machine::check;
use fmi_sys::fmi3::*;
use std::ffi::{CStr, CString, c_char};
use std::ptr;

/// Tag at the start of every instance allocation ("FLEXARM3").
const INSTANCE_TAG: u64 = 0x464c_4558_4152_4d33;

/// The codec of serialized fmi3 states: the shared format with its own magic bytes; the
/// payload (the FMI 3.0 state and the core's) has the core's format version.
pub const CODEC: Codec = Codec {
    magic: *b"FLXARM\x00\x03",
    version: crate::fmi::instance::FORMAT_VERSION,
};

/// What an `fmi3Instance` points to.
struct Component {
    instance: Instance,
    states: States<Snapshot>,
}

/// The component behind `c`, if `c` is one of ours.
///
/// # Safety
/// `c` is NULL or a live pointer from [`fmi3InstantiateCoSimulation`].
unsafe fn component<'a>(c: fmi3Instance) -> Option<&'a mut Component> {
    // SAFETY: per the contract.
    unsafe { Tagged::<Component>::from_raw(c, INSTANCE_TAG) }
}

/// The common frame of every function that takes an instance: NULL check, state-machine
/// check, trace, `catch_unwind`, failure logging and the error state (as the fmi2 frame).
///
/// # Safety
/// `c` as in [`component`]; `body` may only dereference pointers the master vouches for.
unsafe fn with_instance(
    c: fmi3Instance,
    function: &'static str,
    allowed: u32,
    body: impl FnOnce(&mut Component) -> Result<Status, Failure>,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    let Some(comp) = (unsafe { component(c) }) else {
        return fmi3Status_fmi3Error;
    };
    let outcome = guarded(|| {
        check(comp.instance.mode(), allowed)?;
        comp.instance.log().trace(|| function.to_string());
        #[cfg(any(test, feature = "fault-injection"))]
        comp.instance.fault_point(function);
        body(&mut *comp)
    });
    let inst = &mut comp.instance;
    match outcome {
        Outcome::Done(status) => status.code(),
        Outcome::Failed(f) => {
            if f.status >= Status::Error {
                inst.enter_error();
            }
            inst.log().failure(function, &f);
            f.status.code()
        }
        Outcome::Panicked(text) => {
            inst.enter_error_after_panic();
            inst.log().error(&format!(
                "{function}: internal error ({text}); the instance is now in the error state \
                 (fmi3SetFMUState or fmi3Reset recovers)"
            ));
            fmi3Status_fmi3Error
        }
    }
}

/// A function of an interface this FMU does not implement: fmi3Error with one log line.
///
/// # Safety
/// As [`with_instance`].
unsafe fn unsupported(c: fmi3Instance, function: &'static str, why: &'static str) -> fmi3Status {
    unsafe { with_instance(c, function, mask::UNSUPPORTED, |_| Err(error(why))) }
}

// ---------------------------------------------------------------------------------------
// Inquire version numbers, set debug logging, instantiate and free
// ---------------------------------------------------------------------------------------

/// fmi3GetVersion: "3.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    fmi3Version.as_ptr().cast()
}

fmi3_function! {
    /// fmi3SetDebugLogging: switches the named categories (all if `nCategories` is 0).
    fn fmi3SetDebugLogging(
        loggingOn: fmi3Boolean,
        nCategories: usize,
        categories: *const fmi3String,
    ) allowed ANY;
    |c| {
        let raw = slice(categories, nCategories, "categories")?;
        let mut names = Vec::with_capacity(raw.len());
        for &p in raw {
            names.push(c_str(p).ok_or_else(|| error("a category name is NULL"))?);
        }
        c.instance.log_mut().set(loggingOn, &names)?;
        Ok(Status::Ok)
    }
}

/// Logs `message` as an instantiation failure through the master's callback, if any and if
/// `loggingOn` (FMI 3.0: with loggingOn = fmi3False the FMU must not call logMessage).
///
/// # Safety
/// `name` is NULL or NUL-terminated.
unsafe fn refuse(
    function: &str,
    name: fmi3String,
    env: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    loggingOn: fmi3Boolean,
    message: &str,
) -> fmi3Instance {
    let _ = guarded(|| {
        // SAFETY: per the contract.
        let name = unsafe { c_str(name) }
            .map(CString::from)
            .unwrap_or_default();
        Logger::fmi3(logMessage, env, name, loggingOn).error(&format!("{function}: {message}"));
        Ok(Status::Ok)
    });
    ptr::null_mut()
}

/// fmi3InstantiateModelExchange: NULL (after a log line): Co-Simulation only.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = (instantiationToken, resourcePath, visible);
    unsafe {
        refuse(
            "fmi3InstantiateModelExchange",
            instanceName,
            instanceEnvironment,
            logMessage,
            loggingOn,
            "FlexibleArm is a Co-Simulation FMU: Model Exchange is not supported",
        )
    }
}

/// fmi3InstantiateScheduledExecution: NULL (after a log line): Co-Simulation only.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    clockUpdate: fmi3ClockUpdateCallback,
    lockPreemption: fmi3LockPreemptionCallback,
    unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = (
        instantiationToken,
        resourcePath,
        visible,
        clockUpdate,
        lockPreemption,
        unlockPreemption,
    );
    unsafe {
        refuse(
            "fmi3InstantiateScheduledExecution",
            instanceName,
            instanceEnvironment,
            logMessage,
            loggingOn,
            "FlexibleArm is a Co-Simulation FMU: Scheduled Execution is not supported",
        )
    }
}

/// fmi3InstantiateCoSimulation: a new instance, or NULL (after a log line) when the instance
/// name is NULL or empty, the instantiation token is NULL or does not match this binary, or
/// intermediate variables are required (providesIntermediateUpdate="false"). `logMessage`
/// may be NULL (nothing is logged then); `resourcePath` (NULL or a directory) is where a
/// relative `beam_file` is looked up; the
/// intermediate-update callback is never called.
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let _ = (visible, intermediateUpdate, requiredIntermediateVariables);
    const F: &str = "fmi3InstantiateCoSimulation";
    let mut made: Option<fmi3Instance> = None;
    let outcome = guarded(|| {
        // SAFETY: per the contract, the strings are NULL or NUL-terminated.
        let name = unsafe { c_str(instanceName) }
            .map(CString::from)
            .unwrap_or_default();
        let log = Logger::fmi3(logMessage, instanceEnvironment, name.clone(), loggingOn);
        let problem = if name.is_empty() {
            Some("instanceName is NULL or empty".to_string())
        } else {
            #[cfg(any(test, feature = "fault-injection"))]
            if name.as_bytes() == b"fault-injection: panic in fmi3InstantiateCoSimulation" {
                panic!("fault injection in fmi3InstantiateCoSimulation");
            }
            match unsafe { c_str(instantiationToken) } {
                None => Some("instantiationToken is NULL".to_string()),
                Some(t) if t.to_bytes() != instantiation_token().as_bytes() => Some(format!(
                    "instantiationToken {} does not match this binary's {}",
                    t.to_string_lossy(),
                    instantiation_token()
                )),
                Some(_) if nRequiredIntermediateVariables > 0 => Some(
                    "intermediate variables were required, but the FMU provides no \
                     intermediate update (providesIntermediateUpdate=\"false\")"
                        .to_string(),
                ),
                Some(_) => None,
            }
        };
        if let Some(p) = problem {
            log.error(&format!("{F}: {p}"));
            return Ok(Status::Error);
        }
        let options = Options {
            event_mode_used: eventModeUsed,
            early_return_allowed: earlyReturnAllowed,
        };
        let comp = Component {
            // SAFETY: per the contract, the path is NULL or NUL-terminated.
            instance: Instance::new(log, options).with_resources(
                unsafe { c_str(resourcePath) }
                    .and_then(|p| p.to_str().ok())
                    .filter(|p| !p.is_empty())
                    .map(std::path::PathBuf::from),
            ),
            states: States::default(),
        };
        comp.instance.log().trace(|| F.into());
        made = Some(Tagged::into_raw(INSTANCE_TAG, comp));
        Ok(Status::Ok)
    });
    match outcome {
        Outcome::Done(_) => made.unwrap_or(ptr::null_mut()),
        Outcome::Failed(_) => ptr::null_mut(),
        Outcome::Panicked(text) => unsafe {
            refuse(
                F,
                instanceName,
                instanceEnvironment,
                logMessage,
                loggingOn,
                &format!("internal error ({text})"),
            )
        },
    }
}

/// fmi3FreeInstance: frees the instance and the FMU states it handed out and the master has
/// not freed (they can only be used with their instance; NULL is ignored).
///
/// # Safety
/// See the module documentation.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: per the contract.
    let Some(comp) = (unsafe { component(instance) }) else {
        return;
    };
    let _ = guarded(|| {
        comp.states.free_all();
        #[cfg(any(test, feature = "fault-injection"))]
        comp.instance.fault_point("fmi3FreeInstance");
        Ok(Status::Ok)
    });
    // SAFETY: `instance` is a live Component made by Tagged::into_raw.
    unsafe { Tagged::<Component>::free(instance) };
}

// ---------------------------------------------------------------------------------------
// Enter and exit initialization mode, enter event mode, terminate and reset
// ---------------------------------------------------------------------------------------

fmi3_function! {
    /// fmi3EnterInitializationMode: tolerance (recorded), start time (FMU time = start time +
    /// simulator time) and stop time (fmi3DoStep refuses to pass it).
    fn fmi3EnterInitializationMode(
        toleranceDefined: fmi3Boolean,
        tolerance: fmi3Float64,
        startTime: fmi3Float64,
        stopTimeDefined: fmi3Boolean,
        stopTime: fmi3Float64,
    ) allowed ENTER_INITIALIZATION_MODE;
    |c| {
        c.instance.enter_initialization_mode(
            toleranceDefined.then_some(tolerance),
            startTime,
            stopTimeDefined.then_some(stopTime),
        )
    }
}

fmi3_function! {
    /// fmi3ExitInitializationMode: builds the simulator (fmi3Error naming the parameter when a
    /// combined condition fails); then Event Mode if the master uses it, else Step Mode.
    fn fmi3ExitInitializationMode() allowed EXIT_INITIALIZATION_MODE;
    |c| c.instance.exit_initialization_mode()
}

fmi3_function! {
    /// fmi3EnterEventMode: from Step Mode, for a master that instantiated with eventModeUsed.
    fn fmi3EnterEventMode() allowed ENTER_EVENT_MODE;
    |c| c.instance.enter_event_mode()
}

fmi3_function! {
    /// fmi3Terminate.
    fn fmi3Terminate() allowed TERMINATE;
    |c| c.instance.terminate()
}

fmi3_function! {
    /// fmi3Reset: back to the instantiated state with default parameters.
    fn fmi3Reset() allowed ANY;
    |c| c.instance.reset()
}

/// Test-only (cargo feature `fault-injection`): arms instance `instance` so that the next
/// call of the FMI function named `function` panics inside its `catch_unwind` frame.
///
/// # Safety
/// See the module documentation.
#[cfg(feature = "fault-injection")]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn flexarm_inject_panic3(
    instance: fmi3Instance,
    function: fmi3String,
) -> fmi3Status {
    // SAFETY: per the contract.
    let (Some(c), Some(name)) = (unsafe { component(instance) }, unsafe { c_str(function) }) else {
        return fmi3Status_fmi3Error;
    };
    c.instance.arm(&name.to_string_lossy());
    fmi3Status_fmi3OK
}

// Compile-time check of the other exported signatures against the official header's types.
const _: () = {
    let _: fmi3GetVersionTYPE = Some(fmi3GetVersion);
    let _: fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);
    let _: fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);
    let _: fmi3InstantiateScheduledExecutionTYPE = Some(fmi3InstantiateScheduledExecution);
    let _: fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);
    let _: fmi3GetFloat32TYPE = Some(fmi3GetFloat32);
    let _: fmi3GetFloat64TYPE = Some(fmi3GetFloat64);
    let _: fmi3GetInt8TYPE = Some(fmi3GetInt8);
    let _: fmi3GetUInt8TYPE = Some(fmi3GetUInt8);
    let _: fmi3GetInt16TYPE = Some(fmi3GetInt16);
    let _: fmi3GetUInt16TYPE = Some(fmi3GetUInt16);
    let _: fmi3GetInt32TYPE = Some(fmi3GetInt32);
    let _: fmi3GetUInt32TYPE = Some(fmi3GetUInt32);
    let _: fmi3GetInt64TYPE = Some(fmi3GetInt64);
    let _: fmi3GetUInt64TYPE = Some(fmi3GetUInt64);
    let _: fmi3GetBooleanTYPE = Some(fmi3GetBoolean);
    let _: fmi3GetStringTYPE = Some(fmi3GetString);
    let _: fmi3GetClockTYPE = Some(fmi3GetClock);
    let _: fmi3SetFloat32TYPE = Some(fmi3SetFloat32);
    let _: fmi3SetFloat64TYPE = Some(fmi3SetFloat64);
    let _: fmi3SetInt8TYPE = Some(fmi3SetInt8);
    let _: fmi3SetUInt8TYPE = Some(fmi3SetUInt8);
    let _: fmi3SetInt16TYPE = Some(fmi3SetInt16);
    let _: fmi3SetUInt16TYPE = Some(fmi3SetUInt16);
    let _: fmi3SetInt32TYPE = Some(fmi3SetInt32);
    let _: fmi3SetUInt32TYPE = Some(fmi3SetUInt32);
    let _: fmi3SetInt64TYPE = Some(fmi3SetInt64);
    let _: fmi3SetUInt64TYPE = Some(fmi3SetUInt64);
    let _: fmi3SetBooleanTYPE = Some(fmi3SetBoolean);
    let _: fmi3SetStringTYPE = Some(fmi3SetString);
    let _: fmi3SetClockTYPE = Some(fmi3SetClock);
    let _: fmi3GetNumberOfVariableDependenciesTYPE = Some(fmi3GetNumberOfVariableDependencies);
    let _: fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);
    let _: fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);
    let _: fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);
    let _: fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);
    let _: fmi3GetIntervalFractionTYPE = Some(fmi3GetIntervalFraction);
    let _: fmi3GetShiftDecimalTYPE = Some(fmi3GetShiftDecimal);
    let _: fmi3GetShiftFractionTYPE = Some(fmi3GetShiftFraction);
    let _: fmi3SetIntervalDecimalTYPE = Some(fmi3SetIntervalDecimal);
    let _: fmi3SetIntervalFractionTYPE = Some(fmi3SetIntervalFraction);
    let _: fmi3SetShiftDecimalTYPE = Some(fmi3SetShiftDecimal);
    let _: fmi3SetShiftFractionTYPE = Some(fmi3SetShiftFraction);
    let _: fmi3EvaluateDiscreteStatesTYPE = Some(fmi3EvaluateDiscreteStates);
    let _: fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);
    let _: fmi3CompletedIntegratorStepTYPE = Some(fmi3CompletedIntegratorStep);
    let _: fmi3SetTimeTYPE = Some(fmi3SetTime);
    let _: fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);
    let _: fmi3GetContinuousStateDerivativesTYPE = Some(fmi3GetContinuousStateDerivatives);
    let _: fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);
    let _: fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);
    let _: fmi3GetNominalsOfContinuousStatesTYPE = Some(fmi3GetNominalsOfContinuousStates);
    let _: fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);
    let _: fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);
    let _: fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);
    let _: fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);
};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::fmi3::master::{Sink, collect, environment};

    /// An instance with loggingOn = true, then only logStatusError left on.
    fn new_named(name: &CStr, sink: &Sink) -> fmi3Instance {
        let token = CString::new(instantiation_token()).unwrap();
        // SAFETY: valid strings; the sink outlives the instance.
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                ptr::null(),
                false,
                true,
                false,
                false,
                ptr::null(),
                0,
                environment(sink),
                Some(collect),
                None,
            )
        };
        if !c.is_null() {
            let debug = [c"logEvents".as_ptr(), c"logAll".as_ptr()];
            // SAFETY: a live instance, two category names.
            let st = unsafe { fmi3SetDebugLogging(c, false, 2, debug.as_ptr()) };
            assert_eq!(st, fmi3Status_fmi3OK);
            sink.lock().unwrap().clear();
        }
        c
    }

    fn step(c: fmi3Instance, t: f64) -> fmi3Status {
        let (mut e, mut x, mut r, mut last) = (false, false, false, 0.0);
        // SAFETY: valid out-pointers; c is live in every caller.
        unsafe { fmi3DoStep(c, t, 0.01, false, &mut e, &mut x, &mut r, &mut last) }
    }

    /// A panic inside an entry point (armed through the test-only fault points) becomes
    /// fmi3Error with one "internal error" line and the error state; fmi3SetFMUState of an
    /// earlier state recovers and continues bit-identically. A panic in instantiation gives
    /// NULL with one line.
    #[test]
    fn panics_become_errors_and_are_recoverable() {
        let sink = Sink::default();
        let c = new_named(c"t", &sink);
        let reference = new_named(c"r", &sink);
        assert!(!c.is_null() && !reference.is_null());
        let hub = [super::super::variables::by_name3("hub_angle").unwrap().vr];
        let read = |c: fmi3Instance| {
            let mut x = 0.0;
            // SAFETY: valid arrays of one element.
            assert_eq!(
                unsafe { fmi3GetFloat64(c, hub.as_ptr(), 1, &mut x, 1) },
                fmi3Status_fmi3OK
            );
            x.to_bits()
        };
        // SAFETY: c and reference are live until freed at the end.
        unsafe {
            for x in [c, reference] {
                assert_eq!(
                    fmi3EnterInitializationMode(x, false, 0.0, 0.0, false, 0.0),
                    fmi3Status_fmi3OK
                );
                assert_eq!(fmi3ExitInitializationMode(x), fmi3Status_fmi3OK);
                assert_eq!(step(x, 0.0), fmi3Status_fmi3OK);
            }
            let mut saved: fmi3FMUState = ptr::null_mut();
            assert_eq!(fmi3GetFMUState(c, &mut saved), fmi3Status_fmi3OK);
            assert_eq!(step(reference, 0.01), fmi3Status_fmi3OK);
            let want = read(reference);
            for point in ["fmi3DoStep", "fmi2DoStep/after-advance", "fmi3GetFloat64"] {
                sink.lock().unwrap().clear();
                component(c).unwrap().instance.arm(point);
                let st = if point == "fmi3GetFloat64" {
                    let mut x = 0.0;
                    fmi3GetFloat64(c, hub.as_ptr(), 1, &mut x, 1)
                } else {
                    step(c, 0.01)
                };
                assert_eq!(st, fmi3Status_fmi3Error, "{point}");
                let log = sink.lock().unwrap().clone();
                assert_eq!(log.len(), 1, "{log:?}");
                assert!(log[0].1.contains("internal error"), "{log:?}");
                assert_eq!(step(c, 0.01), fmi3Status_fmi3Error, "the error state");
                assert_eq!(fmi3SetFMUState(c, saved), fmi3Status_fmi3OK);
                assert_eq!(step(c, 0.01), fmi3Status_fmi3OK);
                assert_eq!(read(c), want, "{point}: continues bit-identically");
                assert_eq!(fmi3SetFMUState(c, saved), fmi3Status_fmi3OK);
            }
            assert_eq!(fmi3FreeFMUState(c, &mut saved), fmi3Status_fmi3OK);
            fmi3FreeInstance(c);
            fmi3FreeInstance(reference);
        }
        sink.lock().unwrap().clear();
        let made = new_named(
            c"fault-injection: panic in fmi3InstantiateCoSimulation",
            &sink,
        );
        assert!(made.is_null());
        let log = sink.lock().unwrap().clone();
        assert_eq!(log.len(), 1, "{log:?}");
        assert!(
            log[0].1.contains("internal error (fault injection"),
            "{log:?}"
        );
    }
}
