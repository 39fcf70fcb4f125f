"""Runs every study of the paper and writes OUT/REPORT.md.

Usage: maglev-bridge study all, or python examples/studies/run_all.py [--out DIR] [--quick] [--jobs N] [--no-progress] [--fmu PATH]
(ground-motion options are passed on to the seismic studies: seismic.py, constraints.py, section_6_5.py,
converged.py, rail_seeds.py; vertical.py takes its own two El Centro components)."""

import argparse
import os
import sys
import time

from . import (constraints, converged, rail_seeds, report, section_6_5, seismic, speed_sweep, tables, tr06,
               vertical, ziegler_nichols)

STUDIES = [tables, tr06, ziegler_nichols, speed_sweep, seismic, constraints, section_6_5, converged, rail_seeds,
           vertical]
GROUND = (seismic, constraints, section_6_5, converged, rail_seeds)


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0], add_help=True)
    p.add_argument("--out", default=os.path.join("out", "studies"))
    known, _ = p.parse_known_args(argv)
    common = [a for a in argv]
    # Options meant for the ground-motion studies only.
    ground_only = {"--record", "--baseline", "--scale", "--window", "--entry", "--lead"}
    plain, i = [], 0
    while i < len(common):
        if common[i] in ground_only:
            i += 3 if common[i] == "--window" else 2
            continue
        plain.append(common[i])
        i += 1
    began = time.perf_counter()
    for study in STUDIES:
        t0 = time.perf_counter()
        study.main(common if study in GROUND else plain)
        print(f"[{study.NAME}: {time.perf_counter() - t0:.1f} s]\n")
    print(f"wrote {report.write_report(known.out)} ({time.perf_counter() - began:.1f} s in all)")


if __name__ == "__main__":
    main()
