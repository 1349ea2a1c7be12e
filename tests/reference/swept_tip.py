r"""Natural frequencies of a rotating beam with a swept tip, about its centrifugally
deformed steady state, without Coriolis forces: an independent reference (numpy/scipy,
nothing taken from the project's Rust sources or its model description of the spatial
beam).

Case (hub frame: x radial, y in the hub plane, z the hub axis; Omega about +z):
segment 1 from (0, 0, 0) to (0.8, 0, 0) m, segment 2 of 0.2 m swept back (towards -y) by
30 deg in the hub plane; uniform aluminium rectangle E = 70e9 Pa, G = 26e9 Pa, rho = 2700
kg/m^3, b = 0.04 m in the hub plane (lag), h = 0.01 m along z (flap), J = beta b h^3
(Saint-Venant, beta from the series), shear coefficient 5/6, rotary inertias rho I,
clamped root at the origin, no tip mass, no gravity.

Model: gebeam.py (geometrically exact Simo-Reissner beam, quadratic elements, reduced
integration for the strains, consistent mass; its docstring holds the equations). The
total potential Pi(q) = U(q) + V_c(q), V_c the centrifugal potential of every mass element
(translations and the section's own inertia, so the propeller moment is in).

Nonlinear variant: the steady state q* solves grad Pi = 0 (Newton from the undeformed
state, to machine precision); K_T = Hess Pi(q*) (complex step of the analytic gradient),
M = M(q*); K_T phi = omega^2 M phi.

Linearised variant: u_L solves K_0 u_L = f with K_0 = Hess U(0) and f = -grad V_c(0) (the
centrifugal load at the undeformed positions: rho A Omega^2 P X; its section moment is
zero because z is a principal axis of every section). Its stress resultants, from the
linearised strains Gamma = Lambda0^T (u' + e1 x psi), K = Lambda0^T psi', give the spatial
n = Lambda0 C_G Gamma and m = Lambda0 C_K K at each Gauss point, and the geometric
stiffness is the second variation of the strains at q = 0 contracted with them,

    delta^2 U_G = n . [ -2 dpsi x du' + dpsi (dpsi . e1) - e1 |dpsi|^2 ] - m . (dpsi x dpsi')

(from exp(-[psi]x) = I - [psi]x + [psi]x^2/2 in Gamma and J_r = I - [psi]x/2 in K). In
matrix blocks per Gauss point (quadratic form in (u', psi, psi')): K_psi,u' = [n]x,
K_u',psi = -[n]x, K_psi,psi = (n e1^T + e1 n^T)/2 - (n . e1) I, K_psi,psi' = [m]x/2,
K_psi',psi = -[m]x/2. For a pure tension N along e1 the form is N (v'^2 - gamma^2)
(v the lateral deflection, gamma its shear strain). Then K_L = K_0 + K_G + Hess V_c(0),
with Hess V_c(0) = -Omega^2 rho A P on the translations (spin softening) and
-Omega^2 ([z]x^T J_h [z]x - J_zz P) on the rotations (J_h the section inertia in the hub
frame: torsion +Omega^2 rho (I_lag - I_flap), flap rotation -Omega^2 rho I_flap);
M = M(0). Both formulas are checked against complex-step Hessians in test_swept_tip.py.

Meshes: elements shared 4:1 between the segments (equal element lengths), N = 10, 20, 40,
80, 160 in total; Richardson with the observed order on N = 20, 40, 80, the error estimate
the largest of its correction and its distance to the limits of the other triples (10, 20,
40) and (40, 80, 160), plus twice the change under a rescaling of the rotation DOFs. The
observed order is 4 (quadratic elements). Rounding grows like N^2 (stiff shear and axial
terms against small rotary inertias): about 2e-8 relative in the first mode at N = 160,
which the (40, 80, 160) triple brings into the estimate. The meshes N = 8,
16, ..., 128 of the brief cannot be shared 4:1 (8 * 4/5 is not whole); they are computed
with n2 = round(N/5) as raw values only ("meshes_requested").

Run: `python tests/reference/swept_tip.py --write` (about 2 minutes on one core).
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np
from scipy.linalg import eigh, solve

import gebeam as gb
import refio

HERE = Path(__file__).resolve().parent
JSON_PATH = HERE / "swept_tip.json"

E, G, RHO, KAPPA = 70e9, 26e9, 2700.0, 5.0 / 6.0
B, H = 0.04, 0.01
L1, L2, SWEEP_DEG = 0.8, 0.2, 30.0
SPEEDS = (0.0, 10.0, 20.0, 30.0, 50.0)
MODES = 8
MESHES = (10, 20, 40, 80, 160)
MESHES_REQUESTED = (8, 16, 32, 64, 128)
NEWTON_TOL = 1e-9  # relative Newton step below which a step that no longer shrinks is the rounding floor

SEC = gb.rect_section(E, G, RHO, KAPPA, B, H)
BETA = gb.saint_venant_beta(B / H)


def swept_points(sweep_deg=SWEEP_DEG, l1=L1, l2=L2):
    s = math.radians(sweep_deg)
    return [(0.0, 0.0, 0.0), (l1, 0.0, 0.0), (l1 + l2 * math.cos(s), -l2 * math.sin(s), 0.0)]


def swept_mesh(n_total, n2=None):
    n2 = n_total // 5 if n2 is None else n2
    return gb.polyline_mesh(swept_points(), [n_total - n2, n2])


def straight_mesh(n_total, length=L1 + L2):
    return gb.polyline_mesh([(0.0, 0.0, 0.0), (length, 0.0, 0.0)], [n_total])


# ------------------------------------------------------------------ problem pieces
def strain_grad(sec):
    return lambda mesh, q: gb.strain_gradient_elements(mesh, sec, q)


def total_grad(sec, omega, rotational=True):
    return lambda mesh, q: (gb.strain_gradient_elements(mesh, sec, q)
                            + gb.centrifugal_gradient_elements(mesh, sec, q, omega, rotational))


def free(mesh):
    """DOFs left after clamping node 0."""
    return np.arange(6, mesh.ndof)


def steady_state(mesh, sec, omega, rotational=True, max_iter=30):
    """Newton on grad Pi = 0 from the undeformed state; returns q* and the iterations.
    Stops once a step is below NEWTON_TOL relative to q and no longer shrinks (the
    rounding floor of the stiff axial and shear terms)."""
    f = free(mesh)
    q = np.zeros(mesh.ndof)
    gfun = total_grad(sec, omega, rotational)
    last = math.inf
    for it in range(1, max_iter + 1):
        g = gb.assemble_vector(mesh, gfun(mesh, q))[f]
        k = gb.hessian(mesh, gfun, q)[np.ix_(f, f)]
        dq = -solve(k, g, assume_a="sym")
        q[f] += dq
        step = np.max(np.abs(dq))
        scale = max(np.max(np.abs(q)), 1e-300)
        if omega == 0.0 or (step <= NEWTON_TOL * scale and step >= 0.1 * last) or step <= 1e-15 * scale:
            return q, it
        last = step
    raise RuntimeError("Newton did not converge")


def linear_static(mesh, sec, omega, rotational=True):
    f = free(mesh)
    q0 = np.zeros(mesh.ndof)
    k0 = gb.hessian(mesh, strain_grad(sec), q0)[np.ix_(f, f)]
    load = -gb.assemble_vector(mesh, gb.centrifugal_gradient_elements(mesh, sec, q0, omega, rotational))[f]
    q = np.zeros(mesh.ndof)
    q[f] = solve(k0, load, assume_a="sym")
    return q


def geometric_stiffness(mesh, nmat, mmat):
    """K_G of the module docstring from section-frame stresses at the 2 Gauss points."""
    xi, w = gb.G2
    n, dn = gb.shape(xi)
    jac = 2.0 / mesh.length
    lam = mesh.frame[:, None]
    nsp, msp = gb.mv(lam, nmat), gb.mv(lam, mmat)
    e1 = np.broadcast_to(mesh.frame[:, None, :, 0], nsp.shape)
    eye = np.eye(3)
    k_pu = gb.skew(nsp)
    k_pp = 0.5 * (nsp[..., :, None] * e1[..., None, :] + e1[..., :, None] * nsp[..., None, :]) \
        - gb.dot(nsp, e1)[..., None, None] * eye
    k_pd = 0.5 * gb.skew(msp)
    ne = len(mesh.conn)
    ke = np.zeros((ne, 3, 6, 3, 6))
    wt = w[None, :] * (mesh.length / 2.0)[:, None]
    # operators per node i at Gauss point g: u' = dn_i jac u_i, psi = n_i psi_i, psi' = dn_i jac psi_i
    a_u = dn[None] * jac[:, None, None]  # (e, g, i)
    a_p = np.broadcast_to(n[None], a_u.shape)
    a_d = a_u
    blocks = [  # (row op, row slice, col op, col slice, block)
        (a_p, 3, a_u, 0, k_pu), (a_u, 0, a_p, 3, np.swapaxes(k_pu, -1, -2)),
        (a_p, 3, a_p, 3, k_pp),
        (a_p, 3, a_d, 3, k_pd), (a_d, 3, a_p, 3, np.swapaxes(k_pd, -1, -2)),
    ]
    for ra, rs, ca, cs, blk in blocks:
        ke[:, :, rs:rs + 3, :, cs:cs + 3] += np.einsum("eg,egi,egj,egab->eiajb", wt, ra, ca, blk)
    return gb.assemble_matrix(mesh, ke.reshape(ne, 18, 18))


def linearised_matrices(mesh, sec, omega, rotational=True):
    q0 = np.zeros(mesh.ndof)
    ql = linear_static(mesh, sec, omega, rotational)
    nmat, mmat = gb.linear_stresses(mesh, sec, ql)
    k0 = gb.hessian(mesh, strain_grad(sec), q0)
    kc = gb.hessian(mesh, lambda m, q: gb.centrifugal_gradient_elements(m, sec, q, omega, rotational), q0)
    k = k0 + geometric_stiffness(mesh, nmat, mmat) + kc
    return ql, k, gb.mass_matrix(mesh, sec, q0)


def nonlinear_matrices(mesh, sec, omega, rotational=True):
    qs, it = steady_state(mesh, sec, omega, rotational)
    k = gb.hessian(mesh, total_grad(sec, omega, rotational), qs)
    return qs, k, gb.mass_matrix(mesh, sec, qs), it


def modes(mesh, k, m, count=MODES):
    """Lowest frequencies (Hz) and modes. Solved as M phi = mu K phi for the largest mu =
    1/omega^2 (Cholesky of K): the low modes then keep their relative accuracy, which the
    Cholesky of M (tiny rotary inertias) would lose."""
    f = free(mesh)
    n = len(f)
    mu, vec = eigh(m[np.ix_(f, f)], k[np.ix_(f, f)], subset_by_index=[n - count, n - 1])
    mu, vec = mu[::-1], vec[:, ::-1]
    phi = np.zeros((mesh.ndof, count))
    phi[f] = vec
    return 1.0 / np.sqrt(mu) / (2.0 * math.pi), phi


ROUNDING_SCALE = 0.05  # m: rotations scaled by it for the second, equivalent solve


def rounding(mesh, k, m, freqs, count=MODES):
    """|change| of the frequencies when the rotation DOFs are rescaled (D K D, D M D with
    D = diag(1, ..., c)): equal in exact arithmetic, so the change measures the rounding."""
    d = np.tile(np.r_[np.ones(3), np.full(3, ROUNDING_SCALE)], len(mesh.x))
    f2, _ = modes(mesh, d[:, None] * k * d, d[:, None] * m * d, count)
    return np.abs(f2 - freqs)


def energy_shares(mesh, sec, phi, q):
    """Kinetic-energy shares of each mode (columns of phi) in the reference section frames:
    axial (u . e1), lag (u . e2 and the rotation about e3 = z), flap (u . z and the
    rotation about e2), torsion (rotation about e1)."""
    xi, w = gb.G3
    n, _ = gb.shape(xi)
    _, pe0 = gb._gather(mesh, q)
    psi0 = np.einsum("gi,eij->egj", n, pe0)
    _, jl, _ = gb.rot_ops(psi0)
    wt = w[None, :] * (mesh.length / 2.0)[:, None]
    lam = mesh.frame[:, None]
    out = []
    for k in range(phi.shape[1]):
        ue, pe = gb._gather(mesh, phi[:, k])
        u = gb.mtv(lam, np.einsum("gi,eij->egj", n, ue))  # section-frame velocity
        om = gb.mtv(lam, gb.mv(np.swapaxes(jl, -1, -2), np.einsum("gi,eij->egj", n, pe)))
        tu = sec.rho_a * np.einsum("eg,egj->j", wt, u * u)
        tr = np.einsum("eg,egj->j", wt, om * om * sec.inertia)
        parts = np.array([tu[0], tu[1] + tr[2], tu[2] + tr[1], tr[0]])
        out.append(parts / parts.sum())
    return np.array(out)


CLASSES = ("axial", "lag", "flap", "torsion")


def classify(shares):
    order = np.argsort(shares)[::-1]
    name = CLASSES[order[0]]
    if shares[order[1]] > 0.25:
        name += "-" + CLASSES[order[1]]
    return name


def _triple(a, b, c):
    """Richardson limit, its correction and the observed order of three values on
    meshes doubling in N (no monotone trend: the last value and its last change)."""
    d1, d2 = b - a, c - b
    if d2 == 0.0 or d1 == 0.0 or d1 * d2 < 0:
        return c, abs(d2), float("nan")
    p = math.log2(d1 / d2)
    return c + d2 / (2.0**p - 1.0), abs(d2 / (2.0**p - 1.0)), p


PRIMARY_TRIPLE = 1  # meshes 1, 2, 3 of the list (N = 20, 40, 80): rounding below 1e-8 there


def richardson(values):
    """Limit, error estimate and observed order from a sequence on meshes doubling in N.
    The limit is the primary triple's (N = 20, 40, 80); the estimate is the largest of its
    correction and its distance to every other triple's limit (the N = 160 mesh's rounding,
    which grows like N^2 and reaches ~2e-8 relative in the first mode, shows there)."""
    v = np.asarray(values, float)
    lims = [_triple(*v[i:i + 3]) for i in range(len(v) - 2)]
    lim, corr, p = lims[PRIMARY_TRIPLE]
    err = max([corr] + [abs(lim - other[0]) for other in lims] + [4 * np.finfo(float).eps * abs(lim)])
    return lim, err, p


# ------------------------------------------------------------------ studies
def solve_case(mesh, sec, omega, variant, rotational=True):
    """Frequencies (Hz), modes, the configuration they are about and Newton's iterations."""
    if variant == "nonlinear":
        q, k, m, it = nonlinear_matrices(mesh, sec, omega, rotational)
    else:
        q, k, m = linearised_matrices(mesh, sec, omega, rotational)
        it = 0
    f, phi = modes(mesh, k, m)
    return f, phi, q, it, rounding(mesh, k, m, f)


