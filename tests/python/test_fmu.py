"""MaglevBridge.fmu in fmpy: validation, the default experiment, a ground input, two instances."""

import os
import shutil
import subprocess

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

from maglev_tools.records import Record, fmpy_input
from maglev_tools.studies import RECORD_ENTRY_TIME

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
STEP = 0.005


def test_fmpy_validate_reports_nothing(fmu):
    out = subprocess.run(["fmpy", "validate", fmu], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "No problems found" in out.stdout


def test_fmutool_check_reports_nothing(fmu):
    out = subprocess.run(["fmutool", "-input", fmu, "-check"], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr


def test_default_experiment_runs_and_reports_the_tables(fmu):
    md = read_model_description(fmu)
    result = simulate_fmu(fmu, output=["train.maxAcceleration", "vehicle[1].gap", "bridge.frequency[1]",
                                       "bridge.frequency[2]", "train.resonantSpeed[1]", "solver.iterations"])
    assert abs(result["time"][-1] - float(md.defaultExperiment.stopTime)) < 1e-9
    assert abs(result["bridge.frequency[1]"][-1] / 2.42 - 1) < 0.005
    assert abs(result["bridge.frequency[2]"][-1] / 2.72 - 1) < 0.005
    assert abs(result["train.resonantSpeed[1]"][-1] * 3.6 / 218 - 1) < 0.01
    # The train crossed within a short default run (issue 12: a 10 s run must show it): its
    # gap moved and a peak acceleration was recorded.
    assert float(md.defaultExperiment.stopTime) <= 10.0
    assert result["train.maxAcceleration"][-1] > 0.1
    assert np.ptp(result["vehicle[1].gap"]) > 0.005
    assert np.all(np.isfinite(result["vehicle[1].gap"]))


def test_a_ground_displacement_input_shakes_the_crossing(fmu, record):
    outputs = ["train.maxAcceleration", "bridge.maxMidspanAcceleration", "train.minGap"]
    # The train enters when the record's ground velocity peaks (the studies' entry time).
    entry = {"train.entryTime": RECORD_ENTRY_TIME}
    run = dict(output=outputs, step_size=STEP, output_interval=STEP, start_values=entry, stop_time=RECORD_ENTRY_TIME + 4)
    still = simulate_fmu(fmu, input=fmpy_input(Record(record.title, record.dt, 0 * record.values)), **run)
    shaken = simulate_fmu(fmu, input=fmpy_input(record), **run)
    calm, quake = still["train.maxAcceleration"][-1], shaken["train.maxAcceleration"][-1]
    print(f"a_v,max without / with TAP017 EW: {calm:.3f} / {quake:.3f} m/s^2")
    assert quake > 1.5 * calm
    assert quake > 0.05 * 9.81  # the paper: seismic inputs push the vehicles past 0.05 g
    assert shaken["bridge.maxMidspanAcceleration"][-1] > still["bridge.maxMidspanAcceleration"][-1]


@pytest.fixture
def unpacked(fmu):
    """The FMU's model description and an extracted copy of it, removed afterwards."""
    unzipped = extract(fmu)
    yield read_model_description(fmu), unzipped
    shutil.rmtree(unzipped, ignore_errors=True)


def _run(slave, vrs, ground, steps):
    rows = []
    for i in range(steps):
        t = i * STEP
        slave.setReal([vrs["ground.displacementLeft"]], [ground(t)])
        slave.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
        rows.append(slave.getReal([vrs["vehicle[3].acceleration"], vrs["bridge.acceleration[10]"]]))
    return np.array(rows)


def _slave(md, unzipped, name, speed):
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=name)
    slave.instantiate()
    # Entry between internal steps: runs on different communication grids then see the first
    # mass enter at the same internal step (an entry exactly on a step boundary is decided by
    # rounding, and entering a deflected span changes the gap rate by v du/dx at once).
    slave.setReal([vrs["train.speed"], vrs["train.entryTime"]], [speed, 0.2023])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave, vrs


def test_two_instances_in_one_process_equal_one(unpacked):
    md, unzipped = unpacked
    def ground(t):
        return 0.05 * np.sin(2 * np.pi * 0.8 * t)

    alone, vrs = _slave(md, unzipped, "alone", 60.0)
    solo = _run(alone, vrs, ground, 600)
    alone.terminate()
    alone.freeInstance()
    first, _ = _slave(md, unzipped, "first", 60.0)
    second, _ = _slave(md, unzipped, "second", 70.0)
    rows_first, rows_second = [], []
    for i in range(600):
        t = i * STEP
        for slave, rows, g in ((first, rows_first, ground(t)), (second, rows_second, -ground(t))):
            slave.setReal([vrs["ground.displacementLeft"]], [g])
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            rows.append(slave.getReal([vrs["vehicle[3].acceleration"], vrs["bridge.acceleration[10]"]]))
    assert np.array_equal(np.array(rows_first), solo)
    assert not np.array_equal(np.array(rows_second), solo)
    for slave in (first, second):
        slave.terminate()
        slave.freeInstance()


def test_input_derivatives_interpolate_within_a_step(unpacked):
    """canInterpolateInputs: a value and a first derivative per 0.02 s step reproduce the run
    fed the same ramp at every 0.005 s internal step."""
    md, unzipped = unpacked
    rate = 0.02  # m/s: a tower separating steadily (wave passage makes the right one lag)
    coarse, vrs = _slave(md, unzipped, "coarse", 60.0)
    fine, _ = _slave(md, unzipped, "fine", 60.0)
    plain, _ = _slave(md, unzipped, "plain", 60.0)
    left = vrs["ground.displacementLeft"]
    out = [vrs["vehicle[1].acceleration"], vrs["bridge.acceleration[10]"], vrs["bridge.cableTensionIncrement"]]
    for i in range(100):
        t = i * 0.02
        coarse.setReal([left], [rate * t])
        coarse.setRealInputDerivatives([left], [1], [rate])
        coarse.doStep(currentCommunicationPoint=t, communicationStepSize=0.02)
        plain.setReal([left], [rate * t])
        plain.doStep(currentCommunicationPoint=t, communicationStepSize=0.02)
        for j in range(4):
            tf = t + j * 0.005
            fine.setReal([left], [rate * tf])
            fine.setRealInputDerivatives([left], [1], [rate])
            fine.doStep(currentCommunicationPoint=tf, communicationStepSize=0.005)
    a, b, c = (np.array(s.getReal(out)) for s in (coarse, fine, plain))
    assert np.allclose(a, b, rtol=1e-9, atol=1e-12), (a, b)
    assert not np.allclose(a, c, rtol=1e-6), "the derivative had no effect"
    for s in (coarse, fine, plain):
        s.terminate()
        s.freeInstance()


def test_a_closed_gap_discards_the_step_and_keeps_the_last_good_state(unpacked):
    import ctypes

    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import fmi2Discard, fmi2LastSuccessfulTime

    md, unzipped = unpacked
    slave, vrs = _slave(md, unzipped, "jolt", 60.0)
    left = vrs["ground.displacementLeft"]
    slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.5)
    # A violent tower separation (40 m/s) slams the deck into the magnets.
    slave.setRealInputDerivatives([left], [1], [40.0])
    with pytest.raises(FMICallException) as failure:
        slave.doStep(currentCommunicationPoint=0.5, communicationStepSize=1.0)
    assert failure.value.status == fmi2Discard
    reached = ctypes.c_double()
    slave.fmi2GetRealStatus(slave.component, fmi2LastSuccessfulTime, ctypes.byref(reached))
    assert 0.5 <= reached.value < 1.5
    gaps = slave.getReal([vrs[f"vehicle[{k}].gap"] for k in range(1, 9)])
    assert all(np.isfinite(gaps)) and min(gaps) > 0
    slave.terminate()
    slave.freeInstance()


