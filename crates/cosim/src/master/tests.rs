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

/// A source y(t) = c0 + c1 t + c2 t² that, if `derivatives`, provides dy/dt (order 1).
struct Poly {
    c: [f64; 3],
    t: f64,
    derivatives: bool,
    vars: Vec<Variable>,
}

impl Poly {
    fn new(c: [f64; 3], derivatives: bool) -> Self {
        Poly {
            c,
            t: 0.0,
            derivatives,
            vars: vec![Variable::real("y", 0, Causality::Output)],
        }
    }
}

/// A destination that interpolates its input and outputs the value it used at the end of
/// its last step, u(t) + h u′ + h²/2 u″.
struct Follower {
    u: f64,
    d: [f64; 2],
    used: f64,
    vars: Vec<Variable>,
}

impl Follower {
    /// At rest: input `u` (reference 0), output `used` (reference 1).
    fn new() -> Follower {
        Follower {
            u: 0.0,
            d: [0.0; 2],
            used: 0.0,
            vars: vec![
                Variable::real("u", 0, Causality::Input),
                Variable::real("used", 1, Causality::Output),
            ],
        }
    }
}

impl Subsystem for Poly {
    fn model_name(&self) -> &str {
        "poly"
    }
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn set_real(&mut self, vr: &[u32], _: &[f64]) -> Result<()> {
        vr.first()
            .map_or(Ok(()), |&r| Err(SubsystemError::UnknownValueReference(r)))
    }
    fn get_real(&self, _: &[u32], out: &mut [f64]) -> Result<()> {
        let t = self.t;
        out[0] = self.c[0] + self.c[1] * t + self.c[2] * t * t;
        Ok(())
    }
    fn max_output_derivative_order(&self) -> u32 {
        u32::from(self.derivatives)
    }
    fn get_real_output_derivatives(&self, _: &[u32], order: u32, out: &mut [f64]) -> Result<()> {
        assert!(self.derivatives && order == 1);
        out[0] = self.c[1] + 2.0 * self.c[2] * self.t;
        Ok(())
    }
    fn setup(&mut self, t0: f64, _: Option<f64>) -> Result<()> {
        self.t = t0;
        Ok(())
    }
    fn initialize(&mut self) -> Result<()> {
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        self.t = t + h;
        Ok(())
    }
    fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        StateWriter::new(out, *b"POLY", 1).f64(self.t);
        Ok(())
    }
    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = StateReader::new(bytes, *b"POLY", 1)?;
        self.t = r.f64()?;
        r.finish()
    }
    fn reset(&mut self) -> Result<()> {
        Ok(())
    }
}

impl Subsystem for Follower {
    fn model_name(&self) -> &str {
        "follower"
    }
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn set_real(&mut self, _: &[u32], v: &[f64]) -> Result<()> {
        self.u = v[0];
        Ok(())
    }
    fn get_real(&self, _: &[u32], out: &mut [f64]) -> Result<()> {
        out[0] = self.used;
        Ok(())
    }
    fn can_interpolate_inputs(&self) -> bool {
        true
    }
    fn set_real_input_derivatives(&mut self, _: &[u32], order: u32, v: &[f64]) -> Result<()> {
        self.d[order as usize - 1] = v[0];
        Ok(())
    }
    fn setup(&mut self, _: f64, _: Option<f64>) -> Result<()> {
        Ok(())
    }
    fn initialize(&mut self) -> Result<()> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, h: f64) -> Result<()> {
        self.used = self.u + h * self.d[0] + 0.5 * h * h * self.d[1];
        self.d = [0.0; 2];
        Ok(())
    }
    fn save_state(&self, _: &mut Vec<u8>) -> Result<()> {
        Ok(())
    }
    fn restore_state(&mut self, _: &[u8]) -> Result<()> {
        Ok(())
    }
    fn reset(&mut self) -> Result<()> {
        Ok(())
    }
}

/// A Poly source (coefficients `c`, output derivatives if `derivatives`) feeding a Follower,
/// the follower component 0 (`follower_first`) or 1, initialised with extrapolation
/// `order`.
fn poly_into_follower(c: [f64; 3], derivatives: bool, follower_first: bool, order: u32) -> System {
    let (poly, follower): (Box<dyn Subsystem>, Box<dyn Subsystem>) = (
        Box::new(Poly::new(c, derivatives)),
        Box::new(Follower::new()),
    );
    let (comps, from, to) = if follower_first {
        (vec![follower, poly], 1, 0)
    } else {
        (vec![poly, follower], 0, 1)
    };
    let conns = vec![Connection {
        from: (from, 0),
        to: (to, 0),
    }];
    let mut sys = System::new(comps, conns).unwrap();
    sys.set_extrapolation(order).unwrap();
    sys.initialize(0.0, None).unwrap();
    sys
}

