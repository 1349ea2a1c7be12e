//! `flexarm modes --beam FILE`: the modes of a spatial beam file, and `flexarm import-beamdyn`:
//! a BeamDyn blade as a beam file; a thin client of [`crate::physics::spatial`].

use super::args::{HubArg, ParamArgs};
use super::info::mode_count;
use crate::physics::modes::Hub;
use crate::physics::spatial::coriolis::modes_with_coriolis;
use crate::physics::spatial::mesh::Mesh;
use crate::physics::spatial::modes::{GROUPS, modes};
use crate::physics::spatial::rotating::{
    MAX_ROOT_STRAIN, SpinMatrices, max_hub_speed, modes_at_speed,
};
use crate::physics::spatial::{beam_file, beamdyn};
use std::path::Path;

/// Checks the hub speed `omega` (rad/s) of option `name` for the spatial beam `mesh`: finite,
/// and within the speed at which the centrifugal axial force strains the root section by 1 %.
pub(super) fn check_spatial_hub_speed(mesh: &Mesh, omega: f64, name: &str) -> Result<(), String> {
    if !omega.is_finite() {
        return Err(format!("{name} must be finite, got {omega}"));
    }
    let max = max_hub_speed(mesh, &SpinMatrices::new(mesh));
    if omega.abs() > max {
        return Err(format!(
            "{name} {omega} is out of range for this beam: allowed |OMEGA| <= {max:.4e} \
             rad/s, the speed at which the centrifugal axial force strains the root section by \
             {} % (the prestress is linear)",
            MAX_ROOT_STRAIN * 100.0
        ));
    }
    Ok(())
}

/// The first `count` modes of the beam in `file` with N = `elements` elements, the hub held
/// or free; the JSON has the keys of the planar `modes --json` (`shapes` holds each mode's
/// node displacements [x, y, z] of nodes 1..N in the hub frame) and per mode its `shares`.
/// With `hub_speed` (rad/s), the modes at that constant hub speed (linear centrifugal
/// prestress and spin softening; with `coriolis` the Coriolis coupling too) and the keys
/// `hub_speed_rad_s` and `coriolis`.
pub fn cmd_modes(
    file: &Path,
    hub: HubArg,
    count: i64,
    hub_speed: Option<f64>,
    coriolis: bool,
    p: &ParamArgs,
    json: bool,
) -> Result<(), String> {
    if coriolis && hub_speed.is_none() {
        return Err("--coriolis needs --hub-speed".into());
    }
    let params = p.load(None)?;
    let beam = beam_file::load(file)?;
    let n = params.elements as usize;
    let mesh = Mesh::new(&beam, n).map_err(|e| format!("{}: {e}", file.display()))?;
    // 6 DOFs per free node bound the count; massless DOFs have no finite mode
    let count = mode_count(count, 6 * n, params.elements)?;
    let (hub, name) = match hub {
        HubArg::Clamped => (Hub::Clamped, "clamped"),
        HubArg::Free => (Hub::Free, "free"),
    };
    let md = match hub_speed {
        None => modes(&mesh, params.hub_inertia, hub, count),
        Some(omega) => {
            check_spatial_hub_speed(&mesh, omega, "--hub-speed")?;
            if coriolis {
                modes_with_coriolis(&mesh, params.hub_inertia, hub, omega, count)
            } else {
                modes_at_speed(&mesh, params.hub_inertia, hub, omega, count)
            }
        }
    }
    .map_err(|e| e.to_string())?;
    if md.omega.len() < count {
        eprintln!(
            "flexarm: note: {} finite modes of the {count} asked for: the other DOFs carry no \
             mass (no rotary inertia)",
            md.omega.len()
        );
    }
    let hz = |w: &f64| w / (2.0 * std::f64::consts::PI);
    let element = "spatial Timoshenko (exact static, 6x6 compliance)";
    if json {
        let shares: Vec<serde_json::Value> = md
            .shares
            .iter()
            .map(|s| {
                GROUPS
                    .iter()
                    .zip(s)
                    .map(|(g, x)| ((*g).to_string(), serde_json::json!(x)))
                    .collect::<serde_json::Map<_, _>>()
                    .into()
            })
            .collect();
        let shapes: Vec<Vec<[f64; 3]>> = md
            .shapes
            .iter()
            .map(|s| s.chunks(6).skip(1).map(|c| [c[0], c[1], c[2]]).collect())
            .collect();
        let mut v = serde_json::json!({
            "beam": file.display().to_string(),
            "hub": name,
            "elements": params.elements,
            "element": element,
            "omega_rad_s": md.omega,
            "frequency_hz": md.omega.iter().map(hz).collect::<Vec<_>>(),
            "shares": shares,
            "shapes": shapes,
        });
        if let Some(omega) = hub_speed {
            v["hub_speed_rad_s"] = serde_json::json!(omega);
            v["coriolis"] = serde_json::json!(coriolis);
        }
        if hub == Hub::Free {
            v["hub_angle"] = serde_json::json!(md.hub_angle);
        }
        let text = serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?;
        return super::print(&(text + "\n"));
    }
    let speed = match hub_speed {
        Some(omega) => format!(" at hub speed {omega} rad/s"),
        None => String::new(),
    };
    let mut text = format!(
        "{} modes of {}, hub {name}{speed}, N = {} {element} elements\n",
        md.omega.len(),
        file.display(),
        params.elements
    );
    text += &format!(
        "{:>4} {:>16} {:>14} {:>10} {:>10} {:>10} {:>10}\n",
        "n", "omega (rad/s)", "f (Hz)", GROUPS[0], GROUPS[1], GROUPS[2], GROUPS[3]
    );
    for (i, (w, s)) in md.omega.iter().zip(&md.shares).enumerate() {
        text += &format!(
            "{:>4} {:>16.6} {:>14.6} {:>10.4} {:>10.4} {:>10.4} {:>10.4}\n",
            i + 1,
            w,
            hz(w),
            s[0],
            s[1],
            s[2],
            s[3]
        );
    }
    super::print(&text)
}

/// Imports the BeamDyn blade of the primary input file `primary` and writes it to `out` as a
/// beam file; prints what it holds and what of BeamDyn's files the beam does not use.
pub fn cmd_import_beamdyn(primary: &Path, out: &Path, hub_radius: f64) -> Result<(), String> {
    if !(hub_radius.is_finite() && hub_radius >= 0.0) {
        return Err(format!(
            "--hub-radius must be finite and >= 0, got {hub_radius}"
        ));
    }
    let mut import = beamdyn::import(primary)?;
    for p in import.beam.axis.iter_mut() {
        p.x += hub_radius;
    }
    let text = beam_file::to_json(&import.beam, &import.twist_deg)?;
    std::fs::write(out, text).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    let mut report = format!(
        "wrote {}: {} key points, {} stations, root hub at {hub_radius} m from the axis\nnot \
         used by the beam:\n",
        out.display(),
        import.beam.axis.len(),
        import.beam.stations.len()
    );
    let mut file = "";
    for (f, item) in &import.ignored {
        if f != file {
            file = f;
            report += &format!("  {file}:\n");
        }
        report += &format!("    {item}\n");
    }
    super::print(&report)
}
