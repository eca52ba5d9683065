//! Numerical knobs of a run, in one documented struct (passed down, never global), and
//! the train speed as the solver holds it (m/s, validated once where it enters).

use curvebridge_bridge::ModalSettings;
use serde::{Deserialize, Serialize};

/// km/h per m/s.
pub const KMH_PER_M_S: f64 = 3.6;

/// A train speed, checked once where it enters (CLI, study case, FMU parameter): in
/// (0, 400] km/h. The solver reads it in m/s ([`Speed::m_s`]); [`Speed::kmh`] is the
/// value as given, for reports and the subsystems' `speed_kmh` parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Speed {
    kmh: f64,
    m_s: f64,
}

impl Speed {
    /// Highest speed accepted (km/h).
    pub const MAX_KMH: f64 = 400.0;

    /// The speed `kmh` (km/h); an error names the value unless it is in (0, 400].
    pub fn from_kmh(kmh: f64) -> Result<Speed, crate::DynamicsError> {
        if !(kmh.is_finite() && kmh > 0.0 && kmh <= Self::MAX_KMH) {
            return Err(crate::DynamicsError::Invalid(format!(
                "speed {kmh} km/h is not in (0, {}]",
                Self::MAX_KMH
            )));
        }
        Ok(Speed {
            kmh,
            m_s: kmh / KMH_PER_M_S,
        })
    }

    /// Any finite speed `kmh`, unchecked against the train's range: the bridge's
    /// convective speed (v ∂/∂s of the rails), which a moving-load check may set to any
    /// value. Non-finite values are rejected where the parameter enters.
    pub fn any_kmh(kmh: f64) -> Speed {
        Speed {
            kmh,
            m_s: kmh / KMH_PER_M_S,
        }
    }

    /// The speed in m/s.
    #[inline]
    pub fn m_s(self) -> f64 {
        self.m_s
    }

    /// The speed in km/h, as it was given.
    #[inline]
    pub fn kmh(self) -> f64 {
        self.kmh
    }
}

/// Solver settings. Every field has a documented unit and default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolverSettings {
    /// Time step (s). Default 0.001. Newmark average acceleration is unconditionally
    /// stable; the contact corrections are lagged one step, so keep v·dt ≲ 25 mm.
    pub dt: f64,
    /// Coupling tolerance: a step has converged when no wheel–rail force of a wheelset on
    /// the bridge changed between two passes by more than `coupling_tolerance` × its
    /// static axle load (–). Default 1e-4.
    pub coupling_tolerance: f64,
    /// Maximum coupling passes per step (–). Default 20.
    pub max_iterations: usize,
    /// The bridge's modal basis: cut-off frequency, minimum number of modes, modal
    /// damping ratio (defaults: [`ModalSettings::default`], written once there).
    #[serde(default)]
    pub modal: ModalSettings,
    /// Low-pass corner for deck accelerations before taking peaks (Hz). Default 20.
    pub acceleration_filter_hz: f64,
    /// Distance the leading wheelset runs before it reaches the bridge (m). Default 40.
    pub approach_m: f64,
    /// Free vibration after the last axle has left the bridge (s). Default 2.
    pub free_vibration_s: f64,
    /// Length over which the irregularity fades in at the start of the run (m). Default 20.
    pub irregularity_fade_m: f64,
    /// Integrate each vehicle only from `vehicle_settle_m` before the bridge until its
    /// last axle has left the bridge (the train subsystem's dynamic window); `false`
    /// integrates every vehicle over the whole run. Default true. No bridge response can
    /// depend on a vehicle after it has left; before, 100 m of running from steady-curving
    /// equilibrium leaves every peak bridge response within 0.01 % of the full run
    /// (`cargo run --release -p curvebridge-dynamics --example window_check`). Running-
    /// safety peaks are then maxima over the window.
    #[serde(default = "default_true")]
    pub vehicle_window: bool,
    /// Distance every vehicle (but the first, which runs `approach_m`) is integrated
    /// before its leading wheelset reaches the bridge, with the dynamic window (m).
    /// Default 100.
    #[serde(default = "default_settle_m")]
    pub vehicle_settle_m: f64,
    /// With the dynamic window: only the first vehicle of each kind runs the approach; an
    /// equal vehicle behind it starts [`SHARED_APPROACH_END_M`] before the bridge from
    /// that one's recorded state there (rigid track is the same under every wheelset; the
    /// train subsystem's `approach` module). Default true. Peaks within 0.1 % of every
    /// vehicle running its own approach (docs/study.md, "What a case costs").
    #[serde(default = "default_true")]
    pub share_approach: bool,
}

/// Where the shared approach ends: this far before the bridge (m), with the follower's
/// every wheelset still on rigid track.
pub const SHARED_APPROACH_END_M: f64 = 5.0;

fn default_settle_m() -> f64 {
    100.0
}

fn default_true() -> bool {
    true
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            dt: 1e-3,
            coupling_tolerance: 1e-4,
            max_iterations: 20,
            modal: ModalSettings::default(),
            acceleration_filter_hz: 20.0,
            approach_m: 40.0,
            free_vibration_s: 2.0,
            irregularity_fade_m: 20.0,
            vehicle_window: true,
            vehicle_settle_m: default_settle_m(),
            share_approach: true,
        }
    }
}

