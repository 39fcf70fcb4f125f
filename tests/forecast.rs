//! The guideway forecast of the predictive layer against the model itself: MG-1 at 218 km/h on
//! a smooth rail with the ground still (so that nothing unknown lies ahead), forecast from the
//! state at several times of the crossing and compared with the guideway the run then meets.
use maglev_bridge::beam::SupportMotion;
use maglev_bridge::ground_motion::TowerInputs;
use maglev_bridge::preview::tower_estimate::GroundModel;
use maglev_bridge::preview::tower_forecast::TowerKnowledge;
use maglev_bridge::preview::{GuidewayForecast, MovingLoad};
use maglev_bridge::{LinearInput, Parameters, Simulation};

/// The masses as the forecast sees them: where each is now and its load on the beam.
fn moving_loads(sim: &Simulation) -> Vec<MovingLoad> {
    let (p, t) = (sim.parameters(), sim.time());
    (0..sim.mass_count())
        .map(|j| {
            let s = &sim.state().masses[j];
            MovingLoad {
                position: p.train.speed * (t - p.train.entry_time) - p.mass_offset(j),
                load: sim.unit().levitation_force(s) + sim.unit().actuator_force(s),
            }
        })
        .collect()
}

/// The guideway's height under mass j, from the mass and its gap: z = y - (h - h0).
fn guideway(sim: &Simulation, j: usize) -> f64 {
    let m = sim.mass(j);
    m.displacement - (m.gap - sim.parameters().vehicle.nominal_gap)
}

#[test]
fn with_the_ground_still_the_forecast_meets_the_guideway_to_a_millimetre_at_the_horizon() {
    let mut p = Parameters::mg1();
    p.train.entry_time = 0.5;
    let (knot, knots) = (0.025, 16);
    let mut sim = Simulation::new(p.clone()).unwrap();
    let k = sim.mass_count();
    let mut forecast = GuidewayForecast::new(sim.beam(), knot, knots, k);
    let still = LinearInput::default();
    let (mut worst_first, mut worst_last, mut largest_change) = (0.0f64, 0.0f64, 0.0f64);
    for start in [1.0, 1.6, 2.2, 2.8, 3.4] {
        sim.advance_to(start, still, still).unwrap();
        let t = sim.time();
        let loads = moving_loads(&sim);
        let state = sim.state();
        let towers = (|_| 0.0, |_| SupportMotion::default());
        forecast.run(sim.beam(), (&state.q, &state.qd), &loads, p.train.speed, towers, |_| (0.0, 0.0));
        let now: Vec<f64> = (0..k).map(|j| guideway(&sim, j)).collect();
        let mut ahead = sim.clone();
        for n in 1..=knots {
            ahead.advance_to(t + n as f64 * knot, still, still).unwrap();
            for (j, z_now) in now.iter().enumerate() {
                let error = (forecast.heights(j)[n - 1] - guideway(&ahead, j)).abs();
                if n == 1 {
                    worst_first = worst_first.max(error);
                }
                if n == knots {
                    worst_last = worst_last.max(error);
                    largest_change = largest_change.max((guideway(&ahead, j) - z_now).abs());
                }
            }
        }
    }
    println!(
        "forecast error: {:.2e} m at {knot} s, {:.2e} m at {} s, where the guideway moved up to {:.2e} m",
        worst_first,
        worst_last,
        knot * knots as f64,
        largest_change
    );
    assert!(largest_change > 5e-3, "the guideway moves ahead: {largest_change}");
    assert!(worst_first < 1e-4 && worst_last < 1e-3, "{worst_first} {worst_last}");
}

#[test]
fn under_a_steady_vertical_rise_of_the_towers_the_forecast_carries_the_line() {
    // Both towers rise at 20 mm/s (the right one with the wave passage's lag): known ahead to
    // the horizon, so the forecast must meet the guideway as under still ground, with the
    // guideway rising 8 mm over the horizon besides the beam's own motion. The layer (rule base
    // on) keeps the estimate of the towers' motion that the forecast reads; the rise starts 3 s
    // before the train enters, the time its estimator takes to learn a ramp that starts at once.
    let mut p = Parameters::mg1();
    p.train.entry_time = 3.0;
    p.control.constraints = true;
    let (knot, knots, rate) = (0.025, 16, 0.02);
    let mut sim = Simulation::new(p.clone()).unwrap();
    let k = sim.mass_count();
    let mut forecast = GuidewayForecast::new(sim.beam(), knot, knots, k);
    let rising = |t: f64| {
        let up = LinearInput { value: rate * t, rate };
        TowerInputs { left_vertical: up, right_vertical: up, ..TowerInputs::default() }
    };
    let advance = |sim: &mut Simulation, end: f64| {
        while sim.time() < end - 1e-12 {
            let t = sim.time();
            sim.advance_ground_to((t + 0.005).min(end), rising(t)).unwrap();
        }
    };
    let (mut worst_last, mut largest_change) = (0.0f64, 0.0f64);
    for start in [3.5, 4.1, 4.7, 5.3] {
        advance(&mut sim, start);
        let t = sim.time();
        let loads = moving_loads(&sim);
        let state = sim.state();
        let model = GroundModel::of(&p.control.preview);
        let estimate = &state.preview.as_ref().expect("the layer's state").ground.vertical;
        let knowledge = TowerKnowledge { inputs: &state.vertical, estimate, model: &model }.from(t);
        let line = |ahead: f64| if ahead > 0.0 { knowledge.motion_ahead(ahead) } else { state.support };
        forecast
            .run(sim.beam(), (&state.q, &state.qd), &loads, p.train.speed, (|_| 0.0, line), |_| (0.0, 0.0));
        let now: Vec<f64> = (0..k).map(|j| guideway(&sim, j)).collect();
        let mut ahead = sim.clone();
        advance(&mut ahead, t + knots as f64 * knot);
        for (j, z_now) in now.iter().enumerate() {
            worst_last = worst_last.max((forecast.heights(j)[knots - 1] - guideway(&ahead, j)).abs());
            largest_change = largest_change.max((guideway(&ahead, j) - z_now).abs());
        }
    }
    println!("forecast error at the horizon {worst_last:.2e} m, where the guideway moved up to {largest_change:.2e} m");
    assert!(largest_change > 8e-3, "the guideway rises ahead: {largest_change}");
    assert!(worst_last < 1e-3, "{worst_last}");
}
