"""The Dask sweep runner (maglev_tools.sweep) on a local cluster of two worker processes:
a small study with provenance, an interruption and resume, failing cases, the CLI and plots.

The studies are tiny (short windows: the train enters at 0.3 s, the run stops at 3.5 s, the
ground record shifted so that its strong part falls in the window), so that the whole module
takes well under a minute on two shared cores."""

import glob
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

pytest.importorskip("distributed")
pytest.importorskip("pyarrow")

from maglev_tools.sweep import cases as sweep_cases, client as sweep_client, parquet as sweep_parquet  # noqa: E402
from maglev_tools.sweep import study as sweep_study, worker as sweep_worker  # noqa: E402
from maglev_tools.runner import Case, FmuInstance  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SHORT = """
[study]
name = "{name}"
batch = {batch}

[timing]
start = 0.0
stop = 3.5

[parameters]
"train.entryTime" = 0.3
"""
RECORD = """
[[records]]
name = "TAP017-E"
path = "data/TAP017-E.AT2"
shift = -40.0
"""


@pytest.fixture(scope="module")
def client():
    from distributed import Client

    cluster = sweep_client.local_cluster(workers=2, threads=1, dashboard=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def study_file(tmp_path, name, body, batch=4):
    path = tmp_path / f"{name}.toml"
    path.write_text(SHORT.format(name=name, batch=batch) + body, encoding="utf-8")
    return str(path)


def quiet(*_args, **_kwargs):
    pass


def stats(client):
    return client.run(sweep_worker.worker_stats)


def test_example_studies_parse_and_expand(fmu):
    model = sweep_cases.Model(fmu)
    for path in sorted(glob.glob(os.path.join(ROOT, "examples", "dask", "studies", "*.toml"))):
        study = sweep_study.load_study(path, fmu=fmu)
        cases = sweep_cases.expand(study, model, {r.name: sweep_cases.load_record(r) for r in study.records})
        assert len(cases) == study.size(), path
        assert len({c.id for c in cases}) == len(cases)


def test_case_ids_are_stable_and_depend_on_what_is_simulated(fmu, tmp_path):
    model = sweep_cases.Model(fmu)
    body = '[grid]\nspeed_kmh = [150, 250]\n[[configurations]]\nlabel = "a"\n"vehicle.nominalGap" = 0.15\n' + RECORD
    path = study_file(tmp_path, "ids", body)

    def ids(text_path):
        study = sweep_study.load_study(text_path, fmu=fmu)
        records = {r.name: sweep_cases.load_record(r) for r in study.records}
        return [c.id for c in sweep_cases.expand(study, model, records)]

    first = ids(path)
    assert first == ids(path) and len(set(first)) == 2
    relabelled = study_file(tmp_path, "ids2", body.replace('label = "a"', 'label = "b"'))
    assert ids(relabelled) == first  # a label is not part of the simulation
    rescaled = study_file(tmp_path, "ids3", body + "[ground]\nscales = [2.0]\n")
    assert not set(ids(rescaled)) & set(first)
    with pytest.raises(sweep_study.StudyError, match="is a Real"):
        bad = study_file(tmp_path, "bad", '[grid]\n"train.speed" = ["fast"]\n')
        sweep_cases.expand(sweep_study.load_study(bad, fmu=fmu), model, {})
    with pytest.raises(sweep_study.StudyError, match="no variable"):
        misspelt = study_file(tmp_path, "bad2", '[grid]\n"train.sped" = [1.0]\n')
        sweep_cases.expand(sweep_study.load_study(misspelt, fmu=fmu), model, {})


def test_a_small_study_on_two_workers_streams_parquet_with_provenance(fmu, client, tmp_path):
    body = ('[grid]\nspeed_kmh = [150, 218, 300]\n"control.constraints" = [false, true]\n' + RECORD +
            '[outputs]\nhistories = ["vehicle[1].gap"]\nhistory_every = 10\n')
    path = study_file(tmp_path, "small", body, batch=4)
    out = str(tmp_path / "out")
    before = stats(client)
    summary = sweep_client.run_study(path, out, client=client, progress=False, log=quiet)
    assert summary.completed == 6 and summary.statuses == {"ok": 6} and not summary.interrupted
    assert len(sweep_parquet.part_files(out)) == 2  # batches of 4: 4 + 2
    table = sweep_parquet.read_results(out)
    assert table.num_rows == 6
    rows = table.to_pylist()
    model = sweep_cases.Model(fmu)
    for row in rows:
        assert row["fmu_guid"] == model.guid and row["fmu_version"] == model.version
        assert row["fmu_sha256"] == model.sha256 and row["record"] == "TAP017-E" and len(row["record_sha256"]) == 64
        assert json.loads(row["parameters"])["train.speed"] == pytest.approx(row["speed_kmh"] / 3.6)
        assert row["status"] == "ok" and row["message"] == ""
        assert len(row["history.time"]) == len(row["history.vehicle[1].gap"]) == 70  # 700 steps / 10
        assert row["ride_limit_exceeded"] == (row["train.maxAcceleration"] > sweep_worker.RIDE_LIMIT)
    # The workers extracted the FMU at most once each, kept one instance each, and ran all cases.
    after = stats(client)
    ran = {w: after[w]["cases"] - before.get(w, {}).get("cases", 0) for w in after}
    assert sum(ran.values()) == 6
    assert all(s["extractions"] <= 1 and s["instances"] <= 1 for s in after.values())
    # A row equals the same case run directly on a fresh instance (reuse with fmi2Reset is exact).
    row = rows[3]
    record = sweep_cases.load_record(sweep_study.load_study(path, fmu=fmu).records[0]).record
    with FmuInstance(fmu) as fresh:
        direct = fresh.run(Case(json.loads(row["parameters"]), start=0.0, stop=3.5, ground=record))
    assert row["train.maxAcceleration"] == direct["train.maxAcceleration"]
    assert row["train.minGap"] == direct["train.minGap"]


def test_an_interrupted_study_resumes_and_runs_each_case_once(fmu, client, tmp_path):
    path = study_file(tmp_path, "resume", '[grid]\nspeed_kmh = [150, 175, 200, 225, 250, 275, 300, 325]\n', batch=2)
    out = str(tmp_path / "out")
    # 1: a partial run (limit), 2: interrupted from the result callback, 3: the rest.
    first = sweep_client.run_study(path, out, client=client, progress=False, limit=3, log=quiet)
    assert first.completed == 3 and len(sweep_parquet.completed_ids(out)) == 3

    seen = []

    def interrupt(row):
        seen.append(row["case_id"])
        if len(seen) == 2:
            raise KeyboardInterrupt

    second = sweep_client.run_study(path, out, client=client, progress=False, on_row=interrupt, log=quiet)
    assert second.interrupted and second.skipped == 3 and second.completed == 2
    done = sweep_parquet.completed_ids(out)
    assert len(done) == 5 and set(seen) <= done

    ran = []
    third = sweep_client.run_study(path, out, client=client, progress=False, on_row=lambda r: ran.append(r["case_id"]),
                                   log=quiet)
    assert third.skipped == 5 and third.completed == 3 and not set(ran) & done
    table = sweep_parquet.read_results(out)
    raw = sweep_parquet.dataset(out).to_table(columns=["case_id"]).column("case_id").to_pylist()
    assert table.num_rows == 8 and len(raw) == 8 and len(set(raw)) == 8  # every case exactly once
    assert sorted(table.column("speed_kmh").to_pylist()) == pytest.approx([150, 175, 200, 225, 250, 275, 300, 325])
    with open(os.path.join(out, "runs.jsonl"), encoding="utf-8") as f:
        runs = [json.loads(line) for line in f]
    assert [r["completed"] for r in runs] == [3, 2, 3] and runs[1]["interrupted"]
    # Nothing left: no cluster work at all.
    assert sweep_client.run_study(path, out, client=client, progress=False, log=quiet).submitted == 0


def test_failing_cases_are_recorded_and_the_study_goes_on(fmu, client, tmp_path):
    body = ('[[configurations]]\nlabel = "ok"\n'
            '[[configurations]]\nlabel = "h0 below its min"\n"vehicle.nominalGap" = -1.0\n'
            '[[configurations]]\nlabel = "band wider than h0"\n"control.gapBand" = 0.5\n'
            + RECORD + '[ground]\nscales = [1.0, 60.0]\n')
    out = str(tmp_path / "out")
    summary = sweep_client.run_study(study_file(tmp_path, "failing", body), out, client=client, progress=False,
                                     log=quiet)
    assert summary.completed == 6
    rows = {(r["label"], r["scale"]): r for r in sweep_parquet.read_results(out).to_pylist()}
    assert rows[("ok", 1.0)]["status"] == "ok"
    violent = rows[("ok", 60.0)]  # the gap closes: fmi2Discard at the last accepted step, a contact
    assert violent["status"] == "contact" and 0.0 < violent["failed_at"] < 3.5
    assert "discard" in violent["message"] and violent["gap_band_exceeded"] is True
    assert "touched the guideway" in violent["message"] and 1 <= violent["contact_mass"] <= 8
    # The contact lies inside the step the FMU refused, at the mass's place on the span then.
    assert violent["failed_at"] < violent["contact_time"] <= violent["failed_at"] + violent["step"]
    assert violent["contact_gap"] <= 0.0 and 0.0 <= violent["contact_position"] <= 80.0
    assert rows[("ok", 1.0)]["contact_time"] is None
    for scale in (1.0, 60.0):
        bad = rows[("h0 below its min", scale)]  # fmi2Error on fmi2SetReal
        assert bad["status"] == "error" and "fmi2SetReal" in bad["message"]
        assert "vehicle.nominalGap" in bad["message"] and bad["train.maxAcceleration"] is None
        band = rows[("band wider than h0", scale)]  # fmi2Error on fmi2ExitInitializationMode
        assert band["status"] == "error" and "control.gapBand" in band["message"]
        assert band["gap_band_exceeded"] is None
    # The failures left the workers' instances usable: a rerun of the good case gives the same.
    with FmuInstance(fmu) as fresh:
        record = sweep_cases.load_record(sweep_study.RecordSpec("TAP017-E", os.path.join(ROOT, "data", "TAP017-E.AT2"),
                                              shift=-40.0)).record
        direct = fresh.run(Case({"train.entryTime": 0.3}, start=0.0, stop=3.5, ground=record))
    assert rows[("ok", 1.0)]["train.maxAcceleration"] == direct["train.maxAcceleration"]
    # A resume skips every recorded case; --retry-failed runs the five failures again, and their
    # new rows (the same failures: they are deterministic) supersede the old ones.
    again = study_file(tmp_path, "failing", body)
    assert sweep_client.run_study(again, out, client=client, progress=False, log=quiet).submitted == 0
    retried = sweep_client.run_study(again, out, client=client, progress=False, log=quiet, retry_failed=True)
    assert retried.submitted == 5 and retried.statuses == {"contact": 1, "error": 4}
    table = sweep_parquet.read_results(out)
    assert table.num_rows == 6 and sorted(table.column("status").to_pylist()) == sorted(
        r["status"] for r in rows.values())
    assert len(sweep_parquet.completed_ids(out, retry_failed=True)) == 1


def test_the_cli_stopped_by_ctrl_c_resumes_and_plots(fmu, tmp_path):
    speeds = ", ".join(str(v) for v in range(150, 351, 5))  # 41 speeds x 2 scales = 82 short crossings
    path = study_file(tmp_path, "cli", f"[grid]\nspeed_kmh = [{speeds}]\n" + RECORD + "[ground]\nscales = [1.0, 2.0]\n",
                      batch=5)
    out = str(tmp_path / "out")
    env = {**os.environ, "MAGLEV_FMU": fmu}
    cmd = [sys.executable, "-m", "maglev_tools.cli", "sweep", path, "--out", out, "--workers", "2",
           "--dashboard", "none", "--no-progress"]
    # Ctrl-C as soon as the first batch is on disk (SIGINT restored: a background job may inherit it ignored).
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=str(tmp_path),
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 60
    while not sweep_parquet.part_files(out) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    assert "82 cases, 0 already" in stdout, stderr[-3000:]
    written = len(sweep_parquet.completed_ids(out))
    print(f"Ctrl-C: exit {proc.returncode}, {written} of 82 cases written")
    if proc.returncode == 130:  # interrupted (else it finished first: then nothing is left to resume)
        assert "interrupted" in stdout and 5 <= written < 82
    else:
        assert proc.returncode == 0 and written == 82, stderr[-3000:]
    again = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=env, cwd=str(tmp_path))
    assert again.returncode == 0, again.stderr[-3000:]
    assert f"82 cases, {written} already in" in again.stdout and f"{82 - written} to run" in again.stdout
    raw = sweep_parquet.dataset(out).to_table(columns=["case_id"]).column("case_id").to_pylist()
    assert len(raw) == len(set(raw)) == 82  # every case once
    plots = subprocess.run([sys.executable, "-m", "maglev_tools.cli", "sweep-plots", out],
                           capture_output=True, text=True, timeout=120, env=env)
    assert plots.returncode == 0, plots.stderr[-3000:]
    for name in ("peak_acceleration.png", "exceedance.png", "exceedance.csv", "contacts.csv"):
        assert os.path.getsize(os.path.join(out, name)) > 0
    shares = np.genfromtxt(os.path.join(out, "exceedance.csv"), delimiter=",", names=True, dtype=None,
                           encoding="utf-8")
    assert len(shares) == 2 * 41 * 2  # 2 limits x 41 speeds x 2 intensities


