//! GroundMotion's vertical outputs: zero without a vertical record, the record's displacement
//! (scaled, shifted, the right tower delayed by span / wave speed) with one, its segment slopes as
//! the output derivatives, and the horizontal outputs untouched by the choice.
use fmu_model::{Experiment, Model, Variable};
use maglev_models::ground_motion::{GroundMotion, EL_CENTRO_180, EL_CENTRO_UP, RECORDS};
use maglev_models::records::{read_peer, DisplacementRecord};
use std::path::{Path, PathBuf};

fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../data")
}

fn variable(name: &str) -> Variable {
    GroundMotion::variables().into_iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name}"))
}

fn vr(name: &str) -> u32 {
    variable(name).value_reference
}

fn record(number: i32) -> DisplacementRecord {
    let path = data().join(RECORDS[(number - 1) as usize]);
    read_peer(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// An initialized GroundMotion at `start` with the given integer and real parameters.
fn ground_motion(integers: &[(&str, i32)], reals: &[(&str, f64)], start: f64) -> GroundMotion {
    let mut model = GroundMotion::instantiate(Some(&data())).unwrap();
    for &(name, value) in integers {
        variable(name).check_value(f64::from(value)).unwrap();
        model.set_integer(vr(name), value).unwrap();
    }
    for &(name, value) in reals {
        variable(name).check_value(value).unwrap();
        model.set_real(vr(name), value).unwrap();
    }
    model.enter_initialization(&Experiment { start_time: start, stop_time: None, tolerance: None }).unwrap();
    model.exit_initialization().unwrap();
    model
}

const OUTPUTS: [&str; 5] = [
    "ground.displacementLeft",
    "ground.displacementRight",
    "ground.separation",
    "ground.verticalDisplacementLeft",
    "ground.verticalDisplacementRight",
];

/// Every output and every output derivative after each of `steps` steps of `step` s.
fn run(model: &mut GroundMotion, start: f64, step: f64, steps: usize) -> Vec<[f64; 10]> {
    let mut rows = Vec::with_capacity(steps);
    for k in 0..steps {
        model.do_step(start + k as f64 * step, step).unwrap();
        let mut row = [0.0; 10];
        for (i, name) in OUTPUTS.iter().enumerate() {
            row[i] = model.get_real(vr(name)).unwrap();
            row[5 + i] = model.get_real_output_derivative(vr(name), 1).unwrap();
        }
        rows.push(row);
    }
    rows
}

#[test]
fn without_a_vertical_record_the_vertical_outputs_are_zero() {
    let mut model = ground_motion(&[], &[], 0.0);
    assert_eq!(model.get_integer(vr("record.verticalNumber")).unwrap(), 0);
    assert_eq!(model.get_real(vr("record.verticalScale")).unwrap(), 1.0);
    let rows = run(&mut model, 0.0, 0.05, 1200);
    // The horizontal record moves (TAP017-E's peak displacement is about 0.23 m), the vertical
    // outputs stay exactly 0.
    let moved = rows.iter().fold(0.0f64, |m, r| m.max(r[0].abs()));
    assert!(moved > 0.01, "{moved}");
    for row in &rows {
        assert_eq!([row[3], row[4], row[8], row[9]], [0.0; 4]);
    }
}

#[test]
fn the_vertical_record_plays_scaled_shifted_and_lagged() {
    let (scale, shift, span, wave_speed) = (2.5, 1.5, 120.0, 400.0);
    let lag = span / wave_speed;
    let mut model = ground_motion(
        &[("record.verticalNumber", EL_CENTRO_UP)],
        &[
            ("record.verticalScale", scale),
            ("record.timeShift", shift),
            ("bridge.span", span),
            ("ground.waveSpeed", wave_speed),
        ],
        0.0,
    );
    let up = record(EL_CENTRO_UP);
    assert!(up.title.ends_with("UP"), "{}", up.title);
    // On the record's own samples the outputs are its values: the left tower at t - shift, the
    // right one a lag later (0.3 s = 30 samples of 0.01 s).
    let step = up.dt;
    let rows = run(&mut model, 0.0, step, 6000);
    let mut checked = 0;
    let mut peak = 0.0f64;
    for (k, row) in rows.iter().enumerate() {
        // The model's own time after step k: current time + step.
        let t = k as f64 * step + step;
        let sample = |delay: f64| ((t - shift - delay) / up.dt).round() as i64;
        let value = |i: i64| up.values[i.clamp(0, up.values.len() as i64 - 1) as usize];
        let tolerance = 1e-12 * scale * 0.03;
        assert!((row[3] - scale * value(sample(0.0))).abs() < tolerance, "left at {t}: {}", row[3]);
        assert!((row[4] - scale * value(sample(lag))).abs() < tolerance, "right at {t}: {}", row[4]);
        // The derivative is the slope of the segment that holds t: which one of the two that
        // meet at a sample is the floor's choice, as in the model.
        let i = ((t - shift) / up.dt).floor() as i64;
        if i >= 0 && (i as usize) + 1 < up.values.len() {
            let slope = scale * (up.values[i as usize + 1] - up.values[i as usize]) / up.dt;
            assert!((row[8] - slope).abs() < 1e-9 * scale, "rate at {t}: {} against {slope}", row[8]);
            checked += 1;
        }
        peak = peak.max(row[3].abs());
    }
    assert!(checked > 5000, "{checked}");
    // The scaled peak is the record's (2.67 cm, data/PROVENANCE.md) times the scale.
    let record_peak = up.values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!((record_peak - 0.0267).abs() < 5e-5, "{record_peak}");
    assert!((peak - scale * record_peak).abs() < 1e-12, "{peak}");
    // Between samples, linear: half-way between samples 336 and 337 (near the peak), and the
    // right tower 0.08 s (8 samples) behind with the default span and wave speed.
    let mut between = ground_motion(&[("record.verticalNumber", EL_CENTRO_UP)], &[], 0.0);
    between.do_step(0.0, 3.365).unwrap();
    let (a, b) = (up.values[336], up.values[337]);
    let left = between.get_real(vr("ground.verticalDisplacementLeft")).unwrap();
    assert!((left - 0.5 * (a + b)).abs() < 1e-15, "{left}");
    let right = between.get_real(vr("ground.verticalDisplacementRight")).unwrap();
    assert!((right - 0.5 * (up.values[328] + up.values[328 + 1])).abs() < 1e-15, "{right}");
}

#[test]
fn the_vertical_choice_leaves_the_horizontal_outputs_bit_for_bit() {
    let horizontal = [("record.number", EL_CENTRO_180)];
    let mut alone = ground_motion(&horizontal, &[], 0.0);
    let mut both = ground_motion(
        &[("record.number", EL_CENTRO_180), ("record.verticalNumber", EL_CENTRO_UP)],
        &[("record.verticalScale", -3.0)],
        0.0,
    );
    let (a, b) = (run(&mut alone, 0.0, 0.02, 3000), run(&mut both, 0.0, 0.02, 3000));
    for (x, y) in a.iter().zip(&b) {
        for i in [0, 1, 2, 5, 6, 7] {
            assert_eq!(x[i].to_bits(), y[i].to_bits());
        }
    }
    // And the vertical ones did move: 3 x 2.67 cm at the peak.
    let vertical = b.iter().fold(0.0f64, |m, r| m.max(r[3].abs()));
    assert!(vertical > 0.05, "{vertical}");
}

#[test]
fn a_state_keeps_the_vertical_record_and_its_scale() {
    let mut model = ground_motion(
        &[("record.verticalNumber", EL_CENTRO_UP)],
        &[("record.verticalScale", 0.5), ("record.timeShift", 0.25)],
        0.0,
    );
    model.do_step(0.0, 3.0).unwrap();
    let state = model.state_bytes().unwrap();
    let expected = run(&mut model, 3.0, 0.01, 200);
    let mut fresh = GroundMotion::instantiate(Some(&data())).unwrap();
    fresh.restore_state(&state).unwrap();
    assert_eq!(fresh.get_integer(vr("record.verticalNumber")).unwrap(), EL_CENTRO_UP);
    assert_eq!(fresh.get_real(vr("record.verticalScale")).unwrap(), 0.5);
    assert_eq!(run(&mut fresh, 3.0, 0.01, 200), expected);
}

#[test]
fn the_vertical_parameters_have_their_ranges() {
    let number = variable("record.verticalNumber");
    assert!(number.check_value(-1.0).is_err());
    assert!(number.check_value((RECORDS.len() + 1) as f64).is_err());
    for ok in [0, 1, EL_CENTRO_UP] {
        number.check_value(f64::from(ok)).unwrap();
    }
    let scale = variable("record.verticalScale");
    assert!(scale.check_value(101.0).is_err());
    scale.check_value(-100.0).unwrap();
    // A missing vertical file fails initialization, as a missing horizontal one does.
    let empty = std::env::temp_dir().join(format!("ground_motion_vertical_{}", std::process::id()));
    std::fs::create_dir_all(&empty).unwrap();
    std::fs::copy(data().join(RECORDS[0]), empty.join(RECORDS[0])).unwrap();
    let mut model = GroundMotion::instantiate(Some(&empty)).unwrap();
    model.set_integer(vr("record.verticalNumber"), EL_CENTRO_UP).unwrap();
    model.enter_initialization(&Experiment { start_time: 0.0, stop_time: None, tolerance: None }).unwrap();
    let error = model.exit_initialization().unwrap_err();
    assert!(error.to_string().contains(RECORDS[(EL_CENTRO_UP - 1) as usize]), "{error}");
    std::fs::remove_dir_all(&empty).unwrap();
}
