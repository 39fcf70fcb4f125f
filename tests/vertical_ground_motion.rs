//! Vertical support motion (issue 25, docs/INTERPRETATION.md "Ground motion") against closed
//! forms: a slow rise of both towers moves the deck and the train rigidly, one tower's rise
//! tilts the deck about the other, and a uniform harmonic ground acceleration drives each sine
//! mode as a single-degree oscillator with participation 4 / (n pi) (odd n) or none (even n).
use maglev_bridge::ground_motion::TowerInputs;
use maglev_bridge::{LinearInput, Parameters, Simulation};
use std::f64::consts::PI;

/// A raised-cosine rise from 0 to `height` between `from` and `from + duration`: value and rate.
fn rise(t: f64, (from, duration, height): (f64, f64, f64)) -> LinearInput {
    let s = ((t - from) / duration).clamp(0.0, 1.0);
    let inside = (0.0..1.0).contains(&s) && t >= from;
    let rate = if inside { 0.5 * height * PI / duration * (PI * s).sin() } else { 0.0 };
    LinearInput { value: 0.5 * height * (1.0 - (PI * s).cos()), rate }
}

/// Runs `sim` to `stop` in communication steps of `dt` with the towers' inputs of `towers(t)`
/// at each step's start, calling `watch` after each step.
fn run(
    sim: &mut Simulation,
    stop: f64,
    dt: f64,
    towers: impl Fn(f64) -> TowerInputs,
    mut watch: impl FnMut(&Simulation),
) {
    while sim.time() < stop - 1e-9 {
        let t = sim.time();
        sim.advance_ground_to(t + dt, towers(t)).expect("the step converges");
        watch(sim);
    }
}

#[test]
fn a_slow_rise_of_both_towers_lifts_the_deck_and_leaves_the_crossing_as_it_was() {
    let mut p = Parameters::mg1();
    p.train.entry_time = 8.0;
    let (_, exit) = p.crossing_window();
    let stop = exit + 0.5;
    let still = |_| TowerInputs::default();
    let raised = |t| {
        let up = rise(t, (0.3, 4.0, 0.05));
        TowerInputs { left_vertical: up, right_vertical: up, ..TowerInputs::default() }
    };
    let gap_error = |s: &Simulation| {
        (0..s.mass_count()).map(|k| (s.mass(k).gap - p.vehicle.nominal_gap).abs()).fold(0.0, f64::max)
    };
    let mut reference = Simulation::new(p.clone()).unwrap();
    let mut before = 0.0;
    run(&mut reference, 7.9, 0.005, still, |s| before = s.deflection_at(40.0));
    let mut offset = Simulation::new(p.clone()).unwrap();
    let mut during: f64 = 0.0;
    run(&mut offset, 7.9, 0.005, raised, |s| during = during.max(gap_error(s)));
    let moved = offset.deflection_at(40.0) - before;
    assert!((moved - 0.05).abs() < 5e-4, "the midspan moved {moved} m");
    // The LQR refers to the guideway's quasi-static height: after the rise the gaps are where
    // they were (taken literally, y measured from the ground at rest, they would be 0.05 m
    // off); while the guideway rises the masses follow it with the controller's lag.
    assert!(gap_error(&offset) < 5e-4, "gap error after the rise {} m", gap_error(&offset));
    assert!(during < 0.005, "gap error during the rise {during} m");
    run(&mut reference, stop, 0.005, still, |_| ());
    run(&mut offset, stop, 0.005, raised, |_| ());
    let (a, b) = (&reference.state().maxima, &offset.state().maxima);
    let relative = (b.max_acceleration - a.max_acceleration).abs() / a.max_acceleration;
    assert!(relative < 0.01, "a_v,max {} against {}", b.max_acceleration, a.max_acceleration);
    assert!((b.min_gap - a.min_gap).abs() < 5e-4 && (b.max_gap - a.max_gap).abs() < 5e-4);
}

