//! State: clone, serialise and restore so that a run continues bit-identically; exact landing
//! on any communication point; failures leave the last good state.
mod common;

use common::{burst, linear, run_until, still};
use maglev_bridge::simulation::DynamicState;
use maglev_bridge::{LinearInput, Parameters, Simulation, Snapshot, SolverError};

/// MG-1 on the paper's fixed internal step of 5 ms: these tests count its grid nodes.
fn paper_grid() -> Parameters {
    let mut p = Parameters::mg1();
    p.solver.time_step = 0.005;
    p
}

fn busy() -> Parameters {
    let mut p = paper_grid();
    p.track.irregularity = true;
    p.control.constraints = true;
    p.train.entry_time = 0.5;
    p
}

fn fingerprint(s: &Simulation) -> Vec<u64> {
    let mut bits = vec![s.time().to_bits()];
    for k in 0..s.mass_count() {
        let m = s.mass(k);
        bits.extend(
            [m.gap, m.acceleration, m.levitation_force, m.actuator_force, m.voltage, m.current]
                .map(f64::to_bits),
        );
    }
    bits.extend(s.station_accelerations().map(f64::to_bits));
    bits.extend(s.state().maxima.max_beam_acceleration.map(f64::to_bits));
    bits.push(s.cable_tension_increment().to_bits());
    bits
}

#[test]
fn restored_runs_continue_bit_identically() {
    let p = busy();
    let mut original = Simulation::new(p.clone()).unwrap();
    run_until(&mut original, 1.7, 0.01, &burst, &still, |_| {}).unwrap();
    let text = serde_json::to_string(&original.snapshot()).unwrap();
    let mut restored = Simulation::restore(serde_json::from_str::<Snapshot>(&text).unwrap()).unwrap();
    let mut cloned = original.clone();
    assert_eq!(fingerprint(&restored), fingerprint(&original));
    for sim in [&mut original, &mut restored, &mut cloned] {
        run_until(sim, 3.5, 0.01, &burst, &still, |_| {}).unwrap();
    }
    assert_eq!(fingerprint(&restored), fingerprint(&original));
    assert_eq!(fingerprint(&cloned), fingerprint(&original));
    assert_eq!(restored.snapshot(), original.snapshot());
}

#[test]
fn a_snapshot_of_other_parameters_is_refused() {
    let sim = Simulation::new(paper_grid()).unwrap();
    let mut snapshot = sim.snapshot();
    snapshot.parameters.bridge.modes = 8;
    assert!(Simulation::restore(snapshot).is_err());
}

#[test]
fn any_communication_step_lands_exactly() {
    let p = busy();
    let mut sim = Simulation::new(p).unwrap();
    let mut t = 0.0;
    // The internal steps are the grid's, t = k 0.005 s, plus one past an end between nodes.
    let node = |t: f64| (t / 0.005 + 1e-9).floor();
    for h in [0.012, 0.0001, 0.005, 0.0173, 0.1, 0.005 * 3.0] {
        let report = sim.advance(h, linear(&burst, t, h), LinearInput::default()).unwrap();
        let between_nodes = (t + h) / 0.005 - node(t + h) > 1e-9;
        let steps = (node(t + h) - node(t)) as usize + usize::from(between_nodes);
        t += h;
        assert_eq!(sim.time(), t);
        assert_eq!(report.steps, steps, "h = {h}");
    }
    // Splitting an interval on the internal grid changes nothing.
    let mut whole = Simulation::new(busy()).unwrap();
    let mut split = Simulation::new(busy()).unwrap();
    whole.advance(0.02, LinearInput::default(), LinearInput::default()).unwrap();
    for _ in 0..4 {
        split.advance(0.005, LinearInput::default(), LinearInput::default()).unwrap();
    }
    assert_eq!(fingerprint(&whole)[1..], fingerprint(&split)[1..]);
}

