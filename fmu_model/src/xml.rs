//! Pieces of modelDescription.xml that FMI 2.0 and FMI 3.0 write alike: attribute escaping,
//! number formats, the model's header attributes, `<UnitDefinitions>`, `<LogCategories>`,
//! `<DefaultExperiment>`, the model-structure selections, and the UUID (FMI 2.0 GUID, FMI 3.0
//! instantiation token) hashed from the document. Each FMI layer writes its own schema around
//! them; here nothing names a standard.

use std::fmt::Write;

use crate::{
    Causality, Initial, Interface, LogCategory, ModelInfo, UnitDefinition, Value, Variability, Variable,
};

/// The UUID text the document is hashed with before the real one is known.
pub const UUID_PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

/// Escapes text for a double-quoted XML attribute; characters XML 1.0 cannot carry become U+FFFD.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            c if (c as u32) < 0x20 || c == '\u{FFFE}' || c == '\u{FFFF}' => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

/// Formats an f64 as an xs:double that parses back to the same bits.
pub fn real(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 { "INF" } else { "-INF" }.into()
    } else {
        format!("{x:?}")
    }
}

/// A value as the XML writes it (Reals in their shortest exact form).
pub fn value(v: Value) -> String {
    match v {
        Value::Real(x) => real(x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
    }
}

/// The `variability` attribute value.
pub fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The `initial` attribute value; `None` where the attribute is left out (the default).
pub fn initial(i: Initial) -> Option<&'static str> {
    match i {
        Initial::Default => None,
        Initial::Exact => Some("exact"),
        Initial::Approx => Some("approx"),
        Initial::Calculated => Some("calculated"),
    }
}

/// Appends ` name="value"`, escaped.
pub fn attr(out: &mut String, name: &str, value: impl AsRef<str>) {
    let _ = write!(out, " {name}=\"{}\"", escape(value.as_ref()));
}

/// Appends ` name="value"` if there is a value.
pub fn opt_attr(out: &mut String, name: &str, value: Option<impl AsRef<str>>) {
    if let Some(v) = value {
        attr(out, name, v);
    }
}

/// Appends a variable's identity attributes: name, valueReference, description, causality,
/// variability and initial.
pub fn variable_attributes(out: &mut String, v: &Variable) {
    attr(out, "name", &v.name);
    attr(out, "valueReference", v.value_reference.to_string());
    opt_attr(out, "description", v.description.as_ref());
    attr(out, "causality", v.causality.name());
    attr(out, "variability", variability(v.variability));
    opt_attr(out, "initial", initial(v.initial));
}

/// Appends a variable's value attributes: unit, min, max, nominal and start.
pub fn value_attributes(out: &mut String, v: &Variable) {
    opt_attr(out, "unit", v.unit.map(|u| u.name));
    opt_attr(out, "min", v.min.map(value));
    opt_attr(out, "max", v.max.map(value));
    opt_attr(out, "nominal", v.nominal.map(real));
    opt_attr(out, "start", v.start.map(value));
}

/// Appends the optional descriptive attributes of `<fmiModelDescription>` that follow the
/// GUID or token (description to license, then generationTool and the naming convention).
pub fn model_info_attributes(out: &mut String, info: &ModelInfo) {
    opt_attr(out, "description", info.description.as_ref());
    opt_attr(out, "author", info.author.as_ref());
    opt_attr(out, "version", info.version.as_ref());
    opt_attr(out, "copyright", info.copyright.as_ref());
    opt_attr(out, "license", info.license.as_ref());
    attr(out, "generationTool", &info.generation_tool);
    attr(out, "variableNamingConvention", "structured");
}

/// Appends `<UnitDefinitions>` (nothing when there are no units).
pub fn unit_definitions(out: &mut String, units: &[UnitDefinition]) {
    if units.is_empty() {
        return;
    }
    out.push_str("  <UnitDefinitions>\n");
    for u in units {
        out.push_str("    <Unit");
        attr(out, "name", u.name);
        out.push_str(">\n      <BaseUnit");
        let names = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
        for (name, e) in names.iter().zip(u.exponents()) {
            if e != 0 {
                attr(out, name, e.to_string());
            }
        }
        if u.factor != 1.0 {
            attr(out, "factor", real(u.factor));
        }
        out.push_str("/>\n    </Unit>\n");
    }
    out.push_str("  </UnitDefinitions>\n");
}

/// Appends `<LogCategories>`; `description` words each category in its standard's status names.
pub fn log_categories(out: &mut String, description: impl Fn(LogCategory) -> &'static str) {
    out.push_str("  <LogCategories>\n");
    for c in LogCategory::ALL {
        out.push_str("    <Category");
        attr(out, "name", c.name());
        attr(out, "description", description(c));
        out.push_str("/>\n");
    }
    out.push_str("  </LogCategories>\n");
}

