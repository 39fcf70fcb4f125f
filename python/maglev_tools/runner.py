"""Runs cases of MaglevBridge.fmu through fmpy's FMU2Slave: one instance reused with fmi2Reset,
and a process pool of such instances for sweeps.

A `Case` is a set of start values (parameter name -> value, by the names of
modelDescription.xml), a simulated time window, optional tower displacement inputs and the
outputs whose histories are wanted. `FmuInstance.run(case)` returns a `Result` with the final
values of the crossing maxima and calculated parameters, the histories, and the status: a
communication step that returns fmi2Discard (a magnet touched the guideway, or the iteration
did not converge) is recorded as status "discard" with the last successful time, not raised.

Inputs are fed once per communication step as the value at its start and, with
fmi2SetRealInputDerivatives, the slope to the next sample: the FMU then follows the record as a
piecewise linear signal. Before the first input the FMU's ground rests at its first value, so a
run that starts at t0 starts the bridge at rest with the towers where the record puts them at
t0 (only the tower separation d_xL - d_x0 loads the bridge).
"""

from dataclasses import dataclass, field
import os
import shutil
import tempfile
import time as _time
import multiprocessing

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from .records import Record

STEP = 0.005
FMI2_STATUS = {1: "warning", 2: "discard", 3: "error", 4: "fatal", 5: "pending"}  # FMICallException.status
FMI2_LAST_SUCCESSFUL_TIME = 2  # fmi2StatusKind

MAXIMA = ["train.maxAcceleration", "train.minGap", "train.maxGap", "train.maxControlEffort",
          "train.maxActuatorEffort", "train.maxLevitationEffort", "bridge.maxMidspanAcceleration"]
MAXIMA += [f"bridge.maxAcceleration[{j}]" for j in range(1, 20)]
CALCULATED = [f"bridge.frequency[{i}]" for i in range(1, 7)] + ["train.resonantSpeed[1]", "train.resonantSpeed[2]",
                                                                "bridge.cableTension"]
INTEGER_OUTPUTS = ["train.accelerationExceedances"]

TRAIN_DEFAULTS = {"train.cars": 4, "train.massesPerCar": 2, "train.intraCarSpacing": 20.0,
                  "train.interCarSpacing": 5.0, "bridge.span": 80.0, "train.entryTime": 42.5,
                  "train.speed": 218 / 3.6}


def default_fmu_path():
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    return os.environ.get("MAGLEV_FMU", os.path.join(root, "target", "fmu", "MaglevBridge.fmu"))


