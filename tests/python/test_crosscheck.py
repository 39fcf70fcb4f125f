"""FMI checkers report nothing, and the FMI Cross-Check artifacts of the default scenario
(examples/crosscheck/make_crosscheck.py) pass fmpy's cross-check and repository validation,
read from the marker files they write (both exit 0 either way). A corrupted reference must
turn the cross-check's marker to failed, and a false "passed" claim for it must fail the
repository validation, so the markers are known to mean something."""

import glob
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "examples", "crosscheck"))

import make_crosscheck as X  # noqa: E402
import scenario as S  # noqa: E402

FMUS = [S.BRIDGE_FMU, S.GROUND_FMU]


def _bin(name):
    """The tool beside this Python, else the one on PATH (a suite venv that shares .venv's packages)."""
    beside = os.path.join(os.path.dirname(sys.executable), name)
    return beside if os.path.exists(beside) else shutil.which(name)


@pytest.mark.parametrize("fmu", FMUS, ids=os.path.basename)
def test_fmpy_validate_reports_nothing(fmu):
    done = subprocess.run([_bin("fmpy"), "validate", fmu], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.strip() == "No problems found."


@pytest.mark.parametrize("fmu", FMUS, ids=os.path.basename)
def test_fmutool_check_reports_nothing(fmu):
    done = subprocess.run([_bin("fmutool"), "-input", fmu, "-check"], capture_output=True, text=True)
    text = done.stdout + done.stderr
    assert done.returncode == 0, text
    assert "This FMU seems to be compliant with FMI-2.0." in text
    assert "No semantic error against the FMI-2 standard." in text
    assert not [line for line in text.splitlines() if line.startswith(("ERROR", "WARNING"))], text


def _markers(out):
    return sorted(os.path.relpath(p, out) for name in ("passed", "failed", "rejected")
                  for p in glob.glob(os.path.join(out, "**", name), recursive=True))


@pytest.fixture(scope="module")
def crosscheck(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("crosscheck"))
    subprocess.run([sys.executable, os.path.join(ROOT, "examples", "crosscheck", "make_crosscheck.py"), out],
                   check=True, capture_output=True)
    return out


def test_the_layout_is_the_cross_check_rules(crosscheck):
    folders = glob.glob(os.path.join(crosscheck, "fmus", "2.0", "cs", "linux64", "*", "*", "MaglevBridge"))
    assert len(folders) == 1
    files = set(os.listdir(folders[0]))
    assert {"MaglevBridge.fmu", "MaglevBridge_ref.csv", "MaglevBridge_in.csv", "MaglevBridge_ref.opt",
            "ReadMe.md", "LICENSE.txt"} <= files
    for name in files - {"MaglevBridge.fmu"}:
        assert os.path.getsize(os.path.join(folders[0], name)) < 1e6  # the rules' CSV limit
    reference = S.read_csv(os.path.join(folders[0], "MaglevBridge_ref.csv"))
    stop = float(read_model_description(S.BRIDGE_FMU, validate=False).defaultExperiment.stopTime)
    assert len(reference) <= 1000 and reference["time"][0] == 0.0 and abs(reference["time"][-1] - stop) < 1e-9


def test_fmpy_cross_check_passes(crosscheck):
    markers = _markers(crosscheck)
    print("markers:", markers)
    assert "results/2.0/cs/linux64/FMPy/0.3.32/maglev_bridge/0.1.0/MaglevBridge/passed" in markers
    assert "validation/passed" in markers
    assert not [m for m in markers if m.endswith(("failed", "rejected"))]
    with open(os.path.join(crosscheck, "validation", "problems.txt")) as f:
        assert f.readline().strip() == "1 FMUs, 1 results, 0 problems"


def test_a_wrong_reference_fails_the_cross_check(crosscheck, tmp_path):
    out = str(tmp_path / "broken")
    shutil.copytree(os.path.join(crosscheck, "fmus"), os.path.join(out, "fmus"))
    ref = glob.glob(os.path.join(out, "fmus", "**", "MaglevBridge_ref.csv"), recursive=True)[0]
    table = S.read_csv(ref)
    table["vehicle[8].gap"] = table["vehicle[8].gap"] * 1.5 + 0.05  # far outside the epsilon band
    S.write_csv(ref, table)
    X.run_fmpy_cross_check(out)
    X.validate(out)
    markers = _markers(out)
    failed = [m for m in markers if m.endswith("MaglevBridge/failed")]
    assert failed, markers
    # A failed result is a valid entry of the repository; a result that claims to have passed
    # while it is outside the band is not: the repository validation must say so.
    assert "validation/passed" in markers
    os.rename(os.path.join(out, failed[0]), os.path.join(out, failed[0][:-len("failed")] + "passed"))
    _, _, problems = X.validate(out)
    assert "validation/failed" in _markers(out)
    assert any("outside epsilon band" in p and "vehicle[8].gap" in p for p in problems), problems
    assert np.all(np.isfinite(table["vehicle[8].gap"]))