def tip_state(mesh, q):
    """Tip displacement (m) and rotation vector (rad), and the largest of each over the nodes."""
    u, psi = q.reshape(-1, 6)[:, :3], q.reshape(-1, 6)[:, 3:]
    return {
        "tip_displacement_m": [float(v) for v in u[-1]],
        "tip_rotation_rad": [float(v) for v in psi[-1]],
        "max_abs_displacement_m": float(np.max(np.linalg.norm(u, axis=1))),
        "max_abs_rotation_rad": float(np.max(np.linalg.norm(psi, axis=1))),
    }


def mesh_study(make_mesh, counts, sec, speeds, log=print):
    """raw[variant][speed] = list over meshes of frequency lists, plus the finest mesh's
    shares, static state and Newton iterations."""
    raw = {v: {f"{om:g}": [] for om in speeds} for v in ("nonlinear", "linearised")}
    finest = {v: {} for v in raw}
    rounds = {v: {f"{om:g}": [] for om in speeds} for v in raw}
    for n in counts:
        mesh = make_mesh(n)
        for om in speeds:
            for v in raw:
                t0 = time.time()
                f, phi, q, it, rnd = solve_case(mesh, sec, om, v)
                raw[v][f"{om:g}"].append([float(x) for x in f])
                rounds[v][f"{om:g}"].append([float(x) for x in rnd])
                if n == counts[-1]:
                    finest[v][f"{om:g}"] = (energy_shares(mesh, sec, phi, q), tip_state(mesh, q), it)
                log(f"N={n} Omega={om:g} {v}: {np.array2string(f, precision=6)} ({time.time() - t0:.1f} s)")
    return raw, finest, rounds


