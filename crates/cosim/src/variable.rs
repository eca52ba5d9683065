//! The variable table of a subsystem: what FMI 2.0 calls ScalarVariables (FMI 2.0.5
//! §2.2.7), with causality, variability, initial, start value and unit.

use serde::{Deserialize, Serialize};

/// Scalar type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// A start value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One scalar variable.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variable {
    /// Unique name; structured names use `.` and `[i]` (e.g. `wheelset[3].Fy`).
    pub name: String,
    /// Value reference, unique among variables of the same type.
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` lets the FMI writer use the default for the causality/variability pair.
    pub initial: Option<Initial>,
    pub start: Option<Start>,
    /// SI unit symbol (`m`, `N`, `m/s2`, `rad`...), if any.
    pub unit: Option<String>,
    pub description: String,
    /// For outputs: the Real input value references this output depends on directly within
    /// a step (direct feedthrough). `Some(vec![])` = no direct feedthrough; `None` = depends
    /// on every input.
    pub dependencies: Option<Vec<u32>>,
    /// Typical magnitude of a Real variable (FMI `nominal`), if declared: a master scales
    /// the change of a coupling value by it when it iterates a step to convergence.
    #[serde(default)]
    pub nominal: Option<f64>,
}

impl Variable {
    /// A Real variable with the common defaults; adjust fields after.
    pub fn real(name: impl Into<String>, vr: u32, causality: Causality) -> Self {
        let (variability, initial, start, deps) = match causality {
            Causality::Parameter => (
                Variability::Fixed,
                Some(Initial::Exact),
                Some(Start::Real(0.0)),
                None,
            ),
            Causality::Input => (Variability::Continuous, None, Some(Start::Real(0.0)), None),
            Causality::Output => (
                Variability::Continuous,
                Some(Initial::Calculated),
                None,
                Some(vec![]),
            ),
            _ => (Variability::Continuous, None, None, None),
        };
        Variable {
            name: name.into(),
            value_reference: vr,
            var_type: VarType::Real,
            causality,
            variability,
            initial,
            start,
            unit: None,
            description: String::new(),
            dependencies: deps,
            nominal: None,
        }
    }

    /// Set the unit.
    pub fn with_unit(mut self, unit: &str) -> Self {
        self.unit = Some(unit.to_string());
        self
    }

    /// Set the description.
    pub fn with_description(mut self, text: &str) -> Self {
        self.description = text.to_string();
        self
    }

    /// Set the start value.
    pub fn with_start(mut self, start: Start) -> Self {
        self.start = Some(start);
        self
    }
}
