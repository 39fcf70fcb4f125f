"""The cross-tool scenario of MaglevBridge.fmu and its runners: fmpy, libcosimpy (OSP libcosim)
and the two Rust importers of `importers/` (the `fmi` crate and `fmi-rs`); fmpy and fmi-rs
also run the FMI 3.0 build (fmi3/MaglevBridge.fmu), which must give the FMI 2.0 bits.

Scenario (`SCENARIO`): MaglevBridge's defaults but the train enters at 2.0 s; 0 to 6 s with
communication step 0.005 s; input `ground.displacementLeft` = the TAP017-E displacement
(trapezoidal double integration of data/TAP017-E.AT2, as `maglev_tools.records`) at record
time t + 40 s, so that the strong motion (peak ground velocity at record time 44.04 s) is
inside the window while the train is on the bridge (2.0 to 4.9 s); the right tower is the
left one delayed by span / wave speed (`ground.rightFromLag`, the default).

Every importer is driven the same way: start values before initialization, the input row k
set before doStep(t_k, h), values only (no input derivatives; fmpy and libcosim set none by
default, the Rust runner none at all), outputs read after each doStep. Results are
structured arrays with `time` first, one row per communication point after the first step
(t_1 ... t_N; libcosim's observer has no reading at t_0).

`compare(a, b)` gives the worst relative difference per output, |a - b| / max(|b|,
floor), with floor = 1e-6 x the largest |b| of that output over the run (the absolute floor
for values passing through zero).
"""

import json
import os
import subprocess
import sys

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
try:
    import maglev_tools  # noqa: F401 - the installed package, when there is one
except ImportError:
    sys.path.insert(0, os.path.join(ROOT, "python"))

from maglev_tools.records import displacement, read_at2  # noqa: E402

FMU_DIR = os.environ.get("MAGLEV_FMU_DIR", os.path.join(ROOT, "target", "fmu"))
BRIDGE_FMU = os.path.join(FMU_DIR, "MaglevBridge.fmu")
GROUND_FMU = os.path.join(FMU_DIR, "GroundMotion.fmu")
# The FMI 3.0 build of the same model (fmpy and fmi-rs import it; libcosimpy 0.0.6 is FMI 2.0).
BRIDGE_FMU3 = os.path.join(FMU_DIR, "fmi3", "MaglevBridge.fmu")
GROUND_FMU3 = os.path.join(FMU_DIR, "fmi3", "GroundMotion.fmu")

STEP = 0.005
LEFT, RIGHT = "ground.displacementLeft", "ground.displacementRight"
OUTPUTS = (
    [f"vehicle[{k}].gap" for k in range(1, 9)]
    + [f"vehicle[{k}].acceleration" for k in range(1, 9)]
    + ["bridge.midspanAcceleration", "bridge.midspanDeflection", "bridge.cableTensionIncrement",
       "train.maxAcceleration", "train.minGap"]
)
SCENARIO = {"start": 0.0, "stop": 6.0, "step": STEP, "shift": 40.0,
            "parameters": {"train.entryTime": 2.0}, "outputs": OUTPUTS}

RELATIVE_FLOOR = 1e-6


def record():
    """The TAP017-E displacement record (record time from 0 s)."""
    return displacement(read_at2(os.path.join(ROOT, "data", "TAP017-E.AT2")))


def grid(start, stop, step=STEP):
    """Communication points t_k = start + k step (computed as fmpy computes them)."""
    n = int(round((stop - start) / step))
    return start + np.arange(n + 1) * step


