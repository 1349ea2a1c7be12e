//! Modes of the spatial beam (docs/model.md, "Spatial beam"): the root clamped (a ground
//! root, or the hub held), and for a hub root also the hub-free modes, with the share of each
//! mode's kinetic energy in extension, lag, flap and torsion.
//!
//! Hub free: the hub angle theta about z is one more DOF with the hub inertia J_H. The beam's
//! motion is `theta r + q`, r the nodal vector of a unit rigid rotation (node translation
//! z x x_i, rotation z) and q the elastic DOFs relative to it (the root node's are zero); r is
//! rigid, so K r = 0, and `M_JB = (M r)_free`, `M_JJ = J_H + r^T M r`, M the assembled mass
//! with the root node and the tip mass. The rigid mode is removed exactly: the free modes
//! satisfy `K q = omega^2 (M_ff - M_JB M_JB^T / M_JJ) q`, `theta = -M_JB^T q / M_JJ`.
//!
//! Eigensolver: the inverse problem `K^-1 M`. With the Cholesky factor K = L L^T,
//! `L^-1 M L^-T y = mu y`, mu = 1 / omega^2, `phi = L^-T y / sqrt(mu)` (mass-normalised). The
//! lowest modes have the largest mu and carry a relative error near round-off however stiff
//! the axial DOFs are, and a singular mass (no rotary inertia: massless rotation DOFs) gives
//! mu = 0, modes at infinite frequency, which are dropped: the modes returned are those with
//! `mu > 64 n eps mu_max`, at most `count`.
//!
//! Energy shares: in each element's frame (and the tip mass's), the DOFs fall in four groups:
//! translation along e1 extension; along e2 and rotation about e3 lag; along e3 and rotation
//! about e2 flap; rotation about e1 torsion. The kinetic energy `v^T M v` is split entry by
//! entry, a cross term of two groups half to each; the hub's own `J_H theta^2` counts as lag.
//! The four shares sum to 1. Modes of equal frequency (to 1e-9), as the flap and lag modes of
//! a doubly symmetric section, are rotated within their eigenspace so that each is as pure in
//! one group as the eigenspace allows.

use super::element::Matrix12;
use super::mesh::{Mesh, Root};
use crate::physics::modes::Hub;
use faer::{Mat, Side};
use nalgebra::{DMatrix, DVector, Matrix6};
use std::fmt;

/// The four motion groups of the energy shares.
pub const GROUPS: [&str; 4] = ["extension", "lag", "flap", "torsion"];

/// The group of local DOF `i` (0..6 at a node): u1 extension, u2 and theta3 lag, u3 and
/// theta2 flap, theta1 torsion.
fn group(i: usize) -> usize {
    [0, 1, 2, 3, 2, 1][i % 6]
}

/// Why the modes could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum SpatialModesError {
    /// Hub-free modes of a beam whose root is clamped to the ground.
    NoHub,
    /// The stiffness with the root held is not positive definite (a mechanism).
    StiffnessNotPositiveDefinite,
    /// The stiffness at a hub speed with the root held is not positive definite (divergence
    /// or buckling under the centrifugal prestress).
    NotPositiveDefiniteAtSpeed {
        /// The hub speed (rad/s).
        hub_speed: f64,
    },
    /// The eigen-decomposition failed (faer's report).
    Eigen(String),
    /// More elements than the dense solver takes.
    TooLarge {
        /// Elements asked for.
        elements: usize,
    },
}

/// The largest mesh of the dense modes (elements): 6 N = 1200 free DOFs take about a second
/// and 35 MB; the dense matrices grow as N^2 and the work as N^3.
pub const MAX_ELEMENTS: usize = 200;

impl fmt::Display for SpatialModesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SpatialModesError::NoHub => write!(
                f,
                "hub-free modes need root \"hub\"; this beam's root is \"clamped\""
            ),
            SpatialModesError::StiffnessNotPositiveDefinite => {
                write!(
                    f,
                    "the stiffness with the root held is not positive definite"
                )
            }
            SpatialModesError::NotPositiveDefiniteAtSpeed { hub_speed } => write!(
                f,
                "at hub speed {hub_speed} rad/s the stiffness K + Omega^2 (K_G - C) with the \
                 root held is not positive definite: the centrifugal prestress makes the beam \
                 diverge (buckle)"
            ),
            SpatialModesError::Eigen(e) => write!(f, "eigen-decomposition failed: {e}"),
            SpatialModesError::TooLarge { elements } => write!(
                f,
                "elements = {elements}: the spatial modes are dense, at most {MAX_ELEMENTS} \
                 elements"
            ),
        }
    }
}