def test_a_cluster_of_another_version_is_refused_before_any_case(fmu, client, tmp_path, monkeypatch):
    # The client's version as another release would have it: the scheduler (in this process) and
    # both workers import maglev_tools of this one, so the check names all three.
    monkeypatch.setattr(sweep_client, "__version__", "0.0.0-other")
    path = study_file(tmp_path, "refused", "[grid]\nspeed_kmh = [150, 200]\n")
    ran = []
    with pytest.raises(sweep_client.ClusterError) as refused:
        sweep_client.run_study(path, str(tmp_path / "out"), client=client, progress=False, log=quiet,
                               on_row=ran.append)
    message = str(refused.value)
    print(message)
    assert "nothing was submitted" in message and message.count("the client has 0.0.0-other") == 3
    assert "scheduler tcp://" in message and message.count("worker tcp://") == 2 and not ran
    assert sweep_parquet.part_files(str(tmp_path / "out")) == []


def test_the_cluster_check_opens_the_fmu_on_every_worker(fmu, client):
    model = sweep_cases.Model(fmu)
    blob = client.scatter(sweep_worker.FmuBlob(os.path.basename(fmu), model.data, model.sha256), broadcast=True,
                          hash=False)
    opened = sweep_client.check_cluster(client, blob)
    assert sorted(opened) == sorted(client.scheduler_info(n_workers=-1)["workers"]) and len(opened) == 2
    assert set(opened.values()) == {"binaries/linux64"}
