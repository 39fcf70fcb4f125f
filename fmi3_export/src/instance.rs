//! One FMU instance: the FMI 3.0 Co-Simulation state machine, logging and the checked
//! operations. Everything here is safe Rust; raw pointers are handled in `entry`.

use std::path::PathBuf;

use fmu_model::call::{
    checked_experiment, checked_step_end, discarded_at, Function, LogSwitches, SettingPhase,
};
use fmu_model::{Experiment, Interface, LogCategory, Model, StepError, VarType, Variable};

use fmi_export_common::live::{LiveTag, Tagged};
use fmi_export_common::text::{c_message, c_text};

use crate::ffi::*;

/// Marks live instances (`"FMI3INST"`); cleared when the instance is freed.
pub(crate) const INSTANCE_MAGIC: u64 = u64::from_be_bytes(*b"FMI3INST");

fmi_export_common::state_machine! {
    /// States of the FMI 3.0 Co-Simulation state machine that this layer can reach: no event
    /// mode, no configuration mode, no intermediate update (none is offered), and fmi3Error leads
    /// to Terminated as the standard's state machine says.
    Instantiated = 1, "Instantiated", INST;
    InitializationMode = 2, "Initialization Mode", INIT;
    StepMode = 4, "Step Mode", STEP;
    Terminated = 8, "Terminated", TERM;
    Fatal = 16, "fatal error", FATAL;
}

/// An FMI function: its name and the states (bits of [`Phase`]) it may be called in.
pub(crate) type Api = Function;

const ANY_BUT_FATAL: u8 = INST | INIT | STEP | TERM;
const READABLE: u8 = INIT | STEP | TERM;
const WRITABLE: u8 = INST | INIT | STEP;

fmi_export_common::api_table! {
    /// Allowed states of every instance function (FMI 3.0 section 4.2, Co-Simulation
    /// without event mode). Functions this FMU does not offer are allowed in every live
    /// state so that the importer hears why they are refused, not that the state is wrong.
    fmi3SetDebugLogging: ANY_BUT_FATAL;
    fmi3EnterInitializationMode: INST;
    fmi3ExitInitializationMode: INIT;
    fmi3EnterEventMode: ANY_BUT_FATAL;
    fmi3Terminate: STEP;
    fmi3Reset: ANY_BUT_FATAL;
    fmi3GetFloat32: READABLE;
    fmi3GetFloat64: READABLE;
    fmi3GetInt8: READABLE;
    fmi3GetUInt8: READABLE;
    fmi3GetInt16: READABLE;
    fmi3GetUInt16: READABLE;
    fmi3GetInt32: READABLE;
    fmi3GetUInt32: READABLE;
    fmi3GetInt64: READABLE;
    fmi3GetUInt64: READABLE;
    fmi3GetBoolean: READABLE;
    fmi3GetString: READABLE;
    fmi3GetBinary: READABLE;
    fmi3GetClock: ANY_BUT_FATAL;
    fmi3SetFloat32: WRITABLE;
    fmi3SetFloat64: WRITABLE;
    fmi3SetInt8: WRITABLE;
    fmi3SetUInt8: WRITABLE;
    fmi3SetInt16: WRITABLE;
    fmi3SetUInt16: WRITABLE;
    fmi3SetInt32: WRITABLE;
    fmi3SetUInt32: WRITABLE;
    fmi3SetInt64: WRITABLE;
    fmi3SetUInt64: WRITABLE;
    fmi3SetBoolean: WRITABLE;
    fmi3SetString: WRITABLE;
    fmi3SetBinary: WRITABLE;
    fmi3SetClock: ANY_BUT_FATAL;
    fmi3GetNumberOfVariableDependencies: ANY_BUT_FATAL;
    fmi3GetVariableDependencies: ANY_BUT_FATAL;
    fmi3GetFMUState: ANY_BUT_FATAL;
    fmi3SetFMUState: ANY_BUT_FATAL;
    fmi3FreeFMUState: ANY_BUT_FATAL;
    fmi3SerializedFMUStateSize: ANY_BUT_FATAL;
    fmi3SerializeFMUState: ANY_BUT_FATAL;
    fmi3DeserializeFMUState: ANY_BUT_FATAL;
    fmi3GetDirectionalDerivative: ANY_BUT_FATAL;
    fmi3GetAdjointDerivative: ANY_BUT_FATAL;
    fmi3EnterConfigurationMode: ANY_BUT_FATAL;
    fmi3ExitConfigurationMode: ANY_BUT_FATAL;
    fmi3GetIntervalDecimal: ANY_BUT_FATAL;
    fmi3GetIntervalFraction: ANY_BUT_FATAL;
    fmi3GetShiftDecimal: ANY_BUT_FATAL;
    fmi3GetShiftFraction: ANY_BUT_FATAL;
    fmi3SetIntervalDecimal: ANY_BUT_FATAL;
    fmi3SetIntervalFraction: ANY_BUT_FATAL;
    fmi3SetShiftDecimal: ANY_BUT_FATAL;
    fmi3SetShiftFraction: ANY_BUT_FATAL;
    fmi3EvaluateDiscreteStates: ANY_BUT_FATAL;
    fmi3UpdateDiscreteStates: ANY_BUT_FATAL;
    fmi3EnterContinuousTimeMode: ANY_BUT_FATAL;
    fmi3CompletedIntegratorStep: ANY_BUT_FATAL;
    fmi3SetTime: ANY_BUT_FATAL;
    fmi3SetContinuousStates: ANY_BUT_FATAL;
    fmi3GetContinuousStateDerivatives: ANY_BUT_FATAL;
    fmi3GetEventIndicators: ANY_BUT_FATAL;
    fmi3GetContinuousStates: ANY_BUT_FATAL;
    fmi3GetNominalsOfContinuousStates: ANY_BUT_FATAL;
    fmi3GetNumberOfEventIndicators: ANY_BUT_FATAL;
    fmi3GetNumberOfContinuousStates: ANY_BUT_FATAL;
    fmi3EnterStepMode: ANY_BUT_FATAL;
    fmi3GetOutputDerivatives: STEP | TERM;
    fmi3DoStep: STEP;
    fmi3ActivateModelPartition: ANY_BUT_FATAL;
}

