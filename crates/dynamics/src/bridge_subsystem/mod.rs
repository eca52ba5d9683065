//! The track–bridge subsystem (seed §2.1, eq. 4 bridge part): modal superposition of the
//! bridge modes q̈ₖ + 2ζₖωₖq̇ₖ + ωₖ²qₖ = Σⱼ φₖ(sⱼ)·Fⱼ, loaded by the wheel–rail forces
//! through the mode shapes interpolated at every wheelset's chainage, each mode integrated
//! by Newmark average acceleration; the rail under every wheelset = bridge displacement +
//! track irregularity, with velocities as total derivatives along the moving wheelset
//! (∂/∂t + v ∂/∂s); track curvature and cant from the route. Off the bridge the rails are
//! rigid (irregularity only).
//!
//! Variables (`curvebridge_cosim::Subsystem`), j = wheelset 0-based, i = span / pier:
//! parameters `speed_kmh`, `damping_ratio`, `mode_cutoff_hz`, `irregularity_fade_start_m`,
//! `irregularity_fade_m` (Real), `irregularity_class` (0 = none), `irregularity_seed`,
//! `min_modes`, `irregularity_seed_high` (Integer: the 64-bit seed is `irregularity_seed`'s
//! 32 bits below `irregularity_seed_high`'s), `bridge_id` (String); inputs `wheelset[j].s`, `.Fy`, `.Fz`,
//! `.Mx`, `.reads_rails` (0: the wheelset's rail outputs are not computed and keep their
//! last values; start value 1); outputs `wheelset[j].rail_y`, `.rail_z`, `.rail_roll`,
//! `.rail_vy`, `.rail_vz`, `.rail_vroll`, `.curvature`, `.cant`, and per span `span[i].midspan_lateral_disp`,
//! `span[i].midspan_lateral_acc`, `span[i].midspan_vertical_disp`,
//! `span[i].midspan_vertical_acc`, per pier `pier[i].top_lateral_disp`,
//! `pier[i].top_lateral_acc`, each also with `_peak` (running max |·|; accelerations
//! through a causal 4th-order Butterworth at 20 Hz).
//!
//! | file | concern |
//! |---|---|
//! | `variables` | the variable table ([`vr`] names the fixed references) and the `Subsystem` interface |
//! | `modal` | the modes of a run and their Newmark integration, the monitored responses |
//! | `rails` | the rail outputs under every wheelset: irregularity, geometry, bridge motion |
//! | `state` | the modal state of a coupling iteration, FMU state save/restore |
//! | `derivatives` | input derivatives (extrapolated inputs over a step) and output derivatives |

pub(crate) mod derivatives;
mod modal;
mod rails;
mod state;
mod variables;

pub use variables::{seed_parts, vr};

use crate::filter::{Butterworth4, FilterState};
use crate::modes::BridgeModes;
use crate::settings::Speed;
use curvebridge_bridge::{BridgeSpec, ModalSettings, MonitorKind};
use curvebridge_cosim::{VarTable, VrBlock};
use curvebridge_track::{Irregularity, IrregularityParams, Route};
use rails::Table;
use variables::RealRole;

