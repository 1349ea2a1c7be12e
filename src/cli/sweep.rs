//! Impact-velocity sweeps: one row per velocity, its columns declared once in [`COLUMNS`].
//!
//! The declaration says how each column is computed from a run ([`Summary`]); it drives the
//! rows, the CSV header, the plot, the README table (`flexarm tables`) and the Python sweep
//! over the FMU (`flexarm sweep --columns`, checked in as examples/python/sweep_columns.json).
//! No column depends on the output interval beyond round-off: peaks are taken over every
//! internal step, first times from the located transitions, end-of-run values at the stop
//! time.

use super::args::{ParamArgs, check_times};
use super::limits::Size;
use super::plot::{self, Curve, Panel};
use super::simulate::{output_getter, sampled};
use crate::fmi::variables::{self, Access, VarType, Variable};
use crate::physics::friction::TransitionKind;
use crate::physics::params::{Params, bound};
use crate::physics::simulator::{Derived, Outputs, Simulator};
use crate::physics::spatial::beam_file;
use crate::physics::spatial::mesh::SpatialBeam;
use std::path::Path;

/// How a sweep column is computed from one run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Summary {
    /// The run's impact velocity `impact_velocity` (m/s).
    Velocity,
    /// A calculated parameter of the variable table.
    Calculated(&'static str),
    /// The largest |value| of an output over the start and every internal step.
    PeakAbs(&'static str),
    /// The located time (s) of the first stick/slip transition of a kind: `slip` (a
    /// break-away in either direction) or `stick`; NaN if none.
    FirstEvent(&'static str),
    /// An output at the stop time.
    Final(&'static str),
    /// `ok`, or the error that stopped the run.
    Status,
}

/// One sweep column.
#[derive(Clone, Copy, Debug)]
pub struct Column {
    /// CSV column name.
    pub name: &'static str,
    /// How it is computed.
    pub summary: Summary,
    /// What it means.
    pub description: &'static str,
}

/// The sweep's columns, in CSV order.
pub const COLUMNS: &[Column] = &[
    Column {
        name: "v0",
        summary: Summary::Velocity,
        description: "Sphere velocity of the run",
    },
    Column {
        name: "restitution",
        summary: Summary::Calculated("restitution"),
        description: "Coefficient of restitution e",
    },
    Column {
        name: "contact_time",
        summary: Summary::Calculated("contact_time"),
        description: "Hertz contact time T_MH",
    },
    Column {
        name: "impulse",
        summary: Summary::Calculated("impulse"),
        description: "Impact impulse m_b (1 + e) |v0|",
    },
    Column {
        name: "peak_tip_deflection",
        summary: Summary::PeakAbs("tip_deflection"),
        description: "Largest |w(L)| over every internal step",
    },
    Column {
        name: "peak_root_moment",
        summary: Summary::PeakAbs("root_moment"),
        description: "Largest |EI w''(0)| over every internal step",
    },
    Column {
        name: "first_slip_time",
        summary: Summary::FirstEvent("slip"),
        description: "Located time of the first break-away of the hub; NaN if it never slips",
    },
    Column {
        name: "first_stick_time",
        summary: Summary::FirstEvent("stick"),
        description: "Located time of the first capture of the slipping hub; NaN if it never sticks again",
    },
    Column {
        name: "final_hub_angle",
        summary: Summary::Final("hub_angle"),
        description: "Hub angle at the stop time",
    },
    Column {
        name: "transitions",
        summary: Summary::Final("stick_slip_transitions"),
        description: "Stick/slip transitions up to the stop time",
    },
    Column {
        name: "dissipated_energy",
        summary: Summary::Final("dissipated_energy"),
        description: "Energy dissipated up to the stop time",
    },
    Column {
        name: "status",
        summary: Summary::Status,
        description: "ok, or the error that stopped the run (its other columns are then NaN)",
    },
];

impl Summary {
    /// The variable the summary reads, if any.
    pub fn variable(&self) -> Option<&'static Variable> {
        match *self {
            Summary::Calculated(n) | Summary::PeakAbs(n) | Summary::Final(n) => {
                Some(variables::by_name(n).expect("sweep columns name known variables"))
            }
            Summary::Velocity | Summary::FirstEvent(_) | Summary::Status => None,
        }
    }

    /// (kind, variable name) as in `flexarm sweep --columns`.
    pub fn kind(&self) -> (&'static str, Option<&'static str>) {
        match *self {
            Summary::Velocity => ("velocity", None),
            Summary::Calculated(n) => ("calculated", Some(n)),
            Summary::PeakAbs(n) => ("peak_abs", Some(n)),
            Summary::FirstEvent(n) => ("first_event", Some(n)),
            Summary::Final(n) => ("final", Some(n)),
            Summary::Status => ("status", None),
        }
    }
}

impl Column {
    /// SI unit ("1" dimensionless, "" for none).
    pub fn unit(&self) -> &'static str {
        match self.summary {
            Summary::Velocity => "m/s",
            Summary::FirstEvent(_) => "s",
            Summary::Status => "",
            s => s.variable().map_or("", |v| v.unit),
        }
    }

    /// Whether the values are integers.
    pub fn integer(&self) -> bool {
        matches!(self.summary, Summary::Final(_))
            && self
                .summary
                .variable()
                .is_some_and(|v| v.ty != VarType::Real)
    }
}

/// The CSV header.
pub fn header() -> String {
    COLUMNS.iter().map(|c| c.name).collect::<Vec<_>>().join(",")
}

/// The column declarations as JSON: name, unit, kind (velocity, calculated, peak_abs,
/// first_false, final, status), of (the variable) and description.
pub fn columns_json() -> serde_json::Value {
    COLUMNS
        .iter()
        .map(|c| {
            let (kind, of) = c.summary.kind();
            serde_json::json!({
                "name": c.name,
                "unit": c.unit(),
                "kind": kind,
                "of": of,
                "integer": c.integer(),
                "description": c.description,
            })
        })
        .collect()
}

/// The columns as a Markdown table (for the README, through `flexarm tables`).
pub fn markdown_columns() -> String {
    let mut s = String::from(
        "#### Sweep columns (`flexarm sweep`)\n\n| name | unit | computed as | description |\n|---|---|---|---|\n",
    );
    for c in COLUMNS {
        let unit = if c.unit().is_empty() { "-" } else { c.unit() };
        let how = match c.summary.kind() {
            (k, Some(of)) => format!("{k} `{of}`"),
            (k, None) => k.to_string(),
        };
        let desc = c.description.replace('|', "\\|");
        s.push_str(&format!("| `{}` | {unit} | {how} | {desc} |\n", c.name));
    }
    s.push('\n');
    s
}

/// One row of a sweep: the values in [`COLUMNS`] order (NaN for `status` and, after an error,
/// for everything but `v0`) and the error, if the run failed.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRow {
    /// Values, one per column.
    pub values: Vec<f64>,
    /// The error that stopped the run.
    pub error: Option<String>,
}

