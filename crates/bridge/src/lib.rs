//! Beam finite-element model of simply supported railway bridges on curves, modal
//! analysis, and the 22 design features of seed §3.2.
//!
//! Pipeline: [`catalogue`] (standard girders and piers) → [`geometry`] (girder chords
//! under the curved track) → [`model`] (3D frame: [`element`], [`assembly`]; piers on
//! [`foundation`] pile groups, m method, soil from Δh) →
//! [`eigen`] (K φ = ω² M φ) → [`modal`] (selection, [`classify`], monitors,
//! [`shapes`] on the track) → [`features`]. The public items of this file are the
//! contract the coupled solver and the study code against.

pub mod assembly;
pub mod catalogue;
pub mod classify;
pub mod eigen;
pub mod element;
pub mod features;
pub mod foundation;
pub mod geometry;
pub mod modal;
pub mod model;
pub mod report;
pub mod shapes;

pub use classify::ModeClass;
pub use eigen::Parallelism;
pub use features::{
    DesignFeatures, FEATURE_NAMES, RIGID_PIER_HZ, design_features, design_features_with,
};
pub use modal::Analysis;
pub use model::{FoundationSprings, ModelOptions, PierBase};

use curvebridge_track::Route;

/// Errors of bridge input and analysis.
#[derive(Debug, thiserror::Error)]
pub enum BridgeError {
    #[error("{0}")]
    Invalid(String),
}

/// A bridge as designed: what the inventory holds for one row.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BridgeSpec {
    pub id: String,
    /// Chainage of the first abutment's bearing line (m).
    pub start_chainage_m: f64,
    pub n_spans: usize,
    /// Span length, one of 16, 20, 24, 32 m.
    pub span_m: f64,
    /// Heights of the `n_spans - 1` piers (m).
    pub pier_heights_m: Vec<f64>,
    /// Girder centre spacing B2 (m).
    pub girder_b2_m: f64,
    /// Pier transverse B2 for the pier-top limit (m).
    pub pier_b2_m: f64,
    /// Corrected height Δh of seed eq. (12) (m).
    pub delta_h_m: f64,
}

impl BridgeSpec {
    /// A bridge of `n_spans` equal catalogue spans on the track crate's test curve
    /// (`Route::single_curve`, whose bridge starts at `Route::single_curve_bridge_start_m`),
    /// with girder and pier B2 `b2_m` and the corrected height `delta_h_m`.
    pub fn on_test_curve(
        id: &str,
        n_spans: usize,
        span_m: f64,
        pier_heights_m: Vec<f64>,
        b2_m: f64,
        delta_h_m: f64,
    ) -> BridgeSpec {
        BridgeSpec {
            id: id.to_string(),
            start_chainage_m: curvebridge_track::Route::single_curve_bridge_start_m(),
            n_spans,
            span_m,
            pier_heights_m,
            girder_b2_m: b2_m,
            pier_b2_m: b2_m,
            delta_h_m,
        }
    }
}

/// Modal-analysis settings. Defaults: every mode below 30 Hz, at least 20 (30 Hz covers
/// the excitation of 40–80 km/h freight traffic — wheel and bogie passing, FRA
/// irregularity of 1–50 m wavelengths up to ≈ 22 Hz — and the 20 Hz low-pass of the
/// acceleration checks, docs/references.md §2.3, §7), damping ratio 2 % for every mode (the usual
/// VBI value for prestressed concrete, docs/references.md §5.2).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ModalSettings {
    /// Keep all modes below this frequency (Hz).
    pub cutoff_hz: f64,
    /// ... but at least this many.
    pub min_modes: usize,
    /// Modal damping ratio (–), the same for every mode.
    pub damping_ratio: f64,
}

impl ModalSettings {
    /// Check ranges: a positive cut-off, a damping ratio in [0, 1).
    pub fn validate(&self) -> Result<(), BridgeError> {
        if !(self.cutoff_hz.is_finite() && self.cutoff_hz > 0.0) {
            return Err(BridgeError::Invalid(format!(
                "modal settings: cutoff_hz = {} must be positive",
                self.cutoff_hz
            )));
        }
        if !(self.damping_ratio.is_finite() && (0.0..1.0).contains(&self.damping_ratio)) {
            return Err(BridgeError::Invalid(format!(
                "modal settings: damping_ratio = {} must be in [0, 1)",
                self.damping_ratio
            )));
        }
        Ok(())
    }
}

impl Default for ModalSettings {
    fn default() -> Self {
        ModalSettings {
            cutoff_hz: 30.0,
            min_modes: 20,
            damping_ratio: 0.02,
        }
    }
}

