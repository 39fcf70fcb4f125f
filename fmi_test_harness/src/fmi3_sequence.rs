//! Random FMI 3.0 call sequences: an interpreter that turns a byte string into FMI 3.0 calls
//! on one instance (re-created on demand) with valid, borderline and invalid arguments, and
//! follows the FMI 3.0 Co-Simulation state machine beside the FMU to check every status.
//! Shared by the cargo-fuzz target `fmi3_sequence` (libFuzzer chooses the bytes) and the seeded
//! CI test `fmu_build/tests/reliability_fmi3.rs` (SplitMix64 chooses them).
//!
//! Invariants: nothing crashes, hangs or panics; no status is fmi3Fatal; a call the state
//! machine forbids, a bad pointer, an unknown value reference or a value outside [min, max]
//! returns fmi3Error with a logged message and the instance is then in Terminated (where
//! fmi3DoStep is refused until fmi3Reset or fmi3SetFMUState); fmi3DoStep's lastSuccessfulTime
//! is in [t, t + h] and equals the `time` variable afterwards; a discarded step leaves every
//! Float64 (`time` too) as it was before the call; a restored FMU state gives every
//! Float64 bit for bit; after fmi3OK steps every Float64 output is finite.
//!
//! Bounds on work: step sizes are at most 2 s and `solver.timeStep` is never set.

use crate::fmi3::{log_errors_only, Functions, Log};
use fmi3_export::ffi::*;
use fmi3_export::fmu_model::{Causality, Interface, VarType, Variability};
use std::ffi::{c_void, CString};
use std::path::Path;
use std::ptr;

/// The tracked state of the instance (the standard's, as this FMU reaches it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    Step,
    Terminated,
}

/// One variable as the interpreter sees it.
struct Var {
    vr: u32,
    var_type: VarType,
    causality: Causality,
    variability: Variability,
    /// Settable in Instantiated (initial exact/approx or an input).
    settable_before_init: bool,
    /// Settable in Initialization Mode (initial exact or an input).
    settable_in_init: bool,
    min: f64,
    max: f64,
    name: String,
}

/// What the interpreter needs to know about the model.
pub struct Model {
    token: CString,
    resources: CString,
    vars: Vec<Var>,
    time_vr: u32,
    unknown: u32,
}

impl Model {
    /// The model of `iface` (the FMI 3.0 interface, with `time`), with its resources folder.
    pub fn from_interface(iface: &Interface, resources: &Path) -> Model {
        let vars: Vec<Var> = iface
            .variables()
            .iter()
            .filter(|v| v.name != "solver.timeStep")
            .map(|v| {
                let initial = v.effective_initial();
                use fmi3_export::fmu_model::Initial;
                let input = v.causality == Causality::Input;
                let not_constant = v.variability != Variability::Constant;
                Var {
                    vr: v.value_reference,
                    var_type: v.var_type,
                    causality: v.causality,
                    variability: v.variability,
                    settable_before_init: not_constant
                        && (input || matches!(initial, Some(Initial::Exact | Initial::Approx))),
                    settable_in_init: not_constant && (input || initial == Some(Initial::Exact)),
                    min: v.min.and_then(|m| m.as_f64()).unwrap_or(f64::NEG_INFINITY),
                    max: v.max.and_then(|m| m.as_f64()).unwrap_or(f64::INFINITY),
                    name: v.name.clone(),
                }
            })
            .collect();
        let time_vr =
            iface.variables().iter().find(|v| v.causality == Causality::Independent).unwrap().value_reference;
        let unknown = iface.variables().iter().map(|v| v.value_reference).max().unwrap_or(0) + 1000;
        Model {
            token: CString::new(fmi3_export::instantiation_token(iface)).unwrap(),
            resources: CString::new(format!("{}/", resources.display())).unwrap(),
            vars,
            time_vr,
            unknown,
        }
    }

