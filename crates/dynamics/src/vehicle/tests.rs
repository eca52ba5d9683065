//! Tests of the vehicle integration: steady curving, straight track, loss of contact,
//! equilibrium at large cant deficiency.

use super::*;

fn curve(nw: usize, radius: f64, cant_m: f64) -> Vec<RailInput> {
    let r = RailInput {
        curvature: 1.0 / radius,
        cant: (cant_m / 1.5).asin(),
        ..Default::default()
    };
    vec![r; nw]
}

#[test]
fn steady_curving_from_rest_reaches_unbalanced_centrifugal_force_2pct() {
    // Net lateral wheel–rail force = m (v²/R − g h/s), s = 1.5 m (docs/references.md §4).
    for name in ["c62-loaded", "c62-empty", "df4"] {
        let p = VehicleParams::embedded(name).unwrap();
        for kmh in [40.0, 80.0] {
            let v = kmh / 3.6;
            let mut veh = Vehicle::new(&p, v, 1e-3).unwrap();
            let rails = curve(veh.n_wheelsets(), 400.0, 0.06);
            let expect = p.total_mass_kg() * (v * v / 400.0 - G * 0.06 / 1.5);
            let mut sum = 0.0;
            // A sudden curve excites lightly damped carbody modes: average the last
            // 10 s of a 40 s run.
            for k in 0..40_000 {
                veh.step(&rails);
                if k >= 30_000 {
                    sum += veh.loads().iter().map(|l| l.fz).sum::<f64>();
                }
            }
            let got = sum / 10_000.0;
            assert!(
                (got - expect).abs() / expect.abs() < 0.02,
                "{name} {kmh}: {got} vs {expect}"
            );
            let mut eq = Vehicle::new(&p, v, 1e-3).unwrap();
            eq.equilibrate(&rails).unwrap();
            let s: f64 = eq.loads().iter().map(|l| l.fz).sum();
            assert!(
                (s - expect).abs() / expect.abs() < 1e-6,
                "{name} equilibrium {s} vs {expect}"
            );
            // The vertical loads carry the weight reduced by the cant (seed eq. 9–10 V).
            let fy: f64 = eq.loads().iter().map(|l| l.fy).sum();
            let w = p.total_mass_kg() * G * (0.06f64 / 1.5).asin().cos();
            assert!((fy + w).abs() / w < 1e-9, "{fy} vs {w}");
        }
    }
}

#[test]
fn straight_level_track_gives_zero_lateral_force_exactly() {
    let p = VehicleParams::embedded("c62-loaded").unwrap();
    let mut veh = Vehicle::new(&p, 20.0, 1e-3).unwrap();
    let mut rails = vec![RailInput::default(); 4];
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        for r in rails.iter_mut() {
            r.y = 0.003 * (7.0 * t).sin();
            r.vy = 0.021 * (7.0 * t).cos();
        }
        veh.step(&rails);
        for l in veh.loads() {
            assert_eq!(l.fz, 0.0);
            assert_eq!(l.mx, 0.0);
        }
    }
}

#[test]
fn loss_of_contact_is_reported_and_unloading_capped_at_one() {
    // A violent cross-level oscillation (±20 mrad at 4 Hz) asks the empty wagon's
    // wheels for tension: tight contact would carry a negative load. The physical
    // reading: those wheels are flagged as lost, their unloading is 1 (no load), never
    // more, and they give no Q/P. On level track nothing is flagged.
    let p = VehicleParams::embedded("c62-empty").unwrap();
    let mut veh = Vehicle::new(&p, 20.0, 1e-3).unwrap();
    let mut rails = vec![RailInput::default(); 4];
    let mut flagged = false;
    for k in 0..3000 {
        let t = k as f64 * 1e-3;
        let w = 2.0 * std::f64::consts::PI * 4.0;
        for r in rails.iter_mut() {
            r.roll = 0.02 * (w * t).sin();
            r.vroll = 0.02 * w * (w * t).cos();
        }
        veh.step(&rails);
        flagged |= veh.contact_lost().iter().any(|&b| b != 0);
        for l in veh.loads() {
            assert!(l.unloading <= 1.0 && l.q_over_p.is_finite(), "{l:?}");
        }
    }
    assert!(flagged && veh.state.peaks.contact_loss_steps > 0.0);
    assert!((veh.state.peaks.wheel_unloading - 1.0).abs() < 1e-12);
    let mut calm = Vehicle::new(&p, 20.0, 1e-3).unwrap();
    let level = vec![RailInput::default(); 4];
    for _ in 0..1000 {
        calm.step(&level);
    }
    assert_eq!(calm.state.peaks.contact_loss_steps, 0.0);
}

#[test]
fn equilibrium_at_142_mm_cant_deficiency_with_flange_contact_converges_1e6() {
    // Issue 17: B31 of the earlier inventory, R = 400 m with 47 mm cant (a 45 km/h
    // design speed) at 80 km/h (deficiency ≈ 142 mm): the steady-curving equilibrium
    // must exist and carry m (v²/R − g h/s) (references.md §4), flange contact and all.
    for name in ["c62-empty", "c62-loaded", "df4"] {
        let p = VehicleParams::embedded(name).unwrap();
        let v = 80.0 / 3.6;
        let mut eq = Vehicle::new(&p, v, 1e-3).unwrap();
        let rails = curve(eq.n_wheelsets(), 400.0, 0.047);
        eq.equilibrate(&rails).unwrap();
        let expect = p.total_mass_kg() * (v * v / 400.0 - G * 0.047 / 1.5);
        let s: f64 = eq.loads().iter().map(|l| l.fz).sum();
        assert!(
            (s - expect).abs() < 1e-6 * expect.abs(),
            "{name}: {s} vs {expect}"
        );
    }
}

#[test]
fn a_vehicle_sharing_its_model_steps_bitwise_as_one_built_alone() {
    // Pure re-use: `fresh` (the train's twin of an earlier equal vehicle, sharing its
    // model) must give the same bits as `Vehicle::new`, from the same equilibrium over
    // the same curve, even after the model's first user has stepped on its own.
    let p = VehicleParams::embedded("c62-empty").unwrap();
    let mut first = Vehicle::new(&p, 60.0 / 3.6, 1e-3).unwrap();
    let rails = curve(first.n_wheelsets(), 400.0, 0.06);
    first.equilibrate(&rails).unwrap();
    for _ in 0..100 {
        first.step(&rails);
    }
    let mut twin = first.fresh();
    let mut alone = Vehicle::new(&p, 60.0 / 3.6, 1e-3).unwrap();
    assert_eq!(twin.state, alone.state);
    let mut bumpy = rails.clone();
    for (k, r) in bumpy.iter_mut().enumerate() {
        r.z = 1e-3 * (k as f64 + 1.0);
        r.vz = 0.02;
    }
    for v in [&mut twin, &mut alone] {
        v.equilibrate(&rails).unwrap();
        for _ in 0..500 {
            v.step(&bumpy);
        }
    }
    assert_eq!(twin.state, alone.state);
    assert_eq!(twin.loads(), alone.loads());
}
