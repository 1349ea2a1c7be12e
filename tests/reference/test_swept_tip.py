"""Self-checks of the swept-tip rotating-beam reference (swept_tip.py, gebeam.py,
swept_tip.json).

Small recomputations (a 3-element mesh, well under a few seconds) check the derivatives,
the geometric-stiffness formula and the centrifugal Hessian; the JSON is checked against
itself (Richardson re-derived from the stored meshes), against the exact straight-beam
values and against the published rotating-cantilever table.

Tolerances:
* complex-step derivatives are exact to rounding: 1e-12 relative to the largest entry;
  central differences of the gradient with step 1e-6 carry O(1e-12) truncation and
  O(eps/1e-6) rounding: 1e-8 relative.
* frequencies: the stored error estimate (module docstring of swept_tip.py) plus the
  reference's own accuracy.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest

import gebeam as gb
import rotating as rot
import swept_tip as st

HERE = Path(__file__).resolve().parent
DATA = json.loads((HERE / "swept_tip.json").read_text())
EXACT_TOL = 1e-12
FD_TOL = 1e-8


def small_mesh():
    return gb.polyline_mesh(st.swept_points(), [2, 1])


def random_state(mesh, rot_scale, seed=3):
    rng = np.random.default_rng(seed)
    q = rng.normal(size=mesh.ndof) * 0.01
    q.reshape(-1, 6)[:, 3:] = rng.normal(size=(len(mesh.x), 3)) * rot_scale
    q[:6] = 0.0
    return q


def energy(mesh, q, omega):
    return gb.strain_energy_elements(mesh, st.SEC, q).sum() + gb.centrifugal_energy_elements(mesh, st.SEC, q, omega).sum()


@pytest.mark.parametrize("rot_scale", [0.05, 0.9])  # series branch and closed-form branch
def test_gradient_is_the_energy_derivative(rot_scale):
    mesh = small_mesh()
    q = random_state(mesh, rot_scale)
    g = gb.assemble_vector(mesh, st.total_grad(st.SEC, 40.0)(mesh, q))
    cs = np.array([energy(mesh, q + 1e-30j * e, 40.0).imag / 1e-30 for e in np.eye(mesh.ndof)])
    assert np.max(np.abs(g - cs)) <= EXACT_TOL * np.max(np.abs(g))


@pytest.mark.parametrize("rot_scale", [0.05, 0.9])
def test_tangent_is_symmetric_and_the_gradient_derivative(rot_scale):
    mesh = small_mesh()
    q = random_state(mesh, rot_scale)
    gfun = st.total_grad(st.SEC, 40.0)
    k = gb.hessian(mesh, gfun, q)
    scale = np.max(np.abs(k))
    assert np.max(np.abs(k - k.T)) <= EXACT_TOL * scale
    h = 1e-6
    grad = lambda x: gb.assemble_vector(mesh, gfun(mesh, x))  # noqa: E731
    fd = np.array([(grad(q + h * e) - grad(q - h * e)) / (2 * h) for e in np.eye(mesh.ndof)]).T
    assert np.max(np.abs(k - fd)) <= FD_TOL * scale


def test_geometric_stiffness_formula():
    """K_G of the docstring = Hessian at q = 0 of the fixed-stress work int N.Gamma + M.K,
    for arbitrary stresses (all six resultants nonzero)."""
    mesh = small_mesh()
    rng = np.random.default_rng(7)
    nmat = rng.normal(size=(len(mesh.conn), 2, 3)) * 100.0
    mmat = rng.normal(size=(len(mesh.conn), 2, 3)) * 10.0
    kg = st.geometric_stiffness(mesh, nmat, mmat)
    cs = gb.hessian(mesh, lambda m, q: gb.strain_gradient_elements(m, st.SEC, q, stress=(nmat, mmat)),
                    np.zeros(mesh.ndof))
    assert np.max(np.abs(kg - kg.T)) <= EXACT_TOL * np.max(np.abs(kg))
    assert np.max(np.abs(kg - cs)) <= EXACT_TOL * np.max(np.abs(kg))


def test_centrifugal_hessian_at_rest_state():
    """Hess V_c(0): -Omega^2 (the translational mass) P on translations; on rotations
    -Omega^2 ([z]x^T J_h [z]x - J_zz P) projected with the mass matrix's shape functions."""
    mesh = small_mesh()
    om = 30.0
    q0 = np.zeros(mesh.ndof)
    kc = gb.hessian(mesh, lambda m, q: gb.centrifugal_gradient_elements(m, st.SEC, q, om), q0)
    m = gb.mass_matrix(mesh, st.SEC, q0)
    t = np.tile(np.r_[1.0, 1.0, 0.0, 0.0, 0.0, 0.0], len(mesh.x)).astype(bool)
    z = np.tile(np.r_[0.0, 0.0, 1.0, 0.0, 0.0, 0.0], len(mesh.x)).astype(bool)
    assert np.allclose(kc[np.ix_(t, t)], -om**2 * m[np.ix_(t, t)], rtol=0, atol=EXACT_TOL * np.max(np.abs(m)) * om**2)
    assert np.all(kc[np.ix_(z, z)] == 0.0)
    # torsion of the radial segment's first node pair: +Omega^2 rho (I_lag - I_flap) x the
    # rotational shape integral, the same integral as the torsional mass / rho I_p
    i_p = st.SEC.inertia[0]
    tor = 6 * 1 + 3  # node 1 (inside element 0, radial), rotation about x
    expect = om**2 * (st.SEC.rho_i3 - st.SEC.rho_i2) * m[tor, tor] / i_p
    assert kc[tor, tor] == pytest.approx(expect, rel=1e-12)
    flap = 6 * 1 + 4  # rotation about y: -Omega^2 rho I_flap
    assert kc[flap, flap] == pytest.approx(-om**2 * st.SEC.rho_i2 * m[tor, tor] / i_p, rel=1e-12)


