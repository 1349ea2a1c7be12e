//! The spatial beam through the FMI 3.0 C ABI (docs/fmu.md, "The spatial beam"): beam_file
//! with fmi3SetString/fmi3GetString, the Table I arm file against the planar FMU (scalars and
//! the nodal arrays), node_displacement and node_rotation_xyz, a bad file, FMU states with a
//! beam; and a relative beam_file in resourcePath (the in-process instance).

use crate::fmi3_abi::{ERROR, Inst, OK, f, vr};
use flexarm::fmi::fmi3::instance::{Instance, Options};
use flexarm::fmi::fmi3::variables::{Type, by_name3, variables3};
use flexarm::fmi::logging::Logger;
use fmi_sys::fmi3::fmi3Status;
use std::ffi::{CStr, CString};
use std::ptr;

const BEAMS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/beams/");
const H: f64 = 0.01;
/// `elements`, the default: the nodal arrays' first dimension.
const N: usize = 15;

fn beam(name: &str) -> CString {
    CString::new(format!("{BEAMS}{name}")).unwrap()
}

fn set_string(i: &Inst, file: &CStr) -> fmi3Status {
    let bf = vr("beam_file");
    unsafe { f().fmi3SetString.as_ref().unwrap()(i.c, &bf, 1, [file.as_ptr()].as_ptr(), 1) }
}

fn get_string(i: &Inst) -> String {
    let (bf, mut p) = (vr("beam_file"), ptr::null());
    let st = unsafe { f().fmi3GetString.as_ref().unwrap()(i.c, &bf, 1, &mut p, 1) };
    assert_eq!(st, OK, "{:?}", i.logs());
    unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string()
}

/// The `n` values of the array `name`.
fn array(i: &Inst, name: &str, n: usize) -> Vec<f64> {
    let (v, mut out) = (vr(name), vec![f64::NAN; n]);
    let st = unsafe { f().fmi3GetFloat64.as_ref().unwrap()(i.c, &v, 1, out.as_mut_ptr(), n) };
    assert_eq!(st, OK, "{name}: {:?}", i.logs());
    out
}

/// The scalar Float64 outputs, then the four nodal arrays.
fn values(i: &Inst) -> Vec<f64> {
    let mut v: Vec<f64> = i.outputs().into_iter().map(f64::from_bits).collect();
    for (name, n) in [
        ("node_deflection", N),
        ("node_rotation", N),
        ("node_displacement", 3 * N),
        ("node_rotation_xyz", 3 * N),
    ] {
        v.extend(array(i, name, n));
    }
    v
}

/// The names and units of [`values`].
fn names() -> Vec<(String, &'static str)> {
    let scalars = variables3()
        .iter()
        .filter(|v| v.causality.name() == "output" && v.ty == Type::Float64 && v.dims.is_empty());
    let mut names: Vec<_> = scalars.map(|v| (v.name.to_string(), v.unit)).collect();
    for (name, n) in [
        ("node_deflection", N),
        ("node_rotation", N),
        ("node_displacement", 3 * N),
        ("node_rotation_xyz", 3 * N),
    ] {
        let unit = by_name3(name).unwrap().unit;
        names.extend((0..n).map(|k| (format!("{name}[{k}]"), unit)));
    }
    names
}

fn started(file: Option<&CStr>) -> Inst {
    let i = Inst::new(false, false);
    if let Some(file) = file {
        assert_eq!(set_string(&i, file), OK, "{:?}", i.logs());
    }
    i.start();
    i
}

fn run(i: &Inst, from: usize, n: usize) -> Vec<Vec<f64>> {
    (from..from + n)
        .map(|k| {
            assert_eq!(i.set("hub_torque", 0.02 * ((k % 5) as f64 - 2.0)), OK);
            assert_eq!(i.step(k as f64 * H, H).0, OK, "{:?}", i.logs());
            values(i)
        })
        .collect()
}

