//! The time derivatives of the exchanged values for extrapolating masters (module doc of
//! [`super`]): at every accepted communication point, per connection, the first and
//! second derivative — from the source's `get_real_output_derivatives` where it provides
//! that order (the second, if not provided, as the backward difference of the first),
//! else from the values at the last communication points: order 1 the backward
//! difference dₖ = (uₖ − uₖ₋₁)/h, order 2 the derivatives at the newest point of the
//! parabola through the last three, u″ = (dₖ − dₖ₋₁)/h and u′ = dₖ + h/2·u″ (polynomial
//! extrapolation of the coupling values; docs/references.md §F4). A linear
//! input is then followed exactly by order 1, a quadratic by order 2 (from the third
//! point on).

use super::{Batch, Connection};
use crate::{Result, Subsystem};

/// The inputs of one component that [`History::send`] extrapolates: value references,
/// connection slots, which of them (`mask`; whether `any` or `every` one is), and the first
/// slot when the slots are consecutive (`run`).
pub(super) struct Targets<'a> {
    pub vrs: &'a [u32],
    pub slots: &'a [usize],
    pub mask: &'a [bool],
    pub any: bool,
    pub every: bool,
    pub run: Option<usize>,
}

impl Targets<'_> {
    /// `used[s] = values[s]` for the masked slots: nothing, one block copy when every slot
    /// is masked and the slots are consecutive, else slot by slot.
    pub fn record_used(&self, values: &[f64], used: &mut [f64]) {
        if !self.any {
            return;
        }
        if self.every
            && let Some(f) = self.run
        {
            let n = self.slots.len();
            used[f..f + n].copy_from_slice(&values[f..f + n]);
            return;
        }
        for (&s, &m) in self.slots.iter().zip(self.mask) {
            if m {
                used[s] = values[s];
            }
        }
    }
}

/// Highest extrapolation order.
pub const MAX_ORDER: u32 = 2;

/// Derivative history of every connection.
pub(super) struct History {
    /// Extrapolation order in use (0 = none).
    pub order: u32,
    /// Per component: the highest output-derivative order it provides.
    provides: Vec<u32>,
    /// Per connection: value at the last point (kept only for sources without output
    /// derivatives), first and second derivative there, and the last backward difference.
    last: Vec<f64>,
    back: Vec<f64>,
    d1: Vec<f64>,
    d2: Vec<f64>,
    /// Per component: communication points accepted in its outputs' history (since
    /// initialisation, or since it was skipped, see [`History::accept`]).
    points: Vec<usize>,
    /// Scratch for source derivatives.
    buf: Vec<f64>,
}

impl History {
    pub fn new(components: &[Box<dyn Subsystem>], connections: &[Connection]) -> History {
        let m = connections.len();
        History {
            order: 0,
            provides: components
                .iter()
                .map(|c| c.max_output_derivative_order())
                .collect(),
            last: vec![0.0; m],
            back: vec![0.0; m],
            d1: vec![0.0; m],
            d2: vec![0.0; m],
            points: vec![0; components.len()],
            buf: Vec::new(),
        }
    }

    /// Forget every point (at initialisation).
    pub fn reset(&mut self) {
        self.points.fill(0);
        self.d1.fill(0.0);
        self.d2.fill(0.0);
    }

