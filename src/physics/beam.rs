//! Finite-element model of hub + Euler-Bernoulli beam + tip mass (spec §3, paper eqs. 2-14).
//!
//! DOFs q = [theta, w1, w1', ..., wN, wN']: theta is the hub angle (the rigid-body line), and
//! (w_j, w_j') the elastic deflection and slope of node j relative to that line. Node 0 at the
//! hub is clamped to the rigid-body line, so the beam block has 2N DOFs, ordered
//! `2(j-1)` = w_j and `2(j-1)+1` = w_j'. With `shear_deformation` on, the elements are the
//! shear-deformable ones of [`crate::physics::timoshenko`] and the second DOF of a node is the
//! cross-section rotation psi_j relative to the rigid-body line instead of w_j'; everything
//! else (band structure, hub row, tip) is the same.

use crate::physics::linalg::SymBand;
use crate::physics::params::Params;
use crate::physics::timoshenko;
use nalgebra::{Matrix4, Vector4};

/// Elastic deflections w_j (m) of the free nodes j = 1..N, from beam-block values ordered as
/// the beam DOFs (a state's q_B, or a clamped mode shape). Node 0 is clamped: w_0 = 0.
pub fn node_deflections(q_b: &[f64]) -> impl Iterator<Item = f64> + '_ {
    q_b.iter().step_by(2).copied()
}

/// Elastic slopes w_j' (rad) of the free nodes j = 1..N, from beam-block values ordered as the
/// beam DOFs. Node 0 is clamped: w_0' = 0.
pub fn node_rotations(q_b: &[f64]) -> impl Iterator<Item = f64> + '_ {
    q_b.iter().skip(1).step_by(2).copied()
}

/// Half-bandwidth of the beam block: an element couples 4 consecutive DOFs.
pub const KD: usize = 3;

/// Cubic Hermite element stiffness matrix (paper eq. 12), `EI / le^3 * [...]` (N/m, N,
/// N m), DOFs (w_a, w_a', w_b, w_b').
#[rustfmt::skip]
pub fn element_stiffness(ei: f64, le: f64) -> Matrix4<f64> {
    let c = ei / (le * le * le);
    let (l, l2) = (le, le * le);
    Matrix4::new(
        12.0 * c,     6.0 * l * c,   -12.0 * c,    6.0 * l * c,
        6.0 * l * c,  4.0 * l2 * c,  -6.0 * l * c, 2.0 * l2 * c,
        -12.0 * c,    -6.0 * l * c,  12.0 * c,     -6.0 * l * c,
        6.0 * l * c,  2.0 * l2 * c,  -6.0 * l * c, 4.0 * l2 * c,
    )
}

/// Consistent element mass matrix (paper eq. 10), `q le / 420 * [...]` (kg, kg m, kg m^2),
/// DOFs (w_a, w_a', w_b, w_b').
#[rustfmt::skip]
pub fn element_mass(q: f64, le: f64) -> Matrix4<f64> {
    let c = q * le / 420.0;
    let (l, l2) = (le, le * le);
    Matrix4::new(
        156.0 * c,     22.0 * l * c,  54.0 * c,      -13.0 * l * c,
        22.0 * l * c,  4.0 * l2 * c,  13.0 * l * c,  -3.0 * l2 * c,
        54.0 * c,      13.0 * l * c,  156.0 * c,     -22.0 * l * c,
        -13.0 * l * c, -3.0 * l2 * c, -22.0 * l * c, 4.0 * l2 * c,
    )
}

/// Coupling of hub rotation and element DOFs: `int_a^{a+le} q x N_i(x) dx` (paper eq. 11,
/// M_JB; kg m, kg m^2), for an element starting at x = a.
pub fn element_coupling(q: f64, a: f64, le: f64) -> Vector4<f64> {
    // int N_i dxi = (1/2, le/12, 1/2, -le/12); int xi N_i dxi = (3/20, le/30, 7/20, -le/20)
    let s = Vector4::new(0.5, le / 12.0, 0.5, -le / 12.0);
    let t = Vector4::new(0.15, le / 30.0, 0.35, -le / 20.0);
    Vector4::from_fn(|i, _| q * le * (a * s[i] + le * t[i]))
}

