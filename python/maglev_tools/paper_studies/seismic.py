"""Section 6.4: the crossing with horizontal ground motion and wave passage (Figs 10-15).

The left tower follows the record's displacement (the TAP017 EW stand-in for the paper's
TAP003, see data/PROVENANCE.md), the right one the same delayed by L / c (ground.rightFromLag,
c = ground.waveSpeed = 1000 m/s). The train enters at record time --entry (default: the FMU's
train.entryTime, which centres the crossing at 218 km/h on the record's peak ground velocity at
44.0 s; the paper entered at its record's intensive zone, 25 s). Every run starts --lead s (default 20) before the
entry with the bridge at rest (window_check.csv measures what that costs against the whole
record); the runs without ground motion use the same window.

Figures: Fig. 10 a_v,max against speed with and without seismic inputs, Fig. 11 a_b,max along
the span at the resonant speeds, Fig. 12 the ground displacement with the crossing window,
Figs 13-14 the upper and lower gaps of MG-1 and MG-2 against speed, Fig. 15 F_max / p0 against
speed (w/o constraints; c = 500 m/s too).

Writes seismic_sweep.csv, fig11_profiles.csv, window_check.csv, failures.csv and the PNGs,
summary.json into OUT/seismic/.
"""

import os

import numpy as np

from ..runner import Case, crossing_window, run_cases
from ..studies import (G, RESULT_HEADER, VEHICLES, Ground, Study, add_ground_options,
                        crossing_cases, failures, legend_below, parser, profile, progress, resonant_speeds, result_rows,
                        series, setup_matplotlib, speeds, stations)

NAME = "seismic"
CONFIGS = {"no ground motion": ({}, False), "seismic c=1000": ({"ground.waveSpeed": 1000.0}, True),
           "seismic c=500": ({"ground.waveSpeed": 500.0}, True)}


def gap_plot(plt, results, name, h0, configs, title):
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for (label, color) in zip(configs, ("tab:blue", "tab:red", "tab:purple", "tab:green")):
        s, upper = series(results, label, name, "train.maxGap")
        _, lower = series(results, label, name, "train.minGap")
        ax.plot(s, upper, "-", color=color, marker="^", ms=3, label=f"upper, {label}")
        ax.plot(s, lower, "--", color=color, marker="v", ms=3, label=f"lower, {label}")
    ax.axhline(h0, color="k", lw=0.6)
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("gap (m)")
    ax.set_title(title)
    legend_below(ax)
    fig.tight_layout()
    return fig


