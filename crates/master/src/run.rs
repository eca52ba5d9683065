//! Running an SSP system: load every FMU of the description (FMI 2.0 or 3.0) as a
//! [`LoadedFmu`], check each connection and parameter against the FMUs'
//! modelDescription.xml, apply the parameter values, and step the system with a
//! `curvebridge_cosim::master` algorithm at a fixed communication step, recording chosen
//! variables at an output interval.
//!
//! Communication points are `t_k = start + k·h` (computed, not accumulated, so no drift
//! reaches the FMUs); a run that is no whole number of steps ends with one shorter step
//! at the stop time. Any failure — a missing FMU, an unknown connector, a type or
//! causality mismatch, a failing fmi2DoStep — is an error naming the component and,
//! for steps, the time and status; dropping the [`CoSimulation`] frees every instance.

use crate::error::Error;
use crate::fmu::LoadOptions;
use crate::loaded::LoadedFmu;
use crate::record::{self, Column, Recording, RowSink};
use crate::ssp::SspSystem;
use curvebridge_cosim::{Algorithm, Causality, Connection, Subsystem, System, VarType, Variable};
use curvebridge_fmi2::spelling::FmiName;
use std::path::Path;
use std::time::Instant;

/// Numerical and recording settings of a run.
#[derive(Debug, Clone)]
pub struct Settings {
    /// Communication step h (s).
    pub step: f64,
    /// Start time (s); `None` = the SSD's DefaultExperiment, else 0.
    pub start_time: Option<f64>,
    /// Stop time (s); `None` = the SSD's DefaultExperiment (required then).
    pub stop_time: Option<f64>,
    pub algorithm: Algorithm,
    /// Under-relaxation factor of the iterative algorithm, 0 < w ≤ 1 (1 = none).
    pub relaxation: f64,
    /// Extrapolation order of the exchanged values for FMUs that interpolate their
    /// inputs (0 = none, 1 = linear, 2 = quadratic; `curvebridge_cosim::master`);
    /// default [`default_extrapolation`] of the default algorithm and step.
    pub extrapolation: u32,
    /// Time between recorded rows (s), a multiple of `step`; `None` = every step.
    pub output_interval: Option<f64>,
    /// Recorded variables as `<component>.<variable>` (`*` wildcards); empty = every Real
    /// output that feeds no connection (every Real output if all do).
    pub outputs: Vec<String>,
    /// Parameter or input start values `<component>.<variable>=<value>`, applied after the
    /// SSD's parameter values.
    pub set: Vec<String>,
    pub load: LoadOptions,
}

/// The extrapolation order an algorithm is run with at a communication step of `step`
/// (s) unless told otherwise. The explicit ones (Jacobi, Gauss–Seidel): quadratic up to
/// 1 ms (on our FMU pair it halves linear extrapolation's coupling error at the same
/// cost), linear up to 2 ms, none above — measured on the shipped system (docs/cosim.md,
/// "Any communication step"): over a step of several internal steps quadratic
/// extrapolation of the wheel–rail forces and rails overshoots (at 2 ms the train's
/// lateral-force peak came out twice `simulate`'s, against 0.84 % off with linear), and
/// above 2 ms linear extrapolation makes the stiff explicit coupling unstable (at 10 ms
/// it diverges, held inputs do not). The iterative one: linear (its first pass then
/// predicts the loads as `simulate` does, 2Fₖ − Fₖ₋₁).
pub fn default_extrapolation(algorithm: &Algorithm, step: f64) -> u32 {
    let up_to = |ms: f64| step <= ms * 1e-3 * (1.0 + 1e-9);
    match algorithm {
        Algorithm::Iterative { .. } => 1,
        Algorithm::Jacobi | Algorithm::GaussSeidel if up_to(1.0) => 2,
        Algorithm::Jacobi | Algorithm::GaussSeidel if up_to(2.0) => 1,
        Algorithm::Jacobi | Algorithm::GaussSeidel => 0,
    }
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            step: 1e-3,
            start_time: None,
            stop_time: None,
            algorithm: Algorithm::Jacobi,
            relaxation: 1.0,
            extrapolation: default_extrapolation(&Algorithm::Jacobi, 1e-3),
            output_interval: None,
            outputs: Vec::new(),
            set: Vec::new(),
            load: LoadOptions::default(),
        }
    }
}

