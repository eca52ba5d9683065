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
