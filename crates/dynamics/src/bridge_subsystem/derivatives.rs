//! Time derivatives at the co-simulation seam (FMI 2.0.5 §4.2.1: `canInterpolateInputs`,
//! `maxOutputDerivativeOrder` = 1).
//!
//! Inputs: the derivatives set before a step (orders 1 and 2 of `wheelset[j].s`, `.Fy`,
//! `.Fz`, `.Mx`) extrapolate those inputs to the end of the step, u(t + h) = u + h u′ +
//! h²/2 u″, which is the value the modal step and the rail outputs use (the loads of the
//! Newmark step are its end-of-step loads); over a step taken in several internal steps
//! (`crate::substep`), to the end of each. They hold for that communication step only. A master that
//! sends the train's chainage with its rate v and the loads with their rates so gives
//! the bridge `simulate`'s predicted loads at the right positions.
//!
//! Outputs: the rail displacements' derivatives are the rail rates the bridge already
//! outputs (total derivatives along the moving wheelset, exact); every other output's
//! is the backward difference over the last step, (yₖ − yₖ₋₁)/h (0 before the first step).

use super::BridgeSubsystem;
use super::variables::RealRole;
use curvebridge_cosim::{Result, SubsystemError, VarTable, VrBlock, all_finite, check_len};

/// Check an input-derivative order (1 or 2) and the values.
pub(crate) fn check_input_derivatives(order: u32, values: &[f64]) -> Result<()> {
    if !(1..=2).contains(&order) {
        return Err(SubsystemError::InvalidValue {
            name: "input derivative order".into(),
            reason: format!("{order} is not 1 or 2"),
        });
    }
    if !all_finite(values) {
        return Err(SubsystemError::InvalidValue {
            name: "input derivative".into(),
            reason: "a value is not finite".into(),
        });
    }
    Ok(())
}

/// `set_real_input_derivatives` of either subsystem: check the order and values, then
/// store them in `d1` or `d2` (laid out as the input vector) — one copy where `vr` is a
/// run of the input `block`, else at each reference's `input_index` (`None`: the
/// reference is no input, refused).
#[allow(clippy::too_many_arguments)]
pub(crate) fn store_input_derivatives<R: Copy>(
    d1: &mut [f64],
    d2: &mut [f64],
    block: &VrBlock,
    table: &VarTable<R>,
    input_index: impl Fn(R) -> Option<usize>,
    vr: &[u32],
    order: u32,
    values: &[f64],
) -> Result<()> {
    check_len("set_real_input_derivatives", vr.len(), values.len())?;
    check_input_derivatives(order, values)?;
    let d = if order == 1 { d1 } else { d2 };
    if let Some(o) = block.offset(vr) {
        d[o..o + vr.len()].copy_from_slice(values);
        return Ok(());
    }
    for (&r, &x) in vr.iter().zip(values) {
        match input_index(table.role(r)?) {
            Some(i) => d[i] = x,
            None => return Err(table.not_settable(r, "with a derivative (not an input)")),
        }
    }
    Ok(())
}

/// Check an output-derivative order (this model provides order 1).
pub(crate) fn check_output_order(order: u32) -> Result<()> {
    if order != 1 {
        return Err(SubsystemError::InvalidValue {
            name: "output derivative order".into(),
            reason: format!("{order}: maxOutputDerivativeOrder is 1"),
        });
    }
    Ok(())
}

/// Extrapolate `inputs` to the end of a step of `h` with `d1`, `d2`, then clear them.
pub(crate) fn extrapolate(inputs: &mut [f64], d1: &mut [f64], d2: &mut [f64], h: f64) {
    for ((u, a), b) in inputs.iter_mut().zip(d1.iter_mut()).zip(d2.iter_mut()) {
        *u += h * *a + 0.5 * h * h * *b;
        *a = 0.0;
        *b = 0.0;
    }
}

impl BridgeSubsystem {
    /// `set_real_input_derivatives`: inputs only (the wheelset chainages and loads).
    pub(super) fn set_input_derivatives(
        &mut self,
        vr: &[u32],
        order: u32,
        values: &[f64],
    ) -> Result<()> {
        // Set first: even a refused call may have stored some (`clear_input_derivatives`).
        self.has_input_derivatives = true;
        store_input_derivatives(
            &mut self.input_d1,
            &mut self.input_d2,
            &self.input_block,
            &self.table,
            |role| match role {
                RealRole::Input(j, k) => Some(super::N_IN * j + k),
                _ => None,
            },
            vr,
            order,
            values,
        )
    }

    /// Before a communication step of `h` in `n` sub-steps: extrapolate the inputs with
    /// their derivatives to its end (one step), or keep them as the base of each
    /// sub-step's extrapolation (`do_step`); and keep the outputs of this communication
    /// point for the backward differences.
    pub(super) fn begin_step(&mut self, h: f64, n: usize) {
        if self.has_input_derivatives && n > 1 {
            self.input_base.clear();
            self.input_base.extend_from_slice(&self.inputs);
        } else if self.has_input_derivatives {
            extrapolate(&mut self.inputs, &mut self.input_d1, &mut self.input_d2, h);
            self.has_input_derivatives = false;
        }
        self.prev_outputs.copy_from_slice(&self.outputs);
        let n = self.mon.len();
        self.prev_mon[..n].copy_from_slice(&self.mon);
        self.prev_mon[n..].copy_from_slice(&self.mon_peak);
        self.prev_h = h;
    }

    /// Forget input derivatives (a restored state has none). Without derivatives set
    /// since the last step they are zero already (`extrapolate` clears them as it uses
    /// them).
    pub(super) fn clear_input_derivatives(&mut self) {
        if self.has_input_derivatives {
            self.input_d1.fill(0.0);
            self.input_d2.fill(0.0);
            self.has_input_derivatives = false;
        }
    }

    /// `get_real_output_derivatives` of order 1.
    pub(super) fn output_derivatives(&self, vr: &[u32], order: u32, out: &mut [f64]) -> Result<()> {
        check_len("get_real_output_derivatives", vr.len(), out.len())?;
        check_output_order(order)?;
        let back = |now: f64, prev: f64| {
            if self.prev_h > 0.0 {
                (now - prev) / self.prev_h
            } else {
                0.0
            }
        };
        let rate = |i: usize| {
            let (j, k) = (i / 8, i % 8);
            if k < 3 {
                self.outputs[8 * j + 3 + k]
            } else {
                back(self.outputs[i], self.prev_outputs[i])
            }
        };
        if let Some(o) = self.output_block.offset(vr) {
            for (i, d) in (o..).zip(out.iter_mut()) {
                *d = rate(i);
            }
            return Ok(());
        }
        let n_mon = self.mon.len();
        for (&r, o) in vr.iter().zip(out.iter_mut()) {
            *o = match self.table.role(r)? {
                RealRole::Output(j, k) => rate(8 * j + k),
                RealRole::Monitor(s, false) => back(self.mon[s], self.prev_mon[s]),
                RealRole::Monitor(s, true) => back(self.mon_peak[s], self.prev_mon[n_mon + s]),
                _ => {
                    return Err(SubsystemError::InvalidValue {
                        name: self.table.name(r),
                        reason: "not an output: it has no output derivative".into(),
                    });
                }
            };
        }
        Ok(())
    }
}
