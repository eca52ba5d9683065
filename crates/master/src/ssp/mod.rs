//! SSP 1.0 system descriptions (Modelica Association, "System Structure and
//! Parameterization" 1.0): which FMUs form the system, their connectors, the connections
//! between them and the parameter values.
//!
//! Read: a `.ssp` archive (zip with `SystemStructure.ssd` at its root and the FMUs,
//! usually under `resources/`), an unpacked SSP directory, or a `.ssd` file. Supported:
//! one flat system of FMU components; parameter bindings on the system (names
//! `<component>.<variable>`) and on components (variable names), each either inline
//! (`ssd:ParameterValues` / `ssv:ParameterSet`) or a referenced `.ssv` file, with an
//! optional `prefix`. Rejected with a clear error: nested systems, signal dictionaries,
//! connections to system-level connectors.
//!
//! Write: [`write_system_ssp`] (see [`write`]).

mod schema;
pub mod write;

pub use write::{
    connect_by_name, default_parameters, write_coupled_ssp, write_coupled_ssp_with,
    write_system_ssp,
};

use crate::error::Error;
use curvebridge_cosim::{Causality, Start, VarType};
use curvebridge_fmi2::spelling::FmiName;
use std::path::{Path, PathBuf};

/// The kind of an SSP connector (SSP 1.0 §5.3.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConnectorKind {
    Input,
    Output,
    Inout,
    Parameter,
    CalculatedParameter,
}

curvebridge_fmi2::fmi_names!(ConnectorKind {
    Input => "input",
    Output => "output",
    Inout => "inout",
    Parameter => "parameter",
    CalculatedParameter => "calculatedParameter",
});

impl ConnectorKind {
    /// The connector kind of an FMU variable of this causality (none for locals and the
    /// independent variable).
    pub fn of_causality(c: Causality) -> Option<Self> {
        match c {
            Causality::Input => Some(Self::Input),
            Causality::Output => Some(Self::Output),
            Causality::Parameter => Some(Self::Parameter),
            Causality::CalculatedParameter => Some(Self::CalculatedParameter),
            Causality::Local | Causality::Independent => None,
        }
    }
}

/// A connector declared on a component.
#[derive(Debug, Clone, PartialEq)]
pub struct SspConnector {
    pub name: String,
    pub kind: ConnectorKind,
    /// The declared type, if the connector names one.
    pub var_type: Option<VarType>,
}

/// One FMU of the system.
#[derive(Debug, Clone, PartialEq)]
pub struct SspComponent {
    /// Instance name, unique in the system.
    pub name: String,
    /// The FMU file (resolved against the SSP root when read).
    pub source: PathBuf,
    pub connectors: Vec<SspConnector>,
}

/// A connection from an output connector to an input connector, as
/// (component name, connector name) pairs.
#[derive(Debug, Clone, PartialEq)]
pub struct SspConnection {
    pub from: (String, String),
    pub to: (String, String),
}

/// A parameter value for a variable of a component.
#[derive(Debug, Clone, PartialEq)]
pub struct SspParameter {
    pub component: String,
    pub variable: String,
    pub value: Start,
}

/// A system read from an SSP file, with its references checked.
#[derive(Debug)]
pub struct SspSystem {
    pub name: String,
    /// Directory holding SystemStructure.ssd; relative sources resolve against it.
    pub root: PathBuf,
    pub components: Vec<SspComponent>,
    pub connections: Vec<SspConnection>,
    /// Parameter values in file order (a later value for the same variable wins).
    pub parameters: Vec<SspParameter>,
    /// `ssd:DefaultExperiment` times (s).
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    _unpacked: Option<tempfile::TempDir>,
}

impl SspSystem {
    /// Read `.ssp` (zip), an SSP directory or a `.ssd` file.
    pub fn open(path: &Path) -> crate::Result<SspSystem> {
        let (unpacked, ssd_path) = if path.is_dir() {
            (None, path.join("SystemStructure.ssd"))
        } else if !path.exists() {
            return Err(Error::Ssp(format!(
                "system file {} does not exist",
                path.display()
            )));
        } else if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ssd"))
        {
            (None, path.to_path_buf())
        } else {
            let tmp = crate::archive::unzip_to_tempdir(path, "curvebridge-ssp-")?;
            let ssd = tmp.path().join("SystemStructure.ssd");
            (Some(tmp), ssd)
        };
        let origin = if unpacked.is_some() {
            format!("{}!SystemStructure.ssd", path.display())
        } else {
            ssd_path.display().to_string()
        };
        let xml = std::fs::read_to_string(&ssd_path)
            .map_err(|e| Error::Ssp(format!("cannot read {origin}: {e}")))?;
        let root = ssd_path
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_else(|| PathBuf::from("."));
        let mut sys = parse_ssd(&xml, &origin, &root)?;
        sys._unpacked = unpacked;
        Ok(sys)
    }