/// Half the rail-centre spacing used to turn a cross-level into a roll angle (m).
pub const RAIL_SEMI_SPACING_M: f64 = 0.75;
/// Wavelength band of generated irregularity (m): 1–50 m (docs/references.md §2.3).
pub const IRREGULARITY_BAND_M: (f64, f64) = (1.0, 50.0);
const TAG: [u8; 4] = *b"CBBR";
const VERSION: u32 = 5;
/// Names of the per-wheelset inputs and outputs. `reads_rails` (the train's output of
/// the same name): 1 when the train reads the wheelset's rail outputs in the coming step,
/// 0 when it does not (its vehicle waits before the dynamic window or is done with it),
/// and the bridge then need not compute them (they keep their last values).
pub const WHEELSET_INPUTS: [&str; 5] = ["s", "Fy", "Fz", "Mx", "reads_rails"];
/// Inputs per wheelset: the stride of the input array.
pub(crate) const N_IN: usize = WHEELSET_INPUTS.len();
pub const WHEELSET_OUTPUTS: [&str; 8] = [
    "rail_y",
    "rail_z",
    "rail_roll",
    "rail_vy",
    "rail_vz",
    "rail_vroll",
    "curvature",
    "cant",
];
pub(crate) const OUTPUT_UNITS: [&str; 8] = ["m", "m", "rad", "m/s", "m/s", "rad/s", "1/m", "rad"];
pub(crate) const INPUT_UNITS: [&str; 5] = ["m", "N", "N", "N.m", "1"];
pub(crate) const SPAN_OUT: [(&str, &str); 4] = [
    ("midspan_lateral_disp", "m"),
    ("midspan_lateral_acc", "m/s2"),
    ("midspan_vertical_disp", "m"),
    ("midspan_vertical_acc", "m/s2"),
];
pub(crate) const PIER_OUT: [(&str, &str); 2] =
    [("top_lateral_disp", "m"), ("top_lateral_acc", "m/s2")];

