//! Hostile FMI 3.0 call sequences written from the FMI 3.0.2 text (sections 2.2 common
//! mechanisms, 2.3 states, 4.2 Co-Simulation), one test per "must" that applies to a
//! Co-Simulation FMU without event mode, clocks or arrays; `docs/RELIABILITY.md` lists each
//! sentence beside its test. Part of the `reliability_fmi3` binary (its FMUs and helpers).

use super::*;

/// Steps `n` times by `h` from the instance's `time`; returns the communication point reached.
fn advance(i: &Instance, n: usize, h: f64) -> f64 {
    let mut t = i.get_float64(vr("time")).unwrap();
    for _ in 0..n {
        i.ok(i.step(t, h).0);
        t += h;
    }
    t
}

/// Every Float64 (as bits) of a bridge instance.
fn bits(i: &Instance) -> Vec<u64> {
    all_float64_bits(i)
}

/// 2.2.4 "When detecting illegal arguments or a function call not allowed in the current state
/// ... the FMU must return fmi3Error", and 2.3.1 "If any function called in super state FMU
/// State Settable returns fmi3Error, the FMU enters state Terminated".
#[test]
fn an_illegal_argument_gives_fmi3error_and_terminated() {
    let i = stepping("illegal");
    let t = advance(&i, 3, 0.01);
    for (what, call) in [
        ("negative step", (|i: &Instance, t: f64| i.step(t, -0.01).0) as fn(&Instance, f64) -> fmi3Status),
        ("zero step", |i, t| i.step(t, 0.0).0),
        ("NaN step", |i, t| i.step(t, f64::NAN).0),
        ("wrong communication point", |i, t| i.step(t + 1.0, 0.01).0),
        ("constant set", |i, _| i.set_float64(vr("time"), 0.0)),
        ("parameter set in Step Mode", |i, _| i.set_float64(vr("train.speed"), 50.0)),
    ] {
        let j = stepping(what);
        let tj = advance(&j, 3, 0.01);
        assert_eq!(tj, t);
        assert_eq!(call(&j, tj), fmi3Error, "{what}");
        assert!(!j.last_error().is_empty(), "{what}: no message");
        // Terminated: fmi3DoStep is refused, values remain readable.
        assert_eq!(j.step(tj, 0.01).0, fmi3Error, "{what}: still stepping");
        assert!(j.get_float64(vr("time")).is_ok(), "{what}: not readable in Terminated");
    }
}

/// 2.2.4 fmi3Error: "Other instances of this FMU are not affected by the error."
#[test]
fn an_error_in_one_instance_leaves_the_others_bit_for_bit() {
    let (a, b, reference) = (stepping("a"), stepping("b"), stepping("reference"));
    let t = advance(&a, 5, 0.01);
    advance(&b, 5, 0.01);
    advance(&reference, 5, 0.01);
    assert_eq!(a.get_float64(999_999), Err(fmi3Error));
    assert_eq!(a.step(t, -1.0).0, fmi3Error);
    for k in 0..5 {
        let tk = t + 0.01 * k as f64;
        b.ok(b.step(tk, 0.01).0);
        reference.ok(reference.step(tk, 0.01).0);
    }
    assert_eq!(bits(&b), bits(&reference));
}

/// 2.2.4 fmi3Error: "it is possible to restore a previously retrieved FMU state by calling
/// fmi3SetFMUState or to reset the instance by calling fmi3Reset".
#[test]
fn after_fmi3error_a_saved_state_or_a_reset_brings_the_instance_back() {
    let i = stepping("recover");
    let t = advance(&i, 5, 0.01);
    let saved = i.get_state();
    let before = bits(&i);
    assert_eq!(i.step(t, -1.0).0, fmi3Error);
    i.ok(i.set_state(saved));
    assert_eq!(bits(&i), before);
    i.ok(i.step(t, 0.01).0);
    i.free_state(saved);
    assert_eq!(i.step(t, f64::NAN).0, fmi3Error);
    i.ok(i.reset());
    i.ok(i.set_float64(vr("train.entryTime"), 0.0));
    i.ok(i.enter_initialization(0.0, None));
    i.ok(i.exit_initialization());
    i.ok(i.step(0.0, 0.01).0);
}

