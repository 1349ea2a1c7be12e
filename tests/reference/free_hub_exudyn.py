r"""Exudyn cross-check of free_hub_elastica.py: the same arm as ANCF cable elements.

Not run by the tests (they read free_hub_exudyn.json): it needs Exudyn (PyPI `exudyn`,
1.13.6 here), installed into a venv of its own, e.g.
    python3 -m venv /tmp/exuvenv && /tmp/exuvenv/bin/pip install numpy scipy exudyn
    /tmp/exuvenv/bin/python tests/reference/free_hub_exudyn.py --write

Model (Exudyn items):
* hub: NodeRigidBody2D with ObjectRigidBody2D (inertia J_H), ObjectJointRevolute2D to
  ground at the origin; the hub torque is a LoadTorqueVector on it;
* beam: n equal ObjectANCFCable2D elements (NodePoint2DSlope1: position and slope vector,
  cubic Hermite in both; consistent mass rho A, bending EI on the curvature
  (r' x r'')/|r'|^2, axial EA on |r'| - 1, default Gauss integration), EA = 6.5e10 *
  103.23e-6 N: axially flexible, unlike the elastica;
* clamp: ObjectJointGeneric between a rigid marker on the hub and a rigid marker on the
  first element at s = 0, constraining x, y and the rotation about z;
* tip mass: ObjectMassPoint2D on the last node.
Initial state: node j at s_j gets the elastica's position rho(s_j), its unit tangent
(cos alpha, sin alpha) as slope, and their rates (free_hub_elastica.initial_curve: alpha =
w'(s), alpha_t = w_t'(s) of the program's Hermite fields); the ANCF element interpolates
between the nodes, so its initial energy agrees with the elastica's to the interpolation
error (both 4.99299607 J at v0 = -12).
Time integration: Newmark (beta 1/4, gamma 1/2, the trapezoidal rule, no numerical
damping) with index-2 constraints, fixed step, full Newton; the Newton tolerance is
relative 1e-6 of the step's initial residual, which the first iteration reaches (the
residual then stalls at its round-off floor, set by EA: a tighter tolerance makes Newton
fail and Exudyn cut the step, which spoils the fixed-step convergence).
Outputs: the hub's angle and speed, the tip node's position in the hub frame, the energy
(1/2 J_H theta'^2 + the ANCF kinetic energy by 5-point Gauss + 1/2 M_t |v_tip|^2 + axial
and bending energies with Exudyn's 5- and 3-point Gauss rules), the angular momentum.

Convergence (v0 = -12, hub speed at 12 ms, the most sensitive value; Exudyn 1.13.6):
* step, 15 elements, EA: 1e-5, 5e-6, 2.5e-6, 1.25e-6, 6.25e-7 s: 0.2384589, 0.2385178,
  0.2385333, 0.2385365, 0.2385372 rad/s (second order);
* elements, step 1.25e-6 s, EA: 15, 30, 60: 0.2385365, 0.2356612, 0.2355406 rad/s
  (reduced integration at 30: 0.2356639);
* axial stiffness, 60 elements, step 1.25e-6 s: EA, 10 EA, 100 EA: 0.2355406, 0.2332927,
  0.2332603 rad/s against the elastica's 0.2332280; at 4, 8, 9, 10 ms 100 EA gives
  -1.288114, -2.470631, -2.260432, -1.749299 against -1.288094, -2.470625, -2.260471,
  -1.749275. So the ANCF beam converges to the elastica as EA grows, and the arm's own
  axial flexibility moves theta'(12 ms) by +2.3e-3 rad/s (at 9 and 10 ms by -5.2e-4 and
  -3.5e-4; the tip at 12 ms by -6.5e-6 m of -7.34e-2). At 30 elements 10 EA and 100 EA
  lock (0.2340358, 0.2364149): stiffer axially, the cable needs the finer mesh.
The checked-in free_hub_exudyn_EAx100.json (60 elements, 100 EA, step 5e-6 s) differs from
free_hub_elastica.json by at most 7e-5 of the largest theta', 2.4e-5 of the largest tip
deflection (v0 = -20); test_free_hub_elastica.py checks it.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import free_hub_elastica as fe  # noqa: E402

HERE = Path(__file__).resolve().parent
EA = 6.5e10 * 103.23e-6  # N
N_ELEMENTS, STEP, DT_OUT = 60, 5e-6, 5e-4
# the axial stiffnesses of the runs: the arm's (axially flexible) and 100 times that, nearly
# the inextensible elastica; the Newton tolerances are those the first iteration meets
VARIANTS = {"EA": (EA, 1e-5), "EAx100": (100 * EA, 1e-4)}


def build(arm, q_b, v_b, n_elements, torque, axial_stiffness):
    """The Exudyn system of the arm, started from the program's impact state (see above)."""
    import exudyn as exu
    from exudyn.itemInterface import (LoadTorqueVector, MarkerBodyRigid, NodePoint2DSlope1,
                                      NodeRigidBody2D, ObjectANCFCable2D, ObjectGround,
                                      ObjectJointGeneric, ObjectJointRevolute2D, ObjectMassPoint2D,
                                      ObjectRigidBody2D)
    sc = exu.SystemContainer()
    mbs = sc.AddSystem()
    L = arm.length
    h = L / n_elements
    o_ground = mbs.AddObject(ObjectGround())
    n_hub = mbs.AddNode(NodeRigidBody2D(referenceCoordinates=[0, 0, 0]))
    # the hub's mass is irrelevant: the revolute joint holds its centre
    o_hub = mbs.AddObject(ObjectRigidBody2D(nodeNumber=n_hub, mass=1.0, inertia=arm.hub_inertia))
    s = np.arange(n_elements + 1) * h
    rho, rho_t = fe.initial_curve(q_b, v_b, L, s)
    al = fe.hermite(q_b, L, s)[1]
    ald = fe.hermite(v_b, L, s)[1]
    nodes = []
    for j in range(n_elements + 1):
        init = [rho[j, 0] - s[j], rho[j, 1], math.cos(al[j]) - 1.0, math.sin(al[j])]
        vel = [rho_t[j, 0], rho_t[j, 1], -ald[j] * math.sin(al[j]), ald[j] * math.cos(al[j])]
        nodes.append(mbs.AddNode(NodePoint2DSlope1(referenceCoordinates=[s[j], 0, 1, 0],
                                                   initialCoordinates=init, initialVelocities=vel)))
    els = [mbs.AddObject(ObjectANCFCable2D(nodeNumbers=[nodes[i], nodes[i + 1]], length=h,
                                            massPerLength=arm.rho_a, bendingStiffness=arm.ei,
                                            axialStiffness=axial_stiffness))
           for i in range(n_elements)]
    mbs.AddObject(ObjectMassPoint2D(nodeNumber=nodes[-1], mass=arm.tip_mass))
    m_hub = mbs.AddMarker(MarkerBodyRigid(bodyNumber=o_hub, localPosition=[0, 0, 0]))
    m_ground = mbs.AddMarker(MarkerBodyRigid(bodyNumber=o_ground, localPosition=[0, 0, 0]))
    m_root = mbs.AddMarker(MarkerBodyRigid(bodyNumber=els[0], localPosition=[0, 0, 0]))
    mbs.AddObject(ObjectJointRevolute2D(markerNumbers=[m_ground, m_hub]))
    mbs.AddObject(ObjectJointGeneric(markerNumbers=[m_hub, m_root], constrainedAxes=[1, 1, 0, 0, 0, 1]))
    if torque:
        mbs.AddLoad(LoadTorqueVector(markerNumber=m_hub, loadVector=[0, 0, torque]))
    mbs.Assemble()
    return mbs


