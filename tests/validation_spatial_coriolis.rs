//! The spatial beam's modes at a hub speed with the Coriolis coupling
//! (`physics::spatial::coriolis`): a massless beam with a tip mass against the closed-form
//! gyroscopic two-DOF system, the out-of-plane modes of a beam symmetric about the hub plane
//! untouched, and the limit Omega -> 0.

use flexarm::physics::modes::Hub;
use flexarm::physics::spatial::beam_file;
use flexarm::physics::spatial::coriolis::modes_with_coriolis;
use flexarm::physics::spatial::mesh::Mesh;
use flexarm::physics::spatial::modes::SpatialModes;
use flexarm::physics::spatial::rotating::{SpinMatrices, modes_at_speed};
use nalgebra::DMatrix;

/// A straight radial beam of 6x6 sections (stiffness diagonal, mass `mass_per_length` as a
/// lamina with second moments `i2`, `i3` when `rotary`) and a point tip mass, root on the hub.
fn radial_beam(
    mass_per_length: f64,
    tip: f64,
    rotary: bool,
) -> flexarm::physics::spatial::mesh::SpatialBeam {
    let m = mass_per_length;
    let r = if rotary { 1.0 } else { 0.0 };
    let (i2, i3) = (2e-5 * m * r, 5e-5 * m * r);
    let text = format!(
        r#"{{"axis": [[0.05, 0, 0], [1.05, 0, 0]],
            "sections": [{{"s": 0,
              "stiffness": [[2e6,0,0,0,0,0],[0,8e5,0,0,0,0],[0,0,8e5,0,0,0],[0,0,0,40,0,0],
                            [0,0,0,0,90,0],[0,0,0,0,0,300]],
              "mass": [[{m},0,0,0,0,0],[0,{m},0,0,0,0],[0,0,{m},0,0,0],[0,0,0,{},0,0],
                       [0,0,0,0,{i2},0],[0,0,0,0,0,{i3}]]}}],
            "tip_mass": {{"mass": {tip}}}, "root": "hub"}}"#,
        i2 + i3
    );
    beam_file::parse(&text).unwrap()
}