/// What a monitored response point measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum MonitorKind {
    MidspanLateral,
    MidspanVertical,
    PierTopLateral,
}

/// A monitored response point: per-mode coefficients of its displacement (m per unit
/// modal coordinate).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Monitor {
    pub name: String,
    pub kind: MonitorKind,
    /// Span index (midspan monitors) or pier index (pier monitors), from 0.
    pub index: usize,
    pub shape: Vec<f64>,
}

/// One mode.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Mode {
    /// Natural frequency (Hz).
    pub frequency_hz: f64,
    /// Modal damping ratio ζ (–).
    pub damping_ratio: f64,
    /// Girder/pier family and direction (see [`classify`]).
    #[serde(default)]
    pub class: ModeClass,
}

/// Mass-normalised modes (φᵀMφ = 1, modal coordinates in kg^½) with everything the
/// coupled solver needs: it integrates q̈ + 2ζωq̇ + ω²q = φᵀF.
#[derive(Debug, Clone)]
pub struct ModalBasis {
    pub modes: Vec<Mode>,
    pub monitors: Vec<Monitor>,
    /// Chainage range carried by the bridge (m).
    pub start_chainage_m: f64,
    pub end_chainage_m: f64,
    /// Spline tables of the track-level shapes.
    pub shapes: shapes::TrackShapes,
}

impl ModalBasis {
    /// Mode-shape values at rail-head level on the track centreline at chainage `s`, in
    /// the moving track frame: `[vertical (y, up), lateral (z, right), roll (about x)]`
    /// per mode, written into `out` (length = number of modes; m or rad per unit modal
    /// coordinate). Zero off the bridge. Cost: one division and 12 flops per mode.
    pub fn track_shapes(&self, s: f64, out: &mut [[f64; 3]]) {
        self.shapes.eval(s, out);
    }

    /// The analytic basis of a simply supported Euler–Bernoulli beam on a straight track
    /// (vertical modes only): φ_n(x) = √(2/(mL))·sin(nπx/L), f_n = n²π/(2L²)·√(EI/m),
    /// with one midspan-vertical monitor. For verification cases (Frýba, Yang & Yau).
    pub fn simply_supported_beam(
        start_chainage_m: f64,
        span_m: f64,
        ei_n_m2: f64,
        mass_kg_per_m: f64,
        n_modes: usize,
        damping_ratio: f64,
    ) -> ModalBasis {
        use std::f64::consts::PI;
        let amp = (2.0 / (mass_kg_per_m * span_m)).sqrt();
        let intervals = 400;
        let knots: Vec<Vec<[f64; 3]>> = (0..=intervals)
            .map(|k| {
                let x = span_m * k as f64 / intervals as f64;
                (1..=n_modes)
                    .map(|n| [amp * (n as f64 * PI * x / span_m).sin(), 0.0, 0.0])
                    .collect()
            })
            .collect();
        let modes = (1..=n_modes)
            .map(|n| Mode {
                frequency_hz: (n * n) as f64 * PI / (2.0 * span_m * span_m)
                    * (ei_n_m2 / mass_kg_per_m).sqrt(),
                damping_ratio,
                class: ModeClass::GirderVertical,
            })
            .collect();
        let shape = (1..=n_modes)
            .map(|n| amp * (n as f64 * PI / 2.0).sin())
            .collect();
        ModalBasis {
            modes,
            monitors: vec![Monitor {
                name: "span0_midspan_vertical".into(),
                kind: MonitorKind::MidspanVertical,
                index: 0,
                shape,
            }],
            start_chainage_m,
            end_chainage_m: start_chainage_m + span_m,
            shapes: shapes::TrackShapes::from_knots(start_chainage_m, span_m, n_modes, &[knots]),
        }
    }
}

/// Check `spec` against `route`, build its FE model and solve it (default
/// [`ModelOptions`]: sequential solver, standard mesh): the one solved bridge from which
/// both the modal basis ([`Analysis::basis`]) and the design features
/// ([`features::features_of`]) are taken.
pub fn analyse(
    spec: &BridgeSpec,
    route: &Route,
    settings: &ModalSettings,
) -> Result<Analysis, BridgeError> {
    model::validate(spec, route.length())?;
    Analysis::new(spec, route, settings, &ModelOptions::default())
}

/// Build the FE model of `spec` on `route` and solve its modes (default
/// [`ModelOptions`]: sequential solver, standard mesh).
pub fn modal_basis(
    spec: &BridgeSpec,
    route: &Route,
    settings: &ModalSettings,
) -> Result<ModalBasis, BridgeError> {
    Ok(analyse(spec, route, settings)?.basis)
}
