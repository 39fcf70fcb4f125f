"""What the scripts of examples/studies/ share: options, output folders, the paper's vehicles,
the ground record with its provenance, CSV/PNG/summary writers.

Every study script takes ``--out DIR`` (default out/studies; the study writes into
DIR/<study>/), ``--quick`` (a few speeds, for CI), ``--fmu PATH``, ``--jobs N`` (processes,
default 2) and ``--no-progress``. Seismic studies also take the ground-motion options of
`add_ground_options`."""

import argparse
import json
import os
import re

import numpy as np

from . import provenance
from .records import (Record, displacement, entry_time_for_peak, read_record, verify_provenance, velocity,
                      BASELINES)
from .runner import ENTRY_TIME, calculated_parameters, crossing_duration, default_fmu_path
from .variables import ModelVariables

# Record time (s) at which the first mass enters in the studies of the TAP017 EW record: its
# ground velocity peaks (0.21 m/s at 44.0 s) while the train is on the bridge.
RECORD_ENTRY_TIME = 42.5

ROOT = provenance.ROOT
KMH = 1 / 3.6
G = 9.81

MG1 = {"vehicle.nominalGap": 0.15}
MG2 = {"vehicle.nominalGap": 0.10}
VEHICLES = {"MG-1": MG1, "MG-2": MG2}

FULL_SPEEDS_KMH = list(range(150, 351, 5))  # section 6.3: 150-350 km/h by 5 km/h
QUICK_SPEEDS_KMH = [205, 218, 245, 300]