/// A beam of negligible mass (1e-12 kg/m against a tip mass of 0.8 kg) carrying a point mass m
/// at its tip, hub held, at Omega: only the tip's translations carry mass, so the modes are those of `m u'' + 2 Omega m z x u' + K_c u = 0`
/// with K_c the stiffness at speed (prestress and spin softening included) condensed onto the
/// tip's translations. In the hub plane, with K_c = [[k11, k12], [k12, k22]]:
/// `m^2 w^4 - m (k11 + k22 + 4 Omega^2 m) w^2 + k11 k22 - k12^2 = 0`; the flap mode
/// `w^2 = k33 / m` has no Coriolis force. The solver must give these to 1e-9 (the beam's
/// mass perturbs them by about 1e-12, the rest is the round-off of the condensation and of
/// the eigen-decomposition of a 12 N x 12 N matrix).
#[test]
fn a_tip_mass_on_a_massless_beam_is_the_gyroscopic_two_dof_system() {
    let (m, n) = (0.8, 10);
    let beam = radial_beam(1e-12, m, false);
    let mesh = Mesh::new(&beam, n).unwrap();
    for omega in [0.0, 20.0, 60.0] {
        let k_all = SpinMatrices::new(&mesh).stiffness_at_speed(&mesh, omega);
        let nf = mesh.dofs() - 6;
        let k = k_all.view((6, 6), (nf, nf)).into_owned();
        // condense onto the tip's (x, y, z): the last node's first three free DOFs
        let t: Vec<usize> = (nf - 6..nf - 3).collect();
        let o: Vec<usize> = (0..nf).filter(|i| !t.contains(i)).collect();
        let pick =
            |r: &[usize], c: &[usize]| DMatrix::from_fn(r.len(), c.len(), |i, j| k[(r[i], c[j])]);
        let (ktt, kto, koo) = (pick(&t, &t), pick(&t, &o), pick(&o, &o));
        let kc = &ktt - &kto * koo.cholesky().unwrap().solve(&kto.transpose());
        let (k11, k12, k22, k33) = (kc[(0, 0)], kc[(0, 1)], kc[(1, 1)], kc[(2, 2)]);
        let b = k11 + k22 + 4.0 * omega * omega * m;
        let disc = (b * b - 4.0 * (k11 * k22 - k12 * k12)).sqrt();
        let mut want = vec![
            ((b - disc) / (2.0 * m)).sqrt(),
            ((b + disc) / (2.0 * m)).sqrt(),
            (k33 / m).sqrt(),
        ];
        want.sort_by(f64::total_cmp);
        let md = modes_with_coriolis(&mesh, 0.0, Hub::Clamped, omega, 10).unwrap();
        println!("Omega {omega}: {:?} against {want:?}", md.omega);
        for (a, b) in md.omega.iter().zip(&want) {
            assert!((a - b).abs() <= 1e-9 * b, "Omega {omega}: {a} {b}");
        }
        assert!(
            md.omega[3] > 1e3 * want[2],
            "the beam's own modes lie far above"
        );
        for s in &md.shares {
            assert!((s.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }
}

/// A beam symmetric about the hub plane: the Coriolis force of a translation, 2 Omega z x u',
/// lies in the hub plane, and the section's rotary part couples torsion with the flap
/// rotation only, so every mode stays either in the plane (extension and lag) or out of it
/// (flap and torsion), to round-off. Without section rotary inertia the flap modes feel no
/// Coriolis force and equal the modes without it (1e-9, the two solvers' round-off), while
/// the in-plane modes move (the lag-extension coupling lowers the first lag mode). At Omega =
/// 0 every mode equals the symmetric solver's, hub held and hub free.
#[test]
fn coriolis_keeps_the_planes_apart_and_vanishes_at_rest() {
    for rotary in [true, false] {
        let beam = radial_beam(2.5, 0.3, rotary);
        let mesh = Mesh::new(&beam, 12).unwrap();
        for hub in [Hub::Clamped, Hub::Free] {
            let plain = modes_at_speed(&mesh, 0.05, hub, 0.0, 12).unwrap();
            let gyro = modes_with_coriolis(&mesh, 0.05, hub, 0.0, 12).unwrap();
            for (a, b) in gyro.omega.iter().zip(&plain.omega) {
                assert!((a - b).abs() <= 1e-9 * b, "{hub:?} at rest: {a} {b}");
            }
            let omega = 30.0;
            let plain = modes_at_speed(&mesh, 0.05, hub, omega, 12).unwrap();
            let gyro = modes_with_coriolis(&mesh, 0.05, hub, omega, 12).unwrap();
            for s in &gyro.shares {
                let in_plane = s[0] + s[1];
                assert!(!(1e-9..=1.0 - 1e-9).contains(&in_plane), "{hub:?}: {s:?}");
            }
            let flap = |md: &SpatialModes| -> Vec<f64> {
                md.omega
                    .iter()
                    .zip(&md.shares)
                    .filter(|(_, s)| s[2] > 0.5)
                    .map(|(w, _)| *w)
                    .collect()
            };
            let (pf, gf) = (flap(&plain), flap(&gyro));
            assert!(pf.len() >= 3, "{hub:?}: {pf:?}");
            if !rotary {
                for (a, b) in gf.iter().zip(&pf) {
                    assert!((a - b).abs() <= 1e-9 * b, "{hub:?} flap: {a} {b}");
                }
            }
            let lag = |md: &SpatialModes| {
                md.omega
                    .iter()
                    .zip(&md.shares)
                    .find(|(_, s)| s[1] > 0.5)
                    .map(|(w, _)| *w)
                    .unwrap()
            };
            let (a, b) = (lag(&gyro), lag(&plain));
            println!(
                "{hub:?}, rotary {rotary}: first lag mode {b} rad/s without Coriolis, {a} with"
            );
            assert!(a < b, "{hub:?}: {a} {b}");
        }
    }
}

/// Seed 000's curved and twisted beam at 100 rad/s about z: the change that the Coriolis
/// coupling makes to each of the ten modes against the same change in the independent 3D
/// solid model (`tests/reference/seed000_solid.json`, `rotating_coriolis`: its complex modes
/// with and without Coriolis on the 32-layer mesh). The bound is 5 % of the solid's change,
/// the allowance the prestress shifts get (twice the beam's largest stiffness difference from
/// the solid, rounded up), plus 0.01 Hz, about three times the solid mesh's own error on a
/// change of at most 1 Hz (its frequencies at rest are within 0.3 % of the converged ones).
#[test]
fn seed000_coriolis_changes_match_the_solid() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/reference/seed000_solid.json"
    );
    let solid: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let list = |key: &str| -> Vec<f64> {
        solid["rotating_coriolis"][key]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (without, with) = (
        list("frequency_without_coriolis_hz"),
        list("frequency_with_coriolis_hz"),
    );
    let beam = beam_file::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/beams/seed000_curved_twisted.json"
    )))
    .unwrap();
    let mesh = Mesh::new(&beam, 90).unwrap();
    let hz = |md: &SpatialModes| -> Vec<f64> {
        md.omega
            .iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect()
    };
    let plain = hz(&modes_at_speed(&mesh, 0.0, Hub::Clamped, 100.0, 10).unwrap());
    let gyro = hz(&modes_with_coriolis(&mesh, 0.0, Hub::Clamped, 100.0, 10).unwrap());
    for k in 0..10 {
        let (ours, theirs) = (gyro[k] - plain[k], with[k] - without[k]);
        println!(
            "mode {}: {:.3} Hz, Coriolis changes it by {ours:+.4} Hz, the solid by {theirs:+.4} Hz",
            k + 1,
            plain[k]
        );
        assert!(
            (ours - theirs).abs() <= 0.05 * theirs.abs() + 0.01,
            "mode {}: {ours} against {theirs}",
            k + 1
        );
    }
}
