//! The model trait a model crate implements, and its error and result types.

use std::any::Any;
use std::fmt;
use std::path::Path;

use crate::info::ModelInfo;
use crate::variable::Variable;

/// Log categories declared in `<LogCategories>` and used by the export layer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LogCategory {
    /// `logEvents`: informational messages (model events, parameter changes).
    Events,
    /// `logStatusWarning`: calls that returned fmi2Warning.
    Warning,
    /// `logStatusDiscard`: calls that returned fmi2Discard.
    Discard,
    /// `logStatusError`: calls that returned fmi2Error.
    Error,
    /// `logStatusFatal`: calls that returned fmi2Fatal.
    Fatal,
    /// `logCalls`: a trace of every FMI function call.
    Calls,
}

impl LogCategory {
    /// Every category, in declaration order.
    pub const ALL: [LogCategory; 6] = [
        LogCategory::Events,
        LogCategory::Warning,
        LogCategory::Discard,
        LogCategory::Error,
        LogCategory::Fatal,
        LogCategory::Calls,
    ];

    /// Name as declared in the XML and passed to the logger.
    pub const fn name(self) -> &'static str {
        match self {
            LogCategory::Events => "logEvents",
            LogCategory::Warning => "logStatusWarning",
            LogCategory::Discard => "logStatusDiscard",
            LogCategory::Error => "logStatusError",
            LogCategory::Fatal => "logStatusFatal",
            LogCategory::Calls => "logCalls",
        }
    }

    /// Description written to the XML.
    pub const fn description(self) -> &'static str {
        match self {
            LogCategory::Events => "Model events and informational messages",
            LogCategory::Warning => "Messages of calls returning fmi2Warning",
            LogCategory::Discard => "Messages of calls returning fmi2Discard",
            LogCategory::Error => "Messages of calls returning fmi2Error",
            LogCategory::Fatal => "Messages of calls returning fmi2Fatal",
            LogCategory::Calls => "Trace of every FMI function call",
        }
    }

    /// Position in [`LogCategory::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The category with that XML name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// An error of a model function: a message and the category (and so the severity) it is
/// reported under. `LogCategory::Fatal` makes the layer return fmi2Fatal, anything else fmi2Error.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ModelError {
    /// Log category; `Fatal` means the instance cannot be used any more.
    pub category: LogCategory,
    /// Human-readable message.
    pub message: String,
}

impl ModelError {
    /// An error (fmi2Error) with the given message.
    pub fn new(message: impl Into<String>) -> Self {
        Self { category: LogCategory::Error, message: message.into() }
    }

    /// A fatal error (fmi2Fatal): the instance is unusable afterwards.
    pub fn fatal(message: impl Into<String>) -> Self {
        Self { category: LogCategory::Fatal, message: message.into() }
    }

    /// The model does not know that value reference for that base type.
    pub fn unknown_vr(vr: u32) -> Self {
        Self::new(format!("unknown value reference {vr}"))
    }

    /// The model does not support that operation.
    pub fn unsupported(what: &str) -> Self {
        Self::new(format!("{what} is not supported by this model"))
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} [{}]", self.message, self.category.name())
    }
}

impl std::error::Error for ModelError {}

/// Why a communication step did not complete.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The model integrated only up to `last_successful_time` (fmi2Discard); the importer may
    /// restore an FMU state and retry with a smaller step, or terminate.
    Discard {
        /// Reason, logged under `logStatusDiscard`.
        message: String,
        /// Time the model state now corresponds to, in `[current_time, current_time + step]`.
        last_successful_time: f64,
    },
    /// The step failed (fmi2Error, or fmi2Fatal for a fatal `ModelError`).
    Error(ModelError),
}

impl From<ModelError> for StepError {
    fn from(e: ModelError) -> Self {
        StepError::Error(e)
    }
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepError::Discard { message, last_successful_time } => {
                write!(f, "step discarded at t = {last_successful_time}: {message}")
            }
            StepError::Error(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for StepError {}

/// What a completed communication step reports besides success.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StepInfo {
    /// The model asks to end the simulation: the layer returns fmi2Discard with
    /// `fmi2GetBooleanStatus(fmi2Terminated) = true` and the full step as last successful time.
    pub terminate: bool,
    /// Messages logged under `logEvents` with status fmi2OK.
    pub events: Vec<String>,
}

/// What a model keeps to undo a step: whatever [`Model::checkpoint`] chose to copy.
pub type Checkpoint = Box<dyn Any + Send>;

/// How far a model has come on its own clock: what the layers compare a restored FMU state's
/// layer fields with (the bytes of both parts must describe one instance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Progress {
    /// The model keeps no clock of its own: nothing to compare.
    Untracked,
    /// Initialization has not ended: no step has been or can be made.
    Initializing,
    /// Initialized, at this time of its own clock.
    Running(f64),
}