def test_tangent_definite_and_mass_symmetric_at_speed():
    mesh = gb.polyline_mesh(st.swept_points(), [4, 1])
    q, k, m, _ = st.nonlinear_matrices(mesh, st.SEC, 50.0)
    f = st.free(mesh)
    k, m = k[np.ix_(f, f)], m[np.ix_(f, f)]
    assert np.max(np.abs(k - k.T)) <= EXACT_TOL * np.max(np.abs(k))
    assert np.max(np.abs(m - m.T)) <= EXACT_TOL * np.max(np.abs(m))
    np.linalg.cholesky(k)
    np.linalg.cholesky(m)
    # the steady state is in equilibrium to rounding
    g = gb.assemble_vector(mesh, st.total_grad(st.SEC, 50.0)(mesh, q))[f]
    load = gb.assemble_vector(mesh, gb.centrifugal_gradient_elements(mesh, st.SEC, np.zeros(mesh.ndof), 50.0))[f]
    assert np.max(np.abs(g)) <= 1e-9 * np.max(np.abs(load))


def statics(mesh, xnodes, omega):
    """Force and moment resultants (hub frame) at each strain Gauss point from the
    centrifugal load rho A Omega^2 P x of the part beyond it (6-point Gauss on each piece,
    x interpolated from xnodes): n(s) = int_s^L f, m(s) = int_s^L (x' - x(s)) x f."""
    t6, w6 = np.polynomial.legendre.leggauss(6)
    out_n = np.zeros((len(mesh.conn), 2, 3))
    out_m = np.zeros_like(out_n)

    def piece(e, a, b):
        n, _ = gb.shape((a + b) / 2 + (b - a) / 2 * t6)
        return n @ xnodes[mesh.conn[e]], w6 * (b - a) / 2 * mesh.length[e] / 2

    for e in range(len(mesh.conn)):
        for g, xg in enumerate(gb.G2[0]):
            xs = (gb.shape(np.array([xg]))[0] @ xnodes[mesh.conn[e]])[0]
            for x, w in [piece(e, xg, 1.0)] + [piece(k, -1.0, 1.0) for k in range(e + 1, len(mesh.conn))]:
                f = st.SEC.rho_a * omega**2 * x * np.array([1.0, 1.0, 0.0])
                out_n[e, g] += w @ f
                out_m[e, g] += w @ np.cross(x - xs, f)
    return out_n, out_m