#[test]
fn bad_calls_and_failed_steps_keep_the_last_good_state() {
    let mut sim = Simulation::new(paper_grid()).unwrap();
    sim.advance(0.5, LinearInput::default(), LinearInput::default()).unwrap();
    let before = sim.snapshot();
    let nan = LinearInput { value: f64::NAN, rate: 0.0 };
    assert!(matches!(sim.advance(0.01, nan, LinearInput::default()), Err(SolverError::InvalidInput(_))));
    assert!(matches!(
        sim.advance(-0.01, LinearInput::default(), LinearInput::default()),
        Err(SolverError::InvalidInput(_))
    ));
    assert!(matches!(
        sim.advance(0.0, LinearInput::default(), LinearInput::default()),
        Err(SolverError::InvalidInput(_))
    ));
    assert_eq!(sim.snapshot(), before);
    // A violent tower separation slams the deck into the magnets: the gap closes.
    let jolt = LinearInput { value: 0.0, rate: 40.0 };
    let error = sim.advance(1.0, jolt, LinearInput::default()).unwrap_err();
    println!("{error}");
    let reached = match error {
        SolverError::GapClosed { time, .. } | SolverError::NotConverged { time, .. } => time,
        other => panic!("unexpected {other:?}"),
    };
    // The state is the last accepted step, one internal step before the failure; all finite.
    assert!((sim.time() - (reached - 0.005)).abs() < 1e-9);
    for k in 0..sim.mass_count() {
        let m = sim.mass(k);
        assert!(m.gap > 0.0 && m.acceleration.is_finite() && m.voltage.is_finite());
    }
}

#[test]
fn an_overflowing_ground_input_fails_the_step_and_keeps_the_state() {
    // Found by fuzzing: a ground rate of f64::MAX m/s overflows the support forcing to inf
    // before the train is on the bridge, where the unbalanced forces alone stay zero.
    let mut parameters = paper_grid();
    parameters.train.entry_time = 10.0;
    let mut sim = Simulation::new(parameters).unwrap();
    sim.advance(0.1, LinearInput::default(), LinearInput::default()).unwrap();
    let before = sim.snapshot().state;
    let huge = LinearInput { value: 0.0, rate: f64::MAX };
    let error = sim.advance(0.05, huge, LinearInput::default()).unwrap_err();
    assert!(matches!(error, SolverError::NonFinite { time } if (time - 0.105).abs() < 1e-12), "{error}");
    let after = sim.snapshot().state;
    assert!(after.time == before.time && after.q == before.q && after.qd == before.qd);
    assert!(after.masses == before.masses && after.maxima == before.maxima);
    // Given a sane input again, it continues from there.
    sim.advance(0.05, LinearInput::default(), LinearInput::default()).unwrap();
    assert!(sim.deflection_at(40.0).is_finite() && sim.acceleration_at(40.0).is_finite());
}

#[test]
fn a_snapshot_with_a_non_finite_number_is_refused() {
    let mut sim = Simulation::new(paper_grid()).unwrap();
    sim.advance(0.5, LinearInput::default(), LinearInput::default()).unwrap();
    let good = sim.snapshot();
    let spoilers: [fn(&mut DynamicState); 4] = [
        |s| s.q[3] = f64::NAN,
        |s| s.masses[2].error_integral = f64::INFINITY,
        |s| s.maxima.max_beam_acceleration[7] = f64::INFINITY,
        |s| s.ground.left.rate = f64::NEG_INFINITY,
    ];
    for spoil in spoilers {
        let mut bad = good.clone();
        spoil(&mut bad.state);
        let Err(error) = Simulation::restore(bad) else { panic!("a spoilt snapshot was accepted") };
        assert_eq!(error.name, "state");
    }
    assert!(Simulation::restore(good).is_ok());
}

#[test]
fn before_the_crossing_the_gap_extremes_are_the_nominal_gap() {
    let p = Parameters::mg1();
    let mut sim = Simulation::new(p.clone()).unwrap();
    let still = LinearInput::default();
    let m = &sim.state().maxima;
    assert_eq!((m.min_gap, m.max_gap), (p.vehicle.nominal_gap, p.vehicle.nominal_gap));
    // The first sample of the window replaces them.
    sim.advance_to(p.crossing_window().0 + 0.1, still, still).unwrap();
    let m = &sim.state().maxima;
    assert!(m.started && m.min_gap < m.max_gap, "{} {}", m.min_gap, m.max_gap);
}
