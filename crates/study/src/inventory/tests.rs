use super::generate::{GeneratorSettings, RouteGeometry, describe_place, generate};
use super::*;
use curvebridge_track::TrackPoint;

/// An analytic S-curve by curvature alone (positions are not needed to classify): tangent
/// 0–1000 m, clothoid 1000–1050 m to R = 400 m left, arc to 4500 m, reverse clothoid to
/// R = 500 m right over 40 m, arc to 8000 m, clothoid out over 60 m, tangent to 10000 m.
/// Cant follows curvature with 100 mm at R = 400 m.
struct AnalyticS;

fn analytic_curvature(s: f64) -> f64 {
    let (k1, k2) = (1.0 / 400.0, -1.0 / 500.0);
    let ramp = |s0: f64, l: f64, a: f64, b: f64| a + (b - a) * ((s - s0) / l);
    match s {
        s if s < 1000.0 => 0.0,
        s if s < 1050.0 => ramp(1000.0, 50.0, 0.0, k1),
        s if s < 4500.0 => k1,
        s if s < 4540.0 => ramp(4500.0, 40.0, k1, k2),
        s if s < 8000.0 => k2,
        s if s < 8060.0 => ramp(8000.0, 60.0, k2, 0.0),
        _ => 0.0,
    }
}

impl RouteGeometry for AnalyticS {
    fn length(&self) -> f64 {
        10000.0
    }
    fn point(&self, s: f64) -> TrackPoint {
        let curvature = analytic_curvature(s);
        TrackPoint {
            s,
            curvature,
            cant: (0.1 * curvature * 400.0 / 1.5).asin(),
            ..Default::default()
        }
    }
}

#[test]
fn embedded_default_has_80_valid_bridges_on_the_route() {
    // Reference: issue 7 — 80 bridges, spans from {16, 20, 24, 32} m, piers 5–30 m.
    let inv = Inventory::embedded_default();
    assert_eq!(inv.len(), 80);
    assert_eq!(inv.rows()[0].id, "B01");
    assert!(inv.find("B80").is_some());
    for r in inv.rows() {
        assert!(CATALOGUE_SPANS_M.contains(&r.span_m));
        assert_eq!(r.pier_heights_m.len(), r.n_spans - 1);
        assert!(r.pier_heights_m.iter().all(|h| (5.0..=30.0).contains(h)));
        assert!(r.start_chainage_m >= 0.0);
    }
}

#[test]
fn csv_round_trip_is_exact() {
    let inv = generate(&AnalyticS, &GeneratorSettings::default()).unwrap();
    let back = Inventory::from_csv_str(&inv.to_csv_string(), "round trip").unwrap();
    assert_eq!(inv, back);
}

