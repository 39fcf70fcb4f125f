"""Section 6.1: the TR06 verification case (Figs 5-6) from the FMU.

A TR06 vehicle as 8 lumped masses (4 cars x 2, d1 = d2 = 3 m, M = 7600 kg, h0 = 8 mm, i0 = 37 A,
R0 = 1.1 ohm, PID 0.015 / 20 / 0.027) crosses a 24.854 m simply supported concrete girder
(EI = 2.456e10 N m^2 as docs/INTERPRETATION.md reads the paper's 24.56e9 "kN m^2", m = 3760 kg/m,
no damping, no cable) with a smooth surface at 400 km/h. control.gapBand must stay below h0
(0.002 m; the rule base is off anyway).

Fig. 5: mid-span deflection; Fig. 6: acceleration of the first mass. The paper's figures show
curves only (its references [9, 10] are not available here), so the check is internal: the
same crossing with constant moving forces M g (train.movingForces), the quasi-static
deflection of the simply supported beam under those forces (closed form), and the crossing
with a five times smaller internal and communication step (time-step convergence).

Writes tr06_histories.csv, tr06.csv, fig05_midspan_deflection.png, fig06_first_mass_acceleration.png,
summary.json into OUT/tr06/.
"""


import numpy as np

from ..runner import Case, crossing_window, run_cases
from ..studies import Study, parser, progress, setup_matplotlib

NAME = "tr06"
G = 9.81
TR06 = {
    "bridge.span": 24.854, "bridge.bendingStiffness": 2.456e10, "bridge.massPerLength": 3760.0,
    "bridge.damping": 0.0, "bridge.cable": False,
    "vehicle.mass": 7600.0, "vehicle.nominalGap": 0.008, "vehicle.nominalCurrent": 37.0, "vehicle.resistance": 1.1,
    "control.Kp": 0.015, "control.Ki": 20.0, "control.Kd": 0.027, "control.gapBand": 0.002,
    "train.cars": 4, "train.massesPerCar": 2, "train.intraCarSpacing": 3.0, "train.interCarSpacing": 3.0,
    "train.speed": 400 / 3.6, "train.entryTime": 0.2,
}
HISTORIES = ("bridge.midspanDeflection", "vehicle[1].acceleration", "vehicle[1].gap", "vehicle[8].acceleration")


def quasi_static_midspan(t, p):
    """Mid-span deflection (m, upward) of the simply supported beam under the masses' weights."""
    L, EI, W = p["bridge.span"], p["bridge.bendingStiffness"], p["vehicle.mass"] * G
    d1, d2 = p["train.intraCarSpacing"], p["train.interCarSpacing"]
    offsets = [car * (d1 + d2) + within * d1 for car in range(p["train.cars"]) for within in range(2)]
    u = np.zeros_like(t)
    for offset in offsets:
        x = p["train.speed"] * (t - p["train.entryTime"]) - offset
        on = (x >= 0) & (x <= L)
        a = np.where(x <= L / 2, x, L - x)
        u -= np.where(on, W * a * (3 * L ** 2 - 4 * a ** 2) / (48 * EI), 0.0)
    return u