impl std::error::Error for SpatialModesError {}

/// The modes of a spatial beam.
#[derive(Clone, Debug)]
pub struct SpatialModes {
    /// Natural frequencies omega (rad/s), ascending.
    pub omega: Vec<f64>,
    /// Mass-normalised elastic shapes over every DOF of every node (root first, its DOFs 0),
    /// in the hub frame (m, rad), relative to the hub's rigid rotation.
    pub shapes: Vec<Vec<f64>>,
    /// The hub angle of each mode (rad; 0 with the hub held).
    pub hub_angle: Vec<f64>,
    /// Kinetic-energy shares (extension, lag, flap, torsion) of each mode, summing to 1.
    pub shares: Vec<[f64; 4]>,
}

/// The assembled kinetic-energy matrices of the four groups (they sum to the mass matrix).
pub(super) fn group_masses(mesh: &Mesh) -> [DMatrix<f64>; 4] {
    let split12 = |m: &Matrix12, g: usize| {
        Matrix12::from_fn(|i, j| {
            m[(i, j)] * (f64::from(group(i) == g) + f64::from(group(j) == g)) / 2.0
        })
    };
    let tip = mesh.tip_mass_local();
    let split6 = |g: usize| {
        Matrix6::from_fn(|i, j| {
            tip[(i, j)] * (f64::from(group(i) == g) + f64::from(group(j) == g)) / 2.0
        })
    };
    std::array::from_fn(|g| mesh.assemble(|e| split12(&e.element.mass(), g), &split6(g)))
}

/// The hub's coupling with the beam of `mesh` whose mass over every DOF is `m_all`: the unit
/// rigid rotation r, `M_JB = (M r)_free` and `M_JJ = J_H + r^T M r` (J_H = `hub_inertia`).
pub(super) fn hub_coupling(
    mesh: &Mesh,
    m_all: &DMatrix<f64>,
    hub_inertia: f64,
) -> (DVector<f64>, DVector<f64>, f64) {
    let r = DVector::from_vec(mesh.hub_rotation());
    let mr = m_all * &r;
    let m_jb = mr.rows(6, mesh.dofs() - 6).into_owned();
    let m_jj = hub_inertia + r.dot(&mr);
    (r, m_jb, m_jj)
}

/// Whether the modes of `mesh` with `hub` can be computed: a hub for the hub-free modes, at
/// most [`MAX_ELEMENTS`] elements.
pub(super) fn check_mesh(mesh: &Mesh, hub: Hub) -> Result<(), SpatialModesError> {
    if hub == Hub::Free && mesh.root == Root::Clamped {
        return Err(SpatialModesError::NoHub);
    }
    if mesh.elements.len() > MAX_ELEMENTS {
        return Err(SpatialModesError::TooLarge {
            elements: mesh.elements.len(),
        });
    }
    Ok(())
}

/// The first `count` modes of `mesh` with the hub held (`Hub::Clamped`) or free (J_H =
/// `hub_inertia`, kg m^2), fewer if the beam has fewer finite ones.
pub fn modes(
    mesh: &Mesh,
    hub_inertia: f64,
    hub: Hub,
    count: usize,
) -> Result<SpatialModes, SpatialModesError> {
    modes_with_stiffness(mesh, &mesh.stiffness(), hub_inertia, hub, count)
}

