"""Issue 14 through fmpy: held and linear inputs on the pulse case, the automatic internal step
and the reported quantities of the default crossing."""
import math
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

STEP = 0.005


@pytest.fixture
def unpacked(fmu):
    unzipped = extract(fmu)
    yield read_model_description(fmu), unzipped
    shutil.rmtree(unzipped, ignore_errors=True)


def _slave(md, unzipped, name, extrapolate=False):
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=name)
    slave.instantiate()
    slave.setReal([vrs["train.entryTime"]], [0.0])
    slave.setBoolean([vrs["ground.extrapolateHeldInputs"]], [extrapolate])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave, vrs


def pulse(t):
    """0.1 m raised-cosine pulse of 1 s from 0.5 s: displacement and rate."""
    if not 0.5 <= t <= 1.5:
        return 0.0, 0.0
    phase = 2 * math.pi * (t - 0.5)
    return 0.05 * (1 - math.cos(phase)), 0.05 * 2 * math.pi * math.sin(phase)


def _pulse_run(md, unzipped, held, extrapolate=False):
    slave, vrs = _slave(md, unzipped, "held" if held else "linear", extrapolate)
    left = vrs["ground.displacementLeft"]
    end = slave.getReal([vrs["train.crossingEnd"]])[0] + 0.5
    for i in range(int(round(end / STEP))):
        value, rate = pulse(i * STEP)
        slave.setReal([left], [value])
        if not held:
            slave.setRealInputDerivatives([left], [1], [rate])
        slave.doStep(currentCommunicationPoint=i * STEP, communicationStepSize=STEP)
    a, low, high = slave.getReal([vrs["train.maxAcceleration"], vrs["train.minGap"], vrs["train.maxGap"]])
    slave.terminate()
    slave.freeInstance()
    return a, high - low


def test_held_and_linear_inputs_agree_on_the_pulse_case(unpacked):
    md, unzipped = unpacked
    a_held, range_held = _pulse_run(md, unzipped, held=True)
    a_linear, range_linear = _pulse_run(md, unzipped, held=False)
    print(f"a_v,max held {a_held:.5f} linear {a_linear:.5f}; gap range held {range_held:.6f} linear {range_linear:.6f}")
    assert a_held / a_linear - 1 == pytest.approx(0, abs=0.005)
    # Issue 14 asks for 0.2 mm: 0.19 mm measured (0.29 mm while a held input's new value entered
    # each internal step as a ramp, half a step late).
    assert abs(range_held - range_linear) < 0.2e-3


def test_held_inputs_with_the_first_order_hold_agree_with_linear_ones_on_the_pulse_case(unpacked):
    # ground.extrapolateHeldInputs continues a held input at the rate of its last two values:
    # no half-step delay, no staircase, so issue 14's 0.5 % and 0.2 mm hold.
    md, unzipped = unpacked
    a_held, range_held = _pulse_run(md, unzipped, held=True, extrapolate=True)
    a_linear, range_linear = _pulse_run(md, unzipped, held=False, extrapolate=True)
    a_plain, _ = _pulse_run(md, unzipped, held=True)
    print(f"first-order hold: a_v,max {a_held:.5f} linear {a_linear:.5f}; "
          f"gap range {range_held:.6f} linear {range_linear:.6f}")
    assert a_held != a_plain
    assert a_held / a_linear - 1 == pytest.approx(0, abs=0.005)
    assert abs(range_held - range_linear) < 0.2e-3


def test_the_default_crossing_reports_the_automatic_step_and_the_new_quantities(unpacked):
    md, unzipped = unpacked
    slave, vrs = _slave(md, unzipped, "default")
    assert slave.getReal([vrs["solver.timeStep"]])[0] == 0.0
    assert slave.getReal([vrs["solver.internalStep"]])[0] == pytest.approx(0.0025)
    assert slave.getReal([vrs["bridge.deckBand"]])[0] == pytest.approx(30.0)
    end = slave.getReal([vrs["train.crossingEnd"]])[0]
    for i in range(int(math.ceil(end / STEP))):
        slave.doStep(currentCommunicationPoint=i * STEP, communicationStepSize=STEP)
    names = ["bridge.maxDeckAcceleration", "train.maxComfortRms", "vehicle[1].maxComfortRms",
             "vehicle[1].comfortRms"] + [f"bridge.maxDeckAcceleration[{j}]" for j in range(1, 20)] \
        + [f"bridge.maxAcceleration[{j}]" for j in range(1, 20)]
    v = dict(zip(names, slave.getReal([vrs[n] for n in names])))
    slave.terminate()
    slave.freeInstance()
    stations = [v[f"bridge.maxDeckAcceleration[{j}]"] for j in range(1, 20)]
    raw = [v[f"bridge.maxAcceleration[{j}]"] for j in range(1, 20)]
    assert v["bridge.maxDeckAcceleration"] == max(stations)
    assert all(s > 0 for s in stations) and max(stations) < max(raw)
    assert 0 < v["vehicle[1].maxComfortRms"] <= v["train.maxComfortRms"]
    assert np.isfinite(v["vehicle[1].comfortRms"])
