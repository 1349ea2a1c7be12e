//! The spatial beam's modes at a constant hub speed Omega (rad/s) about z (docs/model.md,
//! "Spatial beam at a constant hub speed"): linear prestress, in the frame turning with the
//! hub, the hub held relative to it (or free, linearised about steady spin).
//!
//! Per unit Omega^2, with the loads and the centrifugal potential taken at the undeformed
//! positions (the linear prestress):
//!
//! - The centrifugal load per length of a section is `m P (r + c)` at its mass centre
//!   (P = I - z z^T, r the reference axis point, c the mass-centre offset), the tip mass's
//!   `m_t P (r_tip + c_t)`. The beam is a chain clamped at the root, hence statically
//!   determinate: the section force at x is the resultant of the loads outboard of x,
//!   exactly, whatever the deflection u0 = K^-1 f_c they cause.
//! - Geometric stiffness K_G: the axial force F1 = e1 . F(x) on the transverse slopes
//!   (u2', u3') and, through the section's second moments, on the rate of twist (the axial
//!   stress F1/m per unit mass acting on `u_perp' + theta1' e1 x rho`, the section
//!   homogeneous): `int F1 N_s^T W N_s dx`, `W = [[1, 0, -c3], [0, 1, c2], [-c3, c2,
//!   tr Q / m]]`, Q the section's second moment of mass about the reference axis (kg m); the
//!   shear forces (F2, F3) and the moments M through the second-order strains of finite
//!   rotations ([`Element::prestress_stiffness`]). Left out: the axial stress on the axial
//!   gradient (relative size F1 / EA).
//! - The centrifugal stiffness `-C`, `C = int N^T C_s N dx` plus the tip's: the second-order
//!   part of `-1/2 int |P r_p|^2 dm` over the material points `r_p = r + u + R(theta) rho`.
//!   `C_s = M_perp + [[0, 0], [0, H]]`: `M_perp` from `|P (u + theta x rho)|^2` (spin
//!   softening: the mass restricted to motion perpendicular to z), H from the second-order
//!   rotation `1/2 theta x (theta x rho)` against the load (the propeller moment):
//!   `H = m [sym(P r c^T) - (P r . c) I] + sym(P Q) - tr(P Q) I`.
//! - The Coriolis matrix G ([`coriolis_density`], [`SpinMatrices::coriolis`]) is left out
//!   here: the modes are the real ones of `(K + Omega^2 (K_G - C)) phi = omega^2 M phi`,
//!   solved by [`super::modes`]; [`super::coriolis`] solves them with it.

use super::element::{Element, Matrix12};
use super::mesh::Mesh;
use super::modes::{SpatialModes, SpatialModesError, modes_with_stiffness};
use crate::physics::modes::Hub;
use nalgebra::{DMatrix, Matrix3, Matrix6, Vector3};

/// The centrifugal density `C_s` per unit Omega^2 (kg/m, kg, kg m) of a rigid body or a
/// section with mass `m`, mass centre `c` and second moment of mass `q` (both about the
/// reference point `r`), in a frame where the hub axis is `z` (all vectors in that frame).
pub fn centrifugal_density(
    m: f64,
    c: &Vector3<f64>,
    q: &Matrix3<f64>,
    r: &Vector3<f64>,
    z: &Vector3<f64>,
) -> Matrix6<f64> {
    let p = Matrix3::identity() - z * z.transpose();
    let cx = c.cross_matrix();
    let zx = z.cross_matrix();
    let sym = |a: Matrix3<f64>| (a + a.transpose()) * 0.5;
    let pq = p * q;
    let pr = p * r;
    let rotary = Matrix3::identity() * q.trace() - q - zx * q * zx.transpose();
    let h = sym(pr * c.transpose() * m) - Matrix3::identity() * (pr.dot(c) * m) + sym(pq)
        - Matrix3::identity() * pq.trace();
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&(p * m));
    out.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(p * cx.transpose() * m));
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(cx * p * m));
    out.fixed_view_mut::<3, 3>(3, 3).copy_from(&(rotary + h));
    out
}

