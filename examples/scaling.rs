//! Prints the cost of one internal step for N modes x K masses (all masses on the bridge),
//! the median of several runs, and the fitted exponents of the cost in N and in K.
//!
//! `cargo run --release --example scaling`
use maglev_bridge::{LinearInput, Parameters, Simulation};
use std::time::Instant;

/// Microseconds per internal step with `masses` packed on 90 % of the span, median of `runs`.
fn cost(modes: usize, masses: usize, runs: usize) -> f64 {
    let mut p = Parameters::mg1();
    p.bridge.modes = modes;
    p.train.cars = masses / 2;
    let spacing = 0.9 * p.bridge.span / masses as f64;
    p.train.intra_car_spacing = spacing;
    p.train.inter_car_spacing = spacing;
    p.train.speed = 5.0;
    p.vehicle.mass *= 8.0 / masses as f64;
    p.train.entry_time = -p.mass_offset(masses - 1) / p.train.speed - 1e-3;
    let start = Simulation::new(p).unwrap();
    let still = LinearInput::default();
    let steps = (2_000_000 / (modes * masses)).clamp(50, 1000);
    let mut samples: Vec<f64> = (0..runs)
        .map(|_| {
            let mut sim = start.clone();
            let t0 = Instant::now();
            for _ in 0..steps {
                sim.advance(0.005, still, still).unwrap();
            }
            t0.elapsed().as_secs_f64() * 1e6 / steps as f64
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    samples[runs / 2]
}

/// Least-squares slope of log(cost) against log(x).
fn exponent(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (lx, ly): (Vec<f64>, Vec<f64>) = points.iter().map(|(x, y)| (x.ln(), y.ln())).unzip();
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let sxy: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = lx.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

fn main() {
    let (modes, masses) = ([16, 64, 256], [8, 32, 128]);
    let mut table = [[0.0; 3]; 3];
    println!("microseconds per internal step (median of 5), all masses on the bridge");
    println!("{:>8} | {:>10} {:>10} {:>10}", "N \\ K", masses[0], masses[1], masses[2]);
    for (i, &n) in modes.iter().enumerate() {
        for (j, &k) in masses.iter().enumerate() {
            table[i][j] = cost(n, k, 5);
        }
        println!("{n:>8} | {:>10.2} {:>10.2} {:>10.2}", table[i][0], table[i][1], table[i][2]);
    }
    for (j, &k) in masses.iter().enumerate() {
        let points: Vec<(f64, f64)> =
            modes.iter().enumerate().map(|(i, &n)| (n as f64, table[i][j])).collect();
        println!("exponent in N at K = {k}: {:.2}", exponent(&points));
    }
    for (i, &n) in modes.iter().enumerate() {
        let points: Vec<(f64, f64)> =
            masses.iter().enumerate().map(|(j, &k)| (k as f64, table[i][j])).collect();
        println!("exponent in K at N = {n}: {:.2}", exponent(&points));
    }
    let paper = {
        let p = Parameters::mg1();
        let start = Simulation::new(p).unwrap();
        let still = LinearInput::default();
        let mut samples: Vec<f64> = (0..9)
            .map(|_| {
                let mut sim = start.clone();
                let t0 = Instant::now();
                for _ in 0..264 {
                    sim.advance(0.005, still, still).unwrap();
                }
                t0.elapsed().as_secs_f64() * 1e6 / 264.0
            })
            .collect();
        samples.sort_by(f64::total_cmp);
        samples[4]
    };
    println!("paper case (16 modes, 8 masses, 218 km/h, first 1.32 s): {paper:.2} us per internal step");
    assert!(table[2][2] > table[0][0]);
}
