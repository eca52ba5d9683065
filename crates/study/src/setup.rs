//! The set-up every case of a campaign shares, in one place (seed §2.2.2 and §4):
//!
//! - **One irregularity input.** The seed simulates "the track irregularity" of FRA class 5
//!   (§2.2.2): one input for the whole campaign. With [`IrregularityLayout::Abutment`] (the
//!   default) the study draws one realisation from the study seed and lays it so that
//!   every bridge sees the same sequence relative to its first abutment, at every speed:
//!   the sample's own coordinate is [`ABUTMENT_SAMPLE_X_M`] at the abutment
//!   (`IrregularityParams::origin_m` = abutment chainage − that). Two bridges of equal
//!   design on equal track then get equal responses; what differs between bridges is what
//!   the 22 design features describe. [`IrregularityLayout::Route`] is the former set-up
//!   (a draw per bridge read at route chainage).
//! - **Fully developed irregularity before the bridge.** The leading wheelset starts
//!   [`APPROACH_M`] before the first abutment, where the irregularity fades in over the
//!   solver's `irregularity_fade_m` (20 m), so every axle crosses at least 210 m of fully
//!   developed irregularity before the bridge; every vehicle but the first is integrated
//!   from [`VEHICLE_SETTLE_M`] before the bridge (20 m ahead of the fade, on smooth track
//!   in steady-curving equilibrium), so its motion on the bridge is its response to the
//!   developed irregularity, not the start-up transient of a fade just upstream. (With the
//!   solver's shared approach only the first loaded and the first empty wagon integrate
//!   those 250 m; the other wagons of each kind start 5 m before the bridge from that
//!   leader's state there: the same motion, `curvebridge_dynamics` train subsystem.) 210 m
//!   is 15 wagon lengths, 9.5 s at 80 km/h and 19 s at 40 km/h, many times the decay time
//!   of the vehicles' suspension modes (1–3 Hz bounce, pitch, roll and sway, damped by a
//!   few tens of per cent: a few seconds at most). The seed does not give its lead-in;
//!   issue 12 asks for at least 200 m.
//! - **N realisations** (`irregularity_samples`): realisation 0 is the one above; further
//!   ones take their own seeds from the study seed, laid the same way.

use curvebridge_dynamics::SolverSettings;
use curvebridge_track::IrregularityParams;

use crate::case::{Case, bridge_seed};
use crate::config::{IrregularityLayout, StudyConfig};
use crate::inventory::InventoryRow;

/// Version of this set-up, part of every study fingerprint (results of another set-up are
/// never mixed into a folder). Version 4: the sample is drawn from the case's whole 64-bit
/// seed (before, from its low 32 bits, sign-extended), so every sample differs from
/// version 3's.
pub const SETUP_VERSION: u32 = 4;

/// The sample's own coordinate at every bridge's first abutment (m), layout `abutment`:
/// far enough into the sample that the whole run (the train's rear starts about 530 m
/// before the abutment) lies past the sample's own 20 m fade-in at x = 0.
pub const ABUTMENT_SAMPLE_X_M: f64 = 1000.0;

/// Leading wheelset's start before the first abutment (m); the irregularity fades in
/// from there.
pub const APPROACH_M: f64 = 230.0;

/// Every vehicle but the first is integrated from this far before the first abutment (m).
pub const VEHICLE_SETTLE_M: f64 = 250.0;

/// Length of line kept before a bridge's first abutment in its window (m), beyond the
/// approach and the train: the train's rear starts `APPROACH_M` + train length before the
/// abutment.
pub const WINDOW_BEFORE_MARGIN_M: f64 = 50.0;

/// Length of line kept after a bridge in its window (m), beyond the train's length: the
/// run ends `free_vibration_s` (2 s) after the rear has left the bridge, when the front is
/// at most a train length plus 200 m (2 s at 360 km/h) past it.
pub const WINDOW_AFTER_MARGIN_M: f64 = 200.0;

