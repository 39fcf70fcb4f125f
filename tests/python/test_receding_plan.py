"""The receding-horizon reference of section 6.5 (python/maglev_tools/receding_plan.py) on cases
with a known answer."""

import numpy as np

from maglev_tools.lp_bound import peak_acceleration_bound
from maglev_tools.receding_plan import receding_plan

DT = 0.01


def ramp(n=120, rest=10, rise=0.06):
    """At rest, then a smooth rise of `rise` metres over half the record, then level."""
    t = np.arange(n) * DT
    s = np.clip((np.arange(n) - rest) / (n / 2), 0.0, 1.0)
    return t, rise * (3 * s**2 - 2 * s**3)


def test_a_guideway_that_swings_less_than_the_band_needs_no_motion():
    t = np.arange(100) * DT
    z = np.where(t > 0.1, 0.01 * np.sin(2 * np.pi * 1.5 * (t - 0.1)), 0.0)
    peak, accelerations, y = receding_plan(z, DT, 0.02, 0.3)
    assert peak < 1e-9 and np.all(np.abs(y) < 1e-9)


def test_with_the_whole_future_in_view_the_plan_needs_exactly_the_lp_bound():
    # The first window's least peak is the LP bound, and the rest of each plan is feasible for
    # the next window, so the peak never grows past it.
    _, z = ramp()
    bound, _ = peak_acceleration_bound(z, DT, 0.01, rest=10)
    peak, _, y = receding_plan(z, DT, 0.01, horizon=len(z) * DT, rest=10)
    assert bound > 0.1
    assert abs(peak - bound) <= 1e-6 * bound, (peak, bound)
    assert np.all(np.abs(y - z) <= 0.01 + 1e-9)


def test_a_shorter_preview_keeps_the_band_at_a_higher_peak():
    _, z = ramp()
    bound, _ = peak_acceleration_bound(z, DT, 0.01, rest=10)
    peaks = []
    for horizon in (0.1, 0.2, 0.4):
        peak, _, y = receding_plan(z, DT, 0.01, horizon, rest=10)
        assert np.all(np.abs(y - z) <= 0.01 + 1e-9), horizon
        assert peak >= bound * (1 - 1e-9), (horizon, peak, bound)
        peaks.append(peak)
    assert peaks[0] > 2.0 * bound  # a short preview brakes late (0.1 s: 2.3 times)


def test_the_command_lets_the_mass_move_a_lead_before_its_entry(tmp_path):
    # With the whole record in view the plan is the LP bound of the same lead (`--lead`), which
    # the freedom before the entry lowers.
    from maglev_tools.lp_bound import crossing_bound
    from maglev_tools.receding_plan import main

    t, z = ramp(rest=60)
    path = tmp_path / "guideway.csv"
    path.write_text("time,z1\n" + "".join(f"{ti:.6f},{zi:.9e}\n" for ti, zi in zip(t, z)))
    horizon = str(len(z) * DT)
    at_rest, led = (main([str(path), "0.01", horizon] + extra) for extra in ([], ["--lead", "0.3"]))
    assert abs(at_rest - crossing_bound([z], DT, 0.01)[0]) <= 1e-6 * at_rest
    assert abs(led - crossing_bound([z], DT, 0.01, lead=0.3)[0]) <= 1e-6 * led
    assert led < 0.8 * at_rest, (led, at_rest)
