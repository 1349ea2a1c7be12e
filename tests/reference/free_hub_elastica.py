r"""Impact and torque steps of the free hub with a geometrically exact beam: a
reference for the rotational effects, independent of the project's code.

System (docs/model.md): a rigid hub (inertia J_H, angle theta) turns freely about a
vertical axis; an Euler-Bernoulli beam (length L, bending stiffness EI, mass per length
rho A) is clamped to it at s = 0 and carries a point mass M_t at s = L. No gravity, no
damping, no friction; a constant hub torque tau may act.

Model: the inextensible, unshearable planar elastica in the frame turning with theta.
alpha(s, t) is the tangent angle relative to the hub's rigid line (alpha(0) = 0, the
clamp); the material point at arc length s is at (exactly)

    rho(s) = int_0^s (cos alpha, sin alpha) ds'           (hub frame, e1 along the line)

and the strain energy is V = 1/2 int_0^L EI alpha'^2 ds. Generalised coordinates: theta
and the coefficients q of alpha = sum q_i N_i(s). With rho_i = d rho/d q_i = int_0^s N_i
(-sin alpha, cos alpha) ds', the velocity quadratic part of rho'' g = int_0^s alpha_t^2
(-cos alpha, -sin alpha) ds', the relative velocity v = sum rho_i q_i', the mass measure
dm = rho A ds + M_t delta(s - L) ds and k x (a, b) = (-b, a), d'Alembert's principle gives
the exact equations (no small-angle expansion)

    hub:  [J_H + int |rho|^2 dm] theta'' + sum_j q_j'' int (rho x rho_j) dm
          + int [rho x g + 2 theta' rho . v] dm = tau
    beam: theta'' int (rho x rho_i) dm + sum_j q_j'' int rho_i . rho_j dm + (K q)_i
          + int rho_i . [g + 2 theta' k x v - theta'^2 rho] dm = 0

(a x b = a_x b_y - a_y b_x), a symmetric mass matrix M(q). Their invariants, which the
data record: the energy E = 1/2 [theta', q'] M [theta', q']^T + 1/2 q^T K q (E - tau theta
is constant) and the angular momentum H = M_00 theta' + sum_j M_0j q_j' about the axis
(H - tau t is constant).

Discretisation: alpha on n_e equal elements of C0 Lagrange polynomials of degree p
(the production mesh: 30 cubic elements); on each element, 8 Chebyshev-Lobatto points
carry the fields, with Clenshaw-Curtis weights and the spectral cumulative integration
for rho, rho_i and g. The Ritz basis is the lowest N_MODES = 24 linear clamped modes of that
mesh (the eigenvectors of K and of M at q = 0, tip mass included): the geometry stays
exact, only the highest mesh modes (above 3e4 rad/s) are left out, which the Radau steps
would otherwise have to resolve. The ODE is integrated with Radau IIA (scipy, order 5,
rtol 1e-8, atol 1e-11) with the Jacobian's stiff part [[0, I], [-M^-1 K, 0]].

Initial states: the program's impact state (flexarm impact --v0 V --set zeta1..3=0
--json; friction does not enter it, zeta1..3 do): the nodal w_j, w_j' (N = 15) define
cubic Hermite fields w(x), w_t(x); the elastica starts with alpha = w'(s), alpha_t =
w_t'(s) and the hub at rest, theta = 0. w' is quadratic on each of the program's
elements and the mesh refines them, so the field is represented exactly before the
projection on the modes (M-orthogonal, which for eigenvectors is also the K-orthogonal
one). The strain energy of alpha = w' is the program's 1/2 int EI w''^2 exactly; the
kinetic energy differs by O(w'^2) (the inextensible beam's points also move axially):
the mismatch is in the data ("mapping": the elastica's energy against the program's).
With the initial state scaled by 1e-4, the model reproduces the program's linear N = 15
model (hub speed and tip to 7 digits over 20 ms at v0 = -12): the linearisation is the
paper's model, the signs are the program's.

Convergence (v0 = -12, hub speed theta' at 12 ms, where it crosses zero at about 1000
rad/s^2 and is the most sensitive value; tip position normal to the rigid line at 12 ms):
* full FE (no modal truncation): 15 quadratic elements 0.2334146 rad/s, 30 quadratic
  0.2332390, 15 cubic 0.2332279; tip -7.338244e-2, -7.338332e-2, -7.338338e-2 m;
* modes of the 30-element cubic mesh: 10, 20, 30 modes: 0.2332344, 0.2332274, 0.2332301
  rad/s, tip -7.338339e-2, -7.338338e-2, -7.338338e-2 m;
* 8 vs 12 points per element, Radau rtol 1e-7 vs 1e-9: no change in 10 digits;
* all cases: see the report in the commit message (`--convergence` reruns every case
  with another discretisation and prints the largest changes of theta' and of the tip).

Over all cases, 16 instead of 24 modes change theta' by at most 3.0e-5 rad/s and the tip
by 3.7e-8 m (v0 = -20; 6.8e-6 and 6.9e-9 at v0 = -12, 6.3e-6 and 2.1e-9 for 2 N m), the
full FE of 15 cubic elements by 7.6e-6 rad/s (v0 = -12) and 1.8e-5 (v0 = -20).

The Exudyn cross-check (free_hub_exudyn.py, ANCF cable elements) agrees with these when
its axial stiffness is large (100 EA); with the arm's EA = 6.5e10 * 103.23e-6 N the axial
flexibility the elastica leaves out moves theta' by up to 2.3e-3 rad/s (v0 = -12, at the
zero crossing near 12 ms); see that file and free_hub_exudyn_EAx100.json.

Output: `python tests/reference/free_hub_elastica.py --write` writes
free_hub_elastica.json: per case the initial state, the histories of theta, theta', the
tip position in the hub frame (normal to and along the rigid line), E, H and the torque's
work tau theta, the largest |w(L)|/L and |theta'|.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
from dataclasses import dataclass
from pathlib import Path

# the dense solves are small: one BLAS thread (more only contend on a shared machine);
# effective when this module is the first to load numpy (the script, not always pytest)
for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import numpy as np  # noqa: E402
from numpy.polynomial import chebyshev as cheb  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402
from scipy.linalg import eigh  # noqa: E402


@dataclass(frozen=True)
class Arm:
    length: float = 0.7652  # m
    ei: float = 6.5e10 * 35.5185e-12  # N m^2
    beam_mass: float = 0.2022  # kg
    tip_mass: float = 0.153  # kg
    hub_inertia: float = 2e-3  # kg m^2

    @property
    def rho_a(self):
        return self.beam_mass / self.length


def lobatto_element(n_points: int):
    """Chebyshev-Lobatto points xi_k on [0, 1], the Clenshaw-Curtis weights and the
    cumulative integration matrix Q, (Q f)_k = int_0^{xi_k} f dxi (exact for
    polynomials of degree < n_points)."""
    x = -np.cos(np.pi * np.arange(n_points) / (n_points - 1))
    v = cheb.chebvander(x, n_points - 1)
    b = np.empty((n_points, n_points))
    for m in range(n_points):
        c = np.zeros(n_points)
        c[m] = 1.0
        b[:, m] = cheb.chebval(x, cheb.chebint(c, lbnd=-1.0)) * 0.5
    q = b @ np.linalg.inv(v)
    return 0.5 * (x + 1.0), q[-1].copy(), q


def lagrange(nodes, xi):
    """Values and derivatives (d/dxi) of the Lagrange polynomials on `nodes` at xi."""
    n = len(nodes)
    val = np.ones((len(xi), n))
    der = np.zeros((len(xi), n))
    for i in range(n):
        for j in range(n):
            if j == i:
                continue
            val[:, i] *= (xi - nodes[j]) / (nodes[i] - nodes[j])
        for m in range(n):
            if m == i:
                continue
            term = np.ones_like(xi) / (nodes[i] - nodes[m])
            for j in range(n):
                if j in (i, m):
                    continue
                term *= (xi - nodes[j]) / (nodes[i] - nodes[j])
            der[:, i] += term
    return val, der


class Model:
    """Free hub (angle theta) with the inextensible elastica clamped to it; the tangent
    angle alpha(s) relative to the hub's rigid line is a C0 Lagrange field of degree p
    on n_e equal elements, alpha(0) = 0."""

    def __init__(self, arm: Arm, n_elements: int, degree: int = 2, n_points: int = 8, n_modes=None):
        self.arm, self.ne, self.p, self.np_ = arm, n_elements, degree, n_points
        L = arm.length
        h = L / n_elements
        self.h = h
        xi, w, q = lobatto_element(n_points)
        self.q_loc = q * h  # cumulative integral within an element, in s
        nodes = np.linspace(0.0, 1.0, degree + 1)
        self.nodes_xi = nodes
        val, der = lagrange(nodes, xi)
        n = degree * n_elements  # the DOFs: alpha at every node but s = 0
        self.n = n
        P = n_elements * n_points
        B = np.zeros((P, n))
        Bd = np.zeros((P, n))
        s = np.zeros(P)
        W = np.zeros(P)
        for e in range(n_elements):
            rows = slice(e * n_points, (e + 1) * n_points)
            s[rows] = (e + xi) * h
            W[rows] = w * h
            for a in range(degree + 1):
                g = e * degree + a - 1  # global DOF of local node a (-1: the clamp)
                if g < 0:
                    continue
                B[rows, g] += val[:, a]
                Bd[rows, g] += der[:, a] / h
        self.B, self.Bd, self.s, self.W = B, Bd, s, W
        self.node_s = np.concatenate([(e + nodes[1:]) * h for e in range(n_elements)])
        self.K = arm.ei * (Bd * W[:, None]).T @ Bd
        wm = arm.rho_a * W
        wm[-1] += arm.tip_mass  # the tip mass sits at the last point, s = L
        self.wm = wm
        self.phi = None
        if n_modes is not None:
            zero = np.zeros(n)
            rx, ry, rix, riy, _, _ = self.kinematics(zero, zero)
            m_lin = self.mass(rx, ry, rix, riy)[1:, 1:]
            lam, phi = eigh(self.K, m_lin)
            self.omega = np.sqrt(lam)
            self.m_lin = m_lin
            self.phi = phi[:, :n_modes]
            self.B, self.Bd = B @ self.phi, Bd @ self.phi
            self.K = np.diag(lam[:n_modes])
            self.n = n_modes

    # cumulative int_0^s of f sampled on the points; f has shape (P, ...)
    def cum(self, f):
        ne, npt = self.ne, self.np_
        fe = f.reshape((ne, npt) + f.shape[1:])
        loc = np.einsum("kl,el...->ek...", self.q_loc, fe)
        tot = loc[:, -1]
        off = np.concatenate([np.zeros((1,) + tot.shape[1:]), np.cumsum(tot, axis=0)[:-1]])
        return (loc + off[:, None]).reshape(f.shape)

    def kinematics(self, q, qd):
        B = self.B
        al, ald = B @ q, B @ qd
        c, sn = np.cos(al), np.sin(al)
        rx, ry = self.cum(c), self.cum(sn)
        rix, riy = self.cum(-sn[:, None] * B), self.cum(c[:, None] * B)
        gx, gy = self.cum(-c * ald**2), self.cum(-sn * ald**2)
        return rx, ry, rix, riy, gx, gy

    def mass(self, rx, ry, rix, riy):
        wm = self.wm
        n = self.n
        m = np.empty((n + 1, n + 1))
        m[0, 0] = self.arm.hub_inertia + wm @ (rx**2 + ry**2)
        m[0, 1:] = m[1:, 0] = wm @ (rx[:, None] * riy - ry[:, None] * rix)
        m[1:, 1:] = (rix * wm[:, None]).T @ rix + (riy * wm[:, None]).T @ riy
        return m

    def rhs(self, torque):
        n, wm, K = self.n, self.wm, self.K

        def f(t, y):
            th_d, q, qd = y[n + 1], y[1 : n + 1], y[n + 2 :]
            rx, ry, rix, riy, gx, gy = self.kinematics(q, qd)
            vx, vy = rix @ qd, riy @ qd
            m = self.mass(rx, ry, rix, riy)
            ax = gx - 2 * th_d * vy - th_d**2 * rx
            ay = gy + 2 * th_d * vx - th_d**2 * ry
            force = np.empty(n + 1)
            force[0] = torque(t) - wm @ (rx * gy - ry * gx + 2 * th_d * (rx * vx + ry * vy))
            force[1:] = -K @ q - (rix.T @ (wm * ax) + riy.T @ (wm * ay))
            acc = np.linalg.solve(m, force)
            return np.concatenate([y[n + 1 :], acc])

        return f

    def jac(self):
        """The stiff part of the Jacobian, [[0, I], [-M^-1 K, 0]] (the geometric terms
        are of order theta'^2 and alpha'' against the step's 1/h^2: Newton converges
        with this one; the solution does not depend on it)."""
        n = self.n
        kk = np.zeros((n + 1, n + 1))
        kk[1:, 1:] = self.K

        def j(t, y):
            q = y[1 : n + 1]
            rx, ry, rix, riy, _, _ = self.kinematics(q, np.zeros(n))
            m = self.mass(rx, ry, rix, riy)
            out = np.zeros((2 * n + 2, 2 * n + 2))
            out[: n + 1, n + 1 :] = np.eye(n + 1)
            out[n + 1 :, : n + 1] = -np.linalg.solve(m, kk)
            return out

        return j

    def outputs(self, y):
        """theta, theta', tip (normal, along) in the hub frame, energy, angular momentum."""
        n = self.n
        th, th_d, q, qd = y[0], y[n + 1], y[1 : n + 1], y[n + 2 :]
        rx, ry, rix, riy, _, _ = self.kinematics(q, qd)
        m = self.mass(rx, ry, rix, riy)
        v = y[n + 1 :]
        energy = 0.5 * v @ m @ v + 0.5 * q @ self.K @ q
        momentum = m[0] @ v
        return th, th_d, ry[-1], rx[-1], energy, momentum