/// Appends `<DefaultExperiment>` if the model has one.
pub fn default_experiment(out: &mut String, info: &ModelInfo) {
    if let Some(de) = &info.default_experiment {
        out.push_str("  <DefaultExperiment");
        opt_attr(out, "startTime", de.start.map(real));
        opt_attr(out, "stopTime", de.stop.map(real));
        opt_attr(out, "tolerance", de.tolerance.map(real));
        opt_attr(out, "stepSize", de.step.map(real));
        out.push_str("/>\n");
    }
}

/// The variables of the model structure, in table order, each with its (sorted, unique)
/// dependencies where the table gives them. Both standards list the same variables; they
/// differ only in how a variable is named (FMI 2.0 by index, FMI 3.0 by value reference),
/// which `id` gives.
pub struct ModelStructure<Id> {
    /// The outputs and, where known, the variables each depends on, space-separated.
    pub outputs: Vec<(Id, Option<String>)>,
    /// The derivatives of continuous states.
    pub derivatives: Vec<(Id, Option<String>)>,
    /// The initial unknowns: outputs, calculated parameters, states and derivatives that are
    /// approx or calculated at initialization.
    pub initial_unknowns: Vec<(Id, Option<String>)>,
}

impl<Id: Ord + Copy + ToString> ModelStructure<Id> {
    /// The model structure of `iface`, naming each variable by `id(value reference)`.
    pub fn of(iface: &Interface, id: impl Fn(u32) -> Id) -> Self {
        let vars = iface.variables();
        let outputs = vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| {
                let deps = v.dependencies.as_ref().map(|d| {
                    let mut ids: Vec<Id> = d.iter().map(|&vr| id(vr)).collect();
                    ids.sort_unstable();
                    ids.dedup();
                    ids.iter().map(Id::to_string).collect::<Vec<_>>().join(" ")
                });
                (id(v.value_reference), deps)
            })
            .collect();
        let derivatives = vars
            .iter()
            .filter(|v| v.derivative_of.is_some())
            .map(|v| (id(v.value_reference), None))
            .collect();
        let is_state = |v: &Variable| vars.iter().any(|d| d.derivative_of == Some(v.value_reference));
        let approx_or_calc =
            |v: &Variable| matches!(v.effective_initial(), Some(Initial::Approx | Initial::Calculated));
        let initial_unknowns = vars
            .iter()
            .filter(|v| {
                (v.causality == Causality::Output && approx_or_calc(v))
                    || v.causality == Causality::CalculatedParameter
                    || ((v.derivative_of.is_some() || is_state(v)) && approx_or_calc(v))
            })
            .map(|v| (id(v.value_reference), None))
            .collect();
        Self { outputs, derivatives, initial_unknowns }
    }

    /// Whether there is nothing to list (`<ModelStructure/>`).
    pub fn is_empty(&self) -> bool {
        self.outputs.is_empty() && self.derivatives.is_empty() && self.initial_unknowns.is_empty()
    }
}

/// FNV-1a, 128 bit.
fn fnv1a128(bytes: &[u8]) -> u128 {
    let mut h: u128 = 0x6c62272e07bb014262b821756295c58d;
    for &b in bytes {
        h ^= u128::from(b);
        h = h.wrapping_mul(0x0000000001000000000000000000013B);
    }
    h
}

/// `{8-4-4-4-12}` hex: an RFC 9562 version-8 UUID from a 128-bit hash of `text`, so that any
/// change of the text (the document written with [`UUID_PLACEHOLDER`]) gives a new UUID.
pub fn uuid_from_text(text: &str) -> String {
    let mut h = fnv1a128(text.as_bytes()).to_be_bytes();
    h[6] = (h[6] & 0x0f) | 0x80; // version 8
    h[8] = (h[8] & 0x3f) | 0x80; // RFC variant
    let hex: String = h.iter().map(|b| format!("{b:02x}")).collect();
    format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escaping_covers_markup_whitespace_and_characters_xml_cannot_carry() {
        assert_eq!(
            escape("a<b>&\"'\t\n\r\u{1}\u{FFFE}z"),
            "a&lt;b&gt;&amp;&quot;&apos;&#9;&#10;&#13;\u{FFFD}\u{FFFD}z"
        );
    }

    #[test]
    fn reals_round_trip_and_name_the_special_values() {
        assert_eq!(real(0.1), "0.1");
        assert_eq!(real(f64::NEG_INFINITY), "-INF");
        assert_eq!(real(f64::NAN), "NaN");
        assert_eq!(uuid_from_text("x").len(), 38);
    }
}
