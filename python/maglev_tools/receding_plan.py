"""What a preview of the guideway over a finite horizon allows (section 6.5, issue 13): a
receding-horizon plan that knows the guideway exactly over the horizon.

The LP bound (`lp_bound.py`) knows the whole crossing; a controller with a preview of H seconds
does not. This plan is the reference for such a controller: at every sample t_i it solves, over
the next m = H / dt samples and from the mass's present state (y_(i-1), y_i), the linear program
of the LP bound (minimise the peak A subject to |y_(j+1) - 2 y_j + y_(j-1)| <= A dt^2 and
|y_j - z_j| <= dh), then, among the trajectories within max(A, floor), the one of least total
acceleration (sum |y''|), and applies its first move; the mass rests until it enters the bridge,
as in the LP bound. It is a reference, not a bound: a controller with the same preview and
another objective can do better or worse, but it knows the guideway exactly (the layer forecasts
it) and moves every sample (the layer plans on 16 knots). scipy's HiGHS; two LPs per sample.

`python python/maglev_tools/receding_plan.py guideway.csv 0.02 0.4 [band_margin] [--lead SECONDS]`
reads the CSV of `constraint_study ... rules=0 guideway=FILE` and prints each mass's peak and the
train's; `--lead` lets each mass move that long before its entry, as `lp_bound.py --lead`.
"""

import argparse
import os
import sys

import numpy as np
from scipy.optimize import linprog
from scipy.sparse import bmat, diags, eye

if __package__ in (None, ""):  # run as a script: the package is the folder above
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from maglev_tools.lp_bound import at_rest_until_entry, read_guideway_csv  # noqa: E402


def _window_programs(m, dt):
    """The constraint matrices of a window of m samples, for both stages: the equality rows in
    the unknowns (y_1..y_m, a_0..a_(m-1), then A or s_0..s_(m-1)), y_(k+1) - 2 y_k + y_(k-1) -
    a_k dt^2 = (terms of the known y_0, y_-1), and |a_k| <= A (stage 1) or |a_k| <= s_k (stage 2)."""
    second = diags([np.ones(m), -2.0 * np.ones(m - 1), np.ones(m - 2)], [0, -1, -2], shape=(m, m))
    kinematics = bmat([[second, -dt * dt * eye(m)]])
    zeros, ones = np.zeros((m, m)), np.ones((m, 1))
    peak = (bmat([[kinematics, np.zeros((m, 1))]]).tocsr(),
            bmat([[zeros, eye(m), -ones], [zeros, -eye(m), -ones]]).tocsr())
    total = (bmat([[kinematics, np.zeros((m, m))]]).tocsr(),
             bmat([[zeros, eye(m), -eye(m)], [zeros, -eye(m), -eye(m)]]).tocsr())
    return peak, total


def receding_plan(z, dt, band, horizon, floor=0.0, rest=None):
    """The peak |y''| (m/s^2) of the receding-horizon plan over the guideway `z` (m, samples dt
    apart) with a band of half-width `band` (m) and a preview of `horizon` seconds, and its
    accelerations and heights; the mass rests for the first `rest` samples (default: until it
    enters), and the second stage may use a peak of at least `floor` (m/s^2)."""
    z = np.asarray(z, dtype=float)
    n = len(z)
    rest = at_rest_until_entry(z) if rest is None else max(2, rest)
    window = max(2, int(round(horizon / dt)))
    y = np.zeros(n)
    accelerations = np.zeros(n)
    programs = {}
    for i in range(rest - 1, n - 1):
        m = min(window, n - 1 - i)
        if m < 2:
            # The last sample: coast.
            y[i + 1] = 2.0 * y[i] - y[i - 1]
            continue
        if m not in programs:
            programs[m] = _window_programs(m, dt)
        (peak_eq, peak_ub), (total_eq, total_ub) = programs[m]
        b_eq = np.zeros(m)
        b_eq[0] = 2.0 * y[i] - y[i - 1]
        b_eq[1] = -y[i]
        heights = [(zj - band, zj + band) for zj in z[i + 1:i + 1 + m]]
        # Stage 1: the least peak A over the window.
        cost = np.zeros(2 * m + 1)
        cost[-1] = 1.0
        first = linprog(cost, A_ub=peak_ub, b_ub=np.zeros(2 * m), A_eq=peak_eq, b_eq=b_eq,
                        bounds=heights + [(None, None)] * m + [(0.0, None)], method="highs")
        if first.status != 0:
            raise RuntimeError(f"no plan at sample {i}: {first.message}")
        cap = max(first.x[-1] * (1.0 + 1e-9) + 1e-12, floor)
        # Stage 2: the least total acceleration within the cap.
        cost = np.concatenate([np.zeros(2 * m), np.ones(m)])
        second = linprog(cost, A_ub=total_ub, b_ub=np.zeros(2 * m), A_eq=total_eq, b_eq=b_eq,
                         bounds=heights + [(-cap, cap)] * m + [(0.0, None)] * m, method="highs")
        move = second.x[m] if second.status == 0 else first.x[m]
        accelerations[i] = move
        y[i + 1] = 2.0 * y[i] - y[i - 1] + move * dt * dt
    return float(np.max(np.abs(accelerations))), accelerations, y


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("csv", help="guideway CSV of constraint_study (time, z_1..z_K)")
    p.add_argument("band", type=float, help="half-width dh of the gap band (m)")
    p.add_argument("horizon", type=float, help="the preview H (s)")
    p.add_argument("margin", type=float, nargs="?", default=0.0, help="the band's margin, a fraction of dh")
    p.add_argument("--lead", type=float, default=0.0, metavar="SECONDS",
                   help="how long before its entry the mass may move (as lp_bound's --lead)")
    args = p.parse_args(argv)
    t, columns = read_guideway_csv(args.csv)
    dt = float(np.median(np.diff(t)))
    peaks = []
    for k, z in enumerate(columns, 1):
        rest = at_rest_until_entry(z, dt=dt, lead=args.lead)
        peak, _, _ = receding_plan(z, dt, args.band * (1.0 - args.margin), args.horizon, rest=rest)
        peaks.append(peak)
        print(f"mass {k}: {peak:.4f} m/s^2")
    print(f"receding plan (dh = {args.band} m less {100 * args.margin:.0f} %, preview {args.horizon} s, "
          f"lead {args.lead} s, dt = {dt} s): {max(peaks):.4f} m/s^2")
    return max(peaks)


if __name__ == "__main__":
    main()
