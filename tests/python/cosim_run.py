"""Runs the FMU in libcosim (libcosimpy) and writes every output after every step as JSON.
A separate process, because libcosimpy crashes the interpreter if instantiation fails.
Usage: cosim_run.py FMU STEP_SECONDS STEPS OUT_JSON"""

import json
import sys

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave


def main():
    fmu, step, steps, out = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=int(round(step * 1e9)))
    slave = CosimLocalSlave(fmu_path=fmu, instance_name="arm")
    index = execution.add_local_slave(local_slave=slave)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    variables = execution.slave_variables(slave_index=index)
    names = {v.name.decode() if isinstance(v.name, bytes) else v.name: v for v in variables}
    rows = []
    for _ in range(steps):
        assert execution.step(), "cosim_execution_step failed"
        rows.append(
            {
                "time": execution.status().current_time * 1e-9,
                "hub_angle": observer.last_real_values(index, [names["hub_angle"].reference])[0],
                "tip_deflection": observer.last_real_values(index, [names["tip_deflection"].reference])[0],
                "root_moment": observer.last_real_values(index, [names["root_moment"].reference])[0],
                "mechanical_energy": observer.last_real_values(index, [names["mechanical_energy"].reference])[0],
                "stick_slip_transitions": observer.last_integer_values(
                    index, [names["stick_slip_transitions"].reference]
                )[0],
            }
        )
    with open(out, "w") as f:
        json.dump(rows, f)


if __name__ == "__main__":
    main()
