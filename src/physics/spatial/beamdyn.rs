//! A BeamDyn blade (OpenFAST) as a [`SpatialBeam`] (docs/beam-file.md, "Importing a BeamDyn
//! blade"). BeamDyn keeps a blade in two text files: the primary input file (the key points
//! and the initial twist of the member geometry, and `BldFile`, the blade file's name relative
//! to the primary file's folder) and the blade file (`station_total`, the damping, then per
//! station eta, a 6x6 stiffness and a 6x6 mass matrix). Only what the beam needs is read;
//! every other key is read past and named in [`Import::ignored`].
//!
//! BeamDyn's blade frame (IEC): z_r along the blade from root to tip, x_r flapwise (towards
//! the suction side, nominally downwind), y_r edgewise (towards the trailing edge). Its 6x6
//! order is (vector, vector) with components x, y, z: shear x, shear y, extension z, bending
//! about x, bending about y, torsion z; the mass acts on translations x, y, z then rotations
//! x, y, z. The import turns every vector by the proper rotation R, `v_flexarm = R v_beamdyn`:
//!
//! ```text
//! e1 = z_r (span -> hub x, radial)   e2 = -y_r (lag, in the hub plane)   e3 = x_r (flap -> hub z)
//! ```
//!
//! so that the flapwise direction is the hub axis and a positive hub rotation (about z) moves
//! the blade leading edge first. Each 6x6 matrix becomes `S = P S_bd P^T`, `P = diag(R, R)`.
//! BeamDyn's initial twist turns the section about -z_r (it stores `-initial_twist` and turns
//! about +z_r); flexarm's twist turns about +e1 = +z_r: the flexarm twist is `-initial_twist`
//! plus the angle between the two codes' untwisted section axes on a curved axis ([`delta`]).

use super::mesh::{MeshError, Root, SpatialBeam, Station, check_axis};
use super::openfast_input::{InputError, Text, leading_numbers};
use super::section::{Section, SectionError, checked_stiffness};
use nalgebra::{Matrix3, Matrix6, Vector3};
use std::path::Path;

/// flexarm's 6x6 index i takes BeamDyn's index `FROM[i]` with the sign `SIGN[i]`:
/// extension = extension z, shear 2 = -shear y, shear 3 = shear x, torsion = torsion z,
/// bending about 2 = -bending about y (flap), bending about 3 = bending about x (lag).
pub const FROM: [usize; 6] = [2, 1, 0, 5, 4, 3];
/// The signs of [`FROM`].
pub const SIGN: [f64; 6] = [1.0, -1.0, 1.0, 1.0, -1.0, 1.0];

/// R: BeamDyn's blade-frame components (x_r, y_r, z_r) to flexarm's (e1, e2, e3), and of the
/// key points to the hub frame (x radial, y in the hub plane, z the hub axis).
pub fn rotation() -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| if FROM[i] == j { SIGN[i] } else { 0.0 })
}

/// P = diag(R, R), the signed permutation of [`FROM`] and [`SIGN`].
pub fn permutation() -> Matrix6<f64> {
    Matrix6::from_fn(|i, j| if FROM[i] == j { SIGN[i] } else { 0.0 })
}

/// A BeamDyn 6x6 stiffness or mass matrix in flexarm's order and frame, `P S P^T`.
pub fn to_flexarm(s: &Matrix6<f64>) -> Matrix6<f64> {
    let p = permutation();
    p * s * p.transpose()
}

/// A key point of the member geometry table.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyPoint {
    /// kp_xr, kp_yr, kp_zr (m) in BeamDyn's blade frame.
    pub position: Vector3<f64>,
    /// initial_twist (deg), BeamDyn's sign.
    pub twist_deg: f64,
    /// Its line in the primary file.
    pub line: usize,
}

/// What the import reads of the primary file.
#[derive(Clone, Debug, PartialEq)]
pub struct Primary {
    /// The key points, root first.
    pub key_points: Vec<KeyPoint>,
    /// `BldFile`, unquoted, as written.
    pub blade_file: String,
    /// The keys read past, `name = value`.
    pub ignored: Vec<String>,
}

/// A station of the blade file, in BeamDyn's order and frame.
#[derive(Clone, Debug, PartialEq)]
pub struct BladeStation {
    /// eta, the arc-length fraction from the root.
    pub eta: f64,
    /// The 6x6 stiffness.
    pub stiffness: Matrix6<f64>,
    /// The 6x6 mass.
    pub mass: Matrix6<f64>,
    /// The lines of eta, of the stiffness's first row and of the mass's first row.
    pub lines: [usize; 3],
}

/// What the import reads of the blade file.
#[derive(Clone, Debug, PartialEq)]
pub struct Blade {
    /// The stations, eta from 0 to 1.
    pub stations: Vec<BladeStation>,
    /// The keys read past (the damping), `name = value`.
    pub ignored: Vec<String>,
}

