//! Modal analysis: K phi = omega^2 M phi, with mass-normalised modes (phi^T M phi = 1).
//!
//! faer has no symmetric generalised eigensolver, so the problem is reduced with the Cholesky
//! factor of M: A = L^-1 K L^-T, A y = omega^2 y, phi = L^-T y.

use crate::beam::BeamModel;
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, Par, Side};

/// Which boundary condition the hub imposes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hub {
    /// Hub held (stuck): theta = 0, the beam is clamped. DOFs: the 2N beam DOFs.
    Clamped,
    /// Hub free to rotate (slipping, no friction): DOFs [theta, beam]. The rigid-body mode is
    /// dropped.
    Free,
}

/// Natural frequencies (ascending, rad/s) and mass-normalised mode shapes.
#[derive(Clone, Debug)]
pub struct Modes {
    /// omega_n (rad/s), ascending, elastic modes only.
    pub omega: Vec<f64>,
    /// Mode shapes, one `Vec` per mode, over the configuration's DOFs.
    pub shapes: Vec<Vec<f64>>,
}

impl Modes {
    /// Value of mode `k` at DOF `dof`.
    pub fn at(&self, k: usize, dof: usize) -> f64 {
        self.shapes[k][dof]
    }
}

/// Solves the generalised symmetric eigenproblem for dense row-major `m`, `k` (`n x n`),
/// keeping at most `count` modes after skipping the first `skip` (rigid-body) ones.
pub fn generalized_eigen(
    m: &[f64],
    k: &[f64],
    n: usize,
    skip: usize,
    count: usize,
) -> Result<Modes, String> {
    let mm = Mat::from_fn(n, n, |i, j| m[i * n + j]);
    let llt = mm
        .llt(Side::Lower)
        .map_err(|e| format!("mass matrix is not positive definite: {e:?}"))?;
    let l = llt.L();
    // X = L^-1 K ; A = L^-1 X^T = L^-1 K L^-T
    let mut x = Mat::from_fn(n, n, |i, j| k[i * n + j]);
    solve_lower_triangular_in_place(l, x.as_mut(), Par::Seq);
    let mut a = x.transpose().to_owned();
    solve_lower_triangular_in_place(l, a.as_mut(), Par::Seq);
    let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let eig = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| format!("eigen-decomposition failed: {e:?}"))?;
    let s = eig.S().column_vector();
    let mut u = eig.U().to_owned();
    solve_upper_triangular_in_place(l.transpose(), u.as_mut(), Par::Seq);
    let keep = count.min(n.saturating_sub(skip));
    let mut omega = Vec::with_capacity(keep);
    let mut shapes = Vec::with_capacity(keep);
    for c in skip..skip + keep {
        omega.push(s[c].max(0.0).sqrt());
        shapes.push((0..n).map(|r| u[(r, c)]).collect());
    }
    Ok(Modes { omega, shapes })
}

/// Modes of the arm with the hub clamped or free, at most `count` of them. Signs are fixed so
/// that every mode moves the tip in the positive direction (w(L) >= 0), which makes modal
/// coordinates follow the sign of the load.
pub fn modes(model: &BeamModel, hub: Hub, count: usize) -> Result<Modes, String> {
    let tip = match hub {
        Hub::Clamped => model.tip(),
        Hub::Free => model.tip() + 1,
    };
    let mut md = unsigned_modes(model, hub, count)?;
    for shape in md.shapes.iter_mut() {
        if shape[tip] < 0.0 {
            shape.iter_mut().for_each(|x| *x = -*x);
        }
    }
    Ok(md)
}

fn unsigned_modes(model: &BeamModel, hub: Hub, count: usize) -> Result<Modes, String> {
    match hub {
        Hub::Clamped => {
            let n = model.nb();
            generalized_eigen(&model.m_bb.to_dense(), &model.k_bb.to_dense(), n, 0, count)
        }
        Hub::Free => {
            let n = model.nb() + 1;
            generalized_eigen(
                &model.full_mass_dense(),
                &model.full_stiffness_dense(),
                n,
                1,
                count,
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;

    #[test]
    fn modes_are_mass_normalised_and_orthogonal() {
        let model = BeamModel::new(&Params::default());
        let md = modes(&model, Hub::Clamped, 30).unwrap();
        assert_eq!(md.omega.len(), 30);
        let nb = model.nb();
        let mut mv = vec![0.0; nb];
        let mut kv = vec![0.0; nb];
        for i in 0..30 {
            model.m_bb.mul_vec(&md.shapes[i], &mut mv);
            model.k_bb.mul_vec(&md.shapes[i], &mut kv);
            for j in 0..30 {
                let mij = crate::band::dot(&md.shapes[j], &mv);
                let kij = crate::band::dot(&md.shapes[j], &kv);
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((mij - want).abs() < 1e-9, "M {i} {j} {mij}");
                let kw = if i == j { md.omega[i].powi(2) } else { 0.0 };
                assert!((kij - kw).abs() < 1e-9 * md.omega[29].powi(2), "K {i} {j}");
            }
        }
        for w in md.omega.windows(2) {
            assert!(w[0] < w[1]);
        }
    }
}
