"""ecos (ecospy), a third co-simulation master, on the paper's case: in process and out of
process (its `proxyfmu` helper), against fmpy, libcosim and the CLI, and a reset (fmi2Reset)
followed by a second initialization that repeats the run. ecospy 0.7.2 exposes no FMU-state
save/restore of its own (its reset calls fmi2Reset, as a debugger shows);
fmi2GetFMUstate/SetFMUstate through a master are tested with fmpy in test_fmu_state.py.

Tolerances: ecos and fmpy load the same binary and make the same calls (1 ms steps from
t = 0), so their outputs are compared bit for bit; only ecos's time differs, because it adds
the step up (4000 additions of 1e-3 drift by about 3e-13 s). The CLI is compared through its
CSV text and libcosim through its own run, both at 1e-12 relative, as in test_fmu_simulate.py.
"""

import json
import subprocess
import sys

import numpy as np
from fmpy import simulate_fmu

from test_fmu_simulate import assert_close, read_cli_csv

HERE = __import__("pathlib").Path(__file__).resolve().parent
STEPS = 4000


def ecos_run(fmu_path, tmp_path, *flags, steps=STEPS, rerun=1000):
    out = tmp_path / f"ecos{'-'.join(flags)}.json"
    proc = subprocess.run(
        [sys.executable, str(HERE / "ecos_run.py"), str(fmu_path), "1e-3", str(steps), str(rerun), str(out), *flags],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=tmp_path,  # ecos's proxyfmu writes logs/ into the working directory
    )
    assert proc.returncode == 0, f"ecospy run failed (rc {proc.returncode}):\n{proc.stderr[-3000:]}"
    return json.loads(out.read_text())


def test_ecos_fmpy_libcosim_and_the_cli_agree_on_the_paper_case(fmu_path, cli_path, output_names, tmp_path):
    ecos = ecos_run(fmu_path, tmp_path)["rows"]
    assert len(ecos) == STEPS
    fmpy = simulate_fmu(str(fmu_path), stop_time=4.0, step_size=1e-3, output_interval=1e-3, output=output_names)
    assert len(fmpy) == STEPS + 1
    assert_close([r["time"] for r in ecos], fmpy["time"][1:], 1e-12, "ecos time")
    for name in output_names:
        got = np.array([r[name] for r in ecos])
        want = fmpy[name][1:].astype(float)
        assert np.array_equal(got, want), f"ecos {name} differs from fmpy's (first at row {np.argmax(got != want)})"

    csv_path = tmp_path / "cli.csv"
    subprocess.run(
        [str(cli_path), "simulate", "--v0", "-1.95", "--stop-time", "4", "--output-interval", "1e-3", "--out", str(csv_path)],
        check=True,
    )
    _, cli = read_cli_csv(csv_path)
    for name in output_names:
        assert_close([r[name] for r in ecos], cli[name][1:], 1e-12, f"ecos vs CLI {name}")

    cosim_json = tmp_path / "cosim.json"
    proc = subprocess.run(
        [sys.executable, str(HERE / "cosim_run.py"), str(fmu_path), "1e-3", str(STEPS), str(cosim_json)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, f"libcosimpy run failed (rc {proc.returncode}):\n{proc.stderr[-3000:]}"
    cosim = json.loads(cosim_json.read_text())
    for name in [k for k in cosim[0] if k != "time"]:
        assert_close([r[name] for r in ecos], [r[name] for r in cosim], 1e-12, f"ecos vs libcosim {name}")
    # the paper case: the impact makes the hub slip
    assert ecos[-1]["stick_slip_transitions"] >= 1


def test_ecos_reset_repeats_the_run_and_out_of_process_equals_in_process(fmu_path, tmp_path):
    inproc = ecos_run(fmu_path, tmp_path)
    assert inproc["rerun"] == inproc["rows"][: len(inproc["rerun"])], "after fmi2Reset the run repeats bit for bit"
    # out of process, ecospy 0.7.2's reset does not reach the FMU (the rows after it keep the
    # end state), so only the first run is compared there
    proxy = ecos_run(fmu_path, tmp_path, "--proxy", rerun=0)
    assert proxy["rows"] == inproc["rows"], "the proxyfmu process gives the in-process results"


def ecos_csv(fmu, tmp_path, names, steps=100):
    out = tmp_path / f"ecos-{len(names)}.csv"
    proc = subprocess.run(
        [sys.executable, str(HERE / "ecos_csv_run.py"), str(fmu), "1e-3", str(steps), str(out), *names],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=tmp_path,
    )
    assert proc.returncode == 0, f"ecospy run failed (rc {proc.returncode}):\n{proc.stderr[-3000:]}"
    lines = out.read_text().splitlines()
    header = [h.strip() for h in lines[0].split(",")]
    # numbers as floats; the String beam_file as its text
    last = [x.strip() if h.endswith("[STR]") else float(x) for h, x in zip(header, lines[-1].split(","))]
    return dict(zip(header, last))


def test_ecos_with_the_fmi3_fmu_records_named_scalars_not_all_variables(cli_path, tmp_path):
    """docs/fmu.md, "Masters' own limits": ecos 0.7.2 recording every variable of the FMI 3.0
    FMU reads its arrays as scalars, gets fmi3Error and writes zeros (the instance is then in
    the error state: nothing advances); recording named scalar variables gives fmpy's values
    to the 6 digits of ecos's CSV. A newer ecospy that reads arrays would fail the first
    check: then the docs change."""
    fmu3 = tmp_path / "FlexibleArm-fmi3.fmu"
    subprocess.run([str(cli_path), "package", "--fmi", "3", "--out", str(fmu3)], check=True)
    everything = ecos_csv(fmu3, tmp_path, [])
    assert everything["arm::hub_angle[REAL]"] == 0.0 and everything["arm::L[REAL]"] == 0.0, everything
    assert everything["arm::beam_file[STR]"] == ""
    names = ["hub_angle", "tip_deflection", "root_moment"]
    scalars = ecos_csv(fmu3, tmp_path, names)
    fmpy = simulate_fmu(str(fmu3), stop_time=0.1, output_interval=1e-3, output=names)
    for name in names:
        # ecos writes 6 decimals: half a unit of the last one, and the parse's round-off
        got, want = scalars[f"arm::{name}[REAL]"], fmpy[name][-1]
        assert abs(got - want) <= 5e-7 + 1e-12, (name, got, want)
