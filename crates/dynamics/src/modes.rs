//! The modal interface of the bridge subsystem: mass-normalised modes with their shapes
//! at rail-head level along the track centreline (moving track frame, components
//! [vertical y, lateral z, roll about x]) and monitored response points.
//!
//! Two sources behind one type: the beam FE modes of `curvebridge_bridge::modal_basis`
//! ([`BridgeModes::Fe`]), and closed-form simply supported beam modes
//! ([`AnalyticBeam`], φₙ(x) = √(2/(mL)) sin(nπx/L), ωₙ = (nπ/L)²√(EI/m); torsion
//! ωₙ = (nπ/L)√(GJ/I_p)), used by the Frýba and Yang–Yau verification cases so they do
//! not depend on the FE code.

use curvebridge_bridge::{ModalBasis, Mode, ModeClass, Monitor, MonitorKind};
use std::f64::consts::PI;

/// Closed-form simply supported spans (identical, end to end, rigid supports).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AnalyticBeam {
    /// Chainage of the first support (m).
    pub start_chainage_m: f64,
    pub n_spans: usize,
    pub span_m: f64,
    /// Mass per length (kg/m).
    pub mass_per_m: f64,
    /// Vertical and lateral bending stiffness (N·m²).
    pub ei_vertical: f64,
    pub ei_lateral: f64,
    /// Torsional stiffness (N·m²) and polar mass moment per length (kg·m).
    pub gj: f64,
    pub polar_mass_per_m: f64,
    /// Modes per span in each direction.
    pub n_vertical: usize,
    pub n_lateral: usize,
    pub n_torsional: usize,
    /// Modal damping ratio (–).
    pub damping_ratio: f64,
}

impl AnalyticBeam {
    /// The span carrying chainage `s` and the distance into it (m); `None` off the beam
    /// (its ends included).
    fn locate(&self, s: f64) -> Option<(usize, f64)> {
        let x = s - self.start_chainage_m;
        if x <= 0.0 || x >= self.n_spans as f64 * self.span_m {
            return None;
        }
        let sp = ((x / self.span_m) as usize).min(self.n_spans - 1);
        Some((sp, x - sp as f64 * self.span_m))
    }

    /// A single span with vertical modes only (moving-load checks).
    pub fn vertical_only(span_m: f64, mass_per_m: f64, ei: f64, n_modes: usize) -> Self {
        AnalyticBeam {
            start_chainage_m: 0.0,
            n_spans: 1,
            span_m,
            mass_per_m,
            ei_vertical: ei,
            ei_lateral: ei,
            gj: 1.0,
            polar_mass_per_m: 1.0,
            n_vertical: n_modes,
            n_lateral: 0,
            n_torsional: 0,
            damping_ratio: 0.0,
        }
    }

    /// A prestressed concrete double-T girder (docs/references.md §5.2 ranges for 32 m, scaled
    /// by (L/32)³): m = 12 t/m, EI_v = 7.5e10 N·m² (f₁ ≈ 3.9 Hz at 32 m), EI_lat = 2e11
    /// N·m² (f₁ ≈ 6.3 Hz), GJ = 1.5e10 N·m².
    pub fn typical(span_m: f64, n_spans: usize, start_chainage_m: f64) -> Self {
        AnalyticBeam {
            start_chainage_m,
            n_spans,
            span_m,
            mass_per_m: 12_000.0,
            ei_vertical: 7.5e10 * (span_m / 32.0).powi(3),
            ei_lateral: 2.0e11 * (span_m / 32.0).powi(3),
            gj: 1.5e10,
            polar_mass_per_m: 12_000.0 * 1.2,
            n_vertical: 6,
            n_lateral: 6,
            n_torsional: 3,
            damping_ratio: 0.02,
        }
    }

