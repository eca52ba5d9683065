//! Damped mass–spring m x'' + c x' + k x = F (RK4 sub-steps of at most 0.05·2π/ω).
//! Closed form without force: x = x0 e^{-ζωt}(cos ω_d t + ζω/ω_d sin ω_d t).
//! The tunable parameter `fault` makes a step fail (1) or panic (2), to test the FMI
//! layer's error and panic handling.

use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{
    Causality, Result, Start, Subsystem, SubsystemError, Variability, Variable,
};

use super::params::Reals;

pub const M: u32 = 0;
pub const K: u32 = 1;
pub const C: u32 = 2;
pub const X0: u32 = 3;
pub const FAULT: u32 = 4;
pub const F: u32 = 5;
pub const X: u32 = 6;
pub const V: u32 = 7;

pub fn variables() -> Vec<Variable> {
    let p = |n: &str, vr, x: f64, u: Option<&str>| {
        let mut v = Variable::real(n, vr, Causality::Parameter).with_start(Start::Real(x));
        v.unit = u.map(String::from);
        v
    };
    let mut c = p("c", C, 0.5, Some("N.s/m"));
    c.variability = Variability::Tunable;
    let mut fault = p("fault", FAULT, 0.0, None);
    fault.variability = Variability::Tunable;
    vec![
        p("m", M, 1.0, Some("kg")),
        p("k", K, 100.0, Some("N/m")),
        c,
        p("x0", X0, 0.01, Some("m")),
        fault,
        Variable::real("F", F, Causality::Input).with_unit("N"),
        Variable::real("x", X, Causality::Output).with_unit("m"),
        Variable::real("v", V, Causality::Output).with_unit("m/s"),
    ]
}

#[derive(Clone)]
pub struct Oscillator {
    vars: Vec<Variable>,
    r: Reals,
    t: f64,
}

impl Oscillator {
    pub fn new(vars: Vec<Variable>) -> Self {
        let r = Reals::from_starts(&vars);
        Oscillator { vars, r, t: 0.0 }
    }
    fn acc(&self, x: f64, v: f64) -> f64 {
        let g = |i: u32| self.r.0[i as usize];
        (g(F) - g(C) * v - g(K) * x) / g(M)
    }
}

impl Subsystem for Oscillator {
    fn model_name(&self) -> &str {
        "Oscillator"
    }
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        curvebridge_cosim::check_len("set_real", vr.len(), values.len())?;
        for (&r, &x) in vr.iter().zip(values) {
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
    fn setup(&mut self, start_time: f64, _stop: Option<f64>) -> Result<()> {
        self.t = start_time;
        Ok(())
    }
    fn initialize(&mut self) -> Result<()> {
        if self.r.0[M as usize] <= 0.0 || self.r.0[K as usize] <= 0.0 {
            return Err(SubsystemError::Initialization("m and k must be > 0".into()));
        }
        self.r.0[X as usize] = self.r.0[X0 as usize];
        self.r.0[V as usize] = 0.0;
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        match self.r.0[FAULT as usize] as i32 {
            1 => {
                return Err(SubsystemError::Step {
                    t,
                    reason: "fault injected".into(),
                });
            }
            2 => panic!("fault injected: panic in do_step at t = {t}"),
            _ => {}
        }
        let w = (self.r.0[K as usize] / self.r.0[M as usize]).sqrt();
        let n = ((h * w / (0.05 * std::f64::consts::TAU)).ceil() as usize).max(1);
        let dt = h / n as f64;
        let (mut x, mut v) = (self.r.0[X as usize], self.r.0[V as usize]);
        for _ in 0..n {
            let (k1x, k1v) = (v, self.acc(x, v));
            let (k2x, k2v) = (
                v + 0.5 * dt * k1v,
                self.acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v),
            );
            let (k3x, k3v) = (
                v + 0.5 * dt * k2v,
                self.acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v),
            );
            let (k4x, k4v) = (v + dt * k3v, self.acc(x + dt * k3x, v + dt * k3v));
            x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        self.r.0[X as usize] = x;
        self.r.0[V as usize] = v;
        self.t = t + h;
        Ok(())
    }
    fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        StateWriter::new(out, *b"OSCI", 1)
            .f64s(&self.r.0)
            .f64(self.t);
        Ok(())
    }
    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut rd = StateReader::new(bytes, *b"OSCI", 1)?;
        let mut r = self.r.clone();
        rd.f64s_into(&mut r.0)?;
        let t = rd.f64()?;
        rd.finish()?;
        self.r = r;
        self.t = t;
        Ok(())
    }
    fn reset(&mut self) -> Result<()> {
        self.r = Reals::from_starts(&self.vars);
        self.t = 0.0;
        Ok(())
    }
}
