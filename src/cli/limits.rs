//! How much a command writes and computes, checked before anything is written: beyond
//! [`MAX_ROWS`] rows or [`MAX_STEPS`] internal steps it stops and says how many it would take,
//! unless `--force` is given.

use crate::physics::step::newmark::split_interval;
use clap::Args;

/// Rows (of a CSV file, or of all the files of a command) above which a command asks for
/// `--force`: 2^20 = 1048576, the most rows a spreadsheet opens (Excel, LibreOffice Calc).
/// A `simulate` row of the default outputs has about 300 bytes, so that is about 300 MB.
pub const MAX_ROWS: u64 = 1 << 20;

/// Internal steps (summed over the runs of a command) above which it asks for `--force`:
/// 1e8, 1e4 s of the arm at the default internal step of 1e-4 s, hours of motion beyond the
/// seconds that an impact's transient lasts (the paper's cases: 4 s).
pub const MAX_STEPS: u64 = 100_000_000;

/// `--force`, shared by the commands that write rows.
#[derive(Args, Clone, Copy, Debug, Default)]
pub struct ForceArg {
    /// Run even beyond 2^20 = 1048576 rows or 1e8 internal steps (summed over the runs);
    /// without it such a command stops before it writes anything and says how many it would
    /// take.
    #[arg(long)]
    pub force: bool,
}

/// What a command writes and computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Size {
    /// Rows written.
    pub rows: u64,
    /// Internal steps taken.
    pub steps: u64,
}

impl Size {
    /// One run from 0 to `stop_time` sampled every `interval` with internal steps of `h` (s):
    /// a row at the start, after every communication step and at the stop time (as
    /// `simulate::sampled`), and the internal steps of every communication step (as the
    /// simulator splits it, at least one each). Saturates instead of overflowing.
    pub fn run(stop_time: f64, interval: f64, h: f64) -> Self {
        let (n, last) = split_interval(stop_time, interval);
        let per = |dt: f64| split_interval(dt, h).0;
        let steps = if last == interval {
            n.saturating_mul(per(interval))
        } else {
            (n - 1)
                .saturating_mul(per(interval))
                .saturating_add(per(last))
        };
        Self {
            rows: n.saturating_add(1),
            steps,
        }
    }

    /// `count` of these, e.g. the runs of a sweep (their rows and steps summed).
    pub fn times(self, count: u64) -> Self {
        Self {
            rows: self.rows.saturating_mul(count),
            steps: self.steps.saturating_mul(count),
        }
    }

    /// Ok within the limits or with `force`; else an error that says what `what` would write
    /// and compute, and the limits.
    pub fn check(&self, what: &str, force: bool) -> Result<(), String> {
        if force || (self.rows <= MAX_ROWS && self.steps <= MAX_STEPS) {
            return Ok(());
        }
        let (steps, step_limit) = if self.steps > 0 {
            (
                format!(" and take {} internal steps", self.steps),
                format!(" and {:e} internal steps", MAX_STEPS as f64),
            )
        } else {
            (String::new(), String::new())
        };
        Err(format!(
            "{what} would write {} rows{steps}, beyond the limits of {MAX_ROWS} rows{step_limit}: \
             pass --force to run it anyway",
            self.rows
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_count_rows_and_steps() {
        assert_eq!(
            Size::run(4.0, 1e-3, 1e-4),
            Size {
                rows: 4001,
                steps: 40_000
            }
        );
        // 1 s at 0.3 s: rows at 0, 0.3, 0.6, 0.9, 1; the last step of 0.1 s is 1000 steps
        assert_eq!(
            Size::run(1.0, 0.3, 1e-4),
            Size {
                rows: 5,
                steps: 3 * 3000 + 1000
            }
        );
        // an interval below the internal step: one step each
        assert_eq!(Size::run(1.0, 1e-6, 1e-4).steps, 1_000_000);
        assert_eq!(Size::run(1e9, 1e-12, 1e-4).rows, u64::MAX);
        assert!(Size::run(1e9, 1e-3, 1e-4).check("simulate", false).is_err());
        assert!(Size::run(1e9, 1e-3, 1e-4).check("simulate", true).is_ok());
        assert!(
            Size::run(4.0, 1e-3, 1e-4)
                .times(100)
                .check("", false)
                .is_ok()
        );
    }
}