pub(crate) use fmu_model::call::{error, Failure};

/// Result of an instance operation: fmi3OK/Warning/Discard, or a failure.
pub(crate) type CallResult = Result<fmi3Status, Failure>;

/// The importer's logMessage callback with the per-category switches of fmi3SetDebugLogging.
pub(crate) struct Logger {
    callback: Option<fmi3LogMessageCallback>,
    environment: fmi3InstanceEnvironment,
    switches: LogSwitches,
}

impl Logger {
    /// With `logging_on` every category is on, otherwise every one is off: FMI 3.0 section
    /// 2.3.1, "If loggingOn = fmi3False, then any logging is disabled and the logMessage
    /// callback function must not be called by the FMU" (fmi3SetDebugLogging can turn
    /// categories on later).
    pub(crate) fn new(
        callback: Option<fmi3LogMessageCallback>,
        environment: fmi3InstanceEnvironment,
        logging_on: bool,
    ) -> Self {
        Self { callback, environment, switches: LogSwitches::uniform(logging_on) }
    }

    pub(crate) fn enabled(&self, category: LogCategory) -> bool {
        self.callback.is_some() && self.switches.is_on(category)
    }

    /// Sends `message` if the category is on.
    pub(crate) fn log(&self, category: LogCategory, status: fmi3Status, message: &str) {
        let Some(callback) = self.callback.filter(|_| self.enabled(category)) else {
            return;
        };
        let category = c_text(category.name());
        let message = c_message(message);
        // SAFETY: the importer supplied this callback in fmi3InstantiateCoSimulation; both
        // strings are valid NUL-terminated C strings that outlive the call.
        unsafe { callback(self.environment, status, category.as_ptr().cast(), message.as_ptr().cast()) };
    }
}

/// Layer state that belongs to an FMU state copy together with the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LayerState {
    pub(crate) phase: Phase,
    pub(crate) time: f64,
    pub(crate) experiment: Experiment,
    pub(crate) first_step: Option<f64>,
    /// The model asked to end the simulation (fmi3DoStep's terminateSimulation).
    pub(crate) terminate_requested: bool,
}

impl LayerState {
    pub(crate) fn initial() -> Self {
        Self {
            phase: Phase::Instantiated,
            time: 0.0,
            experiment: Experiment::default(),
            first_step: None,
            terminate_requested: false,
        }
    }
}

/// What fmi3DoStep reports besides its status.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct StepOutcome {
    pub(crate) terminate_simulation: bool,
    pub(crate) last_successful_time: f64,
}

/// An FMU instance. `repr(C)` keeps the tag at the start, so a foreign or freed instance
/// pointer is recognised (best effort) before anything else is read.
#[repr(C)]
pub(crate) struct Instance<M: Model> {
    pub(crate) tag: LiveTag,
    pub(crate) logger: Logger,
    /// The model's variables and the layer's `time`.
    pub(crate) iface: Interface,
    /// Value reference of the independent variable `time`, answered by the layer.
    pub(crate) time_vr: u32,
    /// The instantiation token of `iface`'s modelDescription.xml, checked at instantiation
    /// and in serialized FMU states.
    pub(crate) token: String,
    pub(crate) resource_dir: Option<PathBuf>,
    pub(crate) model: M,
    pub(crate) layer: LayerState,
}

/// FMI 3.0 name of a base type.
pub(crate) fn var_type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
    }
}

