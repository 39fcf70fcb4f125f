"""Section 6.3: a_v,max against speed for MG-1 and MG-2 (Fig. 10) and a_b,max along the span at
the two resonant speeds (Fig. 11), without ground motion.

Table 3 gains, 150-350 km/h by 5 km/h (--quick: a few speeds), smooth guide-rail as the
project's reference; the same sweep on the FRA class-6 irregular rail (track.irregularity,
seed 1) as a second series. The resonant speeds of Fig. 11 are the FMU's train.resonantSpeed.
Maxima are the FMU's crossing-window maxima (first entry to last exit).

Writes speed_sweep.csv, fig11_profiles.csv, fig10_av_max.png, fig11_ab_max.png, summary.json
into OUT/speed_sweep/.
"""


import numpy as np

from ..runner import run_cases
from ..studies import (RESULT_HEADER, VEHICLES, Study, crossing_cases, failures, parser,
                        profile, progress, resonant_speeds, result_rows, series, setup_matplotlib, speeds,
                        stations)

NAME = "speed_sweep"
CONFIGS = {"smooth": ({}, False), "irregular rail": ({"track.irregularity": True, "track.seed": 1}, False)}


def main(argv=None):
    args = parser(__doc__.splitlines()[0]).parse_args(argv)
    plt = setup_matplotlib()
    study = Study(NAME, args)
    v1, v2 = resonant_speeds(args.fmu)
    configs = CONFIGS if not args.quick else {"smooth": CONFIGS["smooth"]}
    cases = crossing_cases(speeds(args), VEHICLES, configs)
    cases += crossing_cases([v1, v2], VEHICLES, {"resonant": ({}, False)})
    results = run_cases(cases, args.fmu, jobs=args.jobs, progress=progress(args), desc="speed sweep")
    study.csv("speed_sweep.csv", RESULT_HEADER, result_rows(results), parameters="Table 1-3 defaults, entry 0.5 s")
    resonant = {(r.tag["vehicle"], r.tag["speed_kmh"]): r for r in results if r.tag["config"] == "resonant"}
    study.csv("fig11_profiles.csv", ["vehicle", "speed_kmh", "x_over_L", "ab_max_m_s2"],
              [[name, kmh, x, a] for (name, kmh), r in resonant.items() for x, a in zip(stations(r), profile(r))])

    fig, ax = plt.subplots()
    for label, style in (("smooth", "-"), ("irregular rail", ":")):
        if label not in configs:
            continue
        for name, marker in (("MG-1", "o"), ("MG-2", "s")):
            s, a = series(results, label, name, "train.maxAcceleration")
            ax.plot(s, a, style, marker=marker, ms=3, label=f"{name}, {label}")
    for v in (v1, v2):
        ax.axvline(v, color="grey", ls="--", lw=0.8)
    ax.text(v1, ax.get_ylim()[1], " v_res1", va="top", fontsize=7)
    ax.text(v2, ax.get_ylim()[1], " v_res2", va="top", fontsize=7)
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("a_v,max (m/s²)")
    ax.set_title("Fig. 10 - maximum acceleration of the maglev masses (no ground motion)")
    ax.legend()
    fig.tight_layout()
    study.figure(fig, "fig10_av_max.png")

    fig, ax = plt.subplots()
    for (name, kmh), r in resonant.items():
        ax.plot(stations(r), profile(r), marker="o" if name == "MG-1" else "s", ms=3,
                ls="-" if kmh == v1 else "--", label=f"{name} at {kmh:.1f} km/h")
    ax.set_xlabel("x / L")
    ax.set_ylabel("a_b,max (m/s²)")
    ax.set_title("Fig. 11 - maximum beam acceleration along the span at the resonant speeds")
    ax.legend()
    fig.tight_layout()
    study.figure(fig, "fig11_ab_max.png")

    summary = {"resonant_speeds_kmh": [v1, v2]}
    for name in VEHICLES:
        s, a = series(results, "smooth", name, "train.maxAcceleration")
        _, beam = series(results, "smooth", name, "bridge.maxBeamAcceleration")
        _, mid = series(results, "smooth", name, "bridge.maxMidspanAcceleration")
        i = int(np.nanargmax(a))
        near = lambda target: float(a[int(np.argmin(np.abs(s - target)))])  # noqa: E731
        summary[name] = {"peak_av_max": float(a[i]), "peak_speed_kmh": float(s[i]),
                         "av_max_at_vres1": resonant[(name, v1)]["train.maxAcceleration"],
                         "av_max_at_vres2": resonant[(name, v2)]["train.maxAcceleration"],
                         "av_max_at_205": near(205), "av_max_at_245": near(245),
                         "beam_peak_speed_kmh": float(s[int(np.nanargmax(beam))]),
                         "midspan_peak_speed_kmh": float(s[int(np.nanargmax(mid))]),
                         "profile_v1": profile(resonant[(name, v1)]).tolist(),
                         "profile_v2": profile(resonant[(name, v2)]).tolist(),
                         "midspan_v1": resonant[(name, v1)]["bridge.maxMidspanAcceleration"],
                         "midspan_v2": resonant[(name, v2)]["bridge.maxMidspanAcceleration"]}
        if "irregular rail" in configs:
            si, ai = series(results, "irregular rail", name, "train.maxAcceleration")
            summary[name]["irregular_peak_av_max"] = float(np.nanmax(ai))
            summary[name]["irregular_peak_speed_kmh"] = float(si[int(np.nanargmax(ai))])
    summary["failures"] = [list(map(str, f)) for f in failures(results)]
    study.summary.update(summary)
    print("Speed sweep (section 6.3, no ground motion)")
    for name in VEHICLES:
        m = summary[name]
        print(f"  {name}: a_v,max peak {m['peak_av_max']:.3f} m/s2 at {m['peak_speed_kmh']:.0f} km/h; "
              f"{m['av_max_at_vres1']:.3f} at v_res1 = {v1:.1f}, {m['av_max_at_vres2']:.3f} at v_res2 = {v2:.1f} km/h; "
              f"mid-span peak {max(m['midspan_v1'], m['midspan_v2']):.3f} m/s2")
    print(f"  failures: {len(summary['failures'])}")
    return study.finish()


if __name__ == "__main__":
    main()
