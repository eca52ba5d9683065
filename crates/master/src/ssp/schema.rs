//! The serde schema of the SSP 1.0 files the master reads: `SystemStructure.ssd`
//! (SystemStructureDescription, SSP 1.0 §5) and `.ssv` parameter sets
//! (ParameterValues, SSP 1.0 §7). quick-xml matches elements by local name, so the
//! `ssd:`/`ssc:`/`ssv:` prefixes are accepted whatever they are bound to. Elements the
//! master does not use (annotations, geometry, signal dictionaries at the top level) are
//! ignored; nested systems are detected and rejected by the reader.

use serde::Deserialize;
use serde::de::IgnoredAny;

#[derive(Deserialize, Debug)]
pub struct Ssd {
    #[serde(rename = "@name", default)]
    pub name: Option<String>,
    #[serde(rename = "System")]
    pub system: System,
    #[serde(rename = "DefaultExperiment", default)]
    pub default_experiment: Option<DefaultExperiment>,
}

#[derive(Deserialize, Debug, Default)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime", default)]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime", default)]
    pub stop_time: Option<f64>,
}

#[derive(Deserialize, Debug)]
pub struct System {
    #[serde(rename = "@name", default)]
    pub name: Option<String>,
    #[serde(rename = "ParameterBindings", default)]
    pub parameter_bindings: Option<ParameterBindings>,
    #[serde(rename = "Elements", default)]
    pub elements: Option<Elements>,
    #[serde(rename = "Connections", default)]
    pub connections: Option<Connections>,
}

#[derive(Deserialize, Debug, Default)]
pub struct Elements {
    #[serde(rename = "Component", default)]
    pub components: Vec<Component>,
    #[serde(rename = "System", default)]
    pub systems: Vec<IgnoredAny>,
    #[serde(rename = "SignalDictionaryReference", default)]
    pub signal_dictionary_references: Vec<IgnoredAny>,
}

#[derive(Deserialize, Debug)]
pub struct Component {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@source")]
    pub source: String,
    #[serde(rename = "@type", default)]
    pub kind: Option<String>,
    #[serde(rename = "Connectors", default)]
    pub connectors: Option<Connectors>,
    #[serde(rename = "ParameterBindings", default)]
    pub parameter_bindings: Option<ParameterBindings>,
}

#[derive(Deserialize, Debug, Default)]
pub struct Connectors {
    #[serde(rename = "Connector", default)]
    pub connectors: Vec<Connector>,
}

#[derive(Deserialize, Debug)]
pub struct Connector {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@kind")]
    pub kind: String,
    #[serde(rename = "Real", default)]
    pub real: Option<IgnoredAny>,
    #[serde(rename = "Integer", default)]
    pub integer: Option<IgnoredAny>,
    #[serde(rename = "Boolean", default)]
    pub boolean: Option<IgnoredAny>,
    #[serde(rename = "String", default)]
    pub string: Option<IgnoredAny>,
    #[serde(rename = "Enumeration", default)]
    pub enumeration: Option<IgnoredAny>,
}

#[derive(Deserialize, Debug, Default)]
pub struct ParameterBindings {
    #[serde(rename = "ParameterBinding", default)]
    pub bindings: Vec<ParameterBinding>,
}

#[derive(Deserialize, Debug)]
pub struct ParameterBinding {
    #[serde(rename = "@source", default)]
    pub source: Option<String>,
    #[serde(rename = "@prefix", default)]
    pub prefix: Option<String>,
    #[serde(rename = "ParameterValues", default)]
    pub values: Option<ParameterValues>,
}

#[derive(Deserialize, Debug)]
pub struct ParameterValues {
    #[serde(rename = "ParameterSet")]
    pub set: ParameterSet,
}

/// Root of a `.ssv` file, and the inline form inside `ssd:ParameterValues`.
#[derive(Deserialize, Debug)]
pub struct ParameterSet {
    #[serde(rename = "Parameters", default)]
    pub parameters: Option<Parameters>,
}

#[derive(Deserialize, Debug, Default)]
pub struct Parameters {
    #[serde(rename = "Parameter", default)]
    pub parameters: Vec<Parameter>,
}

#[derive(Deserialize, Debug)]
pub struct Parameter {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Real", default)]
    pub real: Option<Value<f64>>,
    #[serde(rename = "Integer", default)]
    pub integer: Option<Value<i32>>,
    #[serde(rename = "Enumeration", default)]
    pub enumeration: Option<Value<String>>,
    #[serde(rename = "Boolean", default)]
    pub boolean: Option<Value<bool>>,
    #[serde(rename = "String", default)]
    pub string: Option<Value<String>>,
}

#[derive(Deserialize, Debug)]
pub struct Value<T> {
    #[serde(rename = "@value")]
    pub value: T,
}

#[derive(Deserialize, Debug, Default)]
pub struct Connections {
    #[serde(rename = "Connection", default)]
    pub connections: Vec<Connection>,
}

#[derive(Deserialize, Debug)]
pub struct Connection {
    #[serde(rename = "@startElement", default)]
    pub start_element: Option<String>,
    #[serde(rename = "@startConnector")]
    pub start_connector: String,
    #[serde(rename = "@endElement", default)]
    pub end_element: Option<String>,
    #[serde(rename = "@endConnector")]
    pub end_connector: String,
}
