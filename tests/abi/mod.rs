//! A small FMI 2.0 master through the C ABI, shared by the robustness, state, concurrency,
//! fuzz-regression and long-run tests: loads the cdylib `libflexarm.so` of this build with
//! `libloading` and wraps one instance with a collecting logger. tests/fmi_master.rs uses it
//! too.
//!
//! Each test binary uses a different subset of these helpers.
#![allow(dead_code)]

use flexarm::fmi::fmi2::master;
use flexarm::fmi::model_description::guid;
use flexarm::fmi::variables::{VarType, by_name, outputs};
use fmi_sys::fmi2::*;
use std::env::consts::{DLL_PREFIX, DLL_SUFFIX};
use std::ffi::{CStr, CString, c_char, c_void};
use std::path::PathBuf;
use std::ptr;
use std::sync::mpsc;
use std::sync::{Mutex, OnceLock};
use std::time::Duration;

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;
pub const FATAL: fmi2Status = fmi2Status_fmi2Fatal;

/// Every function a Co-Simulation FMU must export.
pub const FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The library under test: `$FLEXARM_FMU_LIBRARY` if set (scripts/test.sh points it at the
/// binary extracted from the packaged FMU), else the cdylib of this build
/// (`libflexarm.so`, `flexarm.dll`, ...) next to the test executable (`deps/`) or one level
/// up; the newest if both exist.
pub fn library_path() -> PathBuf {
    if let Some(path) = std::env::var_os("FLEXARM_FMU_LIBRARY") {
        return PathBuf::from(path);
    }
    let exe = std::env::current_exe().expect("test executable path");
    let deps = exe.parent().expect("test executable directory");
    let name = format!("{DLL_PREFIX}flexarm{DLL_SUFFIX}");
    let candidates: Vec<PathBuf> = [Some(deps), deps.parent()]
        .into_iter()
        .flatten()
        .map(|d| d.join(&name))
        .filter(|p| p.exists())
        .collect();
    candidates
        .into_iter()
        .max_by_key(|p| std::fs::metadata(p).and_then(|m| m.modified()).ok())
        .unwrap_or_else(|| panic!("{name} not found next to {}", exe.display()))
}

/// The loaded library (kept for extra symbols such as the fault-injection hook).
pub fn library() -> &'static libloading::Library {
    static LIB: OnceLock<libloading::Library> = OnceLock::new();
    LIB.get_or_init(|| {
        let path = library_path();
        // SAFETY: loading our own cdylib; its initialisers have no preconditions.
        unsafe { libloading::Library::new(&path) }
            .unwrap_or_else(|e| panic!("cannot load {}: {e}", path.display()))
    })
}

/// The FMI 2.0 functions of the loaded library.
pub fn fmu() -> &'static Fmi2Binding {
    static FMU: OnceLock<Fmi2Binding> = OnceLock::new();
    FMU.get_or_init(|| {
        let path = library_path();
        // SAFETY: as in `library`.
        let lib = unsafe { libloading::Library::new(&path) }
            .unwrap_or_else(|e| panic!("cannot load {}: {e}", path.display()));
        // SAFETY: the symbols have the FMI 2.0 signatures (checked in the crate at compile
        // time against the same fmi-sys types).
        unsafe { Fmi2Binding::from_library(lib) }.expect("binding")
    })
}

/// One logged message.
#[derive(Clone, Debug, PartialEq)]
pub struct Logged {
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

pub type Sink = Mutex<Vec<Logged>>;

/// The master's logger. The C type is variadic; the FMU always calls
/// `logger(env, name, status, category, "%s", msg)`, and on x86_64 System V (and AArch64
/// Linux) variadic pointer arguments travel like fixed ones, so this six-argument function is
/// call-compatible (see tests/fmi_master.rs). A wrong format aborts the test process.
unsafe extern "C" fn logger(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: fmi2String,
) {
    // SAFETY: env is the Sink this test passed; the strings are NUL-terminated.
    unsafe {
        if CStr::from_ptr(format) != c"%s" {
            eprintln!("the FMU must log with format \"%s\"");
            std::process::abort();
        }
        let sink = &*(env as *const Sink);
        let mut log = sink.lock().unwrap_or_else(|e| e.into_inner());
        // a bounded log: a runaway FMU cannot exhaust the test's memory
        if log.len() < 10_000 {
            log.push(Logged {
                status,
                category: CStr::from_ptr(category).to_string_lossy().into_owned(),
                message: CStr::from_ptr(message).to_string_lossy().into_owned(),
            });
        }
    }
}

/// Callbacks with the collecting logger writing into `sink`.
pub fn callbacks(sink: &Sink) -> fmi2CallbackFunctions {
    master::callbacks(Some(logger), sink as *const Sink as *mut c_void)
}

pub fn vr(name: &str) -> u32 {
    by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// Runs `f` on its own thread and fails the test if it takes longer than `limit`: no test
/// can hang (the stuck thread dies with the process).
pub fn bounded<T: Send + 'static>(
    what: &str,
    limit: Duration,
    f: impl FnOnce() -> T + Send + 'static,
) -> T {
    let (tx, rx) = mpsc::channel();
    let worker = std::thread::Builder::new()
        .name(what.into())
        .spawn(move || {
            let _ = tx.send(f());
        })
        .expect("spawn");
    match rx.recv_timeout(limit) {
        Ok(v) => {
            let _ = worker.join();
            v
        }
        Err(mpsc::RecvTimeoutError::Disconnected) => match worker.join() {
            Err(p) => std::panic::resume_unwind(p),
            Ok(()) => unreachable!("the worker sends before it ends"),
        },
        Err(mpsc::RecvTimeoutError::Timeout) => {
            panic!("{what}: no result within {limit:?} (a hang)")
        }
    }
}

/// One FMU instance with its own log.
pub struct Inst {
    pub c: fmi2Component,
    pub log: Box<Sink>,
}

// SAFETY: an FMI instance may move between threads as long as one thread uses it at a time;
// `Inst` is used through `&mut` or from one thread at a time by the tests.
unsafe impl Send for Inst {}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: c came from fmi2Instantiate and is freed once.
        unsafe { fmu().fmi2FreeInstance(self.c) };
    }
}

