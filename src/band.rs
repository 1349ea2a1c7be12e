//! Symmetric banded matrices and their Cholesky factor.
//!
//! The beam block of every matrix in this model (M_BB, K_BB, C_BB and the Newmark effective
//! matrix) is symmetric with half-bandwidth 3: a cubic Hermite element couples the four DOFs
//! (w, w') of its two nodes. Storing only the lower band makes assembly, products and solves
//! O(N) instead of O(N^2) or O(N^3).

/// A symmetric `n x n` matrix with half-bandwidth `kd`, lower band stored row by row.
///
/// Entry (i, j) with `i - kd <= j <= i` lives at `data[i * (kd + 1) + (kd - (i - j))]`, so the
/// diagonal is the last slot of each row.
#[derive(Clone, Debug, PartialEq)]
pub struct SymBand {
    n: usize,
    kd: usize,
    data: Vec<f64>,
}

impl SymBand {
    /// A zero matrix of size `n` and half-bandwidth `kd`.
    pub fn zeros(n: usize, kd: usize) -> Self {
        Self {
            n,
            kd,
            data: vec![0.0; n * (kd + 1)],
        }
    }

    /// Matrix size.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Half-bandwidth.
    pub fn kd(&self) -> usize {
        self.kd
    }

    #[inline]
    fn idx(&self, i: usize, j: usize) -> usize {
        debug_assert!(j <= i && i - j <= self.kd);
        i * (self.kd + 1) + (self.kd - (i - j))
    }

    /// Entry (i, j); zero outside the band.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        if i - j > self.kd {
            0.0
        } else {
            self.data[self.idx(i, j)]
        }
    }

    /// Adds `v` to entries (i, j) and (j, i). Panics (a programming error) outside the band.
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        assert!(i - j <= self.kd, "entry ({i}, {j}) outside the band");
        let k = self.idx(i, j);
        self.data[k] += v;
    }

    /// `a * self + b * other` (same shape).
    pub fn combine(a: f64, x: &SymBand, b: f64, y: &SymBand) -> SymBand {
        assert_eq!((x.n, x.kd), (y.n, y.kd));
        SymBand {
            n: x.n,
            kd: x.kd,
            data: x
                .data
                .iter()
                .zip(&y.data)
                .map(|(p, q)| a * p + b * q)
                .collect(),
        }
    }

    /// `out = self * x`.
    pub fn mul_vec(&self, x: &[f64], out: &mut [f64]) {
        let (n, kd) = (self.n, self.kd);
        debug_assert!(x.len() == n && out.len() == n);
        out.fill(0.0);
        for i in 0..n {
            let row = &self.data[i * (kd + 1)..(i + 1) * (kd + 1)];
            let j0 = i.saturating_sub(kd);
            let mut s = row[kd] * x[i];
            for j in j0..i {
                let a = row[kd - (i - j)];
                s += a * x[j];
                out[j] += a * x[i];
            }
            out[i] += s;
        }
    }

    /// The quadratic form `x^T self x`.
    pub fn quad(&self, x: &[f64]) -> f64 {
        let (n, kd) = (self.n, self.kd);
        let mut s = 0.0;
        for i in 0..n {
            let row = &self.data[i * (kd + 1)..(i + 1) * (kd + 1)];
            let mut off = 0.0;
            for j in i.saturating_sub(kd)..i {
                off += row[kd - (i - j)] * x[j];
            }
            s += x[i] * (row[kd] * x[i] + 2.0 * off);
        }
        s
    }

    /// Dense copy (row-major `n * n`), for eigen-analysis and reference solves.
    pub fn to_dense(&self) -> Vec<f64> {
        let n = self.n;
        let mut d = vec![0.0; n * n];
        for i in 0..n {
            for j in i.saturating_sub(self.kd)..=i {
                let v = self.data[self.idx(i, j)];
                d[i * n + j] = v;
                d[j * n + i] = v;
            }
        }
        d
    }

    /// Banded Cholesky factor `L L^T = self`. Fails when the matrix is not positive definite.
    pub fn cholesky(&self) -> Result<BandCholesky, String> {
        let (n, kd) = (self.n, self.kd);
        let mut l = self.data.clone();
        let w = kd + 1;
        for i in 0..n {
            let j0 = i.saturating_sub(kd);
            for j in j0..=i {
                // L[i][j] = (A[i][j] - sum_k L[i][k] L[j][k]) / L[j][j], k in max(i,j)-kd.. j
                let mut s = l[i * w + (kd - (i - j))];
                let k0 = j0.max(j.saturating_sub(kd));
                for k in k0..j {
                    s -= l[i * w + (kd - (i - k))] * l[j * w + (kd - (j - k))];
                }
                if j == i {
                    if !s.is_finite() || s <= 0.0 {
                        return Err(format!(
                            "matrix is not positive definite (pivot {i} = {s:e})"
                        ));
                    }
                    l[i * w + kd] = s.sqrt();
                } else {
                    l[i * w + (kd - (i - j))] = s / l[j * w + kd];
                }
            }
        }
        Ok(BandCholesky { n, kd, l })
    }
}

