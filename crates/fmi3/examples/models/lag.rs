//! Test model of the FMI 3.0 layer, with a closed form: the first-order lag
//! τ ẏ = K u − y, stepped exactly for inputs held over a step,
//! y(t + h) = K u + (y(t) − K u) e^{−h/τ}; with constant u from y(0) = y0:
//! y(t) = K u + (y0 − K u) e^{−t/τ}. It has a variable of each type the layer maps
//! (Float64, Int32, Boolean, String) with overlapping subsystem references, to test the
//! FMI 3.0 renumbering. The tunable parameter `fault` makes a step fail (1) or panic (2).
//! Its one resource, `lag.txt`, holds the start value of `label`.

#![allow(dead_code)]

use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{
    Causality, Initial, Result, Start, Subsystem, SubsystemError, VarType, Variability, Variable,
};
use curvebridge_fmi2::{DefaultExperiment, Model, ModelInfo};

pub const RESOURCE: &str = "lag.txt";
pub const TAU: u32 = 0;
pub const GAIN: u32 = 1;
pub const Y0: u32 = 2;
pub const FAULT: u32 = 3;
pub const U: u32 = 4;
pub const Y: u32 = 5;
const N_REAL: usize = 6;
/// Integer output (subsystem reference 0): the number of steps taken.
pub const STEPS: u32 = 0;
/// Boolean tunable parameter (subsystem reference 0): hold the output.
pub const HOLD: u32 = 0;
/// String parameter (subsystem reference 0).
pub const LABEL: u32 = 0;

pub fn variables(label: &str) -> Vec<Variable> {
    let p = |n: &str, vr, x: f64, unit: Option<&str>, tunable: bool| {
        let mut v = Variable::real(n, vr, Causality::Parameter).with_start(Start::Real(x));
        v.unit = unit.map(String::from);
        if tunable {
            v.variability = Variability::Tunable;
        }
        v
    };
    let other = |n: &str, t: VarType, causality, start: Option<Start>| Variable {
        var_type: t,
        variability: if causality == Causality::Output {
            Variability::Discrete
        } else {
            Variability::Tunable
        },
        initial: Some(if causality == Causality::Output {
            Initial::Calculated
        } else {
            Initial::Exact
        }),
        start,
        ..Variable::real(n, 0, causality)
    };
    let mut label_var = other(
        "label",
        VarType::String,
        Causality::Parameter,
        Some(Start::String(label.to_string())),
    );
    label_var.variability = Variability::Fixed;
    vec![
        p("tau", TAU, 0.5, Some("s"), false),
        p("K", GAIN, 2.0, None, true),
        p("y0", Y0, 1.0, None, false),
        p("fault", FAULT, 0.0, None, true),
        Variable::real("u", U, Causality::Input),
        Variable::real("y", Y, Causality::Output),
        other("steps", VarType::Integer, Causality::Output, None),
        other(
            "hold",
            VarType::Boolean,
            Causality::Parameter,
            Some(Start::Boolean(false)),
        ),
        label_var,
    ]
}

#[derive(Clone)]
pub struct Lag {
    vars: Vec<Variable>,
    start_label: String,
    r: [f64; N_REAL],
    steps: i32,
    hold: bool,
    label: String,
}

impl Lag {
    pub fn new(label: &str) -> Self {
        let vars = variables(label);
        let mut r = [0.0; N_REAL];
        for v in &vars {
            if let (VarType::Real, Some(Start::Real(x))) = (v.var_type, &v.start) {
                r[v.value_reference as usize] = *x;
            }
        }
        Lag {
            vars,
            start_label: label.to_string(),
            r,
            steps: 0,
            hold: false,
            label: label.to_string(),
        }
    }
}

fn one(vr: &[u32], what: &'static str, n: usize) -> Result<()> {
    curvebridge_cosim::check_len(what, vr.len(), n)?;
    match vr.iter().find(|&&r| r != 0) {
        Some(&r) => Err(SubsystemError::UnknownValueReference(r)),
        None => Ok(()),
    }
}

