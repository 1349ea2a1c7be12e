use super::*;
use crate::physics::modes::Hub;
use crate::physics::spatial::beam_file;
use crate::physics::spatial::mesh::Mesh;
use crate::physics::spatial::modes::modes;
use crate::physics::spatial::openfast_input::number;

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/beamdyn");

fn data(name: &str) -> String {
    std::fs::read_to_string(format!("{DIR}/{name}")).unwrap()
}

fn test_blade() -> Import {
    import(&Path::new(DIR).join("blade_primary.dat")).unwrap()
}

/// `text` with its line `n` (1-based) replaced by `line`.
fn with_line(text: &str, n: usize, line: &str) -> String {
    let mut lines: Vec<&str> = text.lines().collect();
    lines[n - 1] = line;
    lines.join("\n") + "\n"
}

#[test]
fn the_test_files_are_read() {
    let p = parse_primary(&data("blade_primary.dat"), "p").unwrap();
    let positions: Vec<[f64; 4]> = p
        .key_points
        .iter()
        .map(|k| [k.position.x, k.position.y, k.position.z, k.twist_deg])
        .collect();
    assert_eq!(
        positions,
        [
            [0.0, 0.0, 0.0, 12.0],
            [0.0, 0.0, 1.0, 8.0],
            [0.03, 0.0, 2.0, 4.0],
            [0.1, 0.0, 3.0, -2.0]
        ]
    );
    assert_eq!(p.key_points[3].line, 28);
    assert_eq!(p.blade_file, "blade_props.dat");
    for key in [
        "rhoinf = 0",
        "quadrature = 1",
        "order_elem = 5",
        "PitchK = 20000000",
    ] {
        assert!(p.ignored.iter().any(|x| x == key), "{key}: {:?}", p.ignored);
    }
    assert!(p.ignored.iter().all(|x| !x.starts_with("kp_total")));
    let b = parse_blade(&data("blade_props.dat"), "b").unwrap();
    let eta: Vec<f64> = b.stations.iter().map(|s| s.eta).collect();
    assert_eq!(eta, [0.0, 0.4, 1.0]);
    let root = &b.stations[0];
    assert_eq!(root.lines, [14, 15, 22]);
    assert_eq!(root.stiffness[(2, 5)], 2.0e6);
    assert_eq!(root.stiffness[(4, 0)], -4.0e5);
    assert_eq!(root.mass[(0, 5)], -1.0);
    assert_eq!(b.stations[2].mass[(4, 3)], -0.025);
    for key in [
        "damp_type = 1",
        "n_modes = 2",
        "zeta = 0.01 0.02",
        "mu = [0.001, 0.001, 0.001, 0.0014, 0.0022, 0.0022] (stiffness-proportional damping)",
    ] {
        assert!(b.ignored.iter().any(|x| x == key), "{key}: {:?}", b.ignored);
    }
    assert_eq!(number("1.5D+03"), Some(1500.0));
}

/// R is a proper rotation that takes the span z_r to the hub's radial x and the flapwise
/// x_r to the hub axis z; P is its 6x6 of (vector, vector) pairs.
#[test]
fn the_rotation_is_proper_and_flap_is_the_hub_axis() {
    let r = rotation();
    assert_eq!(r.determinant(), 1.0);
    assert_eq!(r * Vector3::z(), Vector3::x());
    assert_eq!(r * Vector3::x(), Vector3::z());
    assert_eq!(r * Vector3::y(), -Vector3::y());
    assert_eq!(permutation(), super::super::mesh::rotation6(&r));
}

/// Each BeamDyn entry lands where its physics does in flexarm's order, with the sign of the
/// axes: y_r = -e2 and bending about y_r = -bending about e2 flip the sign of a term that
/// has one of them. The identity permutation fails every off-diagonal case.
#[test]
fn each_coupling_lands_in_its_flexarm_entry() {
    // (BeamDyn row, col) -> (flexarm row, col), sign; 0-based
    let cases = [
        ((2, 5), (0, 3), 1.0),  // extension-twist
        ((4, 5), (4, 3), -1.0), // flap bending-twist
        ((3, 5), (5, 3), 1.0),  // lag bending-twist
        ((0, 4), (2, 4), -1.0), // flap shear-flap bending
        ((1, 3), (1, 5), -1.0), // edge shear-lag bending
        ((2, 4), (0, 4), -1.0), // extension-flap bending
        ((2, 3), (0, 5), 1.0),  // extension-lag bending
        ((0, 0), (2, 2), 1.0),  // K_ShrFlp = GA3
        ((1, 1), (1, 1), 1.0),  // K_ShrEdg = GA2
        ((2, 2), (0, 0), 1.0),  // EA
        ((3, 3), (5, 5), 1.0),  // EI_Edg = EI3
        ((4, 4), (4, 4), 1.0),  // EI_Flp = EI2
        ((5, 5), (3, 3), 1.0),  // GJ
    ];
    for ((i, j), (fi, fj), sign) in cases {
        let mut s = Matrix6::zeros();
        s[(i, j)] = 1.0;
        s[(j, i)] = 1.0;
        let f = to_flexarm(&s);
        assert_eq!(f[(fi, fj)], sign, "BeamDyn ({i}, {j})");
        assert_eq!(f[(fj, fi)], sign);
        assert_eq!(f.abs().sum(), s.sum(), "BeamDyn ({i}, {j}) lands once");
    }
    // the test blade's root section, its couplings read in flexarm's entries
    let import = test_blade();
    let c = *import.beam.stations[0].section.stiffness().unwrap();
    assert_eq!(c[(0, 3)], 2.0e6);
    assert_eq!(c[(3, 4)], -2.5e5);
    assert_eq!(c[(2, 4)], 4.0e5);
    assert_eq!(c[(1, 5)], -1.0e6);
    // the mass centre (Xcm, Ycm) = (0.01, 0.02) m of BeamDyn is (x2, x3) = (-Ycm, Xcm)
    let [c2, c3] = import.beam.stations[0].section.mass_centre();
    assert!((c2 + 0.02).abs() < 1e-17 && (c3 - 0.01).abs() < 1e-17);
}