impl Phase {
    /// The causality rules of fmi3Set{Type} (section 2.4.7) in this state.
    fn setting_phase(self) -> SettingPhase {
        match self {
            Phase::Instantiated => SettingPhase::Instantiated,
            Phase::InitializationMode => SettingPhase::Initialization,
            Phase::StepMode => SettingPhase::Stepping,
            _ => SettingPhase::Closed,
        }
    }
}

// SAFETY: `repr(C)` with the tag as first field.
unsafe impl<M: Model> Tagged for Instance<M> {}

impl<M: Model> Instance<M> {
    /// Logs through the importer's callback.
    pub(crate) fn log(&self, category: LogCategory, status: fmi3Status, message: &str) {
        self.logger.log(category, status, message);
    }

    fmi_export_common::instance_methods! {
        status: fmi3Status, ok: fmi3OK, error: fmi3Error, fatal: fmi3Fatal,
        error_state: Phase::Terminated, fatal_state: Phase::Fatal, stepping_state: Phase::StepMode,
        boolean: u8,
    }

    /// `time` is the layer's clock, not a model variable: it advances only by fmi3DoStep.
    fn layer_variable(&self, vr: u32) -> Option<f64> {
        (vr == self.time_vr).then_some(self.layer.time)
    }

    /// A value reference used with a type this FMU has no variables of (Float32, Int8, String, ...).
    pub(crate) fn foreign_type(&self, vrs: &[u32], type_name: &str) -> CallResult {
        match vrs.first() {
            None => Ok(fmi3OK),
            Some(vr) => match self.iface.variable(*vr) {
                Some(v) => Err(error(format!(
                    "value reference {vr} (\"{}\") is a {} variable, not {type_name}",
                    v.name,
                    var_type_name(v.var_type)
                ))),
                None => Err(error(format!(
                    "unknown value reference {vr} (this FMU has no {type_name} variables)"
                ))),
            },
        }
    }

    /// fmi3EnterInitializationMode: the experiment (FMI 3.0 has no fmi3SetupExperiment).
    pub(crate) fn enter_initialization(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        let experiment = checked_experiment(tolerance, start, stop)?;
        self.model.enter_initialization(&experiment)?;
        self.layer.experiment = experiment;
        self.layer.time = start;
        self.layer.phase = Phase::InitializationMode;
        Ok(fmi3OK)
    }

    /// fmi3DoStep: the same checks and clock as the FMI 2.0 layer. A step the model discards
    /// partway is undone: FMI 3.0 section 4.2.1, fmi3Discard means "the FMU is in the same state
    /// as before the call", so model (`Model::checkpoint`) and layer go back to the step's
    /// start and lastSuccessfulTime is that start; the importer may retry with a smaller step.
    /// (earlyReturn "must not be used to signal that the requested step was not completed due
    /// to an error", so a failed step never returns early.)
    pub(crate) fn do_step(&mut self, t: f64, h: f64, outcome: &mut StepOutcome) -> CallResult {
        outcome.last_successful_time = self.layer.time;
        if self.logger.enabled(LogCategory::Calls) {
            self.log(
                LogCategory::Calls,
                fmi3OK,
                &format!("fmi3DoStep(currentCommunicationPoint={t}, communicationStepSize={h})"),
            );
        }
        if self.layer.terminate_requested {
            return Err(error(format!(
                "the model asked to terminate the simulation at t = {}; call fmi3Terminate",
                self.layer.time
            )));
        }
        let layer_before = self.layer;
        let (experiment, now) = (self.layer.experiment, self.layer.time);
        let end = checked_step_end(&self.iface, &experiment, &mut self.layer.first_step, now, t, h)?;
        let checkpoint = self.model.checkpoint();
        match self.model.do_step(t, h) {
            Ok(info) => {
                for e in &info.events {
                    self.log(LogCategory::Events, fmi3OK, e);
                }
                self.layer.time = end;
                outcome.last_successful_time = end;
                if info.terminate {
                    self.layer.terminate_requested = true;
                    outcome.terminate_simulation = true;
                    self.log(
                        LogCategory::Events,
                        fmi3OK,
                        &format!("fmi3DoStep: the model requests to terminate at t = {end}"),
                    );
                }
                Ok(fmi3OK)
            }
            Err(StepError::Discard { message, last_successful_time }) => {
                let reached = discarded_at(last_successful_time, t, end);
                self.model.roll_back(checkpoint)?;
                self.layer = layer_before;
                self.log(
                    LogCategory::Discard,
                    fmi3Discard,
                    &format!(
                        "fmi3DoStep: step from {t} by {h} discarded (the model failed at t = {reached}: \
                         {message}); the FMU is back at t = {now}, where a smaller step may succeed"
                    ),
                );
                Ok(fmi3Discard)
            }
            Err(StepError::Error(e)) => Err(e.into()),
        }
    }
}