    /// The component of this name.
    pub fn component(&self, name: &str) -> Option<&SspComponent> {
        self.components.iter().find(|c| c.name == name)
    }
}

/// Parse the text of a SystemStructure.ssd whose relative references resolve against `root`.
pub fn parse_ssd(xml: &str, origin: &str, root: &Path) -> crate::Result<SspSystem> {
    let ssd: schema::Ssd = quick_xml::de::from_str(xml).map_err(|e| {
        Error::Ssp(format!(
            "{origin}: not a valid SSP 1.0 SystemStructureDescription: {e}"
        ))
    })?;
    let sys = ssd.system;
    let elements = sys.elements.unwrap_or_default();
    if !elements.systems.is_empty() {
        return Err(Error::Ssp(format!(
            "{origin}: nested systems are not supported"
        )));
    }
    if !elements.signal_dictionary_references.is_empty() {
        return Err(Error::Ssp(format!(
            "{origin}: signal dictionaries are not supported"
        )));
    }
    let mut components: Vec<SspComponent> = Vec::new();
    let mut parameters = Vec::new();
    for c in elements.components {
        if components.iter().any(|k| k.name == c.name) {
            return Err(Error::Ssp(format!(
                "{origin}: two components are named '{}'",
                c.name
            )));
        }
        if let Some(kind) = c.kind.as_deref()
            && kind != "application/x-fmu-sharedlibrary"
        {
            return Err(Error::Ssp(format!(
                "{origin}: component '{}' has type '{kind}'; only FMUs (application/x-fmu-sharedlibrary) are supported",
                c.name
            )));
        }
        let mut connectors = Vec::new();
        for k in c.connectors.unwrap_or_default().connectors {
            let kind = ConnectorKind::from_fmi_name(&k.kind).ok_or_else(|| {
                Error::Ssp(format!(
                    "{origin}: connector '{}.{}' has unknown kind '{}'",
                    c.name, k.name, k.kind
                ))
            })?;
            let var_type = if k.real.is_some() {
                Some(VarType::Real)
            } else if k.integer.is_some() || k.enumeration.is_some() {
                Some(VarType::Integer)
            } else if k.boolean.is_some() {
                Some(VarType::Boolean)
            } else if k.string.is_some() {
                Some(VarType::String)
            } else {
                None
            };
            connectors.push(SspConnector {
                name: k.name,
                kind,
                var_type,
            });
        }
        for b in c.parameter_bindings.unwrap_or_default().bindings {
            for (name, value) in binding_values(&b, origin, root)? {
                parameters.push(SspParameter {
                    component: c.name.clone(),
                    variable: name,
                    value,
                });
            }
        }
        let source = resolve(root, &c.source)
            .map_err(|e| Error::Ssp(format!("{origin}: component '{}': source: {e}", c.name)))?;
        components.push(SspComponent {
            name: c.name,
            source,
            connectors,
        });
    }
    // System-level bindings name "<component>.<variable>".
    let mut system_params = Vec::new();
    for b in sys.parameter_bindings.unwrap_or_default().bindings {
        for (name, value) in binding_values(&b, origin, root)? {
            let comp = components
                .iter()
                .filter(|c| name.starts_with(&format!("{}.", c.name)))
                .max_by_key(|c| c.name.len())
                .ok_or_else(|| {
                    Error::Ssp(format!(
                        "{origin}: system parameter '{name}' does not start with a component name \
                         followed by '.' (components: {})",
                        names(&components)
                    ))
                })?;
            system_params.push(SspParameter {
                component: comp.name.clone(),
                variable: name[comp.name.len() + 1..].to_string(),
                value,
            });
        }
    }
    // Component bindings first, then the system's, which override them.
    parameters.extend(system_params);
    let mut connections = Vec::new();
    for (i, c) in sys
        .connections
        .unwrap_or_default()
        .connections
        .into_iter()
        .enumerate()
    {
        let what = format!(
            "connection {} ({}.{} -> {}.{})",
            i + 1,
            c.start_element.as_deref().unwrap_or("<system>"),
            c.start_connector,
            c.end_element.as_deref().unwrap_or("<system>"),
            c.end_connector
        );
        let (Some(se), Some(ee)) = (c.start_element, c.end_element) else {
            return Err(Error::Ssp(format!(
                "{origin}: {what}: connections to system-level connectors are not supported"
            )));
        };
        let from = check_end(&components, &se, &c.start_connector, true, origin, &what)?;
        let to = check_end(&components, &ee, &c.end_connector, false, origin, &what)?;
        if let (Some(a), Some(b)) = (from, to)
            && a != b
        {
            return Err(Error::Ssp(format!(
                "{origin}: {what}: type mismatch, {se}.{} is {a:?} but {ee}.{} is {b:?}",
                c.start_connector, c.end_connector
            )));
        }
        connections.push(SspConnection {
            from: (se, c.start_connector),
            to: (ee, c.end_connector),
        });
    }
    let de = ssd.default_experiment.unwrap_or_default();
    Ok(SspSystem {
        name: sys.name.or(ssd.name).unwrap_or_else(|| "system".into()),
        root: root.to_path_buf(),
        components,
        connections,
        parameters,
        start_time: de.start_time,
        stop_time: de.stop_time,
        _unpacked: None,
    })
}

