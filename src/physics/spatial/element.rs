//! The straight two-node spatial beam element: the exact static element of the linear
//! Timoshenko beam with the full 6x6 section compliance (docs/model.md, "Spatial beam").
//!
//! DOFs, in the element frame (e1 along the axis from node a to node b, e2, e3 the section
//! axes): `d = (u_a, theta_a, u_b, theta_b)`, u the displacement (m) and theta the small
//! rotation (rad) of the section at the reference axis. Strain measures (the order of
//! [`super::section`]) `gamma = u' + e1 x theta`, `kappa = theta'`.
//!
//! One section per element, the section at its midpoint in the frame twisted by the midpoint
//! twist (the mesh picks it): the properties are piecewise constant, which changes the
//! frequencies of a beam with varying properties by O(h^2).
//!
//! Without distributed load the section forces of an element loaded by `f_b = (F_b, M_b)` at
//! node b are `s(x) = T(x) f_b`, `F(x) = F_b`, `M(x) = M_b + (l - x) e1 x F_b`. With the
//! compliance S = C^-1 the complementary energy is `1/2 f_b^T F f_b`, `F = int_0^l T^T S T dx`
//! (T is linear: two Gauss points are exact), and the deformation of b relative to the rigid
//! transport of a is `d_b - Gamma d_a = F f_b`, `Gamma = [[I, -l [e1]x], [0, I]]`
//! (`u_b = u_a + theta_a x l e1`). Equilibrium gives the end forces at a, `-Gamma^T f_b`, so
//! with `B = [-Gamma, I]` the stiffness is `K = B^T F^-1 B`. Nothing needs C itself: a
//! shear-rigid section (no finite C) is the same element, and there is no shear locking.
//!
//! The shape functions are the exact static displacement field: `e(x) = S T(x) F^-1 B d`,
//! `theta(x) = theta_a + int_0^x kappa`, `u(x) = u_a + int_0^x (gamma - e1 x theta)`. e is
//! linear in x, so theta is quadratic and u cubic; they are evaluated in closed form. The
//! consistent mass `int N^T M_s N dx` (degree 6) and the consistent load `int N^T q dx` (q up
//! to degree 4) use four Gauss points, exact for these degrees. With an uncoupled isotropic
//! section the element is the Friedman-Kosmatka Timoshenko element in each bending plane (the
//! cubic Hermite one when shear-rigid) and the linear element in extension and torsion.
//!
//! The rotational effects (`super::rotating`) integrate [`Element::slopes`] against the axial
//! force ([`Element::geometric_stiffness`]) and [`Element::shape`] against the section's
//! centrifugal density ([`Element::integrate_on_shapes`]); distributed aerodynamic and gravity
//! loads use [`Element::load_vector`]; outputs between nodes use [`Element::shape`] and
//! [`Element::section_forces`].

use super::section::{Section, spd_inverse};
use crate::physics::linalg::GAUSS4;
use nalgebra::{Matrix3, Matrix6, SMatrix, SVector, Vector3, Vector6};

/// 12x12 element matrices.
pub type Matrix12 = SMatrix<f64, 12, 12>;
/// 12-vectors of element DOFs or nodal forces.
pub type Vector12 = SVector<f64, 12>;
/// The 6x12 maps from the element DOFs to a 6-vector field at a point.
pub type Matrix6x12 = SMatrix<f64, 6, 12>;

/// `[e1]x`, the cross product with the axis e1 as a matrix.
fn e1_cross() -> Matrix3<f64> {
    Vector3::x().cross_matrix()
}

/// The element of length `length` (m) with one section, in the element frame.
#[derive(Clone, Debug)]
pub struct Element {
    length: f64,
    compliance: Matrix6<f64>,
    section_mass: Matrix6<f64>,
    /// F^-1 B (N/m, N, N m per DOF): the end forces at b from the DOFs.
    forces_b: Matrix6x12,
    /// S T(x) F^-1 B = g0 + x g1: the strain measures at x from the DOFs.
    g0: Matrix6x12,
    g1: Matrix6x12,
}

impl Element {
    /// The element of `length` (m, > 0) with the section `section` in the element frame.
    pub fn new(length: f64, section: &Section) -> Self {
        let s = *section.compliance();
        let (t0, t1) = transport(length);
        let f = flexibility(length, &s);
        // its diagonal spans l/EA to l^3/EI
        let f_inv = spd_inverse(&f)
            .expect("the flexibility of a positive definite compliance is positive definite");
        let forces_b = f_inv * relative_deformation(length);
        Self {
            length,
            compliance: s,
            section_mass: *section.mass(),
            forces_b,
            g0: s * t0 * forces_b,
            g1: s * t1 * forces_b,
        }
    }

