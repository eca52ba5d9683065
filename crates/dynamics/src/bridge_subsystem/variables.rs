//! The variable table of the track–bridge subsystem (names, units, value references
//! in declaration order: the parameters, the wheelset inputs and outputs as two
//! consecutive blocks, the monitors with their running peaks) and its
//! `curvebridge_cosim::Subsystem` interface.

use super::{
    BridgeSubsystem, INPUT_UNITS, N_IN, OUTPUT_UNITS, PIER_OUT, SPAN_OUT, WHEELSET_INPUTS,
    WHEELSET_OUTPUTS, fields,
};
use crate::settings::Speed;
use curvebridge_bridge::ModalSettings;
use curvebridge_cosim::{
    Causality, Result, Start, Subsystem, SubsystemError, VarTable, Variable, all_finite, check_len,
};

/// The value references of the subsystem's Integer and String parameters.
pub mod vr {
    /// Integer `irregularity_class`: FRA class 1–6, 0 = none.
    pub const IRREGULARITY_CLASS: u32 = 0;
    /// Integer `irregularity_seed`: the low 32 bits of the 64-bit seed (as an Int32's bits).
    pub const IRREGULARITY_SEED: u32 = 1;
    /// Integer `min_modes`.
    pub const MIN_MODES: u32 = 2;
    /// Integer `irregularity_seed_high`: the high 32 bits of the 64-bit seed.
    pub const IRREGULARITY_SEED_HIGH: u32 = 3;
    /// String `bridge_id`.
    pub const BRIDGE_ID: u32 = 0;
}

/// A monitored output: name and unit.
type Named = (&'static str, &'static str);

/// Start value of `speed_kmh` (km/h).
const DEFAULT_SPEED_KMH: f64 = 60.0;
/// Start value of `irregularity_fade_m` (m).
pub(super) const DEFAULT_FADE_M: f64 = 20.0;
/// Start chainage of a wheelset input: far off the bridge, so "not on the track" (m).
pub(super) const OFF_TRACK_S: f64 = -1.0e9;

/// What a Real value reference stands for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum RealRole {
    Speed,
    Damping,
    Cutoff,
    FadeStart,
    FadeLen,
    Input(usize, usize),
    Output(usize, usize),
    /// (slot, peak?) into the monitor value arrays.
    Monitor(usize, bool),
}

/// The two Int32 parameters that carry a 64-bit irregularity seed exactly: the seed's low 32
/// bits (`irregularity_seed`) and its high 32 bits (`irregularity_seed_high`), each as the
/// bits of an Int32. A seed below 2³¹ is `irregularity_seed` alone.
pub fn seed_parts(seed: u64) -> (i32, i32) {
    (seed_low(seed), seed_high(seed))
}

/// `irregularity_seed`'s value for `seed`.
fn seed_low(seed: u64) -> i32 {
    seed as u32 as i32
}

/// `irregularity_seed_high`'s value for `seed`.
fn seed_high(seed: u64) -> i32 {
    (seed >> 32) as u32 as i32
}

/// `seed` with its low 32 bits replaced by the bits of `low`.
fn seed_with_low(seed: u64, low: i32) -> u64 {
    (seed & !0xFFFF_FFFF) | u64::from(low as u32)
}

/// `seed` with its high 32 bits replaced by the bits of `high`.
fn seed_with_high(seed: u64, high: i32) -> u64 {
    (seed & 0xFFFF_FFFF) | (u64::from(high as u32) << 32)
}

pub(super) fn default_speed() -> Speed {
    Speed::any_kmh(DEFAULT_SPEED_KMH)
}

/// A family of monitored outputs: its name, its (output, unit) pairs, how many members.
type MonitorFamily = (&'static str, &'static [Named], usize);

/// Monitor slots of `max_spans` spans: 4 per span, 2 per pier.
pub(super) fn monitor_count(max_spans: usize) -> usize {
    SPAN_OUT.len() * max_spans + PIER_OUT.len() * max_spans.saturating_sub(1)
}

