"""Parameter studies of MaglevBridge.fmu on Dask (dask.distributed): a study file, cases as Dask
tasks, results streamed to Parquet with provenance, resume, failures recorded.

A study is a TOML file (docs/DASK.md has the full reference, examples/dask/studies/ examples)::

    [study]
    name = "speeds"
    batch = 200              # results per Parquet part file (also flushed every 30 s)
    chunk = 1                # cases per Dask task

    [timing]                 # all optional
    step = 0.005             # communication step (s)
    start = 0.0              # default: max(record start, entry - lead), 0 without a record
    stop = 3.5               # default: the last mass leaves the bridge + tail
    tail = 0.5
    lead = 20.0

    [parameters]             # fixed values, by the names of modelDescription.xml
    "train.entryTime" = 0.3

    [grid]                   # a Cartesian product over any FMU parameter
    speed_kmh = [150, 200, 250]          # shorthand for train.speed = v / 3.6
    "control.constraints" = [false, true]

    [[configurations]]       # a list of parameter sets, crossed with the grid
    label = "MG-1"
    "vehicle.nominalGap" = 0.15

    [[records]]              # ground-motion records (none: no ground motion)
    name = "TAP017-E"
    path = "data/TAP017-E.AT2"           # relative to the study file, else to the project
    baseline = "none"                    # records.BASELINES
    shift = 0.0                          # simulation time = record time + shift
    window = [30.0, 70.0]                # optional: record times kept
    entry = 42.5                         # train.entryTime, or "peak" (crossing centred on the PGV)

    [ground]
    scales = [0.5, 1.0, 2.0]             # input scaling (factor on the displacement record)

    [irregularity]
    seeds = [1, 2, 3]                    # track.seed (and track.irregularity = true)

    [outputs]
    maxima = ["train.maxAcceleration", "train.minGap", "train.maxGap"]   # default: all
    histories = ["vehicle[1].gap"]       # full histories on request (list columns)
    history_every = 4

Cases are configurations x grid x records x scales x seeds. Each has a stable id, the first 16
hex digits of the sha256 of its parameters, record (name, file sha256, baseline, window, shift),
scale, seed and time window: a rerun into the same output folder skips every id already in its
Parquet parts, so an interrupted study resumes where it stopped.

On the workers (`run_chunk`), the FMU arrives once per worker (scattered bytes, so no shared
file system is needed), is extracted once per worker process into the worker's local directory,
and each worker thread keeps one `runner.FmuInstance` that it reuses with fmi2Reset. A case
that fails (a value refused by fmi2Set*, fmi2ExitInitializationMode refusing the parameters,
fmi2Discard or fmi2Error in a step, even a Python exception) becomes a row with its status and
message (the FMU's own log lines included); the study goes on.

Results go to OUT/parts/part-*.parquet, one file per batch, written atomically; OUT/study.toml
(and study.json) is the study as last run and OUT/runs.jsonl one line of provenance per run. `read_results(OUT)` reads
them back (pyarrow.dataset) with one row per case.
"""

from dataclasses import dataclass, field
import datetime
import hashlib
import itertools
import json
import os
import sys
import tempfile
import threading
import time
import tomllib
import traceback
import uuid

import numpy as np

from .records import G, BASELINES, displacement, entry_time_for_peak, read_record
from .runner import (CALCULATED, INTEGER_OUTPUTS, MAXIMA, STEP, TRAIN_DEFAULTS, Case, FmuInstance, crossing_window,
                     default_fmu_path, train_length)

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
RIDE_LIMIT = 0.05 * G  # m/s^2: the 0.05 g ride limit
ALL_MAXIMA = MAXIMA + CALCULATED + INTEGER_OUTPUTS
SPEED_KMH = "speed_kmh"  # study shorthand for train.speed in km/h
FLUSH_SECONDS = 30.0
PARTS = "parts"


class StudyError(ValueError):
    """A study file that cannot be run: names the file and what is wrong."""


# ---------------------------------------------------------------------------------------------
# The study file


@dataclass
class RecordSpec:
    name: str
    path: str
    baseline: str = "none"
    shift: float = 0.0
    window: tuple = None
    entry: object = None  # float, "peak" or None (then the case's train.entryTime)

    def key(self):
        return {"name": self.name, "path": os.path.basename(self.path), "baseline": self.baseline,
                "shift": self.shift, "window": list(self.window) if self.window else None}


