//! `flexarm campbell`: the first natural frequencies against a constant hub speed, with the
//! 1x speed line (the Campbell diagram), from the modes at speed of the physics layer: the
//! planar arm's, or with `--beam` a spatial beam's (with `--coriolis` the gyroscopic ones).

use super::args::{HubArg, ParamArgs, check_hub_speed};
use super::info::mode_count;
use super::limits::Size;
use super::plot::{self, Curve, Panel};
use super::spatial::check_spatial_hub_speed;
use crate::physics::beam::{BeamModel, RotationalMatrices};
use crate::physics::modes::{Hub, modes_at_speed};
use crate::physics::spatial::beam_file;
use crate::physics::spatial::coriolis::modes_with_coriolis;
use crate::physics::spatial::mesh::Mesh;
use crate::physics::spatial::rotating::modes_at_speed as spatial_at_speed;
use std::io::Write;
use std::path::Path;

/// What `flexarm campbell` computes and writes.
pub struct CampbellArgs<'a> {
    /// Largest hub speed (rad/s), > 0 and within [`crate::physics::modes::max_hub_speed`].
    pub max_speed: f64,
    /// Frequencies per speed, >= 1 (cut to 2 N with a note, as in `modes`).
    pub count: i64,
    /// Speeds from 0 to `max_speed`, ends included, >= 2.
    pub points: i64,
    /// Hub boundary condition.
    pub hub: HubArg,
    /// CSV file.
    pub out: &'a Path,
    /// Optional plot (.png or .svg).
    pub plot: Option<&'a Path>,
    /// A spatial beam file (None: the planar arm).
    pub beam: Option<&'a Path>,
    /// With `beam`: the Coriolis coupling.
    pub coriolis: bool,
    /// Beyond [`super::limits::MAX_ROWS`] speeds.
    pub force: bool,
}

