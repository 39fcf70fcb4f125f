"""Vertical ground motion (issue 25): horizontal only / vertical only / both, through the FMU.

MG-1 crosses the bridge under El Centro 1940 Array #9 (NGA-West2 RSN 6, data/PROVENANCE.md):
its 180 component moves the towers horizontally (ground.displacementLeft), its UP component
vertically (ground.verticalDisplacementLeft), or both; the right tower follows the left one
delayed by L / c in both components (ground.rightFromLag). The train enters at record time
--entry (default 3 s, in the record's strong shaking) and every run starts at the record's start
with the bridge at rest; the inputs are the records' displacements (trapezoidal double
integration, no baseline correction), fed as linear pieces (value and input derivative) on
5 ms communication steps. Rows: the speeds 150-350 km/h, c = 1000 and 500 m/s, without a rule
base (control.constraints = false) and with the predictive layer (control.constraints = true,
the default horizon), and for reference the same crossings without ground motion. Each row:
a_v,max (train.maxAcceleration), the gap range (train.minGap .. train.maxGap) and the deck
acceleration in the EN 1990 band (bridge.maxDeckAcceleration); a run whose gap closes is a
"contact" outcome. The 218 km/h rows at c = 1000 m/s run again at a quarter of the internal
step and with twice the modes (their convergence). models/examples/vertical_study.rs computes
the same rows natively.

Writes vertical.csv, convergence.csv, failures.csv, vertical_av_max.png and summary.json into
OUT/vertical/.
"""

import numpy as np

from ..records import displacement, read_record
from ..runner import calculated_parameters, Case, run_cases
from ..studies import G, VEHICLES, Study, default_record_path, legend_below, parser, progress, setup_matplotlib
from ..variables import ModelVariables

NAME = "vertical"
HORIZONTAL_RECORD, VERTICAL_RECORD = "RSN6_IMPVALL.I_I-ELC180.AT2", "RSN6_IMPVALL.I_I-ELC-UP.AT2"
VEHICLE = "MG-1"
HEADLINE_KMH = 218.0  # the demo crossing, at v_res1 of Table 2
FULL_SPEEDS_KMH = [150.0, 218.0, 250.0, 300.0, 350.0]
WAVE_SPEEDS = (1000.0, 500.0)
COMMUNICATION_STEP = 0.005
GROUNDS = ("no ground motion", "horizontal", "vertical", "both")
CONTROLS = {"none": {"control.constraints": False}, "predictive": {"control.constraints": True}}
# What each row reports: the FMU's name -> the summary's key.
QUANTITIES = {"train.maxAcceleration": "av_max", "train.minGap": "min_gap", "train.maxGap": "max_gap",
              "bridge.maxDeckAcceleration": "deck_en1990"}
REFINEMENTS = ("default", "quarter_step", "twice_modes")
QUARTER_STEP = "solver.timeStep = 0.25 * solver.internalStep"


def records(args):
    """(horizontal, vertical) displacement Records of the two components, in record time, and
    their peak ground accelerations (g)."""
    raw = [read_record(path) for path in (args.horizontal, args.vertical)]
    pga = [float(np.max(np.abs(r.values))) / G if r.kind == "acceleration" else None for r in raw]
    return tuple(displacement(r) for r in raw), pga


def case(parameters, ground, horizontal, vertical, tag):
    """The Case of one row: the components `ground` asks for on the left tower, from t = 0."""
    return Case(dict(parameters), start=0.0, step=COMMUNICATION_STEP,
                ground=horizontal if ground in ("horizontal", "both") else None,
                vertical=vertical if ground in ("vertical", "both") else None, tag=tag)


def row(result):
    """The summary's row of one Result: its tag, status, quantities, and any contact."""
    out = {**result.tag, "status": result.status}
    for name, key in QUANTITIES.items():
        out[key] = float(result.values[name]) if result.ok else None
    if result.contact is not None:
        out.update({"contact_time": result.contact.time, "contact_mass": result.contact.mass,
                    "contact_gap": result.contact.gap})
    elif not result.ok:
        out["failed_at"] = result.failed_at
    return out


