//! Issue 8, part 1: every FMI 2.0 function in every reachable state of the Co-Simulation state
//! machine, through the C ABI of the packed MaglevBridge.so, against the standard's table
//! (FMI 2.0.4 section 4.2.4, written out here independently of the layer's own table); then NULL
//! pointers with n > 0, unknown and mistyped value references, a wrong GUID or fmuType, bad step
//! sizes and a mismatched currentCommunicationPoint. Nothing may crash; every wrong call returns
//! fmi2Error with a logged message and leaves the instance in the error state, which fmi2Reset
//! leaves again.
//!
//! The fatal state is not reachable with this model (it never reports a fatal error, and the
//! layer turns model panics into fmi2Error), so it is not in the table.

mod reliability_common;

use reliability_common::*;
use std::ffi::{c_int, CString};
use std::ptr;

/// The states the test can put an instance in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum S {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

const ALL: [S; 6] =
    [S::Instantiated, S::InitializationMode, S::StepComplete, S::StepFailed, S::Terminated, S::Error];

impl S {
    /// The state's name as the layer logs it.
    fn name(self) -> &'static str {
        match self {
            S::Instantiated => "instantiated",
            S::InitializationMode => "initializationMode",
            S::StepComplete => "stepComplete",
            S::StepFailed => "stepFailed",
            S::Terminated => "terminated",
            S::Error => "error",
        }
    }
}

/// Communication step used in the table.
const H: f64 = 0.01;

/// An instance in state `s`, reached by the ordinary calling sequence, and its FMU time.
fn in_state(s: S) -> (Inst, f64) {
    let i = Inst::new(&format!("in {}", s.name()));
    let time = match s {
        S::Instantiated => 0.0,
        S::Error => {
            // fmi2DoStep is not allowed in instantiated: the instance moves to error.
            assert_eq!(i.step(0.0, H), fmi2Error);
            0.0
        }
        _ => {
            i.ok(i.setup(0.0, None));
            // The train is on the bridge from the start.
            i.ok(i.set_real(vr("train.entryTime"), 0.0));
            i.ok(unsafe { (fmi().fmi2EnterInitializationMode)(i.c) });
            if s == S::InitializationMode {
                return (i, 0.0);
            }
            i.ok(unsafe { (fmi().fmi2ExitInitializationMode)(i.c) });
            i.ok(i.step(0.0, H));
            match s {
                S::StepComplete => H,
                S::Terminated => {
                    i.ok(i.terminate());
                    H
                }
                S::StepFailed => {
                    // 40 m/s of left-tower motion for one second lifts the deck into the magnets.
                    i.ok(i.set_derivative(vr("ground.displacementLeft"), 1, 40.0));
                    assert_eq!(i.step(H, 1.0), fmi2Discard, "{:?}", i.log());
                    let (st, t) = i.last_successful_time();
                    assert_eq!(st, fmi2OK);
                    t
                }
                _ => unreachable!(),
            }
        }
    };
    i.take_log();
    (i, time)
}

/// A state copy of an initialized instance, from a helper instance (copies are not tied to the
/// instance that made them).
struct Donor {
    inst: Inst,
    bytes: Vec<u8>,
}

impl Donor {
    fn new() -> Donor {
        let inst = Inst::initialized("donor", |_| {});
        inst.ok(inst.step(0.0, H));
        let s = inst.get_state();
        let bytes = inst.serialize(s);
        inst.free_state(s);
        Donor { inst, bytes }
    }
    fn state(&self) -> fmi2FMUstate {
        self.inst.get_state()
    }
}

/// What a call in an allowed state must return.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Expect {
    Status(fmi2Status),
    /// The FMU does not implement it (capability false, Model Exchange): always fmi2Error.
    Unsupported,
}

type Call = fn(&Inst, f64, &Donor, S) -> fmi2Status;

struct Row {
    name: &'static str,
    /// Where FMI 2.0 allows the call (section 4.2.4, Co-Simulation table).
    allowed: &'static [S],
    expect: Expect,
    call: Call,
}

use S::*;
const READABLE: &[S] = &[InitializationMode, StepComplete, StepFailed, Terminated, Error];
const SETTABLE: &[S] = &[Instantiated, InitializationMode, StepComplete];
const ANY: &[S] = &ALL;
const STATUS: &[S] = &[StepComplete, StepFailed, Terminated];

fn all_of(t: VarType) -> Vec<u32> {
    vrs_of(t, None)
}

