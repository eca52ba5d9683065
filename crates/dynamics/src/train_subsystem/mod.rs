//! The train subsystem: the vehicles of a consist with tight wheel–rail contact, driven by
//! the rail motion and track geometry under every wheelset (so it needs no route).
//!
//! Variables (`curvebridge_cosim::Subsystem`), j = wheelset 0-based from the front:
//! parameters `speed_kmh`, `start_chainage_m` (chainage of wheelset 0 at the start time),
//! `dynamic_from_m`, `dynamic_to_m` (the dynamic window, below), `approach_shared_to_m`
//! (the shared approach, `approach` module doc: a vehicle equal to one ahead of it starts
//! there from that one's recorded state), `internal_step_s` (the step the vehicles are
//! integrated at; a longer communication step is sub-stepped, `crate::substep`);
//! inputs `wheelset[j].rail_y`, `.rail_z`, `.rail_roll`, `.rail_vy`, `.rail_vz`,
//! `.rail_vroll`, `.curvature`, `.cant` (same names as the bridge's outputs); outputs
//! `wheelset[j].s` (m), `.Fy`, `.Fz` (N), `.Mx` (N·m): loads of the wheelset on the rails
//! in the moving track frame (Fy ≈ −axle load), `.reads_rails` (1 when the train reads the
//! wheelset's rails in the coming step, else 0: a bridge may skip them), and the running
//! peaks over the train
//! `train.derailment_coefficient_peak`, `train.wheel_unloading_peak`,
//! `train.wheelset_lateral_force_peak`, `train.carbody_lateral_acc_peak`,
//! `train.carbody_vertical_acc_peak`.
//!
//! The vehicles start from their static / steady-curving equilibrium on the rails present
//! at the first step. Outputs have no direct feedthrough (they change in `do_step`).
//!
//! Dynamic window: a vehicle is integrated only while its leading wheelset has reached
//! `dynamic_from_m` and its trailing wheelset has not passed `dynamic_to_m`. Before, it
//! rests in the equilibrium of the first step and reports those loads; when its leading
//! wheelset reaches `dynamic_from_m` it is put in steady-curving equilibrium on the rails
//! there, its wheelsets moving with the rails (no start-up kick), and integrated from then
//! on; after its trailing wheelset passes `dynamic_to_m` it is frozen (state, loads and
//! running peaks keep their last values). The defaults (∓1e9 m) integrate every vehicle
//! all the time. `simulate` sets the window to [bridge start − approach, bridge end], so
//! every vehicle, not only the first, runs the same approach onto the bridge and no time
//! is spent on vehicles that can no longer load it.
//!
//! | file | concern |
//! |---|---|
//! | `variables` | the variable table and the `Subsystem` interface |
//! | `window` | building the vehicles, equilibrium, stepping a vehicle through the dynamic window |
//! | `approach` | the shared approach: a leader's recorded states, a follower's start from them |
//! | `state` | FMU state save/restore, by vehicle (only the changed ones) |
//! | `derivatives` | input derivatives (extrapolated rails over a step) and output derivatives |

mod approach;
mod derivatives;
mod state;
mod variables;
mod window;

use crate::bridge_subsystem::{WHEELSET_INPUTS, WHEELSET_OUTPUTS};
use crate::settings::Speed;
use crate::vehicle::{
    Consist, ContactLoss, RailInput, SafetyPeaks, Vehicle, VehicleState, WheelsetLoad,
};
use curvebridge_cosim::{VarTable, VrBlock};
use variables::Role;

const TAG: [u8; 4] = *b"CBTR";
/// Outputs per wheelset (the bridge's inputs).
const N_OUT: usize = WHEELSET_INPUTS.len();
const VERSION: u32 = 5;

/// Where a vehicle is relative to the dynamic window (module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// Before the window: resting in the first step's equilibrium.
    Waiting,
    /// In the window: integrated.
    Dynamic,
    /// Past the window: frozen.
    Done,
}

impl Phase {
    fn code(self) -> f64 {
        match self {
            Phase::Waiting => 0.0,
            Phase::Dynamic => 1.0,
            Phase::Done => 2.0,
        }
    }
    fn from_code(x: f64) -> Option<Phase> {
        [Phase::Waiting, Phase::Dynamic, Phase::Done]
            .into_iter()
            .find(|p| p.code() == x)
    }
}

/// Static axle load of each wheelset of `consist` (N).
fn axle_loads_of(consist: &Consist) -> Vec<f64> {
    let mut out = Vec::new();
    for v in &consist.vehicles {
        let p0 = crate::vehicle::model::static_wheel_load(v);
        out.extend(std::iter::repeat_n(2.0 * p0, v.n_wheelsets()));
    }
    out
}

