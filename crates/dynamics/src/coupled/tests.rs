use super::*;
use crate::modes::AnalyticBeam;
use crate::vehicle::VehicleParams;
use curvebridge_cosim::{Algorithm, System};

fn small(kmh: f64, class: Option<u8>) -> (SimulationCase, RunOptions) {
    let spec = BridgeSpec {
        id: "t".into(),
        start_chainage_m: 200.0,
        n_spans: 1,
        span_m: 24.0,
        pier_heights_m: vec![],
        girder_b2_m: 1.8,
        pier_b2_m: 1.8,
        delta_h_m: 0.0,
    };
    let mut c = SimulationCase::new(spec, Speed::from_kmh(kmh).unwrap());
    c.irregularity = class.map(|k| IrregularityParams::fra(k, 1000.0, 3));
    let mut consist = Consist::single(VehicleParams::embedded("df4").unwrap());
    consist
        .vehicles
        .push(VehicleParams::embedded("c62-empty").unwrap());
    let o = RunOptions {
        geometry: Some(TrackGeometry::Uniform {
            curvature: 1.0 / 400.0,
            cant: (0.1f64 / 1.5).asin(),
        }),
        modes: Some(BridgeModes::analytic(AnalyticBeam::typical(24.0, 1, 200.0))),
        consist,
        ..RunOptions::default()
    };
    (c, o)
}

/// `small` at 60 km/h, class 5, with the default 21-vehicle train (so that vehicles
/// wait, run and finish during the run).
fn with_default_train() -> (SimulationCase, RunOptions) {
    let (mut c, mut o) = small(60.0, Some(5));
    c.irregularity = Some(IrregularityParams::fra(5, 2000.0, 3));
    o.consist = Consist::default_train();
    (c, o)
}

/// The coupled pair of a case, initialised, and its number of steps.
fn initialised_pair(c: &SimulationCase, o: &RunOptions) -> (CoupledPair, usize) {
    let modes = modes_of(c, o).unwrap();
    let (bridge, train, plan) = subsystems(c, o, modes).unwrap();
    let p = CoupledPair::initialise(bridge, train, plan.t_end_s, &o.settings).unwrap();
    (p, plan.steps)
}

/// The peak (largest magnitude) of every midspan response of a run.
fn bridge_peaks(r: &SimulationOutput) -> Vec<f64> {
    let s = &r.result;
    s.midspan_lateral_disp
        .iter()
        .chain(&s.midspan_lateral_acc)
        .chain(&s.midspan_vertical_acc)
        .chain(&r.midspan_vertical_disp)
        .map(|p| p.abs_max())
        .collect()
}

#[test]
fn same_seed_same_result_bitwise_and_other_seed_differs() {
    let (c, o) = small(60.0, Some(5));
    let a = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
    let b = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
    assert_eq!(a.result.midspan_lateral_disp, b.result.midspan_lateral_disp);
    assert_eq!(a.result.midspan_vertical_acc, b.result.midspan_vertical_acc);
    let mut c2 = c.clone();
    c2.irregularity.as_mut().unwrap().seed = 4;
    let d = simulate_with(&c2, &o, &mut |_, _| {}).unwrap();
    assert_ne!(a.result.midspan_lateral_acc, d.result.midspan_lateral_acc);
}

#[test]
fn vehicle_window_matches_integrating_every_vehicle_0p1pct() {
    // Reference: the same run with every vehicle integrated over the whole run. No
    // bridge response depends on a vehicle after it has left; 100 m of settling before
    // the bridge must leave every peak bridge response within 0.1 % (a tenth of the
    // 1 % step-halving criterion of `verify`). Default 21-vehicle train, so that most
    // vehicles enter the window during the run.
    let (c, mut o) = with_default_train();
    let window = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
    o.settings.vehicle_window = false;
    let full = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
    for (a, b) in bridge_peaks(&window).iter().zip(bridge_peaks(&full)) {
        assert!((a - b).abs() <= 1e-3 * b, "{a} vs {b}");
    }
}

#[test]
fn shared_approach_matches_every_vehicle_running_its_own_0p1pct() {
    // Issue 13's rule for a speed-up that is not bit-exact: every peak bridge response and
    // every vehicle's running-safety peak within 0.1 % of the run in which every vehicle
    // runs its own approach. Default 21-vehicle train, front 40 m before the bridge: the
    // DF4 and loaded wagons 1–4 start inside the 100 m window (leading wheelsets less than
    // 60 m behind the front), so loaded wagons 6–10 follow wagon 5 and empty wagons 12–20
    // follow wagon 11 (vehicle indices from 0 at the DF4): 5 + 9 followers.
    let (c, o) = with_default_train();
    let run = |share: bool| {
        let mut o = o.clone();
        o.settings.share_approach = share;
        let (p, _) = initialised_pair(&c, &o);
        let followers = (0..p.train.n_vehicles())
            .filter(|&i| p.train.leader_of(i).is_some())
            .count();
        (simulate_with(&c, &o, &mut |_, _| {}).unwrap(), followers)
    };
    let ((shared, followers), (own, none)) = (run(true), run(false));
    assert_eq!((followers, none), (14, 0));
    let peaks = |r: &SimulationOutput| -> Vec<f64> {
        let vehicles = r.vehicle_safety.iter().flat_map(|p| {
            [
                p.derailment_coefficient,
                p.wheel_unloading,
                p.wheelset_lateral_force_n,
                p.carbody_lateral_acc,
                p.carbody_vertical_acc,
            ]
        });
        bridge_peaks(r)
            .into_iter()
            .chain(vehicles)
            .collect::<Vec<f64>>()
    };
    let (a, b) = (peaks(&shared), peaks(&own));
    assert_eq!(a.len(), 4 + 5 * 21);
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        assert!((x - y).abs() <= 1e-3 * y.abs(), "peak {k}: {x} vs {y}");
    }
}

