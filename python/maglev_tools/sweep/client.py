"""The client side: `run_study` submits a study's pending cases to a Dask cluster (a local one
unless told otherwise), streams the rows to Parquet and records the run's provenance."""

from dataclasses import dataclass, field
import datetime
import json
import os
import sys
import threading
import time
import uuid

from .. import __version__
from .cases import Model, expand, load_record, recorded_maxima
from .parquet import PartWriter, completed_ids, dataset, schema
from .study import Study, StudyError, load_study
from .worker import FmuBlob, open_fmu, run_chunk


class ClusterError(RuntimeError):
    """A cluster that cannot run a study: one message naming each node and what it lacks."""


# Runs on the scheduler and on every worker before anything of the package is sent there. Built
# from source in a module of its own, so that it is pickled by value (cloudpickle): unpickling it
# needs nothing of maglev_tools, whose absence it reports.
_PROBE_SOURCE = """
def probe():
    import sys
    try:
        import maglev_tools
    except Exception as error:
        return {"error": f"cannot import maglev_tools ({type(error).__name__}: {error})",
                "python": sys.executable}
    return {"version": getattr(maglev_tools, "__version__", "unknown"), "python": sys.executable}
"""


def _probe():
    namespace = {"__name__": "maglev_cluster_probe"}
    exec(_PROBE_SOURCE, namespace)  # noqa: S102 - our own constant source, see above
    return namespace["probe"]


def _node_problem(answer: dict):
    if "error" in answer:
        return f"{answer['error']} (python {answer['python']})"
    if answer["version"] != __version__:
        return f"maglev_tools {answer['version']}, the client has {__version__} (python {answer['python']})"
    return None


def check_cluster(client, blob=None) -> dict:
    """Checks that the scheduler and every worker of `client`'s cluster import maglev_tools of
    this version and, given the scattered FMU `blob`, that every worker opens the FMU (extracts
    it and instantiates its binary); raises ClusterError naming every node that cannot, before
    any case is submitted. Returns {worker address: the FMU's platform folder} when it passes."""
    problems = []
    probe = _probe()
    try:
        answer = client.run_on_scheduler(probe)
    except Exception as error:  # noqa: BLE001 - whatever the scheduler answers, it is the message
        answer = {"error": f"cannot run a check ({type(error).__name__}: {error})", "python": "?"}
    problem = _node_problem(answer)
    if problem:
        problems.append(f"scheduler {client.scheduler.address}: {problem}")
    workers = sorted(client.scheduler_info(n_workers=-1)["workers"])
    if not workers:
        problems.append(f"scheduler {client.scheduler.address}: no workers")
    answers = client.run(probe, workers=workers) if workers else {}
    importing = []
    for address in workers:
        problem = _node_problem(answers.get(address, {"error": "no answer", "python": "?"}))
        if problem:
            problems.append(f"worker {address}: {problem}")
        else:
            importing.append(address)
    opened = {}
    if blob is not None and not problems:
        futures = {a: client.submit(open_fmu, blob, workers=[a], allow_other_workers=False, pure=False,
                                    key=f"maglev-check-{uuid.uuid4().hex[:12]}") for a in importing}
        for address, future in futures.items():
            ok, detail = future.result()
            if ok:
                opened[address] = detail
            else:
                problems.append(f"worker {address}: cannot open the FMU ({detail})")
    if problems:
        raise ClusterError(f"the cluster cannot run this study, nothing was submitted: {'; '.join(problems)}. "
                           f"Install maglev-bridge {__version__} (the same wheel) on the scheduler and every worker "
                           "(docs/DASK.md)")
    return opened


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
        from .. import provenance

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
    d = dataset(out)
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
        check_cluster(client)  # before anything of the package reaches the cluster
        blob = client.scatter(FmuBlob(os.path.basename(model.path), model.data, model.sha256), broadcast=True,
                              hash=False)
        check_cluster(client, blob)
        records = client.scatter(loaded, broadcast=True, hash=False) if loaded else {}  # name -> future
        outputs = {"maxima": recorded_maxima(study, model), "histories": study.histories,
                   "history_every": study.history_every}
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
    if summary.statuses.get("contact"):
        log(f"  contact: {summary.statuses['contact']} crossings ended with a magnet on the guideway (a gap "
            f"closed); their time, mass and position are the contact_* columns (sweep-plots: contacts.csv)")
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
