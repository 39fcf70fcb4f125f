"""The installed package: its FMUs (every platform's binary), its version, `simulate` against
fmpy.simulate_fmu, and the `maglev-bridge` command line."""

import importlib.metadata
import os
import re
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu

import maglev_tools
from maglev_tools import SimulationStopped, fmu_path, simulate
from maglev_tools.fmus import missing_binaries, packaged_files, packaged_path
from maglev_tools.records import fmpy_input

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
INSTALLED = bool(os.environ.get("MAGLEV_INSTALLED"))
PACKAGED = os.path.exists(packaged_path())
CLI = [sys.executable, "-m", "maglev_tools.cli"]


def crates_version():
    with open(os.path.join(ROOT, "Cargo.toml"), encoding="utf-8") as f:
        return re.search(r'\[workspace\.package\][^\[]*?version = "([^"]+)"', f.read()).group(1)


def test_the_package_version_is_the_crates():
    assert maglev_tools.__version__ == crates_version()
    if INSTALLED:
        assert importlib.metadata.version("maglev-bridge") == maglev_tools.__version__


@pytest.mark.skipif(not (INSTALLED or PACKAGED), reason="a source checkout: the FMUs are packed by scripts/wheel.sh")
@pytest.mark.parametrize("path, version", packaged_files())
def test_every_packaged_fmu_has_every_platforms_binary(path, version):
    assert os.path.exists(path), f"{path} is not in the package"
    assert missing_binaries(path, version) == []
    assert fmu_path(os.path.basename(path)[:-4], version) == path


def test_fmu_path_gives_an_fmu_that_fmpy_validates():
    out = subprocess.run(["fmpy", "validate", fmu_path()], capture_output=True, text=True)
    assert out.returncode == 0 and "No problems found" in out.stdout, out.stdout + out.stderr
    with pytest.raises(ValueError, match="MaglevBridge, GroundMotion"):
        fmu_path("Bridge")


def test_simulate_gives_fmpy_simulate_fmus_result_bit_for_bit_without_ground():
    ours = simulate({"train.entryTime": 0.5}, 3.4)
    theirs = simulate_fmu(fmu_path(), start_values={"train.entryTime": 0.5}, stop_time=3.4)
    assert ours.dtype == theirs.dtype and len(ours) == len(theirs) == 681
    assert ours["train.maxAcceleration"][-1] == theirs["train.maxAcceleration"][-1]
    assert ours["train.maxAcceleration"][-1] > 0.1  # the train crossed
    different = [n for n in ours.dtype.names if not np.array_equal(ours[n], theirs[n])]
    assert different == []


def test_simulate_sends_input_derivatives_and_holds_inputs_as_fmpy_without(record):
    # From t = 0 the grid's points are the record's samples, which fmpy's table interpolation and
    # Record.at give bit for bit (elsewhere they differ by rounding, 1e-14 m).
    window = dict(start_values={"train.entryTime": 42.5}, stop_time=43.5, outputs=["train.maxAcceleration",
                                                                                  "vehicle[1].gap"])
    held = simulate(ground=record, input_derivatives=False, **window)
    linear = simulate(ground=record, **window)
    fmpy_held = simulate_fmu(fmu_path(), start_values=window["start_values"], stop_time=43.5,
                             step_size=0.005, output_interval=0.005, input=fmpy_input(record),
                             output=window["outputs"])
    assert np.array_equal(held["vehicle[1].gap"], fmpy_held["vehicle[1].gap"])
    assert held["train.maxAcceleration"][-1] == fmpy_held["train.maxAcceleration"][-1]
    # The slopes change the run (the tower moves within each step), by little on 5 ms steps.
    a_held, a_linear = held["train.maxAcceleration"][-1], linear["train.maxAcceleration"][-1]
    print(f"a_v,max held / linear inputs: {a_held:.6f} / {a_linear:.6f} m/s^2")
    assert a_held != a_linear and abs(a_linear / a_held - 1) < 0.05
    # (t, d) arrays are the same input as the record.
    arrays = simulate(ground=(record.time, record.values), **window)
    assert np.array_equal(arrays["vehicle[1].gap"], linear["vehicle[1].gap"])


def test_simulate_fmi3_equals_fmi2_with_held_inputs(record):
    window = dict(start_values={"train.entryTime": 42.5}, stop_time=43.5, start_time=41.0, ground=record,
                  outputs=["train.maxAcceleration", "vehicle[8].gap"])
    fmi3 = simulate(fmi_version="3.0", **window)
    fmi2 = simulate(input_derivatives=False, **window)
    assert np.array_equal(fmi3["vehicle[8].gap"], fmi2["vehicle[8].gap"])


def test_a_closed_gap_stops_simulate_with_the_contact_and_the_history(record):
    with pytest.raises(SimulationStopped) as stopped:
        simulate({"train.entryTime": 0.3}, 3.5, ground=record.shifted(-40.0).scaled(60.0),
                 outputs=["vehicle[1].gap"])
    e = stopped.value
    assert e.status == "contact" and e.contact is not None and "touched the guideway" in e.contact.reason
    assert e.failed_at < e.contact.time <= e.failed_at + 0.005 + 1e-12 and e.contact.gap <= 0
    assert e.history["time"][-1] == pytest.approx(e.failed_at) and len(e.history) > 10


def test_the_command_line_answers_help_and_reports_a_wrong_option():
    for command in ([], ["demo"], ["study"], ["study", "seismic"], ["sweep"], ["sweep-plots"], ["fmu"]):
        out = subprocess.run(CLI + command + ["--help"], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0 and "usage: maglev-bridge" in out.stdout, (command, out.stdout + out.stderr)
    wrong = subprocess.run(CLI + ["demo", "out", "--bogus"], capture_output=True, text=True, timeout=60)
    assert wrong.returncode == 2 and "usage: maglev-bridge demo" in wrong.stderr and "--bogus" in wrong.stderr
    path = subprocess.run(CLI + ["fmu", "--path", "--fmi-version", "3.0"], capture_output=True, text=True, timeout=60)
    assert path.returncode == 0 and path.stdout.strip() == fmu_path("MaglevBridge", "3.0")


@pytest.mark.skipif(not INSTALLED, reason="the console script exists once the wheel is installed")
def test_the_console_script_is_installed():
    script = os.path.join(os.path.dirname(sys.executable), "maglev-bridge")
    out = subprocess.run([script, "fmu", "--path"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and out.stdout.strip() == fmu_path()


def test_the_study_command_runs_a_study_and_exits_0(tmp_path):
    out = subprocess.run(CLI + ["study", "tables", "--quick", "--no-progress", "--out", str(tmp_path)],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    assert (tmp_path / "tables" / "tables.csv").exists() and "v_res = " in out.stdout


def test_the_demo_command_writes_the_figures_and_summary(tmp_path):
    out = subprocess.run(CLI + ["demo", str(tmp_path / "demo")], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-3000:]
    for name in ("demo_histories.png", "demo_beam.png", "demo_summary.csv"):
        assert os.path.getsize(tmp_path / "demo" / name) > 0
    rows = (tmp_path / "demo" / "demo_summary.csv").read_text().splitlines()
    assert len(rows) == 6 and rows[2].startswith('"smooth, no ground motion"')
