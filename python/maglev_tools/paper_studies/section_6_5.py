"""Section 6.5 against the physical limit (issue 13): for each scenario, a_v,max, the gap range and
the peak jerk with no rule base, the reactive rule base and the predictive layer (preview 0.4 s), beside the LP bound (the smallest
peak acceleration of any trajectory that keeps the gap in the band, python/maglev_tools/lp_bound.py).

MG-1, a_max = 0.5 m/s^2, dh = 0.02 m, smooth rail, 16 modes, the FMU's step (5 ms), tower inputs
linear over each step (with derivatives); the predictive layer also with held inputs and each kind
at a quarter of the default internal step (LAYER_VARIANTS). Scenarios: the TAP017 EW record as the demo (entry 42.5 s;
the ground options apply) at c = 1000 m/s and 218 km/h, 300 km/h, and c = 500 m/s at 218 km/h; a
0.1 m raised-cosine tower pulse of 1 s starting at the entry, 218 km/h; without --quick also
c = 1000 m/s at 150, 250 and 350 km/h, the pulse ending at the entry and the pulse ending a second
before it (the bridge then vibrates freely under still ground while the train crosses), and the El
Centro 1940 N-S record (data/IELC180.AT2, entry 4 s: the strongest shaking, at 1-2 Hz, which no
extrapolation of the towers sees coming) at c = 1000 m/s and 218 km/h. The guideway height under each mass for the bound,
z_k = y_k - (h_k - h0), is taken from the run without the rule base. Each row has two bounds
(lp_bound.py): `lp_bound`, each mass at rest until it enters (lead 0: the reactive rule base sees
only the present), over the crossing window as before, and `lp_bound_lead`, each mass free to move
from the predictive layer's horizon before its entry (lead = the predictive configuration's
control.previewHorizon), over a window that begins that lead plus PRE_ENTRY_MARGIN before the first
mass's entry: the layer, seeing the entry coming, may leave its rest before it, so only the second
bound is fair to it. The jerk is the largest |a(t + dt) - a(t)| / dt of any mass over the crossing window.

Writes section_6_5.csv and summary.json into OUT/section_6_5/.
"""


import numpy as np

from ..lp_bound import crossing_bound
from ..records import Record, displacement, read_record
from ..runner import Case, calculated_parameters, crossing_window, run_cases
from ..studies import (MG1, Ground, Study, add_ground_options, default_record_path, last_mass, legend_below,
                        parser, progress, setup_matplotlib)
from ..variables import ModelVariables

NAME = "section_6_5"
A_MAX, DH, STEP = 0.5, 0.02, 0.005
RULES = {"control.maxAcceleration": A_MAX, "control.gapBand": DH}
PREVIEW = 0.4
CONFIGS = {"no rule base": {"control.constraints": False},
           "reactive": {"control.constraints": True, "control.previewHorizon": 0.0},
           "predictive": {"control.constraints": True, "control.previewHorizon": PREVIEW}}
# The predictive layer again with the inputs held over each communication step (what
# fmpy.simulate_fmu and every FMI 3.0 importer send), and both kinds at a quarter of the default
# internal step: (input derivatives sent, divisor of the internal step). The configurations
# above have linear inputs at the default step.
LAYER_VARIANTS = {"predictive, held": (False, 1), "predictive, quarter step": (True, 4),
                  "predictive, held, quarter step": (False, 4)}
# Guideway samples recorded before the first mass's entry beyond the lead (s): some samples at rest
# ahead of the first free one, so that the lead is never cut short by the start of the window.
PRE_ENTRY_MARGIN = 0.1


def pulse_record(entry, lead, shift=0.0):
    """0.1 m raised cosine over 1 s from `shift` seconds after the entry, at rest before and after."""
    t = np.arange(0.0, lead + 10.0, 0.001) + (entry - lead)
    begin = entry + shift
    d = np.where((t >= begin) & (t <= begin + 1.0), 0.05 * (1 - np.cos(2 * np.pi * (t - begin))), 0.0)
    return Record("0.1 m raised-cosine pulse, 1 s", 0.001, d, start=t[0], kind="displacement")


# Pulse scenarios: the time from the entry to the pulse's start (s).
PULSES = {"pulse 0.1 m": 0.0, "pulse 0.1 m ending at the entry": -1.0,
          "pulse 0.1 m ending 1 s before the entry": -2.0}
# A second record (not the one the layer was tuned on) and the first mass's entry in it (s).
EL_CENTRO = default_record_path("IELC180.AT2")
EL_CENTRO_ENTRY = 4.0


def preview_horizon(parameters, variables):
    """The predictive layer's horizon (s): control.previewHorizon of `parameters`, else the FMU's default."""
    horizon = parameters.get("control.previewHorizon")
    return float(variables.start("control.previewHorizon") if horizon is None else horizon)