/// Where a run starts, how long it lasts, and the parameter values of the two subsystems
/// that make it: what `simulate` sets, and what another master needs to reproduce it.
#[derive(Debug, Clone, PartialEq)]
pub struct RunPlan {
    /// Chainage of the leading wheelset at t = 0 (m).
    pub start_chainage_m: f64,
    /// Run length (s) and the number of steps of `dt` that cover it.
    pub t_end_s: f64,
    pub steps: usize,
    /// (parameter, value) of the train and of the track–bridge subsystem.
    pub train: Vec<(&'static str, f64)>,
    pub bridge: Vec<(&'static str, f64)>,
}

impl SolverSettings {
    /// The run of a train whose last wheelset is `last_wheelset_offset_m` behind the first
    /// over a bridge on chainages `bridge_m` (start, end) at `speed`: the leading
    /// wheelset `approach_m` before the bridge, the irregularity fading in from there,
    /// the dynamic window when `vehicle_window` is set, and `free_vibration_s` after the
    /// last axle has left.
    pub fn run_plan(
        &self,
        bridge_m: (f64, f64),
        last_wheelset_offset_m: f64,
        speed: Speed,
    ) -> RunPlan {
        let (lo, hi) = bridge_m;
        let s0 = lo - self.approach_m;
        let t_end_s = (hi - (s0 - last_wheelset_offset_m)) / speed.m_s() + self.free_vibration_s;
        let mut train = vec![("speed_kmh", speed.kmh()), ("start_chainage_m", s0)];
        if self.vehicle_window {
            train.push(("dynamic_from_m", lo - self.vehicle_settle_m));
            train.push(("dynamic_to_m", hi));
            if self.share_approach {
                train.push(("approach_shared_to_m", lo - SHARED_APPROACH_END_M));
            }
        }
        RunPlan {
            start_chainage_m: s0,
            t_end_s,
            steps: (t_end_s / self.dt).ceil() as usize,
            train,
            bridge: vec![
                ("speed_kmh", speed.kmh()),
                ("irregularity_fade_start_m", s0),
                ("irregularity_fade_m", self.irregularity_fade_m),
            ],
        }
    }

    /// Check ranges (the modal fields by [`ModalSettings::validate`]); errors name the
    /// field and value.
    pub fn validate(&self) -> Result<(), crate::DynamicsError> {
        let bad = |f: &str, v: f64| {
            Err(crate::DynamicsError::Invalid(format!(
                "solver setting `{f}` = {v} is out of range"
            )))
        };
        if !(self.dt.is_finite() && self.dt > 0.0 && self.dt <= 0.01) {
            return bad("dt", self.dt);
        }
        if !(self.coupling_tolerance.is_finite() && self.coupling_tolerance > 0.0) {
            return bad("coupling_tolerance", self.coupling_tolerance);
        }
        if self.max_iterations == 0 {
            return bad("max_iterations", 0.0);
        }
        self.modal
            .validate()
            .map_err(|e| crate::DynamicsError::Invalid(format!("solver settings: {e}")))?;
        if !(self.acceleration_filter_hz.is_finite() && self.acceleration_filter_hz > 0.0) {
            return bad("acceleration_filter_hz", self.acceleration_filter_hz);
        }
        if !(self.approach_m.is_finite() && self.approach_m >= 0.0) {
            return bad("approach_m", self.approach_m);
        }
        if !(self.free_vibration_s.is_finite() && self.free_vibration_s >= 0.0) {
            return bad("free_vibration_s", self.free_vibration_s);
        }
        if !(self.vehicle_settle_m.is_finite() && self.vehicle_settle_m >= 0.0) {
            return bad("vehicle_settle_m", self.vehicle_settle_m);
        }
        if !(self.irregularity_fade_m.is_finite() && self.irregularity_fade_m >= 0.0) {
            return bad("irregularity_fade_m", self.irregularity_fade_m);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speed_is_checked_once_and_kept_as_given() {
        let v = Speed::from_kmh(72.0).unwrap();
        assert_eq!((v.kmh(), v.m_s()), (72.0, 20.0));
        for bad in [0.0, -1.0, 400.5, f64::NAN, f64::INFINITY] {
            assert!(Speed::from_kmh(bad).is_err(), "{bad}");
        }
        assert_eq!(Speed::any_kmh(720.0).m_s(), 200.0);
    }

    #[test]
    fn modal_settings_are_validated_by_their_own_rule() {
        let mut s = SolverSettings::default();
        assert!(s.validate().is_ok());
        s.modal.damping_ratio = 1.5;
        let e = s.validate().unwrap_err().to_string();
        assert!(e.contains("damping_ratio = 1.5"), "{e}");
    }

    #[test]
    fn run_plan_converts_the_speed_once() {
        // 40 m approach + 32 m bridge + 100 m train at 20 m/s: 8.6 s, plus 2 s free
        // vibration; the subsystems get the speed as given in km/h.
        let s = SolverSettings::default();
        let plan = s.run_plan((200.0, 232.0), 100.0, Speed::from_kmh(72.0).unwrap());
        assert!((plan.t_end_s - 10.6).abs() < 1e-12, "{}", plan.t_end_s);
        assert_eq!(plan.steps, 10_600);
        assert!(plan.train.contains(&("speed_kmh", 72.0)));
        assert!(plan.bridge.contains(&("speed_kmh", 72.0)));
    }
}