/// The independent check: the imported blade and the same blade written by hand as a
/// flexarm beam file (tests/data/beamdyn/blade_flexarm.json, from the physics of each entry)
/// are one beam. A signed permutation is exact in floating point, so the sections are equal
/// bit for bit and the modes agree to the round-off of the eigen solver on equal matrices.
#[test]
fn the_imported_blade_has_the_modes_of_the_hand_written_file() {
    let import = test_blade();
    let hand = beam_file::load(&Path::new(DIR).join("blade_flexarm.json")).unwrap();
    assert_eq!(import.beam.axis, hand.axis);
    assert_eq!(import.beam.twist, hand.twist);
    for (a, b) in import.beam.stations.iter().zip(&hand.stations) {
        assert_eq!((a.s, &a.section), (b.s, &b.section));
    }
    let omega = |beam: &SpatialBeam| {
        modes(&Mesh::new(beam, 12).unwrap(), 0.0, Hub::Clamped, 10)
            .unwrap()
            .omega
    };
    let (a, b) = (omega(&import.beam), omega(&hand));
    assert_eq!(a.len(), 10);
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() <= 1e-12 * y, "{x} {y}");
    }
}

/// The beam file written from an import parses back to the same beam.
#[test]
fn the_written_beam_file_parses_back_to_the_same_beam() {
    let import = test_blade();
    let text = beam_file::to_json(&import.beam, &import.twist_deg).unwrap();
    let back = beam_file::parse(&text).unwrap();
    assert_eq!(back.axis, import.beam.axis);
    assert_eq!(back.twist, import.beam.twist);
    assert_eq!(back.root, import.beam.root);
    assert_eq!(back.tip_mass, import.beam.tip_mass);
    assert_eq!(back.stations.len(), 3);
    for (a, b) in back.stations.iter().zip(&import.beam.stations) {
        assert_eq!((a.s, &a.section), (b.s, &b.section));
    }
}

/// The section axes of a straight blade swept edgewise and bent flapwise, twisted by 30 deg,
/// are BeamDyn's: x_l = unit(y_r x t), y_l = t x x_l, then turned about t by -initial_twist
/// (BeamDyn_Subs.f90, BD_ComputeIniNodalCrv), in the hub frame e1 = t, e2 = -y_l, e3 = x_l.
#[test]
fn the_section_axes_are_beamdyns_on_a_swept_and_bent_axis() {
    let text = with_line(
        &with_line(
            &data("blade_primary.dat"),
            21,
            "          3   kp_total        - Total number of key points (-)",
        ),
        22,
        "     1      3                 - Member number; Number of key points in this member",
    );
    let text = with_line(&text, 25, "0.0  0.0  0.0  30.0");
    let text = with_line(&text, 26, "0.2  -0.3  2.0  30.0");
    let text = with_line(&text, 27, "0.4  -0.6  4.0  30.0");
    let text = with_line(&text, 28, "---------------------- a comment line ------");
    let p = parse_primary(&text, "p").unwrap();
    let b = parse_blade(&data("blade_props.dat"), "b").unwrap();
    let import = convert(&p, "p", &b, "b").unwrap();
    let t_r = Vector3::new(0.2, -0.3, 2.0).normalize();
    let x0 = Vector3::y().cross(&t_r).normalize();
    let phi = -30f64.to_radians();
    let turn = |v: Vector3<f64>| v * phi.cos() + t_r.cross(&v) * phi.sin();
    let (x_l, y_l) = (turn(x0), turn(t_r.cross(&x0)));
    let r = rotation();
    let want = Matrix3::from_columns(&[r * t_r, -(r * y_l), r * x_l]);
    let mesh = Mesh::new(&import.beam, 2).unwrap();
    for frame in [
        mesh.elements[0].frame,
        mesh.elements[1].frame,
        mesh.tip_frame,
    ] {
        assert!((frame - want).amax() < 1e-14, "{frame} {want}");
    }
    // the two codes' untwisted axes differ here: without delta the frames would not match
    assert!(delta(&(r * t_r)).abs() > 0.01);
}

