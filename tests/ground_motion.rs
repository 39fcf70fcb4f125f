//! Horizontal ground motion at the towers (section 6.4, eqs. (4)-(7), (36)).
mod common;

use common::{burst, crossing, crossing_end, run_until, still};
use maglev_bridge::ground_motion::TowerInputs;
use maglev_bridge::{LinearInput, Parameters, Simulation, TowerMotion};

fn compare_runs(a: &Simulation, b: &Simulation) -> f64 {
    let mut worst: f64 = 0.0;
    for k in 0..a.mass_count() {
        let (x, y) = (a.mass(k), b.mass(k));
        worst = worst.max((x.acceleration - y.acceleration).abs()).max((x.gap - y.gap).abs());
    }
    for (x, y) in a.station_accelerations().iter().zip(b.station_accelerations()) {
        worst = worst.max((x - y).abs());
    }
    worst
}

#[test]
fn equal_tower_motion_has_no_effect() {
    let mut p = Parameters::mg1();
    p.ground.right_from_lag = false;
    let end = crossing_end(&p);
    let mut shaken = Simulation::new(p.clone()).unwrap();
    let mut calm = Simulation::new(p.clone()).unwrap();
    let mut worst: f64 = 0.0;
    let dt = maglev_bridge::parameters::AUTOMATIC_BASE_STEP;
    while shaken.time() < end {
        let t = shaken.time();
        let g = common::linear(&burst, t, dt);
        shaken.advance(dt, g, g).unwrap();
        calm.advance(dt, Default::default(), Default::default()).unwrap();
        worst = worst.max(compare_runs(&shaken, &calm));
    }
    println!("largest difference with equal tower motion: {worst:e}");
    assert!(worst <= 1e-12, "{worst}");
    // The inputs did arrive: the towers moved.
    assert!(shaken.tower_displacements().0.abs() > 0.0 || burst(end) == 0.0);
}

#[test]
fn wave_passage_amplifies_the_response() {
    let calm = crossing(&Parameters::mg1(), &still, 0.0).unwrap();
    let mut slow = Parameters::mg1();
    let fast = crossing(&slow, &burst, 0.0).unwrap();
    slow.ground.wave_speed = 500.0;
    let slower = crossing(&slow, &burst, 0.0).unwrap();
    // The deck acceleration in the EN 1990 band: the raw maxima follow the highest modes kept.
    let peak = |s: &Simulation| s.max_deck_acceleration();
    let (a0, a1, a2) = (
        calm.state().maxima.max_acceleration,
        fast.state().maxima.max_acceleration,
        slower.state().maxima.max_acceleration,
    );
    println!("peak mass acceleration: calm {a0:.4}, c = 1000 m/s {a1:.4}, c = 500 m/s {a2:.4} m/s^2");
    println!(
        "peak deck acceleration (EN 1990 band): calm {:.4}, c = 1000 m/s {:.4}, c = 500 m/s {:.4} m/s^2",
        peak(&calm),
        peak(&fast),
        peak(&slower)
    );
    assert!(a1 > 1.5 * a0 && a2 > a1);
    // Converged (exact beam, EN 1990 band) the c = 1000 m/s amplification is 1.49; the raw
    // maxima at Newmark's 5 ms, which this test once read, gave more than 1.5.
    assert!(peak(&fast) > 1.4 * peak(&calm) && peak(&slower) > peak(&fast));
}