/// Instantiates with the given name, type and GUID; NULL gives `Err(log)`.
pub fn try_instantiate(name: Option<&CStr>, ty: fmi2Type, guid: &str) -> Result<Inst, Vec<Logged>> {
    try_instantiate_logging(name, ty, guid, false)
}

/// [`try_instantiate`] with fmi2Instantiate's `loggingOn`.
pub fn try_instantiate_logging(
    name: Option<&CStr>,
    ty: fmi2Type,
    guid: &str,
    logging_on: bool,
) -> Result<Inst, Vec<Logged>> {
    instantiate_with(name, ty, guid, logging_on, c"file:///nonexistent/resources")
}

/// [`instantiate`] with fmuResourceLocation = `uri`.
pub fn instantiate_at(uri: &CStr) -> Inst {
    instantiate_with(Some(c"arm"), fmi2Type_fmi2CoSimulation, guid(), false, uri)
        .expect("instantiate")
}

fn instantiate_with(
    name: Option<&CStr>,
    ty: fmi2Type,
    guid: &str,
    logging_on: bool,
    resources: &CStr,
) -> Result<Inst, Vec<Logged>> {
    let log: Box<Sink> = Box::new(Mutex::new(Vec::new()));
    let cb = callbacks(&log);
    let guid = CString::new(guid).unwrap();
    // SAFETY: valid strings and callbacks that outlive the instance (the Box is kept).
    let c = unsafe {
        fmu().fmi2Instantiate(
            name.map_or(ptr::null(), CStr::as_ptr),
            ty,
            guid.as_ptr(),
            resources.as_ptr(),
            &cb,
            fmi2False as fmi2Boolean,
            fmi2Boolean::from(logging_on),
        )
    };
    if c.is_null() {
        Err(log.lock().unwrap().clone())
    } else {
        Ok(Inst { c, log })
    }
}

pub fn instantiate() -> Inst {
    try_instantiate(Some(c"arm"), fmi2Type_fmi2CoSimulation, guid()).expect("instantiate")
}

/// [`instantiate`] with logging on (every category).
pub fn instantiate_logging() -> Inst {
    try_instantiate_logging(Some(c"arm"), fmi2Type_fmi2CoSimulation, guid(), true)
        .expect("instantiate")
}

impl Inst {
    pub fn logs(&self) -> Vec<Logged> {
        self.log.lock().unwrap().clone()
    }

    pub fn clear_log(&self) {
        self.log.lock().unwrap().clear();
    }