/// 2.2.4 fmi3Discard: "The call was not successful and the FMU is in the same state as before
/// the call": a discard repeated from the same state is the same discard, and an FMU state
/// taken before it still replays.
#[test]
fn a_discard_repeated_from_the_same_state_discards_alike() {
    let i = stepping("discard twice");
    let t = before_the_tower_jump(&i);
    let saved = i.get_state();
    let before = bits(&i);
    for attempt in 0..3 {
        let (st, _, last) = i.step(t, 0.5);
        assert_eq!((st, last), (fmi3Discard, t), "attempt {attempt}");
        assert_eq!(bits(&i), before, "attempt {attempt}");
    }
    i.ok(i.set_state(saved));
    assert_eq!(bits(&i), before);
    i.free_state(saved);
}

/// 2.2.6 "The initial value of the independent variable is the value of the argument startTime
/// of fmi3EnterInitializationMode", and 4.2.1 "At the first call of fmi3DoStep,
/// currentCommunicationPoint must be equal to the argument startTime".
#[test]
fn time_starts_at_start_time_and_the_first_step_starts_there() {
    let i = new_instance("start");
    i.ok(i.set_float64(vr("train.entryTime"), 0.0));
    i.ok(i.enter_initialization(2.5, None));
    assert_eq!(i.get_float64(vr("time")), Ok(2.5));
    i.ok(i.exit_initialization());
    assert_eq!(i.get_float64(vr("time")), Ok(2.5));
    let j = new_instance("start elsewhere");
    j.ok(j.set_float64(vr("train.entryTime"), 0.0));
    j.ok(j.enter_initialization(2.5, None));
    j.ok(j.exit_initialization());
    assert_eq!(j.step(0.0, 0.01).0, fmi3Error);
    assert!(j.last_error().contains("currentCommunicationPoint"), "{}", j.last_error());
    let (st, _, last) = i.step(2.5, 0.01);
    assert_eq!((st, last), (fmi3OK, 2.51));
}

/// 4.2.1 "Only fmi3DoStep can change the time of a Co-Simulation FMU from the outside", and
/// lastSuccessfulTime "represents the internal time of the FMU when fmi3DoStep returns".
#[test]
fn only_fmi3dostep_moves_time_and_last_successful_time_is_that_time() {
    let i = stepping("clock");
    let t = advance(&i, 4, 0.025);
    i.ok(i.set_float64(vr("ground.displacementLeft"), 0.01));
    let s = i.get_state();
    i.ok(i.set_state(s));
    i.free_state(s);
    assert_eq!(i.set_float64(vr("time"), 7.0), fmi3Error);
    assert_eq!(i.get_float64(vr("time")), Ok(t));
    let j = stepping("clock 2");
    let t = advance(&j, 4, 0.025);
    let (st, _, last) = j.step(t, 0.0125);
    j.ok(st);
    assert_eq!(j.get_float64(vr("time")), Ok(last));
    assert_eq!(last, t + 0.0125);
}

/// 4.2.1 "communicationStepSize must be > 0.0" (the importer's duty: the FMU refuses the
/// others), and 2.3.3 "If the environment tries to compute past stopTime, the FMU has to
/// return fmi3Error".
#[test]
fn a_step_past_stop_time_is_refused() {
    let i = new_instance("stop");
    i.ok(i.set_float64(vr("train.entryTime"), 0.0));
    i.ok(i.enter_initialization(0.0, Some(0.05)));
    i.ok(i.exit_initialization());
    let t = advance(&i, 4, 0.01);
    assert_eq!(i.step(t, 0.02).0, fmi3Error);
    assert!(i.last_error().contains("stop"), "{}", i.last_error());
}

/// 4.2.1 "eventHandlingNeeded = fmi3True must not be signalled, if the importer indicates to
/// not support Event Mode by eventModeUsed = fmi3False", and "earlyReturn = fmi3True is only
/// allowed if earlyReturnAllowed = fmi3True" (the harness instantiates with both false and
/// asserts both outputs false after every fmi3OK or fmi3Discard, here over a discard too).
#[test]
fn no_event_and_no_early_return_is_signalled_to_an_importer_without_them() {
    let i = stepping("flags");
    let t = before_the_tower_jump(&i);
    let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
    for h in [0.5, 0.01] {
        // SAFETY: four writable out-parameters.
        let st = unsafe {
            (i.functions().fmi3DoStep)(i.c, t, h, false, &mut event, &mut terminate, &mut early, &mut last)
        };
        assert!(st == fmi3OK || st == fmi3Discard);
        assert!(!event && !early && !terminate, "h = {h}");
    }
}