#[test]
fn right_tower_lags_the_left_by_span_over_wave_speed() {
    let p = Parameters::mg1();
    let lag = p.bridge.span / p.ground.wave_speed;
    let mut sim = Simulation::new(p.clone()).unwrap();
    let mut worst: f64 = 0.0;
    run_until(&mut sim, 3.0, 0.01, &burst, &still, |s| {
        let (left, right) = s.tower_displacements();
        assert!((left - burst(s.time())).abs() < 1e-15);
        // Between samples the history is linear: compare with the interpolated record.
        let t = s.time() - lag;
        let (t0, t1) = ((t / 0.01).floor() * 0.01, (t / 0.01).floor() * 0.01 + 0.01);
        let expected =
            if t <= 0.0 { burst(0.0) } else { burst(t0) + (burst(t1) - burst(t0)) * (t - t0) / 0.01 };
        worst = worst.max((right - expected).abs());
    })
    .unwrap();
    assert!(worst < 1e-12, "{worst}");
}

#[test]
fn lagged_input_works_for_any_step_pattern() {
    // A lag longer than the communication step and uneven steps: same tower motion.
    let mut p = Parameters::mg1();
    p.ground.wave_speed = 20.0; // lag 4 s
    let mut sim = Simulation::new(p).unwrap();
    let linear = |t: f64| 0.01 * t;
    let mut t = 0.0;
    for (i, h) in [0.003, 0.02, 0.1, 0.007].iter().cycle().take(200).enumerate() {
        let g = maglev_bridge::LinearInput { value: linear(t), rate: 0.01 };
        sim.advance(*h, g, Default::default()).unwrap();
        t += h;
        let right = sim.tower_displacements().1;
        let expected = linear((sim.time() - 4.0).max(0.0));
        assert!((right - expected).abs() < 1e-14, "step {i}: {right} vs {expected}");
    }
}

/// The pulse case of issue 14: a 0.1 m raised-cosine pulse of 1 s at the left tower, the
/// right one lagged (ground.rightFromLag), MG-1 at 218 km/h, communication steps of 5 ms.
fn pulse_crossing(held: bool) -> (f64, f64, Vec<(f64, f64)>) {
    let pulse = |t: f64| {
        let phase = 2.0 * std::f64::consts::PI * (t - 0.5);
        if (0.5..=1.5).contains(&t) {
            (0.05 * (1.0 - phase.cos()), 0.05 * 2.0 * std::f64::consts::PI * phase.sin())
        } else {
            (0.0, 0.0)
        }
    };
    let p = Parameters::mg1();
    let mut sim = Simulation::new(p.clone()).unwrap();
    let h = maglev_bridge::parameters::AUTOMATIC_BASE_STEP;
    let mut towers = Vec::new();
    let mut k = 0u64;
    while sim.time() < crossing_end(&p) + 0.5 {
        let (value, rate) = pulse(k as f64 * h);
        let left = maglev_bridge::LinearInput { value, rate: if held { 0.0 } else { rate } };
        sim.advance(h, left, Default::default()).unwrap();
        towers.push(sim.tower_displacements());
        k += 1;
    }
    let m = &sim.state().maxima;
    (m.max_acceleration, m.max_gap - m.min_gap, towers)
}

#[test]
fn held_and_linear_inputs_build_the_lagged_tower_alike_and_agree_on_the_pulse_case() {
    let (a_held, range_held, held) = pulse_crossing(true);
    let (a_linear, range_linear, linear) = pulse_crossing(false);
    let lag_steps = (80.0 / 1000.0 / maglev_bridge::parameters::AUTOMATIC_BASE_STEP).round() as usize;
    // Each representation's right tower is its own left tower lag_steps communication points
    // earlier: held pieces stay held in the history, linear ones linear.
    for towers in [&held, &linear] {
        for i in lag_steps..towers.len() {
            assert!((towers[i].1 - towers[i - lag_steps].0).abs() < 1e-12, "point {i}");
        }
    }
    println!(
        "pulse case: a_v,max held {a_held:.5}, linear {a_linear:.5} m/s^2 ({:+.3} %); gap range held \
         {range_held:.6}, linear {range_linear:.6} m ({:+.3} mm)",
        100.0 * (a_held / a_linear - 1.0),
        1e3 * (range_held - range_linear)
    );
    assert!((a_held / a_linear - 1.0).abs() < 0.005);
    // Issue 14 asks for 0.2 mm: 0.19 mm measured (a held input is the pulse delayed by half a
    // communication step on average; 0.29 mm while its new value entered each internal step as
    // a ramp, half a step late).
    assert!((range_held - range_linear).abs() < 0.2e-3);
}

