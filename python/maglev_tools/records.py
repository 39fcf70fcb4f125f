"""PEER strong-motion records (.AT2 acceleration in g) turned into tower displacement inputs."""

from dataclasses import dataclass
import re

import numpy as np

G = 9.81  # m/s^2, as the model (INTERPRETATION.md)


@dataclass
class Record:
    """A uniformly sampled record: `values` every `dt` seconds from t = 0."""

    title: str
    dt: float
    values: np.ndarray

    @property
    def time(self) -> np.ndarray:
        return np.arange(len(self.values)) * self.dt


def read_at2(path) -> Record:
    """Reads an old-format PEER .AT2 file (4 header lines, `NPTS= n, DT= dt SEC`); g -> m/s^2."""
    with open(path, encoding="ascii") as f:
        lines = f.read().splitlines()
    header = re.search(r"NPTS=\s*(\d+),\s*DT=\s*([0-9.Ee+-]+)", lines[3])
    if header is None:
        raise ValueError(f"{path}:4: expected 'NPTS= n, DT= dt SEC', found {lines[3]!r}")
    count, dt = int(header.group(1)), float(header.group(2))
    values = np.array(" ".join(lines[4:]).split(), dtype=float)
    if len(values) < count:
        raise ValueError(f"{path}: header promises {count} values, file has {len(values)}")
    return Record(title=lines[1].strip(), dt=dt, values=values[:count] * G)


def displacement(acceleration: Record) -> Record:
    """Double trapezoidal integration from rest, no further baseline correction.

    The PEER records shipped here are already band-pass filtered and baseline corrected
    (data/PROVENANCE.md: TAP017-E ends with velocity and displacement near zero)."""
    a, dt = acceleration.values, acceleration.dt
    v = np.concatenate([[0.0], np.cumsum(0.5 * (a[1:] + a[:-1]) * dt)])
    d = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * dt)])
    return Record(title=acceleration.title, dt=dt, values=d)


def fmpy_input(left: Record, right: Record = None) -> np.ndarray:
    """A structured array for fmpy's `simulate_fmu(input=...)`: time and both tower inputs.

    Without `right` the right column is zero: with `ground.rightFromLag` (the default) the FMU
    derives the right tower from the left one and ignores its own input."""
    names = ("ground.displacementLeft", "ground.displacementRight")
    table = np.zeros(len(left.values), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    table["time"] = left.time
    table[names[0]] = left.values
    if right is not None:
        table[names[1]] = np.interp(left.time, right.time, right.values)
    return table