/// The Table I arm file gives the planar FMU's values, the arrays included, each within 1e-9
/// of its scale over the run (tests/validation_spatial_sim.rs); the planar FMU's vector
/// arrays are (0, w_j, 0) and (0, 0, w_j') exactly.
#[test]
fn the_table1_file_is_the_planar_fmu() {
    let (planar, spatial) = (started(None), started(Some(&beam("table1_arm.json"))));
    let (a, b) = (run(&planar, 0, 20), run(&spatial, 0, 20));
    let named = names();
    let names: Vec<&str> = named.iter().map(|n| n.0.as_str()).collect();
    let at = |name: &str| names.iter().position(|&x| x == name).unwrap();
    // the values the planar beam holds at zero (out of the plane, the spatial outputs) stay
    // at rest to round-off (1e-12) of the largest planar value of their unit; the others
    // agree within their scales
    let scale = |rows: &[Vec<f64>], c: usize| rows.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
    let (zero, moving): (Vec<usize>, Vec<usize>) =
        (0..names.len()).partition(|&c| scale(&a, c) == 0.0);
    for &c in &zero {
        let unit_scale = (0..names.len())
            .filter(|&k| named[k].1 == named[c].1)
            .map(|k| scale(&a, k))
            .fold(0.0, f64::max);
        let x = scale(&b, c);
        assert!(x <= 1e-12 * unit_scale, "{}: {x} of {unit_scale}", names[c]);
    }
    let pick = |rows: &[Vec<f64>]| -> Vec<Vec<f64>> {
        rows.iter()
            .map(|r| moving.iter().map(|&c| r[c]).collect())
            .collect()
    };
    let moving_names: Vec<&str> = moving.iter().map(|&c| names[c]).collect();
    crate::common::assert_within_scale(&moving_names, &pick(&a), &pick(&b), moving.len());
    for r in &a {
        for j in 0..N {
            let (w, slope) = (
                r[at("node_deflection[0]") + j],
                r[at("node_rotation[0]") + j],
            );
            let u = &r[at("node_displacement[0]") + 3 * j..][..3];
            let rot = &r[at("node_rotation_xyz[0]") + 3 * j..][..3];
            assert_eq!(u, [0.0, w, 0.0]);
            assert_eq!(rot, [0.0, 0.0, slope]);
        }
    }
}

/// The composite file moves out of the hub plane: the spatial outputs and the nodes' z
/// displacements become non-zero.
#[test]
fn a_composite_beam_moves_out_of_the_plane() {
    let i = started(Some(&beam("composite.json")));
    assert_eq!(get_string(&i), beam("composite.json").to_str().unwrap());
    let rows = run(&i, 0, 20);
    let names: Vec<String> = names().into_iter().map(|n| n.0).collect();
    for name in [
        "tip_flap_deflection",
        "tip_twist",
        "root_moment_flap",
        "root_torque",
        "node_displacement[44]",
    ] {
        let k = names.iter().position(|x| x == name).unwrap();
        assert!(rows.iter().any(|r| r[k] != 0.0), "{name}");
    }
}

/// A bad file: fmi3ExitInitializationMode is fmi3Error with one line naming the file and the
/// reason, beam_file reads back, and after fmi3Reset a good file runs.
#[test]
fn a_bad_beam_file_is_one_error_and_reset_recovers() {
    let i = Inst::new(false, false);
    let missing = beam("missing.json");
    assert_eq!(set_string(&i, &missing), OK);
    unsafe {
        let enter = f().fmi3EnterInitializationMode.as_ref().unwrap();
        assert_eq!(enter(i.c, false, 0.0, 0.0, false, 0.0), OK);
        i.clear();
        assert_eq!(f().fmi3ExitInitializationMode.as_ref().unwrap()(i.c), ERROR);
        let logs = i.logs();
        assert_eq!(logs.len(), 1, "{logs:?}");
        let m = &logs[0].1;
        assert!(
            m.starts_with("fmi3ExitInitializationMode: beam_file \""),
            "{m}"
        );
        assert!(
            m.contains(missing.to_str().unwrap()) && m.contains("No such file"),
            "{m}"
        );
        assert_eq!(get_string(&i), missing.to_str().unwrap());
        assert_eq!(f().fmi3Reset.as_ref().unwrap()(i.c), OK);
    }
    assert_eq!(get_string_after_reset(&i), "");
    assert_eq!(set_string(&i, &beam("composite.json")), OK);
    i.start();
    assert_eq!(
        run(&i, 0, 3),
        run(&started(Some(&beam("composite.json"))), 0, 3)
    );
}

