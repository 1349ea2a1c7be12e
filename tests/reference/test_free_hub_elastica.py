"""Checks of the geometrically exact free-hub reference (free_hub_elastica.py) against
its data (free_hub_elastica.json) and of the Exudyn cross-check (free_hub_exudyn.json).

Tolerances:
* invariants: Radau at rtol 1e-8 keeps E - tau theta and H - tau t below the JSON's 10
  significant digits (asserted 1e-9 of their scale; a wrong term in the equations breaks
  them at the size of that term);
* fresh run: the first 2 ms of v0 = -12 at the production discretisation agree with the
  JSON to the integrator's tolerance plus the JSON's 10 significant digits (rtol 1e-7);
* linear limit (needs the flexarm binary): with the impact state scaled by eps = 1e-4 the
  model is the program's linear N = 15 model up to the nonlinear terms, which are of
  relative order eps^2 (the mirror image of a motion about the rigid line is a motion, so
  theta' and w are odd in the amplitude); the program's Newmark step of 1e-6 s adds
  (omega h)^2/12 < 1e-8 in phase; asserted 1e-6 of the largest value;
* Exudyn: the 60-element ANCF cable with 100 EA (free_hub_exudyn_EAx100.json) against the
  elastica, EXUDYN_TOL below: not a derived bound but twice the largest differences seen,
  which halving Exudyn's step leaves in place (the cable's mesh and residual axial
  compliance; the elastica's own error is below 3e-5 rad/s).
"""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import free_hub_elastica as fe

DATA = json.loads(fe.JSON_PATH.read_text())
EXUDYN_PATH = fe.HERE / "free_hub_exudyn.json"
FLEXARM = Path(os.environ.get("FLEXARM_BIN", fe.HERE.parents[1] / "target" / "release" / "flexarm"))
CASES = {c["name"]: c for c in DATA["cases"]}
# (a) vs the 60-element, 100 EA cable: twice the largest differences seen (theta' 7e-5,
# theta 1.3e-4, tip 2.4e-5 and 2.3e-6 of the largest value, at v0 = -20); halving
# Exudyn's step moves them by a fifth at most, the rest is its mesh and axial compliance
EXUDYN_TOL = {"hub_speed_rad_s": 1.5e-4, "theta_rad": 3e-4, "tip_normal_m": 5e-5, "tip_along_m": 5e-6}


def test_cases_and_columns():
    assert [c["name"] for c in DATA["cases"]] == [c[0] for c in fe.CASES]
    for name, v0, torque, t_end, dt in fe.CASES:
        c = CASES[name]
        t = np.array(c["series"]["t_s"])
        assert np.allclose(t, np.arange(len(t)) * dt, atol=1e-12) and abs(t[-1] - t_end) < 1e-12
        for col in fe.COLUMNS:
            assert len(c["series"][col]) == len(t), (name, col)
        assert c["v0_m_s"] == v0 and c["hub_torque_N_m"] == torque


@pytest.mark.parametrize("name", list(CASES))
def test_energy_and_angular_momentum_are_conserved(name):
    s = {k: np.array(v) for k, v in CASES[name]["series"].items()}
    tau = CASES[name]["hub_torque_N_m"]
    e = s["energy_J"] - s["torque_work_J"]
    h = s["angular_momentum_kg_m2_s"] - tau * s["t_s"]
    e_scale = max(abs(s["energy_J"][0]), np.max(np.abs(s["torque_work_J"])))
    h_scale = max(abs(s["angular_momentum_kg_m2_s"][0]), tau * s["t_s"][-1])
    assert np.max(np.abs(e - e[0])) < 1e-9 * e_scale, np.max(np.abs(e - e[0])) / e_scale
    assert np.max(np.abs(h - h[0])) < 1e-9 * h_scale, np.max(np.abs(h - h[0])) / h_scale
    assert np.allclose(s["torque_work_J"], tau * s["theta_rad"], rtol=1e-9, atol=1e-15)


@pytest.mark.parametrize("name", [n for n in CASES if CASES[n]["v0_m_s"] != 0.0])
def test_initial_state_energy_and_mapping(name):
    c = CASES[name]
    st = c["initial_state"]
    lin = fe.linear_energy(st["q_b"], st["v_b"])
    # the program's energy of its state, and the impact's energy balance (zeta = 0)
    assert abs(lin - st["energy_J"]) < 1e-12 * lin
    assert abs(c["mapping"]["linear_energy_J"] - lin) < 1e-12 * lin
    # the elastica's energy differs by O(w'^2) (its points also move axially)
    slope = np.max(np.abs(st["q_b"][1::2]))
    assert abs(c["mapping"]["energy_J"] - lin) < slope**2 * lin
    assert abs(c["series"]["energy_J"][0] - c["mapping"]["energy_J"]) < 1e-9 * lin


