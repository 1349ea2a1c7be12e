//! What the `flexarm` command line accepts and refuses: parameter values and names, option
//! ranges, sizes, before anything is written. Errors go to stderr with exit code 2 and name
//! the option or parameter, its value and what is allowed.

use super::cli::{bin, fails, flexarm, ok_stdout, read_csv, tmp};

#[test]
fn bad_input_is_an_error_on_stderr() {
    for args in [
        vec!["impact", "--set", "L=-1"],
        vec!["impact", "--set", "elements=0"],
        vec!["impact", "--set", "zeta1=nan"],
        vec!["impact", "--set", "nonsense=1"],
        vec!["impact", "--params", "/nonexistent/params.json"],
        vec!["sweep", "--v0=-1:0", "--out", "/dev/null"],
        vec!["sweep", "--v0=-2:-1:2", "--out", "/nonexistent/sweep.csv"],
        vec!["simulate", "--out", "/nonexistent/run.csv"],
    ] {
        let out = flexarm(&args);
        assert!(!out.status.success(), "{args:?} should fail");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("error"), "{args:?}: {err}");
    }
    let err = String::from_utf8(flexarm(&["impact", "--set", "L=-1"]).stderr).unwrap();
    assert!(
        err.contains("L = -1") && err.contains("[0.01, 20]"),
        "{err}"
    );
}