@dataclass
class Study:
    name: str
    source: str  # the study file ("" when built from a dict)
    text: str  # its TOML text
    fmu: str
    parameters: dict
    grid: dict
    configurations: list
    records: list  # of RecordSpec; empty: no ground motion
    scales: list
    seeds: list  # None: not swept
    maxima: list
    histories: list
    history_every: int = 1
    step: float = STEP
    start: float = None
    stop: float = None
    tail: float = 0.5
    lead: float = 20.0
    batch: int = 200
    chunk: int = 1
    flush_seconds: float = FLUSH_SECONDS
    data: dict = field(default_factory=dict)  # the parsed study table

    def size(self):
        n = max(1, len(self.configurations))
        for values in self.grid.values():
            n *= len(values)
        n *= sum(len(self.scales) for _ in self.records) if self.records else 1
        return n * (len(self.seeds) if self.seeds else 1)


def _resolve(path, base):
    """A path relative to the study file's folder, else to the project root."""
    if os.path.isabs(path):
        return path
    for folder in (base, ROOT):
        candidate = os.path.join(folder, path)
        if os.path.exists(candidate):
            return os.path.abspath(candidate)
    return os.path.abspath(os.path.join(base, path))


def load_study(path, fmu=None) -> Study:
    """Reads a study TOML file (`fmu` overrides its [study] fmu)."""
    with open(path, "rb") as f:
        raw = f.read()
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except tomllib.TOMLDecodeError as e:
        raise StudyError(f"{path}: {e}") from None
    return parse_study(data, base=os.path.dirname(os.path.abspath(path)), source=os.path.abspath(path),
                       text=raw.decode("utf-8"), fmu=fmu)


_SECTIONS = {"study", "timing", "parameters", "grid", "configurations", "records", "ground", "irregularity",
             "outputs"}


def parse_study(data: dict, base=".", source="", text="", fmu=None) -> Study:
    where = source or "study"

    def fail(message):
        raise StudyError(f"{where}: {message}")

    unknown = set(data) - _SECTIONS
    if unknown:
        fail(f"unknown section(s) {sorted(unknown)}; expected {sorted(_SECTIONS)}")
    head = data.get("study", {})
    timing = data.get("timing", {})
    outputs = data.get("outputs", {})
    name = str(head.get("name") or (os.path.splitext(os.path.basename(source))[0] if source else "study"))
    fmu_path = fmu or (_resolve(head["fmu"], base) if "fmu" in head else default_fmu_path())
    grid = dict(data.get("grid", {}))
    for key, values in grid.items():
        if not isinstance(values, list) or not values:
            fail(f"[grid] {key!r} must be a non-empty list")
    configurations = list(data.get("configurations", []))
    for i, c in enumerate(configurations):
        if not isinstance(c, dict):
            fail(f"[[configurations]] entry {i + 1} must be a table")
    records = []
    for i, r in enumerate(data.get("records", [])):
        if "path" not in r:
            fail(f"[[records]] entry {i + 1} needs a path")
        baseline = r.get("baseline", "none")
        if baseline not in BASELINES:
            fail(f"[[records]] {r['path']}: baseline {baseline!r} is not one of {sorted(BASELINES)}")
        entry = r.get("entry")
        if entry is not None and entry != "peak" and not isinstance(entry, (int, float)):
            fail(f"[[records]] {r['path']}: entry must be a time (s) or \"peak\"")
        window = r.get("window")
        if window is not None and (not isinstance(window, list) or len(window) != 2):
            fail(f"[[records]] {r['path']}: window must be [t0, t1]")
        path = _resolve(r["path"], base)
        if not os.path.exists(path):
            from .studies import default_record_path

            path = default_record_path(os.path.basename(r["path"]))
        records.append(RecordSpec(name=str(r.get("name", os.path.splitext(os.path.basename(path))[0])), path=path,
                                  baseline=baseline, shift=float(r.get("shift", 0.0)),
                                  window=tuple(float(x) for x in window) if window else None,
                                  entry=float(entry) if isinstance(entry, (int, float)) else entry))
    names = [r.name for r in records]
    if len(set(names)) != len(names):
        fail(f"record names must be unique, found {names}")
    scales = [float(s) for s in data.get("ground", {}).get("scales", [1.0])]
    seeds = data.get("irregularity", {}).get("seeds")
    seeds = [int(s) for s in seeds] if seeds is not None else None
    maxima = list(outputs.get("maxima", ALL_MAXIMA))
    bad = [m for m in maxima if m not in ALL_MAXIMA]
    if bad:
        fail(f"[outputs] maxima {bad} are not crossing maxima or calculated parameters; "
             f"the choice is {ALL_MAXIMA} (other variables: histories)")
    study = Study(name=name, source=source, text=text, fmu=fmu_path, parameters=dict(data.get("parameters", {})),
                  grid=grid, configurations=configurations, records=records, scales=scales, seeds=seeds,
                  maxima=maxima, histories=list(outputs.get("histories", [])),
                  history_every=int(outputs.get("history_every", 1)), step=float(timing.get("step", STEP)),
                  start=None if timing.get("start") is None else float(timing["start"]),
                  stop=None if timing.get("stop") is None else float(timing["stop"]),
                  tail=float(timing.get("tail", 0.5)), lead=float(timing.get("lead", 20.0)),
                  batch=int(head.get("batch", 200)), chunk=int(head.get("chunk", 1)),
                  flush_seconds=float(head.get("flush_seconds", FLUSH_SECONDS)), data=data)
    if study.batch < 1 or study.chunk < 1:
        fail("[study] batch and chunk must be at least 1")
    return study


