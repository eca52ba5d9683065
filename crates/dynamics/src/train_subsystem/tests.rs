use super::*;
use crate::bridge_subsystem::{BridgeSubsystem, TrackGeometry, vr};
use crate::modes::{AnalyticBeam, BridgeModes};
use crate::vehicle::VehicleParams;
use curvebridge_cosim::{Causality, Subsystem, SubsystemError};

fn pair() -> (TrainSubsystem, BridgeSubsystem) {
    pair_with_window(DYNAMIC_WINDOW_DEFAULT_M)
}

fn pair_with_window(window: (f64, f64)) -> (TrainSubsystem, BridgeSubsystem) {
    let mut c = Consist::single(VehicleParams::embedded("c62-loaded").unwrap());
    c.vehicles
        .push(VehicleParams::embedded("c62-empty").unwrap());
    let params = [
        ("start_chainage_m", 12.0),
        ("dynamic_from_m", window.0),
        ("dynamic_to_m", window.1),
    ];
    initialised(TrainSubsystem::new(c), 10.0, &params, &[])
}

/// `train` with the train parameters `params`, and a 2 × 16 m closed-form bridge from
/// `bridge_start_m` on a 400 m curve with class-5 irregularity (seed 9) and the bridge
/// parameters `bridge_params`, both set up from t = 0 and initialised.
fn initialised(
    mut t: TrainSubsystem,
    bridge_start_m: f64,
    params: &[(&str, f64)],
    bridge_params: &[(&str, f64)],
) -> (TrainSubsystem, BridgeSubsystem) {
    let mut b = BridgeSubsystem::with_modes(
        TrackGeometry::Uniform {
            curvature: 1.0 / 400.0,
            cant: 0.05,
        },
        BridgeModes::analytic(AnalyticBeam::typical(16.0, 2, bridge_start_m)),
        t.n_wheelsets(),
    );
    for &(name, x) in params {
        curvebridge_cosim::set_real_by_name(&mut t, name, x).unwrap();
    }
    for &(name, x) in bridge_params {
        curvebridge_cosim::set_real_by_name(&mut b, name, x).unwrap();
    }
    b.set_integer(&[vr::IRREGULARITY_CLASS, vr::IRREGULARITY_SEED], &[5, 9])
        .unwrap();
    t.setup(0.0, None).unwrap();
    b.setup(0.0, Some(3.0)).unwrap();
    t.initialize().unwrap();
    b.initialize().unwrap();
    (t, b)
}

fn exchange(t: &mut TrainSubsystem, b: &mut BridgeSubsystem, h: f64, k: usize) {
    let n = t.n_wheelsets();
    for j in 0..n {
        let l = *t.load(j);
        b.set_wheelset(j, t.chainage(j, (k + 1) as f64 * h), l.fy, l.fz, l.mx);
    }
    b.do_step(k as f64 * h, h).unwrap();
    for j in 0..n {
        let o = b.wheelset_outputs(j);
        t.set_rail(j, RailInput::from_outputs(o));
    }
    t.do_step(k as f64 * h, h).unwrap();
}

/// Exchange and step steps `ks` (h = 1 ms); then the saved states of the train and
/// the bridge.
fn advance_and_save(
    t: &mut TrainSubsystem,
    b: &mut BridgeSubsystem,
    ks: std::ops::Range<usize>,
) -> (Vec<u8>, Vec<u8>) {
    for k in ks {
        exchange(t, b, 1e-3, k);
    }
    let (mut st, mut sb) = (Vec::new(), Vec::new());
    t.save_state(&mut st).unwrap();
    b.save_state(&mut sb).unwrap();
    (st, sb)
}

/// The physical part of a train state (`TrainSubsystem::without_stamps`) and the bridge
/// state: what must be bit-identical between a run and its redo.
fn physical(t: &TrainSubsystem, (st, sb): (Vec<u8>, Vec<u8>)) -> (Vec<u8>, Vec<u8>) {
    (t.without_stamps(&st), sb)
}