def train_length(parameters):
    """Offset of the last mass behind the first (m), as the model places them."""
    p = {**TRAIN_DEFAULTS, **parameters}
    cars, per_car = int(p["train.cars"]), int(p["train.massesPerCar"])
    d1, d2 = float(p["train.intraCarSpacing"]), float(p["train.interCarSpacing"])
    k = cars * per_car - 1
    pitch = d1 + d2 if per_car == 2 else d2
    return (k // per_car) * pitch + (k % per_car) * d1


def crossing_window(parameters):
    """(entry time, time the last mass leaves the bridge) in s."""
    p = {**TRAIN_DEFAULTS, **parameters}
    entry, speed = float(p["train.entryTime"]), float(p["train.speed"])
    return entry, entry + (train_length(p) + float(p["bridge.span"])) / speed


@dataclass
class Case:
    """One simulation. `stop` defaults to the end of the crossing plus `tail` seconds."""

    parameters: dict
    start: float = 0.0
    stop: float = None
    tail: float = 0.5
    step: float = STEP
    ground: Record = None  # left tower displacement (m), in simulation time
    ground_right: Record = None  # right tower (only with ground.rightFromLag = false)
    histories: tuple = ()
    history_every: int = 1  # record histories every n communication steps
    tag: dict = field(default_factory=dict)  # carried into the Result (e.g. speed, vehicle)

    def stop_time(self):
        if self.stop is not None:
            return float(self.stop)
        return crossing_window(self.parameters)[1] + self.tail


@dataclass
class Result:
    tag: dict
    status: str  # "ok" or "discard"
    values: dict  # final values of MAXIMA, CALCULATED, INTEGER_OUTPUTS
    histories: dict  # name -> array, plus "time"
    message: str = ""
    failed_at: float = None  # last successful time of a discarded run
    seconds: float = 0.0

    @property
    def ok(self):
        return self.status == "ok"

    def __getitem__(self, name):
        return self.values[name]


class FmuInstance:
    """One FMU2Slave reused across cases (fmi2Reset between them).

    `logger`, when given, is called as logger(status, category, message) for each message the
    FMU logs (status an int, fmi2OK = 0 ... fmi2Fatal = 4) instead of fmpy's printing."""

    def __init__(self, fmu_path=None, unzipdir=None, name="maglev", logger=None):
        fmu_path = fmu_path or default_fmu_path()
        self._own_dir = unzipdir is None
        self.unzipdir = extract(fmu_path) if unzipdir is None else unzipdir
        self.description = read_model_description(self.unzipdir)
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.slave = FMU2Slave(guid=self.description.guid, unzipDirectory=self.unzipdir,
                               modelIdentifier=self.description.coSimulation.modelIdentifier,
                               instanceName=name)
        self._callbacks = _logging_callbacks(logger) if logger is not None else None
        self.slave.instantiate(callbacks=self._callbacks)
        self._fresh = True

    def vr(self, names):
        return [self.variables[n].valueReference for n in names]

    def _set(self, parameters):
        groups = {"Real": ([], []), "Integer": ([], []), "Boolean": ([], [])}
        for name, value in parameters.items():
            if name not in self.variables:
                raise KeyError(f"MaglevBridge.fmu has no variable {name!r}")
            v = self.variables[name]
            refs, values = groups[v.type]
            refs.append(v.valueReference)
            values.append(float(value) if v.type == "Real" else (bool(value) if v.type == "Boolean" else int(value)))
        if groups["Real"][0]:
            self.slave.setReal(*groups["Real"])
        if groups["Integer"][0]:
            self.slave.setInteger(*groups["Integer"])
        if groups["Boolean"][0]:
            self.slave.setBoolean(*groups["Boolean"])

    def run(self, case: Case, capture_errors=False) -> Result:
        """Runs `case`. A doStep that returns fmi2Discard or fmi2Error is always recorded in the
        Result; with `capture_errors` so is a failure before the first step (a value refused by
        fmi2SetReal/Integer/Boolean, an unknown name, fmi2ExitInitializationMode refusing the
        parameters): status "error" (or "discard", "fatal" as the FMU answered), `values` empty,
        `failed_at` None. Without it such a failure raises, as before."""
        if not capture_errors:
            return self._run_steps(case)
        began = _time.perf_counter()
        try:
            return self._run_steps(case)
        except (FMICallException, KeyError, ValueError, TypeError) as e:
            if isinstance(e, FMICallException):
                status = FMI2_STATUS.get(e.status, "error")
            else:
                status = "error"
            message = str(e.args[0]) if isinstance(e, KeyError) and e.args else str(e)
            return Result(tag=dict(case.tag), status=status, values={}, histories={}, message=message,
                          failed_at=None, seconds=_time.perf_counter() - began)

    def _run_steps(self, case: Case) -> Result:
        began = _time.perf_counter()
        if not self._fresh:
            self.slave.reset()
        self._fresh = False
        self._set(case.parameters)
        start, stop, h = float(case.start), case.stop_time(), float(case.step)
        steps = int(np.floor((stop - start) / h + 1e-9))
        grid = start + np.arange(steps + 1) * h
        inputs, refs = [], []
        for name, record in (("ground.displacementLeft", case.ground), ("ground.displacementRight", case.ground_right)):
            if record is not None:
                d = record.at(grid)
                inputs.append((d, np.diff(d) / h))
                refs.append(self.variables[name].valueReference)
        s = self.slave
        s.setupExperiment(startTime=start, stopTime=stop)
        if inputs:  # the ground's first value is its rest position
            s.setReal(refs, [d[0] for d, _ in inputs])
        s.enterInitializationMode()
        s.exitInitializationMode()
        hist_refs = self.vr([n for n in case.histories if self.variables[n].type == "Real"])
        hist_names = [n for n in case.histories if self.variables[n].type == "Real"]
        int_names = [n for n in case.histories if self.variables[n].type == "Integer"]
        int_refs = self.vr(int_names)
        rows, int_rows, times = [], [], []
        status, message, failed_at = "ok", "", None
        order = [1] * len(refs)
        every = max(1, int(case.history_every))
        for i in range(steps):
            t = grid[i]
            if inputs:
                s.setReal(refs, [d[i] for d, _ in inputs])
                s.setRealInputDerivatives(refs, order, [r[i] for _, r in inputs])
            try:
                s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            except FMICallException as e:
                status, message = ("discard" if e.status == 2 else "error"), str(e)
                try:
                    failed_at = s.getRealStatus(FMI2_LAST_SUCCESSFUL_TIME)
                except Exception:  # noqa: BLE001 - the status itself is what matters
                    failed_at = float(t)
                break
            if (hist_refs or int_refs) and (i + 1) % every == 0:
                times.append(grid[i + 1])
                rows.append(s.getReal(hist_refs) if hist_refs else [])
                if int_refs:
                    int_rows.append(s.getInteger(int_refs))
        names = MAXIMA + CALCULATED
        try:
            values = dict(zip(names, s.getReal(self.vr(names))))
            values.update(zip(INTEGER_OUTPUTS, s.getInteger(self.vr(INTEGER_OUTPUTS))))
        except FMICallException:
            if status == "ok":
                raise
            values = {}  # fmi2Error / fmi2Fatal: the FMU need not answer any more
        histories = {"time": np.array(times)}
        table = np.array(rows, dtype=float).reshape(len(rows), len(hist_names))
        for j, n in enumerate(hist_names):
            histories[n] = table[:, j]
        itable = np.array(int_rows, dtype=float).reshape(len(int_rows), len(int_names))
        for j, n in enumerate(int_names):
            histories[n] = itable[:, j]
        return Result(tag=dict(case.tag), status=status, values=values, histories=histories, message=message,
                      failed_at=failed_at, seconds=_time.perf_counter() - began)

    def close(self):
        try:
            self.slave.terminate()
        except Exception:  # noqa: BLE001 - terminate after a discard may be refused; free anyway
            pass
        self.slave.freeInstance()
        if self._own_dir:
            shutil.rmtree(self.unzipdir, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _logging_callbacks(logger):
    """fmi2CallbackFunctions whose logger calls logger(status, category, message); fmpy's
    native proxy formats the variadic message first."""
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)

    def log(component, instance_name, status, category, message):
        try:
            logger(int(status), (category or b"").decode("utf-8", "replace"),
                   (message or b"").decode("utf-8", "replace"))
        except Exception:  # noqa: BLE001 - never let a Python error cross the C boundary
            pass

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(log)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    try:
        from fmpy.logging import addLoggerProxy
        from ctypes import byref

        addLoggerProxy(byref(callbacks))
    except Exception:  # noqa: BLE001 - without the proxy the message is the unformatted one
        pass
    return callbacks


_worker = None


def _init_worker(unzipdir):
    global _worker
    _worker = FmuInstance(unzipdir=unzipdir, name=f"worker{os.getpid()}")


def _run_in_worker(indexed):
    index, case = indexed
    return index, _worker.run(case)


def run_cases(cases, fmu_path=None, jobs=2, progress=True, desc="cases"):
    """Runs `cases` on a pool of `jobs` processes, each with one FMU instance reused across its
    cases; returns the Results in the order of `cases`. The FMU is extracted once, into a
    temporary folder that all workers load from, and removed at the end."""
    cases = list(cases)
    fmu_path = fmu_path or default_fmu_path()
    unzipdir = extract(fmu_path, unzipdir=tempfile.mkdtemp(prefix="maglev_fmu_"))
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(cases), desc=desc, unit="run", mininterval=0.5, dynamic_ncols=True)
    results = [None] * len(cases)
    try:
        if jobs <= 1 or len(cases) <= 1:
            instance = FmuInstance(unzipdir=unzipdir)
            try:
                for i, case in enumerate(cases):
                    results[i] = instance.run(case)
                    if bar:
                        bar.update()
            finally:
                instance.close()
        else:
            context = multiprocessing.get_context("fork" if hasattr(os, "fork") else "spawn")
            with context.Pool(processes=jobs, initializer=_init_worker, initargs=(unzipdir,)) as pool:
                for i, result in pool.imap_unordered(_run_in_worker, list(enumerate(cases))):
                    results[i] = result
                    if bar:
                        bar.update()
    finally:
        if bar:
            bar.close()
        shutil.rmtree(unzipdir, ignore_errors=True)
    return results
