//! Modal simply supported Euler beam under a constant force moving at speed v (Frýba,
//! *Vibration of Solids and Structures under Moving Loads*, ch. 1; docs/references.md §6.1):
//! q_j'' + 2ζω_j q_j' + ω_j² q_j = 2F/(μL) · sin(jπ vt/L) while 0 ≤ vt ≤ L, with
//! ω_j = (jπ/L)² √(EI/μ); midspan deflection w = Σ q_j sin(jπ/2) (downward positive).
//! Integrated with RK4 sub-steps of at most 0.2/ω_max.

use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{
    Causality, Result, Start, Subsystem, SubsystemError, VarType, Variability, Variable,
};

use super::params::Reals;

pub const L: u32 = 0;
pub const EI: u32 = 1;
pub const MU: u32 = 2;
pub const V: u32 = 3;
pub const ZETA: u32 = 4;
pub const F: u32 = 5;
pub const W_MID: u32 = 6;
pub const A_MID: u32 = 7;
pub const X_FORCE: u32 = 8;

pub fn variables() -> Vec<Variable> {
    let p = |n: &str, vr, x: f64, u: &str, d: &str| {
        Variable::real(n, vr, Causality::Parameter)
            .with_start(Start::Real(x))
            .with_unit(u)
            .with_description(d)
    };
    let mut zeta = p("zeta", ZETA, 0.0, "1", "modal damping ratio");
    zeta.variability = Variability::Tunable;
    let mut a = Variable::real("a_mid", A_MID, Causality::Output)
        .with_unit("m/s2")
        .with_description("midspan acceleration, downward");
    a.dependencies = Some(vec![F]);
    vec![
        p("L", L, 25.0, "m", "span"),
        p("EI", EI, 2.87e9 * 2.9, "N.m2", "bending stiffness"),
        p("mu", MU, 2303.0, "kg/m", "mass per length"),
        p("v", V, 27.7778, "m/s", "force speed"),
        zeta,
        Variable::real("F", F, Causality::Input)
            .with_unit("N")
            .with_description("moving force, downward"),
        Variable::real("w_mid", W_MID, Causality::Output)
            .with_unit("m")
            .with_description("midspan deflection, downward"),
        a,
        Variable::real("x_force", X_FORCE, Causality::Output)
            .with_unit("m")
            .with_description("force position from the left support"),
        Variable {
            name: "n_modes".into(),
            value_reference: 0,
            var_type: VarType::Integer,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(curvebridge_cosim::Initial::Exact),
            start: Some(Start::Integer(9)),
            unit: None,
            description: "number of modes".into(),
            dependencies: None,
            nominal: None,
        },
        Variable {
            name: "on_span".into(),
            value_reference: 0,
            var_type: VarType::Boolean,
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: Some(curvebridge_cosim::Initial::Calculated),
            start: None,
            unit: None,
            description: "the force is on the span".into(),
            dependencies: Some(vec![]),
            nominal: None,
        },
        Variable {
            name: "label".into(),
            value_reference: 0,
            var_type: VarType::String,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(curvebridge_cosim::Initial::Exact),
            start: Some(Start::String("beam".into())),
            unit: None,
            description: "free text".into(),
            dependencies: None,
            nominal: None,
        },
    ]
}

#[derive(Clone)]
pub struct Beam {
    vars: Vec<Variable>,
    start: Reals,
    r: Reals,
    n_modes: i32,
    label: String,
    t: f64,
    q: Vec<f64>,
    p: Vec<f64>,
    omega: Vec<f64>,
}

impl Beam {
    pub fn new(vars: Vec<Variable>) -> Self {
        let start = Reals::from_starts(&vars);
        let mut b = Beam {
            vars,
            r: start.clone(),
            start,
            n_modes: 9,
            label: "beam".into(),
            t: 0.0,
            q: vec![],
            p: vec![],
            omega: vec![],
        };
        b.update_outputs();
        b
    }

    fn x(&self) -> f64 {
        self.r.0[V as usize] * self.t
    }

