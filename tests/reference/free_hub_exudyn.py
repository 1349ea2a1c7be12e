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
Convergence and the comparison with the elastica: see free_hub_elastica.py.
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


def build(arm, q_b, v_b, n_elements, torque, axial_stiffness, reduced=0):
    import exudyn as exu
    from exudyn.itemInterface import (NodeRigidBody2D, ObjectRigidBody2D, ObjectGround, MarkerBodyRigid,
        ObjectJointRevolute2D, NodePoint2DSlope1, ObjectANCFCable2D, ObjectJointGeneric, ObjectMassPoint2D,
        LoadTorqueVector, MarkerNodePosition)
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    L = arm.length
    h = L / n_elements
    oG = mbs.AddObject(ObjectGround())
    nH = mbs.AddNode(NodeRigidBody2D(referenceCoordinates=[0, 0, 0]))
    oH = mbs.AddObject(ObjectRigidBody2D(nodeNumber=nH, mass=1.0, inertia=arm.hub_inertia))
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
                                            axialStiffness=axial_stiffness,
                                            useReducedOrderIntegration=reduced))
           for i in range(n_elements)]
    mbs.AddObject(ObjectMassPoint2D(nodeNumber=nodes[-1], mass=arm.tip_mass))
    mH = mbs.AddMarker(MarkerBodyRigid(bodyNumber=oH, localPosition=[0, 0, 0]))
    mG = mbs.AddMarker(MarkerBodyRigid(bodyNumber=oG, localPosition=[0, 0, 0]))
    mC = mbs.AddMarker(MarkerBodyRigid(bodyNumber=els[0], localPosition=[0, 0, 0]))
    mbs.AddObject(ObjectJointRevolute2D(markerNumbers=[mG, mH]))
    mbs.AddObject(ObjectJointGeneric(markerNumbers=[mH, mC], constrainedAxes=[1, 1, 0, 0, 0, 1]))
    if torque:
        mbs.AddLoad(LoadTorqueVector(markerNumber=mH, loadVector=[0, 0, torque]))
    mbs.Assemble()
    return SC, mbs, nH, nodes