/// An old blade file (BeamDyn before modal damping: damp_flag and one damping table) is read.
#[test]
fn an_old_blade_file_is_read() {
    let new = data("blade_props.dat");
    let lines: Vec<&str> = new.lines().collect();
    let old = [
        &lines[..4],
        &["1   damp_flag  - Damping flag: 0: no damping; 1: damped"],
        &[" ------------- DAMPING COEFFICIENT -------"],
        &lines[6..9],
        &[" ------------- DISTRIBUTED PROPERTIES -------"],
        &lines[13..],
    ]
    .concat()
    .join("\n");
    let b = parse_blade(&old, "b").unwrap();
    assert_eq!(b.stations.len(), 3);
    assert!(b.ignored.iter().any(|x| x == "damp_flag = 1"));
    assert!(b.ignored.iter().any(|x| x.starts_with("mu = [0.001")));
}

/// Malformed files: each error names the file, the line and what is wrong.
#[test]
fn errors_name_the_file_and_the_line() {
    let primary = data("blade_primary.dat");
    let blade = data("blade_props.dat");
    let p_err = |text: &str| parse_primary(text, "p.dat").unwrap_err().to_string();
    let b_err = |text: &str| parse_blade(text, "b.dat").unwrap_err().to_string();
    let c_err = |p: &str, b: &str| {
        convert(
            &parse_primary(p, "p.dat").unwrap(),
            "p.dat",
            &parse_blade(b, "b.dat").unwrap(),
            "b.dat",
        )
        .unwrap_err()
        .to_string()
    };
    let cases = [
        (
            p_err(&with_line(&primary, 27, "0.03 0.0 2.0")),
            "p.dat:27: key point 3 of 4 (kp_xr kp_yr kp_zr initial_twist): 3 numbers, expected 4",
        ),
        (
            p_err(&with_line(&primary, 21, "   5  kp_total  - Total")),
            "p.dat:21: kp_total = 5, but the members' key points (4, one shared between \
             neighbours) make 4",
        ),
        (
            p_err(&with_line(&primary, 21, "   x  kp_total  - Total")),
            "p.dat:21: kp_total = x: expected a whole number >= 2",
        ),
        (
            p_err(&with_line(&primary, 21, "")),
            "p.dat: no line sets kp_total (the GEOMETRY PARAMETER table)",
        ),
        (
            p_err(&with_line(&primary, 23, "0.0 0.0 0.0 0.0")),
            "p.dat:23: expected the two header lines",
        ),
        (
            b_err(&with_line(&blade, 13, "------ Properties ------")),
            "b.dat: missing table: no `Distributed Properties` line",
        ),
        (
            b_err(&with_line(&blade, 29, "  0.0")),
            "b.dat:29: eta = 0 does not follow station 1's eta = 0: eta must increase",
        ),
        (
            b_err(&with_line(&blade, 44, "  0.9")),
            "b.dat:44: the last station's eta must be 1 (the tip), not 0.9",
        ),
        (
            b_err(&with_line(&blade, 17, "   0.0 0.0 1.0E+08 0.0 0.0")),
            "b.dat:17: row 3 of station 1's stiffness: 5 numbers, expected 6",
        ),
        (
            b_err(&with_line(&blade, 25, "0.0 0.0 -0.5 -0.05 NaN 0.0")),
            "b.dat:25: row 4 of station 1's mass: number 5 is not finite",
        ),
        (
            b_err(&blade.lines().take(40).collect::<Vec<_>>().join("\n")),
            "b.dat: the file ends before row 5 of station 2's mass",
        ),
        (
            c_err(&primary, &with_line(&blade, 15, "2.0E+07 0 0 0 -3.0E+05 0")),
            "b.dat:15: station 1 (eta = 0): flexarm refuses its stiffness matrix: stiffness \
             matrix is not symmetric: entries [4][2] and [2][4] differ (flexarm's [4][2] is \
             BeamDyn's row 5, column 1)",
        ),
        (
            c_err(&primary, &with_line(&blade, 22, "0.0 0 0 0 0 -1.0")),
            "b.dat:22: station 1 (eta = 0): flexarm refuses its mass matrix: mass matrix is not \
             that of a rigid section: entry [2][2] is 0e0, the translations and the mass centre \
             give 5e1",
        ),
        (
            c_err(&with_line(&primary, 27, "0.03 0.0 0.5 4.0"), &blade),
            "p.dat:27: kp_zr = 0.5 does not increase from key point 2 (line 26)",
        ),
    ];
    for (found, want) in cases {
        assert!(found.starts_with(want), "found: {found}\nwant:  {want}");
    }
    // the entry of a refused matrix is also named in BeamDyn's rows and columns (1-based)
    let found = c_err(&primary, &with_line(&blade, 22, "0.0 0 0 0 0 -1.0"));
    assert!(
        found.ends_with("(flexarm's [2][2] is BeamDyn's row 1, column 1)"),
        "{found}"
    );
}
