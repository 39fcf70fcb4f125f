"""The Dask sweep's standard plots (maglev_tools.sweep.plots; installed: maglev-bridge sweep-plots)."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from maglev_tools.sweep.plots import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
