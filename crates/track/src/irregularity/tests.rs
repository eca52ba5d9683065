//! Validation of the irregularity generator.

use super::*;

fn channel(r: &RailIrregularity, c: usize) -> f64 {
    [r.profile, r.alignment, r.crosslevel][c]
}

/// Welch PSD of a 5 km sample within ±25 % of the FRA target spectrum (docs/references.md §2.1)
/// in every octave band inside the 1–50 m band, classes 1, 3, 5 and 6, all channels.
#[test]
fn welch_psd_within_25_percent_per_octave_classes_1_3_5_6() {
    let ds = 0.05;
    for class in [1u8, 3, 5, 6] {
        let p = IrregularityParams::fra(class, 5000.0, 7 + class as u64);
        let fra = FraClass::get(class).unwrap();
        let irr = Irregularity::generate(&p).unwrap();
        let n = (5000.0 / ds) as usize;
        let samples: Vec<RailIrregularity> = (0..n).map(|j| irr.at(j as f64 * ds)).collect();
        for (c, ch) in Channel::ALL.into_iter().enumerate() {
            let x: Vec<f64> = samples.iter().map(|r| channel(r, c)).collect();
            let psd = welch_psd(&x, ds, 1 << 15).unwrap();
            let (lo, hi) = (2.0 * PI / 50.0, 2.0 * PI / 1.0);
            let mut o_lo = lo;
            while o_lo * 2.0 <= hi * (1.0 + 1e-12) {
                let o_hi = o_lo * 2.0;
                let est = psd.band_power(o_lo, o_hi);
                let want = fra.band_variance(ch, o_lo, o_hi);
                let ratio = est / want;
                assert!(
                    (ratio - 1.0).abs() < 0.25,
                    "class {class} {ch:?} octave {o_lo:.3}-{o_hi:.3} rad/m: ratio {ratio:.3}"
                );
                o_lo = o_hi;
            }
        }
    }
}

/// Over one full period the sample variance equals the closed-form band variance
/// (docs/references.md §2.3) to 1e-9 relative: the a_k = √(2σ_k²) convention, not √(4…) or √(…).
#[test]
fn full_period_variance_equals_closed_form_tol_1e9() {
    let s = Sampling {
        fade_m: 0.0,
        ..Sampling::default()
    };
    for class in [1u8, 5, 6] {
        let p = IrregularityParams::fra(class, 3000.0, 3);
        let irr = Irregularity::generate_with(&p, &s).unwrap();
        let g = irr.grid.as_ref().unwrap();
        let target = p.target_rms().unwrap();
        for c in 0..3 {
            let var =
                g.nodes.iter().map(|v| v[2 * c] * v[2 * c]).sum::<f64>() / g.nodes.len() as f64;
            let rel = (var - target[c] * target[c]).abs() / (target[c] * target[c]);
            assert!(rel < 1e-9, "class {class} channel {c}: rel {rel}");
        }
    }
}

/// RMS of a 2 km class-5 sample (the CLI's example) against docs/references.md §2.3
/// (5.71 / 3.45 / 4.03 mm over 1–50 m), tolerance 5 % (finite-length scatter).
#[test]
fn class5_sample_rms_vs_table_tol_5_percent() {
    let p = IrregularityParams::fra(5, 2000.0, 1);
    let irr = Irregularity::generate(&p).unwrap();
    let want = [5.71e-3, 3.45e-3, 4.03e-3];
    let n = 40_000;
    for (c, w) in want.iter().enumerate() {
        let ms = (0..n)
            .map(|j| channel(&irr.at(20.0 + j as f64 * 0.0495), c).powi(2))
            .sum::<f64>()
            / n as f64;
        let rms = ms.sqrt();
        assert!(((rms - w) / w).abs() < 0.05, "channel {c}: {rms} vs {w}");
    }
}

