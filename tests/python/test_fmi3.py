"""The FMI 3.0 FMUs (target/fmu/fmi3/) in fmpy: validation, the same interface as the FMI 2.0
build, and the same numbers bit for bit (same scenario, same output grid, inputs held)."""

import os
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from maglev_tools import fmu_path
from maglev_tools.records import fmpy_input

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
MODELS = ["MaglevBridge", "GroundMotion"]
STEP = 0.005


def fmi2_path(model):
    return fmu_path(model, "2.0")


def fmi3_path(model):
    path = fmu_path(model, "3.0", must_exist=False)
    assert os.path.exists(path), f"{path} is missing: run `cargo run --release -p fmu_build`"
    return path


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validate_reports_nothing(model):
    out = subprocess.run(["fmpy", "validate", fmi3_path(model)], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "No problems found" in out.stdout


@pytest.mark.parametrize("model", MODELS)
def test_fmutool_check_reports_nothing(model):
    out = subprocess.run(["fmutool", "-input", fmi3_path(model), "-check"], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "No semantic error against the FMI-3 standard" in out.stdout + out.stderr


@pytest.mark.parametrize("model", MODELS)
def test_the_interface_is_the_fmi2_one_plus_time(model):
    two, three = read_model_description(fmi2_path(model)), read_model_description(fmi3_path(model))
    assert three.fmiVersion == "3.0" and two.fmiVersion == "2.0"
    assert three.instantiationToken != two.guid
    by_name = {v.name: v for v in three.modelVariables}
    assert by_name["time"].causality == "independent"
    assert len(three.modelVariables) == len(two.modelVariables) + 1
    types = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
    for v in two.modelVariables:
        w = by_name[v.name]
        assert (w.valueReference, w.causality, w.variability, w.unit) == (
            v.valueReference, v.causality, v.variability, v.unit), v.name
        assert w.type == types[v.type], v.name
        assert (w.start, w.min, w.max) == (v.start, v.min, v.max), v.name
    assert three.coSimulation.canGetAndSetFMUstate and three.coSimulation.canSerializeFMUstate
    assert three.coSimulation.canHandleVariableCommunicationStepSize


def outputs_of(path):
    return [v.name for v in read_model_description(path).modelVariables if v.causality == "output"]


def assert_bit_identical(two, three, names):
    assert np.array_equal(two["time"], three["time"])
    for name in names:
        a, b = np.ascontiguousarray(two[name]), np.ascontiguousarray(three[name])
        assert a.dtype == b.dtype, name
        assert np.array_equal(a.view(np.uint8), b.view(np.uint8)), f"{name} differs"


def test_maglev_bridge_gives_the_fmi2_numbers_bit_for_bit(record):
    names = outputs_of(fmi2_path("MaglevBridge"))
    # The default crossing (0 to 3.4 s) shaken by the record from its start: every output moves.
    # fmpy sets no input derivatives: the inputs are held, or continued at the rate of their last
    # two values with ground.extrapolateHeldInputs (the same in both builds).
    runs = {}
    for hold in (False, True):
        run = dict(output=names, step_size=STEP, output_interval=STEP, input=fmpy_input(record),
                   start_values={"train.entryTime": 0.5, "ground.waveSpeed": 500.0,
                                 "ground.extrapolateHeldInputs": hold})
        two = simulate_fmu(fmi2_path("MaglevBridge"), **run)
        three = simulate_fmu(fmi3_path("MaglevBridge"), **run)
        assert len(two) > 600
        assert np.ptp(two["vehicle[1].gap"]) > 0.005 and two["bridge.maxMidspanAcceleration"][-1] > 0
        assert_bit_identical(two, three, names)
        runs[hold] = two
    assert not np.array_equal(runs[False]["vehicle[1].gap"], runs[True]["vehicle[1].gap"])


def test_ground_motion_gives_the_fmi2_numbers_bit_for_bit():
    names = outputs_of(fmi2_path("GroundMotion"))
    run = dict(output=names, step_size=STEP, output_interval=STEP, start_time=40.0, stop_time=44.0)
    two = simulate_fmu(fmi2_path("GroundMotion"), **run)
    three = simulate_fmu(fmi3_path("GroundMotion"), **run)
    assert np.ptp(two["ground.displacementLeft"]) > 0
    assert_bit_identical(two, three, names)


def test_a_state_serialized_by_fmpy_restores_the_same_run():
    from fmpy import extract
    from fmpy.fmi3 import FMU3Slave

    path = fmi3_path("MaglevBridge")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(path)
    slave = FMU3Slave(guid=md.instantiationToken, unzipDirectory=unzipped,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="state")
    try:
        slave.instantiate()
        slave.enterInitializationMode(startTime=0.0)
        slave.exitInitializationMode()
        t = 0.0
        for _ in range(200):
            slave.doStep(t, STEP)
            t += STEP
        state = slave.serializeFMUState(slave.getFMUState())
        gaps = []
        for _ in range(2):
            slave.setFMUState(slave.deserializeFMUState(state))
            assert slave.getFloat64([vr["time"]])[0] == t
            for i in range(100):
                slave.doStep(t + i * STEP, STEP)
            gaps.append(slave.getFloat64([vr["vehicle[1].gap"], vr["time"]]))
        assert gaps[0] == gaps[1]
        assert gaps[0][1] == pytest.approx(t + 100 * STEP)
    finally:
        slave.terminate()
        slave.freeInstance()