def parser(description):
    p = argparse.ArgumentParser(description=description, formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--out", default=os.path.join("out", "studies"), help="output folder (the study writes DIR/<name>/)")
    p.add_argument("--quick", action="store_true", help="a few speeds only (CI)")
    p.add_argument("--fmu", default=default_fmu_path(), help="MaglevBridge.fmu")
    p.add_argument("--jobs", type=int, default=2, help="worker processes, one FMU instance each")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    return p


def add_ground_options(p):
    g = p.add_argument_group("ground motion")
    g.add_argument("--record", default=default_record_path("TAP017-E.AT2"),
                   help="PEER .AT2/.VT2/.DT2 or two-column CSV (time s, displacement m)")
    g.add_argument("--baseline", default="none", choices=sorted(BASELINES),
                   help="baseline correction of the integrated displacement")
    g.add_argument("--scale", type=float, default=1.0, help="factor on the record")
    g.add_argument("--window", type=float, nargs=2, metavar=("T0", "T1"), default=None,
                   help="use only record times T0..T1 s (the ground rests before T0, holds after T1)")
    g.add_argument("--entry", default=str(RECORD_ENTRY_TIME),
                   help="record time (s) at which the first mass enters the bridge, or 'peak' to centre "
                        "the crossing on the peak ground velocity at each speed (default: 42.5 s, when "
                        "TAP017 EW's ground velocity peaks with the train on the bridge)")
    g.add_argument("--lead", type=float, default=20.0,
                   help="simulate from this many seconds before the entry (the bridge starts at rest then)")
    return p


PACKAGE_DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")  # the wheel's copy of data/


def default_record_path(name: str) -> str:
    """The record <name>: the installed package's copy, else data/<name> in the project, else
    ../shared/data/<name>."""
    for folder in (PACKAGE_DATA, os.path.join(ROOT, "data"), os.path.join(ROOT, "..", "shared", "data")):
        path = os.path.join(folder, name)
        if os.path.exists(path):
            return os.path.abspath(path)
    return os.path.join(ROOT, "data", name)


class Ground:
    """The ground record as the studies use it: displacement (m) in record time = simulation time."""

    def __init__(self, args):
        self.fmu = args.fmu
        raw = read_record(args.record)
        self.raw = raw
        record = displacement(raw, baseline=args.baseline)
        if args.scale != 1.0:
            record = record.scaled(args.scale)
        if args.window:
            record = record.window(*args.window)
        self.record = record
        self.entry_option = args.entry
        self.lead = args.lead
        listing = os.path.join(os.path.dirname(raw.source), "PROVENANCE.md")
        self.verified = os.path.exists(listing) and verify_provenance(raw, listing)
        self.baseline, self.scale, self.window = args.baseline, args.scale, args.window
        v = velocity(record)
        self.peak_velocity = float(np.max(np.abs(v.values)))
        self.peak_velocity_time = float(v.time[int(np.argmax(np.abs(v.values)))])
        self.peak_displacement = float(np.max(np.abs(record.values)))

    def entry_time(self, parameters):
        """Record time at which the first mass enters: --entry, or with 'peak' the time that centres
        the crossing of a train of `parameters` (as the FMU times it) on the peak ground velocity."""
        if self.entry_option == "peak":
            return entry_time_for_peak(self.record, crossing_duration(parameters, self.fmu))
        return float(self.entry_option)

    def start_time(self, entry):
        """Where a run starts: --lead s before the entry, not before the record."""
        return max(self.record.start, entry - self.lead)

    def provenance(self):
        """The record and the options that shaped it, for the CSV headers and summaries."""
        return {**self.record.provenance(), "record_sha256_listed_in_PROVENANCE.md": self.verified,
                "baseline": self.baseline, "scale": self.scale, "window": self.window or "whole record",
                "entry_time": self.entry_option, "lead_time_s": self.lead,
                "peak_ground_velocity_m_s": round(self.peak_velocity, 5),
                "peak_ground_velocity_time_s": round(self.peak_velocity_time, 3)}


def zero_ground(record: Record) -> Record:
    """The record's window at rest (zero displacement)."""
    return Record(record.title + " (zeroed)", record.dt, np.zeros_like(record.values), start=record.start,
                  kind="displacement")


class Study:
    """Output folder, provenance and writers of one study."""

    def __init__(self, name, args):
        self.name, self.args = name, args
        self.folder = os.path.join(args.out, name)
        os.makedirs(self.folder, exist_ok=True)
        self.env = provenance.environment(args.fmu)
        self.files = []
        self.summary = {"study": name, "quick": bool(args.quick), "fmu_guid": self.env["fmu_guid"]}

    def path(self, filename):
        return os.path.join(self.folder, filename)

    def csv(self, filename, columns, rows, **extra):
        path = provenance.write_csv(self.path(filename), columns, rows,
                                    {"study": self.name, **extra, **self.env})
        self.files.append(filename)
        return path

    def figure(self, fig, filename):
        fig.savefig(self.path(filename), dpi=110)
        import matplotlib.pyplot as plt

        plt.close(fig)
        self.files.append(filename)

    def finish(self):
        self.summary["files"] = self.files
        with open(self.path("summary.json"), "w", encoding="utf-8") as f:
            json.dump(self.summary, f, indent=2, sort_keys=True, default=float)
        return self.summary


def speeds(args):
    """The speeds (km/h) of a sweep: a few with --quick, else section 6.3's."""
    return QUICK_SPEEDS_KMH if args.quick else FULL_SPEEDS_KMH


def progress(args):
    """Whether to show progress bars."""
    return not args.no_progress


def failures(results):
    """Rows describing discarded runs: (tag, last successful time, message)."""
    return [(r.tag, r.failed_at, r.message) for r in results if not r.ok]


def setup_matplotlib():
    """pyplot on the Agg backend with the studies' figure style."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"figure.figsize": (8, 4.5), "axes.grid": True, "grid.alpha": 0.3, "font.size": 9,
                         "legend.fontsize": 8})
    return plt


RESULT_COLUMNS = ["train.maxAcceleration", "train.minGap", "train.maxGap", "train.maxControlEffort",
                  "train.maxActuatorEffort", "train.maxLevitationEffort", "train.accelerationExceedances",
                  "bridge.maxMidspanAcceleration", "bridge.maxBeamAcceleration"]


def crossing_cases(speeds_kmh, vehicles, configs, ground=None, entry=0.5, histories=(), history_every=1):
    """Cases for every (config, vehicle, speed). `configs` maps a label to (parameters, seismic):
    seismic cases get the ground record, all cases of a study share the same entry time and
    window (so a run without ground motion differs from its seismic twin only by the input)."""
    from .runner import Case

    cases = []
    for label, (parameters, seismic) in configs.items():
        for name in vehicles:
            for kmh in speeds_kmh:
                p = {**VEHICLES[name], **parameters, "train.speed": kmh / 3.6}
                if ground is not None:
                    t_entry = ground.entry_time(p)
                    start = ground.start_time(t_entry)
                else:
                    t_entry, start = entry, 0.0
                p[ENTRY_TIME] = t_entry
                cases.append(Case(p, start=start, ground=ground.record if (seismic and ground) else None,
                                  histories=histories, history_every=history_every,
                                  tag={"config": label, "vehicle": name, "speed_kmh": kmh}))
    return cases


def beam_peak(result):
    """The largest a_b,max of all stations."""
    return max(profile(result))


def result_rows(results):
    """CSV rows: config, vehicle, speed, status, discard time, then RESULT_COLUMNS."""
    rows = []
    for r in results:
        values = [r.values[c] for c in RESULT_COLUMNS[:-1]] + [beam_peak(r)]
        rows.append([r.tag.get("config", ""), r.tag.get("vehicle", ""), r.tag.get("speed_kmh", ""), r.status,
                     "" if r.ok else r.failed_at] + values)
    return rows


RESULT_HEADER = ["config", "vehicle", "speed_kmh", "status", "discarded_at_s"] + RESULT_COLUMNS


def series(results, config, vehicle, name):
    """(speeds, values) of one output over a sweep; NaN where the run was discarded."""
    picked = [r for r in results if r.tag.get("config") == config and r.tag.get("vehicle") == vehicle]
    picked.sort(key=lambda r: r.tag["speed_kmh"])
    speeds_ = np.array([r.tag["speed_kmh"] for r in picked], dtype=float)
    if name == "bridge.maxBeamAcceleration":
        values = np.array([beam_peak(r) if r.ok else np.nan for r in picked])
    else:
        values = np.array([r.values[name] if r.ok else np.nan for r in picked], dtype=float)
    return speeds_, values


def resonant_speeds(fmu_path, parameters=None):
    """(v_res1, v_res2) in km/h from the FMU's calculated parameters."""
    calculated = calculated_parameters(dict(parameters or {}), fmu_path)
    return calculated["train.resonantSpeed[1]"] * 3.6, calculated["train.resonantSpeed[2]"] * 3.6


def last_mass(fmu_path, parameters=None):
    """The number K of the train's last mass (outputs vehicle[K].*): train.cars x
    train.massesPerCar of `parameters`, else of the FMU's start values."""
    p = {**ModelVariables(fmu_path).parameter_starts(), **(parameters or {})}
    return int(p["train.cars"]) * int(p["train.massesPerCar"])


_STATION_MAXIMUM = re.compile(r"^bridge\.maxAcceleration\[(\d+)\]$")


def profile(result):
    """a_b,max at the bridge's stations, in station order: the FMU's bridge.maxAcceleration[j]."""
    found = sorted((int(m.group(1)), value) for name, value in result.values.items()
                   if (m := _STATION_MAXIMUM.match(name)))
    return np.array([value for _, value in found])


def stations(result):
    """x/L of the stations of `profile(result)`: j / (n + 1) for n stations, as the FMU's
    descriptions of bridge.maxAcceleration[j] place them."""
    n = len(profile(result))
    return np.arange(1, n + 1) / (n + 1)


def legend_below(ax, ncol=3):
    """A legend under the axes, so it hides no curve."""
    ax.legend(ncol=ncol, loc="upper center", bbox_to_anchor=(0.5, -0.14), fontsize=7, frameon=False)