/// The variables of a bridge of up to `max_spans` spans under `n_ws` wheelsets.
pub(super) fn table(n_ws: usize, max_spans: usize, bridge_id: &str) -> VarTable<RealRole> {
    let mut t = VarTable::new();
    let d = ModalSettings::default();
    t.parameters([
        (
            "speed_kmh",
            "km/h",
            DEFAULT_SPEED_KMH,
            "train speed (convective rail velocity v ∂/∂s)",
            RealRole::Speed,
        ),
        (
            "damping_ratio",
            "1",
            d.damping_ratio,
            "modal damping ratio of every mode",
            RealRole::Damping,
        ),
        (
            "mode_cutoff_hz",
            "Hz",
            d.cutoff_hz,
            "keep modes below this frequency",
            RealRole::Cutoff,
        ),
        (
            "irregularity_fade_start_m",
            "m",
            0.0,
            "chainage where the irregularity starts fading in",
            RealRole::FadeStart,
        ),
        (
            "irregularity_fade_m",
            "m",
            DEFAULT_FADE_M,
            "fade-in length of the irregularity",
            RealRole::FadeLen,
        ),
    ]);
    let inputs = t.indexed(
        "wheelset",
        n_ws,
        &fields(&WHEELSET_INPUTS, &INPUT_UNITS),
        Causality::Input,
        |k| match k {
            0 => "chainage of the wheelset",
            4 => "1: the train reads this wheelset's rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)",
            _ => "force/moment of the wheelset on the rails, moving track frame",
        },
        RealRole::Input,
    );
    for w in inputs.chunks_exact_mut(WHEELSET_INPUTS.len()) {
        w[0].start = Some(Start::Real(OFF_TRACK_S));
        w[4].start = Some(Start::Real(1.0));
    }
    t.indexed(
        "wheelset",
        n_ws,
        &fields(&WHEELSET_OUTPUTS, &OUTPUT_UNITS),
        Causality::Output,
        |_| "rail under the wheelset (bridge + irregularity) / track geometry",
        RealRole::Output,
    );
    // Monitored responses: every span's, then every pier's, each with its running peak.
    let mut slot = 0;
    let families: [MonitorFamily; 2] = [
        ("span", &SPAN_OUT, max_spans),
        ("pier", &PIER_OUT, max_spans.saturating_sub(1)),
    ];
    for (family, outputs, count) in families {
        for i in 0..count {
            for &(name, unit) in outputs {
                for peak in [false, true] {
                    let suffix = if peak { "_peak" } else { "" };
                    t.real(
                        format!("{family}[{i}].{name}{suffix}"),
                        Causality::Output,
                        unit,
                        "monitored response",
                        RealRole::Monitor(slot, peak),
                    );
                }
                slot += 1;
            }
        }
    }
    for (name, start, desc) in [
        (
            "irregularity_class",
            Start::Integer(0),
            "FRA class 1–6, 0 = no irregularity",
        ),
        (
            "irregularity_seed",
            Start::Integer(1),
            "seed of the irregularity phases: its low 32 bits (irregularity_seed_high holds the rest)",
        ),
        (
            "min_modes",
            Start::Integer(d.min_modes as i32),
            "keep at least this many modes",
        ),
        (
            "bridge_id",
            Start::String(bridge_id.to_string()),
            "which bridge of the inventory",
        ),
        (
            "irregularity_seed_high",
            Start::Integer(0),
            "high 32 bits of the 64-bit irregularity seed (irregularity_seed holds the low 32)",
        ),
    ] {
        t.other_parameter(name, start, desc);
    }
    t
}

impl Subsystem for BridgeSubsystem {
    fn model_name(&self) -> &str {
        "curvebridge_bridge"
    }

