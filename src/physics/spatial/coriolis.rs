//! The spatial beam's modes at a constant hub speed with the Coriolis coupling (docs/model.md,
//! "Spatial beam at a constant hub speed"): the gyroscopic eigenproblem
//! `M q'' + 2 Omega G q' + K_Omega q = 0`, K_Omega = K + Omega^2 (K_G - C) of
//! [`super::rotating`] and G its skew-symmetric Coriolis matrix.
//!
//! Hub free: the hub angle's equation `M_JJ theta'' + M_JB q'' + g^T q' = 0` (g^T = r^T 2
//! Omega G on the beam DOFs; r^T G r = 0) integrates to the angular momentum, zero for a
//! perturbation: `theta' = -(M_JB q' + g^T q) / M_JJ`. Eliminating theta exactly gives the
//! beam's system with `M - M_JB^T M_JB / M_JJ`, `2 Omega G + (g M_JB - M_JB^T g^T) / M_JJ`
//! (still skew) and `K_Omega + g g^T / M_JJ`.
//!
//! Eigensolver: the first-order form x = (q, q') has `A = [[0, I], [-M^-1 K, -M^-1 D]]`, D the
//! skew matrix; its inverse `[[-K^-1 D, -K^-1 M], [I, 0]]` has the eigenvalues mu = 1 /
//! lambda, lambda = i omega for an undamped gyroscopic system (M, K positive definite), and
//! as in the K^-1 M solver of [`super::modes`] the lowest modes have the largest |mu| and the
//! smallest relative error. It is dense and not symmetric: a general real eigen-decomposition
//! of 12 N x 12 N.

use super::mesh::Mesh;
use super::modes::{SpatialModes, SpatialModesError, check_mesh, group_masses, hub_coupling};
use super::rotating::SpinMatrices;
use crate::physics::modes::Hub;
use faer::{Mat, c64};
use nalgebra::{DMatrix, DVector};

/// The first `count` modes of `mesh` at the constant hub speed `omega` (rad/s) about z with
/// the Coriolis coupling, the hub held (`Hub::Clamped`) or free (J_H = `hub_inertia`, kg m^2).
/// Shapes are the in-phase part of each complex mode, its phase set so that the tip's largest
/// translation is real and positive; the shares are those of the complex mode's kinetic
/// energy.
pub fn modes_with_coriolis(
    mesh: &Mesh,
    hub_inertia: f64,
    hub: Hub,
    omega: f64,
    count: usize,
) -> Result<SpatialModes, SpatialModesError> {
    check_mesh(mesh, hub)?;
    let spin = SpinMatrices::new(mesh);
    let n_all = mesh.dofs();
    let nf = n_all - 6;
    let m_all = mesh.mass();
    let k_all = spin.stiffness_at_speed(mesh, omega);
    let d_all = &spin.coriolis * (2.0 * omega);
    let free = |a: &DMatrix<f64>| a.view((6, 6), (nf, nf)).into_owned();
    let (mut m, mut k, mut d) = (free(&m_all), free(&k_all), free(&d_all));
    let (r, m_jb, m_jj) = hub_coupling(mesh, &m_all, hub_inertia);
    // g = (r^T D)^T on the beam DOFs
    let g = (d_all.transpose() * &r).rows(6, nf).into_owned();
    if hub == Hub::Free {
        m -= &m_jb * m_jb.transpose() / m_jj;
        d += (&g * m_jb.transpose() - &m_jb * g.transpose()) / m_jj;
        k += &g * g.transpose() / m_jj;
    }
    let chol = k
        .clone()
        .cholesky()
        .ok_or(SpatialModesError::NotPositiveDefiniteAtSpeed { hub_speed: omega })?;
    let (kd, km) = (chol.solve(&d), chol.solve(&m));
    let n2 = 2 * nf;
    let b = Mat::from_fn(n2, n2, |i, j| match (i < nf, j < nf) {
        (true, true) => -kd[(i, j)],
        (true, false) => -km[(i, j - nf)],
        (false, true) => f64::from(i - nf == j),
        (false, false) => 0.0,
    });
    let eig = b
        .eigen()
        .map_err(|e| SpatialModesError::Eigen(format!("{e:?}")))?;
    let mu = eig.S().column_vector();
    let u = eig.U();
    let mu_max = (0..n2).map(|i| mu[i].norm()).fold(0.0, f64::max);
    let floor = 64.0 * n2 as f64 * f64::EPSILON * mu_max;
    // one of each conjugate pair: lambda = 1 / mu = i omega with omega > 0
    let mut picked: Vec<(f64, usize)> = (0..n2)
        .filter(|&i| mu[i].norm() > floor && mu[i].im < 0.0)
        .map(|i| ((c64::new(1.0, 0.0) / mu[i]).im, i))
        .collect();
    picked.sort_by(|a, b| a.0.total_cmp(&b.0));
    picked.truncate(count);
    let w = group_masses(mesh);
    let mut out = SpatialModes {
        omega: Vec::new(),
        shapes: Vec::new(),
        hub_angle: Vec::new(),
        shares: Vec::new(),
    };
    for (om, col) in picked {
        let lambda = c64::new(0.0, om);
        let q: Vec<c64> = (0..nf).map(|i| u[(i, col)]).collect();
        let theta = if hub == Hub::Free {
            let mut s = c64::new(0.0, 0.0);
            for i in 0..nf {
                s += q[i] * (lambda * m_jb[i] + g[i]);
            }
            -s / (lambda * m_jj)
        } else {
            c64::new(0.0, 0.0)
        };
        // total motion over all nodes, then phase and mass normalisation
        let mut v: Vec<c64> = (0..n_all).map(|i| theta * r[i]).collect();
        for i in 0..nf {
            v[6 + i] += q[i];
        }
        let t = n_all - 6;
        let big = (t..t + 3)
            .max_by(|&a, &b| v[a].norm().total_cmp(&v[b].norm()))
            .expect("three entries");
        let phase = if v[big].norm() > 0.0 {
            v[big].conj() / v[big].norm()
        } else {
            c64::new(1.0, 0.0)
        };
        let (re, im): (DVector<f64>, DVector<f64>) = (
            DVector::from_fn(n_all, |i, _| (v[i] * phase).re),
            DVector::from_fn(n_all, |i, _| (v[i] * phase).im),
        );
        let th = theta * phase;
        let hermitian = |a: &DMatrix<f64>| re.dot(&(a * &re)) + im.dot(&(a * &im));
        let kinetic = hermitian(&m_all) + hub_inertia * th.norm_sqr();
        let scale = 1.0 / kinetic.sqrt();
        let e: [f64; 4] = std::array::from_fn(|gi| {
            hermitian(&w[gi])
                + if gi == 1 {
                    hub_inertia * th.norm_sqr()
                } else {
                    0.0
                }
        });
        let sum: f64 = e.iter().sum();
        out.omega.push(om);
        out.shares.push(e.map(|x| x / sum));
        out.hub_angle.push(th.re * scale);
        out.shapes.push(re.iter().map(|x| x * scale).collect());
    }
    Ok(out)
}