    /// Angular frequency of mode n (1-based) in direction d (0 vertical, 1 lateral, 2 roll).
    pub fn omega(&self, dir: usize, n: usize) -> f64 {
        let k = n as f64 * PI / self.span_m;
        match dir {
            0 => k * k * (self.ei_vertical / self.mass_per_m).sqrt(),
            1 => k * k * (self.ei_lateral / self.mass_per_m).sqrt(),
            _ => k * (self.gj / self.polar_mass_per_m).sqrt(),
        }
    }

    /// The modes in a fixed order: span, direction, n.
    fn mode_list(&self) -> Vec<(usize, usize, usize)> {
        let mut out = Vec::new();
        for sp in 0..self.n_spans {
            for (dir, count) in [
                (0, self.n_vertical),
                (1, self.n_lateral),
                (2, self.n_torsional),
            ] {
                for n in 1..=count {
                    out.push((sp, dir, n));
                }
            }
        }
        out
    }

    fn amplitude(&self, dir: usize) -> f64 {
        let rho = if dir == 2 {
            self.polar_mass_per_m
        } else {
            self.mass_per_m
        };
        (2.0 / (rho * self.span_m)).sqrt()
    }
}

/// Where the modes come from.
#[derive(Debug, Clone)]
pub enum BridgeModes {
    /// Beam FE modes of the bridge crate.
    Fe(ModalBasis),
    /// Closed-form simply supported spans.
    Analytic {
        beam: AnalyticBeam,
        modes: Vec<Mode>,
        monitors: Vec<Monitor>,
        list: Vec<(usize, usize, usize)>,
    },
}

impl BridgeModes {
    /// Wrap closed-form modes.
    pub fn analytic(beam: AnalyticBeam) -> BridgeModes {
        let list = beam.mode_list();
        let modes = list
            .iter()
            .map(|&(_, d, n)| Mode {
                frequency_hz: beam.omega(d, n) / (2.0 * PI),
                damping_ratio: beam.damping_ratio,
                class: [
                    ModeClass::GirderVertical,
                    ModeClass::GirderLateral,
                    ModeClass::GirderTorsional,
                ][d],
            })
            .collect();
        let mut monitors = Vec::new();
        for sp in 0..beam.n_spans {
            for (kind, dir, label) in [
                (MonitorKind::MidspanLateral, 1, "midspan_lateral"),
                (MonitorKind::MidspanVertical, 0, "midspan_vertical"),
            ] {
                let shape = list
                    .iter()
                    .map(|&(s, d, n)| {
                        if s == sp && d == dir {
                            beam.amplitude(d) * (n as f64 * PI * 0.5).sin()
                        } else {
                            0.0
                        }
                    })
                    .collect();
                monitors.push(Monitor {
                    name: format!("span[{sp}].{label}"),
                    kind,
                    index: sp,
                    shape,
                });
            }
        }
        BridgeModes::Analytic {
            beam,
            modes,
            monitors,
            list,
        }
    }

    /// The modes (frequency, damping).
    pub fn modes(&self) -> &[Mode] {
        match self {
            BridgeModes::Fe(b) => &b.modes,
            BridgeModes::Analytic { modes, .. } => modes,
        }
    }

    /// Monitored response points.
    pub fn monitors(&self) -> &[Monitor] {
        match self {
            BridgeModes::Fe(b) => &b.monitors,
            BridgeModes::Analytic { monitors, .. } => monitors,
        }
    }

    /// Chainage range carried by the bridge (m).
    pub fn range(&self) -> (f64, f64) {
        match self {
            BridgeModes::Fe(b) => (b.start_chainage_m, b.end_chainage_m),
            BridgeModes::Analytic { beam, .. } => (
                beam.start_chainage_m,
                beam.start_chainage_m + beam.n_spans as f64 * beam.span_m,
            ),
        }
    }