impl SweepRow {
    /// The value of column `name`.
    pub fn get(&self, name: &str) -> f64 {
        let i = COLUMNS
            .iter()
            .position(|c| c.name == name)
            .expect("a sweep column");
        self.values[i]
    }

    /// The row as CSV text, columns as [`COLUMNS`]; Reals in shortest round-trip form.
    pub fn csv(&self) -> String {
        let cells: Vec<String> = COLUMNS
            .iter()
            .zip(&self.values)
            .map(|(c, &x)| match c.summary {
                Summary::Status => match &self.error {
                    None => "ok".to_string(),
                    Some(e) => format!("\"{}\"", e.replace('"', "\"\"")),
                },
                _ if c.integer() && x.is_finite() => format!("{}", x as i64),
                _ => format!("{x:e}"),
            })
            .collect();
        cells.join(",")
    }
}

/// What a run needs to fill one column.
enum Fill {
    Set(f64),
    Peak(fn(&Outputs) -> f64),
    /// The first transition whose kind passes the test.
    FirstEvent(fn(TransitionKind) -> bool),
    Final(fn(&Outputs) -> f64),
    Nothing,
}

fn derived_getter(v: &Variable) -> fn(&Derived) -> f64 {
    match v.access {
        Access::Derived(get) => get,
        _ => panic!("sweep column of {}: not a calculated parameter", v.name),
    }
}

/// Simulates one impact velocity (of the spatial `beam`, or the planar arm for None) and
/// summarises it; an error is the row's status.
pub fn run_case(
    params: &Params,
    beam: Option<&SpatialBeam>,
    v0: f64,
    stop_time: f64,
    interval: f64,
) -> SweepRow {
    let mut values = vec![f64::NAN; COLUMNS.len()];
    let velocity = COLUMNS.iter().position(|c| c.summary == Summary::Velocity);
    let result = summarise(params, beam, v0, stop_time, interval, &mut values);
    if result.is_err() {
        values.iter_mut().for_each(|x| *x = f64::NAN);
    }
    if let Some(i) = velocity {
        values[i] = v0;
    }
    SweepRow {
        values,
        error: result.err(),
    }
}