def hermite(dofs, length, x, n_elements=None):
    """w(x), w'(x), w''(x) of the program's cubic Hermite field: dofs = [w_1, w'_1, ...,
    w_N, w'_N] on N equal elements, node 0 clamped (w = w' = 0)."""
    d = np.concatenate([[0.0, 0.0], np.asarray(dofs, float)])
    N = len(d) // 2 - 1
    le = length / N
    e = np.clip(np.floor(x / le).astype(int), 0, N - 1)
    t = x / le - e
    w0, s0, w1, s1 = d[2 * e], d[2 * e + 1], d[2 * e + 2], d[2 * e + 3]
    p = (1 - 3 * t**2 + 2 * t**3, le * (t - 2 * t**2 + t**3), 3 * t**2 - 2 * t**3, le * (t**3 - t**2))
    dp = (-6 * t + 6 * t**2, le * (1 - 4 * t + 3 * t**2), 6 * t - 6 * t**2, le * (3 * t**2 - 2 * t))
    ddp = (-6 + 12 * t, le * (-4 + 6 * t), 6 - 12 * t, le * (6 * t - 2))
    val = [w0 * a + s0 * b + w1 * c + s1 * f for a, b, c, f in (p, dp, ddp)]
    return val[0], val[1] / le, val[2] / le**2