/// An imported blade.
#[derive(Clone, Debug)]
pub struct Import {
    /// The beam, root `hub`.
    pub beam: SpatialBeam,
    /// Its twist per key point in degrees, which `beam.twist` is in radians (written as
    /// `twist_deg` so that the beam file parses back to the same twist).
    pub twist_deg: Vec<f64>,
    /// What BeamDyn's files hold that the beam does not use: (file, item), one item each.
    pub ignored: Vec<(String, String)>,
}

/// Reads the primary input file's text (`file` names it in the errors).
pub fn parse_primary(text: &str, file: &str) -> Result<Primary, InputError> {
    let t = Text::new(text, file);
    let table = "the GEOMETRY PARAMETER table";
    let (_, members) = t.count("member_total", 1, table)?;
    let (at, kp_total) = t.count("kp_total", 2, table)?;
    let mut i = at + 1;
    let mut sum = 0;
    for m in 1..=members {
        let what = format!("member {m} (its number and its count of key points)");
        let (_, row) = t.row(&mut i, 2, &what)?;
        sum += row[1].max(0.0) as usize;
    }
    if sum + 1 != kp_total + members {
        return Err(t.error(
            Some(at),
            format!(
                "kp_total = {kp_total}, but the members' key points ({sum}, one shared between \
                 neighbours) make {}",
                (sum + 1).saturating_sub(members)
            ),
        ));
    }
    for _ in 0..2 {
        if leading_numbers(t.lines.get(i).unwrap_or(&"")).len() >= 4 {
            return Err(t.error(
                Some(i),
                "expected the two header lines of the key-point table (kp_xr kp_yr kp_zr \
                 initial_twist, then the units), found numbers",
            ));
        }
        i += 1;
    }
    let mut key_points = Vec::with_capacity(kp_total);
    for k in 1..=kp_total {
        let what = format!("key point {k} of {kp_total} (kp_xr kp_yr kp_zr initial_twist)");
        let (line, p) = t.row(&mut i, 4, &what)?;
        key_points.push(KeyPoint {
            position: Vector3::new(p[0], p[1], p[2]),
            twist_deg: p[3],
            line: line + 1,
        });
    }
    let (at, name) = t
        .find("BldFile")
        .ok_or_else(|| t.error(None, "no line sets BldFile (the blade file's name)"))?;
    let blade_file = name.trim_matches('"').to_string();
    if blade_file.is_empty() {
        return Err(t.error(Some(at), "BldFile is empty"));
    }
    Ok(Primary {
        key_points,
        blade_file,
        ignored: t.ignored(&["member_total", "kp_total", "BldFile"]),
    })
}

/// Reads the blade file's text (`file` names it in the errors).
pub fn parse_blade(text: &str, file: &str) -> Result<Blade, InputError> {
    let t = Text::new(text, file);
    let (_, total) = t.count("station_total", 2, "the blade parameters")?;
    let header = t
        .lines
        .iter()
        .position(|l| l.to_ascii_lowercase().contains("distributed properties"))
        .ok_or_else(|| t.error(None, "missing table: no `Distributed Properties` line"))?;
    let mut ignored = t.ignored(&["station_total"]);
    let damp = t.find("damp_type").or_else(|| t.find("damp_flag"));
    if let Some(mu) = damp.and_then(|(d, _)| {
        (d + 1..header).find_map(|i| Some(leading_numbers(t.lines[i])).filter(|n| n.len() == 6))
    }) {
        ignored.push(format!("mu = {mu:?} (stiffness-proportional damping)"));
    }
    let mut stations: Vec<BladeStation> = Vec::with_capacity(total);
    let mut i = header + 1;
    for k in 1..=total {
        let (at, eta) = t.row(&mut i, 1, &format!("eta of station {k} of {total}"))?;
        let eta = eta[0];
        let (ks, stiffness) = t.matrix(&mut i, &format!("station {k}'s stiffness"))?;
        let (ms, mass) = t.matrix(&mut i, &format!("station {k}'s mass"))?;
        let bad = match stations.last() {
            None if eta != 0.0 => Some("the first station's eta must be 0 (the root)".into()),
            Some(last) if eta <= last.eta => Some(format!(
                "eta = {eta} does not follow station {}'s eta = {}: eta must increase",
                k - 1,
                last.eta
            )),
            _ if k == total && eta != 1.0 => Some(format!(
                "the last station's eta must be 1 (the tip), not {eta}"
            )),
            _ if eta > 1.0 => Some(format!("eta = {eta} is beyond the tip (1)")),
            _ => None,
        };
        if let Some(message) = bad {
            return Err(t.error(Some(at), message));
        }
        stations.push(BladeStation {
            eta,
            stiffness,
            mass,
            lines: [at + 1, ks + 1, ms + 1],
        });
    }
    Ok(Blade { stations, ignored })
}