def converged(raw_list, rounding_list):
    """Richardson limits, error estimates (Richardson's plus twice the largest rounding
    estimate by rescaling, a lower bound of the rounding) and observed orders, per mode."""
    vals, rnd = np.array(raw_list), np.array(rounding_list)
    out = [richardson(vals[:, k]) for k in range(vals.shape[1])]
    floor = 2.0 * np.max(rnd, axis=0)
    return ([float(o[0]) for o in out], [float(o[1] + r) for o, r in zip(out, floor)],
            [float(o[2]) for o in out])


def swept_study(log=print):
    raw, finest, rounds = mesh_study(swept_mesh, MESHES, SEC, SPEEDS, log)
    req, _, _ = mesh_study(lambda n: swept_mesh(n, round(n / 5)), MESHES_REQUESTED, SEC, SPEEDS, log)
    speeds = {}
    for om in SPEEDS:
        key = f"{om:g}"
        entry = {}
        for v in ("nonlinear", "linearised"):
            lim, err, order = converged(raw[v][key], rounds[v][key])
            shares, tip, it = finest[v][key]
            entry[v] = {
                "frequency_hz": lim, "error_hz": err, "observed_order": order,
                "classes": [classify(s) for s in shares],
                "shares_axial_lag_flap_torsion": [[float(x) for x in s] for s in shares],
                "static": tip, "newton_iterations": it,
                "meshes": {str(n): f for n, f in zip(MESHES, raw[v][key])},
                "rounding_hz": {str(n): f for n, f in zip(MESHES, rounds[v][key])},
                "meshes_requested": {f"{n} ({n - round(n / 5)}+{round(n / 5)})": f
                                     for n, f in zip(MESHES_REQUESTED, req[v][key])},
            }
        nl, li = entry["nonlinear"]["frequency_hz"], entry["linearised"]["frequency_hz"]
        entry["nonlinear_minus_linearised_hz"] = [a - b for a, b in zip(nl, li)]
        speeds[key] = entry
    return speeds