def initial_curve(q_b, v_b, length, s):
    """Position rho(s) and velocity rho_t(s) in the hub frame of the inextensible beam
    whose tangent angle is alpha = w'(s) and its rate alpha_t = w_t'(s) (the program's
    Hermite fields): rho = int_0^s (cos alpha, sin alpha), rho_t = int_0^s alpha_t
    (-sin alpha, cos alpha), by 12-point Gauss-Legendre between the breakpoints."""
    n = len(q_b) // 2
    brk = np.unique(np.concatenate([np.linspace(0.0, length, n + 1), np.asarray(s, float)]))
    xg, wg = np.polynomial.legendre.leggauss(12)
    a, b = brk[:-1], brk[1:]
    x = 0.5 * (a + b)[:, None] + 0.5 * (b - a)[:, None] * xg
    wts = 0.5 * (b - a)[:, None] * wg
    al = hermite(q_b, length, x.ravel())[1].reshape(x.shape)
    ald = hermite(v_b, length, x.ravel())[1].reshape(x.shape)
    parts = np.stack([np.cos(al), np.sin(al), -ald * np.sin(al), ald * np.cos(al)])
    cum = np.concatenate([np.zeros((4, 1)), np.cumsum((parts * wts).sum(-1), axis=1)], axis=1)
    idx = np.searchsorted(brk, s)
    return cum[:2, idx].T, cum[2:, idx].T