def main(argv=None):
    args = add_ground_options(parser(__doc__.splitlines()[0])).parse_args(argv)
    plt = setup_matplotlib()
    study = Study(NAME, args)
    ground = Ground(args)
    v1, v2 = resonant_speeds(args.fmu)
    configs = dict(CONFIGS)
    cases = crossing_cases(speeds(args), VEHICLES, configs, ground=ground)
    cases += crossing_cases([v1, v2], VEHICLES, {f"resonant, {k}": v for k, v in CONFIGS.items() if k != "seismic c=500"},
                            ground=ground)
    # Window check: the default lead against the whole record and shorter leads (MG-1, v_res1).
    base = {**VEHICLES["MG-1"], "train.speed": v1 / 3.6}
    entry = ground.entry_time(base)
    base["train.entryTime"] = entry
    leads = [None, 30.0, 20.0, 10.0, 5.0, 2.0]
    cases += [Case(dict(base), start=ground.record.start if lead is None else max(ground.record.start, entry - lead),
                   ground=ground.record, tag={"config": "window", "lead": lead}) for lead in leads]
    results = run_cases(cases, args.fmu, jobs=args.jobs, progress=progress(args), desc="seismic sweep")
    sweep = [r for r in results if r.tag["config"] in configs]
    extra = ground.provenance()
    study.csv("seismic_sweep.csv", RESULT_HEADER, result_rows(sweep), **extra)
    resonant = {(r.tag["config"], r.tag["vehicle"], r.tag["speed_kmh"]): r for r in results
                if r.tag["config"].startswith("resonant")}
    study.csv("fig11_profiles.csv", ["config", "vehicle", "speed_kmh", "x_over_L", "ab_max_m_s2"],
              [[c.replace("resonant, ", ""), n, kmh, x, a] for (c, n, kmh), r in resonant.items()
               for x, a in zip(stations(r), profile(r))], **extra)
    window = [r for r in results if r.tag["config"] == "window"]
    reference = window[0]
    wrows = []
    for r in window:
        lead = r.tag["lead"]
        wrows.append(["whole record" if lead is None else lead, r["train.maxAcceleration"], r["train.minGap"],
                      r["train.maxGap"], r["bridge.maxMidspanAcceleration"],
                      100 * (r["train.maxAcceleration"] / reference["train.maxAcceleration"] - 1)])
    study.csv("window_check.csv", ["lead_s", "train_maxAcceleration", "train_minGap", "train_maxGap",
                                   "bridge_maxMidspanAcceleration", "av_max_change_vs_whole_record_percent"], wrows,
              case=f"MG-1 at v_res1 = {v1:.2f} km/h, c = 1000 m/s, entry {entry} s", **extra)
    fails = failures(results)
    study.csv("failures.csv", ["tag", "last_successful_time_s", "message"], [[str(t), f, m] for t, f, m in fails])

    # Fig. 10
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for label, style in (("no ground motion", "-"), ("seismic c=1000", "--"), ("seismic c=500", ":")):
        for name, marker in (("MG-1", "o"), ("MG-2", "s")):
            s, a = series(sweep, label, name, "train.maxAcceleration")
            ax.plot(s, a, style, marker=marker, ms=3, label=f"{name}, {label}")
    ax.axhline(0.05 * G, color="k", lw=0.8, ls="-.", label="0.05 g")
    for v in (v1, v2):
        ax.axvline(v, color="grey", ls="--", lw=0.6)
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("a_v,max (m/s²)")
    ax.set_title(f"Fig. 10 - a_v,max with seismic inputs ({ground.raw.title.split(',')[0]} "
                 f"{os.path.basename(ground.raw.source)}, entry {ground.entry_option} s)", fontsize=9)
    legend_below(ax)
    fig.tight_layout()
    study.figure(fig, "fig10_av_max_seismic.png")

    # Fig. 11
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for (c, name, kmh), r in sorted(resonant.items()):
        seismic = "seismic" in c
        ax.plot(stations(r), profile(r), ls="-" if kmh == v1 else "--", marker="o" if name == "MG-1" else "s", ms=3,
                color=("tab:red" if kmh == v1 else "tab:orange") if seismic else ("tab:blue" if kmh == v1 else "tab:cyan"),
                label=f"{name}, {kmh:.1f} km/h, {c.replace('resonant, ', '')}")
    ax.axhline(0.5 * G, color="k", lw=0.8, ls="-.", label="0.5 g")
    ax.set_xlabel("x / L")
    ax.set_ylabel("a_b,max (m/s²)")
    ax.set_title("Fig. 11 - seismic effect on a_b,max along the span (resonant speeds)")
    legend_below(ax, ncol=2)
    fig.tight_layout()
    study.figure(fig, "fig11_ab_max_seismic.png")

    # Fig. 12
    fig, ax = plt.subplots()
    rec = ground.record
    ax.plot(rec.time, 100 * rec.values, color="k", lw=0.7)
    _, leave = crossing_window(base, args.fmu)
    ax.axvspan(entry, leave, color="tab:red", alpha=0.2, label=f"crossing at {v1:.0f} km/h")
    ax.axvspan(ground.start_time(entry), entry, color="grey", alpha=0.15, label="simulated lead (bridge starts at rest)")
    ax.set_xlabel("record time (s)")
    ax.set_ylabel("EW ground displacement (cm)")
    ax.set_title(f"Fig. 12 - ground displacement: {ground.raw.title} (stand-in for TAP003)", fontsize=9)
    ax.legend()
    fig.tight_layout()
    study.figure(fig, "fig12_ground_displacement.png")

    # Figs 13-14
    for name, number in (("MG-1", 13), ("MG-2", 14)):
        h0 = VEHICLES[name]["vehicle.nominalGap"]
        fig = gap_plot(plt, sweep, name, h0, configs, f"Fig. {number} - upper/lower air gaps of {name} (h0 = {h0} m)")
        study.figure(fig, f"fig{number}_gaps_{name.replace('-', '')}.png")

    # Fig. 15
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for label, style in (("no ground motion", "-"), ("seismic c=1000", "--"), ("seismic c=500", ":")):
        for name, marker in (("MG-1", "o"), ("MG-2", "s")):
            s, f = series(sweep, label, name, "train.maxControlEffort")
            ax.plot(s, f, style, marker=marker, ms=3, label=f"{name}, {label}")
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("F_max / p0")
    ax.set_title("Fig. 15 - maximum control effort, w/o constraints")
    legend_below(ax)
    fig.tight_layout()
    study.figure(fig, "fig15_control_effort.png")

    summary = {"ground": extra, "resonant_speeds_kmh": [v1, v2], "failures": [[str(t), f, m] for t, f, m in fails],
               "window_check": wrows}
    for name in VEHICLES:
        m = {}
        for label in configs:
            s, a = series(sweep, label, name, "train.maxAcceleration")
            _, lo = series(sweep, label, name, "train.minGap")
            _, hi = series(sweep, label, name, "train.maxGap")
            _, eff = series(sweep, label, name, "train.maxControlEffort")
            _, beam = series(sweep, label, name, "bridge.maxBeamAcceleration")
            m[label] = {"peak_av_max": float(np.nanmax(a)), "peak_speed_kmh": float(s[int(np.nanargmax(a))]),
                        "min_av_max": float(np.nanmin(a)),
                        "share_above_0.05g": float(np.mean(a[np.isfinite(a)] > 0.05 * G)),
                        "min_gap": float(np.nanmin(lo)), "max_gap": float(np.nanmax(hi)),
                        "max_control_effort": float(np.nanmax(eff)), "mean_control_effort": float(np.nanmean(eff)),
                        "peak_beam_acceleration": float(np.nanmax(beam))}
        for c in ("no ground motion", "seismic c=1000"):
            for kmh in (v1, v2):
                r = resonant[(f"resonant, {c}", name, kmh)]
                m[c][f"av_max_at_{kmh:.1f}"] = r["train.maxAcceleration"]
                m[c][f"beam_peak_at_{kmh:.1f}"] = float(max(profile(r)))
                m[c][f"midspan_at_{kmh:.1f}"] = r["bridge.maxMidspanAcceleration"]
        summary[name] = m
    study.summary.update(summary)
    print(f"Seismic (section 6.4): {ground.raw.title}, entry {ground.entry_option} s, lead {args.lead} s")
    for name in VEHICLES:
        calm, quake = summary[name]["no ground motion"], summary[name]["seismic c=1000"]
        print(f"  {name}: at v_res1 a_v,max {calm[f'av_max_at_{v1:.1f}']:.3f} -> {quake[f'av_max_at_{v1:.1f}']:.3f} m/s2; "
              f"beam peak {calm[f'beam_peak_at_{v1:.1f}']:.2f} -> {quake[f'beam_peak_at_{v1:.1f}']:.2f} m/s2; "
              f"gaps {quake['min_gap']:.4f}..{quake['max_gap']:.4f} m; "
              f"{100 * quake['share_above_0.05g']:.0f}% of speeds above 0.05 g")
    print(f"  window check (a_v,max change vs whole record, %): "
          + ", ".join(f"{row[0]}: {row[-1]:+.2f}" for row in wrows[1:]))
    print(f"  discarded runs: {len(fails)}")
    return study.finish()


if __name__ == "__main__":
    main()