    /// Mode shapes at chainage `s`: `[vertical, lateral, roll]` per mode; zero off the bridge.
    pub fn track_shapes(&self, s: f64, out: &mut [[f64; 3]]) {
        match self {
            BridgeModes::Fe(b) => b.track_shapes(s, out),
            BridgeModes::Analytic { beam, list, .. } => {
                out.fill([0.0; 3]);
                let Some((sp, xl)) = beam.locate(s) else {
                    return;
                };
                for (o, &(s2, d, n)) in out.iter_mut().zip(list) {
                    if s2 == sp {
                        o[d] = beam.amplitude(d) * (n as f64 * PI * xl / beam.span_m).sin();
                    }
                }
            }
        }
    }
}

impl BridgeModes {
    /// Mode shapes and their slopes d/ds at chainage `s` (per mode, [vertical, lateral,
    /// roll] and per metre); zero off the bridge. The slope is taken inside the span that
    /// carries `s` (one-sided at a span joint).
    pub fn track_shapes_and_slopes(&self, s: f64, out: &mut [[f64; 3]], slope: &mut [[f64; 3]]) {
        match self {
            BridgeModes::Fe(b) => b.shapes.eval_with_slopes(s, out, slope),
            BridgeModes::Analytic { beam, list, .. } => {
                out.fill([0.0; 3]);
                slope.fill([0.0; 3]);
                let Some((sp, xl)) = beam.locate(s) else {
                    return;
                };
                for ((o, d), &(s2, dir, n)) in out.iter_mut().zip(slope.iter_mut()).zip(list) {
                    if s2 == sp {
                        let k = n as f64 * PI / beam.span_m;
                        let (sn, cs) = (k * xl).sin_cos();
                        o[dir] = beam.amplitude(dir) * sn;
                        d[dir] = beam.amplitude(dir) * k * cs;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn analytic_modes_are_mass_normalised_and_match_closed_form_frequency() {
        // ∫ m φ² dx = 1 (trapezoid, 1e-6) and f₁ = (π/(2L²))√(EI/m) (docs/references.md §5.1).
        let b = AnalyticBeam::typical(32.0, 2, 100.0);
        let m = BridgeModes::analytic(b.clone());
        let n = m.modes().len();
        let mut acc = vec![0.0; n];
        let mut out = vec![[0.0; 3]; n];
        let steps = 20_000;
        let dx = 32.0 / steps as f64;
        for i in 0..=steps {
            m.track_shapes(100.0 + 32.0 + i as f64 * dx, &mut out);
            let w = if i == 0 || i == steps { 0.5 } else { 1.0 };
            for (a, o) in acc.iter_mut().zip(&out) {
                *a += w
                    * dx
                    * (b.mass_per_m * (o[0] * o[0] + o[1] * o[1])
                        + b.polar_mass_per_m * o[2] * o[2]);
            }
        }
        // Second span's modes integrate to 1, first span's to 0 over the second span.
        let per_span = n / 2;
        for (k, a) in acc.iter().enumerate() {
            let e = if k >= per_span { 1.0 } else { 0.0 };
            assert!((a - e).abs() < 1e-6, "mode {k}: {a}");
        }
        let f1 = PI / (2.0 * 32.0 * 32.0) * (b.ei_vertical / b.mass_per_m).sqrt();
        // Slopes equal central differences of the shapes (1e-6 relative).
        let (mut a, mut d, mut p, mut q) = (
            vec![[0.0; 3]; n],
            vec![[0.0; 3]; n],
            vec![[0.0; 3]; n],
            vec![[0.0; 3]; n],
        );
        m.track_shapes_and_slopes(141.3, &mut a, &mut d);
        m.track_shapes(141.3 + 1e-5, &mut p);
        m.track_shapes(141.3 - 1e-5, &mut q);
        for k in 0..n {
            for c in 0..3 {
                let fd = (p[k][c] - q[k][c]) / 2e-5;
                assert!(
                    (fd - d[k][c]).abs() <= 1e-6 * d[k][c].abs().max(1e-6),
                    "{k} {c}"
                );
            }
        }
        assert!((m.modes()[0].frequency_hz - f1).abs() < 1e-12);
    }
}