def main(argv=None):
    args = parser(__doc__.splitlines()[0]).parse_args(argv)
    plt = setup_matplotlib()
    study = Study(NAME, args)
    entry, leave = crossing_window(TR06, args.fmu)
    stop = leave + 0.3
    fine = 0.001
    cases = [
        Case({**TR06, "solver.timeStep": 0.005}, start=0.0, stop=stop, histories=HISTORIES,
             tag={"case": "maglev masses, dt 0.005 s"}),
        Case({**TR06, "train.movingForces": True}, start=0.0, stop=stop, histories=HISTORIES,
             tag={"case": "moving forces M g"}),
        Case({**TR06, "solver.timeStep": fine}, start=0.0, stop=stop, step=fine, histories=HISTORIES,
             tag={"case": "maglev masses, dt 0.001 s"}),
    ]
    results = run_cases(cases, args.fmu, jobs=args.jobs, progress=progress(args), desc="TR06")
    maglev, forces, refined = results
    for r in results:
        if not r.ok:
            print(f"  {r.tag['case']}: {r.status} at t = {r.failed_at} s ({r.message})")
    t = maglev.histories["time"]
    static = quasi_static_midspan(t, TR06)
    rows = []
    for i in range(len(t)):
        rows.append([t[i], maglev.histories["bridge.midspanDeflection"][i], forces.histories["bridge.midspanDeflection"][i],
                     static[i], maglev.histories["vehicle[1].acceleration"][i], maglev.histories["vehicle[1].gap"][i]])
    study.csv("tr06_histories.csv", ["time_s", "midspan_deflection_m", "moving_force_midspan_deflection_m",
                                     "quasi_static_midspan_deflection_m", "first_mass_acceleration_m_s2",
                                     "first_mass_gap_m"], rows, parameters=TR06)
    fine_t = refined.histories["time"]
    fine_u = np.interp(t, fine_t, refined.histories["bridge.midspanDeflection"])
    fine_a = np.interp(t, fine_t, refined.histories["vehicle[1].acceleration"])
    u = maglev.histories["bridge.midspanDeflection"]
    a1 = maglev.histories["vehicle[1].acceleration"]
    facts = {
        "first natural frequency (Hz)": np.pi / (2 * TR06["bridge.span"] ** 2)
        * np.sqrt(TR06["bridge.bendingStiffness"] / TR06["bridge.massPerLength"]),
        "passage frequency v/d (Hz)": TR06["train.speed"] / 3.0,
        "max |mid-span deflection|, masses (mm)": 1e3 * np.max(np.abs(u)),
        "max |mid-span deflection|, moving forces (mm)": 1e3 * np.max(np.abs(forces.histories["bridge.midspanDeflection"])),
        "max |mid-span deflection|, quasi-static (mm)": 1e3 * np.max(np.abs(static)),
        "dynamic amplification (masses / quasi-static)": np.max(np.abs(u)) / np.max(np.abs(static)),
        "max |first-mass acceleration| (m/s^2)": np.max(np.abs(a1)),
        "first-mass gap range (mm)": (float(1e3 * np.min(maglev.histories["vehicle[1].gap"])),
                                      float(1e3 * np.max(maglev.histories["vehicle[1].gap"]))),
        "train.maxAcceleration (m/s^2)": maglev["train.maxAcceleration"],
        "train.minGap (mm)": 1e3 * maglev["train.minGap"],
        "deflection change dt 0.005 -> 0.001 s (% of peak)": 100 * np.max(np.abs(fine_u - u)) / np.max(np.abs(u)),
        "first-mass acceleration change dt 0.005 -> 0.001 s (% of peak)":
            100 * np.max(np.abs(fine_a - a1)) / np.max(np.abs(a1)),
        "train length (m)": (leave - entry) * TR06["train.speed"] - TR06["bridge.span"],  # as the FMU places it
    }
    study.csv("tr06.csv", ["quantity", "value"], [[k, v if not isinstance(v, tuple) else f"{v[0]:.4g}..{v[1]:.4g}"]
                                                  for k, v in facts.items()], parameters=TR06)

    fig, ax = plt.subplots()
    ax.plot(t, 1e3 * u, label="maglev masses (FMU)")
    ax.plot(t, 1e3 * forces.histories["bridge.midspanDeflection"], "--", label="moving forces M g (FMU)")
    ax.plot(t, 1e3 * static, ":", color="k", label="quasi-static, closed form")
    ax.axvspan(entry, leave, color="grey", alpha=0.1, label="train on the girder")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("mid-span deflection (mm, upward)")
    ax.set_title("Fig. 5 - TR06 at 400 km/h on a 24.854 m girder: mid-span deflection")
    ax.legend()
    fig.tight_layout()
    study.figure(fig, "fig05_midspan_deflection.png")

    fig, ax = plt.subplots()
    ax.plot(t, a1, label="first mass (dt 0.005 s)")
    ax.plot(fine_t, refined.histories["vehicle[1].acceleration"], "--", lw=0.8, label="first mass (dt 0.001 s)")
    ax.axvspan(entry, leave, color="grey", alpha=0.1, label="train on the girder")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("vertical acceleration (m/s²)")
    ax.set_title("Fig. 6 - TR06 at 400 km/h: acceleration of the first maglev mass")
    ax.legend()
    fig.tight_layout()
    study.figure(fig, "fig06_first_mass_acceleration.png")

    study.summary.update({k: (list(v) if isinstance(v, tuple) else float(v)) for k, v in facts.items()})
    study.summary["failures"] = [r.tag["case"] for r in results if not r.ok]
    print("TR06 verification (section 6.1)")
    for k, v in facts.items():
        print(f"  {k}: {f'{v[0]:.3f} .. {v[1]:.3f}' if isinstance(v, tuple) else f'{float(v):.5g}'}")
    return study.finish()


if __name__ == "__main__":
    main()