def test_more_masses_than_slots_is_refused_at_initialization(unpacked):
    from fmpy.fmi1 import FMICallException

    md, unzipped = unpacked
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="too_long")
    slave.instantiate()
    slave.setInteger([vrs["train.cars"]], [8])  # 8 cars x 2 masses > 8 slots
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    with pytest.raises(FMICallException):
        slave.exitInitializationMode()
    slave.freeInstance()
    # Eight one-mass cars fit the eight slots.
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="single")
    slave.instantiate()
    slave.setInteger([vrs["train.cars"], vrs["train.massesPerCar"]], [8, 1])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    slave.terminate()
    slave.freeInstance()


def test_a_sixteen_slot_build_carries_eight_cars(fmu):
    """`fmu_build --slots 16` (scripts/test.sh builds it) for a train of 8 cars x 2 masses."""
    long_fmu = os.path.join(ROOT, "target", "fmu", "MaglevBridge-16.fmu")  # a build, not in the package
    assert os.path.exists(long_fmu), f"{long_fmu} is missing: run `cargo run --release -p fmu_build -- --slots 16`"
    out = subprocess.run(["fmpy", "validate", long_fmu], capture_output=True, text=True)
    assert out.returncode == 0 and "No problems found" in out.stdout, out.stdout + out.stderr
    md = read_model_description(long_fmu)
    names = {v.name for v in md.modelVariables}
    assert "vehicle[16].gap" in names and "vehicle[17].gap" not in names
    assert md.guid != read_model_description(fmu).guid
    # The paper's 4-car train gives the same outputs in both builds (the extra slots stay idle).
    outputs = ["train.maxAcceleration", "train.minGap", "bridge.maxMidspanAcceleration"]
    short = simulate_fmu(fmu, output=outputs, stop_time=6.0, start_values={"train.entryTime": 0.5})
    same = simulate_fmu(long_fmu, output=outputs, stop_time=6.0, start_values={"train.entryTime": 0.5})
    for name in outputs:
        assert same[name][-1] == short[name][-1], name
    # Eight cars: 16 masses cross, every gap stays open, the last mass leaves after the first.
    gaps = [f"vehicle[{k}].gap" for k in range(1, 17)]
    result = simulate_fmu(long_fmu, output=gaps + ["vehicle[16].position", "train.maxAcceleration"], stop_time=6.0,
                          start_values={"train.cars": 8, "train.entryTime": 0.5})
    assert result["vehicle[16].position"][-1] > 0  # the 16th mass is on the bridge by 6 s
    for name in gaps:
        assert np.all(np.isfinite(result[name])) and result[name].min() > 0, name
    assert np.ptp(result["vehicle[16].gap"]) > 1e-4 and result["train.maxAcceleration"][-1] > 0.05