/// Restore both subsystems.
fn restore(t: &mut TrainSubsystem, b: &mut BridgeSubsystem, (st, sb): &(Vec<u8>, Vec<u8>)) {
    t.restore_state(st).unwrap();
    b.restore_state(sb).unwrap();
}

#[test]
fn save_restore_and_redo_is_bit_identical_for_both_subsystems() {
    let (mut t, mut b) = pair();
    let saved = advance_and_save(&mut t, &mut b, 0..1500);
    let first = {
        let s = advance_and_save(&mut t, &mut b, 1500..1800);
        physical(&t, s)
    };
    restore(&mut t, &mut b, &saved);
    let redo = advance_and_save(&mut t, &mut b, 1500..1800);
    assert_eq!(first, physical(&t, redo));
    // Restoring into a fresh, initialised pair works too.
    let (mut t2, mut b2) = pair();
    restore(&mut t2, &mut b2, &saved);
    let redo = advance_and_save(&mut t2, &mut b2, 1500..1800);
    assert_eq!(first, physical(&t2, redo));
}

#[test]
fn dynamic_window_phases_survive_save_restore_bit_identically() {
    // Vehicle 1 enters the window and vehicle 0 leaves it within steps 1500–1800
    // (lead of vehicle 0 at 37 m at t = 1.5 s, 16.7 m/s); a restore in between redoes
    // both transitions exactly.
    let (mut t, mut b) = pair_with_window((26.0, 30.0));
    let saved = advance_and_save(&mut t, &mut b, 0..1500);
    assert!(t.is_dynamic(0) && !t.is_dynamic(1));
    let first = {
        let s = advance_and_save(&mut t, &mut b, 1500..1800);
        physical(&t, s)
    };
    assert!(!t.is_dynamic(0) && t.is_dynamic(1));
    restore(&mut t, &mut b, &saved);
    let redo = advance_and_save(&mut t, &mut b, 1500..1800);
    assert_eq!(first, physical(&t, redo));
    // A vehicle that entered the window starts from equilibrium: its wheel loads sum
    // to its weight reduced by the cant (seed eq. 9–10), within 2 % one step later.
    let n1 = t.vehicle_wheelsets(1);
    let p = &t.consist().vehicles[1];
    let w = p.total_mass_kg() * crate::vehicle::model::G * 0.05f64.cos();
    let fy: f64 = n1.map(|j| t.load(j).fy).sum();
    assert!((fy + w).abs() / w < 0.02, "{fy} vs {w}");
}

#[test]
fn updated_state_equals_a_fresh_save_and_restores_bit_identically() {
    // `update_state` over an older state rewrites only the vehicles that changed (state
    // module doc); the bytes must be exactly a fresh `save_state`'s, through a phase change
    // (vehicle 1 enters the window, vehicle 0 leaves it within steps 1500–1800).
    let (mut t, mut b) = pair_with_window((26.0, 30.0));
    let (mut kept, _) = advance_and_save(&mut t, &mut b, 0..1500);
    let saved = kept.clone();
    let mut bridge = Vec::new();
    for k in [1500..1501, 1501..1650, 1650..1800] {
        let fresh;
        (fresh, bridge) = advance_and_save(&mut t, &mut b, k);
        t.update_state(&mut kept).unwrap();
        assert_eq!(kept, fresh);
    }
    // A restore that skips the vehicles holding their block already (all but the stepped
    // ones), then the same steps again.
    let after = {
        let s = advance_and_save(&mut t, &mut b, 1800..1900);
        physical(&t, s)
    };
    restore(&mut t, &mut b, &(kept, bridge));
    let redo = advance_and_save(&mut t, &mut b, 1800..1900);
    assert_eq!(after, physical(&t, redo));
    // Back to an older state, then updated to it from a newer one.
    t.restore_state(&saved).unwrap();
    let (mut other, _) = advance_and_save(&mut t, &mut b, 1500..1501);
    t.restore_state(&saved).unwrap();
    t.update_state(&mut other).unwrap();
    assert_eq!(other, saved);
    // Not a state of this train: written whole.
    let mut junk = b"CBTRjunk".to_vec();
    t.update_state(&mut junk).unwrap();
    assert_eq!(junk, saved);
}

