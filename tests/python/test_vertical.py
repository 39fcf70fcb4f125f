"""Vertical support motion through the FMU (issue 25, docs/INTERPRETATION.md "Vertical support
motion"), as a user meets it through fmpy: zero vertical inputs change nothing, a slow rise of
both towers lifts the deck and leaves the crossing as it was, one tower's rise tilts the deck
about the other, and a uniform harmonic ground acceleration drives the sine modes as the closed
form of a single-degree oscillator says."""
import math
import os
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

STEP = 0.005
LEFT, RIGHT = "ground.verticalDisplacementLeft", "ground.verticalDisplacementRight"
MAXIMA = ["train.maxAcceleration", "train.minGap", "train.maxGap"]


def rise(t, start, duration, height):
    """A raised-cosine rise from 0 to `height` between `start` and `start + duration` (m)."""
    s = np.clip((np.asarray(t) - start) / duration, 0.0, 1.0)
    return 0.5 * height * (1.0 - np.cos(np.pi * s))


def vertical_input(times, left, right):
    """The structured input array of simulate_fmu for the two vertical inputs."""
    signal = np.zeros(len(times), dtype=[("time", float), (LEFT, float), (RIGHT, float)])
    signal["time"], signal[LEFT], signal[RIGHT] = times, left, right
    return signal


@pytest.fixture(scope="module")
def fmu3():
    from maglev_tools import fmu_path

    path = fmu_path("MaglevBridge", "3.0", must_exist=False)
    assert os.path.exists(path), f"{path} is missing: run `cargo run --release -p fmu_build`"
    return path


def test_vertical_inputs_at_zero_change_no_output(fmu):
    times = np.arange(0.0, 3.4 + STEP / 2, STEP)
    plain = simulate_fmu(fmu, stop_time=3.4, output_interval=STEP)
    zero = simulate_fmu(fmu, stop_time=3.4, output_interval=STEP, input=vertical_input(times, 0 * times, 0 * times))
    assert plain.dtype.names == zero.dtype.names and len(plain.dtype.names) > 100
    for name in plain.dtype.names:
        assert np.array_equal(plain[name], zero[name]), name


def test_a_slow_rise_of_both_towers_lifts_the_deck_and_leaves_the_crossing_as_it_was(fmu, fmu3):
    start = {"train.entryTime": 8.0}
    stop = 11.5
    times = np.arange(0.0, stop + STEP / 2, STEP)
    up = rise(times, 0.3, 4.0, 0.05)
    outputs = ["bridge.midspanDeflection"] + MAXIMA
    results = {}
    for version, path in (("2.0", fmu), ("3.0", fmu3)):
        reference = simulate_fmu(path, start_values=start, stop_time=stop, output_interval=STEP, output=outputs)
        raised = simulate_fmu(path, start_values=start, stop_time=stop, output_interval=STEP, output=outputs,
                              input=vertical_input(times, up, up))
        before = np.searchsorted(raised["time"], 7.9)
        moved = raised["bridge.midspanDeflection"][before] - reference["bridge.midspanDeflection"][before]
        print(f"FMI {version}: midspan moved {moved:.6f} m; a_v,max {raised['train.maxAcceleration'][-1]:.5f} "
              f"against {reference['train.maxAcceleration'][-1]:.5f}")
        assert moved == pytest.approx(0.05, abs=5e-4)
        assert raised["train.maxAcceleration"][-1] == pytest.approx(reference["train.maxAcceleration"][-1], rel=0.01)
        for name in ("train.minGap", "train.maxGap"):
            assert raised[name][-1] == pytest.approx(reference[name][-1], abs=5e-4)
        results[version] = raised
    # Held inputs on the same grid: FMI 2.0 and FMI 3.0 give the same bits.
    for name in outputs:
        assert np.array_equal(results["2.0"][name], results["3.0"][name]), name