#[test]
fn rail_outputs_only_for_vehicles_that_read_them_change_no_bit() {
    // Pure speed-up: the bridge skipping the rails of vehicles waiting before the dynamic
    // window or done with it must leave every load and monitor value bit-identical to
    // computing every wheelset's rails. Default train, so that vehicles wait, run and
    // finish during the run.
    let (c, o) = with_default_train();
    let pair = |mask: bool| {
        let (mut p, steps) = initialised_pair(&c, &o);
        p.mask_rails = mask;
        (p, steps)
    };
    let ((mut masked, steps), (mut full, _)) = (pair(true), pair(false));
    let bits = |p: &CoupledPair| -> Vec<u64> {
        let loads = (0..p.train.n_wheelsets()).flat_map(|j| {
            let l = p.train.load(j);
            [l.fy, l.fz, l.mx]
        });
        loads
            .chain(p.bridge.monitor_values().iter().copied())
            .map(f64::to_bits)
            .collect()
    };
    let mut skipped = 0;
    for n in 0..steps {
        let t1 = (n + 1) as f64 * masked.h;
        skipped += (0..masked.train.n_vehicles())
            .filter(|&i| !masked.train.needs_rails(i, t1))
            .count();
        masked.step(n).unwrap();
        full.step(n).unwrap();
        assert_eq!(bits(&masked), bits(&full), "step {n}");
    }
    assert!(skipped > 0, "the mask never skipped a vehicle");
}

#[test]
fn stable_at_80_kmh_class_5_with_converged_coupling() {
    // Acceptance: no instability at 80 km/h with class-5 irregularity; every step's
    // coupling converged; responses of physical size (< 10 mm lateral, < 5 m/s²).
    let (c, o) = small(80.0, Some(5));
    let r = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
    assert_eq!(r.unconverged_steps, 0);
    let lat = r.result.midspan_lateral_disp[0].abs_max();
    let acc = r.result.midspan_vertical_acc[0].abs_max();
    assert!(lat.is_finite() && lat < 0.01 && lat > 0.0, "{lat}");
    assert!(acc.is_finite() && acc < 5.0, "{acc}");
    assert!(r.safety.carbody_lateral_acc < 5.0);
}

#[test]
fn generic_iterative_master_matches_in_process_loop_1pct() {
    // The same two subsystems through curvebridge_cosim::System (save/restore, every
    // output connected by name): peak midspan responses agree with simulate's loop.
    let (c, o) = small(60.0, None);
    let inproc = simulate_with(&c, &o, &mut |_, _| {}).unwrap();
    let mut train = TrainSubsystem::new(o.consist.clone());
    let n = train.n_wheelsets();
    let mut bridge =
        BridgeSubsystem::with_modes(o.geometry.clone().unwrap(), o.modes.clone().unwrap(), n);
    let s0 = 200.0 - o.settings.approach_m;
    let setp = |s: &mut dyn Subsystem, name: &str, x: f64| {
        curvebridge_cosim::set_real_by_name(s, name, x).unwrap();
    };
    setp(&mut train, "speed_kmh", 60.0);
    setp(&mut train, "start_chainage_m", s0);
    setp(&mut bridge, "speed_kmh", 60.0);
    setp(&mut bridge, "irregularity_fade_start_m", s0);
    let comps: Vec<Box<dyn Subsystem>> = vec![Box::new(train), Box::new(bridge)];
    let conns = coupling_connections(&comps);
    assert_eq!(conns.len(), 13 * n);
    let mut sys = System::new(comps, conns).unwrap();
    let h = 1e-3;
    sys.initialize(0.0, Some(inproc.result.steps as f64 * h))
        .unwrap();
    let vd = sys.components[1]
        .variables()
        .iter()
        .find(|v| v.name == "span[0].midspan_vertical_disp_peak")
        .unwrap()
        .value_reference;
    let vl = sys.components[1]
        .variables()
        .iter()
        .find(|v| v.name == "span[0].midspan_lateral_disp")
        .unwrap()
        .value_reference;
    let (mut lmax, mut lmin) = (f64::MIN, f64::MAX);
    for k in 0..inproc.result.steps {
        sys.step(
            k as f64 * h,
            h,
            Algorithm::Iterative {
                tolerance: 1e-6,
                max_iterations: 20,
            },
        )
        .unwrap();
        let mut x = [0.0];
        sys.components[1].get_real(&[vl], &mut x).unwrap();
        lmax = lmax.max(x[0]);
        lmin = lmin.min(x[0]);
    }
    let mut peak = [0.0];
    sys.components[1].get_real(&[vd], &mut peak).unwrap();
    let want_v = inproc.midspan_vertical_disp[0].abs_max();
    assert!(
        (peak[0] - want_v).abs() / want_v < 0.01,
        "{} vs {want_v}",
        peak[0]
    );
    let want_l = &inproc.result.midspan_lateral_disp[0];
    assert!(
        (lmax - want_l.max).abs() / want_l.abs_max() < 0.01,
        "{lmax} vs {}",
        want_l.max
    );
    assert!(
        (lmin - want_l.min).abs() / want_l.abs_max() < 0.01,
        "{lmin} vs {}",
        want_l.min
    );
}

