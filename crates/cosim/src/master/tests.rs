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