def initial_state(model: Model, q_b, v_b):
    """y0 = [theta, q, theta', q'] for the program's impact state: alpha = w'(s), alpha_t =
    w_t'(s) at the FE nodes (exact: w' is quadratic in each of the program's elements and
    the mesh refines it), projected on the modes if the model has a modal basis."""
    L = model.arm.length
    a = hermite(q_b, L, model.node_s)[1]
    ad = hermite(v_b, L, model.node_s)[1]
    if model.phi is not None:
        proj = model.phi.T @ model.m_lin
        a, ad = proj @ a, proj @ ad
    n = model.n
    y0 = np.zeros(2 * n + 2)
    y0[1 : n + 1], y0[n + 2 :] = a, ad
    return y0


# ---------------------------------------------------------------------------------------
# The cases, the data file

HERE = Path(__file__).resolve().parent
JSON_PATH = HERE / "free_hub_elastica.json"
ZETAS = ("--set", "zeta1=0", "--set", "zeta2=0", "--set", "zeta3=0")

# name, v0 (m/s), hub torque (N m), end (s), output interval (s)
CASES = (
    [(f"impact_v0_{v:g}", v, 0.0, 0.02, 1e-4) for v in (-2.0, -4.0, -8.0, -12.0, -16.0, -20.0)]
    + [("impact_v0_-1.95", -1.95, 0.0, 0.05, 1e-4)]
    + [(f"torque_{tau:g}", 0.0, tau, 0.06, 5e-4) for tau in (0.5, 1.0, 2.0)]
)