def test_torque_cases_start_at_rest():
    for c in DATA["cases"]:
        if c["v0_m_s"] == 0.0:
            assert not any(c["initial_state"]["q_b"]) and not any(c["initial_state"]["v_b"])
            assert c["series"]["energy_J"][0] == 0.0 and c["series"]["hub_speed_rad_s"][0] == 0.0


def test_fresh_run_matches_the_data():
    c = CASES["impact_v0_-12"]
    st = c["initial_state"]
    r = fe.simulate(st["q_b"], st["v_b"], 0.0, 0.002, 1e-4)
    for col in ("hub_speed_rad_s", "tip_normal_m", "tip_along_m", "theta_rad"):
        ref = np.array(c["series"][col][:21])
        scale = np.max(np.abs(ref))
        assert np.allclose(r[col], ref, rtol=1e-7, atol=1e-7 * scale), col


def test_extremes_are_the_series_extremes():
    for c in DATA["cases"]:
        s = c["series"]
        assert c["max_abs_hub_speed_rad_s"] == pytest.approx(np.max(np.abs(s["hub_speed_rad_s"])), rel=1e-9)
        assert c["max_abs_tip_over_L"] == pytest.approx(
            np.max(np.abs(s["tip_normal_m"])) / fe.Arm().length, rel=1e-9)


needs_binary = pytest.mark.skipif(not FLEXARM.is_file(), reason=f"no flexarm binary at {FLEXARM}")


@needs_binary
def test_program_still_gives_the_stored_impact_states():
    for c in DATA["cases"]:
        if c["v0_m_s"] == 0.0:
            continue
        st = fe.impact_state(c["v0_m_s"], str(FLEXARM))
        for k in ("q_b", "v_b"):
            a, b = np.array(st[k]), np.array(c["initial_state"][k])
            assert np.allclose(a, b, rtol=1e-12, atol=1e-15 * np.max(np.abs(b))), (c["name"], k)


@needs_binary
def test_linear_limit_is_the_programs_linear_model(tmp_path):
    st = CASES["impact_v0_-12"]["initial_state"]
    eps = 1e-4
    r = fe.simulate(eps * np.array(st["q_b"]), eps * np.array(st["v_b"]), 0.0, 0.005, 1e-3,
                    n_elements=15, degree=2, n_modes=None)
    zero = [f"{p}=0" for p in ("zeta1", "zeta2", "zeta3", "static_friction_pos", "static_friction_neg",
                               "dynamic_friction_pos", "dynamic_friction_neg", "viscous_friction")]
    args = [str(FLEXARM), "simulate", "--v0", "-12", "--stop-time", "0.005", "--output-interval", "0.001",
            "--set", "internal_step=1e-6", "--out", str(tmp_path / "lin.csv")]
    for z in zero:
        args += ["--set", z]
    subprocess.run(args, check=True, capture_output=True)
    lines = (tmp_path / "lin.csv").read_text().splitlines()
    head = lines[0].split(",")
    rows = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    speed = rows[:, head.index("hub_speed")]
    tip = rows[:, head.index("tip_deflection")]
    assert np.allclose(r["hub_speed_rad_s"] / eps, speed, rtol=0, atol=1e-6 * np.max(np.abs(speed)))
    assert np.allclose(r["tip_normal_m"] / eps, tip, rtol=0, atol=1e-6 * np.max(np.abs(tip)))


def _exudyn(variant):
    return {c["name"]: c for c in json.loads((fe.HERE / f"free_hub_exudyn_{variant}.json").read_text())["cases"]}


def _on_exudyn_times(name, exu, col):
    c = CASES[name]
    te = np.array(exu[name]["series"]["t_s"])
    idx = np.round(te / c["dt_s"]).astype(int)
    assert np.allclose(np.array(c["series"]["t_s"])[idx], te, atol=1e-12)
    return np.array(c["series"][col])[idx], np.array(exu[name]["series"][col])


@pytest.mark.parametrize("name", list(CASES))
def test_exudyn_nearly_inextensible_agrees(name):
    """ANCF with 100 EA against the elastica: the difference is Exudyn's own error (see
    the module docstring), asserted as EXUDYN_TOL of each column's largest value."""
    exu = _exudyn("EAx100")
    for col, tol in EXUDYN_TOL.items():
        a, b = _on_exudyn_times(name, exu, col)
        assert np.max(np.abs(a - b)) <= tol * np.max(np.abs(a)), (col, np.max(np.abs(a - b)) / np.max(np.abs(a)))
