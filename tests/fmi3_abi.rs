//! The FMI 3.0 interface through the C ABI of the built cdylib (loaded with libloading, as a
//! master loads it): every fmi3 symbol resolves, the bad-input matrix over every function,
//! state round trips, 64 instances on 8 threads, and early return at a stick/slip
//! transition. The policy is written in `docs/fmu.md`.

use crate::abi;

use flexarm::fmi::fmi3::master::{Sink, collect, environment};
use flexarm::fmi::fmi3::model_description::instantiation_token;
use flexarm::fmi::fmi3::variables::{by_name3, variables3};
use fmi_sys::fmi3::*;
use std::ffi::{CStr, CString, c_void};
use std::ptr;
use std::sync::OnceLock;

pub(crate) const OK: fmi3Status = fmi3Status_fmi3OK;
const WARNING: fmi3Status = fmi3Status_fmi3Warning;
const DISCARD: fmi3Status = fmi3Status_fmi3Discard;
pub(crate) const ERROR: fmi3Status = fmi3Status_fmi3Error;

pub(crate) fn fmu() -> &'static Fmi3Binding {
    static FMU: OnceLock<Fmi3Binding> = OnceLock::new();
    FMU.get_or_init(|| {
        let path = abi::library_path();
        // SAFETY: loading our own cdylib; the symbols have the FMI 3.0 signatures (checked in
        // the crate at compile time against the same fmi-sys types).
        unsafe {
            let lib = libloading::Library::new(&path).expect("load");
            Fmi3Binding::from_library(lib).expect("binding")
        }
    })
}

/// One instance with its collecting logger.
#[derive(Debug)]
pub(crate) struct Inst {
    pub(crate) c: fmi3Instance,
    log: Box<Sink>,
}

unsafe impl Send for Inst {}

impl Inst {
    pub(crate) fn new(event_mode: bool, early_return: bool) -> Inst {
        Self::try_new(c"t", instantiation_token(), event_mode, early_return).expect("instance")
    }

    /// An instance that logs its errors and warnings (category logStatusError): instantiated
    /// with loggingOn = true, then logEvents and logAll switched off.
    pub(crate) fn try_new(
        name: &CStr,
        token: &str,
        event_mode: bool,
        early: bool,
    ) -> Result<Inst, Vec<String>> {
        let i = Self::try_new_logging(name, token, event_mode, early, true)?;
        let debug = [c"logEvents".as_ptr(), c"logAll".as_ptr()];
        // SAFETY: a live instance, two category names.
        let st =
            unsafe { f().fmi3SetDebugLogging.as_ref().unwrap()(i.c, false, 2, debug.as_ptr()) };
        assert_eq!(st, OK);
        i.clear();
        Ok(i)
    }

    pub(crate) fn try_new_logging(
        name: &CStr,
        token: &str,
        event_mode: bool,
        early: bool,
        logging_on: bool,
    ) -> Result<Inst, Vec<String>> {
        let log = Box::new(Sink::default());
        let token = CString::new(token).unwrap();
        // SAFETY: valid strings; the sink outlives the instance.
        let c = unsafe {
            (fmu().fmi3InstantiateCoSimulation.as_ref().unwrap())(
                name.as_ptr(),
                token.as_ptr(),
                ptr::null(),
                false,
                logging_on,
                event_mode,
                early,
                ptr::null(),
                0,
                environment(&log),
                Some(collect),
                None,
            )
        };
        if c.is_null() {
            Err(log.lock().unwrap().iter().map(|m| m.1.clone()).collect())
        } else {
            Ok(Inst { c, log })
        }
    }

    pub(crate) fn logs(&self) -> Vec<(fmi3Status, String)> {
        self.log.lock().unwrap().clone()
    }

    pub(crate) fn clear(&self) {
        self.log.lock().unwrap().clear();
    }

    pub(crate) fn start(&self) {
        unsafe {
            assert_eq!(
                f().fmi3EnterInitializationMode.as_ref().unwrap()(
                    self.c, false, 0.0, 0.0, false, 0.0
                ),
                OK
            );
            assert_eq!(f().fmi3ExitInitializationMode.as_ref().unwrap()(self.c), OK);
        }
    }

    pub(crate) fn get(&self, names: &[&str]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let mut out = vec![0.0; vrs.len()];
        let st = unsafe {
            f().fmi3GetFloat64.as_ref().unwrap()(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        assert_eq!(st, OK, "{:?}", self.logs());
        out
    }

    pub(crate) fn set(&self, name: &str, x: f64) -> fmi3Status {
        let v = vr(name);
        unsafe { f().fmi3SetFloat64.as_ref().unwrap()(self.c, &v, 1, &x, 1) }
    }

    /// fmi3DoStep: (status, eventHandlingNeeded, earlyReturn, lastSuccessfulTime).
    pub(crate) fn step(&self, t: f64, h: f64) -> (fmi3Status, bool, bool, f64) {
        let (mut event, mut term, mut early, mut last) = (false, true, true, f64::NAN);
        let st = unsafe {
            f().fmi3DoStep.as_ref().unwrap()(
                self.c, t, h, false, &mut event, &mut term, &mut early, &mut last,
            )
        };
        if st == OK {
            assert!(!term);
        }
        (st, event, early, last)
    }

    pub(crate) fn outputs(&self) -> Vec<u64> {
        let names: Vec<&str> = variables3()
            .iter()
            .filter(|v| {
                v.causality.name() == "output" && v.ty.name() == "Float64" && v.dims.is_empty()
            })
            .map(|v| v.name)
            .collect();
        self.get(&names).iter().map(|x| x.to_bits()).collect()
    }

    pub(crate) fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = ptr::null_mut();
        assert_eq!(
            unsafe { f().fmi3GetFMUState.as_ref().unwrap()(self.c, &mut s) },
            OK
        );
        s
    }

    pub(crate) fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let mut n = 0usize;
        unsafe {
            assert_eq!(
                f().fmi3SerializedFMUStateSize.as_ref().unwrap()(self.c, s, &mut n),
                OK
            );
            let mut b = vec![0u8; n];
            assert_eq!(
                f().fmi3SerializeFMUState.as_ref().unwrap()(self.c, s, b.as_mut_ptr(), n),
                OK
            );
            b
        }
    }

