"""The LP bound of section 6.5 (python/maglev_tools/lp_bound.py) on cases with a known answer, with
and without the lead a preview gives (issue 26)."""

import subprocess
import sys

import numpy as np
import pytest

from maglev_tools.lp_bound import (REST_TOLERANCE, at_rest_until_entry, crossing_bound, main,
                                   peak_acceleration_bound)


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


# The lead (issue 26): a controller with a preview may start moving the mass before it enters.

def stepped_guideway(n, entry, step):
    """A guideway at rest (z = 0) before sample `entry` and `step` (m) above from it on."""
    return np.where(np.arange(n) >= entry, step, 0.0)


def optimal_peak_over_a_step(step, band, dt, lead_samples):
    """The LP optimum over `stepped_guideway` for band < step <= 2 band, with the mass free from
    `lead_samples` samples before the entry (hand-derived; see the test below)."""
    return 2.0 * (step - band) / ((lead_samples + 1) * (lead_samples + 2) * dt**2)


@pytest.mark.parametrize("lead_samples", [0, 1, 3, 20, 58])
def test_over_a_step_the_lead_spreads_the_rise_over_its_samples(lead_samples):
    # z steps from 0 to s at sample e, band < s <= 2 band. With y at rest up to sample e - L - 1 and
    # the peak A, each second difference adds at most c = A dt^2 to the velocity, so y_e <= c (1 + 2 +
    # ... + (L + 1)) = c (L + 1)(L + 2) / 2, and y_e >= s - band: A >= 2 (s - band) / ((L + 1)(L + 2) dt^2).
    # The full push up to e, then the full brake, attains it: y_(e-1) = (s - band) L / (L + 2) <= band
    # (z = 0 there) and the mass stops at (s - band)(2L + 2) / (L + 2) <= s + band. Lead 0 (L = 0):
    # the whole excess in one step, (s - band) / dt^2.
    dt, band, step, entry = 0.005, 0.02, 0.032, 150
    z = stepped_guideway(400, entry, step)
    lead = lead_samples * dt
    rest = at_rest_until_entry(z, dt=dt, lead=lead)
    assert rest == entry - lead_samples
    bound, y = peak_acceleration_bound(z, dt, band, rest)
    assert bound == pytest.approx(optimal_peak_over_a_step(step, band, dt, lead_samples), rel=1e-6)
    assert np.all(np.abs(y - z) <= band + 1e-9) and np.all(y[:rest] == 0.0)
    # The train's bound with that lead is the same (one mass; a second one entering later is no worse).
    train, each = crossing_bound([z, stepped_guideway(400, entry + 30, step)], dt, band, lead=lead)
    assert train == pytest.approx(optimal_peak_over_a_step(step, band, dt, lead_samples), rel=1e-6)
    assert each[1] == pytest.approx(each[0], rel=1e-6)


def test_the_lead_counts_the_samples_wholly_inside_it():
    # Samples at t < t_entry - lead rest. 0.29 s / 0.005 s is 57.99999999999999 in floating point:
    # the lead still frees 58 samples, and a lead between two samples frees the ones it covers.
    z = stepped_guideway(300, 100, 0.03)
    assert at_rest_until_entry(z, dt=0.005, lead=0.29) == 100 - 58
    assert at_rest_until_entry(z, dt=0.005, lead=0.0124) == 100 - 2
    # At least the first 2 samples rest (the mass starts from rest), however long the lead.
    assert at_rest_until_entry(z, dt=0.005, lead=5.0) == 2
    with pytest.raises(ValueError):
        at_rest_until_entry(z, lead=0.1)  # a lead in seconds needs the sample spacing
    with pytest.raises(ValueError):
        at_rest_until_entry(z, dt=0.005, lead=-0.1)


def seismic_like_guideways(dt=0.005, masses=4):
    """Guideways of a few masses entering one after another onto a swaying bridge (m), with the
    outputs' rounding (1e-17 m) on the rigid approach: a case without a closed form."""
    t = np.arange(900) * dt
    columns = []
    for k in range(masses):
        entry = 1.0 + 0.12 * k
        on = t >= entry
        sway = 0.045 * np.sin(2 * np.pi * 0.9 * (t - 0.3 * k)) + 0.02 * np.sin(2 * np.pi * 2.6 * t + k)
        columns.append(np.where(on, sway - sway[np.argmax(on)] * np.exp(-(t - entry) / 0.05), 1.3e-17))
    return columns


def test_a_zero_lead_is_the_bound_of_the_mass_at_rest_until_it_enters():
    # The bound before the lead existed: each mass rests on the samples before its guideway first moves
    # by more than REST_TOLERANCE, at least 2; lead 0 (given or not) must give it bit for bit.
    dt, band = 0.005, 0.02
    columns = seismic_like_guideways(dt)
    before = []
    for z in columns:
        moving = np.flatnonzero(np.abs(z) > REST_TOLERANCE)
        before.append(peak_acceleration_bound(z, dt, band, max(2, int(moving[0])))[0])
    assert crossing_bound(columns, dt, band) == (max(before), before)
    assert crossing_bound(columns, dt, band, lead=0.0) == (max(before), before)


def test_a_longer_lead_never_raises_the_bound():
    # A longer lead frees more samples of the same program: the optimum cannot rise. It must fall
    # somewhere too, or the lead would not be reaching the program.
    dt, band = 0.005, 0.02
    columns = seismic_like_guideways(dt)
    leads = [0.0, 0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.8]
    bounds = [crossing_bound(columns, dt, band, lead=lead) for lead in leads]
    for (shorter, each_shorter), (longer, each_longer) in zip(bounds, bounds[1:]):
        assert longer <= shorter * (1 + 1e-7) + 1e-9
        assert all(b <= a * (1 + 1e-7) + 1e-9 for a, b in zip(each_shorter, each_longer))
    assert bounds[-1][0] < 0.9 * bounds[0][0]


def test_the_command_line_takes_a_lead(tmp_path):
    # The CSV of constraint_study: time and one guideway column per mass; the bound printed and
    # returned with and without --lead, against the step's closed form.
    dt, band, step = 0.005, 0.02, 0.03
    t = np.arange(400) * dt
    path = tmp_path / "guideway.csv"
    columns = [stepped_guideway(400, 120, step), stepped_guideway(400, 180, 0.5 * step)]
    np.savetxt(path, np.column_stack([t] + columns), delimiter=",", header="time,z_1,z_2", comments="")
    lead_samples = 20
    for argv, samples in (([str(path), str(band)], 0), ([str(path), str(band), "--lead", str(lead_samples * dt)],
                                                         lead_samples)):
        done = subprocess.run([sys.executable, "-m", "maglev_tools.lp_bound"] + argv, capture_output=True,
                              text=True, check=True)
        expected = optimal_peak_over_a_step(step, band, dt, samples)
        printed = [float(line.rsplit(":", 1)[1].split()[0]) for line in done.stdout.splitlines()]
        # Mass 1 needs the closed form, mass 2 (a step within the band) nothing, the train the larger.
        assert printed == pytest.approx([expected, 0.0, expected], rel=1e-4, abs=1e-4), done.stdout
        assert f"lead = {samples * dt}" in done.stdout
        assert main(argv) == pytest.approx(expected, rel=1e-6)