    fn modal_force(&self, t: f64, j: usize) -> f64 {
        let (l, mu, v, f) = (
            self.r.0[L as usize],
            self.r.0[MU as usize],
            self.r.0[V as usize],
            self.r.0[F as usize],
        );
        let x = v * t;
        if !(0.0..=l).contains(&x) {
            return 0.0;
        }
        2.0 * f / (mu * l) * ((j + 1) as f64 * std::f64::consts::PI * x / l).sin()
    }

    fn accel(&self, t: f64, q: &[f64], p: &[f64], out: &mut [f64]) {
        let z = self.r.0[ZETA as usize];
        for j in 0..q.len() {
            let w = self.omega[j];
            out[j] = self.modal_force(t, j) - 2.0 * z * w * p[j] - w * w * q[j];
        }
    }

    fn update_outputs(&mut self) {
        let mut a = vec![0.0; self.q.len()];
        self.accel(self.t, &self.q.clone(), &self.p.clone(), &mut a);
        let s = |j: usize| ((j + 1) as f64 * std::f64::consts::FRAC_PI_2).sin();
        self.r.0[W_MID as usize] = self.q.iter().enumerate().map(|(j, q)| q * s(j)).sum();
        self.r.0[A_MID as usize] = a.iter().enumerate().map(|(j, a)| a * s(j)).sum();
        self.r.0[X_FORCE as usize] = self.x();
    }
}

