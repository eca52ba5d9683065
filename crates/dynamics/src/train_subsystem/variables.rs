//! The variable table of the train subsystem (the parameters, the wheelset inputs and
//! outputs as two consecutive blocks, the running peaks over the train) and its
//! `curvebridge_cosim::Subsystem` interface.

use super::{Phase, TrainSubsystem};
use crate::bridge_subsystem::{
    INPUT_UNITS, OUTPUT_UNITS, WHEELSET_INPUTS, WHEELSET_OUTPUTS, fields,
};
use crate::settings::Speed;
use curvebridge_cosim::{
    Causality, Result, Subsystem, SubsystemError, VarTable, Variable, all_finite, check_len,
};

/// Start value of `speed_kmh` (km/h).
const DEFAULT_SPEED_KMH: f64 = 60.0;

const PEAK_NAMES: [(&str, &str); 5] = [
    ("train.derailment_coefficient_peak", "1"),
    ("train.wheel_unloading_peak", "1"),
    ("train.wheelset_lateral_force_peak", "N"),
    ("train.carbody_lateral_acc_peak", "m/s2"),
    ("train.carbody_vertical_acc_peak", "m/s2"),
];

/// What a Real value reference stands for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Role {
    Speed,
    Start,
    DynamicFrom,
    DynamicTo,
    SharedTo,
    InternalStep,
    Input(usize, usize),
    Output(usize, usize),
    Peak(usize),
}

pub(super) fn default_speed() -> Speed {
    Speed::from_kmh(DEFAULT_SPEED_KMH).expect("the default speed is in range")
}

/// The `speed_kmh` parameter, checked as every speed entering the solver.
fn speed_parameter(x: f64) -> Result<Speed> {
    Speed::from_kmh(x).map_err(|e| SubsystemError::InvalidValue {
        name: "speed_kmh".into(),
        reason: e.to_string(),
    })
}

/// The variables of a train of `n` wheelsets. Its inputs are the bridge's outputs and
/// its outputs the bridge's inputs, with the same names and units.
/// The forces' `nominal` is the wheelset's static axle load `axle[j]` (the moment's, that
/// times the rail semi-spacing): the scale of `simulate`'s coupling convergence measure.
pub(super) fn table(axle: &[f64]) -> VarTable<Role> {
    let n = axle.len();
    let mut t = VarTable::new();
    let (from, to) = super::DYNAMIC_WINDOW_DEFAULT_M;
    t.parameters([
        (
            "speed_kmh",
            "km/h",
            DEFAULT_SPEED_KMH,
            "train speed",
            Role::Speed,
        ),
        (
            "start_chainage_m",
            "m",
            0.0,
            "chainage of wheelset 0 at the start time",
            Role::Start,
        ),
        (
            "dynamic_from_m",
            "m",
            from,
            "a vehicle is integrated once its leading wheelset has reached this chainage",
            Role::DynamicFrom,
        ),
        (
            "dynamic_to_m",
            "m",
            to,
            "a vehicle is frozen once its trailing wheelset has passed this chainage",
            Role::DynamicTo,
        ),
    ]);
    t.indexed(
        "wheelset",
        n,
        &fields(&WHEELSET_OUTPUTS, &OUTPUT_UNITS),
        Causality::Input,
        |_| "rail under the wheelset / track geometry",
        Role::Input,
    );
    let outputs = t.indexed(
        "wheelset",
        n,
        &fields(&WHEELSET_INPUTS, &INPUT_UNITS),
        Causality::Output,
        |k| match k {
            0 => "chainage of the wheelset",
            4 => "1 when the train reads this wheelset's rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)",
            _ => "load of the wheelset on the rails, moving track frame",
        },
        Role::Output,
    );
    for (i, v) in outputs.iter_mut().enumerate() {
        let (j, k) = (i / WHEELSET_INPUTS.len(), i % WHEELSET_INPUTS.len());
        v.nominal = match k {
            0 | 4 => None,
            3 => Some(axle[j] * crate::bridge_subsystem::RAIL_SEMI_SPACING_M),
            _ => Some(axle[j]),
        };
    }
    for (i, (name, u)) in PEAK_NAMES.iter().enumerate() {
        t.real(
            *name,
            Causality::Output,
            u,
            "running maximum over the train",
            Role::Peak(i),
        );
    }
    // Last, so that every earlier value reference stays what it was before it came.
    t.parameters([(
        "approach_shared_to_m",
        "m",
        from,
        "rails before this chainage are rigid track, the same under every wheelset: a vehicle equal to one ahead of it starts its integration here from that one's recorded state instead of running the approach itself",
        Role::SharedTo,
    )]);
    t.parameters([(
        "internal_step_s",
        "s",
        super::DEFAULT_INTERNAL_STEP_S,
        "step the vehicles are integrated at: a longer communication step is taken as several internal steps, the rail inputs extrapolated by the derivatives the master set (else held); a step that is no multiple of it as equal shorter ones",
        Role::InternalStep,
    )]);
    t
}

