"""Writes OUT/REPORT.md from the studies' summary.json files: every number the paper states
beside the FMU's, and where and why they differ, with the figures of FIGURES. Usage: maglev-bridge
study report --out DIR [--export docs/report] (the repository's copy: REPORT.md and its figures)."""

import argparse
import json
import os
import re

from .. import paper

G = 9.81


def load(out, name):
    path = os.path.join(out, name, "summary.json")
    if not os.path.exists(path):
        return None
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def f(x, digits=3):
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    return f"{x:.{digits}g}"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def beam_words(t, v1):
    quake = t["MG-1"]["seismic c=1000"]
    at_v1, peak = quake[f"beam_peak_at_{v1:.1f}"], quake["peak_beam_acceleration"]
    words = (f"The beam's largest acceleration at v_res1 is {at_v1:.2f} m/s^2 "
             f"({'above' if at_v1 > 0.5 * G else 'below'} the paper's 'slightly greater than 0.5 g' = 4.9 m/s^2), "
             f"and {peak:.2f} m/s^2 over the whole sweep at c = 1000 m/s.")
    return words


RAIL_QUANTITIES = {"train.maxAcceleration": ("a_v,max (m/s^2)", 3), "train.minGap": ("min gap (m)", 4),
                   "train.maxGap": ("max gap (m)", 4),
                   "bridge.maxDeckAcceleration": ("deck acceleration, EN 1990 band (m/s^2)", 3),
                   "train.maxComfortRms": ("W_k r.m.s., largest (m/s^2)", 3)}


def rail_seeds_section(t):
    """Section of the rail_seeds study: smooth / median (min..max) over the seeds."""
    n, g = t["seeds"], t["ground"]
    steps = sorted(set(t["internal_step_s"].values()))
    band = t["rail_band_m"]
    md = ["## The seismic and constraint studies on the irregular rail, over seeds (issue 14)\n",
          f"{t['vehicle']} with the {g['record']} record as in section 6.4 (entry at record time {g['entry_time']} s, "
          f"from {g['lead_time_s']} s before it with the bridge at rest, tower inputs linear over each step), at the "
          f"FMU's default internal step (solver.timeStep = 0: automatic, "
          f"{' / '.join(f'{h} s' for h in steps)} here), communication step {t['communication_step_s']} s, "
          f"{t['modes']} modes. Reactive rule base: control.constraints with control.previewHorizon = 0, "
          f"dh = {t['gap_band_m']} m, a_max = {t['a_max_m_s2']} m/s^2, both at c = 1000 m/s; predictive layer: "
          f"the same with control.previewHorizon = {t['preview_horizon_s']} s. Rail: the Fig. 4 irregularity "
          f"(track.irregularity) over track.minWavelength .. track.maxWavelength = {band[0]:g} .. {band[1]:g} m, "
          f"sigma_r = {t['sigma_r_mm']:.2f} mm, seeds 1..{n}. Each cell: smooth rail / median (min..max) over the "
          f"{n} seeds.\n"]
    rows = []
    results = {config: t["results"][config] for config in t["configs"]}  # the study's order, not json's
    for config, speeds in results.items():
        for kmh in (f"{v:.0f}" for v in t["speeds_kmh"]):
            row = [config, kmh]
            for name, (_, digits) in RAIL_QUANTITIES.items():
                c = speeds[kmh][name]
                row.append(" / ".join(f"{c[k]:.{digits}f}" for k in ("smooth", "median"))
                           + f" ({c['min']:.{digits}f}..{c['max']:.{digits}f})")
            rows.append(row)
    md.append(table(["configuration", "speed (km/h)"] + [label for label, _ in RAIL_QUANTITIES.values()], rows))
    per_config, worst = [], None
    for config, speeds in results.items():
        a = [q["train.maxAcceleration"] for q in speeds.values()]
        width = max(100 * (c["max"] - c["min"]) / c["median"] for c in a)
        shifts = [100 * (c["median"] / c["smooth"] - 1) for c in a]
        per_config.append(f"{config} {width:.0f} % (median {min(shifts):+.0f} .. {max(shifts):+.0f} % from smooth)")
        if worst is None or max(shifts) > worst[1]:
            worst = (config, max(shifts))
    held = all(q["train.minGap"]["min"] >= t["nominal_gap_m"] - t["gap_band_m"] - 1e-6
               and q["train.maxGap"]["max"] <= t["nominal_gap_m"] + t["gap_band_m"] + 1e-6
               for config in t["rule_base_configs"] for q in t["results"][config].values())
    md.append(f"\nWidest spread of a_v,max over the {n} seeds, (max - min) / median, at any speed: "
              + "; ".join(per_config) + ". "
              f"The spread is the share of each number that belongs to one draw of the rail: a difference smaller "
              f"than it (between speeds, configurations or against the smooth rail) is not resolved by a single "
              f"seed, and the rail weighs most on the {worst[0]} (median up to {worst[1]:+.0f} % over the smooth "
              f"rail), while "
              + ("every seed's gap stays in the band with the rule base." if held else
                 "**some seed's gap leaves the band with the rule base** (rail_seeds.csv).") + "\n")
    return "\n".join(md)


def vertical_cell(r):
    """The a_v,max, gap range and deck cells of one row of the vertical study (a contact named)."""
    if r["status"] == "ok":
        return [f"{r['av_max']:.4f}", f"{r['min_gap']:.4f}..{r['max_gap']:.4f}", f"{r['deck_en1990']:.3f}"]
    if r["status"] == "contact":
        return [f"contact: mass {r['contact_mass']} at t = {r['contact_time']:.4f} s", "-", "-"]
    return [f"{r['status']} at t = {r.get('failed_at')} s", "-", "-"]


def span(values, digits=2, sign=""):
    """'low..high' of `values` as printed, or the one number when both print alike."""
    low, high = f"{min(values):{sign}.{digits}f}", f"{max(values):{sign}.{digits}f}"
    return low if low == high else f"{low}..{high}"


