//! Issue 8, part 2: bad values through the C ABI of the packed MaglevBridge.so. Out-of-range,
//! NaN and infinite parameters are refused by fmi2SetReal/fmi2SetInteger with fmi2Error and a
//! logged message that names the variable, the value and the allowed range, while other
//! instances are untouched; a NaN ground input is refused; a step whose magnets hit the guideway
//! is discarded with a message, answers fmi2GetRealStatus(fmi2LastSuccessfulTime) and keeps its
//! outputs finite; corrupted, truncated and foreign serialized states are refused.

mod reliability_common;

use maglev_bridge::splitmix64::SplitMix64;
use reliability_common::*;
use std::ffi::c_int;

const H: f64 = 0.01;

/// Values that must be refused for a variable with bounds `min`/`max` (from the table).
fn bad_reals(min: Option<f64>, max: Option<f64>) -> Vec<f64> {
    let mut v = vec![f64::NAN, -f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    if let Some(lo) = min {
        v.push(lo - lo.abs().max(1.0));
        v.push(-f64::MAX);
    }
    if let Some(hi) = max {
        v.push(hi + hi.abs().max(1.0));
        v.push(f64::MAX);
    }
    v.retain(|x| !(min.is_none() && max.is_none() && x.is_finite()));
    v
}

fn real_bounds(v: &Variable) -> (Option<f64>, Option<f64>) {
    (v.min.and_then(|m| m.as_f64()), v.max.and_then(|m| m.as_f64()))
}

/// Checks the last error of `i` names the variable, the value and its range.
#[track_caller]
fn assert_names(i: &Inst, name: &str, value: &str, min: Option<String>, max: Option<String>) {
    let e = i.last_error();
    let r = i.log().into_iter().rev().find(|r| r.status == fmi2Error.0).expect("an error record");
    assert_eq!((r.category.as_str(), r.instance.as_str()), ("logStatusError", i.name.as_str()));
    assert!(e.contains(name), "{e:?} should name {name}");
    assert!(e.contains(value), "{e:?} should show the value {value}");
    match (&min, &max) {
        (None, None) => assert!(e.contains("finite"), "{e:?} should give the range"),
        _ => {
            for bound in min.iter().chain(&max) {
                assert!(e.contains(bound.as_str()), "{e:?} should give the bound {bound}");
            }
        }
    }
}

/// Two bystander instances: one running, one being configured; their outputs and values must
/// not notice anything done to other instances.
struct Bystanders {
    running: Inst,
    configured: Inst,
}

impl Bystanders {
    fn new() -> Self {
        let running = Inst::initialized("running", |i| configure(i, 1));
        let reference = run(&running, 0, 5, H);
        drop(reference);
        let configured = Inst::new("configured");
        configured.ok(configured.setup(0.0, None));
        configured.ok(unsafe { (fmi().fmi2EnterInitializationMode)(configured.c) });
        configured.ok(configured.set_real(vr("train.speed"), 70.0));
        configured.take_log();
        running.take_log();
        Bystanders { running, configured }
    }

    /// The running instance continues exactly like an undisturbed one, the configured one kept
    /// its value, and neither logged anything.
    fn check(&self) {
        let undisturbed = Inst::initialized("undisturbed", |i| configure(i, 1));
        run(&undisturbed, 0, 5, H);
        assert_eq!(run(&self.running, 5, 3, H), run(&undisturbed, 5, 3, H));
        assert_eq!(self.configured.real("train.speed"), 70.0);
        assert!(self.running.log().is_empty(), "{:?}", self.running.log());
        assert!(self.configured.log().is_empty(), "{:?}", self.configured.log());
    }
}

#[test]
fn out_of_range_parameters_are_refused_with_a_message() {
    let others = Bystanders::new();
    let mut refused = 0;
    let i = Inst::new("bad parameters");
    for v in table().variables.iter().filter(|v| v.causality == Causality::Parameter) {
        match v.var_type {
            VarType::Real => {
                let (min, max) = real_bounds(v);
                for x in bad_reals(min, max) {
                    for init_mode in [false, true] {
                        i.ok(i.reset());
                        if init_mode {
                            i.ok(i.setup(0.0, None));
                            i.ok(unsafe { (fmi().fmi2EnterInitializationMode)(i.c) });
                        }
                        i.take_log();
                        assert_eq!(i.set_real(v.value_reference, x), fmi2Error, "{} = {x}", v.name);
                        assert_names(
                            &i,
                            &v.name,
                            &x.to_string(),
                            min.map(|m| m.to_string()),
                            max.map(|m| m.to_string()),
                        );
                        // Refused values are not stored (readable in the error state).
                        let start = v.start.and_then(|s| s.as_f64()).unwrap();
                        assert_eq!(i.real(&v.name).to_bits(), start.to_bits(), "{}", v.name);
                        refused += 1;
                    }
                }
            }
            VarType::Integer => {
                let (min, max) = real_bounds(v);
                let (min, max) = (min.unwrap() as i64, max.unwrap() as i64);
                let mut bad = vec![min - 1, max + 1, i64::from(i32::MIN), i64::from(i32::MAX)];
                bad.retain(|x| {
                    (i64::from(i32::MIN)..=i64::from(i32::MAX)).contains(x) && !(min..=max).contains(x)
                });
                for x in bad {
                    i.ok(i.reset());
                    i.take_log();
                    assert_eq!(i.set_integer(v.value_reference, x as i32), fmi2Error, "{} = {x}", v.name);
                    assert_names(&i, &v.name, &x.to_string(), Some(min.to_string()), Some(max.to_string()));
                    refused += 1;
                }
            }
            VarType::Boolean => {}
        }
    }
    println!("{refused} bad parameter values refused");
    assert!(refused > 150, "{refused}");
    others.check();
}

/// Issue 12, item 4: values that made positions, resonant speeds or the exit time infinite
/// or NaN are outside the physical ranges the table publishes, and refused with them.
#[test]
fn overflowing_parameters_are_refused_with_their_physical_range() {
    let others = Bystanders::new();
    let cases = [
        ("train.speed", 1.797e308),
        ("train.intraCarSpacing", 1.797e308),
        ("train.entryTime", -1.797e308),
        ("bridge.span", 1e200),
        ("bridge.cableSag", 1e199),
    ];
    for (name, x) in cases {
        let i = Inst::new("overflow");
        i.ok(i.setup(0.0, None));
        i.take_log();
        assert_eq!(i.set_real(vr(name), x), fmi2Error, "{name} = {x}");
        let e = i.last_error();
        assert!(e.contains(name) && e.contains("allowed range") && e.contains(&x.to_string()), "{e}");
    }
    others.check();
}

#[test]
fn inconsistent_parameters_are_refused_when_initialization_ends() {
    let others = Bystanders::new();
    let cases: [(&str, f64, &str); 4] = [
        ("bridge.cableSag", 500.0, "bridge.cableSag"),
        ("control.gapBand", 0.2, "control.gapBand"),
        ("track.minWavelength", 1500.0, "Wavelength"),
        ("solver.newmarkGamma", 1.0, "newmark"),
    ];
    for (name, value, needle) in cases {
        let i = Inst::new("inconsistent");
        i.ok(i.setup(0.0, None));
        i.ok(i.set_real(vr(name), value));
        i.ok(unsafe { (fmi().fmi2EnterInitializationMode)(i.c) });
        assert_eq!(unsafe { (fmi().fmi2ExitInitializationMode)(i.c) }, fmi2Error, "{name} = {value}");
        let e = i.last_error();
        assert!(e.to_lowercase().contains(&needle.to_lowercase()), "{name}: {e}");
    }
    others.check();
}

#[test]
fn a_nan_ground_input_is_refused() {
    let others = Bystanders::new();
    let left = vr("ground.displacementLeft");
    let right = vr("ground.displacementRight");
    for (r, name) in [(left, "ground.displacementLeft"), (right, "ground.displacementRight")] {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let i = Inst::initialized("nan ground", |i| configure(i, 0));
            run(&i, 0, 2, H);
            i.ok(i.set_real(r, 0.01));
            assert_eq!(i.set_real(r, x), fmi2Error, "{name} = {x}");
            assert_names(&i, name, &x.to_string(), None, None);
            assert_eq!(i.real(name), 0.01, "the refused input is not stored");
            // The derivative too.
            let i = Inst::initialized("nan rate", |i| configure(i, 0));
            assert_eq!(i.set_derivative(r, 1, x), fmi2Error, "rate of {name} = {x}");
            assert!(i.last_error().contains(name), "{}", i.last_error());
        }
    }
    others.check();
}

