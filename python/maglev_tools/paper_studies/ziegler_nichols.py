"""Section 6.2: the Ziegler-Nichols procedure (Figs 7-9, Table 3) as the model gives it.

At the second resonant speed (245 km/h) the PID regulator is made proportional only
(Ki = Kd = 0) and Kp is swept. For each Kp the last mass's control error e / gamma0 =
1 - (i/h) / (i0/h0) (from the outputs vehicle[K].current and vehicle[K].gap, K the last) is followed after the
mass has left the bridge onto the rigid guideway, where it oscillates freely: the growth rate
sigma of its peaks (1/s, > 0 growing, < 0 decaying) and its period are measured. The critical
gain K_cr is where sigma crosses zero (sustained oscillation), T_cr the period there; Table 3's
rules then give Kp = 0.6 K_cr, Ki = 1.2 K_cr / T_cr, Kd = K_cr T_cr / 8.

An independent check in this script: for one mass on a rigid guideway, eqs. (20) and (23)
linearised with Ki = Kd = 0 give the characteristic polynomial
(M s^2 + rho2 s + rho1)(Gamma0 s + Kp + R0 h0) + 2 p0 R0 = 0, whose Routh-Hurwitz boundary is a
closed-form K_cr and T_cr.

Writes zn_sweep.csv, table3.csv, fig07_control_error.png, fig08_last_mass_acceleration.png,
fig09_midspan_acceleration.png, zn_stability.png, summary.json into OUT/ziegler_nichols/.
"""


import numpy as np

from .. import paper
from ..runner import Case, crossing_window, run_cases
from ..studies import VEHICLES, Study, last_mass, parser, progress, setup_matplotlib
from ..variables import ModelVariables

NAME = "ziegler_nichols"
SPEED = 245 / 3.6
ENTRY = 0.5
TAIL = 6.0
LAST_MASS_HISTORIES = ("current", "gap", "acceleration", "position")
FULL_GAINS = sorted(set(np.round(np.concatenate([np.arange(0.02, 0.2001, 0.005), [0.25, 0.3, 0.5, 0.72, 1.2, 2.0, 5.0]]), 4)))
QUICK_GAINS = [0.04, 0.06, 0.08, 0.1, 0.15, 0.72]
G = 9.81
# The symbols of the linearised loop and the FMU parameters whose values they take.
LOOP_SYMBOLS = {"M": "vehicle.mass", "i0": "vehicle.nominalCurrent", "R0": "vehicle.resistance",
                "kb": "control.lqrStateWeight", "R": "control.lqrControlWeight", "factor": "vehicle.inductanceFactor"}


def loop_constants(fmu_path):
    """The linearised loop's constants: the FMU's start values of LOOP_SYMBOLS' parameters."""
    declared = ModelVariables(fmu_path)
    return {symbol: declared.start(name) for symbol, name in LOOP_SYMBOLS.items()}


def linearised(h0, Kp, M, i0, R0, kb, R, factor):
    """Roots of (M s^2 + rho2 s + rho1)(Gamma0 s + Kp + R0 h0) + 2 p0 R0 for one mass (P only)."""
    p0 = M * G
    rho1, rho2 = np.sqrt(kb / R), np.sqrt(M * (2 * np.sqrt(kb / R) + 1 / R))
    gamma0 = 2 * p0 * (h0 / i0) ** 2 * factor
    a = Kp + R0 * h0
    return np.roots([M * gamma0, M * a + rho2 * gamma0, rho2 * a + rho1 * gamma0, rho1 * a + 2 * p0 * R0])


def linearised_critical(h0, M, i0, R0, kb, R, factor):
    """Routh-Hurwitz boundary a2 a1 = a3 a0 of the cubic above: (K_cr, T_cr)."""
    p0 = M * G
    rho1, rho2 = np.sqrt(kb / R), np.sqrt(M * (2 * np.sqrt(kb / R) + 1 / R))
    g0 = 2 * p0 * (h0 / i0) ** 2 * factor
    # (M a + rho2 g0)(rho2 a + rho1 g0) - M g0 (rho1 a + 2 p0 R0) = 0, quadratic in a = Kp + R0 h0
    coefficients = [M * rho2, M * rho1 * g0 + rho2 ** 2 * g0 - M * g0 * rho1, rho2 * rho1 * g0 ** 2 - 2 * M * g0 * p0 * R0]
    a = max(np.roots(coefficients).real)
    omega = np.sqrt((rho2 * a + rho1 * g0) / (M * g0))
    return a - R0 * h0, 2 * np.pi / omega