def study_cases(args, speeds, wave_speeds, records_, modes):
    """Every row's Case, and the headline rows' at a quarter of the step and with twice the modes."""
    horizontal, vertical = records_
    base = {**VEHICLES[VEHICLE], "train.entryTime": args.entry}

    def refined(parameters, refinement):
        """`parameters` at a quarter of their own internal step, or with twice the modes."""
        if refinement == "quarter_step":
            return {**parameters, "solver.timeStep": 0.25 * internal_step(parameters, args.fmu)}
        return {**parameters, "bridge.modes": 2 * modes} if refinement == "twice_modes" else parameters

    cases = []
    for c in wave_speeds:
        for kmh in speeds:
            for control, settings in CONTROLS.items():
                for ground in GROUNDS:
                    if ground == "no ground motion" and c != wave_speeds[0]:
                        continue  # the same crossing at every wave speed
                    parameters = {**base, **settings, "train.speed": kmh / 3.6, "ground.waveSpeed": c}
                    headline = kmh == HEADLINE_KMH and c == WAVE_SPEEDS[0]
                    for refinement in (REFINEMENTS if headline else REFINEMENTS[:1]):
                        tag = {"wave_speed": c if ground != "no ground motion" else None, "speed_kmh": kmh,
                               "control": control, "ground": ground, "refinement": refinement}
                        cases.append(case(refined(parameters, refinement), ground, horizontal, vertical, tag))
    return cases


def internal_step(parameters, fmu):
    """solver.internalStep, the step the FMU uses for `parameters`."""
    return calculated_parameters(parameters, fmu)["solver.internalStep"]


def convergence_of(rows):
    """control, ground -> refinement -> status and quantities, of the headline rows with ground motion."""
    convergence = {}
    for r in rows:
        headline = r["speed_kmh"] == HEADLINE_KMH and r["wave_speed"] in (WAVE_SPEEDS[0], None)
        if headline and r["ground"] != "no ground motion":
            convergence.setdefault(f"{r['control']}, {r['ground']}", {})[r["refinement"]] = {
                k: r[k] for k in ["status"] + list(QUANTITIES.values())}
    return convergence


def plot(plt, study, main_rows, wave_speeds):
    """a_v,max against speed, one panel per wave speed, every ground and control."""
    fig, axes = plt.subplots(1, len(wave_speeds), figsize=(5 * len(wave_speeds), 4.5), squeeze=False)
    for ax, c in zip(axes[0], wave_speeds):
        for ground, color in zip(GROUNDS, ("k", "tab:blue", "tab:red", "tab:purple")):
            for control, style in (("none", "-"), ("predictive", "--")):
                picked = [r for r in main_rows if r["ground"] == ground and r["control"] == control
                          and r["wave_speed"] in (c, None)]
                s = np.array([r["speed_kmh"] for r in picked])
                a = np.array([np.nan if r["av_max"] is None else r["av_max"] for r in picked])
                ax.semilogy(s, a, linestyle=style, marker="o", ms=3, color=color, label=f"{ground}, {control}")
        ax.set_xlabel("speed (km/h)")
        ax.set_ylabel("a_v,max (m/s²)")
        ax.set_title(f"MG-1, El Centro RSN 6, c = {c:.0f} m/s (a missing point: a gap closed)", fontsize=8)
    legend_below(axes[0][0], ncol=2)
    fig.tight_layout()
    study.figure(fig, "vertical_av_max.png")


def print_rows(main_rows, settings):
    """The rows on the terminal."""
    print(f"Vertical ground motion: {VEHICLE}, El Centro RSN 6 (180 horizontal, UP vertical), entry "
          f"{settings['entry_time_s']} s, internal step {settings['internal_step_s']} s, {settings['modes']} modes, "
          f"linear inputs on {COMMUNICATION_STEP} s steps")
    for r in main_rows:
        head = f"  c {r['wave_speed']}, {r['speed_kmh']:.0f} km/h, {r['control']}, {r['ground']}: "
        if r["status"] == "ok":
            print(head + f"a_v,max {r['av_max']:.4f} m/s2, gap {r['min_gap']:.4f}..{r['max_gap']:.4f} m, "
                  f"deck {r['deck_en1990']:.3f} m/s2")
        else:
            print(head + r["status"]
                  + (f" at t = {r['contact_time']} s (mass {r['contact_mass']})" if "contact_time" in r else ""))


