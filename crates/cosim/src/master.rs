//! Master algorithms over any set of [`Subsystem`]s (in-process models or loaded FMUs):
//!
//! * **Jacobi** — every component steps from `t` to `t + h` with the inputs exchanged at
//!   `t`; then all outputs are exchanged.
//! * **Gauss–Seidel** — components step in order; before stepping, a component's inputs are
//!   refreshed from the latest outputs (already at `t + h` for the ones stepped before it).
//! * **Iterative** — save every component's state, step all, exchange, and if an exchanged
//!   value changed by more than the tolerance, restore the saved states and repeat the step
//!   with the new inputs (fixed-point iteration with optional under-relaxation), up to a
//!   maximum number of passes. Converged inputs are the end-of-step values, so the coupling
//!   is implicit (Gauss–Seidel / Jacobi are explicit with an O(h) coupling error).
//!
//! Convergence measure: for each connection the change between two passes divided by a
//! scale = max(|value|, the largest |value| this connection has carried so far in the run,
//! 1e-30). The step has converged when the largest scaled change is ≤ `tolerance`.
//!
//! Invariant between steps: every connected input holds its source output at the current
//! communication point.

use crate::{Causality, Result, Subsystem, SubsystemError, VarType};

/// A Real connection: output `from.1` of component `from.0` feeds input `to.1` of
/// component `to.0` (value references).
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
    /// `tolerance` (scaled, see the module doc) or `max_iterations` passes were made.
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
    /// Largest scaled change of an exchanged value in the last pass (0 for explicit).
    pub residual: f64,
    /// False when an iterative step stopped at `max_iterations` above the tolerance.
    pub converged: bool,
}

/// Value references of one component read (or written) in one batch, and where the
/// values go in the connection-ordered buffer.
#[derive(Debug, Clone, Default)]
struct Batch {
    vrs: Vec<u32>,
    slots: Vec<usize>,
    buf: Vec<f64>,
}

/// Connected components and the exchange plan.
pub struct System {
    pub components: Vec<Box<dyn Subsystem>>,
    pub connections: Vec<Connection>,
    /// Under-relaxation factor of the iterative algorithm, 0 < w ≤ 1 (default 1).
    relaxation: f64,
    reads: Vec<Batch>,
    writes: Vec<Batch>,
    values: Vec<f64>,
    previous: Vec<f64>,
    scale: Vec<f64>,
    states: Vec<Vec<u8>>,
}

impl System {
    /// Check every connection against the components' variable tables: the source must be
    /// a Real output, the destination a Real input, each input fed at most once.
    pub fn new(components: Vec<Box<dyn Subsystem>>, connections: Vec<Connection>) -> Result<Self> {
        let n = components.len();
        let mut fed = std::collections::HashSet::new();
        for c in &connections {
            for (end, (comp, vr), want) in [
                ("source", c.from, Causality::Output),
                ("destination", c.to, Causality::Input),
            ] {
                let sub = components.get(comp).ok_or_else(|| {
                    SubsystemError::Initialization(format!(
                        "connection {end} names component {comp}, but there are only {n}"
                    ))
                })?;
                let var = sub
                    .variables()
                    .iter()
                    .find(|v| v.var_type == VarType::Real && v.value_reference == vr)
                    .ok_or_else(|| {
                        SubsystemError::Initialization(format!(
                            "connection {end}: component '{}' has no Real variable with value reference {vr}",
                            sub.model_name()
                        ))
                    })?;
                if var.causality != want {
                    return Err(SubsystemError::Initialization(format!(
                        "connection {end} '{}.{}' has causality {:?}, expected {:?}",
                        sub.model_name(),
                        var.name,
                        var.causality,
                        want
                    )));
                }
            }
            if !fed.insert(c.to) {
                return Err(SubsystemError::Initialization(format!(
                    "input {:?} of component {} is fed by more than one connection",
                    c.to.1, c.to.0
                )));
            }
        }
        let mut reads = vec![Batch::default(); n];
        let mut writes = vec![Batch::default(); n];
        for (i, c) in connections.iter().enumerate() {
            reads[c.from.0].vrs.push(c.from.1);
            reads[c.from.0].slots.push(i);
            writes[c.to.0].vrs.push(c.to.1);
            writes[c.to.0].slots.push(i);
        }
        for b in reads.iter_mut().chain(writes.iter_mut()) {
            // In value-reference order: the blocks a model (and the FMI layer) can take
            // as one consecutive run (`consecutive_run`) rather than value by value.
            let mut pairs: Vec<(u32, usize)> =
                b.vrs.iter().copied().zip(b.slots.iter().copied()).collect();
            pairs.sort_unstable();
            (b.vrs, b.slots) = pairs.into_iter().unzip();
            b.buf = vec![0.0; b.vrs.len()];
        }
        let m = connections.len();
        Ok(System {
            components,
            connections,
            relaxation: 1.0,
            reads,
            writes,
            values: vec![0.0; m],
            previous: vec![0.0; m],
            scale: vec![0.0; m],
            states: vec![Vec::new(); n],
        })
    }