    fn settable(&self, v: &Var, phase: Phase) -> bool {
        v.vr != self.time_vr
            && match phase {
                Phase::Instantiated => v.settable_before_init,
                Phase::Initialization => v.settable_in_init,
                Phase::Step => {
                    v.causality == Causality::Input
                        || (v.causality == Causality::Parameter && v.variability == Variability::Tunable)
                }
                Phase::Terminated => false,
            }
    }
}

/// The bytes a sequence is made of, read front to back (zeros after the end).
struct Bytes<'a> {
    data: &'a [u8],
}

impl Bytes<'_> {
    fn u8(&mut self) -> u8 {
        match self.data.split_first() {
            Some((b, rest)) => {
                self.data = rest;
                *b
            }
            None => 0,
        }
    }
    fn pick<'t, T>(&mut self, items: &'t [T]) -> &'t T {
        &items[usize::from(self.u8()) % items.len()]
    }
}

/// The instance under test and what the interpreter expects of it.
struct Tracked<'f> {
    f: &'f Functions,
    c: fmi3Instance,
    log: Box<Log>,
    phase: Phase,
    time: f64,
    /// An FMU state, the Float64 values and the phase it was taken with.
    saved: Option<(fmi3FMUState, Vec<u64>, Phase)>,
}

impl Tracked<'_> {
    /// Asserts `status` and, for fmi3Error, that it was logged and the instance is now Terminated.
    #[track_caller]
    fn expect(&mut self, what: &str, status: fmi3Status, allowed: &[fmi3Status]) {
        assert!(
            allowed.contains(&status),
            "{what}: status {} not in {allowed:?}; log: {:?}",
            status.0,
            self.log.records().last()
        );
        if status == fmi3Error {
            let logged = self.log.take();
            assert!(
                logged.iter().any(|r| r.status == fmi3Error.0
                    && r.category == "logStatusError"
                    && !r.message.is_empty()),
                "{what}: fmi3Error without a message"
            );
            self.phase = Phase::Terminated;
        }
    }

    /// The values of `vrs` as bits, or `None` (and the instance Terminated) if the model
    /// refuses one of them now.
    fn try_float64_bits(&mut self, vrs: &[u32]) -> Option<Vec<u64>> {
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: both arrays have `vrs.len()` elements.
        let st =
            unsafe { (self.f.fmi3GetFloat64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), vrs.len()) };
        self.expect("fmi3GetFloat64", st, &[fmi3OK, fmi3Error]);
        (st == fmi3OK).then(|| out.iter().map(|x| x.to_bits()).collect())
    }

    /// The values of `vrs` as bits, which must be readable now.
    fn float64_bits(&self, vrs: &[u32]) -> Vec<u64> {
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: both arrays have `vrs.len()` elements.
        let st =
            unsafe { (self.f.fmi3GetFloat64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), vrs.len()) };
        assert_eq!(st, fmi3OK);
        out.iter().map(|x| x.to_bits()).collect()
    }
}

fn instantiate(f: &Functions, model: &Model, token: &CString) -> (fmi3Instance, Box<Log>) {
    let log = Box::new(Log::default());
    // SAFETY: valid strings alive across the call; the log outlives the instance.
    let c = unsafe {
        (f.fmi3InstantiateCoSimulation)(
            c"sequence".as_ptr().cast(),
            token.as_ptr().cast(),
            model.resources.as_ptr().cast(),
            false,
            false,
            false,
            false,
            ptr::null(),
            0,
            log.environment(),
            Log::callback(),
            None,
        )
    };
    (c, log)
}

