"""The system model GroundMotion -> MaglevBridge, three ways, and the direct run it must equal:
all four tower channels, horizontal and vertical, left and right.

    python examples/system/system.py [OUT]     (OUT defaults to out/system/)

builds OUT/GroundMotionMaglevBridge.ssp (SSP 1.0: SystemStructure.ssd, the two FMUs in
resources/, one parameter set per component in resources/*.ssv) and
OUT/GroundMotionMaglevBridge.fmu (a container FMU made with fmu-manipulation-toolbox's
fmucontainer), runs the SSP with fmpy's SSP support and with OSP libcosim (libcosimpy), the
container with fmpy's simulate_fmu, and the direct run (MaglevBridge alone, fed the records as
its four inputs with ground.rightFromLag = false), and prints the differences and writes them
to OUT/system_vs_direct.csv.

Scenario: El Centro 1940 (Array #9, NGA-West2 RSN 6, data/PROVENANCE.md), whose horizontal
180 and vertical UP components GroundMotion plays (record.number 4, record.verticalNumber 5,
unscaled, unshifted), the right tower 80 m / 1000 m/s behind in both; MaglevBridge's defaults
otherwise, the train entering at 2.5 s, shortly before the vertical peak (3.4 s) and the
horizontal peak ground velocity (4.4 s); 0 to 6.4 s (3.9 s after the entry, as the TAP017-E
scenario this example ran before: 42.5 to 46.4 s), step 0.005 s. It starts at 0 s, where the
records are at rest, because fmpy's SSP master gives every connector the value 0.0 for the
first step (it does not propagate outputs after initialization).

How each master feeds MaglevBridge: values at the communication points, held over the step,
no input derivatives (fmpy SSP, libcosim, the container and the direct run alike).
GroundMotion's outputs at t_k are the record interpolated at t_k (and t_k - span/waveSpeed), so
all four give MaglevBridge the same inputs to rounding; what remains is (a) GroundMotion's
interpolation in Rust against numpy's (last-bit differences) and (b) the masters' own doubles
of the grid (fmpy's SSP master accumulates time += step; libcosim counts nanoseconds).
"""

import os
import shutil
import subprocess
import sys
import zipfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "examples", "crosscheck"))

import scenario as S  # noqa: E402
from maglev_tools.records import displacement, read_at2  # noqa: E402

NAME = "GroundMotionMaglevBridge"
START, STOP, STEP = 0.0, 6.4, S.STEP
VERTICAL_LEFT, VERTICAL_RIGHT = "ground.verticalDisplacementLeft", "ground.verticalDisplacementRight"
# GroundMotion's outputs wired to MaglevBridge's inputs of the same names.
PORTS = [S.LEFT, S.RIGHT, VERTICAL_LEFT, VERTICAL_RIGHT]
# The records GroundMotion plays: its record.number and record.verticalNumber, and the files.
HORIZONTAL_RECORD, VERTICAL_RECORD = 4, 5
RECORD_FILES = {S.LEFT: "RSN6_IMPVALL.I_I-ELC180.AT2", VERTICAL_LEFT: "RSN6_IMPVALL.I_I-ELC-UP.AT2"}
# The right tower's lag: GroundMotion's defaults, span 80 m and wave speed 1000 m/s.
LAG = 80.0 / 1000.0
# Outputs of MaglevBridge that the system exposes (and the comparison reads).
OUTPUTS = ["vehicle[1].gap", "vehicle[8].gap", "vehicle[1].acceleration", "vehicle[8].acceleration",
           "bridge.midspanAcceleration", "bridge.midspanDeflection", "train.maxAcceleration", "train.minGap"]
# Start values per component (SSV parameter sets; the container's "start").
PARAMETERS = {"bridge": {"ground.rightFromLag": False, "train.entryTime": 2.5},
              "ground": {"record.number": HORIZONTAL_RECORD, "record.verticalNumber": VERTICAL_RECORD}}
COMPONENTS = {"ground": "GroundMotion.fmu", "bridge": "MaglevBridge.fmu"}


def _value(v):
    if isinstance(v, bool):
        return "Boolean", "true" if v else "false"
    if isinstance(v, int):
        return "Integer", str(v)
    return "Real", repr(float(v))


