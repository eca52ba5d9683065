//! Time derivatives at the co-simulation seam (FMI 2.0.5 §4.2.1: `canInterpolateInputs`,
//! `maxOutputDerivativeOrder` = 1), as in the track–bridge subsystem.
//!
//! Inputs: the derivatives of the rail inputs set before a step extrapolate them to the
//! end of the step, r(t + h) = r + h r′ + h²/2 r″, the rails the vehicles are stepped to
//! (`Vehicle::step` takes end-of-step rails); over a step taken in several internal steps
//! (`crate::substep`), to the end of each. They hold for that communication step only.
//!
//! Outputs: the chainage's derivative is the speed (exact); the loads' and running
//! peaks' are backward differences over the last step (0 before the first step), so an
//! extrapolating master predicts the loads as `simulate` does, 2Fₖ − Fₖ₋₁.

use super::TrainSubsystem;
use super::variables::Role;
use crate::bridge_subsystem::derivatives::{
    check_output_order, extrapolate, store_input_derivatives,
};
use curvebridge_cosim::{Result, SubsystemError, check_len};

impl TrainSubsystem {
    /// `set_real_input_derivatives`: the rail inputs only.
    pub(super) fn set_input_derivatives(
        &mut self,
        vr: &[u32],
        order: u32,
        values: &[f64],
    ) -> Result<()> {
        // Set first: even a refused call may have stored some (`clear_input_derivatives`).
        self.has_input_derivatives = true;
        store_input_derivatives(
            &mut self.rail_d1,
            &mut self.rail_d2,
            &self.input_block,
            &self.table,
            |role| match role {
                Role::Input(j, k) => Some(8 * j + k),
                _ => None,
            },
            vr,
            order,
            values,
        )
    }

    /// Before a communication step of `h` in `n` sub-steps: extrapolate the rails with
    /// their derivatives to its end (one step), or keep them as the base of each
    /// sub-step's extrapolation (`do_step`); and keep the loads and peaks of this
    /// communication point for the backward differences.
    pub(super) fn begin_step(&mut self, h: f64, n: usize) {
        if self.has_input_derivatives && n > 1 {
            let mut base = std::mem::take(&mut self.rail_base);
            base.clear();
            base.extend_from_slice(self.rail_values());
            self.rail_base = base;
        } else if self.has_input_derivatives {
            let (mut d1, mut d2) = (
                std::mem::take(&mut self.rail_d1),
                std::mem::take(&mut self.rail_d2),
            );
            extrapolate(self.rail_values_mut(), &mut d1, &mut d2, h);
            (self.rail_d1, self.rail_d2) = (d1, d2);
            self.has_input_derivatives = false;
        }
        for (p, l) in self.prev_loads.iter_mut().zip(&self.loads) {
            *p = [l.fy, l.fz, l.mx];
        }
        self.prev_peaks = self.peak_values();
        self.prev_h = h;
    }

    /// Forget input derivatives (a restored state has none).
    pub(super) fn clear_input_derivatives(&mut self) {
        // Without derivatives set since the last step they are zero already (`begin_step`
        // zeroes them as it uses them).
        if self.has_input_derivatives {
            self.rail_d1.fill(0.0);
            self.rail_d2.fill(0.0);
            self.has_input_derivatives = false;
        }
    }

    /// Rate of output k of wheelset j (see [`TrainSubsystem::output`]).
    fn output_rate(&self, j: usize, k: usize) -> f64 {
        if k == 0 {
            return self.speed.m_s();
        }
        if k == 4 {
            // `reads_rails`: a flag, not extrapolated.
            return 0.0;
        }
        if self.prev_h > 0.0 {
            (self.output(j, k) - self.prev_loads[j][k - 1]) / self.prev_h
        } else {
            0.0
        }
    }

    /// `get_real_output_derivatives` of order 1.
    pub(super) fn output_derivatives(&self, vr: &[u32], order: u32, out: &mut [f64]) -> Result<()> {
        check_len("get_real_output_derivatives", vr.len(), out.len())?;
        check_output_order(order)?;
        if let Some(o) = self.output_block.offset(vr) {
            const N: usize = crate::bridge_subsystem::WHEELSET_INPUTS.len();
            if o.is_multiple_of(N) && out.len().is_multiple_of(N) && self.prev_h > 0.0 {
                // Whole wheelsets: the speed, the loads' backward differences, 0.
                let (v, h) = (self.speed.m_s(), self.prev_h);
                for ((d, l), p) in out
                    .chunks_exact_mut(N)
                    .zip(&self.loads[o / N..])
                    .zip(&self.prev_loads[o / N..])
                {
                    let dl = [(l.fy - p[0]) / h, (l.fz - p[1]) / h, (l.mx - p[2]) / h];
                    d.copy_from_slice(&[v, dl[0], dl[1], dl[2], 0.0]);
                }
                return Ok(());
            }
            for (i, d) in (o..).zip(out.iter_mut()) {
                *d = self.output_rate(i / N, i % N);
            }
            return Ok(());
        }
        let peaks = self.peak_values();
        for (&r, d) in vr.iter().zip(out.iter_mut()) {
            *d = match self.table.role(r)? {
                Role::Output(j, k) => self.output_rate(j, k),
                Role::Peak(i) if self.prev_h > 0.0 => (peaks[i] - self.prev_peaks[i]) / self.prev_h,
                Role::Peak(_) => 0.0,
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