# production discretisation: the modes of a 30-element cubic mesh, 24 of them; Radau
N_ELEMENTS, DEGREE, N_POINTS, N_MODES, RTOL = 30, 3, 8, 24, 1e-8


def impact_state(v0: float, flexarm: str):
    """q_b, v_b (beam DOFs, w_j and w_j' of nodes 1..15) and the energy the program
    reports, from `flexarm impact --v0 v0` with zeta1..3 = 0 (friction does not enter)."""
    out = subprocess.run([flexarm, "impact", "--v0", repr(v0), *ZETAS, "--json"],
                         check=True, capture_output=True, text=True).stdout
    d = json.loads(out)
    return {"q_b": d["q_b"], "v_b": d["v_b"], "energy_J": d["modal_energy_J"],
            "restitution": d["restitution"], "impulse_N_s": d["impulse_N_s"]}


def linear_energy(q_b, v_b, arm=Arm()):
    """Strain plus kinetic energy of the program's Hermite fields with the hub at rest:
    1/2 int EI w''^2 + 1/2 int rho A w_t^2 + 1/2 M_t w_t(L)^2 (J), by Gauss quadrature
    exact for the cubic elements."""
    n = len(q_b) // 2
    le = arm.length / n
    xg, wg = np.polynomial.legendre.leggauss(6)
    x = (np.arange(n)[:, None] + 0.5 * (xg + 1.0)).ravel() * le
    w = np.tile(0.5 * le * wg, n)
    _, _, wpp = hermite(q_b, arm.length, x)
    wt = hermite(v_b, arm.length, x)[0]
    tip = v_b[2 * n - 2]
    return 0.5 * arm.ei * w @ wpp**2 + 0.5 * arm.rho_a * w @ wt**2 + 0.5 * arm.tip_mass * tip**2


