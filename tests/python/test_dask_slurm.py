"""The SLURM recipe of docs/DASK.md without SLURM: dask-jobqueue's SLURMCluster with the
documented options writes the sbatch script; running that script with bash, as a node of the
allocation would, starts workers that join the cluster and run a study. What is not covered:
sbatch and the SLURM queue themselves."""

import os
import signal
import subprocess
import sys

import pytest

pytest.importorskip("dask_jobqueue")

from maglev_tools.sweep import client as sweep_client, parquet as sweep_parquet, study as sweep_study  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
# The package on the node: installed in the venv, or (a source checkout) python/ on the path.
PATH_EXPORT = [f"export PYTHONPATH={os.environ['PYTHONPATH']}"] if os.environ.get("PYTHONPATH") else []


def test_the_slurm_job_script_starts_workers_that_run_a_study(fmu, tmp_path):
    from dask_jobqueue import SLURMCluster
    from distributed import Client

    venv = os.path.dirname(os.path.dirname(sys.executable))
    cluster = SLURMCluster(
        queue="compute", account="my-project",
        cores=2, processes=2, memory="4GB",  # per job: 2 single-threaded worker processes
        walltime="00:10:00",
        local_directory="$TMPDIR",
        job_script_prologue=[f"source {venv}/bin/activate"] + PATH_EXPORT,
        scheduler_options={"host": "127.0.0.1", "dashboard_address": None},
    )
    try:
        script = cluster.job_script()
        for line in ["#SBATCH -p compute", "#SBATCH -A my-project", "#SBATCH --cpus-per-task=2",
                     "#SBATCH -t 00:10:00", f"source {venv}/bin/activate"] + PATH_EXPORT:
            assert line in script, script
        assert "--nworkers 2" in script and "--nthreads 1" in script and "tcp://127.0.0.1:" in script
        job = tmp_path / "job.sh"
        job.write_text(script, encoding="utf-8")
        node_tmp = tmp_path / "node-tmp"
        node_tmp.mkdir()
        # What sbatch would run on the node: a clean environment but for TMPDIR and HOME.
        env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp"), "TMPDIR": str(node_tmp),
               "MAGLEV_FMU": fmu}
        node = subprocess.Popen(["bash", str(job)], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True, start_new_session=True)
        try:
            with Client(cluster) as client:
                client.wait_for_workers(2, timeout=120)
                study = sweep_study.load_study(os.path.join(ROOT, "examples", "dask", "studies", "tiny.toml"), fmu=fmu)
                out = str(tmp_path / "out")
                summary = sweep_client.run_study(study, out, client=client, progress=False, log=lambda *a, **k: None)
                assert summary.completed == 12 and summary.statuses == {"ok": 12}
                # The workers extracted the FMU under the node's TMPDIR, as the recipe says.
                assert any("MaglevBridge" in name for _, _, files in os.walk(node_tmp) for name in files)
                assert sweep_parquet.read_results(out).num_rows == 12
        finally:
            os.killpg(node.pid, signal.SIGTERM)
            node.communicate(timeout=60)
    finally:
        cluster.close()