def test_linear_stresses_are_the_statics():
    """The linear solution's Gauss-point resultants (the input of K_G) equal the exact
    section forces and moments of the load at the undeformed positions, to rounding."""
    mesh = st.swept_mesh(10)
    ql = st.linear_static(mesh, st.SEC, 50.0)
    nmat, mmat = gb.linear_stresses(mesh, st.SEC, ql)
    ns, ms = statics(mesh, mesh.x, 50.0)
    lam = mesh.frame[:, None]
    assert np.max(np.abs(gb.mv(lam, nmat) - ns)) <= 1e-10 * np.max(np.abs(ns))
    assert np.max(np.abs(gb.mv(lam, mmat) - ms)) <= 1e-10 * np.max(np.abs(ms))


def test_steady_state_force_balance_converges():
    """The nonlinear steady state's force resultants R Lambda0 N against the statics of
    the deformed configuration: the misfit falls with the mesh (order ~3 measured)."""
    misfit = []
    for n in (10, 20):
        mesh = st.swept_mesh(n)
        q, _ = st.steady_state(mesh, st.SEC, 50.0)
        nmat, _ = gb.stresses(mesh, st.SEC, q)
        _, pe = gb._gather(mesh, q)
        r, _, _ = gb.rot_ops(np.einsum("gi,eij->egj", gb.shape(gb.G2[0])[0], pe))
        ns, _ = statics(mesh, mesh.x + q.reshape(-1, 6)[:, :3], 50.0)
        misfit.append(np.max(np.abs(gb.mv(r, gb.mv(mesh.frame[:, None], nmat)) - ns)) / np.max(np.abs(ns)))
    assert misfit[0] < 1e-6 and misfit[1] < misfit[0] / 4, misfit


def test_section_constants():
    beta = gb.saint_venant_beta(4.0)
    assert beta == pytest.approx(0.2808, abs=5e-5)  # tabulated 0.281 for b/h = 4
    assert DATA["case"]["saint_venant_beta"] == pytest.approx(beta, rel=1e-14)
    assert gb.saint_venant_beta(1.0) == pytest.approx(0.1406, abs=5e-5)  # the square


# ---------------------------------------------------------------- the stored study
SPEED_KEYS = list(DATA["speeds"])
VARIANTS = ("nonlinear", "linearised")


@pytest.mark.parametrize("speed", SPEED_KEYS)
@pytest.mark.parametrize("variant", VARIANTS)
def test_richardson_rederived_and_converging(speed, variant):
    e = DATA["speeds"][speed][variant]
    meshes = np.array([e["meshes"][str(n)] for n in DATA["case"]["meshes"]])
    rounding = np.array([e["rounding_hz"][str(n)] for n in DATA["case"]["meshes"]])
    for k in range(meshes.shape[1]):
        lim, err, p = st.richardson(meshes[:, k])
        assert lim == e["frequency_hz"][k]
        assert err + 2 * np.max(rounding[:, k]) == pytest.approx(e["error_hz"][k], rel=1e-12)
        # upper bounds converging from above until rounding (finest mesh) takes over
        assert np.all(np.diff(meshes[:4, k]) <= 0), meshes[:, k]
        assert e["error_hz"][k] <= 2e-6 * lim  # the accuracy this reference claims
        # the elements' order 4 where the primary triple's last change (N = 40 -> 80) is
        # well above the rounding there (~1e-8 relative; not so for the first mode)
        if meshes[2, k] - meshes[3, k] > 1e-7 * lim:
            assert 3.5 <= e["observed_order"][k] <= 4.5
    assert e["classes"] and len(e["frequency_hz"]) == DATA["case"]["modes"]


def test_rest_variants_equal():
    a, b = DATA["speeds"]["0"]["nonlinear"], DATA["speeds"]["0"]["linearised"]
    for x, y, ex, ey in zip(a["frequency_hz"], b["frequency_hz"], a["error_hz"], b["error_hz"]):
        assert abs(x - y) <= ex + ey


def test_nonlinear_effect_resolved():
    """The nonlinear-minus-linearised difference exceeds both error estimates at 50 rad/s
    in every mode: the reference resolves it."""
    s = DATA["speeds"]["50"]
    for k, d in enumerate(s["nonlinear_minus_linearised_hz"]):
        assert abs(d) > 10 * (s["nonlinear"]["error_hz"][k] + s["linearised"]["error_hz"][k]), (k, d)


