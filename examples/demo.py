"""Main demo: MaglevBridge.fmu on the embedded default scenario with a record (maglev_tools.demo).

Usage: python examples/demo.py [FMU] [OUT] (default: target/fmu/MaglevBridge.fmu, out/demo), or
with the package installed: maglev-bridge demo OUT."""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
from maglev_tools.demo import write_demo  # noqa: E402

if __name__ == "__main__":
    write_demo(sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "target", "fmu", "MaglevBridge.fmu"),
               sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "out", "demo"))