def simulate(q_b, v_b, torque: float, t_end: float, dt: float, n_elements=N_ELEMENTS,
             degree=DEGREE, n_points=N_POINTS, n_modes=N_MODES, rtol=RTOL, arm=Arm()):
    """The run from the program's state (hub at rest, theta = 0) under a constant hub
    torque, sampled at 0, dt, ..., t_end: the columns of COLUMNS."""
    model = Model(arm, n_elements, degree, n_points, n_modes)
    y0 = initial_state(model, q_b, v_b)
    t = np.round(np.arange(0.0, t_end + 0.5 * dt, dt), 12)
    with threadpool_limits(1):
        sol = solve_ivp(model.rhs(lambda _t: torque), (0.0, t_end), y0, method="Radau",
                        rtol=rtol, atol=rtol * 1e-3, jac=model.jac(), t_eval=t)
        if not sol.success:
            raise RuntimeError(sol.message)
        rows = np.array([model.outputs(sol.y[:, k]) for k in range(len(t))])
    out = {"t_s": t}
    for k, c in enumerate(COLUMNS[:6]):
        out[c] = rows[:, k]
    out["torque_work_J"] = torque * rows[:, 0]  # constant torque from theta = 0
    out["mapping"] = model.outputs(y0)
    return out


COLUMNS = ("theta_rad", "hub_speed_rad_s", "tip_normal_m", "tip_along_m", "energy_J",
           "angular_momentum_kg_m2_s", "torque_work_J")


class threadpool_limits:
    """One BLAS thread for the small dense solves (more only contend on a shared machine);
    a no-op where threadpoolctl is missing."""

    def __init__(self, n):
        try:
            from threadpoolctl import threadpool_limits as tl
        except ImportError:
            tl = None
        self.ctx = tl(n) if tl else None

    def __enter__(self):
        return self.ctx.__enter__() if self.ctx else None

    def __exit__(self, *a):
        return self.ctx.__exit__(*a) if self.ctx else None


def _round(v, digits=10):
    return [float(f"{x:.{digits}g}") for x in np.asarray(v, float)]