class VerticalRows:
    """The vertical study's rows, picked by control, ground and wave speed."""

    def __init__(self, t):
        self.rows, self.settings = t["rows"], t["settings"]

    def pick(self, control, ground, wave=None):
        """The rows of `control` and `ground` (at wave speed `wave`, or every one; still ground at all)."""
        return [r for r in self.rows if r["control"] == control and r["ground"] == ground
                and (wave is None or r["wave_speed"] in (wave, None))]

    @staticmethod
    def ok(rows, key):
        """`key` of the rows that ran to the end."""
        return [r[key] for r in rows if r["status"] == "ok"]

    @staticmethod
    def change(a, b, key):
        """Percent changes of `key` from rows b to rows a at the same speed and wave speed (both ok)."""
        by = {(r["speed_kmh"], r["wave_speed"]): r for r in b if r["status"] == "ok"}
        return [100 * (r[key] / by[(r["speed_kmh"], r["wave_speed"])][key] - 1) for r in a
                if r["status"] == "ok" and (r["speed_kmh"], r["wave_speed"]) in by]

    def ratio(self, rows, key):
        """`key` of each ok row over the still-ground row of the same speed and control."""
        calm = {(q["control"], q["speed_kmh"]): q for q in self.rows if q["ground"] == "no ground motion"}
        return [r[key] / calm[(r["control"], r["speed_kmh"])][key] for r in rows if r["status"] == "ok"]


def vertical_intro(c):
    """The section's title and what every number of it was run with."""
    return ["## Vertical ground motion (issue 25; this project's addition, not the paper's)\n",
            f"{c['vehicle']} crossing under El Centro 1940 Array #9 (NGA-West2 RSN 6, data/PROVENANCE.md): the "
            f"`{c['horizontal_record']['record_file']}` component moves the towers horizontally "
            f"(ground.displacementLeft), the `{c['vertical_record']['record_file']}` component vertically "
            "(ground.verticalDisplacementLeft), or both; the right tower follows the left one delayed by L / c in "
            "both components (ground.rightFromLag). Displacements by trapezoidal double integration of the "
            f"accelerograms, no baseline correction; the first mass enters at record time {c['entry_time_s']} s, "
            "each run starts at the record's start with the bridge at rest. **Every number of this section**: "
            f"inputs linear (value and input derivative) on {c['communication_step_s'] * 1000:g} ms communication "
            f"steps, internal step {c['internal_step_s']} s (solver.timeStep = 0: automatic), {c['modes']} modes, "
            f"beam modes {'stepped exactly' if c['exact_beam'] else 'by Newmark'} (solver.exactBeam), unless the "
            "convergence table says otherwise. Control: 'none' = no rule base (control.constraints = false); "
            f"'predictive' = control.constraints = true with the default horizon (control.previewHorizon = "
            f"{c['preview_horizon_s']} s, a_max = {c['a_max_m_s2']} m/s^2, dh = {c['gap_band_m']} m, h0 = "
            f"{c['nominal_gap_m']} m). The deck acceleration is bridge.maxDeckAcceleration, the largest over the "
            "stations in the EN 1990 A2.4.4.2.1 band (relative to the line between the towers, "
            "docs/INTERPRETATION.md). A run in which a gap closes stops there: 'contact'. "
            "`models/examples/vertical_study.rs` computes the same rows natively.\n"]


def vertical_tables(t):
    """The table of every row, and the convergence table of the headline rows."""
    c = t["settings"]
    rows = [["-" if r["wave_speed"] is None else f"{r['wave_speed']:.0f}", f"{r['speed_kmh']:.0f}", r["control"],
             r["ground"]] + vertical_cell(r) for r in t["rows"]]
    md = [table(["c (m/s)", "v (km/h)", "control", "ground", "a_v,max (m/s^2)", "gap range (m)",
                 "deck, EN 1990 band (m/s^2)"], rows)]
    md.append(f"\nConvergence of the {c['headline_kmh']:.0f} km/h rows at c = {c['wave_speeds_m_s'][0]:.0f} m/s: the "
              f"same at a quarter of the internal step ({c['quarter_step']}, i.e. {c['internal_step_s'] / 4} s) and "
              f"with twice the modes (bridge.modes = {c['twice_modes']}), same inputs:\n")
    names = {"default": f"{c['internal_step_s']} s, {c['modes']} modes",
             "quarter_step": f"{c['internal_step_s'] / 4} s, {c['modes']} modes",
             "twice_modes": f"{c['internal_step_s']} s, {c['twice_modes']} modes"}
    rows = []
    for label, by in t["convergence"].items():
        base = by["default"]
        for refinement, q in by.items():
            cells = vertical_cell(q)
            if refinement != "default" and q["status"] == "ok" and base["status"] == "ok":
                cells[0] += f" ({100 * (q['av_max'] / base['av_max'] - 1):+.2f} %)"
                cells[2] += f" ({100 * (q['deck_en1990'] / base['deck_en1990'] - 1):+.2f} %)"
            rows.append([label, names[refinement]] + cells)
    md.append(table(["control, ground", "internal step, modes", "a_v,max (m/s^2)", "gap range (m)",
                     "deck, EN 1990 band (m/s^2)"], rows))
    return md


def train_claim(v):
    """Yang et al.'s claim on the train against the rows without a rule base."""
    calm, vert = v.pick("none", "no ground motion"), v.pick("none", "vertical")
    ratio, h0 = v.ratio(vert, "av_max"), v.settings["nominal_gap_m"]
    swing = max(max(h0 - r["min_gap"], r["max_gap"] - h0) for r in vert if r["status"] == "ok")
    calm_swing = max(max(h0 - r["min_gap"], r["max_gap"] - h0) for r in calm)
    intact = all(r["status"] == "ok" for r in vert)
    words = [
        "**Yang et al.: vertical ground excitation 'would affect drastically the stability of the train'.** "
        f"Without a rule base, the vertical component alone gives a_v,max {span(v.ok(vert, 'av_max'))} m/s^2 "
        f"against {span(v.ok(calm, 'av_max'), 3)} m/s^2 without ground motion (x{min(ratio):.2f}..x"
        f"{max(ratio):.2f}), and moves the gap at most {1000 * swing:.1f} mm from h0 (against "
        f"{1000 * calm_swing:.1f} mm without ground motion; h0 = {1000 * h0:.0f} mm)"
        + (": no contact." if intact else "; some runs touched the guideway.")
        + (" It raises the ride's acceleration, but the train's stability (its gaps) is far from threatened by "
           "this record's vertical component on this bridge: the claim does not hold here."
           if swing < 0.5 * h0 and intact else " The gaps come near the guideway: the claim holds here.")]
    for wave in v.settings["wave_speeds_m_s"]:
        both, horizontal = v.pick("none", "both", wave), v.pick("none", "horizontal", wave)
        a = v.change(both, horizontal, "av_max")
        contacts = [sum(r["status"] == "contact" for r in rows) for rows in (horizontal, both)]
        words.append(
            f"At c = {wave:.0f} m/s, adding the vertical component to the horizontal one changes a_v,max by "
            + (f"{span(a, 1, '+')} %" if a else "- (no pair of runs both ok)")
            + f" ({len(a)} speed{'s' if len(a) != 1 else ''} with both runs ok); gaps closed in {contacts[0]} "
            f"(horizontal only) and {contacts[1]} (both) of {len(both)} runs.")
    return words