/// A vehicle's last step (window module doc): its end time, rails, its start state with
/// its stamp (`state`), the stamp of its end state, and loads.
#[derive(Debug, Clone)]
struct Memo {
    t_end: f64,
    rails: Vec<RailInput>,
    before: u64,
    before_state: VehicleState,
    after_stamp: u64,
    loads: Vec<WheelsetLoad>,
}

/// Start value of `internal_step_s`: the step the vehicles are integrated at (s),
/// `simulate`'s default `dt`.
pub const DEFAULT_INTERNAL_STEP_S: f64 = 1e-3;

/// Default bounds of the dynamic window (m): effectively unbounded.
pub const DYNAMIC_WINDOW_DEFAULT_M: (f64, f64) = (-1.0e9, 1.0e9);

/// Train subsystem. See the module doc for its variables.
#[derive(Debug, Clone)]
pub struct TrainSubsystem {
    consist: Consist,
    table: VarTable<Role>,
    /// Wheelset distance behind wheelset 0 (m).
    offsets: Vec<f64>,
    /// First wheelset of each vehicle.
    first_ws: Vec<usize>,
    /// Vehicle of each wheelset.
    ws_vehicle: Vec<usize>,
    speed: Speed,
    start_s: f64,
    dyn_from: f64,
    dyn_to: f64,
    /// End of the shared approach (`approach_shared_to_m`, `approach` module doc).
    shared_to: f64,
    /// Per vehicle, the first vehicle of the consist equal to it when that is an earlier
    /// one; its kind's template when the kind has more than one vehicle; its leader
    /// when it is a follower, and whether it is a leader (`approach::find_leaders`).
    twins: Vec<Option<usize>>,
    kind: Vec<Option<usize>>,
    leader: Vec<Option<usize>>,
    is_leader: Vec<bool>,
    templates: Vec<approach::Template>,
    /// Followers that found no template samples (`approach` module doc).
    shared_fallbacks: usize,
    t0: f64,
    t: f64,
    /// End time of the step in progress.
    t_end: f64,
    vehicles: Vec<Vehicle>,
    /// Per vehicle, the stamp of its state's content (`state` module doc), and that of
    /// its checkpoint.
    stamps: Vec<u64>,
    checkpoint: Vec<VehicleState>,
    checkpoint_stamps: Vec<u64>,
    phase: Vec<Phase>,
    checkpoint_phase: Vec<Phase>,
    equilibrated: bool,
    rails: Vec<RailInput>,
    loads: Vec<WheelsetLoad>,
    /// First loss of contact of each wheel that lost it (at most `MAX_CONTACT_LOSSES`).
    contact_losses: Vec<ContactLoss>,
    /// Derivatives (order 1 and 2) of the rail inputs for the next step only, flat as
    /// `rails` (`derivatives`).
    rail_d1: Vec<f64>,
    rail_d2: Vec<f64>,
    has_input_derivatives: bool,
    /// The rail inputs as set at the communication point, when a step with input
    /// derivatives is sub-stepped (each sub-step's rails are extrapolated from them).
    rail_base: Vec<f64>,
    /// `internal_step_s` (`crate::substep`), and the sub-steps of the last step.
    h_int: f64,
    substeps: usize,
    /// Loads and running peaks at the previous communication point and the step since
    /// (output derivatives by backward difference).
    prev_loads: Vec<[f64; 3]>,
    prev_peaks: [f64; 5],
    prev_h: f64,
    /// Per vehicle, its last step once a state has been restored (`memo_on`).
    memo: Vec<Option<Memo>>,
    memo_on: bool,
    /// Per vehicle, a deferred restore (window module doc): its state is its memo's start
    /// state (stamp `stamps[i]`), while `vehicles[i].state` still holds the memo's end
    /// state. Read the state through [`TrainSubsystem::state_of`].
    lazy: Vec<bool>,
    /// Value references of `rails` (as flat `f64`s) and of the wheelset outputs (s, Fy,
    /// Fz, Mx per wheelset).
    input_block: VrBlock,
    output_block: VrBlock,
    h: f64,
    /// Scratch of `restore_state` (no allocation per restore).
    restore_blocks: Vec<(u64, usize, usize)>,
}

/// How many first losses of contact a run keeps (the count covers all).
pub const MAX_CONTACT_LOSSES: usize = 100;

