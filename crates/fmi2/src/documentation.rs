//! `documentation/index.html` of an FMU, generated from the same variable table as the
//! model description: a description of the model (given by the FMU crate, as HTML) and
//! a table of every variable with its value reference, causality, variability, unit,
//! start value and description.

use curvebridge_cosim::{Start, Subsystem, VarType};

use crate::ModelInfo;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page. `about_html` is inserted as is (the FMU crate writes it).
pub fn index_html(info: &ModelInfo, model: &dyn Subsystem, guid: &str, about_html: &str) -> String {
    let mut rows = String::new();
    for v in model.variables() {
        let start = match &v.start {
            Some(Start::Real(x)) => format!("{x}"),
            Some(Start::Integer(x)) => x.to_string(),
            Some(Start::Boolean(x)) => x.to_string(),
            Some(Start::String(x)) => format!("\"{}\"", esc(x)),
            None => String::new(),
        };
        let ty = match v.var_type {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{ty}</td><td>{}</td><td>{:?}</td><td>{:?}</td><td>{}</td><td>{start}</td><td>{}</td></tr>\n",
            esc(&v.name),
            v.value_reference,
            v.causality,
            v.variability,
            esc(v.unit.as_deref().unwrap_or("")),
            esc(&v.description),
        ));
    }
    let exp = info
        .default_experiment
        .map(|d| {
            format!(
                "<p>Default experiment: {} s to {} s, communication step {} s.</p>",
                d.start_time, d.stop_time, d.step_size
            )
        })
        .unwrap_or_default();
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title>\n<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}</style></head><body>\n<h1>{name} <small>({id}.fmu)</small></h1>\n<p>{desc}</p>\n{about_html}\n<h2>FMI</h2>\n<p>FMI 2.0 co-simulation, modelIdentifier <code>{id}</code>, GUID <code>{guid}</code>. Variable step size, FMU state get/set/serialise supported; directional derivatives, input interpolation and asynchronous steps are not. Non-finite Real inputs are refused with fmi2Error. Log categories: logEvents, logCalls, logStatusWarning, logStatusError, logStatusFatal (errors are always logged).</p>\n{exp}\n<h2>Variables</h2>\n<table><tr><th>name</th><th>type</th><th>vr</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>description</th></tr>\n{rows}</table>\n</body></html>\n",
        name = esc(model.model_name()),
        id = esc(&info.model_identifier),
        desc = esc(&info.description),
    )
}