# ---------------------------------------------------------------------------------------------
# Cases


@dataclass
class CaseSpec:
    """One case as sent to a worker: plain data."""

    id: str
    index: int
    parameters: dict  # FMU name -> typed value
    label: str
    record: str  # record name, or None
    scale: float  # None without a record
    seed: int  # None when not swept nor set
    start: float
    stop: float
    step: float
    columns: dict = field(default_factory=dict)  # provenance columns of the row


def case_id(parameters, record_key, scale, seed, start, stop, step):
    """Stable id of a case: sha256 of its canonical JSON, 16 hex digits."""
    text = json.dumps({"parameters": parameters, "record": record_key, "scale": scale, "seed": seed,
                       "window": [start, stop, step]}, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


class Model:
    """What the client needs of modelDescription.xml: names, types, defaults, GUID."""

    def __init__(self, fmu_path):
        from fmpy import read_model_description

        self.path = fmu_path
        self.description = md = read_model_description(fmu_path)
        self.guid, self.version = md.guid, md.version or ""
        self.variables = {v.name: v for v in md.modelVariables}
        with open(fmu_path, "rb") as f:
            self.data = f.read()
        self.sha256 = hashlib.sha256(self.data).hexdigest()

    def typed(self, name, value, where):
        v = self.variables.get(name)
        if v is None:
            raise StudyError(f"{where}: MaglevBridge.fmu has no variable {name!r}")
        if v.causality not in ("parameter", "input"):
            raise StudyError(f"{where}: {name!r} is not a parameter (causality {v.causality})")
        if v.type == "Real":
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise StudyError(f"{where}: {name!r} is a Real, got {value!r}")
            return float(value)
        if v.type == "Integer":
            if isinstance(value, bool) or not isinstance(value, int):
                raise StudyError(f"{where}: {name!r} is an Integer, got {value!r}")
            return int(value)
        if v.type == "Boolean":
            if not isinstance(value, bool):
                raise StudyError(f"{where}: {name!r} is a Boolean, got {value!r}")
            return bool(value)
        raise StudyError(f"{where}: {name!r} has type {v.type}")

    def default(self, name):
        v = self.variables[name]
        if v.start is None:
            return None
        if v.type == "Real":
            return float(v.start)
        if v.type == "Integer":
            return int(v.start)
        if v.type == "Boolean":
            return str(v.start).lower() in ("true", "1")
        return v.start

    def arrow_type(self, name):
        import pyarrow as pa

        return {"Real": pa.float64(), "Integer": pa.int64(), "Boolean": pa.bool_()}.get(self.variables[name].type,
                                                                                      pa.string())


def _parameters(model, values, where):
    """FMU-typed parameters from a study table (speed_kmh -> train.speed; label dropped)."""
    out = {}
    for key, value in values.items():
        if key == "label":
            continue
        if key == SPEED_KMH:
            out["train.speed"] = model.typed("train.speed", float(value) / 3.6, where)
        else:
            out[key] = model.typed(key, value, where)
    return out


@dataclass
class LoadedRecord:
    spec: RecordSpec
    record: object  # records.Record, displacement in simulation time
    sha256: str
    pga_g: float  # peak ground acceleration of the unscaled record (g)
    key: dict = None


def load_record(spec: RecordSpec) -> LoadedRecord:
    raw = read_record(spec.path)
    d = displacement(raw, baseline=spec.baseline)
    if spec.window:
        d = d.window(*spec.window)
    if spec.shift:
        d = d.shifted(spec.shift)
    if raw.kind == "acceleration":
        a = raw.values if not spec.window else raw.window(*spec.window).values
    else:
        a = np.gradient(np.gradient(d.values, d.dt), d.dt)
    key = {**spec.key(), "sha256": raw.sha256}
    return LoadedRecord(spec=spec, record=d, sha256=raw.sha256, pga_g=float(np.max(np.abs(a)) / G), key=key)


def expand(study: Study, model: Model, records: dict) -> list:
    """The study's cases (CaseSpec), in a stable order, duplicates (same id) dropped."""
    where = study.source or study.name
    unknown = [n for n in study.histories if n not in model.variables]
    if unknown:
        raise StudyError(f"{where}: [outputs] histories {unknown}: MaglevBridge.fmu has no such variables")
    fixed = _parameters(model, study.parameters, f"{where} [parameters]")
    configs = study.configurations or [{}]
    grid_keys = list(study.grid)
    grid_points = list(itertools.product(*(study.grid[k] for k in grid_keys))) if grid_keys else [()]
    ground = [(records[r.name], s) for r in study.records for s in study.scales] if study.records else [(None, None)]
    seeds = study.seeds if study.seeds is not None else [None]
    cases, seen = [], set()
    for config, point, (rec, scale), seed in itertools.product(configs, grid_points, ground, seeds):
        p = dict(fixed)
        p.update(_parameters(model, config, f"{where} [[configurations]] {config.get('label', '')}"))
        p.update(_parameters(model, dict(zip(grid_keys, point)), f"{where} [grid]"))
        if seed is not None:
            p["track.seed"] = model.typed("track.seed", seed, f"{where} [irregularity]")
            if "track.irregularity" not in p:
                p["track.irregularity"] = True
        if rec is not None and "train.entryTime" not in p and rec.spec.entry is not None:
            if rec.spec.entry == "peak":
                q = {**TRAIN_DEFAULTS, **p}
                p["train.entryTime"] = float(entry_time_for_peak(rec.record, float(q["train.speed"]),
                                                                 float(q["bridge.span"]), train_length(q)))
            else:
                p["train.entryTime"] = float(rec.spec.entry)
        entry = float(p.get("train.entryTime", model.default("train.entryTime") or TRAIN_DEFAULTS["train.entryTime"]))
        if study.start is not None:
            start = study.start
        else:
            start = max(rec.record.start if rec is not None else 0.0, entry - study.lead, 0.0)
        stop = study.stop if study.stop is not None else crossing_window(p)[1] + study.tail
        if stop <= start:
            raise StudyError(f"{where}: a case ends (t = {stop} s) before it starts (t = {start} s)")
        record_key = rec.key if rec is not None else None
        cid = case_id(p, record_key, scale, seed, start, stop, study.step)
        if cid in seen:
            continue
        seen.add(cid)
        speed = float(p.get("train.speed", model.default("train.speed")))
        shown_seed = seed if seed is not None else (p.get("track.seed") if p.get("track.irregularity") else None)
        columns = {"label": str(config.get("label", "")), "record": rec.spec.name if rec else "none",
                   "record_file": os.path.basename(rec.spec.path) if rec else "",
                   "record_sha256": rec.sha256 if rec else "", "scale": scale,
                   "record_pga_g": rec.pga_g * scale if rec else 0.0, "seed": shown_seed,
                   SPEED_KMH: speed * 3.6, "start": start, "stop": stop, "step": study.step,
                   "parameters": json.dumps(p, sort_keys=True)}
        for name in ("vehicle.nominalGap", "control.gapBand"):
            columns[name] = float(p.get(name, model.default(name)))
        for name, value in p.items():
            columns[name] = value
        cases.append(CaseSpec(id=cid, index=len(cases), parameters=p, label=columns["label"],
                              record=rec.spec.name if rec else None, scale=scale, seed=shown_seed, start=start,
                              stop=stop, step=study.step, columns=columns))
    return cases


# ---------------------------------------------------------------------------------------------
# The worker side


class FmuBlob:
    """The FMU's bytes, scattered once to the workers."""

    def __init__(self, name, data, sha256):
        self.name, self.data, self.sha256 = name, data, sha256


_LOCK = threading.Lock()
_DIRS = {}  # sha256 -> unzipped FMU, per worker process
_THREAD = threading.local()  # .instances: sha256 -> FmuInstance, per worker thread
_STATS = {"extractions": 0, "instances": 0, "cases": 0}


def _local_directory():
    try:
        from distributed import get_worker

        return get_worker().local_directory
    except (ImportError, ValueError):
        return tempfile.gettempdir()


def _worker_name():
    try:
        from distributed import get_worker

        return str(get_worker().address)
    except (ImportError, ValueError):
        return f"pid{os.getpid()}"


def _unzipped(blob):
    from fmpy import extract

    with _LOCK:
        folder = _DIRS.get(blob.sha256)
        if folder is None:
            base = tempfile.mkdtemp(prefix="maglev_fmu_", dir=_local_directory())
            fmu_file = os.path.join(base, blob.name)
            with open(fmu_file, "wb") as f:
                f.write(blob.data)
            folder = extract(fmu_file, unzipdir=os.path.join(base, "unzipped"))
            _DIRS[blob.sha256] = folder
            _STATS["extractions"] += 1
        return folder


def _instance(blob):
    instances = getattr(_THREAD, "instances", None)
    if instances is None:
        instances = _THREAD.instances = {}
    inst = instances.get(blob.sha256)
    if inst is None:
        log = []

        def logger(status, category, message):
            if status > 0 and len(log) < 20:
                log.append(message)

        inst = FmuInstance(unzipdir=_unzipped(blob), name=f"maglev-{os.getpid()}-{threading.get_ident()}",
                           logger=logger)
        inst.log = log
        instances[blob.sha256] = inst
        with _LOCK:
            _STATS["instances"] += 1
    return inst


def _drop_instance(blob):
    inst = getattr(_THREAD, "instances", {}).pop(blob.sha256, None)
    if inst is not None:
        try:
            inst.close()
        except Exception:  # noqa: BLE001 - the instance is discarded anyway
            pass


def worker_stats():
    """This worker process's counters: FMU extractions, instances created, cases run."""
    with _LOCK:
        return {**_STATS, "pid": os.getpid()}


def _message(result_message, log):
    lines = [result_message] if result_message else []
    lines += [m for m in log if m and m not in lines]
    return "; ".join(lines)[:2000]


def _run_one(blob, records, spec, outputs):
    rec = records.get(spec.record) if spec.record else None
    ground = rec.record.scaled(spec.scale) if rec is not None and spec.scale != 1.0 else (rec.record if rec else None)
    case = Case(dict(spec.parameters), start=spec.start, stop=spec.stop, step=spec.step, ground=ground,
                histories=tuple(outputs["histories"]), history_every=outputs["history_every"])
    for attempt in (0, 1):
        inst = _instance(blob)
        inst.log.clear()
        try:
            result = inst.run(case, capture_errors=True)
        except Exception as e:  # noqa: BLE001 - a Python failure of one case is recorded, not raised
            _drop_instance(blob)
            return None, f"{type(e).__name__}: {e}; {traceback.format_exc(limit=3)}"
        message = _message(result.message, inst.log)
        if result.status == "fatal" or (not result.ok and "fmi2Reset" in result.message):
            _drop_instance(blob)  # the instance is unusable: a fresh one for the next case
            if attempt == 0 and "fmi2Reset" in result.message:
                continue  # the case itself never ran: run it again on a fresh instance
        return result, message
    return result, message


def run_chunk(blob, records, specs, outputs):
    """Runs the cases `specs` (CaseSpec) on this worker; returns one row (dict) per case."""
    rows = []
    worker = _worker_name()
    for spec in specs:
        result, message = _run_one(blob, records, spec, outputs)
        row = {"case_id": spec.id, "case_index": spec.index, "worker": worker,
               "finished": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="milliseconds"),
               **spec.columns}
        if result is None:
            row.update(status="error", message=message, failed_at=None, seconds=None)
            values = {}
        else:
            row.update(status=result.status, message=message, failed_at=result.failed_at, seconds=result.seconds)
            values = result.values
        for name in outputs["maxima"]:
            row[name] = values.get(name)
        if outputs["histories"]:
            hist = result.histories if result is not None else {}
            for name in ["time"] + list(outputs["histories"]):
                h = hist.get(name)
                row[f"history.{name}"] = None if h is None else np.asarray(h, dtype=float).tolist()
        row.update(_exceedance(row, values))
        rows.append(row)
        with _LOCK:
            _STATS["cases"] += 1
    return rows