/// The rail outputs of wheelset 0 at chainage `s` (no load) after one step of a bridge
/// subsystem that is set up but not yet initialised; the sample covers the next second
/// of wheelset 0's run from `s` only, so it keeps the template's length.
fn rails_at(mut b: BridgeSubsystem, plan: &RunPlan, s: f64) -> Vec<f64> {
    for &(name, x) in &plan.bridge {
        curvebridge_cosim::set_real_by_name(&mut b, name, x).unwrap();
    }
    b.set_wheelset(0, s, 0.0, 0.0, 0.0);
    b.setup(0.0, Some(1.0)).unwrap();
    b.initialize().unwrap();
    b.do_step(0.0, 1e-3).unwrap();
    b.wheelset_outputs(0).to_vec()
}

#[test]
fn a_64_bit_seed_draws_its_own_sample_in_process_and_through_the_two_int32_parameters() {
    // A study seed is a whole u64 (study's bridge_seed). Both ways into the bridge, the
    // in-process run and an FMU's two Int32 parameters (irregularity_seed = low 32 bits,
    // irregularity_seed_high = high 32 bits), must draw the sample of that u64 — the one
    // `Irregularity::generate` gives — and not that of its low 32 bits.
    let seed = 0xDEAD_BEEF_8765_4321_u64; // bit 31 set: the sign-extension case
    let (mut c, o) = small(60.0, Some(5));
    c.irregularity.as_mut().unwrap().seed = seed;
    let modes = modes_of(&c, &o).unwrap();
    let (inproc, train, plan) = subsystems(&c, &o, modes.clone()).unwrap();
    let n = train.n_wheelsets();
    let geometry = o.geometry.clone().unwrap();
    // 190 m: past the fade-in (160–180 m), before the bridge (200 m): irregularity only.
    let s = 190.0;
    let fade_end = plan
        .bridge
        .iter()
        .find(|(name, _)| *name == "irregularity_fade_start_m")
        .unwrap()
        .1
        + o.settings.irregularity_fade_m;
    assert!(fade_end < s && s < 200.0);

    let mut fmu = BridgeSubsystem::with_modes(geometry.clone(), modes.clone(), n);
    let template = c.irregularity.clone().unwrap();
    fmu.set_irregularity_template(Some(IrregularityParams {
        seed: 7,
        ..template.clone()
    }));
    let (lo, hi) = crate::bridge_subsystem::seed_parts(seed);
    use crate::bridge_subsystem::vr;
    fmu.set_integer(
        &[
            vr::IRREGULARITY_CLASS,
            vr::IRREGULARITY_SEED,
            vr::IRREGULARITY_SEED_HIGH,
        ],
        &[5, lo, hi],
    )
    .unwrap();
    let mut back = [0; 2];
    fmu.get_integer(
        &[vr::IRREGULARITY_SEED, vr::IRREGULARITY_SEED_HIGH],
        &mut back,
    )
    .unwrap();
    assert_eq!(
        (u64::from(back[1] as u32) << 32) | u64::from(back[0] as u32),
        seed
    );

    let truncated = {
        let mut b = BridgeSubsystem::with_modes(geometry, modes, n);
        b.set_irregularity(IrregularityParams {
            seed: seed as i32 as u64,
            ..template.clone()
        });
        rails_at(b, &plan, s)
    };
    let a = rails_at(inproc, &plan, s);
    let f = rails_at(fmu, &plan, s);
    assert_eq!(a, f, "in process and through the FMU parameters");
    assert_ne!(a, truncated, "the low 32 bits alone draw another sample");
    // The lateral rail output is the alignment of the sample drawn from the whole seed.
    let want = curvebridge_track::Irregularity::generate(&template).unwrap();
    assert_eq!(a[1], want.at(s).alignment);
}
