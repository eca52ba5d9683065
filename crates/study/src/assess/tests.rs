use super::*;
use crate::inventory::{AlignmentKind, CurveHand, PierType};

fn row(span_m: f64, piers: Vec<f64>) -> InventoryRow {
    InventoryRow {
        id: "T1".into(),
        start_chainage_m: 100.0,
        n_spans: piers.len() + 1,
        span_m,
        pier_heights_m: piers,
        pier_type: PierType::RoundEndedSolid,
        girder_b2_m: 1.8,
        pier_b2_m: 1.8,
        delta_h_m: 0.0,
        radius_m: Some(400.0),
        hand: CurveHand::Left,
        cant_mm: 100.0,
        alignment: AlignmentKind::Arc,
    }
}

fn peak(kind: &str, index: usize, max: f64, min: f64) -> Peak {
    Peak {
        name: format!("{kind}[{index}]"),
        index,
        max,
        min,
    }
}

fn sim(
    span_disp: &[(f64, f64)],
    pier_disp: &[(f64, f64)],
    lat_acc: f64,
    vert_acc: f64,
) -> Responses {
    let per_span = |kind: &str, f: &dyn Fn(usize) -> (f64, f64)| {
        (0..span_disp.len())
            .map(|i| {
                let (a, b) = f(i);
                peak(kind, i, a, b)
            })
            .collect::<Vec<_>>()
    };
    Responses {
        midspan_lateral_disp: per_span("midspan_lateral", &|i| span_disp[i]),
        midspan_lateral_acc: per_span("midspan_lateral", &|_| (lat_acc, -0.5 * lat_acc)),
        midspan_vertical_acc: per_span("midspan_vertical", &|_| (0.5 * vert_acc, -vert_acc)),
        pier_top_lateral_disp: pier_disp
            .iter()
            .enumerate()
            .map(|(i, &(a, b))| peak("pier_top", i, a, b))
            .collect(),
        steps: 1,
        wall_time_s: 0.0,
    }
}

#[test]
fn limits_match_physics_md_section_7_hand_values() {
    // Reference: docs/references.md §7 evaluated limits (B2 = 1.8 m), to 1e-3 mm.
    assert!((midspan_lateral_limit_mm(24.0, 1.8) - 1.905).abs() < 1e-3);
    assert!((midspan_lateral_limit_mm(16.0, 1.8) - 1.270).abs() < 1e-3);
    assert!((midspan_lateral_limit_mm(32.0, 1.8) - 2.540).abs() < 1e-3);
    assert!((pier_top_lateral_limit_mm(20.0, 0.0, 1.8) - 2.422).abs() < 1e-3);
    assert!((pier_top_lateral_limit_mm(5.0, 0.0, 1.8) - 0.339).abs() < 1e-3);
    assert!((pier_top_lateral_limit_mm(30.0, 0.0, 1.8) - 5.200).abs() < 1e-3);
    // Δh adds to H: (18 + 2)² / 180 + 0.2 = 2.422.
    assert!((pier_top_lateral_limit_mm(18.0, 2.0, 1.8) - 2.422).abs() < 1e-3);
}

#[test]
fn levels_band_by_tenths_and_cap_at_10() {
    // Reference: level = min(10, ⌊10·r⌋), hand values.
    assert_eq!(level_of(0.0), 0);
    assert_eq!(level_of(0.099), 0);
    assert_eq!(level_of(0.85), 8);
    assert_eq!(level_of(0.7), 7);
    assert_eq!(level_of(0.1 + 0.2), 3); // 0.30000000000000004
    assert_eq!(level_of(0.6999999999999999), 7); // edge noise absorbed
    assert_eq!(level_of(0.999), 9);
    assert_eq!(level_of(1.0), 10);
    assert_eq!(level_of(2.7), 10);
}

#[test]
fn amplitude_rules() {
    // Record from −1 to +3 mm: single amplitude 2 mm, max |u| 3 mm.
    assert_eq!(AmplitudeRule::HalfPeakToPeak.amplitude(3.0, -1.0), 2.0);
    assert_eq!(AmplitudeRule::MaxAbs.amplitude(3.0, -1.0), 3.0);
    assert_eq!(AmplitudeRule::MaxAbs.amplitude(0.5, -4.0), 4.0);
}

