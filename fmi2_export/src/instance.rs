//! One FMU instance: the Co-Simulation state machine, logging and the checked operations.
//! Everything here is safe Rust; raw pointers are handled in `entry`.

use std::ffi::{c_char, CString};
use std::path::PathBuf;

use fmu_model::call::{
    checked_experiment, checked_step_end, discarded_at, Function, LogSwitches, SettingPhase,
};
use fmu_model::{
    Causality, Experiment, Interface, LogCategory, Model, StepError, VarType, Variability, Variable,
};

use fmi_export_common::live::{LiveTag, Tagged};
use fmi_export_common::text::{c_message, c_text};

use crate::ffi::*;

/// Marks live instances (`"FMI2INST"`); cleared when the instance is freed.
pub(crate) const INSTANCE_MAGIC: u64 = u64::from_be_bytes(*b"FMI2INST");

fmi_export_common::state_machine! {
    /// States of the FMI 2.0 Co-Simulation state machine that this layer can reach
    /// (no asynchronous doStep, so never stepInProgress or stepCanceled).
    Instantiated = 1, "instantiated", INST;
    InitializationMode = 2, "initializationMode", INIT;
    StepComplete = 4, "stepComplete", DONE;
    StepFailed = 8, "stepFailed", FAIL;
    Terminated = 16, "terminated", TERM;
    Error = 32, "error", ERR;
    Fatal = 64, "fatal", FATAL;
}

/// An FMI function: its name and the states (bits of [`Phase`]) it may be called in.
pub(crate) type Api = Function;

const ANY_BUT_FATAL: u8 = INST | INIT | DONE | FAIL | TERM | ERR;
const READABLE: u8 = INIT | DONE | FAIL | TERM | ERR;

fmi_export_common::api_table! {
    /// Allowed states of every instance function (FMI 2.0 section 4.2.4).
    fmi2SetDebugLogging: ANY_BUT_FATAL;
    fmi2SetupExperiment: INST;
    fmi2EnterInitializationMode: INST;
    fmi2ExitInitializationMode: INIT;
    fmi2Terminate: DONE | FAIL;
    fmi2Reset: ANY_BUT_FATAL;
    fmi2GetReal: READABLE;
    fmi2GetInteger: READABLE;
    fmi2GetBoolean: READABLE;
    fmi2GetString: READABLE;
    fmi2SetReal: INST | INIT | DONE;
    fmi2SetInteger: INST | INIT | DONE;
    fmi2SetBoolean: INST | INIT | DONE;
    fmi2SetString: INST | INIT | DONE;
    fmi2GetFMUstate: ANY_BUT_FATAL;
    fmi2SetFMUstate: ANY_BUT_FATAL;
    fmi2FreeFMUstate: ANY_BUT_FATAL;
    fmi2SerializedFMUstateSize: ANY_BUT_FATAL;
    fmi2SerializeFMUstate: ANY_BUT_FATAL;
    fmi2DeSerializeFMUstate: ANY_BUT_FATAL;
    fmi2GetDirectionalDerivative: READABLE;
    fmi2SetRealInputDerivatives: INST | INIT | DONE;
    fmi2GetRealOutputDerivatives: DONE | FAIL | TERM | ERR;
    fmi2DoStep: DONE;
    fmi2CancelStep: ANY_BUT_FATAL;
    fmi2GetStatus: DONE | FAIL | TERM;
    fmi2GetRealStatus: DONE | FAIL | TERM;
    fmi2GetIntegerStatus: DONE | FAIL | TERM;
    fmi2GetBooleanStatus: DONE | FAIL | TERM;
    fmi2GetStringStatus: DONE | FAIL | TERM;
    fmi2EnterEventMode: ANY_BUT_FATAL;
    fmi2NewDiscreteStates: ANY_BUT_FATAL;
    fmi2EnterContinuousTimeMode: ANY_BUT_FATAL;
    fmi2CompletedIntegratorStep: ANY_BUT_FATAL;
    fmi2SetTime: ANY_BUT_FATAL;
    fmi2SetContinuousStates: ANY_BUT_FATAL;
    fmi2GetDerivatives: ANY_BUT_FATAL;
    fmi2GetEventIndicators: ANY_BUT_FATAL;
    fmi2GetContinuousStates: ANY_BUT_FATAL;
    fmi2GetNominalsOfContinuousStates: ANY_BUT_FATAL;
}

pub(crate) use fmu_model::call::{error, Failure};

/// Result of an instance operation: fmi2OK/Warning/Discard, or a failure.
pub(crate) type CallResult = Result<fmi2Status, Failure>;