def bridge_claim(v):
    """Yau and Fryba's claim on the bridge against the deck acceleration without a rule base."""
    c, waves = v.settings, v.settings["wave_speeds_m_s"]
    calm, vert = v.pick("none", "no ground motion"), v.pick("none", "vertical")
    deck = v.ratio(vert, "deck_en1990")
    quake = v.ok(v.pick("none", "horizontal"), "deck_en1990")
    smaller = bool(quake) and max(v.ok(vert, "deck_en1990")) < 0.5 * min(quake)
    verdict = ("does not hold" if max(deck) <= 1 else
               "holds against the crossing on still ground, but the vertical motion is a small part of an "
               "earthquake's effect here: the horizontal wave passage dominates" if smaller else "holds")
    pgas = (f"vertical PGA {c['pga_vertical_g']:.3f} g, horizontal {c['pga_horizontal_g']:.3f} g"
            if c.get("pga_vertical_g") and c.get("pga_horizontal_g") else "its PGAs not known")
    changes = [(w, v.change(v.pick("none", "both", w), v.pick("none", "horizontal", w), "deck_en1990")) for w in waves]
    return [
        "**Yau and Fryba: vertical support motion 'would totally amplify the dynamic response of a single-span "
        "bridge subject to multiple moving loads'.** The deck acceleration in the EN 1990 band under the vertical "
        f"component alone is {span(v.ok(vert, 'deck_en1990'))} m/s^2 against {span(v.ok(calm, 'deck_en1990'))} "
        f"m/s^2 without ground motion (x{min(deck):.2f}..x{max(deck):.2f}; the largest ratios where the train "
        "alone excites the deck least)"
        + (", far less than what the horizontal wave passage brings (" if smaller
           else ", comparable with what the horizontal wave passage brings (")
        + ", ".join(f"c = {w:.0f} m/s: {span(v.ok(v.pick('none', 'horizontal', w), 'deck_en1990'))} m/s^2"
                    for w in waves)
        + "); with both components the deck acceleration changes from the horizontal alone's by "
        + "; ".join(f"{span(d, 1, '+')} % at c = {w:.0f} m/s" for w, d in changes if d)
        + ". For this bridge (the towers' vertical motion moves the deck's ends rigidly, the deck answers the "
        f"inertia of that line in its sine modes) and this record ({pgas}), the claim {verdict}."]


def predictive_words(t):
    """How far the predictive layer's headline rows are from converged."""
    moves = [f"{label.split(', ')[1]} {by['default']['av_max']:.2f} -> {by['quarter_step']['av_max']:.2f} (dt/4) -> "
             f"{by['twice_modes']['av_max']:.2f} (2x modes)" for label, by in t["convergence"].items()
             if label.startswith("predictive") and all(q["status"] == "ok" for q in by.values())]
    if not moves:
        return []
    return [
        f"**The predictive layer's rows are not converged**: at {t['settings']['headline_kmh']:.0f} km/h its a_v,max "
        "(m/s^2) moves " + "; ".join(moves) + ". They also move in the second or third digit with the last bits "
        "of the master's clock (the runner's grid against the native example's accumulated one): with the ground "
        "moving the layer's constrained steps amplify round-off. This is issue 26's known weakness of the layer, "
        "not a property of the vertical input; read those rows for their trend only (the gap band held, a_v,max "
        "far above a_max where the horizontal component acts)."]


def vertical_section(t):
    """Section of the vertical study (issue 25): the table, the convergence, the two claims."""
    md = vertical_intro(t["settings"]) + vertical_tables(t)
    v = VerticalRows(t)
    words = []
    if v.ok(v.pick("none", "vertical"), "av_max") and v.pick("none", "no ground motion"):
        words += train_claim(v) + bridge_claim(v)
    words += predictive_words(t)
    md.append("\n" + "\n\n".join(words) + "\n")
    return "\n".join(md)


# The figures REPORT.md shows, per study (the rest stay in the study's folder with their CSVs).
FIGURES = {"tables": ["mode_types.png"], "tr06": ["fig05_midspan_deflection.png"],
           "ziegler_nichols": ["zn_stability.png"], "speed_sweep": ["fig10_av_max.png", "fig11_ab_max.png"],
           "seismic": ["fig10_av_max_seismic.png", "fig13_gaps_MG1.png"],
           "constraints": ["fig13_14_gaps_constraints.png", "fig16_effort_split.png"],
           "section_6_5": ["section_6_5.png"], "vertical": ["vertical_av_max.png"]}
FIGURE_LINK = re.compile(r"!\[[^\]]*\]\(([^)\s]+\.png)\)")


def figure_links(out, summaries, name):
    """Markdown images of study `name`'s FIGURES that its run wrote, by paths relative to OUT."""
    written = (summaries.get(name) or {}).get("files", [])
    shown = [f for f in FIGURES.get(name, []) if f in written and os.path.exists(os.path.join(out, name, f))]
    return "".join(f"![{name}: {f}]({name}/{f})\n" for f in shown) + ("\n" if shown else "")


def export(out, folder):
    """Copies OUT/REPORT.md and the figures it links into `folder` (e.g. docs/report), each figure
    as a 256-colour PNG (line plots look the same at about a third of the size); returns the
    paths written."""
    from PIL import Image

    with open(os.path.join(out, "REPORT.md"), encoding="utf-8") as fh:
        text = fh.read()
    os.makedirs(folder, exist_ok=True)
    written = [os.path.join(folder, "REPORT.md")]
    with open(written[0], "w", encoding="utf-8") as fh:
        fh.write(text)
    for link in FIGURE_LINK.findall(text):
        target = os.path.join(folder, link)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        with Image.open(os.path.join(out, link)) as image:
            image.convert("RGB").quantize(colors=256, method=Image.Quantize.MEDIANCUT).save(target, "PNG",
                                                                                          optimize=True)
        written.append(target)
    return written