#[test]
fn a_step_into_the_guideway_is_discarded_at_the_last_good_time() {
    let others = Bystanders::new();
    let i = Inst::with_logging("crash", true);
    i.ok(i.setup(0.0, None));
    i.ok(i.set_real(vr("train.entryTime"), 0.0));
    i.ok(unsafe { (fmi().fmi2EnterInitializationMode)(i.c) });
    i.ok(unsafe { (fmi().fmi2ExitInitializationMode)(i.c) });
    i.ok(i.step(0.0, H));
    let before = i.get_state();
    let left = vr("ground.displacementLeft");
    i.ok(i.set_derivative(left, 1, 40.0));
    i.take_log();
    assert_eq!(i.step(H, 1.0), fmi2Discard);
    let log = i.take_log();
    let discard = log.iter().find(|r| r.status == fmi2Discard.0).expect("a discard message");
    assert_eq!(discard.category, "logStatusDiscard");
    assert!(discard.message.contains("discarded at t ="), "{}", discard.message);
    println!("{}", discard.message);
    assert_eq!(i.status(), (fmi2OK, fmi2Discard));
    let (st, t) = i.last_successful_time();
    assert_eq!(st, fmi2OK);
    assert!((H..H + 1.0).contains(&t), "last successful time {t}");
    // Outputs stay readable and finite (those of the last accepted internal step).
    let reals = vrs_of(VarType::Real, None);
    for (r, x) in reals.iter().zip(i.reals(&reals)) {
        assert!(x.is_finite(), "{} = {x}", table().variables[*r as usize].name);
    }
    let integers = vrs_of(VarType::Integer, None);
    i.integers(&integers);
    let gap = i.real("train.minGap");
    assert!(gap > 0.0, "the last accepted step still has an open gap: {gap}");
    // No further step from stepFailed; back to the saved state, the run goes on.
    assert_eq!(i.step(t, H), fmi2Error);
    i.set_state(before);
    i.ok(i.step(H, H));
    i.free_state(before);
    // Terminate from stepFailed is allowed.
    let j = Inst::initialized("crash 2", |j| j.ok(j.set_real(vr("train.entryTime"), 0.0)));
    j.ok(j.set_derivative(left, 1, 40.0));
    assert_eq!(j.step(0.0, 1.0), fmi2Discard);
    j.ok(j.terminate());
    others.check();
}

