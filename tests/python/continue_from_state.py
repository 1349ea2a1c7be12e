"""Subprocess half of the serialization test: loads the FMU in a fresh process, restores a
serialized FMU state and continues the scripted run. Usage:
continue_from_state.py FMU STATE_FILE K0 K1 OUT_JSON"""

import json
import sys
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

import fmu_run


def main():
    fmu, state_file, k0, k1, out = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
    md = read_model_description(fmu)
    with tempfile.TemporaryDirectory() as tmp:
        slave = FMU2Slave(
            guid=md.guid,
            unzipDirectory=extract(fmu, unzipdir=tmp),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="restored",
        )
        slave.instantiate()
        with open(state_file, "rb") as f:
            state = slave.deSerializeFMUstate(f.read())
        slave.setFMUstate(state)
        slave.freeFMUstate(state)
        rows = fmu_run.run(slave, md, k0, k1)
        slave.terminate()
        slave.freeInstance()
    with open(out, "w") as f:
        json.dump(rows, f)


if __name__ == "__main__":
    main()