def ssv(name, values):
    """An SSV parameter set (names relative to the component)."""
    entries = "\n".join(
        f'    <ssv:Parameter name="{n}"><ssv:{_value(v)[0]} value="{_value(v)[1]}"/></ssv:Parameter>'
        for n, v in values.items())
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" '
            f'version="1.0" name="{name}">\n  <ssv:Parameters>\n{entries}\n  </ssv:Parameters>\n'
            '</ssv:ParameterSet>\n')


def ssd():
    """SystemStructure.ssd: both components, GroundMotion's outputs to MaglevBridge's inputs."""
    def connectors(items):
        return "\n".join(f'        <ssd:Connector name="{n}" kind="{k}"><ssc:Real/></ssd:Connector>'
                         for n, k in items)

    ground = connectors([(p, "output") for p in PORTS])
    bridge = connectors([(p, "input") for p in PORTS] + [(o, "output") for o in OUTPUTS])
    bindings = {
        c: (f'      <ssd:ParameterBindings>\n        <ssd:ParameterBinding source="resources/{c}.ssv"/>\n'
            '      </ssd:ParameterBindings>\n') if PARAMETERS[c] else ""
        for c in COMPONENTS}
    links = "\n".join(f'      <ssd:Connection startElement="ground" startConnector="{p}" endElement="bridge" '
                      f'endConnector="{p}"/>' for p in PORTS)
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="{NAME}">
  <ssd:System name="{NAME}" description="GroundMotion plays back El Centro 1940 (180 and UP) into MaglevBridge's four tower inputs">
    <ssd:Elements>
      <ssd:Component name="ground" type="application/x-fmu-sharedlibrary" source="resources/GroundMotion.fmu">
        <ssd:Connectors>
{ground}
        </ssd:Connectors>
{bindings["ground"]}      </ssd:Component>
      <ssd:Component name="bridge" type="application/x-fmu-sharedlibrary" source="resources/MaglevBridge.fmu">
        <ssd:Connectors>
{bridge}
        </ssd:Connectors>
{bindings["bridge"]}      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
{links}
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="{START}" stopTime="{STOP}"/>
</ssd:SystemStructureDescription>
"""


def build_ssp(out, fmu_dir=S.FMU_DIR):
    path = os.path.join(out, f"{NAME}.ssp")
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd())
        for component, fmu in COMPONENTS.items():
            z.write(os.path.join(fmu_dir, fmu), f"resources/{fmu}")
            if PARAMETERS[component]:
                z.writestr(f"resources/{component}.ssv", ssv(component, PARAMETERS[component]))
    return path


def build_container(out, fmu_dir=S.FMU_DIR):
    """fmucontainer with a JSON description: explicit links, outputs and start values only."""
    import json

    work = os.path.join(out, "container")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    for fmu in COMPONENTS.values():
        shutil.copy(os.path.join(fmu_dir, fmu), work)
    start = [[COMPONENTS[c], n, _value(v)[1]] for c, values in PARAMETERS.items() for n, v in values.items()]
    description = {
        "name": f"{NAME}.fmu", "step_size": STEP, "mt": False, "auto_link": False, "auto_input": False,
        "auto_output": False, "auto_parameter": False,
        "fmu": list(COMPONENTS.values()),
        "link": [["GroundMotion.fmu", p, "MaglevBridge.fmu", p] for p in PORTS],
        "output": [["MaglevBridge.fmu", o, o] for o in OUTPUTS],
        "start": start,
    }
    with open(os.path.join(work, f"{NAME}.json"), "w") as f:
        json.dump(description, f, indent=2)
    subprocess.run(["fmucontainer", "-fmu-directory", work, "-container", f"{NAME}.json"], check=True,
                   stdout=subprocess.DEVNULL)
    path = os.path.join(out, f"{NAME}.fmu")
    shutil.move(os.path.join(work, f"{NAME}.fmu"), path)
    return path


def _rows(times, result, names):
    out = np.zeros(len(times), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    out["time"] = times
    for n in names:
        out[n] = result[n]
    return out


def steps():
    return int(round((STOP - START) / STEP))


def run_fmpy_ssp(ssp):
    """fmpy.ssp.simulation.simulate_ssp. Its master ignores the SSD's ParameterBindings (the
    parameter set is an argument) and sets a Boolean parameter to `value != 0.0`, so a literal
    "false" would become true: the .ssv files are read here and their literals converted. A row
    of its result is labelled with the time at the start of the step but holds the connector
    values after it: relabelled to t_{k+1} here."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import ParameterSet, read_ssv

    parameters = ParameterSet(name="system")
    for component in COMPONENTS:
        if not PARAMETERS[component]:
            continue
        for p in read_ssv(ssp, resource=f"resources/{component}.ssv").parameters:
            p.name = f"{component}.{p.name}"
            p.value = {"Real": float, "Integer": int, "Boolean": lambda s: s in ("true", "1")}[p.type](p.value)
            parameters.parameters.append(p)
    result = simulate_ssp(ssp, start_time=START, stop_time=STOP, step_size=STEP, parameter_set=parameters)
    n = steps()
    assert len(result) >= n, f"fmpy's SSP master made {len(result)} steps, expected {n}"
    result = result[:n]
    return _rows(S.grid(START, STOP)[1:], {o: result[f"bridge.{o}"] for o in OUTPUTS}, OUTPUTS)


