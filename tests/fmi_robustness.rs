//! The bad-input matrix of the FMU boundary, through the C ABI (the cdylib loaded with
//! libloading, as in tests/fmi_master.rs).
//!
//! Every row is one call with one problem, in one state of the FMI 2.0 Co-Simulation state
//! machine. For each row the test checks
//!
//! 1. the return: the status FMI 2.0 prescribes (or NULL from fmi2Instantiate);
//! 2. the log: exactly one line, "fmi2X: problem", with the returned status, in category
//!    logStatusError (no line when there is nothing to log to: a NULL component, NULL
//!    callbacks or a NULL logger);
//! 3. what is left:
//!    - `Unchanged`: the serialized FMU state (the whole instance as bytes) is the same as
//!      before the call, and the instance carries on from its state (a step then gives the
//!      same outputs as an instance that never saw the bad call);
//!    - `ErrorState`: the instance is in the FMI error state: fmi2DoStep and fmi2SetXXX are
//!      refused as an illegal call sequence, fmi2GetXXX still works, fmi2SetFMUstate of a
//!      state taken before restores it bit for bit and it carries on, and fmi2Reset restarts.
//!
//! The policy the rows check is written in `docs/fmu.md` ("Robustness policy").
//!
//! The whole matrix runs under a time bound, so a hang fails the test instead of blocking CI.

use crate::abi;
use crate::payload::{edit_payload, rechecksum};

use abi::*;
use flexarm::fmi::fmi2::serialize::FORMAT_VERSION;
use flexarm::fmi::model_description::guid;
use fmi_sys::fmi2::*;
use std::collections::BTreeMap;
use std::ffi::{CStr, CString, c_char};
use std::ptr;
use std::sync::{Mutex, OnceLock};
use std::time::Duration;

/// The state a row starts from.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    /// After fmi2Instantiate.
    Instantiated,
    /// After fmi2SetupExperiment and fmi2EnterInitializationMode.
    Init,
    /// Initialized and stepped to [`T`] (stopTime [`STOP`]).
    Stepping,
    /// Stepped, then fmi2Terminate.
    Terminated,
    /// Stepped, then put into the error state by a wrong communication point.
    Error,
}

/// The stop time of the experiment in the stepping phases.
const STOP: f64 = 1e9;
/// The FMU time in the stepping phases.
const T: f64 = 0.03;
const UNKNOWN_VR: u32 = 999_999;

/// What a call returned.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Ret {
    St(fmi2Status),
    /// From fmi2Instantiate: 0 for NULL, 1 for an instance (a payload of the same type as
    /// `St`'s, so that comparisons never read padding).
    Ptr(u32),
}

#[allow(non_upper_case_globals)]
impl Ret {
    const Null: Ret = Ret::Ptr(0);
    const NotNull: Ret = Ret::Ptr(1);
}

/// What the call must leave behind.
#[derive(Clone, Copy, Debug, PartialEq)]
enum After {
    Unchanged,
    ErrorState,
}

/// What the call must log.
#[derive(Clone, Debug)]
enum Log {
    /// Nothing (there is no instance or no logger to log to).
    Nothing,
    /// One line "function: ..." containing every fragment, with the returned status.
    One(Vec<String>),
    /// One line "function: ..." containing every fragment, with status fmi2Warning, although
    /// the call returned fmi2OK (it did its work; something was repaired).
    Warned(Vec<String>),
}

fn one(parts: &[&str]) -> Log {
    Log::One(parts.iter().map(|p| p.to_string()).collect())
}

type Call = Box<dyn Fn(&Inst) -> Ret>;

struct Case {
    function: &'static str,
    problem: String,
    phase: Phase,
    call: Call,
    expect: Ret,
    log: Log,
    after: After,
}

/// An instance prepared in a phase, with a state taken before anything went wrong.
struct Prepared {
    inst: Inst,
    healthy: fmi2FMUstate,
    healthy_phase: Phase,
    healthy_bytes: Vec<u8>,
}

impl Drop for Prepared {
    fn drop(&mut self) {
        let mut s = self.healthy;
        // SAFETY: the state belongs to this live instance and is freed once.
        unsafe { fmu().fmi2FreeFMUstate(self.inst.c, &mut s) };
    }
}

fn prepare(phase: Phase) -> Prepared {
    let inst = instantiate();
    match phase {
        Phase::Instantiated => {}
        Phase::Init => {
            assert_eq!(inst.setup(0.0, Some(STOP)), OK);
            assert_eq!(inst.enter_init(), OK);
        }
        Phase::Stepping | Phase::Terminated | Phase::Error => {
            inst.start(0.0, Some(STOP));
            assert_eq!(inst.set_real(&[vr("hub_torque")], &[0.05]), OK);
            for k in 0..3 {
                assert_eq!(inst.do_step(k as f64 * 0.01, 0.01), OK);
            }
        }
    }
    if phase == Phase::Terminated {
        assert_eq!(inst.terminate(), OK);
    }
    let healthy = inst.get_state();
    let healthy_bytes = inst.serialize(healthy);
    let healthy_phase = if phase == Phase::Error {
        assert_eq!(inst.do_step(0.5, 0.01), ERROR);
        Phase::Stepping
    } else {
        phase
    };
    inst.clear_log();
    Prepared {
        inst,
        healthy,
        healthy_phase,
        healthy_bytes,
    }
}

/// The outputs after one more step from the stepping phase, by an instance that never saw
/// a bad call.
fn reference_outputs() -> &'static Vec<u64> {
    static REF: OnceLock<Vec<u64>> = OnceLock::new();
    REF.get_or_init(|| {
        let p = prepare(Phase::Stepping);
        assert_eq!(p.inst.do_step(T, 0.01), OK);
        p.inst.outputs()
    })
}

/// The instance carries on from `phase`.
fn follow_up(p: &Prepared, phase: Phase, what: &str) {
    let i = &p.inst;
    match phase {
        Phase::Instantiated => {
            i.start(0.0, Some(STOP));
            assert_eq!(i.do_step(0.0, 0.01), OK, "{what}: {:?}", i.logs());
        }
        Phase::Init => {
            assert_eq!(i.exit_init(), OK, "{what}: {:?}", i.logs());
            assert_eq!(i.do_step(0.0, 0.01), OK, "{what}");
        }
        Phase::Stepping => {
            assert_eq!(i.do_step(T, 0.01), OK, "{what}: {:?}", i.logs());
            assert_eq!(
                &i.outputs(),
                reference_outputs(),
                "{what}: continues exactly"
            );
        }
        Phase::Terminated => {
            assert!(i.get_real(&[vr("hub_angle")]).is_ok(), "{what}");
            assert_eq!(i.reset(), OK, "{what}");
            i.start(0.0, None);
            assert_eq!(i.do_step(0.0, 0.01), OK, "{what}");
        }
        Phase::Error => {
            assert_eq!(
                i.do_step(T, 0.01),
                ERROR,
                "{what}: still in the error state"
            );
            assert_eq!(i.set_state(p.healthy), OK, "{what}");
            follow_up(p, Phase::Stepping, what);
        }
    }
}

/// The instance is in the FMI error state, and fmi2SetFMUstate and fmi2Reset recover.
fn check_error_state(p: &Prepared, what: &str) {
    let i = &p.inst;
    assert_eq!(
        i.do_step(T, 0.01),
        ERROR,
        "{what}: doStep in the error state"
    );
    assert_eq!(i.set_real(&[vr("hub_torque")], &[0.0]), ERROR, "{what}");
    let logs = i.logs();
    assert!(
        logs.len() == 2
            && logs[0].message == "fmi2DoStep: Illegal call sequence: not allowed in state Error"
            && logs[1]
                .message
                .starts_with("fmi2SetReal: Illegal call sequence"),
        "{what}: {logs:?}"
    );
    assert!(i.get_real(&[vr("L")]).is_ok(), "{what}: getters work");
    i.clear_log();
    assert_eq!(i.set_state(p.healthy), OK, "{what}: {:?}", i.logs());
    assert_eq!(
        i.state_bytes(),
        p.healthy_bytes,
        "{what}: restored bit for bit"
    );
    follow_up(p, p.healthy_phase, what);
    assert_eq!(i.reset(), OK, "{what}");
    follow_up(p, Phase::Instantiated, what);
}

fn run_case(case: &Case) {
    let what = format!("{} [{:?}]: {}", case.function, case.phase, case.problem);
    let p = prepare(case.phase);
    let before = p.inst.state_bytes();
    p.inst.clear_log();
    let got = (case.call)(&p.inst);
    assert_eq!(got, case.expect, "{what}: {:?}", p.inst.logs());
    let logs = p.inst.logs();
    match &case.log {
        Log::Nothing => assert!(logs.is_empty(), "{what}: logged {logs:?}"),
        Log::One(parts) | Log::Warned(parts) => {
            assert_eq!(logs.len(), 1, "{what}: one line, got {logs:?}");
            let l = &logs[0];
            let status = match (got, &case.log) {
                (_, Log::Warned(_)) => WARNING,
                (Ret::St(s), _) => s,
                _ => ERROR,
            };
            assert_eq!(l.status, status, "{what}: {l:?}");
            let category = if l.status == WARNING {
                "logStatusWarning"
            } else {
                "logStatusError"
            };
            assert_eq!(l.category, category, "{what}");
            assert!(
                l.message.starts_with(&format!("{}: ", case.function)),
                "{what}: {l:?}"
            );
            for part in parts {
                assert!(
                    l.message.contains(part.as_str()),
                    "{what}: {:?} lacks {part:?}",
                    l.message
                );
            }
        }
    }
    p.inst.clear_log();
    match case.after {
        After::Unchanged => {
            assert_eq!(p.inst.state_bytes(), before, "{what}: the state changed");
            follow_up(&p, case.phase, &what);
        }
        After::ErrorState => check_error_state(&p, &what),
    }
}