    /// A communication point is reached (after a step of `h`; `None` at initialisation):
    /// update every connection's derivatives from its sources and `values`. With
    /// `backward_only` (Gauss–Seidel and iterative steps extrapolate only the values fed
    /// back), a component none of whose outputs is fed back is skipped: its connections'
    /// derivatives become zero until a full point restarts their history.
    pub fn accept(
        &mut self,
        components: &[Box<dyn Subsystem>],
        reads: &[Batch],
        values: &[f64],
        h: Option<f64>,
        backward_only: bool,
    ) -> Result<()> {
        if self.order == 0 {
            return Ok(());
        }
        for (i, b) in reads.iter().enumerate() {
            if b.vrs.is_empty() {
                continue;
            }
            if backward_only && !b.fed_back.contains(&true) {
                if self.points[i] > 0 {
                    for &s in &b.slots {
                        (self.d1[s], self.d2[s]) = (0.0, 0.0);
                    }
                    self.points[i] = 0;
                }
                continue;
            }
            let points = self.points[i];
            self.points[i] += 1;
            let own = self.provides[i];
            let mut buf = std::mem::take(&mut self.buf);
            buf.resize(b.vrs.len(), 0.0);
            let source_d1 = own >= 1;
            if source_d1 {
                components[i].get_real_output_derivatives(&b.vrs, 1, &mut buf)?;
            }
            for (k, &s) in b.slots.iter().enumerate() {
                let step = h.filter(|_| points > 0);
                if source_d1 {
                    // Exact first derivative; the second by its backward difference (only
                    // quadratic extrapolation uses it: linear leaves it zero).
                    if self.order >= 2 {
                        self.d2[s] = step.map_or(0.0, |h| (buf[k] - self.d1[s]) / h);
                    }
                    self.d1[s] = buf[k];
                } else {
                    // Backward differences; with order 2, the slope at the newest point of
                    // the parabola through the last three, d + h/2·u″.
                    let d = step.map_or(0.0, |h| (values[s] - self.last[s]) / h);
                    self.d2[s] = match h {
                        Some(h) if points > 1 => (d - self.back[s]) / h,
                        _ => 0.0,
                    };
                    self.back[s] = d;
                    self.d1[s] = d + if self.order >= 2 {
                        0.5 * h.unwrap_or(0.0) * self.d2[s]
                    } else {
                        0.0
                    };
                }
            }
            if own >= 2 && self.order >= 2 {
                components[i].get_real_output_derivatives(&b.vrs, 2, &mut buf)?;
                for (&s, &d) in b.slots.iter().zip(&buf) {
                    self.d2[s] = d;
                }
            }
            self.buf = buf;
            // The values of this point, for the next backward difference (not needed
            // where the source gives the first derivative).
            if !source_d1 {
                for &s in &b.slots {
                    self.last[s] = values[s];
                }
            }
        }
        Ok(())
    }

    /// Send `component` (the destination of the write batch `to`) the
    /// derivatives of the inputs with `mask[k]` (zero for the others), if it interpolates
    /// and an order is set; record in `used` the value each masked input takes at the end
    /// of the step of `h` (the plain value when not extrapolated; the others are not
    /// recorded: only fed-back values are compared). Whether derivatives were sent.
    pub fn send(
        &mut self,
        component: &mut dyn Subsystem,
        to: Targets,
        buf: &mut [f64],
        values: &[f64],
        used: &mut [f64],
        h: f64,
    ) -> Result<bool> {
        to.record_used(values, used);
        let Targets {
            vrs,
            slots,
            mask,
            any,
            every,
            run,
        } = to;
        // No derivative to send (a component all of whose inputs come from components
        // stepped before it, in Gauss–Seidel): not set means zero (FMI 2.0.5 §4.2.1).
        if self.order == 0 || vrs.is_empty() || !any || !component.can_interpolate_inputs() {
            return Ok(false);
        }
        // Every input extrapolated, from consecutive slots: the derivatives as they lie.
        let whole = run.filter(|_| every);
        let (w1, w2) = match self.order {
            1 => (h, 0.0),
            _ => (h, 0.5 * h * h),
        };
        if let Some(f) = whole {
            let n = vrs.len();
            let (d1, d2) = (&self.d1[f..f + n], &self.d2[f..f + n]);
            component.set_real_input_derivatives(vrs, 1, d1)?;
            if self.order >= 2 {
                component.set_real_input_derivatives(vrs, 2, d2)?;
            }
            for ((u, a), b) in used[f..f + n].iter_mut().zip(d1).zip(d2) {
                *u += w1 * a + w2 * b;
            }
            return Ok(true);
        }
        for order in 1..=self.order {
            let d = if order == 1 { &self.d1 } else { &self.d2 };
            for ((o, &s), &m) in buf.iter_mut().zip(slots).zip(mask) {
                *o = if m { d[s] } else { 0.0 };
            }
            component.set_real_input_derivatives(vrs, order, buf)?;
        }
        for (&s, &m) in slots.iter().zip(mask) {
            if m {
                used[s] += w1 * self.d1[s] + w2 * self.d2[s];
            }
        }
        Ok(true)
    }
}