impl TrainSubsystem {
    /// A train of `consist`, wheelsets numbered from the front.
    pub fn new(consist: Consist) -> Self {
        let d = consist.wheelset_distances_m();
        let offsets: Vec<f64> = d.iter().map(|x| x - d[0]).collect();
        let mut first_ws = Vec::new();
        let mut k = 0;
        for v in &consist.vehicles {
            first_ws.push(k);
            k += v.n_wheelsets();
        }
        let n = offsets.len();
        let axle = axle_loads_of(&consist);
        let table = variables::table(&axle);
        let first = |names: &[&str]| format!("wheelset[0].{}", names[0]);
        let input_block = table.block(&first(&WHEELSET_OUTPUTS), WHEELSET_OUTPUTS.len() * n);
        let twins = approach::twins(&consist);
        let output_block = table.block(&first(&WHEELSET_INPUTS), WHEELSET_INPUTS.len() * n);
        TrainSubsystem {
            consist,
            table,
            offsets,
            ws_vehicle: (0..first_ws.len())
                .flat_map(|i| {
                    let end = first_ws.get(i + 1).copied().unwrap_or(n);
                    std::iter::repeat_n(i, end - first_ws[i])
                })
                .collect(),
            first_ws,
            speed: variables::default_speed(),
            start_s: 0.0,
            dyn_from: DYNAMIC_WINDOW_DEFAULT_M.0,
            dyn_to: DYNAMIC_WINDOW_DEFAULT_M.1,
            shared_to: DYNAMIC_WINDOW_DEFAULT_M.0,
            kind: approach::kinds(&twins),
            twins,
            leader: Vec::new(),
            is_leader: Vec::new(),
            templates: Vec::new(),
            shared_fallbacks: 0,
            t0: 0.0,
            t: 0.0,
            t_end: 0.0,
            vehicles: Vec::new(),
            stamps: Vec::new(),
            checkpoint: Vec::new(),
            checkpoint_stamps: Vec::new(),
            phase: Vec::new(),
            checkpoint_phase: Vec::new(),
            equilibrated: false,
            rails: vec![RailInput::default(); n],
            loads: vec![WheelsetLoad::default(); n],
            contact_losses: Vec::new(),
            rail_d1: vec![0.0; 8 * n],
            rail_d2: vec![0.0; 8 * n],
            has_input_derivatives: false,
            rail_base: Vec::new(),
            h_int: DEFAULT_INTERNAL_STEP_S,
            substeps: 1,
            prev_loads: vec![[0.0; 3]; n],
            prev_peaks: [0.0; 5],
            prev_h: 0.0,
            memo: Vec::new(),
            memo_on: false,
            lazy: Vec::new(),
            input_block,
            output_block,
            h: 1e-3,
            restore_blocks: Vec::new(),
        }
    }

    /// Number of wheelsets.
    pub fn n_wheelsets(&self) -> usize {
        self.offsets.len()
    }

    /// The internal step (s): what the `internal_step_s` parameter sets.
    pub fn internal_step(&self) -> f64 {
        self.h_int
    }

    /// The consist.
    pub fn consist(&self) -> &Consist {
        &self.consist
    }

    /// Distance of every wheelset behind wheelset 0 (m).
    pub fn wheelset_offsets(&self) -> &[f64] {
        &self.offsets
    }

    /// Chainage of wheelset j at time t (m).
    #[inline]
    pub fn chainage(&self, j: usize, t: f64) -> f64 {
        self.start_s + self.speed.m_s() * (t - self.t0) - self.offsets[j]
    }

    /// Set the rail input of wheelset j.
    #[inline]
    pub fn set_rail(&mut self, j: usize, r: RailInput) {
        self.rails[j] = r;
    }

    /// Load of wheelset j on the rails.
    #[inline]
    pub fn load(&self, j: usize) -> &WheelsetLoad {
        &self.loads[j]
    }

    /// Static axle load of each wheelset (N).
    pub fn axle_loads(&self) -> Vec<f64> {
        axle_loads_of(&self.consist)
    }

    /// Vehicle index of wheelset j.
    pub fn vehicle_of(&self, j: usize) -> usize {
        self.ws_vehicle[j]
    }

    /// The first loss of contact of each wheel that lost it, in the order they happened
    /// (at most [`MAX_CONTACT_LOSSES`] are kept; `safety_peaks().contact_loss_steps`
    /// counts them all).
    pub fn contact_losses(&self) -> &[ContactLoss] {
        &self.contact_losses
    }

    /// Running safety peaks of each vehicle, front first.
    pub fn vehicle_safety_peaks(&self) -> Vec<SafetyPeaks> {
        (0..self.vehicles.len())
            .map(|i| self.state_of(i).peaks)
            .collect()
    }