fn table_rows() -> Vec<Row> {
    let ok = Expect::Status(fmi2OK);
    let discard = Expect::Status(fmi2Discard);
    let un = Expect::Unsupported;
    vec![
        Row {
            name: "fmi2SetDebugLogging",
            allowed: ANY,
            expect: ok,
            call: |i, _, _, _| unsafe { (fmi().fmi2SetDebugLogging)(i.c, fmi2True, 0, ptr::null()) },
        },
        Row {
            name: "fmi2SetupExperiment",
            allowed: &[Instantiated],
            expect: ok,
            call: |i, _, _, _| i.setup(0.0, Some(100.0)),
        },
        Row {
            name: "fmi2EnterInitializationMode",
            allowed: &[Instantiated],
            expect: ok,
            call: |i, _, _, _| unsafe { (fmi().fmi2EnterInitializationMode)(i.c) },
        },
        Row {
            name: "fmi2ExitInitializationMode",
            allowed: &[InitializationMode],
            expect: ok,
            call: |i, _, _, _| unsafe { (fmi().fmi2ExitInitializationMode)(i.c) },
        },
        Row {
            name: "fmi2Terminate",
            allowed: &[StepComplete, StepFailed],
            expect: ok,
            call: |i, _, _, _| i.terminate(),
        },
        Row { name: "fmi2Reset", allowed: ANY, expect: ok, call: |i, _, _, _| i.reset() },
        Row {
            name: "fmi2GetReal",
            allowed: READABLE,
            expect: ok,
            call: |i, _, _, _| {
                let v = all_of(VarType::Real);
                let mut x = vec![0.0; v.len()];
                unsafe { (fmi().fmi2GetReal)(i.c, v.as_ptr(), v.len(), x.as_mut_ptr()) }
            },
        },
        Row {
            name: "fmi2GetInteger",
            allowed: READABLE,
            expect: ok,
            call: |i, _, _, _| {
                let v = all_of(VarType::Integer);
                let mut x = vec![0; v.len()];
                unsafe { (fmi().fmi2GetInteger)(i.c, v.as_ptr(), v.len(), x.as_mut_ptr()) }
            },
        },
        Row {
            name: "fmi2GetBoolean",
            allowed: READABLE,
            expect: ok,
            call: |i, _, _, _| {
                let v = all_of(VarType::Boolean);
                let mut x = vec![0; v.len()];
                unsafe { (fmi().fmi2GetBoolean)(i.c, v.as_ptr(), v.len(), x.as_mut_ptr()) }
            },
        },
        // No String variables: an empty call is the valid one.
        Row {
            name: "fmi2GetString",
            allowed: READABLE,
            expect: ok,
            call: |i, _, _, _| unsafe { (fmi().fmi2GetString)(i.c, ptr::null(), 0, ptr::null_mut()) },
        },
        Row {
            name: "fmi2SetReal",
            allowed: SETTABLE,
            expect: ok,
            call: |i, _, _, _| i.set_real(vr("ground.displacementLeft"), 0.001),
        },
        // Integer and Boolean variables are all fixed parameters: settable before
        // initialization ends; in stepComplete only the empty call is valid.
        Row {
            name: "fmi2SetInteger",
            allowed: SETTABLE,
            expect: ok,
            call: |i, _, _, s| {
                if s == StepComplete {
                    unsafe { (fmi().fmi2SetInteger)(i.c, ptr::null(), 0, ptr::null()) }
                } else {
                    i.set_integer(vr("track.seed"), 3)
                }
            },
        },
        Row {
            name: "fmi2SetBoolean",
            allowed: SETTABLE,
            expect: ok,
            call: |i, _, _, s| {
                if s == StepComplete {
                    unsafe { (fmi().fmi2SetBoolean)(i.c, ptr::null(), 0, ptr::null()) }
                } else {
                    i.set_boolean(vr("control.constraints"), true)
                }
            },
        },
        Row {
            name: "fmi2SetString",
            allowed: SETTABLE,
            expect: ok,
            call: |i, _, _, _| unsafe { (fmi().fmi2SetString)(i.c, ptr::null(), 0, ptr::null()) },
        },
        Row {
            name: "fmi2GetFMUstate",
            allowed: ANY,
            expect: ok,
            call: |i, _, _, _| {
                let mut s: fmi2FMUstate = ptr::null_mut();
                let st = unsafe { (fmi().fmi2GetFMUstate)(i.c, &mut s) };
                assert_eq!(st == fmi2OK, !s.is_null());
                if !s.is_null() {
                    i.free_state(s);
                }
                st
            },
        },
        Row {
            name: "fmi2SetFMUstate",
            allowed: ANY,
            expect: ok,
            call: |i, _, d, _| {
                let s = d.state();
                let st = unsafe { (fmi().fmi2SetFMUstate)(i.c, s) };
                d.inst.free_state(s);
                st
            },
        },
        Row {
            name: "fmi2FreeFMUstate",
            allowed: ANY,
            expect: ok,
            call: |i, _, d, _| {
                let mut s = d.state();
                let st = unsafe { (fmi().fmi2FreeFMUstate)(i.c, &mut s) };
                if st == fmi2OK {
                    assert!(s.is_null());
                } else {
                    d.inst.free_state(s);
                }
                st
            },
        },
        Row {
            name: "fmi2SerializedFMUstateSize",
            allowed: ANY,
            expect: ok,
            call: |i, _, d, _| {
                let s = d.state();
                let mut n = 0;
                let st = unsafe { (fmi().fmi2SerializedFMUstateSize)(i.c, s, &mut n) };
                if st == fmi2OK {
                    assert_eq!(n, d.bytes.len());
                }
                d.inst.free_state(s);
                st
            },
        },
        Row {
            name: "fmi2SerializeFMUstate",
            allowed: ANY,
            expect: ok,
            call: |i, _, d, _| {
                let s = d.state();
                let mut buf = vec![0u8; d.bytes.len()];
                let st = unsafe { (fmi().fmi2SerializeFMUstate)(i.c, s, buf.as_mut_ptr().cast(), buf.len()) };
                if st == fmi2OK {
                    assert_eq!(buf, d.bytes);
                }
                d.inst.free_state(s);
                st
            },
        },
        Row {
            name: "fmi2DeSerializeFMUstate",
            allowed: ANY,
            expect: ok,
            call: |i, _, d, _| {
                let (st, s) = i.deserialize(&d.bytes);
                assert_eq!(st == fmi2OK, !s.is_null());
                if !s.is_null() {
                    d.inst.free_state(s);
                }
                st
            },
        },
        Row {
            name: "fmi2GetDirectionalDerivative",
            allowed: READABLE,
            expect: un,
            call: |i, _, _, _| {
                let (u, k) = (vr("vehicle[1].gap"), vr("ground.displacementLeft"));
                let (dk, mut du) = (1.0, 0.0);
                unsafe { (fmi().fmi2GetDirectionalDerivative)(i.c, &u, 1, &k, 1, &dk, &mut du) }
            },
        },
        Row {
            name: "fmi2SetRealInputDerivatives",
            allowed: SETTABLE,
            expect: ok,
            call: |i, _, _, _| i.set_derivative(vr("ground.displacementLeft"), 1, 0.01),
        },
        Row {
            name: "fmi2GetRealOutputDerivatives",
            allowed: &[StepComplete, StepFailed, Terminated, Error],
            expect: un,
            call: |i, _, _, _| {
                let (r, o, mut x) = (vr("vehicle[1].gap"), 1, 0.0);
                unsafe { (fmi().fmi2GetRealOutputDerivatives)(i.c, &r, 1, &o, &mut x) }
            },
        },
        Row { name: "fmi2DoStep", allowed: &[StepComplete], expect: ok, call: |i, t, _, _| i.step(t, H) },
        // Allowed only in stepInProgress, which this synchronous FMU never enters.
        Row {
            name: "fmi2CancelStep",
            allowed: &[],
            expect: un,
            call: |i, _, _, _| unsafe { (fmi().fmi2CancelStep)(i.c) },
        },
        Row {
            name: "fmi2GetStatus",
            allowed: STATUS,
            expect: ok,
            call: |i, _, _, s| {
                let (st, v) = i.status();
                if st == fmi2OK {
                    let expected = if s == StepFailed { fmi2Discard } else { fmi2OK };
                    assert_eq!(v, expected, "fmi2DoStepStatus in {s:?}");
                }
                st
            },
        },
        Row {
            name: "fmi2GetRealStatus",
            allowed: STATUS,
            expect: ok,
            call: |i, t, _, _| {
                let (st, v) = i.last_successful_time();
                if st == fmi2OK {
                    assert_eq!(v, t);
                }
                st
            },
        },
        // No Integer status exists; fmi2PendingStatus needs an asynchronous step: fmi2Discard.
        Row {
            name: "fmi2GetIntegerStatus",
            allowed: STATUS,
            expect: discard,
            call: |i, _, _, _| {
                let mut v: c_int = 0;
                unsafe { (fmi().fmi2GetIntegerStatus)(i.c, fmi2DoStepStatus, &mut v) }
            },
        },
        Row {
            name: "fmi2GetBooleanStatus",
            allowed: STATUS,
            expect: ok,
            call: |i, _, _, _| {
                let mut v = -1;
                let st = unsafe { (fmi().fmi2GetBooleanStatus)(i.c, fmi2Terminated, &mut v) };
                if st == fmi2OK {
                    assert_eq!(v, fmi2False);
                }
                st
            },
        },
        Row {
            name: "fmi2GetStringStatus",
            allowed: STATUS,
            expect: discard,
            call: |i, _, _, _| {
                let mut v: fmi2String = ptr::null();
                unsafe { (fmi().fmi2GetStringStatus)(i.c, fmi2PendingStatus, &mut v) }
            },
        },
        // Model Exchange: not provided by this Co-Simulation FMU.
        Row {
            name: "fmi2EnterEventMode",
            allowed: ANY,
            expect: un,
            call: |i, _, _, _| unsafe { (fmi().fmi2EnterEventMode)(i.c) },
        },
        Row {
            name: "fmi2NewDiscreteStates",
            allowed: ANY,
            expect: un,
            call: |i, _, _, _| unsafe {
                let mut e: fmi2EventInfo = std::mem::zeroed();
                (fmi().fmi2NewDiscreteStates)(i.c, &mut e)
            },
        },
        Row {
            name: "fmi2EnterContinuousTimeMode",
            allowed: ANY,
            expect: un,
            call: |i, _, _, _| unsafe { (fmi().fmi2EnterContinuousTimeMode)(i.c) },
        },
        Row {
            name: "fmi2CompletedIntegratorStep",
            allowed: ANY,
            expect: un,
            call: |i, _, _, _| unsafe {
                let (mut a, mut b) = (0, 0);
                (fmi().fmi2CompletedIntegratorStep)(i.c, fmi2True, &mut a, &mut b)
            },
        },
        Row {
            name: "fmi2SetTime",
            allowed: ANY,
            expect: un,
            call: |i, _, _, _| unsafe { (fmi().fmi2SetTime)(i.c, 0.0) },
        },
        Row {
            name: "fmi2SetContinuousStates",
            allowed: ANY,
            expect: un,
            call: |i, _, _, _| unsafe {
                let x = [0.0; 2];
                (fmi().fmi2SetContinuousStates)(i.c, x.as_ptr(), 2)
            },
        },
        Row {
            name: "fmi2GetDerivatives",
            allowed: ANY,
            expect: un,
            call: |i, _, _, _| unsafe {
                let mut x = [0.0; 2];
                (fmi().fmi2GetDerivatives)(i.c, x.as_mut_ptr(), 2)
            },
        },
        Row {
            name: "fmi2GetEventIndicators",
            allowed: ANY,
            expect: un,
            call: |i, _, _, _| unsafe {
                let mut x = [0.0; 2];
                (fmi().fmi2GetEventIndicators)(i.c, x.as_mut_ptr(), 2)
            },
        },
        Row {
            name: "fmi2GetContinuousStates",
            allowed: ANY,
            expect: un,
            call: |i, _, _, _| unsafe {
                let mut x = [0.0; 2];
                (fmi().fmi2GetContinuousStates)(i.c, x.as_mut_ptr(), 2)
            },
        },
        Row {
            name: "fmi2GetNominalsOfContinuousStates",
            allowed: ANY,
            expect: un,
            call: |i, _, _, _| unsafe {
                let mut x = [0.0; 2];
                (fmi().fmi2GetNominalsOfContinuousStates)(i.c, x.as_mut_ptr(), 2)
            },
        },
    ]
}

