#!/usr/bin/env python3
"""The paper's case (v0 = -1.95 m/s, 0..4 s, 1 ms steps) through the FMU in fmpy: writes the
outputs as CSV in the CLI's format and compares them with the CLI's CSV (<= 1e-12 relative).

  .venv/bin/python examples/python/fmpy_paper_case.py fmu/FlexibleArm.fmu out/paper_case_fmpy.csv out/paper_case.csv
"""
import csv
import sys

from fmpy import read_model_description, simulate_fmu


def main(fmu, out, cli_csv=None):
    md = read_model_description(fmu)
    # the outputs of every beam, the CLI's columns; value references 250 to 299 are the spatial
    # beam's outputs (docs/fmu.md, "The spatial beam"), zero here
    names = [v.name for v in md.modelVariables
             if v.causality == "output" and not 250 <= v.valueReference < 300]
    types = {v.name: v.type for v in md.modelVariables}
    res = simulate_fmu(fmu, start_time=0.0, stop_time=4.0, step_size=1e-3, output_interval=1e-3,
                       start_values={"impact_velocity": -1.95}, output=names)
    with open(out, "w") as f:
        f.write(",".join(["time", *names]) + "\n")
        # fmpy groups the recorded columns by type: write them in the table's order
        for row in res:
            cells = [repr(float(row["time"]))]
            for n in names:
                x = row[n]
                cells.append(repr(float(x)) if types[n] == "Real" else str(int(x)))
            f.write(",".join(cells) + "\n")
    print(f"fmpy: wrote {len(res)} rows to {out}")
    if cli_csv:
        with open(cli_csv) as f:
            rows = list(csv.reader(f))
        header, body = rows[0], rows[1:]
        assert header == ["time", *names], "column mismatch between the CLI and the FMU"
        assert len(body) == len(res), f"{len(body)} CLI rows vs {len(res)} fmpy rows"
        worst = 0.0
        for r, row in zip(body, res):
            for a, b in zip(r, [row["time"], *(row[n] for n in names)]):
                a, b = float(a), float(b)
                scale = max(abs(a), abs(b))
                if scale > 0:
                    worst = max(worst, abs(a - b) / scale)
        print(f"fmpy vs CLI: largest relative difference {worst:.3e} over {len(res)} rows")
        if worst > 1e-12:
            sys.exit("fmpy and the CLI disagree beyond 1e-12")


if __name__ == "__main__":
    main(*sys.argv[1:])
