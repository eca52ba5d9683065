//! The seed's field-validation case as a named example (§2.2.3, Fig. 9–10): a DF4 and 20
//! empty C62 wagons at about 35 km/h over a 24 m simply supported span; the midspan lateral
//! displacement in time and frequency.
//!
//! The seed gives neither the bridge's layout nor its place on the line. Our reading: three
//! 24 m spans on 10 m piers (Δh = 4 m: the pile foundation of seed Table 1, see
//! docs/bridge.md; B2 = 1.8 m) starting at chainage 3000 m, inside
//! the R = 400 m left arc of the embedded S-curve (2550–3650 m), FRA class 5 irregularity
//! (the seed's simulation class). The plotted response is the middle span's midspan
//! lateral displacement (`span[1]`), the span farthest from the abutments' influence.

use crate::case::{Case, bridge_seed};
use crate::inventory::{AlignmentKind, CurveHand, InventoryRow, PierType};

/// The field train as a consist file (embedded).
pub const FIELD_TRAIN_TOML: &str = include_str!("field_train.toml");

/// Train speed of the field run (km/h).
pub const FIELD_SPEED_KMH: f64 = 35.0;

/// The plotted response.
pub const FIELD_RESPONSE: &str = "span[1].midspan_lateral_disp";

/// The field bridge.
pub fn field_bridge() -> InventoryRow {
    InventoryRow {
        id: "FIELD24".into(),
        start_chainage_m: 3000.0,
        n_spans: 3,
        span_m: 24.0,
        pier_heights_m: vec![10.0, 10.0],
        pier_type: PierType::RoundEndedSolid,
        girder_b2_m: 1.8,
        pier_b2_m: 1.8,
        delta_h_m: 4.0,
        radius_m: Some(400.0),
        hand: CurveHand::Left,
        cant_mm: 105.0,
        alignment: AlignmentKind::Arc,
    }
}

/// The field case (study seed 1, FRA class 5, dt = 1 ms).
pub fn field_case() -> Case {
    let row = field_bridge();
    Case {
        index: 0,
        irregularity_seed: bridge_seed(1, &row.id),
        more_irregularity_seeds: Vec::new(),
        irregularity_origin_m: 0.0,
        row,
        speed_kmh: FIELD_SPEED_KMH,
        irregularity_class: 5,
        dt_s: 1e-3,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_bridge_lies_on_the_r400_arc_of_the_embedded_route() {
        // Reference: examples/s-curve/route.toml — R = 400 m left arc from 2550 to 3650 m.
        let route = curvebridge_track::Route::embedded_default();
        let row = field_bridge();
        let place = crate::inventory::generate::describe_place(
            &route,
            row.start_chainage_m,
            row.end_chainage_m(),
        );
        assert_eq!(place.alignment, AlignmentKind::Arc);
        assert_eq!(place.radius_m, Some(400.0));
        assert_eq!(place.hand, CurveHand::Left);
        assert_eq!(place.cant_mm, row.cant_mm);
        let consist =
            curvebridge_dynamics::Consist::from_toml_str(FIELD_TRAIN_TOML, "field train", None)
                .unwrap();
        assert_eq!(consist.vehicles.len(), 21);
    }
}
