"""Section 6.5: the constraint rule base on (a_max = 0.5 m/s^2, dh = 0.02 m) with seismic inputs
at wave speeds 1000 and 500 m/s (Figs 10, 13-15) and the split of the control effort between
the actuator and the voltage regulation (Fig. 16).

Same ground input, entry and window as seismic.py (its ground options apply). Each wave speed
runs twice: with the FMU's default, the predictive layer ("constraints"), and with the paper's
rule base alone ("reactive", control.previewHorizon = 0). The FMU's rule base keeps the gap
inside [h0 - dh, h0 + dh]; when the gap and the acceleration limit cannot both hold (rule 4)
the gap wins and the mass-steps beyond a_max are counted
(train.accelerationExceedances). Fig. 16: Delta F_max / p0 = max |f| / p0
(train.maxActuatorEffort) and Delta G_max / p0 = max |G - p0| / p0 (train.maxLevitationEffort).
A history of the last mass at v_res1 shows the rules at work.

Writes constraints_sweep.csv, history_vres1.csv, failures.csv, the PNGs and summary.json into
OUT/constraints/.
"""


import numpy as np

from ..runner import Case, run_cases
from ..variables import ModelVariables
from ..studies import (G, RESULT_HEADER, VEHICLES, Ground, Study, add_ground_options,
                        crossing_cases, failures, last_mass, legend_below, parser, progress, resonant_speeds,
                        result_rows, series, setup_matplotlib, speeds)

NAME = "constraints"
A_MAX, DH = 0.5, 0.02
RULES = {"control.constraints": True, "control.maxAcceleration": A_MAX, "control.gapBand": DH}
# "constraints": the FMU's default, the rule base with the predictive layer; "reactive": the
# paper's rule base alone (control.previewHorizon = 0), whose trends Figs 13-16 show.
REACTIVE = {**RULES, "control.previewHorizon": 0.0}
CONFIGS = {
    "w/o constraints c=1000": ({"ground.waveSpeed": 1000.0}, True),
    "constraints c=1000": ({**RULES, "ground.waveSpeed": 1000.0}, True),
    "constraints c=500": ({**RULES, "ground.waveSpeed": 500.0}, True),
    "reactive c=1000": ({**REACTIVE, "ground.waveSpeed": 1000.0}, True),
    "reactive c=500": ({**REACTIVE, "ground.waveSpeed": 500.0}, True),
}
CONSTRAINED = [label for label in CONFIGS if not label.startswith("w/o")]
STYLES = ("-", "--", ":", "-.", (0, (1, 3)))
LAST_MASS_HISTORY = ("gap", "acceleration", "actuatorForce", "levitationForce", "rule", "position")


