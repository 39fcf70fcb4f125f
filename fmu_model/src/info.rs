//! Model-level metadata: identity, default experiment and Co-Simulation capabilities.

/// `<DefaultExperiment>`; every field is optional.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DefaultExperiment {
    /// Default start time.
    pub start: Option<f64>,
    /// Default stop time.
    pub stop: Option<f64>,
    /// Default communication step size.
    pub step: Option<f64>,
    /// Default relative tolerance.
    pub tolerance: Option<f64>,
}

/// Co-Simulation capability flags the model can choose. The export layer fixes the others:
/// `canRunAsynchronuously=false`, `canNotUseMemoryManagementFunctions=true`,
/// `providesDirectionalDerivative=false`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Capabilities {
    /// `needsExecutionTool`.
    pub needs_execution_tool: bool,
    /// `canHandleVariableCommunicationStepSize`; when false the layer rejects a step size
    /// different from the first one.
    pub can_handle_variable_communication_step_size: bool,
    /// `canInterpolateInputs`: the model accepts `fmi2SetRealInputDerivatives`.
    pub can_interpolate_inputs: bool,
    /// `maxOutputDerivativeOrder`: highest order `fmi2GetRealOutputDerivatives` accepts.
    pub max_output_derivative_order: u32,
    /// `canBeInstantiatedOnlyOncePerProcess`.
    pub can_be_instantiated_only_once_per_process: bool,
    /// `canGetAndSetFMUstate` (implemented by the layer with `Clone`).
    pub can_get_and_set_fmu_state: bool,
    /// `canSerializeFMUstate` (needs `Model::state_bytes` / `Model::restore_state`).
    pub can_serialize_fmu_state: bool,
}

impl Default for Capabilities {
    fn default() -> Self {
        Self {
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            can_be_instantiated_only_once_per_process: false,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
        }
    }
}

/// Identity and capabilities of a model, written to `<fmiModelDescription>` and `<CoSimulation>`.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: String,
    /// `modelIdentifier`: a C identifier, also the shared library's file name.
    pub model_identifier: String,
    /// `description`.
    pub description: Option<String>,
    /// `version`.
    pub version: Option<String>,
    /// `author`.
    pub author: Option<String>,
    /// `copyright`.
    pub copyright: Option<String>,
    /// `license`.
    pub license: Option<String>,
    /// `generationTool`.
    pub generation_tool: String,
    /// `<DefaultExperiment>`, omitted when `None`.
    pub default_experiment: Option<DefaultExperiment>,
    /// Co-Simulation capability flags.
    pub capabilities: Capabilities,
}

impl ModelInfo {
    /// Info with the given name and identifier and defaults elsewhere.
    pub fn new(model_name: impl Into<String>, model_identifier: impl Into<String>) -> Self {
        Self {
            model_name: model_name.into(),
            model_identifier: model_identifier.into(),
            description: None,
            version: None,
            author: None,
            copyright: None,
            license: None,
            generation_tool: concat!("fmu_model ", env!("CARGO_PKG_VERSION")).to_string(),
            default_experiment: None,
            capabilities: Capabilities::default(),
        }
    }
}