/// After a refused call: the instance is in the error state (a state-changing call is refused
/// as "not allowed in state error"), and fmi2Reset brings it back to a working instance.
fn assert_error_state_then_recover(i: &Inst, context: &str) {
    i.take_log();
    assert_eq!(unsafe { (fmi().fmi2EnterInitializationMode)(i.c) }, fmi2Error, "{context}");
    let e = i.last_error();
    assert!(e.contains("not allowed in state error"), "{context}: {e}");
    i.ok(i.reset());
    i.ok(i.setup(0.0, None));
    i.ok(unsafe { (fmi().fmi2EnterInitializationMode)(i.c) });
    i.ok(unsafe { (fmi().fmi2ExitInitializationMode)(i.c) });
    i.ok(i.step(0.0, H));
}

#[test]
fn every_function_in_every_state_follows_the_standard() {
    let donor = Donor::new();
    let rows = table_rows();
    // Every function of the ABI except the three without an instance is in the table.
    let mut names: Vec<&str> = rows.iter().map(|r| r.name).collect();
    names.extend(["fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2Instantiate", "fmi2FreeInstance"]);
    names.sort();
    let mut all: Vec<&str> = FUNCTION_NAMES.to_vec();
    all.sort();
    assert_eq!(names, all);

    let mut cases = 0;
    for row in &rows {
        for s in ALL {
            let (i, t) = in_state(s);
            let status = (row.call)(&i, t, &donor, s);
            let context = format!("{} in state {}", row.name, s.name());
            let log = i.take_log();
            let allowed = row.allowed.contains(&s);
            match (allowed, row.expect) {
                (true, Expect::Status(expected)) => {
                    assert_eq!(status, expected, "{context}: {log:?}");
                    assert!(log.iter().all(|r| r.status < fmi2Error.0), "{context}: {log:?}");
                }
                _ => {
                    assert_eq!(status, fmi2Error, "{context} must be refused: {log:?}");
                    let e = log.iter().rev().find(|r| r.status == fmi2Error.0).map(|r| r.message.clone());
                    let e = e.unwrap_or_else(|| panic!("{context}: no error logged"));
                    assert!(e.starts_with(&format!("{}: ", row.name)), "{context}: {e}");
                    if row.expect != Expect::Unsupported {
                        assert!(e.contains(&format!("not allowed in state {}", s.name())), "{context}: {e}");
                    }
                    let r = log.iter().rev().find(|r| r.status == fmi2Error.0).unwrap();
                    assert_eq!((r.category.as_str(), r.format.as_str()), ("logStatusError", "%s"));
                    assert_eq!(r.instance, i.name);
                    assert_error_state_then_recover(&i, &context);
                }
            }
            cases += 1;
        }
    }
    // The functions without an instance argument: any time, even with instances around.
    unsafe {
        assert_eq!(std::ffi::CStr::from_ptr((fmi().fmi2GetVersion)()).to_str(), Ok("2.0"));
        assert_eq!(std::ffi::CStr::from_ptr((fmi().fmi2GetTypesPlatform)()).to_str(), Ok("default"));
    }
    // fmi2FreeInstance in every state (also the ones above, on drop).
    for s in ALL {
        let (i, _) = in_state(s);
        drop(i);
    }
    println!("{cases} function/state cases");
}