def write_report(out):
    s = {name: load(out, name)
         for name in ("tables", "tr06", "ziegler_nichols", "speed_sweep", "seismic", "constraints", "section_6_5",
                      "converged", "rail_seeds", "vertical")}
    any_summary = next((v for v in s.values() if v), {})
    quick = any(v and v.get("quick") for v in s.values())
    md = ["# Yau's paper regenerated from MaglevBridge.fmu\n",
          f"Every number below comes from `MaglevBridge.fmu` (GUID `{any_summary.get('fmu_guid', '?')}`) run through "
          "fmpy by the scripts of `maglev_tools.paper_studies` (`maglev-bridge study NAME`); the CSV files beside each figure carry their provenance in "
          "their `#` header. The paper's values are those its text and tables state (its figures are not "
          "available as data, so curve shapes are compared in words)."
          + (" **This is a --quick run (a few speeds only).**" if quick else "") + "\n"]

    t = s["tables"]
    if t:
        fr, v = t["frequencies_Hz"], t["resonant_speeds_kmh"]
        md.append("## Tables 1 and 2: frequencies, mode types, resonant speeds\n")
        md.append(table(["quantity", "paper", "FMU", "difference"], [
            ["f1 (Hz), mode type", f"{paper.TABLE1['f1 (Hz)']}, antisymmetric", f"{fr[0]:.4f}, {t['mode_types'][0]}",
             f"{100 * (fr[0] / 2.42 - 1):+.2f}%"],
            ["f2 (Hz), mode type", f"{paper.TABLE1['f2 (Hz)']}, symmetric", f"{fr[1]:.4f}, {t['mode_types'][1]}",
             f"{100 * (fr[1] / 2.72 - 1):+.2f}%"],
            ["f3..f6 (Hz)", "-", ", ".join(f"{x:.3f} ({k[:4]})" for x, k in zip(fr[2:], t["mode_types"][2:])), ""],
            ["EcAc/Le (kN/m)", "1.82e5", f"{t['EcAc_over_Le_kN_m']:.4g}", f"{100 * (t['EcAc_over_Le_kN_m'] / 1.82e5 - 1):+.2f}%"],
            ["v_res1 (km/h)", "218", f"{v[0]:.1f}", f"{100 * (v[0] / 218 - 1):+.2f}%"],
            ["v_res2 (km/h)", "245", f"{v[1]:.1f}", f"{100 * (v[1] / 245 - 1):+.2f}%"],
        ]))
        md.append("\nThe frequencies agree to the paper's rounding (the paper rounds to two decimals and "
                  "computes v = f d from the rounded values). The mode types are read off the FMU's own "
                  "free vibration (symmetric/antisymmetric station combinations); the antisymmetric ones "
                  "equal the closed form without cable term exactly, as eq. (36) predicts.\n")

    md.append(figure_links(out, s, "tables"))
    t = s["tr06"]
    if t:
        md.append("## Section 6.1: TR06 verification (Figs 5-6)\n")
        md.append(table(["quantity", "paper", "FMU"], [
            ["first girder frequency (Hz)", "-", f(t["first natural frequency (Hz)"], 4)],
            ["peak mid-span deflection (mm)", "curve only (Fig. 5)", f(t["max |mid-span deflection|, masses (mm)"], 4)],
            ["same, moving forces / quasi-static (mm)", "-",
             f"{f(t['max |mid-span deflection|, moving forces (mm)'], 4)} / {f(t['max |mid-span deflection|, quasi-static (mm)'], 4)}"],
            ["peak first-mass acceleration (m/s^2)", "curve only (Fig. 6)", f(t["max |first-mass acceleration| (m/s^2)"], 3)],
            ["change with dt 0.001 s: deflection / acceleration (%)", "-",
             f"{f(t['deflection change dt 0.005 -> 0.001 s (% of peak)'], 2)} / "
             f"{f(t['first-mass acceleration change dt 0.005 -> 0.001 s (% of peak)'], 2)}"],
        ]))
        md.append("\nThe paper shows Figs 5-6 against its references [9, 10] without stating numbers, so "
                  "the FMU is checked internally: at 400 km/h the passage frequency v/d (37 Hz) lies far above "
                  "the girder's 6.5 Hz, so the 8 masses 3 m apart act on it like one distributed load; the "
                  "crossing takes about 3 girder periods, so the deflection follows the quasi-static one with a "
                  "small lag, a peak close to it (dynamic amplification "
                  f"{f(t['dynamic amplification (masses / quasi-static)'], 4)}), and the maglev masses load the "
                  "girder almost like constant forces. EI is 2.456e10 N m^2 (docs/INTERPRETATION.md: the printed "
                  "24.56e9 kN m^2 would give about 200 Hz).\n")

    md.append(figure_links(out, s, "tr06"))
    t = s["ziegler_nichols"]
    if t:
        md.append("## Section 6.2: Ziegler-Nichols (Figs 7-9, Table 3)\n")
        rows = [["paper (MG-1/MG-2)", "1.2", "0.31", "0.72", "4.65", "0.047"]]
        for name, c in t["critical"].items():
            g = t["derived_gains"].get(name, {})
            rows.append([f"{name}, FMU sweep", f(c["K_cr"], 4), f(c["T_cr"], 3), f(g.get("control.Kp"), 3),
                         f(g.get("control.Ki"), 3), f(g.get("control.Kd"), 3)])
            rows.append([f"{name}, linearised", f(c["K_cr_linearised"], 4), f(c["T_cr_linearised"], 3), "", "", ""])
        md.append(table(["source", "K_cr", "T_cr (s)", "Kp", "Ki", "Kd"], rows))
        dav = t.get("derived_av_max", {})
        t3 = t.get("table3_av_max", {})
        md.append("\nThe model as written does not give the paper's K_cr = 1.2, T_cr = 0.31 s. With Ki = Kd = 0 "
                  "the loop of eqs. (20) and (23) is the cubic (M s^2 + rho2 s + rho1)(Gamma0 s + Kp + R0 h0) + "
                  "2 p0 R0 = 0: the magnet adds a stiffness 2 p0 R0 / (Kp + R0 h0) that *falls* as Kp rises, so the "
                  "loop loses stability as Kp is *lowered* - the opposite of the Ziegler-Nichols premise. The FMU's "
                  "sweep finds the boundary where the closed form puts it (within 1%), and the oscillation period "
                  "there is the heave of the mass on that magnetic stiffness (0.6-0.75 s), not 0.31 s. "
                  "Ziegler-Nichols' Kp = 0.6 K_cr then lies on the unstable side: with the derived gains the "
                  "crossing at 245 km/h " + ", ".join(f"{n}: {st} (a_v,max {a:.2f} m/s^2)" for n, (a, st) in dav.items())
                  + ", against " + ", ".join(f"{n}: {a:.3f} m/s^2" for n, a in t3.items()) + " with Table 3's gains, "
                  "which the studies therefore keep (docs/INTERPRETATION.md). Fig. 9: the mid-span accelerations under "
                  f"MG-1 and MG-2 differ by {100 * t['fig9_relative_difference_MG1_MG2']:.1f}% of their peak, "
                  "'identical' as the paper says. The paper's MG-1 and MG-2 periods are 'almost identical'; here "
                  "they differ because Gamma0 scales with h0^2.\n")

    md.append(figure_links(out, s, "ziegler_nichols"))
    t = s["speed_sweep"]
    if t:
        md.append("## Section 6.3: a_v,max against speed (Fig. 10) and a_b,max along the span (Fig. 11)\n")
        rows = []
        for name in ("MG-1", "MG-2"):
            m = t[name]
            rows.append([name, "218 (v_res1)", f"{m['peak_speed_kmh']:.0f}", f"{m['peak_av_max']:.3f}",
                         f"{m['av_max_at_vres1']:.3f}", f"{m['av_max_at_vres2']:.3f}",
                         f"{m['midspan_v1']:.2f} / {m['midspan_v2']:.2f}", f"{max(m['profile_v1']):.2f} / {max(m['profile_v2']):.2f}"])
        md.append(table(["vehicle", "paper: peak at (km/h)", "FMU: peak at (km/h)", "peak a_v,max (m/s^2)",
                         "a_v,max at v_res1", "a_v,max at v_res2", "mid-span a_b,max v_res1 / v_res2",
                         "largest a_b,max v_res1 / v_res2"], rows))
        m1 = t["MG-1"]
        md.append(f"\nAs in the paper, the vehicles' response is largest near the first resonant speed and "
                  f"suppressed at the second ({m1['av_max_at_vres2']:.3f} against {m1['peak_av_max']:.3f} m/s^2 for "
                  f"MG-1), and MG-1 and MG-2 respond almost alike. The peak sits at {m1['peak_speed_kmh']:.0f} km/h, "
                  "two or three grid steps below 218 km/h. The shift is the short train's, not the vehicles': "
                  "with the masses replaced by constant moving forces (train.movingForces) the bridge's own "
                  "quarter-span acceleration peaks at the same 205-210 km/h (the Rust test suite checks this). "
                  "Eight loads in pairs 20 m and 5 m apart pass in about four periods of the first mode, and the "
                  "largest response builds up as the last masses leave; with so few cycles the resonance is "
                  "broad and its maximum lies below v = f1 d. "
                  "Fig. 11: at v_res1 the span is governed by the antisymmetric mode (small mid-span value, "
                  "peaks near the quarter points), at v_res2 the mid-span acceleration is not amplified: the "
                  "paper's 'suppression' of the symmetric mode by the row of masses. The paper states no "
                  "number for these curves.\n")

    md.append(figure_links(out, s, "speed_sweep"))
    t = s["seismic"]
    if t:
        g = t["ground"]
        v1 = t["resonant_speeds_kmh"][0]
        md.append("## Section 6.4: horizontal ground motion, wave passage (Figs 10-15)\n")
        md.append(f"Record: {g['record']} (`{g['record_file']}`, sha256 listed in PROVENANCE.md: "
                  f"{g['record_sha256_listed_in_PROVENANCE.md']}), baseline '{g['baseline']}', scale {g['scale']}, "
                  f"train entry at record time {g['entry_time']} s (peak ground velocity "
                  f"{g['peak_ground_velocity_m_s']:.3f} m/s at {g['peak_ground_velocity_time_s']:.2f} s), each run "
                  f"from {g['lead_time_s']} s before the entry with the bridge at rest.\n\n")
        rows = []
        for name in ("MG-1", "MG-2"):
            calm, quake, slow = t[name]["no ground motion"], t[name]["seismic c=1000"], t[name]["seismic c=500"]
            rows.append([name, f"{calm[f'av_max_at_{v1:.1f}']:.3f} -> {quake[f'av_max_at_{v1:.1f}']:.3f}",
                         f"{100 * quake['share_above_0.05g']:.0f}% (c=1000), {100 * slow['share_above_0.05g']:.0f}% (c=500)",
                         f"{calm[f'beam_peak_at_{v1:.1f}']:.2f} -> {quake[f'beam_peak_at_{v1:.1f}']:.2f} "
                         f"(sweep max {quake['peak_beam_acceleration']:.2f}; c=500 {slow['peak_beam_acceleration']:.2f})",
                         f"{calm['min_gap']:.4f}..{calm['max_gap']:.4f} -> {quake['min_gap']:.4f}..{quake['max_gap']:.4f} "
                         f"(c=500 {slow['min_gap']:.4f}..{slow['max_gap']:.4f})",
                         f"{calm['max_control_effort']:.3f} -> {quake['max_control_effort']:.3f} (c=500 {slow['max_control_effort']:.3f})"])
        md.append(table(["vehicle", "a_v,max at v_res1, no ground -> seismic (m/s^2)",
                         "speeds with a_v,max > 0.05 g (paper: 'most')",
                         "a_b,max (m/s^2) at v_res1 (paper: slightly > 0.5 g = 4.9)", "gap range (m)", "F_max/p0"], rows))
        wc = t["window_check"]
        share = min(t[n]["seismic c=1000"]["share_above_0.05g"] for n in ("MG-1", "MG-2"))
        md.append("\nThe trends are the paper's: seismic inputs amplify the vehicles' accelerations past "
                  f"0.05 g at {100 * share:.0f}% of the speeds, widen the gap range (MG-2, with the smaller gap, comes closest to the "
                  "guideway) and raise the control effort; a slower wave (c = 500 m/s, twice the lag) "
                  "shakes harder. " + beam_words(t, v1) + " The record differs from the paper's (TAP017 EW stands in for "
                  "the unavailable TAP003: PGA 0.114 g, PGD 23 cm), and only the tower *separation* "
                  "d_xL - d_x0 loads the deck, which for a lag L/c of 0.08 s is about the ground "
                  "velocity times 0.08 s (1.7 cm at this record's peak). Window check (a_v,max at v_res1 against the "
                  "whole record): " + ", ".join(f"lead {r[0]} s: {r[-1]:+.2f}%" for r in wc[1:])
                  + "; the default lead is converged.\n")

    md.append(figure_links(out, s, "seismic"))
    t = s["constraints"]
    if t:
        md.append("## Section 6.5: constraint rule base (a_max = 0.5 m/s^2, dh = 0.02 m; Figs 10, 13-16)\n")
        rows = []
        controllers = {"constraints": "predictive (default)", "reactive": "reactive (the paper's)"}
        for name in ("MG-1", "MG-2"):
            for label in ("reactive c=1000", "reactive c=500", "constraints c=1000", "constraints c=500"):
                q = t[name][label]
                controller, wave = label.split(" ")
                rows.append([name, controllers[controller], wave, f"{q['min_gap']:.4f}..{q['max_gap']:.4f}",
                             f"{q['min_av_max']:.2f}..{q['peak_av_max']:.2f}", f"{q['max_exceedances']:.0f}",
                             f"{q['max_control_effort']:.3f}",
                             f"{q['mean_effort_below_vres2']:.3f} / {q['mean_effort_above_vres2']:.3f}"
                             if q['mean_effort_above_vres2'] is not None and q['mean_effort_below_vres2'] is not None else "-",
                             f"{q['max_actuator_effort']:.3f} / {q['max_levitation_effort']:.3f}",
                             f"{100 * q['actuator_dominates_share']:.0f}%"])
        md.append(table(["vehicle", "rule base", "wave speed", "gap range (m) (paper: within h0 ± 0.02)",
                         "a_v,max (m/s^2) (paper: <= 0.5)", "most mass-steps beyond a_max",
                         "F_max/p0 max", "mean F_max/p0 below / above v_res2 (paper: decays above 245)",
                         "max ΔF/p0 / ΔG/p0", "speeds where actuator > regulation (paper: actuator dominates)"], rows))
        md.append("\nAgreement: the paper's rule base (reactive, `control.previewHorizon` = 0) holds every gap "
                  "inside the band, needs far larger control efforts than the unconstrained controller, more at "
                  "c = 500 m/s than at 1000 m/s, and the actuator (ΔF) carries most of it, the voltage regulation "
                  "(ΔG) little - the paper's Fig. 16 and conclusion 5. F_max/p0 is identically a_v,max / g (see the "
                  "next section); Fig. 15 is drawn with the constraint force F_c / p0 as well. With the predictive "
                  "layer (the FMU's default; next section) the band is held with a fraction of the reactive effort, "
                  "at c = 1000 m/s about the unconstrained controller's: the paper's 'larger control efforts' is "
                  "the price of a rule base that sees only the present gap, not of holding the band. Differences: "
                  "(1) the paper reports both limits met; here the gap band and |a| <= 0.5 m/s^2 cannot both hold "
                  "when the seismic gap motion is fast (rule 4), the FMU lets the gap win (docs/INTERPRETATION.md "
                  "asks for a stable rule base that keeps the gap in band) and counts the exceedances, so a_v,max "
                  "rises above a_max while the band is met, far above it with the reactive rule base; (2) the "
                  "control effort does not decay above 245 km/h: the constraint force is set by how fast the gap "
                  "must be stopped at a band edge, which grows with the ground-driven gap rate rather than with "
                  "the bridge's feedback, which is what the paper invokes for its decay.\n")
    md.append(figure_links(out, s, "constraints"))
    t = s["section_6_5"]
    if t:
        md.append(f"## Section 6.5 against the physical limit (a_max = {t['a_max_m_s2']} m/s^2, dh = {t['gap_band_m']} m)\n")
        md.append(f"MG-1, smooth rail, 16 modes, output and LP grid {t['step_s']} s at the FMU's default internal "
                  "step (solver.timeStep = 0: automatic), tower inputs linear over each step; "
                  "TAP017 EW entering at 42.5 s, a 0.1 m raised-cosine tower pulse of 1 s from the entry (or ending "
                  "at it, or a second before it: the bridge then vibrates freely under still ground), or El Centro "
                  "1940 N-S entering at 4 s (a record the layer was not tuned on, its strongest 1-2 Hz shaking). "
                  "The LP bound is the smallest peak acceleration of any trajectory that keeps every mass's gap in "
                  "the band over the guideway the run without the rule base shows (`python/maglev_tools/lp_bound.py`), "
                  "with each mass at rest until it enters (lead 0: the reactive rule base sees only the present) or "
                  "free to move from the predictive layer's horizon before its entry (the lead: the layer sees the "
                  "entry coming and leaves its rest before it, so this bound is the one fair to it). "
                  "Jerk: the largest |a(t + dt) - a(t)| / dt.\n")
        a_max = t["a_max_m_s2"]
        leads = sorted({row["bound_lead_s"] for row in t["scenarios"].values()})
        lead_text = "/".join(f"{h:g}" for h in leads) + " s"

        def held(q):
            return q["in_band"] and q["av_max"] <= a_max * (1 + 1e-9)

        def missed_by_layer(bound_key):
            """The scenarios where the layer misses the issue's mark: the band held within max(a_max, 3 x bound)."""
            return [scenario for scenario, row in t["scenarios"].items()
                    if not (row["predictive"]["in_band"]
                            and row["predictive"]["av_max"] <= max(a_max, 3.0 * row[bound_key]) * (1 + 1e-9))]

        rows = []
        for scenario, row in t["scenarios"].items():
            for label in ("no rule base", "reactive", "predictive"):
                q = row[label]
                # Each controller against the bound of its own lead: the layer's horizon, the others' 0.
                own = q["ratio_to_bound_lead"] if label == "predictive" else q["ratio_to_bound"]
                rows.append([scenario, label, f"{q['av_max']:.3f}", f"{q['min_gap']:.4f}..{q['max_gap']:.4f}",
                             "yes" if q["in_band"] else "no", f"{q['jerk']:.0f}", f"{q['max_constraint_force_p0']:.3f}",
                             f"{q['comfort_exceedance_time_s']:.3f}", f"{row['lp_bound']:.3f}",
                             f"{row['lp_bound_lead']:.3f}",
                             f"{own:.1f}" + (" (within a_max)" if held(q) else "") if own else "-"])
        md.append(table(["scenario", "controller", "a_v,max (m/s^2)", "gap range (m)", "gap in band",
                         "peak jerk (m/s^3)", "max F_c / p0", "time beyond a_max (mass-s)", "LP bound, lead 0 (m/s^2)",
                         f"LP bound, lead {lead_text} (m/s^2)",
                         f"a_v,max / bound of its lead (predictive: {lead_text}, others: 0)"], rows))
        fractions = [row["lp_bound_lead"] / row["lp_bound"] for row in t["scenarios"].values() if row["lp_bound"] > 0]
        shares = f"{min(fractions):.0%}..{max(fractions):.0%}" if fractions else "-"
        # The mark is about the layer: it is judged against the bound with its horizon's lead.
        missed, missed_at_rest = missed_by_layer("lp_bound_lead"), missed_by_layer("lp_bound")
        md.append(f"\nJudged against the bound with its horizon's lead ({lead_text}), the predictive layer "
                  + ("holds the band with a_v,max within max(a_max, 3 x that bound) on every row"
                     if not missed else "misses the band or max(a_max, 3 x that bound) on: " + "; ".join(missed))
                  + "; against the bound with the mass at rest until it enters (lead 0, which the layer need not "
                  "obey) it " + ("does on every row." if not missed_at_rest
                                 else "misses on: " + "; ".join(missed_at_rest) + ".") + "\n")
        variants = t.get("layer_variants", [])
        if variants:
            def change(new, old):
                return 100.0 * (new / old - 1.0)

            def percent(x):
                """x (%) to a tenth, signed; a change that rounds to zero is 0.0, not -0.0."""
                return f"{round(x, 1) or 0.0:+.1f} %"

            kind_rows, quarter, held_vs_linear = [], [], []
            for scenario, row in t["scenarios"].items():
                linear, held = row["predictive"], row["predictive, held"]
                q_lin = change(row["predictive, quarter step"]["av_max"], linear["av_max"])
                q_held = change(row["predictive, held, quarter step"]["av_max"], held["av_max"])
                h_l = change(held["av_max"], linear["av_max"])
                quarter += [(abs(q_lin), scenario + ", linear"), (abs(q_held), scenario + ", held")]
                held_vs_linear.append((abs(h_l), scenario))
                in_band = all(row[label]["in_band"] for label in ("predictive", *variants))
                kind_rows.append([scenario, f"{linear['av_max']:.3f}", percent(q_lin), f"{held['av_max']:.3f}",
                                  percent(q_held), percent(h_l), f"{linear['jerk']:.0f} / {held['jerk']:.0f}",
                                  f"{linear['av_max'] / row['lp_bound_lead']:.1f} / {held['av_max'] / row['lp_bound_lead']:.1f}",
                                  "yes" if in_band else "no"])
            md.append("\nThe predictive layer by input kind: linear inputs (input derivatives sent, as above) and "
                      "held inputs (what `fmpy.simulate_fmu` and every FMI 3.0 importer send), each at the default "
                      "internal step and at a quarter of it (a_v,max, m/s^2; the change at the quarter step; the "
                      f"ratio to the bound with the lead of {lead_text}, both kinds against the bound of the "
                      "linear run without the rule base):\n")
            md.append(table(["scenario", "linear", "quarter step", "held", "quarter step", "held / linear",
                             "peak jerk, linear / held (m/s^3)", f"a_v,max / bound, lead {lead_text}, linear / held",
                             "gap in band, all four"], kind_rows))
            worst_q, worst_h = max(quarter), max(held_vs_linear)
            missed_q = [name for d, name in quarter if d > 1.0]
            missed_h = [name for d, name in held_vs_linear if d > 3.0]
            md.append(f"\nA quarter of the internal step moves a_v,max by {worst_q[0]:.1f} % at most ({worst_q[1]}); "
                      f"held and linear inputs differ by {worst_h[0]:.1f} % at most ({worst_h[1]}). Issue 26 asks "
                      "1 % and 3 %: " + ("met on every row" if not (missed_q or missed_h) else
                                          "missed on " + "; ".join([*(f"{n} (quarter step)" for n in missed_q),
                                                                     *(f"{n} (held / linear)" for n in missed_h)]))
                      + ".\n")
        md.append("\nThe paper's F_max/p0 of Fig. 15, (G - p0 + f)/p0, is identically a_v,max / g (the mass row "
                  "reads M y'' = G - p0 + f), so its agreement with 'larger control efforts' says no more than "
                  "the a_v,max column; the constraint force F_c (`train.maxConstraintForce`, here over p0) is what "
                  "the rule base spends. The reactive rule base holds the band and, with a band the comfort clamp "
                  "alone keeps (dh = 0.04 m on the first scenario), is exactly rule 3 (a_v,max 0.500 m/s^2, "
                  "`models/tests/section_6_5.rs`); with the paper's band it cannot come near the bound: it knows "
                  "only the current gap and rate and must brake hard when the guideway's motion brings the gap to "
                  "an edge. The predictive layer (`control.previewHorizon` = 0.4 s, src/preview/) forecasts "
                  "the guideway under each mass from the model's own state (the beam's modes, the loads, the "
                  "towers: the right one known for L/c ahead by the wave passage, beyond that the conditional mean "
                  "of a Kalman filter on a Kanai-Tajimi ground model that takes the tower inputs as measurements, "
                  "once per 5 ms sample of its own grid, whatever the importer sends) and plans each mass's ride "
                  "over the horizon as the minimiser of a strongly convex program (comfort, rest at the height the "
                  "band ahead admits at `control.rideFrequency` = 0.8 Hz, heavy terms beyond a_max, beyond "
                  "`control.maxJerk` and outside the band shrunk by the forecast's expected error), once per "
                  "sample, each mass holding its plan's jerk until the next. It holds the band with a fraction of "
                  "the reactive peak and jerk, and stays above the bound with its horizon's lead by the ratio in "
                  "the last column. "
                  "That lead is the one freedom of the horizon the bound grants: the layer may leave its rest before "
                  f"the entry, which alone takes the bound to {shares} of the lead-0 one on these rows. The rest of "
                  "the ratio is the horizon's and the forecast's: the bound knows the whole crossing, the layer "
                  "0.4 s of it and the ground only from its samples; a receding-horizon plan given the exact "
                  "guideway 0.4 s ahead (`python/maglev_tools/receding_plan.py`: an LP every 5 ms, the least peak, "
                  "then the least total acceleration, the mass resting until it enters) needs 1.0-2.2 times the "
                  "bound at rest on these rows, the layer 1.1-2.3 times that (BENCHMARKS.md section 8); given "
                  "the layer's lead, it needs 3.7-5.3 times the bound with that lead on the TAP017 rows, the "
                  "layer 1.2-2.0 times it: a ratio of 2 to that bound is beyond a 0.4 s preview itself, even of "
                  "the exact guideway. Where the "
                  "ground moves faster than the forecast's margins allow for (El Centro's 1-2 Hz shaking) the "
                  "reactive gap rule stays as a backstop in the last steps before the band's edge, so the band "
                  "holds there too. "
                  "The on-board knowledge of the bridge's state it assumes is an idealisation "
                  "(docs/INTERPRETATION.md).\n")
    md.append(figure_links(out, s, "section_6_5"))
    t = s["converged"]
    if t:
        h, n = t["internal_step_s"], t["modes"]
        md.append("## Convergence of the headline numbers, and the guide rail (issue 14)\n")
        md.append(f"Every study above runs at the FMU's default internal step, solver.timeStep = 0 (automatic): "
                  f"**{h} s** here (solver.internalStep), with the beam's modes integrated exactly over each step "
                  f"(solver.exactBeam) and the masses by Newmark's rule; {n} modes; communication step "
                  f"{t['communication_step_s']} s. MG-1 at v_res1 = {t['speed_kmh']:.1f} km/h; the seismic cases "
                  "use the TAP017 EW record at c = 1000 m/s as in section 6.4. Each headline number at that step, at "
                  "a quarter of it and with twice the modes:\n")
        names = {"train.maxAcceleration": "a_v,max (m/s^2)",
                 "bridge.maxDeckAcceleration": "deck acceleration, EN 1990 A2.4.4.2.1 band (m/s^2)",
                 "raw deck maximum": "deck acceleration, raw largest station value (m/s^2)",
                 "train.maxComfortRms": "ISO 2631-1 W_k running r.m.s., largest (m/s^2)",
                 "gap range": "gap range max - min (m)"}
        rows = []
        for config, quantities in t["convergence"].items():
            for q, c in quantities.items():
                rows.append([config, names.get(q, q), f(c["default"], 4), f(c["quarter_step"], 4),
                             f"{c['quarter_step_change_percent']:+.2f}%", f(c["twice_modes"], 4),
                             f"{c['twice_modes_change_percent']:+.2f}%"])
        md.append(table(["case", "quantity", f"at {h} s, {n} modes", f"at {h / 4} s", "change",
                         f"with {2 * n} modes", "change"], rows))
        md.append("\nWithout the rule base every number but the raw deck maximum moves by well under 1 % with a "
                  "quarter of the step and under 2 % with twice the modes: the band-limited deck acceleration is "
                  "the number to hold against EN 1990's 0.35 g / 0.5 g; the raw maximum keeps following the "
                  "highest modes retained. With the rule base the constrained steps are still of first order "
                  "(issue 14 item 2, not yet done): those numbers are not converged at this step.\n")
        sig = t["sigma_r_mm"]
        md.append(f"Guide rail: the Fig. 4 irregularity (FRA class 6 PSD of section 6) generated over the "
                  f"wavelengths track.minWavelength .. track.maxWavelength = 1 .. 100 m (the default band) has "
                  f"sigma_r = {sig['1-100 m']:.2f} mm; over 1 .. 300 m it would be {sig['1-300 m']:.2f} mm. The band "
                  f"is a choice, not a property of the PSD. Over the seeds 1..{t['seeds']} (median and range) next "
                  "to the smooth rail, same step and modes:\n")
        rows = []
        for config, quantities in t["rail"].items():
            for q, c in quantities.items():
                rows.append([config, names.get(q, q), f(c["smooth"], 4), f(c["median"], 4),
                             f"{f(c['min'], 4)} .. {f(c['max'], 4)}"])
        md.append(table(["case", "quantity", "smooth rail", f"rail, median of {t['seeds']} seeds", "range"], rows))
        md.append("\n")
    md.append(figure_links(out, s, "converged"))
    t = s["rail_seeds"]
    if t:
        md.append(rail_seeds_section(t))
    md.append(figure_links(out, s, "rail_seeds"))
    t = s["vertical"]
    if t:
        md.append(vertical_section(t))
    md.append(figure_links(out, s, "vertical"))
    md.append("## How to regenerate\n\n```sh\nmaglev-bridge study all --out out/studies      # add --quick for the CI "
              "subset\n```\n\n(`pip install maglev-bridge[plots]`; in a checkout `source scripts/python-env.sh` and "
              "`python examples/studies/run_all.py` do the same.) The repository keeps a full run's report and "
              "its figures in `docs/report/` (`maglev-bridge study report --out out/studies --export docs/report` "
              "after `maglev-bridge study all`); `tests/python/test_committed_report.py` regenerates its fast rows "
              "and fails where they drift from what the FMU gives.\n")
    path = os.path.join(out, "REPORT.md")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(md))
    return path


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default=os.path.join("out", "studies"))
    p.add_argument("--export", metavar="DIR", help="then copy REPORT.md and its figures into DIR (docs/report)")
    args = p.parse_args(argv)
    print(f"wrote {write_report(args.out)}")
    if args.export:
        paths = export(args.out, args.export)
        print(f"exported {len(paths)} files ({sum(os.path.getsize(x) for x in paths) / 1024:.0f} KiB) to {args.export}")


if __name__ == "__main__":
    main()