/// Derivatives of the cubic Hermite shape functions with respect to x (1, 1, 1, 1) at the
/// local coordinate s = (x - x_a) / le in [0, 1].
fn hermite_slopes(s: f64, le: f64) -> Vector4<f64> {
    Vector4::new(
        (-6.0 * s + 6.0 * s * s) / le,
        1.0 - 4.0 * s + 3.0 * s * s,
        (6.0 * s - 6.0 * s * s) / le,
        3.0 * s * s - 2.0 * s,
    )
}

/// Element geometric (centrifugal) stiffness per unit hub speed squared,
/// `g_ij = int_a^{a+le} S(x) N_i'(x) N_j'(x) dx` (kg m, kg m^2, kg m^3), DOFs (w_a, w_a', w_b,
/// w_b'), with `S(x) = q (L^2 - x^2) / 2 + Mt L` (kg m): the axial tension is theta_dot^2 S(x).
/// The integrand is a polynomial of degree 6; 4-point Gauss-Legendre quadrature is exact
/// to degree 7.
pub fn element_geometric_stiffness(
    q: f64,
    tip_mass: f64,
    length: f64,
    a: f64,
    le: f64,
) -> Matrix4<f64> {
    // Gauss-Legendre nodes and weights on [-1, 1]
    let r1 = (3.0 / 7.0 - 2.0 / 7.0 * (6.0f64 / 5.0).sqrt()).sqrt();
    let r2 = (3.0 / 7.0 + 2.0 / 7.0 * (6.0f64 / 5.0).sqrt()).sqrt();
    let w1 = (18.0 + 30.0f64.sqrt()) / 36.0;
    let w2 = (18.0 - 30.0f64.sqrt()) / 36.0;
    let mut g = Matrix4::zeros();
    for (r, w) in [(-r2, w2), (-r1, w1), (r1, w1), (r2, w2)] {
        let s = 0.5 * (r + 1.0);
        let x = a + s * le;
        let tension = q * (length * length - x * x) / 2.0 + tip_mass * length;
        let d = hermite_slopes(s, le);
        g += d * d.transpose() * (tension * w * 0.5 * le);
    }
    g
}

/// Axial tension per unit hub speed squared at the root, S(0) = q L^2 / 2 + Mt L (kg m):
/// the root tension is theta_dot^2 S(0) (N).
pub fn root_tension_per_speed_squared(p: &Params) -> f64 {
    p.mass_per_length() * p.L * p.L / 2.0 + p.tip_mass * p.L
}

/// Geometric stiffness G (per unit hub speed squared) and the translational mass M_s
/// (M_BB without the tip inertia) of the Euler-Bernoulli beam block: the terms
/// `theta_dot^2 (G - M_s)` that the hub speed adds to K_BB (see docs/model.md, rotational
/// effects).
#[derive(Clone, Debug)]
pub struct RotationalMatrices {
    /// G = sum_e g_e (kg m, kg m^2, kg m^3).
    pub g_bb: SymBand,
    /// M_s: M_BB with the tip mass, without the tip rotary inertia (kg, kg m, kg m^2).
    pub m_s: SymBand,
}

