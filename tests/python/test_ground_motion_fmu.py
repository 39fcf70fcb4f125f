"""GroundMotion.fmu: the record it plays back, and GroundMotion -> MaglevBridge equal to the direct run."""

import os
import shutil

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from maglev_tools import fmu_path
from maglev_tools.records import displacement, fmpy_input, read_at2  # noqa: F401

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
STEP = 0.005


def _instance(path, name, start_values=None, start=0.0):
    unzipped = extract(path)
    md = read_model_description(unzipped)
    vrs = {v.name: v for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=name)
    slave.instantiate()
    for key, value in (start_values or {}).items():
        v = vrs[key]
        if v.type == "Real":
            slave.setReal([v.valueReference], [value])
        elif v.type == "Boolean":
            slave.setBoolean([v.valueReference], [value])
        else:
            slave.setInteger([v.valueReference], [value])
    slave.setupExperiment(startTime=start)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave, {k: v.valueReference for k, v in vrs.items()}, unzipped


def test_ground_motion_plays_back_the_integrated_record_with_the_lag():
    fmu = fmu_path("GroundMotion", "2.0")
    slave, vr, unzipped = _instance(fmu, "ground")
    try:
        record = displacement(read_at2(os.path.join(ROOT, "data", "TAP017-E.AT2")))
        left, right = [], []
        times = np.arange(0, 2000) * STEP + 40.0
        t = 0.0
        slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=40.0)
        t = 40.0
        for i in range(2000):
            values = slave.getReal([vr["ground.displacementLeft"], vr["ground.displacementRight"]])
            left.append(values[0])
            right.append(values[1])
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            t += STEP
        expected = np.interp(times, record.time, record.values)
        lagged = np.interp(times - 0.08, record.time, record.values)
        assert np.max(np.abs(np.array(left) - expected)) < 1e-12 * max(1.0, np.max(np.abs(expected))) + 1e-14
        assert np.max(np.abs(np.array(right) - lagged)) < 1e-12
        # The derivative is the segment slope.
        rate = slave.getRealOutputDerivatives([vr["ground.displacementLeft"]], [1])[0]
        i = int(round((t - record.time[0]) / record.dt))
        assert abs(rate - (record.values[i + 1] - record.values[i]) / record.dt) < 1e-9
    finally:
        slave.terminate()
        slave.freeInstance()
        shutil.rmtree(unzipped, ignore_errors=True)


def test_ground_motion_driving_maglev_bridge_equals_the_direct_run():
    """A two-FMU master loop (outputs to inputs with their first derivatives) against the direct
    run that feeds the same record as MaglevBridge's input: equal to rounding, because both
    give MaglevBridge the same piecewise-linear tower motion."""
    ground_fmu = fmu_path("GroundMotion", "2.0")
    bridge_fmu = fmu_path("MaglevBridge", "2.0")
    start, stop = 38.0, 46.5
    params = {"ground.rightFromLag": False, "train.entryTime": 42.5}
    ground, gvr, gdir = _instance(ground_fmu, "ground", start=start)
    coupled, bvr, bdir = _instance(bridge_fmu, "coupled", params, start=start)
    direct, _, ddir = _instance(bridge_fmu, "direct", params, start=start)
    record = displacement(read_at2(os.path.join(ROOT, "data", "TAP017-E.AT2")))
    inputs = [bvr["ground.displacementLeft"], bvr["ground.displacementRight"]]
    outputs = [gvr["ground.displacementLeft"], gvr["ground.displacementRight"]]
    watch = [bvr["vehicle[8].acceleration"], bvr["train.maxAcceleration"], bvr["bridge.maxMidspanAcceleration"]]
    try:
        worst = 0.0
        t = start
        for _ in range(int(round((stop - start) / STEP))):
            # System: GroundMotion's outputs and their slopes become MaglevBridge's inputs.
            values = ground.getReal(outputs)
            rates = ground.getRealOutputDerivatives(outputs, [1, 1])
            coupled.setReal(inputs, values)
            coupled.setRealInputDerivatives(inputs, [1, 1], rates)
            # Direct: the same record, interpolated by the script.
            d = [np.interp(t, record.time, record.values), np.interp(t - 0.08, record.time, record.values)]
            d1 = [np.interp(t + STEP, record.time, record.values), np.interp(t + STEP - 0.08, record.time, record.values)]
            direct.setReal(inputs, d)
            direct.setRealInputDerivatives(inputs, [1, 1], [(b - a) / STEP for a, b in zip(d, d1)])
            for s in (ground, coupled, direct):
                s.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            t += STEP
            a, b = np.array(coupled.getReal(watch)), np.array(direct.getReal(watch))
            worst = max(worst, float(np.max(np.abs(a - b) / np.maximum(1e-3, np.abs(b)))))
        final = coupled.getReal(watch)
        print(f"system vs direct: worst relative difference {worst:.2e}; a_v,max {final[1]:.4f} m/s^2")
        assert final[1] > 0.3  # the shaking reached the train
        assert worst < 1e-6
    finally:
        for s in (ground, coupled, direct):
            s.terminate()
            s.freeInstance()
        for folder in (gdir, bdir, ddir):
            shutil.rmtree(folder, ignore_errors=True)