// ---------------------------------------------------------------------------------------
// Building the rows
// ---------------------------------------------------------------------------------------

/// `fn $name(function, problem, phase, parts, call)` of [`Matrix`]: a row that expects
/// `$status` with one log line naming `parts`, then `$after`.
macro_rules! one_line_rows {
    ($($(#[doc = $doc:literal])* $name:ident: $status:expr, $after:expr;)+) => {$(
        $(#[doc = $doc])*
        fn $name(
            &mut self,
            function: &'static str,
            problem: impl Into<String>,
            phase: Phase,
            parts: &[&str],
            call: impl Fn(&Inst) -> fmi2Status + 'static,
        ) {
            let call = move |i: &Inst| Ret::St(call(i));
            self.add(function, problem, phase, Ret::St($status), one(parts), $after, call);
        }
    )+};
}

struct Matrix(Vec<Case>);

impl Matrix {
    #[allow(clippy::too_many_arguments)]
    fn add(
        &mut self,
        function: &'static str,
        problem: impl Into<String>,
        phase: Phase,
        expect: Ret,
        log: Log,
        after: After,
        call: impl Fn(&Inst) -> Ret + 'static,
    ) {
        self.0.push(Case {
            function,
            problem: problem.into(),
            phase,
            call: Box::new(call),
            expect,
            log,
            after,
        });
    }

    one_line_rows! {
        /// fmi2Error, one line with `parts`, the error state.
        error: ERROR, After::ErrorState;
        /// fmi2Discard, one line with `parts`, nothing changed.
        discard: DISCARD, After::Unchanged;
    }

    /// An illegal call sequence in `phase`.
    fn illegal(
        &mut self,
        function: &'static str,
        phase: Phase,
        call: impl Fn(&Inst) -> fmi2Status + 'static,
    ) {
        self.error(
            function,
            format!("called in state {phase:?}"),
            phase,
            &["Illegal call sequence"],
            call,
        );
    }

    /// A NULL component: fmi2Error, nothing logged, the (other) live instance unchanged.
    fn null_component(&mut self, function: &'static str, call: impl Fn() -> fmi2Status + 'static) {
        self.add(
            function,
            "NULL component",
            Phase::Stepping,
            Ret::St(ERROR),
            Log::Nothing,
            After::Unchanged,
            move |_| Ret::St(call()),
        );
    }
}

const NUL: fmi2Component = ptr::null_mut();

fn st(s: fmi2Status) -> Ret {
    Ret::St(s)
}

/// A readable object that is not an FMU state (or instance) of this FMU.
fn foreign() -> *mut std::ffi::c_void {
    static FAKE: Mutex<[u64; 8]> = Mutex::new([0x0bad_f00d; 8]);
    FAKE.lock().unwrap().as_mut_ptr().cast()
}

/// Payloads that are well formed but not a state this FMU could have written, each with the
/// fragments its refusal must name: (problem, edit of the snapshot, fragments). In the
/// stepping phase's state (15 elements, 0.03 s of steps of 0.01 s, hub_torque 0.05 N m).
#[allow(clippy::type_complexity)]
fn forged_payloads() -> Vec<(
    &'static str,
    fn(&mut serde_json::Value),
    &'static [&'static str],
)> {
    vec![
        (
            "an FMU time far from the simulator's",
            |s| s["time"] = 1e300.into(),
            &["time = 1e300 does not match", "simulator's time"],
        ),
        (
            "an FMU time off the simulator's by 1e-6 s",
            |s| s["time"] = (T + 1e-6).into(),
            &["does not match startTime + the simulator's time"],
        ),
        (
            "a negative simulator time",
            |s| s["sim_state"]["time"] = (-1.0).into(),
            &["time = -1.0 is negative"],
        ),
        (
            "a parameter deleted",
            |s| {
                s["params"].as_object_mut().unwrap().remove("E");
            },
            &["parameter E is missing"],
        ),
        (
            "an unknown parameter",
            |s| s["params"]["Q"] = 1.0.into(),
            &["unknown parameter Q"],
        ),
        (
            "an input deleted",
            |s| {
                s["inputs"].as_object_mut().unwrap().remove("hub_torque");
            },
            &["input hub_torque is missing"],
        ),
        (
            "a Boolean input of 0.5",
            |s| s["inputs"]["impact_trigger"] = 0.5.into(),
            &["input impact_trigger = 0.5 must be 0 or 1"],
        ),
        (
            "the stop time deleted",
            |s| {
                s["experiment"].as_object_mut().unwrap().remove("stop_time");
            },
            &["missing field `stop_time`"],
        ),
        (
            "a stop time before the start time",
            |s| s["experiment"]["stop_time"] = (-1.0).into(),
            &["experiment: stopTime = -1 must be finite and >= startTime"],
        ),
        (
            "a negative tolerance",
            |s| s["experiment"]["tolerance"] = (-1e-6).into(),
            &["experiment: tolerance"],
        ),
        (
            "the simulator state deleted",
            |s| {
                s.as_object_mut().unwrap().remove("sim_state");
            },
            &["missing field `sim_state`"],
        ),
        (
            "the hub speed deleted",
            |s| {
                s["sim_state"].as_object_mut().unwrap().remove("theta_dot");
            },
            &["missing field `theta_dot`"],
        ),
        (
            "a slip direction of 0.5",
            |s| s["sim_state"]["slip_dir"] = 0.5.into(),
            &["slip_dir = 0.5 must be +1 or -1"],
        ),
        (
            "a stuck hub that moves",
            |s| {
                s["sim_state"]["stuck"] = true.into();
                s["sim_state"]["transitions"] = serde_json::json!([]);
            },
            &["the hub is stuck but moves"],
        ),
        (
            "stuck against the last transition",
            |s| {
                let t = s["sim_state"]["time"].clone();
                s["sim_state"]["transitions"] = serde_json::json!([{"time": t, "kind": "Stick",
                    "value": 0.0, "hub_speed": 0.0, "drive_torque": 0.0, "friction_torque": 0.0,
                    "energy": 0.0}]);
            },
            &["contradict the last transition"],
        ),
        (
            "a transition after the simulator's time",
            |s| {
                s["sim_state"]["transitions"] = serde_json::json!([{"time": 1.0,
                    "kind": "SlipNegative", "value": 0.0, "hub_speed": 0.0, "drive_torque": 0.0,
                    "friction_torque": 0.0, "energy": 0.0}]);
            },
            &["transitions[0] at t = 1.0 is out of time order"],
        ),
        (
            "impact energy that is not the impacts' sum",
            |s| s["sim_state"]["impact_energy"] = 0.5.into(),
            &["impact_energy = 0.5 is not the sum 0"],
        ),
    ]
}

fn deserialize_status(i: &Inst, bytes: &[u8]) -> fmi2Status {
    match i.deserialize(bytes) {
        Ok(s) => {
            i.free_state(s);
            OK
        }
        Err(e) => e,
    }
}

fn instantiate_raw(
    sink: &Sink,
    name: *const c_char,
    ty: fmi2Type,
    guid: *const c_char,
    with_logger: bool,
) -> Ret {
    let mut cb = callbacks(sink);
    if !with_logger {
        cb.logger = None;
    }
    // SAFETY: NULL or NUL-terminated strings; valid callbacks.
    let c = unsafe { fmu().fmi2Instantiate(name, ty, guid, ptr::null(), &cb, 0, fmi2False as i32) };
    if c.is_null() {
        Ret::Null
    } else {
        // SAFETY: freshly made.
        unsafe { fmu().fmi2FreeInstance(c) };
        Ret::NotNull
    }
}

fn guid_c() -> CString {
    CString::new(guid()).unwrap()
}

#[allow(clippy::too_many_lines)]
fn matrix() -> Matrix {
    use Phase::*;
    let mut m = Matrix(Vec::new());
    let (l, elements, modes) = (vr("L"), vr("elements"), vr("impact_modes"));
    let (torque, trigger, sphere) = (
        vr("hub_torque"),
        vr("impact_trigger"),
        vr("impact_sphere_velocity"),
    );
    let (angle, stuck, transitions) = (vr("hub_angle"), vr("stuck"), vr("stick_slip_transitions"));
    let restitution = vr("restitution");
    let beam_file = vr("beam_file");

    // --- functions without an instance -------------------------------------------------
    m.add(
        "fmi2GetTypesPlatform",
        "returns \"default\"",
        Stepping,
        st(OK),
        Log::Nothing,
        After::Unchanged,
        |_| {
            let p = unsafe { CStr::from_ptr(fmu().fmi2GetTypesPlatform()) };
            st(if p == c"default" { OK } else { ERROR })
        },
    );
    m.add(
        "fmi2GetVersion",
        "returns \"2.0\"",
        Stepping,
        st(OK),
        Log::Nothing,
        After::Unchanged,
        |_| {
            let v = unsafe { CStr::from_ptr(fmu().fmi2GetVersion()) };
            st(if v == c"2.0" { OK } else { ERROR })
        },
    );

    // --- fmi2Instantiate ---------------------------------------------------------------
    type Inst9 = (
        &'static str,
        &'static [&'static str],
        Option<&'static CStr>,
        fmi2Type,
        Option<&'static str>,
        bool,
    );
    let rows: [Inst9; 9] = [
        (
            "NULL instanceName",
            &["instanceName is NULL or empty"],
            None,
            fmi2Type_fmi2CoSimulation,
            Some(""),
            true,
        ),
        (
            "empty instanceName",
            &["instanceName is NULL or empty"],
            Some(c""),
            fmi2Type_fmi2CoSimulation,
            Some(""),
            true,
        ),
        (
            "ModelExchange fmuType",
            &["fmuType is fmi2ModelExchange", "Co-Simulation FMU only"],
            Some(c"x"),
            fmi2Type_fmi2ModelExchange,
            Some(""),
            true,
        ),
        (
            "unknown fmuType 7",
            &["fmuType = 7 is unknown"],
            Some(c"x"),
            7,
            Some(""),
            true,
        ),
        (
            "NULL GUID",
            &["fmuGUID is NULL"],
            Some(c"x"),
            fmi2Type_fmi2CoSimulation,
            None,
            true,
        ),
        (
            "empty GUID",
            &["fmuGUID is empty"],
            Some(c"x"),
            fmi2Type_fmi2CoSimulation,
            Some("empty"),
            true,
        ),
        (
            "wrong GUID",
            &["GUID {00000000-0000-0000-0000-000000000000} does not match"],
            Some(c"x"),
            fmi2Type_fmi2CoSimulation,
            Some("{00000000-0000-0000-0000-000000000000}"),
            true,
        ),
        (
            "NULL logger",
            &[],
            Some(c"x"),
            fmi2Type_fmi2CoSimulation,
            Some(""),
            false,
        ),
        (
            "NULL callbacks",
            &[],
            Some(c"x"),
            fmi2Type_fmi2CoSimulation,
            Some(""),
            true,
        ),
    ];
    for (problem, parts, name, ty, g, with_logger) in rows {
        let log = if parts.is_empty() {
            Log::Nothing
        } else {
            one(parts)
        };
        let null_callbacks = problem == "NULL callbacks";
        m.add(
            "fmi2Instantiate",
            problem,
            Stepping,
            Ret::Null,
            log,
            After::Unchanged,
            move |i| {
                let guid = match g {
                    None => None,
                    Some("") => Some(guid_c()),
                    Some("empty") => Some(CString::default()),
                    Some(other) => Some(CString::new(other).unwrap()),
                };
                let gp = guid.as_ref().map_or(ptr::null(), |g| g.as_ptr());
                let np = name.map_or(ptr::null(), CStr::as_ptr);
                if null_callbacks {
                    // SAFETY: valid strings, NULL callbacks.
                    let c = unsafe {
                        fmu().fmi2Instantiate(np, ty, gp, ptr::null(), ptr::null(), 0, 0)
                    };
                    return if c.is_null() { Ret::Null } else { Ret::NotNull };
                }
                instantiate_raw(&i.log, np, ty, gp, with_logger)
            },
        );
    }
    m.add(
        "fmi2Instantiate",
        "NULL fmuResourceLocation and memory callbacks are fine (positive control)",
        Stepping,
        Ret::NotNull,
        Log::Nothing,
        After::Unchanged,
        |i| {
            let g = guid_c();
            instantiate_raw(
                &i.log,
                c"x".as_ptr(),
                fmi2Type_fmi2CoSimulation,
                g.as_ptr(),
                true,
            )
        },
    );

    // --- fmi2FreeInstance --------------------------------------------------------------
    m.add(
        "fmi2FreeInstance",
        "NULL component is ignored",
        Stepping,
        st(OK),
        Log::Nothing,
        After::Unchanged,
        |_| {
            unsafe { fmu().fmi2FreeInstance(NUL) };
            st(OK)
        },
    );
    m.add(
        "fmi2FreeInstance",
        "a foreign pointer is ignored",
        Stepping,
        st(OK),
        Log::Nothing,
        After::Unchanged,
        |_| {
            unsafe { fmu().fmi2FreeInstance(foreign()) };
            st(OK)
        },
    );

    // --- NULL component for every function that takes one ------------------------------
    let vrs = [angle];
    m.null_component("fmi2SetDebugLogging", || unsafe {
        fmu().fmi2SetDebugLogging(NUL, 1, 0, ptr::null())
    });
    m.null_component("fmi2SetupExperiment", || unsafe {
        fmu().fmi2SetupExperiment(NUL, 0, 0.0, 0.0, 0, 0.0)
    });
    m.null_component("fmi2EnterInitializationMode", || unsafe {
        fmu().fmi2EnterInitializationMode(NUL)
    });
    m.null_component("fmi2ExitInitializationMode", || unsafe {
        fmu().fmi2ExitInitializationMode(NUL)
    });
    m.null_component("fmi2Terminate", || unsafe { fmu().fmi2Terminate(NUL) });
    m.null_component("fmi2Reset", || unsafe { fmu().fmi2Reset(NUL) });
    m.null_component("fmi2GetReal", move || {
        let mut x = [0.0];
        unsafe { fmu().fmi2GetReal(NUL, vrs.as_ptr(), 1, x.as_mut_ptr()) }
    });
    m.null_component("fmi2GetInteger", move || {
        let mut x = [0];
        unsafe { fmu().fmi2GetInteger(NUL, vrs.as_ptr(), 1, x.as_mut_ptr()) }
    });
    m.null_component("fmi2GetBoolean", move || {
        let mut x = [0];
        unsafe { fmu().fmi2GetBoolean(NUL, vrs.as_ptr(), 1, x.as_mut_ptr()) }
    });
    m.null_component("fmi2GetString", move || {
        let mut x = [ptr::null()];
        unsafe { fmu().fmi2GetString(NUL, vrs.as_ptr(), 1, x.as_mut_ptr()) }
    });
    m.null_component("fmi2SetReal", move || unsafe {
        fmu().fmi2SetReal(NUL, [torque].as_ptr(), 1, [0.0].as_ptr())
    });
    m.null_component("fmi2SetInteger", move || unsafe {
        fmu().fmi2SetInteger(NUL, [elements].as_ptr(), 1, [3].as_ptr())
    });
    m.null_component("fmi2SetBoolean", move || unsafe {
        fmu().fmi2SetBoolean(NUL, [trigger].as_ptr(), 1, [1].as_ptr())
    });
    m.null_component("fmi2SetString", move || unsafe {
        fmu().fmi2SetString(NUL, vrs.as_ptr(), 1, [c"x".as_ptr()].as_ptr())
    });
    m.null_component("fmi2GetFMUstate", || {
        let mut s = ptr::null_mut();
        unsafe { fmu().fmi2GetFMUstate(NUL, &mut s) }
    });
    m.null_component("fmi2SetFMUstate", || unsafe {
        fmu().fmi2SetFMUstate(NUL, foreign())
    });
    m.null_component("fmi2FreeFMUstate", || {
        let mut s = foreign();
        unsafe { fmu().fmi2FreeFMUstate(NUL, &mut s) }
    });
    m.null_component("fmi2SerializedFMUstateSize", || {
        let mut n = 0;
        unsafe { fmu().fmi2SerializedFMUstateSize(NUL, foreign(), &mut n) }
    });
    m.null_component("fmi2SerializeFMUstate", || {
        let mut b = [0 as c_char; 64];
        unsafe { fmu().fmi2SerializeFMUstate(NUL, foreign(), b.as_mut_ptr(), 64) }
    });
    m.null_component("fmi2DeSerializeFMUstate", || {
        let b = [0 as c_char; 64];
        let mut s = ptr::null_mut();
        unsafe { fmu().fmi2DeSerializeFMUstate(NUL, b.as_ptr(), 64, &mut s) }
    });
    m.null_component("fmi2GetDirectionalDerivative", move || {
        let mut out = [0.0];
        unsafe {
            fmu().fmi2GetDirectionalDerivative(
                NUL,
                vrs.as_ptr(),
                1,
                [torque].as_ptr(),
                1,
                [1.0].as_ptr(),
                out.as_mut_ptr(),
            )
        }
    });
    m.null_component("fmi2SetRealInputDerivatives", move || unsafe {
        fmu().fmi2SetRealInputDerivatives(NUL, [torque].as_ptr(), 1, [1].as_ptr(), [1.0].as_ptr())
    });
    m.null_component("fmi2GetRealOutputDerivatives", move || {
        let mut out = [0.0];
        unsafe {
            fmu().fmi2GetRealOutputDerivatives(NUL, vrs.as_ptr(), 1, [1].as_ptr(), out.as_mut_ptr())
        }
    });
    m.null_component("fmi2DoStep", || unsafe {
        fmu().fmi2DoStep(NUL, T, 0.01, 1)
    });
    m.null_component("fmi2CancelStep", || unsafe { fmu().fmi2CancelStep(NUL) });
    m.null_component("fmi2GetStatus", || {
        let mut s = OK;
        unsafe { fmu().fmi2GetStatus(NUL, fmi2StatusKind_fmi2DoStepStatus, &mut s) }
    });
    m.null_component("fmi2GetRealStatus", || {
        let mut x = 0.0;
        unsafe { fmu().fmi2GetRealStatus(NUL, fmi2StatusKind_fmi2LastSuccessfulTime, &mut x) }
    });
    m.null_component("fmi2GetIntegerStatus", || {
        let mut x = 0;
        unsafe { fmu().fmi2GetIntegerStatus(NUL, fmi2StatusKind_fmi2DoStepStatus, &mut x) }
    });
    m.null_component("fmi2GetBooleanStatus", || {
        let mut x = 0;
        unsafe { fmu().fmi2GetBooleanStatus(NUL, fmi2StatusKind_fmi2Terminated, &mut x) }
    });
    m.null_component("fmi2GetStringStatus", || {
        let mut x = ptr::null();
        unsafe { fmu().fmi2GetStringStatus(NUL, fmi2StatusKind_fmi2PendingStatus, &mut x) }
    });
    // a foreign pointer is treated like NULL (its tag does not match)
    m.null_component("fmi2DoStep", || unsafe {
        fmu().fmi2DoStep(foreign(), T, 0.01, 1)
    });

    // --- fmi2SetDebugLogging -----------------------------------------------------------
    m.error(
        "fmi2SetDebugLogging",
        "categories NULL with nCategories = 2",
        Stepping,
        &["categories is NULL but 2 elements"],
        |i| unsafe { fmu().fmi2SetDebugLogging(i.c, 1, 2, ptr::null()) },
    );
    m.error(
        "fmi2SetDebugLogging",
        "a NULL category name",
        Stepping,
        &["a category name is NULL"],
        |i| unsafe {
            fmu().fmi2SetDebugLogging(i.c, 1, 2, [c"logEvents".as_ptr(), ptr::null()].as_ptr())
        },
    );
    m.add(
        "fmi2SetDebugLogging",
        "an unknown category is ignored with a warning",
        Stepping,
        st(WARNING),
        one(&["unknown log category 'logNothing' ignored"]),
        After::Unchanged,
        |i| st(unsafe { fmu().fmi2SetDebugLogging(i.c, 1, 1, [c"logNothing".as_ptr()].as_ptr()) }),
    );
    m.add(
        "fmi2SetDebugLogging",
        "allowed in the error state",
        Error,
        st(OK),
        Log::Nothing,
        After::Unchanged,
        |i| st(unsafe { fmu().fmi2SetDebugLogging(i.c, 1, 1, [c"logEvents".as_ptr()].as_ptr()) }),
    );

    // --- fmi2SetupExperiment -----------------------------------------------------------
    let setup = |tol_def: bool, tol: f64, start: f64, stop_def: bool, stop: f64| {
        move |i: &Inst| unsafe {
            fmu().fmi2SetupExperiment(
                i.c,
                i32::from(tol_def),
                tol,
                start,
                i32::from(stop_def),
                stop,
            )
        }
    };
    m.error(
        "fmi2SetupExperiment",
        "startTime NaN",
        Instantiated,
        &["startTime = NaN must be finite"],
        setup(false, 0.0, f64::NAN, false, 0.0),
    );
    m.error(
        "fmi2SetupExperiment",
        "startTime +Inf",
        Instantiated,
        &["startTime = inf must be finite"],
        setup(false, 0.0, f64::INFINITY, false, 0.0),
    );
    m.error(
        "fmi2SetupExperiment",
        "startTime -Inf",
        Instantiated,
        &["startTime = -inf must be finite"],
        setup(false, 0.0, f64::NEG_INFINITY, false, 0.0),
    );
    m.error(
        "fmi2SetupExperiment",
        "tolerance NaN",
        Instantiated,
        &["tolerance = NaN"],
        setup(true, f64::NAN, 0.0, false, 0.0),
    );
    m.error(
        "fmi2SetupExperiment",
        "tolerance < 0",
        Instantiated,
        &["tolerance = -1"],
        setup(true, -1.0, 0.0, false, 0.0),
    );
    m.error(
        "fmi2SetupExperiment",
        "stopTime < startTime",
        Instantiated,
        &["stopTime = 1 must be finite and >= startTime = 2"],
        setup(false, 0.0, 2.0, true, 1.0),
    );
    m.error(
        "fmi2SetupExperiment",
        "stopTime NaN",
        Instantiated,
        &["stopTime = NaN"],
        setup(false, 0.0, 0.0, true, f64::NAN),
    );
    m.error(
        "fmi2SetupExperiment",
        "stopTime +Inf",
        Instantiated,
        &["stopTime = inf"],
        setup(false, 0.0, 0.0, true, f64::INFINITY),
    );
    m.add(
        "fmi2SetupExperiment",
        "tolerance NaN but toleranceDefined = false is ignored",
        Instantiated,
        st(OK),
        Log::Nothing,
        After::Unchanged,
        move |i| st(setup(false, f64::NAN, 0.0, false, f64::NAN)(i)),
    );
    m.illegal(
        "fmi2SetupExperiment",
        Init,
        setup(false, 0.0, 0.0, false, 0.0),
    );
    m.illegal(
        "fmi2SetupExperiment",
        Stepping,
        setup(false, 0.0, 0.0, false, 0.0),
    );

    // --- fmi2EnterInitializationMode / fmi2ExitInitializationMode / fmi2Terminate ------
    m.illegal("fmi2EnterInitializationMode", Init, |i| i.enter_init());
    m.illegal("fmi2EnterInitializationMode", Stepping, |i| i.enter_init());
    m.illegal("fmi2EnterInitializationMode", Terminated, |i| {
        i.enter_init()
    });
    m.illegal("fmi2ExitInitializationMode", Instantiated, |i| {
        i.exit_init()
    });
    m.illegal("fmi2ExitInitializationMode", Stepping, |i| i.exit_init());
    m.illegal("fmi2ExitInitializationMode", Error, |i| i.exit_init());
    let (gamma, beta) = (vr("newmark_gamma"), vr("newmark_beta"));
    m.error(
        "fmi2ExitInitializationMode",
        "unstable Newmark constants gamma = 0.6, beta = 0.25",
        Init,
        &[
            "parameter newmark_beta = 0.25 is invalid",
            "unconditional stability",
        ],
        move |i| {
            assert_eq!(i.set_real(&[gamma, beta], &[0.6, 0.25]), OK);
            i.exit_init()
        },
    );
    m.error(
        "fmi2ExitInitializationMode",
        "gamma = 0.4 < 1/2",
        Init,
        &["parameter newmark_gamma = 0.4"],
        move |i| {
            assert_eq!(i.set_real(&[gamma], &[0.4]), OK);
            i.exit_init()
        },
    );
    m.error(
        "fmi2ExitInitializationMode",
        "impact_modes = 31 > 2 * elements = 30",
        Init,
        &["parameter impact_modes = 31", "<= 2 * elements = 30"],
        move |i| {
            assert_eq!(i.set_int(&[modes], &[31]), OK);
            i.exit_init()
        },
    );
    m.error(
        "fmi2ExitInitializationMode",
        "elements = 1 with the default impact_modes = 3",
        Init,
        &["parameter impact_modes = 3", "<= 2 * elements = 2"],
        move |i| {
            assert_eq!(i.set_int(&[elements], &[1]), OK);
            i.exit_init()
        },
    );
    m.illegal("fmi2Terminate", Instantiated, |i| i.terminate());
    m.illegal("fmi2Terminate", Init, |i| i.terminate());
    m.illegal("fmi2Terminate", Terminated, |i| i.terminate());
    m.illegal("fmi2Terminate", Error, |i| i.terminate());

    // --- fmi2Reset: allowed everywhere, recovers from the error state ------------------
    m.add(
        "fmi2Reset",
        "resets from the error state",
        Error,
        st(OK),
        Log::Nothing,
        After::ErrorState,
        |i| {
            let s = i.reset();
            // back in the error state for the common checks, by an illegal call
            assert_eq!(i.do_step(0.0, 0.01), ERROR);
            i.clear_log();
            st(s)
        },
    );

    // --- getters -----------------------------------------------------------------------
    macro_rules! getter_rows {
        ($f:ident, $name:literal, $t:ty, $zero:expr, $good:expr, $wrong:expr, $wrong_text:literal) => {{
            let good: u32 = $good;
            let wrong: u32 = $wrong;
            m.error(
                $name,
                "vr NULL with nvr = 1",
                Stepping,
                &["vr is NULL but 1 elements were announced"],
                |i| {
                    let mut x: [$t; 1] = [$zero];
                    unsafe { fmu().$f(i.c, ptr::null(), 1, x.as_mut_ptr()) }
                },
            );
            m.error(
                $name,
                "value NULL with nvr = 1",
                Stepping,
                &["value is NULL but 1 elements were announced"],
                move |i| unsafe { fmu().$f(i.c, [good].as_ptr(), 1, ptr::null_mut()) },
            );
            m.error(
                $name,
                "unknown value reference",
                Stepping,
                &["unknown value reference 999999"],
                move |i| {
                    let mut x: [$t; 2] = [$zero; 2];
                    unsafe { fmu().$f(i.c, [good, UNKNOWN_VR].as_ptr(), 2, x.as_mut_ptr()) }
                },
            );
            m.error(
                $name,
                "value reference of another type",
                Stepping,
                &[$wrong_text],
                move |i| {
                    let mut x: [$t; 1] = [$zero];
                    unsafe { fmu().$f(i.c, [wrong].as_ptr(), 1, x.as_mut_ptr()) }
                },
            );
            m.illegal($name, Instantiated, move |i| {
                let mut x: [$t; 1] = [$zero];
                unsafe { fmu().$f(i.c, [good].as_ptr(), 1, x.as_mut_ptr()) }
            });
            m.add(
                $name,
                "allowed in the error state",
                Error,
                st(OK),
                Log::Nothing,
                After::Unchanged,
                move |i| {
                    let mut x: [$t; 1] = [$zero];
                    st(unsafe { fmu().$f(i.c, [good].as_ptr(), 1, x.as_mut_ptr()) })
                },
            );
            m.add(
                $name,
                "nvr = 0 with NULL arrays is fine",
                Stepping,
                st(OK),
                Log::Nothing,
                After::Unchanged,
                |i| st(unsafe { fmu().$f(i.c, ptr::null(), 0, ptr::null_mut()) }),
            );
        }};
    }
    getter_rows!(
        fmi2GetReal,
        "fmi2GetReal",
        f64,
        0.0,
        angle,
        elements,
        "(elements) is a Integer variable, not Real"
    );
    getter_rows!(
        fmi2GetInteger,
        "fmi2GetInteger",
        i32,
        0,
        transitions,
        l,
        "(L) is a Real variable, not Integer"
    );
    getter_rows!(
        fmi2GetBoolean,
        "fmi2GetBoolean",
        i32,
        0,
        stuck,
        angle,
        "(hub_angle) is a Real variable, not Boolean"
    );
    m.error(
        "fmi2GetString",
        "vr NULL with nvr = 1",
        Stepping,
        &["vr is NULL"],
        |i| {
            let mut x = [ptr::null()];
            unsafe { fmu().fmi2GetString(i.c, ptr::null(), 1, x.as_mut_ptr()) }
        },
    );
    m.error(
        "fmi2GetString",
        "value NULL with nvr = 1",
        Stepping,
        &["value is NULL"],
        move |i| unsafe { fmu().fmi2GetString(i.c, [angle].as_ptr(), 1, ptr::null_mut()) },
    );
    m.error(
        "fmi2GetString",
        "a Real value reference",
        Stepping,
        &["(hub_angle) is a Real variable, not String"],
        move |i| {
            let mut x = [ptr::null()];
            unsafe { fmu().fmi2GetString(i.c, [angle].as_ptr(), 1, x.as_mut_ptr()) }
        },
    );
    m.error(
        "fmi2GetString",
        "unknown value reference",
        Stepping,
        &["unknown value reference 999999"],
        |i| {
            let mut x = [ptr::null()];
            unsafe { fmu().fmi2GetString(i.c, [UNKNOWN_VR].as_ptr(), 1, x.as_mut_ptr()) }
        },
    );
    m.illegal("fmi2GetString", Instantiated, |i| unsafe {
        fmu().fmi2GetString(i.c, ptr::null(), 0, ptr::null_mut())
    });

    // --- fmi2SetReal -------------------------------------------------------------------
    let set_real = |vrs: Vec<u32>, vals: Vec<f64>| move |i: &Inst| i.set_real(&vrs, &vals);
    m.error(
        "fmi2SetReal",
        "vr NULL with nvr = 1",
        Instantiated,
        &["vr is NULL but 1 elements"],
        |i| unsafe { fmu().fmi2SetReal(i.c, ptr::null(), 1, [1.0].as_ptr()) },
    );
    m.error(
        "fmi2SetReal",
        "value NULL with nvr = 2",
        Instantiated,
        &["value is NULL but 2 elements"],
        move |i| unsafe { fmu().fmi2SetReal(i.c, [l, l].as_ptr(), 2, ptr::null()) },
    );
    m.error(
        "fmi2SetReal",
        "unknown value reference",
        Instantiated,
        &["unknown value reference 999999"],
        set_real(vec![UNKNOWN_VR], vec![1.0]),
    );
    m.error(
        "fmi2SetReal",
        "a valid value, then an unknown value reference",
        Instantiated,
        &["unknown value reference 999999"],
        set_real(vec![l, UNKNOWN_VR], vec![0.5, 1.0]),
    );
    m.error(
        "fmi2SetReal",
        "an Integer parameter",
        Instantiated,
        &["(elements) is a Integer variable, not Real"],
        set_real(vec![elements], vec![8.0]),
    );
    m.error(
        "fmi2SetReal",
        "a Boolean input",
        Stepping,
        &["(impact_trigger) is a Boolean variable, not Real"],
        set_real(vec![trigger], vec![1.0]),
    );
    m.error(
        "fmi2SetReal",
        "an output",
        Stepping,
        &["(hub_angle) is an output and cannot be set"],
        set_real(vec![angle], vec![1.0]),
    );
    m.error(
        "fmi2SetReal",
        "a calculated parameter",
        Init,
        &["(restitution) is a calculated parameter and cannot be set"],
        set_real(vec![restitution], vec![0.5]),
    );
    m.error(
        "fmi2SetReal",
        "a fixed parameter in step mode",
        Stepping,
        &["parameter L has variability \"fixed\""],
        set_real(vec![l], vec![0.5]),
    );
    m.error(
        "fmi2SetReal",
        "a fixed parameter in step mode, even a valid value in a batch",
        Stepping,
        &["parameter viscous_friction has variability \"fixed\""],
        set_real(
            vec![vr("static_friction_pos"), vr("viscous_friction")],
            vec![0.03, 0.1],
        ),
    );
    for (name, bad, text) in [
        (
            "L",
            f64::NAN,
            "parameter L = NaN is invalid: allowed [0.01, 20]",
        ),
        ("L", f64::INFINITY, "parameter L = inf is invalid"),
        ("L", f64::NEG_INFINITY, "parameter L = -inf is invalid"),
        ("L", -1.0, "parameter L = -1 is invalid"),
        ("L", 0.0, "parameter L = 0 is invalid"),
        ("beam_mass", -0.2, "parameter beam_mass = -0.2 is invalid"),
        ("tip_mass", -1.0, "parameter tip_mass = -1 is invalid"),
        ("sphere_mass", 0.0, "parameter sphere_mass = 0 is invalid"),
        (
            "zeta1",
            1.0,
            "parameter zeta1 = 1 is invalid: allowed [0, 0.5]",
        ),
        (
            "restitution_override",
            1.5,
            "parameter restitution_override = 1.5 is invalid: allowed [0, 1]",
        ),
        (
            "restitution_override",
            -0.1,
            "parameter restitution_override = -0.1",
        ),
        (
            "internal_step",
            0.0,
            "parameter internal_step = 0 is invalid",
        ),
        (
            "internal_step",
            -1e-4,
            "parameter internal_step = -0.0001 is invalid",
        ),
        ("internal_step", f64::NAN, "parameter internal_step = NaN"),
        (
            "impact_velocity",
            f64::INFINITY,
            "parameter impact_velocity = inf",
        ),
        ("newmark_beta", f64::NAN, "parameter newmark_beta = NaN"),
    ] {
        let leaked = [text, "nothing was set"];
        m.discard(
            "fmi2SetReal",
            format!("{name} = {bad}"),
            Instantiated,
            &leaked,
            set_real(vec![vr(name)], vec![bad]),
        );
    }
    m.discard(
        "fmi2SetReal",
        "a batch with one bad value sets nothing",
        Init,
        &["parameter zeta1 = 1.5"],
        set_real(vec![vr("E"), vr("zeta1")], vec![7e10, 1.5]),
    );
    m.discard(
        "fmi2SetReal",
        "hub_torque NaN",
        Stepping,
        &["input hub_torque = NaN must be finite"],
        set_real(vec![torque], vec![f64::NAN]),
    );
    m.discard(
        "fmi2SetReal",
        "hub_torque +Inf",
        Stepping,
        &["input hub_torque = inf must be finite"],
        set_real(vec![torque], vec![f64::INFINITY]),
    );
    m.discard(
        "fmi2SetReal",
        "impact_sphere_velocity -Inf",
        Stepping,
        &["input impact_sphere_velocity = -inf"],
        set_real(vec![sphere], vec![f64::NEG_INFINITY]),
    );
    m.discard(
        "fmi2SetReal",
        "tunable static_friction_pos < 0 in step mode",
        Stepping,
        &["parameter static_friction_pos = -0.1"],
        set_real(vec![vr("static_friction_pos")], vec![-0.1]),
    );
    m.discard(
        "fmi2SetReal",
        "tunable static_friction_neg > 0 in step mode",
        Stepping,
        &["parameter static_friction_neg = 0.1"],
        set_real(vec![vr("static_friction_neg")], vec![0.1]),
    );
    m.discard(
        "fmi2SetReal",
        "a tunable batch with one bad value sets nothing",
        Stepping,
        &["parameter stick_hub_speed = NaN"],
        set_real(
            vec![vr("static_friction_pos"), vr("stick_hub_speed")],
            vec![0.03, f64::NAN],
        ),
    );
    m.illegal("fmi2SetReal", Terminated, set_real(vec![torque], vec![0.0]));
    m.illegal("fmi2SetReal", Error, set_real(vec![torque], vec![0.0]));

    // --- fmi2SetInteger ----------------------------------------------------------------
    let set_int = |vrs: Vec<u32>, vals: Vec<i32>| move |i: &Inst| i.set_int(&vrs, &vals);
    m.error(
        "fmi2SetInteger",
        "vr NULL with nvr = 1",
        Instantiated,
        &["vr is NULL"],
        |i| unsafe { fmu().fmi2SetInteger(i.c, ptr::null(), 1, [1].as_ptr()) },
    );
    m.error(
        "fmi2SetInteger",
        "value NULL with nvr = 1",
        Instantiated,
        &["value is NULL"],
        move |i| unsafe { fmu().fmi2SetInteger(i.c, [elements].as_ptr(), 1, ptr::null()) },
    );
    m.error(
        "fmi2SetInteger",
        "unknown value reference",
        Instantiated,
        &["unknown value reference 999999"],
        set_int(vec![UNKNOWN_VR], vec![1]),
    );
    m.error(
        "fmi2SetInteger",
        "a Real parameter",
        Instantiated,
        &["(L) is a Real variable, not Integer"],
        set_int(vec![l], vec![1]),
    );
    m.error(
        "fmi2SetInteger",
        "an Integer output",
        Stepping,
        &["(stick_slip_transitions) is an output"],
        set_int(vec![transitions], vec![1]),
    );
    m.error(
        "fmi2SetInteger",
        "a fixed parameter in step mode",
        Stepping,
        &["parameter elements has variability \"fixed\""],
        set_int(vec![elements], vec![8]),
    );
    for (name, bad, text) in [
        (
            "elements",
            0,
            "parameter elements = 0 is invalid: allowed an integer in [1, 2000]",
        ),
        ("elements", -3, "parameter elements = -3 is invalid"),
        ("elements", 2001, "parameter elements = 2001 is invalid"),
        (
            "elements",
            i32::MIN,
            "parameter elements = -2147483648 is invalid",
        ),
        ("impact_modes", 0, "parameter impact_modes = 0 is invalid"),
        (
            "impact_modes",
            4001,
            "parameter impact_modes = 4001 is invalid",
        ),
    ] {
        let leaked = [text];
        m.discard(
            "fmi2SetInteger",
            format!("{name} = {bad}"),
            Instantiated,
            &leaked,
            set_int(vec![vr(name)], vec![bad]),
        );
    }
    m.illegal(
        "fmi2SetInteger",
        Terminated,
        set_int(vec![elements], vec![8]),
    );

    // --- fmi2SetBoolean ----------------------------------------------------------------
    m.error(
        "fmi2SetBoolean",
        "vr NULL with nvr = 1",
        Stepping,
        &["vr is NULL"],
        |i| unsafe { fmu().fmi2SetBoolean(i.c, ptr::null(), 1, [1].as_ptr()) },
    );
    m.error(
        "fmi2SetBoolean",
        "value NULL with nvr = 1",
        Stepping,
        &["value is NULL"],
        move |i| unsafe { fmu().fmi2SetBoolean(i.c, [trigger].as_ptr(), 1, ptr::null()) },
    );
    m.error(
        "fmi2SetBoolean",
        "unknown value reference",
        Stepping,
        &["unknown value reference 999999"],
        |i| i.set_bool(&[UNKNOWN_VR], &[1]),
    );
    m.error(
        "fmi2SetBoolean",
        "a Real input",
        Stepping,
        &["(hub_torque) is a Real variable, not Boolean"],
        move |i| i.set_bool(&[torque], &[1]),
    );
    m.error(
        "fmi2SetBoolean",
        "a Boolean output",
        Stepping,
        &["(stuck) is an output"],
        move |i| i.set_bool(&[stuck], &[1]),
    );
    m.illegal("fmi2SetBoolean", Terminated, move |i| {
        i.set_bool(&[trigger], &[1])
    });

    // --- fmi2SetString -----------------------------------------------------------------
    m.error(
        "fmi2SetString",
        "vr NULL with nvr = 1",
        Instantiated,
        &["vr is NULL"],
        |i| unsafe { fmu().fmi2SetString(i.c, ptr::null(), 1, [c"x".as_ptr()].as_ptr()) },
    );
    m.error(
        "fmi2SetString",
        "value NULL with nvr = 1",
        Instantiated,
        &["value is NULL"],
        move |i| unsafe { fmu().fmi2SetString(i.c, [l].as_ptr(), 1, ptr::null()) },
    );
    m.error(
        "fmi2SetString",
        "a Real value reference",
        Instantiated,
        &["(L) is a Real variable, not String"],
        move |i| unsafe { fmu().fmi2SetString(i.c, [l].as_ptr(), 1, [c"0.5".as_ptr()].as_ptr()) },
    );
    m.error(
        "fmi2SetString",
        "an unknown value reference",
        Instantiated,
        &["unknown value reference 999999"],
        |i| unsafe { fmu().fmi2SetString(i.c, [UNKNOWN_VR].as_ptr(), 1, [c"x".as_ptr()].as_ptr()) },
    );
    m.error(
        "fmi2SetString",
        "a NULL string",
        Instantiated,
        &["value[0] is NULL"],
        move |i| unsafe {
            fmu().fmi2SetString(i.c, [beam_file].as_ptr(), 1, [ptr::null()].as_ptr())
        },
    );
    m.error(
        "fmi2SetString",
        "a string that is not UTF-8",
        Instantiated,
        &["value[0] is not UTF-8"],
        move |i| unsafe {
            fmu().fmi2SetString(
                i.c,
                [beam_file].as_ptr(),
                1,
                [c"\xff.json".as_ptr()].as_ptr(),
            )
        },
    );
    m.error(
        "fmi2SetString",
        "beam_file after initialization",
        Stepping,
        &["beam_file has variability \"fixed\""],
        move |i| unsafe {
            fmu().fmi2SetString(i.c, [beam_file].as_ptr(), 1, [c"a.json".as_ptr()].as_ptr())
        },
    );
    m.error(
        "fmi2GetReal",
        "a String value reference",
        Stepping,
        &["(beam_file) is a String variable, not Real"],
        move |i| {
            let mut x = [0.0];
            unsafe { fmu().fmi2GetReal(i.c, [beam_file].as_ptr(), 1, x.as_mut_ptr()) }
        },
    );
    m.illegal("fmi2SetString", Error, |i| unsafe {
        fmu().fmi2SetString(i.c, ptr::null(), 0, ptr::null())
    });

    // --- FMU state ---------------------------------------------------------------------
    // the two functions that take a slot *FMUstate: a NULL slot, a foreign object in it
    type Slot = fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
    let slot_functions: [(&str, Slot); 2] = [
        ("fmi2GetFMUstate", |c, s| unsafe {
            fmu().fmi2GetFMUstate(c, s)
        }),
        ("fmi2FreeFMUstate", |c, s| unsafe {
            fmu().fmi2FreeFMUstate(c, s)
        }),
    ];
    for (function, call) in slot_functions {
        m.error(
            function,
            "FMUstate NULL",
            Stepping,
            &["FMUstate is NULL"],
            move |i| call(i.c, ptr::null_mut()),
        );
        m.error(
            function,
            "*FMUstate is a foreign object",
            Stepping,
            &["not created by this FMU"],
            move |i| {
                let mut s = foreign();
                call(i.c, &mut s)
            },
        );
    }
    m.add(
        "fmi2GetFMUstate",
        "allowed in the error state",
        Error,
        st(OK),
        Log::Nothing,
        After::Unchanged,
        |i| {
            let s = i.get_state();
            i.free_state(s);
            st(OK)
        },
    );
    m.error(
        "fmi2SetFMUstate",
        "NULL state",
        Stepping,
        &["FMUstate is NULL"],
        |i| i.set_state(ptr::null_mut()),
    );
    m.error(
        "fmi2SetFMUstate",
        "a foreign object",
        Stepping,
        &["not created by this FMU"],
        |i| i.set_state(foreign()),
    );
    m.add(
        "fmi2FreeFMUstate",
        "*FMUstate NULL is a no-op",
        Stepping,
        st(OK),
        Log::Nothing,
        After::Unchanged,
        |i| {
            let mut s: fmi2FMUstate = ptr::null_mut();
            st(unsafe { fmu().fmi2FreeFMUstate(i.c, &mut s) })
        },
    );
    // a known master bug (fmusim 0.0.39): the state itself instead of a pointer to it; fmusim
    // stops at any status above OK, so the state is freed with a warning line and fmi2OK
    m.add(
        "fmi2FreeFMUstate",
        "the state itself instead of a pointer to it",
        Stepping,
        st(OK),
        Log::Warned(vec![
            "instead of fmi2FreeFMUstate(c, &s)".into(),
            "the state was freed".into(),
        ]),
        After::Unchanged,
        |i| {
            let s = i.get_state();
            st(unsafe { fmu().fmi2FreeFMUstate(i.c, s.cast()) })
        },
    );
    m.error(
        "fmi2FreeFMUstate",
        "a foreign object that starts with the state tag, passed as a state itself",
        Stepping,
        &["not created by this FMU"],
        |i| {
            let mut fake = [flexarm::fmi::ffi::STATE_TAG, 0, 0, 0];
            unsafe { fmu().fmi2FreeFMUstate(i.c, fake.as_mut_ptr().cast()) }
        },
    );
    m.error(
        "fmi2FreeFMUstate",
        "a state of another instance, passed as a state itself",
        Stepping,
        &["not created by this FMU"],
        |i| {
            let other = instantiate();
            let s = other.get_state();
            let r = unsafe { fmu().fmi2FreeFMUstate(i.c, s.cast()) };
            other.free_state(s);
            r
        },
    );
    m.error(
        "fmi2SerializedFMUstateSize",
        "NULL state",
        Stepping,
        &["FMUstate is NULL"],
        |i| {
            let mut n = 0;
            unsafe { fmu().fmi2SerializedFMUstateSize(i.c, ptr::null_mut(), &mut n) }
        },
    );
    m.error(
        "fmi2SerializedFMUstateSize",
        "a foreign state",
        Stepping,
        &["not created by this FMU"],
        |i| {
            let mut n = 0;
            unsafe { fmu().fmi2SerializedFMUstateSize(i.c, foreign(), &mut n) }
        },
    );
    m.error(
        "fmi2SerializedFMUstateSize",
        "size NULL",
        Stepping,
        &["size is NULL"],
        |i| {
            let s = i.get_state();
            let r = unsafe { fmu().fmi2SerializedFMUstateSize(i.c, s, ptr::null_mut()) };
            let mut s2 = s;
            unsafe { fmu().fmi2FreeFMUstate(i.c, &mut s2) };
            r
        },
    );
    let serialize_with = |buf_len: Option<usize>, size_delta: isize| {
        move |i: &Inst| {
            let s = i.get_state();
            let n = i.serialize(s).len();
            let size = (n as isize + size_delta).max(0) as usize;
            let mut buf = vec![0 as c_char; buf_len.unwrap_or(n)];
            let p = if buf_len == Some(0) {
                ptr::null_mut()
            } else {
                buf.as_mut_ptr()
            };
            let r = unsafe { fmu().fmi2SerializeFMUstate(i.c, s, p, size) };
            let mut s2 = s;
            unsafe { fmu().fmi2FreeFMUstate(i.c, &mut s2) };
            r
        }
    };
    m.error(
        "fmi2SerializeFMUstate",
        "buffer NULL",
        Stepping,
        &["serializedState is NULL"],
        serialize_with(Some(0), 0),
    );
    m.error(
        "fmi2SerializeFMUstate",
        "buffer one byte too small",
        Stepping,
        &["is too small"],
        serialize_with(None, -1),
    );
    m.error(
        "fmi2SerializeFMUstate",
        "size 0",
        Stepping,
        &["buffer of 0 bytes is too small"],
        serialize_with(None, -1_000_000),
    );
    m.error(
        "fmi2SerializeFMUstate",
        "NULL state",
        Stepping,
        &["FMUstate is NULL"],
        |i| {
            let mut b = [0 as c_char; 16];
            unsafe { fmu().fmi2SerializeFMUstate(i.c, ptr::null_mut(), b.as_mut_ptr(), 16) }
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "buffer NULL with size 100",
        Stepping,
        &["serializedState is NULL but 100 elements"],
        |i| {
            let mut s = ptr::null_mut();
            unsafe { fmu().fmi2DeSerializeFMUstate(i.c, ptr::null(), 100, &mut s) }
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "size 0",
        Stepping,
        &["serialized state is 0 bytes"],
        |i| deserialize_status(i, &[]),
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "FMUstate NULL",
        Stepping,
        &["FMUstate is NULL"],
        |i| {
            let b = i.state_bytes();
            unsafe {
                fmu().fmi2DeSerializeFMUstate(i.c, b.as_ptr().cast(), b.len(), ptr::null_mut())
            }
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "truncated by one byte",
        Stepping,
        &["declares a payload of"],
        |i| {
            let b = i.state_bytes();
            deserialize_status(i, &b[..b.len() - 1])
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "truncated to the header",
        Stepping,
        &["shorter than the 28 bytes"],
        |i| {
            let b = i.state_bytes();
            deserialize_status(i, &b[..20])
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "one flipped payload bit",
        Stepping,
        &["checksum mismatch"],
        |i| {
            let mut b = i.state_bytes();
            let k = b.len() / 2;
            b[k] ^= 0x04;
            deserialize_status(i, &b)
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "wrong magic",
        Stepping,
        &["magic bytes"],
        |i| {
            let mut b = i.state_bytes();
            b[0] = b'X';
            deserialize_status(i, &b)
        },
    );
    let later = format!("format version {}", FORMAT_VERSION + 1);
    let reads = format!("reads version {FORMAT_VERSION}");
    m.error(
        "fmi2DeSerializeFMUstate",
        "a later format version (checksum valid)",
        Stepping,
        &[&later, "a later build", &reads],
        |i| {
            let mut b = i.state_bytes();
            b[8..12].copy_from_slice(&(FORMAT_VERSION + 1).to_le_bytes());
            deserialize_status(i, &rechecksum(b))
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "format version 1 (an earlier build; checksum valid)",
        Stepping,
        &["format version 1", "an earlier build", &reads],
        |i| {
            let mut b = i.state_bytes();
            b[8..12].copy_from_slice(&1u32.to_le_bytes());
            deserialize_status(i, &rechecksum(b))
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "another model's GUID (checksum valid)",
        Stepping,
        &["belongs to model GUID {other}"],
        |i| {
            let b = edit_payload(&i.state_bytes(), |v| v["guid"] = "{other}".into());
            deserialize_status(i, &b)
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "a payload that is not JSON (checksum valid)",
        Stepping,
        &["payload is invalid"],
        |i| {
            let b = i.state_bytes();
            let mut c = b.clone();
            c[20] = b'#';
            deserialize_status(i, &rechecksum(c))
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "an out-of-range parameter in the payload",
        Stepping,
        &["parameter L = -1"],
        |i| {
            let b = edit_payload(&i.state_bytes(), |v| {
                v["snapshot"]["params"]["L"] = (-1.0).into()
            });
            deserialize_status(i, &b)
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "beam DOF count that does not fit elements",
        Stepping,
        &["must hold 30 beam DOFs"],
        |i| {
            let b = edit_payload(&i.state_bytes(), |v| {
                let dofs = |n: usize| serde_json::Value::from(vec![0.0; n]);
                v["snapshot"]["sim_state"]["beam"] = serde_json::json!(
                    {"coordinates": "physical", "q": dofs(29), "v": dofs(30), "a": dofs(30)}
                );
            });
            deserialize_status(i, &b)
        },
    );
    m.error(
        "fmi2SetFMUstate",
        "modal coordinates that do not fit the model",
        Stepping,
        &["modal coordinates"],
        |i| {
            let b = edit_payload(&i.state_bytes(), |v| {
                v["snapshot"]["sim_state"]["beam"]["eta"]
                    .as_array_mut()
                    .expect("the stepping phase's beam is in modal coordinates")
                    .pop();
            });
            let s = i.deserialize(&b).expect("the form is valid");
            let st = i.set_state(s);
            i.free_state(s);
            st
        },
    );
    // each quantity once: the beam in modal coordinates has no q, v, a beside them
    m.error(
        "fmi2DeSerializeFMUstate",
        "q next to the modal coordinates",
        Stepping,
        &["unknown field `q`"],
        |i| {
            let b = edit_payload(&i.state_bytes(), |v| {
                v["snapshot"]["sim_state"]["beam"]["q"] = vec![0.0; 30].into();
            });
            deserialize_status(i, &b)
        },
    );
    for (problem, edit, parts) in forged_payloads() {
        m.error(
            "fmi2DeSerializeFMUstate",
            problem,
            Stepping,
            parts,
            move |i| {
                deserialize_status(
                    i,
                    &edit_payload(&i.state_bytes(), |v| edit(&mut v["snapshot"])),
                )
            },
        );
    }
    m.error(
        "fmi2DeSerializeFMUstate",
        "a stepping mode without a simulator state",
        Stepping,
        &["must hold a simulator state"],
        |i| {
            let b = edit_payload(&i.state_bytes(), |v| {
                v["snapshot"]["sim_state"] = serde_json::Value::Null
            });
            deserialize_status(i, &b)
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "an unknown mode",
        Stepping,
        &["payload is invalid"],
        |i| {
            let b = edit_payload(&i.state_bytes(), |v| {
                v["snapshot"]["mode"] = "Flying".into()
            });
            deserialize_status(i, &b)
        },
    );
    m.error(
        "fmi2DeSerializeFMUstate",
        "text that is not a state",
        Stepping,
        &["magic bytes"],
        |i| deserialize_status(i, b"not a state at all, just text"),
    );
    m.add(
        "fmi2DeSerializeFMUstate",
        "allowed in the error state",
        Error,
        st(OK),
        Log::Nothing,
        After::Unchanged,
        |i| st(deserialize_status(i, &i.state_bytes())),
    );

    // --- not provided: derivatives, asynchronous steps ---------------------------------
    m.error(
        "fmi2GetDirectionalDerivative",
        "not provided",
        Stepping,
        &["not provided (providesDirectionalDerivative=\"false\")"],
        move |i| {
            let mut out = [0.0];
            unsafe {
                fmu().fmi2GetDirectionalDerivative(
                    i.c,
                    [angle].as_ptr(),
                    1,
                    [torque].as_ptr(),
                    1,
                    [1.0].as_ptr(),
                    out.as_mut_ptr(),
                )
            }
        },
    );
    m.error(
        "fmi2GetDirectionalDerivative",
        "NULL arrays",
        Stepping,
        &["not provided"],
        |i| unsafe {
            fmu().fmi2GetDirectionalDerivative(
                i.c,
                ptr::null(),
                3,
                ptr::null(),
                3,
                ptr::null(),
                ptr::null_mut(),
            )
        },
    );
    m.illegal("fmi2GetDirectionalDerivative", Instantiated, |i| unsafe {
        fmu().fmi2GetDirectionalDerivative(
            i.c,
            ptr::null(),
            0,
            ptr::null(),
            0,
            ptr::null(),
            ptr::null_mut(),
        )
    });
    m.error(
        "fmi2SetRealInputDerivatives",
        "not supported",
        Stepping,
        &["canInterpolateInputs=\"false\""],
        move |i| unsafe {
            fmu().fmi2SetRealInputDerivatives(
                i.c,
                [torque].as_ptr(),
                1,
                [1].as_ptr(),
                [1.0].as_ptr(),
            )
        },
    );
    m.illegal("fmi2SetRealInputDerivatives", Terminated, |i| unsafe {
        fmu().fmi2SetRealInputDerivatives(i.c, ptr::null(), 0, ptr::null(), ptr::null())
    });
    m.error(
        "fmi2GetRealOutputDerivatives",
        "not provided",
        Stepping,
        &["maxOutputDerivativeOrder=\"0\""],
        move |i| {
            let mut out = [0.0];
            unsafe {
                fmu().fmi2GetRealOutputDerivatives(
                    i.c,
                    [angle].as_ptr(),
                    1,
                    [1].as_ptr(),
                    out.as_mut_ptr(),
                )
            }
        },
    );
    m.illegal("fmi2GetRealOutputDerivatives", Init, |i| unsafe {
        fmu().fmi2GetRealOutputDerivatives(i.c, ptr::null(), 0, ptr::null(), ptr::null_mut())
    });
    m.illegal("fmi2CancelStep", Stepping, |i| unsafe {
        fmu().fmi2CancelStep(i.c)
    });
    m.illegal("fmi2CancelStep", Instantiated, |i| unsafe {
        fmu().fmi2CancelStep(i.c)
    });

    // --- fmi2DoStep --------------------------------------------------------------------
    let step = |t: f64, h: f64| move |i: &Inst| i.do_step(t, h);
    m.error(
        "fmi2DoStep",
        "h = 0",
        Stepping,
        &["communicationStepSize = 0 must be finite and > 0"],
        step(T, 0.0),
    );
    m.error(
        "fmi2DoStep",
        "h < 0",
        Stepping,
        &["communicationStepSize = -0.001 must be finite and > 0"],
        step(T, -1e-3),
    );
    m.error(
        "fmi2DoStep",
        "h NaN",
        Stepping,
        &["communicationStepSize = NaN"],
        step(T, f64::NAN),
    );
    m.error(
        "fmi2DoStep",
        "h +Inf",
        Stepping,
        &["communicationStepSize = inf"],
        step(T, f64::INFINITY),
    );
    m.error(
        "fmi2DoStep",
        "h -Inf",
        Stepping,
        &["communicationStepSize = -inf"],
        step(T, f64::NEG_INFINITY),
    );
    m.error(
        "fmi2DoStep",
        "currentCommunicationPoint NaN",
        Stepping,
        &["currentCommunicationPoint = NaN must be finite"],
        step(f64::NAN, 0.01),
    );
    m.error(
        "fmi2DoStep",
        "currentCommunicationPoint +Inf",
        Stepping,
        &["currentCommunicationPoint = inf must be finite"],
        step(f64::INFINITY, 0.01),
    );
    m.error(
        "fmi2DoStep",
        "currentCommunicationPoint 1e-6 ahead of the FMU time",
        Stepping,
        &["does not match the FMU time 0.03 "],
        step(T + 1e-6, 0.01),
    );
    m.error(
        "fmi2DoStep",
        "currentCommunicationPoint in the past",
        Stepping,
        &["currentCommunicationPoint = 0 does not match"],
        step(0.0, 0.01),
    );
    m.error(
        "fmi2DoStep",
        "a step beyond stopTime",
        Stepping,
        &["goes beyond stopTime = 1000000000"],
        step(T, 2e9),
    );
    m.error(
        "fmi2DoStep",
        "more than 1e8 internal steps in one call",
        Stepping,
        &["needs 1e10 internal steps", "split it"],
        step(T, 1e6),
    );
    m.illegal("fmi2DoStep", Instantiated, step(0.0, 0.01));
    m.illegal("fmi2DoStep", Init, step(0.0, 0.01));
    m.illegal("fmi2DoStep", Terminated, step(T, 0.01));
    m.illegal("fmi2DoStep", Error, step(T, 0.01));

    // --- status functions --------------------------------------------------------------
    m.error(
        "fmi2GetStatus",
        "value NULL",
        Stepping,
        &["value is NULL"],
        |i| unsafe { fmu().fmi2GetStatus(i.c, fmi2StatusKind_fmi2DoStepStatus, ptr::null_mut()) },
    );
    for (kind, text) in [
        (
            fmi2StatusKind_fmi2DoStepStatus,
            "status kind 0 is not available",
        ),
        (
            fmi2StatusKind_fmi2PendingStatus,
            "status kind 1 is not available",
        ),
        (99, "status kind 99 is not available"),
    ] {
        let leaked = [text];
        m.discard(
            "fmi2GetStatus",
            format!("status kind {kind}"),
            Stepping,
            &leaked,
            move |i| {
                let mut s = OK;
                unsafe { fmu().fmi2GetStatus(i.c, kind, &mut s) }
            },
        );
    }
    m.illegal("fmi2GetStatus", Instantiated, |i| {
        let mut s = OK;
        unsafe { fmu().fmi2GetStatus(i.c, fmi2StatusKind_fmi2DoStepStatus, &mut s) }
    });
    m.error(
        "fmi2GetRealStatus",
        "value NULL",
        Stepping,
        &["value is NULL"],
        |i| unsafe {
            fmu().fmi2GetRealStatus(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, ptr::null_mut())
        },
    );
    m.discard(
        "fmi2GetRealStatus",
        "a non-Real status kind",
        Stepping,
        &["status kind 0 is not a Real status"],
        |i| {
            let mut x = 0.0;
            unsafe { fmu().fmi2GetRealStatus(i.c, fmi2StatusKind_fmi2DoStepStatus, &mut x) }
        },
    );
    m.illegal("fmi2GetRealStatus", Init, |i| {
        let mut x = 0.0;
        unsafe { fmu().fmi2GetRealStatus(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut x) }
    });
    m.error(
        "fmi2GetIntegerStatus",
        "value NULL",
        Stepping,
        &["value is NULL"],
        |i| unsafe {
            fmu().fmi2GetIntegerStatus(i.c, fmi2StatusKind_fmi2DoStepStatus, ptr::null_mut())
        },
    );
    m.discard(
        "fmi2GetIntegerStatus",
        "no Integer status exists",
        Stepping,
        &["status kind 2 is not available"],
        |i| {
            let mut x = 0;
            unsafe {
                fmu().fmi2GetIntegerStatus(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut x)
            }
        },
    );
    m.error(
        "fmi2GetBooleanStatus",
        "value NULL",
        Stepping,
        &["value is NULL"],
        |i| unsafe {
            fmu().fmi2GetBooleanStatus(i.c, fmi2StatusKind_fmi2Terminated, ptr::null_mut())
        },
    );
    m.discard(
        "fmi2GetBooleanStatus",
        "a non-Boolean status kind",
        Stepping,
        &["status kind 0 is not a Boolean status"],
        |i| {
            let mut x = 0;
            unsafe { fmu().fmi2GetBooleanStatus(i.c, fmi2StatusKind_fmi2DoStepStatus, &mut x) }
        },
    );
    m.error(
        "fmi2GetStringStatus",
        "value NULL",
        Stepping,
        &["value is NULL"],
        |i| unsafe {
            fmu().fmi2GetStringStatus(i.c, fmi2StatusKind_fmi2PendingStatus, ptr::null_mut())
        },
    );
    m.discard(
        "fmi2GetStringStatus",
        "the pending status of a synchronous FMU",
        Stepping,
        &["status kind 1 is not available"],
        |i| {
            let mut x = ptr::null();
            unsafe { fmu().fmi2GetStringStatus(i.c, fmi2StatusKind_fmi2PendingStatus, &mut x) }
        },
    );
    m.illegal("fmi2GetStringStatus", Error, |i| {
        let mut x = ptr::null();
        unsafe { fmu().fmi2GetStringStatus(i.c, fmi2StatusKind_fmi2PendingStatus, &mut x) }
    });
    m
}

#[test]
fn bad_input_matrix() {
    bounded("bad_input_matrix", Duration::from_secs(300), || {
        let m = matrix();
        let mut per_function: BTreeMap<&str, (usize, usize)> = BTreeMap::new();
        for case in &m.0 {
            assert!(FUNCTIONS.contains(&case.function), "{}", case.function);
            run_case(case);
            let e = per_function.entry(case.function).or_default();
            e.0 += 1;
            if case.problem == "NULL component" {
                e.1 += 1;
            }
        }
        for f in FUNCTIONS {
            let (n, null) = per_function.get(f).copied().unwrap_or_default();
            assert!(n > 0, "no row for {f}");
            let takes_component = !matches!(
                f,
                "fmi2GetTypesPlatform" | "fmi2GetVersion" | "fmi2Instantiate" | "fmi2FreeInstance"
            );
            assert!(
                !takes_component || null > 0,
                "no NULL-component row for {f}"
            );
        }
        let count = |after: After| m.0.iter().filter(|c| c.after == after).count();
        let with = |s: Ret| m.0.iter().filter(|c| c.expect == s).count();
        println!(
            "bad-input matrix: {} rows over {} functions: {} fmi2Error, {} fmi2Discard, {} \
             fmi2Warning, {} NULL from fmi2Instantiate, {} fmi2OK (positive controls); {} leave \
             the instance unchanged, {} in the error state (recovered by fmi2SetFMUstate and \
             fmi2Reset); all passed",
            m.0.len(),
            per_function.len(),
            with(st(ERROR)),
            with(st(DISCARD)),
            with(st(WARNING)),
            with(Ret::Null),
            with(st(OK)) + with(Ret::NotNull),
            count(After::Unchanged),
            count(After::ErrorState),
        );
        for (f, (n, _)) in &per_function {
            println!("  {f:<30} {n:>3}");
        }
    });
}

#[test]
fn invalid_parameter_combinations_fail_at_exit_initialization_mode_and_recover() {
    bounded("combinations", Duration::from_secs(60), || {
        let i = instantiate();
        assert_eq!(i.setup(0.0, None), OK);
        assert_eq!(i.enter_init(), OK);
        let fresh = i.get_state();
        let (gamma, beta) = (vr("newmark_gamma"), vr("newmark_beta"));
        for (problem, set, name) in [
            (
                "unstable Newmark",
                vec![(gamma, 0.6), (beta, 0.25)],
                "newmark_beta",
            ),
            ("gamma < 1/2", vec![(gamma, 0.3)], "newmark_gamma"),
            (
                "impact_modes > 2 N",
                vec![(vr("impact_modes"), 40.0)],
                "impact_modes",
            ),
            (
                "few elements",
                vec![(vr("elements"), 1.0), (vr("impact_modes"), 3.0)],
                "impact_modes",
            ),
        ] {
            for (v, x) in set {
                let st = match flexarm::fmi::variables::by_vr(v).unwrap().ty {
                    flexarm::fmi::variables::VarType::Integer => i.set_int(&[v], &[x as i32]),
                    _ => i.set_real(&[v], &[x]),
                };
                assert_eq!(st, OK, "{problem}");
            }
            i.clear_log();
            assert_eq!(i.exit_init(), ERROR, "{problem}");
            let logs = i.logs();
            assert_eq!(logs.len(), 1, "{logs:?}");
            assert!(
                logs[0]
                    .message
                    .starts_with("fmi2ExitInitializationMode: parameter ")
                    && logs[0].message.contains(name),
                "{problem}: {logs:?}"
            );
            // the error state: only recovery; back to initialization mode with the defaults
            assert_eq!(i.set_real(&[vr("L")], &[0.5]), ERROR);
            assert_eq!(i.set_state(fresh), OK);
            i.clear_log();
        }
        assert_eq!(i.exit_init(), OK, "{:?}", i.logs());
        assert_eq!(i.do_step(0.0, 0.01), OK);
        i.free_state(fresh);
    });
}