impl RotationalMatrices {
    /// Assembles G and M_s for `p` and its model `model`. `None` for the shear-deformable
    /// element, whose rotational terms are not derived.
    pub fn new(p: &Params, model: &BeamModel) -> Option<Self> {
        if model.element != Element::EulerBernoulli {
            return None;
        }
        let q = p.mass_per_length();
        let mut g_bb = SymBand::zeros(model.nb(), KD);
        for e in 0..model.n_el {
            let ge = element_geometric_stiffness(q, p.tip_mass, p.L, e as f64 * model.le, model.le);
            let g = |i: usize| -> Option<usize> { (2 * e + i).checked_sub(2) };
            for i in 0..4 {
                let Some(gi) = g(i) else { continue };
                for j in 0..=i {
                    let Some(gj) = g(j) else { continue };
                    g_bb.add(gi, gj, ge[(i, j)]);
                }
            }
        }
        let mut m_s = model.m_bb.clone();
        let tip_rotation = model.tip() + 1;
        m_s.add(tip_rotation, tip_rotation, -p.tip_inertia);
        Some(Self { g_bb, m_s })
    }

    /// Beam stiffness at the hub speed `omega` (rad/s): K_BB + omega^2 (G - M_s).
    pub fn stiffness_at_speed(&self, model: &BeamModel, omega: f64) -> SymBand {
        let w2 = omega * omega;
        let softened = SymBand::combine(w2, &self.g_bb, -w2, &self.m_s);
        SymBand::combine(1.0, &model.k_bb, 1.0, &softened)
    }
}

/// The beam element type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Element {
    /// Euler-Bernoulli cubic Hermite element, DOFs (w, w') per node.
    EulerBernoulli,
    /// Shear-deformable element with interdependent interpolation, DOFs (w, psi) per node,
    /// with rotary inertia.
    Timoshenko {
        /// Shear parameter Phi = 12 EI / (kappa G A le^2) of one element (1).
        phi: f64,
    },
    /// The spatial beam's element ([`crate::physics::spatial::element`]): six DOFs per node,
    /// the model's [`BeamModel::spatial`] holds the rest.
    Spatial,
}

impl Element {
    /// The element `p` selects.
    pub fn of(p: &Params) -> Self {
        if p.shear_deformation {
            let le = p.L / p.elements as f64;
            Element::Timoshenko {
                phi: timoshenko::shear_parameter(p.ei(), p.kappa_g_a(), le),
            }
        } else {
            Element::EulerBernoulli
        }
    }

    /// A short name for reports.
    pub fn name(&self) -> &'static str {
        match self {
            Element::EulerBernoulli => "Euler-Bernoulli",
            Element::Timoshenko { .. } => "Timoshenko (shear-deformable)",
            Element::Spatial => "spatial (exact static Timoshenko, 6x6 sections)",
        }
    }
}

/// Mass, stiffness and damping of the arm. Matrices of the full (slipping) system are
/// `M = [[M_JJ, M_JB], [M_JB^T, M_BB]]`, `K = diag(0, K_BB)`, `C = diag(Fv, b1 M_BB + b2 K_BB)`.
///
/// One type serves both beams (docs/model.md, "One simulator, two beams"): the planar beam
/// ([`BeamModel::new`], 2 DOFs per free node) and the spatial one
/// ([`crate::physics::spatial::floating`], 6 DOFs per free node, `spatial` set). The simulator
/// sees only the matrices, the hub row, the tip DOF and the root functional.
#[derive(Clone, Debug)]
pub struct BeamModel {
    /// Number of elements N.
    pub n_el: usize,
    /// Element length le = L / N (m); the spatial beam's mean element length.
    pub le: f64,
    /// Bending stiffness EI (N m^2) of the planar beam (1 for the spatial beam, whose root
    /// functional is the moment itself).
    pub ei: f64,
    /// DOFs per free node: 2 (planar: w and w' or psi) or 6 (spatial: u, theta).
    pub dofs_per_node: usize,
    /// Position of the tip's in-plane transverse DOF in its node: 0 planar (w), 1 spatial (the
    /// circumferential displacement).
    pub tip_offset: usize,
    /// Distance of the tip from the hub axis (m): L planar.
    pub tip_radius: f64,
    /// Mass of the tip body, the impact's partner (kg).
    pub tip_mass: f64,
    /// The spatial beam's layout, rows and gravity sag (None: planar).
    pub spatial: Option<Box<crate::physics::spatial::floating::SpatialParts>>,
    /// The element type.
    pub element: Element,
    /// Beam mass M_BB including the tip mass on the tip w DOF and the tip inertia J_t on the
    /// tip rotation DOF (kg, kg m, kg m^2).
    pub m_bb: SymBand,
    /// Beam stiffness K_BB (N/m, N, N m).
    pub k_bb: SymBand,
    /// Hub-beam coupling row M_JB, including Mt L on the tip w DOF and J_t on the tip
    /// rotation DOF (kg m, kg m^2).
    pub m_jb: Vec<f64>,
    /// Total inertia about the motor axis M_JJ = J_H + q L^3 / 3 + Mt L^2 + J_t, plus
    /// rho I L with shear deformation (kg m^2).
    pub m_jj: f64,
    /// Viscous hub friction Fv = C_JJ (N m s/rad).
    pub fv: f64,
    /// b1: mass-proportional Rayleigh coefficient (1/s), eq. (14).
    pub b1: f64,
    /// b2: stiffness-proportional Rayleigh coefficient (s), eq. (14).
    pub b2: f64,
}

