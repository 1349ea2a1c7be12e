r"""Geometrically exact (Simo-Reissner) 3D Timoshenko beam finite elements, written from
the equations for the swept-tip reference (swept_tip.py); nothing is taken from the
project's Rust sources.

Kinematics
----------
Hub frame (x radial, y in the hub plane, z the hub axis). Each straight segment has a
constant reference section frame Lambda0 = [e1 e2 e3] (columns in the hub frame): e1 the
axis, e3 = z, e2 = e3 x e1 (in the hub plane). The reference axis is parametrised by its
arc length s, so X' = e1. Configuration: the axis point x = X + u and the section frame
R(psi) Lambda0 with R(psi) = exp([psi]x) (psi the spatial rotation vector, one per node,
shared by the segments at the kink: the joint is rigid). Strains in the section frame

    Gamma = Lambda0^T R^T x' - (1, 0, 0),    K = Lambda0^T J_r(psi) psi'

(R^T R' = [J_r psi']x), with R = I + A [psi]x + B [psi]x^2, J_l = I + B [psi]x + C [psi]x^2,
J_r = J_l^T, A = sin t/t, B = (1 - cos t)/t^2, C = (t - sin t)/t^3, t = |psi|
(power series in t^2 for small t, so that complex steps work at psi = 0).

Energies per length: strain 1/2 Gamma^T diag(EA, kGA, kGA) Gamma + 1/2 K^T diag(GJ,
EI_2, EI_3) K (EI_2 bends about e2, deflection along e3); centrifugal potential of the
section's mass elements p = x + R Lambda0 eta about the z axis, -1/2 Omega^2 int rho
|P p|^2 dA (P = I - z z^T) = -1/2 Omega^2 [rho A |P x|^2 + w^T J w] + const, w =
Lambda0^T R^T z, J = rho diag(I_2 + I_3, I_2, I_3) the section's inertia tensor (centroid
on the axis); kinetic energy (relative to the hub, no Coriolis terms) 1/2 rho A |u_t|^2 +
1/2 Omega_b^T J Omega_b with Omega_b = Lambda0^T J_r(psi) psi_t.

Variations used in the analytic gradient (delta theta = J_l delta psi the spatial spin):
    delta(R^T a) = R^T [a]x J_l delta psi          (a fixed),
    delta(J_r(psi) a) = D_r(psi, a) delta psi,
    D_r = -(psi x a) B_t psi^T + B [a]x + (psi x (psi x a)) C_t psi^T
          + C ((psi.a) I + psi a^T - 2 a psi^T),   B_t = (A - 2B)/t^2, C_t = (B - 3C)/t^2
(B_t = B'(t)/t, C_t = C'(t)/t). The gradient is written with complex-analytic operations
only, so the tangent stiffness is its complex-step derivative (exact to rounding); the
gradient itself is checked against complex steps of the energy and the tangent against
central differences of the gradient (test_swept_tip.py).

Elements: 3-node Lagrange (quadratic) for u and psi; the strain energy with 2-point Gauss
(uniform reduced integration: no shear locking and no spurious zero-energy mode), mass
and centrifugal potential with 3 points (the consistent mass; exact for the translations).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix

Z = np.array([0.0, 0.0, 1.0])
SERIES_TERMS = 12  # power series in t^2 for |t^2| < 1: truncation below 1e-20
G2 = (np.array([-1.0, 1.0]) / math.sqrt(3.0), np.array([1.0, 1.0]))
G3 = (np.array([-math.sqrt(0.6), 0.0, math.sqrt(0.6)]), np.array([5.0, 8.0, 5.0]) / 9.0)


@dataclass(frozen=True)
class Section:
    """Stiffness and inertia constants of a uniform section (SI units). Index 2 is the
    in-plane axis e2, index 3 the hub axis e3 = z: ei2 = E I about e2 (flap), ei3 = E I
    about e3 (lag); rho_i2 = rho int eta3^2 dA, rho_i3 = rho int eta2^2 dA."""

    ea: float
    kga2: float
    kga3: float
    gj: float
    ei2: float
    ei3: float
    rho_a: float
    rho_i2: float
    rho_i3: float

    @property
    def c_gamma(self):
        return np.array([self.ea, self.kga2, self.kga3])

    @property
    def c_kappa(self):
        return np.array([self.gj, self.ei2, self.ei3])

    @property
    def inertia(self):
        """Section inertia tensor per length (diagonal in the section frame), kg m:
        about e1 rho (I_2 + I_3), about e2 rho int eta3^2 = rho I_2, about e3 rho I_3."""
        return np.array([self.rho_i2 + self.rho_i3, self.rho_i2, self.rho_i3])


def saint_venant_beta(ratio: float, terms: int = 200) -> float:
    """J = beta b h^3 of a solid b x h rectangle, ratio = b/h >= 1 (Timoshenko & Goodier)."""
    n = np.arange(1, 2 * terms, 2, dtype=float)
    s = np.sum(np.tanh(n * math.pi * ratio / 2.0) / n**5)
    return (1.0 - 192.0 / (math.pi**5 * ratio) * s) / 3.0


def rect_section(e, g, rho, kappa, b, h) -> Section:
    """Solid rectangle, width b along e2 (in the hub plane), thickness h along e3 (z)."""
    a, i2, i3 = b * h, b * h**3 / 12.0, h * b**3 / 12.0
    j = saint_venant_beta(b / h) * b * h**3
    return Section(e * a, kappa * g * a, kappa * g * a, g * j, e * i2, e * i3, rho * a, rho * i2, rho * i3)


# ------------------------------------------------------------------ rotations
def _coeffs(t2):
    """A, B, C and B_t = (A - 2B)/t^2, C_t = (B - 3C)/t^2 as functions of t2 = psi.psi
    (complex allowed)."""
    small = np.abs(t2) < 1.0
    a = np.zeros_like(t2)
    b = np.zeros_like(t2)
    c = np.zeros_like(t2)
    bt = np.zeros_like(t2)
    ct = np.zeros_like(t2)
    p = np.ones_like(t2)
    for k in range(SERIES_TERMS):
        sgn = (-1.0) ** k
        a = a + sgn * p / math.factorial(2 * k + 1)
        b = b + sgn * p / math.factorial(2 * k + 2)
        c = c + sgn * p / math.factorial(2 * k + 3)
        # B_t = 2 dB/d(t2): d/dt2 of (-1)^(k+1) t2^(k+1)/(2k+4)! ...
        bt = bt + 2.0 * (-1.0) ** (k + 1) * (k + 1) * p / math.factorial(2 * k + 4)
        ct = ct + 2.0 * (-1.0) ** (k + 1) * (k + 1) * p / math.factorial(2 * k + 5)
        p = p * t2
    ts = np.where(small, 1.0, t2)
    t = np.sqrt(ts)
    ac, bc, cc = np.sin(t) / t, (1.0 - np.cos(t)) / ts, (t - np.sin(t)) / (ts * t)
    a = np.where(small, a, ac)
    b = np.where(small, b, bc)
    c = np.where(small, c, cc)
    bt = np.where(small, bt, (ac - 2.0 * bc) / ts)
    ct = np.where(small, ct, (bc - 3.0 * cc) / ts)
    return a, b, c, bt, ct


def cross(a, b):
    return np.stack(
        [a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1], a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
         a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]], axis=-1)


def dot(a, b):
    return np.sum(a * b, axis=-1)


def skew(a):
    o = np.zeros(a.shape[:-1] + (3, 3), dtype=a.dtype)
    o[..., 0, 1], o[..., 0, 2], o[..., 1, 2] = -a[..., 2], a[..., 1], -a[..., 0]
    o[..., 1, 0], o[..., 2, 0], o[..., 2, 1] = a[..., 2], -a[..., 1], a[..., 0]
    return o


def rot_ops(psi):
    """R(psi), J_l(psi) and the coefficients (for D_r), batched over leading axes."""
    a, b, c, bt, ct = _coeffs(dot(psi, psi))
    s = skew(psi)
    s2 = s @ s
    eye = np.eye(3)
    r = eye + a[..., None, None] * s + b[..., None, None] * s2
    jl = eye + b[..., None, None] * s + c[..., None, None] * s2
    return r, jl, (b, c, bt, ct)


def mv(m, v):
    return np.einsum("...ij,...j->...i", m, v)


def mtv(m, v):
    return np.einsum("...ji,...j->...i", m, v)


def dr_t(psi, a, m, coef):
    """D_r(psi, a)^T m (the psi-gradient of m . J_r(psi) a)."""
    b, c, bt, ct = coef
    pa = cross(psi, a)
    ppa = cross(psi, pa)
    return (-psi * (bt * dot(pa, m))[..., None] + b[..., None] * cross(m, a) + psi * (ct * dot(ppa, m))[..., None]
            + c[..., None] * (dot(psi, a)[..., None] * m + a * dot(psi, m)[..., None] - 2.0 * psi * dot(a, m)[..., None]))


def shape(xi):
    n = np.stack([xi * (xi - 1.0) / 2.0, 1.0 - xi * xi, xi * (xi + 1.0) / 2.0], axis=-1)
    dn = np.stack([xi - 0.5, -2.0 * xi, xi + 0.5], axis=-1)
    return n, dn


# ------------------------------------------------------------------ mesh
@dataclass
class Mesh:
    """3-node elements along a polyline of straight segments; node 0 is the clamped root."""

    x: np.ndarray  # (nn, 3) reference node positions, m
    conn: np.ndarray  # (ne, 3) node numbers
    frame: np.ndarray  # (ne, 3, 3) Lambda0 per element (columns e1, e2, e3)
    length: np.ndarray  # (ne,) element lengths, m
    segment: np.ndarray  # (ne,) segment index

    @property
    def ndof(self):
        return 6 * len(self.x)


def polyline_mesh(points, counts) -> Mesh:
    """Segments points[k] -> points[k+1] (in the z = 0 plane) with counts[k] elements each."""
    xs, conn, frames, lens, seg = [np.asarray(points[0], float)], [], [], [], []
    for k, ne in enumerate(counts):
        p0, p1 = np.asarray(points[k], float), np.asarray(points[k + 1], float)
        e1 = (p1 - p0) / np.linalg.norm(p1 - p0)
        e2 = np.cross(Z, e1)
        lam = np.stack([e1, e2, Z], axis=1)
        for i in range(ne):
            start = len(xs) - 1
            for j in (1, 2):
                xs.append(p0 + (p1 - p0) * (2 * i + j) / (2 * ne))
            conn.append([start, start + 1, start + 2])
            frames.append(lam)
            lens.append(np.linalg.norm(p1 - p0) / ne)
            seg.append(k)
    return Mesh(np.array(xs), np.array(conn), np.array(frames), np.array(lens), np.array(seg))


# ------------------------------------------------------------------ element quantities
def _gather(mesh, q):
    """Element arrays of u and psi, (ne, 3, 3) each, from the global q (ndof,)."""
    qe = q.reshape(-1, 6)[mesh.conn]
    return qe[..., :3], qe[..., 3:]


def _strains(mesh, ue, pe, xi):
    """x', psi, psi' and strains at local points xi (ne, ng, 3)."""
    n, dn = shape(xi)
    jac = (2.0 / mesh.length)[:, None, None]
    xe = mesh.x[mesh.conn] + ue
    xp = np.einsum("gi,eij->egj", dn, xe) * jac
    psi = np.einsum("gi,eij->egj", n, pe)
    psip = np.einsum("gi,eij->egj", dn, pe) * jac
    r, jl, coef = rot_ops(psi)
    lam = mesh.frame[:, None]
    gam = mtv(lam, mtv(r, xp)) - np.array([1.0, 0.0, 0.0])
    kap = mtv(lam, mtv(jl, psip))  # J_r = J_l^T
    return n, dn, jac, xp, psi, psip, r, jl, coef, gam, kap


def strain_energy_elements(mesh, sec, q):
    ue, pe = _gather(mesh, q)
    xi, w = G2
    *_, gam, kap = _strains(mesh, ue, pe, xi)
    dens = 0.5 * (dot(gam * sec.c_gamma, gam) + dot(kap * sec.c_kappa, kap))
    return np.einsum("g,eg->e", w, dens) * mesh.length / 2.0


def strain_gradient_elements(mesh, sec, q, stress=None):
    """(ne, 3, 6) element gradients of the strain energy; with stress = (N, M) arrays
    (ne, 2, 3) in the section frame at the Gauss points the gradient of the fixed-stress
    work int (N . Gamma + M . K) instead (its Hessian at q = 0 is the geometric stiffness)."""
    ue, pe = _gather(mesh, q)
    xi, w = G2
    n, dn, jac, xp, psi, psip, r, jl, coef, gam, kap = _strains(mesh, ue, pe, xi)
    if stress is None:
        nmat, mmat = gam * sec.c_gamma, kap * sec.c_kappa
    else:
        nmat, mmat = stress
    lam = mesh.frame[:, None]
    nsp = mv(r, mv(lam, nmat))
    msp = mv(lam, mmat)
    g_xp = nsp
    g_psi = -mtv(jl, cross(xp, nsp)) + dr_t(psi, psip, msp, coef)
    g_psip = mv(jl, msp)
    wt = w[None, :, None] * (mesh.length / 2.0)[:, None, None]
    gu = np.einsum("gi,egj->eij", dn, g_xp * wt) * jac
    gp = np.einsum("gi,egj->eij", n, g_psi * wt) + np.einsum("gi,egj->eij", dn, g_psip * wt) * jac
    return np.concatenate([gu, gp], axis=-1)


def centrifugal_energy_elements(mesh, sec, q, omega):
    ue, pe = _gather(mesh, q)
    xi, w = G3
    n, _ = shape(xi)
    x = np.einsum("gi,eij->egj", n, mesh.x[mesh.conn] + ue)
    psi = np.einsum("gi,eij->egj", n, pe)
    r, _, _ = rot_ops(psi)
    wz = mtv(mesh.frame[:, None], mtv(r, np.broadcast_to(Z, psi.shape)))
    px = x * np.array([1.0, 1.0, 0.0])
    dens = -0.5 * omega**2 * (sec.rho_a * dot(px, px) + dot(wz * sec.inertia, wz))
    return np.einsum("g,eg->e", w, dens) * mesh.length / 2.0


def centrifugal_gradient_elements(mesh, sec, q, omega, rotational=True):
    ue, pe = _gather(mesh, q)
    xi, w = G3
    n, _ = shape(xi)
    x = np.einsum("gi,eij->egj", n, mesh.x[mesh.conn] + ue)
    psi = np.einsum("gi,eij->egj", n, pe)
    r, jl, _ = rot_ops(psi)
    lam = mesh.frame[:, None]
    zz = np.broadcast_to(Z, psi.shape)
    wz = mtv(lam, mtv(r, zz))
    g_x = -omega**2 * sec.rho_a * x * np.array([1.0, 1.0, 0.0])
    g_psi = omega**2 * mtv(jl, cross(zz, mv(r, mv(lam, wz * sec.inertia))))
    if not rotational:
        g_psi = 0.0 * g_psi
    wt = w[None, :, None] * (mesh.length / 2.0)[:, None, None]
    gu = np.einsum("gi,egj->eij", n, g_x * wt)
    gp = np.einsum("gi,egj->eij", n, g_psi * wt)
    return np.concatenate([gu, gp], axis=-1)


def stresses(mesh, sec, q):
    """Section-frame (N, M) at the strain-energy Gauss points, (ne, 2, 3) each."""
    ue, pe = _gather(mesh, q)
    *_, gam, kap = _strains(mesh, ue, pe, G2[0])
    return gam * sec.c_gamma, kap * sec.c_kappa


def linear_stresses(mesh, sec, q):
    """Stresses of the linearised strains Gamma = Lambda0^T (u' + e1 x psi), K = Lambda0^T psi'."""
    ue, pe = _gather(mesh, q)
    n, dn = shape(G2[0])
    jac = (2.0 / mesh.length)[:, None, None]
    up = np.einsum("gi,eij->egj", dn, ue) * jac
    psi = np.einsum("gi,eij->egj", n, pe)
    psip = np.einsum("gi,eij->egj", dn, pe) * jac
    lam = mesh.frame[:, None]
    e1 = mesh.frame[:, None, :, 0]
    gam = mtv(lam, up + cross(e1, psi))
    kap = mtv(lam, psip)
    return gam * sec.c_gamma, kap * sec.c_kappa


# ------------------------------------------------------------------ assembly
def _dofs(mesh):
    return (6 * mesh.conn[:, :, None] + np.arange(6)).reshape(len(mesh.conn), 18)


def assemble_vector(mesh, ge):
    g = np.zeros(mesh.ndof)
    np.add.at(g, _dofs(mesh), ge.reshape(len(mesh.conn), 18).real)
    return g


def assemble_matrix(mesh, ke):
    d = _dofs(mesh)
    rows = np.broadcast_to(d[:, :, None], ke.shape).ravel()
    cols = np.broadcast_to(d[:, None, :], ke.shape).ravel()
    return coo_matrix((ke.ravel(), (rows, cols)), shape=(mesh.ndof, mesh.ndof)).toarray()


def complex_step_hessian(mesh, grad_fn, q, step=1e-30):
    """Element Hessians (ne, 18, 18) of the element gradient grad_fn(mesh, q) -> (ne, 3, 6):
    each local DOF of every element stepped at once (an element's gradient depends on its
    own DOFs only, so the elements are evaluated on disjoint copies of their nodes)."""
    ne = len(mesh.conn)
    qe = q[_dofs(mesh)].astype(complex)
    he = np.zeros((ne, 18, 18))
    for j in range(18):
        pert = qe.copy()
        pert[:, j] += 1j * step
        he[:, :, j] = _element_grad_local(mesh, grad_fn, pert).reshape(ne, 18).imag / step
    return he


def _element_grad_local(mesh, grad_fn, qe):
    """Evaluate grad_fn on per-element DOF arrays qe (ne, 18) without a global vector."""
    local = Mesh(np.zeros((3 * len(mesh.conn), 3)), np.arange(3 * len(mesh.conn)).reshape(-1, 3), mesh.frame,
                 mesh.length, mesh.segment)
    local.x[:] = mesh.x[mesh.conn].reshape(-1, 3)
    return grad_fn(local, qe.reshape(-1))


def hessian(mesh, grad_fn, q):
    return assemble_matrix(mesh, complex_step_hessian(mesh, grad_fn, q))


def mass_matrix(mesh, sec, q):
    """Consistent mass about the configuration q (the rotational part through J_r(psi))."""
    ue, pe = _gather(mesh, q)
    xi, w = G3
    n, _ = shape(xi)
    psi = np.einsum("gi,eij->egj", n, pe)
    _, jl, _ = rot_ops(psi)
    jr = np.swapaxes(jl, -1, -2)
    lam = mesh.frame[:, None]
    jsp = np.swapaxes(jr, -1, -2) @ lam @ (sec.inertia[:, None] * np.swapaxes(lam, -1, -2)) @ jr
    wt = w[None, :] * (mesh.length / 2.0)[:, None]
    ne = len(mesh.conn)
    me = np.zeros((ne, 3, 6, 3, 6))
    nn = np.einsum("g,gi,gj,eg->eij", np.ones(len(w)), n, n, wt)
    for k in range(3):
        me[:, :, k, :, k] = sec.rho_a * nn
    me[:, :, 3:, :, 3:] = np.einsum("gi,gj,eg,egab->eiajb", n, n, wt, jsp)
    return assemble_matrix(mesh, me.reshape(ne, 18, 18))
