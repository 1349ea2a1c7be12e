#!/usr/bin/env python3
"""Impact-velocity sweep over the FlexibleArm FMU with fmpy, distributed with Dask.

Writes the same CSV schema as `flexarm sweep`:
  v0, restitution, contact_time, impulse, peak_tip_deflection, peak_root_moment,
  first_slip_time, final_hub_angle, transitions, dissipated_energy

Examples:
  .venv/bin/python scripts/sweep_fmu.py --v0=-2.5:-0.5:9 --out sweep_fmu.csv
  .venv/bin/python scripts/sweep_fmu.py --v0=-2.5:-0.5:9 --scheduler tcp://SCHEDULER_HOST:8786 --out s.csv

Without --scheduler an embedded LocalCluster with --workers processes runs on this machine.
"""
import argparse
import math
import os
import sys

COLUMNS = [
    "v0", "restitution", "contact_time", "impulse", "peak_tip_deflection",
    "peak_root_moment", "first_slip_time", "final_hub_angle", "transitions",
    "dissipated_energy",
]
RECORDED = [
    "tip_deflection", "root_moment", "stuck", "hub_angle", "stick_slip_transitions",
    "dissipated_energy", "restitution", "contact_time", "impulse",
]


def parse_velocities(spec):
    """START:STOP:COUNT -> COUNT evenly spaced velocities, ends included (as flexarm sweep)."""
    parts = spec.split(":")
    if len(parts) != 3:
        raise ValueError(f"--v0 expects START:STOP:COUNT, got {spec!r}")
    start, stop, count = float(parts[0]), float(parts[1]), int(parts[2])
    if count < 1 or not (math.isfinite(start) and math.isfinite(stop)):
        raise ValueError(f"--v0 {spec}: START and STOP must be finite and COUNT >= 1")
    if count == 1:
        return [start]
    return [start + (stop - start) * i / (count - 1) for i in range(count)]


def run_case(fmu, v0, stop_time, interval, start_values):
    """Simulates one velocity with fmpy and summarises it like `flexarm sweep` does."""
    from fmpy import simulate_fmu

    values = dict(start_values)
    values["impact_velocity"] = v0
    res = simulate_fmu(
        fmu,
        fmi_type="CoSimulation",
        start_values=values,
        stop_time=stop_time,
        step_size=interval,
        output_interval=interval,
        output=RECORDED,
    )
    slipping = [t for t, s in zip(res["time"], res["stuck"]) if not s]
    last = res[-1]
    return {
        "v0": v0,
        "restitution": float(last["restitution"]),
        "contact_time": float(last["contact_time"]),
        "impulse": float(last["impulse"]),
        "peak_tip_deflection": float(max(abs(x) for x in res["tip_deflection"])),
        "peak_root_moment": float(max(abs(x) for x in res["root_moment"])),
        "first_slip_time": float(slipping[0]) if slipping else float("nan"),
        "final_hub_angle": float(last["hub_angle"]),
        "transitions": int(last["stick_slip_transitions"]),
        "dissipated_energy": float(last["dissipated_energy"]),
    }


def fmt(x):
    """Shortest round-trip text, as the native sweep writes (Rust `{:e}`)."""
    if isinstance(x, int):
        return str(x)
    if math.isnan(x):
        return "NaN"
    return repr(float(x))


def sweep(fmu, v0s, stop_time, interval, start_values, scheduler=None, workers=2):
    """Runs all velocities on a Dask cluster; returns the rows in the order of v0s."""
    from dask.distributed import Client, LocalCluster

    fmu = os.path.abspath(fmu)
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        futures = client.map(run_case, [fmu] * len(v0s), v0s, [stop_time] * len(v0s),
                             [interval] * len(v0s), [start_values] * len(v0s), pure=False)
        return client.gather(futures)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default="fmu/FlexibleArm.fmu")
    ap.add_argument("--v0", required=True, help="START:STOP:COUNT (m/s)")
    ap.add_argument("--stop-time", type=float, default=4.0)
    ap.add_argument("--output-interval", type=float, default=1e-3)
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--scheduler", help="address of an existing Dask scheduler")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    start_values = {}
    for s in args.set:
        name, _, value = s.partition("=")
        if not _:
            ap.error(f"--set expects NAME=VALUE, got {s!r}")
        start_values[name.strip()] = float(value)
    if not os.path.exists(args.fmu):
        ap.error(f"FMU {args.fmu} not found: build it with `target/release/flexarm package`")
    rows = sweep(args.fmu, parse_velocities(args.v0), args.stop_time, args.output_interval,
                 start_values, args.scheduler, args.workers)
    with open(args.out, "w") as f:
        f.write(",".join(COLUMNS) + "\n")
        for r in rows:
            f.write(",".join(fmt(r[c]) for c in COLUMNS) + "\n")
    print(f"wrote {len(rows)} rows to {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