/// The angle (rad) about the unit tangent `t` (hub frame) from flexarm's untwisted lag axis
/// e2 = unit(z x t) to BeamDyn's, -y_l with x_l = unit(y_r x t), y_l = t x x_l (BeamDyn's
/// untwisted section axes, y_r = -y in the hub frame). Zero when t has no component along
/// the hub's y or none along z (an axis curved in one plane).
pub fn delta(t: &Vector3<f64>) -> f64 {
    let e2 = Vector3::z().cross(t).normalize();
    let e3 = t.cross(&e2);
    let x_l = t.cross(&Vector3::y()).normalize();
    let lag = x_l.cross(t);
    lag.dot(&e3).atan2(lag.dot(&e2))
}

/// The names of the lines of key points `k` and `k + 1`.
fn segment(p: &Primary, k: usize) -> String {
    let (a, b) = (&p.key_points[k], &p.key_points[k + 1]);
    format!(
        "key points {} and {} (lines {} and {})",
        k + 1,
        k + 2,
        a.line,
        b.line
    )
}

/// The beam of the parsed files (`primary_file`, `blade_file` name them in the errors).
pub fn convert(
    p: &Primary,
    primary_file: &str,
    b: &Blade,
    blade_file: &str,
) -> Result<Import, InputError> {
    let error = |file: &str, line, message: String| InputError {
        file: file.to_string(),
        line,
        message,
    };
    let r = rotation();
    let kp = &p.key_points;
    for k in 1..kp.len() {
        if kp[k].position.z <= kp[k - 1].position.z {
            return Err(error(
                primary_file,
                Some(kp[k].line),
                format!(
                    "kp_zr = {} does not increase from key point {} (line {}): the axis must \
                     run outwards, as BeamDyn's section axes need",
                    kp[k].position.z,
                    k,
                    kp[k - 1].line
                ),
            ));
        }
    }
    let axis: Vec<Vector3<f64>> = kp.iter().map(|k| r * k.position).collect();
    let (_, tangents) = check_axis(&axis).map_err(|e| {
        let k = match e {
            MeshError::ZeroLength { segment } | MeshError::AlongZ { segment } => segment,
            _ => 0,
        };
        error(primary_file, None, format!("{}: {e}", segment(p, k)))
    })?;
    let last = tangents.len() - 1;
    let twist_deg: Vec<f64> = (0..kp.len())
        .map(|k| {
            let t = (tangents[k.saturating_sub(1)] + tangents[k.min(last)]).normalize();
            -kp[k].twist_deg + delta(&t).to_degrees()
        })
        .collect();
    let mut stations = Vec::with_capacity(b.stations.len());
    for (k, s) in b.stations.iter().enumerate() {
        let refuse = |name: &str, line: usize, e: SectionError| {
            let entry = match e {
                SectionError::NotSymmetric { row, col, .. }
                | SectionError::NotRigidSection { row, col, .. } => format!(
                    " (flexarm's [{row}][{col}] is BeamDyn's row {}, column {})",
                    FROM[row] + 1,
                    FROM[col] + 1
                ),
                _ => String::new(),
            };
            error(
                blade_file,
                Some(line),
                format!(
                    "station {} (eta = {}): flexarm refuses its {name} matrix: {e}{entry}",
                    k + 1,
                    s.eta
                ),
            )
        };
        let (c, m) = (to_flexarm(&s.stiffness), to_flexarm(&s.mass));
        checked_stiffness(&c).map_err(|e| refuse("stiffness", s.lines[1], e))?;
        let section = Section::from_matrices(&c, &m).map_err(|e| refuse("mass", s.lines[2], e))?;
        stations.push(Station { s: s.eta, section });
    }
    let mut ignored = vec![(
        primary_file.to_string(),
        "the members' cubic splines (flexarm joins the key points with straight segments)"
            .to_string(),
    )];
    ignored.extend(
        p.ignored
            .iter()
            .map(|x| (primary_file.to_string(), x.clone())),
    );
    ignored.extend(
        b.ignored
            .iter()
            .map(|x| (blade_file.to_string(), x.clone())),
    );
    Ok(Import {
        beam: SpatialBeam {
            axis,
            twist: twist_deg.iter().map(|x| x.to_radians()).collect(),
            stations,
            tip_mass: None,
            root: Root::Hub,
        },
        twist_deg,
        ignored,
    })
}

/// Reads the BeamDyn primary input file at `primary` and the blade file it names (relative
/// to the primary file's folder unless absolute), and converts them.
pub fn import(primary: &Path) -> Result<Import, InputError> {
    let read = |path: &Path| {
        std::fs::read_to_string(path).map_err(|e| InputError {
            file: path.display().to_string(),
            line: None,
            message: format!("cannot read: {e}"),
        })
    };
    let primary_name = primary.display().to_string();
    let p = parse_primary(&read(primary)?, &primary_name)?;
    let blade_path = primary
        .parent()
        .unwrap_or(Path::new(""))
        .join(&p.blade_file);
    let blade_name = blade_path.display().to_string();
    let b = parse_blade(&read(&blade_path)?, &blade_name)?;
    convert(&p, &primary_name, &b, &blade_name)
}

#[cfg(test)]
#[path = "beamdyn_tests.rs"]
mod tests;
