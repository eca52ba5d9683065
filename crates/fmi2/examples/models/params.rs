//! A small store of Real parameters by value reference, shared by the test models, and
//! the `resources/*.properties` reader (`name = value` lines).

use curvebridge_cosim::{Result, SubsystemError, Variable};

/// Real values indexed by value reference (vr = index).
#[derive(Debug, Clone, PartialEq)]
pub struct Reals(pub Vec<f64>);

impl Reals {
    pub fn from_starts(vars: &[Variable]) -> Self {
        let n = vars
            .iter()
            .filter(|v| v.var_type == curvebridge_cosim::VarType::Real)
            .map(|v| v.value_reference as usize + 1)
            .max()
            .unwrap_or(0);
        let mut r = vec![0.0; n];
        for v in vars {
            if let Some(curvebridge_cosim::Start::Real(x)) = v.start {
                r[v.value_reference as usize] = x;
            }
        }
        Reals(r)
    }
    pub fn get(&self, vr: &[u32], out: &mut [f64]) -> Result<()> {
        curvebridge_cosim::check_len("get_real", vr.len(), out.len())?;
        for (o, &r) in out.iter_mut().zip(vr) {
            *o = *self
                .0
                .get(r as usize)
                .ok_or(SubsystemError::UnknownValueReference(r))?;
        }
        Ok(())
    }
}

/// Apply `name = value` lines of a properties file to the start values of `vars`.
pub fn apply_properties(
    text: &str,
    file: &str,
    vars: &mut [Variable],
) -> std::result::Result<(), String> {
    for (i, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let (k, v) = line
            .split_once('=')
            .ok_or_else(|| format!("{file}:{}: expected 'name = value', got '{line}'", i + 1))?;
        let (k, v) = (k.trim(), v.trim());
        let x: f64 = v
            .parse()
            .map_err(|_| format!("{file}:{}: '{v}' is not a number", i + 1))?;
        let var = vars
            .iter_mut()
            .find(|w| w.name == k)
            .ok_or_else(|| format!("{file}:{}: unknown parameter '{k}'", i + 1))?;
        var.start = Some(curvebridge_cosim::Start::Real(x));
    }
    Ok(())
}
