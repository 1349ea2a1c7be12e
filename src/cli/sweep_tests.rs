use super::*;

#[test]
fn velocities_parse() {
    assert_eq!(parse_velocities("-2:-1:3").unwrap(), vec![-2.0, -1.5, -1.0]);
    assert_eq!(parse_velocities("-1.95:-1.95:1").unwrap(), vec![-1.95]);
    let e = parse_velocities("-1:-2:1").unwrap_err();
    assert!(e.contains("COUNT = 1") && e.contains("--v0=-1:-1:1"), "{e}");
    assert!(parse_velocities("-2:-1").is_err());
    assert!(parse_velocities("-2:-1:0").is_err());
    assert!(parse_velocities("a:b:3").is_err());
}

#[test]
fn rows_do_not_depend_on_jobs() {
    let p = Params::default();
    let v = parse_velocities("-2.0:-1.0:4").unwrap();
    let one = run_sweep(&p, None, &v, 0.3, 1e-3, 1, &|| {}).unwrap();
    let two = run_sweep(&p, None, &v, 0.3, 1e-3, 2, &|| {}).unwrap();
    for (a, b) in one.iter().zip(&two) {
        assert_eq!(a.csv(), b.csv());
    }
    assert_eq!(one[0].get("v0"), -2.0);
    assert!(one.iter().all(|r| r.get("peak_tip_deflection") > 0.0));
    assert!(one.iter().all(|r| r.csv().ends_with(",ok")));
}

#[test]
fn every_column_names_a_variable_of_its_kind() {
    for c in COLUMNS {
        match c.summary {
            Summary::Calculated(_) => {
                derived_getter(c.summary.variable().unwrap());
            }
            Summary::PeakAbs(_) | Summary::Final(_) => {
                output_getter(c.summary.variable().unwrap());
            }
            Summary::FirstEvent(kind) => assert!(matches!(kind, "slip" | "stick")),
            Summary::Velocity | Summary::Status => {}
        }
    }
    assert_eq!(header().split(',').count(), COLUMNS.len());
}

/// A failing run is a row with its error, the others are unaffected.
#[test]
fn a_failing_velocity_is_a_row_with_its_error() {
    let p = Params::default();
    let rows = run_sweep(&p, None, &[-1.95, -30.0], 0.01, 1e-3, 1, &|| {}).unwrap();
    assert!(rows[0].error.is_none());
    let e = rows[1].error.as_deref().unwrap();
    assert!(e.contains("impact_velocity = -30"), "{e}");
    assert_eq!(rows[1].get("v0"), -30.0);
    assert!(rows[1].get("restitution").is_nan());
    assert!(rows[1].csv().ends_with(&format!("\"{e}\"")));
}

/// The observer sees every internal step and changes nothing: the run's outputs are
/// bit-identical to an unobserved one, on the modal path (N = 15, 4 s at v0 = -1 m/s:
/// slip, stick and slip again) and on the banded one (N = 240).
#[test]
fn observing_every_step_changes_nothing() {
    for (elements, v0, stop) in [(15, -1.0, 4.0), (240, -1.95, 0.3)] {
        let p = Params {
            elements,
            impact_velocity: v0,
            ..Params::default()
        };
        let mut a = Simulator::new(p.clone()).unwrap();
        let mut b = Simulator::new(p.clone()).unwrap();
        let mut seen = 0u64;
        let mut count = |_: &Simulator| seen += 1;
        let h = 0.0125;
        sampled(&mut a, stop, h, |_, _| Ok(()), None::<&mut fn(&Simulator)>).unwrap();
        sampled(&mut b, stop, h, |_, _| Ok(()), Some(&mut count)).unwrap();
        assert_eq!(format!("{:?}", a.outputs()), format!("{:?}", b.outputs()));
        // the stop time is a multiple of h = 125 internal steps
        assert_eq!(seen, (stop / 1e-4_f64).round() as u64, "N = {elements}");
        if elements == 15 {
            assert!(b.transitions().len() >= 3, "{:?}", b.transitions());
        }
    }
}