def main(argv=None):
    p = parser(__doc__.splitlines()[0])
    p.add_argument("--horizontal", default=default_record_path(HORIZONTAL_RECORD), help="horizontal component")
    p.add_argument("--vertical", default=default_record_path(VERTICAL_RECORD), help="vertical component")
    p.add_argument("--entry", type=float, default=3.0, help="record time (s) at which the first mass enters")
    args = p.parse_args(argv)
    plt = setup_matplotlib()
    study = Study(NAME, args)
    (horizontal, vertical), pga = records(args)
    speeds = [HEADLINE_KMH] if args.quick else FULL_SPEEDS_KMH
    wave_speeds = WAVE_SPEEDS[:1] if args.quick else WAVE_SPEEDS
    variables = ModelVariables(args.fmu)
    modes = int(variables.start("bridge.modes"))
    cases = study_cases(args, speeds, wave_speeds, (horizontal, vertical), modes)
    results = run_cases(cases, args.fmu, jobs=args.jobs, progress=progress(args), desc="vertical ground motion")
    rows = [row(r) for r in results]
    steps = sorted({internal_step(c.parameters, args.fmu) for c, r in zip(cases, rows)
                    if r["refinement"] != "quarter_step"})
    main_rows = [r for r in rows if r["refinement"] == "default"]
    extra = {"vehicle": VEHICLE, "entry_time_s": args.entry, "communication_step_s": COMMUNICATION_STEP,
             "inputs": "linear (value and input derivative per communication step)",
             "internal_step_s": steps[0] if len(steps) == 1 else steps, "modes": modes,
             "exact_beam": bool(variables.start("solver.exactBeam")),
             "preview_horizon_s": variables.start("control.previewHorizon"),
             "a_max_m_s2": variables.start("control.maxAcceleration"), "gap_band_m": variables.start("control.gapBand"),
             "nominal_gap_m": VEHICLES[VEHICLE]["vehicle.nominalGap"],
             "horizontal_record": horizontal.provenance(), "vertical_record": vertical.provenance(),
             "pga_horizontal_g": pga[0], "pga_vertical_g": pga[1]}
    columns = ["wave_speed", "speed_kmh", "control", "ground", "status"] + list(QUANTITIES.values())
    columns += ["contact_time", "contact_mass"]
    study.csv("vertical.csv", columns, [[r.get(k) for k in columns] for r in main_rows], **extra)
    convergence = convergence_of(rows)
    study.csv("convergence.csv", ["case", "refinement", "status"] + list(QUANTITIES.values()),
              [[label, refinement, q["status"]] + [q[k] for k in QUANTITIES.values()]
               for label, by in convergence.items() for refinement, q in by.items()], **extra,
              quarter_step=QUARTER_STEP, twice_modes=2 * modes)
    failed = [r for r in rows if r["status"] != "ok"]
    study.csv("failures.csv", ["tag", "status", "contact_time", "contact_mass", "failed_at"],
              [[str({k: r[k] for k in ("wave_speed", "speed_kmh", "control", "ground", "refinement")}), r["status"],
                r.get("contact_time"), r.get("contact_mass"), r.get("failed_at")] for r in failed])
    plot(plt, study, main_rows, wave_speeds)
    study.summary.update({"settings": {**extra, "quarter_step": QUARTER_STEP, "twice_modes": 2 * modes,
                                       "wave_speeds_m_s": list(wave_speeds), "speeds_kmh": speeds,
                                       "headline_kmh": HEADLINE_KMH},
                          "rows": main_rows, "convergence": convergence, "failures": len(failed)})
    print_rows(main_rows, extra)
    return study.finish()


if __name__ == "__main__":
    main()
