//! The modes of a run (FE modes of the chosen bridge, or fixed ones) and their
//! integration: q̈ₖ + 2ζₖωₖq̇ₖ + ωₖ²qₖ = Σⱼ φₖ(sⱼ)·Fⱼ by Newmark average acceleration, one
//! mode at a time, loaded through the mode shapes at every wheelset on the bridge; the
//! monitored responses and their running peaks (accelerations through a causal
//! 4th-order Butterworth at 20 Hz).

use super::rails::Table;
use super::rails::same_chainage;
use super::{BridgeSubsystem, Built, IRREGULARITY_BAND_M, TrackGeometry};
use crate::filter::Butterworth4;
use crate::modes::BridgeModes;
use curvebridge_bridge::MonitorKind;
use curvebridge_cosim::{Result, SubsystemError};
use curvebridge_track::{Irregularity, IrregularityParams};
use std::sync::Arc;

impl BridgeSubsystem {
    /// The modes of the run: the fixed ones, or the FE modes of the bridge `bridge_id`.
    fn modes_for_run(&self) -> Result<BridgeModes> {
        if let Some(m) = &self.fixed_modes {
            return Ok(m.clone());
        }
        let spec = self
            .specs
            .iter()
            .find(|s| s.id == self.bridge_id)
            .ok_or_else(|| SubsystemError::InvalidValue {
                name: "bridge_id".into(),
                reason: format!(
                    "no bridge '{}' among the {} given",
                    self.bridge_id,
                    self.specs.len()
                ),
            })?;
        let TrackGeometry::Route(route) = &self.geometry else {
            return Err(SubsystemError::Initialization(
                "FE bridge modes need a route".into(),
            ));
        };
        curvebridge_bridge::modal_basis(spec, route, &self.modal)
            .map(BridgeModes::Fe)
            .map_err(|e| SubsystemError::Initialization(format!("bridge '{}': {e}", spec.id)))
    }

    /// Everything a run needs before its first step: modes, Newmark constants (at the
    /// first step), track geometry and irregularity over the range the run covers.
    pub(super) fn build_model(&mut self, stop_time: Option<f64>) -> Result<()> {
        let modes = self.modes_for_run()?;
        let n = modes.modes().len();
        let omega: Vec<f64> = modes
            .modes()
            .iter()
            .map(|m| 2.0 * std::f64::consts::PI * m.frequency_hz)
            .collect();
        let zeta: Vec<f64> = if self.fixed_modes.is_some() {
            modes.modes().iter().map(|m| m.damping_ratio).collect()
        } else {
            vec![self.modal.damping_ratio; n]
        };
        let mon_map = self.monitor_map(&modes);
        let (lo, hi) = self.covered_range(stop_time);
        let geometry = self.geometry_table(lo, hi);
        let irregularity = self.irregularity_sample(lo, hi)?;
        let range = modes.range();
        self.q = vec![0.0; n];
        self.qd = vec![0.0; n];
        self.qdd = vec![0.0; n];
        self.shapes = vec![[0.0; 3]; n * self.n_ws];
        self.slopes = vec![[0.0; 3]; n * self.n_ws];
        self.shapes_at = vec![f64::NAN; self.n_ws];
        self.modal_force = vec![0.0; n];
        self.built = Some(Built {
            modes,
            omega,
            zeta,
            mon_map,
            geometry,
            irregularity,
            range,
            h: 0.0,
            inv_s: vec![0.0; n],
            filter: Butterworth4::new(20.0, 1000.0),
        });
        Ok(())
    }

    /// (monitor slot, monitor index) of every monitor of `modes` with an output slot.
    fn monitor_map(&self, modes: &BridgeModes) -> Vec<(usize, usize)> {
        let mut mon_map = Vec::new();
        for (mi, m) in modes.monitors().iter().enumerate() {
            let slot = match m.kind {
                MonitorKind::MidspanLateral if m.index < self.max_spans => Some(4 * m.index),
                MonitorKind::MidspanVertical if m.index < self.max_spans => Some(4 * m.index + 2),
                MonitorKind::PierTopLateral if m.index + 1 < self.max_spans => {
                    Some(4 * self.max_spans + 2 * m.index)
                }
                _ => None,
            };
            if let Some(s) = slot {
                mon_map.push((s, mi));
            }
        }
        mon_map
    }

    /// Chainage range the wheelsets will cover until `stop_time` (the route, or a wide
    /// default, when it is not known).
    fn covered_range(&self, stop_time: Option<f64>) -> (f64, f64) {
        let speed = self.speed.m_s();
        let s_in: Vec<f64> = (0..self.n_ws)
            .map(|j| self.inputs[super::N_IN * j])
            .filter(|s| *s > 0.1 * super::variables::OFF_TRACK_S)
            .collect();
        match (&self.geometry, stop_time) {
            (_, Some(stop)) if !s_in.is_empty() => {
                let lo = s_in.iter().cloned().fold(f64::INFINITY, f64::min);
                let hi = s_in.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
                (lo - 10.0, hi + speed * (stop - self.t).max(0.0) + 10.0)
            }
            (TrackGeometry::Route(r), _) => (0.0, r.length()),
            _ => (-1000.0, 5000.0),
        }
    }