impl BeamModel {
    /// Assembles M, K and the coupling for `p` (Rayleigh coefficients zero until
    /// [`BeamModel::set_rayleigh`]). `p` must be valid.
    pub fn new(p: &Params) -> Self {
        let n_el = p.elements as usize;
        let nb = 2 * n_el;
        let le = p.L / n_el as f64;
        let q = p.mass_per_length();
        let ei = p.ei();
        let element = Element::of(p);
        // the shear parameter of the shear-deformable element (None: Euler-Bernoulli)
        let shear = match element {
            Element::Timoshenko { phi } => Some(phi),
            _ => None,
        };
        // rho I: rotary inertia per length, only with the shear-deformable element
        let rho_i = match shear {
            None => 0.0,
            Some(_) => p.rotary_inertia_per_length(),
        };
        let (ke, me) = match shear {
            None => (element_stiffness(ei, le), element_mass(q, le)),
            Some(phi) => (
                timoshenko::element_stiffness(ei, le, phi),
                timoshenko::element_mass(q, rho_i, le, phi),
            ),
        };
        let mut m_bb = SymBand::zeros(nb, KD);
        let mut k_bb = SymBand::zeros(nb, KD);
        let mut m_jb = vec![0.0; nb];
        for e in 0..n_el {
            let a = e as f64 * le;
            let ce = match shear {
                None => element_coupling(q, a, le),
                Some(phi) => timoshenko::element_coupling(q, rho_i, a, le, phi),
            };
            // local DOF i -> global index (None for the clamped root node)
            let g = |i: usize| -> Option<usize> { (2 * e + i).checked_sub(2) };
            for i in 0..4 {
                let Some(gi) = g(i) else { continue };
                m_jb[gi] += ce[i];
                for j in 0..=i {
                    let Some(gj) = g(j) else { continue };
                    m_bb.add(gi, gj, me[(i, j)]);
                    k_bb.add(gi, gj, ke[(i, j)]);
                }
            }
        }
        // SymBand stores one slot per symmetric pair: each (i >= j) pair is added once.
        let tip = nb - 2;
        m_bb.add(tip, tip, p.tip_mass);
        m_jb[tip] += p.tip_mass * p.L;
        // the tip's absolute rotation is theta + (tip rotation DOF)
        m_bb.add(tip + 1, tip + 1, p.tip_inertia);
        m_jb[tip + 1] += p.tip_inertia;
        let m_jj = p.hub_inertia
            + q * p.L.powi(3) / 3.0
            + p.tip_mass * p.L * p.L
            + rho_i * p.L
            + p.tip_inertia;
        Self {
            n_el,
            le,
            ei,
            dofs_per_node: 2,
            tip_offset: 0,
            tip_radius: p.L,
            tip_mass: p.tip_mass,
            spatial: None,
            element,
            m_bb,
            k_bb,
            m_jb,
            m_jj,
            fv: p.viscous_friction,
            b1: 0.0,
            b2: 0.0,
        }
    }