/// The Campbell diagram: hub speeds (rad/s) and, per speed, the first `count` frequencies
/// (rad/s).
pub fn cmd_campbell(a: &CampbellArgs, p: &ParamArgs) -> Result<(), String> {
    if a.points < 2 {
        return Err(format!("--points must be >= 2, got {}", a.points));
    }
    if a.coriolis && a.beam.is_none() {
        return Err("--coriolis needs a spatial beam (--beam FILE)".into());
    }
    let params = p.load(None)?;
    Size {
        rows: a.points as u64,
        steps: 0,
    }
    .check(&format!("campbell --points {}", a.points), a.force)?;
    if let Some(path) = a.plot {
        plot::check_path(path)?;
    }
    let hub = match a.hub {
        HubArg::Clamped => Hub::Clamped,
        HubArg::Free => Hub::Free,
    };
    let n = a.points as usize;
    let speeds: Vec<f64> = (0..n)
        .map(|i| a.max_speed * i as f64 / (n - 1) as f64)
        .collect();
    let omega = match a.beam {
        None => {
            check_hub_speed("--max-speed", a.max_speed, &params, true)?;
            let model = BeamModel::new(&params);
            let count = mode_count(a.count, model.nb(), params.elements)?;
            let rotational = RotationalMatrices::new(&params, &model).ok_or(
                "campbell: the rotational terms are derived for the Euler-Bernoulli element \
                 only (shear_deformation is on)",
            )?;
            frequencies(&speeds, count, |s| {
                Ok(modes_at_speed(&model, &rotational, hub, s, count)?.omega)
            })?
        }
        Some(file) => {
            let beam = beam_file::load(file)?;
            let mesh = Mesh::new(&beam, params.elements as usize)
                .map_err(|e| format!("{}: {e}", file.display()))?;
            check_spatial_hub_speed(&mesh, a.max_speed, "--max-speed")?;
            let count = mode_count(a.count, 6 * params.elements as usize, params.elements)?;
            frequencies(&speeds, count, |s| {
                let md = if a.coriolis {
                    modes_with_coriolis(&mesh, params.hub_inertia, hub, s, count)
                } else {
                    spatial_at_speed(&mesh, params.hub_inertia, hub, s, count)
                };
                Ok(md.map_err(|e| e.to_string())?.omega)
            })?
        }
    };
    write_csv(a.out, &speeds, &omega)?;
    eprintln!("wrote {} speeds to {}", n, a.out.display());
    if let Some(path) = a.plot {
        plot_campbell(path, a, &speeds, &omega)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

/// The first `count` frequencies (rad/s) at each of `speeds` from `at(speed)`, by mode; an
/// error if a speed has fewer (a beam with massless DOFs).
fn frequencies(
    speeds: &[f64],
    count: usize,
    mut at: impl FnMut(f64) -> Result<Vec<f64>, String>,
) -> Result<Vec<Vec<f64>>, String> {
    let mut omega = vec![Vec::with_capacity(speeds.len()); count];
    for &s in speeds {
        let w = at(s)?;
        if w.len() < count {
            return Err(format!(
                "campbell: {} finite modes at {s} rad/s, {count} asked for (the other DOFs carry \
                 no mass): lower --count",
                w.len()
            ));
        }
        for (k, x) in w.iter().take(count).enumerate() {
            omega[k].push(*x);
        }
    }
    Ok(omega)
}

/// The frequencies and the 1x speed line against the speed. When the highest frequency is
/// above twice the band of the speeds (1.25 times the largest) and the lowest enters it, a
/// second panel shows that band, where the curves cross the 1x line (the critical speeds):
/// on one axis up to the highest frequency the crossings would be squeezed at the bottom.
fn plot_campbell(
    path: &Path,
    a: &CampbellArgs,
    speeds: &[f64],
    omega: &[Vec<f64>],
) -> Result<(), String> {
    let labels: Vec<String> = (1..=omega.len()).map(|k| format!("mode {k}")).collect();
    let curves = || -> Vec<Curve> {
        let mut c: Vec<Curve> = omega
            .iter()
            .zip(&labels)
            .map(|(y, legend)| Curve {
                legend,
                x: speeds,
                y,
            })
            .collect();
        c.push(Curve {
            legend: "1x hub speed",
            x: speeds,
            y: speeds,
        });
        c
    };
    let band = 1.25 * a.max_speed;
    let highest = omega.iter().flatten().fold(0.0f64, |m, &w| m.max(w));
    let lowest = omega[0].iter().fold(f64::INFINITY, |m, &w| m.min(w));
    let mut panels = vec![Panel::lines("natural frequency (rad/s)", curves())];
    if highest > 2.0 * band && lowest < band {
        panels.push(Panel {
            y_range: Some((0.0, band)),
            ..Panel::lines("natural frequency, zoomed (rad/s)", curves())
        });
    }
    let name = match a.hub {
        HubArg::Clamped => "clamped",
        HubArg::Free => "hub free, linearised about steady spin",
    };
    plot::stacked(
        path,
        &format!(
            "flexarm campbell: first {} frequencies, {name}",
            omega.len()
        ),
        "hub speed (rad/s)",
        &panels,
        &[],
    )
}

/// One row per speed: `hub_speed_rad_s, omega_1_rad_s, ..., omega_K_rad_s`.
fn write_csv(path: &Path, speeds: &[f64], omega: &[Vec<f64>]) -> Result<(), String> {
    let err = |e: std::io::Error| format!("{}: {e}", path.display());
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).map_err(err)?);
    let mut header = vec!["hub_speed_rad_s".to_string()];
    header.extend((1..=omega.len()).map(|k| format!("omega_{k}_rad_s")));
    writeln!(f, "{}", header.join(",")).map_err(err)?;
    for (i, s) in speeds.iter().enumerate() {
        let mut row = vec![format!("{s:e}")];
        row.extend(omega.iter().map(|w| format!("{:e}", w[i])));
        writeln!(f, "{}", row.join(",")).map_err(err)?;
    }
    f.flush().map_err(err)
}
