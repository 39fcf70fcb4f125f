"""Runs every study of the paper and writes OUT/REPORT.md (maglev_tools.paper_studies.run_all).

Usage: python examples/studies/run_all.py [--out DIR] [--quick] [--jobs N] [--no-progress] [--fmu PATH],
or with the package installed: maglev-bridge study all [...] (one study: maglev-bridge study NAME)."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from maglev_tools.paper_studies.run_all import main  # noqa: E402

if __name__ == "__main__":
    main()