    /// Number of beam DOFs: 2N planar, 6N spatial.
    pub fn nb(&self) -> usize {
        self.dofs_per_node * self.n_el
    }

    /// Index of the tip deflection w(L) in the beam block (spatial: the tip's circumferential
    /// displacement, the lag deflection).
    pub fn tip(&self) -> usize {
        self.dofs_per_node * (self.n_el - 1) + self.tip_offset
    }

    /// The root moment (N m) from the root functional [`BeamModel::root_curvature`]: EI times
    /// the curvature for the planar beam, the functional itself (the lag bending moment about
    /// section axis 3) for the spatial beam.
    pub fn root_moment(&self, root: f64) -> f64 {
        match self.element {
            Element::Spatial => root,
            _ => self.ei * root,
        }
    }

    /// Sets the Rayleigh coefficients from the first two clamped frequencies and their damping
    /// ratios. b1, b2: Rayleigh coefficients, eq. (14).
    pub fn set_rayleigh(&mut self, omega1: f64, omega2: f64, zeta1: f64, zeta2: f64) {
        let (b1, b2) = rayleigh(omega1, omega2, zeta1, zeta2);
        self.b1 = b1;
        self.b2 = b2;
    }

    /// Damping ratio that the Rayleigh matrix gives a mode of frequency omega:
    /// zeta = b1 / (2 omega) + b2 omega / 2.
    pub fn rayleigh_zeta(&self, omega: f64) -> f64 {
        self.b1 / (2.0 * omega) + self.b2 * omega / 2.0
    }

    /// `r = -K_BB q - C_BB v` (the beam block's elastic and damping forces) with
    /// C_BB = b1 M_BB + b2 K_BB: -K_BB (q + b2 v) - b1 M_BB v; `t` is scratch.
    pub fn elastic_residual(&self, q: &[f64], v: &[f64], r: &mut [f64], t: &mut [f64]) {
        for i in 0..q.len() {
            t[i] = q[i] + self.b2 * v[i];
        }
        self.k_bb.mul_vec(t, r);
        self.m_bb.mul_vec(v, t);
        for i in 0..q.len() {
            r[i] = -r[i] - self.b1 * t[i];
        }
    }

    /// C_BB = b1 M_BB + b2 K_BB (eq. 13).
    pub fn c_bb(&self) -> SymBand {
        SymBand::combine(self.b1, &self.m_bb, self.b2, &self.k_bb)
    }

    /// Dense full mass matrix (2N+1)^2, row-major, DOF 0 = theta.
    pub fn full_mass_dense(&self) -> Vec<f64> {
        let nb = self.nb();
        let n = nb + 1;
        let bb = self.m_bb.to_dense();
        let mut m = vec![0.0; n * n];
        m[0] = self.m_jj;
        for i in 0..nb {
            m[i + 1] = self.m_jb[i];
            m[(i + 1) * n] = self.m_jb[i];
            for j in 0..nb {
                m[(i + 1) * n + j + 1] = bb[i * nb + j];
            }
        }
        m
    }

    /// Dense full stiffness matrix (2N+1)^2 (zero hub row and column).
    pub fn full_stiffness_dense(&self) -> Vec<f64> {
        let nb = self.nb();
        let n = nb + 1;
        let bb = self.k_bb.to_dense();
        let mut k = vec![0.0; n * n];
        for i in 0..nb {
            for j in 0..nb {
                k[(i + 1) * n + j + 1] = bb[i * nb + j];
            }
        }
        k
    }