def _hermite(d, e, h, xi, der):
    """Element e's cubic Hermite interpolation (or its first or second derivative in s) of
    the nodal (position, slope) rows of d at xi in [0, 1]: shape (len(xi), 2)."""
    p0, s0, p1, s1 = d[e, :2], d[e, 2:], d[e + 1, :2], d[e + 1, 2:]
    if der == 0:
        S = (1 - 3 * xi**2 + 2 * xi**3, h * (xi - 2 * xi**2 + xi**3), 3 * xi**2 - 2 * xi**3, h * (xi**3 - xi**2))
    elif der == 1:
        S = [v / h for v in (-6 * xi + 6 * xi**2, h * (1 - 4 * xi + 3 * xi**2), 6 * xi - 6 * xi**2,
                             h * (3 * xi**2 - 2 * xi))]
    else:
        S = [v / h**2 for v in (-6 + 12 * xi, h * (-4 + 6 * xi), 6 - 12 * xi, h * (6 * xi - 2))]
    return np.outer(S[0], p0) + np.outer(S[1], s0) + np.outer(S[2], p1) + np.outer(S[3], s1)


def outputs(arm, n_elements, axial_stiffness, c, v):
    """theta, theta', tip (normal, along) in the hub frame, energy, angular momentum and the
    largest |axial strain| from the ODE2 coordinates c (with the reference added) and their
    rates v (the hub node's x, y, phi first, then 4 per cable node)."""
    h = arm.length / n_elements
    th, thd = c[2], v[2]
    r, rd = c[3:].reshape(-1, 4), v[3:].reshape(-1, 4)
    kin = 0.5 * arm.hub_inertia * thd**2 + 0.5 * arm.tip_mass * (rd[-1, 0]**2 + rd[-1, 1]**2)
    mom = arm.hub_inertia * thd + arm.tip_mass * (r[-1, 0] * rd[-1, 1] - r[-1, 1] * rd[-1, 0])
    pot, strain = 0.0, 0.0
    xg5, wg5 = np.polynomial.legendre.leggauss(5)
    xg3, wg3 = np.polynomial.legendre.leggauss(3)
    xi5, xi3 = 0.5 * (xg5 + 1), 0.5 * (xg3 + 1)
    for e in range(n_elements):
        p, pd, r1 = _hermite(r, e, h, xi5, 0), _hermite(rd, e, h, xi5, 0), _hermite(r, e, h, xi5, 1)
        kin += 0.25 * arm.rho_a * h * wg5 @ (pd[:, 0]**2 + pd[:, 1]**2)
        mom += 0.5 * arm.rho_a * h * wg5 @ (p[:, 0] * pd[:, 1] - p[:, 1] * pd[:, 0])
        eps = np.hypot(r1[:, 0], r1[:, 1]) - 1.0
        strain = max(strain, np.max(np.abs(eps)))
        pot += 0.25 * axial_stiffness * h * wg5 @ eps**2
        r1, r2 = _hermite(r, e, h, xi3, 1), _hermite(r, e, h, xi3, 2)
        kap = (r1[:, 0] * r2[:, 1] - r1[:, 1] * r2[:, 0]) / (r1[:, 0]**2 + r1[:, 1]**2)
        pot += 0.25 * arm.ei * h * wg3 @ kap**2
    tip = r[-1, :2]
    ct, st = math.cos(th), math.sin(th)
    return th, thd, -st * tip[0] + ct * tip[1], ct * tip[0] + st * tip[1], kin + pot, mom, strain


