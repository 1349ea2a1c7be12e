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
    crate::fmi::fmi2::master::callbacks(Some(logger), sink as *const Sink as *mut std::ffi::c_void)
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
