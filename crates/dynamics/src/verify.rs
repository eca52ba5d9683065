//! Built-in verification cases (`curvebridge verify`), each against an independent
//! reference with a stated tolerance:
//!
//! (a) moving constant force over a simply supported beam — Frýba's series solution,
//!     midspan DAF table of docs/references.md §6.1, at α = 0.1, 0.5 (near the DAF maximum) and
//!     1.0 (resonance), 1 %;
//! (b) Yang & Yau (1997) sprung mass over a simply supported beam — docs/references.md §6.2
//!     (peak midspan deflection 2.408 mm, peak sprung-mass acceleration 0.148 m/s²), 2 %,
//!     coupled through the generic `curvebridge_cosim` iterative master;
//! (c) steady curving of one wagon on rigid track, from straight-track equilibrium into a
//!     curve: net lateral wheel–rail force = m (v²/R − g h/s), 2 %, at 40/60/80 km/h;
//! (d) straight, level, irregularity-free track: zero lateral bridge response;
//! (e) halving dt changes every peak bridge response by under 1 %;
//! (f) the shared approach (two equal wagons, the second starting 5 m before the bridge
//!     from the first one's recorded state) against both running their own approach:
//!     every peak bridge response and the follower's running-safety peaks within 0.1 %.

use crate::DynamicsError;
use crate::bridge_subsystem::{BridgeSubsystem, TrackGeometry};
use crate::coupled::{RunOptions, SimulationCase, SimulationOutput, simulate_with};
use crate::modes::{AnalyticBeam, BridgeModes};
use crate::settings::Speed;
use crate::train_subsystem::TrainSubsystem;
use crate::vehicle::model::G;
use crate::vehicle::{Consist, VehicleParams};
use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{
    Algorithm, Causality, Result as SubResult, Subsystem, SubsystemError, System, Variable,
    check_len,
};

/// One verification result.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CaseResult {
    pub name: String,
    pub computed: f64,
    pub reference: f64,
    pub rel_error: f64,
    pub tolerance: f64,
    pub pass: bool,
}

impl CaseResult {
    fn new(name: impl Into<String>, computed: f64, reference: f64, tolerance: f64) -> Self {
        let rel_error = (computed - reference).abs() / reference.abs().max(1e-300);
        CaseResult {
            name: name.into(),
            computed,
            reference,
            rel_error,
            tolerance,
            pass: rel_error <= tolerance && computed.is_finite(),
        }
    }
    /// For a zero reference: error measured against `scale`.
    fn zero(name: impl Into<String>, computed: f64, scale: f64, tolerance: f64) -> Self {
        let rel_error = computed.abs() / scale;
        CaseResult {
            name: name.into(),
            computed,
            reference: 0.0,
            rel_error,
            tolerance,
            pass: rel_error <= tolerance && computed.is_finite(),
        }
    }
}

fn vr(s: &dyn Subsystem, name: &str) -> u32 {
    s.variables()
        .iter()
        .find(|v| v.name == name)
        .map(|v| v.value_reference)
        .unwrap_or(u32::MAX)
}

fn e(err: SubsystemError) -> DynamicsError {
    DynamicsError::Subsystem(err)
}

/// A bridge subsystem over `modes` on straight level track, carrying one wheelset.
fn one_wheelset_on_straight_track(modes: BridgeModes) -> BridgeSubsystem {
    let straight = TrackGeometry::Uniform {
        curvature: 0.0,
        cant: 0.0,
    };
    BridgeSubsystem::with_modes(straight, modes, 1)
}