/// The iterative master's pattern (window module doc): save, step, restore, step again.
/// A restore deferred to the memo (nothing copied) must be indistinguishable from a full
/// restore from the bytes: the state read back equals the saved one byte for byte, and
/// stepping on the same or on other rails gives bit-identical states.
#[test]
fn deferred_restore_reads_and_steps_as_a_full_restore() {
    let (mut t, mut b) = pair();
    let (saved, _) = advance_and_save(&mut t, &mut b, 0..1500);
    let (h, t_k) = (1e-3, 1.5);
    let r1 = t.rails.clone();
    let mut r2 = r1.clone();
    for r in &mut r2 {
        r.y += 1e-4;
    }
    let step_on = |t: &mut TrainSubsystem, rails: &[RailInput]| {
        for (j, &r) in rails.iter().enumerate() {
            t.set_rail(j, r);
        }
        t.do_step(t_k, h).unwrap();
        let mut out = Vec::new();
        t.save_state(&mut out).unwrap();
        t.without_stamps(&out)
    };
    // Reference: a fresh train restored from the bytes (a full restore) for each step.
    let reference = |rails: &[RailInput]| {
        let (mut fresh, _) = pair();
        fresh.restore_state(&saved).unwrap();
        step_on(&mut fresh, rails)
    };
    let (want1, want2) = (reference(&r1), reference(&r2));
    t.restore_state(&saved).unwrap();
    assert_eq!(step_on(&mut t, &r1), want1);
    // Deferred: every vehicle holds the memo's end state.
    t.restore_state(&saved).unwrap();
    assert!(t.lazy.iter().all(|&l| l));
    let mut again = Vec::new();
    t.save_state(&mut again).unwrap();
    assert_eq!(again, saved);
    let (mut full, _) = pair();
    full.restore_state(&saved).unwrap();
    assert_eq!(t.vehicle_safety_peaks(), full.vehicle_safety_peaks());
    assert_eq!(step_on(&mut t, &r1), want1);
    t.restore_state(&saved).unwrap();
    assert_eq!(step_on(&mut t, &r2), want2);
}

/// `reads_rails` (train output → bridge input of the same name): the train reports 0
/// only for vehicles that will not read their rails in the coming step, and a bridge told
/// so skips those wheelsets (their outputs hold): the train's loads stay bit-identical to
/// a run in which the bridge computes every wheelset.
#[test]
fn reads_rails_flags_skip_only_rails_nobody_reads() {
    let window = (26.0, 30.0);
    let (mut t, mut b) = pair_with_window(window);
    let (mut t_all, mut b_all) = pair_with_window(window);
    let vrs = |s: &dyn Subsystem| -> Vec<u32> {
        (0..t.n_wheelsets())
            .map(|j| {
                let name = format!("wheelset[{j}].reads_rails");
                s.variables()
                    .iter()
                    .find(|v| v.name == name)
                    .unwrap()
                    .value_reference
            })
            .collect()
    };
    let (out_vrs, in_vrs) = (vrs(&t), vrs(&b));
    let mut flags = vec![0.0; out_vrs.len()];
    let (mut skipped, mut held) = (0, true);
    let ws1 = t.vehicle_wheelsets(1).start;
    for k in 0..1800 {
        t.get_real(&out_vrs, &mut flags).unwrap();
        b.set_real(&in_vrs, &flags).unwrap();
        let before = b.wheelset_outputs(ws1).to_vec();
        exchange(&mut t, &mut b, 1e-3, k);
        exchange(&mut t_all, &mut b_all, 1e-3, k);
        if flags[ws1] == 0.0 {
            skipped += 1;
            held &= b.wheelset_outputs(ws1) == &before[..];
        }
        for j in 0..t.n_wheelsets() {
            assert_eq!(t.load(j), t_all.load(j), "step {k}, wheelset {j}");
        }
    }
    // Vehicle 1 waits before the window for most of the run, vehicle 0 leaves it.
    assert!(skipped > 500 && held, "{skipped} steps skipped");
    t.get_real(&out_vrs, &mut flags).unwrap();
    assert!(!t.is_dynamic(0) && flags[0] == 0.0);
    assert!(t.is_dynamic(1) && flags[ws1] == 1.0);
}

