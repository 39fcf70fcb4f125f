//! Section 6.5 on the demo scenario (MG-1, 218 km/h, TAP017 EW from data/, entry 42.5 s,
//! c = 1000 m/s, inputs linear over each 5 ms step, 16 modes, the default internal step): with
//! a band that the comfort clamp alone keeps, the reactive rule base is exactly rule 3 and the
//! predictive layer stays within a_max; with the paper's band both hold the gap and return to
//! rule 1, the predictive layer with less than half the reactive peak acceleration and
//! converged in the step; a predictive run restored from a snapshot in the middle of an episode
//! continues bit for bit.
use maglev_bridge::{LinearInput, Parameters, Rule, Simulation};
use maglev_models::records::{read_peer, DisplacementRecord};

fn record() -> DisplacementRecord {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/TAP017-E.AT2");
    read_peer(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn demo(band: f64, preview_horizon: f64) -> Parameters {
    let mut p = Parameters::mg1();
    p.train.entry_time = 42.5;
    p.control.constraints = true;
    p.control.gap_band = band;
    p.control.preview_horizon = preview_horizon;
    p
}

/// The default preview horizon (the predictive layer).
const PREDICTIVE: f64 = maglev_bridge::parameters::PREVIEW_HORIZON;

/// Runs to a second after the crossing; returns the simulation and every mass's (a, gap) history.
fn run(p: &Parameters, r: &DisplacementRecord) -> (Simulation, Vec<(f64, f64)>) {
    run_from(Simulation::new(p.clone()).unwrap(), r)
}

/// Continues `sim` to a second after the crossing, as `run`.
fn run_from(mut sim: Simulation, r: &DisplacementRecord) -> (Simulation, Vec<(f64, f64)>) {
    let p = sim.parameters().clone();
    // The demo's communication step (the internal step is the automatic one).
    let dt = 0.005;
    let mut out = Vec::new();
    while sim.time() < p.crossing_window().1 + 1.0 {
        let t = sim.time();
        let input = LinearInput { value: r.at(t), rate: (r.at(t + dt) - r.at(t)) / dt };
        sim.advance(dt, input, input).unwrap();
        out.extend((0..sim.mass_count()).map(|k| (sim.mass(k).acceleration, sim.mass(k).gap)));
    }
    (sim, out)
}

#[test]
fn a_band_of_four_centimetres_is_held_by_the_comfort_clamp_alone_and_the_rule_base_adds_nothing() {
    let r = record();
    let p = demo(0.04, 0.0);
    let (sim, history) = run(&p, &r);
    let m = &sim.state().maxima;
    println!(
        "dh = 0.04 m: a_v,max {:.4} m/s^2, gap {:.4}-{:.4} m, F_c up to {:.0} N, {} exceedances",
        m.max_acceleration,
        m.min_gap,
        m.max_gap,
        m.max_constraint_force,
        sim.state().exceedances.iter().sum::<u64>()
    );
    assert!(m.max_acceleration <= 0.5 * (1.0 + 1e-12));
    assert!(m.min_gap >= 0.11 && m.max_gap <= 0.19);
    assert_eq!(sim.state().exceedances.iter().sum::<u64>(), 0);
    assert_eq!(m.exceedance_time, 0.0);
    // Exactly rule 3's run: the same as with a band no stop ever needs.
    let (_, alone) = run(&demo(0.149, 0.0), &r);
    assert!(history == alone);
    // The predictive layer is not exactly rule 3 here: its band is shrunk ahead by the
    // forecast's expected error (to 0.02 m at the horizon), so it also acts on violations that
    // do not come; but it holds the band within a_max.
    let (layer, _) = run(&demo(0.04, PREDICTIVE), &r);
    let m = &layer.state().maxima;
    println!(
        "dh = 0.04 m, predictive: a_v,max {:.4} m/s^2, gap {:.4}-{:.4} m",
        m.max_acceleration, m.min_gap, m.max_gap
    );
    assert!(m.min_gap >= 0.11 && m.max_gap <= 0.19);
    assert!(m.max_acceleration <= 0.5 * (1.0 + 1e-12));
    assert_eq!(m.exceedance_time, 0.0);
    assert_eq!(layer.state().preview_fallbacks, 0);
}

#[test]
fn the_paper_band_is_held_and_every_mass_returns_to_rule_1() {
    let r = record();
    let mut peaks = Vec::new();
    for horizon in [0.0, PREDICTIVE] {
        let (sim, _) = run(&demo(0.02, horizon), &r);
        let m = &sim.state().maxima;
        println!(
            "dh = 0.02 m, preview {horizon} s: a_v,max {:.4} m/s^2, gap {:.4}-{:.4} m, F_c up to {:.0} N, \
             {:.3} mass-s beyond a_max, {} mass-steps of plans leaving the band",
            m.max_acceleration,
            m.min_gap,
            m.max_gap,
            m.max_constraint_force,
            m.exceedance_time,
            sim.state().preview_fallbacks
        );
        assert!(m.min_gap >= 0.13 - 1e-6 && m.max_gap <= 0.17 + 1e-6);
        assert!(m.max_constraint_force > 0.0 && m.exceedance_time > 0.0);
        assert_eq!(sim.state().preview_fallbacks, 0);
        for k in 0..sim.mass_count() {
            assert_eq!(sim.mass(k).rule, Rule::Free, "mass {k}");
            assert_eq!(sim.mass(k).constraint_force, 0.0);
        }
        peaks.push(m.max_acceleration);
    }
    assert!(peaks[1] < 0.5 * peaks[0], "predictive {} against reactive {}", peaks[1], peaks[0]);
}

#[test]
fn the_predictive_layer_holds_its_jerk_bound() {
    // The largest |a(t + 5 ms) - a(t)| / 5 ms of any mass in the crossing window (the issue
    // asks for 50 m/s^3; the reactive rule base gives 493), with the default bound and with one
    // tight enough to bind (then reached). Where a new forecast moves the plan's moves out of
    // the bound's reach, the margins of the band yield for the step and the bound holds.
    let r = record();
    for max_jerk in [maglev_bridge::Parameters::mg1().control.max_jerk, 15.0] {
        let mut p = demo(0.02, PREDICTIVE);
        p.control.max_jerk = max_jerk;
        let (sim, history) = run(&p, &r);
        let k = sim.mass_count();
        let (t0, t1) = p.crossing_window();
        let steps = history.len() / k;
        let mut jerk = 0.0f64;
        for n in 1..steps {
            let t = (n + 1) as f64 * 0.005;
            if t > t0 + 0.005 && t <= t1 {
                for j in 0..k {
                    jerk = jerk.max((history[n * k + j].0 - history[(n - 1) * k + j].0).abs() / 0.005);
                }
            }
        }
        let m = &sim.state().maxima;
        println!(
            "predictive, dh = 0.02 m, control.maxJerk {max_jerk}: peak jerk {jerk:.1} m/s^3, a_v,max {:.4} m/s^2",
            m.max_acceleration
        );
        assert!(jerk <= max_jerk * (1.0 + 1e-6), "{jerk}");
        assert!(m.min_gap >= 0.13 - 1e-6 && m.max_gap <= 0.17 + 1e-6);
        if max_jerk < 20.0 {
            assert!(jerk >= 0.9 * max_jerk, "the tight bound binds: {jerk}");
        }
    }
}

#[test]
fn a_predictive_run_restored_in_the_middle_of_an_episode_continues_bit_for_bit() {
    let r = record();
    let p = demo(0.02, PREDICTIVE);
    let (whole, history) = run(&p, &r);
    let mut sim = Simulation::new(p.clone()).unwrap();
    let dt = 0.005;
    while sim.time() < 43.9 {
        let t = sim.time();
        let input = LinearInput { value: r.at(t), rate: (r.at(t + dt) - r.at(t)) / dt };
        sim.advance(dt, input, input).unwrap();
    }
    assert!((0..sim.mass_count()).any(|k| sim.mass(k).rule != Rule::Free), "an episode at 43.9 s");
    let steps_done = (sim.time() / dt).round() as usize;
    let restored = Simulation::restore(sim.snapshot()).unwrap();
    let (again, rest) = run_from(restored, &r);
    let k = sim.mass_count();
    assert!(history[steps_done * k..] == rest[..], "the restored run differs");
    assert_eq!(again.state().maxima, whole.state().maxima);
    assert_eq!(again.state().preview_fallbacks, whole.state().preview_fallbacks);
}

#[test]
fn the_predictive_rule_base_converges_in_the_step_like_the_free_run() {
    // Issue 14 item 2: the predictive layer moves the masses with Newmark's kinematics (second
    // order), so a quarter of the default internal step moves a_v,max by under 1 %.
    let r = record();
    let p = demo(0.02, PREDICTIVE);
    let (default, _) = run(&p, &r);
    let mut fine = p.clone();
    fine.solver.time_step = 0.25 * default.internal_step();
    let (quarter, _) = run(&fine, &r);
    let (a, b) = (default.state().maxima.max_acceleration, quarter.state().maxima.max_acceleration);
    println!(
        "predictive, dh = 0.02 m: a_v,max {a:.4} m/s^2 at {} s, {b:.4} at a quarter of it",
        default.internal_step()
    );
    assert!((a - b).abs() < 0.01 * b, "{a} against {b}");
    let (gap, gap_fine) = (default.state().maxima.min_gap, quarter.state().maxima.min_gap);
    assert!(gap_fine >= 0.13 - 1e-6 && (gap - gap_fine).abs() < 2e-4);
}

#[test]
fn the_backstop_holds_the_band_where_the_ground_strays_from_the_forecast() {
    // El Centro 1940 N-S at c = 1000 m/s from an entry at 4 s: the strongest shaking, 1-2 Hz,
    // which the layer's estimate of the towers cannot foresee (centimetres over the horizon);
    // plans that leave the band are counted (1 734 mass-steps). The backstop (the gap rule at
    // five times the reactive authority) keeps the gap in.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/IELC180.AT2");
    let r = read_peer(&std::fs::read_to_string(path).unwrap()).unwrap();
    let mut p = demo(0.02, PREDICTIVE);
    p.train.entry_time = 4.0;
    let (sim, _) = run(&p, &r);
    let m = &sim.state().maxima;
    println!(
        "El Centro, entry 4 s: a_v,max {:.3} m/s^2, gap {:.7}-{:.7} m, {} mass-steps of plans leaving the band",
        m.max_acceleration,
        m.min_gap,
        m.max_gap,
        sim.state().preview_fallbacks
    );
    assert!(m.min_gap >= 0.13 - 1e-6 && m.max_gap <= 0.17 + 1e-6);
}
