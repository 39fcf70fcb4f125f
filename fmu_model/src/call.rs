//! The bookkeeping of an FMU instance that every FMI version does alike: why a call failed,
//! panic text, the per-category log switches, the causality rules for setters, the value
//! checks against the table, and the checks of an experiment and of a communication step.
//! The FMI layers keep what differs by standard (statuses, state machines, C types) and map
//! their states onto the few distinctions made here.

use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::{
    Causality, Experiment, Initial, Interface, LogCategory, ModelError, VarType, Variability, Variable,
};

/// Why a call failed: an FMI layer reports it as its Error status, or as Fatal when `fatal`.
#[derive(Debug)]
pub struct Failure {
    /// The instance cannot go on (the Fatal status).
    pub fatal: bool,
    /// What went wrong, for the importer's log.
    pub message: String,
}

/// A failure reported with the Error status.
pub fn error(message: impl Into<String>) -> Failure {
    Failure { fatal: false, message: message.into() }
}

impl From<ModelError> for Failure {
    fn from(e: ModelError) -> Self {
        Failure { fatal: e.category == LogCategory::Fatal, message: e.message }
    }
}

/// Text of a panic payload.
pub fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "non-string panic payload".into()
    }
}

/// An FMI function as the state check sees it: its name and the states it may be called in,
/// a bit set over the standard's state machine (each layer gives its states their bits).
#[derive(Debug, Clone, Copy)]
pub struct Function {
    /// The function's name in the standard, e.g. `fmi2DoStep`.
    pub name: &'static str,
    allowed: u8,
}

impl Function {
    /// Function `name`, callable in the states of the bit set `allowed`.
    pub const fn new(name: &'static str, allowed: u8) -> Self {
        Self { name, allowed }
    }

    /// Whether the function may be called in the state with bit `state`.
    pub fn allows(self, state: u8) -> bool {
        self.allowed & state != 0
    }

    /// Refuses a call in `state` (bit and name) unless it is allowed there; `states` lists
    /// every state of the machine (bit, name) to tell the importer where it is allowed.
    pub fn check_state(self, state: (u8, &str), states: &[(u8, &str)]) -> Result<(), Failure> {
        if self.allows(state.0) {
            return Ok(());
        }
        let names: Vec<&str> =
            states.iter().filter(|(bit, _)| self.allows(*bit)).map(|(_, name)| *name).collect();
        let allowed = if names.is_empty() { "none".to_string() } else { names.join(", ") };
        Err(error(format!("not allowed in state {} (allowed in: {allowed})", state.1)))
    }
}

/// Runs model code so that a panic becomes a failure of the call instead of unwinding into C.
pub fn contain_panic<T>(body: impl FnOnce() -> Result<T, Failure>) -> Result<T, Failure> {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(result) => result,
        Err(payload) => Err(error(format!("panic in model code: {}", panic_message(&*payload)))),
    }
}

/// Which log categories are switched on (`SetDebugLogging`).
#[derive(Debug, Clone, Copy)]
pub struct LogSwitches {
    on: [bool; LogCategory::ALL.len()],
}

impl LogSwitches {
    /// With `logging_on` every category is on; otherwise only errors and fatal errors, which
    /// an importer should always hear about.
    pub fn new(logging_on: bool) -> Self {
        let mut on = [logging_on; LogCategory::ALL.len()];
        on[LogCategory::Error.index()] = true;
        on[LogCategory::Fatal.index()] = true;
        Self { on }
    }

    /// Every category on, or every one off.
    pub fn uniform(on: bool) -> Self {
        Self { on: [on; LogCategory::ALL.len()] }
    }

    /// Whether `category` is on.
    pub fn is_on(&self, category: LogCategory) -> bool {
        self.on[category.index()]
    }

    /// Switches every category (no names given) or the named ones; a `None` name stands for
    /// a NULL or non-UTF-8 name from C. Nothing changes if any name is refused.
    pub fn switch(&mut self, on: bool, categories: &[Option<&str>]) -> Result<(), Failure> {
        if categories.is_empty() {
            self.on = [on; LogCategory::ALL.len()];
            return Ok(());
        }
        let mut picked = Vec::with_capacity(categories.len());
        for name in categories {
            let name = name.ok_or_else(|| error("a category name is NULL or not UTF-8"))?;
            picked.push(LogCategory::from_name(name).ok_or_else(|| {
                let known: Vec<&str> = LogCategory::ALL.iter().map(|c| c.name()).collect();
                error(format!("unknown log category \"{name}\" (known: {})", known.join(", ")))
            })?);
        }
        for c in picked {
            self.on[c.index()] = on;
        }
        Ok(())
    }
}