/// (name, unit) pairs of parallel name and unit lists.
pub(crate) fn fields(
    names: &[&'static str],
    units: &[&'static str],
) -> Vec<(&'static str, &'static str)> {
    names.iter().copied().zip(units.iter().copied()).collect()
}

/// Where the track geometry comes from.
#[derive(Debug, Clone)]
pub enum TrackGeometry {
    /// A route of the track crate.
    Route(Route),
    /// Constant curvature (1/m) and cant (rad) everywhere (straight: both 0).
    Uniform { curvature: f64, cant: f64 },
}

/// The model built at initialisation.
#[derive(Debug, Clone)]
struct Built {
    modes: BridgeModes,
    omega: Vec<f64>,
    zeta: Vec<f64>,
    /// (kind slot, monitor index) for each monitor that maps to an output slot.
    mon_map: Vec<(usize, usize)>,
    geometry: Table,
    irregularity: Option<std::sync::Arc<Irregularity>>,
    range: (f64, f64),
    h: f64,
    /// Newmark per-mode: 1 / (1 + h ζ ω + h² ω² / 4).
    inv_s: Vec<f64>,
    filter: Butterworth4,
}

/// Track–bridge subsystem. See the module doc for its variables.
#[derive(Debug, Clone)]
pub struct BridgeSubsystem {
    geometry: TrackGeometry,
    specs: Vec<BridgeSpec>,
    fixed_modes: Option<BridgeModes>,
    n_ws: usize,
    max_spans: usize,
    table: VarTable<RealRole>,
    /// Value references of `inputs` and `outputs`, in their order.
    input_block: VrBlock,
    output_block: VrBlock,
    // parameters
    speed: Speed,
    /// `damping_ratio`, `mode_cutoff_hz` and `min_modes`.
    modal: ModalSettings,
    fade_start_m: f64,
    fade_m: f64,
    irr_class: i32,
    /// The whole 64-bit seed of the irregularity phases.
    irr_seed: u64,
    irr_template: Option<IrregularityParams>,
    irr_cache: Option<std::sync::Arc<crate::IrregularityCache>>,
    bridge_id: String,
    stop_time_hint: Option<f64>,
    // state
    built: Option<Built>,
    t: f64,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    inputs: Vec<f64>,
    outputs: Vec<f64>,
    /// Input derivatives (order 1 and 2) for the next step only (`derivatives`).
    input_d1: Vec<f64>,
    input_d2: Vec<f64>,
    has_input_derivatives: bool,
    /// Outputs and monitors at the previous communication point and the step since (for
    /// output derivatives by backward difference).
    prev_outputs: Vec<f64>,
    prev_mon: Vec<f64>,
    prev_h: f64,
    /// Monitor values: 4 per span then 2 per pier.
    mon: Vec<f64>,
    mon_peak: Vec<f64>,
    mon_filter: Vec<FilterState>,
    // scratch
    /// Per wheelset: chainage of the cached track values, and irregularity (6) + geometry (2).
    track_cache: Vec<(f64, [f64; 8])>,
    shapes: Vec<[f64; 3]>,
    slopes: Vec<[f64; 3]>,
    /// Chainage at which `shapes`/`slopes` of each wheelset were evaluated (NaN: never).
    shapes_at: Vec<f64>,
    modal_force: Vec<f64>,
}

impl BridgeSubsystem {
    /// A subsystem over `route` choosing its bridge among `specs` by the `bridge_id`
    /// parameter (default: the first), for `n_wheelsets` wheelsets.
    pub fn new(route: Route, specs: Vec<BridgeSpec>, n_wheelsets: usize) -> Self {
        let max_spans = specs.iter().map(|s| s.n_spans).max().unwrap_or(1).max(1);
        let id = specs.first().map(|s| s.id.clone()).unwrap_or_default();
        Self::build(
            TrackGeometry::Route(route),
            specs,
            None,
            n_wheelsets,
            max_spans,
            id,
        )
    }

    /// A subsystem with given modes (e.g. closed-form) on a given geometry.
    pub fn with_modes(geometry: TrackGeometry, modes: BridgeModes, n_wheelsets: usize) -> Self {
        let max_spans = modes
            .monitors()
            .iter()
            .map(|m| match m.kind {
                MonitorKind::PierTopLateral => m.index + 2,
                _ => m.index + 1,
            })
            .max()
            .unwrap_or(1);
        Self::build(
            geometry,
            Vec::new(),
            Some(modes),
            n_wheelsets,
            max_spans,
            String::new(),
        )
    }

    /// The subsystem with its variable table, every parameter at its start value and no
    /// model built.
    fn build(
        geometry: TrackGeometry,
        specs: Vec<BridgeSpec>,
        fixed_modes: Option<BridgeModes>,
        n_ws: usize,
        max_spans: usize,
        bridge_id: String,
    ) -> Self {
        let table = variables::table(n_ws, max_spans, &bridge_id);
        let n_mon = variables::monitor_count(max_spans);
        let first = |names: &[&str]| format!("wheelset[0].{}", names[0]);
        let input_block = table.block(&first(&WHEELSET_INPUTS), WHEELSET_INPUTS.len() * n_ws);
        let output_block = table.block(&first(&WHEELSET_OUTPUTS), WHEELSET_OUTPUTS.len() * n_ws);
        BridgeSubsystem {
            geometry,
            specs,
            fixed_modes,
            n_ws,
            max_spans,
            table,
            input_block,
            output_block,
            speed: variables::default_speed(),
            modal: ModalSettings::default(),
            fade_start_m: 0.0,
            fade_m: variables::DEFAULT_FADE_M,
            irr_class: 0,
            irr_seed: 1,
            irr_template: None,
            irr_cache: None,
            bridge_id,
            stop_time_hint: None,
            built: None,
            t: 0.0,
            q: Vec::new(),
            qd: Vec::new(),
            qdd: Vec::new(),
            inputs: (0..n_ws)
                .flat_map(|_| [variables::OFF_TRACK_S, 0.0, 0.0, 0.0, 1.0])
                .collect(),
            outputs: vec![0.0; WHEELSET_OUTPUTS.len() * n_ws],
            input_d1: vec![0.0; WHEELSET_INPUTS.len() * n_ws],
            input_d2: vec![0.0; WHEELSET_INPUTS.len() * n_ws],
            has_input_derivatives: false,
            prev_outputs: vec![0.0; WHEELSET_OUTPUTS.len() * n_ws],
            prev_mon: vec![0.0; 2 * n_mon],
            prev_h: 0.0,
            mon: vec![0.0; n_mon],
            mon_peak: vec![0.0; n_mon],
            mon_filter: vec![[0.0; 4]; n_mon],
            track_cache: vec![(f64::NAN, [0.0; 8]); n_ws],
            shapes: Vec::new(),
            slopes: Vec::new(),
            shapes_at: Vec::new(),
            modal_force: Vec::new(),
        }
    }

    /// Use these irregularity settings (band, length) when `irregularity_class` > 0; the
    /// class and seed parameters override the template's.
    pub fn set_irregularity_template(&mut self, p: Option<IrregularityParams>) {
        self.irr_template = p;
    }

    /// The irregularity of an in-process run: the template with its class and whole 64-bit
    /// seed, which become the class and seed parameters too (what an FMU would be given).
    pub fn set_irregularity(&mut self, p: IrregularityParams) {
        self.irr_class = i32::from(p.class);
        self.irr_seed = p.seed;
        self.irr_template = Some(p);
    }

    /// Take the irregularity sample from `cache` (shared with other runs of equal
    /// parameters) instead of generating a private one.
    pub fn set_irregularity_cache(
        &mut self,
        cache: Option<std::sync::Arc<crate::IrregularityCache>>,
    ) {
        self.irr_cache = cache;
    }

    /// Number of wheelsets.
    pub fn n_wheelsets(&self) -> usize {
        self.n_ws
    }

    /// The modes in use (after initialisation).
    pub fn modes(&self) -> Option<&BridgeModes> {
        self.built.as_ref().map(|b| &b.modes)
    }

    /// Chainage range of the bridge (after initialisation).
    pub fn bridge_range(&self) -> Option<(f64, f64)> {
        self.built.as_ref().map(|b| b.range)
    }

    /// Set the inputs of wheelset `j`: chainage (m) and loads on the rails (N, N, N·m).
    #[inline]
    pub fn set_wheelset(&mut self, j: usize, s: f64, fy: f64, fz: f64, mx: f64) {
        self.inputs[N_IN * j..N_IN * j + 4].copy_from_slice(&[s, fy, fz, mx]);
    }

    /// The chainage and loads of wheelset `j` (the first 4 of [`WHEELSET_INPUTS`]).
    #[inline]
    pub fn wheelset_inputs(&self, j: usize) -> &[f64] {
        &self.inputs[N_IN * j..N_IN * j + 4]
    }

    /// In-process use: whether the rail outputs of `wheelsets` are computed (by default
    /// every wheelset's are): sets their `reads_rails` inputs, what a train FMU's outputs
    /// set through a master. The outputs of the others keep their last values until they
    /// are needed again.
    pub fn set_rails_needed(&mut self, wheelsets: std::ops::Range<usize>, needed: bool) {
        let flag = f64::from(u8::from(needed));
        for j in wheelsets {
            self.inputs[N_IN * j + 4] = flag;
        }
    }

    /// The 8 outputs of wheelset `j` (see [`WHEELSET_OUTPUTS`]).
    #[inline]
    pub fn wheelset_outputs(&self, j: usize) -> &[f64] {
        &self.outputs[8 * j..8 * j + 8]
    }

    /// Current monitor values: 4 per span (lateral disp, lateral acc, vertical disp,
    /// vertical acc, unfiltered) then 2 per pier (lateral disp, lateral acc).
    pub fn monitor_values(&self) -> &[f64] {
        &self.mon
    }

    /// Names of the monitor slots of [`BridgeSubsystem::monitor_values`].
    pub fn monitor_names(&self) -> Vec<String> {
        let mut out = Vec::new();
        for i in 0..self.max_spans {
            for (n, _) in SPAN_OUT {
                out.push(format!("span[{i}].{n}"));
            }
        }
        for i in 0..self.max_spans.saturating_sub(1) {
            for (n, _) in PIER_OUT {
                out.push(format!("pier[{i}].{n}"));
            }
        }
        out
    }

    /// Whether chainage `s` lies on the bridge.
    #[inline]
    pub fn on_bridge(&self, s: f64) -> bool {
        self.built
            .as_ref()
            .is_some_and(|b| s > b.range.0 && s < b.range.1)
    }
}
