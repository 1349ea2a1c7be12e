//! The spatial beam at a constant hub speed (linear prestress, spin softening, no Coriolis):
//! the Table I arm file against the planar model's modes at speed, a uniform cantilever's
//! flap and lag frequencies against the independent shooting solution
//! (`tests/reference/rotating_frequencies.json`), and seed 000's curved and twisted beam at
//! 100 rad/s against the solid's Table 2 (`tests/reference/seed000_solid.json`).

use super::validation_spatial::{example, of_group};
use flexarm::physics::beam::{BeamModel, RotationalMatrices};
use flexarm::physics::modes::{Hub, modes_at_speed};
use flexarm::physics::params::Params;
use flexarm::physics::spatial::mesh::{Mesh, Root, SpatialBeam, TipMass};
use flexarm::physics::spatial::modes::modes_with_stiffness;
use flexarm::physics::spatial::properties::{MassProperties, StiffnessProperties};
use flexarm::physics::spatial::rotating::{SpinMatrices, modes_at_speed as spatial_at_speed};
use flexarm::physics::spatial::section::Section;
use nalgebra::{Matrix3, Vector3};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn reference(name: &str) -> serde_json::Value {
    let text = std::fs::read_to_string(root().join("tests/reference").join(name)).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// The Table I arm file (straight along x, no mass offsets or rotary inertia) at speed: its
/// axial force is exactly the planar S(x) = rho A (L^2 - x^2)/2 + M_t L (the chain is
/// statically determinate), its K_G on u2' the planar G (both integrate degree 6 exactly),
/// its softening on u2 the planar M_s. Both solve the same lag matrices, so the lag modes
/// agree to the solvers' round-off, 1e-9 relative as at rest, hub held and free.
#[test]
fn table1_arm_at_speed_reproduces_the_planar_modes() {
    let n = 15usize;
    let beam = example("table1_arm.json");
    let p = Params {
        elements: n as u32,
        ..Params::default()
    };
    let model = BeamModel::new(&p);
    let rotational = RotationalMatrices::new(&p, &model).unwrap();
    let mesh = Mesh::new(&beam, n).unwrap();
    for hub in [Hub::Clamped, Hub::Free] {
        for omega in [0.0, 1.0, 2.0, 5.0, 10.0] {
            let planar = modes_at_speed(&model, &rotational, hub, omega, 2 * n).unwrap();
            let md = spatial_at_speed(&mesh, p.hub_inertia, hub, omega, 6 * n).unwrap();
            let lag = of_group(&md, 1);
            assert_eq!(lag.len(), 2 * n, "{hub:?} {omega}");
            let worst = lag
                .iter()
                .zip(&planar.omega)
                .map(|(&k, want)| (md.omega[k] - want).abs() / want)
                .fold(0.0f64, f64::max);
            println!("Table I, {hub:?}, Omega = {omega}: largest lag difference {worst:e}");
            assert!(worst <= 1e-9, "{hub:?} {omega}: {worst:e}");
        }
    }
}

/// A uniform shear-rigid cantilever with EI = rho A = L = 1 (so lambda = Omega), no rotary
/// inertia (torsion massless, its modes dropped), EA = 1e8 (axial modes far above).
fn uniform(tip: f64) -> SpatialBeam {
    let sp = StiffnessProperties {
        ea: 1e8,
        ga: None,
        gj: 1.0,
        ei: [1.0, 1.0],
        principal_axis: 0.0,
        tension_centre: [0.0; 2],
        shear_centre: [0.0; 2],
    };
    let mp = MassProperties {
        mass_per_length: 1.0,
        mass_centre: [0.0; 2],
        moments: [0.0; 2],
        mass_axis: 0.0,
    };
    let section = Section::from_properties(&sp, &mp).unwrap();
    let tip_mass = (tip > 0.0).then(|| TipMass {
        mass: tip,
        inertia: Matrix3::zeros(),
        offset: Vector3::zeros(),
    });
    SpatialBeam::straight(section, 1.0, tip_mass, Root::Clamped)
}

/// First three flap and lag frequencies at speed lambda with N elements.
fn flap_lag(beam: &SpatialBeam, n: usize, lambda: f64) -> ([f64; 3], [f64; 3]) {
    let mesh = Mesh::new(beam, n).unwrap();
    let md = spatial_at_speed(&mesh, 0.0, Hub::Clamped, lambda, 6 * n).unwrap();
    let pick = |g: usize| {
        let k = of_group(&md, g);
        [md.omega[k[0]], md.omega[k[1]], md.omega[k[2]]]
    };
    (pick(2), pick(1))
}

/// Flap (stiffening only: u3 is along z) and lag (stiffening and softening) of the uniform
/// cantilever, with and without the tip mass M_t = rho A L, at lambda = 0, 1, 2, 5, 10,
/// against the shooting solution of the exact ODE (rtol 1e-12). The element is cubic in
/// bending, the error falls as h^4: at N = 32 it is a fifteenth of the change from N = 16
/// (Richardson) in the asymptotic range; the test allows a tenth of that change (an observed
/// order down to 3.5) plus 1e-10.
#[test]
fn uniform_cantilever_flap_and_lag_at_speed() {
    let r = reference("rotating_frequencies.json");
    for (key, tip) in [
        ("uniform_cantilever", 0.0),
        ("uniform_cantilever_tip_mass", 1.0),
    ] {
        let beam = uniform(tip);
        for (lambda, v) in r[key]["values"].as_object().unwrap() {
            let lambda: f64 = lambda.parse().unwrap();
            let (flap16, lag16) = flap_lag(&beam, 16, lambda);
            let (flap, lag) = flap_lag(&beam, 32, lambda);
            for (name, coarse, fine) in [("flapwise", flap16, flap), ("inplane", lag16, lag)] {
                for i in 0..3 {
                    let want = v[name][i].as_f64().unwrap();
                    let err = (fine[i] - want).abs();
                    let bound = (coarse[i] - fine[i]).abs() / 10.0 + 1e-10 * want;
                    println!(
                        "{key} lambda {lambda} {name} {}: {} vs {want}, error {err:.2e}, bound {bound:.2e}",
                        i + 1,
                        fine[i]
                    );
                    assert!(
                        err <= bound,
                        "{key} {lambda} {name} {i}: {err:e} > {bound:e}"
                    );
                }
            }
        }
    }
}

/// Frequencies (Hz) of the first `count` modes of `beam` with `n` elements at `omega` (rad/s).
fn hz_at(beam: &SpatialBeam, n: usize, omega: f64, count: usize) -> Vec<f64> {
    let mesh = Mesh::new(beam, n).unwrap();
    let md = spatial_at_speed(&mesh, 0.0, Hub::Clamped, omega, count).unwrap();
    md.omega
        .iter()
        .map(|w| w / (2.0 * std::f64::consts::PI))
        .collect()
}

/// Seed 000's Table 2: the curved and twisted beam at 100 rad/s about z against the solid's
/// linear prestress with spin softening, no Coriolis (`rotating_estimate`: the solid's full
/// stress geometric stiffness). Every shift within 5 % of the solid's shift plus the solid's
/// error bound at speed (`error_bound_hz`): 5 % is twice the beam's largest stiffness
/// difference from the solid at rest (2 x 0.86 % in frequency, rounded up), which the
/// prestress terms inherit; and the frequencies at speed within 1 % of the solid's, as at
/// rest. The numbers are printed.
#[test]
fn seed000_table2_shifts_at_100_rad_s() {
    let solid = reference("seed000_solid.json");
    let est = &solid["rotating_estimate"];
    let list = |key: &str| -> Vec<f64> {
        est[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (shift, at_speed) = (list("shift_hz"), list("converged_hz"));
    let error_bound = list("error_bound_hz");
    let beam = example("seed000_curved_twisted.json");
    let n = 180;
    let rest = hz_at(&beam, n, 0.0, 10);
    let spin = hz_at(&beam, n, 100.0, 10);
    for k in 0..10 {
        let s = spin[k] - rest[k];
        let abs = spin[k] / at_speed[k] - 1.0;
        println!(
            "mode {}: rest {:.3} Hz, at speed {:.3} Hz, shift {:.4} Hz, solid {:.4} Hz (ratio \
             {:.3}); at speed {:+.3} % from the solid",
            k + 1,
            rest[k],
            spin[k],
            s,
            shift[k],
            s / shift[k],
            abs * 100.0
        );
        let bound = 0.05 * shift[k] + error_bound[k];
        assert!(
            (s - shift[k]).abs() <= bound,
            "mode {}: shift {s} Hz, the solid's {} Hz",
            k + 1,
            shift[k]
        );
        assert!(abs.abs() <= 0.01, "mode {}: {spin:?}", k + 1);
    }
}

/// A beam pointing from r = 1 m inwards to r = 0.2 m is compressed by its centrifugal load
/// (Omega^2 0.48 kg m at the root, EI = 1 N m^2, L = 0.8 m): a uniform load of that total
/// buckles it at 7.84 EI / L^2, Omega ~ 5 rad/s (this load, larger near the root, later), so
/// at 20 rad/s the stiffness at speed is not positive definite and the modes are refused,
/// while at 1 rad/s they exist.
#[test]
fn a_compressed_beam_diverges_at_speed() {
    let mut beam = uniform(0.0);
    beam.axis = vec![Vector3::new(1.0, 0.0, 0.0), Vector3::new(0.2, 0.0, 0.0)];
    let mesh = Mesh::new(&beam, 16).unwrap();
    assert!(spatial_at_speed(&mesh, 0.0, Hub::Clamped, 1.0, 4).is_ok());
    let err = spatial_at_speed(&mesh, 0.0, Hub::Clamped, 20.0, 4).unwrap_err();
    assert_eq!(
        err,
        flexarm::physics::spatial::modes::SpatialModesError::NotPositiveDefiniteAtSpeed {
            hub_speed: 20.0
        }
    );
}

/// A beam with a swept tip (tests/reference/swept_tip.json, an independent geometrically
/// exact Timoshenko model by a helper who had not seen this code): 0.8 m radial, then 0.2 m
/// swept back by 30 deg in the hub plane, an aluminium strip 40 x 10 mm, hub held, at 0 to 50
/// rad/s. The reference's `linearised` variant is this model's physics (the centrifugal load
/// at the undeformed positions, the geometric stiffness of the linear solution's forces and
/// moments, spin softening and the propeller term, no Coriolis) but for the trapeze effect,
/// which a beam of rigid sections lacks; its `nonlinear` variant (about the deflected steady
/// state) differs by up to 0.17 Hz at 50 rad/s, beyond any linear model.
///
/// Without the trapeze term every mode agrees within the h^2 Richardson bound of N = 32 / 64
/// (1.5 |f_32 - f_64| / 3, as for the exact cantilevers), the reference's error estimate and
/// the term this model leaves out, the axial force on the axial gradient, of relative size
/// F1 / EA (at most rho A Omega^2 L^2 / (2 EA)) of the change with speed. With it, the modes
/// that twist are stiffer, by at most the trapeze stiffness against the torsional one,
/// F1 (I_p / A) / GJ, of the frequency (first order: half that).
#[test]
fn a_swept_tip_at_speed_matches_the_independent_linearised_model() {
    let reference = reference("swept_tip.json");
    let text = r#"{"axis": AXIS,
        "sections": [{"s": 0, "EA": 2.8e7, "GA2": 8666666.666666668, "GA3": 8666666.666666668,
                      "GJ": 292.04547664025, "EI2": 233.33333333333337, "EI3": 3733.333333333334,
                      "mass_per_length": 1.08, "mass_moment_2": 9.000000000000002e-06,
                      "mass_moment_3": 0.00014400000000000003}],
        "root": "clamped"}"#;
    let text = text.replace("AXIS", &reference["case"]["points_m"].to_string());
    let beam = flexarm::physics::spatial::beam_file::parse(&text).unwrap();
    let (rho_a, ea, gj, polar) = (1.08, 2.8e7, 292.04547664025, (9e-6 + 1.44e-4) / 1.08);
    let hz = |n: usize, omega: f64, trapeze: bool, count: usize| -> Vec<f64> {
        let mesh = Mesh::new(&beam, n).unwrap();
        let k = SpinMatrices::with_trapeze(&mesh, trapeze).stiffness_at_speed(&mesh, omega);
        let md = modes_with_stiffness(&mesh, &k, 0.0, Hub::Clamped, count).unwrap();
        md.omega
            .iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect()
    };
    let rest: Vec<f64> = reference["speeds"]["0"]["linearised"]["frequency_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    for (speed, case) in reference["speeds"].as_object().unwrap() {
        let omega: f64 = speed.parse().unwrap();
        let list = |key: &str| -> Vec<f64> {
            case["linearised"][key]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        };
        let (want, error) = (list("frequency_hz"), list("error_hz"));
        // the root axial force is at most rho A Omega^2 L^2 / 2, L = 1 m of arc
        let f1 = rho_a * omega * omega * 1.0f64.powi(2) / 2.0;
        let coarse = hz(32, omega, false, want.len());
        let fine = hz(64, omega, false, want.len());
        let with = hz(64, omega, true, want.len());
        for k in 0..want.len() {
            let bound = 1.5 * (coarse[k] - fine[k]).abs() / 3.0
                + error[k]
                + f1 / ea * (want[k] - rest[k]).abs();
            let trapeze = with[k] - fine[k];
            println!(
                "Omega {omega}: mode {}: {:.5} Hz against {:.5} ({:+.2e}, bound {bound:.1e}); \
                 trapeze {trapeze:+.2e} Hz",
                k + 1,
                fine[k],
                want[k],
                fine[k] - want[k]
            );
            assert!(
                (fine[k] - want[k]).abs() <= bound,
                "Omega {omega} mode {}: {} against {}",
                k + 1,
                fine[k],
                want[k]
            );
            assert!(
                trapeze >= -1e-9 * with[k] && trapeze <= f1 * polar / gj * with[k],
                "Omega {omega} mode {}: trapeze {trapeze}",
                k + 1
            );
        }
    }
}