def _exceedance(row, values):
    """Gap band and ride limit flags: a discarded crossing (gap closed, no convergence) exceeds
    both; a case that did not run has neither (null)."""
    status = row["status"]
    if status == "discard":
        return {"gap_band_exceeded": True, "ride_limit_exceeded": True}
    if status != "ok" or "train.minGap" not in values:
        return {"gap_band_exceeded": None, "ride_limit_exceeded": None}
    h0, dh = row["vehicle.nominalGap"], row["control.gapBand"]
    gap = bool(values["train.minGap"] < h0 - dh or values["train.maxGap"] > h0 + dh)
    return {"gap_band_exceeded": gap, "ride_limit_exceeded": bool(values["train.maxAcceleration"] > RIDE_LIMIT)}


# ---------------------------------------------------------------------------------------------
# Parquet output


def schema(study: Study, model: Model, cases):
    """One Arrow schema for every part of a study."""
    import pyarrow as pa

    fields = [("case_id", pa.string()), ("case_index", pa.int64()), ("study", pa.string()), ("status", pa.string()),
              ("message", pa.string()), ("failed_at", pa.float64()), ("seconds", pa.float64()),
              ("worker", pa.string()), ("finished", pa.string()), ("fmu_guid", pa.string()),
              ("fmu_version", pa.string()), ("fmu_sha256", pa.string()), ("label", pa.string()),
              ("record", pa.string()), ("record_file", pa.string()), ("record_sha256", pa.string()),
              ("scale", pa.float64()), ("record_pga_g", pa.float64()), ("seed", pa.int64()),
              (SPEED_KMH, pa.float64()), ("start", pa.float64()), ("stop", pa.float64()), ("step", pa.float64()),
              ("parameters", pa.string()), ("vehicle.nominalGap", pa.float64()), ("control.gapBand", pa.float64())]
    names = {n for n, _ in fields}
    swept = []
    for c in cases:
        for n in c.parameters:
            if n not in names and n not in swept:
                swept.append(n)
    fields += [(n, model.arrow_type(n)) for n in sorted(swept)]
    fields += [(n, pa.int64() if n in INTEGER_OUTPUTS else pa.float64()) for n in study.maxima]
    if study.histories:
        fields += [(f"history.{n}", pa.list_(pa.float64())) for n in ["time"] + study.histories]
    fields += [("gap_band_exceeded", pa.bool_()), ("ride_limit_exceeded", pa.bool_())]
    return pa.schema(fields)