    fn variables(&self) -> &[Variable] {
        self.table.variables()
    }

    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        check_len("set_real", vr.len(), values.len())?;
        if let Some(o) = self.input_block.offset(vr)
            && all_finite(values)
        {
            self.inputs[o..o + vr.len()].copy_from_slice(values);
            return Ok(());
        }
        for (&r, &x) in vr.iter().zip(values) {
            let role = self.table.role(r)?;
            self.table.check_finite(r, x)?;
            let param = |b: &Self| -> Result<()> {
                if b.built.is_some() {
                    Err(b.table.not_settable(r, "after initialisation"))
                } else {
                    Ok(())
                }
            };
            match role {
                RealRole::Speed => {
                    param(self)?;
                    self.speed = Speed::any_kmh(x)
                }
                RealRole::Damping => {
                    param(self)?;
                    if !(0.0..1.0).contains(&x) {
                        return Err(SubsystemError::InvalidValue {
                            name: "damping_ratio".into(),
                            reason: format!("{x} is not in [0, 1)"),
                        });
                    }
                    self.modal.damping_ratio = x
                }
                RealRole::Cutoff => {
                    param(self)?;
                    self.modal.cutoff_hz = x
                }
                RealRole::FadeStart => {
                    param(self)?;
                    self.fade_start_m = x
                }
                RealRole::FadeLen => {
                    param(self)?;
                    self.fade_m = x.max(0.0)
                }
                RealRole::Input(j, k) => self.inputs[N_IN * j + k] = x,
                _ => return Err(self.table.not_settable(r, "(it is an output)")),
            }
        }
        Ok(())
    }

    fn get_real(&self, vr: &[u32], values: &mut [f64]) -> Result<()> {
        check_len("get_real", vr.len(), values.len())?;
        for (block, array) in [
            (&self.output_block, &self.outputs),
            (&self.input_block, &self.inputs),
        ] {
            if let Some(o) = block.offset(vr) {
                values.copy_from_slice(&array[o..o + vr.len()]);
                return Ok(());
            }
        }
        for (&r, o) in vr.iter().zip(values.iter_mut()) {
            *o = match self.table.role(r)? {
                RealRole::Speed => self.speed.kmh(),
                RealRole::Damping => self.modal.damping_ratio,
                RealRole::Cutoff => self.modal.cutoff_hz,
                RealRole::FadeStart => self.fade_start_m,
                RealRole::FadeLen => self.fade_m,
                RealRole::Input(j, k) => self.inputs[N_IN * j + k],
                RealRole::Output(j, k) => self.outputs[8 * j + k],
                RealRole::Monitor(s, false) => self.mon[s],
                RealRole::Monitor(s, true) => self.mon_peak[s],
            };
        }
        Ok(())
    }

    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<()> {
        check_len("set_integer", vr.len(), values.len())?;
        for (&r, &x) in vr.iter().zip(values) {
            if self.built.is_some() {
                return Err(SubsystemError::NotSettable {
                    name: format!("integer {r}"),
                    when: "after initialisation".into(),
                });
            }
            match r {
                vr::IRREGULARITY_CLASS if (0..=6).contains(&x) => self.irr_class = x,
                vr::IRREGULARITY_CLASS => {
                    return Err(SubsystemError::InvalidValue {
                        name: "irregularity_class".into(),
                        reason: format!("{x} is not 0 (none) or an FRA class 1–6"),
                    });
                }
                vr::IRREGULARITY_SEED => self.irr_seed = seed_with_low(self.irr_seed, x),
                vr::IRREGULARITY_SEED_HIGH => self.irr_seed = seed_with_high(self.irr_seed, x),
                vr::MIN_MODES if x >= 1 => self.modal.min_modes = x as usize,
                vr::MIN_MODES => {
                    return Err(SubsystemError::InvalidValue {
                        name: "min_modes".into(),
                        reason: format!("{x} < 1"),
                    });
                }
                _ => return Err(SubsystemError::UnknownValueReference(r)),
            }
        }
        Ok(())
    }

    fn get_integer(&self, vr: &[u32], values: &mut [i32]) -> Result<()> {
        check_len("get_integer", vr.len(), values.len())?;
        for (&r, o) in vr.iter().zip(values.iter_mut()) {
            *o = match r {
                vr::IRREGULARITY_CLASS => self.irr_class,
                vr::IRREGULARITY_SEED => seed_low(self.irr_seed),
                vr::IRREGULARITY_SEED_HIGH => seed_high(self.irr_seed),
                vr::MIN_MODES => self.modal.min_modes as i32,
                _ => return Err(SubsystemError::UnknownValueReference(r)),
            };
        }
        Ok(())
    }

    fn set_string(&mut self, vr: &[u32], values: &[&str]) -> Result<()> {
        check_len("set_string", vr.len(), values.len())?;
        for (&r, &x) in vr.iter().zip(values) {
            if r != vr::BRIDGE_ID {
                return Err(SubsystemError::UnknownValueReference(r));
            }
            if self.built.is_some() {
                return Err(SubsystemError::NotSettable {
                    name: "bridge_id".into(),
                    when: "after initialisation".into(),
                });
            }
            self.bridge_id = x.to_string();
        }
        Ok(())
    }

    fn get_string(&self, vr: &[u32], values: &mut [String]) -> Result<()> {
        check_len("get_string", vr.len(), values.len())?;
        for (&r, o) in vr.iter().zip(values.iter_mut()) {
            if r != vr::BRIDGE_ID {
                return Err(SubsystemError::UnknownValueReference(r));
            }
            *o = self.bridge_id.clone();
        }
        Ok(())
    }

    fn can_interpolate_inputs(&self) -> bool {
        true
    }

    fn max_output_derivative_order(&self) -> u32 {
        1
    }

    fn set_real_input_derivatives(&mut self, vr: &[u32], order: u32, values: &[f64]) -> Result<()> {
        self.set_input_derivatives(vr, order, values)
    }

    fn get_real_output_derivatives(
        &self,
        vr: &[u32],
        order: u32,
        values: &mut [f64],
    ) -> Result<()> {
        self.output_derivatives(vr, order, values)
    }

    fn setup(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()> {
        self.t = start_time;
        self.stop_time_hint = stop_time;
        Ok(())
    }

    fn initialize(&mut self) -> Result<()> {
        self.build_model(self.stop_time_hint)?;
        self.mon.fill(0.0);
        self.mon_peak.fill(0.0);
        self.mon_filter.fill([0.0; 4]);
        self.compute_outputs();
        self.update_monitors(0.0);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        curvebridge_cosim::check_step(self.built.is_some(), t, h)?;
        self.begin_step(h);
        self.advance(h);
        self.compute_outputs();
        self.update_monitors(h);
        self.t = t + h;
        if self.q.iter().any(|x| !x.is_finite()) {
            return Err(SubsystemError::Step {
                t,
                reason: "bridge response is not finite".into(),
            });
        }
        Ok(())
    }

    fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        self.write_state(out);
        Ok(())
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        self.read_state(bytes)?;
        self.clear_input_derivatives();
        Ok(())
    }

    fn reset(&mut self) -> Result<()> {
        let fresh = Self::build(
            self.geometry.clone(),
            std::mem::take(&mut self.specs),
            self.fixed_modes.take(),
            self.n_ws,
            self.max_spans,
            String::new(),
        );
        let id = if fresh.specs.is_empty() {
            String::new()
        } else {
            fresh.specs[0].id.clone()
        };
        *self = fresh;
        self.bridge_id = id;
        Ok(())
    }
}