def run(arm, q_b, v_b, n_elements, step, t_end, dt_out, torque, axial_stiffness, newton_rtol, fname):
    """Fixed-step Newmark run written every dt_out to fname; the outputs' histories."""
    import exudyn as exu
    mbs = build(arm, q_b, v_b, n_elements, torque, axial_stiffness)
    sim = exu.SimulationSettings()
    ti = sim.timeIntegration
    ti.endTime = t_end
    ti.numberOfSteps = int(round(t_end / step))
    ti.generalizedAlpha.useIndex2Constraints = True
    ti.generalizedAlpha.useNewmark = True
    ti.generalizedAlpha.spectralRadius = 1.0
    ti.newton.relativeTolerance = newton_rtol
    ti.newton.absoluteTolerance = 1e-8
    ti.newton.useModifiedNewton = False
    ti.adaptiveStep = False
    ti.automaticStepSize = False
    ti.verboseMode = 0
    sim.parallel.numberOfThreads = 1
    sf = sim.solutionSettings
    sf.writeSolutionToFile = True
    sf.solutionWritePeriod = dt_out
    sf.coordinatesSolutionFileName = fname
    sf.exportVelocities = True
    sf.exportAccelerations = False
    sf.exportAlgebraicCoordinates = False
    sim.displayStatistics = False
    sim.displayComputationTime = False
    solver = exu.MainSolverImplicitSecondOrder()
    if not solver.SolveSystem(mbs, sim):
        raise RuntimeError("Exudyn: the time integration failed")
    data = np.loadtxt(fname, comments="#", delimiter=",")
    n2 = mbs.systemData.ODE2Size()
    h = arm.length / n_elements
    ref = np.concatenate([[0, 0, 0]] + [[j * h, 0, 1, 0] for j in range(n_elements + 1)])
    rows = np.array([outputs(arm, n_elements, axial_stiffness, data[k, 1:1 + n2] + ref,
                             data[k, 1 + n2:1 + 2 * n2]) for k in range(len(data))])
    keys = ("theta", "theta_d", "tip_n", "tip_a", "energy", "momentum", "max_strain")
    out = {k: rows[:, i] for i, k in enumerate(keys)}
    out["t"] = data[:, 0]
    return out


