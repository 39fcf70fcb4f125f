"""Main demo: MaglevBridge.fmu through fmpy on the embedded default scenario with a record.

MG-1 at the first resonant speed crosses the suspension bridge while the Chi-Chi 1999 TAP017 EW
record (in the FMU's resources/, with its provenance) shakes the towers, wave speed 1000 m/s,
the train entering at 42.5 s (record time) when the ground velocity peaks, the FMU's parameters
otherwise at their defaults; each run ends a second after the last mass leaves the bridge. The same crossing is also run
without ground motion and with the constraint rule base, for comparison.

Each run is `maglev_tools.simulate` with the inputs held over each 5 ms step, as
`fmpy.simulate_fmu` with an input table holds them (the demo's figures predate `simulate`).

Writes into the output folder: demo_histories.png, demo_beam.png, demo_summary.csv, and prints
the summary. Usage: `maglev-bridge demo OUT [--fmu FMU]`, or python examples/demo.py [FMU] [OUT].
"""

import argparse
import csv
import math
import os
import zipfile

import numpy as np

from .comfort import sperling_wz
from .records import Record, displacement, read_at2
from .runner import crossing_window, default_fmu_path
from .simulation import simulate

STEP = 0.005
# Record time at which the first mass enters: the TAP017 EW ground velocity peaks (0.21 m/s) at
# 44.0 s, while the train is on the bridge. The FMU's own default entry (0.5 s) suits a run
# without a record.
ENTRY = 42.5


def record_from_fmu(fmu: str, out: str, name: str = "TAP017-E.AT2") -> Record:
    """The record `name` of the FMU's resources/, extracted into OUT/resources/ and read."""
    with zipfile.ZipFile(fmu) as z:
        z.extract(f"resources/{name}", out)
    return read_at2(os.path.join(out, "resources", name))


def run(fmu: str, ground: Record, start_values: dict) -> np.ndarray:
    """One crossing of the demo: the train entering at ENTRY, until a second after it leaves."""
    start_values = {"train.entryTime": ENTRY, **start_values}
    stop = math.ceil((crossing_window(start_values, fmu)[1] + 1.0) * 10) / 10
    outputs = [f"vehicle[{k}].{q}" for k in range(1, 9) for q in ("gap", "acceleration", "controlEffort")]
    outputs += ["bridge.midspanAcceleration", "bridge.midspanDeflection", "bridge.cableTensionIncrement"]
    outputs += [f"bridge.maxAcceleration[{j}]" for j in range(1, 20)]
    outputs += ["train.maxAcceleration", "train.minGap", "train.maxGap", "train.maxControlEffort",
                "bridge.maxMidspanAcceleration", "solver.maxStepIterations",
                "bridge.maxDeckAcceleration", "train.maxComfortRms"]
    return simulate(start_values, stop, ground=ground, input_derivatives=False, output_interval=STEP,
                    outputs=outputs, fmu=fmu)


def main(argv=None) -> int:
    """The command line: `maglev-bridge demo OUT [--fmu FMU]`."""
    p = argparse.ArgumentParser(prog="maglev-bridge demo", description=__doc__.splitlines()[0])
    p.add_argument("out", help="folder for demo_histories.png, demo_beam.png and demo_summary.csv")
    p.add_argument("--fmu", default=None, help="MaglevBridge.fmu (default: the package's)")
    args = p.parse_args(argv)
    write_demo(args.fmu or default_fmu_path(), args.out)
    return 0


def write_demo(fmu: str, out: str) -> dict:
    """Runs the demo's four crossings on `fmu` and writes its figures and summary into `out`;
    returns the results by case label."""
    from fmpy import read_model_description
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(out, exist_ok=True)
    description = read_model_description(fmu)
    record = displacement(record_from_fmu(fmu, out))
    still = Record(record.title, record.dt, np.zeros_like(record.values), kind="displacement")
    cases = {
        "smooth, no ground motion": run(fmu, still, {}),
        "seismic (TAP017 EW, c = 1000 m/s)": run(fmu, record, {}),
        "seismic with reactive rule base": run(fmu, record, {"control.constraints": True,
                                                             "control.previewHorizon": 0.0}),
        "seismic with predictive layer (0.4 s)": run(fmu, record, {"control.constraints": True}),
    }
    entry = ENTRY
    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    for label, r in cases.items():
        t = r["time"]
        window = (t >= entry - 0.5) & (t <= entry + 3.5)
        axes[0].plot(t[window], r["vehicle[8].gap"][window], label=label)
        axes[1].plot(t[window], r["vehicle[8].acceleration"][window], label=label)
        axes[2].plot(t[window], r["bridge.midspanAcceleration"][window], label=label)
    axes[0].set_ylabel("gap of last mass (m)")
    axes[1].set_ylabel("acceleration of last mass (m/s²)")
    axes[2].set_ylabel("mid-span acceleration (m/s²)")
    axes[2].set_xlabel("time (s)")
    axes[0].legend(fontsize=8)
    axes[0].set_title("MG-1 at 218 km/h crossing the suspension bridge (MaglevBridge.fmu via fmpy)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "demo_histories.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(8, 4))
    x = np.arange(1, 20) / 20
    for label, r in cases.items():
        ax.plot(x, [r[f"bridge.maxAcceleration[{j}]"][-1] for j in range(1, 20)], marker="o", label=label)
    ax.axhline(0.5 * 9.81, color="grey", linestyle=":", label="0.5 g")
    ax.set_xlabel("x / L")
    ax.set_ylabel("max |beam acceleration| (m/s²)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "demo_beam.png"), dpi=120)

    columns = ["train.maxAcceleration", "train.minGap", "train.maxGap", "train.maxControlEffort",
               "bridge.maxMidspanAcceleration", "solver.maxStepIterations", "bridge.maxDeckAcceleration",
               "train.maxComfortRms"]
    with open(os.path.join(out, "demo_summary.csv"), "w", newline="") as f:
        f.write(f"# MaglevBridge.fmu GUID {description.guid}; record {record.title}; entry {entry} s\n")
        writer = csv.writer(f)
        writer.writerow(["case"] + columns + ["max beam acceleration (m/s2)", "max Sperling Wz"])
        crossing_end = crossing_window({"train.entryTime": ENTRY}, fmu)[1]
        print(f"{'case':38s} a_v,max  gap min  gap max  effort  a_b,mid  a_b,max  a_deck   W_k rms  W_z")
        for label, r in cases.items():
            row = [r[c][-1] for c in columns]
            peak_beam = max(r[f"bridge.maxAcceleration[{j}]"][-1] for j in range(1, 20))
            window = (r["time"] >= entry) & (r["time"] <= crossing_end)
            wz = max(sperling_wz(r["time"][window], r[f"vehicle[{k}].acceleration"][window]) for k in range(1, 9))
            writer.writerow([label] + [f"{v:.6g}" for v in row] + [f"{peak_beam:.6g}", f"{wz:.4g}"])
            print(f"{label:38s} {row[0]:7.3f}  {row[1]:7.4f}  {row[2]:7.4f}  {row[3]:6.3f}  {row[4]:7.3f}  {peak_beam:7.3f}"
                  f"  {row[6]:7.3f}  {row[7]:7.4f}  {wz:5.2f}")
        print("a_b: raw maxima; a_deck: EN 1990 A2.4.4.2.1 band; W_k rms: ISO 2631-1 running r.m.s. (MTVV); "
              "W_z: Sperling, largest of the vehicles")
    print(f"wrote {out}/demo_histories.png, demo_beam.png, demo_summary.csv")
    return cases
