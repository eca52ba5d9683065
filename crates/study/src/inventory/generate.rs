//! The seeded inventory generator behind `curvebridge inventory --seed N`.
//!
//! Procedure (all draws from one ChaCha8 stream seeded with `seed`, so the same seed gives
//! the same inventory on every platform):
//! 1. a smooth terrain profile (ground depth below formation level, 5–30 m, see
//!    [`super::terrain`]);
//! 2. per bridge, at its provisional place (route cut into `count` equal lots): the number
//!    of spans (2–5, weights 50/29/14/7 %: the former 1–5-span weights 30/35/20/10/5 %
//!    without the single span, because the seed gives every bridge pier features, seed
//!    §3.2 features 14–22) and the span length from {16, 20, 24, 32} m, longer spans being
//!    likelier over deeper ground (weights in [`span_weights`]) — the usual economics of
//!    pier height against span;
//! 3. the bridges are laid on the route's curved part (first to last curved chainage:
//!    arcs and transitions) — the seed's 80 bridges are "situated on small-radius reverse
//!    curves", "a cluster along an S-shaped curve"; random gaps of at least `min_gap_m`
//!    (embankment between bridges) share the free length in random proportions
//!    (0.25–1.75); a curved part too short for the bridges is an error;
//! 4. every pier takes the terrain depth at its chainage (rounded to 0.1 m); the soil's m
//!    (the m method's growth of the horizontal subgrade modulus with depth, see
//!    `curvebridge_bridge::foundation`) is one value for the campaign, the seed Table 1
//!    calibration (`soil_m_range_n_per_m4` = 45–45 MN/m⁴; a range draws it log-uniformly
//!    per bridge): the seed's features do not include the soil, so a soil that varies
//!    from bridge to bridge would be a cause the predictor cannot see. Δh, the corrected
//!    height of seed eq. (12), is the fixity depth 1.8 T of the standard pile group of the
//!    bridge's pier type in that soil (`PileGroup::fixity_depth_m`, rounded to 0.1 m): a
//!    function of the span (the pier type), which is a feature;
//! 5. radius, hand and cant at the midpoint and the alignment kind are read off the route.
//!
//! Girder B2 = 1.8 m (docs/references.md §5.2, the T-beam centre spacing of the brief), seed eq. (11).
//! B of the pier-top limit, seed eq. (12): the transverse width of the pier (the pier
//! type's width across the track at its top, 5.0 m under 16–24 m spans, 6.0 m under 32 m
//! spans, [`pier_width_m`]). The seed prints B2 in eq. (12) and defines it only for eq.
//! (11); the inspection code's pier formulas are in the pier's own dimensions (the limit
//! grows with the height H and falls with the width B: the slenderness H²/B of a
//! cantilever pier); docs/study.md gives the reading and its evidence.

use curvebridge_bridge::foundation::PileGroup;
use curvebridge_track::{Route, TrackPoint};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::terrain::Terrain;
use super::{AlignmentKind, CATALOGUE_SPANS_M, CurveHand, Inventory, InventoryRow, PierType};
use crate::{Result, StudyError};

/// What the generator needs of a route: its length and the geometry at a chainage.
pub trait RouteGeometry {
    /// Total length (m).
    fn length(&self) -> f64;
    /// Geometry at chainage `s` (m).
    fn point(&self, s: f64) -> TrackPoint;
}

impl RouteGeometry for Route {
    fn length(&self) -> f64 {
        Route::length(self)
    }
    fn point(&self, s: f64) -> TrackPoint {
        Route::point(self, s)
    }
}

/// Generator knobs. [`Default`] gives the embedded inventory's settings except the seed.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratorSettings {
    /// Seed of every random draw.
    pub seed: u64,
    /// Number of bridges.
    pub count: usize,
    /// Free route kept before the first and after the last bridge (m).
    pub margin_m: f64,
    /// Minimum gap between neighbouring bridges (m).
    pub min_gap_m: f64,
    /// Mean gap the zone is sized for (m).
    pub mean_gap_m: f64,
    /// Band of the terrain depth, hence of the pier heights (m).
    pub pier_height_range_m: (f64, f64),
    /// Girder B2 (m).
    pub girder_b2_m: f64,
    /// B of seed eq. (12) (m); `None`: the pier type's transverse width
    /// ([`pier_width_m`]).
    pub pier_b2_m: Option<f64>,
    /// Band of the soil's m of the m method (N/m⁴), drawn log-uniformly per bridge; Δh is
    /// the pile group's fixity depth in it.
    pub soil_m_range_n_per_m4: (f64, f64),
}

/// The seed of the embedded default inventory.
pub const DEFAULT_SEED: u64 = 2024;