/// What the run cost and how the coupling converged.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct Summary {
    pub components: usize,
    pub connections: usize,
    pub steps: usize,
    pub start_time_s: f64,
    pub stop_time_s: f64,
    pub step_s: f64,
    /// Extrapolation order of the exchanged values.
    pub extrapolation_order: u32,
    /// Passes over the components, summed over the steps.
    pub iterations_total: usize,
    /// Most passes in one step.
    pub iterations_max: usize,
    /// Largest residual of a step's last pass (0 for the explicit algorithms).
    pub residual_max: f64,
    /// Iterative steps that stopped at the iteration limit above the tolerance.
    pub unconverged_steps: usize,
    /// Loading, instantiating and initialising (s, wall clock).
    pub setup_wall_s: f64,
    /// The stepping loop including recording (s, wall clock).
    pub run_wall_s: f64,
}

/// A loaded system, ready to run.
pub struct CoSimulation {
    system: System,
    component_names: Vec<String>,
    /// Recorded columns read per component in one call: (component, value refs, columns).
    batches: Vec<(usize, Vec<u32>, Vec<usize>)>,
    scratch: Vec<f64>,
    columns: Vec<Column>,
    start: f64,
    stop: f64,
    setup_wall_s: f64,
}

fn find_var<'a>(
    vars: &std::collections::HashMap<&str, &'a Variable>,
    comp: &str,
    name: &str,
    what: &dyn Fn() -> String,
) -> crate::Result<&'a Variable> {
    vars.get(name).copied().ok_or_else(|| {
        Error::System(format!(
            "{}: unknown connector, component '{comp}' (its FMU) has no variable '{name}'",
            what()
        ))
    })
}

impl CoSimulation {
    /// Read the system file and load its FMUs.
    pub fn open(path: &Path, settings: &Settings) -> crate::Result<Self> {
        let ssp = SspSystem::open(path)?;
        Self::from_ssp(&ssp, settings)
    }

