//! The FMI 2.0 modelDescription.xml of a model's interface (Co-Simulation only) and the GUID
//! derived from it: this standard's artefacts, written from the standard-agnostic table.

use std::fmt::Write;

use fmu_model::xml::{
    attr, default_experiment, log_categories, model_info_attributes, opt_attr, unit_definitions,
    uuid_from_text, value_attributes, variable_attributes, ModelStructure, UUID_PLACEHOLDER,
};
use fmu_model::{Interface, Variable};

/// The complete modelDescription.xml of `iface`.
pub fn model_description_xml(iface: &Interface) -> String {
    write(iface, &guid(iface))
}

/// The GUID of `iface`, `{8-4-4-4-12}` hex: an RFC 9562 version-8 UUID from a 128-bit hash of
/// the XML written without it, so that any change of the interface gives a new GUID.
pub fn guid(iface: &Interface) -> String {
    uuid_from_text(&write(iface, UUID_PLACEHOLDER))
}

// Re-exported because `fmu_build` writes its documentation with the same escaping and number
// formats as this XML.
pub use fmu_model::xml::{escape, real, value};

fn scalar_variable(out: &mut String, iface: &Interface, index: usize, v: &Variable) {
    let _ = writeln!(out, "    <!-- Index {index} -->");
    out.push_str("    <ScalarVariable");
    variable_attributes(out, v);
    out.push_str(">\n      <");
    out.push_str(match v.var_type {
        fmu_model::VarType::Real => "Real",
        fmu_model::VarType::Integer => "Integer",
        fmu_model::VarType::Boolean => "Boolean",
    });
    value_attributes(out, v);
    opt_attr(out, "derivative", v.derivative_of.and_then(|s| iface.index_of(s)).map(|i| i.to_string()));
    out.push_str("/>\n    </ScalarVariable>\n");
}

fn unknowns(out: &mut String, element: &str, list: &[(usize, Option<String>)]) {
    if list.is_empty() {
        return;
    }
    let _ = writeln!(out, "    <{element}>");
    for (index, deps) in list {
        let _ = write!(out, "      <Unknown index=\"{index}\"");
        opt_attr(out, "dependencies", deps.as_ref());
        out.push_str("/>\n");
    }
    let _ = writeln!(out, "    </{element}>");
}

/// The full document for `iface` with the given GUID text.
pub(crate) fn write(iface: &Interface, guid: &str) -> String {
    let info = iface.info();
    let caps = &info.capabilities;
    let mut out = String::with_capacity(4096 + 400 * iface.variables().len());
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription");
    attr(&mut out, "fmiVersion", "2.0");
    attr(&mut out, "modelName", &info.model_name);
    attr(&mut out, "guid", guid);
    model_info_attributes(&mut out, info);
    out.push_str(">\n  <CoSimulation");
    attr(&mut out, "modelIdentifier", &info.model_identifier);
    for (name, on) in [
        ("needsExecutionTool", caps.needs_execution_tool),
        ("canHandleVariableCommunicationStepSize", caps.can_handle_variable_communication_step_size),
        ("canInterpolateInputs", caps.can_interpolate_inputs),
    ] {
        attr(&mut out, name, on.to_string());
    }
    attr(&mut out, "maxOutputDerivativeOrder", caps.max_output_derivative_order.to_string());
    for (name, on) in [
        ("canRunAsynchronuously", false),
        ("canBeInstantiatedOnlyOncePerProcess", caps.can_be_instantiated_only_once_per_process),
        ("canNotUseMemoryManagementFunctions", true),
        ("canGetAndSetFMUstate", caps.can_get_and_set_fmu_state),
        ("canSerializeFMUstate", caps.can_serialize_fmu_state),
        ("providesDirectionalDerivative", false),
    ] {
        attr(&mut out, name, on.to_string());
    }
    out.push_str("/>\n");

    unit_definitions(&mut out, iface.units());
    log_categories(&mut out, |c| c.description());
    default_experiment(&mut out, info);

    out.push_str("  <ModelVariables>\n");
    for (i, v) in iface.variables().iter().enumerate() {
        scalar_variable(&mut out, iface, i + 1, v);
    }
    out.push_str("  </ModelVariables>\n");

    // FMI 2.0 names the variables of the model structure by their 1-based index.
    let structure = ModelStructure::of(iface, |vr| iface.index_of(vr).unwrap_or(0));
    if structure.is_empty() {
        out.push_str("  <ModelStructure/>\n");
    } else {
        out.push_str("  <ModelStructure>\n");
        unknowns(&mut out, "Outputs", &structure.outputs);
        unknowns(&mut out, "Derivatives", &structure.derivatives);
        unknowns(&mut out, "InitialUnknowns", &structure.initial_unknowns);
        out.push_str("  </ModelStructure>\n");
    }
    out.push_str("</fmiModelDescription>\n");
    out
}