#[test]
fn the_standard_sequence_reaches_each_state() {
    // instantiated -> initializationMode -> stepComplete -> stepFailed -> terminated, with the
    // status queries answering on the way; then reset and run again.
    let (i, _) = in_state(StepFailed);
    let (st, status) = i.status();
    assert_eq!((st, status), (fmi2OK, fmi2Discard));
    let (st, t) = i.last_successful_time();
    assert_eq!(st, fmi2OK);
    assert!(t > H && t < H + 1.0, "last successful time {t}");
    i.ok(i.terminate());
    let mut terminated = -1;
    i.ok(unsafe { (fmi().fmi2GetBooleanStatus)(i.c, fmi2Terminated, &mut terminated) });
    assert_eq!(terminated, fmi2False, "the model did not ask to terminate");
    i.ok(i.reset());
    assert_eq!(i.step(0.0, H), fmi2Error, "after reset the instance is instantiated again");
}

/// A fresh instance in state `s` for one bad call; checks that the call is refused with a
/// message containing `needle`, then that the instance recovers.
fn refused(s: S, needle: &str, call: impl FnOnce(&Inst, f64) -> fmi2Status) {
    let (i, t) = in_state(s);
    let status = call(&i, t);
    assert_eq!(status, fmi2Error, "expected an error mentioning {needle:?}: {:?}", i.log());
    let e = i.last_error();
    assert!(e.contains(needle), "{e:?} should mention {needle:?}");
    assert_error_state_then_recover(&i, needle);
}

