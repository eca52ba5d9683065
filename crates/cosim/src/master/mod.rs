//! Master algorithms over any set of [`Subsystem`]s (in-process models or loaded FMUs):
//!
//! * **Jacobi** — every component steps from `t` to `t + h` with the inputs exchanged at
//!   `t`; then all outputs are exchanged.
//! * **Gauss–Seidel** — components step in order; before stepping, a component's inputs are
//!   refreshed from the latest outputs (already at `t + h` for the ones stepped before it).
//! * **Iterative** — save every component's state, make a Gauss–Seidel pass, and if a value
//!   fed back to a component stepped earlier in the pass (a *backward* connection: source
//!   at or after its destination in component order) differs from the one that component
//!   used by more than the tolerance, restore the saved states and repeat the pass with
//!   the new values (block Gauss–Seidel fixed-point iteration, optional under-relaxation),
//!   up to a maximum number of passes. Converged inputs are the end-of-step values, so the
//!   coupling is implicit (Gauss–Seidel / Jacobi are explicit with an O(h) coupling error).
//!
//! **Extrapolation** (`set_extrapolation(order)`, 0–2): a value that a destination receives
//! from the previous communication point (every input in Jacobi, the backward ones in
//! Gauss–Seidel and in the first pass of the iterative algorithm) also carries its time
//! derivatives, sent with `set_real_input_derivatives` to components that interpolate
//! their inputs (FMI `canInterpolateInputs`), so they see u(t) + τ·u′ + τ²/2·u″ over the
//! step (polynomial extrapolation: the explicit coupling error drops from O(h) to
//! O(h^(order+1))). The derivatives come from the source (`get_real_output_derivatives`,
//! FMI `maxOutputDerivativeOrder`) where it provides them, else from backward differences
//! of the values at the last communication points (see [`extrapolation`]). In the
//! iterative algorithm this is the predictor of the first pass (as `simulate`'s linear
//! load extrapolation). Components that do not interpolate get the plain values.
//!
//! Convergence measure: for each backward connection the difference between the value
//! its destination used and the source's new output, divided by the source variable's
//! `nominal` when it declares one (our train declares the static axle load on its forces:
//! `simulate`'s measure; multiplied by its reciprocal, so equal to the division up to the
//! last bit), else by max(|value|, the largest |value| this connection has carried so far
//! in the run, 1e-30). The step has converged when the largest scaled difference is ≤
//! `tolerance`.
//!
//! Invariant between steps: every connected input holds its source output at the current
//! communication point.

mod extrapolation;

use crate::{Causality, Result, Subsystem, SubsystemError, VarType};
use extrapolation::History;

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
    /// Repeat the Gauss–Seidel pass from saved states until the values fed back change by
    /// less than `tolerance` (scaled, see the module doc) or `max_iterations` passes were
    /// made.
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
    /// Per value, whether its connection is backward (source at or after its destination
    /// in component order: fed back); writes also hold all true.
    fed_back: Vec<bool>,
    all: Vec<bool>,
    /// Whether any / every value of `fed_back` is true (no scan per step).
    fed_back_any: bool,
    fed_back_all: bool,
    /// The first slot when the slots are consecutive (`slots[k] = first + k`): the batch
    /// then reads and writes its part of `values` directly.
    run: Option<usize>,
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
    /// The value each destination used in the current pass (at the end of the step), of
    /// the connections fed back (the only ones compared; Jacobi records every one).
    used: Vec<f64>,
    scale: Vec<f64>,
    /// The reciprocal of the source variable's nominal value per connection (0: none
    /// declared): the convergence measure multiplies by it (a division per fed-back value
    /// and pass was the master's largest cost).
    inv_nominal: Vec<f64>,
    states: Vec<Vec<u8>>,
    history: History,
    /// The backward connections (source at or after its destination in component order):
    /// those the iterative algorithm's convergence is measured on.
    backward: Vec<usize>,
    /// `backward` as runs of consecutive connections.
    backward_runs: Vec<std::ops::Range<usize>>,
    /// Per component: whether its connected inputs hold the entries of `values` (set when
    /// they are written, cleared when a source's outputs are read again, when the
    /// component steps with input derivatives — it then moves its inputs along them — and
    /// when its state is restored), so an exchange that would change nothing is skipped.
    fresh: Vec<bool>,
    /// Per component: the components its outputs feed.
    feeds: Vec<Vec<usize>>,
}

