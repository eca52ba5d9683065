//! The bridge inventory: one row per simply supported bridge along the route (seed §2.2.1:
//! 80 prestressed-concrete simply supported bridges of 16, 20, 24 and 32 m spans on the
//! S-curve). The default inventory is `examples/s-curve/inventory.csv`, made by the seeded
//! generator of [`generate`] and embedded with `include_str!`; users may pass their own.
//!
//! CSV schema (header row required, columns in any order, units in the names):
//!
//! | column | meaning |
//! |---|---|
//! | `id` | bridge id (letters, digits, `_`, `-`, `.`), unique |
//! | `start_chainage_m` | chainage of the first abutment's bearing line (m) |
//! | `n_spans` | number of equal simply supported spans (1–30) |
//! | `span_m` | span length: 16, 20, 24 or 32 m (the girder catalogue) |
//! | `pier_heights_m` | the `n_spans − 1` pier heights (m), separated by `;` (empty for one span) |
//! | `pier_type` | `round_ended_solid` (round-ended solid shaft on pile foundation) |
//! | `girder_b2_m` | B2 of the girder: transverse centre spacing of the two T-beams (m) |
//! | `pier_b2_m` | B used in the pier-top limit, seed eq. (12): the pier's transverse width (m) |
//! | `delta_h_m` | corrected height Δh of seed eq. (12): fixity depth of the pier piles, which sets the soil of the pile group (m; 0 = rigid foundation) |
//! | `radius_m` | curve radius at the bridge's midpoint (m); empty on a tangent |
//! | `hand` | `left`, `right` or `none` (tangent) at the midpoint |
//! | `cant_mm` | cant (superelevation, 1.5 m rail-centre base) at the midpoint (mm), + = right rail higher |
//! | `alignment` | `arc` (wholly on a circular arc), `tangent` (wholly straight), `transition` (curvature varies along it) |
//!
//! The last four columns describe where the bridge sits; the simulation takes its geometry
//! from the route itself, so they are informational (the generator computes them).

pub mod generate;
pub mod terrain;

use std::path::Path;

use curvebridge_bridge::BridgeSpec;
use serde::{Deserialize, Serialize};

use crate::{Result, StudyError};

/// The embedded default inventory (`examples/s-curve/inventory.csv`).
pub const EMBEDDED_INVENTORY_CSV: &str = include_str!("../../../../examples/s-curve/inventory.csv");

/// Span lengths of the girder catalogue (m), seed §2.2.1.
pub const CATALOGUE_SPANS_M: [f64; 4] = [16.0, 20.0, 24.0, 32.0];

/// Pier construction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PierType {
    /// Round-ended solid concrete shaft on a pile foundation (the type seed eq. 12 covers).
    RoundEndedSolid,
}

/// Plan hand of the curve at the bridge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CurveHand {
    Left,
    Right,
    None,
}

/// Which kind of alignment element carries the bridge.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AlignmentKind {
    /// Wholly on a circular arc (constant curvature).
    Arc,
    /// Curvature varies along the bridge (on or across a transition curve).
    Transition,
    /// Wholly on a straight.
    Tangent,
}

impl AlignmentKind {
    /// The CSV spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            AlignmentKind::Arc => "arc",
            AlignmentKind::Transition => "transition",
            AlignmentKind::Tangent => "tangent",
        }
    }
}

/// One bridge of the inventory.
#[derive(Debug, Clone, PartialEq)]
pub struct InventoryRow {
    pub id: String,
    /// Chainage of the first abutment's bearing line (m).
    pub start_chainage_m: f64,
    pub n_spans: usize,
    /// Span length (m), one of [`CATALOGUE_SPANS_M`].
    pub span_m: f64,
    /// Heights of the `n_spans − 1` piers, in chainage order (m).
    pub pier_heights_m: Vec<f64>,
    pub pier_type: PierType,
    /// Girder B2: centre spacing of the two T-beams (m).
    pub girder_b2_m: f64,
    /// B2 of the pier-top limit, seed eq. (12) (m).
    pub pier_b2_m: f64,
    /// Corrected height Δh of seed eq. (12) (m).
    pub delta_h_m: f64,
    /// Radius at the midpoint (m); `None` on a tangent.
    pub radius_m: Option<f64>,
    pub hand: CurveHand,
    /// Cant at the midpoint (mm), positive when the right rail is higher.
    pub cant_mm: f64,
    pub alignment: AlignmentKind,
}