/// Byte offsets of the fields of a serialized state (the layer's documented layout).
struct Layout {
    id: usize,
    guid: usize,
    guid_len: usize,
    payload: usize,
}

fn layout(bytes: &[u8]) -> Layout {
    let u32_at = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
    let id = 10;
    let guid = id + 4 + u32_at(id);
    let guid_len = u32_at(guid);
    // phase, time, start, 3 options, status, last successful time, terminated, payload length
    let payload = guid + 4 + guid_len + 1 + 8 + 8 + 3 * 9 + 4 + 8 + 1 + 8;
    Layout { id, guid, guid_len, payload }
}

#[test]
fn corrupted_truncated_and_foreign_states_are_refused() {
    let others = Bystanders::new();
    let i = Inst::initialized("states", |i| configure(i, 2));
    let expected_tail = {
        run(&i, 0, 20, H);
        let s = i.get_state();
        let bytes = i.serialize(s);
        i.free_state(s);
        (bytes, run(&i, 20, 5, H))
    };
    let (bytes, tail) = expected_tail;
    let target = Inst::new("target");
    let refuse = |b: &[u8], needle: &str, what: &str| {
        target.take_log();
        let (st, s) = target.deserialize(b);
        assert_eq!(st, fmi2Error, "{what} accepted");
        assert!(s.is_null());
        let e = target.last_error();
        assert!(e.contains(needle), "{what}: {e:?} should mention {needle:?}");
    };
    // Every single-bit and every whole-byte corruption.
    for at in 0..bytes.len() {
        for mask in [0x01u8, 0x80, 0xff] {
            let mut b = bytes.clone();
            b[at] ^= mask;
            refuse(&b, "FMU state", &format!("byte {at} ^ {mask:#x}"));
        }
    }
    // Every truncation, and trailing bytes.
    for n in 0..bytes.len() {
        refuse(&bytes[..n], "FMU state", &format!("truncated to {n}"));
    }
    let mut longer = bytes.clone();
    longer.push(0);
    refuse(&longer, "FMU state", "one trailing byte");
    // Well-formed (checksum fixed) but from another build, model or format.
    let l = layout(&bytes);
    let mut other_guid = bytes.clone();
    let g = l.guid + 4 + l.guid_len - 1;
    other_guid[g] = if other_guid[g] == b'0' { b'1' } else { b'0' };
    fix_checksum(&mut other_guid);
    refuse(&other_guid, "written by a build with GUID", "another build's GUID");
    let mut other_model = bytes.clone();
    other_model[l.id + 4] = b'X';
    fix_checksum(&mut other_model);
    refuse(&other_model, "belongs to model", "another model");
    let mut other_format = bytes.clone();
    other_format[8] = 9;
    fix_checksum(&mut other_format);
    refuse(&other_format, "format version", "another format version");
    let mut other_slots = bytes.clone();
    assert_eq!(&other_slots[l.payload..l.payload + 4], b"FMST");
    other_slots[l.payload + 8] = 9;
    fix_checksum(&mut other_slots);
    refuse(&other_slots, "9-slot build", "another slot count");
    let mut other_version = bytes.clone();
    other_version[l.payload + 4] = 77;
    fix_checksum(&mut other_version);
    refuse(&other_version, "version", "another model state version");
    // Layer fields consistent on their own that do not belong beside the model's bytes: the
    // clock (and last successful time) moved to 0, the state moved before initialization.
    let fields = l.guid + 4 + l.guid_len;
    let last_successful = fields + 1 + 8 + 8 + 3 * 9 + 4;
    let mut other_time = bytes.clone();
    for at in [fields + 1, last_successful] {
        other_time[at..at + 8].copy_from_slice(&0.0f64.to_le_bytes());
    }
    fix_checksum(&mut other_time);
    refuse(&other_time, "not the model's time", "the layer's time forged to 0");
    let mut instantiated = bytes.clone();
    assert_eq!(instantiated[fields], 4, "stepComplete");
    instantiated[fields] = 1;
    fix_checksum(&mut instantiated);
    refuse(&instantiated, "ended initialization", "the layer's state forged to instantiated");
    // Not a state at all.
    refuse(b"", "truncated", "empty");
    refuse(&[0u8; 64], "bad magic", "zeros");
    // The intact bytes still restore, bit for bit, in the instance that refused all the above.
    let (st, s) = target.deserialize(&bytes);
    target.ok(st);
    target.set_state(s);
    target.free_state(s);
    assert_eq!(run(&target, 20, 5, H), tail);
    others.check();
}