impl System {
    /// Check every connection against the components' variable tables: the source must be
    /// a Real output, the destination a Real input, each input fed at most once.
    pub fn new(components: Vec<Box<dyn Subsystem>>, connections: Vec<Connection>) -> Result<Self> {
        let n = components.len();
        let mut fed = std::collections::HashSet::new();
        let mut nominal = Vec::with_capacity(connections.len());
        // Each component's Real variables by value reference (the first of aliases).
        let reals: Vec<std::collections::HashMap<u32, &crate::Variable>> = components
            .iter()
            .map(|c| {
                let mut m = std::collections::HashMap::new();
                for v in c.variables().iter().filter(|v| v.var_type == VarType::Real) {
                    m.entry(v.value_reference).or_insert(v);
                }
                m
            })
            .collect();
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
                let var = reals[comp].get(&vr).copied().ok_or_else(|| {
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
                if want == Causality::Output {
                    nominal.push(
                        var.nominal
                            .filter(|x| x.is_finite() && *x > 0.0)
                            .unwrap_or(0.0),
                    );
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
            b.all = vec![true; b.vrs.len()];
            b.run = b
                .slots
                .first()
                .copied()
                .filter(|&f| b.slots.iter().zip(f..).all(|(&s, k)| s == k));
        }
        for (i, b) in writes.iter_mut().enumerate() {
            b.fed_back = b
                .slots
                .iter()
                .map(|&s| connections[s].from.0 >= i)
                .collect();
            b.fed_back_any = b.fed_back.contains(&true);
            b.fed_back_all = !b.fed_back.contains(&false);
        }
        for (i, b) in reads.iter_mut().enumerate() {
            b.fed_back = b.slots.iter().map(|&s| connections[s].to.0 <= i).collect();
        }
        let m = connections.len();
        let history = History::new(&components, &connections);
        let backward: Vec<usize> = (0..m)
            .filter(|&s| connections[s].from.0 >= connections[s].to.0)
            .collect();
        let backward_runs = runs_of(&backward);
        let mut feeds = vec![Vec::new(); n];
        for c in &connections {
            if !feeds[c.from.0].contains(&c.to.0) {
                feeds[c.from.0].push(c.to.0);
            }
        }
        Ok(System {
            components,
            connections,
            relaxation: 1.0,
            reads,
            writes,
            values: vec![0.0; m],
            used: vec![0.0; m],
            scale: vec![0.0; m],
            inv_nominal: nominal
                .iter()
                .map(|&n| if n > 0.0 { 1.0 / n } else { 0.0 })
                .collect(),
            states: vec![Vec::new(); n],
            history,
            backward,
            backward_runs,
            fresh: vec![false; n],
            feeds,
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

    /// Set the extrapolation order of the exchanged values (0 = none, 1 = linear,
    /// 2 = quadratic; module doc). Default 0.
    pub fn set_extrapolation(&mut self, order: u32) -> Result<()> {
        if order > extrapolation::MAX_ORDER {
            return Err(SubsystemError::InvalidValue {
                name: "extrapolation order".into(),
                reason: format!("{order} is not 0, 1 or 2"),
            });
        }
        self.history.order = order;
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
        // step). The extrapolation history starts from the last pass's values.
        // The derivative history is taken after the last exchange: an FMU may answer
        // output derivatives only once it has left initialization mode.
        self.fresh.fill(false);
        for _ in 0..self.components.len().max(1) {
            self.gather_all()?;
            self.scatter_all()?;
        }
        self.history.reset();
        self.history
            .accept(&self.components, &self.reads, &self.values, None, false)
    }

    /// The value currently carried by connection `i` (the source output at the last
    /// communication point).
    pub fn connection_value(&self, i: usize) -> f64 {
        self.values[i]
    }

    /// Advance every component from `t` to `t + h`.
    pub fn step(&mut self, t: f64, h: f64, algorithm: Algorithm) -> Result<StepReport> {
        let explicit = StepReport {
            iterations: 1,
            residual: 0.0,
            converged: true,
        };
        match algorithm {
            Algorithm::Jacobi => {
                for i in 0..self.components.len() {
                    self.step_one(i, t, h, Some(true))?;
                }
                self.gather_all()?;
            }
            Algorithm::GaussSeidel => {
                // `values` holds every component's latest outputs: each component takes
                // its inputs from them, steps, and publishes its new outputs to the ones
                // after it (each output read once and each input written once per step).
                for i in 0..self.components.len() {
                    self.scatter_one(i)?;
                    self.step_one(i, t, h, Some(false))?;
                    self.gather_one(i)?;
                }
            }
            Algorithm::Iterative {
                tolerance,
                max_iterations,
            } => return self.step_iterative(t, h, tolerance, max_iterations.max(1)),
        }
        let backward_only = algorithm != Algorithm::Jacobi;
        self.history.accept(
            &self.components,
            &self.reads,
            &self.values,
            Some(h),
            backward_only,
        )?;
        if algorithm == Algorithm::Jacobi {
            self.scatter_all()?;
        }
        Ok(explicit)
    }

    fn step_iterative(
        &mut self,
        t: f64,
        h: f64,
        tolerance: f64,
        max_iterations: usize,
    ) -> Result<StepReport> {
        for (c, s) in self.components.iter().zip(self.states.iter_mut()) {
            c.update_state(s)?;
        }
        // A restored state holds the inputs of the step's start.
        let restore = |sys: &mut Self| -> Result<()> {
            for (c, s) in sys.components.iter_mut().zip(sys.states.iter()) {
                c.restore_state(s)?;
            }
            sys.fresh.fill(false);
            Ok(())
        };
        let mut report = StepReport::default();
        let n = self.components.len();
        for k in 1..=max_iterations {
            if k > 1 {
                restore(self)?;
            }
            for i in 0..n {
                self.scatter_one(i)?;
                self.step_one(i, t, h, (k == 1).then_some(false))?;
                self.gather_one(i)?;
            }
            // (The source's own value goes on, even when it equals the used one to
            // round-off: handing the used bits back instead — an extrapolated chainage for
            // the train's own — moved our deck accelerations 0.32 % off `simulate` at the
            // fixed point, displacements not.)
            let residual = self.residual();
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
                for &s in &self.backward {
                    self.values[s] = w * self.values[s] + (1.0 - w) * self.used[s];
                }
                self.fresh.fill(false);
            }
        }
        self.history
            .accept(&self.components, &self.reads, &self.values, Some(h), true)?;
        // The last pass's outputs become the inputs of the next step.
        self.scatter_all()?;
        Ok(report)
    }

    /// Largest scaled change of a fed-back value in the pass just made (module doc),
    /// updating the running scales. Over runs of consecutive connections, as plain slices
    /// (this runs once per pass over every fed-back value); a NaN change is passed over as
    /// `f64::max` would.
    fn residual(&mut self) -> f64 {
        let mut residual: f64 = 0.0;
        for r in &self.backward_runs {
            let r = r.clone();
            let (values, used) = (&self.values[r.clone()], &self.used[r.clone()]);
            let (inv_nominal, scale) = (&self.inv_nominal[r.clone()], &mut self.scale[r]);
            for (((&v, &u), &inv), sc) in values.iter().zip(used).zip(inv_nominal).zip(scale) {
                let diff = (v - u).abs();
                let change = if inv > 0.0 {
                    diff * inv
                } else {
                    if v.abs() > *sc {
                        *sc = v.abs();
                    }
                    if diff > 0.0 {
                        diff / if *sc > 1e-30 { *sc } else { 1e-30 }
                    } else {
                        0.0
                    }
                };
                if change > residual {
                    residual = change;
                }
            }
        }
        residual
    }

    /// Step component `i` from `t` by `h`. With `derivatives = Some(all)`, first send it
    /// the extrapolation derivatives of its inputs (when it interpolates and an order is
    /// set): of every input (`all`, Jacobi) or of the backward ones only (the others get
    /// zero derivatives: their values are already the end-of-step ones); with `None`, the
    /// plain values (a repeated pass). Records the end-of-step values it uses in `used`.
    fn step_one(&mut self, i: usize, t: f64, h: f64, derivatives: Option<bool>) -> Result<()> {
        let b = &mut self.writes[i];
        let targets = extrapolation::Targets {
            vrs: &b.vrs,
            slots: &b.slots,
            mask: if derivatives == Some(true) {
                &b.all
            } else {
                &b.fed_back
            },
            any: derivatives == Some(true) || b.fed_back_any,
            every: derivatives == Some(true) || b.fed_back_all,
            run: b.run,
        };
        let sent = match derivatives {
            Some(_) => self.history.send(
                self.components[i].as_mut(),
                targets,
                &mut b.buf,
                &self.values,
                &mut self.used,
                h,
            )?,
            None => {
                targets.record_used(&self.values, &mut self.used);
                false
            }
        };
        // An interpolating component moves its inputs along the derivatives.
        self.fresh[i] &= !sent;
        self.components[i].do_step(t, h)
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
        if let Some(f) = b.run {
            self.components[i].get_real(&b.vrs, &mut self.values[f..f + b.vrs.len()])?;
        } else {
            self.components[i].get_real(&b.vrs, &mut b.buf)?;
            for (&slot, &v) in b.slots.iter().zip(b.buf.iter()) {
                self.values[slot] = v;
            }
        }
        for &d in &self.feeds[i] {
            self.fresh[d] = false;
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

    /// Write `values` into the connected inputs of component `i`, unless they hold them.
    fn scatter_one(&mut self, i: usize) -> Result<()> {
        let b = &mut self.writes[i];
        if b.vrs.is_empty() || self.fresh[i] {
            return Ok(());
        }
        if let Some(f) = b.run {
            self.components[i].set_real(&b.vrs, &self.values[f..f + b.vrs.len()])?;
        } else {
            for (&slot, v) in b.slots.iter().zip(b.buf.iter_mut()) {
                *v = self.values[slot];
            }
            self.components[i].set_real(&b.vrs, &b.buf)?;
        }
        self.fresh[i] = true;
        Ok(())
    }
}

/// Ascending indices as runs of consecutive ones.
fn runs_of(indices: &[usize]) -> Vec<std::ops::Range<usize>> {
    let mut runs: Vec<std::ops::Range<usize>> = Vec::new();
    for &i in indices {
        match runs.last_mut() {
            Some(r) if r.end == i => r.end += 1,
            _ => runs.push(i..i + 1),
        }
    }
    runs
}

#[cfg(test)]
mod tests;
