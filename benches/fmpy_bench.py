"""Timing through fmpy: one crossing of the paper case on MaglevBridge.fmu against the same loop
on NullOutputs.fmu (same inputs and outputs, no equations), and the paper's full sweep on both
cores. Prints a table; BENCHMARKS.md records its figures.

    cargo run --release -p fmu_build -- --bench
    source scripts/python-env.sh && python benches/fmpy_bench.py
"""

import os
import statistics
import sys
import time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(ROOT, "python"))
from maglev_tools.records import displacement, read_at2  # noqa: E402
from maglev_tools.runner import Case, run_cases  # noqa: E402

STEP = 0.005
FMU_DIR = os.path.join(ROOT, "target", "fmu")


class Loop:
    """One instance, reused: per step, set both inputs and their derivatives, doStep, and read
    every Real and Integer output (what a co-simulation master does)."""

    def __init__(self, name):
        path = os.path.join(FMU_DIR, f"{name}.fmu")
        self.dir = extract(path)
        md = read_model_description(self.dir)
        self.vars = {v.name: v for v in md.modelVariables}
        self.reals = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.ints = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Integer"]
        self.inputs = [self.vars["ground.displacementLeft"].valueReference, self.vars["ground.displacementRight"].valueReference]
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=self.dir, modelIdentifier=md.coSimulation.modelIdentifier,
                               instanceName=name)
        self.slave.instantiate()
        self.fresh = True

    def crossing(self, parameters, steps, ground=None):
        s = self.slave
        if not self.fresh:
            s.reset()
        self.fresh = False
        for name, value in parameters.items():
            if name in self.vars:
                s.setReal([self.vars[name].valueReference], [value])
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        began = time.perf_counter()
        for i in range(steps):
            g = 0.0 if ground is None else ground[i]
            s.setReal(self.inputs, [g, 0.0])
            s.setRealInputDerivatives(self.inputs, [1, 1], [0.0, 0.0])
            s.doStep(currentCommunicationPoint=i * STEP, communicationStepSize=STEP)
            s.getReal(self.reals)
            s.getInteger(self.ints)
        return time.perf_counter() - began


def paired_medians(a, b, parameters, steps, runs=9):
    """Median times of the two loops, runs interleaved so that machine load hits both alike."""
    times_a, times_b = [], []
    for _ in range(runs):
        times_a.append(a.crossing(parameters, steps))
        times_b.append(b.crossing({}, steps))
    return statistics.median(times_a), statistics.median(times_b)


def main():
    # The paper case: MG-1 at 218 km/h, entering at 0, until the last mass has left (2.89 s).
    parameters = {"train.entryTime": 0.0, "train.speed": 218 / 3.6}
    steps = int(round(((95 + 80) / (218 / 3.6)) / STEP))
    maglev, null = Loop("MaglevBridge"), Loop("NullOutputs")
    t_maglev, t_null = paired_medians(maglev, null, parameters, steps)
    print(f"one crossing, {steps} communication steps of {STEP} s, {len(maglev.reals)} Real + "
          f"{len(maglev.ints)} Integer outputs read per step (median of 9, interleaved):")
    print(f"  MaglevBridge.fmu via fmpy : {t_maglev * 1e3:8.2f} ms ({t_maglev / steps * 1e6:6.2f} us/step)")
    print(f"  NullOutputs.fmu via fmpy  : {t_null * 1e3:8.2f} ms ({t_null / steps * 1e6:6.2f} us/step)")
    print(f"  ratio                     : {t_maglev / t_null:8.3f} (target <= 1.3)")

    # The paper's full sweep: 41 speeds x MG-1, MG-2 x {smooth, seismic, seismic with constraints},
    # seismic runs from 20 s before entry (the bridge at rest then; see the studies' window check).
    record = displacement(read_at2(os.path.join(ROOT, "data", "TAP017-E.AT2")))
    cases = []
    for h0 in (0.15, 0.10):
        for kmh in range(150, 351, 5):
            base = {"vehicle.nominalGap": h0, "train.speed": kmh / 3.6}
            cases.append(Case({**base, "train.entryTime": 0.5}))
            for constraints in (False, True):
                p = {**base, "train.entryTime": 42.5, "control.constraints": constraints}
                cases.append(Case(p, start=22.5, ground=record))
    began = time.perf_counter()
    results = run_cases(cases, jobs=2, progress=False)
    wall = time.perf_counter() - began
    failed = sum(not r.ok for r in results)
    print(f"full sweep: {len(cases)} crossings on 2 processes in {wall:.1f} s "
          f"({len(cases) / wall:.1f} crossings/s; {failed} discarded) (target < 30 s)")
    for loop in (maglev, null):
        loop.slave.terminate()
        loop.slave.freeInstance()


if __name__ == "__main__":
    main()
