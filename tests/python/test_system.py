"""The system model GroundMotion -> MaglevBridge (examples/system/system.py) as an SSP run by
fmpy and by OSP libcosim, and as a fmucontainer FMU run by fmpy, against the direct run that
feeds the record as MaglevBridge's inputs (ground.rightFromLag = false).

Tolerance: every master here holds the inputs over a step (no input derivatives, no
interpolation), and GroundMotion's outputs at t_k are the record interpolated at t_k, so the
systems equal the direct run up to rounding. What rounding gives over the 9280 steps of the
default scenario (measured, worst output bridge.midspanAcceleration, as a fraction of its peak):
libcosim SSP 7.9e-13 (against the direct run through libcosim: the same nanosecond grid);
fmpy SSP 2.0e-10, container 2.0e-10 (against the direct run through fmpy). Those two masters
accumulate time += 0.005, which drifts by 5.3e-12 s at 46.4 s from fmpy's k * 0.005; the FMU
integrates the time it is given, so the train position and ground motion are evaluated 5e-12 s
apart (the fmpy SSP against a direct run with the same accumulated time: 7.8e-13).
The tolerance, 1e-8 of each output's peak, is 50 times the worst of these and far below what
interpolating the inputs linearly over a step instead of holding them changes (O(step x rate);
measured with input derivatives set: 8.4e-2 of the peak for bridge.midspanAcceleration, 1.4e-2
for train.maxAcceleration), so a master that interpolated would fail it.
"""

import os
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "examples", "system"))

import system as Y  # noqa: E402

TOLERANCE = 1e-8  # of each output's peak


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("system"))
    return {"ssp": Y.build_ssp(out), "container": Y.build_container(out)}


@pytest.fixture(scope="module")
def direct():
    return {"fmpy": Y.run_direct("fmpy"), "libcosim": Y.run_direct("libcosim")}


def test_the_direct_run_shakes_the_train(direct):
    r = direct["fmpy"]
    assert len(r) == Y.steps()
    assert r["train.maxAcceleration"][-1] > 0.3


def test_the_ssp_holds_both_fmus_and_the_parameter_set(built):
    import zipfile

    from fmpy.ssp.ssd import read_ssd

    with zipfile.ZipFile(built["ssp"]) as z:
        names = set(z.namelist())
    assert {"SystemStructure.ssd", "resources/GroundMotion.fmu", "resources/MaglevBridge.fmu",
            "resources/bridge.ssv"} <= names
    ssd = read_ssd(built["ssp"], validate=True)  # fmpy checks it against the SSP 1.0 schema
    assert len(ssd.system.connections) == 2


@pytest.mark.parametrize("system,master", [("fmpy-ssp", "fmpy"), ("libcosim-ssp", "libcosim"),
                                           ("container", "fmpy")])
def test_system_equals_the_direct_run(built, direct, system, master):
    if system == "fmpy-ssp":
        result = Y.run_fmpy_ssp(built["ssp"])
    elif system == "libcosim-ssp":
        result = Y.run_libcosim_ssp(built["ssp"])
    else:
        result = Y.run_container(built["container"])
    assert result["train.maxAcceleration"][-1] > 0.3  # the ground motion reached the train
    d = Y.differences(result, direct[master])
    worst = max(d, key=d.get)
    print(f"{system} vs direct ({master}): worst {d[worst]:.2e} of the peak ({worst})")
    assert d[worst] <= TOLERANCE, f"{worst}: {d[worst]:.3e}"