/// The deflections at a quarter and half of the span at every 5 ms communication point of 2.5
/// s, the bridge without the train, under the held samples of a raised-cosine pulse of 0.1 m
/// at the left tower (the right one lagged), horizontal or vertical, with internal steps of
/// `step`.
fn held_pulse_deflections(step: f64, vertical: bool) -> Vec<f64> {
    let mut p = Parameters::mg1();
    p.solver.time_step = step;
    p.train.entry_time = 100.0;
    let mut sim = Simulation::new(p).unwrap();
    let (h, span) = (0.005, sim.parameters().bridge.span);
    let mut deflections = Vec::new();
    for k in 0..500 {
        let t = k as f64 * h;
        let phase = 2.0 * std::f64::consts::PI * (t - 0.5);
        let pulse = LinearInput {
            value: if (0.5..=1.5).contains(&t) { 0.05 * (1.0 - phase.cos()) } else { 0.0 },
            rate: 0.0,
        };
        let inputs = match vertical {
            true => TowerInputs { left_vertical: pulse, ..Default::default() },
            false => TowerInputs { left: pulse, ..Default::default() },
        };
        sim.advance_ground_to(sim.time() + h, inputs).unwrap();
        deflections.extend([sim.deflection_at(0.25 * span), sim.deflection_at(0.5 * span)]);
    }
    deflections
}

#[test]
fn the_response_to_held_inputs_converges_at_second_order_in_the_step() {
    // A held input jumps at each communication point: a step that entered the jump as a ramp
    // from the node's accelerations came half a step late, an error of first order in the step
    // (measured at halving 2.5 ms and then 1.25 ms: horizontal 3.5e-4 / 1.7e-4 m, vertical
    // 3.0e-4 / 1.6e-4 m; now 2.7e-5 / 6.7e-6 and 1.3e-5 / 3.2e-6 m).
    for vertical in [false, true] {
        let runs: Vec<Vec<f64>> = [2.5e-3, 1.25e-3, 0.625e-3]
            .into_iter()
            .map(|step| held_pulse_deflections(step, vertical))
            .collect();
        let largest = |a: &[f64], b: &[f64]| a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        let peak = runs[2].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let (coarse, fine) = (largest(&runs[0], &runs[1]), largest(&runs[1], &runs[2]));
        println!(
            "held pulse (vertical {vertical}): peak deflection {peak:.4e} m, changes at halving the step \
             {coarse:.3e} / {fine:.3e} m"
        );
        assert!(coarse / fine > 3.5, "order {:.2}", (coarse / fine).log2());
        assert!(coarse < 1e-3 * peak, "{coarse:e} against {peak:e}");
    }
}