def propeller_sensitivity(n=80, log=print):
    """Frequency change (Hz) at each speed when the section's own centrifugal potential
    (the rotary-inertia part, w^T J w) is left out, nonlinear variant, N = n."""
    mesh = swept_mesh(n)
    out = {}
    for om in SPEEDS[1:]:
        f1 = solve_case(mesh, SEC, om, "nonlinear")[0]
        q, k, m, _ = nonlinear_matrices(mesh, SEC, om, rotational=False)
        f0, _ = modes(mesh, k, m)
        out[f"{om:g}"] = [float(a - b) for a, b in zip(f1, f0)]
        log(f"propeller part at {om:g}: {np.array2string(f1 - f0, precision=4)}")
    return out


# ------------------------------------------------------------------ straight-beam checks
STRAIGHT_MESHES = (5, 10, 20, 40, 80)
LAMBDAS = (0, 1, 2, 5, 10)  # nondimensional flap speeds Omega sqrt(rho A L^4/(E I_flap))
STIFFEN = 100.0  # shear stiffness x STIFFEN, rotary inertia / STIFFEN: towards Euler-Bernoulli


def stiffened(sec, factor=STIFFEN):
    return gb.Section(sec.ea, sec.kga2 * factor, sec.kga3 * factor, sec.gj, sec.ei2, sec.ei3, sec.rho_a,
                      sec.rho_i2 / factor, sec.rho_i3 / factor)


