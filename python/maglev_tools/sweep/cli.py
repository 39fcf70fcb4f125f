"""Runs a parameter study of MaglevBridge.fmu on Dask.

    maglev-bridge sweep STUDY.toml [--scheduler ADDR] [--out DIR] [--workers N]

Without --scheduler it starts a local cluster of N worker processes (one thread each unless
--threads) with the dashboard on --dashboard (default :8787); with --scheduler it connects to
an existing cluster, after checking that its scheduler and every worker import maglev_tools of
this version and open the FMU (docs/DASK.md installs the package on every node). Results go
to DIR/parts/*.parquet (default out/dask/<study name>); rerunning the same command resumes:
the cases already in DIR are skipped (--retry-failed runs the failed ones again). Ctrl-C writes
the results received and stops.
Plots: maglev-bridge sweep-plots DIR.
"""

import argparse
import os
import sys

from .cases import Model, expand, load_record
from .client import ClusterError, run_study
from .study import StudyError, load_study


def main(argv=None) -> int:
    """The command line (`maglev-bridge sweep`, examples/dask/sweep.py); returns the exit code."""
    p = argparse.ArgumentParser(prog="maglev-bridge sweep", description=__doc__.splitlines()[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("study", help="study TOML file")
    p.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler (tcp://host:8786)")
    p.add_argument("--out", default=None, help="output folder (default out/dask/<study name>)")
    p.add_argument("--workers", type=int, default=2, help="local cluster: worker processes")
    p.add_argument("--threads", type=int, default=1, help="local cluster: threads per worker (one FMU instance each)")
    p.add_argument("--dashboard", default=":8787", help="local cluster: dashboard address, or 'none'")
    p.add_argument("--fmu", default=None, help="MaglevBridge.fmu (default: the study's, else the project's)")
    p.add_argument("--limit", type=int, default=None, help="run at most N of the remaining cases")
    p.add_argument("--retry-failed", action="store_true",
                   help="run again the cases recorded as error or discard (e.g. after a lost worker)")
    p.add_argument("--dry-run", action="store_true", help="list the number of cases and stop")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = p.parse_args(argv)
    try:
        study = load_study(args.study, fmu=args.fmu)
        out = args.out or os.path.join("out", "dask", study.name)
        if args.dry_run:
            cases = expand(study, Model(study.fmu), {r.name: load_record(r) for r in study.records})
            print(f"study {study.name}: {len(cases)} cases -> {out}")
            return 0
        summary = run_study(study, out, scheduler=args.scheduler, workers=args.workers, threads=args.threads,
                            progress=not args.no_progress,
                            dashboard=None if args.dashboard.lower() == "none" else args.dashboard, limit=args.limit,
                            retry_failed=args.retry_failed)
    except (StudyError, ClusterError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 130 if summary.interrupted else 0


if __name__ == "__main__":
    sys.exit(main())
