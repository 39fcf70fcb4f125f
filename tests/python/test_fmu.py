"""MaglevBridge.fmu in fmpy: validation, the default experiment, a ground input, two instances."""

import shutil
import subprocess

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

from maglev_tools.records import Record, fmpy_input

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
    # The train crossed: its gap moved and a peak acceleration was recorded.
    assert result["train.maxAcceleration"][-1] > 0.1
    assert np.ptp(result["vehicle[1].gap"]) > 0.005
    assert np.all(np.isfinite(result["vehicle[1].gap"]))


def test_a_ground_displacement_input_shakes_the_crossing(fmu, record):
    outputs = ["train.maxAcceleration", "bridge.maxMidspanAcceleration", "train.minGap"]
    still = simulate_fmu(fmu, input=fmpy_input(Record(record.title, record.dt, 0 * record.values)),
                         output=outputs, step_size=STEP, output_interval=STEP)
    shaken = simulate_fmu(fmu, input=fmpy_input(record), output=outputs, step_size=STEP, output_interval=STEP)
    calm, quake = still["train.maxAcceleration"][-1], shaken["train.maxAcceleration"][-1]
    print(f"a_v,max without / with TAP017 EW: {calm:.3f} / {quake:.3f} m/s^2")
    assert quake > 1.5 * calm
    assert quake > 0.05 * 9.81  # the paper: seismic inputs push the vehicles past 0.05 g
    assert shaken["bridge.maxMidspanAcceleration"][-1] > still["bridge.maxMidspanAcceleration"][-1]


def _run(slave, vrs, ground, steps):
    rows = []
    for i in range(steps):
        t = i * STEP
        slave.setReal([vrs["ground.displacementLeft"]], [ground(t)])
        slave.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
        rows.append(slave.getReal([vrs["vehicle[3].acceleration"], vrs["bridge.acceleration[10]"]]))
    return np.array(rows)


def _slave(fmu, md, unzipped, name, speed):
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=name)
    slave.instantiate()
    slave.setReal([vrs["train.speed"], vrs["train.entryTime"]], [speed, 0.2])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave, vrs


def test_two_instances_in_one_process_equal_one(fmu):
    md = read_model_description(fmu)
    unzipped = extract(fmu)
    try:
        def ground(t):
            return 0.05 * np.sin(2 * np.pi * 0.8 * t)

        alone, vrs = _slave(fmu, md, unzipped, "alone", 60.0)
        solo = _run(alone, vrs, ground, 600)
        alone.terminate()
        alone.freeInstance()
        first, _ = _slave(fmu, md, unzipped, "first", 60.0)
        second, _ = _slave(fmu, md, unzipped, "second", 70.0)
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
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