/// Experiment settings from `fmi2SetupExperiment`, passed to `Model::enter_initialization`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Experiment {
    /// Start time (0 when `fmi2SetupExperiment` was not called).
    pub start_time: f64,
    /// Stop time, if the importer defined one.
    pub stop_time: Option<f64>,
    /// Relative tolerance, if the importer defined one.
    pub tolerance: Option<f64>,
}

/// A model exported as an FMI 2.0 Co-Simulation FMU. Safe Rust only: the export layer
/// (`fmi2_export`) checks call sequence, value references, types, causality rules and bounds
/// before calling these methods, catches panics, and implements FMU-state copies with `Clone`.
pub trait Model: Clone + Send + 'static {
    /// Identity, capabilities and default experiment.
    fn info() -> ModelInfo;

    /// The variable table: single source of truth for the XML, the GUID and the layer's checks.
    fn variables() -> Vec<Variable>;

    /// Creates an instance with every variable at its start value (also used by `fmi2Reset`).
    fn instantiate(resource_dir: Option<&Path>) -> Result<Self, ModelError>;

    /// Whether the model cannot work without its `resources` folder: a layer whose standard
    /// says so (FMI 3.0) then refuses an instantiation without one.
    fn needs_resources() -> bool {
        false
    }

    /// Where the model's own clock stands (see [`Progress`]); compared with the layer's after a
    /// state is restored from bytes.
    fn progress(&self) -> Progress {
        Progress::Untracked
    }

    /// Reads a Real variable.
    fn get_real(&self, vr: u32) -> Result<f64, ModelError>;

    /// Writes a Real variable (the layer has checked type, causality, state and bounds).
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError>;

    /// Reads an Integer variable.
    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        Err(ModelError::unknown_vr(vr))
    }

    /// Writes an Integer variable.
    fn set_integer(&mut self, vr: u32, _value: i32) -> Result<(), ModelError> {
        Err(ModelError::unknown_vr(vr))
    }

    /// Reads a Boolean variable.
    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        Err(ModelError::unknown_vr(vr))
    }

    /// Writes a Boolean variable.
    fn set_boolean(&mut self, vr: u32, _value: bool) -> Result<(), ModelError> {
        Err(ModelError::unknown_vr(vr))
    }

    /// Sets the `order`-th time derivative (order >= 1) of a Real input for the next step.
    fn set_real_input_derivative(&mut self, _vr: u32, _order: u32, _value: f64) -> Result<(), ModelError> {
        Err(ModelError::unsupported("input derivatives"))
    }

    /// Returns the `order`-th time derivative (1..=maxOutputDerivativeOrder) of a Real output.
    fn get_real_output_derivative(&self, _vr: u32, _order: u32) -> Result<f64, ModelError> {
        Err(ModelError::unsupported("output derivatives"))
    }

    /// Called by `fmi2EnterInitializationMode` with the experiment settings.
    fn enter_initialization(&mut self, _experiment: &Experiment) -> Result<(), ModelError> {
        Ok(())
    }

    /// Called by `fmi2ExitInitializationMode`: validate parameter combinations, compute
    /// calculated parameters and initial outputs.
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    /// Advances the model from `current_time` by `step` (> 0) to exactly `current_time + step`:
    /// the layer reports that sum as the FMU's time. `current_time` is the importer's
    /// communication point, which may differ from the end of the previous step by the layer's
    /// tolerance (a model with its own clock moves it there).
    fn do_step(&mut self, current_time: f64, step: f64) -> Result<StepInfo, StepError>;

    /// A copy of what [`Model::do_step`] changes, taken before a step that a layer may have to
    /// undo (FMI 3.0: a discarded step leaves the FMU "in the same state as before the call").
    /// The default copies the whole model; a model whose step changes a small part copies that.
    fn checkpoint(&self) -> Checkpoint {
        Box::new(self.clone())
    }

    /// Puts the model back where [`Model::checkpoint`] was taken, before the step that failed.
    fn roll_back(&mut self, checkpoint: Checkpoint) -> Result<(), ModelError> {
        *self =
            *checkpoint.downcast::<Self>().map_err(|_| ModelError::new("not a checkpoint of this model"))?;
        Ok(())
    }

    /// Called by `fmi2Terminate`.
    fn terminate(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    /// Serializes the complete model state (see [`crate::encode_state`]); no pointers.
    fn state_bytes(&self) -> Result<Vec<u8>, ModelError>;

    /// Restores a state written by `state_bytes` (see [`crate::decode_state`]); must refuse
    /// bytes it cannot fully parse and leave `self` unchanged then.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
}