fn summarise(
    params: &Params,
    beam: Option<&SpatialBeam>,
    v0: f64,
    stop_time: f64,
    interval: f64,
    values: &mut [f64],
) -> Result<(), String> {
    let mut p = params.clone();
    p.set("impact_velocity", v0).map_err(|e| e.to_string())?;
    p.validate().map_err(|e| e.to_string())?;
    let mut sim = Simulator::with_beam(p, beam).map_err(|e| e.to_string())?;
    let d = sim.derived();
    let fills: Vec<Fill> = COLUMNS
        .iter()
        .map(|c| match c.summary {
            Summary::Velocity => Fill::Set(v0),
            Summary::Calculated(_) => Fill::Set(derived_getter(c.summary.variable().unwrap())(&d)),
            Summary::PeakAbs(_) => Fill::Peak(output_getter(c.summary.variable().unwrap())),
            Summary::FirstEvent(kind) => Fill::FirstEvent(match kind {
                "slip" => |k| {
                    matches!(
                        k,
                        TransitionKind::SlipPositive | TransitionKind::SlipNegative
                    )
                },
                "stick" => |k| k == TransitionKind::Stick,
                _ => panic!("sweep column of the first event of an unknown kind {kind}"),
            }),
            Summary::Final(_) => Fill::Final(output_getter(c.summary.variable().unwrap())),
            Summary::Status => Fill::Nothing,
        })
        .collect();
    for (x, f) in values.iter_mut().zip(&fills) {
        *x = match f {
            Fill::Set(v) => *v,
            Fill::Peak(_) => 0.0,
            _ => f64::NAN,
        };
    }
    let mut observe = |o: &Outputs| {
        for (x, f) in values.iter_mut().zip(&fills) {
            if let Fill::Peak(get) = f {
                *x = x.max(get(o).abs());
            }
        }
    };
    observe(&sim.outputs());
    let mut each_step = |s: &Simulator| observe(&s.outputs());
    sampled(
        &mut sim,
        stop_time,
        interval,
        |_, _| Ok(()),
        Some(&mut each_step),
    )?;
    let end = sim.outputs();
    for (x, f) in values.iter_mut().zip(&fills) {
        match f {
            Fill::Final(get) => *x = get(&end),
            Fill::FirstEvent(test) => {
                let first = sim.transitions().iter().find(|t| test(t.kind));
                *x = first.map_or(f64::NAN, |t| t.time);
            }
            _ => {}
        }
    }
    Ok(())
}

/// Parses `START:STOP:COUNT` into COUNT evenly spaced velocities (m/s), ends included; a
/// single velocity (COUNT = 1) needs START = STOP, which it is.
pub fn parse_velocities(spec: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = spec.split(':').collect();
    let bad = || format!("--v0 expects START:STOP:COUNT, got '{spec}'");
    if parts.len() != 3 {
        return Err(bad());
    }
    let start: f64 = parts[0].trim().parse().map_err(|_| bad())?;
    let stop: f64 = parts[1].trim().parse().map_err(|_| bad())?;
    let count: usize = parts[2].trim().parse().map_err(|_| bad())?;
    if !start.is_finite() || !stop.is_finite() || count == 0 {
        return Err(format!(
            "--v0 {spec}: START and STOP must be finite and COUNT >= 1"
        ));
    }
    if count == 1 {
        if start != stop {
            return Err(format!(
                "--v0 {spec}: COUNT = 1 is the single velocity START, which needs STOP = START \
                 (--v0={start}:{start}:1), or COUNT >= 2 for START to STOP"
            ));
        }
        return Ok(vec![start]);
    }
    Ok((0..count)
        .map(|i| start + (stop - start) * i as f64 / (count - 1) as f64)
        .collect())
}

/// Runs every velocity on a pool of `jobs` threads (rayon), calling `progress` after each case.
/// The rows are in the order of `v0s` and do not depend on `jobs`: every case is an
/// independent, deterministic simulation.
pub fn run_sweep(
    params: &Params,
    beam: Option<&SpatialBeam>,
    v0s: &[f64],
    stop_time: f64,
    interval: f64,
    jobs: usize,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<SweepRow>, String> {
    use rayon::prelude::*;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| format!("thread pool: {e}"))?;
    Ok(pool.install(|| {
        v0s.par_iter()
            .map(|&v0| {
                let r = run_case(params, beam, v0, stop_time, interval);
                progress();
                r
            })
            .collect()
    }))
}

/// Options of `flexarm sweep`.
pub struct SweepArgs<'a> {
    /// START:STOP:COUNT.
    pub spec: &'a str,
    /// End time of each run (s).
    pub stop_time: f64,
    /// Communication interval (s).
    pub interval: f64,
    /// Worker threads.
    pub jobs: Option<i64>,
    /// CSV output.
    pub out: &'a Path,
    /// Plot output.
    pub plot: Option<&'a Path>,
    /// A spatial beam file (None: the planar arm).
    pub beam: Option<&'a Path>,
    /// Beyond the limits of [`super::limits`].
    pub force: bool,
}

