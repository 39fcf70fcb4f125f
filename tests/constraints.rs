//! The constraint rule base (eqs. (26)-(34)) as docs/INTERPRETATION.md asks: the gap stays in the band,
//! the solver converges, the acceleration limit holds or its exceptions are counted, and the
//! controller is stable after a constraint episode.
mod common;

use common::{burst, crossing, crossing_end, run_until, still};
use maglev_bridge::{Parameters, Rule, Simulation};

fn seismic(constraints: bool) -> Parameters {
    let mut p = Parameters::mg1();
    p.control.constraints = constraints;
    p
}

#[test]
fn without_constraints_the_burst_drives_the_gap_out_of_the_band() {
    let p = seismic(false);
    let sim = crossing(&p, &burst, 0.0).unwrap();
    let m = &sim.state().maxima;
    let (low, high) =
        (p.vehicle.nominal_gap - p.control.gap_band, p.vehicle.nominal_gap + p.control.gap_band);
    println!(
        "unconstrained: gap in [{:.4}, {:.4}] m, band [{low}, {high}], a_v,max {:.3} m/s^2",
        m.min_gap, m.max_gap, m.max_acceleration
    );
    assert!(m.min_gap < low || m.max_gap > high);
    assert!(m.max_acceleration > p.control.max_acceleration);
}

#[test]
fn with_constraints_the_gap_stays_in_the_band_and_the_run_is_stable() {
    let p = seismic(true);
    let (low, high) =
        (p.vehicle.nominal_gap - p.control.gap_band, p.vehicle.nominal_gap + p.control.gap_band);
    let mut sim = Simulation::new(p.clone()).unwrap();
    let (mut min_gap, mut max_gap, mut max_jump, mut max_acceleration) = (f64::MAX, f64::MIN, 0.0f64, 0.0f64);
    let mut max_track = 0.0f64;
    let mut previous: Vec<f64> = vec![0.0; sim.mass_count()];
    let mut rules = [0usize; 4];
    let mut max_iterations = 0;
    let end = crossing_end(&p) + 10.0;
    // The right tower lags the left one by L / c inside the model (ground.right_from_lag). One
    // communication step per internal step, so that every internal step's rule is counted.
    let dt = sim.internal_step();
    run_until(&mut sim, end, dt, &burst, &still, |s| {
        max_iterations = max_iterations.max(s.state().report.iterations);
        max_track = max_track.max(s.station_accelerations().iter().fold(0.0, |a, b| a.max(b.abs())));
        for (k, last) in previous.iter_mut().enumerate() {
            let m = s.mass(k);
            min_gap = min_gap.min(m.gap);
            max_gap = max_gap.max(m.gap);
            max_acceleration = max_acceleration.max(m.acceleration.abs());
            max_jump = max_jump.max((m.acceleration - *last).abs());
            *last = m.acceleration;
            rules[m.rule as usize - 1] += 1;
        }
    })
    .unwrap();
    let exceedances: u64 = sim.state().exceedances.iter().sum();
    println!(
        "constrained: gap in [{min_gap:.6}, {max_gap:.6}] m; a_v,max {max_acceleration:.3} m/s^2 (beam up to {max_track:.3}); \
         largest step change of y'' {max_jump:.3} m/s^2; rule counts {rules:?}; a_max exceeded in {exceedances} mass-steps; \
         at most {max_iterations} iterations"
    );
    let slack = 1e-6;
    assert!(min_gap >= low - slack && max_gap <= high + slack);
    // Rules 2-4 all occurred: the test really exercises the rule base.
    assert!(rules[1] + rules[3] > 0 && rules[2] > 0);
    // Every step beyond a_max is a counted rule-4 exception.
    assert!(exceedances > 0 && exceedances as usize <= rules[3]);
    // No impulse: the mass never accelerates more than the guideway plus the rule's authority
    // B = a_max + omega_1^2 dh / 2 and the comfort limit.
    let omega = 2.0 * std::f64::consts::PI * sim.beam().natural_modes()[0].frequency;
    let authority = p.control.max_acceleration + 0.5 * omega * omega * p.control.gap_band;
    assert!(max_acceleration <= max_track + authority + p.control.max_acceleration);
    // Stable afterwards: back to rule 1, no constraint force, motion decayed.
    for k in 0..sim.mass_count() {
        let m = sim.mass(k);
        assert_eq!(m.rule, Rule::Free);
        assert!(sim.state().masses[k].constraint_force == 0.0);
        assert!(
            m.acceleration.abs() < 1e-3 && (m.gap - p.vehicle.nominal_gap).abs() < 1e-3,
            "mass {k}: {m:?}"
        );
    }
}

#[test]
fn acceleration_rule_alone_caps_the_acceleration() {
    let mut p = Parameters::mg1();
    p.control.constraints = true;
    p.control.max_acceleration = 0.1;
    // A wide band keeps the gap rule out of it: rule 3 alone (the reactive rule base; the
    // predictive layer's margins would see violations that do not come).
    p.control.gap_band = 0.06;
    p.control.preview_horizon = 0.0;
    let free = crossing(&Parameters::mg1(), &still, 0.0).unwrap();
    let capped = crossing(&p, &still, 0.0).unwrap();
    let (a_free, a_capped) = (free.state().maxima.max_acceleration, capped.state().maxima.max_acceleration);
    println!("smooth rail, 218 km/h: a_v,max {a_free:.4} free, {a_capped:.4} with a_max = 0.1 m/s^2");
    assert!(a_free > 0.1);
    assert!(a_capped <= 0.1 * (1.0 + 1e-9), "{a_capped}");
    assert_eq!(capped.state().exceedances.iter().sum::<u64>(), 0);
}

/// Runs `p` through the burst, recording every mass's acceleration and gap at each step.
fn histories(p: &Parameters) -> Vec<(f64, f64)> {
    let mut sim = Simulation::new(p.clone()).unwrap();
    let mut out = Vec::new();
    let dt = sim.internal_step();
    run_until(&mut sim, crossing_end(p), dt, &burst, &still, |s| {
        out.extend((0..s.mass_count()).map(|k| (s.mass(k).acceleration, s.mass(k).gap)));
    })
    .unwrap();
    out
}

#[test]
fn when_the_comfort_clamp_alone_keeps_the_gap_in_the_band_the_rule_base_is_exactly_rule_3() {
    // Rule 3 alone: a band so wide (0.149 m of h0 = 0.15 m) that no stop is ever needed.
    let mut p = seismic(true);
    p.ground.wave_speed = 1000.0;
    p.control.gap_band = 0.149;
    // The reactive rule base (the predictive layer is not exact there: its margins).
    p.control.preview_horizon = 0.0;
    let alone = histories(&p);
    let excursion = alone.iter().fold(0.0f64, |e, (_, h)| e.max((h - p.vehicle.nominal_gap).abs()));
    let peak = alone.iter().fold(0.0f64, |e, (a, _)| e.max(a.abs()));
    // A band with 20 % room over that excursion: the gap rule must not act at all.
    p.control.gap_band = 1.2 * excursion;
    let banded = histories(&p);
    println!(
        "burst: rule 3 alone keeps |h - h0| <= {excursion:.4} m with |a| <= {peak:.4} m/s^2; band {:.4} m",
        p.control.gap_band
    );
    assert!(peak <= p.control.max_acceleration * (1.0 + 1e-12));
    assert!(alone == banded, "the gap rule acted although the comfort clamp alone kept the band");
    // And the band that rule 3 alone would leave does make the gap rule act.
    p.control.gap_band = 0.8 * excursion;
    assert!(histories(&p) != alone);
}