/// [`modes`] with the stiffness `k_all` over every DOF (N/m, N, N m) in place of the mesh's
/// own; only its block with the root held is used (the hub angle carries no stiffness).
pub fn modes_with_stiffness(
    mesh: &Mesh,
    k_all: &DMatrix<f64>,
    hub_inertia: f64,
    hub: Hub,
    count: usize,
) -> Result<SpatialModes, SpatialModesError> {
    check_mesh(mesh, hub)?;
    let n = mesh.dofs();
    let nf = n - 6;
    let m_all = mesh.mass();
    let k = k_all.view((6, 6), (nf, nf)).into_owned();
    let mut m = m_all.view((6, 6), (nf, nf)).into_owned();
    let (r, m_jb, m_jj) = hub_coupling(mesh, &m_all, hub_inertia);
    if hub == Hub::Free {
        m -= &m_jb * m_jb.transpose() / m_jj;
    }
    let l = k
        .cholesky()
        .ok_or(SpatialModesError::StiffnessNotPositiveDefinite)?
        .l();
    // A = L^-1 M L^-T
    let x = l.solve_lower_triangular(&m).expect("a Cholesky factor");
    let a = l
        .solve_lower_triangular(&x.transpose())
        .expect("a Cholesky factor");
    let a = Mat::from_fn(nf, nf, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
    let eig = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| SpatialModesError::Eigen(format!("{e:?}")))?;
    let mu = eig.S().column_vector();
    let u = eig.U();
    let mu_max = mu[nf - 1].max(0.0);
    let floor = 64.0 * nf as f64 * f64::EPSILON * mu_max;
    let lt = l.transpose();
    let mut omega = Vec::new();
    let mut shapes: Vec<DVector<f64>> = Vec::new();
    for c in (0..nf).rev().take(count) {
        if mu[c].is_nan() || mu[c] <= floor {
            break;
        }
        let y = DVector::from_fn(nf, |i, _| u[(i, c)]);
        let phi = lt.solve_upper_triangular(&y).expect("a Cholesky factor") / mu[c].sqrt();
        omega.push(1.0 / mu[c].sqrt());
        shapes.push(phi);
    }
    let w = group_masses(mesh);
    // total motion v = theta r + q over all nodes
    let total = |q: &DVector<f64>| {
        let theta = if hub == Hub::Free {
            -m_jb.dot(q) / m_jj
        } else {
            0.0
        };
        let mut v = &r * theta;
        v.rows_mut(6, nf).zip_apply(q, |a, b| *a += b);
        (theta, v)
    };
    let group_energy = |q: &DVector<f64>, p: &DVector<f64>| -> [f64; 4] {
        let ((tq, vq), (tp, vp)) = (total(q), total(p));
        std::array::from_fn(|g| {
            vq.dot(&(&w[g] * &vp)) + if g == 1 { hub_inertia * tq * tp } else { 0.0 }
        })
    };
    separate_degenerate(&omega, &mut shapes, &group_energy);
    let mut out = SpatialModes {
        omega,
        shapes: Vec::new(),
        hub_angle: Vec::new(),
        shares: Vec::new(),
    };
    for mut q in shapes {
        orient(&mut q);
        let e = group_energy(&q, &q);
        let sum: f64 = e.iter().sum();
        out.shares.push(e.map(|x| x / sum));
        out.hub_angle.push(total(&q).0);
        let mut full = vec![0.0; 6];
        full.extend(q.iter());
        out.shapes.push(full);
    }
    Ok(out)
}

/// Within each run of modes whose frequencies agree to 1e-9, diagonalises the form
/// `sum_g g E_g` (E_g the group energies, g = 0..3) so that each mode of a degenerate
/// eigenspace is as pure in one group as it allows, the lower groups first.
fn separate_degenerate(
    omega: &[f64],
    shapes: &mut [DVector<f64>],
    energy: &impl Fn(&DVector<f64>, &DVector<f64>) -> [f64; 4],
) {
    let mut start = 0;
    while start < omega.len() {
        let mut end = start + 1;
        while end < omega.len() && omega[end] - omega[start] <= 1e-9 * omega[end] {
            end += 1;
        }
        let c = end - start;
        if c > 1 {
            let p = DMatrix::from_fn(c, c, |i, j| {
                let e = energy(&shapes[start + i], &shapes[start + j]);
                e.iter().enumerate().map(|(g, x)| g as f64 * x).sum::<f64>()
            });
            let eig = nalgebra::SymmetricEigen::new((&p + p.transpose()) * 0.5);
            let mut order: Vec<usize> = (0..c).collect();
            order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
            let old: Vec<DVector<f64>> = shapes[start..end].to_vec();
            for (k, &col) in order.iter().enumerate() {
                let mut v = DVector::zeros(old[0].len());
                for (i, o) in old.iter().enumerate() {
                    v += o * eig.eigenvectors[(i, col)];
                }
                shapes[start + k] = v;
            }
        }
        start = end;
    }
}

/// Signs a mode so that the tip's largest translation (its largest rotation if it does not
/// translate) is positive.
fn orient(q: &mut DVector<f64>) {
    let t = q.len() - 6;
    let pick = |range: std::ops::Range<usize>| {
        range
            .max_by(|&a, &b| q[a].abs().total_cmp(&q[b].abs()))
            .expect("three entries")
    };
    let mut i = pick(t..t + 3);
    if q[i].abs() <= 1e-12 * q.amax() {
        i = pick(t + 3..t + 6);
    }
    if q[i] < 0.0 {
        q.neg_mut();
    }
}

#[cfg(test)]
#[path = "modes_tests.rs"]
mod tests;
