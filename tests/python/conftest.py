import os
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "python"))


@pytest.fixture(scope="session")
def fmu():
    """The packaged FMU (scripts/test.sh builds it with fmu_build first)."""
    path = os.environ.get("MAGLEV_FMU", os.path.join(ROOT, "target", "fmu", "MaglevBridge.fmu"))
    assert os.path.exists(path), f"{path} is missing: run `cargo run --release -p fmu_build`"
    return path


@pytest.fixture(scope="session")
def record():
    from maglev_tools.records import displacement, read_at2

    return displacement(read_at2(os.path.join(ROOT, "data", "TAP017-E.AT2")))
