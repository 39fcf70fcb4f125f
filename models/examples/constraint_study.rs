//! Section 6.5 scenarios natively: MG-1 crossing the bridge under the TAP017 EW record (entry
//! 42.5 s, as the demo), the El Centro 1940 N-S record (entry 3 s) or a 0.1 m raised-cosine tower
//! pulse, with or without the rule base.
//!
//! Usage: `cargo run --release -p maglev_models --example constraint_study -- [options]`
//! with `preset=mg1|mg2|tr06 speed=218 c=1000 band=0.02 amax=0.5 rules=1 ground=tap017|elcentro|pulse|still
//! cars=N entry=42.5 dt=0.005 comm=0.005 held=0 preview=0 jerk=40 ride=0.8 shift=0 guideway=FILE`
//! (`entry`: the first mass's entry, s, 2 for the pulse; `shift`: the pulse's start after the
//! entry, s; `jerk` and `ride` default to the model's). Prints a_v,max,
//! the gap range, the peak jerk (largest |a(t + dt) - a(t)| / dt of any mass on the grid in the
//! crossing window) and the exceedances;
//! `guideway=FILE` writes the guideway height under each mass, z_k = y_k - (h_k - h0), at every
//! grid node of the crossing window (the input of `maglev_tools.lp_bound`), from
//! `guideway_lead=S` seconds before it (a bound with a lead needs the samples before the entry). `noise=S` adds white
//! noise of standard deviation S (m) to every sample of the tower input (seed `seed=N`; with
//! linear inputs the rate is the chord to the next noisy sample, as an importer that sends
//! derivatives of a sampled signal gives it). Each value of the predictive layer's tuning is set
//! by its field's name (`PreviewTuning`, the defaults shown): `knots=16 forecast_drift=0.15
//! min_margin=0.04 max_margin=0.4 jerk_weight=0.01 excess_acceleration_weight=100
//! excess_jerk_weight=100 jerk_leakage=0.25 band_weight=1e6 rate_weight=32
//! rest_fade=0.1 moving_velocity=0.05
//! backstop_authority=5 ground_frequency=3 ground_damping=0.6 ground_intensity=0.2
//! intensity_memory=1 intensity_rate=0.02 intensity_floor=0.01 surprise_memory=0.025
//! surprise_threshold=4 sample_period=0.005 input_noise=1e-4`.
use maglev_bridge::splitmix64::SplitMix64;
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
    let mut p = match get("preset", "mg1").as_str() {
        "mg1" => Parameters::mg1(),
        "mg2" => Parameters::mg2(),
        "tr06" => Parameters::tr06(),
        other => panic!("preset={other}: mg1, mg2 or tr06"),
    };
    p.train.speed = num("speed", "218") / 3.6;
    p.ground.wave_speed = num("c", "1000");
    p.control.gap_band = num("band", &p.control.gap_band.to_string());
    p.control.max_acceleration = num("amax", &p.control.max_acceleration.to_string());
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
    p.train.cars = num("cars", &p.train.cars.to_string()) as usize;
    set_tuning(&mut p.control.preview, &options);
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
    // The guideway file begins this long before the crossing window: a bound with a lead needs
    // the samples before the first mass's entry.
    let record_from = window_start - num("guideway_lead", "0");
    let mut sim = Simulation::new(p.clone()).expect("valid parameters");
    let k = sim.mass_count();
    let mut previous = vec![0.0; k];
    let mut jerk = 0.0f64;
    let mut jerk_at = (0.0, 0);
    // The largest |a| of any mass on the communication grid in the crossing window: when, which
    // mass, where, under which rule.
    let mut peak = (0.0f64, 0.0, 0, 0.0, maglev_bridge::Rule::Free);
    let mut rows: Vec<(f64, Vec<f64>)> = Vec::new();
    let mut noise = SampleNoise::new(num("noise", "0"), num("seed", "1") as u64);
    let started = std::time::Instant::now();
    while sim.time() < window_end + 1.0 - 1e-9 {
        let t = sim.time();
        let (now_noise, next_noise) = noise.advance();
        let (a, b) = (signal(t) + now_noise, signal(t + comm) + next_noise);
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
            if inside && m.acceleration.abs() > peak.0 {
                peak = (m.acceleration.abs(), now, i, m.position, m.rule);
            }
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
        if now >= record_from && now <= window_end {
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
        "peak jerk at t = {:.3} s, mass {}; preview {} s, jerk bound {} m/s^3, plans leaving the band {} mass-steps",
        jerk_at.0,
        jerk_at.1 + 1,
        p.control.preview_horizon,
        p.control.max_jerk,
        s.preview_fallbacks
    );
    println!(
        "largest |a| on the grid {:.3} m/s^2 at t = {:.4} s, mass {} at x = {:.3} m (span {} m), rule {:?}",
        peak.0,
        peak.1,
        peak.2 + 1,
        peak.3,
        p.bridge.span,
        peak.4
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

/// Sets each value of the layer's tuning given by its field's name.
fn set_tuning(
    tuning: &mut maglev_bridge::parameters::PreviewTuning,
    options: &std::collections::HashMap<String, String>,
) {
    let value = |name: &str| options.get(name).map(|v| v.parse::<f64>().expect("a number"));
    if let Some(knots) = value("knots") {
        tuning.knots = knots as usize;
    }
    let fields: [(&str, &mut f64); 22] = [
        ("forecast_drift", &mut tuning.forecast_drift),
        ("min_margin", &mut tuning.min_margin),
        ("max_margin", &mut tuning.max_margin),
        ("jerk_weight", &mut tuning.jerk_weight),
        ("excess_acceleration_weight", &mut tuning.excess_acceleration_weight),
        ("excess_jerk_weight", &mut tuning.excess_jerk_weight),
        ("jerk_leakage", &mut tuning.jerk_leakage),
        ("band_weight", &mut tuning.band_weight),
        ("rate_weight", &mut tuning.rate_weight),
        ("rest_fade", &mut tuning.rest_fade),
        ("moving_velocity", &mut tuning.moving_velocity),
        ("backstop_authority", &mut tuning.backstop_authority),
        ("ground_frequency", &mut tuning.ground_frequency),
        ("ground_damping", &mut tuning.ground_damping),
        ("ground_intensity", &mut tuning.ground_intensity),
        ("intensity_memory", &mut tuning.intensity_memory),
        ("intensity_rate", &mut tuning.intensity_rate),
        ("intensity_floor", &mut tuning.intensity_floor),
        ("surprise_memory", &mut tuning.surprise_memory),
        ("surprise_threshold", &mut tuning.surprise_threshold),
        ("sample_period", &mut tuning.sample_period),
        ("input_noise", &mut tuning.input_noise),
    ];
    for (name, field) in fields {
        if let Some(v) = value(name) {
            *field = v;
        }
    }
}

/// White noise on the input samples: the noise of this sample and of the next one (m), from a
/// seeded generator (splitmix64 and the Box-Muller transform), so that a run is reproducible.
struct SampleNoise {
    deviation: f64,
    random: SplitMix64,
    next: f64,
}

impl SampleNoise {
    fn new(deviation: f64, seed: u64) -> Self {
        let mut noise = SampleNoise { deviation, random: SplitMix64::new(seed), next: 0.0 };
        noise.next = noise.draw();
        noise
    }

    fn draw(&mut self) -> f64 {
        if self.deviation == 0.0 {
            return 0.0;
        }
        self.deviation * self.random.next_normal()
    }

    /// The noise of the sample now and of the next one.
    fn advance(&mut self) -> (f64, f64) {
        let now = self.next;
        self.next = self.draw();
        (now, self.next)
    }
}