def input_table(start, stop, shift, right=False, step=STEP):
    """Inputs at the communication points: left = record(t + shift); with `right`, also the
    right tower = record(t + shift - span / waveSpeed) with the defaults 80 m and 1000 m/s."""
    r = record()
    t = grid(start, stop, step)
    names = [LEFT, RIGHT] if right else [LEFT]
    table = np.zeros(len(t), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    table["time"] = t
    table[LEFT] = r.at(t + shift)
    if right:
        table[RIGHT] = r.at(t + shift - 80.0 / 1000.0)
    return table


def write_csv(path, table, fmt="%.17g"):
    """CSV with a quoted header (the fmi-cross-check layout)."""
    header = ",".join(f'"{n}"' for n in table.dtype.names)
    np.savetxt(path, np.column_stack([table[n] for n in table.dtype.names]), delimiter=",", header=header,
               comments="", fmt=fmt)


def read_csv(path):
    """Reads a CSV written by `write_csv` or by the Rust importers."""
    return np.genfromtxt(path, delimiter=",", names=True, deletechars="", dtype=np.float64)


def _structured(times, names, values):
    out = np.zeros(len(times), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    out["time"] = times
    for i, n in enumerate(names):
        out[n] = [row[i] for row in values]
    return out


def run_fmpy(fmu, table, parameters, outputs, start, stop, step=STEP):
    """fmpy's simulate_fmu with the table as input; rows t_1 ... t_N."""
    from fmpy import simulate_fmu

    result = simulate_fmu(fmu, start_time=start, stop_time=stop, step_size=step, output_interval=step,
                          start_values=dict(parameters), input=table, output=list(outputs),
                          fmi_type="CoSimulation", validate=False)
    return np.asarray(result[1:])


def _variables(fmu):
    from fmpy import read_model_description

    return {v.name: v for v in read_model_description(fmu, validate=False).modelVariables}


def _libcosim_initial(execution, index, variable, value):
    if variable.type == "Real":
        execution.real_initial_value(index, variable.valueReference, float(value))
    elif variable.type == "Boolean":
        execution.boolean_initial_value(index, variable.valueReference, bool(value))
    else:
        execution.integer_initial_value(index, variable.valueReference, int(value))


def quiet_libcosim():
    """libcosim logs every FMI call at its default level: warnings only."""
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)


def run_libcosim(fmu, table, parameters, outputs, start, stop, step=STEP):
    """OSP libcosim (libcosimpy): one local slave, initial values for the parameters, an override
    manipulator for the inputs of each step, a last-value observer read after each step. Its
    time points are integer nanoseconds: t_k = k step_ns / 1e9 (see `grid` in importers/)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    assert start == 0.0, "the libcosim runner starts at 0"
    quiet_libcosim()
    variables = _variables(fmu)
    execution = CosimExecution.from_step_size(step_size=int(round(step * 1e9)))
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=os.path.abspath(fmu), instance_name="bridge"))
    observer = CosimObserver.create_last_value()
    manipulator = CosimManipulator.create_override()
    execution.add_observer(observer)
    execution.add_manipulator(manipulator)
    for name, value in parameters.items():
        _libcosim_initial(execution, index, variables[name], value)
    names = [n for n in table.dtype.names[1:]]
    in_vrs = [variables[n].valueReference for n in names]
    out_vrs = [variables[n].valueReference for n in outputs]
    rows = []
    for k in range(len(table) - 1):
        manipulator.slave_real_values(index, in_vrs, [float(table[n][k]) for n in names])
        assert execution.step(), f"libcosim step {k} failed"
        rows.append(observer.last_real_values(index, out_vrs))
    execution.stop()
    return _structured(table["time"][1:], outputs, rows)


def importers_binary():
    """Builds (if needed) the `importers` binary with cargo and returns its path."""
    manifest = os.path.join(ROOT, "importers", "Cargo.toml")
    command = ["cargo", "build", "--release", "--quiet", "--manifest-path", manifest, "--bin", "importers",
               "--message-format=json"]
    done = subprocess.run(command, cwd=ROOT, check=True, stdout=subprocess.PIPE, text=True)
    for line in done.stdout.splitlines():
        message = json.loads(line)
        if message.get("reason") == "compiler-artifact" and message.get("executable") \
                and message["target"]["name"] == "importers":
            return message["executable"]
    raise RuntimeError("cargo did not report the importers executable")


def run_rust(binary, importer, fmu, input_csv, parameters, outputs, start, stop, out_csv, step=STEP, grid="product"):
    """The `importers` binary with importer 'fmi' or 'fmi-rs' on the grid 'product' (fmpy's
    doubles) or 'ns' (libcosim's); rows t_1 ... t_N."""
    command = [binary, "--importer", importer, "--grid", grid, "--fmu", fmu, "--output", out_csv, "--start", repr(start),
               "--stop", repr(stop), "--step", repr(step), "--outputs", ",".join(outputs)]
    if input_csv is not None:
        command += ["--input", input_csv]
    for name, value in parameters.items():
        text = ("true" if value else "false") if isinstance(value, bool) else repr(value)
        command += ["--set", f"{name}={text}"]
    subprocess.run(command, check=True)
    return read_csv(out_csv)[1:]


def compare(a, b, names=None, floor=RELATIVE_FLOOR):
    """Worst relative difference per output of a against the reference b (same rows):
    |a - b| / max(|b|, floor x max|b|). Also checks that the times agree."""
    names = names or [n for n in b.dtype.names[1:]]
    assert len(a) == len(b), f"{len(a)} rows against {len(b)}"
    assert np.max(np.abs(a["time"] - b["time"])) < 1e-9, "the communication points differ"
    worst = {}
    for n in names:
        x, y = np.asarray(a[n], dtype=float), np.asarray(b[n], dtype=float)
        scale = np.maximum(np.abs(y), floor * max(np.max(np.abs(y)), 1e-300))
        worst[n] = float(np.max(np.abs(x - y) / scale))
    return worst