impl Subsystem for Beam {
    fn model_name(&self) -> &str {
        "MovingForceBeam"
    }
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        curvebridge_cosim::check_len("set_real", vr.len(), values.len())?;
        for (&r, &x) in vr.iter().zip(values) {
            if r > ZETA && r != F {
                return Err(SubsystemError::NotSettable {
                    name: self.vars[r as usize].name.clone(),
                    when: "ever".into(),
                });
            }
            *self
                .r
                .0
                .get_mut(r as usize)
                .ok_or(SubsystemError::UnknownValueReference(r))? = x;
        }
        Ok(())
    }
    fn get_real(&self, vr: &[u32], values: &mut [f64]) -> Result<()> {
        self.r.get(vr, values)
    }
    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        curvebridge_cosim::check_len("set_integer", vr.len(), values.len())?;
        for (&r, &x) in vr.iter().zip(values) {
            if r != 0 {
                return Err(SubsystemError::UnknownValueReference(r));
            }
            if !(1..=200).contains(&x) {
                return Err(SubsystemError::InvalidValue {
                    name: "n_modes".into(),
                    reason: format!("{x} is not in 1..=200"),
                });
            }
            self.n_modes = x;
        }
        Ok(())
    }
    fn get_integer(&self, vr: &[u32], values: &mut [i32]) -> Result<()> {
        curvebridge_cosim::check_len("get_integer", vr.len(), values.len())?;
        for (o, &r) in values.iter_mut().zip(vr) {
            if r != 0 {
                return Err(SubsystemError::UnknownValueReference(r));
            }
            *o = self.n_modes;
        }
        Ok(())
    }
    fn get_boolean(&self, vr: &[u32], values: &mut [bool]) -> Result<()> {
        curvebridge_cosim::check_len("get_boolean", vr.len(), values.len())?;
        for (o, &r) in values.iter_mut().zip(vr) {
            if r != 0 {
                return Err(SubsystemError::UnknownValueReference(r));
            }
            *o = (0.0..=self.r.0[L as usize]).contains(&self.x());
        }
        Ok(())
    }
    fn set_string(&mut self, vr: &[u32], values: &[&str]) -> Result<()> {
        curvebridge_cosim::check_len("set_string", vr.len(), values.len())?;
        for (&r, &x) in vr.iter().zip(values) {
            if r != 0 {
                return Err(SubsystemError::UnknownValueReference(r));
            }
            self.label = x.to_string();
        }
        Ok(())
    }
    fn get_string(&self, vr: &[u32], values: &mut [String]) -> Result<()> {
        curvebridge_cosim::check_len("get_string", vr.len(), values.len())?;
        for (o, &r) in values.iter_mut().zip(vr) {
            if r != 0 {
                return Err(SubsystemError::UnknownValueReference(r));
            }
            *o = self.label.clone();
        }
        Ok(())
    }
    fn setup(&mut self, start_time: f64, _stop: Option<f64>) -> Result<()> {
        self.t = start_time;
        Ok(())
    }
    fn initialize(&mut self) -> Result<()> {
        for (k, name) in [(L, "L"), (EI, "EI"), (MU, "mu")] {
            if self.r.0[k as usize] <= 0.0 {
                return Err(SubsystemError::InvalidValue {
                    name: name.into(),
                    reason: "must be > 0".into(),
                });
            }
        }
        let (l, ei, mu) = (
            self.r.0[L as usize],
            self.r.0[EI as usize],
            self.r.0[MU as usize],
        );
        let n = self.n_modes as usize;
        self.omega = (1..=n)
            .map(|j| (j as f64 * std::f64::consts::PI / l).powi(2) * (ei / mu).sqrt())
            .collect();
        self.q = vec![0.0; n];
        self.p = vec![0.0; n];
        self.update_outputs();
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        let wmax = self.omega.last().copied().unwrap_or(0.0);
        let m = ((h * wmax / 0.2).ceil() as usize).max(1);
        let dt = h / m as f64;
        let n = self.q.len();
        let (mut k1q, mut k1p, mut k2q, mut k2p) =
            (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let (mut k3q, mut k3p, mut k4q, mut k4p) =
            (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut tq = vec![0.0; n];
        let mut tp = vec![0.0; n];
        for i in 0..m {
            let t0 = t + i as f64 * dt;
            k1q.copy_from_slice(&self.p);
            self.accel(t0, &self.q, &self.p, &mut k1p);
            for j in 0..n {
                tq[j] = self.q[j] + 0.5 * dt * k1q[j];
                tp[j] = self.p[j] + 0.5 * dt * k1p[j];
            }
            k2q.copy_from_slice(&tp);
            self.accel(t0 + 0.5 * dt, &tq, &tp, &mut k2p);
            for j in 0..n {
                tq[j] = self.q[j] + 0.5 * dt * k2q[j];
                tp[j] = self.p[j] + 0.5 * dt * k2p[j];
            }
            k3q.copy_from_slice(&tp);
            self.accel(t0 + 0.5 * dt, &tq, &tp, &mut k3p);
            for j in 0..n {
                tq[j] = self.q[j] + dt * k3q[j];
                tp[j] = self.p[j] + dt * k3p[j];
            }
            k4q.copy_from_slice(&tp);
            self.accel(t0 + dt, &tq, &tp, &mut k4p);
            for j in 0..n {
                self.q[j] += dt / 6.0 * (k1q[j] + 2.0 * k2q[j] + 2.0 * k3q[j] + k4q[j]);
                self.p[j] += dt / 6.0 * (k1p[j] + 2.0 * k2p[j] + 2.0 * k3p[j] + k4p[j]);
            }
        }
        self.t = t + h;
        self.update_outputs();
        Ok(())
    }
    fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        StateWriter::new(out, *b"BEAM", 1)
            .f64s(&self.r.0)
            .i32(self.n_modes)
            .str(&self.label)
            .f64(self.t)
            .f64s(&self.q)
            .f64s(&self.p)
            .f64s(&self.omega);
        Ok(())
    }
    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = StateReader::new(bytes, *b"BEAM", 1)?;
        let mut reals = self.r.clone();
        r.f64s_into(&mut reals.0)?;
        let n_modes = r.i32()?;
        let label = r.string()?;
        let t = r.f64()?;
        let (q, p, omega) = (r.f64s()?, r.f64s()?, r.f64s()?);
        r.finish()?;
        *self = Beam {
            vars: std::mem::take(&mut self.vars),
            start: self.start.clone(),
            r: reals,
            n_modes,
            label,
            t,
            q,
            p,
            omega,
        };
        Ok(())
    }
    fn reset(&mut self) -> Result<()> {
        *self = Beam::new(std::mem::take(&mut self.vars));
        Ok(())
    }
}
