//! The modal basis's part of the rotating step ([`crate::physics::step::rotating`]): the
//! dense rotational matrix A_eta = Phi^T (M_s - G) Phi and its products, and views of the
//! diagonal operators and coordinates.

use super::{L, LANES, ModalBasis, ModalState, ModalStep};
use crate::physics::linalg::lanes::{Lanes, chunks, chunks_mut};
use crate::physics::linalg::multiversion::multiversion;
use crate::physics::linalg::{SymBand, dot};

impl ModalStep {
    /// 1 / s_i, h_i = g_i / s_i and sum_i g_i h_i.
    pub(crate) fn parts(&self) -> (&[f64], &[f64], f64) {
        (&self.inv_s, &self.h, self.gh)
    }
}

impl ModalState {
    /// eta, eta', eta'' (padded to the lanes).
    pub(crate) fn coords_mut(&mut self) -> (&mut [f64], &mut [f64], &mut [f64]) {
        (&mut self.eta, &mut self.rate, &mut self.acc)
    }
}

impl ModalBasis {
    /// Modes stored (a multiple of [`LANES`]) and the diagonal operators omega_i^2, c_i, g_i.
    pub(crate) fn diagonals(&self) -> (usize, &[f64], &[f64], &[f64]) {
        (self.np, &self.k, &self.c, &self.g)
    }

    /// Stores A_eta = Phi^T a Phi for the rotational terms.
    pub(crate) fn set_rotation(&mut self, a: &SymBand) {
        let (nb, np) = (self.nb, self.np);
        let mut rot = vec![0.0; np * np];
        let mut aphi = vec![0.0; nb];
        for j in 0..nb {
            a.mul_vec(&self.phi[j * np..j * np + nb], &mut aphi);
            for i in 0..nb {
                rot[i * np + j] = dot(&self.phi[i * np..i * np + nb], &aphi);
            }
        }
        // symmetric to the last bit, so that the products below are a quadratic form's
        for i in 0..nb {
            for j in 0..i {
                let m = 0.5 * (rot[i * np + j] + rot[j * np + i]);
                rot[i * np + j] = m;
                rot[j * np + i] = m;
            }
        }
        self.rotation = rot;
    }

    /// Whether [`ModalBasis::set_rotation`] has run.
    pub(crate) fn has_rotation(&self) -> bool {
        !self.rotation.is_empty()
    }

    multiversion! {
        /// `out = A_eta x` (np entries each).
        pub(crate) fn rotation_mul(&self, x: &[f64], out: &mut [f64]) -> () =
            rotation_mul_impl for ["avx512f" => rotation_mul_avx512, "avx" => rotation_mul_avx];
    }

    /// [`ModalBasis::rotation_mul`] for the baseline target.
    ///
    /// A_eta is symmetric: row j is column j, so out = sum_j x_j row_j. Each group of lanes
    /// sums the even and the odd rows apart (two independent chains) and adds them at the
    /// end, in a fixed order whatever the vector width and the path below.
    #[inline(always)]
    pub(crate) fn rotation_mul_impl(&self, x: &[f64], out: &mut [f64]) {
        let (nb, np) = (self.nb, self.np);
        let nc = np / LANES;
        let out = &mut chunks_mut::<LANES>(&mut out[..np])[..nc];
        let rows = chunks::<LANES>(&self.rotation[..nb * np]);
        let x = &x[..nb];
        match nc {
            1 => rotation_mul_fixed::<1>(rows, x, out),
            2 => rotation_mul_fixed::<2>(rows, x, out),
            3 => rotation_mul_fixed::<3>(rows, x, out),
            4 => rotation_mul_fixed::<4>(rows, x, out),
            _ => rotation_mul_general(rows, x, out),
        }
    }

    /// (eta^T A_eta eta, eta'^T A_eta eta) from packed coordinates, without scratch: q^T A q
    /// and q^T A v of the physical state.
    pub(crate) fn rotation_forms(&self, packed: &[f64]) -> (f64, f64) {
        let np = self.np;
        let (eta, rate) = (&packed[..np], &packed[np..2 * np]);
        let (mut p, mut p_qv) = (0.0, 0.0);
        for i in 0..self.nb {
            let ai = dot(&self.rotation[i * np..(i + 1) * np], eta);
            p += eta[i] * ai;
            p_qv += rate[i] * ai;
        }
        (p, p_qv)
    }
}