    /// Curvature and cant every 0.25 m over `lo..hi`.
    fn geometry_table(&self, lo: f64, hi: f64) -> Table {
        let ds_geo = 0.25;
        let ng = (((hi - lo) / ds_geo).ceil() as usize + 2).min(4_000_000);
        let mut gv = Vec::with_capacity(2 * ng);
        for i in 0..ng {
            let s = lo + i as f64 * ds_geo;
            let (c, g) = match &self.geometry {
                TrackGeometry::Route(r) => {
                    let p = r.point(s);
                    (p.curvature, p.cant)
                }
                TrackGeometry::Uniform { curvature, cant } => (*curvature, *cant),
            };
            gv.extend_from_slice(&[c, g]);
        }
        Table {
            s0: lo,
            ds: ds_geo,
            width: 2,
            v: gv,
        }
    }

    /// The irregularity sample of the run (`None` for class 0), covering `lo..hi`.
    fn irregularity_sample(&self, lo: f64, hi: f64) -> Result<Option<Arc<Irregularity>>> {
        if self.irr_class > 0 {
            // Without a template: the default band over the whole route (what `simulate`
            // and the study generate), so an FMU run meets the same sample.
            let mut p = self.irr_template.clone().unwrap_or(IrregularityParams {
                band_min_m: IRREGULARITY_BAND_M.0,
                band_max_m: IRREGULARITY_BAND_M.1,
                length_m: match &self.geometry {
                    TrackGeometry::Route(r) => r.length(),
                    TrackGeometry::Uniform { .. } => IrregularityParams::default().length_m,
                },
                ..IrregularityParams::default()
            });
            p.class = self.irr_class as u8;
            p.seed = self.irr_seed;
            p.length_m = p.length_m.max(hi - lo.min(0.0)).max(1.0);
            // An FMU initialises again whenever a value is set in initialization mode: the
            // sample of the last build serves when its parameters are the same (it is
            // deterministic, so bit-identical to a new one).
            let previous = self
                .built
                .as_ref()
                .and_then(|b| b.irregularity.clone())
                .filter(|s| s.params().as_ref() == Some(&p));
            let sample = match (&self.irr_cache, previous) {
                (_, Some(s)) => Ok(s),
                (Some(cache), None) => cache.get(&p),
                (None, None) => Irregularity::generate(&p).map(Arc::new),
            };
            sample.map(Some).map_err(|e| SubsystemError::InvalidValue {
                name: "irregularity_class".into(),
                reason: e.to_string(),
            })
        } else {
            Ok(None)
        }
    }

    pub(super) fn update_monitors(&mut self, h: f64) {
        let Some(b) = self.built.as_ref() else { return };
        let mons = b.modes.monitors();
        for &(slot, mi) in &b.mon_map {
            let sh = &mons[mi].shape;
            let (mut d, mut a) = (0.0, 0.0);
            for k in 0..self.q.len().min(sh.len()) {
                d += sh[k] * self.q[k];
                a += sh[k] * self.qdd[k];
            }
            self.mon[slot] = d;
            self.mon[slot + 1] = a;
            self.mon_peak[slot] = self.mon_peak[slot].max(d.abs());
            if h > 0.0 {
                let fa = b.filter.step(&mut self.mon_filter[slot + 1], a);
                self.mon_peak[slot + 1] = self.mon_peak[slot + 1].max(fa.abs());
            }
        }
    }

    /// Advance the modal equations by `h` with the current inputs (end-of-step loads).
    pub(super) fn advance(&mut self, h: f64) {
        let Some(b) = self.built.as_mut() else { return };
        let n = self.q.len();
        if b.h != h {
            b.h = h;
            for k in 0..n {
                let (w, z) = (b.omega[k], b.zeta[k]);
                b.inv_s[k] = 1.0 / (1.0 + h * z * w + 0.25 * h * h * w * w);
            }
            b.filter = Butterworth4::new(20.0, 1.0 / h);
        }
        self.modal_force.fill(0.0);
        for j in 0..self.n_ws {
            let s = self.inputs[super::N_IN * j];
            if !(s > b.range.0 && s < b.range.1) {
                continue;
            }
            let f = [
                self.inputs[super::N_IN * j + 1],
                self.inputs[super::N_IN * j + 2],
                self.inputs[super::N_IN * j + 3],
            ];
            let row = &mut self.shapes[n * j..n * (j + 1)];
            let drow = &mut self.slopes[n * j..n * (j + 1)];
            if !same_chainage(self.shapes_at[j], s) {
                b.modes.track_shapes_and_slopes(s, row, drow);
                self.shapes_at[j] = s;
            }
            for (q, p) in self.modal_force.iter_mut().zip(row.iter()) {
                *q += p[0] * f[0] + p[1] * f[1] + p[2] * f[2];
            }
        }
        for k in 0..n {
            let (w, z) = (b.omega[k], b.zeta[k]);
            let vs = self.qd[k] + 0.5 * h * self.qdd[k];
            let us = self.q[k] + h * self.qd[k] + 0.25 * h * h * self.qdd[k];
            let a = (self.modal_force[k] - 2.0 * z * w * vs - w * w * us) * b.inv_s[k];
            self.qdd[k] = a;
            self.qd[k] = vs + 0.5 * h * a;
            self.q[k] = us + 0.25 * h * h * a;
        }
    }
}
