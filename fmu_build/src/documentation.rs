//! documentation/index.html of each FMU: the model's own text plus its variable table.

use fmu_model::{Interface, Value, VarType};

use fmi2_export::model_description::escape;

fn value(v: Option<Value>) -> String {
    v.map(fmi2_export::model_description::value).unwrap_or_default()
}

/// The whole page of the FMI 2.0 FMU: title, the model's text, then every variable with unit
/// and meaning.
pub fn page(interface: &Interface, body: &str) -> String {
    let standard =
        format!("FMI 2.0 Co-Simulation, GUID <code>{}</code>", escape(&fmi2_export::guid(interface)));
    page_for(interface, body, &standard, |t| match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    })
}

/// The page of the FMI 3.0 FMU (`interface` with the layer's `time`): the same text and table,
/// the standard's name and the instantiation token, and what FMI 3.0 changes for the inputs.
pub fn page_fmi3(interface: &Interface, body: &str) -> String {
    let standard = format!(
        "FMI 3.0 Co-Simulation, instantiation token <code>{}</code>. The same model, variables, units \
         and numbers as the FMI 2.0 FMU, plus the independent variable <code>time</code>. FMI 3.0 has \
         no input derivatives: inputs are held constant over each communication step (the FMI 2.0 \
         build interpolates them linearly when the importer sets their derivatives). To reproduce an \
         FMI 2.0 run with input derivatives, for example the wave passage of ground.rightFromLag, use \
         communication steps small against the input's variation (the internal time step, \
         solver.timeStep, gives the same grid)",
        escape(&fmi3_export::instantiation_token(interface))
    );
    page_for(interface, body, &standard, |t| match t {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
    })
}

/// The page for one standard: its sentence about the FMU and its names of the base types.
fn page_for(
    interface: &Interface,
    body: &str,
    standard: &str,
    type_name: fn(VarType) -> &'static str,
) -> String {
    let info = interface.info();
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{name}</title>\n\
         <style>body{{font-family:sans-serif;max-width:60em;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left}}code{{white-space:nowrap}}</style></head><body>\n\
         <h1>{name}</h1>\n<p>{description}</p>\n<p>{standard}, version {version}.</p>\n{body}\n",
        name = escape(&info.model_name),
        description = escape(info.description.as_deref().unwrap_or("")),
        version = escape(info.version.as_deref().unwrap_or("")),
    );
    html.push_str("<h2>Variables</h2>\n<table><tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>start</th><th>min</th><th>max</th><th>meaning</th></tr>\n");
    for v in interface.variables() {
        let causality = v.causality.name();
        html.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{causality}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&v.name),
            type_name(v.var_type),
            v.unit.map(|u| u.name).unwrap_or(""),
            value(v.start),
            value(v.min),
            value(v.max),
            escape(v.description.as_deref().unwrap_or("")),
        ));
    }
    html.push_str("</table>\n</body></html>\n");
    html
}

/// MaglevBridge: what the model is, its equations and the project's decisions.
pub fn maglev_bridge() -> String {
    include_str!("maglev_bridge.html").to_string()
}

/// NullOutputs: what it is for.
pub fn null_outputs() -> String {
    "<p>An FMU with MaglevBridge's inputs and outputs and no equations: every output reads 0. \
     Timing an importer's loop on it measures the importer's own cost (see BENCHMARKS.md).</p>"
        .to_string()
}

/// GroundMotion: what it plays back and how it connects to MaglevBridge.
pub fn ground_motion() -> String {
    use maglev_models::ground_motion::{EL_CENTRO_180, EL_CENTRO_UP};
    format!(
        "<h2>What it is</h2><p>Plays back a PEER ground-motion record from <code>resources/</code> \
     (choose it with <code>record.number</code>; provenance in <code>resources/PROVENANCE.md</code>) as the \
     horizontal displacement of the left tower, and of the right tower delayed by \
     <code>bridge.span / ground.waveSpeed</code>. Accelerations (.AT2, in g) are integrated twice with the \
     trapezoidal rule from rest, without further baseline correction (the PEER records are already \
     corrected); displacements (.DT2, in cm) are converted to m. Between samples the displacement is \
     linear, and its first output derivative is the slope of that segment.</p>\
     <h2>Vertical motion</h2><p><code>record.verticalNumber</code> chooses a second record (numbered as \
     <code>record.number</code>; {EL_CENTRO_UP} is El Centro 1940's vertical component, {EL_CENTRO_180} its horizontal 180 from \
     the same processing), played the same way, scaled by <code>record.verticalScale</code>, as \
     <code>ground.verticalDisplacementLeft</code> and <code>ground.verticalDisplacementRight</code> (upward \
     positive, the right one delayed as the horizontal). Its default, 0, plays none: both are 0.</p>\
     <h2>With MaglevBridge</h2><p>Connect <code>ground.displacementLeft</code>, \
     <code>ground.displacementRight</code>, <code>ground.verticalDisplacementLeft</code> and \
     <code>ground.verticalDisplacementRight</code> to the inputs of the same names of MaglevBridge.fmu and \
     set MaglevBridge's <code>ground.rightFromLag = false</code>, so that it takes the right tower from this \
     FMU.</p>"
    )
}
