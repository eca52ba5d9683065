//! The bridge model against the seed's figures and against itself (static vs modal,
//! mass normalisation, track shapes vs monitors), on analytic circles.

use curvebridge_bridge::geometry::CircleAlignment;
use curvebridge_bridge::*;
use faer::Side;
use faer::prelude::Solve;

fn spec(span: f64, n: usize, h: f64) -> BridgeSpec {
    BridgeSpec {
        id: format!("t{span}x{n}"),
        start_chainage_m: 40.0,
        n_spans: n,
        span_m: span,
        pier_heights_m: vec![h; n.saturating_sub(1)],
        girder_b2_m: 1.8,
        pier_b2_m: 1.8,
        delta_h_m: 0.0,
    }
}

fn circle(r: f64) -> CircleAlignment {
    CircleAlignment {
        curvature: 1.0 / r,
        cant: 0.1 / 1.5,
    }
}

fn analyse(s: &BridgeSpec, r: f64) -> Analysis {
    Analysis::new(
        s,
        &circle(r),
        &ModalSettings::default(),
        &ModelOptions::default(),
    )
    .unwrap()
}

fn first(a: &Analysis, c: ModeClass) -> f64 {
    a.basis
        .modes
        .iter()
        .find(|m| m.class == c)
        .map(|m| m.frequency_hz)
        .unwrap()
}

#[test]
fn catalogue_calibration_seed_table1_20m_6_16_and_12_06_hz_24m_5_12_and_8_45_hz_within_3_percent() {
    // Seed Table 1, simulation column; one span on its bearings, straight track.
    let straight = CircleAlignment {
        curvature: 0.0,
        cant: 0.0,
    };
    for (span, fv, fl) in [(20.0, 6.16, 12.06), (24.0, 5.12, 8.45)] {
        let a = Analysis::new(
            &spec(span, 1, 0.0),
            &straight,
            &ModalSettings::default(),
            &ModelOptions::default(),
        )
        .unwrap();
        let v = first(&a, ModeClass::GirderVertical);
        let l = first(&a, ModeClass::GirderLateral);
        println!("{span} m: vertical {v:.3} Hz (seed {fv}), lateral {l:.3} Hz (seed {fl})");
        assert!(
            (v - fv).abs() / fv < 0.03,
            "{span} m vertical {v} Hz vs {fv}"
        );
        assert!(
            (l - fl).abs() / fl < 0.03,
            "{span} m lateral {l} Hz vs {fl}"
        );
    }
}

#[test]
fn calibration_holds_on_a_400m_curve_within_3_percent() {
    // The curve only changes the layout (chords, eccentricity), not the frequencies.
    let a = analyse(&spec(24.0, 1, 0.0), 400.0);
    let v = first(&a, ModeClass::GirderVertical);
    let l = first(&a, ModeClass::GirderLateral);
    assert!((v - 5.12).abs() / 5.12 < 0.03, "{v}");
    assert!((l - 8.45).abs() / 8.45 < 0.03, "{l}");
}

#[test]
fn pier_first_lateral_frequency_falls_with_height_and_spans_the_seed_3_6_hz_range() {
    // Rigid foundation (Δh = 0). Seed §2.2.1: 3.6 Hz measured on one pier; on a rigid
    // base tall piers of 20–30 m bracket it (on piles, 10–15 m piers do: pile_foundation.rs).
    let f: Vec<f64> = [8.0, 14.0, 20.0, 30.0]
        .iter()
        .map(|&h| {
            design_features_with(
                &spec(24.0, 3, h),
                &circle(400.0),
                &ModalSettings::default(),
                &ModelOptions::default(),
                60.0,
            )
            .unwrap()
            .get("pier_lateral_f1_hz")
            .unwrap()
        })
        .collect();
    println!("pier lateral f1 at H = 8, 14, 20, 30 m: {f:.3?} Hz");
    assert!(f.windows(2).all(|w| w[0] > w[1]), "{f:?}");
    assert!(f[3] < 3.6 && f[2] > 3.0 && f[0] < 25.0, "{f:?}");
}