    /// Connect every Real output of one component to the Real input of the same name in
    /// another component (the naming convention of curvebridge's coupled subsystems).
    pub fn connections_by_name(components: &[Box<dyn Subsystem>]) -> Vec<Connection> {
        let mut out = Vec::new();
        for (i, a) in components.iter().enumerate() {
            for va in a.variables() {
                if va.var_type != VarType::Real || va.causality != Causality::Output {
                    continue;
                }
                for (j, b) in components.iter().enumerate() {
                    if i == j {
                        continue;
                    }
                    if let Some(vb) = b.variables().iter().find(|v| {
                        v.var_type == VarType::Real
                            && v.causality == Causality::Input
                            && v.name == va.name
                    }) {
                        out.push(Connection {
                            from: (i, va.value_reference),
                            to: (j, vb.value_reference),
                        });
                    }
                }
            }
        }
        out
    }

    /// Set the under-relaxation factor of the iterative algorithm (0 < w ≤ 1).
    pub fn set_relaxation(&mut self, w: f64) -> Result<()> {
        if !(w > 0.0 && w <= 1.0) {
            return Err(SubsystemError::InvalidValue {
                name: "relaxation".into(),
                reason: format!("{w} is not in (0, 1]"),
            });
        }
        self.relaxation = w;
        Ok(())
    }

