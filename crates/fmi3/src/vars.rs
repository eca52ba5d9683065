//! The FMI 3.0 view of a subsystem's variable table.
//!
//! FMI 3.0 value references are unique over all variables of an FMU (§2.4.7), while a
//! [`curvebridge_cosim::Subsystem`] numbers each type on its own. The FMI 3.0 reference
//! of a variable is its subsystem reference plus the base of its type: Float64 (`Real`)
//! keeps its references (so an FMI 3.0 unit couples with the same references as its
//! FMI 2.0 twin, and a coupling batch passes through unchanged), Int32 starts after the
//! last Float64, Boolean after the last Int32, String after the last Boolean. FMI 3.0
//! also requires exactly one `independent` variable: the layer adds `time` (s) after
//! every other reference when the subsystem has none.

use curvebridge_cosim::{Causality, VarType, Variability, Variable};

/// Where an FMI 3.0 value reference points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// Index into the subsystem's variable table.
    Var(usize),
    /// The independent variable the layer adds (the current time).
    Time,
}

/// The FMI 3.0 references of a variable table.
#[derive(Debug, Clone)]
pub struct Fmi3Vars {
    /// Base of each type (Real, Integer, Boolean, String).
    base: [u32; 4],
    /// FMI 3.0 reference → target; `None` where no variable has the reference.
    by_ref: Vec<Option<Target>>,
    /// Reference of the added `time`, if added.
    pub time_ref: Option<u32>,
}

pub(crate) fn slot(t: VarType) -> usize {
    match t {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

/// The most value references a subsystem may span (a dense lookup table is kept).
const MAX_REFS: u64 = 1 << 24;

impl Fmi3Vars {
    /// Number the table; `Err` names a variable whose reference is too large.
    pub fn new(vars: &[Variable]) -> curvebridge_fmi2::Result<Self> {
        let mut end = [0u64; 4];
        for v in vars {
            let e = &mut end[slot(v.var_type)];
            *e = (*e).max(v.value_reference as u64 + 1);
        }
        let mut base = [0u32; 4];
        let mut next = 0u64;
        for t in 0..4 {
            base[t] = next as u32;
            next += end[t];
            if next > MAX_REFS {
                return Err(curvebridge_fmi2::Error::Variable {
                    at: format!("the variable table (types 1 to {})", t + 1),
                    problem: format!(
                        "value references span more than {MAX_REFS} in FMI 3.0 numbering"
                    ),
                });
            }
        }
        let has_independent = vars.iter().any(|v| v.causality == Causality::Independent);
        let time_ref = (!has_independent).then_some(next as u32);
        let mut by_ref = vec![None; next as usize + time_ref.is_some() as usize];
        for (i, v) in vars.iter().enumerate() {
            by_ref[(base[slot(v.var_type)] + v.value_reference) as usize] = Some(Target::Var(i));
        }
        if let Some(t) = time_ref {
            by_ref[t as usize] = Some(Target::Time);
        }
        Ok(Fmi3Vars {
            base,
            by_ref,
            time_ref,
        })
    }

    /// The FMI 3.0 reference of a variable.
    pub fn reference(&self, v: &Variable) -> u32 {
        self.base[slot(v.var_type)] + v.value_reference
    }

    /// The target of an FMI 3.0 reference.
    pub fn target(&self, vr: u32) -> Option<Target> {
        self.by_ref.get(vr as usize).copied().flatten()
    }

    /// The subsystem reference of an FMI 3.0 reference of type `t`.
    pub fn local(&self, t: VarType, vr: u32) -> u32 {
        vr - self.base[slot(t)]
    }
}

/// The `time` variable the layer adds.
pub fn time_variable(vr: u32) -> Variable {
    Variable {
        variability: Variability::Continuous,
        initial: None,
        start: None,
        dependencies: None,
        ..Variable::real("time", vr, Causality::Independent)
            .with_unit("s")
            .with_description("simulation time")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references_are_unique_over_types_and_reals_keep_theirs() {
        let mut int = Variable::real("n", 0, Causality::Parameter);
        int.var_type = VarType::Integer;
        let mut s = Variable::real("id", 0, Causality::Parameter);
        s.var_type = VarType::String;
        let vars = vec![
            Variable::real("a", 0, Causality::Parameter),
            Variable::real("b", 2, Causality::Input),
            int,
            s,
        ];
        let m = Fmi3Vars::new(&vars).unwrap();
        let refs: Vec<u32> = vars.iter().map(|v| m.reference(v)).collect();
        assert_eq!(refs, [0, 2, 3, 4]);
        assert_eq!(m.time_ref, Some(5));
        assert_eq!(m.target(1), None);
        assert_eq!(m.target(3), Some(Target::Var(2)));
        assert_eq!(m.target(5), Some(Target::Time));
        assert_eq!(m.target(6), None);
        assert_eq!(m.local(VarType::String, 4), 0);
    }
}