#[test]
fn params_file_and_set_override() {
    let p = tmp("params.json");
    std::fs::write(&p, r#"{"elements": 6, "viscous_friction": 0.008}"#).unwrap();
    let v: serde_json::Value = serde_json::from_str(&ok_stdout(&[
        "modes",
        "--params",
        p.to_str().unwrap(),
        "--set",
        "elements=8",
        "--json",
    ]))
    .unwrap();
    assert_eq!(v["elements"], 8);
}

/// Only a JSON object of numbers is a parameter file.
#[test]
fn params_files_other_than_an_object_of_numbers_are_errors() {
    for (text, says) in [
        ("[1, 2]", "expected a JSON object"),
        (r#"{"L": {"v": 1}}"#, "L must be a number, got an object"),
        (r#"{"L": "0.5"}"#, "L must be a number, got a string"),
        (r#"{"elements": 2.5}"#, "elements"),
    ] {
        let p = tmp("bad_params.json");
        std::fs::write(&p, text).unwrap();
        let err = fails(&["modes", "--params", p.to_str().unwrap()]);
        assert!(err.contains(says), "{text}: {err}");
    }
}

/// Every parameter has a physical range, declared as min/max in modelDescription.xml; the
/// ranges admit a 5 cm steel stub with a 1 kg payload and a 10 m slewing beam.
#[test]
fn parameters_have_physical_ranges() {
    for set in ["impact_velocity=-1e9", "L=1e7", "E=1", "internal_step=10"] {
        let err = fails(&["impact", "--set", set]);
        assert!(err.contains("allowed ["), "{set}: {err}");
    }
    let xml = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    ))
    .unwrap();
    let params: Vec<&str> = xml
        .split("<ScalarVariable")
        .filter(|v| v.contains("causality=\"parameter\""))
        .collect();
    // the numeric parameters and the String beam_file
    assert_eq!(params.len(), flexarm::physics::params::PARAMS.len() + 1);
    for v in params.into_iter().filter(|v| !v.contains("<String")) {
        // a Boolean has its two values; every number has a range
        assert!(
            v.contains("<Boolean") || (v.contains(" min=\"") && v.contains(" max=\"")),
            "{v}"
        );
    }
    // a 5 cm steel stub (10 mm square section) with a 1 kg payload struck by a 10 g ball
    let stub = [
        "L=0.05",
        "E=2.1e11",
        "I=8.33e-10",
        "A=1e-4",
        "beam_mass=0.039",
        "tip_mass=1",
        "sphere_mass=0.01",
        "delta2=1.38e-12",
    ];
    // a 10 m aluminium slewing beam (100 x 50 mm tube) with a 5 kg payload and a big hub
    let boom = [
        "L=10",
        "E=7e10",
        "I=1.5e-6",
        "A=1e-3",
        "beam_mass=27",
        "tip_mass=5",
        "hub_inertia=2",
        "internal_step=1e-3",
    ];
    for case in [&stub[..], &boom[..]] {
        let out = tmp("range_case.csv");
        let mut args = vec![
            "simulate",
            "--stop-time",
            "0.1",
            "--out",
            out.to_str().unwrap(),
        ];
        for s in case {
            args.extend(["--set", s]);
        }
        ok_stdout(&args);
    }
}

/// --plot is checked before the run: nothing is written for an unsupported extension or a
/// missing folder; .svg and .png both work. Negative numbers are values.
#[test]
fn plot_paths_are_checked_first_and_negative_values_parse() {
    let out = tmp("noplot.csv");
    let _ = std::fs::remove_file(&out);
    let (jpg, bare) = (tmp("x.jpg"), tmp("x"));
    for plot in [
        jpg.to_str().unwrap(),
        bare.to_str().unwrap(),
        "/nonexistent/dir/x.png",
    ] {
        let err = fails(&["simulate", "--out", out.to_str().unwrap(), "--plot", plot]);
        assert!(err.contains("--plot"), "{plot}: {err}");
        assert!(!out.exists(), "{plot}: the CSV was written");
    }
    let err = fails(&[
        "sweep",
        "--v0=-2:-1:2",
        "--out",
        out.to_str().unwrap(),
        "--plot",
        tmp("s.gif").to_str().unwrap(),
    ]);
    assert!(
        err.contains("unsupported image format") && !out.exists(),
        "{err}"
    );
    for ext in ["svg", "png"] {
        let plot = tmp(&format!("sim.{ext}"));
        ok_stdout(&[
            "simulate",
            "--stop-time",
            "0.01",
            "--out",
            out.to_str().unwrap(),
            "--plot",
            plot.to_str().unwrap(),
        ]);
        let bytes = std::fs::read(&plot).unwrap();
        let head = String::from_utf8_lossy(&bytes[..8]).into_owned();
        assert!(
            head.contains(if ext == "svg" { "<svg" } else { "PNG" }),
            "{head}"
        );
    }
    for (args, says) in [
        (
            vec!["simulate", "--stop-time", "-1"],
            "stop time must be positive",
        ),
        (
            vec!["simulate", "--stop-time", "0"],
            "stop time must be positive",
        ),
        (
            vec!["simulate", "--output-interval", "-1e-3"],
            "output interval must be positive",
        ),
        (
            vec!["sweep", "--v0=-2:-1:2", "--stop-time", "-1"],
            "stop time must be positive",
        ),
        (
            vec!["sweep", "--v0=-2:-1:2", "--jobs", "-1"],
            "--jobs must be >= 1",
        ),
        (
            vec!["showcase", "--stop-time", "-1"],
            "stop time must be positive",
        ),
        (vec!["modes", "--count", "-1"], "--count must be >= 1"),
    ] {
        let mut a = args.clone();
        if a[0] != "modes" && a[0] != "showcase" {
            a.extend(["--out", out.to_str().unwrap()]);
        }
        let err = fails(&a);
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

/// modes --count: a count above the model's 2 N modes is cut with a note saying why; 0 is an
/// error. impact --json labels the DOFs of q_b, v_b.
#[test]
fn modes_count_limits_and_impact_dofs_are_explained() {
    let out = flexarm(&["modes", "--count", "1000", "--json"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success() && err.contains("cut to 30"), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["omega_rad_s"].as_array().unwrap().len(), 30);
    let err = fails(&["modes", "--count", "0"]);
    assert!(err.contains("--count must be >= 1"), "{err}");
    let v: serde_json::Value =
        serde_json::from_str(&ok_stdout(&["impact", "--set", "elements=4", "--json"])).unwrap();
    let dofs: Vec<&str> = v["beam_dofs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d.as_str().unwrap())
        .collect();
    assert_eq!(
        dofs,
        [
            "w_1", "slope_1", "w_2", "slope_2", "w_3", "slope_3", "w_4", "slope_4"
        ]
    );
    assert_eq!(v["q_b"].as_array().unwrap().len(), dofs.len());
}

/// `simulate --spin-up OMEGA,T`: bad arguments and an invalid combination are refused
/// before anything is written; a run drives the hub to OMEGA exactly, without friction, and
/// reports the centrifugal root tension OMEGA^2 (q L^2 / 2 + Mt L).
#[test]
fn simulate_spin_up() {
    let out = tmp("spin.csv");
    let o = out.to_str().unwrap();
    for (arg, why) in [
        ("4", "expected OMEGA,T"),
        ("4,x", "expected OMEGA,T"),
        ("4,0", "T finite and > 0"),
    ] {
        let err = fails(&["simulate", "--spin-up", arg, "--out", o]);
        assert!(err.contains(why), "--spin-up {arg}: {err}");
    }
    let err = fails(&[
        "simulate",
        "--spin-up",
        "4,15",
        "--set",
        "rotational_effects=1",
        "--set",
        "shear_deformation=1",
        "--out",
        o,
    ]);
    assert!(err.contains("rotational_effects"), "{err}");
    ok_stdout(&[
        "simulate",
        "--spin-up",
        "2,0.5",
        "--set",
        "rotational_effects=1",
        "--stop-time",
        "1",
        "--output-interval",
        "0.01",
        "--out",
        o,
    ]);
    let (header, rows) = read_csv(&out);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let last = rows.last().unwrap();
    assert!((last[col("hub_speed")] - 2.0).abs() <= 1e-12 * 2.0);
    assert!(
        rows.iter()
            .all(|r| r[col("friction_torque")] == 0.0 && r[col("stuck")] == 0.0)
    );
    let p = flexarm::Params::default();
    let s0 = p.beam_mass * p.L / 2.0 + p.tip_mass * p.L;
    let tension = last[col("axial_tension_root")];
    assert!((tension - 4.0 * s0).abs() <= 1e-12 * tension, "{tension}");
}

/// `--hub-speed` and `--max-speed` (and a spin-up's OMEGA) have a range: |Omega| up to the
/// speed at which the centrifugal root tension Omega^2 (q L^2 / 2 + Mt L) strains the beam by
/// 1 %; the error names the option, its value and the bound, and nothing is written. The
/// bound shown is allowed; a negative speed gives the modes of the positive one.
#[test]
fn hub_speeds_have_a_range() {
    let p = flexarm::Params::default();
    let s0 = p.beam_mass * p.L / 2.0 + p.tip_mass * p.L;
    let max = (0.01 * p.E * p.A / s0).sqrt();
    assert_eq!(flexarm::physics::modes::max_hub_speed(&p), max);
    assert!((max - 587.45).abs() < 0.01, "{max}");
    for speed in ["1e155", "-1e155", "587.5"] {
        let err = fails(&["modes", "--hub-speed", speed]);
        assert!(
            err.contains(&format!("--hub-speed {speed} is out of range"))
                && err.contains("|OMEGA| <= 587.4 rad/s")
                && err.contains("1 %"),
            "{err}"
        );
    }
    let out = tmp("campbell_range.csv");
    let _ = std::fs::remove_file(&out);
    let err = fails(&[
        "campbell",
        "--max-speed",
        "1e200",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        err.contains("--max-speed 1e200 is out of range") && err.contains("<= 587.4 rad/s"),
        "{err}"
    );
    assert!(!out.exists());
    // a heavier tip lowers the bound
    let err = fails(&["modes", "--hub-speed", "300", "--set", "tip_mass=1"]);
    assert!(err.contains("out of range"), "{err}");
    let omega = |speed: &str| -> serde_json::Value {
        let v: serde_json::Value =
            serde_json::from_str(&ok_stdout(&["modes", "--hub-speed", speed, "--json"])).unwrap();
        v["omega_rad_s"].clone()
    };
    assert_eq!(omega("-10"), omega("10"));
    assert!(omega("587.4")[0].as_f64().unwrap() > 0.0);
    let err = fails(&[
        "simulate",
        "--spin-up",
        "1e3,1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        err.contains("--spin-up OMEGA 1000 is out of range"),
        "{err}"
    );
}

/// `--spin-up OMEGA,T` needs T >= 10 internal steps; from there the hub angle after the ramp
/// is OMEGA (t - T / 2) to 1e-4 OMEGA h, also for a T that is no multiple of h (the error
/// falls as (h / T)^3). With prescribed_hub_motion = 0 given it contradicts itself.
#[test]
fn spin_up_needs_a_resolved_ramp_and_prescribed_motion() {
    let out = tmp("spin_edges.csv");
    let o = out.to_str().unwrap();
    let _ = std::fs::remove_file(&out);
    for spin in ["10,5e-5", "10,9.9e-4"] {
        let err = fails(&["simulate", "--spin-up", spin, "--out", o]);
        assert!(
            err.contains("shorter than 10 internal steps") && err.contains("T >= 0.001 s"),
            "{spin}: {err}"
        );
    }
    let p = tmp("prescribed_off.json");
    std::fs::write(&p, r#"{"prescribed_hub_motion": false}"#).unwrap();
    for given in [
        vec!["--set", "prescribed_hub_motion=0"],
        vec!["--params", p.to_str().unwrap()],
        vec![
            "--set",
            "prescribed_hub_motion=1",
            "--set",
            "prescribed_hub_motion=false",
        ],
    ] {
        let mut args = vec!["simulate", "--spin-up", "2,0.5", "--out", o];
        args.extend(given.iter());
        let err = fails(&args);
        assert!(
            err.contains("prescribed_hub_motion = 0 is given"),
            "{given:?}: {err}"
        );
    }
    assert!(!out.exists(), "nothing is written");
    // a finer internal step resolves a short ramp
    ok_stdout(&[
        "simulate",
        "--spin-up",
        "10,5e-5",
        "--set",
        "internal_step=1e-6",
        "--stop-time",
        "1e-3",
        "--out",
        o,
    ]);
    let (omega, ramp, h) = (2.0, 10.5e-4, 1e-4);
    ok_stdout(&[
        "simulate",
        "--spin-up",
        "2,10.5e-4",
        "--set",
        "prescribed_hub_motion=1",
        "--stop-time",
        "0.01",
        "--output-interval",
        "1e-3",
        "--out",
        o,
    ]);
    let (header, rows) = read_csv(&out);
    let col = |name: &str| header.iter().position(|c| c == name).unwrap();
    let last = rows.last().unwrap();
    let exact = omega * (last[col("time")] - ramp / 2.0);
    let err = (last[col("hub_angle")] - exact).abs();
    assert!(err <= 1e-4 * omega * h, "theta off by {err}");
}

/// stderr of a command that must be refused at once (exit code 2). A build that runs it
/// instead is stopped after 10 s, and its output removed, so that the test fails without
/// filling the disk.
fn refused_at_once(args: &[&str], output: &std::path::Path) -> String {
    let mut child = std::process::Command::new(bin())
        .args(args)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() && start.elapsed().as_secs() < 10 {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let ran = child.try_wait().unwrap().is_none();
    if ran {
        child.kill().unwrap();
    }
    let out = child.wait_with_output().unwrap();
    let written = output.exists();
    let _ = std::fs::remove_file(output);
    let _ = std::fs::remove_dir_all(output);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        !ran && !written,
        "{args:?} ran (wrote {written}) instead of stopping: {err}"
    );
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    err
}

/// A command that would write more than 2^20 rows or take more than 1e8 internal steps says
/// how many and stops before it writes anything, unless --force is given.
#[test]
fn runs_beyond_the_size_limits_need_force() {
    let out = tmp("huge.csv");
    let o = out.to_str().unwrap();
    let _ = std::fs::remove_file(&out);
    for (args, says) in [
        (
            vec!["simulate", "--stop-time", "1e9", "--out", o],
            "would write 1000000000001 rows and take 10000000000000 internal steps, beyond the \
             limits of 1048576 rows and 1e8 internal steps",
        ),
        (
            vec!["simulate", "--output-interval", "1e-12", "--out", o],
            "would write 4000000000001 rows",
        ),
        (
            vec!["simulate", "--stop-time", "1048.576", "--out", o],
            "would write 1048577 rows and take 10485760 internal steps",
        ),
        (
            // few rows, many steps
            vec![
                "simulate",
                "--stop-time",
                "2e4",
                "--output-interval",
                "100",
                "--out",
                o,
            ],
            "take 200000000 internal steps",
        ),
        (
            vec!["sweep", "--v0=-2:-1:3", "--stop-time", "1e9", "--out", o],
            "sweep of 3 velocities, --stop-time 1e9 --output-interval 0.001 each (internal_step \
             1e-4 s) would write 3 rows and take 30000000000000 internal steps",
        ),
        (
            vec![
                "sweep",
                "--v0=-2:-1:2",
                "--output-interval",
                "1e-12",
                "--out",
                o,
            ],
            "internal steps",
        ),
        (
            vec![
                "campbell",
                "--max-speed",
                "10",
                "--points",
                "2000000",
                "--out",
                o,
            ],
            "would write 2000000 rows, beyond the limits of 1048576 rows:",
        ),
    ] {
        let err = refused_at_once(&args, &out);
        assert!(
            err.contains(says) && err.contains("--force"),
            "{args:?}: {err}"
        );
    }
    let dir = tmp("huge_showcase");
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    let err = refused_at_once(&["showcase", "--stop-time", "1e6", "--out-dir", d], &dir);
    assert!(err.contains("--force"), "{err}");
}

/// `--params` takes what `--set` takes: a Boolean as true, false, 1 or 0, an integer in any
/// notation; 20.5 for an integer is refused by both, naming the parameter.
#[test]
fn params_files_take_what_set_takes() {
    let file = tmp("params_like_set.json");
    let modes = |args: &[&str]| -> serde_json::Value {
        let mut a = vec!["modes", "--json"];
        a.extend(args);
        serde_json::from_str(&ok_stdout(&a)).unwrap()
    };
    for (json, set) in [
        (r#"{"elements": 20.0}"#, "elements=20"),
        (r#"{"elements": 2e1}"#, "elements=2e1"),
        (r#"{"shear_deformation": 1}"#, "shear_deformation=true"),
        (r#"{"shear_deformation": 0}"#, "shear_deformation=false"),
    ] {
        std::fs::write(&file, json).unwrap();
        let by_file = modes(&["--params", file.to_str().unwrap()]);
        assert_eq!(by_file, modes(&["--set", set]), "{json}");
    }
    std::fs::write(&file, r#"{"rotational_effects": 1}"#).unwrap();
    ok_stdout(&["impact", "--params", file.to_str().unwrap()]);
    std::fs::write(&file, r#"{"elements": 20.5}"#).unwrap();
    for args in [
        vec!["modes", "--params", file.to_str().unwrap()],
        vec!["modes", "--set", "elements=20.5"],
    ] {
        let err = fails(&args);
        assert!(
            err.contains("parameter elements = 20.5 is invalid: allowed an integer in [1, 2000]"),
            "{args:?}: {err}"
        );
    }
}

/// An unknown parameter name gets the closest names, or the list of them all; an empty name
/// says so.
#[test]
fn unknown_parameter_names_get_suggestions() {
    for (set, says) in [
        ("l=1", "unknown parameter 'l': did you mean L?"),
        ("viscous_fricton=0.1", "did you mean viscous_friction?"),
        ("=3", "--set =3: empty parameter name"),
    ] {
        let err = fails(&["impact", "--set", set]);
        assert!(err.contains(says), "{set}: {err}");
    }
    let err = fails(&["impact", "--set", "foo=1"]);
    assert!(
        err.contains("unknown parameter 'foo': the parameters are"),
        "{err}"
    );
    for p in flexarm::physics::params::PARAMS {
        assert!(err.contains(p.name), "{} not listed: {err}", p.name);
    }
}

/// One rule for --count: above the model's 2 N modes it is cut with a note in `modes` and
/// `campbell` alike. A one-velocity sweep needs START = STOP; the required options of a sweep
/// are in its usage line.
#[test]
fn counts_and_velocity_ranges_follow_one_rule() {
    let out = tmp("campbell31.csv");
    let run = flexarm(&[
        "campbell",
        "--max-speed",
        "10",
        "--points",
        "2",
        "--count",
        "31",
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        run.status.success() && err.contains("--count 31 cut to 30"),
        "{err}"
    );
    let (header, _) = read_csv(&out);
    assert_eq!(header.len(), 31);
    let run = flexarm(&["modes", "--count", "31"]);
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        run.status.success() && err.contains("--count 31 cut to 30"),
        "{err}"
    );
    let err = fails(&["sweep", "--v0=-1:-2:1", "--out", out.to_str().unwrap()]);
    assert!(
        err.contains("COUNT = 1") && err.contains("--v0=-1:-1:1"),
        "{err}"
    );
    let help = ok_stdout(&["sweep", "--help"]);
    let usage = help.lines().find(|l| l.starts_with("Usage:")).unwrap();
    assert!(
        usage.contains("--v0 <START:STOP:COUNT>") && usage.contains("--out <OUT>"),
        "{usage}"
    );
    let err = fails(&["sweep", "--v0=-2:-1:2"]);
    assert!(err.contains("--out <OUT>"), "{err}");
    // --columns stays alone
    ok_stdout(&["sweep", "--columns"]);
}
