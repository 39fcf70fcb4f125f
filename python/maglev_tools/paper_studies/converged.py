"""Issue 14: how converged the headline numbers are, and how the guide rail spreads them.

1. Convergence: MG-1 at v_res1 (218 km/h) without ground motion, with the TAP017 EW record
   (c = 1000 m/s) and with the constraint rule base, each at the FMU's default internal step
   (solver.timeStep = 0: automatic, solver.internalStep says which), at a quarter of it, and
   with twice the modes: a_v,max, the deck acceleration in the EN 1990 band
   (bridge.maxDeckAcceleration), the raw largest station acceleration, the ISO 2631-1 W_k
   running r.m.s. (MTVV), the gap range.
2. Rail: the same three cases with the Fig. 4 irregularity (track.irregularity) over the seeds
   1..N (default 5): median and range next to the smooth rail. The rail's r.m.s. sigma_r over
   the generated band (track.minWavelength .. track.maxWavelength) is the integral of the
   section 6 PSD, given for the default band (1-100 m) and for 1-300 m.

Writes convergence.csv, rail_seeds.csv and summary.json into OUT/converged/.
"""


import numpy as np

from ..runner import Case, calculated_parameters, run_cases
from ..studies import (VEHICLES, Ground, Study, add_ground_options, parser, progress,
                        resonant_speeds)

NAME = "converged"
QUANTITIES = ["train.maxAcceleration", "bridge.maxDeckAcceleration", "raw deck maximum", "train.maxComfortRms",
              "gap range"]
CONFIGS = {"no ground motion": ({}, False), "seismic c=1000": ({}, True),
           "seismic with constraints": ({"control.constraints": True}, True)}
# Section 6's rail PSD (the defaults of the track.* parameters).
ROUGHNESS, LOW_CORNER, HIGH_CORNER = 1.5e-7, 2.06e-6, 0.825


def rail_sigma(min_wavelength, max_wavelength):
    """sigma_r (m): the square root of the PSD's integral over the generated band."""
    omega = np.geomspace(2 * np.pi / max_wavelength, 2 * np.pi / min_wavelength, 200001)
    s = ROUGHNESS * HIGH_CORNER**2 / ((omega**2 + LOW_CORNER**2) * (omega**2 + HIGH_CORNER**2))
    return float(np.sqrt(np.sum(0.5 * (s[1:] + s[:-1]) * np.diff(omega))))


def values(result):
    if not result.ok:
        return {q: float("nan") for q in QUANTITIES}
    v = dict(result.values)
    raw = max(v[f"bridge.maxAcceleration[{j}]"] for j in range(1, 20))
    return {"train.maxAcceleration": v["train.maxAcceleration"],
            "bridge.maxDeckAcceleration": v["bridge.maxDeckAcceleration"], "raw deck maximum": raw,
            "train.maxComfortRms": v["train.maxComfortRms"], "gap range": v["train.maxGap"] - v["train.minGap"]}


def main(argv=None):
    p = add_ground_options(parser(__doc__.splitlines()[0]))
    p.add_argument("--seeds", type=int, default=5, help="rail seeds 1..N")
    args = p.parse_args(argv)
    study = Study(NAME, args)
    ground = Ground(args)
    v1, _ = resonant_speeds(args.fmu)
    base = {**VEHICLES["MG-1"], "train.speed": v1 / 3.6}
    step = calculated_parameters(dict(base), args.fmu)["solver.internalStep"]
    modes = 16
    variants = {"default": {}, "quarter step": {"solver.timeStep": step / 4},
                "twice the modes": {"bridge.modes": 2 * modes}}
    seeds = range(1, (2 if args.quick else args.seeds) + 1)
    cases = []
    for label, (extra, seismic) in CONFIGS.items():
        entry = ground.entry_time(base) if seismic else 0.5
        start = ground.start_time(entry) if seismic else 0.0
        record = ground.record if seismic else None
        for variant, settings in variants.items():
            cases.append(Case({**base, **extra, **settings, "train.entryTime": entry}, start=start, ground=record,
                              tag={"config": label, "variant": variant}))
        for seed in seeds:
            cases.append(Case({**base, **extra, "train.entryTime": entry, "track.irregularity": True,
                               "track.seed": seed}, start=start, ground=record,
                              tag={"config": label, "variant": "rail", "seed": seed}))
    results = run_cases(cases, args.fmu, jobs=args.jobs, progress=progress(args), desc="convergence and rail")
    by = {}
    for r in results:
        by.setdefault((r.tag["config"], r.tag["variant"]), []).append(r)
    conv_rows, convergence = [], {}
    for label in CONFIGS:
        d = values(by[(label, "default")][0])
        q = values(by[(label, "quarter step")][0])
        m = values(by[(label, "twice the modes")][0])
        convergence[label] = {}
        for name in QUANTITIES:
            change_q = 100 * (q[name] / d[name] - 1) if d[name] else float("nan")
            change_m = 100 * (m[name] / d[name] - 1) if d[name] else float("nan")
            convergence[label][name] = {"default": d[name], "quarter_step": q[name], "twice_modes": m[name],
                                        "quarter_step_change_percent": change_q,
                                        "twice_modes_change_percent": change_m}
            conv_rows.append([label, name, d[name], q[name], m[name], change_q, change_m])
    study.csv("convergence.csv", ["config", "quantity", "default", "quarter_step", "twice_modes",
                                  "quarter_step_change_percent", "twice_modes_change_percent"], conv_rows,
              case=f"MG-1 at v_res1 = {v1:.2f} km/h; internal step {step} s (quarter {step / 4} s); "
                   f"{modes} modes (twice: {2 * modes}); communication step 0.005 s",
              **ground.provenance())
    rail_rows, rail = [], {}
    for label in CONFIGS:
        runs = [values(r) for r in by[(label, "rail")]]
        smooth = values(by[(label, "default")][0])
        rail[label] = {}
        for name in QUANTITIES:
            x = np.array([r[name] for r in runs])
            rail[label][name] = {"smooth": smooth[name], "median": float(np.nanmedian(x)),
                                 "min": float(np.nanmin(x)), "max": float(np.nanmax(x)), "seeds": len(x)}
            rail_rows.append([label, name, smooth[name], float(np.nanmedian(x)), float(np.nanmin(x)),
                              float(np.nanmax(x)), len(x)])
    study.csv("rail_seeds.csv", ["config", "quantity", "smooth", "rail_median", "rail_min", "rail_max", "seeds"],
              rail_rows, case=f"MG-1 at v_res1, internal step {step} s, {modes} modes, rail 1-100 m, seeds "
                              f"1..{len(seeds)}", **ground.provenance())
    study.summary.update({"internal_step_s": step, "modes": modes, "speed_kmh": v1,
                          "communication_step_s": 0.005, "convergence": convergence, "rail": rail,
                          "seeds": len(seeds), "sigma_r_mm": {"1-100 m": 1e3 * rail_sigma(1.0, 100.0),
                                                              "1-300 m": 1e3 * rail_sigma(1.0, 300.0)},
                          "discarded": sum(not r.ok for r in results)})
    study.finish()
    print(f"{NAME}: internal step {step} s; sigma_r {study.summary['sigma_r_mm']}")
    for row in conv_rows:
        print("  ", row[0], row[1], " ".join(f"{x:.5g}" for x in row[2:]))


if __name__ == "__main__":
    main()
