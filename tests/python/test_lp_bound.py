"""The LP bound of section 6.5 (python/maglev_tools/lp_bound.py) on cases with a known answer."""

import numpy as np
import pytest

from maglev_tools.lp_bound import at_rest_until_entry, crossing_bound, peak_acceleration_bound


def test_alternating_guideway_needs_exactly_four_times_the_excess_over_the_band():
    # z_i = Z (-1)^i: y must alternate with amplitude Z - dh at least, so |y''| >= 4 (Z - dh) / dt^2,
    # and y_i = (Z - dh) (-1)^i attains it.
    dt, amplitude, band = 0.01, 0.03, 0.02
    z = amplitude * (-1.0) ** np.arange(200)
    bound, y = peak_acceleration_bound(z, dt, band, rest=0)
    assert bound == pytest.approx(4 * (amplitude - band) / dt**2, rel=1e-7)
    assert np.all(np.abs(y - z) <= band + 1e-9)


def test_without_a_band_the_bound_is_the_guideways_own_peak_acceleration():
    # dh = 0 forces y = z: the bound is the largest second difference of z over dt^2.
    dt = 0.005
    t = np.arange(400) * dt
    z = np.where((t > 0.5) & (t < 1.5), 0.05 * (1 - np.cos(2 * np.pi * (t - 0.5))), 0.0)
    bound, _ = peak_acceleration_bound(z, dt, 0.0, rest=at_rest_until_entry(z))
    assert bound == pytest.approx(np.max(np.abs(np.diff(z, 2))) / dt**2, rel=1e-7)


def test_a_band_that_contains_the_guideway_motion_needs_no_acceleration():
    dt = 0.005
    z = 0.01 * np.sin(np.arange(300) * dt * 15.0)
    assert peak_acceleration_bound(z, dt, 0.02)[0] == pytest.approx(0.0, abs=1e-9)
    # A narrower band needs some, and the train's bound is its worst mass.
    train, each = crossing_bound([z, 0.5 * z], dt, 0.004)
    assert train == max(each) and each[0] > each[1] > 0.0


def test_the_rounding_of_the_outputs_on_the_approach_does_not_let_the_mass_move_before_entry():
    # The outputs give z = y - (h - h0) ~ 1e-17 m on the rigid approach, not 0: the mass must still
    # rest until the guideway really moves. A guideway that steps down by 0.05 m at entry then needs
    # the same bound as with exact zeros, and more than if the mass could pre-move.
    dt = 0.005
    t = np.arange(400) * dt
    z = np.where(t >= 1.0, -0.05 * (1 - np.exp(-(t - 1.0) / 0.1)), 0.0)
    noisy = np.where(z == 0.0, 1.3e-17, z)
    assert at_rest_until_entry(noisy) == at_rest_until_entry(z) == int(np.flatnonzero(z)[0])
    exact = peak_acceleration_bound(z, dt, 0.02, at_rest_until_entry(z))[0]
    assert peak_acceleration_bound(noisy, dt, 0.02, at_rest_until_entry(noisy))[0] == pytest.approx(exact, rel=1e-9)
    assert exact > 1.5 * peak_acceleration_bound(z, dt, 0.02, rest=2)[0]
