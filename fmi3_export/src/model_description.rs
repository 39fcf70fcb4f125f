//! The FMI 3.0 modelDescription.xml of a model's interface (Co-Simulation only), the
//! instantiation token derived from it, and the independent variable `time` this layer adds
//! (FMI 3.0 requires one; FMI 2.0 does not, so the model tables have none).

use std::fmt::Write;

use fmu_model::xml::{
    attr, default_experiment, log_categories, model_info_attributes, opt_attr, unit_definitions,
    uuid_from_text, value_attributes, variable_attributes, ModelStructure, UUID_PLACEHOLDER,
};
use fmu_model::{si, Interface, LogCategory, TableError, VarType, Variable};

/// Name of the independent variable the layer adds to every model.
pub const TIME_NAME: &str = "time";

/// The model's interface with the independent variable `time` appended (value reference: one
/// above the model's largest), validated as a whole like the model's own table.
pub fn interface_with_time(model: &Interface) -> Result<Interface, TableError> {
    let mut variables = model.variables().to_vec();
    let vr = time_value_reference(model);
    variables
        .push(Variable::independent(vr, TIME_NAME).unit(si::S).describe("Simulation time (the FMU's clock)"));
    Interface::new(model.info().clone(), variables)
}

/// Value reference the layer gives `time` for a model's interface.
pub fn time_value_reference(model: &Interface) -> u32 {
    model.variables().iter().map(|v| v.value_reference + 1).max().unwrap_or(0)
}

/// The complete FMI 3.0 modelDescription.xml of an interface made by [`interface_with_time`].
pub fn model_description_xml(iface: &Interface) -> String {
    write(iface, &instantiation_token(iface))
}

/// The instantiation token of `iface`, `{8-4-4-4-12}` hex: an RFC 9562 version-8 UUID from a
/// 128-bit hash of the XML written without it, so that any change of the interface gives a
/// new token (and the FMI 3.0 token never equals the FMI 2.0 GUID: the XML differs).
pub fn instantiation_token(iface: &Interface) -> String {
    uuid_from_text(&write(iface, UUID_PLACEHOLDER))
}

/// The category's description with this standard's status names.
fn category_description(c: LogCategory) -> &'static str {
    match c {
        LogCategory::Events => "Model events and informational messages",
        LogCategory::Warning => "Messages of calls returning fmi3Warning",
        LogCategory::Discard => "Messages of calls returning fmi3Discard",
        LogCategory::Error => "Messages of calls returning fmi3Error",
        LogCategory::Fatal => "Messages of calls returning fmi3Fatal",
        LogCategory::Calls => "Trace of every FMI function call",
    }
}

fn model_variable(out: &mut String, v: &Variable) {
    let element = match v.var_type {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
    };
    let _ = write!(out, "    <{element}");
    variable_attributes(out, v);
    value_attributes(out, v);
    // FMI 3.0 names the state by value reference (FMI 2.0: by index).
    opt_attr(out, "derivative", v.derivative_of.map(|vr| vr.to_string()));
    out.push_str("/>\n");
}

fn unknowns(out: &mut String, element: &str, list: &[(u32, Option<String>)]) {
    for (vr, deps) in list {
        let _ = write!(out, "    <{element} valueReference=\"{vr}\"");
        opt_attr(out, "dependencies", deps.as_ref());
        out.push_str("/>\n");
    }
}

/// The full document for `iface` with the given token text.
fn write(iface: &Interface, token: &str) -> String {
    let info = iface.info();
    let caps = &info.capabilities;
    let mut out = String::with_capacity(4096 + 300 * iface.variables().len());
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription");
    attr(&mut out, "fmiVersion", "3.0");
    attr(&mut out, "modelName", &info.model_name);
    attr(&mut out, "instantiationToken", token);
    model_info_attributes(&mut out, info);
    out.push_str(">\n  <CoSimulation");
    attr(&mut out, "modelIdentifier", &info.model_identifier);
    for (name, on) in [
        ("needsExecutionTool", caps.needs_execution_tool),
        ("canBeInstantiatedOnlyOncePerProcess", caps.can_be_instantiated_only_once_per_process),
        ("canGetAndSetFMUState", caps.can_get_and_set_fmu_state),
        ("canSerializeFMUState", caps.can_serialize_fmu_state),
        ("providesDirectionalDerivatives", false),
        ("providesAdjointDerivatives", false),
        ("providesPerElementDependencies", false),
        ("canHandleVariableCommunicationStepSize", caps.can_handle_variable_communication_step_size),
    ] {
        attr(&mut out, name, on.to_string());
    }
    attr(&mut out, "maxOutputDerivativeOrder", caps.max_output_derivative_order.to_string());
    for (name, on) in [
        ("providesIntermediateUpdate", false),
        ("mightReturnEarlyFromDoStep", false),
        ("canReturnEarlyAfterIntermediateUpdate", false),
        ("hasEventMode", false),
        ("providesEvaluateDiscreteStates", false),
    ] {
        attr(&mut out, name, on.to_string());
    }
    out.push_str("/>\n");

    unit_definitions(&mut out, iface.units());
    log_categories(&mut out, category_description);
    default_experiment(&mut out, info);

    out.push_str("  <ModelVariables>\n");
    for v in iface.variables() {
        model_variable(&mut out, v);
    }
    out.push_str("  </ModelVariables>\n");

    // FMI 3.0 names the variables of the model structure by value reference.
    let structure = ModelStructure::of(iface, |vr| vr);
    if structure.is_empty() {
        out.push_str("  <ModelStructure/>\n");
    } else {
        out.push_str("  <ModelStructure>\n");
        unknowns(&mut out, "Output", &structure.outputs);
        unknowns(&mut out, "ContinuousStateDerivative", &structure.derivatives);
        unknowns(&mut out, "InitialUnknown", &structure.initial_unknowns);
        out.push_str("  </ModelStructure>\n");
    }
    out.push_str("</fmiModelDescription>\n");
    out
}
