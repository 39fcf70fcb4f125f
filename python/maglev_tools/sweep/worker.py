"""The worker side: the Dask task `run_chunk`, with the FMU extracted once per worker process
and one `runner.FmuInstance` per worker thread, reused with fmi2Reset."""

import datetime
import os
import tempfile
import threading
import traceback

import numpy as np

from ..records import G
from ..runner import Case, FmuInstance

RIDE_LIMIT = 0.05 * G  # m/s^2: the 0.05 g ride limit
# The contact columns of a row (runner.Contact.as_dict), null where no gap closed.
CONTACT_NONE = {"contact_time": None, "contact_mass": None, "contact_position": None, "contact_gap": None}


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
        inst = FmuInstance(unzipdir=_unzipped(blob), name=f"maglev-{os.getpid()}-{threading.get_ident()}")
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


def open_fmu(blob):
    """(True, the FMU's platform folder) when this worker extracts the scattered FMU and
    instantiates its binary (the instance is kept for the cases), else (False, why)."""
    try:
        _instance(blob)
        from fmpy import platform

        return True, f"binaries/{platform}"
    except Exception as e:  # noqa: BLE001 - the reason is the answer
        _drop_instance(blob)
        return False, f"{type(e).__name__}: {e}"


def _run_one(blob, records, spec, outputs):
    rec = records.get(spec.record) if spec.record else None
    ground = rec.record.scaled(spec.scale) if rec is not None and spec.scale != 1.0 else (rec.record if rec else None)
    case = Case(dict(spec.parameters), start=spec.start, stop=spec.stop, step=spec.step, ground=ground,
                histories=tuple(outputs["histories"]), history_every=outputs["history_every"])
    for attempt in (0, 1):
        inst = _instance(blob)
        try:
            result = inst.run(case, capture_errors=True)
        except Exception as e:  # noqa: BLE001 - a Python failure of one case is recorded, not raised
            _drop_instance(blob)
            return None, f"{type(e).__name__}: {e}; {traceback.format_exc(limit=3)}"
        message = result.message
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
        row.update(CONTACT_NONE)
        if result is None:
            row.update(status="error", message=message, failed_at=None, seconds=None)
            values = {}
        else:
            row.update(status=result.status, message=message, failed_at=result.failed_at, seconds=result.seconds)
            if result.contact is not None:
                row.update(result.contact.as_dict())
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
    """Gap band and ride limit flags: a crossing that ended in contact (a gap closed) or was
    discarded (no convergence) exceeds both; a case that did not run has neither (null)."""
    status = row["status"]
    if status in ("contact", "discard"):
        return {"gap_band_exceeded": True, "ride_limit_exceeded": True}
    if status != "ok" or "train.minGap" not in values:
        return {"gap_band_exceeded": None, "ride_limit_exceeded": None}
    h0, dh = row["vehicle.nominalGap"], row["control.gapBand"]
    gap = bool(values["train.minGap"] < h0 - dh or values["train.maxGap"] > h0 + dh)
    return {"gap_band_exceeded": gap, "ride_limit_exceeded": bool(values["train.maxAcceleration"] > RIDE_LIMIT)}