impl InventoryRow {
    /// Total length between the abutment bearing lines (m).
    pub fn length_m(&self) -> f64 {
        self.n_spans as f64 * self.span_m
    }
    /// Chainage of the last abutment's bearing line (m).
    pub fn end_chainage_m(&self) -> f64 {
        self.start_chainage_m + self.length_m()
    }
    /// Chainage of the `i`-th pier (0-based) (m).
    pub fn pier_chainage_m(&self, i: usize) -> f64 {
        self.start_chainage_m + (i + 1) as f64 * self.span_m
    }
    /// Tallest pier (m), 0 for a single span.
    pub fn max_pier_height_m(&self) -> f64 {
        self.pier_heights_m.iter().copied().fold(0.0, f64::max)
    }
    /// The bridge as designed, for the FE model and the simulation.
    pub fn to_spec(&self) -> BridgeSpec {
        BridgeSpec {
            id: self.id.clone(),
            start_chainage_m: self.start_chainage_m,
            n_spans: self.n_spans,
            span_m: self.span_m,
            pier_heights_m: self.pier_heights_m.clone(),
            girder_b2_m: self.girder_b2_m,
            pier_b2_m: self.pier_b2_m,
            delta_h_m: self.delta_h_m,
        }
    }
}

/// The CSV record, one to one with the columns.
#[derive(Debug, Serialize, Deserialize)]
struct Record {
    id: String,
    start_chainage_m: f64,
    n_spans: usize,
    span_m: f64,
    pier_heights_m: String,
    pier_type: String,
    girder_b2_m: f64,
    pier_b2_m: f64,
    delta_h_m: f64,
    radius_m: Option<f64>,
    hand: String,
    cant_mm: f64,
    alignment: String,
}

/// Parse a snake_case enum spelling (serde's) with the list of valid values in the error.
fn parse_enum<T: serde::de::DeserializeOwned + Serialize>(
    text: &str,
    valid: &[T],
) -> std::result::Result<T, String> {
    let spelling = |v: &T| {
        serde_json::to_value(v)
            .ok()
            .and_then(|j| j.as_str().map(String::from))
    };
    serde_json::from_value(serde_json::Value::String(text.to_string())).map_err(|_| {
        let names: Vec<String> = valid.iter().filter_map(spelling).collect();
        format!("{text:?}: must be one of {}", names.join(", "))
    })
}

/// The CSV spelling of an enum value.
fn spell<T: Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|j| j.as_str().map(String::from))
        .unwrap_or_default()
}

/// A list of bridges, sorted by start chainage, with unique ids.
#[derive(Debug, Clone, PartialEq)]
pub struct Inventory {
    rows: Vec<InventoryRow>,
}

impl Inventory {
    /// The embedded default: 80 bridges on the embedded S-curve route.
    pub fn embedded_default() -> Inventory {
        Inventory::from_csv_str(EMBEDDED_INVENTORY_CSV, "embedded inventory.csv")
            .expect("the embedded inventory is valid (tested)")
    }

    /// Read an inventory CSV file.
    pub fn from_path(path: &Path) -> Result<Inventory> {
        let text = std::fs::read_to_string(path).map_err(|e| StudyError::io(path, e))?;
        Inventory::from_csv_str(&text, &path.display().to_string())
    }

    /// Parse inventory CSV text; `origin` (a file name) is used in error messages.
    pub fn from_csv_str(text: &str, origin: &str) -> Result<Inventory> {
        let (mut reader, headers) = crate::csv_with_headers(text, origin)?;
        let mut rows: Vec<InventoryRow> = Vec::new();
        for result in reader.deserialize::<Record>() {
            let record = result.map_err(|e| csv_error(origin, &headers, &e))?;
            let line = rows.len() + 2;
            rows.push(validate(record, origin, line)?);
        }
        if rows.is_empty() {
            return Err(StudyError::Input(format!("{origin}: no bridges")));
        }
        Inventory::from_rows(rows, origin)
    }