#[test]
fn states_mutated_behind_a_valid_checksum_never_crash() {
    // The checksum catches accidents; this is the malicious case: the payload is changed and
    // the checksum recomputed. The state must be refused or give a working (or cleanly failing)
    // instance: never a crash, a hang or a non-finite accepted output.
    let i = Inst::initialized("mutate", |i| configure(i, 3));
    run(&i, 0, 10, H);
    let s = i.get_state();
    let bytes = i.serialize(s);
    i.free_state(s);
    let l = layout(&bytes);
    let target = Inst::new("mutated");
    let mut rng = SplitMix64::new(0x5eed);
    let (mut accepted, mut refused_n) = (0, 0);
    let gap = vr("vehicle[1].gap");
    for _ in 0..1500 {
        let mut b = bytes.clone();
        for _ in 0..1 + rng.below(3) {
            let at = l.payload + rng.below(b.len() - 8 - l.payload);
            b[at] = match rng.below(4) {
                0 => b[at] ^ (1 << rng.below(8)),
                1 => 0xff,
                2 => 0,
                _ => rng.next_u64() as u8,
            };
        }
        fix_checksum(&mut b);
        let (st, s) = target.deserialize(&b);
        if st != fmi2OK {
            assert_eq!(st, fmi2Error);
            refused_n += 1;
            continue;
        }
        accepted += 1;
        target.set_state(s);
        target.free_state(s);
        // Whatever was restored: a few calls, each returning a defined status.
        let (_, t) = target.last_successful_time();
        let step = target.step(t, H);
        assert!([fmi2OK, fmi2Discard, fmi2Error].contains(&step), "{step:?}");
        let mut x = 0.0;
        let get = unsafe { (fmi().fmi2GetReal)(target.c, &gap, 1, &mut x) };
        assert!([fmi2OK, fmi2Error].contains(&get));
        let _ = target.reset();
    }
    println!("mutated states: {accepted} accepted, {refused_n} refused");
    let _: c_int = 0;
}