def run_libcosim_ssp(ssp):
    """libcosimpy's CosimExecution.from_ssp_file (parameter sets applied by libcosim itself)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    S.quiet_libcosim()
    execution = CosimExecution.from_ssp_file(ssp_path=ssp, step_size=int(round(STEP * 1e9)))
    index = execution.slave_index_from_instance_name("bridge")
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    vrs = [refs[o] for o in OUTPUTS]
    rows = []
    for _ in range(steps()):
        assert execution.step(), "libcosim step failed"
        rows.append(observer.last_real_values(index, vrs))
    execution.stop()
    values = np.array(rows)
    return _rows(S.grid(START, STOP)[1:], {o: values[:, i] for i, o in enumerate(OUTPUTS)}, OUTPUTS)


def run_container(fmu):
    from fmpy import simulate_fmu

    result = simulate_fmu(fmu, start_time=START, stop_time=STOP, step_size=STEP, output_interval=STEP,
                          output=OUTPUTS, fmi_type="CoSimulation", validate=False)
    return _rows(S.grid(START, STOP)[1:], {o: result[o][1:] for o in OUTPUTS}, OUTPUTS)


def direct_table():
    """The records as MaglevBridge's inputs of `PORTS` at the communication points: each left
    tower the record at t, each right one at t - LAG (as GroundMotion plays them)."""
    t = S.grid(START, STOP)
    table = np.zeros(len(t), dtype=[("time", np.float64)] + [(p, np.float64) for p in PORTS])
    table["time"] = t
    for left, right in [(S.LEFT, S.RIGHT), (VERTICAL_LEFT, VERTICAL_RIGHT)]:
        r = displacement(read_at2(os.path.join(ROOT, "data", RECORD_FILES[left])))
        table[left] = r.at(t)
        table[right] = r.at(t - LAG)
    return table


def run_direct(master="fmpy"):
    """MaglevBridge alone with the records as inputs (rightFromLag = false), through fmpy or libcosim."""
    runner = S.run_fmpy if master == "fmpy" else S.run_libcosim
    return runner(S.BRIDGE_FMU, direct_table(), PARAMETERS["bridge"], OUTPUTS, START, STOP)


def differences(a, b):
    """Worst |a - b| per output as a fraction of the output's peak in b."""
    return {o: float(np.max(np.abs(a[o] - b[o])) / np.max(np.abs(b[o]))) for o in OUTPUTS}


def main(out):
    os.makedirs(out, exist_ok=True)
    ssp = build_ssp(out)
    container = build_container(out)
    direct = {"fmpy": run_direct("fmpy"), "libcosim": run_direct("libcosim")}
    runs = {"fmpy-ssp": (run_fmpy_ssp(ssp), "fmpy"), "libcosim-ssp": (run_libcosim_ssp(ssp), "libcosim"),
            "container": (run_container(container), "fmpy")}
    lines = ["system,direct,output,difference_of_peak"]
    for name, (result, master) in runs.items():
        d = differences(result, direct[master])
        worst = max(d, key=d.get)
        print(f"{name:13s} vs direct ({master}): worst {d[worst]:.2e} of the peak ({worst})")
        lines += [f"{name},{master},{o},{v:.3e}" for o, v in d.items()]
    with open(os.path.join(out, "system_vs_direct.csv"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"a_v,max {direct['fmpy']['train.maxAcceleration'][-1]:.4f} m/s^2; wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "out", "system"))
