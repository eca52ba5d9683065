//! The 22 design features of seed §3.2. Their names are a public schema used by every
//! later file (JSON, dataset.csv).

/// Feature names, in seed order (1)–(22).
pub const FEATURE_NAMES: [&str; 22] = [
    "speed_kmh",
    "span_m",
    "pier_height_m",
    "radius_m",
    "girder_vertical_f1_hz",
    "girder_vertical_f2_hz",
    "girder_vertical_f3_hz",
    "girder_lateral_f1_hz",
    "girder_lateral_f2_hz",
    "girder_lateral_f3_hz",
    "girder_torsional_f1_hz",
    "girder_torsional_f2_hz",
    "girder_torsional_f3_hz",
    "pier_longitudinal_f1_hz",
    "pier_longitudinal_f2_hz",
    "pier_longitudinal_f3_hz",
    "pier_lateral_f1_hz",
    "pier_lateral_f2_hz",
    "pier_lateral_f3_hz",
    "pier_torsional_f1_hz",
    "pier_torsional_f2_hz",
    "pier_torsional_f3_hz",
];

/// The 22 features of one bridge at one speed, in [`FEATURE_NAMES`] order.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DesignFeatures(pub [f64; 22]);

use crate::classify::{EnergySplit, ModeClass};
use crate::eigen::frequency_hz;
use crate::geometry::Centreline;
use crate::modal::Analysis;
use crate::model::ModelOptions;
use crate::{BridgeError, BridgeSpec, ModalSettings};
use curvebridge_track::Route;

/// Pier features of a one-span bridge, which has no pier: its abutments are treated as
/// rigid piers, written as this frequency (Hz) — above every modelled pier mode, never
/// 0 or NaN.
pub const RIGID_PIER_HZ: f64 = 100.0;

/// The six frequency families in feature order (5)–(22).
pub const FAMILIES: [ModeClass; 6] = [
    ModeClass::GirderVertical,
    ModeClass::GirderLateral,
    ModeClass::GirderTorsional,
    ModeClass::PierLongitudinal,
    ModeClass::PierLateral,
    ModeClass::PierTorsional,
];

impl DesignFeatures {
    /// Value of the feature called `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        FEATURE_NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| self.0[i])
    }

    /// The same features at another train speed (feature (1), `speed_kmh`; the others
    /// are the bridge's own).
    pub fn at_speed(mut self, speed_kmh: f64) -> Self {
        self.0[0] = speed_kmh;
        self
    }

    /// `(name, value)` pairs in schema order.
    pub fn named(&self) -> impl Iterator<Item = (&'static str, f64)> + '_ {
        FEATURE_NAMES.iter().copied().zip(self.0.iter().copied())
    }
}

/// The 22 features of a solved bridge at `speed_kmh`.
///
/// Frequencies (5)–(22) are the three lowest modes of each family: girder families by
/// the mode class ([`ModeClass`]), pier families by [`EnergySplit::pier_family`] (piers
/// hold ≥ 25 % of the strain energy). On a multi-span bridge these are typically the
/// first-order modes of the different spans or piers, which differ through the pier
/// flexibility. The kept basis (cut-off) is searched first; a family with fewer than three there is filled from the
/// modes above the cut-off (the EVD computes them all), classified by the same rule.
/// Pier height (3) is the tallest pier (0 for one span); radius (4) is the curve radius
/// at the midspan of the bridge, capped at [`crate::modal::RADIUS_CAP_M`] on a tangent.
/// A one-span bridge gets [`RIGID_PIER_HZ`] for the pier families.
pub fn features_of(
    a: &Analysis,
    spec: &BridgeSpec,
    speed_kmh: f64,
) -> Result<DesignFeatures, BridgeError> {
    if !(speed_kmh.is_finite() && speed_kmh >= 0.0) {
        return Err(BridgeError::Invalid(format!(
            "speed_kmh = {speed_kmh}: must be a non-negative number"
        )));
    }
    let has_piers = !a.model.piers.is_empty();
    let mut found: [Vec<f64>; 6] = Default::default();
    let push = |found: &mut [Vec<f64>; 6], split: &EnergySplit, f: f64| {
        let class = split.class();
        let girder = matches!(
            class,
            ModeClass::GirderVertical | ModeClass::GirderLateral | ModeClass::GirderTorsional
        );
        for family in [girder.then_some(class), split.pier_family()]
            .into_iter()
            .flatten()
        {
            if let Some(k) = FAMILIES.iter().position(|c| *c == family)
                && found[k].len() < 3
            {
                found[k].push(f);
            }
        }
    };
    for (j, split) in a.splits.iter().enumerate() {
        push(&mut found, split, frequency_hz(a.omega2[j]));
    }
    let full = |found: &[Vec<f64>; 6]| {
        found
            .iter()
            .enumerate()
            .all(|(k, v)| v.len() == 3 || (k >= 3 && !has_piers))
    };
    if !full(&found) {
        a.classify_from(a.n_selected, |j, split| {
            push(&mut found, &split, frequency_hz(a.omega2[j]));
            full(&found)
        });
    }
    let mut v = [0.0; 22];
    v[0] = speed_kmh;
    v[1] = spec.span_m;
    v[2] = spec.pier_heights_m.iter().copied().fold(0.0, f64::max);
    v[3] = a.radius_m;
    for (k, family) in found.iter().enumerate() {
        for i in 0..3 {
            v[4 + 3 * k + i] = if k >= 3 && !has_piers {
                RIGID_PIER_HZ
            } else {
                *family.get(i).ok_or_else(|| {
                    BridgeError::Invalid(format!(
                        "bridge {:?}: only {} {} modes in the whole model (need 3 for {})",
                        spec.id,
                        family.len(),
                        FAMILIES[k].name(),
                        FEATURE_NAMES[4 + 3 * k + i]
                    ))
                })?
            };
        }
    }
    Ok(DesignFeatures(v))
}

/// The 22 design features of seed §3.2 of `spec` on `route` at `speed_kmh`.
pub fn design_features(
    spec: &BridgeSpec,
    route: &Route,
    settings: &ModalSettings,
    speed_kmh: f64,
) -> Result<DesignFeatures, BridgeError> {
    features_of(&crate::analyse(spec, route, settings)?, spec, speed_kmh)
}

/// [`design_features`] with explicit modelling options, on any centreline.
pub fn design_features_with(
    spec: &BridgeSpec,
    line: &dyn Centreline,
    settings: &ModalSettings,
    options: &ModelOptions,
    speed_kmh: f64,
) -> Result<DesignFeatures, BridgeError> {
    let a = Analysis::new(spec, line, settings, options)?;
    features_of(&a, spec, speed_kmh)
}