    /// The element length l (m).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The flexibility F = int_0^l T^T S T dx (m/N, 1/N, 1/(N m)) of node b against the rigid
    /// transport of node a.
    pub fn flexibility(&self) -> Matrix6<f64> {
        flexibility(self.length, &self.compliance)
    }

    /// The stiffness `K = B^T F^-1 B` (N/m, N, N m), symmetric.
    pub fn stiffness(&self) -> Matrix12 {
        let k = relative_deformation(self.length).transpose() * self.forces_b;
        (k + k.transpose()) * 0.5
    }

    /// The section forces s(x) = (F, M) (N, N m) at `x` (m) from the DOFs, without
    /// distributed load.
    pub fn section_forces(&self, x: f64) -> Matrix6x12 {
        let (t0, t1) = transport(self.length);
        (t0 + t1 * x) * self.forces_b
    }

    /// The strain measures e(x) = S s(x) (1, 1/m) at `x` (m) from the DOFs.
    pub fn strains(&self, x: f64) -> Matrix6x12 {
        self.g0 + self.g1 * x
    }

    /// The shape functions N(x): the displacement u (m) and rotation theta (rad) at `x` (m),
    /// rows (u, theta), from the DOFs; N(0) and N(l) select the nodal values.
    pub fn shape(&self, x: f64) -> Matrix6x12 {
        let (x2, x3) = (x * x / 2.0, x * x * x / 6.0);
        let kappa = |g: &Matrix6x12| g.fixed_rows::<3>(3).into_owned();
        let gamma = |g: &Matrix6x12| g.fixed_rows::<3>(0).into_owned();
        let mut theta_a = SMatrix::<f64, 3, 12>::zeros();
        let mut u_a = SMatrix::<f64, 3, 12>::zeros();
        for i in 0..3 {
            u_a[(i, i)] = 1.0;
            theta_a[(i, 3 + i)] = 1.0;
        }
        let theta = theta_a + kappa(&self.g0) * x + kappa(&self.g1) * x2;
        // int_0^x theta
        let theta_int = theta_a * x + kappa(&self.g0) * x2 + kappa(&self.g1) * x3;
        let u = u_a + gamma(&self.g0) * x + gamma(&self.g1) * x2 - e1_cross() * theta_int;
        let mut n = Matrix6x12::zeros();
        n.fixed_rows_mut::<3>(0).copy_from(&u);
        n.fixed_rows_mut::<3>(3).copy_from(&theta);
        n
    }

    /// The consistent mass `int_0^l N^T M_s N dx` (kg, kg m, kg m^2).
    pub fn mass(&self) -> Matrix12 {
        self.integrate_on_shapes(|_| self.section_mass)
    }

    /// `int_0^l N^T D(x) N dx` of a symmetric 6x6 density `D(x)` on (u, theta) at `x` (m),
    /// symmetrised: exact for D of degree <= 1 (N is cubic in u).
    pub fn integrate_on_shapes(&self, density: impl Fn(f64) -> Matrix6<f64>) -> Matrix12 {
        let m = self.integrate(density);
        (m + m.transpose()) * 0.5
    }

    /// `int_0^l N^T D(x) N dx` by four Gauss points, as it comes.
    fn integrate(&self, density: impl Fn(f64) -> Matrix6<f64>) -> Matrix12 {
        let mut m = Matrix12::zeros();
        for (xi, w) in GAUSS4 {
            let x = xi * self.length;
            let n = self.shape(x);
            m += n.transpose() * density(x) * n * (w * self.length);
        }
        m
    }

    /// `int_0^l N^T D(x) N dx` of a skew-symmetric 6x6 density `D(x)` (the Coriolis
    /// coupling), skew-symmetrised: exact for D of degree <= 1.
    pub fn integrate_skew_on_shapes(&self, density: impl Fn(f64) -> Matrix6<f64>) -> Matrix12 {
        let m = self.integrate(density);
        (m - m.transpose()) * 0.5
    }

    /// The slopes (u2', u3', theta1') at `x` (m) from the DOFs: the transverse slopes of the
    /// reference axis (1) and the rate of twist (1/m), `u' = gamma - e1 x theta`.
    pub fn slopes(&self, x: f64) -> SMatrix<f64, 3, 12> {
        let e = self.strains(x);
        let theta = self.shape(x).fixed_rows::<3>(3).into_owned();
        let u_prime = e.fixed_rows::<3>(0) - e1_cross() * theta;
        let mut out = SMatrix::<f64, 3, 12>::zeros();
        out.fixed_rows_mut::<2>(0)
            .copy_from(&u_prime.fixed_rows::<2>(1));
        out.set_row(2, &e.row(3));
        out
    }