def part_files(out):
    folder = os.path.join(out, PARTS)
    if not os.path.isdir(folder):
        return []
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".parquet"))


def _dataset(out):
    import pyarrow as pa
    import pyarrow.dataset as ds
    import pyarrow.parquet as pq

    files = part_files(out)
    if not files:
        return None
    schemas = [pq.read_schema(f) for f in files]
    return ds.dataset(files, format="parquet", schema=pa.unify_schemas(schemas, promote_options="permissive"))


def completed_ids(out, retry_failed=False):
    """Ids of the cases whose rows are in OUT/parts (whatever their status); with
    `retry_failed`, only those whose last row has status "ok" (the others run again)."""
    d = _dataset(out)
    if d is None:
        return set()
    table = d.to_table(columns=["case_id", "status"])
    last = dict(zip(table.column("case_id").to_pylist(), table.column("status").to_pylist()))
    return {cid for cid, status in last.items() if status == "ok" or not retry_failed}


def read_results(out, columns=None):
    """The study's results as one pyarrow Table, one row per case (the last written if a case
    appears twice), in case order."""
    import pyarrow as pa

    d = _dataset(out)
    if d is None:
        return None
    table = d.to_table()
    ids = table.column("case_id").to_pylist()
    last = {cid: i for i, cid in enumerate(ids)}
    if len(last) != len(ids):
        table = table.take(pa.array(sorted(last.values())))
    table = table.sort_by([("case_index", "ascending")]) if "case_index" in table.column_names else table
    if columns:
        table = table.select(columns)
    return table


