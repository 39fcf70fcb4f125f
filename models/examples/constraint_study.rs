//! Section 6.5 scenarios natively: MG-1 crossing the bridge under the TAP017 EW record (entry
//! 42.5 s, as the demo), the El Centro 1940 N-S record (entry 3 s) or a 0.1 m raised-cosine tower
//! pulse, with or without the rule base.
//!
//! Usage: `cargo run --release -p maglev_models --example constraint_study -- [options]`
//! with `speed=218 c=1000 band=0.02 amax=0.5 rules=1 ground=tap017|elcentro|pulse|still
//! entry=42.5 dt=0.005 comm=0.005 held=0 preview=0 jerk=40 ride=0.8 shift=0 guideway=FILE`
//! (`entry`: the first mass's entry, s, 2 for the pulse; `shift`: the pulse's start after the
//! entry, s; `jerk` and `ride` default to the model's). Prints a_v,max,
//! the gap range, the peak jerk (largest |a(t + dt) - a(t)| / dt of any mass on the grid in the
//! crossing window) and the exceedances;
//! `guideway=FILE` writes the guideway height under each mass, z_k = y_k - (h_k - h0), at every
//! grid node of the crossing window (the input of `maglev_tools.lp_bound`).
use maglev_bridge::{LinearInput, Parameters, Simulation};
use maglev_models::records::read_peer;
use std::io::Write;

fn main() {
    let mut options = std::collections::HashMap::new();
    for arg in std::env::args().skip(1) {
        let (k, v) = arg.split_once('=').expect("options are key=value");
        options.insert(k.to_string(), v.to_string());
    }
    let get = |k: &str, d: &str| options.get(k).cloned().unwrap_or_else(|| d.to_string());
    let num = |k: &str, d: &str| get(k, d).parse::<f64>().expect("a number");
    let mut p = Parameters::mg1();
    p.train.speed = num("speed", "218") / 3.6;
    p.ground.wave_speed = num("c", "1000");
    p.control.gap_band = num("band", "0.02");
    p.control.max_acceleration = num("amax", "0.5");
    p.control.constraints = num("rules", "1") != 0.0;
    p.solver.time_step = num("dt", "0.005");
    p.control.preview_horizon = num("preview", "0");
    if let Some(jerk) = options.get("jerk") {
        p.control.max_jerk = jerk.parse().expect("a number");
    }
    if let Some(ride) = options.get("ride") {
        p.control.ride_frequency = ride.parse().expect("a number");
    }
    p.bridge.modes = num("modes", "16") as usize;
    let ground = get("ground", "tap017");
    let held = num("held", "0") != 0.0;
    let file = match ground.as_str() {
        "tap017" => Some("TAP017-E.AT2"),
        "elcentro" => Some("IELC180.AT2"),
        _ => None,
    };
    let entry = num(
        "entry",
        if ground == "tap017" {
            "42.5"
        } else if ground == "elcentro" {
            "3"
        } else {
            "2"
        },
    );
    p.train.entry_time = entry;
    let record = file.map(|file| {
        let path = format!("{}/../data/{file}", env!("CARGO_MANIFEST_DIR"));
        read_peer(&std::fs::read_to_string(path).expect("the record")).expect("a PEER record")
    });
    let begin = entry + num("shift", "0");
    let signal = |t: f64| -> f64 {
        match (&record, ground.as_str()) {
            (Some(r), _) => r.at(t),
            (None, "pulse") if (begin..begin + 1.0).contains(&t) => {
                0.05 * (1.0 - (2.0 * std::f64::consts::PI * (t - begin)).cos())
            }
            _ => 0.0,
        }
    };
    let (window_start, window_end) = p.crossing_window();
    let comm = num("comm", "0.005");
    let mut sim = Simulation::new(p.clone()).expect("valid parameters");
    let k = sim.mass_count();
    let mut previous = vec![0.0; k];
    let mut jerk = 0.0f64;
    let mut jerk_at = (0.0, 0);
    let mut rows: Vec<(f64, Vec<f64>)> = Vec::new();
    let started = std::time::Instant::now();
    while sim.time() < window_end + 1.0 - 1e-9 {
        let t = sim.time();
        let (a, b) = (signal(t), signal(t + comm));
        let input = LinearInput { value: a, rate: if held { 0.0 } else { (b - a) / comm } };
        if let Err(e) = sim.advance(comm, input, input) {
            println!("failed: {e}");
            break;
        }
        let now = sim.time();
        if let Some(k) = options.get("trace").map(|v| v.parse::<usize>().unwrap()) {
            let st = &sim.state().masses[k];
            if now > num("from", "0") && now < num("to", "1e9") {
                println!(
                    "{now:.3} rule {:?} a {:.4} gap {:.5} rate {:.4} Fc {:.0}",
                    st.rule, st.acceleration, st.gap, st.gap_rate, st.constraint_force
                );
            }
        }
        let inside = now >= window_start && now <= window_end;
        let mut z = Vec::with_capacity(k);
        for (i, last) in previous.iter_mut().enumerate() {
            let m = sim.mass(i);
            if inside && now > window_start + comm {
                let j = (m.acceleration - *last).abs() / comm;
                if j > jerk {
                    jerk = j;
                    jerk_at = (now, i);
                }
            }
            *last = m.acceleration;
            z.push(m.displacement - (m.gap - p.vehicle.nominal_gap));
        }
        if inside {
            rows.push((now, z));
        }
    }
    let elapsed = started.elapsed();
    let s = sim.state();
    let m = &s.maxima;
    let exceedances: u64 = s.exceedances.iter().sum();
    let force = m.max_constraint_force;
    println!(
        "ground={ground} v={:.0} km/h c={} band={} amax={} rules={} dt={}: a_v,max {:.3} m/s^2, gap {:.4}-{:.4} m, \
         jerk {:.1} m/s^3, exceedances {exceedances} steps ({:.3} s), max |F_c| {:.0} N ({:.3} p0), {:.1} ms",
        p.train.speed * 3.6,
        p.ground.wave_speed,
        p.control.gap_band,
        p.control.max_acceleration,
        p.control.constraints,
        p.solver.time_step,
        m.max_acceleration,
        m.min_gap,
        m.max_gap,
        jerk,
        m.exceedance_time,
        force,
        force / p.static_weight(),
        elapsed.as_secs_f64() * 1e3
    );
    println!(
        "peak jerk at t = {:.3} s, mass {}; preview {} s, jerk bound {} m/s^3, plan fallbacks {} mass-steps",
        jerk_at.0,
        jerk_at.1 + 1,
        p.control.preview_horizon,
        p.control.max_jerk,
        s.preview_fallbacks
    );
    if let Some(path) = options.get("guideway") {
        let mut f = std::fs::File::create(path).expect("the guideway file");
        let positions: Vec<String> = (0..k).map(|i| format!("z{}", i + 1)).collect();
        writeln!(f, "time,{}", positions.join(",")).unwrap();
        for (t, z) in rows {
            let values: Vec<String> = z.iter().map(|v| format!("{v:.9e}")).collect();
            writeln!(f, "{t:.6},{}", values.join(",")).unwrap();
        }
    }
}