impl Subsystem for Lag {
    fn model_name(&self) -> &str {
        "Lag"
    }
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        curvebridge_cosim::check_len("set_real", vr.len(), values.len())?;
        for (&r, &x) in vr.iter().zip(values) {
            *self
                .r
                .get_mut(r as usize)
                .ok_or(SubsystemError::UnknownValueReference(r))? = x;
        }
        Ok(())
    }
    fn get_real(&self, vr: &[u32], values: &mut [f64]) -> Result<()> {
        curvebridge_cosim::check_len("get_real", vr.len(), values.len())?;
        for (&r, x) in vr.iter().zip(values) {
            *x = *self
                .r
                .get(r as usize)
                .ok_or(SubsystemError::UnknownValueReference(r))?;
        }
        Ok(())
    }
    fn get_integer(&self, vr: &[u32], values: &mut [i32]) -> Result<()> {
        one(vr, "get_integer", values.len())?;
        values.fill(self.steps);
        Ok(())
    }
    fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<()> {
        one(vr, "set_boolean", values.len())?;
        if let Some(&b) = values.last() {
            self.hold = b;
        }
        Ok(())
    }
    fn get_boolean(&self, vr: &[u32], values: &mut [bool]) -> Result<()> {
        one(vr, "get_boolean", values.len())?;
        values.fill(self.hold);
        Ok(())
    }
    fn set_string(&mut self, vr: &[u32], values: &[&str]) -> Result<()> {
        one(vr, "set_string", values.len())?;
        if let Some(s) = values.last() {
            self.label = s.to_string();
        }
        Ok(())
    }
    fn get_string(&self, vr: &[u32], values: &mut [String]) -> Result<()> {
        one(vr, "get_string", values.len())?;
        values.fill(self.label.clone());
        Ok(())
    }
    fn setup(&mut self, _start: f64, _stop: Option<f64>) -> Result<()> {
        Ok(())
    }
    fn initialize(&mut self) -> Result<()> {
        if self.r[TAU as usize] <= 0.0 {
            return Err(SubsystemError::Initialization("tau must be > 0".into()));
        }
        self.r[Y as usize] = self.r[Y0 as usize];
        self.steps = 0;
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        match self.r[FAULT as usize] as i32 {
            1 => {
                return Err(SubsystemError::Step {
                    t,
                    reason: "fault injected".into(),
                });
            }
            2 => panic!("fault injected: panic in do_step at t = {t}"),
            _ => {}
        }
        if !self.hold {
            let target = self.r[GAIN as usize] * self.r[U as usize];
            let y = self.r[Y as usize];
            self.r[Y as usize] = target + (y - target) * (-h / self.r[TAU as usize]).exp();
        }
        self.steps += 1;
        Ok(())
    }
    fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        StateWriter::new(out, *b"LAG3", 1)
            .f64s(&self.r)
            .i32(self.steps)
            .bool(self.hold)
            .str(&self.label);
        Ok(())
    }
    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut rd = StateReader::new(bytes, *b"LAG3", 1)?;
        let mut r = self.r;
        rd.f64s_into(&mut r)?;
        let (steps, hold, label) = (rd.i32()?, rd.bool()?, rd.string()?);
        rd.finish()?;
        (self.r, self.steps, self.hold, self.label) = (r, steps, hold, label);
        Ok(())
    }
    fn reset(&mut self) -> Result<()> {
        *self = Lag::new(&self.start_label);
        Ok(())
    }
}

/// The model from the text of `lag.txt` (the label).
pub fn from_label(label: &str) -> Model {
    Model {
        info: ModelInfo {
            model_identifier: "lag".into(),
            description: "First-order lag (test model of the FMI 3.0 layer)".into(),
            default_experiment: Some(DefaultExperiment {
                start_time: 0.0,
                stop_time: 2.0,
                step_size: 0.01,
            }),
        },
        subsystem: Box::new(Lag::new(label)),
    }
}

/// The constructor: reads `lag.txt` from the resources.
pub fn build(dir: &std::path::Path) -> std::result::Result<Model, curvebridge_fmi2::ModelError> {
    let p = dir.join(RESOURCE);
    let text = std::fs::read_to_string(&p)
        .map_err(|e| format!("cannot read resource '{}': {e}", p.display()))?;
    Ok(from_label(text.trim()))
}