#[test]
fn null_pointers_with_counts_are_errors() {
    let f = fmi();
    let r = vr("vehicle[1].gap");
    let input = vr("ground.displacementLeft");
    let (mut x, mut n, mut k, mut b) = (0.0, 0usize, 0 as c_int, 0 as fmi2Boolean);
    unsafe {
        refused(StepComplete, "vr[] is NULL", |i, _| (f.fmi2GetReal)(i.c, ptr::null(), 1, &mut x));
        refused(StepComplete, "value[] is NULL", |i, _| (f.fmi2GetReal)(i.c, &r, 1, ptr::null_mut()));
        let ri = vr("solver.iterations");
        refused(StepComplete, "vr[] is NULL", |i, _| (f.fmi2GetInteger)(i.c, ptr::null(), 3, &mut k));
        refused(StepComplete, "value[] is NULL", |i, _| (f.fmi2GetInteger)(i.c, &ri, 1, ptr::null_mut()));
        let rb = vr("control.constraints");
        refused(StepComplete, "vr[] is NULL", |i, _| (f.fmi2GetBoolean)(i.c, ptr::null(), 2, &mut b));
        refused(StepComplete, "value[] is NULL", |i, _| (f.fmi2GetBoolean)(i.c, &rb, 1, ptr::null_mut()));
        refused(StepComplete, "vr[] is NULL", |i, _| (f.fmi2GetString)(i.c, ptr::null(), 1, ptr::null_mut()));
        refused(StepComplete, "value[] is NULL", |i, _| (f.fmi2GetString)(i.c, &r, 1, ptr::null_mut()));
        refused(Instantiated, "vr[] is NULL", |i, _| (f.fmi2SetReal)(i.c, ptr::null(), 1, &x));
        refused(Instantiated, "value[] is NULL", |i, _| (f.fmi2SetReal)(i.c, &input, 1, ptr::null()));
        let seed = vr("track.seed");
        refused(Instantiated, "vr[] is NULL", |i, _| (f.fmi2SetInteger)(i.c, ptr::null(), 1, &k));
        refused(Instantiated, "value[] is NULL", |i, _| (f.fmi2SetInteger)(i.c, &seed, 1, ptr::null()));
        refused(Instantiated, "vr[] is NULL", |i, _| (f.fmi2SetBoolean)(i.c, ptr::null(), 1, &b));
        refused(Instantiated, "value[] is NULL", |i, _| (f.fmi2SetBoolean)(i.c, &rb, 1, ptr::null()));
        refused(Instantiated, "vr[] is NULL", |i, _| (f.fmi2SetString)(i.c, ptr::null(), 1, ptr::null()));
        refused(Instantiated, "value[] is NULL", |i, _| (f.fmi2SetString)(i.c, &r, 1, ptr::null()));
        let one = 1 as c_int;
        refused(StepComplete, "vr[] is NULL", |i, _| {
            (f.fmi2SetRealInputDerivatives)(i.c, ptr::null(), 1, &one, &x)
        });
        refused(StepComplete, "order[] is NULL", |i, _| {
            (f.fmi2SetRealInputDerivatives)(i.c, &input, 1, ptr::null(), &x)
        });
        refused(StepComplete, "value[] is NULL", |i, _| {
            (f.fmi2SetRealInputDerivatives)(i.c, &input, 1, &one, ptr::null())
        });
        refused(StepComplete, "vr[] is NULL", |i, _| {
            (f.fmi2GetRealOutputDerivatives)(i.c, ptr::null(), 1, &one, &mut x)
        });
        refused(Instantiated, "categories is NULL", |i, _| {
            (f.fmi2SetDebugLogging)(i.c, fmi2True, 2, ptr::null())
        });
        let cats = [c"logEvents".as_ptr(), ptr::null()];
        refused(Instantiated, "NULL", |i, _| (f.fmi2SetDebugLogging)(i.c, fmi2True, 2, cats.as_ptr()));
        let cats = [c"logNothing".as_ptr()];
        refused(Instantiated, "unknown log category", |i, _| {
            (f.fmi2SetDebugLogging)(i.c, fmi2True, 1, cats.as_ptr())
        });
        refused(StepComplete, "FMUstate is NULL", |i, _| (f.fmi2GetFMUstate)(i.c, ptr::null_mut()));
        refused(StepComplete, "FMUstate is NULL", |i, _| (f.fmi2SetFMUstate)(i.c, ptr::null_mut()));
        refused(StepComplete, "FMUstate is NULL", |i, _| (f.fmi2FreeFMUstate)(i.c, ptr::null_mut()));
        refused(StepComplete, "FMUstate is NULL", |i, _| {
            (f.fmi2SerializedFMUstateSize)(i.c, ptr::null_mut(), &mut n)
        });
        refused(StepComplete, "size is NULL", |i, _| {
            let s = i.get_state();
            let st = (f.fmi2SerializedFMUstateSize)(i.c, s, ptr::null_mut());
            i.free_state(s);
            st
        });
        refused(StepComplete, "serializedState is NULL", |i, _| {
            let s = i.get_state();
            let bytes = i.serialize(s);
            let st = (f.fmi2SerializeFMUstate)(i.c, s, ptr::null_mut(), bytes.len());
            i.free_state(s);
            st
        });
        refused(StepComplete, "serializedState is NULL", |i, _| {
            let mut s = ptr::null_mut();
            (f.fmi2DeSerializeFMUstate)(i.c, ptr::null(), 100, &mut s)
        });
        refused(StepComplete, "FMUstate is NULL", |i, _| {
            let s = i.get_state();
            let bytes = i.serialize(s);
            i.free_state(s);
            (f.fmi2DeSerializeFMUstate)(i.c, bytes.as_ptr().cast(), bytes.len(), ptr::null_mut())
        });
        refused(StepComplete, "value is NULL", |i, _| {
            (f.fmi2GetStatus)(i.c, fmi2DoStepStatus, ptr::null_mut())
        });
        refused(StepComplete, "value is NULL", |i, _| {
            (f.fmi2GetRealStatus)(i.c, fmi2LastSuccessfulTime, ptr::null_mut())
        });
        refused(StepComplete, "value is NULL", |i, _| {
            (f.fmi2GetIntegerStatus)(i.c, fmi2DoStepStatus, ptr::null_mut())
        });
        refused(StepComplete, "value is NULL", |i, _| {
            (f.fmi2GetBooleanStatus)(i.c, fmi2Terminated, ptr::null_mut())
        });
        refused(StepComplete, "value is NULL", |i, _| {
            (f.fmi2GetStringStatus)(i.c, fmi2PendingStatus, ptr::null_mut())
        });
        // Misaligned arrays.
        let raw = [0u64; 4];
        let odd = (raw.as_ptr() as *const u8).wrapping_add(1);
        refused(StepComplete, "misaligned", |i, _| (f.fmi2GetReal)(i.c, odd.cast(), 1, &mut x));
    }
}

