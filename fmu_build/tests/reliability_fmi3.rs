//! The reliability suites against the FMI 3.0 ABI of the packed MaglevBridge and GroundMotion
//! FMUs (target/fmu/fmi3/, built by fmu_build for this test): the exported symbols, every
//! function in every reachable state against the standard's table (FMI 3.0 section 4.2,
//! Co-Simulation without event mode; written out here independently of the layer's masks),
//! hostile pointers and arguments, the instantiation token, FMU states, fmi3DoStep's
//! lastSuccessfulTime and Discard, and seeded random call sequences (the interpreter is
//! `fmi_test_harness::fmi3::sequence`, shared with the fuzz target `fmi3_sequence`).

mod reliability_common;
mod reliability_fmi3_standard;

use fmi3_export::ffi::*;
use fmi_test_harness::fmi3::{sequence, FmuLibrary, Functions, Instance, FUNCTION_NAMES};
use maglev_bridge::splitmix64::SplitMix64;
use maglev_models::maglev_bridge::{interface, DEFAULT_SLOTS};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::ptr;
use std::sync::OnceLock;

/// The unpacked FMI 3.0 FMU `name` of the fmu_build run of `reliability_common::unpacked`.
fn unpacked3(name: &str) -> PathBuf {
    let out = reliability_common::unpacked().parent().unwrap().to_path_buf();
    let dir = out.join(format!("unpacked-fmi3-{name}"));
    if !dir.is_dir() {
        let status = Command::new("unzip")
            .arg("-q")
            .arg(out.join("fmi3").join(format!("{name}.fmu")))
            .arg("-d")
            .arg(&dir)
            .status()
            .expect("unzip must be installed");
        assert!(status.success());
    }
    dir
}

fn library(name: &str) -> PathBuf {
    unpacked3(name).join(format!("binaries/x86_64-linux/{name}.so"))
}

fn load(name: &str) -> FmuLibrary {
    // SAFETY: a freshly built FMI 3.0 FMU of this project, whose signatures are those of the
    // FMI 3.0 headers (fmi3_export/tests/abi_header.rs).
    unsafe { FmuLibrary::open(&library(name)) }.unwrap_or_else(|e| panic!("{e}"))
}

fn bridge() -> &'static FmuLibrary {
    static FMI: OnceLock<FmuLibrary> = OnceLock::new();
    FMI.get_or_init(|| load("MaglevBridge"))
}

fn ground() -> &'static FmuLibrary {
    static FMI: OnceLock<FmuLibrary> = OnceLock::new();
    FMI.get_or_init(|| load("GroundMotion"))
}

fn bridge_interface() -> fmu_model::Interface {
    fmi3_export::interface_with_time(&interface(DEFAULT_SLOTS).unwrap()).unwrap()
}

fn ground_interface() -> fmu_model::Interface {
    fmi3_export::interface_with_time(&maglev_models::ground_motion::interface(0).unwrap()).unwrap()
}

fn token() -> String {
    fmi3_export::instantiation_token(&bridge_interface())
}

fn vr(name: &str) -> u32 {
    bridge_interface()
        .variables()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{name}"))
        .value_reference
}

fn resources() -> PathBuf {
    unpacked3("MaglevBridge").join("resources")
}

fn new_instance(name: &str) -> Instance<'static> {
    Instance::try_new(bridge(), name, &token(), Some(&resources()), false)
        .unwrap_or_else(|log| panic!("{log:?}"))
}

/// An instance in Step Mode at t = 0 with the train on the bridge from the start.
fn stepping(name: &str) -> Instance<'static> {
    let i = new_instance(name);
    i.ok(i.set_float64(vr("train.entryTime"), 0.0));
    i.ok(i.enter_initialization(0.0, None));
    i.ok(i.exit_initialization());
    i
}

#[test]
fn the_library_exports_exactly_the_75_fmi3_functions() {
    let out =
        Command::new("nm").args(["-D", "--defined-only"]).arg(library("MaglevBridge")).output().expect("nm");
    let text = String::from_utf8_lossy(&out.stdout);
    let mut exported: Vec<&str> =
        text.lines().filter_map(|l| l.split_whitespace().nth(2)).filter(|s| s.starts_with("fmi")).collect();
    exported.sort_unstable();
    let mut expected: Vec<&str> = FUNCTION_NAMES.to_vec();
    expected.sort_unstable();
    assert_eq!(FUNCTION_NAMES.len(), 75);
    assert_eq!(exported, expected);
}

