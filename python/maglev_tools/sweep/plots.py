"""Standard plots of a Dask study's results (OUT/parts/*.parquet).

    maglev-bridge sweep-plots OUT [--to DIR]   (or python examples/dask/plots.py OUT)

peak_acceleration.png   train.maxAcceleration against speed, one curve per record x scale
                        (x configuration label when there are several): the mean over the other
                        axes (irregularity seeds, ...) with their range shaded; the 0.05 g ride
                        limit dashed. Crossings that ended in contact (a gap closed) are left
                        out of the curve and marked with a triangle along the bottom, other
                        discarded ones with x. Colour: record x scale; line style: configuration.
exceedance.png          fragility-style: the share of crossings that leave the gap band
                        [h0 - dh, h0 + dh] and that exceed the 0.05 g ride limit, against the
                        peak ground acceleration of the scaled record (one curve per speed) when
                        the study has several intensities, else against speed (one curve per
                        record). A contact (gap closed) or a discarded crossing counts as
                        exceeding both; cases that did not run (status error) are left out.
exceedance.csv          the numbers of exceedance.png.
contacts.csv            every crossing that ended in contact: its case, when (s), which mass,
                        where on the span (m), the gap reached, the FMU's logged reason.
"""

import argparse
import csv
import os
import sys

import numpy as np

from .parquet import read_results
from .worker import RIDE_LIMIT

G = 9.81


def columns(table, names):
    return {n: table.column(n).to_pylist() for n in names if n in table.column_names}