/// [`ModalBasis::rotation_mul_impl`] for any number of groups of lanes per row
/// (`out.len()`): the group loop is outside, the row loop inside.
#[inline(always)]
fn rotation_mul_general(rows: &[[f64; LANES]], x: &[f64], out: &mut [[f64; LANES]]) {
    let (nb, nc) = (x.len(), out.len());
    for (b, o) in out.iter_mut().enumerate() {
        let (mut even, mut odd) = (L::ZERO, L::ZERO);
        let mut j = 0;
        while j + 1 < nb {
            even = even + Lanes(rows[j * nc + b]) * L::splat(x[j]);
            odd = odd + Lanes(rows[(j + 1) * nc + b]) * L::splat(x[j + 1]);
            j += 2;
        }
        if j < nb {
            even = even + Lanes(rows[j * nc + b]) * L::splat(x[j]);
        }
        *o = (even + odd).0;
    }
}

/// [`ModalBasis::rotation_mul_impl`] for `NC` groups of lanes per row (few modes): the row
/// loop is outside, every group's two sums stay in registers.
#[inline(always)]
fn rotation_mul_fixed<const NC: usize>(rows: &[[f64; LANES]], x: &[f64], out: &mut [[f64; LANES]]) {
    let (mut even, mut odd) = ([L::ZERO; NC], [L::ZERO; NC]);
    let mut pairs = rows.chunks_exact(2 * NC);
    let mut xs = x.chunks_exact(2);
    for (pair, xj) in (&mut pairs).zip(&mut xs) {
        let (re, ro) = pair.split_at(NC);
        let (xe, xo) = (L::splat(xj[0]), L::splat(xj[1]));
        for b in 0..NC {
            even[b] = even[b] + Lanes(re[b]) * xe;
            odd[b] = odd[b] + Lanes(ro[b]) * xo;
        }
    }
    if let [xl] = xs.remainder() {
        let last = &pairs.remainder()[..NC];
        for b in 0..NC {
            even[b] = even[b] + Lanes(last[b]) * L::splat(*xl);
        }
    }
    for b in 0..NC {
        out[b] = (even[b] + odd[b]).0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A symmetric nb x nb matrix stored with rows of np entries (zero beyond nb), and x.
    fn case(nb: usize, np: usize) -> (Vec<f64>, Vec<f64>) {
        let mut a = vec![0.0; nb * np];
        for i in 0..nb {
            for j in 0..nb {
                a[i * np + j] = ((i + 1) as f64 * 0.37 + (j + 1) as f64 * 0.37).sin();
            }
        }
        let x = (0..nb).map(|j| ((j + 1) as f64 * 1.3).cos()).collect();
        (a, x)
    }

    /// The register path for few groups is the general loop's arithmetic in the same order
    /// (bit for bit), and both are A x: within nb eps sum_j |a_ij x_j| of a plain product.
    #[test]
    fn the_products_for_few_and_for_many_modes_agree() {
        for nc in 1..=5 {
            let np = nc * LANES;
            for nb in [np - 1, np] {
                let (a, x) = case(nb, np);
                let rows = chunks::<LANES>(&a);
                let mut general = vec![[0.0; LANES]; nc];
                rotation_mul_general(rows, &x, &mut general);
                let mut fixed = vec![[0.0; LANES]; nc];
                match nc {
                    1 => rotation_mul_fixed::<1>(rows, &x, &mut fixed),
                    2 => rotation_mul_fixed::<2>(rows, &x, &mut fixed),
                    3 => rotation_mul_fixed::<3>(rows, &x, &mut fixed),
                    4 => rotation_mul_fixed::<4>(rows, &x, &mut fixed),
                    _ => fixed.clone_from(&general),
                }
                let (general, fixed) = (general.as_flattened(), fixed.as_flattened());
                for i in 0..nb {
                    assert_eq!(fixed[i].to_bits(), general[i].to_bits(), "nb {nb} row {i}");
                    let plain: f64 = (0..nb).map(|j| a[i * np + j] * x[j]).sum();
                    let size: f64 = (0..nb).map(|j| (a[i * np + j] * x[j]).abs()).sum();
                    let tol = nb as f64 * f64::EPSILON * size;
                    assert!((general[i] - plain).abs() <= tol, "nb {nb} row {i}");
                }
            }
        }
    }
}
