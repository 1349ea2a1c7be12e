//! The spatial beam against the planar model and closed forms: the Table I arm as a beam file
//! reproduces the planar modes (hub held and free), uniform cantilevers converge to the exact
//! flap, lag, torsion and axial frequencies at the element's rates, a beam turned in space
//! keeps its frequencies, and the example beam files load.

use flexarm::physics::beam::{BeamModel, node_deflections};
use flexarm::physics::modes::{Hub, modes};
use flexarm::physics::params::Params;
use flexarm::physics::spatial::beam_file;
use flexarm::physics::spatial::mesh::{Mesh, Root, SpatialBeam};
use flexarm::physics::spatial::modes::{SpatialModes, modes as spatial_modes};
use flexarm::physics::spatial::properties::{MassProperties, StiffnessProperties};
use flexarm::physics::spatial::section::Section;
use nalgebra::{Rotation3, Vector3};
use std::path::Path;

pub(super) fn example(name: &str) -> SpatialBeam {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/beams")
        .join(name);
    beam_file::load(&path).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The modes whose kinetic energy is mostly in `group` (0 extension, 1 lag, 2 flap, 3 torsion).
pub(super) fn of_group(md: &SpatialModes, group: usize) -> Vec<usize> {
    (0..md.omega.len())
        .filter(|&k| md.shares[k][group] > 0.5)
        .collect()
}

/// The Table I arm as a beam file (shear-rigid, no lag rotary inertia; flap: the strip on
/// edge, EI2 = 625 EI3, with its rotary inertia) against the
/// planar model at the same N. Both solve the same lag matrices (the element's lag block is
/// the Hermite one to round-off); the planar dense solver's eigenvalue error is about
/// eps omega_max^2, below 1e-9 relative on omega_1 at these meshes, the spatial K^-1 M one
/// near round-off: 1e-9 relative. The in-plane modes have no out-of-plane motion (the planes
/// are exactly decoupled: round-off), the flap modes are those of the strip on edge (clamped), and the
/// shapes are the planar ones (eigenvector error eps / relative gap: 1e-7). At N = 6 the tip
/// has a rotary inertia, J_t in the planar model.
#[test]
fn table1_arm_reproduces_the_planar_modes() {
    let mut beam = example("table1_arm.json");
    for (n, tip_inertia) in [(15usize, 0.0), (6, 2e-4)] {
        // a tip inertia about z (lag) and, for flap = lag, the same about e2
        let tip = beam.tip_mass.as_mut().unwrap();
        tip.inertia =
            nalgebra::Matrix3::from_diagonal(&Vector3::new(0.0, tip_inertia, tip_inertia));
        let p = Params {
            elements: n as u32,
            tip_inertia,
            ..Params::default()
        };
        let model = BeamModel::new(&p);
        let mesh = Mesh::new(&beam, n).unwrap();
        for hub in [Hub::Clamped, Hub::Free] {
            let planar = modes(&model, hub, 2 * n).unwrap();
            let md = spatial_modes(&mesh, p.hub_inertia, hub, 6 * n).unwrap();
            let lag = of_group(&md, 1);
            let flap = of_group(&md, 2);
            assert_eq!(lag.len(), 2 * n, "{hub:?}");
            let mut worst: f64 = 0.0;
            for (j, &k) in lag.iter().enumerate() {
                let (w, want) = (md.omega[k], planar.omega[j]);
                worst = worst.max((w - want).abs() / want);
                let s = &md.shapes[k];
                let scale = s.iter().fold(0.0f64, |a, x| a.max(x.abs()));
                // the K^-1 M solver perturbs mu = 1 / omega^2 by about eps mu_max, which mixes
                // mode k with another group's mode j by eps mu_max / |mu_k - mu_j| (the
                // equal-frequency pairs, within 1e-9, are separated by the energy shares)
                let mu = |x: f64| 1.0 / (x * x);
                let gap = (0..md.omega.len())
                    .filter(|i| !lag.contains(i))
                    .map(|i| (mu(md.omega[i]) - mu(w)).abs())
                    .filter(|g| *g > 1e-9 * mu(w))
                    .fold(f64::MAX, f64::min);
                let round_off = 64.0 * f64::EPSILON * (mu(md.omega[0]) / gap + 1.0);
                for node in s.chunks(6) {
                    // u_z, theta_x, theta_y are out of the hub plane; u_x is extension
                    for i in [0, 2, 3, 4] {
                        assert!(
                            node[i].abs() <= round_off * scale,
                            "{hub:?} mode {k}: {node:?}"
                        );
                    }
                }
                if j < 4 {
                    let beam0 = usize::from(hub == Hub::Free);
                    let w_planar: Vec<f64> = node_deflections(&planar.shapes[j][beam0..]).collect();
                    for (node, wp) in s.chunks(6).skip(1).zip(&w_planar) {
                        assert!((node[1] - wp).abs() <= 1e-7 * scale, "{hub:?} mode {j}");
                    }
                    if hub == Hub::Free {
                        let theta = planar.shapes[j][0];
                        assert!((md.hub_angle[k] - theta).abs() <= 1e-7 * theta.abs());
                    }
                }
            }
            println!("N = {n}, {hub:?}: largest relative difference {worst:e}");
            assert!(worst <= 1e-9, "N = {n}, {hub:?}: {worst:e}");
            if hub == Hub::Clamped {
                // flap: the strip on edge (EI2 = E A b^2 / 12) with its rotary inertia
                // i22 = m b^2 / 12, which lowers mode n of the Euler-Bernoulli beam of EI2 by
                // a relative amount of order (lambda_n r / L)^2, r^2 = i22 / m
                assert_eq!(flap.len(), 2 * n);
                let (ei2, i22) = (1443.1781911564783, 5.683382206338467e-05);
                let flat = Params {
                    I: ei2 / p.E,
                    ..p.clone()
                };
                let bending = modes(&BeamModel::new(&flat), hub, 2 * n).unwrap();
                let (m, r2) = (p.mass_per_length(), i22 / p.mass_per_length());
                for (j, &k) in flap.iter().enumerate().take(6) {
                    let (x, y) = (bending.omega[j], md.omega[k]);
                    let lambda = p.L * (x * x * m / ei2).powf(0.25);
                    let bound = lambda * lambda * r2 / (p.L * p.L);
                    assert!(y < x && (x - y) / x <= bound, "flap {j}: {x} {y} {bound}");
                }
            }
        }
    }
}

/// A uniform steel strip (40 x 6 mm, 1 m), clamped.
fn strip(rotary: bool) -> (StiffnessProperties, MassProperties, f64) {
    let (e, g, rho, b, h): (f64, f64, f64, f64, f64) = (2.1e11, 8.1e10, 7850.0, 0.04, 0.006);
    let a = b * h;
    let (i2, i3) = (b * h.powi(3) / 12.0, h * b.powi(3) / 12.0);
    let j = b * h.powi(3) / 3.0 * (1.0 - 0.63 * h / b);
    let moments = if rotary {
        [rho * i2, rho * i3]
    } else {
        [0.0, 0.0]
    };
    (
        StiffnessProperties {
            ea: e * a,
            ga: None,
            gj: g * j,
            ei: [e * i2, e * i3],
            principal_axis: 0.0,
            tension_centre: [0.0; 2],
            shear_centre: [0.0; 2],
        },
        MassProperties {
            mass_per_length: rho * a,
            mass_centre: [0.0; 2],
            moments,
            mass_axis: 0.0,
        },
        1.0,
    )
}

/// The first three frequencies of `group` with N elements.
fn first_three(
    sp: &StiffnessProperties,
    mp: &MassProperties,
    l: f64,
    n: usize,
    group: usize,
) -> [f64; 3] {
    let section = Section::from_properties(sp, mp).unwrap();
    let mesh = Mesh::new(&SpatialBeam::straight(section, l, None, Root::Clamped), n).unwrap();
    let md = spatial_modes(&mesh, 0.0, Hub::Clamped, 6 * n).unwrap();
    let k = of_group(&md, group);
    [md.omega[k[0]], md.omega[k[1]], md.omega[k[2]]]
}

/// Observed orders of convergence log2(e_N / e_2N) at N = 4, 8, 16, 32 against the exact
/// frequencies, and the Richardson estimate from the two finest meshes.
fn check_convergence(name: &str, f: impl Fn(usize) -> [f64; 3], exact: [f64; 3], order: f64) {
    let meshes = [4usize, 8, 16, 32];
    let w: Vec<[f64; 3]> = meshes.iter().map(|&n| f(n)).collect();
    for m in 0..3 {
        let err: Vec<f64> = w.iter().map(|x| (x[m] - exact[m]) / exact[m]).collect();
        // the FE frequencies are upper bounds (consistent mass, conforming element)
        assert!(err.iter().all(|e| *e > 0.0), "{name} mode {m}: {err:?}");
        let p: Vec<f64> = err.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
        // the error expands in even powers of h: the observed order approaches the rate
        // from one side as the next term (relative size (omega_m h / c)^2) dies out; at the
        // finest pair it is within 0.15 of it
        let last = *p.last().unwrap();
        println!("{name} mode {}: errors {err:?}, orders {p:.3?}", m + 1);
        assert!((last - order).abs() < 0.15, "{name} mode {m}: orders {p:?}");
        // Richardson: removes the leading term, leaving one order h^2 smaller
        let (a, b) = (w[2][m], w[3][m]);
        let rich = b + (b - a) / (2f64.powf(order) - 1.0);
        let rich_err = ((rich - exact[m]) / exact[m]).abs();
        assert!(
            rich_err < 0.1 * err[3],
            "{name} mode {m}: {rich_err:e} vs {:e}",
            err[3]
        );
    }
}

/// Euler-Bernoulli flap and lag (beta_n L = 1.8751, 4.6941, 7.8548) at the cubic's h^4,
/// torsion (2n - 1) pi / 2 sqrt(GJ / (rho J)) / L and extension (2n - 1) pi / 2 sqrt(EA / m)
/// / L at the linear element's h^2.
#[test]
fn uniform_cantilever_converges_at_the_element_rates() {
    let (sp, mp, l) = strip(false);
    let beta = [
        1.875_104_068_711_961,
        4.694_091_132_974_175,
        7.854_757_438_237_613,
    ];
    let m = mp.mass_per_length;
    for (group, ei, name) in [(2, sp.ei[0], "flap"), (1, sp.ei[1], "lag")] {
        let exact = beta.map(|b| b * b * (ei / (m * l.powi(4))).sqrt());
        check_convergence(name, |n| first_three(&sp, &mp, l, n, group), exact, 4.0);
    }
    let quarter = |k: usize| (2 * k + 1) as f64 * std::f64::consts::PI / 2.0 / l;
    let exact = [0, 1, 2].map(|k| quarter(k) * (sp.ea / m).sqrt());
    check_convergence("extension", |n| first_three(&sp, &mp, l, n, 0), exact, 2.0);
    // torsion needs the polar mass moment: with rotary inertia (bending is then a Rayleigh
    // beam, which the torsion modes do not see)
    let (sp, mp, l) = strip(true);
    let polar = mp.moments[0] + mp.moments[1];
    let exact = [0, 1, 2].map(|k| quarter(k) * (sp.gj / polar).sqrt());
    check_convergence("torsion", |n| first_three(&sp, &mp, l, n, 3), exact, 2.0);
}

fn frequencies(beam: &SpatialBeam, n: usize, hub: Hub) -> Vec<f64> {
    let mesh = Mesh::new(beam, n).unwrap();
    spatial_modes(&mesh, 0.35, hub, 20).unwrap().omega
}

/// The composite beam (couplings, twist, tip mass), kinked in the hub plane, turned about z
/// (clamped and hub free: the hub axis is z) and tilted about y (clamped; the lag axis z x e1
/// then turns with the beam): the frequencies do not change beyond round-off.
#[test]
fn a_beam_turned_in_space_keeps_its_frequencies() {
    let mut beam = example("composite.json");
    beam.axis.push(Vector3::new(2.6, 0.5, 0.0));
    beam.twist.push(-8f64.to_radians());
    let turned = |beam: &SpatialBeam, r: Rotation3<f64>| SpatialBeam {
        axis: beam.axis.iter().map(|x| r * x).collect(),
        ..beam.clone()
    };
    for hub in [Hub::Clamped, Hub::Free] {
        let base = frequencies(&beam, 12, hub);
        let about_z = frequencies(
            &turned(&beam, Rotation3::from_axis_angle(&Vector3::z_axis(), 0.7)),
            12,
            hub,
        );
        for (a, b) in base.iter().zip(&about_z) {
            assert!((a - b).abs() <= 1e-10 * a, "{hub:?}: {a} {b}");
        }
    }
    // a straight beam tilted about y
    let mut straight = example("composite.json");
    straight.root = Root::Clamped;
    let base = frequencies(&straight, 10, Hub::Clamped);
    let tilted = frequencies(
        &turned(
            &straight,
            Rotation3::from_axis_angle(&Vector3::y_axis(), -0.4),
        ),
        10,
        Hub::Clamped,
    );
    for (a, b) in base.iter().zip(&tilted) {
        assert!((a - b).abs() <= 1e-10 * a, "{a} {b}");
    }
}

/// The example beam files load, and their modes are finite with shares summing to 1.
#[test]
fn example_beam_files_load_and_have_modes() {
    for (name, hub) in [
        ("table1_arm.json", Hub::Free),
        ("straight_isotropic.json", Hub::Clamped),
        ("composite.json", Hub::Free),
    ] {
        let beam = example(name);
        let md = spatial_modes(&Mesh::new(&beam, 10).unwrap(), 2e-3, hub, 8).unwrap();
        assert_eq!(md.omega.len(), 8, "{name}");
        assert!(md.omega.iter().all(|w| w.is_finite() && *w > 0.0));
        for s in &md.shares {
            assert!((s.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }
}

/// An L-shaped cantilever in the hub plane, a along x then b along y, loaded by P along z at
/// its tip: the first leg bends under P and twists under P b, the second bends under P, each
/// also shears. The tip deflects by `P (a^3 + b^3) / (3 EI_2) + P (a + b) / GA_3 + P a b^2 /
/// GJ` and turns by `P b^2 / (2 EI_2) + P a b / GJ` about x and `-P a^2 / (2 EI_2)` about y.
/// The element is exact in statics, so any mesh gives it to round-off: the kink's frames and
/// the assembly in the hub frame are checked with it.
#[test]
fn kinked_cantilever_is_exact_in_statics() {
    let (mut sp, mp, _) = strip(true);
    sp.ga = Some([3e8, 2e8]);
    let section = Section::from_properties(&sp, &mp).unwrap();
    let (a, b, p) = (0.7, 0.4, 25.0);
    let beam = SpatialBeam {
        axis: vec![
            Vector3::zeros(),
            Vector3::new(a, 0.0, 0.0),
            Vector3::new(a, b, 0.0),
        ],
        twist: vec![0.0; 3],
        stations: vec![flexarm::physics::spatial::mesh::Station { s: 0.0, section }],
        tip_mass: None,
        root: Root::Clamped,
    };
    let ga3 = sp.ga.unwrap()[1];
    let exact =
        p * (a.powi(3) + b.powi(3)) / (3.0 * sp.ei[0]) + p * (a + b) / ga3 + p * a * b * b / sp.gj;
    for n in [2usize, 7] {
        let mesh = Mesh::new(&beam, n).unwrap();
        let k = mesh.stiffness();
        let nf = mesh.dofs() - 6;
        let kff = k.view((6, 6), (nf, nf)).into_owned();
        let mut f = nalgebra::DVector::zeros(nf);
        f[nf - 4] = p;
        let d = kff.cholesky().unwrap().solve(&f);
        let tip = d[nf - 4];
        assert!(
            (tip - exact).abs() <= 1e-10 * exact,
            "N = {n}: {tip} {exact}"
        );
        // the tip does not move in the hub plane; it turns about x by the second leg's
        // bending and the first leg's twist, about y by the first leg's bending
        assert!(d[nf - 6].abs() <= 1e-10 * exact && d[nf - 5].abs() <= 1e-10 * exact);
        let theta_x = p * b * b / (2.0 * sp.ei[0]) + p * a * b / sp.gj;
        let theta_y = -p * a * a / (2.0 * sp.ei[0]);
        assert!(
            (d[nf - 3] - theta_x).abs() <= 1e-10 * theta_x,
            "{} {theta_x}",
            d[nf - 3]
        );
        assert!(
            (d[nf - 2] - theta_y).abs() <= 1e-10 * theta_y.abs(),
            "{} {theta_y}",
            d[nf - 2]
        );
        assert!(d[nf - 1].abs() <= 1e-10 * theta_x);
    }
}