    /// Build from rows, checking ids are unique and bridges do not overlap; sorts by chainage.
    pub fn from_rows(mut rows: Vec<InventoryRow>, origin: &str) -> Result<Inventory> {
        let mut ids: Vec<&str> = rows.iter().map(|r| r.id.as_str()).collect();
        ids.sort_unstable();
        if let Some(w) = ids.windows(2).find(|w| w[0] == w[1]) {
            return Err(StudyError::Input(format!(
                "{origin}: column id: bridge id {:?} appears twice",
                w[0]
            )));
        }
        rows.sort_by(|a, b| a.start_chainage_m.total_cmp(&b.start_chainage_m));
        if let Some(w) = rows
            .windows(2)
            .find(|w| w[1].start_chainage_m < w[0].end_chainage_m() - 1e-6)
        {
            return Err(StudyError::Input(format!(
                "{origin}: bridges {} ({:.1}–{:.1} m) and {} (from {:.1} m) overlap",
                w[0].id,
                w[0].start_chainage_m,
                w[0].end_chainage_m(),
                w[1].id,
                w[1].start_chainage_m
            )));
        }
        Ok(Inventory { rows })
    }

    /// The bridges, in chainage order.
    pub fn rows(&self) -> &[InventoryRow] {
        &self.rows
    }
    /// Number of bridges.
    pub fn len(&self) -> usize {
        self.rows.len()
    }
    /// Whether there are no bridges (never true for a parsed inventory).
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }
    /// The bridge with this id.
    pub fn find(&self, id: &str) -> Option<&InventoryRow> {
        self.rows.iter().find(|r| r.id == id)
    }
    /// The bridge with this id, or an error listing a few valid ids.
    pub fn get(&self, id: &str) -> Result<&InventoryRow> {
        self.find(id).ok_or_else(|| {
            let some: Vec<&str> = self.rows.iter().take(3).map(|r| r.id.as_str()).collect();
            StudyError::Input(format!(
                "no bridge {id:?} in the inventory ({} bridges: {}, …, {})",
                self.rows.len(),
                some.join(", "),
                self.rows.last().map(|r| r.id.as_str()).unwrap_or("")
            ))
        })
    }

    /// The inventory as CSV text (the schema of this module).
    pub fn to_csv_string(&self) -> String {
        let mut writer = csv::Writer::from_writer(Vec::new());
        for r in &self.rows {
            let heights: Vec<String> = r.pier_heights_m.iter().map(|h| format!("{h}")).collect();
            writer
                .serialize(Record {
                    id: r.id.clone(),
                    start_chainage_m: r.start_chainage_m,
                    n_spans: r.n_spans,
                    span_m: r.span_m,
                    pier_heights_m: heights.join(";"),
                    pier_type: spell(&r.pier_type),
                    girder_b2_m: r.girder_b2_m,
                    pier_b2_m: r.pier_b2_m,
                    delta_h_m: r.delta_h_m,
                    radius_m: r.radius_m,
                    hand: spell(&r.hand),
                    cant_mm: r.cant_mm,
                    alignment: spell(&r.alignment),
                })
                .expect("serialising plain numbers and strings to memory cannot fail");
        }
        let bytes = writer.into_inner().expect("in-memory writer");
        String::from_utf8(bytes).expect("csv of UTF-8 strings is UTF-8")
    }
}

/// Turn a csv/serde error into one naming the file, line and column.
fn csv_error(origin: &str, headers: &csv::StringRecord, e: &csv::Error) -> StudyError {
    let line = e.position().map(|p| p.line()).unwrap_or(0);
    let message = match e.kind() {
        csv::ErrorKind::Deserialize { err, .. } => {
            let column = err
                .field()
                .and_then(|i| headers.get(i as usize))
                .map(|c| format!("column {c}: "))
                .unwrap_or_default();
            format!("{column}{}", err.kind())
        }
        _ => e.to_string(),
    };
    StudyError::Input(format!("{origin}: line {line}: {message}"))
}