    /// Running safety peaks over the train.
    pub fn safety_peaks(&self) -> SafetyPeaks {
        (0..self.vehicles.len()).fold(SafetyPeaks::default(), |a, i| a.max(self.state_of(i).peaks))
    }

    /// The running peaks as the `train.*_peak` outputs, in their order.
    pub(super) fn peak_values(&self) -> [f64; 5] {
        let p = self.safety_peaks();
        [
            p.derailment_coefficient,
            p.wheel_unloading,
            p.wheelset_lateral_force_n,
            p.carbody_lateral_acc,
            p.carbody_vertical_acc,
        ]
    }

    /// The rail inputs as one flat array in value-reference order (8 per wheelset, the
    /// field order of [`RailInput`]).
    pub(super) fn rail_values(&self) -> &[f64] {
        bytemuck::cast_slice(&self.rails)
    }

    pub(super) fn rail_values_mut(&mut self) -> &mut [f64] {
        bytemuck::cast_slice_mut(&mut self.rails)
    }

    /// Output k of wheelset j: chainage, the loads Fy, Fz, Mx, and whether the train
    /// reads its rails in the coming step (`reads_rails`).
    pub(super) fn output(&self, j: usize, k: usize) -> f64 {
        let l = &self.loads[j];
        match k {
            0 => self.chainage(j, self.t),
            1 => l.fy,
            2 => l.fz,
            3 => l.mx,
            _ => f64::from(u8::from(self.reads_rails(self.vehicle_of(j)))),
        }
    }

    /// Whether vehicle `i` may read its rails in the step after the current time, of any
    /// length up to twice the last one (communication or internal step, the longer) or
    /// 5 m of travel: integrated now, or waiting that close to the dynamic window, or
    /// before the train's first equilibrium. A superset of
    /// [`TrainSubsystem::needs_rails`] for that step, also after the step's phase changes
    /// (what a bridge sees of the train's outputs at the end of a step).
    pub(super) fn reads_rails(&self, i: usize) -> bool {
        let ahead = 5.0 + 2.0 * self.speed.m_s() * self.h.max(self.prev_h);
        !self.equilibrated
            || match self.phase.get(i) {
                Some(Phase::Dynamic) | None => true,
                Some(Phase::Waiting) => {
                    self.chainage(self.first_ws[i], self.t) + ahead >= self.enters_at(i)
                }
                Some(Phase::Done) => false,
            }
    }

    /// Outputs `o, o + 1, …` of the wheelset output block (`N_OUT` per wheelset, in
    /// [`TrainSubsystem::output`]'s order) into `values`: whole wheelsets at a time.
    pub(super) fn outputs_from(&self, o: usize, values: &mut [f64]) {
        let head = ((N_OUT - o % N_OUT) % N_OUT).min(values.len());
        let (first, rest) = values.split_at_mut(head);
        for (i, out) in (o..).zip(first.iter_mut()) {
            *out = self.output(i / N_OUT, i % N_OUT);
        }
        let j0 = (o + head) / N_OUT;
        let o_tail = N_OUT * (j0 + rest.len() / N_OUT);
        let mut whole = rest.chunks_exact_mut(N_OUT);
        // The flag found once per vehicle, at its first wheelset in the run.
        let mut reads = 0.0;
        for (j, out) in (j0..).zip(whole.by_ref()) {
            if j == j0 || self.ws_vehicle[j] != self.ws_vehicle[j - 1] {
                reads = f64::from(u8::from(self.reads_rails(self.ws_vehicle[j])));
            }
            let l = &self.loads[j];
            out.copy_from_slice(&[self.chainage(j, self.t), l.fy, l.fz, l.mx, reads]);
        }
        let tail = whole.into_remainder();
        for (i, out) in (o_tail..).zip(tail.iter_mut()) {
            *out = self.output(i / N_OUT, i % N_OUT);
        }
    }

    /// Whether vehicle `i` is integrated in the current step (inside the dynamic window).
    pub fn is_dynamic(&self, i: usize) -> bool {
        self.phase.get(i) == Some(&Phase::Dynamic)
    }

    /// Number of vehicles.
    pub fn n_vehicles(&self) -> usize {
        self.vehicles.len().max(self.consist.vehicles.len())
    }

    /// Wheelsets of vehicle i.
    pub fn vehicle_wheelsets(&self, i: usize) -> std::ops::Range<usize> {
        let f = self.first_ws[i];
        f..f + self.consist.vehicles[i].n_wheelsets()
    }
}

#[cfg(test)]
mod tests;
