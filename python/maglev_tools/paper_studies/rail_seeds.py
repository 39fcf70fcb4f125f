"""Issue 14, item 5: the seismic and constraint studies on the Fig. 4 irregular rail, over seeds.

MG-1 at 150, 218 and 300 km/h (--quick: 218) in four configurations, each on the smooth rail and
with the Fig. 4 irregularity (track.irregularity: the FRA class 6 PSD of section 6) for the seeds
1..N (--seeds, default 5; --quick: 2):
- seismic c=1000: the TAP017 EW record as seismic.py uses it (its ground options apply),
  ground.waveSpeed = 1000 m/s;
- seismic c=500: the same at 500 m/s;
- reactive rule base: seismic c=1000 with control.constraints, control.previewHorizon = 0,
  control.gapBand = 0.02 m, control.maxAcceleration = 0.5 m/s^2;
- predictive layer: the same with control.previewHorizon = 0.4 s (the FMU's default).
Recorded: train.maxAcceleration (a_v,max), train.minGap, train.maxGap, bridge.maxDeckAcceleration
(EN 1990 band), train.maxComfortRms (ISO 2631-1 W_k MTVV). The FMU's default internal step
(solver.timeStep = 0: automatic) and communication step, its default modes. The rail band is
track.minWavelength .. track.maxWavelength (the FMU's defaults, 1 .. 100 m, or --band); its
r.m.s. sigma_r is the PSD's integral over it (converged.rail_sigma).

Writes rail_seeds.csv (one row per config, speed and seed or "smooth") and summary.json (per
config and speed: smooth value, median, min, max over the seeds) into OUT/rail_seeds/.
"""


import numpy as np

from .converged import rail_sigma
from ..runner import Case, calculated_parameters, run_cases
from ..studies import (MG1, Ground, Study, add_ground_options, failures, parser, progress,
                        resonant_speeds)
from ..variables import ModelVariables

NAME = "rail_seeds"
SPEEDS_KMH = [150.0, 218.0, 300.0]
QUICK_SPEEDS_KMH = [218.0]
A_MAX, DH, PREVIEW = 0.5, 0.02, 0.4
RULES = {"control.constraints": True, "control.gapBand": DH, "control.maxAcceleration": A_MAX}
CONFIGS = {"seismic c=1000": {"ground.waveSpeed": 1000.0},
           "seismic c=500": {"ground.waveSpeed": 500.0},
           "reactive rule base": {"ground.waveSpeed": 1000.0, **RULES, "control.previewHorizon": 0.0},
           "predictive layer": {"ground.waveSpeed": 1000.0, **RULES, "control.previewHorizon": PREVIEW}}
RULE_BASE = ("reactive rule base", "predictive layer")
QUANTITIES = ["train.maxAcceleration", "train.minGap", "train.maxGap", "bridge.maxDeckAcceleration",
              "train.maxComfortRms"]


def values(result):
    """The recorded quantities of a run, NaN where it was discarded."""
    if not result.ok:
        return {q: float("nan") for q in QUANTITIES}
    return {q: float(result.values[q]) for q in QUANTITIES}


def spread(smooth, seeds):
    """Smooth value, and median, min, max over the seeds (NaN-aware; the values themselves too)."""
    x = np.array(seeds, dtype=float)
    finite = x[np.isfinite(x)]
    stats = ({"median": float(np.median(finite)), "min": float(np.min(finite)), "max": float(np.max(finite))}
             if finite.size else {"median": float("nan"), "min": float("nan"), "max": float("nan")})
    return {"smooth": smooth, **stats, "seeds": len(x), "values": x.tolist()}


