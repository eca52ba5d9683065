//! Writing an SSP 1.0 archive that third-party SSP tools (FMPy's `simulate_ssp`,
//! OMSimulator, libcosim) can run: `SystemStructure.ssd` with one component per FMU, a
//! connector for every input, output and parameter (typed, from the FMU's
//! modelDescription.xml), every connection, the parameter values as inline
//! `ssv:ParameterSet`s, and the FMUs themselves under `resources/`.

use super::{SspConnection, SspParameter};
use crate::error::Error;
use crate::model_description::ModelDescription;
use curvebridge_cosim::{Causality, Start, VarType};
use curvebridge_fmi2::spelling::FmiName;
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use std::io::Write;
use std::path::Path;

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// Connect every output of one FMU to the input of the same name of every other FMU
/// (curvebridge's FMUs name each coupling variable the same on both sides). `fmus` are
/// (component name, model description) pairs; only same-typed pairs are connected.
pub fn connect_by_name(fmus: &[(&str, &ModelDescription)]) -> Vec<SspConnection> {
    let mut out = Vec::new();
    for (i, (a, ma)) in fmus.iter().enumerate() {
        for va in ma
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
        {
            for (j, (b, mb)) in fmus.iter().enumerate() {
                if i == j {
                    continue;
                }
                if mb.variables.iter().any(|v| {
                    v.causality == Causality::Input
                        && v.name == va.name
                        && v.var_type == va.var_type
                }) {
                    out.push(SspConnection {
                        from: (a.to_string(), va.name.clone()),
                        to: (b.to_string(), va.name.clone()),
                    });
                }
            }
        }
    }
    out
}

/// The start value of every parameter of an FMU, as parameter values of `component`.
pub fn default_parameters(component: &str, md: &ModelDescription) -> Vec<SspParameter> {
    md.variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .filter_map(|v| {
            v.start.clone().map(|value| SspParameter {
                component: component.to_string(),
                variable: v.name.clone(),
                value,
            })
        })
        .collect()
}

/// Write `out` coupling `fmus` ((component name, FMU file) pairs) as shipped: every
/// output connected to the same-named input of the other FMUs ([`connect_by_name`]),
/// every parameter at its start value ([`default_parameters`]), and the default
/// experiment of the first FMU that declares a stop time. Returns the connections made.
pub fn write_coupled_ssp(
    out: &Path,
    system_name: &str,
    fmus: &[(&str, &Path)],
) -> crate::Result<Vec<SspConnection>> {
    write_coupled_ssp_with(out, system_name, fmus, &[], None)
}

/// [`write_coupled_ssp`] with parameter values `overrides` in place of the start values
/// of the same variables, and `experiment` ((start, stop) in s) in place of the FMUs'
/// default experiment when given.
pub fn write_coupled_ssp_with(
    out: &Path,
    system_name: &str,
    fmus: &[(&str, &Path)],
    overrides: &[SspParameter],
    experiment: Option<(f64, f64)>,
) -> crate::Result<Vec<SspConnection>> {
    let mut mds = Vec::new();
    for (name, path) in fmus {
        mds.push((*name, ModelDescription::from_fmu(path)?));
    }
    let refs: Vec<(&str, &ModelDescription)> = mds.iter().map(|(n, m)| (*n, m)).collect();
    let connections = connect_by_name(&refs);
    if connections.is_empty() {
        return Err(Error::Ssp(format!(
            "no output of one FMU has the name of an input of another ({})",
            fmus.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
        )));
    }
    let parameters: Vec<SspParameter> = mds
        .iter()
        .flat_map(|(n, m)| default_parameters(n, m))
        .map(|p| {
            overrides
                .iter()
                .find(|o| o.component == p.component && o.variable == p.variable)
                .cloned()
                .unwrap_or(p)
        })
        .collect();
    if let Some(o) = overrides.iter().find(|o| {
        !parameters
            .iter()
            .any(|p| p.component == o.component && p.variable == o.variable)
    }) {
        return Err(Error::Ssp(format!(
            "no parameter '{}' in component '{}'",
            o.variable, o.component
        )));
    }
    let experiment = experiment.or_else(|| {
        mds.iter().find_map(|(_, m)| {
            let de = m.default_experiment;
            de.stop_time
                .map(|stop| (de.start_time.unwrap_or(0.0), stop))
        })
    });
    write_system_ssp(
        out,
        system_name,
        fmus,
        &connections,
        &parameters,
        experiment,
    )?;
    Ok(connections)
}