def run(arm, q_b, v_b, n_elements, step, t_end, dt_out, torque=0.0, axial_stiffness=6.5e10 * 103.23e-6,
        newton_rtol=1e-8, newton_atol=1e-8, fname='/tmp/exu_sol.txt', modified=True, adaptive=True, verbose=0, num_ae=False, reduced=0):
    import exudyn as exu
    SC, mbs, nH, nodes = build(arm, q_b, v_b, n_elements, torque, axial_stiffness, reduced)
    sim = exu.SimulationSettings()
    ti = sim.timeIntegration
    ti.endTime = t_end
    ti.numberOfSteps = int(round(t_end / step))
    ti.generalizedAlpha.useIndex2Constraints = True
    ti.generalizedAlpha.useNewmark = True
    ti.generalizedAlpha.spectralRadius = 1.0
    ti.newton.relativeTolerance = newton_rtol
    ti.newton.absoluteTolerance = newton_atol
    ti.newton.useModifiedNewton = modified
    ti.adaptiveStep = adaptive
    ti.automaticStepSize = False
    ti.verboseMode = verbose
    nd = ti.newton.numericalDifferentiation
    nd.forAE = num_ae
    nd.forODE2Connectors = num_ae
    nd.jacobianConnectorDerivative = True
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
    solver.SolveSystem(mbs, sim)
    data = np.loadtxt(fname, comments='#', delimiter=',')
    n2 = mbs.systemData.ODE2Size()
    t = data[:, 0]
    qq, vv = data[:, 1:1 + n2], data[:, 1 + n2:1 + 2 * n2]
    h = arm.length / n_elements
    ref = np.concatenate([[0, 0, 0]] + [[j * h, 0, 1, 0] for j in range(n_elements + 1)])
    out = {k: [] for k in ('t', 'theta', 'theta_d', 'tip_n', 'tip_a', 'energy', 'momentum', 'max_strain')}
    xg5, wg5 = np.polynomial.legendre.leggauss(5)
    xg3, wg3 = np.polynomial.legendre.leggauss(3)
    for k in range(len(t)):
        c = qq[k] + ref
        v = vv[k]
        th, thd = c[2], v[2]
        r = c[3:].reshape(-1, 4)
        rd = v[3:].reshape(-1, 4)
        kin = 0.5 * arm.hub_inertia * thd**2 + 0.5 * arm.tip_mass * (rd[-1, 0]**2 + rd[-1, 1]**2)
        mom = arm.hub_inertia * thd + arm.tip_mass * (r[-1, 0] * rd[-1, 1] - r[-1, 1] * rd[-1, 0])
        pot = 0.0
        emax = 0.0
        for e in range(n_elements):
            def interp(d, xi, der):
                p0, s0, p1, s1 = d[e, :2], d[e, 2:], d[e + 1, :2], d[e + 1, 2:]
                if der == 0:
                    S = (1 - 3 * xi**2 + 2 * xi**3, h * (xi - 2 * xi**2 + xi**3), 3 * xi**2 - 2 * xi**3, h * (xi**3 - xi**2))
                    f = 1.0
                elif der == 1:
                    S = (-6 * xi + 6 * xi**2, h * (1 - 4 * xi + 3 * xi**2), 6 * xi - 6 * xi**2, h * (3 * xi**2 - 2 * xi))
                    f = 1 / h
                else:
                    S = (-6 + 12 * xi, h * (-4 + 6 * xi), 6 - 12 * xi, h * (6 * xi - 2))
                    f = 1 / h**2
                return f * (np.outer(S[0], p0) + np.outer(S[1], s0) + np.outer(S[2], p1) + np.outer(S[3], s1))
            xi = 0.5 * (xg5 + 1)
            p, pd = interp(r, xi, 0), interp(rd, xi, 0)
            kin += 0.5 * arm.rho_a * h * 0.5 * wg5 @ (pd[:, 0]**2 + pd[:, 1]**2)
            mom += arm.rho_a * h * 0.5 * wg5 @ (p[:, 0] * pd[:, 1] - p[:, 1] * pd[:, 0])
            r1 = interp(r, xi, 1)
            eps = np.hypot(r1[:, 0], r1[:, 1]) - 1.0
            emax = max(emax, np.max(np.abs(eps)))
            pot += 0.5 * axial_stiffness * h * 0.5 * wg5 @ eps**2
            xi = 0.5 * (xg3 + 1)
            r1, r2 = interp(r, xi, 1), interp(r, xi, 2)
            kap = (r1[:, 0] * r2[:, 1] - r1[:, 1] * r2[:, 0]) / (r1[:, 0]**2 + r1[:, 1]**2)
            pot += 0.5 * arm.ei * h * 0.5 * wg3 @ kap**2
        tip = r[-1, :2]
        cth, sth = math.cos(th), math.sin(th)
        out['t'].append(t[k]); out['theta'].append(th); out['theta_d'].append(thd)
        out['tip_n'].append(-sth * tip[0] + cth * tip[1]); out['tip_a'].append(cth * tip[0] + sth * tip[1])
        out['energy'].append(kin + pot); out['momentum'].append(mom); out['max_strain'].append(emax)
    return {k: np.array(v) for k, v in out.items()}, mbs


def reference_data(variant, n_elements=N_ELEMENTS, step=STEP, dt=DT_OUT):
    stored = json.loads(fe.JSON_PATH.read_text())
    arm = fe.Arm()
    cases = []
    axial, tol = VARIANTS[variant]
    for c in stored["cases"]:
        st = c["initial_state"]
        with tempfile.TemporaryDirectory() as tmp:
            o, _ = run(arm, st["q_b"], st["v_b"], n_elements, step, c["t_end_s"], dt,
                       torque=c["hub_torque_N_m"], axial_stiffness=axial, newton_rtol=tol,
                       modified=False, adaptive=False, fname=str(Path(tmp) / "sol.txt"))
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