def by_class(freqs, shares):
    """Frequencies of each class in ascending order."""
    out = {c: [] for c in CLASSES}
    for f, s in zip(freqs, shares):
        out[CLASSES[int(np.argmax(s))]].append(float(f))
    return out


def straight_converged(sec, omega, variant):
    raw, rnd = [], []
    for n in STRAIGHT_MESHES:
        mesh = straight_mesh(n)
        f, phi, q, _, r = solve_case(mesh, sec, omega, variant)
        raw.append(f)
        rnd.append(r)
    lim, err, order = converged(raw, rnd)
    return lim, err, order, energy_shares(mesh, sec, phi, q)


def straight_rest_check(log=print):
    """Omega = 0, 1 m straight beam: flap and lag bending against the exact Timoshenko
    cantilever (timoshenko.py), torsion against (2n-1)/4 sqrt(GJ/(rho I_p))/L."""
    import timoshenko as tm

    lim, err, order, shares = straight_converged(SEC, 0.0, "nonlinear")
    fe = by_class(lim, shares)
    length = L1 + L2
    exact = {
        "flap": [float(w / (2 * math.pi)) for w in tm.frequencies(tm.rectangular(length, E, G, RHO, KAPPA, B, H),
                                                                   count=len(fe["flap"]))],
        "lag": [float(w / (2 * math.pi)) for w in tm.frequencies(tm.rectangular(length, E, G, RHO, KAPPA, H, B),
                                                                  count=len(fe["lag"]))],
        "torsion": [float((2 * k + 1) / 4 * math.sqrt(SEC.gj / SEC.inertia[0]) / length)
                    for k in range(len(fe["torsion"]))],
    }
    errs = by_class(err, shares)
    rel = {c: [a / b - 1 for a, b in zip(fe[c], exact[c])] for c in exact}
    log(f"straight at rest: {rel}")
    return {"fe_hz": {c: fe[c] for c in exact}, "fe_error_hz": {c: errs[c] for c in exact},
            "exact_timoshenko_hz": exact, "relative_difference": rel,
            "observed_order": [float(p) for p in order], "meshes": list(STRAIGHT_MESHES)}


