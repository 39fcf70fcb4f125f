"""Runs cases of MaglevBridge.fmu through fmpy's FMU2Slave: one instance reused with fmi2Reset,
and a process pool of such instances for sweeps.

A `Case` is a set of start values (parameter name -> value, by the names of
modelDescription.xml), a simulated time window, optional tower displacement inputs (horizontal
`ground` / `ground_right`, vertical `vertical` / `vertical_right`) and the outputs whose
histories are wanted. `FmuInstance.run(case)` returns a `Result` with the final values of the
crossing summaries and calculated parameters (`ModelVariables.final_values`: what
the XML declares, nothing listed here), the histories, and the status: a communication step that
returns fmi2Discard is recorded, not raised, with the last successful time: as status "contact"
when the FMU logged that a magnet touched the guideway (`Result.contact`: time, mass, position,
gap, the logged reason), else as "discard" (the iteration did not converge, ...).

A case without a stop time runs until the FMU's own crossing window ends (train.crossingEnd, a
calculated parameter read after fmi2ExitInitializationMode) plus a tail; a case without a step
uses the FMU's default experiment step. `crossing_window(parameters)` gives that window without
running a case.

Inputs are fed once per communication step as the value at its start and, with
fmi2SetRealInputDerivatives, the slope to the next sample: the FMU then follows the record as a
piecewise linear signal. Before the first input the FMU's ground rests at its first value, so a
run that starts at t0 starts the bridge at rest with the towers where the record puts them at
t0 (only the tower separation d_xL - d_x0 loads the bridge).
"""

import atexit
from dataclasses import dataclass, field
import itertools
import os
import re
import shutil
import tempfile
import threading
import time as _time
import multiprocessing

import numpy as np
from fmpy import extract
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from .records import Record
from .variables import ModelVariables

FMI2_STATUS = {1: "warning", 2: "discard", 3: "error", 4: "fatal", 5: "pending"}  # FMICallException.status
FMI2_LAST_SUCCESSFUL_TIME = 2  # fmi2StatusKind
CROSSING_START, CROSSING_END = "train.crossingStart", "train.crossingEnd"
ENTRY_TIME = "train.entryTime"
CALCULATED_CACHE_SIZE = 4096  # parameter sets whose calculated parameters an instance remembers
LOG_LINES = 20  # warnings and errors an instance keeps of one run (FmuInstance.log)
LOG_CATEGORIES = ("logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal")
# The FMU's log line when a gap closes (SolverError::GapClosed): mass (1-based), time, gap.
_CONTACT = re.compile(r"mass (\d+) touched the guideway at t = ([-+0-9.eE]+) s \(gap ([-+0-9.eE]+) m\)")


def default_fmu_path() -> str:
    """$MAGLEV_FMU, else the FMI 2.0 MaglevBridge.fmu of `fmus.fmu_path` (the installed
    package's, or in a source checkout the build target/fmu/MaglevBridge.fmu)."""
    from .fmus import fmu_path

    return os.environ.get("MAGLEV_FMU") or fmu_path("MaglevBridge", "2.0", must_exist=False)


@dataclass
class Case:
    """One simulation. `stop` defaults to the end of the FMU's crossing window plus `tail`
    seconds, `step` to the FMU's default experiment step."""

    parameters: dict
    start: float = 0.0
    stop: float = None
    tail: float = 0.5
    step: float = None
    ground: Record = None  # left tower displacement (m), in simulation time
    ground_right: Record = None  # right tower (only with ground.rightFromLag = false)
    vertical: Record = None  # left tower's vertical displacement (m, upward), in simulation time
    vertical_right: Record = None  # right tower's vertical one (only with ground.rightFromLag = false)
    histories: tuple = ()
    history_every: int = 1  # record histories every n communication steps
    tag: dict = field(default_factory=dict)  # carried into the Result (e.g. speed, vehicle)
    input_derivatives: bool = True  # send each step's input slope (False: inputs held over a step)
    # Step to the grid's next point exactly, as fmpy.simulate_fmu does (its step sizes differ
    # from `step` in the last bits), instead of by `step` itself (the studies' runs). The two
    # differ by rounding in the master's clock, which the wave-passage lag and the predictive
    # layer carry into the fourth digit of some maxima: each keeps its own.
    fmpy_steps: bool = False

    def stop_time(self, fmu):
        """`stop`, else train.crossingEnd + `tail` as `fmu` (an FmuInstance) computes it."""
        if self.stop is not None:
            return float(self.stop)
        return fmu.crossing_window(self.parameters)[1] + self.tail


