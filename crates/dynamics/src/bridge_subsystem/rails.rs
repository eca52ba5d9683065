//! The rails under every wheelset: track irregularity (faded in over
//! `irregularity_fade_m`) plus the bridge displacement from the mode shapes at the
//! wheelset, with velocities as total derivatives along the moving wheelset
//! (∂/∂t + v ∂/∂s), and the track curvature and cant from a sampled table. Off the bridge
//! the rails are rigid (irregularity only).

use super::{BridgeSubsystem, N_IN, RAIL_SEMI_SPACING_M};

/// Uniformly sampled table with linear interpolation (clamped).
#[derive(Debug, Clone, Default)]
pub(super) struct Table {
    pub s0: f64,
    pub ds: f64,
    /// `width` values per sample.
    pub width: usize,
    pub v: Vec<f64>,
}

impl Table {
    #[inline]
    pub fn at(&self, s: f64, out: &mut [f64]) {
        let n = self.v.len() / self.width;
        let x = ((s - self.s0) / self.ds).clamp(0.0, (n - 1) as f64);
        let i = (x as usize).min(n.saturating_sub(2));
        let t = x - i as f64;
        let (a, b) = (
            &self.v[i * self.width..],
            &self.v[(i + 1).min(n - 1) * self.width..],
        );
        for (k, o) in out.iter_mut().enumerate() {
            *o = a[k] + t * (b[k] - a[k]);
        }
    }
}

impl BridgeSubsystem {
    /// Rail outputs of every wheelset from the current modal state and inputs.
    pub(super) fn compute_outputs(&mut self) {
        let Some(b) = self.built.as_ref() else { return };
        let n = self.q.len();
        let v = self.speed.m_s();
        let mut geo = [0.0; 2];
        self.track_cache
            .iter_mut()
            .for_each(|c| c.0 = if b.h == 0.0 { f64::NAN } else { c.0 });
        for j in 0..self.n_ws {
            if self.inputs[N_IN * j + 4] < 0.5 {
                continue;
            }
            let s = self.inputs[N_IN * j];
            let out = &mut self.outputs[8 * j..8 * j + 8];
            let cache = &mut self.track_cache[j];
            if !same_chainage(cache.0, s) {
                b.geometry.at(s, &mut geo);
                let mut irr = [0.0; 6];
                if let Some(irreg) = &b.irregularity {
                    let x = (s - self.fade_start_m) / self.fade_m.max(1e-9);
                    let w = smooth_ramp(x);
                    if w > 0.0 {
                        let dw = if self.fade_m > 0.0 {
                            smooth_ramp_slope(x) / self.fade_m
                        } else {
                            0.0
                        };
                        let (a, d) = irreg.at_and_slope(s);
                        let val = [
                            0.5 * (a.left_vertical + a.right_vertical),
                            0.5 * (a.left_lateral + a.right_lateral),
                            (a.left_vertical - a.right_vertical) / (2.0 * RAIL_SEMI_SPACING_M),
                        ];
                        let slope = [
                            0.5 * (d.left_vertical + d.right_vertical),
                            0.5 * (d.left_lateral + d.right_lateral),
                            (d.left_vertical - d.right_vertical) / (2.0 * RAIL_SEMI_SPACING_M),
                        ];
                        for k in 0..3 {
                            irr[k] = w * val[k];
                            irr[3 + k] = w * slope[k] + dw * val[k];
                        }
                    }
                }
                cache.0 = s;
                cache.1[..6].copy_from_slice(&irr);
                cache.1[6..].copy_from_slice(&geo);
            }
            let irr = &cache.1[..6];
            let geo = &cache.1[6..];
            out[0] = irr[0];
            out[1] = irr[1];
            out[2] = irr[2];
            out[3] = v * irr[3];
            out[4] = v * irr[4];
            out[5] = v * irr[5];
            out[6] = geo[0];
            out[7] = geo[1];
            if s > b.range.0 && s < b.range.1 && n > 0 {
                let row = &mut self.shapes[n * j..n * (j + 1)];
                let drow = &mut self.slopes[n * j..n * (j + 1)];
                if !same_chainage(self.shapes_at[j], s) {
                    b.modes.track_shapes_and_slopes(s, row, drow);
                    self.shapes_at[j] = s;
                }
                let (mut u, mut du) = ([0.0f64; 3], [0.0f64; 3]);
                for (((p, d), &q), &qd) in row.iter().zip(drow.iter()).zip(&self.q).zip(&self.qd) {
                    for c in 0..3 {
                        u[c] += p[c] * q;
                        du[c] += p[c] * qd + v * d[c] * q;
                    }
                }
                for c in 0..3 {
                    out[c] += u[c];
                    out[3 + c] += du[c];
                }
            }
        }
    }
}

/// C¹ ramp 0 → 1 on [0, 1] (3x² − 2x³).
fn smooth_ramp(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

fn smooth_ramp_slope(x: f64) -> f64 {
    if (0.0..=1.0).contains(&x) {
        6.0 * x * (1.0 - x)
    } else {
        0.0
    }
}

/// Whether the values cached at chainage `cached` (NaN: none) serve at `s`: equal up to
/// round-off, 1e-12 of the chainage and at least 1e-12 m (a master hands the bridge an
/// extrapolated chainage, s + h·v, in one pass and the train's own s(t + h) in the next;
/// they differ in the last bits). Between steps a wheelset moves by v·h, many orders more, so a run that hands the
/// same chainage to every pass (`simulate`) evaluates exactly as with an exact test.
#[inline]
pub(super) fn same_chainage(cached: f64, s: f64) -> bool {
    (cached - s).abs() <= 1e-12 * s.abs().max(1.0)
}
