//! Track geometry and excitation: the route alignment with cant and the moving frames of
//! seed eq. (1)–(3) (`route`, `frames`), and FRA track irregularity (`irregularity`).
//!
//! Conventions (used by every crate):
//! - Global frame OXYZ, right-handed, Y up; the plan is the X–Z plane. Because Y is up,
//!   Z points to the *right* of X (seen from above, X east ⇒ Z south).
//! - Moving frame per seed §2.1.1 — x along the tangent in the direction of travel, y up
//!   (normal to the canted track plane), z lateral to the right (x × y); chainage `s` in m.
//! - Heading α: angle from global X to the tangent, measured towards global Z (as in the
//!   rotation Λ of seed eq. 2), so the tangent is (cos α, 0, sin α).
//! - Curvature ρ positive for a left-hand curve (centre on the −z side). Hence
//!   dα/ds = −ρ.
//! - Cant angle γ positive when the right rail is higher, i.e. it has the sign of the
//!   curvature it balances; superelevation h = 1.5 m · sin γ (rail-centre base
//!   [`RAIL_CENTRE_BASE_M`]).
//! - Irregularity: vertical positive up (+y), lateral positive to the right (+z),
//!   cross-level = right rail height − left rail height (same sense as the cant).
//!
//! The seed writes eq. (2) and eq. (9) with the opposite hand (its ρ > 0 and γ > 0 turn
//! and tilt towards +z); [`frames`] documents the mapping.

pub mod fft;
pub mod frames;
pub mod irregularity;
pub mod route;

pub use frames::MovingFrame;
pub use irregularity::{
    Irregularity, IrregularityParams, RailIrregularity, Sampling, Series, Term,
};
pub use route::{Element, ElementKind, Hand, Route, TrackPoint};

/// Standard gauge (m).
pub const GAUGE_M: f64 = 1.435;
/// Distance between rail centres used for cant, sin γ = h / 1.5 m (m).
pub const RAIL_CENTRE_BASE_M: f64 = 1.5;

/// Errors of route and irregularity input. Each message names the file or parameter,
/// the element and field, and the offending value.
#[derive(Debug, thiserror::Error)]
pub enum TrackError {
    /// Free-form message (already complete).
    #[error("{0}")]
    Invalid(String),
    /// A file that could not be read.
    #[error("{path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// A syntax or schema error in a file (with the line when known).
    #[error("{origin}: {message}")]
    Parse { origin: String, message: String },
    /// A bad value of one field of one route element.
    #[error("{0}")]
    Element(Box<ElementError>),
    /// A bad parameter outside any element (route header, irregularity parameters).
    #[error("{origin}: {field} = {value}: {reason}")]
    Field {
        origin: String,
        field: String,
        value: String,
        reason: String,
    },
}

/// Where and why one route element is wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct ElementError {
    /// File name (or "single_curve", ...).
    pub origin: String,
    /// Element number, counting from 1 in the file.
    pub number: usize,
    /// Element kind as written.
    pub kind: String,
    /// Offending field.
    pub field: String,
    /// Its value as written.
    pub value: String,
    /// What is wrong.
    pub reason: String,
}

impl std::fmt::Display for ElementError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: element {} ({}): {} = {}: {}",
            self.origin, self.number, self.kind, self.field, self.value, self.reason
        )
    }
}

impl TrackError {
    pub(crate) fn field(origin: &str, field: &str, value: impl ToString, reason: &str) -> Self {
        TrackError::Field {
            origin: origin.to_string(),
            field: field.to_string(),
            value: value.to_string(),
            reason: reason.to_string(),
        }
    }
}