def free_oscillation(result, h0, i0, last, exit_time):
    """(growth rate 1/s, period s, e/gamma0 history) of the last mass (`last`: "vehicle[K]")
    after it left the bridge."""
    H = result.histories
    e = 1 - (H[f"{last}.current"] / H[f"{last}.gap"]) / (i0 / h0)
    t = H["time"]
    free = t > exit_time + 0.2
    if free.sum() < 20:
        return np.nan, np.nan, e
    x = e[free] - np.mean(e[free][-200:]) if result.ok else e[free] - np.mean(e[free])
    tf = t[free]
    peaks = [i for i in range(1, len(x) - 1) if x[i] > x[i - 1] and x[i] >= x[i + 1] and x[i] > 0]
    peaks = [i for i in peaks if x[i] > 1e-9]
    if len(peaks) >= 3:
        tp, ap = tf[peaks], x[peaks]
        sigma = np.polyfit(tp[:8], np.log(ap[:8]), 1)[0]
        period = float(np.mean(np.diff(tp[:8])))
        return float(sigma), period, e
    # Overdamped or nearly: envelope over the first and last second of the free motion.
    n = min(200, len(x) // 2)
    first, end = np.max(np.abs(x[:n])), np.max(np.abs(x[-n:]))
    sample = tf[1] - tf[0]
    sigma = np.log(max(end, 1e-30) / max(first, 1e-30)) / max(tf[-1] - tf[0] - n * sample, 1e-9)
    return float(sigma), np.nan, e


def zero_crossing(gains, sigmas, periods):
    """Interpolated Kp where sigma changes sign, and the period there."""
    for i in range(len(gains) - 1):
        s0, s1 = sigmas[i], sigmas[i + 1]
        if np.isfinite(s0) and np.isfinite(s1) and s0 > 0 >= s1:
            w = s0 / (s0 - s1)
            k = gains[i] + w * (gains[i + 1] - gains[i])
            p0, p1 = periods[i], periods[i + 1]
            period = p0 + w * (p1 - p0) if np.isfinite(p0) and np.isfinite(p1) else (p0 if np.isfinite(p0) else p1)
            return float(k), float(period)
    return np.nan, np.nan


def main(argv=None):
    args = parser(__doc__.splitlines()[0]).parse_args(argv)
    plt = setup_matplotlib()
    study = Study(NAME, args)
    gains = QUICK_GAINS if args.quick else FULL_GAINS
    base = {"train.speed": SPEED, "train.entryTime": ENTRY, "control.Ki": 0.0, "control.Kd": 0.0}
    exit_time = crossing_window(base, args.fmu)[1]
    loop = loop_constants(args.fmu)
    last = f"vehicle[{last_mass(args.fmu)}]"
    histories = tuple(f"{last}.{quantity}" for quantity in LAST_MASS_HISTORIES) + ("bridge.midspanAcceleration",)
    cases = [Case({**base, **vehicle, "control.Kp": float(kp)}, start=0.0, stop=exit_time + TAIL,
                  histories=histories, tag={"vehicle": name, "Kp": float(kp)})
             for name, vehicle in VEHICLES.items() for kp in gains]
    table3 = {"control.Kp": paper.TABLE3["Kp"], "control.Ki": paper.TABLE3["Ki"], "control.Kd": paper.TABLE3["Kd"]}
    cases += [Case({**base, **vehicle, **table3}, start=0.0, stop=exit_time + TAIL, histories=histories,
                   tag={"vehicle": name, "Kp": "Table 3"}) for name, vehicle in VEHICLES.items()]
    results = run_cases(cases, args.fmu, jobs=args.jobs, progress=progress(args), desc="Z-N gain sweep")
    sweep, found, rows = {}, {}, []
    for name, vehicle in VEHICLES.items():
        h0 = vehicle["vehicle.nominalGap"]
        runs = [r for r in results if r.tag["vehicle"] == name and r.tag["Kp"] != "Table 3"]
        measured = [free_oscillation(r, h0, loop["i0"], last, exit_time) for r in runs]
        sig = [m[0] if r.ok else np.inf for m, r in zip(measured, runs)]
        per = [m[1] for m in measured]
        sweep[name] = (runs, measured)
        k_cr, t_cr = zero_crossing([r.tag["Kp"] for r in runs], sig, per)
        k_lin, t_lin = linearised_critical(h0, **loop)
        found[name] = {"K_cr": k_cr, "T_cr": t_cr, "K_cr_linearised": float(k_lin), "T_cr_linearised": float(t_lin)}
        for r, (s, p, _), s_used in zip(runs, measured, sig):
            lin = max(linearised(h0, r.tag["Kp"], **loop).real)
            rows.append([name, r.tag["Kp"], r.status, r.failed_at if not r.ok else "", s if r.ok else "",
                         p, lin, r["train.maxAcceleration"], r["train.minGap"], r["train.maxGap"]])
    study.csv("zn_sweep.csv", ["vehicle", "Kp", "status", "discarded_at_s", "growth_rate_1_s", "period_s",
                               "linearised_growth_rate_1_s", "train_maxAcceleration_m_s2", "train_minGap_m",
                               "train_maxGap_m"], rows,
              parameters={**base, "speed_kmh": 245, "tail_after_exit_s": TAIL})

    # Table 3 from the model, and a crossing with the gains it gives.
    derived = {}
    for name, f in found.items():
        if np.isfinite(f["K_cr"]) and np.isfinite(f["T_cr"]):
            derived[name] = {"control.Kp": 0.6 * f["K_cr"], "control.Ki": 1.2 * f["K_cr"] / f["T_cr"],
                             "control.Kd": f["K_cr"] * f["T_cr"] / 8}
    check = run_cases([Case({**base, **VEHICLES[name], **g}, start=0.0, stop=exit_time + TAIL,
                            tag={"vehicle": name}) for name, g in derived.items()],
                      args.fmu, jobs=args.jobs, progress=False) if derived else []
    table_rows = [["paper (MG-1/MG-2)", paper.TABLE3["K_cr"], paper.TABLE3["T_cr (s)"], paper.TABLE3["Kp"],
                   paper.TABLE3["Ki"], paper.TABLE3["Kd"], ""]]
    with_table3 = {r.tag["vehicle"]: r for r in results if r.tag["Kp"] == "Table 3"}
    for name, f in found.items():
        g = derived.get(name, {})
        outcome = next((r for r in check if r.tag["vehicle"] == name), None)
        note = ""
        if outcome is not None:
            note = (f"a_v,max {outcome['train.maxAcceleration']:.3f} m/s2 at 245 km/h with these gains "
                    f"({outcome.status}); with Table 3's {with_table3[name]['train.maxAcceleration']:.3f}")
        table_rows.append([f"{name} (FMU sweep)", f["K_cr"], f["T_cr"], g.get("control.Kp", ""), g.get("control.Ki", ""),
                           g.get("control.Kd", ""), note])
        table_rows.append([f"{name} (linearised, closed form)", f["K_cr_linearised"], f["T_cr_linearised"],
                           0.6 * f["K_cr_linearised"], 1.2 * f["K_cr_linearised"] / f["T_cr_linearised"],
                           f["K_cr_linearised"] * f["T_cr_linearised"] / 8, ""])
    study.csv("table3.csv", ["source", "K_cr", "T_cr_s", "Kp", "Ki", "Kd", "note"], table_rows)

    # Figures 7-8: near the critical gain; Fig. 9: mid-span with Table 3 gains.
    fig7, axes7 = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    fig8, axes8 = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for ax7, ax8, (name, (runs, measured)) in zip(axes7, axes8, sweep.items()):
        k_cr = found[name]["K_cr"]
        gains_run = np.array([r.tag["Kp"] for r in runs])
        if np.isfinite(k_cr):
            below = [i for i in range(len(runs)) if gains_run[i] < k_cr]
            above = [i for i in range(len(runs)) if gains_run[i] >= k_cr]
            picks = [below[-1]] if below else []
            picks += above[:1] + ([above[min(len(above) - 1, 3)]] if len(above) > 1 else [])
        else:
            picks = [0, len(runs) // 2, len(runs) - 1]
        for i in picks:
            r, (s, p, e) = runs[i], measured[i]
            t = r.histories["time"]
            label = f"Kp = {r.tag['Kp']:.3g}" + ("" if r.ok else f" (discarded at {r.failed_at:.2f} s)")
            ax7.plot(t, e, lw=0.8, label=label)
            ax8.plot(t, r.histories[f"{last}.acceleration"], lw=0.8, label=label)
        for ax in (ax7, ax8):
            ax.axvline(exit_time, color="k", ls=":", lw=0.8)
            ax.set_title(f"{name}: P-only (Ki = Kd = 0) at 245 km/h; K_cr = {k_cr:.3g}, "
                         f"T_cr = {found[name]['T_cr']:.3g} s (dotted: last mass leaves the bridge)", fontsize=8)
            ax.legend(loc="upper left")
        ax7.set_ylabel("e / γ0 of the last mass")
        ax8.set_ylabel("last mass acceleration (m/s²)")
    axes7[-1].set_xlabel("time (s)")
    axes8[-1].set_xlabel("time (s)")
    fig7.suptitle("Fig. 7 - transient oscillation of the control error near the critical gain")
    fig8.suptitle("Fig. 8 - vertical acceleration of the last maglev mass")
    for fig in (fig7, fig8):
        fig.tight_layout()
    study.figure(fig7, "fig07_control_error.png")
    study.figure(fig8, "fig08_last_mass_acceleration.png")

    fig, ax = plt.subplots()
    for name, r in with_table3.items():
        ax.plot(r.histories["time"], r.histories["bridge.midspanAcceleration"], lw=0.8, label=name,
                ls="-" if name == "MG-1" else "--")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("mid-span acceleration (m/s²)")
    ax.set_title("Fig. 9 - mid-span acceleration at 245 km/h (Table 3 gains)")
    ax.legend()
    fig.tight_layout()
    study.figure(fig, "fig09_midspan_acceleration.png")
    m1, m2 = (with_table3[n].histories["bridge.midspanAcceleration"] for n in ("MG-1", "MG-2"))
    fig9_difference = float(np.max(np.abs(m1 - m2)) / np.max(np.abs(m1)))

    fig, ax = plt.subplots()
    for name, (runs, measured) in sweep.items():
        h0 = VEHICLES[name]["vehicle.nominalGap"]
        ks = np.array([r.tag["Kp"] for r in runs])
        ss = np.array([m[0] if r.ok else np.nan for m, r in zip(measured, runs)])
        line, = ax.semilogx(ks, ss, "o", ms=3, label=f"{name}: FMU, free oscillation after exit")
        grid = np.geomspace(min(ks), max(ks), 200)
        ax.semilogx(grid, [max(linearised(h0, k, **loop).real) for k in grid], color=line.get_color(), lw=0.8,
                    label=f"{name}: linearised, largest Re(s)")
        bad = [r.tag["Kp"] for r in runs if not r.ok]
        if bad:
            ax.semilogx(bad, [0] * len(bad), "x", color=line.get_color(), label=f"{name}: contact (gap closed)")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_ylim(-3, 1.5)
    ax.set_xlabel("Kp (V m/A), Ki = Kd = 0")
    ax.set_ylabel("growth rate σ (1/s)")
    ax.set_title("Ziegler-Nichols gain sweep: the loop loses stability as Kp decreases")
    ax.legend()
    fig.tight_layout()
    study.figure(fig, "zn_stability.png")

    study.summary.update({"critical": found, "derived_gains": derived, "fig9_relative_difference_MG1_MG2": fig9_difference,
                          "table3_av_max": {n: r["train.maxAcceleration"] for n, r in with_table3.items()},
                          "derived_av_max": {r.tag["vehicle"]: (r["train.maxAcceleration"], r.status) for r in check},
                          "discarded": [(r.tag["vehicle"], r.tag["Kp"], r.failed_at) for r in results if not r.ok]})
    print("Ziegler-Nichols (section 6.2, Table 3: K_cr = 1.2, T_cr = 0.31 s)")
    for name, f in found.items():
        print(f"  {name}: K_cr = {f['K_cr']:.4g}, T_cr = {f['T_cr']:.4g} s (FMU sweep); linearised "
              f"{f['K_cr_linearised']:.4g}, {f['T_cr_linearised']:.4g} s")
    for r in results:
        if not r.ok:
            print(f"  discarded: {r.tag['vehicle']} Kp = {r.tag['Kp']} at t = {r.failed_at:.3f} s")
    print(f"  Fig. 9: MG-1 and MG-2 mid-span accelerations differ by {100 * fig9_difference:.2f}% of the peak")
    return study.finish()


if __name__ == "__main__":
    main()