/// The largest error at L/4 and L/2 against the closed form over 2 s, and the peak deflection
/// (m), of the bridge without the train under a held step of the tower separation of `step`
/// metres at t = 0, with internal steps of `internal` seconds: from then on it is linear and
/// time-invariant, m q'' + c q' + (diag s_n(Delta T) + C b b^T) q = (2 kappa / pi) d b
/// (eq. (36)), and its natural modes respond to the step in closed form.
fn held_separation_step_error(step: f64, internal: f64) -> (f64, f64) {
    let mut p = Parameters::mg1();
    (p.train.entry_time, p.ground.right_from_lag, p.solver.time_step) = (100.0, false, internal);
    let mut sim = Simulation::new(p).unwrap();
    let beam = sim.beam().clone();
    let (n, m, c) = (beam.modes(), beam.mass_per_length, beam.damping);
    let tension = beam.support_tension(step);
    let stiffness = nalgebra::DMatrix::from_fn(n, n, |i, j| {
        let diagonal = if i == j { beam.modal_stiffness(i, tension) } else { 0.0 };
        diagonal + beam.cable_coupling() * beam.cable_vector[i] * beam.cable_vector[j]
    });
    let eigen = nalgebra::SymmetricEigen::new(stiffness / m);
    let force = beam.cable_vector.iter().map(|b| beam.support_forcing() * step * b / m);
    let modal_force = eigen.eigenvectors.transpose() * nalgebra::DVector::from_iterator(n, force);
    let closed_form = |t: f64, x: f64| {
        let natural = nalgebra::DVector::from_fn(n, |k, _| {
            let omega = eigen.eigenvalues[k].sqrt();
            let zeta = c / (2.0 * m * omega);
            let damped = omega * (1.0 - zeta * zeta).sqrt();
            let ringing = (damped * t).cos() + zeta * omega / damped * (damped * t).sin();
            modal_force[k] / (omega * omega) * (1.0 - (-zeta * omega * t).exp() * ringing)
        });
        let q = &eigen.eigenvectors * natural;
        q.iter().zip(&beam.wavenumbers).map(|(q, k)| q * (k * x).sin()).sum::<f64>()
    };
    let (h, span) = (0.005, beam.span);
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for _ in 0..400 {
        sim.advance(h, LinearInput::default(), LinearInput { value: step, rate: 0.0 }).unwrap();
        for x in [0.25 * span, 0.5 * span] {
            let exact = closed_form(sim.time(), x);
            worst = worst.max((sim.deflection_at(x) - exact).abs());
            peak = peak.max(exact.abs());
        }
    }
    (worst, peak)
}

#[test]
fn a_held_step_of_the_tower_separation_gives_the_closed_form_response() {
    // Measured: 3.0e-5 m at 2.5 ms and 7.4e-6 m at 1.25 ms against a peak of 3.6e-2 m; 4.1e-4
    // m at 2.5 ms while the step entered the first internal step as a ramp.
    let (coarse, peak) = held_separation_step_error(0.01, 2.5e-3);
    let (fine, _) = held_separation_step_error(0.01, 1.25e-3);
    println!("held step of the separation: peak deflection {peak:.4e} m, errors {coarse:.3e} / {fine:.3e} m");
    assert!(coarse < 1e-3 * peak && coarse / fine > 3.5, "{coarse:e} {fine:e} against {peak:e}");
}

#[test]
fn the_inputs_rest_is_tracked_through_held_values_rates_and_reverts() {
    // With a lag the left tower's rest counts (the right one follows it); without, the shorter.
    let still = LinearInput { value: 0.02, rate: 0.0 };
    let moving = LinearInput { value: 0.01, rate: 0.5 };
    let mut towers = TowerMotion::new(Some(0.1), 0.0);
    assert_eq!(towers.at_rest_for(0.3), 0.3, "at rest from the start");
    towers.set_inputs(0.5, moving, moving);
    assert_eq!(towers.at_rest_for(0.6), 0.0);
    // The moving piece ends at 0.01 + 0.5 * 0.5 = 0.26 m: a held 0.02 m is a jump, not rest.
    towers.set_inputs(1.0, still, still);
    assert_eq!(towers.at_rest_for(1.2), 0.0, "a jump is motion");
    let before = towers.piece();
    towers.set_inputs(1.5, still, still);
    assert_eq!(towers.at_rest_for(1.75), 0.25, "the value held again rests");
    towers.set_inputs(2.0, still, still);
    assert_eq!(towers.at_rest_for(2.25), 0.75, "and goes on resting");
    towers.set_inputs(2.5, LinearInput { value: 0.03, rate: 0.0 }, still);
    assert_eq!(towers.at_rest_for(2.75), 0.0, "another held value is motion again");
    towers.revert_to(before);
    assert_eq!(towers.at_rest_for(1.25), 0.0, "a revert takes the rest back");
    let mut independent = TowerMotion::new(None, 0.0);
    independent.set_inputs(1.0, LinearInput::default(), moving);
    assert_eq!(independent.at_rest_for(1.5), 0.0, "the right tower moves");
    let stopped = LinearInput { value: 0.01 + 0.5 * 1.0, rate: 0.0 };
    independent.set_inputs(2.0, LinearInput::default(), stopped);
    assert_eq!(independent.at_rest_for(2.5), 0.5, "both rest: the right one since it stopped");
}

