//! Modal analysis: K phi = omega^2 M phi, with mass-normalised modes (phi^T M phi = 1).
//!
//! faer has no symmetric generalised eigensolver, so the problem is reduced with the Cholesky
//! factor of M: A = L^-1 K L^-T, A y = omega^2 y, phi = L^-T y.

use crate::physics::beam::{BeamModel, RotationalMatrices, root_tension_per_speed_squared};
use crate::physics::linalg::FactorError;
use crate::physics::params::Params;
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, Par, Side};
use std::fmt;

/// Why the modes could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum ModesError {
    /// A dense mass matrix is not positive definite.
    MassNotPositiveDefinite {
        /// Which one ("mass matrix", "modal mass matrix").
        matrix: &'static str,
        /// faer's report.
        report: String,
    },
    /// The symmetric eigen-decomposition failed (faer's report).
    Eigen(String),
    /// A banded factorisation of subspace iteration failed.
    Factor(FactorError),
    /// Subspace iteration: a basis vector vanished.
    VanishedVector,
    /// Subspace iteration did not converge.
    NoConvergence {
        /// Iterations taken.
        iterations: usize,
    },
    /// Fewer modes than DOFs where all were asked for.
    Incomplete {
        /// Modes found.
        found: usize,
        /// DOFs.
        dofs: usize,
    },
    /// The modal basis holds non-finite values.
    NotFinite,
}

impl fmt::Display for ModesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModesError::MassNotPositiveDefinite { matrix, report } => {
                write!(f, "{matrix} is not positive definite: {report}")
            }
            ModesError::Eigen(e) => write!(f, "eigen-decomposition failed: {e}"),
            ModesError::Factor(e) => write!(f, "{e}"),
            ModesError::VanishedVector => write!(f, "subspace iteration: a basis vector vanished"),
            ModesError::NoConvergence { iterations } => write!(
                f,
                "subspace iteration did not converge in {iterations} iterations"
            ),
            ModesError::Incomplete { found, dofs } => {
                write!(f, "{found} clamped modes for {dofs} DOFs")
            }
            ModesError::NotFinite => write!(f, "the modal basis is not finite"),
        }
    }
}

impl std::error::Error for ModesError {}

impl From<FactorError> for ModesError {
    fn from(e: FactorError) -> Self {
        ModesError::Factor(e)
    }
}

/// For callers that report errors as text (the command line).
impl From<ModesError> for String {
    fn from(e: ModesError) -> Self {
        e.to_string()
    }
}