def main(argv=None):
    p = add_ground_options(parser(__doc__.splitlines()[0]))
    p.add_argument("--seeds", type=int, default=5, help="rail seeds 1..N (--quick: 2)")
    p.add_argument("--band", type=float, nargs=2, metavar=("MIN", "MAX"), default=None,
                   help="rail wavelengths (m), track.minWavelength and track.maxWavelength (default: the FMU's)")
    args = p.parse_args(argv)
    study = Study(NAME, args)
    ground = Ground(args)
    variables = ModelVariables(args.fmu)
    band = tuple(args.band) if args.band else (variables.start("track.minWavelength"),
                                               variables.start("track.maxWavelength"))
    sigma_mm = 1e3 * rail_sigma(*band)
    modes = int(variables.start("bridge.modes"))
    communication = variables.default_step
    v1, _ = resonant_speeds(args.fmu)
    kmhs = QUICK_SPEEDS_KMH if args.quick else SPEEDS_KMH
    seeds = list(range(1, (2 if args.quick else args.seeds) + 1))
    rail = {"track.minWavelength": band[0], "track.maxWavelength": band[1]}
    cases, steps = [], {}
    for kmh in kmhs:
        base = {**MG1, "train.speed": kmh / 3.6}
        steps[kmh] = calculated_parameters(dict(base), args.fmu)["solver.internalStep"]
        entry = ground.entry_time(base)
        for label, extra in CONFIGS.items():
            p = {**base, **extra, "train.entryTime": entry}
            cases.append(Case(dict(p), start=ground.start_time(entry), ground=ground.record,
                              tag={"config": label, "speed_kmh": kmh, "seed": "smooth"}))
            for seed in seeds:
                cases.append(Case({**p, **rail, "track.irregularity": True, "track.seed": seed},
                                  start=ground.start_time(entry), ground=ground.record,
                                  tag={"config": label, "speed_kmh": kmh, "seed": seed}))
    results = run_cases(cases, args.fmu, jobs=args.jobs, progress=progress(args), desc="rail seeds")
    by = {(r.tag["config"], r.tag["speed_kmh"], r.tag["seed"]): r for r in results}
    rows = []
    for r in results:
        v = values(r)
        rows.append([r.tag["config"], r.tag["speed_kmh"], r.tag["seed"], r.status, "" if r.ok else r.failed_at]
                    + [v[q] for q in QUANTITIES])
    extra = {**ground.provenance(), "vehicle": "MG-1", "a_max_m_s2": A_MAX, "gap_band_m": DH,
             "preview_horizon_s": PREVIEW, "rail_band_m": f"{band[0]} .. {band[1]}", "sigma_r_mm": round(sigma_mm, 4),
             "seeds": f"1..{len(seeds)}", "modes": modes, "communication_step_s": communication,
             "internal_step_s": "; ".join(f"{kmh:.0f} km/h: {h}" for kmh, h in steps.items())
             + " (solver.timeStep = 0)"}
    study.csv("rail_seeds.csv", ["config", "speed_kmh", "seed", "status", "discarded_at_s"] + QUANTITIES, rows, **extra)
    table = {}
    for label in CONFIGS:
        table[label] = {}
        for kmh in kmhs:
            smooth = values(by[(label, kmh, "smooth")])
            runs = [values(by[(label, kmh, seed)]) for seed in seeds]
            cell = {q: spread(smooth[q], [r[q] for r in runs]) for q in QUANTITIES}
            cell["sigma_r_mm"] = sigma_mm
            table[label][f"{kmh:.0f}"] = cell
    fails = failures(results)
    study.summary.update({"results": table, "configs": list(CONFIGS), "speeds_kmh": kmhs, "seeds": len(seeds),
                          "quantities": QUANTITIES, "vehicle": "MG-1", "nominal_gap_m": MG1["vehicle.nominalGap"],
                          "resonant_speed_kmh": v1, "rail_band_m": list(band),
                          "sigma_r_mm": sigma_mm, "modes": modes, "communication_step_s": communication,
                          "internal_step_s": {f"{kmh:.0f}": h for kmh, h in steps.items()},
                          "a_max_m_s2": A_MAX, "gap_band_m": DH, "preview_horizon_s": PREVIEW, "ground": extra,
                          "rule_base_configs": list(RULE_BASE),
                          "failures": [[str(t), f, m] for t, f, m in fails]})
    print(f"Rail seeds (issue 14 item 5): MG-1, rail {band[0]:g} .. {band[1]:g} m (sigma_r {sigma_mm:.2f} mm), "
          f"seeds 1..{len(seeds)}; a_v,max smooth / median (min .. max)")
    for label in CONFIGS:
        for kmh in kmhs:
            a = table[label][f"{kmh:.0f}"]["train.maxAcceleration"]
            print(f"  {label}, {kmh:.0f} km/h: {a['smooth']:.4g} / {a['median']:.4g} "
                  f"({a['min']:.4g} .. {a['max']:.4g})")
    print(f"  discarded runs: {len(fails)}")
    return study.finish()


if __name__ == "__main__":
    main()
