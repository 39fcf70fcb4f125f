"""The suite runs against the installed maglev-bridge package (scripts/test.sh installs the wheel
into a fresh virtual environment and sets MAGLEV_INSTALLED=1: a file missing from the package
fails a test). Without that variable and without the package installed, it runs on the source
tree (python/ on the path, the FMUs of target/fmu), as a developer's checkout does."""

import os
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SOURCE = os.path.join(ROOT, "python")

if os.environ.get("MAGLEV_INSTALLED"):
    import maglev_tools

    assert not os.path.abspath(maglev_tools.__file__).startswith(SOURCE + os.sep), (
        f"MAGLEV_INSTALLED is set but maglev_tools comes from the source tree ({maglev_tools.__file__})")
else:
    try:
        import maglev_tools  # noqa: F401 - an installed package is used as it is
    except ImportError:
        sys.path.insert(0, SOURCE)
        # Subprocesses (the command line, Dask workers started by hand) find it the same way.
        os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (SOURCE, os.environ.get("PYTHONPATH")) if p)


@pytest.fixture(scope="session")
def fmu():
    """MaglevBridge.fmu (FMI 2.0): $MAGLEV_FMU, else the package's (maglev_tools.fmu_path)."""
    from maglev_tools import fmu_path

    path = os.environ.get("MAGLEV_FMU") or fmu_path("MaglevBridge", "2.0", must_exist=False)
    assert os.path.exists(path), f"{path} is missing: run `cargo run --release -p fmu_build`"
    return path


@pytest.fixture(scope="session")
def record():
    from maglev_tools.records import displacement, read_at2
    from maglev_tools.studies import default_record_path

    return displacement(read_at2(default_record_path("TAP017-E.AT2")))