class PartWriter:
    """Writes batches of rows as OUT/parts/part-<run>-<n>.parquet (tmp file, then rename)."""

    def __init__(self, out, schema_, metadata):
        self.folder = os.path.join(out, PARTS)
        os.makedirs(self.folder, exist_ok=True)
        self.schema = schema_.with_metadata({k: v.encode("utf-8") for k, v in metadata.items()})
        # Names sort in the order written (read_results keeps the last row of a case) and never clash.
        self.run = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%S%f") + "-" + uuid.uuid4().hex[:6]
        self.count = 0
        self.rows_written = 0

    def write(self, rows):
        import pyarrow as pa
        import pyarrow.parquet as pq

        if not rows:
            return None
        table = pa.Table.from_pylist(rows, schema=self.schema)
        name = f"part-{self.run}-{self.count:05d}.parquet"
        tmp = os.path.join(self.folder, f".{name}.tmp")
        pq.write_table(table, tmp, compression="zstd")
        os.replace(tmp, os.path.join(self.folder, name))
        self.count += 1
        self.rows_written += len(rows)
        return name


# ---------------------------------------------------------------------------------------------
# The client side


@dataclass
class RunSummary:
    out: str
    total: int  # cases in the study
    skipped: int  # already in the output
    submitted: int
    completed: int  # rows written by this run
    statuses: dict
    seconds: float
    interrupted: bool = False
    parts: list = field(default_factory=list)
    dashboard: str = ""

    @property
    def throughput(self):
        """Crossings per second of wall time in this run."""
        return self.completed / self.seconds if self.seconds > 0 else 0.0