    /// Bending curvature at the root from element 1's interpolation (1/m): w''(0) = (6 w1 -
    /// 2 le w1') / le^2 for Euler-Bernoulli, psi'(0) for the shear-deformable element. EI
    /// times it is the root moment. For the spatial beam the root lag moment M3 (N m) of
    /// element 1's section forces ([`BeamModel::root_moment`] maps both to the moment).
    pub fn root_curvature(&self, q_b: &[f64]) -> f64 {
        match self.element {
            Element::Spatial => self.spatial().rows.root_lag.dot(q_b),
            Element::EulerBernoulli => {
                (6.0 * q_b[0] - 2.0 * self.le * q_b[1]) / (self.le * self.le)
            }
            Element::Timoshenko { phi } => {
                timoshenko::root_rotation_gradient(q_b[0], q_b[1], self.le, phi)
            }
        }
    }
}

impl BeamModel {
    /// The spatial beam's parts (panics for the planar beam: a programming error).
    pub fn spatial(&self) -> &crate::physics::spatial::floating::SpatialParts {
        self.spatial.as_deref().expect("a spatial beam model")
    }
}

/// b1, b2: Rayleigh coefficients, eq. (14), from two frequencies (rad/s) and damping ratios.
pub fn rayleigh(w1: f64, w2: f64, z1: f64, z2: f64) -> (f64, f64) {
    let d = w2 * w2 - w1 * w1;
    let b1 = 2.0 * w1 * w2 * (z1 * w2 - z2 * w1) / d;
    let b2 = 2.0 * (z2 * w2 - z1 * w1) / d;
    (b1, b2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nodal_values_follow_the_dof_order() {
        let q = [1.0, -1.0, 2.0, -2.0, 3.0, -3.0];
        assert_eq!(node_deflections(&q).collect::<Vec<_>>(), [1.0, 2.0, 3.0]);
        assert_eq!(node_rotations(&q).collect::<Vec<_>>(), [-1.0, -2.0, -3.0]);
        assert_eq!(node_deflections(&[]).count(), 0);
    }

    #[test]
    fn rigid_rotation_is_exact_in_the_mass_matrix() {
        // The rigid line x*theta is a cubic, so the Hermite mesh represents it exactly: the
        // kinetic energy of a rigid rotation must give M_JJ - J_H.
        let p = Params::default();
        let m = BeamModel::new(&p);
        let nb = m.nb();
        let r: Vec<f64> = (0..nb)
            .map(|k| {
                if k % 2 == 0 {
                    (k / 2 + 1) as f64 * m.le
                } else {
                    1.0
                }
            })
            .collect();
        // rigid line: r^T M_BB r + 2 * (root slope part) ... M_JB = M_full * r_full restricted
        let mut mr = vec![0.0; nb];
        m.m_bb.mul_vec(&r, &mut mr);
        // the root node's slope DOF (1 on the rigid line) is not in the beam block; its
        // contribution is element 1's column 1 times 1.
        let me = element_mass(p.mass_per_length(), m.le);
        mr[0] += me[(2, 1)];
        mr[1] += me[(3, 1)];
        for (k, (x, y)) in mr.iter().zip(&m.m_jb).enumerate() {
            assert!((x - y).abs() < 1e-14, "{k}: {x} {y}");
        }
        let q = p.mass_per_length();
        let expect = p.hub_inertia + q * p.L.powi(3) / 3.0 + p.tip_mass * p.L * p.L;
        assert!((m.m_jj - expect).abs() < 1e-15);
        // the rigid line's kinetic energy: with the root slope (1 on the rigid line) the full
        // assembly gives the beam's and the tip's inertia about the hub, M_JJ - J_H; the
        // beam block lacks the root slope's row and column, element 1's entries (1, 1) and
        // (2..3, 1) against r_0 = le, r_1 = 1.
        let without_root =
            m.m_jj - p.hub_inertia - 2.0 * (me[(2, 1)] * r[0] + me[(3, 1)] * r[1]) - me[(1, 1)];
        let rmr = m.m_bb.quad(&r);
        assert!(
            (rmr - without_root).abs() <= 1e-14 * expect,
            "{rmr} {without_root}"
        );
    }

    /// The element matrices are symmetric, the stiffness has the two rigid-body modes of a
    /// beam element (translation w = 1 and rotation w = x) as its null space, and the mass
    /// matrix gives the element mass q le for a translation.
    #[test]
    fn element_matrices_have_the_rigid_modes() {
        let (ei, q, le) = (2.3, 0.26, 0.051);
        let (k, m) = (element_stiffness(ei, le), element_mass(q, le));
        assert_eq!(k, k.transpose());
        assert_eq!(m, m.transpose());
        let translation = Vector4::new(1.0, 0.0, 1.0, 0.0);
        let rotation = Vector4::new(0.0, 1.0, le, 1.0);
        let scale = ei / (le * le * le);
        for r in [translation, rotation] {
            assert!((k * r).amax() < 1e-12 * scale, "{}", k * r);
        }
        let mass = (translation.transpose() * m * translation)[(0, 0)];
        assert!((mass - q * le).abs() < 1e-15, "{mass}");
    }

    /// With a constant tension (q = 0, tension Mt L) the quadrature gives the classical
    /// element geometric stiffness S / (30 le) [36, 3 le, -36, 3 le; ...]; a rigid
    /// translation has no geometric stiffness.
    #[test]
    #[rustfmt::skip]
    fn geometric_stiffness_of_a_constant_tension_is_the_classical_matrix() {
        let (mt, length, a, le) = (0.153, 0.7652, 0.2, 0.051);
        let g = element_geometric_stiffness(0.0, mt, length, a, le);
        let c = mt * length / (30.0 * le);
        let (l, l2) = (le, le * le);
        let expect = Matrix4::new(
            36.0 * c,      3.0 * l * c,   -36.0 * c,     3.0 * l * c,
            3.0 * l * c,   4.0 * l2 * c,  -3.0 * l * c,  -l2 * c,
            -36.0 * c,     -3.0 * l * c,  36.0 * c,      -3.0 * l * c,
            3.0 * l * c,   -l2 * c,       -3.0 * l * c,  4.0 * l2 * c,
        );
        assert!((g - expect).amax() < 1e-13 * expect.amax(), "{g}");
        let translation = Vector4::new(1.0, 0.0, 1.0, 0.0);
        assert!((g * translation).amax() < 1e-13 * expect.amax());
    }

    /// For a rigid rotation w = x (slope 1 everywhere) the assembled quadratic form is
    /// int_0^L S dx = q L^3 / 3 + Mt L^2, the exact integral (the root node's slope is
    /// element 1's local DOF, which is clamped in the assembled G; use the element sum).
    #[test]
    fn geometric_stiffness_integrates_the_tension() {
        let p = Params::default();
        let (q, n) = (p.mass_per_length(), 15);
        let le = p.L / n as f64;
        let line = Vector4::new(0.0, 1.0, le, 1.0);
        let total: f64 = (0..n)
            .map(|e| {
                let a = e as f64 * le;
                let g = element_geometric_stiffness(q, p.tip_mass, p.L, a, le);
                (line.transpose() * g * line)[(0, 0)]
            })
            .sum();
        let expect = q * p.L.powi(3) / 3.0 + p.tip_mass * p.L * p.L;
        assert!((total - expect).abs() < 1e-14 * expect, "{total} {expect}");
    }

    #[test]
    fn rayleigh_reproduces_the_two_ratios() {
        let (b1, b2) = rayleigh(8.0, 80.0, 0.001, 0.003);
        let z = |w: f64| b1 / (2.0 * w) + b2 * w / 2.0;
        assert!((z(8.0) - 0.001).abs() < 1e-15);
        assert!((z(80.0) - 0.003).abs() < 1e-15);
    }
}