#[test]
fn the_instantiation_token_and_arguments_are_checked() {
    let f: &Functions = bridge();
    // loggingOn = true: with false the FMU must not log the refusal at all.
    let refused =
        |name: &str, token: &str| Instance::try_new(f, name, token, None, true).err().expect("refused");
    let log = refused("wrong token", "{00000000-0000-0000-0000-000000000000}");
    assert!(log.iter().any(|r| r.message.contains("does not match this binary's token")), "{log:?}");
    // The FMI 2.0 GUID is not the FMI 3.0 token.
    let guid = fmi2_export::guid(&interface(DEFAULT_SLOTS).unwrap());
    assert_ne!(guid, token());
    refused("guid", &guid);
    let log = refused("", &token());
    assert!(log.iter().any(|r| r.message.contains("instanceName")), "{log:?}");
    let log = fmi_test_harness::fmi3::Log::default();
    // SAFETY: valid strings; the log outlives the (never created) instance.
    let me = unsafe {
        (f.fmi3InstantiateModelExchange)(
            c"me".as_ptr().cast(),
            c"x".as_ptr().cast(),
            ptr::null(),
            false,
            true,
            log.environment(),
            fmi_test_harness::fmi3::Log::callback(),
        )
    };
    assert!(me.is_null());
    assert!(log.records().iter().any(|r| r.message.contains("Model Exchange is not supported")));
    let token_c = std::ffi::CString::new(token()).unwrap();
    // SAFETY: as above; eventModeUsed = true is refused (hasEventMode=false).
    let with_events = unsafe {
        (f.fmi3InstantiateCoSimulation)(
            c"events".as_ptr().cast(),
            token_c.as_ptr().cast(),
            ptr::null(),
            false,
            true,
            true,
            false,
            ptr::null(),
            0,
            log.environment(),
            fmi_test_harness::fmi3::Log::callback(),
            None,
        )
    };
    assert!(with_events.is_null());
    assert!(log.records().iter().any(|r| r.message.contains("eventModeUsed")));
}

/// The states a test can put an instance in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum S {
    Instantiated,
    Initialization,
    Step,
    Terminated,
}

fn in_state(s: S) -> Instance<'static> {
    let i = new_instance(&format!("{s:?}"));
    if s == S::Instantiated {
        return i;
    }
    i.ok(i.set_float64(vr("train.entryTime"), 0.0));
    i.ok(i.enter_initialization(0.0, None));
    if s == S::Initialization {
        return i;
    }
    i.ok(i.exit_initialization());
    i.ok(i.step(0.0, 0.01).0);
    if s == S::Terminated {
        i.ok(i.terminate());
    }
    i
}

/// One call with valid arguments for the state table.
type Call = fn(&Instance) -> fmi3Status;