#[test]
fn null_and_foreign_instance_pointers_are_errors_for_every_function() {
    let f = fmi();
    let mut junk = vec![0u64; 256];
    let foreign = junk.as_mut_ptr().cast();
    let donor = Donor::new();
    let (r, o) = (vr("vehicle[1].gap"), 1 as c_int);
    let (mut x, mut n, mut k) = (0.0, 0usize, 0 as c_int);
    for c in [ptr::null_mut(), foreign] {
        unsafe {
            let mut s = donor.state();
            let statuses = [
                (f.fmi2SetDebugLogging)(c, fmi2True, 0, ptr::null()),
                (f.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
                (f.fmi2EnterInitializationMode)(c),
                (f.fmi2ExitInitializationMode)(c),
                (f.fmi2Terminate)(c),
                (f.fmi2Reset)(c),
                (f.fmi2GetReal)(c, &r, 1, &mut x),
                (f.fmi2GetInteger)(c, &r, 1, &mut k),
                (f.fmi2GetBoolean)(c, &r, 1, &mut k),
                (f.fmi2GetString)(c, &r, 1, &mut ptr::null()),
                (f.fmi2SetReal)(c, &r, 1, &x),
                (f.fmi2SetInteger)(c, &r, 1, &k),
                (f.fmi2SetBoolean)(c, &r, 1, &k),
                (f.fmi2SetString)(c, &r, 1, &ptr::null()),
                (f.fmi2GetFMUstate)(c, &mut ptr::null_mut()),
                (f.fmi2SetFMUstate)(c, s),
                (f.fmi2FreeFMUstate)(c, &mut s),
                (f.fmi2SerializedFMUstateSize)(c, s, &mut n),
                (f.fmi2SerializeFMUstate)(c, s, donor.bytes.as_ptr().cast_mut().cast(), 0),
                (f.fmi2DeSerializeFMUstate)(
                    c,
                    donor.bytes.as_ptr().cast(),
                    donor.bytes.len(),
                    &mut ptr::null_mut(),
                ),
                (f.fmi2GetDirectionalDerivative)(c, &r, 1, &r, 1, &x, &mut x),
                (f.fmi2EnterEventMode)(c),
                (f.fmi2NewDiscreteStates)(c, ptr::null_mut()),
                (f.fmi2EnterContinuousTimeMode)(c),
                (f.fmi2CompletedIntegratorStep)(c, 0, &mut k, &mut k),
                (f.fmi2SetTime)(c, 0.0),
                (f.fmi2SetContinuousStates)(c, &x, 1),
                (f.fmi2GetDerivatives)(c, &mut x, 1),
                (f.fmi2GetEventIndicators)(c, &mut x, 1),
                (f.fmi2GetContinuousStates)(c, &mut x, 1),
                (f.fmi2GetNominalsOfContinuousStates)(c, &mut x, 1),
                (f.fmi2SetRealInputDerivatives)(c, &r, 1, &o, &x),
                (f.fmi2GetRealOutputDerivatives)(c, &r, 1, &o, &mut x),
                (f.fmi2DoStep)(c, 0.0, 0.01, 0),
                (f.fmi2CancelStep)(c),
                (f.fmi2GetStatus)(c, fmi2DoStepStatus, &mut fmi2Status(0)),
                (f.fmi2GetRealStatus)(c, fmi2LastSuccessfulTime, &mut x),
                (f.fmi2GetIntegerStatus)(c, fmi2DoStepStatus, &mut k),
                (f.fmi2GetBooleanStatus)(c, fmi2Terminated, &mut k),
                (f.fmi2GetStringStatus)(c, fmi2PendingStatus, &mut ptr::null()),
            ];
            assert_eq!(statuses.len(), FUNCTION_NAMES.len() - 4);
            for (j, st) in statuses.iter().enumerate() {
                assert_eq!(*st, fmi2Error, "call {j} with instance {c:?}");
            }
            (f.fmi2FreeInstance)(c);
            donor.inst.free_state(s);
        }
    }
    assert!(junk.iter().all(|w| *w == 0), "nothing was written through the foreign pointer");
    // A foreign FMU-state pointer is refused too.
    let (i, _) = in_state(StepComplete);
    assert_eq!(unsafe { (f.fmi2SetFMUstate)(i.c, foreign) }, fmi2Error);
    assert!(i.last_error().contains("not a live FMU state"), "{}", i.last_error());
}

#[test]
fn unknown_and_mistyped_value_references_are_errors() {
    let f = fmi();
    let gap = vr("vehicle[1].gap");
    let input = vr("ground.displacementLeft");
    let iterations = vr("solver.iterations");
    let (mut x, mut k, one) = (0.0, 0 as c_int, 1 as c_int);
    for bad in [unknown_vr(), unknown_vr() + 1000, u32::MAX] {
        let needle = format!("unknown value reference {bad}");
        unsafe {
            refused(StepComplete, &needle, |i, _| (f.fmi2GetReal)(i.c, &bad, 1, &mut x));
            refused(StepComplete, &needle, |i, _| (f.fmi2GetInteger)(i.c, &bad, 1, &mut k));
            refused(StepComplete, &needle, |i, _| (f.fmi2GetBoolean)(i.c, &bad, 1, &mut k));
            refused(StepComplete, &needle, |i, _| (f.fmi2GetString)(i.c, &bad, 1, &mut ptr::null()));
            refused(Instantiated, &needle, |i, _| (f.fmi2SetReal)(i.c, &bad, 1, &x));
            refused(Instantiated, &needle, |i, _| (f.fmi2SetInteger)(i.c, &bad, 1, &k));
            refused(Instantiated, &needle, |i, _| (f.fmi2SetBoolean)(i.c, &bad, 1, &k));
            refused(Instantiated, &needle, |i, _| (f.fmi2SetString)(i.c, &bad, 1, &c"x".as_ptr()));
            refused(StepComplete, &needle, |i, _| (f.fmi2SetRealInputDerivatives)(i.c, &bad, 1, &one, &x));
        }
    }
    unsafe {
        // Mistyped: the base type must match.
        refused(StepComplete, "is a Real variable, not Integer", |i, _| {
            (f.fmi2GetInteger)(i.c, &gap, 1, &mut k)
        });
        refused(StepComplete, "is a Integer variable, not Real", |i, _| {
            (f.fmi2GetReal)(i.c, &iterations, 1, &mut x)
        });
        refused(StepComplete, "not Boolean", |i, _| (f.fmi2GetBoolean)(i.c, &gap, 1, &mut k));
        refused(StepComplete, "not String", |i, _| (f.fmi2GetString)(i.c, &gap, 1, &mut ptr::null()));
        refused(Instantiated, "not Integer", |i, _| (f.fmi2SetInteger)(i.c, &input, 1, &k));
        // Causality: an output is never settable, a fixed parameter not after initialization.
        refused(Instantiated, "cannot be set", |i, _| i.set_real(gap, 0.1));
        refused(StepComplete, "cannot be set in state stepComplete", |i, _| {
            i.set_real(vr("train.speed"), 60.0)
        });
        refused(StepComplete, "not a continuous Real input", |i, _| i.set_derivative(gap, 1, 0.1));
        refused(StepComplete, "must be >= 1", |i, _| i.set_derivative(input, 0, 0.1));
        refused(StepComplete, "only 1", |i, _| i.set_derivative(input, 2, 0.1));
    }
    // All vrs are checked before any is set: a valid input followed by an unknown one leaves
    // the input as it was (readable in the error state).
    let (i, _) = in_state(StepComplete);
    i.ok(i.set_real(input, 0.002));
    let (vrs, values) = ([input, unknown_vr()], [0.5, 0.0]);
    assert_eq!(unsafe { (f.fmi2SetReal)(i.c, vrs.as_ptr(), 2, values.as_ptr()) }, fmi2Error);
    assert_eq!(i.get_real(input), Ok(0.002));
}

#[test]
fn a_literal_hash_in_a_log_message_is_written_twice() {
    // FMI 2.0 section 2.1.5: "#" is an escape character in the logger's message, since
    // #<Type><ValueReference># names a variable; this layer writes no such references.
    let guid = table().guid.clone();
    let odd = CString::new("http://example.org/x#1#/resources").unwrap();
    let r = Inst::try_new(Some("rail#1#car"), fmi2CoSimulation, Some(&guid), Some(&odd), true);
    assert!(r.inst.is_some());
    let warning = r.log.iter().find(|l| l.status == fmi2Warning.0).expect("a warning");
    assert!(warning.message.contains("http://example.org/x##1##/resources"), "{warning:?}");
    // The instance name is the logger's own argument, not message text: passed unchanged.
    assert!(r.log.iter().all(|l| l.instance == "rail#1#car"), "{:?}", r.log);
    assert!(r.log.iter().all(|l| l.message.split(|c| c != '#').all(|run| run.len() % 2 == 0)), "{:?}", r.log);
}

#[test]
fn instantiate_refuses_a_wrong_guid_type_or_arguments() {
    let guid = table().guid.clone();
    let uri = resource_uri();
    // Another GUID (one digit changed): NULL, and the logger says why.
    let mut other = guid.clone().into_bytes();
    let last = other.len() - 1;
    other[last] = if other[last] == b'0' { b'1' } else { b'0' };
    let other = String::from_utf8(other).unwrap();
    for bad in [other.as_str(), "", "{not-a-guid}"] {
        if bad == guid {
            continue;
        }
        let r = Inst::try_new(Some("guid"), fmi2CoSimulation, Some(bad), Some(&uri), false);
        assert!(r.inst.is_none(), "GUID {bad:?} accepted");
        let e = &r.log.last().expect("a message").message;
        assert!(e.contains("fmuGUID") && e.contains(&guid), "{e}");
    }
    let r = Inst::try_new(Some("guid"), fmi2CoSimulation, None, Some(&uri), false);
    assert!(r.inst.is_none() && r.log[0].message.contains("fmuGUID is NULL"));
    for t in [fmi2ModelExchange, fmi2Type(7), fmi2Type(-1)] {
        let r = Inst::try_new(Some("type"), t, Some(&guid), Some(&uri), false);
        assert!(r.inst.is_none());
        assert!(r.log[0].message.contains("Co-Simulation"), "{:?}", r.log);
    }
    for name in [None, Some("")] {
        let r = Inst::try_new(name, fmi2CoSimulation, Some(&guid), Some(&uri), false);
        assert!(r.inst.is_none());
        assert!(r.log[0].message.contains("instanceName"), "{:?}", r.log);
    }
    // No resources or a non-file URI: a warning (with logging on), and the instance works.
    let odd = CString::new("http://example.org/resources").unwrap();
    let r = Inst::try_new(Some("uri"), fmi2CoSimulation, Some(&guid), Some(&odd), true);
    assert!(r.log.iter().any(|l| l.status == fmi2Warning.0 && l.message.contains("not a local file URI")));
    let i = r.inst.unwrap();
    i.ok(i.setup(0.0, None));
    let r = Inst::try_new(Some("no uri"), fmi2CoSimulation, Some(&guid), None, false);
    assert!(r.inst.is_some());
    // NULL callbacks: NULL, no crash.
    let name = CString::new("cb").unwrap();
    let g = CString::new(guid.clone()).unwrap();
    let c = unsafe {
        (fmi().fmi2Instantiate)(name.as_ptr(), fmi2CoSimulation, g.as_ptr(), uri.as_ptr(), ptr::null(), 0, 0)
    };
    assert!(c.is_null());
    // A NULL logger inside the callbacks is allowed: the instance works and logs nothing.
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    let c = unsafe {
        (fmi().fmi2Instantiate)(name.as_ptr(), fmi2CoSimulation, g.as_ptr(), uri.as_ptr(), &functions, 0, 1)
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!((fmi().fmi2DoStep)(c, 0.0, 0.1, 0), fmi2Error);
        assert_eq!((fmi().fmi2Reset)(c), fmi2OK);
        (fmi().fmi2FreeInstance)(c);
    }
}

#[test]
fn bad_step_sizes_and_communication_points_are_errors() {
    for h in [0.0, -0.0, -H, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -f64::MIN_POSITIVE] {
        refused(StepComplete, "communicationStepSize must be finite and > 0", |i, t| i.step(t, h));
    }
    for dt in [0.5, -H, H / 2.0, 1e-6, f64::NAN, f64::INFINITY] {
        refused(StepComplete, "does not match the FMU time", |i, t| i.step(t + dt, H));
    }
    // Within the tolerance max(1e-6 h, 8 eps |t|) the point is accepted.
    let (i, t) = in_state(StepComplete);
    i.ok(i.step(t + 1e-9, H));
    // Beyond a defined stop time.
    let i = Inst::new("stop");
    i.ok(i.setup(0.0, Some(0.05)));
    i.ok(unsafe { (fmi().fmi2EnterInitializationMode)(i.c) });
    i.ok(unsafe { (fmi().fmi2ExitInitializationMode)(i.c) });
    i.ok(i.step(0.0, 0.05));
    assert_eq!(i.step(0.05, H), fmi2Error);
    assert!(i.last_error().contains("beyond stopTime"), "{}", i.last_error());
    // Bad experiments.
    for (start, stop) in [(f64::NAN, None), (f64::INFINITY, None), (1.0, Some(0.5)), (0.0, Some(f64::NAN))] {
        let i = Inst::new("experiment");
        assert_eq!(i.setup(start, stop), fmi2Error, "start {start}, stop {stop:?}");
    }
}
