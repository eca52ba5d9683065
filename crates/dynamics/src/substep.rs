//! Sub-stepping a communication step at a subsystem's internal step (FMI 2.0.5 §4.2.1:
//! a co-simulation slave carries its own solver; `canInterpolateInputs`).
//!
//! Both subsystems integrate at an internal step `h_int` (the `internal_step_s`
//! parameter, default 1 ms, `simulate`'s `dt`). A communication step `h`:
//!
//! * `h ≤ h_int` (within 1e-9 relative): one step of `h`, exactly what the subsystem did
//!   before it had an internal step (the in-process `simulate` path sets `h_int` to its
//!   `dt` and always takes this branch);
//! * `h = k·h_int` (within 1e-9 relative, k ≥ 2): k steps of exactly `h_int`, starting at
//!   `t + i·h_int`, so the result equals k communication steps of `h_int` bit for bit when
//!   the inputs are held (tested);
//! * any other `h`: `k = ⌈h / h_int⌉` equal steps of `h / k` (< `h_int`). Every sub-step is
//!   at most the internal step, so the error bound of the internal step holds, and the
//!   sub-step length stays the same from one communication step to the next: the models'
//!   step-dependent operators (the train's Newmark blocks, the bridge's Newmark factors
//!   and its 20 Hz acceleration filter) are rebuilt once, not twice per communication
//!   step as a shortened last sub-step would need (docs/cosim.md, "Any communication
//!   step", has the measurement).
//!
//! Inputs over the sub-steps: with input derivatives set by the master, each sub-step
//! ending at `t + τ` takes u(τ) = u + τ u′ + τ²/2 u″ (the last one τ = `h` exactly, so a
//! single step is the extrapolation the subsystems did before); without, they are held.

/// How a communication step of `h` is taken at the internal step `h_int`: the number of
/// sub-steps and their length.
pub fn plan(h: f64, h_int: f64) -> (usize, f64) {
    let r = h / h_int;
    if r <= 1.0 + 1e-9 {
        return (1, h);
    }
    let k = r.round();
    if (r - k).abs() <= 1e-9 * r {
        return (k as usize, h_int);
    }
    let k = r.ceil();
    (k as usize, h / k)
}

/// The elapsed time at the end of sub-step `i` (0-based) of `n` of length `hs` in a
/// communication step of `h`: `(i + 1)·hs`, and `h` itself for the last.
#[inline]
pub fn elapsed(i: usize, n: usize, hs: f64, h: f64) -> f64 {
    if i + 1 == n { h } else { (i + 1) as f64 * hs }
}

/// `out = base + τ·d1 + τ²/2·d2`, element-wise (the association of the single-step
/// extrapolation `u += h u′ + h²/2 u″`, so τ = h gives its bits).
pub fn extrapolate_to(out: &mut [f64], base: &[f64], d1: &[f64], d2: &[f64], tau: f64) {
    for (((u, &b), &a), &c) in out.iter_mut().zip(base).zip(d1).zip(d2) {
        *u = b + (tau * a + 0.5 * tau * tau * c);
    }
}

/// Check an `internal_step_s` value: positive and finite, at most 10 ms (`simulate`'s
/// largest `dt`).
pub fn check_internal_step(x: f64) -> Result<f64, String> {
    if x.is_finite() && x > 0.0 && x <= 0.01 {
        Ok(x)
    } else {
        Err(format!("{x} s is not in (0, 0.01] s"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plans_single_multiple_and_even_steps() {
        assert_eq!(plan(1e-3, 1e-3), (1, 1e-3));
        assert_eq!(plan(5e-4, 1e-3), (1, 5e-4));
        // Round-off above the internal step is one step.
        assert_eq!(plan(1e-3 * (1.0 + 1e-12), 1e-3).0, 1);
        assert_eq!(plan(2e-3, 1e-3), (2, 1e-3));
        // 0.005 / 0.001 is not exactly 5 in floating point: still 5 steps of 1 ms.
        assert_eq!(plan(0.005, 0.001), (5, 0.001));
        assert_eq!(plan(0.02, 0.001), (20, 0.001));
        let (n, hs) = plan(2.5e-3, 1e-3);
        assert_eq!(n, 3);
        assert!((hs - 2.5e-3 / 3.0).abs() < 1e-18 && hs < 1e-3);
    }

    #[test]
    fn last_sub_step_ends_at_the_communication_point() {
        let (n, hs) = plan(0.007, 0.001);
        assert_eq!(elapsed(n - 1, n, hs, 0.007), 0.007);
        assert_eq!(elapsed(0, n, hs, 0.007), hs);
    }

    #[test]
    fn extrapolation_is_the_closed_form_quadratic() {
        let (b, a, c) = ([1.0, -2.0], [0.5, 3.0], [4.0, -1.0]);
        let mut out = [0.0; 2];
        extrapolate_to(&mut out, &b, &a, &c, 0.25);
        for k in 0..2 {
            let want = b[k] + 0.25 * a[k] + 0.5 * 0.0625 * c[k];
            assert!((out[k] - want).abs() < 1e-15);
        }
    }

    #[test]
    fn internal_step_is_checked() {
        assert!(check_internal_step(1e-3).is_ok());
        for bad in [0.0, -1e-3, f64::NAN, f64::INFINITY, 0.02] {
            assert!(check_internal_step(bad).is_err(), "{bad}");
        }
    }
}