def straight_rotating_check(log=print):
    """The 1 m straight beam at lambda = Omega sqrt(rho A L^4/(E I_flap)) = 0 ... 10:
    nondimensional flap and lag frequencies omega sqrt(rho A L^4/(E I)) of both variants,
    for the section itself and for its stiffened copy, against the Euler-Bernoulli shooting
    solution of rotating.py and the published flapwise values."""
    import rotating as rot

    length = L1 + L2
    scale_flap = math.sqrt(SEC.rho_a * length**4 / SEC.ei2)
    scale_lag = math.sqrt(SEC.rho_a * length**4 / SEC.ei3)
    out = {}
    for lam in LAMBDAS:
        omega = lam / scale_flap
        lam_lag2 = (omega * scale_lag) ** 2
        entry = {
            "omega_rad_s": omega,
            "euler_bernoulli_flap": [float(v) for v in rot.frequencies(rot.Rotor(float(lam) ** 2))],
            "euler_bernoulli_lag": [float(v) for v in rot.frequencies(rot.Rotor(lam_lag2, inplane=True), count=2)],
            "published_flap": list(rot.PUBLISHED_FLAPWISE[lam]),
        }
        for name, sec in (("section", SEC), ("stiffened", stiffened(SEC))):
            for v in ("linearised", "nonlinear"):
                lim, err, order, shares = straight_converged(sec, omega, v)
                fe, fe_err = by_class(lim, shares), by_class(err, shares)
                entry[f"{name}_{v}"] = {
                    "flap": [f * 2 * math.pi * scale_flap for f in fe["flap"][:3]],
                    "flap_error": [f * 2 * math.pi * scale_flap for f in fe_err["flap"][:3]],
                    "lag": [f * 2 * math.pi * scale_lag for f in fe["lag"][:2]],
                    "lag_error": [f * 2 * math.pi * scale_lag for f in fe_err["lag"][:2]],
                }
        sec_l, stf_l = entry["section_linearised"], entry["stiffened_linearised"]
        # the frequencies are smooth in s = 1/factor: linear extrapolation from s = 1 and
        # s = 1/factor to s = 0 (Euler-Bernoulli), leaving O(s^2)
        entry["euler_bernoulli_extrapolated"] = {
            fam: [t - (a - t) / (STIFFEN - 1.0) for a, t in zip(sec_l[fam], stf_l[fam])] for fam in ("flap", "lag")}
        log(f"lambda {lam}: EB {entry['euler_bernoulli_flap']} stiffened lin {entry['stiffened_linearised']['flap']}")
        out[str(lam)] = entry
    return {"stiffening_factor": STIFFEN, "meshes": list(STRAIGHT_MESHES), "lambda": out}