/// The Coriolis density `G_s` (kg/m, kg, kg m) of a rigid body or a section with mass `m`,
/// mass centre `c` and second moment of mass `q` about its reference point, for the hub axis
/// `z` (all in one frame): with the material points `r_p = u + theta x rho = B (u, theta)`,
/// `B = [I, -[rho]x]`, the kinetic energy's cross term `int r_p' . (Omega z x r_p) dm` gives
/// `2 Omega int B^T [z]x B dm` on the rates, `G_s = [[m Z, -Z [m c]x], [[m c]x Z, [q z]x]]`,
/// `Z = [z]x`; skew-symmetric.
pub fn coriolis_density(
    m: f64,
    c: &Vector3<f64>,
    q: &Matrix3<f64>,
    z: &Vector3<f64>,
) -> Matrix6<f64> {
    let zx = z.cross_matrix();
    let sx = (c * m).cross_matrix();
    let mut out = Matrix6::zeros();
    out.fixed_view_mut::<3, 3>(0, 0).copy_from(&(zx * m));
    out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-zx * sx));
    out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(sx * zx));
    out.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(q * z).cross_matrix());
    out
}

/// Mass m (kg/m), mass centre c (m) and second moment of mass Q about the reference axis
/// (kg m) of a section from its 6x6 mass matrix, taken as a lamina: the rotary block
/// `J = int [rho]x^T [rho]x dm` gives `Q22 = J33`, `Q33 = J22`, `Q23 = -J23`, the rest 0.
fn lamina(mass: &Matrix6<f64>) -> (f64, Vector3<f64>, Matrix3<f64>) {
    let m = mass[(0, 0)];
    let c = if m > 0.0 {
        Vector3::new(0.0, -mass[(0, 5)] / m, mass[(0, 4)] / m)
    } else {
        Vector3::zeros()
    };
    let mut q = Matrix3::zeros();
    q[(1, 1)] = mass[(5, 5)];
    q[(2, 2)] = mass[(4, 4)];
    q[(1, 2)] = -mass[(4, 5)];
    q[(2, 1)] = -mass[(4, 5)];
    (m, c, q)
}

/// The matrices the hub speed adds, per unit Omega^2, over every DOF in the hub frame.
#[derive(Clone, Debug)]
pub struct SpinMatrices {
    /// Geometric stiffness K_G of the centrifugal axial force (stiffness per unit Omega^2: kg, kg m, kg m^2).
    pub geometric: DMatrix<f64>,
    /// The centrifugal matrix C (spin softening and propeller moment; kg, kg m, kg m^2).
    pub centrifugal: DMatrix<f64>,
    /// The axial force per unit Omega^2 at the root (kg m): F1(0) / Omega^2.
    pub root_axial: f64,
    /// The Coriolis matrix G per unit Omega (skew-symmetric; kg, kg m, kg m^2): the equations
    /// of motion carry `2 Omega G q'` ([`coriolis_density`]).
    pub coriolis: DMatrix<f64>,
}

/// The section's own centrifugal moment per length and per unit Omega^2 about its
/// reference point, `int rho x P rho dm` (kg m^2 per m: N m/m per (rad/s)^2), hub frame,
/// from the second moment `q` (hub frame, kg m).
fn own_moment(q: &Matrix3<f64>) -> Vector3<f64> {
    let p = Matrix3::identity() - Vector3::z() * Vector3::z().transpose();
    let pq = p * q;
    Vector3::new(
        pq[(2, 1)] - pq[(1, 2)],
        pq[(0, 2)] - pq[(2, 0)],
        pq[(1, 0)] - pq[(0, 1)],
    )
}

/// The centrifugal force and moment resultants per unit Omega^2 (kg m, kg m^2) carried
/// through each node, hub frame: entry e is the resultant of the loads outboard of node e
/// (on elements e.. and the tip), its moment about node e.
fn outboard_forces(mesh: &Mesh) -> Vec<(Vector3<f64>, Vector3<f64>)> {
    let p = Matrix3::identity() - Vector3::z() * Vector3::z().transpose();
    let ne = mesh.elements.len();
    let mut out = vec![(Vector3::zeros(), Vector3::zeros()); ne + 1];
    if let Some(t) = &mesh.tip_mass {
        let c = mesh.tip_frame * t.offset;
        let f = p * (mesh.nodes[ne] + c) * t.mass;
        let jc = mesh.tip_frame * t.inertia * mesh.tip_frame.transpose();
        let qc = Matrix3::identity() * (jc.trace() / 2.0) - jc;
        out[ne] = (f, c.cross(&f) + own_moment(&qc));
    }
    for e in (0..ne).rev() {
        let (f, m) = section_forces(mesh, &out, e, 0.0);
        out[e] = (f, m);
    }
    out
}