/// Runs the sequence `data` against the FMU's functions `f`; returns the number of calls.
///
/// # Safety
/// `f` must be the FMI 3.0 functions of an FMU built with fmi3_export for `model`'s interface.
pub unsafe fn run(f: &Functions, model: &Model, data: &[u8]) -> usize {
    let mut bytes = Bytes { data };
    let (c, log) = instantiate(f, model, &model.token);
    assert!(!c.is_null(), "instantiation with valid arguments failed: {:?}", log.records());
    // Instantiated with loggingOn = false, which silences every category: hear the errors.
    assert_eq!(unsafe { log_errors_only(f, c) }, fmi3OK);
    let mut t = Tracked { f, c, log, phase: Phase::Instantiated, time: 0.0, saved: None };
    let outputs: Vec<u32> = model
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Output && v.var_type == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let all_reals: Vec<u32> =
        model.vars.iter().filter(|v| v.var_type == VarType::Real).map(|v| v.vr).collect();
    let mut calls = 0;
    while !bytes.data.is_empty() && calls < 400 {
        calls += 1;
        let op = bytes.u8() % 14;
        let phase = t.phase;
        let readable = phase != Phase::Instantiated;
        match op {
            0 => {
                // EnterInitializationMode with a valid or an impossible experiment.
                let (start, stop) =
                    *bytes.pick(&[(0.0, None), (0.0, Some(10.0)), (1.0, Some(0.5)), (f64::NAN, None)]);
                let st = unsafe {
                    (f.fmi3EnterInitializationMode)(
                        t.c,
                        false,
                        0.0,
                        start,
                        stop.is_some(),
                        stop.unwrap_or(0.0),
                    )
                };
                let valid = start == 0.0;
                if phase == Phase::Instantiated && valid {
                    t.expect("fmi3EnterInitializationMode", st, &[fmi3OK, fmi3Error]);
                    if st == fmi3OK {
                        t.phase = Phase::Initialization;
                        t.time = start;
                    }
                } else {
                    t.expect("fmi3EnterInitializationMode", st, &[fmi3Error]);
                }
            }
            1 => {
                let st = unsafe { (f.fmi3ExitInitializationMode)(t.c) };
                if phase == Phase::Initialization {
                    // The model may refuse a parameter combination the sequence set.
                    t.expect("fmi3ExitInitializationMode", st, &[fmi3OK, fmi3Error]);
                    if st == fmi3OK {
                        t.phase = Phase::Step;
                    }
                } else {
                    t.expect("fmi3ExitInitializationMode", st, &[fmi3Error]);
                }
            }
            2 | 3 => {
                let h = *bytes.pick(&[0.005, 0.01, 0.1, 0.0123, 2.0, 0.0, -0.01, f64::NAN, f64::INFINITY]);
                let offset = *bytes.pick(&[0.0, 0.0, 0.0, 1e-3]);
                let start = t.time + offset;
                let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
                let valid = phase == Phase::Step && offset == 0.0 && h > 0.0 && h.is_finite();
                let before = if valid { t.float64_bits(&all_reals) } else { Vec::new() };
                let st = unsafe {
                    (f.fmi3DoStep)(t.c, start, h, true, &mut event, &mut terminate, &mut early, &mut last)
                };
                if valid {
                    t.expect("fmi3DoStep", st, &[fmi3OK, fmi3Discard, fmi3Error]);
                    if st == fmi3Discard {
                        // FMI 3.0 section 4.2.1: "the FMU is in the same state as before the call".
                        assert_eq!(last, start, "lastSuccessfulTime of a discarded step");
                        assert_eq!(t.float64_bits(&all_reals), before, "a discarded step changed a value");
                    }
                    if st == fmi3OK || st == fmi3Discard {
                        assert!(!event && !early);
                        assert!(
                            last >= start && last <= start + h,
                            "lastSuccessfulTime {last} outside [{start}, {}]",
                            start + h
                        );
                        if st == fmi3OK {
                            assert_eq!(last, start + h);
                            for (vr, bits) in outputs.iter().zip(t.float64_bits(&outputs)) {
                                assert!(
                                    f64::from_bits(bits).is_finite(),
                                    "output {vr} not finite after fmi3OK"
                                );
                            }
                        }
                        t.time = last;
                        assert_eq!(
                            t.float64_bits(&[model.time_vr])[0],
                            last.to_bits(),
                            "time after fmi3DoStep"
                        );
                    }
                } else {
                    t.expect("fmi3DoStep", st, &[fmi3Error]);
                }
            }
            4 | 5 => {
                let v = bytes.pick(&model.vars);
                let value = match bytes.u8() % 6 {
                    0 => f64::NAN,
                    1 => v.max + 1.0,
                    2 => v.min - 1.0,
                    _ if v.min.is_finite() && v.max.is_finite() => {
                        v.min + (v.max - v.min) * f64::from(bytes.u8()) / 255.0
                    }
                    _ => f64::from(bytes.u8()) * 1e-3,
                };
                let within = |x: f64| x.is_finite() && x >= v.min && x <= v.max;
                let (st, in_range) = match v.var_type {
                    VarType::Real => (unsafe { (f.fmi3SetFloat64)(t.c, &v.vr, 1, &value, 1) }, within(value)),
                    VarType::Integer => {
                        // `as` saturates (NaN gives 0): the check is on the integer sent.
                        let x = value.round() as i32;
                        (unsafe { (f.fmi3SetInt32)(t.c, &v.vr, 1, &x, 1) }, within(f64::from(x)))
                    }
                    VarType::Boolean => {
                        let b = value > 0.5;
                        (unsafe { (f.fmi3SetBoolean)(t.c, &v.vr, 1, &b, 1) }, true)
                    }
                };
                let writable = matches!(phase, Phase::Instantiated | Phase::Initialization | Phase::Step);
                if writable && model.settable(v, phase) && in_range {
                    // The model may refuse a value its own rules forbid (e.g. a parameter change).
                    t.expect(&format!("set {}", v.name), st, &[fmi3OK, fmi3Error]);
                } else {
                    t.expect(&format!("set {}", v.name), st, &[fmi3Error]);
                }
            }
            6 => {
                let n = usize::from(bytes.u8() % 4) + 1;
                let vrs: Vec<u32> = (0..n).map(|_| *bytes.pick(&all_reals)).collect();
                let mut out = vec![0.0; n];
                let st = unsafe { (f.fmi3GetFloat64)(t.c, vrs.as_ptr(), n, out.as_mut_ptr(), n) };
                // The model may refuse an output it has not computed yet (Initialization Mode).
                t.expect("fmi3GetFloat64", st, if readable { &[fmi3OK, fmi3Error] } else { &[fmi3Error] });
            }
            7 => {
                // Hostile arguments: NULL arrays with n > 0, a wrong nValues, an unknown or a
                // mistyped value reference, a Float32 access. Always fmi3Error.
                let mut out = [0.0f64; 4];
                let vr = model.time_vr;
                let st = match bytes.u8() % 5 {
                    0 => unsafe { (f.fmi3GetFloat64)(t.c, ptr::null(), 3, out.as_mut_ptr(), 3) },
                    1 => unsafe { (f.fmi3GetFloat64)(t.c, &vr, 1, ptr::null_mut(), 1) },
                    2 => unsafe { (f.fmi3GetFloat64)(t.c, &vr, 1, out.as_mut_ptr(), 2) },
                    3 => unsafe { (f.fmi3GetFloat64)(t.c, &model.unknown, 1, out.as_mut_ptr(), 1) },
                    _ => {
                        let mut x = 0.0f32;
                        unsafe { (f.fmi3GetFloat32)(t.c, &vr, 1, &mut x, 1) }
                    }
                };
                t.expect("hostile fmi3GetFloat64", st, &[fmi3Error]);
            }
            8 => {
                // A foreign instance pointer: refused, the real instance untouched.
                let mut fake = [0u64; 16];
                let st = unsafe {
                    (f.fmi3DoStep)(
                        fake.as_mut_ptr().cast::<c_void>(),
                        0.0,
                        0.01,
                        true,
                        &mut false,
                        &mut false,
                        &mut false,
                        &mut 0.0,
                    )
                };
                assert_eq!(st, fmi3Error);
                let st = unsafe { (f.fmi3Terminate)(ptr::null_mut()) };
                assert_eq!(st, fmi3Error);
            }
            9 => {
                // Save an FMU state (through its serialized bytes) and the Float64 values.
                let values = if readable { t.try_float64_bits(&all_reals) } else { None };
                if let Some(values) = values {
                    if let Some((mut old, _, _)) = t.saved.take() {
                        assert_eq!(unsafe { (f.fmi3FreeFMUState)(t.c, &mut old) }, fmi3OK);
                    }
                    let mut s: fmi3FMUState = ptr::null_mut();
                    t.expect("fmi3GetFMUState", unsafe { (f.fmi3GetFMUState)(t.c, &mut s) }, &[fmi3OK]);
                    let mut n = 0usize;
                    t.expect("size", unsafe { (f.fmi3SerializedFMUStateSize)(t.c, s, &mut n) }, &[fmi3OK]);
                    let mut buffer = vec![0u8; n];
                    t.expect(
                        "serialize",
                        unsafe { (f.fmi3SerializeFMUState)(t.c, s, buffer.as_mut_ptr(), n) },
                        &[fmi3OK],
                    );
                    assert_eq!(unsafe { (f.fmi3FreeFMUState)(t.c, &mut s) }, fmi3OK);
                    let mut restored: fmi3FMUState = ptr::null_mut();
                    t.expect(
                        "deserialize",
                        unsafe { (f.fmi3DeserializeFMUState)(t.c, buffer.as_ptr(), n, &mut restored) },
                        &[fmi3OK],
                    );
                    t.saved = Some((restored, values, phase));
                }
            }
            10 => {
                // Restore the saved state: the same Float64 values, bit for bit, and the phase
                // and time it was taken in.
                if let Some((s, values, saved_phase)) = &t.saved {
                    let st = unsafe { (f.fmi3SetFMUState)(t.c, *s) };
                    assert_eq!(st, fmi3OK);
                    let now = t.float64_bits(&all_reals);
                    assert_eq!(&now, values, "a restored FMU state gives other values");
                    t.time = f64::from_bits(t.float64_bits(&[model.time_vr])[0]);
                    t.phase = *saved_phase;
                }
            }
            11 => {
                let st = unsafe { (f.fmi3Terminate)(t.c) };
                if phase == Phase::Step {
                    t.expect("fmi3Terminate", st, &[fmi3OK]);
                    t.phase = Phase::Terminated;
                } else {
                    t.expect("fmi3Terminate", st, &[fmi3Error]);
                }
            }
            12 => {
                let st = unsafe { (f.fmi3Reset)(t.c) };
                t.expect("fmi3Reset", st, &[fmi3OK]);
                t.phase = Phase::Instantiated;
                t.time = 0.0;
            }
            _ => {
                // A function this FMU does not offer: fmi3Error with a message, in any state.
                let mut n = 0usize;
                let st = match bytes.u8() % 5 {
                    0 => unsafe { (f.fmi3EnterEventMode)(t.c) },
                    1 => unsafe { (f.fmi3GetNumberOfContinuousStates)(t.c, &mut n) },
                    2 => unsafe { (f.fmi3EnterConfigurationMode)(t.c) },
                    3 => unsafe { (f.fmi3SetTime)(t.c, 1.0) },
                    _ => unsafe { (f.fmi3EnterStepMode)(t.c) },
                };
                t.expect("unsupported function", st, &[fmi3Error]);
            }
        }
        assert!(t.log.records().iter().all(|r| r.status != fmi3Fatal.0), "a fatal error was logged");
    }
    if let Some((mut s, _, _)) = t.saved.take() {
        assert_eq!(unsafe { (f.fmi3FreeFMUState)(t.c, &mut s) }, fmi3OK);
    }
    unsafe { (f.fmi3FreeInstance)(t.c) };
    calls
}