/// The importer's logger with the per-category switches of fmi2SetDebugLogging.
pub(crate) struct Logger {
    callback: Option<fmi2CallbackLogger>,
    environment: fmi2ComponentEnvironment,
    switches: LogSwitches,
}

impl Logger {
    /// With `logging_on` every category is on; otherwise only errors and fatal errors.
    pub(crate) fn new(functions: &fmi2CallbackFunctions, logging_on: bool) -> Self {
        Self {
            callback: functions.logger,
            environment: functions.componentEnvironment,
            switches: LogSwitches::new(logging_on),
        }
    }

    pub(crate) fn enabled(&self, category: LogCategory) -> bool {
        self.callback.is_some() && self.switches.is_on(category)
    }

    /// Sends `message` if the category is on; the text is passed as the argument of `"%s"`.
    pub(crate) fn log(
        &self,
        instance_name: *const c_char,
        category: LogCategory,
        status: fmi2Status,
        message: &str,
    ) {
        let Some(callback) = self.callback.filter(|_| self.enabled(category)) else {
            return;
        };
        let category = c_text(category.name());
        let message = c_message(message);
        // SAFETY: the importer supplied this logger in fmi2Instantiate; every string is a
        // valid NUL-terminated C string that outlives the call, and the format is "%s".
        unsafe {
            callback(
                self.environment,
                instance_name,
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// Layer state that belongs to an FMU state copy together with the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LayerState {
    pub(crate) phase: Phase,
    pub(crate) time: f64,
    pub(crate) experiment: Experiment,
    pub(crate) first_step: Option<f64>,
    pub(crate) last_step_status: fmi2Status,
    pub(crate) last_successful_time: f64,
    pub(crate) terminated: bool,
}

impl LayerState {
    pub(crate) fn initial() -> Self {
        Self {
            phase: Phase::Instantiated,
            time: 0.0,
            experiment: Experiment::default(),
            first_step: None,
            last_step_status: fmi2OK,
            last_successful_time: 0.0,
            terminated: false,
        }
    }
}

/// An FMU instance. `repr(C)` keeps the tag at the start, so a foreign or freed instance
/// pointer is recognised (best effort) before anything else is read.
#[repr(C)]
pub(crate) struct Instance<M: Model> {
    pub(crate) tag: LiveTag,
    pub(crate) name: CString,
    pub(crate) logger: Logger,
    pub(crate) iface: Interface,
    /// The GUID of `iface`'s modelDescription.xml, checked at instantiation and in FMU states.
    pub(crate) guid: String,
    pub(crate) resource_dir: Option<PathBuf>,
    pub(crate) model: M,
    pub(crate) layer: LayerState,
}

fn var_type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    }
}

impl Phase {
    /// The causality rules of fmi2Set{Type} (section 2.2.7) in this state.
    fn setting_phase(self) -> SettingPhase {
        match self {
            Phase::Instantiated => SettingPhase::Instantiated,
            Phase::InitializationMode => SettingPhase::Initialization,
            Phase::StepComplete => SettingPhase::Stepping,
            _ => SettingPhase::Closed,
        }
    }
}

// SAFETY: `repr(C)` with the tag as first field.
unsafe impl<M: Model> Tagged for Instance<M> {}

impl<M: Model> Instance<M> {
    /// Logs through the importer's logger under this instance's name.
    pub(crate) fn log(&self, category: LogCategory, status: fmi2Status, message: &str) {
        self.logger.log(self.name.as_ptr(), category, status, message);
    }

    fmi_export_common::instance_methods! {
        status: fmi2Status, ok: fmi2OK, error: fmi2Error, fatal: fmi2Fatal,
        error_state: Phase::Error, fatal_state: Phase::Fatal, stepping_state: Phase::StepComplete,
        boolean: fmi2Boolean,
    }

    /// FMI 2.0 has no variable the layer answers itself.
    fn layer_variable(&self, _vr: u32) -> Option<f64> {
        None
    }

    /// There are no String variables: any value reference is an error.
    pub(crate) fn string_access(&self, vrs: &[u32]) -> CallResult {
        match vrs.first() {
            None => Ok(fmi2OK),
            Some(vr) => match self.iface.variable(*vr) {
                Some(v) => Err(error(format!(
                    "\"{}\" is a {} variable, not String",
                    v.name,
                    var_type_name(v.var_type)
                ))),
                None => {
                    Err(error(format!("unknown value reference {vr} (this FMU has no String variables)")))
                }
            },
        }
    }

    pub(crate) fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        self.layer.experiment = checked_experiment(tolerance, start, stop)?;
        self.layer.time = start;
        self.layer.last_successful_time = start;
        Ok(fmi2OK)
    }

