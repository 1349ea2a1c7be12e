//! `flexarm showcase`: the paper's cases as figures (and CSV files) in a folder.

use super::args::{ParamArgs, TimeArgs, check_times};
use super::limits::Size;
use super::simulate::{CsvRows, Trace, plot_runs, run};
use std::path::Path;

/// One curve of a figure: legend, CSV name suffix, parameter overrides.
type Curve = (&'static str, &'static str, &'static [(&'static str, f64)]);

/// One figure: file stem, title, curves.
type Figure = (&'static str, &'static str, &'static [Curve]);

const V195: (&str, f64) = ("impact_velocity", -1.95);

/// The paper's cases. A stem names the signed velocity, as the title does.
const FIGURES: &[Figure] = &[
    (
        "v0_-1.95",
        "impact at v0 = -1.95 m/s (Table I)",
        &[("v0 = -1.95 m/s", "", &[V195])],
    ),
    (
        "v0_-1.60",
        "impact at v0 = -1.60 m/s (Table I)",
        &[("v0 = -1.60 m/s", "", &[("impact_velocity", -1.60)])],
    ),
    (
        "fig8_dynamic_coulomb",
        "Fig. 8: v0 = -1.95 m/s with and without dynamic Coulomb friction",
        &[
            ("with Fd (= |Fs|)", "with_fd", &[V195]),
            (
                "without Fd (Fd = 0)",
                "without_fd",
                &[
                    V195,
                    ("dynamic_friction_pos", 0.0),
                    ("dynamic_friction_neg", 0.0),
                ],
            ),
        ],
    ),
    (
        "fig10_viscous",
        "Fig. 10: v0 = -1.95 m/s, viscous hub friction Fv = 0.002 and 0.008 N m s/rad",
        &[
            ("Fv = 0.002", "fv_0.002", &[V195]),
            (
                "Fv = 0.008",
                "fv_0.008",
                &[V195, ("viscous_friction", 0.008)],
            ),
        ],
    ),
];

/// `flexarm showcase`: STEM.png per figure and, with `csv`, STEM.csv (one curve) or
/// STEM_CASE.csv per curve.
pub fn cmd_showcase(
    out_dir: &Path,
    stop_time: f64,
    csv: bool,
    force: bool,
    p: &ParamArgs,
) -> Result<(), String> {
    let time = TimeArgs {
        stop_time,
        output_interval: 1e-3,
    };
    check_times(time.stop_time, time.output_interval)?;
    let base = p.load(None)?;
    let one = Size::run(time.stop_time, time.output_interval, base.internal_step);
    let runs: usize = FIGURES.iter().map(|f| f.2.len()).sum();
    let all = one.times(runs as u64);
    Size {
        rows: if csv { all.rows } else { 0 },
        ..all
    }
    .check(
        &format!(
            "showcase --stop-time {} ({runs} runs at 1e-3 s)",
            crate::physics::params::bound(time.stop_time)
        ),
        force,
    )?;
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let rows = one.rows;
    for (stem, title, curves) in FIGURES {
        let mut runs = Vec::new();
        for (legend, case, sets) in curves.iter() {
            let mut params = base.clone();
            for (name, value) in sets.iter() {
                params.set(name, *value).map_err(|e| e.to_string())?;
            }
            let name = if case.is_empty() {
                format!("{stem}.csv")
            } else {
                format!("{stem}_{case}.csv")
            };
            let path = out_dir.join(name);
            let mut file = if csv {
                Some(CsvRows::create(&path)?)
            } else {
                None
            };
            let mut trace = Trace::new(rows);
            run(params, time, |t, o| {
                trace.push(t, o);
                file.as_mut().map_or(Ok(()), |f| f.row(t, o))
            })?;
            if let Some(f) = file {
                f.finish()?;
            }
            runs.push((*legend, trace.finish()));
        }
        let refs: Vec<(&str, &Trace)> = runs.iter().map(|(l, t)| (*l, t)).collect();
        let path = out_dir.join(format!("{stem}.png"));
        plot_runs(&path, title, "time after impact (s)", &refs, &[])?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Titles carry the units of docs/variables.md (Fv in N m s/rad), every CSV name is unique.
    #[test]
    fn titles_carry_units_and_csv_names_are_unique() {
        let fig10 = FIGURES.iter().find(|f| f.0 == "fig10_viscous").unwrap();
        assert!(fig10.1.contains("N m s/rad"), "{}", fig10.1);
        let mut names: Vec<String> = FIGURES
            .iter()
            .flat_map(|(stem, _, curves)| curves.iter().map(move |c| format!("{stem}_{}", c.1)))
            .collect();
        let n = names.len();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), n);
    }
}
