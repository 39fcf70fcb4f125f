"""GroundMotion.fmu: the records it plays back (horizontal and vertical, FMI 2.0 and 3.0), and
GroundMotion -> MaglevBridge equal to the direct run."""

import os
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from maglev_tools import fmu_path
from maglev_tools.records import displacement, fmpy_input, read_at2  # noqa: F401

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
STEP = 0.005
BUILDS = {"fmi2": os.path.join(ROOT, "target", "fmu", "GroundMotion.fmu"),
          "fmi3": os.path.join(ROOT, "target", "fmu", "fmi3", "GroundMotion.fmu")}
VERTICAL = ["ground.verticalDisplacementLeft", "ground.verticalDisplacementRight"]
# record.number of El Centro 1940's vertical component and of its 180 one (data/PROVENANCE.md).
EL_CENTRO_UP, EL_CENTRO_180 = 5, 4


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


class _Player:
    """A GroundMotion instance of either FMI version, stepped by hand: values and slopes by name."""

    def __init__(self, build, start_values):
        path = BUILDS[build]
        assert os.path.exists(path), f"{path} is missing: run `cargo run --release -p fmu_build`"
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.unzipped = extract(path)
        self.fmi3 = build == "fmi3"
        common = dict(unzipDirectory=self.unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=build)
        if self.fmi3:
            self.slave = FMU3Slave(guid=md.instantiationToken, **common)
        else:
            self.slave = FMU2Slave(guid=md.guid, **common)
        self.slave.instantiate()
        for name, value in start_values.items():
            if isinstance(value, int):
                (self.slave.setInt32 if self.fmi3 else self.slave.setInteger)([self.vr[name]], [value])
            else:
                (self.slave.setFloat64 if self.fmi3 else self.slave.setReal)([self.vr[name]], [value])
        if self.fmi3:
            self.slave.enterInitializationMode(startTime=0.0)
        else:
            self.slave.setupExperiment(startTime=0.0)
            self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def values(self, names):
        get = self.slave.getFloat64 if self.fmi3 else self.slave.getReal
        return get([self.vr[n] for n in names])

    def slopes(self, names):
        get = self.slave.getOutputDerivatives if self.fmi3 else self.slave.getRealOutputDerivatives
        return get([self.vr[n] for n in names], [1] * len(names))

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)


@pytest.mark.parametrize("build", BUILDS)
def test_without_a_vertical_record_the_vertical_outputs_are_zero(build):
    result = simulate_fmu(BUILDS[build], start_time=40.0, stop_time=45.0, step_size=STEP,
                          output=["ground.displacementLeft"] + VERTICAL)
    assert np.ptp(result["ground.displacementLeft"]) > 0.01  # the horizontal record plays
    for name in VERTICAL:
        assert np.all(result[name] == 0.0), name


@pytest.mark.parametrize("build", BUILDS)
def test_the_vertical_record_plays_scaled_shifted_and_lagged(build):
    """Against the Python reader's own integration of the UP file (an independent implementation)."""
    scale, shift, span, wave_speed = -2.0, 0.5, 160.0, 500.0
    lag = span / wave_speed
    player = _Player(build, {"record.verticalNumber": EL_CENTRO_UP, "record.verticalScale": scale,
                             "record.timeShift": shift, "bridge.span": span, "ground.waveSpeed": wave_speed})
    up = displacement(read_at2(os.path.join(ROOT, "data", "RSN6_IMPVALL.I_I-ELC-UP.AT2")))
    try:
        t, rows = 0.0, []
        for _ in range(int(round(20.0 / STEP))):
            player.slave.doStep(t, STEP)
            t += STEP
            rows.append([t] + list(player.values(VERTICAL)) + list(player.slopes(VERTICAL)))
        rows = np.array(rows)
        times = rows[:, 0]
        left = scale * np.interp(times - shift, up.time, up.values)
        right = scale * np.interp(times - shift - lag, up.time, up.values)
        peak = np.max(np.abs(left))
        assert peak > 0.05  # 2 x 2.67 cm
        assert np.max(np.abs(rows[:, 1] - left)) < 1e-12 * peak
        assert np.max(np.abs(rows[:, 2] - right)) < 1e-12 * peak
        # The slope of the segment that holds t: at the midpoints between samples (t - shift =
        # k dt + dt / 2), where no rounding of t can pick the neighbouring segment.
        position = (times - shift) / up.dt
        inside = (position > 0) & (position < len(up.values) - 1)
        middle = inside & (np.abs(position - np.floor(position) - 0.5) < 1e-6)
        i = np.floor(position[middle]).astype(int)
        slope = scale * (up.values[i + 1] - up.values[i]) / up.dt
        assert middle.sum() > 1000
        assert np.all(rows[position < 0, 3] == 0.0)  # the ground at rest before the record
        assert np.max(np.abs(rows[middle, 3] - slope)) < 1e-9 * np.max(np.abs(slope))
    finally:
        player.close()


def test_the_vertical_record_gives_the_same_bits_in_both_builds():
    start = {"record.number": EL_CENTRO_180, "record.verticalNumber": EL_CENTRO_UP,
             "record.verticalScale": 1.5, "ground.waveSpeed": 250.0}
    names = ["ground.displacementLeft", "ground.displacementRight"] + VERTICAL
    runs = [simulate_fmu(BUILDS[b], start_values=start, stop_time=12.0, step_size=STEP, output=names)
            for b in BUILDS]
    assert np.ptp(runs[0]["ground.verticalDisplacementRight"]) > 0.02
    for name in names:
        assert np.array_equal(runs[0][name].view(np.uint64), runs[1][name].view(np.uint64)), name