#[test]
fn variables_are_consistent_and_bad_inputs_rejected() {
    let (mut t, mut b) = pair();
    let n = t.n_wheelsets();
    // Every train input has a bridge output of the same name and vice versa.
    for v in t
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
    {
        assert!(
            b.variables()
                .iter()
                .any(|w| w.name == v.name && w.causality == Causality::Output),
            "{}",
            v.name
        );
    }
    for v in b
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
    {
        assert!(
            t.variables()
                .iter()
                .any(|w| w.name == v.name && w.causality == Causality::Output),
            "{}",
            v.name
        );
    }
    assert_eq!(
        t.variables()
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .count(),
        5 * n + 5
    );
    let fy = t
        .variables()
        .iter()
        .find(|v| v.name == "wheelset[0].rail_y")
        .unwrap()
        .value_reference;
    assert!(matches!(
        t.set_real(&[fy], &[f64::NAN]),
        Err(SubsystemError::InvalidValue { .. })
    ));
    let s = b
        .variables()
        .iter()
        .find(|v| v.name == "wheelset[0].Fy")
        .unwrap()
        .value_reference;
    assert!(matches!(
        b.set_real(&[s], &[f64::INFINITY]),
        Err(SubsystemError::InvalidValue { .. })
    ));
    assert!(matches!(
        t.set_real(&[0], &[50.0]),
        Err(SubsystemError::NotSettable { .. })
    ));
    assert!(b.restore_state(b"nonsense").is_err());
}

/// Reference: FMI 2.0.5 §4.2.1 — input derivatives extrapolate the inputs over the step.
/// A bridge given the wheelset inputs u with derivatives u′ steps exactly (bit-identical
/// outputs) as one given u + h·u′; the train's chainage derivative is its speed, its load
/// derivatives the backward differences over the last step (and a flag's zero).
#[test]
fn input_derivatives_extrapolate_and_output_derivatives_are_rates() {
    let (mut t, b0) = pair();
    let h = 1e-3;
    let real = |s: &dyn Subsystem, c: Causality| -> Vec<u32> {
        s.variables()
            .iter()
            .filter(|v| v.var_type == curvebridge_cosim::VarType::Real && v.causality == c)
            .map(|v| v.value_reference)
            .collect()
    };
    let inputs = real(&b0, Causality::Input);
    let mut u = vec![0.0; inputs.len()];
    t.get_real(&real(&t, Causality::Output)[..inputs.len()], &mut u)
        .unwrap();
    let d: Vec<f64> = (0..u.len())
        .map(|i| [16.7, 120.0, -3.0e3, 40.0, 0.0][i % 5])
        .collect();
    let (mut b1, mut b2) = (b0.clone(), b0.clone());
    b1.set_real(&inputs, &u).unwrap();
    b1.set_real_input_derivatives(&inputs, 1, &d).unwrap();
    let ext: Vec<f64> = u.iter().zip(&d).map(|(x, y)| x + h * y).collect();
    b2.set_real(&inputs, &ext).unwrap();
    b1.do_step(0.0, h).unwrap();
    b2.do_step(0.0, h).unwrap();
    let outputs = real(&b0, Causality::Output);
    let (mut y1, mut y2) = (vec![0.0; outputs.len()], vec![0.0; outputs.len()]);
    b1.get_real(&outputs, &mut y1).unwrap();
    b2.get_real(&outputs, &mut y2).unwrap();
    assert_eq!(y1, y2);
    assert!(b1.set_real_input_derivatives(&inputs, 3, &d).is_err());
    // Train: s′ = v exactly, F′ = (Fₖ − Fₖ₋₁)/h.
    let outs = real(&t, Causality::Output);
    let ws = &outs[..5 * t.n_wheelsets()];
    t.do_step(0.0, h).unwrap();
    let mut before = vec![0.0; ws.len()];
    t.get_real(ws, &mut before).unwrap();
    t.do_step(h, h).unwrap();
    let (mut now, mut rate) = (vec![0.0; ws.len()], vec![0.0; ws.len()]);
    t.get_real(ws, &mut now).unwrap();
    t.get_real_output_derivatives(ws, 1, &mut rate).unwrap();
    for i in 0..ws.len() {
        let want = match i % 5 {
            0 => 60.0 / 3.6,
            4 => 0.0,
            _ => (now[i] - before[i]) / h,
        };
        assert_eq!(rate[i], want, "output {i}");
    }
    assert!(t.get_real_output_derivatives(ws, 2, &mut rate).is_err());
}