def tower_inputs(case):
    """(input name, record) of `case`'s four tower channels, in the FMU's input order."""
    return (("ground.displacementLeft", case.ground), ("ground.displacementRight", case.ground_right),
            ("ground.verticalDisplacementLeft", case.vertical),
            ("ground.verticalDisplacementRight", case.vertical_right))


@dataclass
class Contact:
    """A closed gap: the step the FMU discarded because a magnet touched the guideway."""

    time: float  # s, the end of the internal step in which the gap closed
    mass: int  # 1-based: outputs vehicle[mass].*
    position: float  # m along the span: vehicle[mass].position, moved on at train.speed to `time`
    gap: float  # m, the gap that step reached (<= 0)
    reason: str  # the FMU's logged line

    def as_dict(self) -> dict:
        """The contact as plain data (contact_time, contact_mass, ...), for tables."""
        return {"contact_time": self.time, "contact_mass": self.mass, "contact_position": self.position,
                "contact_gap": self.gap}


@dataclass
class Result:
    """What `FmuInstance.run` gives for a case: status, final values, histories, and for a run
    stopped early the last successful time (`failed_at`), the message and any `contact`."""

    tag: dict
    status: str  # "ok", "contact" (a gap closed), "discard", "error" or "fatal"
    values: dict  # final values of ModelVariables.final_values()
    histories: dict  # name -> array, plus "time"
    message: str = ""
    failed_at: float = None  # last successful time of a discarded run
    seconds: float = 0.0
    contact: Contact = None  # status "contact": where and when the gap closed

    @property
    def ok(self):
        """True when every step of the case succeeded."""
        return self.status == "ok"

    def __getitem__(self, name):
        return self.values[name]