def main(argv=None):
    args = add_ground_options(parser(__doc__.splitlines()[0])).parse_args(argv)
    plt = setup_matplotlib()
    study = Study(NAME, args)
    ground = Ground(args)
    v1, v2 = resonant_speeds(args.fmu)
    cases = crossing_cases(speeds(args), VEHICLES, CONFIGS, ground=ground)
    entry = ground.entry_time({**VEHICLES["MG-1"], "train.speed": v1 / 3.6})
    last = f"vehicle[{last_mass(args.fmu)}]"
    span = ModelVariables(args.fmu).start("bridge.span")
    history = tuple(f"{last}.{quantity}" for quantity in LAST_MASS_HISTORY)
    for label in ("w/o constraints c=1000", "constraints c=1000"):
        p = {**VEHICLES["MG-1"], **CONFIGS[label][0], "train.speed": v1 / 3.6, "train.entryTime": entry}
        cases.append(Case(p, start=ground.start_time(entry), ground=ground.record, histories=history,
                          tag={"config": f"history, {label}", "vehicle": "MG-1", "speed_kmh": v1}))
    results = run_cases(cases, args.fmu, jobs=args.jobs, progress=progress(args), desc="constraint sweep")
    sweep = [r for r in results if r.tag["config"] in CONFIGS]
    extra = {**ground.provenance(), "a_max_m_s2": A_MAX, "gap_band_m": DH}
    study.csv("constraints_sweep.csv", RESULT_HEADER, result_rows(sweep), **extra)
    fails = failures(results)
    study.csv("failures.csv", ["tag", "last_successful_time_s", "message"], [[str(t), f, m] for t, f, m in fails])
    hist = {r.tag["config"].replace("history, ", ""): r for r in results if r.tag["config"].startswith("history")}
    t = hist["constraints c=1000"].histories["time"]
    rows = []
    for i in range(len(t)):
        row = [t[i]]
        for label in ("w/o constraints c=1000", "constraints c=1000"):
            H = hist[label].histories
            row += [H[n][i] for n in history[:-1]]
        rows.append(row)
    study.csv("history_vres1.csv", ["time_s"] + [f"{n} ({lab})" for lab in ("w/o", "with") for n in history[:-1]], rows,
              case=f"MG-1 at {v1:.2f} km/h, c = 1000 m/s", **extra)

    def sweep_plot(quantity, ylabel, title, filename, extra_lines=()):
        fig, ax = plt.subplots(figsize=(8, 5.5))
        for label, style in zip(CONFIGS, STYLES):
            for name, marker in (("MG-1", "o"), ("MG-2", "s")):
                s, v = series(sweep, label, name, quantity)
                ax.plot(s, v, linestyle=style, marker=marker, ms=3, label=f"{name}, {label}")
        for y, text in extra_lines:
            ax.axhline(y, color="k", lw=0.8, ls="-.", label=text)
        for v in (v1, v2):
            ax.axvline(v, color="grey", ls="--", lw=0.6)
        ax.set_xlabel("speed (km/h)")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        legend_below(ax)
        fig.tight_layout()
        study.figure(fig, filename)
        return ax

    ax = sweep_plot("train.maxAcceleration", "a_v,max (m/s²)", "Fig. 10 - a_v,max with the constraint rule base",
                    "fig10_av_max_constraints.png", [(A_MAX, "a_max = 0.5 m/s²")])
    fig, axes = plt.subplots(1, 2, figsize=(10, 5.5), sharey=False)
    for ax, (name, number) in zip(axes, (("MG-1", 13), ("MG-2", 14))):
        h0 = VEHICLES[name]["vehicle.nominalGap"]
        for label, color in zip(CONFIGS, ("tab:red", "tab:blue", "tab:green", "tab:purple", "tab:olive")):
            s, hi = series(sweep, label, name, "train.maxGap")
            _, lo = series(sweep, label, name, "train.minGap")
            ax.plot(s, hi, "-", color=color, marker="^", ms=3, label=f"upper, {label}")
            ax.plot(s, lo, "--", color=color, marker="v", ms=3, label=f"lower, {label}")
        ax.axhspan(h0 - DH, h0 + DH, color="grey", alpha=0.15, label="band h0 ± dh")
        ax.set_title(f"Fig. {number} - {name} (h0 = {h0} m)")
        ax.set_xlabel("speed (km/h)")
        ax.set_ylabel("gap (m)")
    legend_below(axes[0], ncol=2)
    fig.tight_layout()
    study.figure(fig, "fig13_14_gaps_constraints.png")
    sweep_plot("train.maxControlEffort", "F_max / p0 (= a_v,max / g)",
               "Fig. 15 - maximum control effort (G - p0 + f)/p0, identically a_v,max / g",
               "fig15_control_effort_constraints.png")
    p0 = 20000 * G
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for label, style in zip(CONFIGS, STYLES):
        if label not in CONSTRAINED:
            continue
        for name, marker in (("MG-1", "o"), ("MG-2", "s")):
            s, fc = series(sweep, label, name, "train.maxConstraintForce")
            ax.plot(s, fc / p0, linestyle=style, marker=marker, ms=3, label=f"{name}, {label}")
    for v in (v1, v2):
        ax.axvline(v, color="grey", ls="--", lw=0.6)
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("max |F_c| / p0")
    ax.set_title("Fig. 15 with the constraint force: what the rule base spends to hold the limits")
    legend_below(ax)
    fig.tight_layout()
    study.figure(fig, "fig15_constraint_force.png")
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for name, marker in (("MG-1", "o"), ("MG-2", "s")):
        s, df = series(sweep, "constraints c=500", name, "train.maxActuatorEffort")
        _, dg = series(sweep, "constraints c=500", name, "train.maxLevitationEffort")
        ax.plot(s, df, "-", marker=marker, ms=3, label=f"{name}: ΔF_max/p0 (actuator, f)")
        ax.plot(s, dg, "--", marker=marker, ms=3, label=f"{name}: ΔG_max/p0 (voltage regulation, G - p0)")
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("effort / p0")
    ax.set_title("Fig. 16 - control effort split, constraints on, c = 500 m/s")
    legend_below(ax, ncol=2)
    fig.tight_layout()
    study.figure(fig, "fig16_effort_split.png")

    fig, axes = plt.subplots(3, 1, figsize=(8, 7.5), sharex=True)
    for label, style in (("w/o constraints c=1000", "-"), ("constraints c=1000", "--")):
        H = hist[label].histories
        on = (H[f"{last}.position"] > -20) & (H[f"{last}.position"] < span + 20)  # on the bridge, 20 m either side
        axes[0].plot(H["time"][on], H[f"{last}.gap"][on], style, lw=0.8, label=label)
        axes[1].plot(H["time"][on], H[f"{last}.acceleration"][on], style, lw=0.8, label=label)
        if label.startswith("constraints"):
            axes[2].step(H["time"][on], H[f"{last}.rule"][on], where="post", lw=0.8, color="tab:orange")
    h0 = VEHICLES["MG-1"]["vehicle.nominalGap"]
    axes[0].axhspan(h0 - DH, h0 + DH, color="grey", alpha=0.15)
    axes[1].axhspan(-A_MAX, A_MAX, color="grey", alpha=0.15)
    axes[0].set_ylabel("gap (m)")
    axes[1].set_ylabel("acceleration (m/s²)")
    axes[2].set_ylabel("active rule (eq. 27)")
    axes[2].set_xlabel("time (s)")
    axes[0].legend()
    axes[0].set_title(f"Last mass of MG-1 at {v1:.1f} km/h, seismic c = 1000 m/s (grey: the limits)")
    fig.tight_layout()
    study.figure(fig, "history_vres1.png")

    summary = {"ground": extra, "resonant_speeds_kmh": [v1, v2], "failures": [[str(t), f, m] for t, f, m in fails]}
    for name in VEHICLES:
        m = {}
        for label in CONFIGS:
            s, a = series(sweep, label, name, "train.maxAcceleration")
            _, lo = series(sweep, label, name, "train.minGap")
            _, hi = series(sweep, label, name, "train.maxGap")
            _, eff = series(sweep, label, name, "train.maxControlEffort")
            _, df = series(sweep, label, name, "train.maxActuatorEffort")
            _, dg = series(sweep, label, name, "train.maxLevitationEffort")
            _, ex = series(sweep, label, name, "train.accelerationExceedances")
            _, fc = series(sweep, label, name, "train.maxConstraintForce")
            below = s < v2
            m[label] = {"min_gap": float(np.nanmin(lo)), "max_gap": float(np.nanmax(hi)),
                        "peak_av_max": float(np.nanmax(a)), "min_av_max": float(np.nanmin(a)),
                        "max_control_effort": float(np.nanmax(eff)),
                        "mean_effort_below_vres2": float(np.nanmean(eff[below])) if below.any() else None,
                        "mean_effort_above_vres2": float(np.nanmean(eff[~below])) if (~below).any() else None,
                        "max_actuator_effort": float(np.nanmax(df)), "max_levitation_effort": float(np.nanmax(dg)),
                        "actuator_dominates_share": float(np.mean(df[np.isfinite(df)] > dg[np.isfinite(dg)])),
                        "max_exceedances": float(np.nanmax(ex)), "max_constraint_force_p0": float(np.nanmax(fc)) / (20000 * G), "speeds": s.tolist(), "control_effort": eff.tolist()}
        summary[name] = m
    study.summary.update(summary)
    print(f"Constraint rule base (section 6.5): a_max = {A_MAX} m/s2, dh = {DH} m")
    for name in VEHICLES:
        for label in CONSTRAINED:
            q = summary[name][label]
            print(f"  {name}, {label}: gap {q['min_gap']:.4f}..{q['max_gap']:.4f} m, a_v,max up to {q['peak_av_max']:.2f} m/s2 "
                  f"({q['max_exceedances']:.0f} mass-steps beyond a_max at worst), F_max/p0 up to {q['max_control_effort']:.3f}, "
                  f"actuator > regulation at {100 * q['actuator_dominates_share']:.0f}% of speeds")
    print(f"  discarded runs: {len(fails)}")
    return study.finish()


if __name__ == "__main__":
    main()