/// Three loaded C62s on rigid track with class-5 irregularity before a 2 × 16 m bridge
/// from 60 m; the window from 45 m, the shared approach (when `shared`) to 55 m. The
/// speed makes one vehicle length exactly 800 steps of 1 ms, so that every vehicle meets
/// the rails at the same chainages, half a step's travel clear of the window's start.
fn convoy(shared: bool) -> (TrainSubsystem, BridgeSubsystem) {
    let p = VehicleParams::embedded("c62-loaded").unwrap();
    let t = TrainSubsystem::new(Consist {
        vehicles: vec![p.clone(), p.clone(), p],
        ..Consist::default_train()
    });
    let length = t.wheelset_offsets()[t.vehicle_wheelsets(1).start];
    let v = length / 0.8;
    let mut params = vec![
        ("speed_kmh", 3.6 * v),
        ("start_chainage_m", 50.0 + 0.5 * v * 1e-3),
        ("dynamic_from_m", 45.0),
        ("dynamic_to_m", 92.0),
    ];
    if shared {
        params.push(("approach_shared_to_m", 55.0));
    }
    initialised(t, 60.0, &params, &[("speed_kmh", 3.6 * v)])
}

/// Every value of vehicle `i`'s state (parts and peaks).
fn values_of(t: &TrainSubsystem, i: usize) -> Vec<f64> {
    let s = t.state_of(i);
    let parts = s.parts().into_iter().flatten().copied();
    parts.chain(s.peak_values()).collect()
}

#[test]
fn a_follower_takes_its_leaders_recorded_approach() {
    // With commensurate spacing the leader's samples fall on the follower's own start
    // chainages, so the shared approach must reproduce the follower's own approach to
    // round-off (1e-9 of each value's scale): same motion, same running peaks. At 2.1 s
    // the follower (vehicle 2) is past the handover (55 m) and not yet on the bridge,
    // and the bridge carries only the other two, which run alike in both runs.
    let (mut own, mut bo) = convoy(false);
    let (mut shared, mut bs) = convoy(true);
    assert_eq!(
        (0..3).map(|i| shared.leader_of(i)).collect::<Vec<_>>(),
        [None, None, Some(1)]
    );
    assert!((0..3).all(|i| own.leader_of(i).is_none()));
    let mut waited = 0;
    for k in 0..2100 {
        exchange(&mut own, &mut bo, 1e-3, k);
        exchange(&mut shared, &mut bs, 1e-3, k);
        waited += usize::from(!shared.is_dynamic(2) && own.is_dynamic(2));
    }
    // It waited from 45 m to 55 m: 10 m at 16.8 m/s, about 595 steps.
    assert!((580..610).contains(&waited), "{waited}");
    assert_eq!(shared.shared_approach_fallbacks(), 0);
    let (a, b) = (values_of(&shared, 2), values_of(&own, 2));
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        assert!((x - y).abs() <= 1e-9 * scale, "value {k}: {x} vs {y}");
    }
    for i in 0..2 {
        assert_eq!(values_of(&shared, i), values_of(&own, i), "vehicle {i}");
    }
}