/// Write `out` (an `.ssp` zip). `fmus` are (component name, FMU file) pairs; each FMU is
/// copied to `resources/<name>.fmu`. `experiment` is (start, stop) in s.
pub fn write_system_ssp(
    out: &Path,
    system_name: &str,
    fmus: &[(&str, &Path)],
    connections: &[SspConnection],
    parameters: &[SspParameter],
    experiment: Option<(f64, f64)>,
) -> crate::Result<()> {
    let mut mds = Vec::new();
    for (name, path) in fmus {
        mds.push((*name, ModelDescription::from_fmu(path)?));
    }
    for c in connections {
        for (comp, var) in [&c.from, &c.to] {
            let (_, md) = mds.iter().find(|(n, _)| n == comp).ok_or_else(|| {
                Error::Ssp(format!("connection names unknown component '{comp}'"))
            })?;
            if md.variable(var).is_none() {
                return Err(Error::Ssp(format!(
                    "connection names '{comp}.{var}', but {} has no variable '{var}'",
                    md.model_name
                )));
            }
        }
    }
    let ssd = ssd_text(system_name, &mds, connections, parameters, experiment)
        .map_err(|e| Error::Ssp(format!("writing SystemStructure.ssd: {e}")))?;
    let file = std::fs::File::create(out)
        .map_err(|e| Error::Ssp(format!("cannot create {}: {e}", out.display())))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let err = |e: &dyn std::fmt::Display| Error::Ssp(format!("writing {}: {e}", out.display()));
    zip.start_file("SystemStructure.ssd", opts)
        .map_err(|e| err(&e))?;
    zip.write_all(ssd.as_bytes()).map_err(|e| err(&e))?;
    for (name, path) in fmus {
        let bytes = std::fs::read(path)
            .map_err(|e| Error::Ssp(format!("cannot read {}: {e}", path.display())))?;
        // An FMU is already compressed.
        let stored = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored);
        zip.start_file(format!("resources/{name}.fmu"), stored)
            .map_err(|e| err(&e))?;
        zip.write_all(&bytes).map_err(|e| err(&e))?;
    }
    zip.finish().map_err(|e| err(&e))?;
    Ok(())
}