impl Default for GeneratorSettings {
    fn default() -> Self {
        GeneratorSettings {
            seed: DEFAULT_SEED,
            count: 80,
            margin_m: 150.0,
            min_gap_m: 10.0,
            mean_gap_m: 20.0,
            pier_height_range_m: (5.0, 30.0),
            girder_b2_m: 1.8,
            pier_b2_m: None,
            soil_m_range_n_per_m4: (TABLE1_SOIL_M_N_PER_M4, TABLE1_SOIL_M_N_PER_M4),
        }
    }
}

/// Probabilities of `n_spans` = 1, 2, 3, 4, 5 (every bridge has a pier).
const N_SPAN_WEIGHTS: [f64; 5] = [0.0, 0.35 / 0.7, 0.20 / 0.7, 0.10 / 0.7, 0.05 / 0.7];

/// The soil of the campaign (N/m⁴): m of the m method that reproduces seed Table 1 with the
/// standard pile group (`curvebridge_bridge::foundation`, docs/bridge.md "Pile foundations").
pub const TABLE1_SOIL_M_N_PER_M4: f64 = 45e6;

/// B of seed eq. (12) for a pier under spans of `span_m`: the pier type's transverse width
/// at its top (m).
pub fn pier_width_m(span_m: f64) -> f64 {
    curvebridge_bridge::catalogue::PierType::for_span(span_m).top_transverse_m
}

/// Probabilities of the catalogue spans (16, 20, 24, 32 m) over ground `depth_m` deep.
pub fn span_weights(depth_m: f64) -> [f64; 4] {
    if depth_m < 10.0 {
        [0.40, 0.30, 0.20, 0.10]
    } else if depth_m < 20.0 {
        [0.20, 0.30, 0.30, 0.20]
    } else {
        [0.10, 0.25, 0.35, 0.30]
    }
}

/// Index drawn with the given probabilities (which sum to 1).
fn pick(rng: &mut impl Rng, weights: &[f64]) -> usize {
    let u: f64 = rng.random();
    let mut acc = 0.0;
    for (i, w) in weights.iter().enumerate() {
        acc += w;
        if u < acc {
            return i;
        }
    }
    weights.len() - 1
}

/// Δh of a pier under spans of `span_m` on its standard pile group in soil of m =
/// `soil_m_n_per_m4` (N/m⁴): the fixity depth 1.8 T (m).
pub fn fixity_depth_m(span_m: f64, soil_m_n_per_m4: f64) -> f64 {
    let pier = curvebridge_bridge::catalogue::PierType::for_span(span_m);
    PileGroup::for_pier(&pier).fixity_depth_m(soil_m_n_per_m4)
}

/// `x` rounded to one decimal, as the nearest double to that decimal (prints short).
fn round1(x: f64) -> f64 {
    (x * 10.0).round() / 10.0
}