/// Check one record's values and convert it.
fn validate(r: Record, origin: &str, line: usize) -> Result<InventoryRow> {
    let err = |column: &str, msg: String| {
        StudyError::Input(format!(
            "{origin}: line {line} (bridge {:?}), column {column}: {msg}",
            r.id
        ))
    };
    let valid_id = !r.id.is_empty()
        && r.id
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'));
    if !valid_id {
        return Err(err(
            "id",
            "must be non-empty letters, digits, '_', '-' or '.'".into(),
        ));
    }
    if !(r.start_chainage_m.is_finite() && r.start_chainage_m >= 0.0) {
        return Err(err(
            "start_chainage_m",
            format!("{}: must be a finite chainage ≥ 0", r.start_chainage_m),
        ));
    }
    if !(1..=30).contains(&r.n_spans) {
        return Err(err("n_spans", format!("{}: must be 1–30", r.n_spans)));
    }
    if !CATALOGUE_SPANS_M.contains(&r.span_m) {
        return Err(err(
            "span_m",
            format!(
                "{}: must be one of 16, 20, 24, 32 (the girder catalogue)",
                r.span_m
            ),
        ));
    }
    let mut heights = Vec::new();
    for part in r.pier_heights_m.split(';').map(str::trim) {
        if part.is_empty() {
            continue;
        }
        let h: f64 = part
            .parse()
            .map_err(|_| err("pier_heights_m", format!("{part:?} is not a number")))?;
        if !(h.is_finite() && (1.0..=100.0).contains(&h)) {
            return Err(err(
                "pier_heights_m",
                format!("{h}: a pier height must be 1–100 m"),
            ));
        }
        heights.push(h);
    }
    if heights.len() != r.n_spans - 1 {
        return Err(err(
            "pier_heights_m",
            format!(
                "{} heights given; {} spans need n_spans − 1 = {} (separate with ';')",
                heights.len(),
                r.n_spans,
                r.n_spans - 1
            ),
        ));
    }
    for (name, v) in [("girder_b2_m", r.girder_b2_m), ("pier_b2_m", r.pier_b2_m)] {
        if !(v.is_finite() && (0.5..=10.0).contains(&v)) {
            return Err(err(name, format!("{v}: B2 must be 0.5–10 m")));
        }
    }
    if !(r.delta_h_m.is_finite() && (0.0..=50.0).contains(&r.delta_h_m)) {
        return Err(err(
            "delta_h_m",
            format!("{}: Δh must be 0–50 m", r.delta_h_m),
        ));
    }
    if let Some(radius) = r.radius_m
        && !(radius.is_finite() && radius > 0.0)
    {
        return Err(err(
            "radius_m",
            format!("{radius}: must be > 0 (leave empty on a tangent)"),
        ));
    }
    if !(r.cant_mm.is_finite() && r.cant_mm.abs() <= 200.0) {
        return Err(err(
            "cant_mm",
            format!("{}: |cant| must be ≤ 200 mm", r.cant_mm),
        ));
    }
    let pier_type =
        parse_enum(&r.pier_type, &[PierType::RoundEndedSolid]).map_err(|m| err("pier_type", m))?;
    let hand = parse_enum(
        &r.hand,
        &[CurveHand::Left, CurveHand::Right, CurveHand::None],
    )
    .map_err(|m| err("hand", m))?;
    let alignment = parse_enum(
        &r.alignment,
        &[
            AlignmentKind::Arc,
            AlignmentKind::Transition,
            AlignmentKind::Tangent,
        ],
    )
    .map_err(|m| err("alignment", m))?;
    Ok(InventoryRow {
        id: r.id,
        start_chainage_m: r.start_chainage_m,
        n_spans: r.n_spans,
        span_m: r.span_m,
        pier_heights_m: heights,
        pier_type,
        girder_b2_m: r.girder_b2_m,
        pier_b2_m: r.pier_b2_m,
        delta_h_m: r.delta_h_m,
        radius_m: r.radius_m,
        hand,
        cant_mm: r.cant_mm,
        alignment,
    })
}

#[cfg(test)]
mod tests;