#[test]
fn shared_approach_templates_survive_save_restore_bit_identically() {
    // Saved after the leader recorded its samples (≈ step 1100) and before the follower
    // takes them (≈ step 1900): a fresh subsystem restored from the bytes must make the
    // handover exactly as the original; `update_state` over a state from before the
    // recording must equal a fresh save.
    let (mut t, mut b) = convoy(true);
    let (mut early, _) = advance_and_save(&mut t, &mut b, 0..800);
    let saved = advance_and_save(&mut t, &mut b, 800..1500);
    t.update_state(&mut early).unwrap();
    assert_eq!(early, saved.0);
    let first = {
        let s = advance_and_save(&mut t, &mut b, 1500..2100);
        physical(&t, s)
    };
    assert!(t.is_dynamic(2));
    let (mut t2, mut b2) = convoy(true);
    restore(&mut t2, &mut b2, &saved);
    let redo = advance_and_save(&mut t2, &mut b2, 1500..2100);
    assert_eq!(first, physical(&t2, redo));
    assert_eq!(t2.shared_approach_fallbacks(), 0);
}

/// Every Real output of `s` (the train's loads and peaks, the bridge's rails and
/// monitors).
fn outputs_of(s: &dyn Subsystem) -> Vec<f64> {
    let vrs: Vec<u32> = s
        .variables()
        .iter()
        .filter(|v| {
            v.var_type == curvebridge_cosim::VarType::Real && v.causality == Causality::Output
        })
        .map(|v| v.value_reference)
        .collect();
    let mut out = vec![0.0; vrs.len()];
    s.get_real(&vrs, &mut out).unwrap();
    out
}

/// The pair after 300 coupled steps of 1 ms: both vehicles on the bridge, integrated.
fn pair_on_the_bridge() -> (TrainSubsystem, BridgeSubsystem) {
    let (mut t, mut b) = pair();
    for k in 0..300 {
        exchange(&mut t, &mut b, 1e-3, k);
    }
    assert!(t.is_dynamic(0) && t.is_dynamic(1));
    (t, b)
}

#[test]
fn a_step_of_k_internal_steps_is_k_steps_bit_for_bit_when_inputs_are_held() {
    let (t, b) = pair_on_the_bridge();
    let (h, t0) = (1e-3, 0.3);
    for k in [2usize, 5, 10] {
        let (mut t1, mut b1, mut t2, mut b2) = (t.clone(), b.clone(), t.clone(), b.clone());
        t1.do_step(t0, k as f64 * h).unwrap();
        b1.do_step(t0, k as f64 * h).unwrap();
        for i in 0..k {
            t2.do_step(t0 + i as f64 * h, h).unwrap();
            b2.do_step(t0 + i as f64 * h, h).unwrap();
        }
        assert_eq!(outputs_of(&t1), outputs_of(&t2), "train, k = {k}");
        assert_eq!(outputs_of(&b1), outputs_of(&b2), "bridge, k = {k}");
        for i in 0..t1.n_vehicles() {
            assert_eq!(values_of(&t1, i), values_of(&t2, i), "vehicle {i}, k = {k}");
        }
        // And the sub-steps moved the train: not k times the same step.
        assert_ne!(outputs_of(&t1), outputs_of(&t), "k = {k}");
    }
}