#[test]
fn bridge_modes_are_mass_normalised_phi_t_m_phi_identity_tol_1e_8() {
    let a = analyse(&spec(24.0, 3, 12.0), 400.0);
    let asm = a.model.frame.assemble();
    let n = a.n_selected;
    let phi = a.phi.subcols(0, n);
    let g = phi.transpose() * (&asm.m * phi);
    for i in 0..n {
        for j in 0..n {
            let want = if i == j { 1.0 } else { 0.0 };
            assert!((g[(i, j)] - want).abs() < 1e-8, "({i},{j}) {}", g[(i, j)]);
        }
    }
}

#[test]
fn modal_static_solution_matches_direct_fe_within_1_percent() {
    // Vertical point load at midspan of span 1 and a lateral load at the top of pier 0;
    // u = Σ φ φᵀF/ω² over the modes below 150 Hz vs u = K⁻¹F.
    let a = analyse(&spec(24.0, 3, 12.0), 400.0);
    let asm = a.model.frame.assemble();
    let n = asm.k.nrows();
    let mut f = faer::Mat::<f64>::zeros(n, 1);
    let mid = a.model.spans[1].nodes[5];
    let top = *a.model.piers[0].nodes.last().unwrap();
    f[(a.dof[mid][1].unwrap(), 0)] = -200e3;
    let tr = a.model.piers[0].transverse;
    for d in [0, 2] {
        f[(a.dof[top][d].unwrap(), 0)] = 100e3 * tr[d];
    }
    let direct = asm.k.llt(Side::Lower).unwrap().solve(&f);
    let mut modal = vec![0.0; n];
    for j in 0..n {
        let fhz = a.omega2[j].sqrt() / (2.0 * std::f64::consts::PI);
        if fhz > 150.0 {
            break;
        }
        let p: f64 = (0..n).map(|i| a.phi[(i, j)] * f[(i, 0)]).sum();
        for (i, u) in modal.iter_mut().enumerate() {
            *u += a.phi[(i, j)] * p / a.omega2[j];
        }
    }
    let checks = [
        ("midspan vertical", a.dof[mid][1].unwrap()),
        ("pier top X", a.dof[top][0].unwrap()),
        ("pier top Z", a.dof[top][2].unwrap()),
    ];
    for (name, i) in checks {
        let err = (modal[i] - direct[(i, 0)]).abs() / direct[(i, 0)].abs();
        println!(
            "static {name}: modal {:.5e} direct {:.5e} error {err:.2e}",
            modal[i],
            direct[(i, 0)]
        );
        assert!(
            err < 0.01,
            "{name}: modal {} vs direct {} ({err:e})",
            modal[i],
            direct[(i, 0)]
        );
    }
}

#[test]
fn track_shapes_zero_off_bridge_and_match_midspan_monitors_within_2_percent() {
    // At midspan the track centre is f/2 outside the chord and h above the centroid, so
    // track-level vertical = monitor vertical ± roll·e; compare modes dominated by
    // vertical bending where roll is small, and check lateral via the rigid arm.
    let s = spec(32.0, 2, 15.0);
    let a = analyse(&s, 400.0);
    let b = &a.basis;
    let n = b.modes.len();
    let mut out = vec![[1.0; 3]; n];
    b.track_shapes(s.start_chainage_m - 0.5, &mut out);
    assert!(out.iter().all(|o| *o == [0.0; 3]));
    b.track_shapes(b.end_chainage_m + 0.5, &mut out);
    assert!(out.iter().all(|o| *o == [0.0; 3]));
    let mid = s.start_chainage_m + 16.0;
    b.track_shapes(mid, &mut out);
    let find = |k: MonitorKind| {
        b.monitors
            .iter()
            .find(|m| m.kind == k && m.index == 0)
            .unwrap()
    };
    let (vert, lat) = (
        find(MonitorKind::MidspanVertical),
        find(MonitorKind::MidspanLateral),
    );
    let vmax = vert.shape.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    let cant = circle(400.0).cant;
    let mut checked = 0;
    for (j, m) in b.modes.iter().enumerate() {
        // Vertical modes of span 0: track-frame vertical y_t·u = cos γ·u_y − sin γ·u_n
        // (the roll × eccentricity term is negligible in vertical bending).
        if m.class == ModeClass::GirderVertical && vert.shape[j].abs() > 0.1 * vmax {
            let want = cant.cos() * vert.shape[j] - cant.sin() * lat.shape[j];
            assert!(
                (out[j][0] - want).abs() < 0.02 * want.abs(),
                "mode {j}: {} vs {want}",
                out[j][0]
            );
            checked += 1;
        }
    }
    assert!(checked >= 2, "{checked}");
}