def guideway_under_masses(histories, selected, k_last, h0):
    """The guideway height under each mass, z_k = y_k - (h_k - h0) (m), on the `selected` samples."""
    return [histories[f"vehicle[{k}].displacement"][selected] - (histories[f"vehicle[{k}].gap"][selected] - h0)
            for k in range(1, k_last + 1)]


def scenarios(args, ground):
    rows = [("TAP017 EW", 1000.0, 218.0), ("TAP017 EW", 1000.0, 300.0), ("TAP017 EW", 500.0, 218.0),
            ("pulse 0.1 m", 1000.0, 218.0)]
    if not args.quick:
        rows += [("TAP017 EW", 1000.0, v) for v in (150.0, 250.0, 350.0)]
        rows += [("pulse 0.1 m ending at the entry", 1000.0, 218.0),
                 ("pulse 0.1 m ending 1 s before the entry", 1000.0, 218.0), ("El Centro 1940 N-S", 1000.0, 218.0)]
    elif args.quick:
        rows = rows[:1] + rows[3:]
    return rows


def main(argv=None):
    args = add_ground_options(parser(__doc__.splitlines()[0])).parse_args(argv)
    study = Study(NAME, args)
    ground = Ground(args)
    k_last = last_mass(args.fmu)
    variables = ModelVariables(args.fmu)
    names = [f"vehicle[{k}].{q}" for k in range(1, k_last + 1) for q in ("acceleration", "gap", "displacement")]
    cases = []
    bound_leads = {}  # scenario -> the lead (s) of its second bound: the predictive layer's horizon
    for source, c, kmh in scenarios(args, ground):
        scenario = f"{source}, c = {c:.0f} m/s, {kmh:.0f} km/h"
        base = {**MG1, **RULES, "ground.waveSpeed": c, "train.speed": kmh / 3.6}
        lead = bound_leads[scenario] = preview_horizon({**base, **CONFIGS["predictive"]}, variables)
        # The runs start --lead s (20 by default) before the entry, and at least early enough that the
        # guideway under the first mass is recorded over the bound's lead before its entry (not before
        # the record, though: a record that begins later fails the check below).
        run_lead = max(ground.lead, lead + PRE_ENTRY_MARGIN + STEP)
        entry = ground.entry_time(base)
        if source.startswith("TAP017"):
            record = ground.record
        elif source.startswith("El Centro"):
            record, entry = displacement(read_record(EL_CENTRO), baseline=ground.baseline), EL_CENTRO_ENTRY
        else:
            record = pulse_record(entry, run_lead, PULSES[source])
        start = max(record.start, entry - run_lead)
        for label, extra in CONFIGS.items():
            p = {**base, **extra, "train.entryTime": entry}
            cases.append(Case(p, start=start, ground=record, step=STEP, histories=tuple(names),
                              tag={"scenario": scenario, "config": label}))
        layer = {**base, **CONFIGS["predictive"], "train.entryTime": entry}
        internal_step = calculated_parameters(dict(layer), args.fmu)["solver.internalStep"]
        for label, (derivatives, divisor) in LAYER_VARIANTS.items():
            p = {**layer, **({"solver.timeStep": internal_step / divisor} if divisor > 1 else {})}
            cases.append(Case(p, start=start, ground=record, step=STEP, histories=tuple(names),
                              input_derivatives=derivatives, tag={"scenario": scenario, "config": label}))
    results = run_cases(cases, args.fmu, jobs=args.jobs, progress=progress(args), desc="section 6.5")
    h0 = MG1["vehicle.nominalGap"]
    table = {}
    for r in results:
        p = next(c.parameters for c in cases if c.tag == r.tag)
        t0, t1 = crossing_window(p, args.fmu)
        H = r.histories
        inside = (H["time"] >= t0 - 1e-9) & (H["time"] <= t1 + 1e-9)
        acc = np.array([H[f"vehicle[{k}].acceleration"][inside] for k in range(1, k_last + 1)])
        gap = np.array([H[f"vehicle[{k}].gap"][inside] for k in range(1, k_last + 1)])
        row = table.setdefault(r.tag["scenario"], {})
        row[r.tag["config"]] = {"ok": r.ok, "av_max": float(r["train.maxAcceleration"]),
                                "min_gap": float(r["train.minGap"]), "max_gap": float(r["train.maxGap"]),
                                "jerk": float(np.max(np.abs(np.diff(acc, axis=1))) / STEP),
                                "max_constraint_force_p0": float(r["train.maxConstraintForce"]) / (20000 * 9.81),
                                "comfort_exceedance_time_s": float(r["train.comfortExceedanceTime"]),
                                "preview_fallbacks": int(r["train.previewFallbacks"]),
                                "in_band": bool(np.all((gap >= h0 - DH - 1e-6) & (gap <= h0 + DH + 1e-6)))}
        if r.tag["config"] == "no rule base":
            # Lead 0 over the crossing window, as the bound always was (its digits unchanged).
            row["lp_bound"] = crossing_bound(guideway_under_masses(H, inside, k_last, h0), STEP, DH)[0]
            lead = bound_leads[r.tag["scenario"]]
            window_start = t0 - lead - PRE_ENTRY_MARGIN
            if H["time"][0] > window_start + 1e-9:
                raise RuntimeError(f"{r.tag['scenario']}: the guideway is recorded from {H['time'][0]} s, "
                                   f"later than the lead of {lead} s before the entry at {t0} s needs")
            ahead = (H["time"] >= window_start - 1e-9) & (H["time"] <= t1 + 1e-9)
            row["lp_bound_lead"] = crossing_bound(guideway_under_masses(H, ahead, k_last, h0), STEP, DH, lead=lead)[0]
            row["bound_lead_s"] = lead
    csv_rows = []
    for scenario, row in table.items():
        bound, bound_lead = row["lp_bound"], row["lp_bound_lead"]
        for label in [*CONFIGS, *LAYER_VARIANTS]:
            q = row[label]
            q["ratio_to_bound"] = q["av_max"] / bound if bound > 0 else None
            q["ratio_to_bound_lead"] = q["av_max"] / bound_lead if bound_lead > 0 else None
            csv_rows.append([scenario, label, q["av_max"], q["min_gap"], q["max_gap"], q["jerk"],
                             q["max_constraint_force_p0"], q["comfort_exceedance_time_s"], bound, q["ratio_to_bound"],
                             row["bound_lead_s"], bound_lead, q["ratio_to_bound_lead"]])
    study.csv("section_6_5.csv", ["scenario", "config", "av_max_m_s2", "min_gap_m", "max_gap_m", "jerk_m_s3",
                                  "max_constraint_force_over_p0", "comfort_exceedance_time_s", "lp_bound_m_s2",
                                  "ratio_to_bound", "bound_lead_s", "lp_bound_lead_m_s2", "ratio_to_bound_lead"],
              csv_rows,
              **ground.provenance(), a_max_m_s2=A_MAX, gap_band_m=DH, step_s=STEP, modes=16)
    plt = setup_matplotlib()
    fig, ax = plt.subplots(figsize=(9, 5.5))
    x = np.arange(len(table))
    width = 0.16
    for i, (label, color) in enumerate((("no rule base", "tab:red"), ("reactive", "tab:blue"),
                                        ("predictive", "tab:purple"))):
        ax.bar(x + (i - 2) * width, [row[label]["av_max"] for row in table.values()], width, color=color, label=label)
    ax.bar(x + width, [row["lp_bound"] for row in table.values()], width, color="tab:green", label="LP bound, lead 0")
    leads = sorted({row["bound_lead_s"] for row in table.values()})
    ax.bar(x + 2 * width, [row["lp_bound_lead"] for row in table.values()], width, color="tab:olive",
           label=f"LP bound, lead {'/'.join(f'{h:g}' for h in leads)} s")
    ax.axhline(A_MAX, color="k", lw=0.8, ls="-.", label="a_max")
    ax.set_xticks(x, [s.replace(", ", "\n", 1) for s in table], fontsize=7)
    ax.set_ylabel("a_v,max (m/s²)")
    ax.set_title(f"Section 6.5: peak acceleration against the LP bound (dh = {DH} m)")
    legend_below(ax, ncol=4)
    fig.tight_layout()
    study.figure(fig, "section_6_5.png")
    study.summary.update({"scenarios": table, "a_max_m_s2": A_MAX, "gap_band_m": DH, "step_s": STEP,
                          "layer_variants": list(LAYER_VARIANTS)})
    print(f"Section 6.5 against the LP bound (a_max = {A_MAX} m/s2, dh = {DH} m, dt = {STEP} s, 16 modes)")
    for scenario, row in table.items():
        parts = [f"{label}: {row[label]['av_max']:.3f} m/s2, gap {row[label]['min_gap']:.4f}..{row[label]['max_gap']:.4f} m, "
                 f"jerk {row[label]['jerk']:.0f} m/s3" for label in CONFIGS]
        print(f"  {scenario}: " + "; ".join(parts) + f"; LP bound {row['lp_bound']:.3f} m/s2, "
              f"with a lead of {row['bound_lead_s']:g} s {row['lp_bound_lead']:.3f} m/s2")
        print("    predictive by input kind: " + "; ".join(f"{label.removeprefix('predictive, ')} {row[label]['av_max']:.3f}"
                                                         for label in LAYER_VARIANTS))
    print(f"(predictive: control.previewHorizon = {PREVIEW} s, control.maxJerk default)")
    return study.finish()


if __name__ == "__main__":
    main()
