//! The packed benchmark case (256 modes, 128 masses on the bridge) for profilers; argument: steps (100).
use maglev_bridge::{LinearInput, Parameters, Simulation};

fn main() {
    let mut p = Parameters::mg1();
    p.bridge.modes = 256;
    p.train.cars = 64;
    let spacing = 0.9 * p.bridge.span / 128.0;
    p.train.intra_car_spacing = spacing;
    p.train.inter_car_spacing = spacing;
    p.train.speed = 5.0;
    p.vehicle.mass *= 8.0 / 128.0;
    p.train.entry_time = -p.mass_offset(127) / p.train.speed - 1e-3;
    let mut sim = Simulation::new(p).unwrap();
    let still = LinearInput::default();
    let mut iterations = 0;
    let steps: usize = std::env::args().nth(1).map_or(100, |s| s.parse().unwrap());
    let t0 = std::time::Instant::now();
    for _ in 0..steps {
        iterations += sim.advance(0.005, still, still).unwrap().iterations;
    }
    println!(
        "{steps} steps, {iterations} iterations, {:.1} us per step",
        t0.elapsed().as_secs_f64() * 1e6 / steps as f64
    );
    assert!(sim.mass(127).on_bridge);
}