    /// Load, parameterise, connect and initialise the FMUs of `ssp`.
    pub fn from_ssp(ssp: &SspSystem, settings: &Settings) -> crate::Result<Self> {
        let t0 = Instant::now();
        if ssp.components.is_empty() {
            return Err(Error::System(format!(
                "system '{}' has no components",
                ssp.name
            )));
        }
        let iterative = matches!(settings.algorithm, Algorithm::Iterative { .. });
        let mut fmus = Vec::with_capacity(ssp.components.len());
        for c in &ssp.components {
            if !c.source.exists() {
                return Err(Error::System(format!(
                    "component '{}': FMU {} does not exist",
                    c.name,
                    c.source.display()
                )));
            }
            let mut f = LoadedFmu::load(&c.source, &c.name, &settings.load)
                .map_err(|e| Error::System(format!("component '{}': {e}", c.name)))?;
            if iterative
                && !f
                    .model_description()
                    .co_simulation
                    .can_get_and_set_fmu_state
            {
                return Err(Error::System(format!(
                    "component '{}' ({}) cannot save and restore its state (canGetAndSetFMUstate \
                     is not true), which the iterative algorithm needs: use --algorithm jacobi or gauss-seidel",
                    c.name,
                    f.model_description().model_name
                )));
            }
            f.set_no_rollback(!iterative);
            fmus.push(f);
        }
        let index = |name: &str| ssp.components.iter().position(|c| c.name == name);
        // Each FMU's variables by name (a system has a connection per coupling value).
        let by_name: Vec<std::collections::HashMap<&str, &Variable>> = fmus
            .iter()
            .map(|f| {
                let mut m = std::collections::HashMap::new();
                for v in f.variables() {
                    m.entry(v.name.as_str()).or_insert(v);
                }
                m
            })
            .collect();
        // Connections, checked against the FMUs.
        let mut connections = Vec::new();
        for (i, c) in ssp.connections.iter().enumerate() {
            let what = || {
                format!(
                    "connection {} ({}.{} -> {}.{})",
                    i + 1,
                    c.from.0,
                    c.from.1,
                    c.to.0,
                    c.to.1
                )
            };
            let dangling = |n: &str| {
                Error::System(format!(
                    "{}: dangling connection, there is no component '{n}'",
                    what()
                ))
            };
            let a = index(&c.from.0).ok_or_else(|| dangling(&c.from.0))?;
            let b = index(&c.to.0).ok_or_else(|| dangling(&c.to.0))?;
            let va = find_var(&by_name[a], &c.from.0, &c.from.1, &what)?;
            let vb = find_var(&by_name[b], &c.to.0, &c.to.1, &what)?;
            for (v, comp, want) in [
                (va, &c.from.0, Causality::Output),
                (vb, &c.to.0, Causality::Input),
            ] {
                if v.causality != want {
                    return Err(Error::System(format!(
                        "{}: causality mismatch, '{comp}.{}' is an {} of its FMU but must be an {}",
                        what(),
                        v.name,
                        v.causality.fmi_name(),
                        want.fmi_name()
                    )));
                }
            }
            if va.var_type != vb.var_type {
                return Err(Error::System(format!(
                    "{}: type mismatch, '{}.{}' is {:?} but '{}.{}' is {:?}",
                    what(),
                    c.from.0,
                    va.name,
                    va.var_type,
                    c.to.0,
                    vb.name,
                    vb.var_type
                )));
            }
            if va.var_type != VarType::Real {
                return Err(Error::System(format!(
                    "{}: only Real connections are supported, this one is {:?}",
                    what(),
                    va.var_type
                )));
            }
            connections.push(Connection {
                from: (a, va.value_reference),
                to: (b, vb.value_reference),
            });
        }
        // Parameter values (set while instantiated, before fmi2SetupExperiment): the
        // SSD's, then the command line's.
        let component_names: Vec<String> = ssp.components.iter().map(|c| c.name.clone()).collect();
        let mut values = ssp.parameters.clone();
        for text in &settings.set {
            values.push(crate::params::parse_set(text, &fmus, &component_names)?);
        }
        crate::params::apply(&mut fmus, &component_names, &values)?;
        // Recorded variables.
        let sources = connections.iter().map(|c| c.from).collect();
        let (probes, columns) =
            record::probes(&fmus, &component_names, &settings.outputs, &sources)?;
        let components: Vec<Box<dyn Subsystem>> = fmus
            .into_iter()
            .map(|f| Box::new(f) as Box<dyn Subsystem>)
            .collect();
        let mut system = System::new(components, connections)?;
        system.set_relaxation(settings.relaxation)?;
        system.set_extrapolation(settings.extrapolation)?;
        let start = settings.start_time.or(ssp.start_time).unwrap_or(0.0);
        let stop = settings.stop_time.or(ssp.stop_time).ok_or_else(|| {
            Error::System(
                "no stop time: give --stop or a DefaultExperiment stopTime in the SSD".into(),
            )
        })?;
        if stop.partial_cmp(&start) != Some(std::cmp::Ordering::Greater) {
            return Err(Error::System(format!(
                "stop time {stop} s is not after the start time {start} s"
            )));
        }
        system
            .initialize(start, Some(stop))
            .map_err(|e| Error::System(format!("initialisation: {e}")))?;
        Ok(CoSimulation {
            system,
            component_names,
            batches: record::batches(&probes),
            scratch: Vec::new(),
            columns,
            start,
            stop,
            setup_wall_s: t0.elapsed().as_secs_f64(),
        })
    }

    /// Start and stop time of the run (s).
    pub fn time_span(&self) -> (f64, f64) {
        (self.start, self.stop)
    }

    /// The recorded columns.
    pub fn columns(&self) -> &[Column] {
        &self.columns
    }