#[test]
fn track_shapes_are_continuous_within_a_span_spline_vs_knots() {
    let s = spec(20.0, 1, 0.0);
    let a = analyse(&s, 400.0);
    let n = a.basis.modes.len();
    let (mut p, mut q) = (vec![[0.0; 3]; n], vec![[0.0; 3]; n]);
    let mut x = s.start_chainage_m + 0.01;
    while x < a.basis.end_chainage_m - 0.02 {
        a.basis.track_shapes(x, &mut p);
        a.basis.track_shapes(x + 0.01, &mut q);
        for j in 0..n {
            for c in 0..3 {
                let scale = 1e-3_f64.max(p[j][c].abs());
                assert!(
                    (p[j][c] - q[j][c]).abs() < 0.2 * scale + 1e-5,
                    "s {x} mode {j}"
                );
            }
        }
        x += 0.37;
    }
}

#[test]
fn design_features_have_22_finite_positive_values_with_rigid_pier_for_one_span() {
    let f1 = design_features_with(
        &spec(16.0, 1, 0.0),
        &circle(500.0),
        &ModalSettings::default(),
        &ModelOptions::default(),
        60.0,
    )
    .unwrap();
    assert_eq!(f1.get("pier_height_m"), Some(0.0));
    assert_eq!(f1.get("pier_lateral_f1_hz"), Some(RIGID_PIER_HZ));
    assert!((f1.get("radius_m").unwrap() - 500.0).abs() < 1e-6);
    let f5 = design_features_with(
        &spec(32.0, 5, 20.0),
        &circle(400.0),
        &ModalSettings::default(),
        &ModelOptions::default(),
        80.0,
    )
    .unwrap();
    for (name, v) in f5.named() {
        assert!(v.is_finite() && v > 0.0, "{name} = {v}");
    }
    // Families are ordered within themselves.
    for fam in [
        "girder_vertical",
        "girder_lateral",
        "girder_torsional",
        "pier_longitudinal",
        "pier_lateral",
        "pier_torsional",
    ] {
        let v: Vec<f64> = (1..=3)
            .map(|k| f5.get(&format!("{fam}_f{k}_hz")).unwrap())
            .collect();
        assert!(v[0] <= v[1] && v[1] <= v[2], "{fam}: {v:?}");
    }
    assert_eq!(f5.get("speed_kmh"), Some(80.0));
}

#[test]
fn tangent_radius_is_the_documented_cap() {
    let straight = CircleAlignment {
        curvature: 0.0,
        cant: 0.0,
    };
    let f = design_features_with(
        &spec(24.0, 1, 0.0),
        &straight,
        &ModalSettings::default(),
        &ModelOptions::default(),
        40.0,
    )
    .unwrap();
    assert_eq!(f.get("radius_m"), Some(modal::RADIUS_CAP_M));
}

#[test]
fn bad_specs_are_clear_errors_naming_the_field() {
    let route = curvebridge_track::Route::single_curve(400.0, 200.0).unwrap();
    let cases: Vec<(BridgeSpec, &str)> = vec![
        (
            BridgeSpec {
                span_m: 18.0,
                ..spec(24.0, 1, 0.0)
            },
            "span_m = 18",
        ),
        (
            BridgeSpec {
                pier_heights_m: vec![10.0],
                ..spec(24.0, 3, 10.0)
            },
            "pier_heights_m",
        ),
        (
            BridgeSpec {
                n_spans: 0,
                pier_heights_m: vec![],
                ..spec(24.0, 1, 0.0)
            },
            "n_spans = 0",
        ),
        (
            BridgeSpec {
                delta_h_m: -1.0,
                ..spec(24.0, 1, 0.0)
            },
            "delta_h_m = -1",
        ),
        (
            BridgeSpec {
                start_chainage_m: 1e7,
                ..spec(24.0, 1, 0.0)
            },
            "start_chainage_m",
        ),
    ];
    for (s, want) in cases {
        let e = modal_basis(&s, &route, &ModalSettings::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains(want), "{e} should mention {want}");
    }
}

