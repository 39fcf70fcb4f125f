"""`simulate`: one call that runs the packaged MaglevBridge FMU the way `fmpy.simulate_fmu`
does and returns the same kind of structured array, with the ground motion given as a record
and, with FMI 2.0, its slope sent as input derivatives.

fmpy's own `simulate_fmu(..., set_input_derivatives=True)` fails on an FMU with two continuous
inputs (fmpy 0.3.32, see the project's TOOLING notes), so script users of fmpy get held inputs
unless they step the FMU themselves: this is that stepping, `runner.FmuInstance.run`, the loop
the studies and the Dask sweeps run too."""

from typing import Iterable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from .fmus import fmu_path
from .records import Record, displacement
from .runner import Case, Contact, FmuInstance

LEFT, RIGHT = "ground.displacementLeft", "ground.displacementRight"
RIGHT_FROM_LAG = "ground.rightFromLag"

GroundInput = Union[Record, Tuple[Sequence[float], Sequence[float]],
                    Tuple[Sequence[float], Sequence[float], Sequence[float]], Tuple[Record, Record]]


class SimulationStopped(RuntimeError):
    """A run the FMU stopped before `stop_time` (fmi2Discard: a magnet touched the guideway,
    or no equilibrium). `history` is the result up to the last accepted step, `failed_at` that
    time, `status` "contact" or "discard", `contact` the closed gap (or None)."""

    def __init__(self, message: str, history: np.ndarray, failed_at: float, status: str,
                 contact: Optional[Contact]):
        super().__init__(message)
        self.history, self.failed_at, self.status, self.contact = history, failed_at, status, contact


class Samples:
    """A tower displacement given as samples (t, d): linear between them, held outside."""

    def __init__(self, time: Sequence[float], values: Sequence[float]):
        self.time = np.asarray(time, dtype=float)
        self.values = np.asarray(values, dtype=float)
        if self.time.ndim != 1 or self.time.shape != self.values.shape or len(self.time) < 1:
            raise ValueError("ground: t and d must be 1-D arrays of the same length")
        if np.any(np.diff(self.time) <= 0):
            raise ValueError("ground: the times must increase")

    def at(self, t) -> np.ndarray:
        """Linear interpolation; before the first sample the first value, after the last the last."""
        return np.interp(t, self.time, self.values)


def _tower(signal) -> Union[Record, Samples]:
    if isinstance(signal, Record):
        return signal if signal.kind == "displacement" else displacement(signal)
    raise TypeError(f"ground: expected a Record or (t, d) arrays, got {type(signal).__name__}")


def ground_inputs(ground: Optional[GroundInput]):
    """(left, right) tower displacements (m) from `ground`: a Record (an acceleration or velocity
    record is integrated with records.displacement, no baseline correction), (t, d) arrays for
    the left tower, (t, d_left, d_right) or (left Record, right Record) for both. right is None
    when only the left one is given (the FMU then derives it with the wave-passage lag)."""
    if ground is None:
        return None, None
    if isinstance(ground, Record):
        return _tower(ground), None
    parts = tuple(ground)
    if len(parts) == 2 and all(isinstance(p, Record) for p in parts):
        return _tower(parts[0]), _tower(parts[1])
    if len(parts) == 2:
        return Samples(parts[0], parts[1]), None
    if len(parts) == 3:
        return Samples(parts[0], parts[1]), Samples(parts[0], parts[2])
    raise ValueError("ground: a Record, (t, d), (t, d_left, d_right) or (left Record, right Record)")


def _held_input(left, right, start: float, stop: float, step: float) -> np.ndarray:
    """fmpy's input table: the towers' displacements on the communication grid (FMI 3.0)."""
    grid = start + np.arange(int(np.floor((stop - start) / step + 1e-9)) + 1) * step
    fields = [("time", np.float64), (LEFT, np.float64)] + ([(RIGHT, np.float64)] if right is not None else [])
    table = np.zeros(len(grid), dtype=np.dtype(fields))
    table["time"], table[LEFT] = grid, left.at(grid)
    if right is not None:
        table[RIGHT] = right.at(grid)
    return table


def simulate(start_values: Optional[Mapping[str, Union[float, int, bool]]] = None,
             stop_time: Optional[float] = None, ground: Optional[GroundInput] = None,
             input_derivatives: bool = True, fmi_version: str = "2.0", output_interval: float = 0.005,
             outputs: Optional[Iterable[str]] = None, *, start_time: float = 0.0,
             fmu: Optional[str] = None) -> np.ndarray:
    """Runs MaglevBridge.fmu from `start_time` to `stop_time` (s; default: the FMU's default
    experiment) with communication steps of `output_interval` (s) and returns fmpy's structured
    array: "time" and one field per name of `outputs` (default: every output), sampled at the
    start and after every step, as `fmpy.simulate_fmu(fmu, start_values=..., stop_time=...,
    step_size=output_interval, output_interval=output_interval)` returns it.

    `start_values` are by the names of modelDescription.xml. `ground` drives the towers (see
    `ground_inputs`); with FMI 2.0 and `input_derivatives` each step also gets the slope to the
    next sample (fmi2SetRealInputDerivatives: the FMU follows the signal linearly), else the
    inputs are held over each step. FMI 3.0 has no input derivatives: its inputs are held
    (fmpy.simulate_fmu), whatever `input_derivatives` says. Without `ground` the towers rest,
    and the result is fmpy.simulate_fmu's bit for bit. `fmu` runs another MaglevBridge build
    (e.g. `fmu_build --slots 16`'s) instead of the package's.

    A run the FMU stops early (fmi2Discard) raises SimulationStopped, whose `history` holds
    the samples up to it and `contact` the closed gap."""
    from fmpy import read_model_description, simulate_fmu
    from fmpy.simulation import Recorder

    path = fmu or fmu_path("MaglevBridge", fmi_version)
    values = dict(start_values or {})
    left, right = ground_inputs(ground)
    if right is not None:
        values.setdefault(RIGHT_FROM_LAG, False)
    names = None if outputs is None else list(outputs)
    if stop_time is None:
        stop_time = float(read_model_description(path).defaultExperiment.stopTime)
    if fmi_version == "3.0":
        held = None if left is None else _held_input(left, right, start_time, stop_time, output_interval)
        return simulate_fmu(path, start_values=values, start_time=start_time, stop_time=stop_time,
                            step_size=output_interval, output_interval=output_interval, output=names, input=held,
                            fmi_type="CoSimulation")
    with FmuInstance(path, name="maglev-simulate") as instance:
        recorder = Recorder(fmu=instance.slave, modelDescription=instance.description, variableNames=names,
                            interval=output_interval)
        case = Case(values, start=start_time, stop=stop_time, step=output_interval, ground=left, ground_right=right,
                    input_derivatives=input_derivatives, fmpy_steps=True)
        result = instance.run(case, sample=recorder.sample)
        history = recorder.result()
    if not result.ok:
        raise SimulationStopped(f"the FMU stopped at t = {result.failed_at} s ({result.status}): {result.message}",
                                history, result.failed_at, result.status, result.contact)
    return history
