//! The variable table of a subsystem with a role per Real variable: value references
//! are handed out in the order variables are added (per type, from 0), so a model never
//! computes one; a Real reference looks its role up in one step. Both physical
//! subsystems keep their variables here and dispatch `set_real` / `get_real` on the role.

use crate::variable::{Causality, Start, VarType, Variable};
use crate::{Result, SubsystemError, VarBlockExt, VrBlock};

/// Variables in declaration order, and the role `R` of each Real one (indexed by its
/// value reference).
#[derive(Debug, Clone)]
pub struct VarTable<R> {
    vars: Vec<Variable>,
    roles: Vec<R>,
}

impl<R> Default for VarTable<R> {
    fn default() -> Self {
        VarTable {
            vars: Vec::new(),
            roles: Vec::new(),
        }
    }
}

impl<R: Copy> VarTable<R> {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Add a Real variable of `role` with the next Real value reference; the variable is
    /// returned to adjust (start value, ...).
    pub fn real(
        &mut self,
        name: impl Into<String>,
        causality: Causality,
        unit: &str,
        description: &str,
        role: R,
    ) -> &mut Variable {
        let vr = self.roles.len() as u32;
        self.roles.push(role);
        self.vars.push(
            Variable::real(name, vr, causality)
                .with_unit(unit)
                .with_description(description),
        );
        self.vars.last_mut().expect("just pushed")
    }

    /// Add a Real parameter of `role` with start value `start`.
    pub fn parameter(
        &mut self,
        name: &str,
        unit: &str,
        start: f64,
        description: &str,
        role: R,
    ) -> &mut Variable {
        self.real(name, Causality::Parameter, unit, description, role)
            .start = Some(Start::Real(start));
        self.vars.last_mut().expect("just pushed")
    }

    /// Add an Integer (`Start::Integer`) or String (`Start::String`) parameter with the
    /// next value reference of its type; that reference.
    pub fn other_parameter(&mut self, name: &str, start: Start, description: &str) -> u32 {
        let var_type = match start {
            Start::Integer(_) => VarType::Integer,
            Start::Boolean(_) => VarType::Boolean,
            Start::String(_) => VarType::String,
            Start::Real(_) => panic!("Real parameters take a role: use VarTable::parameter"),
        };
        let vr = self.vars.iter().filter(|v| v.var_type == var_type).count() as u32;
        self.vars.push(Variable {
            var_type,
            start: Some(start),
            ..Variable::real(name, vr, Causality::Parameter).with_description(description)
        });
        vr
    }

    /// Every variable, in declaration order.
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// The role of Real value reference `vr`.
    #[inline]
    pub fn role(&self, vr: u32) -> Result<R> {
        self.roles
            .get(vr as usize)
            .copied()
            .ok_or(SubsystemError::UnknownValueReference(vr))
    }

    /// Name of the Real variable `vr` (`"vr N"` if there is none).
    pub fn name(&self, vr: u32) -> String {
        self.vars
            .iter()
            .find(|v| v.var_type == VarType::Real && v.value_reference == vr)
            .map_or_else(|| format!("vr {vr}"), |v| v.name.clone())
    }

    /// The error for setting Real `vr` `when` it cannot be set.
    pub fn not_settable(&self, vr: u32, when: &str) -> SubsystemError {
        SubsystemError::NotSettable {
            name: self.name(vr),
            when: when.into(),
        }
    }

    /// Reject a non-finite value for Real `vr` (see [`crate::check_finite`]).
    #[inline]
    pub fn check_finite(&self, vr: u32, x: f64) -> Result<()> {
        crate::check_finite(&self.vars, vr, x)
    }

    /// The block of `len` consecutive Real references from the variable `first`.
    pub fn block(&self, first: &str, len: usize) -> VrBlock {
        self.vars.block_of(|v| v.name == first, len)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references_are_handed_out_in_order_per_type() {
        let mut t = VarTable::new();
        t.parameter("p", "m", 2.0, "a parameter", 'p');
        t.real("u", Causality::Input, "N", "an input", 'u');
        t.real("y", Causality::Output, "N", "an output", 'y');
        assert_eq!(t.other_parameter("n", Start::Integer(3), "count"), 0);
        assert_eq!(t.other_parameter("id", Start::String("a".into()), "id"), 0);
        assert_eq!(t.other_parameter("m", Start::Integer(1), "more"), 1);
        let refs: Vec<u32> = t.variables().iter().map(|v| v.value_reference).collect();
        assert_eq!(refs, [0, 1, 2, 0, 0, 1]);
        assert_eq!(t.role(1).unwrap(), 'u');
        assert!(matches!(
            t.role(3),
            Err(SubsystemError::UnknownValueReference(3))
        ));
        assert_eq!(t.block("u", 2), VrBlock { first: 1, len: 2 });
        assert_eq!(t.variables()[0].start, Some(Start::Real(2.0)));
        assert_eq!(t.name(2), "y");
        assert!(t.check_finite(1, f64::NAN).is_err());
    }
}