/// The section forces per unit Omega^2 (F, M) (kg m, kg m^2) in element `e` at `x` (m) from
/// node e, hub frame, given the resultants `outboard` at nodes e + 1.. (M about r(x)).
fn section_forces(
    mesh: &Mesh,
    outboard: &[(Vector3<f64>, Vector3<f64>)],
    e: usize,
    x: f64,
) -> (Vector3<f64>, Vector3<f64>) {
    let el = &mesh.elements[e];
    let (m, c, q) = lamina(el.section.mass());
    let l = el.element.length();
    let p = Matrix3::identity() - Vector3::z() * Vector3::z().transpose();
    let e1 = el.frame.column(0).into_owned();
    let cc = el.frame * c;
    // the load per length m (g + xi h) at r(xi) + cc
    let g = p * (mesh.nodes[e] + cc) * m;
    let h = p * e1 * m;
    let (f_b, m_b) = outboard[e + 1];
    let d = l - x;
    let force = f_b + g * d + h * ((l * l - x * x) / 2.0);
    // the load lumped at the mass centre, corrected by the section's own moment about it
    let q_h = el.frame * q * el.frame.transpose();
    let i2 = (l * l * l - x * x * x) / 3.0 - x * (l * l - x * x) / 2.0;
    let moment = m_b
        + (e1 * d).cross(&f_b)
        + e1.cross(&g) * (d * d / 2.0)
        + e1.cross(&h) * i2
        + cc.cross(&g) * d
        + cc.cross(&h) * ((l * l - x * x) / 2.0)
        + (own_moment(&q_h) - cc.cross(&(p * cc)) * m) * d;
    (force, moment)
}

/// The axial force per unit Omega^2 F1(x) / Omega^2 (kg m) in element `e` at `x` (m).
fn axial_force(mesh: &Mesh, outboard: &[(Vector3<f64>, Vector3<f64>)], e: usize, x: f64) -> f64 {
    let e1 = mesh.elements[e].frame.column(0).into_owned();
    e1.dot(&section_forces(mesh, outboard, e, x).0)
}

/// The element's geometric and centrifugal matrices per unit Omega^2 in its frame (the
/// trapeze term on the rate of twist if `trapeze`).
fn element_spin(
    mesh: &Mesh,
    outboard: &[(Vector3<f64>, Vector3<f64>)],
    e: usize,
    trapeze: bool,
) -> (Matrix12, Matrix12) {
    let el = &mesh.elements[e];
    let element: &Element = &el.element;
    let (m, c, q) = lamina(el.section.mass());
    let w = Matrix3::new(
        1.0,
        0.0,
        -c[2],
        0.0,
        1.0,
        c[1],
        -c[2],
        c[1],
        if trapeze && m > 0.0 {
            q.trace() / m
        } else {
            0.0
        },
    );
    let r_t = el.frame.transpose();
    let mut g = element.geometric_stiffness(|x| axial_force(mesh, outboard, e, x), &w);
    g += element.prestress_stiffness(|x| {
        let (f, mo) = section_forces(mesh, outboard, e, x);
        let (mut f, mo) = (r_t * f, r_t * mo);
        // the axial force acts through `geometric_stiffness`
        f[0] = 0.0;
        nalgebra::Vector6::new(f[0], f[1], f[2], mo[0], mo[1], mo[2])
    });
    let z = r_t * Vector3::z();
    let a = r_t * mesh.nodes[e];
    let cs = element
        .integrate_on_shapes(|x| centrifugal_density(m, &c, &q, &(a + Vector3::x() * x), &z));
    (g, cs)
}

impl SpinMatrices {
    /// K_G and C of `mesh` per unit Omega^2, assembled over every node.
    pub fn new(mesh: &Mesh) -> Self {
        Self::with_trapeze(mesh, true)
    }