/// `flexarm sweep`: writes every row, then fails if any run failed.
pub fn cmd_sweep(a: &SweepArgs, p: &ParamArgs) -> Result<(), String> {
    use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
    use std::io::{IsTerminal, Write};
    check_times(a.stop_time, a.interval)?;
    if let Some(path) = a.plot {
        plot::check_path(path)?;
    }
    let v0s = parse_velocities(a.spec)?;
    let jobs = match a.jobs {
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
        Some(j) if j >= 1 => usize::try_from(j).map_err(|e| format!("--jobs {j}: {e}"))?,
        Some(j) => return Err(format!("--jobs must be >= 1, got {j}")),
    };
    let params = p.load(None)?;
    let beam = a
        .beam
        .map(beam_file::load)
        .transpose()
        .map_err(|e| e.to_string())?;
    let runs = Size::run(a.stop_time, a.interval, params.internal_step).times(v0s.len() as u64);
    // one row per velocity
    Size {
        rows: v0s.len() as u64,
        ..runs
    }
    .check(
        &format!(
            "sweep of {} velocities, --stop-time {} --output-interval {} each (internal_step \
                 {} s)",
            v0s.len(),
            bound(a.stop_time),
            bound(a.interval),
            bound(params.internal_step)
        ),
        a.force,
    )?;
    // created before the runs, so that an unwritable path fails first
    let io = |e: std::io::Error| format!("{}: {e}", a.out.display());
    let mut file = std::fs::File::create(a.out).map_err(io)?;
    let bar = ProgressBar::new(v0s.len() as u64);
    if std::io::stderr().is_terminal() {
        bar.set_draw_target(ProgressDrawTarget::stderr());
        if let Ok(style) =
            ProgressStyle::with_template("{bar:40} {pos}/{len} velocities, {elapsed}")
        {
            bar.set_style(style);
        }
    } else {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    let rows = run_sweep(
        &params,
        beam.as_ref(),
        &v0s,
        a.stop_time,
        a.interval,
        jobs,
        &|| bar.inc(1),
    )?;
    bar.finish_and_clear();
    let mut text = header();
    text.push('\n');
    for r in &rows {
        text.push_str(&r.csv());
        text.push('\n');
    }
    file.write_all(text.as_bytes()).map_err(io)?;
    let failed: Vec<&SweepRow> = rows.iter().filter(|r| r.error.is_some()).collect();
    if let Some(path) = a.plot {
        plot_sweep(path, &rows, a.stop_time)?;
    }
    match failed.first() {
        None => {
            eprintln!(
                "wrote {} rows to {} (v0 {} to {} m/s, {} s each)",
                rows.len(),
                a.out.display(),
                v0s[0],
                v0s[v0s.len() - 1],
                a.stop_time
            );
            Ok(())
        }
        Some(first) => Err(format!(
            "{} of {} runs failed (status column of {}); the first, v0 = {}: {}",
            failed.len(),
            rows.len(),
            a.out.display(),
            first.get("v0"),
            first.error.as_deref().unwrap_or_default()
        )),
    }
}

/// One panel per numeric column against v0, points marked; the x axis spans every velocity,
/// those whose runs failed too, and the title counts the failed runs.
fn plot_sweep(path: &Path, rows: &[SweepRow], stop_time: f64) -> Result<(), String> {
    let v0 = COLUMNS
        .iter()
        .position(|c| c.summary == Summary::Velocity)
        .expect("a v0 column");
    let mut series = Vec::new();
    for (i, c) in COLUMNS.iter().enumerate() {
        if i == v0 || c.summary == Summary::Status {
            continue;
        }
        let (x, y): (Vec<f64>, Vec<f64>) = rows
            .iter()
            .map(|r| (r.values[v0], r.values[i]))
            .filter(|p| p.1.is_finite())
            .unzip();
        let label = match c.unit() {
            "" | "1" => c.name.to_string(),
            u => format!("{} ({u})", c.name),
        };
        series.push((label, x, y));
    }
    let panels: Vec<Panel> = series
        .iter()
        .map(|(label, x, y)| Panel {
            ylabel: label,
            curves: vec![Curve { legend: "", x, y }],
            markers: true,
            y_range: None,
        })
        .collect();
    let velocities: Vec<f64> = rows.iter().map(|r| r.values[v0]).collect();
    let failed = rows.iter().filter(|r| r.error.is_some()).count();
    let failed = match failed {
        0 => String::new(),
        f if f == rows.len() => format!(": all {f} runs failed (status column), nothing to plot"),
        f => format!(": {f} runs failed (status column), not plotted"),
    };
    plot::stacked_over(
        path,
        &format!(
            "flexarm sweep: {} velocities, {stop_time} s each{failed}",
            rows.len()
        ),
        "impact velocity v0 (m/s)",
        &velocities,
        &panels,
        &[],
    )?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

#[cfg(test)]
#[path = "sweep_tests.rs"]
mod tests;
