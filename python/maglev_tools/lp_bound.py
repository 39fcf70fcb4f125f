"""The physical limit of section 6.5: the smallest peak acceleration of any trajectory that keeps
the gap in the band (issue 13), with the preview's freedom to start before the entry (issue 26).

For one mass take the guideway height under it, z_i = y_i - (h_i - h0) at the grid nodes t_i, from
the run *without* the rule base (the guideway the mass meets; the rule base changes it only
through the mass's small reaction on the beam). Any mass trajectory y_i with |y_i - z_i| <= dh,
at rest until it may start to move (the first `rest` samples y_i = 0), needs a peak acceleration
of at least the optimum A of the linear program

    minimise A  subject to  |y_(i+1) - 2 y_i + y_(i-1)| <= A dt^2,  |y_i - z_i| <= dh_i,

in the unknowns (y_0 .. y_(n-1), A). No controller whose mass rests on those samples can beat it.
Solved by scipy's HiGHS (scipy.optimize.linprog) with sparse constraints; a crossing of 578 steps
per mass takes milliseconds.

When may the mass start to move? The guideway under it rides on the rigid approach (z = 0) until
the mass enters the bridge. A controller that sees only the present (the reactive rule base) has
nothing to act on before then: the mass rests until its entry (`lead` = 0). A controller with a
preview of H seconds (the predictive layer, `control.previewHorizon`) sees the entry coming H
seconds ahead and may move the mass before it (at 218 km/h, c = 1000 m/s, each mass leaves its
rest by 0.1 mm 0.2-0.3 s before its entry, by 1 um some 0.38 s before): its bound takes
`lead` = H, the mass resting only on the samples more than `lead` seconds before its entry (and
always on the first 2: it starts at rest, with zero velocity). A longer lead frees more samples,
so it never raises the bound; the guideway record must then begin at least `lead` + 2 dt before
the first mass's entry, or the lead is cut short.

`python python/maglev_tools/lp_bound.py guideway.csv 0.02 [--lead SECONDS]` reads the CSV that
`cargo run --release -p maglev_models --example constraint_study -- rules=0 guideway=FILE` writes
(one column z_k per mass) and prints the bound of each mass and the train's.
"""

import argparse
import sys

import numpy as np
from scipy.optimize import linprog
from scipy.sparse import coo_matrix, hstack, vstack


def peak_acceleration_bound(z, dt, band, rest=2):
    """Smallest peak |y''| (m/s^2) of a trajectory y with |y - z| <= band and y = 0 on the first `rest`
    samples; returns (A, y). `band` is a number or one half-width per sample (m)."""
    z = np.asarray(z, dtype=float)
    n = len(z)
    if n < 3:
        raise ValueError("need at least 3 samples")
    half = np.broadcast_to(np.asarray(band, dtype=float), z.shape)
    # Second differences D y as a sparse (n - 2) x n matrix.
    rows = np.repeat(np.arange(n - 2), 3)
    cols = (np.arange(n - 2)[:, None] + np.arange(3)[None, :]).ravel()
    # Rows in m/s^2 (D y / dt^2), so that the solver's feasibility tolerance is one on accelerations.
    vals = np.tile([1.0, -2.0, 1.0], n - 2) / (dt * dt)
    d = coo_matrix((vals, (rows, cols)), shape=(n - 2, n))
    a_col = coo_matrix(-np.ones((n - 2, 1)))
    # D y / dt^2 - A <= 0 and -D y / dt^2 - A <= 0.
    a_ub = vstack([hstack([d, a_col]), hstack([-d, a_col])]).tocsr()
    b_ub = np.zeros(2 * (n - 2))
    lower, upper = z - half, z + half
    bounds = [(lo, hi) for lo, hi in zip(lower, upper)]
    for i in range(min(rest, n)):
        if not lower[i] <= 0.0 <= upper[i]:
            raise ValueError(f"sample {i} must be at rest (y = 0) but z = {z[i]} is beyond the band")
        bounds[i] = (0.0, 0.0)
    bounds.append((0.0, None))
    cost = np.zeros(n + 1)
    cost[-1] = 1.0
    result = linprog(cost, A_ub=a_ub, b_ub=b_ub, bounds=bounds, method="highs")
    if result.status != 0:
        raise RuntimeError(f"the LP bound found no solution: {result.message}")
    return float(result.x[-1]), result.x[:-1]


# Below this the guideway under a mass is the rigid approach: y - (h - h0) of the outputs is not
# exactly 0 there but carries the rounding of h ~ 0.15 m (about 1e-17 m).
REST_TOLERANCE = 1e-9


def at_rest_until_entry(z, tolerance=REST_TOLERANCE, *, dt=None, lead=0.0):
    """Samples at rest: those more than `lead` seconds (samples `dt` apart) before the guideway under
    the mass first moves by more than `tolerance` (m), and at least 2 (zero velocity)."""
    if lead < 0.0:
        raise ValueError(f"the lead must not be negative, got {lead} s")
    # The guideway rides on the rigid approach, z = 0 up to rounding, until the mass enters.
    moving = np.flatnonzero(np.abs(np.asarray(z)) > tolerance)
    entry = int(moving[0]) if len(moving) else len(z)
    if lead > 0.0:
        if dt is None:
            raise ValueError("a lead needs the sample spacing dt")
        # Samples at t_i < t_entry - lead rest; the allowance keeps a lead of a whole number of steps
        # (0.4 s / 0.005 s) from losing a step to the rounding of the division.
        entry -= int(np.floor(lead / dt + 1e-9))
    return max(2, entry)


def crossing_bound(z_columns, dt, band, lead=0.0):
    """The train's bound: the largest of the masses' bounds (m/s^2), with each mass's bound; each
    mass at rest until `lead` seconds before it enters the bridge (0: until it enters)."""
    each = [peak_acceleration_bound(z, dt, band, at_rest_until_entry(z, dt=dt, lead=lead))[0] for z in z_columns]
    return max(each), each


def read_guideway_csv(path):
    """Times and the guideway-height columns z_1..z_K of `constraint_study`'s CSV."""
    data = np.genfromtxt(path, delimiter=",", names=True)
    names = [n for n in data.dtype.names if n != "time"]
    return data["time"], [data[n] for n in names]


def main(argv=None):
    """The command line: each mass's bound and the train's for a guideway CSV, band and lead."""
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv", help="guideway CSV of constraint_study (time, z_1..z_K)")
    p.add_argument("band", type=float, help="half-width dh of the gap band (m)")
    p.add_argument("--lead", type=float, default=0.0, metavar="SECONDS",
                   help="how long before its entry the mass may move: 0 for the reactive rule base, "
                        "the preview horizon for the predictive layer")
    args = p.parse_args(sys.argv[1:] if argv is None else argv)
    t, columns = read_guideway_csv(args.csv)
    dt = float(np.median(np.diff(t)))
    train, each = crossing_bound(columns, dt, args.band, lead=args.lead)
    for k, a in enumerate(each, 1):
        print(f"mass {k}: {a:.4f} m/s^2")
    print(f"LP bound (dh = {args.band} m, dt = {dt} s, lead = {args.lead} s): {train:.4f} m/s^2")
    return train


if __name__ == "__main__":
    main()