    /// Set up and initialise every component, then exchange the initial outputs.
    pub fn initialize(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()> {
        for c in self.components.iter_mut() {
            c.setup(start_time, stop_time)?;
        }
        for c in self.components.iter_mut() {
            c.initialize()?;
        }
        // One exchange per component: an initial output that depends on another unit's
        // initial output (the rails and curvature under the train's initial chainages)
        // is right only after the pass that delivered that input, and a unit that settles
        // at its first step (the train's equilibrium on the curve) must see it (FMI 2.0.5
        // §3.2.3: inputs are consistent with the other units' outputs before the first
        // step).
        for _ in 0..self.components.len().max(1) {
            self.gather_all()?;
            self.scatter_all()?;
        }
        Ok(())
    }

    /// The value currently carried by connection `i` (the source output at the last
    /// communication point).
    pub fn connection_value(&self, i: usize) -> f64 {
        self.values[i]
    }

    /// Advance every component from `t` to `t + h`.
    pub fn step(&mut self, t: f64, h: f64, algorithm: Algorithm) -> Result<StepReport> {
        match algorithm {
            Algorithm::Jacobi => {
                for c in self.components.iter_mut() {
                    c.do_step(t, h)?;
                }
                self.gather_all()?;
                self.scatter_all()?;
                Ok(StepReport {
                    iterations: 1,
                    residual: 0.0,
                    converged: true,
                })
            }
            Algorithm::GaussSeidel => {
                // `values` holds every component's latest outputs: each component takes
                // its inputs from them, steps, and publishes its new outputs to the ones
                // after it (each output read once and each input written once per step).
                for i in 0..self.components.len() {
                    self.scatter_one(i)?;
                    self.components[i].do_step(t, h)?;
                    self.gather_one(i)?;
                }
                Ok(StepReport {
                    iterations: 1,
                    residual: 0.0,
                    converged: true,
                })
            }
            Algorithm::Iterative {
                tolerance,
                max_iterations,
            } => self.step_iterative(t, h, tolerance, max_iterations.max(1)),
        }
    }

    fn step_iterative(
        &mut self,
        t: f64,
        h: f64,
        tolerance: f64,
        max_iterations: usize,
    ) -> Result<StepReport> {
        for (c, s) in self.components.iter().zip(self.states.iter_mut()) {
            s.clear();
            c.save_state(s)?;
        }
        let mut report = StepReport::default();
        for k in 1..=max_iterations {
            if k > 1 {
                for (c, s) in self.components.iter_mut().zip(self.states.iter()) {
                    c.restore_state(s)?;
                }
                self.scatter_all()?;
            }
            self.previous.copy_from_slice(&self.values);
            for c in self.components.iter_mut() {
                c.do_step(t, h)?;
            }
            self.gather_all()?;
            let mut residual: f64 = 0.0;
            for i in 0..self.values.len() {
                let v = self.values[i];
                self.scale[i] = self.scale[i].max(v.abs());
                let d = (v - self.previous[i]).abs() / self.scale[i].max(1e-30);
                residual = residual.max(d);
            }
            report = StepReport {
                iterations: k,
                residual,
                converged: residual <= tolerance,
            };
            if report.converged || k == max_iterations {
                break;
            }
            if self.relaxation < 1.0 {
                let w = self.relaxation;
                for (v, p) in self.values.iter_mut().zip(self.previous.iter()) {
                    *v = w * *v + (1.0 - w) * *p;
                }
            }
        }
        // The last pass's outputs become the inputs of the next step.
        self.scatter_all()?;
        Ok(report)
    }

    /// Read every connected output into `values`.
    fn gather_all(&mut self) -> Result<()> {
        for i in 0..self.components.len() {
            self.gather_one(i)?;
        }
        Ok(())
    }

    /// Read the connected outputs of component `i` into `values`.
    fn gather_one(&mut self, i: usize) -> Result<()> {
        let b = &mut self.reads[i];
        if b.vrs.is_empty() {
            return Ok(());
        }
        self.components[i].get_real(&b.vrs, &mut b.buf)?;
        for (&slot, &v) in b.slots.iter().zip(b.buf.iter()) {
            self.values[slot] = v;
        }
        Ok(())
    }

    /// Write `values` into every connected input.
    fn scatter_all(&mut self) -> Result<()> {
        for i in 0..self.components.len() {
            self.scatter_one(i)?;
        }
        Ok(())
    }

    fn scatter_one(&mut self, i: usize) -> Result<()> {
        let b = &mut self.writes[i];
        if b.vrs.is_empty() {
            return Ok(());
        }
        for (&slot, v) in b.slots.iter().zip(b.buf.iter_mut()) {
            *v = self.values[slot];
        }
        self.components[i].set_real(&b.vrs, &b.buf)
    }
}

#[cfg(test)]
mod tests {
    //! Two first-order components coupled in a loop, x' = -y, y' = x (a harmonic
    //! oscillator split in two), each integrated exactly over the step for a constant
    //! input. Reference: x = cos t, y = sin t.
    use super::*;
    use crate::Variable;
    use crate::state::{StateReader, StateWriter};

    struct Integrator {
        name: String,
        sign: f64,
        x: f64,
        u: f64,
        vars: Vec<Variable>,
        x0: f64,
    }

    impl Integrator {
        fn new(name: &str, sign: f64, x0: f64) -> Self {
            Integrator {
                name: name.into(),
                sign,
                x: x0,
                u: 0.0,
                x0,
                vars: vec![
                    Variable::real("u", 0, Causality::Input),
                    Variable::real("y", 1, Causality::Output),
                ],
            }
        }
    }

