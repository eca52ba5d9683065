//! Route alignment (skeleton).

use crate::TrackError;

/// Geometry of the track centreline at one chainage.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct TrackPoint {
    /// Chainage (m).
    pub s: f64,
    /// Plan position, global X (m).
    pub x: f64,
    /// Plan position, global Z (m).
    pub z: f64,
    /// Heading α: angle between the tangent and the global X axis (rad).
    pub heading: f64,
    /// Signed curvature ρ (1/m), left positive.
    pub curvature: f64,
    /// Cant angle γ (rad), positive when the right rail is higher.
    pub cant: f64,
}

/// A chain of alignment elements with a cant profile.
#[derive(Debug, Clone)]
pub struct Route {}

impl Route {
    /// The embedded seed S-curve (`examples/s-curve/route.toml`).
    pub fn embedded_default() -> Route {
        Route {}
    }
    /// Parse a route TOML; `origin` (file name) is used in error messages.
    pub fn from_toml_str(_text: &str, _origin: &str) -> Result<Route, TrackError> {
        Ok(Route {})
    }
    /// A simple test route: tangent run-in, clothoid, one circular arc of `radius_m` (left
    /// hand) long enough to carry a bridge of `arc_length_m`, clothoid, tangent run-out,
    /// with the default cant rule. Used for `--radius` cases without an inventory.
    pub fn single_curve(_radius_m: f64, _arc_length_m: f64) -> Result<Route, TrackError> {
        Ok(Route {})
    }
    /// Total length (m).
    pub fn length(&self) -> f64 {
        3000.0
    }
    /// Geometry at chainage `s` (m); clamps outside the route.
    pub fn point(&self, s: f64) -> TrackPoint {
        TrackPoint {
            s,
            x: s,
            ..Default::default()
        }
    }
}
