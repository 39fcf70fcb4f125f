"""Tables 1 and 2: natural frequencies, mode types and resonant speeds from the FMU.

The frequencies and resonant speeds are the FMU's calculated parameters (bridge.frequency[i],
train.resonantSpeed[i], bridge.cableTension). The mode types come from the FMU's response too: one
constant moving force (train.movingForces, one car of one mass) crosses the bridge at 50 m/s
and leaves it vibrating freely. The free accelerations at the stations x/L = j/20 and 1 - j/20
are split into a symmetric part (a_j + a_20-j)/2 and an antisymmetric part (a_j - a_20-j)/2; a
mode is of the type whose part carries its frequency (spectral amplitude at f_i, summed over
j = 1..9). Antisymmetric modes are also checked against their closed form (the cable term of
eq. (36) vanishes for even n): omega_n^2 = (n pi / L)^2 [(n pi / L)^2 EI + T] / m.

Writes tables.csv, modes.csv, mode_types.png, summary.json into OUT/tables/.
"""


import numpy as np

from .. import paper
from ..runner import Case, FmuInstance
from ..studies import Study, parser, setup_matplotlib

NAME = "tables"


def cable_stiffness(L, y0, EcAc, points=20001):
    """EcAc / Le with Le = int (1 + y'^2)^(3/2) dx (eq. 5), by Simpson's rule."""
    x = np.linspace(0.0, L, points)
    slope = 4 * y0 * (1 / L - 2 * x / L ** 2)
    f = (1 + slope ** 2) ** 1.5
    h = x[1] - x[0]
    Le = h / 3 * (f[0] + f[-1] + 4 * f[1:-1:2].sum() + 2 * f[2:-1:2].sum())
    return EcAc / Le, Le


def antisymmetric_frequency(n, L, EI, m, T):
    """Frequency (Hz) of antisymmetric mode n (even) by eq. (36) without its cable term."""
    k = n * np.pi / L
    return np.sqrt(k ** 2 * (k ** 2 * EI + T) / m) / (2 * np.pi)


def amplitude_at(signal, dt, f):
    """|DFT| of a Hann-windowed signal at frequency f (normalised to the amplitude of a sine)."""
    t = np.arange(len(signal)) * dt
    w = np.hanning(len(signal))
    return 2 * abs(np.sum(w * signal * np.exp(-2j * np.pi * f * t))) / w.sum()