def reference_data(flexarm: str, states=None):
    """The data file: per case the program's initial state and the histories."""
    arm = Arm()
    cases = []
    for name, v0, torque, t_end, dt in CASES:
        if v0 == 0.0:
            st = {"q_b": [0.0] * 30, "v_b": [0.0] * 30, "energy_J": 0.0}
        else:
            st = states[name] if states else impact_state(v0, flexarm)
        r = simulate(st["q_b"], st["v_b"], torque, t_end, dt)
        e_map, h_map = r["mapping"][4], r["mapping"][5]
        case = {
            "name": name, "v0_m_s": v0, "hub_torque_N_m": torque, "t_end_s": t_end, "dt_s": dt,
            "initial_state": st,
            "mapping": {"energy_J": e_map, "linear_energy_J": linear_energy(st["q_b"], st["v_b"]),
                        "angular_momentum_kg_m2_s": h_map},
            "max_abs_tip_over_L": float(np.max(np.abs(r["tip_normal_m"])) / arm.length),
            "max_abs_hub_speed_rad_s": float(np.max(np.abs(r["hub_speed_rad_s"]))),
            "series": {c: _round(r[c]) for c in ("t_s",) + COLUMNS},
        }
        cases.append(case)
        print(f"{name}: max |w(L)|/L {case['max_abs_tip_over_L']:.4f}, "
              f"max |theta'| {case['max_abs_hub_speed_rad_s']:.4f} rad/s", flush=True)
    return {
        "description": "Free hub with the geometrically exact (inextensible) elastica clamped to it; "
                       "generated by python tests/reference/free_hub_elastica.py --write (see its docstring)",
        "arm": {"L_m": arm.length, "EI_N_m2": arm.ei, "beam_mass_kg": arm.beam_mass,
                "tip_mass_kg": arm.tip_mass, "hub_inertia_kg_m2": arm.hub_inertia},
        "discretisation": {"elements": N_ELEMENTS, "degree": DEGREE, "points_per_element": N_POINTS,
                           "modes": N_MODES, "radau_rtol": RTOL},
        "columns": {"t_s": "s", "theta_rad": "hub angle", "hub_speed_rad_s": "theta'",
                    "tip_normal_m": "tip position normal to the hub's rigid line",
                    "tip_along_m": "tip position along the rigid line",
                    "energy_J": "kinetic + strain energy", "angular_momentum_kg_m2_s": "about the axis",
                    "torque_work_J": "work of the hub torque"},
        "cases": cases,
    }


def convergence(n_elements, degree, n_points, n_modes, rtol, names=None):
    """The largest change of theta' (rad/s) and of the tip's normal position (m) over each
    stored case when rerun with another discretisation."""
    for c in json.loads(JSON_PATH.read_text())["cases"]:
        if names and c["name"] not in names:
            continue
        st, ser = c["initial_state"], c["series"]
        r = simulate(st["q_b"], st["v_b"], c["hub_torque_N_m"], c["t_end_s"], c["dt_s"],
                     n_elements, degree, n_points, n_modes, rtol)
        d_speed = np.max(np.abs(r["hub_speed_rad_s"] - ser["hub_speed_rad_s"]))
        d_tip = np.max(np.abs(r["tip_normal_m"] - ser["tip_normal_m"]))
        print(f"{c['name']}: max |d theta'| {d_speed:.2e} rad/s, max |d w(L)| {d_tip:.2e} m", flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write", action="store_true", help=f"regenerate {JSON_PATH.name}")
    ap.add_argument("--flexarm", default=str(HERE.parents[1] / "target" / "release" / "flexarm"),
                    help="the binary that gives the impact states (--write)")
    ap.add_argument("--stored-states", action="store_true",
                    help="take the initial states from the existing JSON instead of the binary")
    ap.add_argument("--convergence", metavar="ELEMENTS,DEGREE,POINTS,MODES,RTOL",
                    help="rerun the stored cases with another discretisation (MODES 0: the full "
                         "FE) and print the largest changes against the JSON")
    ap.add_argument("--cases", help="comma-separated case names for --convergence")
    args = ap.parse_args(argv)
    if args.convergence:
        ne, p, npt, nm, rtol = args.convergence.split(",")
        convergence(int(ne), int(p), int(npt), int(nm) or None, float(rtol),
                    args.cases.split(",") if args.cases else None)
        return
    states = None
    if args.stored_states:
        states = {c["name"]: c["initial_state"] for c in json.loads(JSON_PATH.read_text())["cases"]}
    data = reference_data(args.flexarm, states)
    if args.write:
        JSON_PATH.write_text(json.dumps(data, separators=(",", ":")) + "\n")
        print(f"wrote {JSON_PATH}")


if __name__ == "__main__":
    main()