# ------------------------------------------------------------------ JSON
def reference_data(log=print) -> dict:
    t0 = time.time()
    data = {
        "generated_by": "python tests/reference/swept_tip.py --write",
        "method": "module docstrings of tests/reference/swept_tip.py and gebeam.py",
        "case": {
            "E_Pa": E, "G_Pa": G, "rho_kg_m3": RHO, "b_m": B, "h_m": H, "kappa": KAPPA,
            "saint_venant_beta": BETA, "J_m4": BETA * B * H**3,
            "A_m2": B * H, "I_flap_m4": B * H**3 / 12, "I_lag_m4": H * B**3 / 12,
            "section": {k: float(getattr(SEC, k)) for k in SEC.__dataclass_fields__},
            "points_m": [list(p) for p in swept_points()], "sweep_deg": SWEEP_DEG,
            "speeds_rad_s": list(SPEEDS), "modes": MODES,
            "meshes": list(MESHES), "meshes_requested": list(MESHES_REQUESTED),
            "element": "3-node quadratic, 2-point Gauss strain energy, 3-point Gauss consistent mass and "
                       "centrifugal potential",
            "classes": "largest kinetic-energy share (axial u.e1; lag u.e2 + rotation about z; flap u.z + "
                       "rotation about e2; torsion rotation about e1), second named when above 0.25",
        },
        "speeds": swept_study(log),
        "propeller_part_hz": propeller_sensitivity(log=log),
        "straight_rest": straight_rest_check(log),
        "straight_rotating": straight_rotating_check(log),
    }
    data["run_time_s"] = round(time.time() - t0, 1)
    return data


def main(argv=None):
    def logged():
        return reference_data(log=lambda msg: print(msg, file=sys.stderr, flush=True))

    refio.main(__doc__.splitlines()[0], JSON_PATH, logged, argv)


if __name__ == "__main__":
    main()