    pub(crate) fn deserialize(&self, b: &[u8]) -> Result<fmi3FMUState, fmi3Status> {
        let mut s: fmi3FMUState = ptr::null_mut();
        let st = unsafe {
            f().fmi3DeserializeFMUState.as_ref().unwrap()(self.c, b.as_ptr(), b.len(), &mut s)
        };
        if st == OK { Ok(s) } else { Err(st) }
    }

    pub(crate) fn free_state(&self, mut s: fmi3FMUState) {
        assert_eq!(
            unsafe { f().fmi3FreeFMUState.as_ref().unwrap()(self.c, &mut s) },
            OK
        );
        assert!(s.is_null());
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { f().fmi3FreeInstance.as_ref().unwrap()(self.c) }
    }
}

pub(crate) fn f() -> &'static Fmi3Binding {
    fmu()
}

pub(crate) fn vr(name: &str) -> u32 {
    by_name3(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

#[test]
fn every_fmi3_symbol_is_exported() {
    for name in flexarm::fmi::fmi3::functions::FUNCTIONS {
        // SAFETY: only the address is taken.
        let sym = unsafe { abi::library().get::<*const c_void>(name.to_bytes_with_nul()) };
        assert!(sym.is_ok(), "{name:?} is not exported");
    }
    assert_eq!(flexarm::fmi::fmi3::functions::FUNCTIONS.len(), 75);
    let v = unsafe { CStr::from_ptr(f().fmi3GetVersion.as_ref().unwrap()()) };
    assert_eq!(v, c"3.0");
}

#[test]
fn instantiation_checks_its_arguments() {
    let token = instantiation_token();
    assert!(Inst::try_new(c"", token, false, false).unwrap_err()[0].contains("instanceName"));
    assert!(
        Inst::try_new(c"t", "{wrong}", false, false).unwrap_err()[0].contains("does not match")
    );
    let fmi2 = flexarm::fmi::model_description::guid();
    assert!(
        Inst::try_new(c"t", fmi2, false, false).is_err(),
        "the FMI 2.0 GUID is not the token"
    );
    let sink = Sink::default();
    let env = environment(&sink);
    // SAFETY: valid strings and callbacks.
    unsafe {
        let me = f().fmi3InstantiateModelExchange.as_ref().unwrap()(
            c"t".as_ptr(),
            c"x".as_ptr(),
            ptr::null(),
            false,
            true,
            env,
            Some(collect),
        );
        assert!(me.is_null());
        let se = f().fmi3InstantiateScheduledExecution.as_ref().unwrap()(
            c"t".as_ptr(),
            c"x".as_ptr(),
            ptr::null(),
            false,
            true,
            env,
            Some(collect),
            None,
            None,
            None,
        );
        assert!(se.is_null());
        let t = CString::new(token).unwrap();
        let required = [vr("hub_angle")];
        let cs = f().fmi3InstantiateCoSimulation.as_ref().unwrap()(
            c"t".as_ptr(),
            t.as_ptr(),
            ptr::null(),
            false,
            true,
            false,
            false,
            required.as_ptr(),
            1,
            env,
            Some(collect),
            None,
        );
        assert!(cs.is_null());
        // no logger: an instance that logs nothing
        let quiet = f().fmi3InstantiateCoSimulation.as_ref().unwrap()(
            c"t".as_ptr(),
            t.as_ptr(),
            ptr::null(),
            false,
            false,
            false,
            false,
            ptr::null(),
            0,
            ptr::null_mut(),
            None,
            None,
        );
        assert!(!quiet.is_null());
        assert_eq!(f().fmi3Terminate.as_ref().unwrap()(quiet), ERROR);
        f().fmi3FreeInstance.as_ref().unwrap()(quiet);
    }
    let log = sink.lock().unwrap();
    assert_eq!(log.len(), 3, "{log:?}");
    assert!(log[0].1.contains("Model Exchange") && log[1].1.contains("Scheduled Execution"));
    assert!(log[2].1.contains("intermediate"));
}

/// FMI 3.0: "If loggingOn = fmi3False, then any logging is disabled and the logMessage
/// callback function must not be called by the FMU." An instance instantiated so never calls
/// it, not for errors (a refused instantiation, an illegal call sequence, a bad value) nor for
/// warnings, until fmi3SetDebugLogging enables a category. (FMI 2.0 only disables debug
/// logging with loggingOn = fmi2False; its errors are still logged: tests/fmi_robustness.rs.)
#[test]
fn logging_off_never_calls_the_logger() {
    let token = instantiation_token();
    let refused = Inst::try_new_logging(c"", token, false, false, false).unwrap_err();
    assert!(refused.is_empty(), "{refused:?}");
    let sink = Sink::default();
    // SAFETY: valid strings and callbacks.
    let me = unsafe {
        f().fmi3InstantiateModelExchange.as_ref().unwrap()(
            c"t".as_ptr(),
            c"x".as_ptr(),
            ptr::null(),
            false,
            false,
            environment(&sink),
            Some(collect),
        )
    };
    assert!(me.is_null() && sink.lock().unwrap().is_empty());
    let i = Inst::try_new_logging(c"t", token, false, false, false).unwrap();
    let el = vr("elements");
    // SAFETY: a live instance; valid arrays.
    unsafe {
        assert_eq!(i.step(0.0, 0.01).0, ERROR, "illegal call sequence");
        assert_eq!(f().fmi3Reset.as_ref().unwrap()(i.c), OK);
        assert_eq!(i.set("hub_torque", f64::NAN), DISCARD);
        assert_eq!(
            f().fmi3SetUInt64.as_ref().unwrap()(i.c, &el, 1, &8, 1),
            ERROR
        );
        assert_eq!(f().fmi3Reset.as_ref().unwrap()(i.c), OK);
        i.start();
        let s = i.get_state();
        assert_eq!(
            f().fmi3FreeFMUState.as_ref().unwrap()(i.c, s.cast()),
            OK,
            "a warning"
        );
        assert_eq!(i.step(0.5, 0.01).0, ERROR);
        assert!(i.logs().is_empty(), "logMessage was called: {:?}", i.logs());
        // switched on afterwards, the errors are logged
        let errors = [c"logStatusError".as_ptr()];
        assert_eq!(
            f().fmi3SetDebugLogging.as_ref().unwrap()(i.c, true, 1, errors.as_ptr()),
            OK
        );
        assert_eq!(i.step(0.5, 0.01).0, ERROR);
        let logs = i.logs();
        assert_eq!(logs.len(), 1, "{logs:?}");
        assert!(
            logs[0].1.starts_with("fmi3DoStep: Illegal call sequence"),
            "{logs:?}"
        );
    }
}

/// A call and what it must give, in a fresh started instance (Step Mode): the status and
/// the status of its one log line (none for OK).
struct Case {
    what: &'static str,
    want: fmi3Status,
    logged: Option<fmi3Status>,
    call: Box<dyn Fn(&Inst) -> fmi3Status>,
}

fn case(
    what: &'static str,
    want: fmi3Status,
    call: impl Fn(&Inst) -> fmi3Status + 'static,
) -> Case {
    Case {
        what,
        want,
        logged: (want != OK).then_some(want),
        call: Box::new(call),
    }
}

/// A call that does its work and returns fmi3OK with one warning line.
fn warned(what: &'static str, call: impl Fn(&Inst) -> fmi3Status + 'static) -> Case {
    Case {
        logged: Some(WARNING),
        ..case(what, OK, call)
    }
}

/// Rows `NAME(args);` of functions the FMU refuses: `fmi3NAME(instance, args)` is fmi3Error.
macro_rules! refused_cases {
    ($v:ident; $($name:ident($($arg:expr),*);)+) => {
        paste::paste! {
            $(
                $v.push(case(stringify!($name), ERROR, |i| {
                    f().[<fmi3 $name>].as_ref().unwrap()(i.c $(, $arg)*)
                }));
            )+
        }
    };
}

fn bad_inputs() -> Vec<Case> {
    let mut v = Vec::new();
    let hub = vr("hub_angle");
    let el = vr("elements");
    let l = vr("L");
    unsafe {
        v.push(case("GetFloat64 NULL vr", ERROR, |i| {
            f().fmi3GetFloat64.as_ref().unwrap()(i.c, ptr::null(), 1, &mut 0.0, 1)
        }));
        v.push(case("GetFloat64 NULL values", ERROR, move |i| {
            f().fmi3GetFloat64.as_ref().unwrap()(i.c, &hub, 1, ptr::null_mut(), 1)
        }));
        v.push(case("GetFloat64 unknown vr", ERROR, |i| {
            f().fmi3GetFloat64.as_ref().unwrap()(i.c, &9999, 1, &mut 0.0, 1)
        }));
        v.push(case("GetFloat64 wrong type", ERROR, move |i| {
            f().fmi3GetFloat64.as_ref().unwrap()(i.c, &el, 1, &mut 0.0, 1)
        }));
        v.push(case("GetFloat64 nValues", ERROR, move |i| {
            f().fmi3GetFloat64.as_ref().unwrap()(i.c, &hub, 1, [0.0; 2].as_mut_ptr(), 2)
        }));
        v.push(case("GetUInt64 wrong type", ERROR, move |i| {
            f().fmi3GetUInt64.as_ref().unwrap()(i.c, &hub, 1, &mut 0, 1)
        }));
        v.push(case("GetInt32 any vr", ERROR, move |i| {
            f().fmi3GetInt32.as_ref().unwrap()(i.c, &el, 1, &mut 0, 1)
        }));
        v.push(case("GetInt32 empty", OK, |i| {
            f().fmi3GetInt32.as_ref().unwrap()(i.c, ptr::null(), 0, ptr::null_mut(), 0)
        }));
        v.push(case("GetString wrong type", ERROR, move |i| {
            f().fmi3GetString.as_ref().unwrap()(i.c, &hub, 1, &mut ptr::null(), 1)
        }));
        let bf = vr("beam_file");
        v.push(case("GetString NULL values", ERROR, move |i| {
            f().fmi3GetString.as_ref().unwrap()(i.c, &bf, 1, ptr::null_mut(), 1)
        }));
        v.push(case("GetString nValues", ERROR, move |i| {
            f().fmi3GetString.as_ref().unwrap()(i.c, &bf, 1, [ptr::null(); 2].as_mut_ptr(), 2)
        }));
        v.push(case("GetString beam_file", OK, move |i| {
            let mut p = ptr::null();
            let st = f().fmi3GetString.as_ref().unwrap()(i.c, &bf, 1, &mut p, 1);
            assert_eq!(CStr::from_ptr(p), c"");
            st
        }));
        v.push(case("SetString NULL string", ERROR, move |i| {
            f().fmi3SetString.as_ref().unwrap()(i.c, &bf, 1, [ptr::null()].as_ptr(), 1)
        }));
        v.push(case(
            "SetString fixed after initialization",
            ERROR,
            move |i| {
                f().fmi3SetString.as_ref().unwrap()(i.c, &bf, 1, [c"a.json".as_ptr()].as_ptr(), 1)
            },
        ));
        v.push(case("SetString wrong type", ERROR, move |i| {
            f().fmi3SetString.as_ref().unwrap()(i.c, &l, 1, [c"a.json".as_ptr()].as_ptr(), 1)
        }));
        v.push(case("GetBinary any vr", ERROR, move |i| {
            f().fmi3GetBinary.as_ref().unwrap()(i.c, &hub, 1, &mut 0, &mut ptr::null(), 1)
        }));
        v.push(case("GetClock", ERROR, move |i| {
            f().fmi3GetClock.as_ref().unwrap()(i.c, &hub, 1, &mut false)
        }));
        v.push(case("SetFloat64 output", ERROR, move |i| {
            f().fmi3SetFloat64.as_ref().unwrap()(i.c, &hub, 1, &0.0, 1)
        }));
        v.push(case("SetFloat64 fixed parameter", ERROR, move |i| {
            f().fmi3SetFloat64.as_ref().unwrap()(i.c, &l, 1, &0.5, 1)
        }));
        v.push(case("SetFloat64 time", ERROR, |i| {
            f().fmi3SetFloat64.as_ref().unwrap()(i.c, &0, 1, &0.5, 1)
        }));
        v.push(case("SetFloat64 NaN input", DISCARD, |i| {
            i.set("hub_torque", f64::NAN)
        }));
        v.push(case("SetFloat64 tunable below min", DISCARD, |i| {
            i.set("static_friction_pos", -1.0)
        }));
        v.push(case("SetFloat64 NULL values", ERROR, |i| {
            f().fmi3SetFloat64.as_ref().unwrap()(i.c, &100, 1, ptr::null(), 1)
        }));
        v.push(case("SetUInt64 after initialization", ERROR, move |i| {
            f().fmi3SetUInt64.as_ref().unwrap()(i.c, &el, 1, &8, 1)
        }));
        v.push(case("SetBoolean wrong type", ERROR, move |i| {
            f().fmi3SetBoolean.as_ref().unwrap()(i.c, &hub, 1, &true, 1)
        }));
        v.push(case("SetInt8 any vr", ERROR, move |i| {
            f().fmi3SetInt8.as_ref().unwrap()(i.c, &hub, 1, &0, 1)
        }));
        v.push(case("SetBinary any vr", ERROR, move |i| {
            f().fmi3SetBinary.as_ref().unwrap()(i.c, &hub, 1, &0, &ptr::null(), 1)
        }));
        v.push(case("SetClock", ERROR, move |i| {
            f().fmi3SetClock.as_ref().unwrap()(i.c, &hub, 1, &true)
        }));
        v.push(case("EnterInitializationMode in Step Mode", ERROR, |i| {
            f().fmi3EnterInitializationMode.as_ref().unwrap()(i.c, false, 0.0, 0.0, false, 0.0)
        }));
        v.push(case("ExitInitializationMode in Step Mode", ERROR, |i| {
            f().fmi3ExitInitializationMode.as_ref().unwrap()(i.c)
        }));
        v.push(case("EnterEventMode without event mode", ERROR, |i| {
            f().fmi3EnterEventMode.as_ref().unwrap()(i.c)
        }));
        v.push(case("EnterStepMode in Step Mode", ERROR, |i| {
            f().fmi3EnterStepMode.as_ref().unwrap()(i.c)
        }));
        v.push(case("UpdateDiscreteStates in Step Mode", ERROR, |i| {
            let mut b = [false; 5];
            let mut t = 0.0;
            let [a, b2, c, d, e] = &mut b;
            f().fmi3UpdateDiscreteStates.as_ref().unwrap()(i.c, a, b2, c, d, e, &mut t)
        }));
        v.push(case("EnterConfigurationMode in Step Mode", ERROR, |i| {
            f().fmi3EnterConfigurationMode.as_ref().unwrap()(i.c)
        }));
        v.push(case("ExitConfigurationMode in Step Mode", ERROR, |i| {
            f().fmi3ExitConfigurationMode.as_ref().unwrap()(i.c)
        }));
        v.push(case("DoStep NULL outputs", ERROR, |i| {
            f().fmi3DoStep.as_ref().unwrap()(
                i.c,
                0.0,
                0.01,
                false,
                ptr::null_mut(),
                ptr::null_mut(),
                ptr::null_mut(),
                ptr::null_mut(),
            )
        }));
        v.push(case("DoStep wrong time", ERROR, |i| i.step(0.5, 0.01).0));
        v.push(case("DoStep h = 0", ERROR, |i| i.step(0.0, 0.0).0));
        v.push(case("DoStep h = NaN", ERROR, |i| i.step(0.0, f64::NAN).0));
        v.push(case("SetFMUState NULL", ERROR, |i| {
            f().fmi3SetFMUState.as_ref().unwrap()(i.c, ptr::null_mut())
        }));
        v.push(case("SetFMUState foreign", ERROR, |i| {
            let mut fake = [0u64; 8];
            f().fmi3SetFMUState.as_ref().unwrap()(i.c, fake.as_mut_ptr().cast())
        }));
        v.push(case("GetFMUState NULL slot", ERROR, |i| {
            f().fmi3GetFMUState.as_ref().unwrap()(i.c, ptr::null_mut())
        }));
        v.push(case("FreeFMUState NULL slot", ERROR, |i| {
            f().fmi3FreeFMUState.as_ref().unwrap()(i.c, ptr::null_mut())
        }));
        // a known master bug (fmusim 0.0.39): the state itself instead of a pointer to it
        v.push(warned("FreeFMUState with the state itself", |i| {
            let s = i.get_state();
            f().fmi3FreeFMUState.as_ref().unwrap()(i.c, s.cast())
        }));
        v.push(case(
            "FreeFMUState with a foreign object itself",
            ERROR,
            |i| {
                let mut fake = [flexarm::fmi::ffi::STATE_TAG, 0, 0, 0];
                f().fmi3FreeFMUState.as_ref().unwrap()(i.c, fake.as_mut_ptr().cast())
            },
        ));
        v.push(case("SerializedFMUStateSize NULL state", ERROR, |i| {
            f().fmi3SerializedFMUStateSize.as_ref().unwrap()(i.c, ptr::null_mut(), &mut 0)
        }));
        v.push(case("SerializeFMUState small buffer", ERROR, |i| {
            let s = i.get_state();
            let st = f().fmi3SerializeFMUState.as_ref().unwrap()(i.c, s, [0u8; 4].as_mut_ptr(), 4);
            let mut s = s;
            f().fmi3FreeFMUState.as_ref().unwrap()(i.c, &mut s);
            st
        }));
        v.push(case("DeserializeFMUState garbage", ERROR, |i| {
            i.deserialize(b"not a state").err().unwrap_or(OK)
        }));
        v.push(case("DeserializeFMUState NULL bytes", ERROR, |i| {
            let mut s = ptr::null_mut();
            f().fmi3DeserializeFMUState.as_ref().unwrap()(i.c, ptr::null(), 10, &mut s)
        }));
        v.push(case("SetDebugLogging NULL category", ERROR, |i| {
            f().fmi3SetDebugLogging.as_ref().unwrap()(i.c, true, 1, [ptr::null()].as_ptr())
        }));
        refused_cases! {
            v;
            GetNumberOfVariableDependencies(200, &mut 0);
            GetVariableDependencies(200, ptr::null_mut(), ptr::null_mut(), ptr::null_mut(), ptr::null_mut(), 0);
            GetDirectionalDerivative(ptr::null(), 0, ptr::null(), 0, ptr::null(), 0, ptr::null_mut(), 0);
            GetAdjointDerivative(ptr::null(), 0, ptr::null(), 0, ptr::null(), 0, ptr::null_mut(), 0);
            GetIntervalDecimal(ptr::null(), 0, ptr::null_mut(), ptr::null_mut());
            GetIntervalFraction(ptr::null(), 0, ptr::null_mut(), ptr::null_mut(), ptr::null_mut());
            GetShiftDecimal(ptr::null(), 0, ptr::null_mut());
            GetShiftFraction(ptr::null(), 0, ptr::null_mut(), ptr::null_mut());
            SetIntervalDecimal(ptr::null(), 0, ptr::null());
            SetIntervalFraction(ptr::null(), 0, ptr::null(), ptr::null());
            SetShiftDecimal(ptr::null(), 0, ptr::null());
            SetShiftFraction(ptr::null(), 0, ptr::null(), ptr::null());
            EvaluateDiscreteStates();
            EnterContinuousTimeMode();
            CompletedIntegratorStep(false, &mut false, &mut false);
            SetTime(0.0);
            SetContinuousStates(ptr::null(), 0);
            GetContinuousStateDerivatives(ptr::null_mut(), 0);
            GetEventIndicators(ptr::null_mut(), 0);
            GetContinuousStates(ptr::null_mut(), 0);
            GetNominalsOfContinuousStates(ptr::null_mut(), 0);
            GetNumberOfEventIndicators(&mut 0);
            GetNumberOfContinuousStates(&mut 0);
            GetOutputDerivatives(ptr::null(), 0, ptr::null(), ptr::null_mut(), 0);
            ActivateModelPartition(0, 0.0);
        }
    }
    v
}

/// Every bad input gets its status and exactly one log line, and changes nothing: the
/// instance then steps exactly as an untouched one (after fmi3Error through the recovery by
/// fmi3SetFMUState of the state taken before).
#[test]
fn bad_input_matrix() {
    let reference = Inst::new(false, false);
    reference.start();
    reference.set("hub_torque", 0.02);
    assert_eq!(reference.step(0.0, 0.05).0, OK);
    let want = reference.outputs();
    for c in bad_inputs() {
        let i = Inst::new(false, false);
        i.start();
        i.set("hub_torque", 0.02);
        let before = i.get_state();
        i.clear();
        let got = (c.call)(&i);
        assert_eq!(got, c.want, "{}: {:?}", c.what, i.logs());
        let logs = i.logs();
        match c.logged {
            None => assert!(logs.is_empty(), "{}: {logs:?}", c.what),
            Some(status) => {
                assert_eq!(logs.len(), 1, "{}: one line, got {logs:?}", c.what);
                assert_eq!(logs[0].0, status, "{}", c.what);
                assert!(logs[0].1.starts_with("fmi3"), "{}: {}", c.what, logs[0].1);
            }
        }
        if c.want == ERROR {
            assert_eq!(i.step(0.0, 0.05).0, ERROR, "{}: the error state", c.what);
            assert_eq!(
                unsafe { f().fmi3SetFMUState.as_ref().unwrap()(i.c, before) },
                OK,
                "{}",
                c.what
            );
        }
        assert_eq!(i.step(0.0, 0.05).0, OK, "{}: {:?}", c.what, i.logs());
        assert_eq!(i.outputs(), want, "{}: changed nothing", c.what);
        i.free_state(before);
    }
    // a NULL instance: fmi3Error, nothing to log to
    unsafe {
        assert_eq!(f().fmi3Terminate.as_ref().unwrap()(ptr::null_mut()), ERROR);
        assert_eq!(
            f().fmi3DoStep.as_ref().unwrap()(
                ptr::null_mut(),
                0.0,
                0.1,
                false,
                &mut false,
                &mut false,
                &mut false,
                &mut 0.0
            ),
            ERROR
        );
        f().fmi3FreeInstance.as_ref().unwrap()(ptr::null_mut());
        let mut fake = [0u64; 8];
        assert_eq!(
            f().fmi3Reset.as_ref().unwrap()(fake.as_mut_ptr().cast()),
            ERROR
        );
    }
}

/// The state machine before initialization: getters are not allowed in Instantiated,
/// structural parameters are set in Configuration Mode only among the parameters there.
#[test]
fn state_machine_before_initialization() {
    let i = Inst::new(false, false);
    unsafe {
        let hub = vr("hub_angle");
        assert_eq!(
            f().fmi3GetFloat64.as_ref().unwrap()(i.c, &hub, 1, &mut 0.0, 1),
            ERROR
        );
        assert!(i.logs()[0].1.contains("Illegal call sequence"));
        assert_eq!(f().fmi3Reset.as_ref().unwrap()(i.c), OK);
        assert_eq!(
            f().fmi3DoStep.as_ref().unwrap()(
                i.c, 0.0, 0.1, false, &mut false, &mut false, &mut false, &mut 0.0
            ),
            ERROR
        );
        assert_eq!(f().fmi3Reset.as_ref().unwrap()(i.c), OK);
        assert_eq!(f().fmi3EnterConfigurationMode.as_ref().unwrap()(i.c), OK);
        assert_eq!(i.set("L", 0.5), ERROR, "not structural");
        // a structural parameter changes only in Configuration Mode (FMI 3.0), not in
        // Instantiated or Initialization Mode: fmi3Error, nothing applied
        let el = vr("elements");
        assert_eq!(f().fmi3Reset.as_ref().unwrap()(i.c), OK);
        i.clear();
        assert_eq!(
            f().fmi3SetUInt64.as_ref().unwrap()(i.c, &el, 1, &8, 1),
            ERROR
        );
        assert!(
            i.logs()[0].1.contains("only in Configuration Mode"),
            "{:?}",
            i.logs()
        );
        assert_eq!(f().fmi3Reset.as_ref().unwrap()(i.c), OK);
        assert_eq!(
            f().fmi3EnterInitializationMode.as_ref().unwrap()(i.c, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(
            f().fmi3SetUInt64.as_ref().unwrap()(i.c, &el, 1, &8, 1),
            ERROR
        );
        let mut n = 0u64;
        assert_eq!(
            f().fmi3GetUInt64.as_ref().unwrap()(i.c, &el, 1, &mut n, 1),
            OK
        );
        assert_eq!(
            n,
            u64::from(flexarm::Params::default().elements),
            "nothing applied"
        );
        assert_eq!(f().fmi3Reset.as_ref().unwrap()(i.c), OK);
        assert_eq!(f().fmi3EnterConfigurationMode.as_ref().unwrap()(i.c), OK);
        assert_eq!(
            f().fmi3SetUInt64.as_ref().unwrap()(i.c, &el, 1, &5000, 1),
            DISCARD,
            "above max"
        );
        assert_eq!(f().fmi3SetUInt64.as_ref().unwrap()(i.c, &el, 1, &8, 1), OK);
        assert_eq!(f().fmi3ExitConfigurationMode.as_ref().unwrap()(i.c), OK);
        i.start();
        let mut w = [0.0; 8];
        let nd = vr("node_deflection");
        assert_eq!(
            f().fmi3GetFloat64.as_ref().unwrap()(i.c, &nd, 1, w.as_mut_ptr(), 8),
            OK
        );
        assert_eq!(f().fmi3Terminate.as_ref().unwrap()(i.c), OK);
        assert_eq!(f().fmi3Terminate.as_ref().unwrap()(i.c), ERROR, "twice");
    }
}

#[test]
fn states_round_trip_and_damaged_bytes_are_rejected() {
    let i = Inst::new(false, false);
    i.start();
    i.set("hub_torque", 0.03);
    assert_eq!(i.step(0.0, 0.2).0, OK);
    let s = i.get_state();
    let bytes = i.serialize(s);
    assert_eq!(i.step(0.2, 0.2).0, OK);
    let want = i.outputs();
    // in-process restore
    assert_eq!(unsafe { f().fmi3SetFMUState.as_ref().unwrap()(i.c, s) }, OK);
    assert_eq!(i.step(0.2, 0.2).0, OK);
    assert_eq!(i.outputs(), want);
    // into another instance from bytes
    let j = Inst::new(false, false);
    let r = j.deserialize(&bytes).unwrap();
    assert_eq!(unsafe { f().fmi3SetFMUState.as_ref().unwrap()(j.c, r) }, OK);
    assert_eq!(j.step(0.2, 0.2).0, OK);
    assert_eq!(j.outputs(), want, "continues bit-identically");
    j.free_state(r);
    // every single-byte change and every truncation is rejected
    for k in (0..bytes.len()).step_by(7) {
        let mut bad = bytes.clone();
        bad[k] ^= 0x20;
        assert_eq!(j.deserialize(&bad).err(), Some(ERROR), "byte {k}");
        assert_eq!(unsafe { f().fmi3Reset.as_ref().unwrap()(j.c) }, OK);
        assert_eq!(
            j.deserialize(&bytes[..k]).err(),
            Some(ERROR),
            "truncated to {k}"
        );
        assert_eq!(unsafe { f().fmi3Reset.as_ref().unwrap()(j.c) }, OK);
    }
    // an FMI 2.0 state is not an FMI 3.0 state
    let fmi2 = abi::instantiate();
    fmi2.start(0.0, None);
    let b2 = fmi2.state_bytes();
    assert_eq!(j.deserialize(&b2).err(), Some(ERROR));
    i.free_state(s);
}

/// fmusim 0.0.39's `--final-fmu-state-file` and `--initial-fmu-state-file` through the C ABI:
/// the calls of its FMISaveFMUStateToFile and FMIRestoreFMUStateFromFile, which free the state
/// with `fmi3FreeFMUState(c, s)` instead of `fmi3FreeFMUState(c, &s)`. fmusim ends its run on
/// any status above fmi3OK, so every call must return fmi3OK (with one warning line naming
/// the misuse); the restored instance continues exactly as the saving one.
#[test]
fn fmusim_state_files_call_sequence() {
    let steps = |i: &Inst, t0: f64, n: usize| -> Vec<u64> {
        let mut rows = Vec::new();
        for k in 0..n {
            assert_eq!(i.step(t0 + k as f64 * 1e-3, 1e-3).0, OK, "{:?}", i.logs());
            rows.extend(i.outputs());
        }
        rows
    };
    let warned = |i: &Inst| {
        let logs = i.logs();
        assert_eq!(logs.len(), 1, "{logs:?}");
        assert_eq!(logs[0].0, WARNING);
        assert!(
            logs[0]
                .1
                .contains("fmi3FreeFMUState(c, s) instead of fmi3FreeFMUState(c, &s)"),
            "{logs:?}"
        );
    };
    let saver = Inst::new(false, false);
    saver.start();
    steps(&saver, 0.0, 300);
    saver.clear();
    let file = unsafe {
        let mut s: fmi3FMUState = ptr::null_mut();
        let mut size = 0usize;
        assert_eq!(f().fmi3GetFMUState.as_ref().unwrap()(saver.c, &mut s), OK);
        assert_eq!(
            f().fmi3SerializedFMUStateSize.as_ref().unwrap()(saver.c, s, &mut size),
            OK
        );
        let mut buf = vec![0u8; size];
        assert_eq!(
            f().fmi3SerializeFMUState.as_ref().unwrap()(saver.c, s, buf.as_mut_ptr(), size),
            OK
        );
        assert_eq!(
            f().fmi3FreeFMUState.as_ref().unwrap()(saver.c, s.cast()),
            OK
        );
        buf
    };
    warned(&saver);
    let restorer = Inst::new(false, false);
    unsafe {
        let mut r: fmi3FMUState = ptr::null_mut();
        assert_eq!(
            f().fmi3DeserializeFMUState.as_ref().unwrap()(
                restorer.c,
                file.as_ptr(),
                file.len(),
                &mut r
            ),
            OK
        );
        assert_eq!(f().fmi3SetFMUState.as_ref().unwrap()(restorer.c, r), OK);
        assert_eq!(
            f().fmi3FreeFMUState.as_ref().unwrap()(restorer.c, r.cast()),
            OK
        );
    }
    warned(&restorer);
    let reference = Inst::new(false, false);
    reference.start();
    steps(&reference, 0.0, 300);
    assert_eq!(
        steps(&restorer, 0.3, 100),
        steps(&reference, 0.3, 100),
        "the restored run continues exactly"
    );
}

/// As for FMI 2.0 (tests/fmi_master.rs): a non-zero `hub_torque` with prescribed hub motion
/// is ignored, named once in a warning line, and changes nothing.
#[test]
fn an_ignored_input_is_named_once_and_changes_nothing() {
    let run = |torque: f64| {
        let i = Inst::new(false, false);
        let flag = vr("prescribed_hub_motion");
        // SAFETY: a live instance, arrays of one element.
        unsafe {
            assert_eq!(
                f().fmi3SetBoolean.as_ref().unwrap()(i.c, &flag, 1, &true, 1),
                OK
            );
        }
        i.start();
        let mut rows = Vec::new();
        for k in 0..20 {
            assert_eq!(i.set("hub_acceleration_command", 2.0), OK);
            assert_eq!(i.set("hub_torque", torque), OK);
            assert_eq!(i.step(f64::from(k) * 1e-3, 1e-3).0, OK);
            rows.extend(i.outputs());
        }
        (rows, i.logs())
    };
    let (quiet, none) = run(0.0);
    assert!(none.is_empty(), "{none:?}");
    let (rows, logs) = run(0.25);
    assert_eq!(rows, quiet);
    assert_eq!(logs.len(), 1, "{logs:?}");
    assert_eq!(logs[0].0, WARNING);
    assert!(
        logs[0].1.starts_with("fmi3DoStep: hub_torque = 0.25"),
        "{logs:?}"
    );
}

/// A serialized FMI 3.0 state holds each quantity once and is checked on restore, as the
/// FMI 2.0 one (tests/fmi_state.rs walks every key and value there): deleting any key is
/// refused naming it, an unknown key is refused, the beam in modal coordinates has no q, v,
/// a beside them, and an FMU time far from the simulator's is refused.
#[test]
fn forged_states_are_refused() {
    use crate::payload::{delete, edit_payload, paths, payload};
    let i = Inst::new(false, false);
    i.start();
    i.set("hub_torque", 0.02);
    assert_eq!(i.step(0.0, 0.2).0, OK);
    let s = i.get_state();
    let bytes = i.serialize(s);
    i.free_state(s);
    let v = payload(&bytes);
    assert!(v["snapshot"]["core"]["sim_state"]["beam"]["q"].is_null());
    assert_eq!(
        v["snapshot"]["core"]["sim_state"]["beam"]["coordinates"],
        "modal"
    );
    let refused = |forged: &[u8], name: &str| {
        let j = Inst::new(false, false);
        assert_eq!(j.deserialize(forged).err(), Some(ERROR), "{name}");
        let logs = j.logs();
        assert!(
            logs.len() == 1 && logs[0].1.contains(name),
            "{name}: {logs:?}"
        );
    };
    let (keys, _) = paths(&v);
    assert!(keys.len() > 50);
    for path in &keys {
        let mut key = String::new();
        let forged = edit_payload(&bytes, |v| key = delete(v, path));
        refused(&forged, &key);
    }
    refused(
        &edit_payload(&bytes, |v| v["snapshot"]["extra"] = 1.into()),
        "unknown field `extra`",
    );
    refused(
        &edit_payload(&bytes, |v| v["snapshot"]["core"]["time"] = 1e300.into()),
        "time = 1e300 does not match",
    );
}

#[test]
fn sixty_four_instances_on_eight_threads() {
    let run = |k: usize| -> Vec<u64> {
        let i = Inst::new(false, false);
        i.start();
        let mut t = 0.0;
        for n in 0..50 {
            i.set("hub_torque", 0.01 * ((k + n) % 5) as f64);
            assert_eq!(i.step(t, 0.004).0, OK);
            t += 0.004;
        }
        i.outputs()
    };
    let want: Vec<Vec<u64>> = (0..64).map(run).collect();
    let got: Vec<Vec<Vec<u64>>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8)
            .map(|th| s.spawn(move || (0..8).map(|j| run(th * 8 + j)).collect::<Vec<_>>()))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for th in 0..8 {
        for j in 0..8 {
            assert_eq!(got[th][j], want[th * 8 + j], "instance {}", th * 8 + j);
        }
    }
}

/// The paper case with 1 ms communication steps: a master that enabled event mode and early
/// return gets fmi3DoStep back at the first stick/slip transition, at the located time the
/// library (the CLI's simulator, advancing by the same 1 ms) records, inside an internal step
/// (not at its end); a master without event mode steps through it exactly as FMI 2.0 does.
#[test]
fn early_return_at_the_first_stick_slip_transition() {
    let mut sim = flexarm::Simulator::new(flexarm::Params::default()).unwrap();
    let mut n = 0;
    while sim.transitions().is_empty() {
        sim.advance(1e-3, 0.0).unwrap();
        n += 1;
        assert!(n < 4000, "the paper case has a transition");
    }
    let when = sim.transitions()[0].time;
    let early = Inst::new(true, true);
    let plain = Inst::new(false, false);
    early.start();
    plain.start();
    unsafe {
        assert_eq!(f().fmi3EnterStepMode.as_ref().unwrap()(early.c), OK);
    }
    let mut t = 0.0;
    let stopped = loop {
        let (st, event, returned, last) = early.step(t, 1e-3);
        let (st2, event2, returned2, last2) = plain.step(t, 1e-3);
        assert_eq!((st, st2), (OK, OK));
        assert!(!event2 && !returned2, "no events without event mode");
        assert_eq!(last2, t + 1e-3);
        if returned {
            assert!(event);
            break last;
        }
        assert_eq!(
            early.outputs(),
            plain.outputs(),
            "the same steps until the transition"
        );
        t += 1e-3;
        assert!(t < 4.0);
    };
    assert_eq!(
        stopped.to_bits(),
        when.to_bits(),
        "lastSuccessfulTime is the transition time"
    );
    assert!(stopped > t && stopped < t + 1e-3);
    // the located time, not the end of the internal step (1e-4 s) that holds it
    let k = stopped / 1e-4;
    assert!(
        (k - k.round()).abs() > 1e-3,
        "{stopped} is an internal step's end"
    );
    unsafe {
        assert_eq!(f().fmi3EnterEventMode.as_ref().unwrap()(early.c), OK);
        let (mut a, mut b, mut c, mut d, mut e, mut x) = (true, true, true, true, true, 1.0);
        assert_eq!(
            f().fmi3UpdateDiscreteStates.as_ref().unwrap()(
                early.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut x
            ),
            OK
        );
        assert!(!a && !b && !c && !d && !e);
        assert_eq!(f().fmi3EnterStepMode.as_ref().unwrap()(early.c), OK);
    }
    let (st, ..) = early.step(stopped, t + 1e-3 - stopped);
    assert_eq!(st, OK, "{:?}", early.logs());
    let mut u = [0u32];
    let v = vr("stick_slip_transitions");
    assert_eq!(
        unsafe { f().fmi3GetUInt32.as_ref().unwrap()(early.c, &v, 1, u.as_mut_ptr(), 1) },
        OK
    );
    assert_eq!(u[0], 1);
}