def main(argv=None):
    args = parser(__doc__.splitlines()[0]).parse_args(argv)
    plt = setup_matplotlib()
    study = Study(NAME, args)
    with FmuInstance(args.fmu) as fmu:
        declared = fmu.model_variables
        bridge = declared.parameter_starts()  # the girder and cable the FMU's defaults describe
        values = fmu.calculated_parameters({})
        one_force = {"train.movingForces": True, "train.cars": 1, "train.massesPerCar": 1, "train.speed": 50.0,
                     "train.entryTime": 0.1}
        exit_time = fmu.crossing_window(one_force)[1]
        stations = declared.indexed("bridge.acceleration")
        response = fmu.run(Case(one_force, start=0.0, stop=exit_time + 20.0, histories=tuple(stations)))
    dt = declared.default_step  # the case's step: a history sample per communication step
    freqs = [values[name] for name in declared.indexed("bridge.frequency")]
    T = values["bridge.cableTension"]
    free = response.histories["time"] > exit_time + 0.05
    acc = {j: response.histories[name][free] for j, name in enumerate(stations, start=1)}
    mirror = len(stations) + 1  # station j mirrors station mirror - j about mid-span
    sym = [0.5 * (acc[j] + acc[mirror - j]) for j in range(1, mirror // 2)]
    anti = [0.5 * (acc[j] - acc[mirror - j]) for j in range(1, mirror // 2)]

    def part_amplitude(part, f):
        return float(np.sqrt(sum(amplitude_at(x, dt, f) ** 2 for x in part)))

    modes = []
    for i, f in enumerate(freqs, start=1):
        a_sym, a_anti = part_amplitude(sym, f), part_amplitude(anti, f)
        kind = "symmetric" if a_sym > a_anti else "antisymmetric"
        n, fa = "", ""
        if kind == "antisymmetric":
            candidates = {n: antisymmetric_frequency(n, bridge["bridge.span"], bridge["bridge.bendingStiffness"],
                                                     bridge["bridge.massPerLength"], T) for n in range(2, 33, 2)}
            n, fa = min(candidates.items(), key=lambda item: abs(item[1] - f))
        modes.append({"mode": i, "frequency_Hz": f, "type": kind, "symmetric_part_amplitude": a_sym,
                      "antisymmetric_part_amplitude": a_anti, "closed_form_n": n, "closed_form_Hz": fa})
    k_le, Le = cable_stiffness(bridge["bridge.span"], bridge["bridge.cableSag"], bridge["bridge.cableAxialStiffness"])
    v1, v2 = values["train.resonantSpeed[1]"] * 3.6, values["train.resonantSpeed[2]"] * 3.6
    rows = [
        ("Table 1", "f1 (Hz)", paper.TABLE1["f1 (Hz)"], freqs[0], "bridge.frequency[1]"),
        ("Table 1", "f2 (Hz)", paper.TABLE1["f2 (Hz)"], freqs[1], "bridge.frequency[2]"),
        ("Table 1", "EcAc/Le (kN/m)", paper.TABLE1["EcAc/Le (kN/m)"], k_le / 1e3, "eq. 5 by quadrature (this script)"),
        ("Table 1", "T = wL^2/8y0 (kN)", "", T / 1e3, "bridge.cableTension"),
        ("Table 2", "v_res1 (km/h)", paper.TABLE2["v_res1 (km/h)"], v1, "train.resonantSpeed[1]"),
        ("Table 2", "v_res2 (km/h)", paper.TABLE2["v_res2 (km/h)"], v2, "train.resonantSpeed[2]"),
    ]
    table = [(src, q, p, ours, (ours / p - 1) * 100 if p != "" else "", how) for src, q, p, ours, how in rows]
    study.csv("tables.csv", ["table", "quantity", "paper", "fmu", "difference_percent", "source"], table)
    keys = list(modes[0])
    study.csv("modes.csv", keys, [[m[k] for k in keys] for m in modes],
              method="free vibration after one moving force (50 m/s); type of the larger of the symmetric and "
                     "antisymmetric station combinations at f_i")

    fig, ax = plt.subplots()
    window = np.hanning(free.sum())
    f_axis = np.fft.rfftfreq(free.sum(), dt)
    keep = f_axis < 25
    for part, label, color in ((sym, "symmetric part", "tab:blue"), (anti, "antisymmetric part", "tab:red")):
        power = np.sqrt(sum(np.abs(np.fft.rfft(x * window)) ** 2 for x in part))
        ax.semilogy(f_axis[keep], power[keep], color=color, lw=0.8, label=f"{label} of the free beam acceleration")
    for m in modes:
        ax.axvline(m["frequency_Hz"], color="k", ls=":", lw=0.8)
        ax.text(m["frequency_Hz"], ax.get_ylim()[1], f"f{m['mode']}", ha="center", va="bottom", fontsize=7)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("spectral amplitude (arbitrary)")
    ax.legend(loc="lower left")
    ax.set_title("Mode types from the FMU (dotted: bridge.frequency[1..6])", pad=14)
    fig.tight_layout()
    study.figure(fig, "mode_types.png")

    study.summary.update({"frequencies_Hz": freqs, "mode_types": [m["type"] for m in modes],
                          "resonant_speeds_kmh": [v1, v2], "cable_tension_N": T, "EcAc_over_Le_kN_m": k_le / 1e3,
                          "Le_m": Le, "closed_form_antisymmetric": {m["mode"]: m["closed_form_Hz"] for m in modes
                                                                    if m["type"] == "antisymmetric"}})
    print("Tables 1-2 from MaglevBridge.fmu (paper in brackets)")
    for i, m in enumerate(modes, start=1):
        ref = {1: " [2.42, antisymmetric]", 2: " [2.72, symmetric]"}.get(i, "")
        print(f"  f{i} = {m['frequency_Hz']:.4f} Hz  {m['type']}{ref}")
    print(f"  v_res = {v1:.1f} / {v2:.1f} km/h [218 / 245];  EcAc/Le = {k_le / 1e3:.4g} kN/m [1.82e5]")
    return study.finish()


if __name__ == "__main__":
    main()