/// The states that the causality rules for setting a variable tell apart (FMI 2.0 section
/// 2.2.7, FMI 3.0 section 2.4.7: the same rules for the causalities the table has).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SettingPhase {
    /// After instantiation, before initialization.
    Instantiated,
    /// Initialization mode.
    Initialization,
    /// Between communication steps (FMI 2.0 stepComplete, FMI 3.0 Step Mode).
    Stepping,
    /// Any other state: nothing may be set.
    Closed,
}

/// Whether the standard allows setting `v` in `phase`.
pub fn settable(v: &Variable, phase: SettingPhase) -> bool {
    let not_constant = v.variability != Variability::Constant;
    let initial = v.effective_initial();
    match phase {
        SettingPhase::Instantiated => {
            not_constant
                && (v.causality == Causality::Input
                    || matches!(initial, Some(Initial::Exact | Initial::Approx)))
        }
        SettingPhase::Initialization => {
            not_constant && (v.causality == Causality::Input || initial == Some(Initial::Exact))
        }
        SettingPhase::Stepping => {
            v.causality == Causality::Input
                || (v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        }
        SettingPhase::Closed => false,
    }
}

/// The variable `vr` of `iface`, which must have base type `t`; `type_name` names base types
/// as the standard does in messages.
pub fn typed_variable(
    iface: &Interface,
    vr: u32,
    t: VarType,
    type_name: fn(VarType) -> &'static str,
) -> Result<&Variable, Failure> {
    let v = iface.variable(vr).ok_or_else(|| error(format!("unknown value reference {vr}")))?;
    if v.var_type != t {
        return Err(error(format!(
            "value reference {vr} (\"{}\") is a {} variable, not {}",
            v.name,
            type_name(v.var_type),
            type_name(t)
        )));
    }
    Ok(v)
}

/// Refuses setting `v` unless `allowed` (the causality rules in state `state_name`), and a
/// `value` outside its bounds.
pub fn check_set(v: &Variable, allowed: bool, state_name: &str, value: Option<f64>) -> Result<(), Failure> {
    if !allowed {
        return Err(error(format!(
            "\"{}\" (causality {:?}, variability {:?}) cannot be set in state {state_name}",
            v.name, v.causality, v.variability,
        )));
    }
    if let Some(x) = value {
        v.check_value(x).map_err(error)?;
    }
    Ok(())
}

/// Reads the variables `vrs` of base type `t` into `out` with `read`, each checked against
/// the table first (`type_name` names base types in messages).
pub fn get_all<T>(
    iface: &Interface,
    type_name: fn(VarType) -> &'static str,
    t: VarType,
    vrs: &[u32],
    out: &mut [T],
    read: impl Fn(u32) -> Result<T, ModelError>,
) -> Result<(), Failure> {
    for (vr, slot) in vrs.iter().zip(out) {
        typed_variable(iface, *vr, t, type_name)?;
        *slot = read(*vr)?;
    }
    Ok(())
}

/// Sets `values` on `target` all or none: every pair is checked before the first is set, so
/// that a refused value leaves the model as it was.
pub fn set_all<C, T: Copy>(
    target: &mut C,
    vrs: &[u32],
    values: &[T],
    check: impl Fn(&C, u32, T) -> Result<(), Failure>,
    set: impl Fn(&mut C, u32, T) -> Result<(), ModelError>,
) -> Result<(), Failure> {
    for (vr, x) in vrs.iter().zip(values) {
        check(target, *vr, *x)?;
    }
    for (vr, x) in vrs.iter().zip(values) {
        set(target, *vr, *x)?;
    }
    Ok(())
}

/// The experiment of `SetupExperiment` (FMI 2.0) or `EnterInitializationMode` (FMI 3.0), if
/// its times and tolerance are ones a simulation can run with.
pub fn checked_experiment(
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
) -> Result<Experiment, Failure> {
    if !start.is_finite() {
        return Err(error(format!("startTime {start} is not finite")));
    }
    if let Some(stop) = stop {
        if stop.is_nan() || stop < start {
            return Err(error(format!("stopTime {stop} is before startTime {start}")));
        }
    }
    if tolerance.is_some_and(|t| t.is_nan() || t <= 0.0) {
        return Err(error("tolerance must be > 0"));
    }
    Ok(Experiment { start_time: start, stop_time: stop, tolerance })
}

/// Checks a communication step from `t` by `h` of an instance at time `now` and returns where
/// it ends. One clock: the step ends at the importer's accepted point plus `h`, and the model
/// must end exactly there (`Model::do_step`), so the reported time is always the model's and
/// no rounding accumulates between importer and FMU. Without `variable_step_size` the first
/// step's size is recorded in `first_step` and every later step must have it.
pub fn checked_step_end(
    iface: &Interface,
    experiment: &Experiment,
    first_step: &mut Option<f64>,
    now: f64,
    t: f64,
    h: f64,
) -> Result<f64, Failure> {
    if !(h > 0.0 && h.is_finite()) {
        return Err(error(format!("communicationStepSize must be finite and > 0, got {h}")));
    }
    let tol = (1e-6 * h).max(8.0 * f64::EPSILON * now.abs().max(1.0));
    let offset = (t - now).abs();
    if offset.is_nan() || offset > tol {
        return Err(error(format!(
            "currentCommunicationPoint {t} does not match the FMU time {now} (tolerance {tol:e})"
        )));
    }
    if !iface.info().capabilities.can_handle_variable_communication_step_size {
        match *first_step {
            Some(h0) if (h - h0).abs() > 1e-9 * h0 => {
                return Err(error(format!(
                    "communicationStepSize {h} differs from the first step {h0} \
                     (canHandleVariableCommunicationStepSize=false)"
                )))
            }
            _ => *first_step = Some(h),
        }
    }
    let end = t + h;
    if end == t {
        return Err(error(format!(
            "communicationStepSize {h} does not advance the FMU time {t} in floating point"
        )));
    }
    if let Some(stop) = experiment.stop_time {
        if end > stop + tol {
            return Err(error(format!("step to {end} goes beyond stopTime {stop}")));
        }
    }
    Ok(end)
}

/// Where a discarded step from `t` to `end` stopped: the model's last successful time, kept
/// within the step (the start if the model gives none that is finite).
pub fn discarded_at(last_successful_time: f64, t: f64, end: f64) -> f64 {
    if last_successful_time.is_finite() {
        last_successful_time.clamp(t, end)
    } else {
        t
    }
}

/// Checks the output derivative request `vrs`/`orders` against the table and the FMU's
/// `maxOutputDerivativeOrder` and reads each into `out` with `read(vr, order)`.
pub fn output_derivatives(
    iface: &Interface,
    type_name: fn(VarType) -> &'static str,
    vrs: &[u32],
    orders: &[i32],
    out: &mut [f64],
    read: impl Fn(u32, u32) -> Result<f64, ModelError>,
) -> Result<(), Failure> {
    let max = iface.info().capabilities.max_output_derivative_order;
    if max == 0 {
        return Err(error("output derivatives are not supported (maxOutputDerivativeOrder=0)"));
    }
    for ((vr, order), slot) in vrs.iter().zip(orders).zip(out) {
        let v = typed_variable(iface, *vr, VarType::Real, type_name)?;
        if v.causality != Causality::Output {
            return Err(error(format!("\"{}\" is not an output", v.name)));
        }
        if !(1..=max as i64).contains(&i64::from(*order)) {
            return Err(error(format!(
                "derivative order {order} for \"{}\" is outside 1..={max} (maxOutputDerivativeOrder)",
                v.name
            )));
        }
        *slot = read(*vr, *order as u32)?;
    }
    Ok(())
}

/// The model's interface for an instantiation function: the reason as text if its variable
/// table is invalid or its code panics.
pub fn model_interface<M: crate::Model>() -> Result<Interface, String> {
    match contain_panic(|| Ok(Interface::of::<M>())) {
        Ok(Ok(iface)) => Ok(iface),
        Ok(Err(e)) => Err(format!("the model's variable table is invalid: {e}")),
        Err(failure) => Err(failure.message),
    }
}

/// Checks the build identity the importer passed as `argument` (FMI 2.0's fmuGUID, FMI 3.0's
/// instantiationToken, NULL or not UTF-8 as `None`) against this binary's `own`, which
/// messages call `what`.
pub fn check_build_id(given: Option<&str>, own: &str, argument: &str, what: &str) -> Result<(), String> {
    let Some(given) = given else {
        return Err(format!("{argument} is NULL or not UTF-8"));
    };
    if given != own {
        return Err(format!(
            "{argument} {given} does not match this binary's {what} {own} (modelDescription.xml and binary are from different builds)"
        ));
    }
    Ok(())
}

/// A new instance of the model, with its resources folder if any; a panic is a failure.
pub fn instantiate_model<M: crate::Model>(resource_dir: Option<&std::path::Path>) -> Result<M, String> {
    contain_panic(|| Ok(M::instantiate(resource_dir)?)).map_err(|failure| failure.message)
}