/// 4.2.1 fmi3EnterEventMode "must not be called, if fmi3InstantiateCoSimulation signaled
/// eventModeUsed = fmi3False": the FMU refuses it with fmi3Error and a message.
#[test]
fn enter_event_mode_is_refused_without_event_mode() {
    let i = stepping("event");
    // SAFETY: a live instance.
    assert_eq!(unsafe { (i.functions().fmi3EnterEventMode)(i.c) }, fmi3Error);
    assert!(i.last_error().contains("event mode"), "{}", i.last_error());
}

/// 2.3.1 fmi3Reset: "The FMU goes into the same state as if fmi3Instantiate would have been
/// called. All variables have their default values."
#[test]
fn reset_gives_the_values_of_a_new_instance() {
    let i = stepping("used");
    advance(&i, 5, 0.01);
    i.ok(i.reset());
    i.ok(i.set_float64(vr("train.entryTime"), 0.0));
    i.ok(i.enter_initialization(0.0, None));
    let fresh = new_instance("fresh");
    fresh.ok(fresh.set_float64(vr("train.entryTime"), 0.0));
    fresh.ok(fresh.enter_initialization(0.0, None));
    assert_eq!(bits(&i), bits(&fresh));
    // A parameter set before the reset is back at its start value.
    let j = new_instance("parameter");
    j.ok(j.set_float64(vr("train.speed"), 50.0));
    j.ok(j.reset());
    j.ok(j.set_float64(vr("train.entryTime"), 0.0));
    j.ok(j.enter_initialization(0.0, None));
    assert_eq!(bits(&j), bits(&fresh));
}

/// 2.3.1 fmi3FreeInstance: "If a NULL pointer is provided for argument instance, the function
/// call is ignored"; 2.2.7.4 fmi3FreeFMUState: "If a NULL pointer is provided, the call is
/// ignored. The function returns a NULL pointer in argument FMUState."
#[test]
fn null_instances_and_null_states_are_ignored_when_freed() {
    let f = bridge();
    // SAFETY: NULL is explicitly allowed.
    unsafe { (f.fmi3FreeInstance)(ptr::null_mut()) };
    let i = stepping("free");
    let mut none: fmi3FMUState = ptr::null_mut();
    // SAFETY: a live instance and a NULL state.
    i.ok(unsafe { (f.fmi3FreeFMUState)(i.c, &mut none) });
    assert!(none.is_null());
    let s = i.get_state();
    i.free_state(s);
}

/// 2.2.7.4 fmi3SetFMUState: "The FMU must not change the content of the provided FMUState to
/// allow multiple calls of fmi3SetFMUState with this FMUState", and fmi3GetFMUState with
/// `*FMUState != NULL` overwrites that copy with the current state.
#[test]
fn a_state_restores_many_times_and_get_overwrites_a_given_copy() {
    let i = stepping("replay");
    let t = advance(&i, 5, 0.01);
    let s = i.get_state();
    let (mut runs, mut reached) = (Vec::new(), t);
    for _ in 0..3 {
        i.ok(i.set_state(s));
        reached = advance(&i, 5, 0.01);
        runs.push(bits(&i));
    }
    assert!(runs.windows(2).all(|w| w[0] == w[1]), "a restored state changed");
    // Overwrite the copy with the state reached.
    let mut slot = s;
    // SAFETY: `slot` holds a live copy, which may be overwritten.
    i.ok(unsafe { (i.functions().fmi3GetFMUState)(i.c, &mut slot) });
    assert!(!slot.is_null());
    i.ok(i.reset());
    i.ok(i.set_state(slot));
    assert_eq!(i.get_float64(vr("time")), Ok(reached));
    assert_eq!(bits(&i), runs[0]);
    i.free_state(slot);
}