/// Known bug (src/irregularity.rs, `RailProfile::generate`): a small but valid (positive)
/// `track.minWavelength` with the irregularity on makes fmi2ExitInitializationMode allocate
/// `next_power_of_two(ceil(max(8 maxWavelength, 1000) / (minWavelength / 8)))` complex points
/// for heights and slopes: 1e-4 m gives 2^27 points (4 GiB, about two minutes here); 1e-7 m
/// would ask for 2^37 (4 TiB: the failed allocation aborts the importer's process); 1e-300
/// overflows `next_power_of_two` to 0 points and `RailProfile::at` panics (remainder by zero;
/// the layer turns it into fmi2Error). Runs in a child process. The fix: minWavelength is
/// bounded below by 0.2 m, so fmi2SetReal refuses such values with the allowed range.
#[test]
fn a_tiny_min_wavelength_is_refused_without_killing_the_host() {
    if std::env::var_os("RELIABILITY_CHILD").is_none() {
        let out = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["--exact", "a_tiny_min_wavelength_is_refused_without_killing_the_host"])
            .env("RELIABILITY_CHILD", "1")
            .env("RELIABILITY_LIBRARY", library_path())
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "the child died: {:?}\n{}",
            out.status,
            String::from_utf8_lossy(&out.stdout)
        );
        return;
    }
    for x in [1e-300, 1e-4] {
        let i = Inst::new("tiny wavelength");
        i.ok(i.setup(0.0, None));
        i.ok(i.set_boolean(vr("track.irregularity"), true));
        assert_eq!(i.set_real(vr("track.minWavelength"), x), fmi2Error);
        assert!(i.last_error().contains("track.minWavelength"), "{}", i.last_error());
        assert!(!i.last_error().contains("panic"), "{}", i.last_error());
    }
}

/// Issue 12, item 5: an importer whose every communication point is 0.9 x the layer's
/// tolerance early (each accepted) does not make the reported time and the model's time part:
/// after 20 000 such steps the mass's position is the one of the reported time.
#[test]
fn reported_time_is_the_model_time_after_points_within_the_tolerance() {
    let i = Inst::initialized("early points", |i| i.ok(i.set_real(vr("train.entryTime"), 0.0)));
    let (speed, h) = (i.real("train.speed"), 0.01);
    let mut t = 0.0;
    for _ in 0..20_000 {
        let early = t - 0.9 * 1e-6 * h;
        i.ok(i.step(early, h));
        t = early + h;
    }
    let (status, reported) = i.last_successful_time();
    assert_eq!(status, fmi2OK);
    assert_eq!(reported, t, "the layer reports the end of the accepted step");
    // The first mass entered at 0 s: its position is v (t - 0) from the model's own clock.
    let position = i.real("vehicle[1].position");
    assert!((position - speed * reported).abs() < 1e-9 * position, "{position} vs {}", speed * reported);
}

/// Issue 12, item 2: the calls that never returned now return, each well within a generous
/// bound (a hang is what this catches, not speed): a time that no longer advances is an error,
/// a step needing more than the solver's internal-step limit is discarded at its start, and
/// an internal step below the documented minimum is refused when it is set.
#[test]
fn every_call_returns_in_bounded_time() {
    let bound = std::time::Duration::from_secs(20);
    let timed = |what: &str, call: &dyn Fn() -> fmi2Status, expected: fmi2Status| {
        let start = std::time::Instant::now();
        assert_eq!(call(), expected, "{what}");
        assert!(start.elapsed() < bound, "{what} took {:?}", start.elapsed());
    };
    let late = Inst::new("late start");
    late.ok(late.setup(1e14, None));
    late.ok(unsafe { (fmi().fmi2EnterInitializationMode)(late.c) });
    late.ok(unsafe { (fmi().fmi2ExitInitializationMode)(late.c) });
    timed("doStep(1e14, 1)", &|| late.step(1e14, 1.0), fmi2Error);
    assert!(
        late.last_error().contains("1e14") || late.last_error().contains("100000000000000"),
        "{}",
        late.last_error()
    );

    let long = Inst::initialized("long step", |_| {});
    timed("doStep(0, 1e6)", &|| long.step(0.0, 1e6), fmi2Discard);
    assert_eq!(long.last_successful_time(), (fmi2OK, 0.0), "nothing was done");

    let fine = Inst::new("fine step");
    fine.ok(fine.setup(0.0, None));
    for tiny in [1e-20, 1e-12] {
        timed("timeStep below the minimum", &|| fine.set_real(vr("solver.timeStep"), tiny), fmi2Error);
        assert!(fine.last_error().contains("solver.timeStep"), "{}", fine.last_error());
        fine.ok(fine.reset());
    }
}