fn names(components: &[SspComponent]) -> String {
    let v: Vec<&str> = components.iter().map(|c| c.name.as_str()).collect();
    v.join(", ")
}

/// Check one end of a connection against the declared components and connectors; returns
/// the connector's declared type, if any.
fn check_end(
    components: &[SspComponent],
    element: &str,
    connector: &str,
    is_start: bool,
    origin: &str,
    what: &str,
) -> crate::Result<Option<VarType>> {
    let comp = components.iter().find(|c| c.name == element).ok_or_else(|| {
        Error::Ssp(format!(
            "{origin}: {what}: dangling connection, there is no component '{element}' (components: {})",
            names(components)
        ))
    })?;
    if comp.connectors.is_empty() {
        // Connectors are optional in SSP; the FMU's variables are checked at load.
        return Ok(None);
    }
    let k = comp
        .connectors
        .iter()
        .find(|k| k.name == connector)
        .ok_or_else(|| {
            Error::Ssp(format!(
                "{origin}: {what}: component '{element}' has no connector '{connector}'"
            ))
        })?;
    let ok = match k.kind {
        ConnectorKind::Inout => true,
        ConnectorKind::Output | ConnectorKind::CalculatedParameter => is_start,
        ConnectorKind::Input | ConnectorKind::Parameter => !is_start,
    };
    if !ok {
        return Err(Error::Ssp(format!(
            "{origin}: {what}: causality mismatch, connector '{element}.{connector}' is an {} but a connection {} must be an {}",
            k.kind.fmi_name(),
            if is_start { "starts at" } else { "ends at" },
            if is_start { "output" } else { "input" }
        )));
    }
    Ok(k.var_type)
}

/// Resolve a source attribute (relative URI or `file:` URI) against the SSP root.
fn resolve(root: &Path, source: &str) -> crate::Result<PathBuf> {
    if source.starts_with("file:") {
        return Ok(curvebridge_fmi2::uri::resource_path(source)?);
    }
    let p = PathBuf::from(curvebridge_fmi2::uri::percent_decode(source)?);
    Ok(if p.is_absolute() { p } else { root.join(p) })
}

/// The (name, value) pairs of one parameter binding, inline or from its .ssv file, with the
/// binding's prefix removed.
fn binding_values(
    b: &schema::ParameterBinding,
    origin: &str,
    root: &Path,
) -> crate::Result<Vec<(String, Start)>> {
    let owned;
    let (set, from) = match (&b.values, &b.source) {
        (Some(v), _) => (&v.set, origin.to_string()),
        (None, Some(src)) => {
            let path = resolve(root, src)
                .map_err(|e| Error::Ssp(format!("{origin}: parameter binding source: {e}")))?;
            let text = std::fs::read_to_string(&path).map_err(|e| {
                Error::Ssp(format!(
                    "{origin}: parameter binding source '{src}' ({}): {e}",
                    path.display()
                ))
            })?;
            let from = path.display().to_string();
            owned = quick_xml::de::from_str::<schema::ParameterSet>(&text).map_err(|e| {
                Error::Ssp(format!("{from}: not a valid SSP 1.0 ParameterSet: {e}"))
            })?;
            (&owned, from)
        }
        (None, None) => {
            return Err(Error::Ssp(format!(
                "{origin}: a ParameterBinding has neither a source nor inline ParameterValues"
            )));
        }
    };
    let prefix = b.prefix.as_deref().unwrap_or("");
    let mut out = Vec::new();
    for p in set.parameters.iter().flat_map(|p| p.parameters.iter()) {
        let value = if let Some(v) = &p.real {
            Start::Real(v.value)
        } else if let Some(v) = &p.integer {
            Start::Integer(v.value)
        } else if let Some(v) = &p.boolean {
            Start::Boolean(v.value)
        } else if let Some(v) = &p.string {
            Start::String(v.value.clone())
        } else if p.enumeration.is_some() {
            return Err(Error::Ssp(format!(
                "{from}: parameter '{}': enumeration values are not supported",
                p.name
            )));
        } else {
            return Err(Error::Ssp(format!(
                "{from}: parameter '{}' has no value (Real, Integer, Boolean or String)",
                p.name
            )));
        };
        let name = p.name.strip_prefix(prefix).ok_or_else(|| {
            Error::Ssp(format!(
                "{from}: parameter '{}' does not start with the binding prefix '{prefix}'",
                p.name
            ))
        })?;
        out.push((name.to_string(), value));
    }
    Ok(out)
}

#[cfg(test)]
mod tests;
