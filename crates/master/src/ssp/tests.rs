//! SSP 1.0 reading and writing: a written .ssd reads back to the same system; malformed
//! files give errors naming the file and the offending element.

use super::*;
use crate::model_description::ModelDescription;

fn md(name: &str, inputs: &[&str], outputs: &[&str], params: &[(&str, f64)]) -> ModelDescription {
    ModelDescription::parse(&md_xml(name, inputs, outputs, params), name).unwrap()
}

fn md_xml(name: &str, inputs: &[&str], outputs: &[&str], params: &[(&str, f64)]) -> String {
    let mut vars = String::new();
    let mut vr = 0;
    for i in inputs {
        vr += 1;
        vars += &format!(
            r#"<ScalarVariable name="{i}" valueReference="{vr}" causality="input"><Real start="0"/></ScalarVariable>"#
        );
    }
    for o in outputs {
        vr += 1;
        vars += &format!(
            r#"<ScalarVariable name="{o}" valueReference="{vr}" causality="output"><Real unit="m"/></ScalarVariable>"#
        );
    }
    for (p, v) in params {
        vr += 1;
        vars += &format!(
            r#"<ScalarVariable name="{p}" valueReference="{vr}" causality="parameter" variability="fixed"><Real start="{v}"/></ScalarVariable>"#
        );
    }
    format!(
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{name}" guid="g"><CoSimulation modelIdentifier="{name}"/><DefaultExperiment startTime="0" stopTime="3"/><ModelVariables>{vars}</ModelVariables></fmiModelDescription>"#
    )
}

fn pair() -> Vec<(&'static str, ModelDescription)> {
    vec![
        (
            "train",
            md(
                "Train",
                &["w_rail", "v_rail"],
                &["F_wheel"],
                &[("speed", 16.7)],
            ),
        ),
        (
            "bridge",
            md(
                "Bridge",
                &["F_wheel"],
                &["w_rail", "v_rail"],
                &[("damping", 0.02)],
            ),
        ),
    ]
}

#[test]
fn written_ssd_reads_back_with_connections_and_parameters() {
    let fmus = pair();
    let refs: Vec<(&str, &ModelDescription)> = fmus.iter().map(|(n, m)| (*n, m)).collect();
    let conns = connect_by_name(&refs);
    assert_eq!(conns.len(), 3);
    assert!(conns.contains(&SspConnection {
        from: ("bridge".into(), "w_rail".into()),
        to: ("train".into(), "w_rail".into())
    }));
    let mut params = default_parameters("train", &fmus[0].1);
    params.extend(default_parameters("bridge", &fmus[1].1));
    let text = write::ssd_text("coupled", &fmus, &conns, &params, Some((0.0, 2.5))).unwrap();
    let sys = parse_ssd(&text, "written.ssd", Path::new("/x")).unwrap();
    assert_eq!(sys.name, "coupled");
    assert_eq!(sys.components.len(), 2);
    assert_eq!(
        sys.components[1].source,
        Path::new("/x/resources/bridge.fmu")
    );
    assert_eq!(sys.components[0].connectors.len(), 4);
    assert_eq!(sys.connections, conns);
    assert_eq!(sys.parameters, params);
    assert_eq!((sys.start_time, sys.stop_time), (Some(0.0), Some(2.5)));
}

const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="osc">
  <ssd:System name="osc">
    <ssd:ParameterBindings>
      <ssd:ParameterBinding source="params.ssv" prefix="sys."/>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="a" source="resources/a%20b.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="n" kind="output"><ssc:Integer/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
            <ssv:Parameter name="k"><ssv:Real value="2.5"/></ssv:Parameter>
            <ssv:Parameter name="on"><ssv:Boolean value="true"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="b" source="b.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>
      <ssd:Connection startElement="b" startConnector="y" endElement="a" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="10"/>
</ssd:SystemStructureDescription>"#;

const SSV: &str = r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="s">
  <ssv:Parameters>
    <ssv:Parameter name="sys.b.x0"><ssv:Real value="1e-3"/></ssv:Parameter>
    <ssv:Parameter name="sys.a.k"><ssv:Real value="3"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>"#;

fn with_ssv(ssd: &str) -> crate::Result<SspSystem> {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("params.ssv"), SSV).unwrap();
    std::fs::write(dir.path().join("SystemStructure.ssd"), ssd).unwrap();
    SspSystem::open(dir.path())
}