    pub(crate) fn enter_initialization(&mut self) -> CallResult {
        let experiment = self.layer.experiment;
        self.model.enter_initialization(&experiment)?;
        self.layer.phase = Phase::InitializationMode;
        Ok(fmi2OK)
    }

    pub(crate) fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        if self.logger.enabled(LogCategory::Calls) {
            self.log(
                LogCategory::Calls,
                fmi2OK,
                &format!("fmi2DoStep(currentCommunicationPoint={t}, communicationStepSize={h})"),
            );
        }
        let (experiment, now) = (self.layer.experiment, self.layer.time);
        let end = checked_step_end(&self.iface, &experiment, &mut self.layer.first_step, now, t, h)?;
        match self.model.do_step(t, h) {
            Ok(info) => {
                for e in &info.events {
                    self.log(LogCategory::Events, fmi2OK, e);
                }
                self.layer.time = end;
                self.layer.last_successful_time = end;
                if info.terminate {
                    self.layer.phase = Phase::StepFailed;
                    self.layer.terminated = true;
                    self.layer.last_step_status = fmi2Discard;
                    self.log(
                        LogCategory::Discard,
                        fmi2Discard,
                        &format!("fmi2DoStep: the model requests to terminate at t = {end}"),
                    );
                    return Ok(fmi2Discard);
                }
                self.layer.last_step_status = fmi2OK;
                Ok(fmi2OK)
            }
            Err(StepError::Discard { message, last_successful_time }) => {
                let reached = discarded_at(last_successful_time, t, end);
                self.layer.time = reached;
                self.layer.last_successful_time = reached;
                self.layer.last_step_status = fmi2Discard;
                self.layer.phase = Phase::StepFailed;
                self.log(
                    LogCategory::Discard,
                    fmi2Discard,
                    &format!("fmi2DoStep: step from {t} by {h} discarded at t = {reached}: {message}"),
                );
                Ok(fmi2Discard)
            }
            Err(StepError::Error(e)) => {
                self.layer.last_step_status =
                    if e.category == LogCategory::Fatal { fmi2Fatal } else { fmi2Error };
                Err(e.into())
            }
        }
    }

    pub(crate) fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        if !self.iface.info().capabilities.can_interpolate_inputs {
            return Err(error("input derivatives are not supported (canInterpolateInputs=false)"));
        }
        for (vr, order) in vrs.iter().zip(orders) {
            let v = self.variable(*vr, VarType::Real)?;
            if v.causality != Causality::Input || v.variability != Variability::Continuous {
                return Err(error(format!("\"{}\" is not a continuous Real input", v.name)));
            }
            if *order < 1 {
                return Err(error(format!("derivative order {order} for \"{}\" must be >= 1", v.name)));
            }
        }
        for ((vr, order), x) in vrs.iter().zip(orders).zip(values) {
            self.model.set_real_input_derivative(*vr, *order as u32, *x)?;
        }
        Ok(fmi2OK)
    }

    /// fmi2Get*Status: answers `kind` if function `api` is the one that carries it.
    #[allow(non_upper_case_globals)]
    pub(crate) fn status_query(&self, api: Api, kind: fmi2StatusKind) -> Result<StatusAnswer, Failure> {
        let answer = match kind {
            fmi2DoStepStatus if api.name == "fmi2GetStatus" => {
                StatusAnswer::Status(self.layer.last_step_status)
            }
            fmi2LastSuccessfulTime if api.name == "fmi2GetRealStatus" => {
                StatusAnswer::Real(self.layer.last_successful_time)
            }
            fmi2Terminated if api.name == "fmi2GetBooleanStatus" => {
                StatusAnswer::Boolean(self.layer.terminated)
            }
            fmi2DoStepStatus | fmi2PendingStatus | fmi2LastSuccessfulTime | fmi2Terminated => {
                let what = match kind {
                    fmi2DoStepStatus => "fmi2DoStepStatus is answered by fmi2GetStatus",
                    fmi2PendingStatus => "fmi2PendingStatus: no asynchronous fmi2DoStep is pending (canRunAsynchronuously=false)",
                    fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime is answered by fmi2GetRealStatus",
                    _ => "fmi2Terminated is answered by fmi2GetBooleanStatus",
                };
                self.log(LogCategory::Discard, fmi2Discard, &format!("{}: {what}", api.name));
                StatusAnswer::Unavailable
            }
            other => return Err(error(format!("unknown fmi2StatusKind {}", other.0))),
        };
        Ok(answer)
    }
}

/// Answer of a status query.
pub(crate) enum StatusAnswer {
    Status(fmi2Status),
    Real(f64),
    Boolean(bool),
    /// Not available for this kind/type: fmi2Discard, value untouched.
    Unavailable,
}