/// beam_file after fmi3Reset, read in Initialization Mode (getters are not allowed in
/// Instantiated); the instance is back in Instantiated.
fn get_string_after_reset(i: &Inst) -> String {
    unsafe {
        let enter = f().fmi3EnterInitializationMode.as_ref().unwrap();
        assert_eq!(enter(i.c, false, 0.0, 0.0, false, 0.0), OK);
        let s = get_string(i);
        assert_eq!(f().fmi3Reset.as_ref().unwrap()(i.c), OK);
        s
    }
}

/// A composite-beam state restores bit-identically, also serialized into another instance of
/// the same file; an instance of another beam refuses it with one line.
#[test]
fn fmu_states_carry_the_beam() {
    let file = beam("composite.json");
    let i = started(Some(&file));
    run(&i, 0, 5);
    let s = i.get_state();
    let bytes = i.serialize(s);
    let want = run(&i, 5, 5);
    assert_eq!(unsafe { f().fmi3SetFMUState.as_ref().unwrap()(i.c, s) }, OK);
    i.free_state(s);
    assert_eq!(run(&i, 5, 5), want);
    let other = started(Some(&file));
    let s = other.deserialize(&bytes).unwrap();
    assert_eq!(
        unsafe { f().fmi3SetFMUState.as_ref().unwrap()(other.c, s) },
        OK
    );
    other.free_state(s);
    assert_eq!(run(&other, 5, 5), want);
    let foreign = started(Some(&beam("table1_arm.json")));
    let s = foreign.deserialize(&bytes).unwrap();
    foreign.clear();
    assert_eq!(
        unsafe { f().fmi3SetFMUState.as_ref().unwrap()(foreign.c, s) },
        ERROR
    );
    let logs = foreign.logs();
    assert_eq!(logs.len(), 1, "{logs:?}");
    assert!(
        logs[0].1.contains("the FMU state was taken with beam_file"),
        "{logs:?}"
    );
    foreign.free_state(s);
}

/// A relative beam_file is looked up in resourcePath.
#[test]
fn a_relative_beam_file_is_found_in_the_resource_path() {
    let quiet = || Logger::new(None, ptr::null_mut(), c"t".into(), false);
    let mut a = Instance::new(quiet(), Options::default()).with_resources(Some(BEAMS.into()));
    let mut b = Instance::new(quiet(), Options::default());
    let bf = vr("beam_file");
    a.set_text(&[bf], &["composite.json"]).unwrap();
    b.set_text(&[bf], &[beam("composite.json").to_str().unwrap()])
        .unwrap();
    for i in [&mut a, &mut b] {
        i.enter_initialization_mode(None, 0.0, None).unwrap();
        i.exit_initialization_mode().unwrap();
        i.do_step(0.0, 0.05).unwrap();
    }
    let (mut x, mut y) = ([0.0], [0.0]);
    a.get(&[vr("tip_twist")], &mut x).unwrap();
    b.get(&[vr("tip_twist")], &mut y).unwrap();
    assert!(x[0] != 0.0 && x == y, "{x:?} {y:?}");
    let mut c = Instance::new(quiet(), Options::default());
    c.set_text(&[bf], &["composite.json"]).unwrap();
    c.enter_initialization_mode(None, 0.0, None).unwrap();
    let e = c.exit_initialization_mode().unwrap_err();
    assert!(e.message.contains("resources directory"), "{}", e.message);
}
