//! The arrow matrix of the slipping configuration: one dense hub row and column around the
//! banded beam block.

use super::band::{BandCholesky, SymBand};
use super::{FactorError, dot, positive_schur};

/// Solver for the "arrow" matrix `[[s, b^T], [b, B]]` of the slipping configuration: one dense
/// hub row and column around the banded beam block `B`. Uses the Schur complement
/// `s~ = s - b^T B^-1 b`, so each solve is one banded solve plus two dot products.
#[derive(Clone, Debug)]
pub struct ArrowSolver {
    /// Factor of the beam block B.
    pub block: BandCholesky,
    /// `y = B^-1 b`.
    y: Vec<f64>,
    /// The hub column b.
    b: Vec<f64>,
    /// Schur complement `s - b^T y`.
    schur: f64,
    /// `b^T y`, for solves with another hub diagonal.
    bty: f64,
}

impl ArrowSolver {
    /// Factors `[[s, b^T], [b, B]]` given the factor of `B`.
    pub fn new(s: f64, b: &[f64], block: BandCholesky) -> Result<Self, FactorError> {
        let mut y = b.to_vec();
        block.solve_in_place(&mut y);
        let bty = dot(b, &y);
        let schur = s - bty;
        positive_schur(schur)?;
        Ok(Self {
            block,
            y,
            b: b.to_vec(),
            schur,
            bty,
        })
    }

    /// Refactors for the beam block `a` and hub diagonal `s` in place, without allocating.
    pub fn refactor(&mut self, s: f64, a: &SymBand) -> Result<(), FactorError> {
        self.block.refactor(a)?;
        self.y.copy_from_slice(&self.b);
        self.block.solve_in_place(&mut self.y);
        self.bty = dot(&self.b, &self.y);
        self.schur = s - self.bty;
        positive_schur(self.schur)?;
        Ok(())
    }

    /// [`ArrowSolver::solve_in_place`] with the hub diagonal `s` in place of the factored one
    /// (the beam block and hub column unchanged).
    pub fn solve_with_diagonal(
        &self,
        s: f64,
        r_theta: f64,
        x_b: &mut [f64],
    ) -> Result<f64, FactorError> {
        let schur = s - self.bty;
        positive_schur(schur)?;
        Ok(self.solve_with_schur(schur, r_theta, x_b))
    }

    /// Solves for `(x_theta, x_B)`: `x_B` holds `r_B` on entry.
    pub fn solve_in_place(&self, r_theta: f64, x_b: &mut [f64]) -> f64 {
        self.solve_with_schur(self.schur, r_theta, x_b)
    }

    /// The solve with the Schur complement `schur` of the hub row.
    fn solve_with_schur(&self, schur: f64, r_theta: f64, x_b: &mut [f64]) -> f64 {
        // x_theta = (r_theta - y^T r_B) / s~ ;  x_B = B^-1 r_B - y x_theta
        let yr = dot(&self.y, x_b);
        let x_theta = (r_theta - yr) / schur;
        self.block.solve_in_place(x_b);
        for (xi, yi) in x_b.iter_mut().zip(&self.y) {
            *xi -= yi * x_theta;
        }
        x_theta
    }

    /// The hub column b this solver was built with.
    pub fn column(&self) -> &[f64] {
        &self.b
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::linalg::sample;

    #[test]
    fn arrow_solve_matches_product() {
        let a = sample(12, 3);
        let col: Vec<f64> = (0..12).map(|i| 0.3 + 0.1 * i as f64).collect();
        let s = 40.0;
        let solver = ArrowSolver::new(s, &col, a.cholesky().unwrap()).unwrap();
        let xt = 0.37;
        let xb: Vec<f64> = (0..12).map(|i| (i as f64).cos()).collect();
        // r = [s xt + col.xb ; col xt + A xb]
        let rt = s * xt + dot(&col, &xb);
        let mut rb = vec![0.0; 12];
        a.mul_vec(&xb, &mut rb);
        for i in 0..12 {
            rb[i] += col[i] * xt;
        }
        let got_t = solver.solve_in_place(rt, &mut rb);
        assert!((got_t - xt).abs() < 1e-13);
        for i in 0..12 {
            assert!((rb[i] - xb[i]).abs() < 1e-13);
        }
    }
}