#[test]
fn one_tower_raised_slowly_tilts_the_deck_about_the_other() {
    for cable in [false, true] {
        let mut p = Parameters::mg1();
        p.bridge.cable = cable;
        p.ground.right_from_lag = false;
        p.train.entry_time = 100.0;
        let mut sim = Simulation::new(p).unwrap();
        let left = |t| TowerInputs { left_vertical: rise(t, (0.2, 6.0, 0.05)), ..TowerInputs::default() };
        run(&mut sim, 9.0, 0.005, left, |_| ());
        let span = sim.beam().span;
        // The straight line between the ends, whatever the cable: its first-order length does
        // not change when the chord between the tower tops turns.
        for (x, expected) in [(0.5, 0.025), (0.25, 0.0375), (0.75, 0.0125)] {
            let u = sim.deflection_at(x * span);
            assert!((u - expected).abs() < 5e-4, "cable {cable}: u({x} L) = {u}, expected {expected}");
        }
    }
}

/// The response from rest of x'' + 2 zeta w x' + w^2 x = f sin(W t), in closed form.
fn oscillator_from_rest(t: f64, (w, zeta): (f64, f64), (f, forcing): (f64, f64)) -> f64 {
    let (k, c) = (w * w, 2.0 * zeta * w);
    let denominator = (k - forcing * forcing).powi(2) + (c * forcing).powi(2);
    // Particular solution A sin + B cos.
    let (a, b) = (f * (k - forcing * forcing) / denominator, -f * c * forcing / denominator);
    let wd = w * (1.0 - zeta * zeta).sqrt();
    // Homogeneous part from x(0) = 0, x'(0) = 0.
    let c1 = -b;
    let c2 = (-(a * forcing) + zeta * w * c1) / wd;
    a * (forcing * t).sin()
        + b * (forcing * t).cos()
        + (-zeta * w * t).exp() * (c1 * (wd * t).cos() + c2 * (wd * t).sin())
}

#[test]
fn each_mode_answers_a_uniform_harmonic_ground_acceleration_as_an_oscillator() {
    let mut p = Parameters::mg1();
    p.bridge.cable = false;
    p.train.entry_time = 100.0;
    p.ground.right_from_lag = false;
    let mut sim = Simulation::new(p.clone()).unwrap();
    let dt = sim.internal_step();
    // Ground acceleration A sin(W t) from rest: v = (A / W^2) (W t - sin W t).
    let (amplitude, forcing) = (0.5, 2.0 * PI * 1.3);
    let displacement = |t: f64| amplitude / (forcing * forcing) * (forcing * t - (forcing * t).sin());
    // The input over a step is the chord of the displacement (a first-order hold).
    let ground = |t: f64| {
        let chord =
            LinearInput { value: displacement(t), rate: (displacement(t + dt) - displacement(t)) / dt };
        TowerInputs { left_vertical: chord, right_vertical: chord, ..TowerInputs::default() }
    };
    let beam = sim.beam().clone();
    let zeta_of = |n: usize| {
        let w = (beam.modal_stiffness(n, 0.0) / beam.mass_per_length).sqrt();
        (w, beam.damping / (2.0 * beam.mass_per_length * w))
    };
    let mut worst = [0.0f64; 4];
    let mut peak = [0.0f64; 4];
    run(&mut sim, 3.0, dt, ground, |s| {
        let t = s.time();
        for n in 0..4 {
            let q = s.state().q[n];
            let participation = if n % 2 == 0 { 4.0 / ((n + 1) as f64 * PI) } else { 0.0 };
            let expected = oscillator_from_rest(t, zeta_of(n), (-participation * amplitude, forcing));
            worst[n] = worst[n].max((q - expected).abs());
            peak[n] = peak[n].max(expected.abs());
        }
    });
    for n in [0, 2] {
        assert!(worst[n] < 2e-3 * peak[n], "mode {}: error {} of {}", n + 1, worst[n], peak[n]);
    }
    for n in [1, 3] {
        assert!(worst[n] < 1e-15, "even mode {} moved by {}", n + 1, worst[n]);
    }
}