#[test]
fn hand_computed_case_governed_by_pier_top() {
    // 2 × 24 m, pier H = 20 m, Δh = 0, B2 = 1.8: limits 1.905 mm and 2.422 mm.
    // Span 0: −0.2…+1.0 mm → 0.6 mm single amplitude (ratio 0.315), span 1: 0.4 mm.
    // Pier 0: −0.5…+3.5 mm → 2.0 mm (ratio 0.8257); accelerations 0.7 and 1.4 m/s²
    // (ratios 0.5 and 0.4). Max ratio 0.8257 → level 8, pier-top governs.
    let r = row(24.0, vec![20.0]);
    let s = sim(
        &[(1.0e-3, -0.2e-3), (0.5e-3, -0.3e-3)],
        &[(3.5e-3, -0.5e-3)],
        0.7,
        1.4,
    );
    let a = assess(&r, &s, AmplitudeRule::HalfPeakToPeak).unwrap();
    assert!((a.midspan_lateral_disp.checked_mm - 0.6).abs() < 1e-12);
    assert_eq!(a.midspan_lateral_disp.index, 0);
    assert!((a.midspan_lateral_disp.max_abs_mm - 1.0).abs() < 1e-12);
    assert!((a.ratios[0] - 0.6 / (24.0 / 12.6)).abs() < 1e-12);
    let p = a.pier_top_lateral_disp.unwrap();
    assert!((p.checked_mm - 2.0).abs() < 1e-12 && (p.max_abs_mm - 3.5).abs() < 1e-12);
    assert!((a.ratios[1] - 2.0 / (400.0 / 180.0 + 0.2)).abs() < 1e-12);
    assert!((a.ratios[2] - 0.5).abs() < 1e-12 && (a.ratios[3] - 0.4).abs() < 1e-12);
    assert_eq!(a.governing, Check::PierTopLateralDisp);
    assert_eq!(a.level, 8);
    assert_eq!(a.max_ratio, a.ratios[1]);

    // The seed's reading (max |u|) makes the pier exceed: 3.5 / 2.422 = 1.445 → level 10.
    let b = assess(&r, &s, AmplitudeRule::MaxAbs).unwrap();
    assert!((b.ratios[1] - 3.5 / (400.0 / 180.0 + 0.2)).abs() < 1e-12);
    assert_eq!(b.level, 10);
}

#[test]
fn tallest_ratio_not_tallest_displacement_governs_among_piers() {
    // Pier 0: H = 5 m (limit 0.339 mm), 0.3 mm → 0.885; pier 1: H = 30 m (5.2 mm), 2 mm → 0.385.
    let r = row(20.0, vec![5.0, 30.0]);
    let s = sim(
        &[(0.1e-3, -0.1e-3); 3],
        &[(0.3e-3, -0.3e-3), (2.0e-3, -2.0e-3)],
        0.1,
        0.1,
    );
    let a = assess(&r, &s, AmplitudeRule::HalfPeakToPeak).unwrap();
    let p = a.pier_top_lateral_disp.unwrap();
    assert_eq!(p.index, 0);
    assert!((p.ratio - 0.3 / (25.0 / 180.0 + 0.2)).abs() < 1e-12);
}

#[test]
fn single_span_has_no_pier_check_and_acceleration_can_govern() {
    let r = row(32.0, vec![]);
    let s = sim(&[(0.2e-3, -0.2e-3)], &[], 1.5, 1.0);
    let a = assess(&r, &s, AmplitudeRule::HalfPeakToPeak).unwrap();
    assert!(a.pier_top_lateral_disp.is_none());
    assert_eq!(a.ratios[1], 0.0);
    assert_eq!(a.governing, Check::LateralAcc);
    assert!((a.max_ratio - 1.5 / 1.4).abs() < 1e-12);
    assert_eq!(a.level, 10);
}

#[test]
fn non_finite_or_mismatched_responses_are_errors() {
    let r = row(24.0, vec![20.0]);
    let bad = sim(&[(f64::NAN, 0.0)], &[(0.0, 0.0)], 0.1, 0.1);
    let e = assess(&r, &bad, AmplitudeRule::HalfPeakToPeak).unwrap_err();
    assert!(e.to_string().contains("not finite"), "{e}");
    let extra_pier = sim(&[(0.0, 0.0)], &[(0.0, 0.0), (0.0, 0.0)], 0.1, 0.1);
    let e = assess(&r, &extra_pier, AmplitudeRule::HalfPeakToPeak).unwrap_err();
    assert!(e.to_string().contains("names pier 1"), "{e}");
}
