//! Parameter (and input start) values for the FMUs of a system: from the SSD's parameter
//! bindings and from `--set <component>.<variable>=<value>`, checked against each FMU's
//! variable table (exists, is a parameter or input, has the value's type) and set while
//! the FMU is instantiated, before fmi2SetupExperiment (FMI 2.0.5 §4.2.4).

use crate::error::Error;
use crate::fmu::FmuSubsystem;
use crate::ssp::SspParameter;
use curvebridge_cosim::{Causality, Start, Subsystem, VarType};
use curvebridge_fmi2::spelling::FmiName;

/// Index of the component whose name followed by '.' starts `name` (longest match).
pub fn component_of(name: &str, components: &[String]) -> Option<usize> {
    components
        .iter()
        .enumerate()
        .filter(|(_, c)| {
            name.len() > c.len() && name.starts_with(c.as_str()) && name.as_bytes()[c.len()] == b'.'
        })
        .max_by_key(|(_, c)| c.len())
        .map(|(i, _)| i)
}

/// Parse `<component>.<variable>=<value>`, the value read as the variable's type.
pub fn parse_set(
    text: &str,
    fmus: &[FmuSubsystem],
    components: &[String],
) -> crate::Result<SspParameter> {
    let (name, value) = text.split_once('=').ok_or_else(|| {
        Error::System(format!(
            "--set '{text}': expected <component>.<variable>=<value>"
        ))
    })?;
    let (name, value) = (name.trim(), value.trim());
    let c = component_of(name, components).ok_or_else(|| {
        Error::System(format!(
            "--set '{text}': '{name}' does not start with a component of the system ({}) and '.'",
            components.join(", ")
        ))
    })?;
    let variable = &name[components[c].len() + 1..];
    let v = fmus[c]
        .variables()
        .iter()
        .find(|v| v.name == variable)
        .ok_or_else(|| {
            Error::System(format!(
                "--set '{text}': component '{}' has no variable '{variable}'",
                components[c]
            ))
        })?;
    let bad = |t: &str| {
        Error::System(format!(
            "--set '{text}': '{value}' is not a valid {t} value for '{name}'"
        ))
    };
    let value = match v.var_type {
        VarType::Real => Start::Real(value.parse().map_err(|_| bad("Real"))?),
        VarType::Integer => Start::Integer(value.parse().map_err(|_| bad("Integer"))?),
        VarType::Boolean => Start::Boolean(match value {
            "true" | "1" => true,
            "false" | "0" => false,
            _ => return Err(bad("Boolean")),
        }),
        VarType::String => Start::String(value.to_string()),
    };
    Ok(SspParameter {
        component: components[c].clone(),
        variable: variable.to_string(),
        value,
    })
}

/// Set every value on its FMU, in order (a later value for a variable wins).
pub fn apply(
    fmus: &mut [FmuSubsystem],
    components: &[String],
    values: &[SspParameter],
) -> crate::Result<()> {
    for p in values {
        let what = format!("parameter '{}.{}'", p.component, p.variable);
        let k = components
            .iter()
            .position(|c| *c == p.component)
            .ok_or_else(|| {
                Error::System(format!("{what}: there is no component '{}'", p.component))
            })?;
        let v = fmus[k]
            .variables()
            .iter()
            .find(|v| v.name == p.variable)
            .ok_or_else(|| {
                Error::System(format!(
                    "{what}: unknown parameter, the FMU of '{}' has no variable '{}'",
                    p.component, p.variable
                ))
            })?
            .clone();
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            return Err(Error::System(format!(
                "{what}: causality mismatch, the variable is an {} (only parameters and inputs can be given values)",
                v.causality.fmi_name()
            )));
        }
        let vr = [v.value_reference];
        let f = &mut fmus[k];
        let r = match (v.var_type, &p.value) {
            (VarType::Real, Start::Real(x)) => f.set_real(&vr, &[*x]),
            (VarType::Real, Start::Integer(i)) => f.set_real(&vr, &[*i as f64]),
            (VarType::Integer, Start::Integer(i)) => f.set_integer(&vr, &[*i]),
            (VarType::Boolean, Start::Boolean(b)) => f.set_boolean(&vr, &[*b]),
            (VarType::String, Start::String(s)) => f.set_string(&vr, &[s.as_str()]),
            (t, val) => {
                return Err(Error::System(format!(
                    "{what}: type mismatch, the variable is {t:?} but the value is {val:?}"
                )));
            }
        };
        r.map_err(|e| Error::System(format!("{what}: {e}")))?;
    }
    Ok(())
}
