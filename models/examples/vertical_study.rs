//! Vertical ground motion (issue 25) natively: MG-1 crossing the bridge under El Centro 1940
//! Array #9 (NGA-West2 RSN 6), its 180 component horizontally, its UP component vertically, or
//! both, at 150-350 km/h and c = 1000 / 500 m/s, without a rule base and with the predictive
//! constraint layer. Prints a_v,max, the gap range and the largest deck acceleration in the
//! EN 1990 band for each row, and the convergence of the 218 km/h rows (a quarter of the
//! internal step, twice the modes).
//!
//! Usage: `cargo run --release -p maglev_models --example vertical_study -- [entry=3] [comm=0.005]`
//! (linear inputs: each communication step gives the record's chord as value and rate).
use maglev_bridge::ground_motion::TowerInputs;
use maglev_bridge::{LinearInput, Parameters, Simulation};
use maglev_models::records::{read_peer, DisplacementRecord};

/// Which components shake the towers.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Components {
    Horizontal,
    Vertical,
    Both,
}

/// The crossing's figures: a_v,max (m/s^2), the gap range (m), the EN 1990 deck acceleration (m/s^2).
fn crossing(
    p: &Parameters,
    records: (&DisplacementRecord, &DisplacementRecord),
    components: Components,
    comm: f64,
) -> (f64, f64, f64, f64) {
    let (_, window_end) = p.crossing_window();
    let mut sim = Simulation::new(p.clone()).expect("valid parameters");
    let chord = |record: &DisplacementRecord, t: f64| {
        let (a, b) = (record.at(t), record.at(t + comm));
        LinearInput { value: a, rate: (b - a) / comm }
    };
    while sim.time() < window_end + 0.5 - 1e-9 {
        let t = sim.time();
        let mut towers = TowerInputs::default();
        if components != Components::Vertical {
            towers.left = chord(records.0, t);
            towers.right = towers.left;
        }
        if components != Components::Horizontal {
            towers.left_vertical = chord(records.1, t);
            towers.right_vertical = towers.left_vertical;
        }
        if let Err(e) = sim.advance_ground_to(t + comm, towers) {
            println!("failed: {e}");
            break;
        }
    }
    let m = &sim.state().maxima;
    (m.max_acceleration, m.min_gap, m.max_gap, sim.max_deck_acceleration())
}

fn main() {
    let options: std::collections::HashMap<String, f64> = std::env::args()
        .skip(1)
        .map(|arg| {
            let (k, v) = arg.split_once('=').expect("options are key=value");
            (k.to_string(), v.parse().expect("a number"))
        })
        .collect();
    let get = |k: &str, d: f64| options.get(k).copied().unwrap_or(d);
    let data = format!("{}/../data", env!("CARGO_MANIFEST_DIR"));
    let read = |file: &str| {
        read_peer(&std::fs::read_to_string(format!("{data}/{file}")).expect("the record"))
            .expect("a PEER record")
    };
    let horizontal = read("RSN6_IMPVALL.I_I-ELC180.AT2");
    let vertical = read("RSN6_IMPVALL.I_I-ELC-UP.AT2");
    let comm = get("comm", 0.005);
    println!("| c (m/s) | v (km/h) | control | ground | a_v,max (m/s^2) | gap range (m) | deck, EN 1990 band (m/s^2) |");
    println!("|---|---|---|---|---|---|---|");
    for wave_speed in [1000.0, 500.0] {
        for speed in [150.0, 218.0, 250.0, 300.0, 350.0] {
            for (control, constraints) in [("none", false), ("predictive", true)] {
                for components in [Components::Horizontal, Components::Vertical, Components::Both] {
                    let mut p = Parameters::mg1();
                    p.train.speed = speed / 3.6;
                    p.train.entry_time = get("entry", 3.0);
                    p.ground.wave_speed = wave_speed;
                    p.control.constraints = constraints;
                    let (a, low, high, deck) = crossing(&p, (&horizontal, &vertical), components, comm);
                    println!("| {wave_speed} | {speed} | {control} | {components:?} | {a:.4} | {low:.4}-{high:.4} | {deck:.3} |");
                    if speed == 218.0 && wave_speed == 1000.0 {
                        let dt = Simulation::new(p.clone()).unwrap().internal_step();
                        let mut fine = p.clone();
                        fine.solver.time_step = 0.25 * dt;
                        let mut modes = p.clone();
                        modes.bridge.modes *= 2;
                        let (a4, l4, h4, d4) = crossing(&fine, (&horizontal, &vertical), components, comm);
                        let (a2, l2, h2, d2) = crossing(&modes, (&horizontal, &vertical), components, comm);
                        println!("|  | (dt/4) | | | {a4:.4} | {l4:.4}-{h4:.4} | {d4:.3} |");
                        println!("|  | (2x modes) | | | {a2:.4} | {l2:.4}-{h2:.4} | {d2:.3} |");
                    }
                }
            }
        }
    }
}