/// Subspace iterations before giving up.
const MAX_SUBSPACE_ITERATIONS: usize = 500;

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
) -> Result<Modes, ModesError> {
    let mm = Mat::from_fn(n, n, |i, j| m[i * n + j]);
    let llt = mm
        .llt(Side::Lower)
        .map_err(|e| ModesError::MassNotPositiveDefinite {
            matrix: "mass matrix",
            report: format!("{e:?}"),
        })?;
    let l = llt.L();
    // X = L^-1 K ; A = L^-1 X^T = L^-1 K L^-T
    let mut x = Mat::from_fn(n, n, |i, j| k[i * n + j]);
    solve_lower_triangular_in_place(l, x.as_mut(), Par::Seq);
    let mut a = x.transpose().to_owned();
    solve_lower_triangular_in_place(l, a.as_mut(), Par::Seq);
    let a = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let eig = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| ModesError::Eigen(format!("{e:?}")))?;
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
pub fn modes(model: &BeamModel, hub: Hub, count: usize) -> Result<Modes, ModesError> {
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

/// Modes at the constant hub speed `omega` (rad/s), with the beam stiffness
/// K_BB + omega^2 (G - M_s) (docs/model.md, rotational effects): clamped, the hub driven at
/// that speed; free, linearised about steady spin at it. Signs as [`modes`].
pub fn modes_at_speed(
    model: &BeamModel,
    rotational: &RotationalMatrices,
    hub: Hub,
    omega: f64,
    count: usize,
) -> Result<Modes, ModesError> {
    let mut at_speed = model.clone();
    at_speed.k_bb = rotational.stiffness_at_speed(model, omega);
    modes(&at_speed, hub, count)
}

/// The largest axial strain at the root for which the modes at speed hold (1): the beam of
/// the model is inextensible, so the stretch that the centrifugal tension causes is ignored,
/// and it changes the length, hence the frequencies, by a relative amount of the order of the
/// strain. 1 % is also beyond the elastic limit of metals.
pub const MAX_ROOT_STRAIN: f64 = 0.01;

/// The largest hub speed |Omega| (rad/s) at which the centrifugal root tension Omega^2 S(0),
/// S(0) = q L^2 / 2 + Mt L, strains the beam axially by at most [`MAX_ROOT_STRAIN`]:
/// sqrt(MAX_ROOT_STRAIN E A / S(0)).
pub fn max_hub_speed(p: &Params) -> f64 {
    (MAX_ROOT_STRAIN * p.E * p.A / root_tension_per_speed_squared(p)).sqrt()
}

/// Above this many DOFs the dense reduction loses the low modes: the eigenvalues of
/// L^-1 K L^-T carry an absolute error of about eps * omega_max^2, and omega_max grows like
/// N^2, so at N ~ 500 that error exceeds omega_1^2. Larger models use subspace iteration.
const DENSE_MAX_DOFS: usize = 300;

fn unsigned_modes(model: &BeamModel, hub: Hub, count: usize) -> Result<Modes, ModesError> {
    let (n, skip) = match hub {
        Hub::Clamped => (model.nb(), 0),
        Hub::Free => (model.nb() + 1, 1),
    };
    let wanted = (count + skip).min(n);
    if n > DENSE_MAX_DOFS && 3 * wanted + 8 < n {
        return subspace_modes(model, hub, count);
    }
    match hub {
        Hub::Clamped => {
            generalized_eigen(&model.m_bb.to_dense(), &model.k_bb.to_dense(), n, 0, count)
        }
        Hub::Free => generalized_eigen(
            &model.full_mass_dense(),
            &model.full_stiffness_dense(),
            n,
            1,
            count,
        ),
    }
}

/// The lowest modes by subspace iteration (Bathe): X <- S^-1 M X with S = K + sigma M
/// (banded, or the arrow matrix with the hub), then a Rayleigh-Ritz projection solved
/// densely in the small subspace, until the wanted Ritz values stop changing. Each product
/// and solve is O(N), and the low modes are found to relative accuracy near round-off,
/// whatever omega_max is. The shift sigma = 1 (rad/s)^2 makes S positive definite for the
/// free hub, whose K is singular (rigid-body mode).
fn subspace_modes(model: &BeamModel, hub: Hub, count: usize) -> Result<Modes, ModesError> {
    let nb = model.nb();
    let (n, skip, sigma) = match hub {
        Hub::Clamped => (nb, 0, 0.0),
        Hub::Free => (nb + 1, 1, 1.0),
    };
    let wanted = (count + skip).min(n);
    let p = (2 * wanted).max(wanted + 8).min(n);
    let s_bb = crate::physics::linalg::SymBand::combine(1.0, &model.k_bb, sigma, &model.m_bb);
    let block = s_bb.cholesky()?;
    let arrow = match hub {
        Hub::Free => {
            let col: Vec<f64> = model.m_jb.iter().map(|x| sigma * x).collect();
            Some(crate::physics::linalg::ArrowSolver::new(
                sigma * model.m_jj,
                &col,
                block.clone(),
            )?)
        }
        Hub::Clamped => None,
    };
    // y = M x, y = K x and x <- S^-1 x on the configuration's DOFs (hub first when free)
    let off = skip;
    let mass = |x: &[f64], y: &mut [f64]| {
        model.m_bb.mul_vec(&x[off..], &mut y[off..]);
        if off == 1 {
            y[0] = model.m_jj * x[0] + crate::physics::linalg::dot(&model.m_jb, &x[1..]);
            for (yi, mi) in y[1..].iter_mut().zip(&model.m_jb) {
                *yi += mi * x[0];
            }
        }
    };
    let solve = |x: &mut [f64]| match &arrow {
        Some(a) => {
            let r0 = x[0];
            x[0] = a.solve_in_place(r0, &mut x[1..]);
        }
        None => block.solve_in_place(x),
    };
    // deterministic pseudo-random start vectors (a 64-bit LCG)
    let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut random = move || {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut xs: Vec<Vec<f64>> = (0..p).map(|_| (0..n).map(|_| random()).collect()).collect();
    let mut last: Vec<f64> = Vec::new();
    let mut tmp = vec![0.0; n];
    for _ in 0..MAX_SUBSPACE_ITERATIONS {
        // Z = M X, Y = S^-1 Z. K Y = Z - sigma M Y, so the projected stiffness follows from
        // mass products only: Y^T K Y computed with K itself would cancel entries of size
        // EI/le^3 down to omega^2 and lose all accuracy at large N.
        let mut zs: Vec<Vec<f64>> = xs
            .iter()
            .map(|x| {
                let mut z = vec![0.0; n];
                mass(x, &mut z);
                z
            })
            .collect();
        let mut ys: Vec<Vec<f64>> = zs
            .iter()
            .map(|z| {
                let mut y = z.clone();
                solve(&mut y);
                y
            })
            .collect();
        // M-orthonormalise Y (Gram-Schmidt, twice), applying the same column operations to Z
        // so that K Y = Z - sigma M Y still holds; this keeps the projected mass matrix well
        // conditioned when all columns have turned towards mode 1
        for j in 0..p {
            for _ in 0..2 {
                mass(&ys[j], &mut tmp);
                for i in 0..j {
                    let c = crate::physics::linalg::dot(&ys[i], &tmp);
                    let (yh, yt) = ys.split_at_mut(j);
                    for (yj, yi) in yt[0].iter_mut().zip(&yh[i]) {
                        *yj -= c * yi;
                    }
                    let (zh, zt) = zs.split_at_mut(j);
                    for (zj, zi) in zt[0].iter_mut().zip(&zh[i]) {
                        *zj -= c * zi;
                    }
                }
            }
            mass(&ys[j], &mut tmp);
            let norm = crate::physics::linalg::dot(&ys[j], &tmp).sqrt();
            if !norm.is_finite() || norm == 0.0 {
                return Err(ModesError::VanishedVector);
            }
            ys[j].iter_mut().for_each(|y| *y /= norm);
            zs[j].iter_mut().for_each(|z| *z /= norm);
        }
        // projected matrices Mr = Y^T M Y, Kr = Y^T Z - sigma Mr
        let mut kr = vec![0.0; p * p];
        let mut mr = vec![0.0; p * p];
        for j in 0..p {
            mass(&ys[j], &mut tmp);
            for i in 0..p {
                mr[i * p + j] = crate::physics::linalg::dot(&ys[i], &tmp);
                kr[i * p + j] = crate::physics::linalg::dot(&ys[i], &zs[j]);
            }
        }
        for i in 0..p {
            for j in 0..p {
                kr[i * p + j] -= sigma * mr[i * p + j];
            }
        }
        for i in 0..p {
            for j in 0..i {
                let (a, b) = (
                    0.5 * (kr[i * p + j] + kr[j * p + i]),
                    0.5 * (mr[i * p + j] + mr[j * p + i]),
                );
                kr[i * p + j] = a;
                kr[j * p + i] = a;
                mr[i * p + j] = b;
                mr[j * p + i] = b;
            }
        }
        let ritz = generalized_eigen(&mr, &kr, p, 0, p)?;
        // X = Y Q (M-orthonormal Ritz vectors)
        xs = (0..p)
            .map(|c| {
                let mut x = vec![0.0; n];
                for (k, y) in ys.iter().enumerate() {
                    let q = ritz.shapes[c][k];
                    for (xi, yi) in x.iter_mut().zip(y) {
                        *xi += q * yi;
                    }
                }
                x
            })
            .collect();
        let lam: Vec<f64> = ritz.omega[..wanted].iter().map(|w| w * w).collect();
        let scale = lam.last().copied().unwrap_or(1.0).max(1e-300);
        let done = last.len() == lam.len()
            && lam
                .iter()
                .zip(&last)
                .all(|(a, b)| (a - b).abs() <= 1e-12 * scale.max(a.abs()));
        last = lam;
        if done {
            let omega = last[skip..].iter().map(|l| l.max(0.0).sqrt()).collect();
            let shapes = xs.drain(..wanted).skip(skip).collect();
            return Ok(Modes { omega, shapes });
        }
    }
    Err(ModesError::NoConvergence {
        iterations: MAX_SUBSPACE_ITERATIONS,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::params::Params;

    /// Subspace iteration against the dense path where the dense path is accurate: at N = 15
    /// its eigenvalues carry an absolute error of about eps * omega_max^2 ~ 2e-6 (rad/s)^2,
    /// i.e. ~3e-8 relative on omega_1^2 = 77 and less above, so 1e-7 relative on omega.
    #[test]
    fn subspace_iteration_matches_dense() {
        let p = Params::default();
        let model = BeamModel::new(&p);
        for hub in [Hub::Clamped, Hub::Free] {
            let dense = unsigned_modes(&model, hub, 4).unwrap();
            let sub = subspace_modes(&model, hub, 4).unwrap();
            for k in 0..4 {
                let (a, b) = (dense.omega[k], sub.omega[k]);
                assert!((a - b).abs() <= 1e-7 * a, "{hub:?} mode {k}: {a} {b}");
            }
        }
        let sub = subspace_modes(&model, Hub::Clamped, 3).unwrap();
        let mut mv = vec![0.0; model.nb()];
        model.m_bb.mul_vec(&sub.shapes[0], &mut mv);
        assert!((crate::physics::linalg::dot(&sub.shapes[0], &mv) - 1.0).abs() < 1e-12);
    }

    /// At the largest meshes the low modes stay finite and close: the dense path returned
    /// omega_1 = 0 (and the impact NaN) from N ~ 480 on. What remains is the round-off of the
    /// assembled matrices themselves: K q for a smooth q cancels entries of size EI/le^3 down
    /// to EI w'''', a relative loss of about eps N^4 (3.5e-3 at N = 2000), which bounds the
    /// error of omega^2 whatever the eigensolver (the dense path at N = 100 serves as the
    /// hub-free reference: its own error is ~eps omega_max^2 / omega_1^2 ~ 2e-6).
    #[test]
    fn large_meshes_keep_the_low_modes() {
        for n_el in [500u32, 2000] {
            let p = Params {
                elements: n_el,
                ..Params::default()
            };
            let model = BeamModel::new(&p);
            // eps N^4 is an order-of-magnitude estimate of the round-off: allow 2x
            let bound = 2.0 * f64::EPSILON * (n_el as f64).powi(4);
            let md = modes(&model, Hub::Clamped, 3).unwrap();
            for (w, exact) in md.omega.iter().zip([8.769871, 83.174564, 258.299557]) {
                assert!(
                    (w - exact).abs() <= bound * exact + 1e-6,
                    "N = {n_el}: {w} vs {exact}"
                );
            }
            // hub free (J_H = 2e-3): against the dense path at N = 100
            let free = modes(&model, Hub::Free, 1).unwrap();
            let p100 = Params {
                elements: 100,
                ..Params::default()
            };
            let dense = unsigned_modes(&BeamModel::new(&p100), Hub::Free, 1).unwrap();
            let (w, exact) = (free.omega[0], dense.omega[0]);
            assert!(
                (w - exact).abs() <= bound * exact + 1e-6,
                "N = {n_el}: {w} vs {exact}"
            );
        }
        // and the simulator runs there
        let p = Params {
            elements: 2000,
            ..Params::default()
        };
        let mut sim = crate::Simulator::new(p).unwrap();
        sim.advance(1e-3, 0.0).unwrap();
        assert!(sim.outputs().tip_deflection.is_finite());
    }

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
                let mij = crate::physics::linalg::dot(&md.shapes[j], &mv);
                let kij = crate::physics::linalg::dot(&md.shapes[j], &kv);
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
