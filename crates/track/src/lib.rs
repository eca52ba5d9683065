//! Track geometry and excitation: the route alignment with cant and the moving frames of
//! seed eq. (1)–(3) (`route`, `frames`), and FRA track irregularity (`irregularity`).
//!
//! Conventions (used by every crate): moving frame per seed §2.1.1 — x along the tangent
//! in the direction of travel, y up, z lateral to the right (x × y); chainage `s` in m;
//! curvature positive for a left-hand curve; cant angle γ positive when the right rail is
//! higher (i.e. the sign of the curvature it balances).
//!
//! (Skeleton: the implementation lands with the foundation work.)

pub mod frames;
pub mod irregularity;
pub mod route;

pub use irregularity::{Irregularity, IrregularityParams, RailIrregularity};
pub use route::{Route, TrackPoint};

/// Errors of route and irregularity input.
#[derive(Debug, thiserror::Error)]
pub enum TrackError {
    #[error("{0}")]
    Invalid(String),
}