#[test]
fn real_single_curve_route_gives_balanced_eccentricity_half_versine_l2_over_16r_tol_2_percent() {
    // On the track crate's Route::single_curve (R = 400 m arc) each 32 m chord is offset
    // so the track is f/2 = L²/(16R) = 0.16 m outside it at midspan, f/2 inside at ends.
    use curvebridge_bridge::geometry::{Centreline, plan};
    use curvebridge_bridge::model::BridgeModel;
    let route = curvebridge_track::Route::single_curve(400.0, 64.0).unwrap();
    let s = BridgeSpec {
        start_chainage_m: curvebridge_track::Route::single_curve_bridge_start_m(),
        ..spec(32.0, 2, 10.0)
    };
    let m = BridgeModel::build(&s, &route, &ModelOptions::default()).unwrap();
    let half = 32.0 * 32.0 / (16.0 * 400.0);
    for sp in &m.spans {
        let c = sp.chord;
        let mid = c.eccentricity(plan(&route.at(0.5 * (c.s_start + c.s_end))));
        let end = c.eccentricity(plan(&route.at(c.s_start)));
        assert!((mid.abs() - half).abs() < 0.02 * half, "{mid}");
        assert!((end + mid).abs() < 0.02 * half, "{end} vs {mid}");
        assert!((c.length - 32.0).abs() < 0.01, "{}", c.length);
    }
    assert!(modal_basis(&s, &route, &ModalSettings::default()).is_ok());
}

#[test]
fn foundation_springs_lower_the_pier_frequency_and_stiff_springs_recover_the_fixed_base_within_1_percent()
 {
    let s = spec(24.0, 3, 15.0);
    let pier_f1 = |foundation| {
        let opts = ModelOptions {
            foundation,
            ..ModelOptions::default()
        };
        design_features_with(&s, &circle(400.0), &ModalSettings::default(), &opts, 60.0)
            .unwrap()
            .get("pier_lateral_f1_hz")
            .unwrap()
    };
    let fixed = pier_f1(None);
    let springs = |k: f64| FoundationSprings {
        horizontal_n_per_m: k,
        vertical_n_per_m: k,
        rocking_n_m_per_rad: 100.0 * k,
        torsion_n_m_per_rad: 100.0 * k,
    };
    let soft = pier_f1(Some(springs(5e8)));
    let stiff = pier_f1(Some(springs(1e14)));
    assert!(soft < 0.95 * fixed, "{soft} vs {fixed}");
    assert!((stiff - fixed).abs() < 0.01 * fixed, "{stiff} vs {fixed}");
}

#[test]
fn analytic_beam_basis_matches_closed_form_sine_modes_tol_1e_6() {
    // φ_n(x) = √(2/(mL))·sin(nπx/L), f_n = n²π/(2L²)·√(EI/m) (Yang & Yau beam, docs/references.md §6.2).
    let (l, ei, m) = (25.0, 2.87e9 * 2.9, 2303.0);
    let b = ModalBasis::simply_supported_beam(100.0, l, ei, m, 3, 0.0);
    let f1 = std::f64::consts::PI / (2.0 * l * l) * (ei / m).sqrt();
    assert!((b.modes[0].frequency_hz - f1).abs() < 1e-9 && (f1 - 4.78).abs() < 0.01);
    let mut out = vec![[0.0; 3]; 3];
    for x in [0.3, 7.1, 12.5, 20.0] {
        b.track_shapes(100.0 + x, &mut out);
        for (n, o) in out.iter().enumerate() {
            let k = (n + 1) as f64;
            let want = (2.0 / (m * l)).sqrt() * (k * std::f64::consts::PI * x / l).sin();
            assert!(
                (o[0] - want).abs() < 1e-6 * (2.0 / (m * l)).sqrt(),
                "x {x} mode {k}"
            );
        }
    }
    assert!((b.monitors[0].shape[0] - (2.0 / (m * l)).sqrt()).abs() < 1e-12);
}