/// Interpolation error: Δs = 0.05 m against Δs = 0.0125 m (same period, so the same
/// series) at off-grid points, below 1e-3 of the RMS; slopes against central differences.
#[test]
fn hermite_interpolation_and_slope_accuracy() {
    let p = IrregularityParams::fra(5, 1000.0, 11);
    let coarse = Irregularity::generate(&p).unwrap();
    let fine = Irregularity::generate_with(
        &p,
        &Sampling {
            step_m: 0.0125,
            ..Sampling::default()
        },
    )
    .unwrap();
    assert_eq!(coarse.period_m(), fine.period_m());
    let rms = p.target_rms().unwrap();
    let slope_scale = 2.0 * PI / 1.0 * rms[0]; // slope of the shortest wave
    for k in 0..2000 {
        let s = 25.0 + k as f64 * 0.4837;
        let (a, b) = (coarse.at(s), fine.at(s));
        for (c, r) in rms.iter().enumerate() {
            assert!(
                (channel(&a, c) - channel(&b, c)).abs() < 1e-3 * r,
                "s = {s}"
            );
        }
        let h = 1e-4;
        let fd = (coarse.at(s + h).profile - coarse.at(s - h).profile) / (2.0 * h);
        assert!((fd - coarse.slope_at(s).profile).abs() < 1e-4 * slope_scale);
        let fd = (fine.at(s + h).crosslevel - fine.at(s - h).crosslevel) / (2.0 * h);
        assert!((fd - fine.slope_at(s).crosslevel).abs() < 1e-4 * slope_scale);
    }
}

#[test]
fn fade_in_rails_and_zero() {
    let p = IrregularityParams::default();
    let irr = Irregularity::generate(&p).unwrap();
    assert_eq!(irr.at(0.0), RailIrregularity::default());
    assert_eq!(irr.at(-3.0), RailIrregularity::default());
    assert_eq!(irr.at(f64::NAN), RailIrregularity::default());
    assert!(irr.slope_at(1e-6).profile.abs() < 1e-9);
    // Continuous across the end of the fade (20 m).
    let (a, b) = (irr.at(20.0 - 1e-9), irr.at(20.0 + 1e-9));
    assert!((a.profile - b.profile).abs() < 1e-9);
    let r = irr.at(123.4);
    assert!((r.left_vertical - (r.profile - 0.5 * r.crosslevel)).abs() < 1e-15);
    assert!((r.right_vertical - (r.profile + 0.5 * r.crosslevel)).abs() < 1e-15);
    assert_eq!(r.left_lateral, r.alignment);
    assert_eq!(r.right_lateral, r.alignment);
    assert!((r.crosslevel_angle() - r.crosslevel / 1.5).abs() < 1e-18);
    // Periodic beyond P.
    let per = irr.period_m();
    assert!(per >= 2000.0);
    assert!((irr.at(300.0).profile - irr.at(300.0 + per).profile).abs() < 1e-12);
    let z = Irregularity::zero();
    assert_eq!(z.at(10.0), RailIrregularity::default());
    assert_eq!(z.slope_at(10.0), RailIrregularity::default());
}

/// Same seed, same sample (bit for bit); another seed, another sample; the three channels
/// use independent phases (class 6 has A_v = A_a, yet profile and alignment differ).
#[test]
fn deterministic_and_independent_channels() {
    let p = IrregularityParams::fra(6, 1500.0, 42);
    let a = Irregularity::generate(&p).unwrap();
    let b = Irregularity::generate(&p).unwrap();
    let c = Irregularity::generate(&IrregularityParams {
        seed: 43,
        ..p.clone()
    })
    .unwrap();
    let (mut same, mut diff, mut corr, mut pp, mut aa) = (true, 0.0f64, 0.0, 0.0, 0.0);
    for k in 0..20_000 {
        let s = 30.0 + k as f64 * 0.0713;
        let (x, y, z) = (a.at(s), b.at(s), c.at(s));
        same &= x == y;
        diff = diff.max((x.profile - z.profile).abs());
        corr += x.profile * x.alignment;
        pp += x.profile * x.profile;
        aa += x.alignment * x.alignment;
    }
    assert!(same);
    assert!(diff > 1e-4);
    assert!((corr / (pp * aa).sqrt()).abs() < 0.2);
}

#[test]
fn bad_parameters_name_the_field() {
    let e = |p: IrregularityParams| Irregularity::generate(&p).unwrap_err().to_string();
    let d = IrregularityParams::default();
    assert_eq!(
        e(IrregularityParams {
            class: 7,
            ..d.clone()
        }),
        "irregularity: class = 7: FRA classes are 1 to 6"
    );
    assert_eq!(
        e(IrregularityParams {
            class: 0,
            ..d.clone()
        }),
        "irregularity: class = 0: FRA classes are 1 to 6"
    );
    assert_eq!(
        e(IrregularityParams {
            band_min_m: 50.0,
            band_max_m: 1.0,
            ..d.clone()
        }),
        "irregularity: band (m) = 50,1: the longest wavelength must exceed the shortest"
    );
    assert_eq!(
        e(IrregularityParams {
            band_min_m: -1.0,
            ..d.clone()
        }),
        "irregularity: band (m) = -1,50: the shortest wavelength must be > 0"
    );
    assert_eq!(
        e(IrregularityParams {
            length_m: 0.0,
            ..d.clone()
        }),
        "irregularity: length_m = 0: must be > 0"
    );
    let err = Irregularity::generate_with(
        &d,
        &Sampling {
            step_m: 0.5,
            ..Sampling::default()
        },
    )
    .unwrap_err()
    .to_string();
    assert_eq!(
        err,
        "irregularity: step_m = 0.5: must be > 0 and ≤ a quarter of the shortest wavelength (0.25 m)"
    );
    let err = Irregularity::generate(&IrregularityParams { length_m: 1e7, ..d })
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("irregularity: length_m = 10000000: needs"),
        "{err}"
    );
}