/// 2.2.7.4 fmi3SerializeFMUState copies into "the byte vector serializedState of length size"
/// that fmi3SerializedFMUStateSize gave: another size is refused, and nothing is written.
#[test]
fn serialize_writes_exactly_the_size_it_gave() {
    let i = stepping("size");
    advance(&i, 2, 0.01);
    let s = i.get_state();
    let bytes = i.serialize(s);
    for size in [bytes.len() - 1, bytes.len() + 1] {
        let mut buffer = vec![0xa5u8; bytes.len() + 1];
        // SAFETY: the buffer has at least `size` bytes.
        let st = unsafe { (i.functions().fmi3SerializeFMUState)(i.c, s, buffer.as_mut_ptr(), size) };
        assert_eq!(st, fmi3Error, "size {size}");
        assert!(buffer.iter().all(|&b| b == 0xa5), "size {size}: written");
    }
}

/// 2.2.7.4 "FMUState must contain all information required to allow continuing the simulation
/// from the current FMU state without additional FMI C-API calls": a state deserialized into a
/// new instance that has only been instantiated continues bit for bit, from every state of
/// the state machine it can be taken in.
#[test]
fn a_state_continues_in_a_new_instance_without_other_calls() {
    for taken_in in ["Initialization Mode", "Step Mode", "Terminated"] {
        let i = stepping(taken_in);
        let t = advance(&i, 3, 0.01);
        if taken_in == "Initialization Mode" {
            let j = new_instance(taken_in);
            j.ok(j.set_float64(vr("train.entryTime"), 0.0));
            j.ok(j.enter_initialization(0.0, None));
            let s = j.get_state();
            let bytes = j.serialize(s);
            j.free_state(s);
            let k = new_instance("target");
            let (st, copy) = k.deserialize(&bytes);
            k.ok(st);
            k.ok(k.set_state(copy));
            k.free_state(copy);
            k.ok(k.exit_initialization());
            j.ok(j.exit_initialization());
            advance(&k, 3, 0.01);
            advance(&j, 3, 0.01);
            assert_eq!(bits(&k), bits(&j), "{taken_in}");
            continue;
        }
        if taken_in == "Terminated" {
            i.ok(i.terminate());
        }
        let s = i.get_state();
        let bytes = i.serialize(s);
        i.free_state(s);
        let k = new_instance("target");
        let (st, copy) = k.deserialize(&bytes);
        k.ok(st);
        k.ok(k.set_state(copy));
        k.free_state(copy);
        assert_eq!(bits(&k), bits(&i), "{taken_in}");
        if taken_in == "Step Mode" {
            k.ok(k.step(t, 0.01).0);
            i.ok(i.step(t, 0.01).0);
            assert_eq!(bits(&k), bits(&i));
        } else {
            assert_eq!(k.step(t, 0.01).0, fmi3Error, "stepping in Terminated");
        }
    }
}

/// 2.3.1 "If a NULL pointer is returned, then instantiation failed. In that case, the FMU must
/// call logMessage with detailed information about the reason" (with loggingOn = fmi3True;
/// with false, "the logMessage callback function must not be called"), and the token "must not
/// be a NULL pointer".
#[test]
fn a_refused_instantiation_says_why() {
    let f: &Functions = bridge();
    let log = fmi_test_harness::fmi3::Log::default();
    assert!(instantiate_raw(f, Some(c"null token"), None, true, &log, None).is_null());
    assert!(log
        .records()
        .iter()
        .any(|r| r.status == fmi3Error.0 && r.message.contains("instantiationToken")));
    let log = fmi_test_harness::fmi3::Log::default();
    assert!(instantiate_raw(f, None, None, true, &log, Some(&token())).is_null());
    assert!(log.records().iter().any(|r| r.message.contains("instanceName")), "{:?}", log.records());
}