#[test]
fn every_function_in_every_state_follows_the_standard() {
    use S::*;
    // FMI 3.0 section 4.2 (Co-Simulation state machine, no event mode): the states in which
    // each function may be called. fmi3GetFloat64 is not allowed in Instantiated; setting an
    // input is allowed before and during initialization and in Step Mode.
    let table: [(&str, Call, &[S]); 9] = [
        ("fmi3EnterInitializationMode", |i| i.enter_initialization(0.0, None), &[Instantiated]),
        ("fmi3ExitInitializationMode", |i| i.exit_initialization(), &[Initialization]),
        ("fmi3DoStep", |i| i.step(i.get_float64(vr("time")).unwrap_or(0.0), 0.01).0, &[Step]),
        ("fmi3Terminate", |i| i.terminate(), &[Step]),
        ("fmi3Reset", |i| i.reset(), &[Instantiated, Initialization, Step, Terminated]),
        (
            "fmi3GetFloat64",
            |i| i.get_float64(vr("vehicle[1].gap")).err().unwrap_or(fmi3OK),
            &[Initialization, Step, Terminated],
        ),
        (
            "fmi3SetFloat64",
            |i| i.set_float64(vr("ground.displacementLeft"), 0.001),
            &[Instantiated, Initialization, Step],
        ),
        (
            "fmi3GetFMUState",
            |i| {
                let mut s: fmi3FMUState = ptr::null_mut();
                // SAFETY: one writable state slot; the copy is freed below.
                let st = unsafe { (i.functions().fmi3GetFMUState)(i.c, &mut s) };
                if st == fmi3OK {
                    i.free_state(s);
                }
                st
            },
            &[Instantiated, Initialization, Step, Terminated],
        ),
        (
            "fmi3SetDebugLogging",
            // SAFETY: no categories.
            |i| unsafe { (i.functions().fmi3SetDebugLogging)(i.c, true, 0, ptr::null()) },
            &[Instantiated, Initialization, Step, Terminated],
        ),
    ];
    let mut checked = 0;
    for (name, call, allowed) in table {
        for s in [Instantiated, Initialization, Step, Terminated] {
            let i = in_state(s);
            let status = call(&i);
            if allowed.contains(&s) {
                assert_eq!(status, fmi3OK, "{name} in {s:?}: {}", i.last_error());
            } else {
                assert_eq!(status, fmi3Error, "{name} in {s:?}");
                assert!(
                    i.last_error().contains(&format!("{name}: not allowed in state")),
                    "{}",
                    i.last_error()
                );
                // fmi3Error leads to Terminated: a step is refused, a reset recovers.
                assert_eq!(i.step(0.0, 0.01).0, fmi3Error);
                i.ok(i.reset());
                i.ok(i.enter_initialization(0.0, None));
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 36);
}

/// A refused call: what its message must contain, and the call.
type Refusal<'a> = (&'static str, Box<dyn Fn() -> fmi3Status + 'a>);

#[test]
fn hostile_pointers_and_arguments_are_refused_with_a_message() {
    let i = stepping("hostile");
    let f = i.functions();
    let gap = vr("vehicle[1].gap");
    // Writable buffers the refused calls must not write (leaked: a few bytes per test run).
    let out: *mut f64 = Box::leak(Box::new([0.0f64; 2])).as_mut_ptr();
    let x32: *mut f32 = Box::leak(Box::new(0.0f32));
    let mut fake = [0u64; 32];
    let calls: Vec<Refusal> = vec![
        // SAFETY (all): the layer must refuse each of these without reading the bad pointers.
        ("NULL", Box::new(|| unsafe { (f.fmi3GetFloat64)(i.c, ptr::null(), 2, out, 2) })),
        ("NULL", Box::new(|| unsafe { (f.fmi3SetFloat64)(i.c, &gap, 1, ptr::null(), 1) })),
        ("nValues", Box::new(|| unsafe { (f.fmi3GetFloat64)(i.c, &gap, 1, out, 2) })),
        ("unknown value reference", Box::new(|| unsafe { (f.fmi3GetFloat64)(i.c, &99_999, 1, out, 1) })),
        ("not Float32", Box::new(|| unsafe { (f.fmi3GetFloat32)(i.c, &gap, 1, x32, 1) })),
        ("not Int32", Box::new(|| unsafe { (f.fmi3GetInt32)(i.c, &gap, 1, out.cast(), 1) })),
        ("cannot be set", Box::new(|| i.set_float64(gap, 0.1))),
        ("cannot be set", Box::new(|| i.set_float64(vr("time"), 1.0))),
        (
            "misaligned",
            Box::new(|| unsafe { (f.fmi3GetFloat64)(i.c, &gap, 1, out.cast::<u8>().add(1).cast(), 1) }),
        ),
        ("FMUState", Box::new(|| unsafe { (f.fmi3SetFMUState)(i.c, fake.as_ptr().cast_mut().cast()) })),
        (
            "unknown log category",
            Box::new(|| unsafe {
                (f.fmi3SetDebugLogging)(i.c, true, 1, [c"logNothing".as_ptr().cast()].as_ptr())
            }),
        ),
        ("communicationStepSize", Box::new(|| i.step(0.0, -1.0).0)),
        ("communicationStepSize", Box::new(|| i.step(0.0, f64::NAN).0)),
        ("does not match the FMU time", Box::new(|| i.step(5.0, 0.01).0)),
        ("Model Exchange", Box::new(|| unsafe { (f.fmi3SetTime)(i.c, 0.0) })),
        ("not Clock", Box::new(|| unsafe { (f.fmi3SetClock)(i.c, &gap, 1, &true) })),
        ("no event mode", Box::new(|| unsafe { (f.fmi3EnterEventMode)(i.c) })),
        (
            "providesDirectionalDerivatives",
            Box::new(|| unsafe { (f.fmi3GetDirectionalDerivative)(i.c, &gap, 1, &gap, 1, &1.0, 1, out, 1) }),
        ),
        (
            "maxOutputDerivativeOrder",
            Box::new(|| unsafe { (f.fmi3GetOutputDerivatives)(i.c, &gap, 1, &1, out, 1) }),
        ),
    ];
    for (needle, call) in calls {
        // Each refusal leaves Terminated; back to Step Mode at t = 0 for the next one.
        i.ok(i.reset());
        i.ok(i.set_float64(vr("train.entryTime"), 0.0));
        i.ok(i.enter_initialization(0.0, None));
        i.ok(i.exit_initialization());
        i.take_log();
        assert_eq!(call(), fmi3Error, "{needle}");
        let log = i.take_log();
        assert!(
            log.iter().any(|r| r.status == fmi3Error.0
                && r.category == "logStatusError"
                && r.message.contains(needle)),
            "{needle}: {log:?}"
        );
    }
    // Foreign and NULL instance pointers: fmi3Error, nothing logged anywhere, nothing freed.
    // SAFETY: the layer must recognise these as no instance of this FMU.
    unsafe {
        assert_eq!((f.fmi3Terminate)(fake.as_mut_ptr().cast()), fmi3Error);
        assert_eq!((f.fmi3Reset)(ptr::null_mut()), fmi3Error);
        (f.fmi3FreeInstance)(fake.as_mut_ptr().cast());
        (f.fmi3FreeInstance)(ptr::null_mut());
    }
    assert!(fake.iter().all(|w| *w == 0));
}

#[test]
fn fmu_states_replay_bit_for_bit_and_foreign_bytes_are_refused() {
    let i = stepping("states");
    let outputs: Vec<u32> = bridge_interface()
        .variables()
        .iter()
        .filter(|v| v.causality == fmu_model::Causality::Output && v.var_type == fmu_model::VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let mut t = 0.0;
    for _ in 0..50 {
        i.ok(i.step(t, 0.01).0);
        t += 0.01;
    }
    let s = i.get_state();
    let bytes = i.serialize(s);
    let run = |i: &Instance, t0: f64| {
        let mut t = t0;
        for _ in 0..30 {
            i.ok(i.step(t, 0.01).0);
            t += 0.01;
        }
        i.float64s(&outputs).iter().map(|x| x.to_bits()).collect::<Vec<u64>>()
    };
    let first = run(&i, t);
    i.ok(i.set_state(s));
    assert_eq!(i.get_float64(vr("time")).unwrap(), t);
    assert_eq!(run(&i, t), first, "a restored state replays differently");
    // Into another instance, through the bytes.
    let j = new_instance("other");
    let (st, copy) = j.deserialize(&bytes);
    j.ok(st);
    j.ok(j.set_state(copy));
    assert_eq!(run(&j, t), first, "a deserialized state replays differently");
    j.free_state(copy);
    i.free_state(s);
    // Damaged, truncated and foreign bytes.
    let mut flipped = bytes.clone();
    let middle = flipped.len() / 2;
    flipped[middle] ^= 1;
    let mut fmi2_magic = bytes.clone();
    fmi2_magic[..8].copy_from_slice(b"FMI2RSST");
    for (what, bad, needle) in [
        ("flipped", flipped, "checksum"),
        ("truncated", bytes[..bytes.len() - 9].to_vec(), "checksum"),
        ("FMI 2.0", fmi2_magic, "bad magic"),
        ("empty", Vec::new(), "truncated"),
    ] {
        let k = new_instance(what);
        let (st, copy) = k.deserialize(&bad);
        assert_eq!(st, fmi3Error, "{what}");
        assert!(copy.is_null());
        assert!(k.last_error().contains(needle), "{what}: {}", k.last_error());
    }
}

#[test]
fn a_discarded_step_reports_the_last_successful_time_and_the_run_goes_on() {
    let i = stepping("discard");
    // SAFETY: no categories: every category on, so that the discard is logged.
    i.ok(unsafe { (i.functions().fmi3SetDebugLogging)(i.c, true, 0, ptr::null()) });
    i.ok(i.step(0.0, 0.01).0);
    // More internal steps than one call may take: discarded at its start, state kept.
    let (st, terminate, last) = i.step(0.01, 1.0e4);
    assert_eq!(st, fmi3Discard, "{:?}", i.log());
    assert!(!terminate);
    assert_eq!(last, 0.01);
    assert!(i.log().iter().any(|r| r.category == "logStatusDiscard"));
    // FMI 3.0: still in Step Mode, from the last successful time.
    assert_eq!(i.get_float64(vr("time")).unwrap(), 0.01);
    let (st, _, last) = i.step(0.01, 0.01);
    assert_eq!(st, fmi3OK);
    assert_eq!(last, 0.02);
}

/// Every Float64 of the bridge (outputs, `time`, parameters), as bits.
fn all_float64_bits(i: &Instance) -> Vec<u64> {
    let reals: Vec<u32> = bridge_interface()
        .variables()
        .iter()
        .filter(|v| v.var_type == fmu_model::VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    i.float64s(&reals).iter().map(|x| x.to_bits()).collect()
}

/// The run: the train on the bridge from t = 0, ten steps of 0.05 s summed as an
/// importer sums them, then a tower displacement of 0.2 m; returns the communication point.
fn before_the_tower_jump(i: &Instance) -> f64 {
    let mut t = 0.0;
    for _ in 0..10 {
        i.ok(i.step(t, 0.05).0);
        t += 0.05;
    }
    i.ok(i.set_float64(vr("ground.displacementLeft"), 0.2));
    t
}

#[test]
fn a_discarded_step_leaves_the_fmu_at_its_start_and_a_smaller_retry_succeeds() {
    let i = stepping("discard partway");
    let t = before_the_tower_jump(&i);
    assert_eq!(t, 0.49999999999999994);
    let before = all_float64_bits(&i);
    // The magnets touch the guideway within the long step: the model fails partway.
    let (st, terminate, last) = i.step(t, 0.5);
    assert_eq!(st, fmi3Discard, "{}", i.last_error());
    assert!(!terminate);
    // FMI 3.0 section 4.2.1: "the FMU is in the same state as before the call".
    assert_eq!(last, t, "lastSuccessfulTime is the step's start");
    assert_eq!(i.get_float64(vr("time")).unwrap(), t);
    assert_eq!(all_float64_bits(&i), before, "a discarded step changed a value");
    // The importer's retry, and the same steps in an instance that never tried the long one:
    // bit for bit.
    let fresh = stepping("never discarded");
    assert_eq!(before_the_tower_jump(&fresh), t);
    for k in 0..3 {
        let tk = t + 0.05 * k as f64;
        let (st, _, last) = i.step(tk, 0.05);
        assert_eq!(st, fmi3OK, "retry {k}: {}", i.last_error());
        assert_eq!(last, tk + 0.05);
        fresh.ok(fresh.step(tk, 0.05).0);
        assert_eq!(all_float64_bits(&i), all_float64_bits(&fresh), "retry {k} differs from a clean run");
    }
}

/// fmi3InstantiateCoSimulation with `logging_on` and this log (`None`: a NULL string),
/// nothing else set.
fn instantiate_raw(
    f: &Functions,
    name: Option<&std::ffi::CStr>,
    resources: Option<&std::ffi::CStr>,
    logging_on: bool,
    log: &fmi_test_harness::fmi3::Log,
    token: Option<&str>,
) -> fmi3Instance {
    let token = token.map(|t| std::ffi::CString::new(t).unwrap());
    let text = |s: Option<&std::ffi::CStr>| s.map_or(ptr::null(), |s| s.as_ptr().cast());
    // SAFETY: valid strings (or NULL) alive across the call; the log outlives the instance.
    unsafe {
        (f.fmi3InstantiateCoSimulation)(
            text(name),
            text(token.as_deref()),
            text(resources),
            false,
            logging_on,
            false,
            false,
            ptr::null(),
            0,
            log.environment(),
            fmi_test_harness::fmi3::Log::callback(),
            None,
        )
    }
}

#[test]
fn with_logging_off_the_log_message_callback_is_never_called() {
    let f: &Functions = bridge();
    let log = fmi_test_harness::fmi3::Log::default();
    // A refused instantiation (another token) logs nothing either.
    let refused = instantiate_raw(f, Some(c"quiet"), None, false, &log, Some("{not the token}"));
    assert!(refused.is_null());
    let c = instantiate_raw(f, Some(c"quiet"), None, false, &log, Some(&token()));
    assert!(!c.is_null());
    let (mut x, unknown) = (0.0, 999_999u32);
    // SAFETY: `c` is live; one value reference, one value.
    unsafe {
        assert_eq!((f.fmi3EnterInitializationMode)(c, false, 0.0, 0.0, false, 0.0), fmi3OK);
        assert_eq!((f.fmi3GetFloat64)(c, &unknown, 1, &mut x, 1), fmi3Error);
        assert_eq!((f.fmi3DoStep)(c, 0.0, 0.1, true, &mut false, &mut false, &mut false, &mut x), fmi3Error);
    }
    assert!(log.records().is_empty(), "logged with loggingOn = false: {:?}", log.records());
    // Categories switched on by fmi3SetDebugLogging are heard.
    // SAFETY: as above.
    unsafe {
        assert_eq!(fmi_test_harness::fmi3::log_errors_only(f, c), fmi3OK);
        assert_eq!((f.fmi3GetFloat64)(c, &unknown, 1, &mut x, 1), fmi3Error);
        (f.fmi3FreeInstance)(c);
    }
    let records = log.records();
    assert_eq!(records.len(), 1, "{records:?}");
    assert_eq!((records[0].status, records[0].category.as_str()), (fmi3Error.0, "logStatusError"));
    assert!(records[0].message.contains("999999"), "{records:?}");
}

#[test]
fn ground_motion_without_its_resources_is_not_instantiated() {
    let f: &Functions = ground();
    let token = fmi3_export::instantiation_token(&ground_interface());
    let missing =
        std::ffi::CString::new(format!("{}/", unpacked3("GroundMotion").join("no-such").display())).unwrap();
    for (what, resources) in [("NULL", None), ("empty", Some(c"")), ("missing", Some(missing.as_c_str()))] {
        let log = fmi_test_harness::fmi3::Log::default();
        let c = instantiate_raw(f, Some(c"ground"), resources, true, &log, Some(&token));
        assert!(c.is_null(), "{what}: instantiated");
        assert!(
            log.records().iter().any(|r| r.status == fmi3Error.0 && r.message.contains("resourcePath")),
            "{what}: {:?}",
            log.records()
        );
    }
    // With its resources it runs.
    let resources = unpacked3("GroundMotion").join("resources");
    let i =
        Instance::try_new(f, "ground", &token, Some(&resources), false).unwrap_or_else(|l| panic!("{l:?}"));
    i.ok(i.enter_initialization(0.0, None));
    i.ok(i.exit_initialization());
    i.ok(i.step(0.0, 0.005).0);
}

/// Whether every `#` of `message` is doubled (the layer writes no variable references).
fn hashes_escaped(message: &str) -> bool {
    message.split(|c| c != '#').all(|run| run.len() % 2 == 0)
}

#[test]
fn a_literal_hash_in_a_log_message_is_written_twice() {
    let i = Instance::try_new(bridge(), "rail#1#car", &token(), Some(&resources()), true)
        .unwrap_or_else(|l| panic!("{l:?}"));
    i.ok(i.enter_initialization(0.0, None));
    assert_eq!(i.get_float64(999_999), Err(fmi3Error));
    let log = i.log();
    assert!(log.iter().any(|r| r.message.contains("\"rail##1##car\"")), "{log:?}");
    assert!(log.iter().all(|r| hashes_escaped(&r.message)), "{log:?}");
    // A resource path with # in GroundMotion's refusal.
    let odd = std::ffi::CString::new("/no/such/x#1#/resources/").unwrap();
    let log = fmi_test_harness::fmi3::Log::default();
    let token = fmi3_export::instantiation_token(&ground_interface());
    let c = instantiate_raw(ground(), Some(c"ground"), Some(&odd), true, &log, Some(&token));
    assert!(c.is_null());
    let records = log.records();
    assert!(records.iter().any(|r| r.message.contains("x##1##")), "{records:?}");
    assert!(records.iter().all(|r| hashes_escaped(&r.message)), "{records:?}");
}

#[test]
fn an_instance_name_of_white_space_only_is_refused() {
    for name in ["", " ", "   ", "\t\n", "\u{a0}"] {
        let log = Instance::try_new(bridge(), name, &token(), Some(&resources()), true).err().expect(name);
        assert!(
            log.iter().any(|r| r.status == fmi3Error.0 && r.message.contains("instanceName")),
            "{name:?}: {log:?}"
        );
    }
    // A name with white space around other characters is a name.
    assert!(Instance::try_new(bridge(), " car 1 ", &token(), Some(&resources()), false).is_ok());
}

#[test]
fn a_forged_fmu_state_whose_time_is_not_the_model_s_is_refused() {
    let i = stepping("forged");
    let mut t = 0.0;
    for _ in 0..10 {
        i.ok(i.step(t, 0.1).0);
        t += 0.1;
    }
    let s = i.get_state();
    let bytes = i.serialize(s);
    i.free_state(s);
    let at = fmi_test_harness::layer_fields_at(&bytes);
    assert_eq!(bytes[at], 4, "Step Mode");
    assert_eq!(f64::from_le_bytes(bytes[at + 1..at + 9].try_into().unwrap()), t);
    let forge = |edit: &dyn Fn(&mut Vec<u8>)| {
        let mut forged = bytes.clone();
        edit(&mut forged);
        fmi_test_harness::fix_checksum(&mut forged);
        forged
    };
    let target = new_instance("target");
    for (what, forged, needle) in [
        (
            "layer time 0",
            forge(&|b| b[at + 1..at + 9].copy_from_slice(&0.0f64.to_le_bytes())),
            "not the model's time",
        ),
        (
            "layer time + 1 ms",
            forge(&|b| b[at + 1..at + 9].copy_from_slice(&(t + 1e-3).to_le_bytes())),
            "not the model's time",
        ),
        ("Instantiated", forge(&|b| b[at] = 1), "ended initialization"),
        ("Initialization Mode", forge(&|b| b[at] = 2), "ended initialization"),
    ] {
        let (st, copy) = target.deserialize(&forged);
        assert_eq!(st, fmi3Error, "{what} accepted");
        assert!(copy.is_null());
        assert!(target.last_error().contains(needle), "{what}: {}", target.last_error());
    }
    // Terminated with the same time is a state the layer reaches itself (fmi3Terminate).
    let (st, copy) = target.deserialize(&forge(&|b| b[at] = 8));
    target.ok(st);
    target.free_state(copy);
    // A state before initialization ended does not accept a model that has stepped, and the
    // other way round: the bytes of an instance in Initialization Mode, forged to Step Mode.
    let young = new_instance("young");
    young.ok(young.enter_initialization(0.0, None));
    let s = young.get_state();
    let mut early = young.serialize(s);
    young.free_state(s);
    let at = fmi_test_harness::layer_fields_at(&early);
    early[at] = 4;
    fmi_test_harness::fix_checksum(&mut early);
    let (st, copy) = target.deserialize(&early);
    assert_eq!(st, fmi3Error);
    assert!(copy.is_null());
    assert!(target.last_error().contains("never initialized"), "{}", target.last_error());
}

fn random_sequences(f: &Functions, model: &sequence::Model, seed: u64, sequences: u64) -> usize {
    let mut calls = 0;
    for k in 0..sequences {
        let mut random = SplitMix64::new(seed ^ k.wrapping_mul(0x2545_f491_4f6c_dd1d));
        let bytes: Vec<u8> = (0..64).flat_map(|_| random.next_u64().to_le_bytes()).collect();
        let run = std::panic::catch_unwind(|| unsafe { sequence::run(f, model, &bytes) });
        match run {
            Ok(n) => calls += n,
            Err(panic) => {
                let path =
                    Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("failing-fmi3-sequence-{seed}-{k}"));
                std::fs::write(&path, &bytes).unwrap();
                eprintln!("FMI 3.0 sequence {k} of seed {seed} failed; its bytes are in {}", path.display());
                std::panic::resume_unwind(panic);
            }
        }
    }
    calls
}

#[test]
fn random_sequences_keep_the_fmi3_state_machine() {
    let env = |n: &str, d: u64| std::env::var(n).ok().and_then(|s| s.parse().ok()).unwrap_or(d);
    let sequences = env("RELIABILITY_SEQUENCES", 150);
    let seed = env("RELIABILITY_SEED", 20261220);
    let model = sequence::Model::from_interface(&bridge_interface(), &resources());
    let calls = random_sequences(bridge(), &model, seed, sequences);
    let ground_model =
        sequence::Model::from_interface(&ground_interface(), &unpacked3("GroundMotion").join("resources"));
    let ground_calls = random_sequences(ground(), &ground_model, seed ^ 1, sequences);
    println!("{calls} MaglevBridge and {ground_calls} GroundMotion FMI 3.0 calls");
    assert!(calls > 10 * sequences as usize && ground_calls > 10 * sequences as usize);
}