/// Generate an inventory along `route`.
pub fn generate(route: &impl RouteGeometry, settings: &GeneratorSettings) -> Result<Inventory> {
    let s = settings;
    if s.count == 0 {
        return Err(StudyError::Input("inventory: count must be ≥ 1".into()));
    }
    let (m_lo, m_hi) = s.soil_m_range_n_per_m4;
    if !(m_lo.is_finite() && m_hi.is_finite() && m_lo > 0.0 && m_hi >= m_lo) {
        return Err(StudyError::Input(format!(
            "inventory: soil m range {m_lo}..{m_hi} N/m⁴ must be positive and ordered"
        )));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(s.seed);
    let (h_min, h_max) = s.pier_height_range_m;
    let terrain = Terrain::random(&mut rng, h_min, h_max);

    // Draw the bridges' sizes first (terrain read at a provisional place in a first zone
    // sized for a typical bridge), then size the zone to them.
    let n_gaps = s.count + 1;
    let (start, end) = zone(route, s);
    let lot = (end - start) / s.count as f64;
    let mut layout: Vec<(usize, f64)> = Vec::with_capacity(s.count);
    for i in 0..s.count {
        let provisional = start + (i as f64 + 0.5) * lot;
        let n_spans = 1 + pick(&mut rng, &N_SPAN_WEIGHTS);
        let span = CATALOGUE_SPANS_M[pick(&mut rng, &span_weights(terrain.depth_m(provisional)))];
        layout.push((n_spans, span));
    }
    let built: f64 = layout.iter().map(|&(n, l)| n as f64 * l).sum();
    let free = (end - start) - built - n_gaps as f64 * s.min_gap_m;
    if free < 0.0 {
        return Err(StudyError::Input(format!(
            "inventory: the curved part of the route ({start:.0}–{end:.0} m, {:.0} m) is too \
             short for {} bridges of {:.0} m in all: it needs at least {:.0} m with {:.0} m gaps",
            end - start,
            s.count,
            built,
            built + n_gaps as f64 * s.min_gap_m,
            s.min_gap_m
        )));
    }
    let shares: Vec<f64> = (0..n_gaps)
        .map(|_| 0.25 + 1.5 * rng.random::<f64>())
        .collect();
    let share_sum: f64 = shares.iter().sum();

    let width = s.count.to_string().len().max(2);
    let mut rows = Vec::with_capacity(s.count);
    let mut cursor = start;
    for (i, &(n_spans, span_m)) in layout.iter().enumerate() {
        cursor += s.min_gap_m + free * shares[i] / share_sum;
        let start_chainage_m = round1(cursor);
        cursor += n_spans as f64 * span_m;
        let pier_heights_m: Vec<f64> = (1..n_spans)
            .map(|k| {
                let depth = terrain.depth_m(start_chainage_m + k as f64 * span_m);
                round1(depth).clamp(h_min, h_max)
            })
            .collect();
        let (m_lo, m_hi) = s.soil_m_range_n_per_m4;
        let soil_m = m_lo * (m_hi / m_lo).powf(rng.random::<f64>());
        let delta_h_m = round1(fixity_depth_m(span_m, soil_m));
        let end = start_chainage_m + n_spans as f64 * span_m;
        let place = describe_place(route, start_chainage_m, end);
        rows.push(InventoryRow {
            id: format!("B{:0width$}", i + 1),
            start_chainage_m,
            n_spans,
            span_m,
            pier_heights_m,
            pier_type: PierType::RoundEndedSolid,
            girder_b2_m: s.girder_b2_m,
            pier_b2_m: s.pier_b2_m.unwrap_or_else(|| pier_width_m(span_m)),
            delta_h_m,
            radius_m: place.radius_m,
            hand: place.hand,
            cant_mm: place.cant_mm,
            alignment: place.alignment,
        });
    }
    Inventory::from_rows(rows, "generated inventory")
}

/// The stretch `[start, end]` of `route` the bridges are laid in: its curved part (the
/// whole route inside the end margins when it has none).
fn zone(route: &impl RouteGeometry, s: &GeneratorSettings) -> (f64, f64) {
    let (lo, hi) = (s.margin_m, route.length() - s.margin_m);
    match curved_extent(route) {
        Some((c0, c1)) => (c0.max(lo), c1.min(hi)),
        None => (lo, hi),
    }
}

/// First and last chainage (to 1 m) where the route is curved, if anywhere.
pub fn curved_extent(route: &impl RouteGeometry) -> Option<(f64, f64)> {
    let n = route.length().floor() as usize;
    let curved = |k: &usize| route.point(*k as f64).curvature.abs() >= STRAIGHT_CURVATURE;
    let first = (0..=n).find(curved)?;
    let last = (0..=n).rev().find(curved)?;
    Some((first as f64, last as f64))
}

/// Where a bridge sits on the route.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Place {
    /// Radius at the midpoint (m), `None` on a straight.
    pub radius_m: Option<f64>,
    pub hand: CurveHand,
    /// Cant at the midpoint on the 1.5 m rail-centre base (mm).
    pub cant_mm: f64,
    pub alignment: AlignmentKind,
}

/// Curvature below which the track counts as straight (1/m): a radius of 10⁶ m.
const STRAIGHT_CURVATURE: f64 = 1e-6;

/// Classify the stretch `[start, end]` of `route` by sampling its curvature every metre:
/// all straight → tangent; constant non-zero curvature → arc; otherwise → transition.
pub fn describe_place(route: &impl RouteGeometry, start: f64, end: f64) -> Place {
    let n = ((end - start).ceil() as usize).max(1);
    let curvatures: Vec<f64> = (0..=n)
        .map(|k| {
            route
                .point(start + (end - start) * k as f64 / n as f64)
                .curvature
        })
        .collect();
    let hi = curvatures.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let lo = curvatures.iter().copied().fold(f64::INFINITY, f64::min);
    let peak = hi.abs().max(lo.abs());
    let alignment = if peak < STRAIGHT_CURVATURE {
        AlignmentKind::Tangent
    } else if hi - lo <= 1e-6 * peak {
        AlignmentKind::Arc
    } else {
        AlignmentKind::Transition
    };
    let mid = route.point(0.5 * (start + end));
    let (radius_m, hand) = if mid.curvature.abs() < STRAIGHT_CURVATURE {
        (None, CurveHand::None)
    } else if mid.curvature > 0.0 {
        (Some(round1(1.0 / mid.curvature)), CurveHand::Left)
    } else {
        (Some(round1(-1.0 / mid.curvature)), CurveHand::Right)
    };
    Place {
        radius_m,
        hand,
        cant_mm: round1(1500.0 * mid.cant.sin()),
        alignment,
    }
}