def reference_data(variant, n_elements=N_ELEMENTS, step=STEP, dt=DT_OUT):
    stored = json.loads(fe.JSON_PATH.read_text())
    arm = fe.Arm()
    cases = []
    axial, tol = VARIANTS[variant]
    for c in stored["cases"]:
        st = c["initial_state"]
        with tempfile.TemporaryDirectory() as tmp:
            o = run(arm, st["q_b"], st["v_b"], n_elements, step, c["t_end_s"], dt,
                    c["hub_torque_N_m"], axial, tol, str(Path(tmp) / "sol.txt"))
        series = {"t_s": o["t"], "theta_rad": o["theta"], "hub_speed_rad_s": o["theta_d"],
                  "tip_normal_m": o["tip_n"], "tip_along_m": o["tip_a"], "energy_J": o["energy"],
                  "angular_momentum_kg_m2_s": o["momentum"],
                  "torque_work_J": c["hub_torque_N_m"] * o["theta"], "max_axial_strain": o["max_strain"]}
        cases.append({"name": c["name"], "series": {k: fe._round(v) for k, v in series.items()}})
        print(f"{c['name']}: theta' end {o['theta_d'][-1]:+.6f} rad/s", flush=True)
    return {"description": "Exudyn ANCF cross-check of free_hub_elastica.json; generated by "
                           "tests/reference/free_hub_exudyn.py --write (see its docstring)",
            "exudyn": __import__("exudyn").__version__,
            "discretisation": {"elements": n_elements, "step_s": step, "axial_stiffness_N": axial,
                               "newton_rtol": tol},
            "cases": cases}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write", action="store_true", help="regenerate free_hub_exudyn_<variant>.json")
    ap.add_argument("--variant", choices=list(VARIANTS), default="EAx100")
    args = ap.parse_args(argv)
    data = reference_data(args.variant)
    if args.write:
        path = HERE / f"free_hub_exudyn_{args.variant}.json"
        path.write_text(json.dumps(data, separators=(",", ":")) + "\n")
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
