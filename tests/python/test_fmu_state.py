"""Scripted FMU2Slave sessions: rollback with FMU states, serialization into another process,
wrong call order, rejected values."""

import json
import subprocess
import sys

import pytest
from fmpy.fmi1 import FMICallException

import fmu_run

HERE = __import__("pathlib").Path(__file__).resolve().parent
FMI2_DISCARD = 2
FMI2_ERROR = 3


def test_rollback_continues_bit_identically(make_slave, model_description):
    slave = make_slave()
    fmu_run.start(slave)
    fmu_run.run(slave, model_description, 0, 500)
    state = slave.getFMUstate()
    first = fmu_run.run(slave, model_description, 500, 1000)
    slave.setFMUstate(state)
    again = fmu_run.run(slave, model_description, 500, 1000)
    assert again == first  # exact equality of every float
    # and once more after a different detour
    slave.setFMUstate(state)
    slave.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.123)
    slave.setFMUstate(state)
    assert fmu_run.run(slave, model_description, 500, 1000) == first
    slave.freeFMUstate(state)


def test_serialized_state_continues_in_another_process(make_slave, model_description, fmu_path, tmp_path):
    slave = make_slave()
    fmu_run.start(slave)
    fmu_run.run(slave, model_description, 0, 700)
    state = slave.getFMUstate()
    blob = slave.serializeFMUstate(state)
    slave.freeFMUstate(state)
    here = fmu_run.run(slave, model_description, 700, 1200)
    state_file = tmp_path / "state.bin"
    state_file.write_bytes(blob)
    out = tmp_path / "rows.json"
    proc = subprocess.run(
        [sys.executable, str(HERE / "continue_from_state.py"), str(fmu_path), str(state_file), "700", "1200", str(out)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    there = json.loads(out.read_text())
    assert there == here


def test_corrupted_serialized_state_is_rejected(make_slave, model_description):
    slave = make_slave()
    fmu_run.start(slave)
    fmu_run.run(slave, model_description, 0, 10)
    state = slave.getFMUstate()
    blob = bytearray(slave.serializeFMUstate(state))
    before = fmu_run.outputs(slave, model_description)
    blob[len(blob) // 2] ^= 0x01
    with pytest.raises(FMICallException) as e:
        slave.deSerializeFMUstate(bytes(blob))
    assert e.value.status == FMI2_ERROR
    assert slave.log.contains("checksum")
    with pytest.raises(FMICallException):
        slave.deSerializeFMUstate(bytes(blob[:20]))
    assert fmu_run.outputs(slave, model_description) == before
    slave.freeFMUstate(state)


def test_wrong_call_order_returns_an_error(make_slave, vrs):
    slave = make_slave()
    with pytest.raises(FMICallException) as e:
        slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    assert e.value.status == FMI2_ERROR
    assert slave.log.contains("fmi2DoStep: Illegal call sequence")
    # fmi2Error puts the instance into the error state: only getters, FMU states, reset
    with pytest.raises(FMICallException):
        slave.setReal([vrs["L"]], [0.5])
    assert slave.log.contains("fmi2SetReal: Illegal call sequence: not allowed in state Error")
    assert slave.getReal([vrs["L"]]) == [0.7652]
    slave.reset()
    with pytest.raises(FMICallException):
        slave.exitInitializationMode()
    slave.reset()
    fmu_run.start(slave)
    state = slave.getFMUstate()
    with pytest.raises(FMICallException):
        slave.enterInitializationMode()
    slave.setFMUstate(state)  # recovers from the error state
    with pytest.raises(FMICallException):
        slave.setupExperiment(startTime=0.0)
    slave.setFMUstate(state)
    slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    slave.terminate()
    with pytest.raises(FMICallException):
        slave.doStep(currentCommunicationPoint=1e-3, communicationStepSize=1e-3)
    slave.freeFMUstate(state)


def test_bad_values_are_rejected(make_slave, vrs):
    slave = make_slave()
    # values outside their range: fmi2Discard, nothing set, the instance stays usable
    for bad in (float("nan"), -1.0, float("inf")):
        with pytest.raises(FMICallException) as e:
            slave.setReal([vrs["L"]], [bad])
        assert e.value.status == FMI2_DISCARD
    assert slave.log.contains("parameter L")
    with pytest.raises(FMICallException) as e:
        slave.setInteger([vrs["elements"]], [0])
    assert e.value.status == FMI2_DISCARD
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    assert slave.getReal([vrs["L"]]) == [0.7652]
    init = slave.getFMUstate()
    # an invalid combination fails at fmi2ExitInitializationMode: fmi2Error, the error state
    slave.setInteger([vrs["impact_modes"]], [31])
    with pytest.raises(FMICallException) as e:
        slave.exitInitializationMode()
    assert e.value.status == FMI2_ERROR
    assert slave.log.contains("impact_modes")
    slave.setFMUstate(init)  # back to initialization mode
    slave.freeFMUstate(init)
    slave.setInteger([vrs["impact_modes"]], [3])
    slave.exitInitializationMode()
    stepping = slave.getFMUstate()
    with pytest.raises(FMICallException) as e:
        slave.setReal([vrs["E"]], [7e10])  # fixed after initialization
    assert e.value.status == FMI2_ERROR
    slave.setFMUstate(stepping)
    slave.setReal([vrs["static_friction_pos"]], [0.05])  # tunable
    assert slave.getReal([vrs["static_friction_pos"]]) == [0.05]
    with pytest.raises(FMICallException):
        slave.doStep(currentCommunicationPoint=0.3, communicationStepSize=1e-3)
    assert slave.log.contains("does not match the FMU time")
    slave.freeFMUstate(stepping)


def test_start_time_offsets_the_fmu_time(make_slave, model_description, vrs):
    a = make_slave("a")
    a.setupExperiment(startTime=10.0)
    a.enterInitializationMode()
    a.exitInitializationMode()
    b = make_slave("b")
    fmu_run.start(b)
    for k in range(100):
        a.doStep(currentCommunicationPoint=10.0 + k * 1e-3, communicationStepSize=1e-3)
        b.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    assert fmu_run.outputs(a, model_description) == fmu_run.outputs(b, model_description)
    assert abs(a.getRealStatus(2) - 10.1) < 1e-9  # fmi2LastSuccessfulTime
