//! Cost of one internal step of the paper case (16 modes, 8 masses, iterations included).
use criterion::{criterion_group, criterion_main, Criterion};
use maglev_bridge::{LinearInput, Parameters, Simulation};

fn internal_step(c: &mut Criterion) {
    let mut p = Parameters::mg1();
    p.train.entry_time = 0.2;
    let still = LinearInput::default();
    let start = Simulation::new(p.clone()).unwrap();
    let mut sim = start.clone();
    // Time steps while the train is on the bridge; restart the crossing when it has left.
    c.bench_function("internal step, 16 modes x 8 masses", |b| {
        b.iter(|| {
            if sim.time() > 2.5 {
                sim = start.clone();
            }
            sim.advance(p.solver.time_step, still, still).unwrap()
        })
    });
}

criterion_group!(benches, internal_step);
criterion_main!(benches);
