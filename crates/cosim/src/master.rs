//! Master algorithms over any set of [`Subsystem`]s: Jacobi and Gauss–Seidel at a fixed
//! communication step, and iterative coupling (save every state, step, exchange, restore
//! and repeat until the exchanged inputs converge).
//!
//! (Skeleton: the implementation lands with the coupled-solver work.)

use crate::{Result, Subsystem, SubsystemError};

/// A Real connection: output `from.1` of component `from.0` feeds input `to.1` of
/// component `to.0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Connection {
    pub from: (usize, u32),
    pub to: (usize, u32),
}

/// How the components are stepped and their data exchanged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Algorithm {
    /// Every component steps with the inputs of the previous communication point.
    Jacobi,
    /// Components step in order; each sees the outputs its predecessors just produced.
    GaussSeidel,
    /// Repeat the step from saved states until the exchanged inputs change by less than
    /// `tolerance` (relative to their magnitude, with an absolute floor of the same size).
    Iterative {
        tolerance: f64,
        max_iterations: usize,
    },
}

/// What one communication step did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepReport {
    /// Passes over the components (1 for Jacobi and Gauss–Seidel).
    pub iterations: usize,
    /// Largest scaled change of an exchanged input in the last pass.
    pub residual: f64,
}

/// Connected components.
pub struct System {
    pub components: Vec<Box<dyn Subsystem>>,
    pub connections: Vec<Connection>,
}

impl System {
    /// Check every connection against the components' variable tables.
    pub fn new(components: Vec<Box<dyn Subsystem>>, connections: Vec<Connection>) -> Result<Self> {
        Ok(System {
            components,
            connections,
        })
    }

    /// Set up and initialise every component, exchanging initial outputs.
    pub fn initialize(&mut self, _start_time: f64, _stop_time: Option<f64>) -> Result<()> {
        Err(SubsystemError::Unsupported("master not implemented yet".into()))
    }

    /// Advance every component from `t` to `t + h`.
    pub fn step(&mut self, _t: f64, _h: f64, _algorithm: Algorithm) -> Result<StepReport> {
        Err(SubsystemError::Unsupported("master not implemented yet".into()))
    }
}