/// (a) Frýba: midspan DAF of a moving constant force, through the bridge subsystem.
pub fn fryba(alpha: f64) -> Result<f64, DynamicsError> {
    let (l, m, f1, p) = (20.0, 10_000.0, 5.0, 1.0e5);
    let ei = m * (2.0 * f1 * l * l / std::f64::consts::PI).powi(2);
    let v = alpha * 2.0 * f1 * l;
    let modes = BridgeModes::analytic(AnalyticBeam::vertical_only(l, m, ei, 15));
    let mut b = one_wheelset_on_straight_track(modes);
    let (vs, vf, vd) = (
        vr(&b, "wheelset[0].s"),
        vr(&b, "wheelset[0].Fy"),
        vr(&b, "span[0].midspan_vertical_disp"),
    );
    let steps = 4000;
    let h = l / v / steps as f64;
    b.set_real(&[vr(&b, "speed_kmh")], &[v * 3.6]).map_err(e)?;
    b.set_real(&[vs, vf], &[0.0, -p]).map_err(e)?;
    b.setup(0.0, Some(l / v)).map_err(e)?;
    b.initialize().map_err(e)?;
    let mut peak: f64 = 0.0;
    let mut w = [0.0];
    for k in 0..steps {
        let t = k as f64 * h;
        b.set_real(&[vs, vf], &[v * (t + h), -p]).map_err(e)?;
        b.do_step(t, h).map_err(e)?;
        b.get_real(&[vd], &mut w).map_err(e)?;
        peak = peak.max(-w[0]);
    }
    Ok(peak / (p * l.powi(3) / (48.0 * ei)))
}

/// A sprung mass on a massless wheel in tight contact (Yang & Yau 1997), as a subsystem
/// with the train's variable names so it couples to the bridge by name.
struct SprungMass {
    vars: Vec<Variable>,
    m: f64,
    k: f64,
    v: f64,
    t: f64,
    u: [f64; 3],
    rail: [f64; 2],
    force: f64,
    peak_acc: f64,
}

impl SprungMass {
    fn new(m: f64, k: f64, v: f64) -> Self {
        let mut vars = Vec::new();
        for (i, n) in ["wheelset[0].rail_y", "wheelset[0].rail_vy"]
            .iter()
            .enumerate()
        {
            vars.push(Variable::real(*n, i as u32, Causality::Input));
        }
        for (i, n) in ["wheelset[0].s", "wheelset[0].Fy"].iter().enumerate() {
            vars.push(Variable::real(*n, 2 + i as u32, Causality::Output));
        }
        SprungMass {
            vars,
            m,
            k,
            v,
            t: 0.0,
            u: [0.0; 3],
            rail: [0.0; 2],
            force: -m * G,
            peak_acc: 0.0,
        }
    }
}