/// 2.3.1 "If a function does not return fmi3OK, it must provide the reason by calling
/// logMessage at least once with this status" (for the categories that are on), and
/// "logMessage must only be called for log categories that were enabled": with only
/// logStatusDiscard on, a discard is logged once with fmi3Discard and an error is not logged.
#[test]
fn each_status_is_logged_under_its_category_only_when_that_category_is_on() {
    let i = stepping("categories");
    let t = before_the_tower_jump(&i);
    let f = i.functions();
    // SAFETY: a live instance; the names are C strings.
    unsafe {
        i.ok((f.fmi3SetDebugLogging)(i.c, false, 0, ptr::null()));
        let discard = [c"logStatusDiscard".as_ptr()];
        i.ok((f.fmi3SetDebugLogging)(i.c, true, 1, discard.as_ptr().cast()));
    }
    i.take_log();
    assert_eq!(i.step(t, 0.5).0, fmi3Discard);
    let log = i.take_log();
    assert!(log.iter().all(|r| r.category == "logStatusDiscard" && r.status == fmi3Discard.0), "{log:?}");
    assert_eq!(log.len(), 1, "{log:?}");
    assert_eq!(i.get_float64(999_999), Err(fmi3Error));
    assert!(i.take_log().is_empty(), "logStatusError is off");
}

/// 2.3.8 Terminated: "the final values of all variables at the final time of a simulation can
/// be retrieved": fmi3Terminate changes no value.
#[test]
fn terminate_keeps_the_final_values_readable() {
    let i = stepping("final");
    advance(&i, 5, 0.01);
    let before = bits(&i);
    i.ok(i.terminate());
    assert_eq!(bits(&i), before);
}

/// 2.2.7.3 "If an FMU defines min/max values for local and output variables of integer ...
/// types, then the FMU must return values within the defined range": no Int32 output of the
/// bridge declares one yet (a range added later is checked here), so the test holds the outputs
/// to what their descriptions say along a crossing with the rule base on: an occupied slot's
/// rule is one of the rules 1 to 4 of eq. (27), an empty slot's 0, the train's counters never
/// decrease and the solver's counts are never negative.
#[test]
fn integer_outputs_stay_within_their_range() {
    let iface = bridge_interface();
    let outputs: Vec<&fmu_model::Variable> = iface
        .variables()
        .iter()
        .filter(|v| v.var_type == fmu_model::VarType::Integer && v.causality == fmu_model::Causality::Output)
        .collect();
    let i = new_instance("ranges");
    i.ok(i.set_float64(vr("train.entryTime"), 0.0));
    i.ok(i.set_boolean(vr("control.constraints"), true));
    i.ok(i.set_float64(vr("control.gapBand"), 0.005));
    i.ok(i.set_int32(vr("train.cars"), 3));
    i.ok(i.enter_initialization(0.0, None));
    i.ok(i.exit_initialization());
    let counts = i.int32s(&[vr("train.cars"), vr("train.massesPerCar")]);
    let masses = (counts[0] * counts[1]) as usize;
    assert!(masses < DEFAULT_SLOTS, "an empty slot to check");
    let vrs: Vec<u32> = outputs.iter().map(|v| v.value_reference).collect();
    let (mut t, mut last, mut rules_seen) = (0.0, vec![0; vrs.len()], std::collections::BTreeSet::new());
    for _ in 0..60 {
        i.ok(i.step(t, 0.05).0);
        t += 0.05;
        for ((v, x), previous) in outputs.iter().zip(i.int32s(&vrs)).zip(&mut last) {
            let declared = |b: Option<fmu_model::Value>| b.and_then(|b| b.as_f64());
            assert!(declared(v.min).is_none_or(|m| f64::from(x) >= m), "{}: {x} below min", v.name);
            assert!(declared(v.max).is_none_or(|m| f64::from(x) <= m), "{}: {x} above max", v.name);
            let slot =
                v.name.strip_prefix("vehicle[").and_then(|r| r.split(']').next()?.parse::<usize>().ok());
            match slot {
                Some(k) if k <= masses => {
                    assert!((1..=4).contains(&x), "{}: rule {x}", v.name);
                    rules_seen.insert(x);
                }
                Some(_) => assert_eq!(x, 0, "{}: an empty slot", v.name),
                // Counters over the run (fallbacks, exceedances) and per-step counts.
                None if v.name.ends_with('s') && v.name.starts_with("train.") => {
                    assert!(x >= *previous, "{}: {x} after {previous}", v.name)
                }
                None => assert!(x >= 0, "{}: {x}", v.name),
            }
            *previous = x;
        }
    }
    assert!(rules_seen.len() > 1, "the crossing never left rule 1: {rules_seen:?}");
}