/// One step of 5 ms of `s` with input derivatives (`r1`, `r2` per input field, `per`
/// fields a wheelset) against 5 steps of 1 ms with the closed-form ramp's values set at
/// each step's end.
fn check_ramp<S: Subsystem + Clone>(s: &S, r1: &[f64], r2: &[f64]) {
    let (h, t0, k) = (1e-3, 0.3, 5usize);
    let hc = k as f64 * h;
    let vrs: Vec<u32> = s
        .variables()
        .iter()
        .filter(|v| {
            v.var_type == curvebridge_cosim::VarType::Real && v.causality == Causality::Input
        })
        .map(|v| v.value_reference)
        .collect();
    let mut u = vec![0.0; vrs.len()];
    s.get_real(&vrs, &mut u).unwrap();
    let d1: Vec<f64> = (0..u.len()).map(|i| r1[i % r1.len()]).collect();
    let d2: Vec<f64> = (0..u.len()).map(|i| r2[i % r2.len()]).collect();
    let ramp = |tau: f64| -> Vec<f64> {
        (0..u.len())
            .map(|i| u[i] + (tau * d1[i] + 0.5 * tau * tau * d2[i]))
            .collect()
    };
    let mut one = s.clone();
    one.set_real_input_derivatives(&vrs, 1, &d1).unwrap();
    one.set_real_input_derivatives(&vrs, 2, &d2).unwrap();
    one.do_step(t0, hc).unwrap();
    let mut steps = s.clone();
    for i in 0..k {
        steps.set_real(&vrs, &ramp((i + 1) as f64 * h)).unwrap();
        steps.do_step(t0 + i as f64 * h, h).unwrap();
    }
    let name = s.model_name();
    assert_eq!(outputs_of(&one), outputs_of(&steps), "{name}");
    assert_ne!(outputs_of(&one), outputs_of(s), "{name}");
    // The inputs after the step are the ramp's end, u + h u′ + h²/2 u″.
    let mut end = vec![0.0; vrs.len()];
    one.get_real(&vrs, &mut end).unwrap();
    for i in 0..u.len() {
        let want = u[i] + hc * d1[i] + 0.5 * hc * hc * d2[i];
        assert!(
            (end[i] - want).abs() <= 1e-12 * want.abs().max(1.0),
            "{name} input {i}"
        );
    }
    // Derivatives hold for that step only: the next one is taken with held inputs.
    one.do_step(t0 + hc, hc).unwrap();
    let mut after = vec![0.0; vrs.len()];
    one.get_real(&vrs, &mut after).unwrap();
    assert_eq!(after, end, "{name}");
}

#[test]
fn sub_steps_take_inputs_on_the_closed_form_ramp_of_their_derivatives() {
    let (t, b) = pair_on_the_bridge();
    // Bridge: chainages at the speed, loads on a quadratic (per wheelset s, Fy, Fz, Mx,
    // reads_rails); train: every rail input (8 per wheelset) on a quadratic.
    check_ramp(
        &b,
        &[60.0 / 3.6, 300.0, -2.0e4, 50.0, 0.0],
        &[0.0, -4.0e4, 1.0e6, 0.0, 0.0],
    );
    check_ramp(
        &t,
        &[1e-3, -2e-3, 1e-4, 3e-2, 0.1, -1e-3, 1e-6, 2e-4],
        &[0.5, 0.2, -0.1, 0.0, -3.0, 1.0, 0.0, 0.0],
    );
}

#[test]
fn any_communication_step_is_accepted_and_sub_stepped_at_the_internal_step() {
    let (t, b) = pair_on_the_bridge();
    for hc in [2e-3, 2.5e-3, 0.01, 0.02] {
        let (mut t1, mut b1) = (t.clone(), b.clone());
        t1.do_step(0.3, hc).unwrap();
        b1.do_step(0.3, hc).unwrap();
        assert_eq!(t1.internal_step(), 1e-3);
        assert!(outputs_of(&t1).iter().all(|x| x.is_finite()));
        // In-process re-stepping repeats one step only.
        let err = t1.restep_vehicle(0).unwrap_err().to_string();
        assert!(err.contains("internal steps"), "{err}");
    }
    // An internal step the vehicles' friction law cannot take is refused at
    // initialisation, naming the parameter.
    let mut c = TrainSubsystem::new(Consist::single(
        VehicleParams::embedded("c62-loaded").unwrap(),
    ));
    curvebridge_cosim::set_real_by_name(&mut c, "internal_step_s", 0.002).unwrap();
    c.setup(0.0, None).unwrap();
    let err = c.initialize().unwrap_err().to_string();
    assert!(
        err.contains("internal_step_s = 0.002 s") && err.contains("friction"),
        "{err}"
    );
    for bad in [0.0, -1e-3, 0.02] {
        let mut c = TrainSubsystem::new(Consist::single(
            VehicleParams::embedded("c62-loaded").unwrap(),
        ));
        assert!(curvebridge_cosim::set_real_by_name(&mut c, "internal_step_s", bad).is_err());
    }
}