    /// Component names in system order.
    pub fn component_names(&self) -> &[String] {
        &self.component_names
    }

    fn sample(&mut self, row: &mut Vec<f64>) -> crate::Result<()> {
        row.clear();
        row.resize(self.columns.len(), 0.0);
        for (c, vrs, cols) in &self.batches {
            self.scratch.resize(vrs.len(), 0.0);
            self.system.components[*c]
                .get_real(vrs, &mut self.scratch)
                .map_err(|e| {
                    Error::System(format!("recording '{}': {e}", self.component_names[*c]))
                })?;
            for (&j, &v) in cols.iter().zip(&self.scratch) {
                row[j] = v;
            }
        }
        Ok(())
    }

    /// Step from the start to the stop time, holding every recorded row (see
    /// [`CoSimulation::run_into`] to stream them instead).
    pub fn run(
        &mut self,
        settings: &Settings,
        progress: &mut dyn FnMut(f64) -> bool,
    ) -> crate::Result<(Recording, Summary)> {
        let mut rec = Recording {
            columns: self.columns.clone(),
            ..Default::default()
        };
        let summary = self.run_into(settings, &mut rec, progress)?;
        Ok((rec, summary))
    }

    /// Step from the start to the stop time, handing each recorded row to `sink` as it is
    /// taken (a [`record::CsvStream`] writes it and keeps nothing). `progress(t)` is called
    /// after each step; when it returns false the run stops with an error (the instances
    /// are freed on drop).
    pub fn run_into(
        &mut self,
        settings: &Settings,
        sink: &mut dyn RowSink,
        progress: &mut dyn FnMut(f64) -> bool,
    ) -> crate::Result<Summary> {
        let h = settings.step;
        if !(h > 0.0 && h.is_finite()) {
            return Err(Error::System(format!("step {h} s must be positive")));
        }
        let span = self.stop - self.start;
        // A run that is no whole number of steps ends with one shorter step.
        let whole = (span / h).round();
        let (n, shortened) = if whole >= 1.0 && (whole * h - span).abs() <= 1e-9 * span.max(1.0) {
            (whole as usize, false)
        } else {
            ((span / h).ceil() as usize, true)
        };
        let (start, stop) = (self.start, self.stop);
        let time_at = |done: usize| {
            if shortened && done == n {
                stop
            } else {
                start + done as f64 * h
            }
        };
        let every = match settings.output_interval {
            None => 1,
            Some(dt) => {
                let m = (dt / h).round() as usize;
                if m == 0 || ((m as f64) * h - dt).abs() > 1e-9 * dt.max(1.0) {
                    return Err(Error::System(format!(
                        "output interval {dt} s is not a whole multiple of the step {h} s"
                    )));
                }
                m
            }
        };
        let t0 = Instant::now();
        let mut row = Vec::with_capacity(self.columns.len());
        self.sample(&mut row)?;
        sink.push(self.start, &row)?;
        let mut summary = Summary {
            components: self.component_names.len(),
            connections: self.system.connections.len(),
            steps: n,
            start_time_s: self.start,
            stop_time_s: self.stop,
            step_s: h,
            extrapolation_order: settings.extrapolation,
            setup_wall_s: self.setup_wall_s,
            ..Default::default()
        };
        for k in 0..n {
            let t = self.start + k as f64 * h;
            let hk = if shortened && k + 1 == n { stop - t } else { h };
            let r = self.system.step(t, hk, settings.algorithm)?;
            summary.iterations_total += r.iterations;
            summary.iterations_max = summary.iterations_max.max(r.iterations);
            summary.residual_max = summary.residual_max.max(r.residual);
            if !r.converged {
                summary.unconverged_steps += 1;
            }
            let done = k + 1;
            if done % every == 0 || done == n {
                self.sample(&mut row)?;
                sink.push(time_at(done), &row)?;
            }
            let t = time_at(done);
            if !progress(t) {
                return Err(Error::System(format!("interrupted at t = {t} s")));
            }
        }
        summary.run_wall_s = t0.elapsed().as_secs_f64();
        Ok(summary)
    }
}