@pytest.mark.parametrize("speed", SPEED_KEYS)
def test_families_decouple(speed):
    """The steady state lies in the hub plane, so in-plane (axial, lag) and out-of-plane
    (flap, torsion) motions do not mix."""
    for v in VARIANTS:
        for s in DATA["speeds"][speed][v]["shares_axial_lag_flap_torsion"]:
            inplane = s[0] + s[1]
            assert min(inplane, 1 - inplane) < 1e-10, s


def test_frequencies_rise_with_speed():
    for v in VARIANTS:
        f = np.array([DATA["speeds"][k][v]["frequency_hz"] for k in SPEED_KEYS])
        assert np.all(np.diff(f, axis=0) > 0)


def test_static_deflection_in_plane_and_growing():
    prev = 0.0
    for key in SPEED_KEYS[1:]:
        tip = DATA["speeds"][key]["nonlinear"]["static"]
        assert abs(tip["tip_displacement_m"][2]) < 1e-14 and max(map(abs, tip["tip_rotation_rad"][:2])) < 1e-12
        assert tip["max_abs_displacement_m"] > prev
        prev = tip["max_abs_displacement_m"]


# ---------------------------------------------------------------- straight checks
def test_straight_beam_at_rest_against_exact_timoshenko():
    c = DATA["straight_rest"]
    for fam in ("flap", "lag", "torsion"):
        for fe, err, ex in zip(c["fe_hz"][fam], c["fe_error_hz"][fam], c["exact_timoshenko_hz"][fam]):
            assert abs(fe - ex) <= err + 1e-12 * ex, (fam, fe, ex, err)
    assert len(c["fe_hz"]["flap"]) >= 5 and len(c["fe_hz"]["lag"]) >= 2


LAMS = list(DATA["straight_rotating"]["lambda"])


@pytest.mark.parametrize("lam", LAMS)
def test_straight_rotating_against_euler_bernoulli(lam):
    """Linearised variant, 1 m straight beam, nondimensional omega sqrt(rho A L^4/(E I)):
    the section and its stiffened copy (shear x factor, rotary inertia / factor) extrapolated
    linearly in s = 1/factor to Euler-Bernoulli, against the shooting solution of
    rotating.py (flap and lag with spin softening) and the published four-decimal flapwise
    values. Bound: both FE error estimates plus the extrapolation's O(s^2) remainder, at
    most |f(s=1) - f(s=1/factor)| / factor."""
    e = DATA["straight_rotating"]["lambda"][lam]
    factor = DATA["straight_rotating"]["stiffening_factor"]
    sec, stf = e["section_linearised"], e["stiffened_linearised"]
    for fam, eb_key in (("flap", "euler_bernoulli_flap"), ("lag", "euler_bernoulli_lag")):
        for k, eb in enumerate(e[eb_key]):
            ext = e["euler_bernoulli_extrapolated"][fam][k]
            assert ext == pytest.approx(stf[fam][k] - (sec[fam][k] - stf[fam][k]) / (factor - 1), rel=1e-14)
            tol = stf[f"{fam}_error"][k] * 1.02 + sec[f"{fam}_error"][k] / (factor - 1) \
                + abs(sec[fam][k] - stf[fam][k]) / factor
            assert abs(ext - eb) <= tol, (fam, k, ext, eb, tol)
            if fam == "flap":
                assert abs(ext - e["published_flap"][k]) <= 5e-5 + tol, (k, ext, e["published_flap"][k])
    # the stiffened section alone is within the shear correction of Euler-Bernoulli
    for k, eb in enumerate(e["euler_bernoulli_flap"]):
        assert abs(stf["flap"][k] - eb) <= abs(sec["flap"][k] - eb) / factor * 2 + stf["flap_error"][k]


def test_straight_eb_reference_is_rotating_py():
    e = DATA["straight_rotating"]["lambda"]["5"]
    z = rot.frequencies(rot.Rotor(25.0))
    assert np.allclose(e["euler_bernoulli_flap"], z, rtol=1e-12)