impl Subsystem for SprungMass {
    fn model_name(&self) -> &str {
        "sprung_mass"
    }
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> SubResult<()> {
        check_len("set_real", vr.len(), v.len())?;
        for (&r, &x) in vr.iter().zip(v) {
            match r {
                0 | 1 => self.rail[r as usize] = x,
                _ => return Err(SubsystemError::UnknownValueReference(r)),
            }
        }
        Ok(())
    }
    fn get_real(&self, vr: &[u32], out: &mut [f64]) -> SubResult<()> {
        for (&r, o) in vr.iter().zip(out.iter_mut()) {
            *o = match r {
                0 | 1 => self.rail[r as usize],
                2 => self.v * self.t,
                3 => self.force,
                _ => return Err(SubsystemError::UnknownValueReference(r)),
            };
        }
        Ok(())
    }
    fn setup(&mut self, t: f64, _s: Option<f64>) -> SubResult<()> {
        self.t = t;
        Ok(())
    }
    fn initialize(&mut self) -> SubResult<()> {
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> SubResult<()> {
        // Newmark average acceleration: m ü + k u = k y_r(t+h).
        let [u, v, a] = self.u;
        let us = u + h * v + 0.25 * h * h * a;
        let an = (self.k * (self.rail[0] - us)) / (self.m + 0.25 * h * h * self.k);
        self.u = [us + 0.25 * h * h * an, v + 0.5 * h * (a + an), an];
        self.force = -(self.m * G + self.k * (self.rail[0] - self.u[0]));
        self.peak_acc = self.peak_acc.max(an.abs());
        self.t = t + h;
        Ok(())
    }
    fn save_state(&self, out: &mut Vec<u8>) -> SubResult<()> {
        StateWriter::new(out, *b"SPRM", 1)
            .f64(self.t)
            .f64s(&self.u)
            .f64s(&self.rail)
            .f64(self.force)
            .f64(self.peak_acc);
        Ok(())
    }
    fn restore_state(&mut self, bytes: &[u8]) -> SubResult<()> {
        let mut r = StateReader::new(bytes, *b"SPRM", 1)?;
        self.t = r.f64()?;
        r.f64s_into(&mut self.u)?;
        r.f64s_into(&mut self.rail)?;
        self.force = r.f64()?;
        self.peak_acc = r.f64()?;
        r.finish()
    }
    fn reset(&mut self) -> SubResult<()> {
        *self = SprungMass::new(self.m, self.k, self.v);
        Ok(())
    }
}

/// (b) Yang & Yau: (peak midspan deflection (m), peak |sprung-mass acceleration| (m/s²)).
pub fn yang_yau() -> Result<(f64, f64), DynamicsError> {
    let (l, ei, m) = (25.0, 2.87e9 * 2.9, 2303.0);
    let v = 100.0 / 3.6;
    let modes = BridgeModes::analytic(AnalyticBeam::vertical_only(l, m, ei, 10));
    let mut bridge = one_wheelset_on_straight_track(modes);
    bridge
        .set_real(&[vr(&bridge, "speed_kmh")], &[100.0])
        .map_err(e)?;
    let vd = vr(&bridge, "span[0].midspan_vertical_disp");
    let comps: Vec<Box<dyn Subsystem>> = vec![
        Box::new(SprungMass::new(5750.0, 1595e3, v)),
        Box::new(bridge),
    ];
    let conns = System::connections_by_name(&comps);
    let mut sys = System::new(comps, conns).map_err(e)?;
    let h = 1e-4;
    let steps = (l / v / h).round() as usize;
    sys.initialize(0.0, Some(l / v)).map_err(e)?;
    let mut peak: f64 = 0.0;
    let mut w = [0.0];
    let algo = Algorithm::Iterative {
        tolerance: 1e-10,
        max_iterations: 20,
    };
    let mut acc_peak: f64 = 0.0;
    for k in 0..steps {
        sys.step(k as f64 * h, h, algo).map_err(e)?;
        sys.components[1].get_real(&[vd], &mut w).map_err(e)?;
        peak = peak.max(-w[0]);
        let mut st = Vec::new();
        sys.components[0].save_state(&mut st).map_err(e)?;
        let mut r = StateReader::new(&st, *b"SPRM", 1).map_err(e)?;
        let _t = r.f64().map_err(e)?;
        let u = r.f64s().map_err(e)?;
        acc_peak = acc_peak.max(u[2].abs());
    }
    Ok((peak, acc_peak))
}

/// (c) Net lateral wheel–rail force of one wagon settled on a curve of radius `r` (m),
/// cant `cant_m` (m over 1.5 m), at `kmh`, through the train subsystem (N).
pub fn steady_curving(
    vehicle: &VehicleParams,
    r: f64,
    cant_m: f64,
    kmh: f64,
) -> Result<f64, DynamicsError> {
    let mut train = TrainSubsystem::new(Consist::single(vehicle.clone()));
    let n = train.n_wheelsets();
    train
        .set_real(&[vr(&train, "speed_kmh")], &[kmh])
        .map_err(e)?;
    train.setup(0.0, None).map_err(e)?;
    train.initialize().map_err(e)?;
    let h = 1e-3;
    // Straight-track equilibrium at the first step, then the curve.
    train.do_step(0.0, h).map_err(e)?;
    let gamma = (cant_m / 1.5).asin();
    for j in 0..n {
        let c = vr(&train, &format!("wheelset[{j}].curvature"));
        let g = vr(&train, &format!("wheelset[{j}].cant"));
        train.set_real(&[c, g], &[1.0 / r, gamma]).map_err(e)?;
    }
    let fz: Vec<u32> = (0..n)
        .map(|j| vr(&train, &format!("wheelset[{j}].Fz")))
        .collect();
    let mut out = vec![0.0; n];
    let mut sum = 0.0;
    // The sudden curve excites lightly damped carbody modes: average the last 10 s of 40 s.
    for k in 1..40_000 {
        train.do_step(k as f64 * h, h).map_err(e)?;
        if k >= 30_000 {
            train.get_real(&fz, &mut out).map_err(e)?;
            sum += out.iter().sum::<f64>();
        }
    }
    Ok(sum / 9_999.0)
}

fn small_case(
    geometry: TrackGeometry,
    kmh: f64,
    class: Option<u8>,
    dt: f64,
) -> (SimulationCase, RunOptions) {
    let beam = AnalyticBeam::typical(32.0, 1, 200.0);
    let spec = curvebridge_bridge::BridgeSpec {
        id: "verify".into(),
        start_chainage_m: 200.0,
        n_spans: 1,
        span_m: 32.0,
        pier_heights_m: vec![],
        girder_b2_m: 1.8,
        pier_b2_m: 1.8,
        delta_h_m: 0.0,
    };
    let mut c = SimulationCase::new(
        spec,
        Speed::from_kmh(kmh).expect("verification speeds are in range"),
    );
    let mut consist = Consist::single(VehicleParams::embedded("df4").expect("embedded"));
    consist
        .vehicles
        .push(VehicleParams::embedded("c62-loaded").expect("embedded"));
    consist
        .vehicles
        .push(VehicleParams::embedded("c62-loaded").expect("embedded"));
    consist
        .vehicles
        .push(VehicleParams::embedded("c62-empty").expect("embedded"));
    let mut opts = RunOptions {
        geometry: Some(geometry),
        modes: Some(BridgeModes::analytic(beam)),
        consist,
        ..RunOptions::default()
    };
    c.irregularity = class.map(|cl| curvebridge_track::IrregularityParams::fra(cl, 1000.0, 7));
    opts.settings.dt = dt;
    (c, opts)
}

fn run_small(
    geometry: TrackGeometry,
    kmh: f64,
    class: Option<u8>,
    dt: f64,
) -> Result<SimulationOutput, DynamicsError> {
    let (c, o) = small_case(geometry, kmh, class, dt);
    simulate_with(&c, &o, &mut |_, _| {})
}

fn peaks(o: &SimulationOutput) -> Vec<(String, f64)> {
    let r = &o.result;
    let mut out = Vec::new();
    for (label, list) in [
        ("midspan_lateral_disp", &r.midspan_lateral_disp),
        ("midspan_lateral_acc", &r.midspan_lateral_acc),
        ("midspan_vertical_disp", &o.midspan_vertical_disp),
        ("midspan_vertical_acc", &r.midspan_vertical_acc),
        ("pier_top_lateral_disp", &r.pier_top_lateral_disp),
    ] {
        for p in list {
            out.push((format!("{label}[{}]", p.index), p.abs_max()));
        }
    }
    out
}

/// Run every case.
pub fn run_all() -> Result<Vec<CaseResult>, DynamicsError> {
    let mut out = Vec::new();
    for (alpha, daf) in [(0.1, 1.097), (0.5, 1.705), (1.0, 1.548)] {
        out.push(CaseResult::new(
            format!("a: Fryba moving force, midspan DAF, alpha = {alpha}"),
            fryba(alpha)?,
            daf,
            0.01,
        ));
    }
    let (w, a) = yang_yau()?;
    out.push(CaseResult::new(
        "b: Yang-Yau sprung mass, peak midspan deflection (m)",
        w,
        2.408e-3,
        0.02,
    ));
    out.push(CaseResult::new(
        "b: Yang-Yau sprung mass, peak sprung-mass acceleration (m/s2)",
        a,
        0.148,
        0.02,
    ));
    let wagon = VehicleParams::embedded("c62-loaded")?;
    for kmh in [40.0, 60.0, 80.0] {
        let v: f64 = kmh / 3.6;
        let expect = wagon.total_mass_kg() * (v * v / 400.0 - G * 0.06 / 1.5);
        let got = steady_curving(&wagon, 400.0, 0.06, kmh)?;
        out.push(CaseResult::new(format!("c: steady curving C62 loaded, R = 400 m, h = 60 mm, {kmh} km/h, net lateral force (N)"), got, expect, 0.02));
    }
    let straight = run_small(
        TrackGeometry::Uniform {
            curvature: 0.0,
            cant: 0.0,
        },
        60.0,
        None,
        1e-3,
    )?;
    let lat = straight
        .result
        .midspan_lateral_disp
        .iter()
        .map(|p| p.abs_max())
        .fold(0.0, f64::max);
    let lat_acc = straight
        .result
        .midspan_lateral_acc
        .iter()
        .map(|p| p.abs_max())
        .fold(0.0, f64::max);
    out.push(CaseResult::zero(
        "d: straight level smooth track, midspan lateral displacement (m, vs 1 mm)",
        lat,
        1e-3,
        1e-9,
    ));
    out.push(CaseResult::zero(
        "d: straight level smooth track, midspan lateral acceleration (m/s2, vs 1 m/s2)",
        lat_acc,
        1.0,
        1e-9,
    ));
    let curve = TrackGeometry::Uniform {
        curvature: 1.0 / 400.0,
        cant: (0.06f64 / 1.5).asin(),
    };
    let coarse = run_small(curve.clone(), 60.0, Some(5), 1e-3)?;
    let fine = run_small(curve, 60.0, Some(5), 5e-4)?;
    for ((name, c), (_, f)) in peaks(&coarse).into_iter().zip(peaks(&fine)) {
        out.push(CaseResult::new(
            format!("e: dt 1 ms vs 0.5 ms, R = 400 m, class 5, 60 km/h, peak {name}"),
            c,
            f,
            0.01,
        ));
    }
    out.extend(shared_approach()?);
    Ok(out)
}

/// Case (f): the small case's train with a 195 m approach and every vehicle integrated
/// from 200 m before the bridge, so that both loaded wagons enter the window on their own
/// and the second follows the first; with and without the shared approach.
fn shared_approach() -> Result<Vec<CaseResult>, DynamicsError> {
    let curve = TrackGeometry::Uniform {
        curvature: 1.0 / 400.0,
        cant: (0.06f64 / 1.5).asin(),
    };
    let run = |share: bool| {
        let (c, mut o) = small_case(curve.clone(), 60.0, Some(5), 1e-3);
        o.settings.approach_m = 195.0;
        o.settings.vehicle_settle_m = 200.0;
        o.settings.share_approach = share;
        simulate_with(&c, &o, &mut |_, _| {})
    };
    let (shared, own) = (run(true)?, run(false)?);
    // The running-safety peaks of the follower (vehicle 2, the second loaded wagon).
    let safety = |o: &SimulationOutput| {
        let s = &o.vehicle_safety[2];
        [
            ("derailment_coefficient", s.derailment_coefficient),
            ("wheel_unloading", s.wheel_unloading),
            ("wheelset_lateral_force", s.wheelset_lateral_force_n),
            ("carbody_lateral_acc", s.carbody_lateral_acc),
            ("carbody_vertical_acc", s.carbody_vertical_acc),
        ]
        .map(|(n, x)| (format!("follower {n}"), x))
    };
    let all = |o: &SimulationOutput| peaks(o).into_iter().chain(safety(o)).collect::<Vec<_>>();
    Ok(all(&shared)
        .into_iter()
        .zip(all(&own))
        .map(|((name, s), (_, o))| {
            CaseResult::new(
                format!(
                    "f: shared approach vs own approach, R = 400 m, class 5, 60 km/h, peak {name}"
                ),
                s,
                o,
                1e-3,
            )
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fryba_daf_physics_md_table_1pct() {
        for (alpha, daf) in [(0.1, 1.097), (0.5, 1.705), (1.0, 1.548)] {
            let got = fryba(alpha).unwrap();
            assert!(
                (got - daf).abs() / daf < 0.01,
                "alpha {alpha}: {got} vs {daf}"
            );
        }
    }

    #[test]
    fn yang_yau_sprung_mass_physics_md_2pct() {
        let (w, a) = yang_yau().unwrap();
        assert!((w - 2.408e-3).abs() / 2.408e-3 < 0.02, "deflection {w}");
        assert!((a - 0.148).abs() / 0.148 < 0.02, "acceleration {a}");
    }
}
