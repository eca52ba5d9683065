//! Writing libcosim's native system file, `OspSystemStructure.xml` (Open Simulation
//! Platform interface specification, namespace
//! `http://opensimulationplatform.com/MSMI/OSPSystemStructure`, version 0.1): the FMUs as
//! `Simulator`s with the step size and the parameter values as `InitialValues`, and one
//! `VariableConnection` per coupling, for `cosim run` and libcosimpy's
//! `CosimExecution.from_osp_config_file`.

use super::write::value_text;
use super::{SspConnection, SspParameter};
use crate::error::Error;
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use std::path::Path;

const NS_OSP: &str = "http://opensimulationplatform.com/MSMI/OSPSystemStructure";

/// Write `out` for `fmus` (component name, FMU path relative to `out`'s directory) with
/// fixed step `step` from `start_time`, the `parameters` as initial values and the
/// `connections`.
pub fn write_osp_system(
    out: &Path,
    fmus: &[(&str, &str)],
    connections: &[SspConnection],
    parameters: &[SspParameter],
    start_time: f64,
    step: f64,
) -> crate::Result<()> {
    let text = osp_text(fmus, connections, parameters, start_time, step)
        .map_err(|e| Error::Ssp(format!("{}: writing XML: {e}", out.display())))?;
    std::fs::write(out, text)
        .map_err(|e| Error::Ssp(format!("cannot write {}: {e}", out.display())))
}

fn element(w: &mut Writer<Vec<u8>>, tag: &str, text: &str) -> std::io::Result<()> {
    w.write_event(Event::Start(BytesStart::new(tag)))?;
    w.write_event(Event::Text(BytesText::new(text)))?;
    w.write_event(Event::End(BytesEnd::new(tag)))
}

/// The OspSystemStructure.xml text.
pub fn osp_text(
    fmus: &[(&str, &str)],
    connections: &[SspConnection],
    parameters: &[SspParameter],
    start_time: f64,
    step: f64,
) -> std::io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("utf-8"), None)))?;
    let mut root = BytesStart::new("OspSystemStructure");
    root.push_attribute(("xmlns", NS_OSP));
    root.push_attribute(("version", "0.1"));
    w.write_event(Event::Start(root))?;
    element(&mut w, "StartTime", &format!("{start_time:?}"))?;
    element(&mut w, "BaseStepSize", &format!("{step:?}"))?;
    element(&mut w, "Algorithm", "fixedStep")?;
    w.write_event(Event::Start(BytesStart::new("Simulators")))?;
    for (name, source) in fmus {
        let mut s = BytesStart::new("Simulator");
        s.push_attribute(("name", *name));
        s.push_attribute(("source", *source));
        s.push_attribute(("stepSize", format!("{step:?}").as_str()));
        w.write_event(Event::Start(s))?;
        w.write_event(Event::Start(BytesStart::new("InitialValues")))?;
        for p in parameters.iter().filter(|p| p.component == *name) {
            let mut e = BytesStart::new("InitialValue");
            e.push_attribute(("variable", p.variable.as_str()));
            w.write_event(Event::Start(e))?;
            let (tag, text) = value_text(&p.value);
            let mut v = BytesStart::new(tag);
            v.push_attribute(("value", text.as_str()));
            w.write_event(Event::Empty(v))?;
            w.write_event(Event::End(BytesEnd::new("InitialValue")))?;
        }
        w.write_event(Event::End(BytesEnd::new("InitialValues")))?;
        w.write_event(Event::End(BytesEnd::new("Simulator")))?;
    }
    w.write_event(Event::End(BytesEnd::new("Simulators")))?;
    w.write_event(Event::Start(BytesStart::new("Connections")))?;
    for c in connections {
        w.write_event(Event::Start(BytesStart::new("VariableConnection")))?;
        for (sim, var) in [&c.from, &c.to] {
            let mut v = BytesStart::new("Variable");
            v.push_attribute(("simulator", sim.as_str()));
            v.push_attribute(("name", var.as_str()));
            w.write_event(Event::Empty(v))?;
        }
        w.write_event(Event::End(BytesEnd::new("VariableConnection")))?;
    }
    w.write_event(Event::End(BytesEnd::new("Connections")))?;
    w.write_event(Event::End(BytesEnd::new("OspSystemStructure")))?;
    String::from_utf8(w.into_inner()).map_err(std::io::Error::other)
}