#[test]
fn with_the_ground_at_rest_the_predictive_layer_keeps_only_the_margin_between_knots() {
    // The margin against the ground's unknown future fades once the inputs rest: on a crossing
    // with the ground still the band (dh = 0.02 m) is never approached by the free run
    // (0.142-0.167 m). The predictive layer without the still-height tracking
    // (control.rideFrequency = 0: comfort and band alone) rides stiller than the free run
    // (0.182 against 0.238 m/s^2 measured); with the default ride target the masses use the
    // band to ride stiller still (0.025), and hold it.
    let mut free = Parameters::mg1();
    free.train.entry_time = 0.5;
    let mut lqr_target = free.clone();
    lqr_target.control.constraints = true;
    lqr_target.control.ride_frequency = 0.0;
    let mut ride = lqr_target.clone();
    ride.control.ride_frequency = maglev_bridge::parameters::RIDE_FREQUENCY;
    let run = |p: &Parameters| crossing(p, &still, 0.0).unwrap();
    let (free, lqr_target, ride) = (run(&free), run(&lqr_target), run(&ride));
    let (a, b, c) = (&free.state().maxima, &lqr_target.state().maxima, &ride.state().maxima);
    println!(
        "a_v,max free {} predictive {} with the ride target {} (gap {}-{} m)",
        a.max_acceleration, b.max_acceleration, c.max_acceleration, c.min_gap, c.max_gap
    );
    assert!(b.max_acceleration < a.max_acceleration && b.min_gap >= 0.13 && b.max_gap <= 0.17);
    assert_eq!(lqr_target.state().exceedances.iter().sum::<u64>(), 0);
    assert!(c.max_acceleration < 0.5 * b.max_acceleration);
    assert!(c.min_gap >= 0.13 && c.max_gap <= 0.17);
    assert_eq!(ride.state().exceedances.iter().sum::<u64>(), 0);
}

#[test]
fn a_bridge_vibrating_freely_under_resting_ground_is_crossed_within_a_max() {
    // A 0.1 m raised-cosine pulse of 1 s at the towers (right one lagged by L/c) ends a second
    // before the entry: the train meets a bridge in free vibration, which the layer forecasts
    // to a millimetre, and the least peak any motion needs to keep dh = 0.02 m is 0.10 m/s^2
    // (lp_bound.py on the run without rule base). A plan that rides the edge of what a_max
    // admits met the horizon's next swing with 0.88 m/s^2; from the reserve under resting ground
    // it stays within a_max.
    let pulse = |t: f64| {
        if (0.0..1.0).contains(&t) {
            0.05 * (1.0 - (2.0 * std::f64::consts::PI * t).cos())
        } else {
            0.0
        }
    };
    let mut p = Parameters::mg1();
    p.train.entry_time = 2.0;
    p.control.constraints = true;
    let sim = crossing(&p, &pulse, 1.0).unwrap();
    let m = &sim.state().maxima;
    println!("a_v,max {} m/s^2, gap {}-{} m", m.max_acceleration, m.min_gap, m.max_gap);
    assert!(m.max_acceleration <= p.control.max_acceleration, "{}", m.max_acceleration);
    assert!(m.min_gap >= 0.13 && m.max_gap <= 0.17);
    assert_eq!(sim.state().preview_fallbacks, 0);
}