fn type_tag(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

fn value_text(v: &Start) -> (&'static str, String) {
    match v {
        Start::Real(x) => ("Real", format!("{x:?}")),
        Start::Integer(i) => ("Integer", i.to_string()),
        Start::Boolean(b) => ("Boolean", b.to_string()),
        Start::String(s) => ("String", s.clone()),
    }
}

/// The SystemStructure.ssd text.
pub fn ssd_text(
    system_name: &str,
    fmus: &[(&str, ModelDescription)],
    connections: &[SspConnection],
    parameters: &[SspParameter],
    experiment: Option<(f64, f64)>,
) -> std::io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let mut root = BytesStart::new("ssd:SystemStructureDescription");
    root.push_attribute(("xmlns:ssd", NS_SSD));
    root.push_attribute(("xmlns:ssc", NS_SSC));
    root.push_attribute(("xmlns:ssv", NS_SSV));
    root.push_attribute(("version", "1.0"));
    root.push_attribute(("name", system_name));
    w.write_event(Event::Start(root))?;
    let mut sys = BytesStart::new("ssd:System");
    sys.push_attribute(("name", system_name));
    w.write_event(Event::Start(sys))?;
    w.write_event(Event::Start(BytesStart::new("ssd:Elements")))?;
    for (name, md) in fmus {
        let mut c = BytesStart::new("ssd:Component");
        c.push_attribute(("name", *name));
        c.push_attribute(("type", "application/x-fmu-sharedlibrary"));
        c.push_attribute(("source", format!("resources/{name}.fmu").as_str()));
        w.write_event(Event::Start(c))?;
        w.write_event(Event::Start(BytesStart::new("ssd:Connectors")))?;
        for v in &md.variables {
            let Some(kind) = super::ConnectorKind::of_causality(v.causality) else {
                continue;
            };
            let mut k = BytesStart::new("ssd:Connector");
            k.push_attribute(("name", v.name.as_str()));
            k.push_attribute(("kind", kind.fmi_name()));
            w.write_event(Event::Start(k))?;
            // No `unit` attribute: in SSP it must name a unit defined with its SI base
            // exponents in ssd:Units, which a modelDescription unit string does not give.
            let t = BytesStart::new(format!("ssc:{}", type_tag(v.var_type)));
            w.write_event(Event::Empty(t))?;
            w.write_event(Event::End(BytesEnd::new("ssd:Connector")))?;
        }
        w.write_event(Event::End(BytesEnd::new("ssd:Connectors")))?;
        let mine: Vec<&SspParameter> = parameters.iter().filter(|p| p.component == *name).collect();
        if !mine.is_empty() {
            w.write_event(Event::Start(BytesStart::new("ssd:ParameterBindings")))?;
            w.write_event(Event::Start(BytesStart::new("ssd:ParameterBinding")))?;
            w.write_event(Event::Start(BytesStart::new("ssd:ParameterValues")))?;
            let mut set = BytesStart::new("ssv:ParameterSet");
            set.push_attribute(("version", "1.0"));
            set.push_attribute(("name", format!("{name}-defaults").as_str()));
            w.write_event(Event::Start(set))?;
            w.write_event(Event::Start(BytesStart::new("ssv:Parameters")))?;
            for p in mine {
                let mut e = BytesStart::new("ssv:Parameter");
                e.push_attribute(("name", p.variable.as_str()));
                w.write_event(Event::Start(e))?;
                let (tag, text) = value_text(&p.value);
                let mut v = BytesStart::new(format!("ssv:{tag}"));
                v.push_attribute(("value", text.as_str()));
                w.write_event(Event::Empty(v))?;
                w.write_event(Event::End(BytesEnd::new("ssv:Parameter")))?;
            }
            w.write_event(Event::End(BytesEnd::new("ssv:Parameters")))?;
            w.write_event(Event::End(BytesEnd::new("ssv:ParameterSet")))?;
            w.write_event(Event::End(BytesEnd::new("ssd:ParameterValues")))?;
            w.write_event(Event::End(BytesEnd::new("ssd:ParameterBinding")))?;
            w.write_event(Event::End(BytesEnd::new("ssd:ParameterBindings")))?;
        }
        w.write_event(Event::End(BytesEnd::new("ssd:Component")))?;
    }
    w.write_event(Event::End(BytesEnd::new("ssd:Elements")))?;
    if !connections.is_empty() {
        w.write_event(Event::Start(BytesStart::new("ssd:Connections")))?;
        for c in connections {
            let mut e = BytesStart::new("ssd:Connection");
            e.push_attribute(("startElement", c.from.0.as_str()));
            e.push_attribute(("startConnector", c.from.1.as_str()));
            e.push_attribute(("endElement", c.to.0.as_str()));
            e.push_attribute(("endConnector", c.to.1.as_str()));
            w.write_event(Event::Empty(e))?;
        }
        w.write_event(Event::End(BytesEnd::new("ssd:Connections")))?;
    }
    w.write_event(Event::End(BytesEnd::new("ssd:System")))?;
    if let Some((start, stop)) = experiment {
        let mut e = BytesStart::new("ssd:DefaultExperiment");
        e.push_attribute(("startTime", format!("{start:?}").as_str()));
        e.push_attribute(("stopTime", format!("{stop:?}").as_str()));
        w.write_event(Event::Empty(e))?;
    }
    w.write_event(Event::End(BytesEnd::new("ssd:SystemStructureDescription")))?;
    String::from_utf8(w.into_inner()).map_err(std::io::Error::other)
}
