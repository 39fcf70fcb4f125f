"""The Dask sweep's command line (maglev_tools.sweep.cli; installed: maglev-bridge sweep)."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from maglev_tools.sweep.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