    /// [`SpinMatrices::new`] with (`trapeze` true, the model's) or without the trapeze
    /// effect, the axial force on the rate of twist through the section's polar second moment
    /// `F1 (tr Q / m) theta1'^2 / 2`: a geometrically exact beam of rigid sections (the
    /// Reissner-Simo beam of BeamDyn and GXBeam) does not have it, which makes the two
    /// comparable.
    pub fn with_trapeze(mesh: &Mesh, trapeze: bool) -> Self {
        let outboard = outboard_forces(mesh);
        let parts: Vec<(Matrix12, Matrix12)> = (0..mesh.elements.len())
            .map(|e| element_spin(mesh, &outboard, e, trapeze))
            .collect();
        let geometric = mesh.assemble_by_index(|e| parts[e].0, &Matrix6::zeros());
        let tip = match &mesh.tip_mass {
            Some(t) => {
                let r_t = mesh.tip_frame.transpose();
                let q = Matrix3::identity() * (t.inertia.trace() / 2.0) - t.inertia
                    + t.offset * t.offset.transpose() * t.mass;
                centrifugal_density(
                    t.mass,
                    &t.offset,
                    &q,
                    &(r_t * mesh.nodes[mesh.elements.len()]),
                    &(r_t * Vector3::z()),
                )
            }
            None => Matrix6::zeros(),
        };
        let centrifugal = mesh.assemble_by_index(|e| parts[e].1, &tip);
        let root_axial = axial_force(mesh, &outboard, 0, 0.0);
        let tip_coriolis = match &mesh.tip_mass {
            Some(t) => {
                let q = Matrix3::identity() * (t.inertia.trace() / 2.0) - t.inertia
                    + t.offset * t.offset.transpose() * t.mass;
                let z = mesh.tip_frame.transpose() * Vector3::z();
                coriolis_density(t.mass, &t.offset, &q, &z)
            }
            None => Matrix6::zeros(),
        };
        let coriolis = mesh.assemble_by_index(
            |e| {
                let el = &mesh.elements[e];
                let (m, c, q) = lamina(el.section.mass());
                let z = el.frame.transpose() * Vector3::z();
                el.element
                    .integrate_skew_on_shapes(|_| coriolis_density(m, &c, &q, &z))
            },
            &tip_coriolis,
        );
        Self {
            geometric,
            centrifugal,
            root_axial,
            coriolis,
        }
    }

    /// The stiffness at the hub speed `omega` (rad/s): K + omega^2 (K_G - C).
    pub fn stiffness_at_speed(&self, mesh: &Mesh, omega: f64) -> DMatrix<f64> {
        let w2 = omega * omega;
        mesh.stiffness() + (&self.geometric - &self.centrifugal) * w2
    }
}

/// The largest root axial strain for which the modes at speed hold, as for the planar arm
/// ([`crate::physics::modes::MAX_ROOT_STRAIN`]): the prestress is linear.
pub use crate::physics::modes::MAX_ROOT_STRAIN;

/// The largest hub speed |Omega| (rad/s) at which the centrifugal axial force at the root
/// strains the root section by at most [`MAX_ROOT_STRAIN`]: `sqrt(0.01 / (S11 F1(0)/Omega^2))`
/// with S11 the root section's axial compliance (infinite without axial force).
pub fn max_hub_speed(mesh: &Mesh, spin: &SpinMatrices) -> f64 {
    let s11 = mesh.elements[0].section.compliance()[(0, 0)];
    let strain = s11 * spin.root_axial.abs();
    if strain > 0.0 {
        (MAX_ROOT_STRAIN / strain).sqrt()
    } else {
        f64::INFINITY
    }
}