#[test]
fn reads_inline_and_referenced_parameters_in_order() {
    let sys = with_ssv(SSD).unwrap();
    assert!(sys.components[0].source.ends_with("resources/a b.fmu"));
    assert_eq!(
        sys.components[0].connectors[2].var_type,
        Some(VarType::Integer)
    );
    let p: Vec<(String, String, Start)> = sys
        .parameters
        .iter()
        .map(|p| (p.component.clone(), p.variable.clone(), p.value.clone()))
        .collect();
    assert_eq!(
        p,
        vec![
            ("a".into(), "k".into(), Start::Real(2.5)),
            ("a".into(), "on".into(), Start::Boolean(true)),
            ("b".into(), "x0".into(), Start::Real(1e-3)),
            ("a".into(), "k".into(), Start::Real(3.0)),
        ]
    );
    assert_eq!(sys.connections.len(), 2);
    assert_eq!(sys.stop_time, Some(10.0));
}

fn err(ssd: &str) -> String {
    with_ssv(ssd).unwrap_err().to_string()
}

#[test]
fn malformed_systems_give_named_errors() {
    let e = SspSystem::open(Path::new("/nonexistent/sys.ssp"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("/nonexistent/sys.ssp") && e.contains("does not exist"),
        "{e}"
    );

    let e = err(&SSD.replace("</ssd:Elements>", "</ssd:Element>"));
    assert!(
        e.contains("SystemStructure.ssd") && e.contains("not a valid SSP"),
        "{e}"
    );

    let e = err(&SSD.replace(
        r#"endElement="b" endConnector="u""#,
        r#"endElement="c" endConnector="u""#,
    ));
    assert!(
        e.contains("dangling connection") && e.contains("'c'"),
        "{e}"
    );

    let e = err(&SSD.replace(
        r#"startElement="a" startConnector="y""#,
        r#"startElement="a" startConnector="z""#,
    ));
    assert!(
        e.contains("no connector 'z'") && e.contains("connection 1"),
        "{e}"
    );

    let e = err(&SSD.replace(
        r#"startElement="a" startConnector="y""#,
        r#"startElement="a" startConnector="u""#,
    ));
    assert!(e.contains("causality mismatch") && e.contains("a.u"), "{e}");

    let e = err(&SSD.replace(
        r#"<ssd:Component name="b" source="b.fmu"/>"#,
        r#"<ssd:Component name="b" source="b.fmu"><ssd:Connectors><ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector><ssd:Connector name="y" kind="output"><ssc:Boolean/></ssd:Connector></ssd:Connectors></ssd:Component>"#,
    ));
    assert!(e.contains("type mismatch") && e.contains("b.y"), "{e}");

    let e = err(&SSD.replace("params.ssv", "missing.ssv"));
    assert!(e.contains("missing.ssv"), "{e}");

    let e = err(&SSD.replace(r#"prefix="sys.""#, r#"prefix="top.""#));
    assert!(e.contains("prefix 'top.'"), "{e}");

    let e = err(&SSD.replace(r#"startElement="b" "#, ""));
    assert!(e.contains("system-level connectors"), "{e}");
}

/// An .fmu holding only a modelDescription.xml (enough for the writer).
fn fake_fmu(path: &Path, xml: &str) {
    use std::io::Write;
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    z.start_file(
        "modelDescription.xml",
        zip::write::SimpleFileOptions::default(),
    )
    .unwrap();
    z.write_all(xml.as_bytes()).unwrap();
    z.finish().unwrap();
}

#[test]
fn coupled_ssp_archive_carries_fmus_connections_and_defaults() {
    let tmp = tempfile::tempdir().unwrap();
    let train = tmp.path().join("train.fmu");
    let bridge = tmp.path().join("bridge.fmu");
    fake_fmu(
        &train,
        &md_xml("Train", &["w_rail"], &["F_wheel"], &[("speed", 16.7)]),
    );
    fake_fmu(
        &bridge,
        &md_xml("Bridge", &["F_wheel"], &["w_rail"], &[("damping", 0.02)]),
    );
    let out = tmp.path().join("system.ssp");
    let conns =
        write_coupled_ssp(&out, "coupled", &[("train", &train), ("bridge", &bridge)]).unwrap();
    assert_eq!(conns.len(), 2);
    let sys = SspSystem::open(&out).unwrap();
    assert_eq!(sys.connections, conns);
    assert_eq!(sys.stop_time, Some(3.0));
    assert_eq!(sys.parameters.len(), 2);
    assert_eq!(sys.parameters[0].value, Start::Real(16.7));
    for c in &sys.components {
        let md = ModelDescription::from_fmu(&c.source).unwrap();
        assert_eq!(md.model_name.to_lowercase(), c.name);
    }
    // Nothing to connect is an error, not an empty system.
    let e = write_coupled_ssp(&out, "x", &[("train", &train), ("t2", &train)])
        .unwrap_err()
        .to_string();
    assert!(e.contains("no output"), "{e}");
}