    impl Subsystem for Integrator {
        fn model_name(&self) -> &str {
            &self.name
        }
        fn variables(&self) -> &[Variable] {
            &self.vars
        }
        fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<()> {
            for (&r, &x) in vr.iter().zip(v) {
                match r {
                    0 => self.u = x,
                    _ => return Err(SubsystemError::UnknownValueReference(r)),
                }
            }
            Ok(())
        }
        fn get_real(&self, vr: &[u32], out: &mut [f64]) -> Result<()> {
            for (&r, o) in vr.iter().zip(out.iter_mut()) {
                match r {
                    1 => *o = self.x,
                    0 => *o = self.u,
                    _ => return Err(SubsystemError::UnknownValueReference(r)),
                }
            }
            Ok(())
        }
        fn setup(&mut self, _t0: f64, _stop: Option<f64>) -> Result<()> {
            Ok(())
        }
        fn initialize(&mut self) -> Result<()> {
            Ok(())
        }
        fn do_step(&mut self, _t: f64, h: f64) -> Result<()> {
            self.x += self.sign * self.u * h;
            Ok(())
        }
        fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
            StateWriter::new(out, *b"INTG", 1).f64(self.x).f64(self.u);
            Ok(())
        }
        fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
            let mut r = StateReader::new(bytes, *b"INTG", 1)?;
            self.x = r.f64()?;
            self.u = r.f64()?;
            r.finish()
        }
        fn reset(&mut self) -> Result<()> {
            self.x = self.x0;
            Ok(())
        }
    }

    fn oscillator() -> System {
        let comps: Vec<Box<dyn Subsystem>> = vec![
            Box::new(Integrator::new("x", -1.0, 1.0)),
            Box::new(Integrator::new("y", 1.0, 0.0)),
        ];
        let conns = vec![
            Connection {
                from: (1, 1),
                to: (0, 0),
            },
            Connection {
                from: (0, 1),
                to: (1, 0),
            },
        ];
        System::new(comps, conns).unwrap()
    }

    fn run(alg: Algorithm, h: f64) -> (f64, f64) {
        let mut sys = oscillator();
        sys.initialize(0.0, None).unwrap();
        let n = (1.0 / h).round() as usize;
        for k in 0..n {
            let r = sys.step(k as f64 * h, h, alg).unwrap();
            assert!(r.converged);
        }
        (sys.connection_value(1), sys.connection_value(0))
    }

    /// Reference: x(1) = cos 1, y(1) = sin 1. Tolerances follow the first-order coupling
    /// error O(h) of the explicit schemes (1e-3 at h = 1e-3 with margin) and the converged
    /// implicit (backward-Euler-like) coupling, also O(h).
    #[test]
    fn coupled_oscillator_matches_closed_form() {
        let h = 1e-3;
        for alg in [
            Algorithm::Jacobi,
            Algorithm::GaussSeidel,
            Algorithm::Iterative {
                tolerance: 1e-12,
                max_iterations: 50,
            },
        ] {
            let (x, y) = run(alg, h);
            assert!((x - 1f64.cos()).abs() < 2e-3, "{alg:?}: x = {x}");
            assert!((y - 1f64.sin()).abs() < 2e-3, "{alg:?}: y = {y}");
        }
        // Gauss–Seidel on this split is symplectic Euler: energy stays bounded and the
        // error is smaller than Jacobi's (which spirals out).
        let (xj, yj) = run(Algorithm::Jacobi, h);
        let (xg, yg) = run(Algorithm::GaussSeidel, h);
        assert!((xj * xj + yj * yj) > 1.0);
        assert!(((xg * xg + yg * yg) - 1.0).abs() < (xj * xj + yj * yj - 1.0).abs());
    }

    #[test]
    fn bad_connections_are_rejected_with_names() {
        let comps: Vec<Box<dyn Subsystem>> = vec![
            Box::new(Integrator::new("x", -1.0, 1.0)),
            Box::new(Integrator::new("y", 1.0, 0.0)),
        ];
        let err = System::new(
            comps,
            vec![Connection {
                from: (0, 0),
                to: (1, 0),
            }],
        )
        .err()
        .unwrap();
        assert!(err.to_string().contains("causality"), "{err}");
        let comps: Vec<Box<dyn Subsystem>> = vec![Box::new(Integrator::new("x", -1.0, 1.0))];
        let err = System::new(
            comps,
            vec![Connection {
                from: (0, 1),
                to: (3, 0),
            }],
        )
        .err()
        .unwrap();
        assert!(err.to_string().contains("component 3"), "{err}");
    }

    #[test]
    fn connections_by_name_pairs_outputs_with_inputs() {
        let comps: Vec<Box<dyn Subsystem>> = vec![
            Box::new(Integrator::new("x", -1.0, 1.0)),
            Box::new(Integrator::new("y", 1.0, 0.0)),
        ];
        // Outputs are named "y", inputs "u": nothing matches.
        assert!(System::connections_by_name(&comps).is_empty());
    }
}
