//! Friction elements of a three-piece bogie (wedges, centre plate): smoothed Coulomb
//! friction F = −μ_r N(t) s(v/v_ε), s(x) = x/√(1 + x²) (odd, monotone, |s| < 1, slope 1
//! at 0), with the load N(t) = N₀ + k·δ(t) ≥ 0 following the compression δ of the spring
//! that presses the wedge (variable-friction wedge: the wedge spring is part of the nest,
//! so the friction force grows with the carried load, empty to loaded; Iwnicki et al.
//! 2015 §3). Evaluated explicitly from the state at the start of a step, like the
//! nonlinear contact terms; stable while μ_r N / v_ε · h stays below twice the reduced
//! mass of the two bodies (checked at set-up by `Vehicle::new`).

use super::model::{Coord, FrictionUnit};

/// Σ w·x[g] over the terms of `c`, in their order, over one array of every coordinate.
#[inline]
fn eval(c: &Coord, x: &[f64]) -> f64 {
    c.iter().map(|&(g, w)| w * x[g]).sum()
}

/// Smoothed sign x/√(1 + x²).
#[inline]
pub fn smooth_sign(x: f64) -> f64 {
    x / (1.0 + x * x).sqrt()
}

/// Generalised friction forces of `units` at displacements `x` and velocities `xd`, each
/// over every coordinate (free, then prescribed): `out(global index, force)` for each.
#[inline]
pub(crate) fn add_forces(
    units: &[FrictionUnit],
    x: &[f64],
    xd: &[f64],
    mut out: impl FnMut(usize, f64),
) {
    for fu in units {
        let n = (fu.load0 + fu.load_rate * eval(&fu.load, x)).max(0.0);
        let vs = eval(&fu.slide, xd);
        let force = -fu.ratio * n * smooth_sign(vs / fu.v_eps);
        for &(g, w) in &fu.slide {
            out(g, w * force);
        }
    }
}

/// Scratch for [`add_at_state`]: the state's displacements and velocities gathered into
/// one array each (free, then prescribed), so that every term is one indexed load.
#[derive(Debug, Clone, Default)]
pub(crate) struct Gathered {
    x: Vec<f64>,
    xd: Vec<f64>,
}

/// [`add_forces`] at the state `st`, the free part added to `free` and the prescribed
/// part to `presc` (either may be left out).
pub(crate) fn add_at_state(
    units: &[FrictionUnit],
    nf: usize,
    st: &super::VehicleState,
    scratch: &mut Gathered,
    mut free: Option<&mut [f64]>,
    mut presc: Option<&mut [f64]>,
) {
    let Gathered { x, xd } = scratch;
    for (all, (a, b)) in [(&mut *x, (&st.u, &st.up)), (&mut *xd, (&st.v, &st.vp))] {
        all.clear();
        all.extend_from_slice(a);
        all.extend_from_slice(b);
    }
    add_forces(units, x, xd, |g, f| {
        if g < nf {
            if let Some(free) = free.as_deref_mut() {
                free[g] += f;
            }
        } else if let Some(p) = presc.as_deref_mut() {
            p[g - nf] += f;
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn smoothed_coulomb_is_odd_bounded_and_linear_at_rest_1e12() {
        // s(0) = 0, s'(0) = 1, s(−x) = −s(x), |s| < 1 → 1 (closed form x/√(1+x²)).
        assert_eq!(smooth_sign(0.0), 0.0);
        assert!((smooth_sign(1e-6) / 1e-6 - 1.0).abs() < 1e-11);
        for x in [0.1, 1.0, 10.0, 1e3] {
            assert!((smooth_sign(-x) + smooth_sign(x)).abs() < 1e-15);
            assert!(smooth_sign(x) < 1.0);
        }
        assert!(1.0 - smooth_sign(1e3) < 1e-6);
    }

    #[test]
    fn wedge_force_scales_with_nest_load_and_opposes_sliding() {
        // One unit between free coordinate 0 (bolster) and 1 (side frame): load N₀ +
        // k (u1 − u0); sliding far beyond v_ε gives the full Coulomb force μ_r N.
        let unit = FrictionUnit {
            slide: vec![(0, 1.0), (1, -1.0)],
            load: vec![(1, 1.0), (0, -1.0)],
            load0: 1e5,
            load_rate: 4e6,
            ratio: 0.1,
            v_eps: 1e-3,
        };
        let mut f = [0.0; 2];
        let u = [-0.01, 0.0]; // bolster 10 mm down: nest load 1e5 + 4e4 N
        add_forces(&[unit], &u, &[1.0, 0.0], |g, x| f[g] += x);
        let full = 0.1 * 1.4e5;
        assert!((f[0] + full).abs() < 1e-6 * full, "{f:?}");
        assert!((f[1] - full).abs() < 1e-6 * full, "{f:?}");
    }
}