impl Subsystem for TrainSubsystem {
    fn model_name(&self) -> &str {
        "curvebridge_train"
    }

    fn variables(&self) -> &[Variable] {
        self.table.variables()
    }

    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<()> {
        check_len("set_real", vr.len(), values.len())?;
        if let Some(o) = self.input_block.offset(vr)
            && all_finite(values)
        {
            self.rail_values_mut()[o..o + vr.len()].copy_from_slice(values);
            return Ok(());
        }
        for (&r, &x) in vr.iter().zip(values) {
            let role = self.table.role(r)?;
            self.table.check_finite(r, x)?;
            match role {
                Role::Speed
                | Role::Start
                | Role::DynamicFrom
                | Role::DynamicTo
                | Role::SharedTo
                | Role::InternalStep
                    if !self.vehicles.is_empty() =>
                {
                    return Err(self.table.not_settable(r, "after initialisation"));
                }
                Role::Speed => self.speed = speed_parameter(x)?,
                Role::Start => self.start_s = x,
                Role::DynamicFrom => self.dyn_from = x,
                Role::DynamicTo => self.dyn_to = x,
                Role::SharedTo => self.shared_to = x,
                Role::InternalStep => {
                    self.h_int = crate::substep::check_internal_step(x).map_err(|reason| {
                        SubsystemError::InvalidValue {
                            name: "internal_step_s".into(),
                            reason,
                        }
                    })?
                }
                Role::Input(j, k) => self.rail_values_mut()[8 * j + k] = x,
                _ => return Err(self.table.not_settable(r, "(it is an output)")),
            }
        }
        Ok(())
    }

    fn get_real(&self, vr: &[u32], values: &mut [f64]) -> Result<()> {
        check_len("get_real", vr.len(), values.len())?;
        if let Some(o) = self.output_block.offset(vr) {
            self.outputs_from(o, values);
            return Ok(());
        }
        if let Some(o) = self.input_block.offset(vr) {
            values.copy_from_slice(&self.rail_values()[o..o + vr.len()]);
            return Ok(());
        }
        let peaks = self.peak_values();
        for (&r, o) in vr.iter().zip(values.iter_mut()) {
            *o = match self.table.role(r)? {
                Role::Speed => self.speed.kmh(),
                Role::Start => self.start_s,
                Role::DynamicFrom => self.dyn_from,
                Role::DynamicTo => self.dyn_to,
                Role::SharedTo => self.shared_to,
                Role::InternalStep => self.h_int,
                Role::Input(j, k) => self.rail_values()[8 * j + k],
                Role::Output(j, k) => self.output(j, k),
                Role::Peak(i) => peaks[i],
            };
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

    fn setup(&mut self, start_time: f64, _stop_time: Option<f64>) -> Result<()> {
        self.t0 = start_time;
        self.t = start_time;
        Ok(())
    }

    fn initialize(&mut self) -> Result<()> {
        self.phase = vec![Phase::Waiting; self.consist.vehicles.len()];
        self.build(self.h_int).map_err(|e| match e {
            SubsystemError::Initialization(m) => {
                SubsystemError::Initialization(format!("internal_step_s = {} s: {m}", self.h_int))
            }
            e => e,
        })?;
        self.find_leaders();
        self.equilibrate()?;
        self.equilibrated = false;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        curvebridge_cosim::check_step(!self.vehicles.is_empty(), t, h)?;
        let (n, hs) = crate::substep::plan(h, self.h_int);
        self.begin_step(h, n);
        self.substeps = n;
        if n == 1 {
            return self.step_once(t, h);
        }
        // Sub-steps at the internal step (`crate::substep`), the rails extrapolated to the
        // end of each or held.
        let extrapolated = self.has_input_derivatives;
        for i in 0..n {
            if extrapolated {
                let tau = crate::substep::elapsed(i, n, hs, h);
                let (base, d1, d2) = (
                    std::mem::take(&mut self.rail_base),
                    std::mem::take(&mut self.rail_d1),
                    std::mem::take(&mut self.rail_d2),
                );
                crate::substep::extrapolate_to(self.rail_values_mut(), &base, &d1, &d2, tau);
                (self.rail_base, self.rail_d1, self.rail_d2) = (base, d1, d2);
            }
            self.step_once(t + i as f64 * hs, hs)?;
        }
        self.clear_input_derivatives();
        Ok(())
    }

    fn save_state(&self, out: &mut Vec<u8>) -> Result<()> {
        self.write_state(out);
        Ok(())
    }

    fn update_state(&self, out: &mut Vec<u8>) -> Result<()> {
        self.rewrite_state(out);
        Ok(())
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        self.read_state(bytes)?;
        self.clear_input_derivatives();
        self.memo.resize(self.vehicles.len(), None);
        self.memo_on |= !self.vehicles.is_empty();
        Ok(())
    }

    fn reset(&mut self) -> Result<()> {
        *self = TrainSubsystem::new(self.consist.clone());
        Ok(())
    }
}