/// The FFT synthesis equals the direct sum of the series r(x) = Σ a_k cos(Ω_k x + φ_k)
/// (docs/references.md §2.4) at off-grid points beyond the fade-in, to 1e-4 of the RMS (the cubic
/// Hermite error bound at Δs = 0.05 m); slopes against the differentiated sum likewise.
#[test]
fn fft_synthesis_equals_direct_series_sum() {
    let p = IrregularityParams::fra(5, 800.0, 5);
    let irr = Irregularity::generate(&p).unwrap();
    let series = irr.series().unwrap();
    assert_eq!(series.period_m, irr.period_m());
    assert!(series.channels.iter().all(|c| c.len() >= 1024));
    let rms = p.target_rms().unwrap();
    for k in 0..60 {
        let x = 21.0 + k as f64 * 12.345;
        let (v, d) = irr.at_and_slope(x);
        for (c, r) in rms.iter().enumerate() {
            let direct = series.sum(c, x);
            assert!(
                (channel(&v, c) - direct).abs() < 1e-4 * r,
                "x = {x} c = {c}"
            );
            let slope: f64 = series.channels[c]
                .iter()
                .map(|t| -t.amplitude_m * t.omega * (t.omega * x + t.phase_rad).sin())
                .sum();
            assert!(
                (channel(&d, c) - slope).abs() < 1e-4 * r * 2.0 * PI,
                "slope x = {x}"
            );
        }
    }
}

/// Route and Irregularity can be shared across the study's worker threads.
#[test]
fn shared_types_are_send_sync() {
    fn check<T: Send + Sync + Clone>() {}
    check::<Irregularity>();
    check::<crate::Route>();
}

/// octave_check (the CLI's --check) covers the band in octaves for every channel and finds
/// a class-5 2 km sample within ±25 % of the target in each full octave.
#[test]
fn octave_check_of_class5() {
    let irr = Irregularity::generate(&IrregularityParams::default()).unwrap();
    let rows = octave_check(&irr).unwrap();
    assert_eq!(rows.len(), 3 * 6); // 50→25→12.5→6.25→3.125→1.5625→1 m
    for r in &rows {
        assert!(r.wavelength_min_m >= 1.0 - 1e-9 && r.wavelength_max_m <= 50.0 + 1e-9);
        if r.wavelength_max_m / r.wavelength_min_m > 1.99 {
            assert!((r.ratio - 1.0).abs() < 0.25, "{r:?}");
        }
    }
    assert!(octave_check(&Irregularity::zero()).unwrap().is_empty());
}

/// An origin only places the sample (definition of `origin_m`): generated with origin o and
/// read at s, it equals the sample generated at origin 0 read at s − o, bit for bit (dyadic
/// chainages, so s − o is exact); before
/// the origin (x ≤ 0) it is zero.
#[test]
fn origin_shifts_the_sample_exactly() {
    let p = IrregularityParams::fra(5, 1000.0, 11);
    let at0 = Irregularity::generate(&p).unwrap();
    let placed = Irregularity::generate(&IrregularityParams {
        origin_m: 1234.5,
        ..p.clone()
    })
    .unwrap();
    for x in [0.25, 17.0, 250.25, 999.5] {
        assert_eq!(
            placed.at_and_slope(1234.5 + x),
            at0.at_and_slope(x),
            "x = {x}"
        );
    }
    assert_eq!(placed.at(1000.0), RailIrregularity::default());
    assert_eq!(placed.params().unwrap().origin_m, 1234.5);
    let view = at0.with_origin(1234.5);
    assert_eq!(view.at_and_slope(1500.0), placed.at_and_slope(1500.0));
    assert!(
        IrregularityParams {
            origin_m: f64::NAN,
            ..p
        }
        .validate()
        .is_err()
    );
}