class FmuInstance:
    """One FMU2Slave reused across cases (fmi2Reset between them).

    The FMU's warnings and errors of the current run are kept in `log` (at most LOG_LINES) and
    added to a failed run's `Result.message`; `logger`, when given, is also called as
    logger(status, category, message) for each message the FMU logs (status an int, fmi2OK = 0
    ... fmi2Fatal = 4). Nothing is printed."""

    def __init__(self, fmu_path: str = None, unzipdir: str = None, name: str = "maglev", logger=None):
        fmu_path = fmu_path or default_fmu_path()
        self._own_dir = unzipdir is None
        self.unzipdir = extract(fmu_path) if unzipdir is None else unzipdir
        self.model_variables = ModelVariables(self.unzipdir)
        self.description = self.model_variables.description
        self.variables = self.model_variables.variables
        self.name = f"{name}#{next(_INSTANCE_NUMBERS)}"  # unique: the shared logger routes by it
        self.slave = FMU2Slave(guid=self.description.guid, unzipDirectory=self.unzipdir,
                               modelIdentifier=self.description.coSimulation.modelIdentifier,
                               instanceName=self.name)
        self.log = []

        def keep(status, category, message):
            if status > 0 and len(self.log) < LOG_LINES:
                self.log.append(message)
            if logger is not None:
                logger(status, category, message)

        with _LOGGERS_LOCK:
            _LOGGERS[self.name] = keep
        self.slave.instantiate(callbacks=_shared_callbacks())
        # The FMU logs only errors unless asked: a discarded step's reason (a closed gap) too.
        self.slave.setDebugLogging(True, list(LOG_CATEGORIES))
        self._fresh = True
        self._calculated = {}  # parameter set -> calculated parameters

    def vr(self, names):
        """The value references of `names`."""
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

    def _read(self, names):
        """Current values of `names` (Real and Integer), by name."""
        reals = [n for n in names if self.variables[n].type == "Real"]
        integers = [n for n in names if self.variables[n].type == "Integer"]
        values = dict(zip(reals, self.slave.getReal(self.vr(reals)))) if reals else {}
        if integers:
            values.update(zip(integers, self.slave.getInteger(self.vr(integers))))
        return {n: values[n] for n in names}

    def calculated_parameters(self, parameters):
        """The FMU's calculated parameters (train.crossingStart/End, bridge.frequency[i], ...)
        for `parameters`: reset, set, fmi2EnterInitializationMode/ExitInitializationMode, read;
        remembered per parameter set. The next run resets the instance again."""
        key = tuple(sorted(parameters.items()))
        known = self._calculated.get(key)
        if known is None:
            if not self._fresh:
                self.slave.reset()
            self._fresh = False
            self._set(parameters)
            self.slave.setupExperiment(startTime=0.0)  # no step is taken: no stop time needed
            self.slave.enterInitializationMode()
            self.slave.exitInitializationMode()
            known = self._read(self.model_variables.calculated())
            if len(self._calculated) >= CALCULATED_CACHE_SIZE:
                self._calculated.clear()
            self._calculated[key] = known
        return dict(known)

    def crossing_window(self, parameters):
        """(train.crossingStart, train.crossingEnd) in s for `parameters`: the first mass's entry
        and the last mass's exit of the span, the window of the crossing maxima."""
        calculated = self.calculated_parameters(parameters)
        return calculated[CROSSING_START], calculated[CROSSING_END]

    def crossing_duration(self, parameters):
        """train.crossingEnd - train.crossingStart (s) for `parameters`, exactly: the window of
        the same train entering at t = 0."""
        return self.crossing_window({**parameters, ENTRY_TIME: 0.0})[1]

    def run(self, case: Case, capture_errors: bool = False, sample=None) -> Result:
        """Runs `case`. A doStep that returns fmi2Discard or fmi2Error is always recorded in the
        Result; with `capture_errors` so is a failure before the first step (a value refused by
        fmi2SetReal/Integer/Boolean, an unknown name, fmi2ExitInitializationMode refusing the
        parameters): status "error" (or "discard", "fatal" as the FMU answered), `values` empty,
        `failed_at` None. Without it such a failure raises, as before.

        `sample(time)`, when given, is called after initialisation and after each successful
        communication step (e.g. fmpy's `Recorder.sample`, as `simulation.simulate` does)."""
        self.log.clear()
        if not capture_errors:
            return self._run_steps(case, sample)
        began = _time.perf_counter()
        try:
            return self._run_steps(case, sample)
        except (FMICallException, KeyError, ValueError, TypeError) as e:
            if isinstance(e, FMICallException):
                status = FMI2_STATUS.get(e.status, "error")
            else:
                status = "error"
            message = _with_log(str(e.args[0]) if isinstance(e, KeyError) and e.args else str(e), self.log)
            return Result(tag=dict(case.tag), status=status, values={}, histories={}, message=message,
                          failed_at=None, seconds=_time.perf_counter() - began)

    def _run_steps(self, case: Case, sample=None) -> Result:
        began = _time.perf_counter()
        start, stop = float(case.start), case.stop_time(self)
        h = float(case.step if case.step is not None else self.model_variables.default_step)
        if not self._fresh:
            self.slave.reset()
        self._fresh = False
        self._set(case.parameters)
        steps = int(np.floor((stop - start) / h + 1e-9))
        grid = start + np.arange(steps + 1) * h
        inputs, refs = [], []
        for name, record in tower_inputs(case):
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
        if sample is not None:
            sample(grid[0])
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
                if case.input_derivatives:
                    s.setRealInputDerivatives(refs, order, [r[i] for _, r in inputs])
            size = (grid[i + 1] - t) if case.fmpy_steps else h
            try:
                s.doStep(currentCommunicationPoint=t, communicationStepSize=size)
            except FMICallException as e:
                status, message = ("discard" if e.status == 2 else "error"), str(e)
                try:
                    failed_at = s.getRealStatus(FMI2_LAST_SUCCESSFUL_TIME)
                except Exception:  # noqa: BLE001 - the status itself is what matters
                    failed_at = float(t)
                break
            if sample is not None:
                sample(grid[i + 1])
            if (hist_refs or int_refs) and (i + 1) % every == 0:
                times.append(grid[i + 1])
                rows.append(s.getReal(hist_refs) if hist_refs else [])
                if int_refs:
                    int_rows.append(s.getInteger(int_refs))
        try:
            values = self._read(self.model_variables.final_values())
        except FMICallException:
            if status == "ok":
                raise
            values = {}  # fmi2Error / fmi2Fatal: the FMU need not answer any more
        contact = None
        if status == "discard":
            contact = self._contact(failed_at)
            if contact is not None:
                status = "contact"
        if status != "ok":
            message = _with_log(message, self.log)
        histories = {"time": np.array(times)}
        table = np.array(rows, dtype=float).reshape(len(rows), len(hist_names))
        for j, n in enumerate(hist_names):
            histories[n] = table[:, j]
        itable = np.array(int_rows, dtype=float).reshape(len(int_rows), len(int_names))
        for j, n in enumerate(int_names):
            histories[n] = itable[:, j]
        return Result(tag=dict(case.tag), status=status, values=values, histories=histories, message=message,
                      failed_at=failed_at, seconds=_time.perf_counter() - began, contact=contact)

    def _contact(self, failed_at: float):
        """The Contact of a discarded step whose logged reason is a closed gap, else None. The
        mass's position is read at the last accepted time and moved on at the train's speed."""
        for line in self.log:
            found = _CONTACT.search(line)
            if found is None:
                continue
            mass, time, gap = int(found.group(1)), float(found.group(2)), float(found.group(3))
            try:
                position, speed = self._read([f"vehicle[{mass}].position", "train.speed"]).values()
            except (FMICallException, KeyError):
                return Contact(time=time, mass=mass, position=float("nan"), gap=gap, reason=line)
            since = time - failed_at if failed_at is not None else 0.0
            return Contact(time=time, mass=mass, position=float(position + speed * since), gap=gap, reason=line)
        return None

    def close(self):
        """Terminates and frees the instance, and removes the folder it extracted."""
        try:
            self.slave.terminate()
        except Exception:  # noqa: BLE001 - terminate after a discard may be refused; free anyway
            pass
        self.slave.freeInstance()
        with _LOGGERS_LOCK:
            _LOGGERS.pop(self.name, None)
        if self._own_dir:
            shutil.rmtree(self.unzipdir, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


_probes = {}  # FMU file -> FmuInstance kept for crossing_window and calculated_parameters
_probes_lock = threading.RLock()


def probe_instance(fmu_path=None):
    """One silent FmuInstance per FMU file, kept for the life of the process (closed at exit), for
    reading calculated parameters without a case of one's own."""
    path = os.path.abspath(fmu_path or default_fmu_path())
    with _probes_lock:
        instance = _probes.get(path)
        if instance is None:
            instance = _probes[path] = FmuInstance(path, name="maglev-probe", logger=lambda *_: None)
        return instance


@atexit.register
def _close_probes():
    with _probes_lock:
        for instance in _probes.values():
            instance.close()
        _probes.clear()


def calculated_parameters(parameters, fmu_path=None):
    """The FMU's calculated parameters for `parameters` (see FmuInstance.calculated_parameters)."""
    with _probes_lock:  # one instance: one caller at a time
        return probe_instance(fmu_path).calculated_parameters(parameters)


def crossing_window(parameters, fmu_path=None):
    """(train.crossingStart, train.crossingEnd) in s as the FMU computes them for `parameters`."""
    with _probes_lock:
        return probe_instance(fmu_path).crossing_window(parameters)


def crossing_duration(parameters, fmu_path=None):
    """Time from the first mass's entry to the last one's exit of the span (s), from the FMU."""
    with _probes_lock:
        return probe_instance(fmu_path).crossing_duration(parameters)


def _with_log(message: str, log) -> str:
    """`message` and the FMU's logged lines that it does not already hold, joined by "; "."""
    lines = [message] if message else []
    lines += [m for m in log if m and m not in lines]
    return "; ".join(lines)[:2000]


# fmpy's native logger proxy (it formats the variadic message) keeps one logger for the whole
# process, the last one given to it: so the process has one, kept alive for its life, that hands
# each message to the FmuInstance whose instance name it carries (and any other FMU's to fmpy's
# printer, as fmpy's own default callbacks would). A logger per instance would leave the proxy
# pointing at a freed callback once that instance is gone.
_LOGGERS = {}  # instance name -> logger(status, category, message) of a live FmuInstance
_LOGGERS_LOCK = threading.Lock()
_INSTANCE_NUMBERS = itertools.count(1)
_SHARED = []  # [fmi2CallbackFunctions], made once


def _shared_callbacks():
    """The process's fmi2CallbackFunctions for FmuInstance (see above), made on first use."""
    with _LOGGERS_LOCK:
        if not _SHARED:
            _SHARED.append(_routing_callbacks())
        return _SHARED[0]


def _route(component, instance_name, status, category, message):
    try:
        name = (instance_name or b"").decode("utf-8", "replace")
        with _LOGGERS_LOCK:
            logger = _LOGGERS.get(name)
        if logger is None:
            from fmpy.fmi1 import printLogMessage

            printLogMessage(component, instance_name, status, category, message)
            return
        logger(int(status), (category or b"").decode("utf-8", "replace"), (message or b"").decode("utf-8", "replace"))
    except Exception:  # noqa: BLE001 - never let a Python error cross the C boundary
        pass


def _routing_callbacks():
    """fmi2CallbackFunctions whose logger is `_route`, behind fmpy's native proxy."""
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(_route)  # the structure keeps the ctypes callback alive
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