def test_one_tower_raised_slowly_tilts_the_deck_about_the_other(fmu):
    stop = 9.0
    times = np.arange(0.0, stop + STEP / 2, STEP)
    start = {"bridge.cable": False, "ground.rightFromLag": False, "train.entryTime": 100.0}
    result = simulate_fmu(fmu, start_values=start, stop_time=stop, output_interval=STEP,
                          output=["bridge.midspanDeflection", "bridge.deflection[5]"],
                          input=vertical_input(times, rise(times, 0.2, 6.0, 0.05), 0 * times))
    assert result["bridge.midspanDeflection"][-1] == pytest.approx(0.025, abs=5e-4)
    assert result["bridge.deflection[5]"][-1] == pytest.approx(0.0375, abs=5e-4)


def oscillator_from_rest(t, w, zeta, f, forcing):
    """x'' + 2 zeta w x' + w^2 x = f sin(W t) from rest, in closed form."""
    k, c = w * w, 2 * zeta * w
    denominator = (k - forcing ** 2) ** 2 + (c * forcing) ** 2
    a, b = f * (k - forcing ** 2) / denominator, -f * c * forcing / denominator
    wd = w * math.sqrt(1 - zeta * zeta)
    c1 = -b
    c2 = (-a * forcing + zeta * w * c1) / wd
    return a * np.sin(forcing * t) + b * np.cos(forcing * t) + np.exp(-zeta * w * t) * (
        c1 * np.cos(wd * t) + c2 * np.sin(wd * t))


def test_a_uniform_harmonic_ground_acceleration_drives_the_modes_as_oscillators(fmu):
    """Both towers with a ground acceleration A sin(W t) from rest, given as displacements with
    their derivatives (a first-order hold), on a plain beam: the midspan is the ground's
    displacement plus each odd mode's closed-form response to -4 / (n pi) A sin(W t)."""
    md = read_model_description(fmu)
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    start = {v.name: float(v.start) for v in md.modelVariables if v.name.startswith("bridge.") and v.start
             and v.type == "Real"}
    unzipped = extract(fmu)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="harmonic")
    slave.instantiate()
    slave.setBoolean([vrs["bridge.cable"], vrs["ground.rightFromLag"]], [False, False])
    slave.setReal([vrs["train.entryTime"]], [100.0])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    amplitude, forcing = 0.5, 2 * math.pi * 1.3
    displacement = lambda t: amplitude / forcing ** 2 * (forcing * t - math.sin(forcing * t))  # noqa: E731
    inputs = [vrs[LEFT], vrs[RIGHT]]
    times, midspan = [], []
    for i in range(int(round(3.0 / STEP))):
        t = i * STEP
        value, rate = displacement(t), (displacement(t + STEP) - displacement(t)) / STEP
        slave.setReal(inputs, [value, value])
        slave.setRealInputDerivatives(inputs, [1, 1], [rate, rate])
        slave.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
        times.append(t + STEP)
        midspan.append(slave.getReal([vrs["bridge.midspanDeflection"]])[0])
    modes = int(slave.getInteger([vrs["bridge.modes"]])[0])
    slave.terminate()
    slave.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)
    t = np.array(times)
    span, ei, m, c = (start[n] for n in ("bridge.span", "bridge.bendingStiffness", "bridge.massPerLength",
                                          "bridge.damping"))
    expected = np.array([displacement(x) for x in t])
    for n in range(1, modes + 1, 2):
        w = (n * math.pi / span) ** 2 * math.sqrt(ei / m)
        zeta = c / (2 * m * w)
        expected += math.sin(n * math.pi / 2) * oscillator_from_rest(t, w, zeta, -4 / (n * math.pi) * amplitude, forcing)
    relative = np.max(np.abs(np.array(midspan) - expected)) / np.max(np.abs(expected - [displacement(x) for x in t]))
    print(f"midspan against the closed form: largest error {relative:.2e} of the dynamic amplitude")
    assert relative < 0.01