    /// The geometric stiffness `int_0^l F1(x) N_s^T W N_s dx` (N/m, N, N m) of the axial force
    /// `axial(x)` (N) acting on the slopes N_s = (u2', u3', theta1') with the 3x3 weight `w`
    /// (docs/model.md, "Spatial beam at a constant hub speed"): exact for F1 of degree <= 2.
    pub fn geometric_stiffness(&self, axial: impl Fn(f64) -> f64, w: &Matrix3<f64>) -> Matrix12 {
        let mut g = Matrix12::zeros();
        for (xi, wt) in GAUSS4 {
            let x = xi * self.length;
            let s = self.slopes(x);
            g += s.transpose() * w * s * (axial(x) * wt * self.length);
        }
        (g + g.transpose()) * 0.5
    }

    /// The geometric stiffness (N/m, N, N m) of the section forces `s(x) = (F, M)` (N, N m, in
    /// the element frame) through the second-order strains of finite rotations,
    /// `gamma_2 = -theta x u' + 1/2 theta x (theta x e1)`, `kappa_2 = -1/2 theta x theta'`:
    /// the Hessian of `int F . gamma_2 + M . kappa_2 dx`. Exact for F of degree <= 2 and M
    /// of degree <= 3.
    pub fn prestress_stiffness(&self, forces: impl Fn(f64) -> Vector6<f64>) -> Matrix12 {
        let mut g = Matrix12::zeros();
        for (xi, wt) in GAUSS4 {
            let x = xi * self.length;
            let s = forces(x);
            let (f, m) = (
                s.fixed_rows::<3>(0).into_owned(),
                s.fixed_rows::<3>(3).into_owned(),
            );
            let e = self.strains(x);
            let a = self.shape(x).fixed_rows::<3>(3).into_owned();
            let u_prime = e.fixed_rows::<3>(0) - e1_cross() * a;
            let kappa = e.fixed_rows::<3>(3).into_owned();
            let fe1 = f * Vector3::x().transpose();
            let b = (fe1 + fe1.transpose()) * 0.5 - Matrix3::identity() * f[0];
            let x1 = a.transpose() * f.cross_matrix() * u_prime;
            let x2 = a.transpose() * m.cross_matrix() * kappa;
            let h = x1 + x1.transpose() + a.transpose() * b * a + (x2 + x2.transpose()) * 0.5;
            g += h * (wt * self.length);
        }
        (g + g.transpose()) * 0.5
    }

    /// The consistent load `int_0^l N^T q(x) dx` (N, N m) of the distributed load `q(x)`
    /// (force and moment per length, N/m and N m/m, in the element frame) at `x` (m): exact
    /// for q of degree <= 4.
    pub fn load_vector(&self, q: impl Fn(f64) -> Vector6<f64>) -> Vector12 {
        let mut f = Vector12::zeros();
        for (xi, w) in GAUSS4 {
            let x = xi * self.length;
            f += self.shape(x).transpose() * q(x) * (w * self.length);
        }
        f
    }
}

/// `F = int_0^l T^T S T dx` by two Gauss points (the integrand is quadratic).
fn flexibility(length: f64, s: &Matrix6<f64>) -> Matrix6<f64> {
    let (t0, t1) = transport(length);
    let r = 0.5 / 3.0f64.sqrt();
    let mut f = Matrix6::zeros();
    for xi in [0.5 - r, 0.5 + r] {
        let t = t0 + t1 * (xi * length);
        f += t.transpose() * s * t * (0.5 * length);
    }
    f
}

/// `B = [-Gamma, I]`: the deformation `d_b - Gamma d_a` of node b against the rigid transport
/// of node a, `Gamma = [[I, -l [e1]x], [0, I]]`.
fn relative_deformation(length: f64) -> Matrix6x12 {
    let mut b = Matrix6x12::zeros();
    b.fixed_view_mut::<6, 6>(0, 6)
        .copy_from(&Matrix6::identity());
    b.fixed_view_mut::<6, 6>(0, 0)
        .copy_from(&(-Matrix6::identity()));
    b.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(e1_cross() * length));
    b
}

/// `T(x) = t0 + x t1`: the section forces at x from the end forces at b,
/// `M(x) = M_b + (l - x) e1 x F_b`.
fn transport(length: f64) -> (Matrix6<f64>, Matrix6<f64>) {
    let mut t0 = Matrix6::identity();
    t0.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(e1_cross() * length));
    let mut t1 = Matrix6::zeros();
    t1.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-e1_cross()));
    (t0, t1)
}

#[cfg(test)]
#[path = "element_tests.rs"]
pub(crate) mod tests;