/// Cholesky factor of a [`SymBand`]: solves in O(n kd) without allocating.
#[derive(Clone, Debug)]
pub struct BandCholesky {
    n: usize,
    kd: usize,
    l: Vec<f64>,
}

impl BandCholesky {
    /// Solves `A x = b` in place (`x` holds `b` on entry).
    pub fn solve_in_place(&self, x: &mut [f64]) {
        let (n, kd) = (self.n, self.kd);
        let w = kd + 1;
        debug_assert_eq!(x.len(), n);
        // forward: L y = b
        for i in 0..n {
            let row = &self.l[i * w..(i + 1) * w];
            let mut s = x[i];
            for k in i.saturating_sub(kd)..i {
                s -= row[kd - (i - k)] * x[k];
            }
            x[i] = s / row[kd];
        }
        // backward: L^T x = y
        for i in (0..n).rev() {
            let mut s = x[i];
            let k1 = (i + kd).min(n - 1);
            for (k, xk) in x.iter().enumerate().take(k1 + 1).skip(i + 1) {
                s -= self.l[k * w + (kd - (k - i))] * xk;
            }
            x[i] = s / self.l[i * w + kd];
        }
    }
}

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
}

impl ArrowSolver {
    /// Factors `[[s, b^T], [b, B]]` given the factor of `B`.
    pub fn new(s: f64, b: &[f64], block: BandCholesky) -> Result<Self, String> {
        let mut y = b.to_vec();
        block.solve_in_place(&mut y);
        let schur = s - dot(b, &y);
        if !schur.is_finite() || schur <= 0.0 {
            return Err(format!("hub Schur complement is not positive ({schur:e})"));
        }
        Ok(Self {
            block,
            y,
            b: b.to_vec(),
            schur,
        })
    }

    /// Solves for `(x_theta, x_B)`: `x_B` holds `r_B` on entry.
    pub fn solve_in_place(&self, r_theta: f64, x_b: &mut [f64]) -> f64 {
        // x_theta = (r_theta - y^T r_B) / s~ ;  x_B = B^-1 r_B - y x_theta
        let yr = dot(&self.y, x_b);
        let x_theta = (r_theta - yr) / self.schur;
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

/// Dot product.
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(n: usize, kd: usize) -> SymBand {
        let mut a = SymBand::zeros(n, kd);
        for i in 0..n {
            a.add(i, i, 10.0 + i as f64);
            for j in i.saturating_sub(kd)..i {
                a.add(i, j, 1.0 / (1.0 + (i + 2 * j) as f64));
            }
        }
        a
    }

    #[test]
    fn band_solve_matches_dense_product() {
        let a = sample(17, 3);
        let x: Vec<f64> = (0..17).map(|i| (i as f64 * 0.7).sin()).collect();
        let mut b = vec![0.0; 17];
        a.mul_vec(&x, &mut b);
        // dense product as an independent check of mul_vec
        let d = a.to_dense();
        for i in 0..17 {
            let s: f64 = (0..17).map(|j| d[i * 17 + j] * x[j]).sum();
            assert!((s - b[i]).abs() < 1e-13);
        }
        assert!((a.quad(&x) - dot(&x, &b)).abs() < 1e-12);
        let f = a.cholesky().unwrap();
        f.solve_in_place(&mut b);
        for i in 0..17 {
            assert!((b[i] - x[i]).abs() < 1e-13, "{i}");
        }
    }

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

    #[test]
    fn not_positive_definite_is_an_error() {
        let mut a = SymBand::zeros(3, 1);
        a.add(0, 0, 1.0);
        a.add(1, 1, -1.0);
        a.add(2, 2, 1.0);
        assert!(a.cholesky().is_err());
    }
}