/// The first `count` modes of `mesh` at the constant hub speed `omega` (rad/s) about z, the
/// hub held (`Hub::Clamped`) or free (J_H = `hub_inertia`, kg m^2, linearised about steady
/// spin), without Coriolis. An error if K + omega^2 (K_G - C) with the root held is not
/// positive definite (divergence or buckling).
pub fn modes_at_speed(
    mesh: &Mesh,
    hub_inertia: f64,
    hub: Hub,
    omega: f64,
    count: usize,
) -> Result<SpatialModes, SpatialModesError> {
    let spin = SpinMatrices::new(mesh);
    let k = spin.stiffness_at_speed(mesh, omega);
    modes_with_stiffness(mesh, &k, hub_inertia, hub, count).map_err(|e| match e {
        SpatialModesError::StiffnessNotPositiveDefinite => {
            SpatialModesError::NotPositiveDefiniteAtSpeed { hub_speed: omega }
        }
        e => e,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Summed over three orthogonal hub axes, the softening parts (H = 0 at r = 0 with Q = 0
    /// off the lamina plane) add to twice the mass of a lamina: sum_a |P_a v|^2 = 2 |v|^2.
    #[test]
    fn softening_over_three_axes_is_twice_the_mass() {
        let (m, c) = (2.0, Vector3::new(0.0, 0.03, -0.02));
        let j = Matrix3::new(5e-4, 0.0, 0.0, 0.0, 2e-4, 1e-5, 0.0, 1e-5, 3e-4);
        let mass = crate::physics::spatial::section::rigid_mass(m, &c, &j);
        let (m1, c1, q) = lamina(&mass);
        assert!((m1 - m).abs() < 1e-15 && (c1 - c).norm() < 1e-15);
        let axes = [Vector3::x(), Vector3::y(), Vector3::z()];
        let mut sum = Matrix6::zeros();
        for z in &axes {
            let d = centrifugal_density(m, &c, &q, &Vector3::zeros(), z);
            // remove H (the rotation block's load part) to keep M_perp
            let p = Matrix3::identity() - z * z.transpose();
            let h = (p * q + q * p) * 0.5 - Matrix3::identity() * (p * q).trace();
            let mut mp = d;
            let blk = mp.fixed_view::<3, 3>(3, 3) - h;
            mp.fixed_view_mut::<3, 3>(3, 3).copy_from(&blk);
            sum += mp;
        }
        // the lamina's own rotary block (J11 = J22 + J33 about the reference axis)
        let lam = Matrix3::identity() * q.trace() - q;
        let mut want = mass * 2.0;
        want.fixed_view_mut::<3, 3>(3, 3).copy_from(&(lam * 2.0));
        assert!((sum - want).amax() < 1e-15, "{sum}\n{want}");
    }

    /// The propeller moment: a lamina section of a radial beam (axis x, the hub axis z = e3)
    /// twisted by theta1 has the centrifugal stiffness -C_11 = int rho2^2 - int rho3^2 per
    /// unit Omega^2 (a flat section turns into the plane of rotation).
    #[test]
    fn twist_of_a_radial_lamina_has_the_propeller_moment() {
        let (a, b) = (3e-4, 1e-4); // int rho2^2 dm, int rho3^2 dm
        let q = Matrix3::new(0.0, 0.0, 0.0, 0.0, a, 0.0, 0.0, 0.0, b);
        let d = centrifugal_density(
            1.0,
            &Vector3::zeros(),
            &q,
            &Vector3::new(0.7, 0.0, 0.0),
            &Vector3::z(),
        );
        assert!((-d[(3, 3)] - (a - b)).abs() < 1e-18, "{}", d[(3, 3)]);
    }

    /// The axial force on the rate of twist (the trapeze term): with a uniform F1 and the weight
    /// tr Q / m on theta1', the torsion block of K_G is F1 (tr Q / m) / l [[1, -1], [-1, 1]]
    /// (theta1 is linear on an uncoupled element); and the slopes' block is the classical
    /// F1 / (30 l) [36, 3 l, -36, 3 l; ...] in each bending plane (shear-rigid: Hermite).
    #[test]
    fn geometric_stiffness_of_a_uniform_axial_force() {
        use crate::physics::spatial::element::tests::isotropic;
        use crate::physics::spatial::section::Section;
        let (sp, mp) = isotropic(false);
        let section = Section::from_properties(&sp, &mp).unwrap();
        let (l, f1, r2) = (0.3, 2.5, 4e-4);
        let el = Element::new(l, &section);
        let w = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, r2));
        let g = el.geometric_stiffness(|_| f1, &w);
        let t = f1 * r2 / l;
        assert!((g[(3, 3)] - t).abs() < 1e-12 * t && (g[(3, 9)] + t).abs() < 1e-12 * t);
        // lag plane (u2, theta3) at DOFs 1, 5, 7, 11
        let c = f1 / (30.0 * l);
        for (i, j, want) in [
            (1, 1, 36.0),
            (1, 5, 3.0 * l),
            (5, 5, 4.0 * l * l),
            (1, 7, -36.0),
        ] {
            assert!((g[(i, j)] - c * want).abs() < 1e-10 * c * 36.0, "{i} {j}");
        }
    }

    /// The second-order strains of finite rotations give, for an axial force alone on a
    /// shear-rigid element (u2' = theta3, u3' = -theta2), the classical 1/2 F1 (u2'^2 + u3'^2):
    /// `prestress_stiffness` with F = (F1, 0, 0) equals `geometric_stiffness` on the slopes.
    #[test]
    fn finite_rotation_strains_give_the_axial_geometric_stiffness() {
        use crate::physics::spatial::element::tests::isotropic;
        use crate::physics::spatial::section::Section;
        let (sp, mp) = isotropic(false);
        let section = Section::from_properties(&sp, &mp).unwrap();
        let el = Element::new(0.3, &section);
        let f1 = |x: f64| 2.0 + x - 3.0 * x * x;
        let a = el.prestress_stiffness(|x| nalgebra::Vector6::new(f1(x), 0.0, 0.0, 0.0, 0.0, 0.0));
        let w = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 0.0));
        let b = el.geometric_stiffness(f1, &w);
        assert!(
            (a - b).amax() <= 1e-9 * b.amax(),
            "{}",
            (a - b).amax() / b.amax()
        );
    }
}