    /// Whether a message containing `text` was logged (and forgets the log).
    pub fn logged(&self, text: &str) -> bool {
        let found = self.logs().iter().any(|l| l.message.contains(text));
        self.clear_log();
        found
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            fmu().fmi2SetupExperiment(
                self.c,
                fmi2False as i32,
                0.0,
                start,
                fmi2Boolean::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter_init(&self) -> fmi2Status {
        unsafe { fmu().fmi2EnterInitializationMode(self.c) }
    }

    pub fn exit_init(&self) -> fmi2Status {
        unsafe { fmu().fmi2ExitInitializationMode(self.c) }
    }

    pub fn terminate(&self) -> fmi2Status {
        unsafe { fmu().fmi2Terminate(self.c) }
    }

    pub fn reset(&self) -> fmi2Status {
        unsafe { fmu().fmi2Reset(self.c) }
    }

    /// SetupExperiment(start, stop), EnterInitializationMode, ExitInitializationMode.
    pub fn start(&self, start: f64, stop: Option<f64>) {
        assert_eq!(self.setup(start, stop), OK, "{:?}", self.logs());
        assert_eq!(self.enter_init(), OK, "{:?}", self.logs());
        assert_eq!(self.exit_init(), OK, "{:?}", self.logs());
    }

    pub fn set_real(&self, vrs: &[u32], vals: &[f64]) -> fmi2Status {
        unsafe { fmu().fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }

    pub fn set_int(&self, vrs: &[u32], vals: &[i32]) -> fmi2Status {
        unsafe { fmu().fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }

    pub fn set_bool(&self, vrs: &[u32], vals: &[i32]) -> fmi2Status {
        unsafe { fmu().fmi2SetBoolean(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }

    pub fn set_string(&self, vrs: &[u32], vals: &[&CStr]) -> fmi2Status {
        let p: Vec<*const c_char> = vals.iter().map(|s| s.as_ptr()).collect();
        unsafe { fmu().fmi2SetString(self.c, vrs.as_ptr(), vrs.len(), p.as_ptr()) }
    }

    pub fn get_string(&self, vrs: &[u32]) -> Result<Vec<String>, fmi2Status> {
        let mut p = vec![ptr::null(); vrs.len()];
        let s = unsafe { fmu().fmi2GetString(self.c, vrs.as_ptr(), vrs.len(), p.as_mut_ptr()) };
        if s != OK {
            return Err(s);
        }
        // SAFETY: the FMU's strings, valid until the next call on the instance.
        Ok(p.iter()
            .map(|&x| unsafe { CStr::from_ptr(x) }.to_string_lossy().into_owned())
            .collect())
    }

    pub fn get_real(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi2Status> {
        let mut v = vec![f64::NAN; vrs.len()];
        let s = unsafe { fmu().fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        if s == OK { Ok(v) } else { Err(s) }
    }

    pub fn get_int(&self, vrs: &[u32]) -> Result<Vec<i32>, fmi2Status> {
        let mut v = vec![-1; vrs.len()];
        let s = unsafe { fmu().fmi2GetInteger(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        if s == OK { Ok(v) } else { Err(s) }
    }

    pub fn get_bool(&self, vrs: &[u32]) -> Result<Vec<i32>, fmi2Status> {
        let mut v = vec![-1; vrs.len()];
        let s = unsafe { fmu().fmi2GetBoolean(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        if s == OK { Ok(v) } else { Err(s) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmu().fmi2DoStep(self.c, t, h, fmi2True as i32) }
    }

    /// Every output as f64 bits, in table order.
    pub fn outputs(&self) -> Vec<u64> {
        outputs()
            .map(|v| match v.ty {
                VarType::Real => self.get_real(&[v.vr]).unwrap()[0].to_bits(),
                VarType::Integer => self.get_int(&[v.vr]).unwrap()[0] as u64,
                VarType::Boolean => self.get_bool(&[v.vr]).unwrap()[0] as u64,
                VarType::String => unreachable!("outputs are numbers"),
            })
            .collect()
    }

    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let st = unsafe { fmu().fmi2GetFMUstate(self.c, &mut s) };
        assert_eq!(st, OK, "{:?}", self.logs());
        assert!(!s.is_null());
        s
    }

    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { fmu().fmi2SetFMUstate(self.c, s) }
    }

    pub fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(unsafe { fmu().fmi2FreeFMUstate(self.c, &mut s) }, OK);
        assert!(s.is_null());
    }

    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            unsafe { fmu().fmi2SerializedFMUstateSize(self.c, s, &mut n) },
            OK
        );
        let mut buf = vec![0u8; n];
        let st =
            unsafe { fmu().fmi2SerializeFMUstate(self.c, s, buf.as_mut_ptr().cast::<c_char>(), n) };
        assert_eq!(st, OK);
        buf
    }

    /// The serialized form of the instance's current state (the whole instance as bytes).
    pub fn state_bytes(&self) -> Vec<u8> {
        let s = self.get_state();
        let b = self.serialize(s);
        self.free_state(s);
        b
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let st = unsafe {
            fmu().fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr().cast::<c_char>(),
                bytes.len(),
                &mut s,
            )
        };
        if st == OK { Ok(s) } else { Err(st) }
    }
}

/// A schedule of (step size, hub torque) with varying steps, including partial internal
/// steps and a master's drifted step.
pub fn schedule(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let h = [1e-3, 2.5e-3, 7e-4, 0.009999999999999787, 0.02][i % 5];
            let tau = [0.0, 0.03, -0.08, 0.15, 0.0, -0.2][i % 6];
            (h, tau)
        })
        .collect()
}