def _environment(model, study):
    env = {"fmu": model.path, "fmu_guid": model.guid, "fmu_version": model.version, "fmu_sha256": model.sha256}
    try:
        from . import provenance

        full = provenance.environment(model.path)
        env.update({k: full[k] for k in ("project_commit", "python", "fmpy", "numpy", "platform", "created")})
    except Exception:  # noqa: BLE001 - provenance is best effort beyond the FMU's own
        pass
    import dask
    import distributed
    import pyarrow

    env.update({"dask": dask.__version__, "distributed": distributed.__version__, "pyarrow": pyarrow.__version__,
                "study": study.name, "study_file": study.source,
                "command": " ".join([os.path.basename(sys.argv[0])] + sys.argv[1:])})
    return env


def _check_output(out, model):
    """Refuses to resume into a folder holding another FMU's results."""
    d = _dataset(out)
    if d is None:
        return
    guids = set(d.to_table(columns=["fmu_guid"]).column("fmu_guid").to_pylist())
    if guids - {model.guid}:
        raise StudyError(f"{out} holds results of FMU GUID(s) {sorted(guids)}, this FMU is {model.guid}: "
                         "use another --out")


def local_cluster(workers=2, threads=1, dashboard=":8787", **kwargs):
    """A LocalCluster of `workers` processes with `threads` threads each. The worker processes
    ignore SIGINT (they inherit it ignored while they start), so that Ctrl-C reaches only the
    client, which writes what it has and closes the cluster."""
    import signal

    from distributed import LocalCluster

    main = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
    try:
        return LocalCluster(n_workers=workers, threads_per_worker=threads, processes=True,
                            dashboard_address=dashboard, **kwargs)
    finally:
        if main:
            signal.signal(signal.SIGINT, previous)


