//! Figures (SVG and PNG) with plotters and an embedded font, so they render on a fresh
//! machine with no system font libraries.
//!
//! (Skeleton: the implementation lands with the learning work.)
