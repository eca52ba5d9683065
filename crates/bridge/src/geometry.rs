//! Plan geometry of a bridge on a curve: straight girder chords between bearing lines
//! under a curved track centreline, and the moving track frame of seed eq. (2).
//!
//! Global axes: X and Z horizontal, Y up (right-handed, X × Y = Z); the route gives the
//! track centreline in plan `(x, z)` with heading α, the tangent being (cos α, 0, sin α)
//! as in the first row of seed eq. (2). Each simply supported girder is a straight chord
//! between its two bearing lines; by default the chord is shifted outwards by half the
//! versine f = (track offset at midspan) so the track eccentricity runs from −f/2 at the
//! bearings to +f/2 at midspan — the usual layout of simply supported girders on curves.

use crate::element::{cross, dot, normalize, sub};
use curvebridge_track::{Route, TrackPoint};

/// Anything that gives the track centreline at a chainage.
pub trait Centreline {
    /// Geometry of the track centreline at chainage `s` (m).
    fn at(&self, s: f64) -> TrackPoint;
}

impl Centreline for Route {
    fn at(&self, s: f64) -> TrackPoint {
        self.point(s)
    }
}

/// An analytic alignment for tests: a straight run-in along X up to chainage 0, then a
/// circular arc of signed curvature `curvature` (left positive) with constant cant.
#[derive(Debug, Clone, Copy)]
pub struct CircleAlignment {
    /// Curvature ρ (1/m), left positive.
    pub curvature: f64,
    /// Cant angle γ (rad), positive when the right rail is higher.
    pub cant: f64,
}

impl Centreline for CircleAlignment {
    fn at(&self, s: f64) -> TrackPoint {
        let rho = self.curvature;
        if s <= 0.0 || rho == 0.0 {
            return TrackPoint {
                s,
                x: s,
                z: 0.0,
                heading: 0.0,
                curvature: if s <= 0.0 { 0.0 } else { rho },
                cant: if s <= 0.0 { 0.0 } else { self.cant },
            };
        }
        // Turning left means turning towards −Z (see module doc): heading α = −ρ s.
        let alpha = -rho * s;
        TrackPoint {
            s,
            x: alpha.abs().sin() / rho.abs(),
            z: -(1.0 - alpha.cos()) / rho,
            heading: alpha,
            curvature: rho,
            cant: self.cant,
        }
    }
}

/// Unit vector "up".
pub const UP: [f64; 3] = [0.0, 1.0, 0.0];

/// Plan position of a track point at the girder-centroid level (Y = 0).
pub fn plan(p: &TrackPoint) -> [f64; 3] {
    [p.x, 0.0, p.z]
}

/// Horizontal unit normal to the right of a horizontal direction `t`: t × up.
pub fn right_of(t: [f64; 3]) -> [f64; 3] {
    normalize(cross(t, UP))
}

/// The moving track frame at a track point, rows `[x_t, y_t, z_t]` in global axes:
/// x_t along the tangent, y_t normal to the canted track plane (up), z_t in the plane to
/// the right — Λ of seed eq. (2) with the project's cant sign (γ > 0 lifts the right
/// rail), as [`curvebridge_track::frames::lambda`] gives it.
pub fn track_frame(p: &TrackPoint) -> [[f64; 3]; 3] {
    curvebridge_track::frames::lambda(p.heading, p.cant)
}

/// One girder chord.
#[derive(Debug, Clone, Copy)]
pub struct Chord {
    /// Bearing-line chainages (m).
    pub s_start: f64,
    pub s_end: f64,
    /// Start point of the girder centroid line (global, Y = 0).
    pub start: [f64; 3],
    /// Unit direction along the chord.
    pub axis: [f64; 3],
    /// Horizontal unit normal to the right of the chord.
    pub normal: [f64; 3],
    /// Chord length (m).
    pub length: f64,
    /// Signed outward shift of the chord from the bearing-line track points (m).
    pub offset: f64,
}

impl Chord {
    /// The chord of a span between chainages `s0` and `s1`, shifted by half its versine
    /// if `balanced`.
    pub fn new(line: &dyn Centreline, s0: f64, s1: f64, balanced: bool) -> Chord {
        let a = plan(&line.at(s0));
        let b = plan(&line.at(s1));
        let m = plan(&line.at(0.5 * (s0 + s1)));
        let ab = sub(b, a);
        let length = dot(ab, ab).sqrt();
        let axis = normalize(ab);
        let normal = right_of(axis);
        let versine = dot(sub(m, a), normal);
        let offset = if balanced { 0.5 * versine } else { 0.0 };
        let start = [a[0] + offset * normal[0], 0.0, a[2] + offset * normal[2]];
        Chord {
            s_start: s0,
            s_end: s1,
            start,
            axis,
            normal,
            length,
            offset,
        }
    }

    /// Point on the centroid line at distance `xi` (m) from the start.
    pub fn point(&self, xi: f64) -> [f64; 3] {
        [
            self.start[0] + xi * self.axis[0],
            self.start[1] + xi * self.axis[1],
            self.start[2] + xi * self.axis[2],
        ]
    }

    /// Distance along the chord of the foot of a plan point (not clamped).
    pub fn project(&self, p: [f64; 3]) -> f64 {
        dot(sub(p, self.start), self.axis)
    }

    /// Signed eccentricity of a plan point from the chord (m), positive to the right.
    pub fn eccentricity(&self, p: [f64; 3]) -> f64 {
        dot(sub(p, self.start), self.normal)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn balanced_chord_eccentricity_is_plus_minus_half_versine_l2_over_16r_tol_1e_6() {
        // Versine of a chord L on radius R: f ≈ L²/(8R); balanced layout gives ±f/2.
        let r = 400.0;
        let line = CircleAlignment {
            curvature: 1.0 / r,
            cant: 0.0,
        };
        let (s0, l) = (100.0, 32.0);
        let c = Chord::new(&line, s0, s0 + l, true);
        let f = r * (1.0 - (l / (2.0 * r)).cos()); // exact sagitta of the arc l
        let e_end = c.eccentricity(plan(&line.at(s0)));
        let e_mid = c.eccentricity(plan(&line.at(s0 + l / 2.0)));
        // Left-hand curve: the track bulges to the right (outwards) at midspan.
        assert!((e_mid - f / 2.0).abs() < 1e-6, "{e_mid} vs {}", f / 2.0);
        assert!((e_end + f / 2.0).abs() < 1e-6, "{e_end}");
        assert!((f - l * l / (8.0 * r)).abs() < 1e-3);
    }

    #[test]
    fn track_frame_is_right_handed_and_cant_lifts_the_right_side_tol_1e_12() {
        let p = TrackPoint {
            heading: 0.7,
            cant: 0.06,
            ..Default::default()
        };
        let [x, y, z] = track_frame(&p);
        let c = cross(x, y);
        for i in 0..3 {
            assert!((c[i] - z[i]).abs() < 1e-12);
        }
        assert!(z[1] > 0.0, "z_t must rise to the right for γ > 0");
        // x_t is the tangent (cos α, 0, sin α) and z_t at zero cant the right normal.
        assert!((x[0] - 0.7_f64.cos()).abs() < 1e-12 && (x[2] - 0.7_f64.sin()).abs() < 1e-12);
        let flat = track_frame(&TrackPoint {
            heading: 0.7,
            ..Default::default()
        })[2];
        let n = right_of(x);
        for i in 0..3 {
            assert!((flat[i] - n[i]).abs() < 1e-12);
        }
    }
}