#[test]
fn generator_is_deterministic_and_seed_sensitive() {
    let a = generate(&AnalyticS, &GeneratorSettings::default()).unwrap();
    let b = generate(&AnalyticS, &GeneratorSettings::default()).unwrap();
    let c = generate(
        &AnalyticS,
        &GeneratorSettings {
            seed: 1,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(a, b);
    assert_ne!(a, c);
}

#[test]
fn generated_bridges_fit_the_route_with_gaps_and_spread() {
    let s = GeneratorSettings::default();
    let inv = generate(&AnalyticS, &s).unwrap();
    let rows = inv.rows();
    // Every bridge on the curved part (1000–8060 m), with gaps.
    assert!(rows[0].start_chainage_m >= 1000.0);
    assert!(rows.last().unwrap().end_chainage_m() <= 8060.0 + 1e-6);
    assert!(rows.iter().all(|r| r.alignment != AlignmentKind::Tangent));
    for w in rows.windows(2) {
        assert!(w[1].start_chainage_m - w[0].end_chainage_m() >= s.min_gap_m - 0.1);
    }
    // Realistic spread: every span length and 2–5 spans occur (every bridge has a pier);
    // piers cover most of 5–30 m.
    for span in CATALOGUE_SPANS_M {
        assert!(rows.iter().any(|r| r.span_m == span), "no {span} m span");
    }
    for n in 2..=5 {
        assert!(rows.iter().any(|r| r.n_spans == n), "no {n}-span bridge");
    }
    assert!(rows.iter().all(|r| r.n_spans >= 2), "a bridge without pier");
    let heights: Vec<f64> = rows.iter().flat_map(|r| r.pier_heights_m.clone()).collect();
    let lo = heights.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = heights.iter().copied().fold(0.0, f64::max);
    assert!(lo < 12.0 && hi > 22.0, "pier heights {lo}..{hi}");
}

#[test]
fn place_classification_on_the_analytic_s_curve() {
    // Reference: the analytic curvature above (R = 400 m left arc, R = 500 m right arc).
    let on_arc = describe_place(&AnalyticS, 1500.0, 1572.0);
    assert_eq!(on_arc.alignment, AlignmentKind::Arc);
    assert_eq!(on_arc.radius_m, Some(400.0));
    assert_eq!(on_arc.hand, CurveHand::Left);
    assert!((on_arc.cant_mm - 100.0).abs() < 0.05);
    let right = describe_place(&AnalyticS, 5000.0, 5032.0);
    assert_eq!(
        (right.alignment, right.radius_m, right.hand),
        (AlignmentKind::Arc, Some(500.0), CurveHand::Right)
    );
    assert!((right.cant_mm + 80.0).abs() < 0.05);
    let straight = describe_place(&AnalyticS, 200.0, 264.0);
    assert_eq!(
        (straight.alignment, straight.radius_m, straight.hand),
        (AlignmentKind::Tangent, None, CurveHand::None)
    );
    assert_eq!(straight.cant_mm, 0.0);
    let across = describe_place(&AnalyticS, 990.0, 1014.0);
    assert_eq!(across.alignment, AlignmentKind::Transition);
}

#[test]
fn a_route_too_short_is_a_clear_error() {
    struct Short;
    impl RouteGeometry for Short {
        fn length(&self) -> f64 {
            1000.0
        }
        fn point(&self, s: f64) -> TrackPoint {
            TrackPoint {
                s,
                ..Default::default()
            }
        }
    }
    let e = generate(&Short, &GeneratorSettings::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("too short") && e.contains("80 bridges"), "{e}");
}

#[test]
fn to_spec_carries_the_design_fields() {
    let inv = Inventory::embedded_default();
    let r = inv.rows().iter().find(|r| r.n_spans >= 2).unwrap();
    let spec = r.to_spec();
    assert_eq!(spec.id, r.id);
    assert_eq!(spec.n_spans, r.n_spans);
    assert_eq!(spec.span_m, r.span_m);
    assert_eq!(spec.pier_heights_m, r.pier_heights_m);
    assert_eq!(spec.start_chainage_m, r.start_chainage_m);
    assert_eq!(
        (spec.girder_b2_m, spec.pier_b2_m, spec.delta_h_m),
        (r.girder_b2_m, r.pier_b2_m, r.delta_h_m)
    );
}

const HEADER: &str = "id,start_chainage_m,n_spans,span_m,pier_heights_m,pier_type,girder_b2_m,pier_b2_m,delta_h_m,radius_m,hand,cant_mm,alignment";
const GOOD: &str = "A1,200,2,24,12.5,round_ended_solid,1.8,1.8,1.0,400,left,100,arc";

fn parse_with(second_row: &str) -> String {
    let text = format!("{HEADER}\n{GOOD}\n{second_row}\n");
    Inventory::from_csv_str(&text, "my.csv")
        .unwrap_err()
        .to_string()
}

#[test]
fn bad_rows_name_file_line_and_column() {
    let cases = [
        (
            "A2,300,2,25,12,round_ended_solid,1.8,1.8,1,400,left,100,arc",
            "column span_m",
        ),
        (
            "A2,300,3,24,12,round_ended_solid,1.8,1.8,1,400,left,100,arc",
            "column pier_heights_m",
        ),
        (
            "A2,300,2,24,12;x,round_ended_solid,1.8,1.8,1,400,left,100,arc",
            "column pier_heights_m",
        ),
        (
            "A2,300,two,24,12,round_ended_solid,1.8,1.8,1,400,left,100,arc",
            "column n_spans",
        ),
        (
            "A2,300,2,24,12,lattice,1.8,1.8,1,400,left,100,arc",
            "column pier_type",
        ),
        (
            "A2,300,2,24,12,round_ended_solid,1.8,-1,1,400,left,100,arc",
            "column pier_b2_m",
        ),
        (
            "A2,300,2,24,12,round_ended_solid,1.8,1.8,1,-400,left,100,arc",
            "column radius_m",
        ),
        (
            "A2,300,2,24,12,round_ended_solid,1.8,1.8,1,400,left,100,spiral",
            "column alignment",
        ),
        (
            "A 2,300,2,24,12,round_ended_solid,1.8,1.8,1,400,left,100,arc",
            "column id",
        ),
    ];
    for (row, column) in cases {
        let e = parse_with(row);
        assert!(
            e.starts_with("my.csv: line 3") && e.contains(column),
            "{row} → {e}"
        );
    }
}

#[test]
fn duplicate_ids_and_overlaps_are_errors() {
    let dup = parse_with("A1,300,2,24,12,round_ended_solid,1.8,1.8,1,400,left,100,arc");
    assert!(dup.contains("\"A1\" appears twice"), "{dup}");
    let overlap = parse_with("A2,230,1,16,,round_ended_solid,1.8,1.8,1,,none,0,tangent");
    assert!(
        overlap.contains("overlap") && overlap.contains("A2"),
        "{overlap}"
    );
}

#[test]
fn get_lists_valid_ids_when_missing() {
    let e = Inventory::embedded_default()
        .get("Z9")
        .unwrap_err()
        .to_string();
    assert!(e.contains("Z9") && e.contains("B01"), "{e}");
}

#[test]
fn embedded_inventory_is_the_generator_output_on_the_embedded_route() {
    // Reproducibility: `curvebridge inventory` (seed 2024) on the embedded S-curve gives
    // exactly the embedded file; every bridge sits on the curves (seed §2.2.1: bridges
    // "situated on small-radius reverse curves") and has a pier.
    let route = curvebridge_track::Route::embedded_default();
    let generated = generate(&route, &GeneratorSettings::default()).unwrap();
    assert_eq!(generated, Inventory::embedded_default());
    assert_eq!(generated.to_csv_string(), EMBEDDED_INVENTORY_CSV);
    let curved = generated
        .rows()
        .iter()
        .filter(|r| r.alignment != AlignmentKind::Tangent)
        .count();
    assert_eq!(curved, 80, "{curved} of 80 on curves");
    assert!(generated.rows().iter().all(|r| r.n_spans >= 2));
    for r in generated.rows() {
        let (kind, _) = route.element_at(r.start_chainage_m + 0.5 * r.length_m());
        if r.alignment == AlignmentKind::Arc {
            assert_eq!(kind, curvebridge_track::route::ElementKind::Arc, "{}", r.id);
        }
    }
}

#[test]
fn delta_h_is_the_pile_group_fixity_depth_in_the_table1_soil_tol_0_05_m() {
    // Reference: Δh = 1.8 T, T = (EI/(m·b₀))^{1/5} (m method, Davisson & Robinson), for the
    // 1.25 m piles of 16–24 m spans: 5.40 m (m = 10 MN/m⁴) and 3.56 m (80 MN/m⁴), computed
    // by hand from EI = 3.60e9 N·m², b₀ = 1.477 m; the campaign's one soil is the seed
    // Table 1 calibration, m = 45 MN/m⁴, so Δh depends on the pier type (the span) only.
    assert!((generate::fixity_depth_m(24.0, 10e6) - 5.40).abs() < 0.01);
    assert!((generate::fixity_depth_m(24.0, 80e6) - 3.56).abs() < 0.01);
    let s = GeneratorSettings::default();
    assert_eq!(
        s.soil_m_range_n_per_m4,
        (
            generate::TABLE1_SOIL_M_N_PER_M4,
            generate::TABLE1_SOIL_M_N_PER_M4
        )
    );
    let inv = generate(&AnalyticS, &s).unwrap();
    for r in inv.rows() {
        let want = generate::fixity_depth_m(r.span_m, generate::TABLE1_SOIL_M_N_PER_M4);
        assert!(
            (r.delta_h_m - want).abs() <= 0.05 + 1e-9,
            "{}: Δh {} ≠ {want:.2}",
            r.id,
            r.delta_h_m
        );
        assert_eq!(r.pier_b2_m, generate::pier_width_m(r.span_m), "{}", r.id);
    }
}

#[test]
fn inventory_piers_of_the_tested_10_to_15_m_class_have_a_median_within_15_percent_of_the_measured_3_6_hz()
 {
    // Seed §2.2.1: first lateral frequency 3.6 Hz measured on one pier of the line (height
    // and spans not given). One measurement says what a typical pier of the line does, so
    // the check is the median of the embedded inventory's bridges whose tallest pier is
    // 10–15 m (on their pile groups in the campaign's Table 1 soil); single bridges spread
    // with height and deck mass (3.0–4.4 Hz). The Table 1 bridges themselves are checked
    // to 10 % in the bridge crate (3.68 Hz).
    let route = curvebridge_track::Route::embedded_default();
    let settings = curvebridge_bridge::ModalSettings::default();
    let mut f: Vec<f64> = Vec::new();
    for r in Inventory::embedded_default().rows() {
        let h = r.pier_heights_m.iter().copied().fold(0.0, f64::max);
        if !(10.0..15.0).contains(&h) {
            continue;
        }
        f.push(
            curvebridge_bridge::design_features(&r.to_spec(), &route, &settings, 60.0)
                .unwrap()
                .get("pier_lateral_f1_hz")
                .unwrap(),
        );
    }
    assert!(f.len() >= 4, "{}", f.len());
    f.sort_by(f64::total_cmp);
    let median = 0.5 * (f[(f.len() - 1) / 2] + f[f.len() / 2]);
    assert!(
        (median - 3.6).abs() < 0.15 * 3.6,
        "median {median} Hz of {f:?}"
    );
}
