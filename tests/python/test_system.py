"""The system model GroundMotion -> MaglevBridge (examples/system/system.py), all four tower
channels (horizontal and vertical, left and right), as an SSP run by fmpy and by OSP libcosim,
and as a fmucontainer FMU run by fmpy, against the direct run that feeds the records as
MaglevBridge's inputs (ground.rightFromLag = false). It needs MaglevBridge's vertical inputs
`ground.verticalDisplacementLeft` / `Right`.

Tolerance: every master here holds the inputs over a step (no input derivatives, no
interpolation), and GroundMotion's outputs at t_k are the records interpolated at t_k, so the
systems equal the direct run up to rounding. What rounding gives over the 1280 steps of the
El Centro scenario, measured with the two horizontal channels only (before MaglevBridge had
vertical inputs; worst output bridge.midspanAcceleration, as a fraction of its peak): fmpy SSP
1.5e-12, libcosim SSP 1.1e-12, container 1.1e-12. On the 9280 steps of the TAP017-E scenario
this example ran before, the fmpy SSP and the container reached 2.0e-10, because those two
masters accumulate time += 0.005, which drifts from fmpy's k * 0.005 (5.3e-12 s at 46.4 s),
and the FMU evaluates the train position and ground motion at the time it is given.
The tolerance, 1e-8 of each output's peak, is 50 times the worst of these (2.0e-10) and far
below what interpolating the inputs linearly over a step instead of holding them changes
(O(step x rate); measured on the TAP017-E scenario with input derivatives set: 8.4e-2 of the
peak for bridge.midspanAcceleration, 1.4e-2 for train.maxAcceleration), so a master that
interpolated would fail it.
"""

import os
import sys

import numpy as np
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


def test_the_direct_table_carries_both_components():
    table = Y.direct_table()
    for port in Y.PORTS:
        assert np.ptp(table[port]) > 0.01, port  # El Centro: 8.7 cm horizontal, 2.7 cm vertical peaks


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
            "resources/bridge.ssv", "resources/ground.ssv"} <= names
    ssd = read_ssd(built["ssp"], validate=True)  # fmpy checks it against the SSP 1.0 schema
    assert sorted((c.startConnector, c.endConnector) for c in ssd.system.connections) == \
        sorted((p, p) for p in Y.PORTS)
    assert len(Y.PORTS) == 4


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