/// A case's stretch of line: the window of `route` that every wheelset of a train of
/// `train_length_m` runs on while it crosses bridge `row`, and the row placed in it. The
/// abutment stands at `APPROACH_M + train_length_m + WINDOW_BEFORE_MARGIN_M` into the
/// window (or at its own chainage, where the route starts closer), so the bridge model,
/// the train's start and the irregularity's sample coordinate are the same numbers
/// wherever on the route an equal bridge on equal track stands (issue 12's twin test).
pub fn case_window(
    route: &curvebridge_track::Route,
    row: &InventoryRow,
    train_length_m: f64,
) -> Result<(curvebridge_track::Route, InventoryRow), curvebridge_track::TrackError> {
    let before = APPROACH_M + train_length_m + WINDOW_BEFORE_MARGIN_M;
    let (from, local_start) = if row.start_chainage_m > before {
        (row.start_chainage_m - before, before)
    } else {
        (0.0, row.start_chainage_m)
    };
    let length = local_start + row.length_m() + train_length_m + WINDOW_AFTER_MARGIN_M;
    let window = route.window(from, length)?;
    let local = InventoryRow {
        start_chainage_m: local_start,
        ..row.clone()
    };
    Ok((window, local))
}

/// The solver settings of every study case (the default settings with the study's
/// approach and settling lengths).
pub fn solver_settings() -> SolverSettings {
    SolverSettings {
        approach_m: APPROACH_M,
        vehicle_settle_m: VEHICLE_SETTLE_M,
        ..SolverSettings::default()
    }
}

/// The irregularity seeds of bridge `row_id`'s realisations under `config`.
pub fn realisation_seeds(config: &StudyConfig, row_id: &str) -> Vec<u64> {
    (0..config.irregularity_samples.max(1))
        .map(|k| match (config.irregularity_layout, k) {
            (IrregularityLayout::Abutment, k) => {
                bridge_seed(config.seed, &format!("campaign realisation {k}"))
            }
            (IrregularityLayout::Route, 0) => bridge_seed(config.seed, row_id),
            (IrregularityLayout::Route, k) => {
                bridge_seed(config.seed, &format!("{row_id} realisation {k}"))
            }
        })
        .collect()
}

/// Route chainage of the sample's x = 0 under bridge `row`.
pub fn irregularity_origin_m(layout: IrregularityLayout, row: &InventoryRow) -> f64 {
    match layout {
        IrregularityLayout::Abutment => row.start_chainage_m - ABUTMENT_SAMPLE_X_M,
        IrregularityLayout::Route => 0.0,
    }
}

/// The irregularity of `case` with phase seed `seed` (one of its realisations) on a route
/// of `route_length_m`; `None` without irregularity. The sample length is the route's
/// (at least), whatever the origin, so every bridge gets the same grid.
pub fn irregularity_params(
    case: &Case,
    seed: u64,
    route_length_m: f64,
) -> Option<IrregularityParams> {
    (case.irregularity_class > 0).then(|| IrregularityParams {
        origin_m: case.irregularity_origin_m,
        ..IrregularityParams::fra(case.irregularity_class, route_length_m, seed)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_realisation_for_every_bridge_laid_from_its_abutment() {
        // Definition (seed §2.2.2, one irregularity input): equal seeds for all bridges,
        // the abutment at the same sample coordinate.
        let c = StudyConfig::default();
        assert_eq!(realisation_seeds(&c, "B01"), realisation_seeds(&c, "B77"));
        let route = StudyConfig {
            irregularity_layout: IrregularityLayout::Route,
            irregularity_samples: 3,
            ..c.clone()
        };
        let (a, b) = (
            realisation_seeds(&route, "B01"),
            realisation_seeds(&route, "B02"),
        );
        assert_eq!(a.len(), 3);
        assert_eq!(a[0], bridge_seed(1, "B01"), "the former per-bridge seed");
        assert_ne!(a, b);
        let inv = crate::Inventory::embedded_default();
        let row = &inv.rows()[5];
        let x0 = row.start_chainage_m - irregularity_origin_m(IrregularityLayout::Abutment, row);
        assert_eq!(x0, ABUTMENT_SAMPLE_X_M);
        // At least 200 m fully developed before the abutment (fade 20 m at the run start).
        let s = solver_settings();
        assert!(s.approach_m - s.irregularity_fade_m >= 200.0);
        assert!(s.vehicle_settle_m > s.approach_m);
    }
}
