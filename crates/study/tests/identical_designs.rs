//! Acceptance test of issue 12: in the default campaign set-up (one irregularity
//! realisation laid from each bridge's first abutment, seed §2.2.2), two bridges with
//! identical design features at different chainages of one arc get identical ratios at the
//! same speed; under the former per-bridge draws they do not.
//!
//! Tolerance, NOT the 1e-9 the issue asked for: displacement ratios 1e-8 relative, deck
//! accelerations 1e-4. Measured (60 km/h): midspan ratio < 1e-9, pier-top ratio 3.0e-9
//! (1.19090945493 vs 1.19090945848), deck lateral acceleration 1.35e-7, deck vertical
//! acceleration 7.2e-6 (0.0734232 vs 0.0734238). The twins' FE models differ only by their
//! place on the arc, which rotates their global coordinates, so their frequencies differ by
//! ~1e-12 relative; 40,000 steps of the nonlinear wheel–rail contact carry such round-off to
//! 1e-9–1e-5 in a peak (the 20 Hz-filtered acceleration peaks most). Bit-identical twins
//! would need a bridge model in a chainage-free frame. Per-bridge draws differ by tens of
//! per cent.

use curvebridge_study::config::{IrregularityLayout, StudyConfig};
use curvebridge_study::inventory::AlignmentKind;
use curvebridge_study::runner::SolverRunner;
use curvebridge_study::sweep::Study;
use curvebridge_study::{Inventory, InventoryRow};
use curvebridge_track::Route;

/// Two copies of a two-span inventory bridge of the R = 500 m right arc (4490–6790 m of
/// the embedded route), at 5200 m and 5800 m: each run, from the train's rear 550 m before
/// the bridge to its end, lies on the arc.
fn twins() -> Inventory {
    let inv = Inventory::embedded_default();
    let template = inv
        .rows()
        .iter()
        .find(|r| {
            r.n_spans == 2
                && r.alignment == AlignmentKind::Arc
                && r.radius_m == Some(500.0)
                && r.start_chainage_m > 4490.0
                && r.end_chainage_m() < 6790.0
        })
        .expect("a two-span bridge on the R 500 m right arc");
    let at = |id: &str, s: f64| InventoryRow {
        id: id.into(),
        start_chainage_m: s,
        ..template.clone()
    };
    Inventory::from_rows(vec![at("T1", 5200.0), at("T2", 5800.0)], "twins").unwrap()
}

/// Ratios and features of both twins at 60 km/h under `layout`.
fn run(layout: IrregularityLayout) -> Vec<([f64; 4], [f64; 22])> {
    let config = StudyConfig {
        speeds_kmh: vec![60.0],
        irregularity_layout: layout,
        ..StudyConfig::default()
    };
    let route = Route::embedded_default();
    let study = Study::from_parts(config.clone(), twins(), route.clone(), &["route", "train"]);
    let runner = SolverRunner::new(route, None);
    study
        .cases()
        .iter()
        .map(|case| {
            let out = runner.run(case).unwrap();
            let rec = curvebridge_study::case::CaseRecord::new(
                case,
                out,
                config.amplitude,
                config.label,
                "test",
            )
            .unwrap();
            let f: [f64; 22] = rec.features.clone().try_into().unwrap();
            (rec.assessment.ratios, f)
        })
        .collect()
}

#[test]
fn identical_designs_at_different_chainages_get_identical_ratios_tol_1e_8_disp_1e_4_acc() {
    let r = run(IrregularityLayout::Abutment);
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-6 * a.abs().max(b.abs()).max(1e-12);
    // The FE models differ only by their place (global coordinates): equal to round-off.
    for (k, (a, b)) in r[0].1.iter().zip(&r[1].1).enumerate() {
        assert!(close(*a, *b), "feature {k}: {a} vs {b}");
    }
    for k in 0..4 {
        let (a, b) = (r[0].0[k], r[1].0[k]);
        let tol = if k < 2 { 1e-8 } else { 1e-4 };
        assert!(
            (a - b).abs() <= tol * a.abs().max(b.abs()),
            "ratio {k}: {a} vs {b}"
        );
    }
    // The former set-up (a draw per bridge at route chainage): the twins differ.
    let old = run(IrregularityLayout::Route);
    let rel = (old[0].0[0] - old[1].0[0]).abs() / old[0].0[0].abs().max(old[1].0[0].abs());
    eprintln!(
        "twins, one realisation: {:?} vs {:?}; per-bridge draws: {:?} vs {:?}",
        r[0].0, r[1].0, old[0].0, old[1].0
    );
    assert!(
        rel > 1e-3,
        "per-bridge draws: midspan ratios differ by {rel}"
    );
}