def peak_acceleration(plt, rows, path):
    fig, ax = plt.subplots(figsize=(8, 4.8))
    labels = sorted(set(rows["label"]))
    groups = sorted(set(zip(rows["record"], rows["scale"], rows["label"])), key=lambda g: (g[0], g[1] or 0, g[2]))
    inputs = sorted(set((g[0], g[1] or 0) for g in groups))
    colors = plt.get_cmap("tab10" if len(inputs) <= 10 else "tab20")
    styles = ["-", "--", ":", "-."]
    for record, scale, label in groups:
        color = colors(inputs.index((record, scale or 0)) % colors.N)
        style = styles[labels.index(label) % len(styles)]
        pick = [i for i in range(len(rows["status"])) if (rows["record"][i], rows["scale"][i], rows["label"][i])
                == (record, scale, label)]
        speeds = sorted(set(rows["speed_kmh"][i] for i in pick))
        mean, low, high, lost, touched = [], [], [], [], []
        for v in speeds:
            a = [rows["train.maxAcceleration"][i] for i in pick
                 if rows["speed_kmh"][i] == v and rows["status"][i] == "ok"]
            if any(rows["speed_kmh"][i] == v and rows["status"][i] == "discard" for i in pick):
                lost.append(v)
            if any(rows["speed_kmh"][i] == v and rows["status"][i] == "contact" for i in pick):
                touched.append(v)
            mean.append(np.mean(a) if a else np.nan)
            low.append(np.min(a) if a else np.nan)
            high.append(np.max(a) if a else np.nan)
        name = record if record != "none" else "no ground motion"
        if scale not in (None, 1.0):
            name += f" x{scale:g}"
        if len(labels) > 1:
            name += f", {label}"
        ax.plot(speeds, mean, style, color=color, marker="o", ms=3, label=name)
        if any(h != lo for h, lo in zip(high, low) if not np.isnan(h)):
            ax.fill_between(speeds, low, high, color=color, alpha=0.15, lw=0)
        if lost:  # along the bottom of the axes
            ax.plot(lost, [0.02] * len(lost), "x", color=color, ms=7, transform=ax.get_xaxis_transform())
        if touched:
            ax.plot(touched, [0.05] * len(touched), "v", color=color, ms=6, transform=ax.get_xaxis_transform())
    ax.axhline(RIDE_LIMIT, color="k", ls="--", lw=0.8, label="0.05 g ride limit")
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("peak vehicle acceleration (m/s$^2$)")
    ax.set_title("Peak acceleration against speed (at the bottom: \u25bc contact, a gap closed; x other discards)",
                 fontsize=8)
    ax.legend(ncol=2, fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def exceedance(plt, rows, path, csv_path):
    ran = [i for i in range(len(rows["status"])) if rows["status"][i] in ("ok", "contact", "discard")]
    pga = sorted(set(round(rows["record_pga_g"][i], 6) for i in ran))
    by_intensity = len(pga) > 1
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
    table = []
    if by_intensity:
        keys = sorted(set(rows["speed_kmh"][i] for i in ran))
        key_of, x_of, xlabel = (lambda i: rows["speed_kmh"][i]), (lambda i: round(rows["record_pga_g"][i], 6)), \
            "peak ground acceleration of the scaled record (g)"
        legend = "{:.0f} km/h"
    else:
        keys = sorted(set(rows["record"][i] for i in ran))
        key_of, x_of, xlabel = (lambda i: rows["record"][i]), (lambda i: rows["speed_kmh"][i]), "speed (km/h)"
        legend = "{}"
    shown = keys  # a readable number of curves; the CSV has them all
    if len(keys) > 8:
        shown = [keys[int(j)] for j in np.linspace(0, len(keys) - 1, 8).round().astype(int)]
    for ax, flag, title in zip(axes, ("gap_band_exceeded", "ride_limit_exceeded"),
                               ("gap band [h0 - dh, h0 + dh] left", "0.05 g ride limit exceeded")):
        for key in keys:
            xs = sorted(set(x_of(i) for i in ran if key_of(i) == key))
            ps = []
            for x in xs:
                hits = [bool(rows[flag][i]) for i in ran if key_of(i) == key and x_of(i) == x]
                ps.append(sum(hits) / len(hits))
                table.append([flag, key, x, len(hits), sum(hits), ps[-1]])
            if key in shown:
                ax.plot(xs, ps, marker="o", ms=3, label=legend.format(key))
        ax.set_title(title)
        ax.set_xlabel(xlabel)
        ax.set_ylim(-0.03, 1.03)
    axes[0].set_ylabel("share of crossings exceeding")
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    with open(csv_path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["limit", "speed_kmh" if by_intensity else "record",
                    "record_pga_g" if by_intensity else "speed_kmh", "crossings", "exceeding", "share"])
        w.writerows(table)


CONTACT_COLUMNS = ["case_id", "label", "record", "scale", "seed", "speed_kmh", "contact_time", "contact_mass",
                   "contact_position", "contact_gap", "message"]


def contacts(table, csv_path) -> int:
    """Writes contacts.csv, one line per crossing that ended in contact; returns how many."""
    rows = [r for r in table.to_pylist() if r.get("status") == "contact"]
    with open(csv_path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(CONTACT_COLUMNS)
        w.writerows([[r.get(c) for c in CONTACT_COLUMNS] for r in rows])
    return len(rows)


def main(argv=None) -> int:
    """The command line (`maglev-bridge sweep-plots`, examples/dask/plots.py); returns the exit code."""
    p = argparse.ArgumentParser(prog="maglev-bridge sweep-plots", description=__doc__.splitlines()[0])
    p.add_argument("out", help="the study's output folder")
    p.add_argument("--to", default=None, help="folder for the figures (default OUT)")
    args = p.parse_args(argv)
    table = read_results(args.out)
    if table is None:
        print(f"no results in {args.out}/parts", file=sys.stderr)
        return 1
    rows = columns(table, ["status", "label", "record", "scale", "record_pga_g", "speed_kmh", "train.maxAcceleration",
                           "gap_band_exceeded", "ride_limit_exceeded"])
    if "train.maxAcceleration" not in rows:
        print("the study did not keep train.maxAcceleration", file=sys.stderr)
        return 1
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"axes.grid": True, "grid.alpha": 0.3, "font.size": 9})
    folder = args.to or args.out
    os.makedirs(folder, exist_ok=True)
    peak_acceleration(plt, rows, os.path.join(folder, "peak_acceleration.png"))
    exceedance(plt, rows, os.path.join(folder, "exceedance.png"), os.path.join(folder, "exceedance.csv"))
    touched = contacts(table, os.path.join(folder, "contacts.csv"))
    counts = {s: rows["status"].count(s) for s in sorted(set(rows["status"]))}
    print(f"{table.num_rows} cases {counts}, {touched} in contact (a gap closed): peak_acceleration.png, "
          f"exceedance.png, exceedance.csv, contacts.csv in {folder}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
