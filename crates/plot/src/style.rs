//! Colours and text sizes shared by every figure.

use plotters::style::RGBColor;

/// Distinct, colour-blind-friendly series colours (Tableau 10), used in order.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The `i`-th series colour (cycling).
pub(crate) fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Caption (title) font size, px.
pub(crate) const TITLE_PX: u32 = 20;
/// Axis description font size, px.
pub(crate) const AXIS_PX: u32 = 15;
/// Tick label font size, px.
pub(crate) const TICK_PX: u32 = 12;