def run_study(study, out, client=None, scheduler=None, workers=2, threads=1, progress=True, limit=None,
              dashboard=":8787", on_row=None, log=print, retry_failed=False) -> RunSummary:
    """Runs the cases of `study` (a Study or a TOML path) not yet in `out`.

    `client`: a distributed.Client to use; else `scheduler` (an address) to connect to; else a
    LocalCluster of `workers` x `threads` made and closed here. `limit` runs at most that many
    of the remaining cases (a partial run). `retry_failed` runs again the cases whose last row
    is not "ok" (fmi2Error, fmi2Discard, a lost worker); their new rows supersede the old ones
    in `read_results`. `on_row(row)` is called on the client for each
    result (raise KeyboardInterrupt there to interrupt). Ctrl-C writes the results received so
    far and cancels the rest; rerunning resumes."""
    from distributed import Client, as_completed

    if not isinstance(study, Study):
        study = load_study(study)
    began = time.perf_counter()
    model = Model(study.fmu)
    loaded = {r.name: load_record(r) for r in study.records}
    cases = expand(study, model, loaded)
    os.makedirs(out, exist_ok=True)
    _check_output(out, model)
    done = completed_ids(out, retry_failed=retry_failed)
    pending = [c for c in cases if c.id not in done]
    if limit is not None:
        pending = pending[:max(0, int(limit))]
    env = _environment(model, study)
    for c in cases:
        c.columns.update(study=study.name, fmu_guid=model.guid, fmu_version=model.version, fmu_sha256=model.sha256)
    sch = schema(study, model, cases)
    if study.text:
        with open(os.path.join(out, "study.toml"), "w", encoding="utf-8") as f:
            f.write(study.text)
    with open(os.path.join(out, "study.json"), "w", encoding="utf-8") as f:
        json.dump({"study": study.data, "fmu": model.path, "fmu_guid": model.guid, "cases": len(cases)}, f, indent=1,
                  sort_keys=True, default=str)
    writer = PartWriter(out, sch, {"maglev.study": study.text or "", "maglev.environment": json.dumps(env)})
    summary = RunSummary(out=out, total=len(cases), skipped=len(cases) - len([c for c in cases if c.id not in done]),
                         submitted=len(pending), completed=0, statuses={}, seconds=0.0)
    log(f"study {study.name}: {len(cases)} cases, {summary.skipped} already in {out}, "
        f"{len(pending)} to run" + (f" (limit {limit})" if limit is not None else ""))
    if not pending:
        return summary
    own_cluster = own_client = None
    if client is None:
        if scheduler:
            client = own_client = Client(scheduler)
            summary.dashboard = client.dashboard_link
        else:
            own_cluster = local_cluster(workers, threads, dashboard=dashboard)
            client = own_client = Client(own_cluster)
            summary.dashboard = client.dashboard_link if dashboard else ""
    if summary.dashboard:
        log(f"Dask dashboard: {summary.dashboard}")
    bar = None
    buffer, futures = [], []
    last_flush = time.perf_counter()
    run_began = time.perf_counter()
    try:
        blob = client.scatter(FmuBlob(os.path.basename(model.path), model.data, model.sha256), broadcast=True,
                              hash=False)
        records = client.scatter(loaded, broadcast=True, hash=False) if loaded else {}  # name -> future
        outputs = {"maxima": study.maxima, "histories": study.histories, "history_every": study.history_every}
        chunks = [pending[i:i + study.chunk] for i in range(0, len(pending), study.chunk)]
        threads_total = max(1, sum(client.nthreads().values()))
        window = max(4, 4 * threads_total)
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=len(pending), desc=study.name, unit="case", mininterval=0.5, dynamic_ncols=True)
        next_chunk = iter(enumerate(chunks))
        token = uuid.uuid4().hex[:12]  # task keys unique to this run (a cancelled run's keys may linger)

        def submit(n):
            for _ in range(n):
                item = next(next_chunk, None)
                if item is None:
                    return
                i, chunk = item
                fut = client.submit(run_chunk, blob, records, chunk, outputs, key=f"maglev-{token}-{i}",
                                    pure=False, retries=1)
                futures.append(fut)
                queue.add(fut)

        queue = as_completed([])
        submit(window)
        for fut in queue:
            try:
                rows = fut.result()
            except Exception as e:  # noqa: BLE001 - a lost worker, a killed task: recorded per case
                chunk = _chunk_of(fut, chunks)
                rows = [_crash_row(spec, e) for spec in chunk]
            fut.release()
            submit(1)
            for row in rows:
                buffer.append(row)
                summary.completed += 1
                summary.statuses[row["status"]] = summary.statuses.get(row["status"], 0) + 1
                if on_row is not None:
                    on_row(row)
            if bar is not None:
                bar.update(len(rows))
                bar.set_postfix({k: v for k, v in sorted(summary.statuses.items())}, refresh=False)
            if len(buffer) >= study.batch or time.perf_counter() - last_flush > study.flush_seconds:
                for i in range(0, len(buffer), study.batch):
                    summary.parts.append(writer.write(buffer[i:i + study.batch]))
                buffer, last_flush = [], time.perf_counter()
    except KeyboardInterrupt:
        summary.interrupted = True
        log(f"\ninterrupted: writing the {len(buffer)} results received, cancelling the rest")
    finally:
        if buffer:
            summary.parts.append(writer.write(buffer))
        summary.completed = writer.rows_written
        if bar is not None:
            bar.close()
        pending_futures = [f for f in futures if not f.done()]
        if pending_futures:
            try:
                client.cancel(pending_futures)
            except Exception:  # noqa: BLE001 - the cluster may be going away already
                pass
        summary.seconds = time.perf_counter() - run_began
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()
    summary.seconds = summary.seconds or (time.perf_counter() - began)
    with open(os.path.join(out, "runs.jsonl"), "a", encoding="utf-8") as f:
        f.write(json.dumps({**env, "cases": summary.total, "skipped": summary.skipped, "submitted": summary.submitted,
                            "completed": summary.completed, "statuses": summary.statuses,
                            "seconds": round(summary.seconds, 3), "interrupted": summary.interrupted,
                            "parts": [p for p in summary.parts if p]}, sort_keys=True) + "\n")
    failed = {k: v for k, v in summary.statuses.items() if k != "ok"}
    log(f"study {study.name}: {summary.completed} cases in {summary.seconds:.1f} s "
        f"({summary.throughput:.1f} crossings/s)" + (f", not ok: {failed}" if failed else "")
        + (" - interrupted, rerun to resume" if summary.interrupted else ""))
    return summary


def _chunk_of(fut, chunks):
    index = int(str(fut.key).rsplit("-", 1)[1])
    return chunks[index]


def _crash_row(spec, error):
    row = {"case_id": spec.id, "case_index": spec.index, "worker": "", "status": "crashed",
           "message": f"{type(error).__name__}: {error}"[:2000], "failed_at": None, "seconds": None,
           "finished": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="milliseconds"),
           **spec.columns, "gap_band_exceeded": None, "ride_limit_exceeded": None}
    return row
