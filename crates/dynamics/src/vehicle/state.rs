//! The state of one vehicle (what `save_state` holds, as plain `f64`s), its running
//! safety maxima and the per-wheelset loads on the rails.

/// Loads of one wheelset on the rails (moving track frame), and its safety indices, in
/// this order (`repr(C)`: the train subsystem saves them as one flat array).
#[derive(Debug, Clone, Copy, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub struct WheelsetLoad {
    /// Force on the rails: vertical (N, up positive, ≈ −axle load), lateral (N).
    pub fy: f64,
    pub fz: f64,
    /// Roll moment on the rails about the track centreline at rail level (N·m).
    pub mx: f64,
    /// Largest derailment coefficient Q/P of its two wheels now (–).
    pub q_over_p: f64,
    /// Largest wheel unloading ratio ΔP/P₀ now, from the physical (non-negative) wheel
    /// loads: 1 when a wheel has no load (–).
    pub unloading: f64,
}

/// A loss of contact: where the tight-contact assumption would need a wheel to pull on
/// the rail (vertical load < 0), the first time it happens for that wheel.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ContactLoss {
    /// Time (s).
    pub t_s: f64,
    /// Wheelset, numbered from 0 at the front of the train.
    pub wheelset: usize,
    /// "left" or "right" (track frame, facing the direction of travel).
    pub side: &'static str,
}

/// Running safety maxima of a vehicle.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct SafetyPeaks {
    /// Derailment coefficient Q/P (–).
    pub derailment_coefficient: f64,
    /// Wheel unloading ΔP/P (–).
    pub wheel_unloading: f64,
    /// Wheelset lateral force (N).
    pub wheelset_lateral_force_n: f64,
    /// Carbody lateral and vertical acceleration at the centre of gravity (m/s²).
    pub carbody_lateral_acc: f64,
    pub carbody_vertical_acc: f64,
    /// Wheel-steps with a loss of contact (count; 0 on good track).
    pub contact_loss_steps: f64,
}

impl SafetyPeaks {
    /// Element-wise maximum (the loss counts add up).
    pub fn max(self, o: SafetyPeaks) -> SafetyPeaks {
        SafetyPeaks {
            derailment_coefficient: self.derailment_coefficient.max(o.derailment_coefficient),
            wheel_unloading: self.wheel_unloading.max(o.wheel_unloading),
            wheelset_lateral_force_n: self
                .wheelset_lateral_force_n
                .max(o.wheelset_lateral_force_n),
            carbody_lateral_acc: self.carbody_lateral_acc.max(o.carbody_lateral_acc),
            carbody_vertical_acc: self.carbody_vertical_acc.max(o.carbody_vertical_acc),
            contact_loss_steps: self.contact_loss_steps + o.contact_loss_steps,
        }
    }
}

/// The dynamic state of one vehicle (everything `save_state` must hold).
#[derive(Debug, PartialEq)]
pub struct VehicleState {
    pub u: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    /// Prescribed wheelset (y, φ) displacement and rate, per wheelset.
    pub up: Vec<f64>,
    pub vp: Vec<f64>,
    /// Rail lateral displacement and rate under each wheelset at the last step.
    pub rail_z: Vec<f64>,
    pub rail_vz: Vec<f64>,
    /// Contact lateral force and yaw moment on each wheelset at the last step.
    pub fz: Vec<f64>,
    pub my: Vec<f64>,
    /// Low-passed rail vertical and roll acceleration under each wheelset (m/s², rad/s²).
    pub ap: Vec<f64>,
    pub peaks: SafetyPeaks,
}

impl VehicleState {
    /// At rest: every coordinate, rate and force zero, no peaks yet (`nf` free and `np`
    /// prescribed coordinates, `nw` wheelsets).
    pub fn at_rest(nf: usize, np: usize, nw: usize) -> VehicleState {
        VehicleState {
            u: vec![0.0; nf],
            v: vec![0.0; nf],
            a: vec![0.0; nf],
            up: vec![0.0; np],
            vp: vec![0.0; np],
            rail_z: vec![0.0; nw],
            rail_vz: vec![0.0; nw],
            fz: vec![0.0; nw],
            my: vec![0.0; nw],
            ap: vec![0.0; np],
            peaks: SafetyPeaks::default(),
        }
    }
}

impl Clone for VehicleState {
    fn clone(&self) -> Self {
        VehicleState {
            u: self.u.clone(),
            v: self.v.clone(),
            a: self.a.clone(),
            up: self.up.clone(),
            vp: self.vp.clone(),
            rail_z: self.rail_z.clone(),
            rail_vz: self.rail_vz.clone(),
            fz: self.fz.clone(),
            my: self.my.clone(),
            ap: self.ap.clone(),
            peaks: self.peaks,
        }
    }
    /// Copy without allocating (the coupling iteration does this every step).
    fn clone_from(&mut self, o: &Self) {
        self.u.clone_from(&o.u);
        self.v.clone_from(&o.v);
        self.a.clone_from(&o.a);
        self.up.clone_from(&o.up);
        self.vp.clone_from(&o.vp);
        self.rail_z.clone_from(&o.rail_z);
        self.rail_vz.clone_from(&o.rail_vz);
        self.fz.clone_from(&o.fz);
        self.my.clone_from(&o.my);
        self.ap.clone_from(&o.ap);
        self.peaks = o.peaks;
    }
}

impl VehicleState {
    /// The coordinate, rate and contact arrays in their saved order (the safety peaks
    /// follow them as [`VehicleState::peak_values`]).
    pub fn parts(&self) -> [&[f64]; 10] {
        [
            &self.u,
            &self.v,
            &self.a,
            &self.up,
            &self.vp,
            &self.rail_z,
            &self.rail_vz,
            &self.fz,
            &self.my,
            &self.ap,
        ]
    }
    /// [`VehicleState::parts`], writable.
    pub fn parts_mut(&mut self) -> [&mut [f64]; 10] {
        [
            &mut self.u,
            &mut self.v,
            &mut self.a,
            &mut self.up,
            &mut self.vp,
            &mut self.rail_z,
            &mut self.rail_vz,
            &mut self.fz,
            &mut self.my,
            &mut self.ap,
        ]
    }
    /// The safety peaks as saved, after the parts.
    pub fn peak_values(&self) -> [f64; 6] {
        let p = &self.peaks;
        [
            p.derailment_coefficient,
            p.wheel_unloading,
            p.wheelset_lateral_force_n,
            p.carbody_lateral_acc,
            p.carbody_vertical_acc,
            p.contact_loss_steps,
        ]
    }
    /// Set the safety peaks from [`VehicleState::peak_values`].
    pub fn set_peak_values(&mut self, p: &[f64]) {
        self.peaks = SafetyPeaks {
            derailment_coefficient: p[0],
            wheel_unloading: p[1],
            wheelset_lateral_force_n: p[2],
            carbody_lateral_acc: p[3],
            carbody_vertical_acc: p[4],
            contact_loss_steps: p[5],
        };
    }
    /// Number of values of the state as saved: the parts, then the six peaks.
    pub fn flat_len(&self) -> usize {
        3 * self.u.len() + 3 * self.up.len() + 4 * self.fz.len() + 6
    }
}
