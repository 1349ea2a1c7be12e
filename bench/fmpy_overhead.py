#!/usr/bin/env python3
"""The fmpy-driven paper case against fmpy's own calling overhead (bench/README.md).

Runs the FMU under fmpy over 4 s with a 1 ms communication step, in two ways:

  * `fmpy.simulate_fmu` (fmpy's own master: doStep, then every output recorded), and
  * a minimal `FMU2Slave` loop (doStep, then one fmi2GetReal of all Real outputs),

each for two parameter sets of the *same* FMU binary:

  * paper: the defaults (N = 15, internal step 1e-4 s: 10 Newmark steps per doStep);
  * null physics: elements = 1, impact_modes = 1, internal_step = 1e-3 s, so that a doStep is
    one Newmark step of a 2-DOF model (~0.1 us), i.e. what remains is fmpy's overhead and the
    FMI layer's fixed cost per call. No special build or environment variable is involved.

Reports the best of several repetitions of each and the ratio paper / null (the target is
<= 1.10). Usage: .venv/bin/python bench/fmpy_overhead.py [--repeat 7] [--no-build]
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import fmpy
import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
STOP, H = 4.0, 1e-3
NULL = {"elements": 1, "impact_modes": 1, "internal_step": 1e-3}
CASES = {"paper": {}, "null physics": NULL}


def simulate(unzipped: str, md, start_values: dict) -> float:
    t0 = time.perf_counter()
    res = simulate_fmu(
        unzipped,
        validate=False,
        stop_time=STOP,
        output_interval=H,
        fmi_type="CoSimulation",
        start_values=start_values,
        model_description=md,
    )
    el = time.perf_counter() - t0
    assert len(res) == int(round(STOP / H)) + 1, len(res)
    return el


def slave_loop(unzipped: str, md, start_values: dict) -> float:
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    fmu = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipped,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="bench",
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for name, value in start_values.items():
        if isinstance(value, int):
            fmu.setInteger([vrs[name]], [value])
        else:
            fmu.setReal([vrs[name]], [value])
    fmu.exitInitializationMode()
    n = int(round(STOP / H))
    t0 = time.perf_counter()
    t = 0.0
    for k in range(n):
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t = (k + 1) * H
        fmu.getReal(outs)
    el = time.perf_counter() - t0
    fmu.terminate()
    fmu.freeInstance()
    return el


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--no-build", action="store_true")
    args = ap.parse_args()
    out = HERE / "out"
    out.mkdir(exist_ok=True)
    fmu_path = out / "FlexibleArm.fmu"
    if not args.no_build:
        subprocess.run(["cargo", "build", "--release"], check=True, cwd=ROOT)
        subprocess.run([str(ROOT / "target/release/flexarm"), "package", "--out", str(fmu_path)], check=True, cwd=ROOT)
    md = read_model_description(str(fmu_path))
    ints = {v.name for v in md.modelVariables if v.type == "Integer"}
    cases = {k: {n: (int(x) if n in ints else x) for n, x in v.items()} for k, v in CASES.items()}
    with tempfile.TemporaryDirectory() as d:
        unzipped = fmpy.extract(str(fmu_path), unzipdir=d)
        # the cases alternate within each repetition, so that a change of machine load
        # affects both alike; the best of the repetitions is kept
        rows: dict = {}
        for label, fn in (("simulate_fmu", simulate), ("FMU2Slave doStep+getReal", slave_loop)):
            for _ in range(args.repeat):
                for case, sv in cases.items():
                    t = fn(unzipped, md, sv)
                    rows[(label, case)] = min(t, rows.get((label, case), t))
        shutil.rmtree(d, ignore_errors=True)
    n = int(round(STOP / H))
    print(f"fmpy {fmpy.__version__}; 4 s, 1 ms communication step ({n} doStep calls); best of {args.repeat}")
    print()
    print("| master | paper case | null physics | ratio | per doStep: paper, null |")
    print("|---|---|---|---|---|")
    for label in ("simulate_fmu", "FMU2Slave doStep+getReal"):
        p, z = rows[(label, "paper")], rows[(label, "null physics")]
        print(f"| {label} | {p * 1e3:.1f} ms | {z * 1e3:.1f} ms | {p / z:.3f} | {p / n * 1e6:.1f} us, {z / n * 1e6:.1f} us |")


if __name__ == "__main__":
    main()