/// Run a Poly source into a Follower with `order`; the largest |used − y(t + h)| over the
/// steps from `skip` on.
fn follow(c: [f64; 3], derivatives: bool, order: u32, alg: Algorithm, skip: usize) -> f64 {
    let mut sys = poly_into_follower(c, derivatives, true, order);
    let (h, mut worst) = (0.01, 0.0f64);
    let mut out = [0.0];
    for k in 0..100 {
        let t = k as f64 * h;
        sys.step(t, h, alg).unwrap();
        sys.components[0].get_real(&[1], &mut out).unwrap();
        let t1 = t + h;
        let want = c[0] + c[1] * t1 + c[2] * t1 * t1;
        if k >= skip {
            worst = worst.max((out[0] - want).abs());
        }
    }
    worst
}

/// Reference: a ramp y = 2 + 3t is followed exactly (to round-off, 1e-12) by first-order
/// extrapolation — from the first step with the source's output derivative, from the
/// second with backward differences — in Jacobi and in Gauss–Seidel with the follower
/// first (its input comes from the previous point in both); without extrapolation it lags
/// by h·3 = 0.03. A parabola 1 + t + 5t² is followed exactly by second-order extrapolation
/// from the third step (backward differences), while first order leaves 5h² = 5e-4.
#[test]
fn extrapolating_master_follows_a_ramp_exactly() {
    let ramp = [2.0, 3.0, 0.0];
    for alg in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        assert!(follow(ramp, true, 1, alg, 0) < 1e-12, "{alg:?}");
        assert!(follow(ramp, false, 1, alg, 1) < 1e-12, "{alg:?}");
        assert!(
            (follow(ramp, true, 0, alg, 0) - 0.03).abs() < 1e-12,
            "{alg:?}"
        );
    }
    let parabola = [1.0, 1.0, 5.0];
    assert!(follow(parabola, false, 2, Algorithm::Jacobi, 2) < 1e-12);
    let first = follow(parabola, true, 1, Algorithm::Jacobi, 0);
    assert!((first - 5e-4).abs() < 1e-12, "{first}");
}

/// The iterative algorithm's first pass is the extrapolated one: a ramp fed back is
/// predicted exactly, so every step converges in one pass.
#[test]
fn iterative_predictor_converges_a_ramp_in_one_pass() {
    let mut sys = poly_into_follower([2.0, 3.0, 0.0], true, true, 1);
    for k in 0..50 {
        let r = sys
            .step(
                k as f64 * 0.01,
                0.01,
                Algorithm::Iterative {
                    tolerance: 1e-12,
                    max_iterations: 5,
                },
            )
            .unwrap();
        assert_eq!(r.iterations, 1, "step {k}: {r:?}");
    }
}

/// Gauss–Seidel and iterative steps keep only the fed-back values' derivative history
/// (`History::accept`); a Jacobi step after them must not use a stale one. Reference: the
/// ramp y = 2 + 3t into a follower stepped after its source (a forward connection in
/// Gauss–Seidel): the first Jacobi steps hold the input (lag h·3 = 0.03, no stale
/// derivative), then the ramp is followed exactly (1e-12) — from the second Jacobi step
/// with the source's derivative, from the third with backward differences.
#[test]
fn jacobi_after_gauss_seidel_restarts_the_derivative_history() {
    for (derivatives, exact_from) in [(true, 11), (false, 12)] {
        let mut sys = poly_into_follower([2.0, 3.0, 0.0], derivatives, false, 1);
        let h = 0.01;
        let mut out = [0.0];
        for k in 0..20 {
            let t = k as f64 * h;
            let alg = if k < 10 {
                Algorithm::GaussSeidel
            } else {
                Algorithm::Jacobi
            };
            sys.step(t, h, alg).unwrap();
            sys.components[1].get_real(&[1], &mut out).unwrap();
            let err = (out[0] - (2.0 + 3.0 * (t + h))).abs();
            if k < 10 || k >= exact_from {
                assert!(err < 1e-12, "step {k}: {err}");
            } else {
                assert!((err - 0.03).abs() < 1e-12, "step {k}: {err}");
            }
        }
    }
}

/// The fed-back connections are walked as runs of consecutive indices: every index once,
/// in order.
#[test]
fn runs_of_consecutive_indices_cover_each_once() {
    assert_eq!(super::runs_of(&[]), Vec::<std::ops::Range<usize>>::new());
    assert_eq!(super::runs_of(&[3]), vec![3..4]);
    assert_eq!(super::runs_of(&[0, 1, 2, 5, 6, 9]), vec![0..3, 5..7, 9..10]);
}
