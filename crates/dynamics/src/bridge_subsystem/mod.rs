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
//! `min_modes` (Integer), `bridge_id` (String); inputs `wheelset[j].s`, `.Fy`, `.Fz`,
//! `.Mx`; outputs `wheelset[j].rail_y`, `.rail_z`, `.rail_roll`, `.rail_vy`, `.rail_vz`,
//! `.rail_vroll`, `.curvature`, `.cant`, and per span `span[i].midspan_lateral_disp`,
//! `span[i].midspan_lateral_acc`, `span[i].midspan_vertical_disp`,
//! `span[i].midspan_vertical_acc`, per pier `pier[i].top_lateral_disp`,
//! `pier[i].top_lateral_acc`, each also with `_peak` (running max |·|; accelerations
//! through a causal 4th-order Butterworth at 20 Hz).

use crate::filter::{Butterworth4, FilterState};
use crate::modes::BridgeModes;
use curvebridge_bridge::{BridgeSpec, ModalSettings, MonitorKind};
use curvebridge_cosim::state::{StateReader, StateWriter};
use curvebridge_cosim::{
    Causality, Result, Start, Subsystem, SubsystemError, VarBlockExt, VarType, Variability,
    Variable, VrBlock, all_finite, check_len,
};
use curvebridge_track::{Irregularity, IrregularityParams, Route};

/// Half the rail-centre spacing used to turn a cross-level into a roll angle (m).
pub const RAIL_SEMI_SPACING_M: f64 = 0.75;
/// Wavelength band of generated irregularity (m): 1–50 m (physics.md §2.3).
pub const IRREGULARITY_BAND_M: (f64, f64) = (1.0, 50.0);
const TAG: [u8; 4] = *b"CBBR";
const VERSION: u32 = 2;
/// Names of the per-wheelset inputs and outputs.
pub const WHEELSET_INPUTS: [&str; 4] = ["s", "Fy", "Fz", "Mx"];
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
const OUTPUT_UNITS: [&str; 8] = ["m", "m", "rad", "m/s", "m/s", "rad/s", "1/m", "rad"];
const INPUT_UNITS: [&str; 4] = ["m", "N", "N", "N.m"];
const SPAN_OUT: [(&str, &str); 4] = [
    ("midspan_lateral_disp", "m"),
    ("midspan_lateral_acc", "m/s2"),
    ("midspan_vertical_disp", "m"),
    ("midspan_vertical_acc", "m/s2"),
];
/// A monitored output: name and unit.
type Named = (&'static str, &'static str);

const PIER_OUT: [(&str, &str); 2] = [("top_lateral_disp", "m"), ("top_lateral_acc", "m/s2")];

/// Where the track geometry comes from.
#[derive(Debug, Clone)]
pub enum TrackGeometry {
    /// A route of the track crate.
    Route(Route),
    /// Constant curvature (1/m) and cant (rad) everywhere (straight: both 0).
    Uniform { curvature: f64, cant: f64 },
}

/// Uniformly sampled table with linear interpolation (clamped).
#[derive(Debug, Clone, Default)]
struct Table {
    s0: f64,
    ds: f64,
    /// `width` values per sample.
    width: usize,
    v: Vec<f64>,
}

impl Table {
    #[inline]
    fn at(&self, s: f64, out: &mut [f64]) {
        let n = self.v.len() / self.width;
        let x = ((s - self.s0) / self.ds).clamp(0.0, (n - 1) as f64);
        let i = (x as usize).min(n.saturating_sub(2));
        let t = x - i as f64;
        let (a, b) = (
            &self.v[i * self.width..],
            &self.v[(i + 1).min(n - 1) * self.width..],
        );
        for (k, o) in out.iter_mut().enumerate() {
            *o = a[k] + t * (b[k] - a[k]);
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum RealRole {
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
    vars: Vec<Variable>,
    roles: Vec<RealRole>,
    /// Value references of `inputs` and `outputs`, in their order.
    input_block: VrBlock,
    output_block: VrBlock,
    // parameters
    speed_kmh: f64,
    damping_ratio: f64,
    cutoff_hz: f64,
    min_modes: i32,
    fade_start_m: f64,
    fade_m: f64,
    irr_class: i32,
    irr_seed: i32,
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

fn real(name: String, vr: u32, c: Causality, unit: &str, desc: &str) -> Variable {
    Variable::real(name, vr, c)
        .with_unit(unit)
        .with_description(desc)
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

    fn build(
        geometry: TrackGeometry,
        specs: Vec<BridgeSpec>,
        fixed_modes: Option<BridgeModes>,
        n_ws: usize,
        max_spans: usize,
        bridge_id: String,
    ) -> Self {
        let mut vars = Vec::new();
        let mut roles = Vec::new();
        let mut push = |v: Variable, r: RealRole, vars: &mut Vec<Variable>| {
            vars.push(v);
            roles.push(r);
        };
        let par = |name: &str, vr: u32, unit: &str, start: f64, desc: &str| {
            let mut v = real(name.into(), vr, Causality::Parameter, unit, desc)
                .with_start(Start::Real(start));
            v.variability = Variability::Fixed;
            v
        };
        let d = ModalSettings::default();
        push(
            par(
                "speed_kmh",
                0,
                "km/h",
                60.0,
                "train speed (convective rail velocity v ∂/∂s)",
            ),
            RealRole::Speed,
            &mut vars,
        );
        push(
            par(
                "damping_ratio",
                1,
                "1",
                d.damping_ratio,
                "modal damping ratio of every mode",
            ),
            RealRole::Damping,
            &mut vars,
        );
        push(
            par(
                "mode_cutoff_hz",
                2,
                "Hz",
                d.cutoff_hz,
                "keep modes below this frequency",
            ),
            RealRole::Cutoff,
            &mut vars,
        );
        push(
            par(
                "irregularity_fade_start_m",
                3,
                "m",
                0.0,
                "chainage where the irregularity starts fading in",
            ),
            RealRole::FadeStart,
            &mut vars,
        );
        push(
            par(
                "irregularity_fade_m",
                4,
                "m",
                20.0,
                "fade-in length of the irregularity",
            ),
            RealRole::FadeLen,
            &mut vars,
        );
        let mut vr = 5u32;
        for j in 0..n_ws {
            for (k, (name, unit)) in WHEELSET_INPUTS.iter().zip(INPUT_UNITS).enumerate() {
                let mut v = real(
                    format!("wheelset[{j}].{name}"),
                    vr,
                    Causality::Input,
                    unit,
                    if k == 0 {
                        "chainage of the wheelset"
                    } else {
                        "force/moment of the wheelset on the rails, moving track frame"
                    },
                );
                v.start = Some(Start::Real(if k == 0 { -1.0e9 } else { 0.0 }));
                push(v, RealRole::Input(j, k), &mut vars);
                vr += 1;
            }
        }
        for j in 0..n_ws {
            for (k, (name, unit)) in WHEELSET_OUTPUTS.iter().zip(OUTPUT_UNITS).enumerate() {
                let v = real(
                    format!("wheelset[{j}].{name}"),
                    vr,
                    Causality::Output,
                    unit,
                    "rail under the wheelset (bridge + irregularity) / track geometry",
                );
                push(v, RealRole::Output(j, k), &mut vars);
                vr += 1;
            }
        }
        // Monitored responses: every span's, then every pier's, each with its running peak.
        let mut slot = 0;
        let families: [(&str, &[Named], usize); 2] = [
            ("span", &SPAN_OUT, max_spans),
            ("pier", &PIER_OUT, max_spans.saturating_sub(1)),
        ];
        for (family, outputs, count) in families {
            for i in 0..count {
                for &(name, unit) in outputs {
                    for peak in [false, true] {
                        let suffix = if peak { "_peak" } else { "" };
                        push(
                            real(
                                format!("{family}[{i}].{name}{suffix}"),
                                vr,
                                Causality::Output,
                                unit,
                                "monitored response",
                            ),
                            RealRole::Monitor(slot, peak),
                            &mut vars,
                        );
                        vr += 1;
                    }
                    slot += 1;
                }
            }
        }
        let int = |name: &str, vr: u32, start: i32, desc: &str| Variable {
            var_type: VarType::Integer,
            start: Some(Start::Integer(start)),
            unit: None,
            ..real(name.into(), vr, Causality::Parameter, "", desc)
        };
        vars.push(int(
            "irregularity_class",
            0,
            0,
            "FRA class 1–6, 0 = no irregularity",
        ));
        vars.push(int(
            "irregularity_seed",
            1,
            1,
            "seed of the irregularity phases",
        ));
        vars.push(int(
            "min_modes",
            2,
            d.min_modes as i32,
            "keep at least this many modes",
        ));
        vars.push(Variable {
            var_type: VarType::String,
            start: Some(Start::String(bridge_id.clone())),
            unit: None,
            ..real(
                "bridge_id".into(),
                0,
                Causality::Parameter,
                "",
                "which bridge of the inventory",
            )
        });
        let n_mon = slot;
        let first = |names: &[&str]| format!("wheelset[0].{}", names[0]);
        let (fi, fo) = (first(&WHEELSET_INPUTS), first(&WHEELSET_OUTPUTS));
        let input_block = vars.block_of(|v| v.name == fi, WHEELSET_INPUTS.len() * n_ws);
        let output_block = vars.block_of(|v| v.name == fo, WHEELSET_OUTPUTS.len() * n_ws);
        BridgeSubsystem {
            geometry,
            specs,
            fixed_modes,
            n_ws,
            max_spans,
            vars,
            roles,
            input_block,
            output_block,
            speed_kmh: 60.0,
            damping_ratio: d.damping_ratio,
            cutoff_hz: d.cutoff_hz,
            min_modes: d.min_modes as i32,
            fade_start_m: 0.0,
            fade_m: 20.0,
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
            inputs: (0..n_ws).flat_map(|_| [-1.0e9, 0.0, 0.0, 0.0]).collect(),
            outputs: vec![0.0; 8 * n_ws],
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
        self.inputs[4 * j..4 * j + 4].copy_from_slice(&[s, fy, fz, mx]);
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

    /// The whole dynamic state as numbers: the modal state of
    /// [`BridgeSubsystem::save_modal_state`], then the inputs and outputs (what
    /// `save_state` stores).
    pub fn snapshot(&self, into: &mut Vec<f64>) {
        self.save_modal_state(into);
        into.extend_from_slice(&self.inputs);
        into.extend_from_slice(&self.outputs);
    }

    /// Copy of the modal state alone (time, modal coordinates, monitors and their filters;
    /// not the inputs and outputs): what an in-process coupling iteration rolls back
    /// before it repeats a step with new inputs, `do_step` recomputing every output.
    pub fn save_modal_state(&self, into: &mut Vec<f64>) {
        into.clear();
        into.push(self.t);
        for v in [&self.q, &self.qd, &self.qdd, &self.mon, &self.mon_peak] {
            into.extend_from_slice(v);
        }
        for f in &self.mon_filter {
            into.extend_from_slice(f);
        }
    }

    /// Restore a [`BridgeSubsystem::save_modal_state`]; the number of values read.
    pub fn restore_modal_state(&mut self, from: &[f64]) -> usize {
        self.t = from[0];
        let mut pos = 1;
        for v in [
            &mut self.q,
            &mut self.qd,
            &mut self.qdd,
            &mut self.mon,
            &mut self.mon_peak,
        ] {
            let n = v.len();
            v.copy_from_slice(&from[pos..pos + n]);
            pos += n;
        }
        for f in self.mon_filter.iter_mut() {
            f.copy_from_slice(&from[pos..pos + 4]);
            pos += 4;
        }
        pos
    }

    /// Restore a [`BridgeSubsystem::snapshot`].
    pub fn restore_snapshot(&mut self, from: &[f64]) {
        let mut pos = self.restore_modal_state(from);
        for v in [&mut self.inputs, &mut self.outputs] {
            let n = v.len();
            v.copy_from_slice(&from[pos..pos + n]);
            pos += n;
        }
    }

    fn modes_for_run(&self) -> Result<BridgeModes> {
        if let Some(m) = &self.fixed_modes {
            return Ok(m.clone());
        }
        let spec = self
            .specs
            .iter()
            .find(|s| s.id == self.bridge_id)
            .ok_or_else(|| SubsystemError::InvalidValue {
                name: "bridge_id".into(),
                reason: format!(
                    "no bridge '{}' among the {} given",
                    self.bridge_id,
                    self.specs.len()
                ),
            })?;
        let TrackGeometry::Route(route) = &self.geometry else {
            return Err(SubsystemError::Initialization(
                "FE bridge modes need a route".into(),
            ));
        };
        let settings = ModalSettings {
            cutoff_hz: self.cutoff_hz,
            min_modes: self.min_modes.max(1) as usize,
            damping_ratio: self.damping_ratio,
        };
        curvebridge_bridge::modal_basis(spec, route, &settings)
            .map(BridgeModes::Fe)
            .map_err(|e| SubsystemError::Initialization(format!("bridge '{}': {e}", spec.id)))
    }

    fn build_model(&mut self, stop_time: Option<f64>) -> Result<()> {
        let modes = self.modes_for_run()?;
        let n = modes.modes().len();
        let omega: Vec<f64> = modes
            .modes()
            .iter()
            .map(|m| 2.0 * std::f64::consts::PI * m.frequency_hz)
            .collect();
        let zeta: Vec<f64> = if self.fixed_modes.is_some() {
            modes.modes().iter().map(|m| m.damping_ratio).collect()
        } else {
            vec![self.damping_ratio; n]
        };
        let mut mon_map = Vec::new();
        for (mi, m) in modes.monitors().iter().enumerate() {
            let slot = match m.kind {
                MonitorKind::MidspanLateral if m.index < self.max_spans => Some(4 * m.index),
                MonitorKind::MidspanVertical if m.index < self.max_spans => Some(4 * m.index + 2),
                MonitorKind::PierTopLateral if m.index + 1 < self.max_spans => {
                    Some(4 * self.max_spans + 2 * m.index)
                }
                _ => None,
            };
            if let Some(s) = slot {
                mon_map.push((s, mi));
            }
        }
        // Chainage range the wheelsets will cover.
        let speed = self.speed_kmh / 3.6;
        let s_in: Vec<f64> = (0..self.n_ws)
            .map(|j| self.inputs[4 * j])
            .filter(|s| *s > -1.0e8)
            .collect();
        let (lo, hi) = match (&self.geometry, stop_time) {
            (_, Some(stop)) if !s_in.is_empty() => {
                let lo = s_in.iter().cloned().fold(f64::INFINITY, f64::min);
                let hi = s_in.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
                (lo - 10.0, hi + speed * (stop - self.t).max(0.0) + 10.0)
            }
            (TrackGeometry::Route(r), _) => (0.0, r.length()),
            _ => (-1000.0, 5000.0),
        };
        let ds_geo = 0.25;
        let ng = (((hi - lo) / ds_geo).ceil() as usize + 2).min(4_000_000);
        let mut gv = Vec::with_capacity(2 * ng);
        for i in 0..ng {
            let s = lo + i as f64 * ds_geo;
            let (c, g) = match &self.geometry {
                TrackGeometry::Route(r) => {
                    let p = r.point(s);
                    (p.curvature, p.cant)
                }
                TrackGeometry::Uniform { curvature, cant } => (*curvature, *cant),
            };
            gv.extend_from_slice(&[c, g]);
        }
        let geometry = Table {
            s0: lo,
            ds: ds_geo,
            width: 2,
            v: gv,
        };
        let irregularity = if self.irr_class > 0 {
            // Without a template: the default band over the whole route (what `simulate`
            // and the study generate), so an FMU run meets the same sample.
            let mut p = self.irr_template.clone().unwrap_or(IrregularityParams {
                band_min_m: IRREGULARITY_BAND_M.0,
                band_max_m: IRREGULARITY_BAND_M.1,
                length_m: match &self.geometry {
                    TrackGeometry::Route(r) => r.length(),
                    TrackGeometry::Uniform { .. } => IrregularityParams::default().length_m,
                },
                ..IrregularityParams::default()
            });
            p.class = self.irr_class as u8;
            p.seed = self.irr_seed as u64;
            p.length_m = p.length_m.max(hi - lo.min(0.0)).max(1.0);
            let sample = match &self.irr_cache {
                Some(cache) => cache.get(&p),
                None => Irregularity::generate(&p).map(std::sync::Arc::new),
            };
            Some(sample.map_err(|e| SubsystemError::InvalidValue {
                name: "irregularity_class".into(),
                reason: e.to_string(),
            })?)
        } else {
            None
        };
        let range = modes.range();
        self.q = vec![0.0; n];
        self.qd = vec![0.0; n];
        self.qdd = vec![0.0; n];
        self.shapes = vec![[0.0; 3]; n * self.n_ws];
        self.slopes = vec![[0.0; 3]; n * self.n_ws];
        self.shapes_at = vec![f64::NAN; self.n_ws];
        self.modal_force = vec![0.0; n];
        self.built = Some(Built {
            modes,
            omega,
            zeta,
            mon_map,
            geometry,
            irregularity,
            range,
            h: 0.0,
            inv_s: vec![0.0; n],
            filter: Butterworth4::new(20.0, 1000.0),
        });
        Ok(())
    }

    /// Rail outputs of every wheelset from the current modal state and inputs.
    fn compute_outputs(&mut self) {
        let Some(b) = self.built.as_ref() else { return };
        let n = self.q.len();
        let v = self.speed_kmh / 3.6;
        let mut geo = [0.0; 2];
        self.track_cache
            .iter_mut()
            .for_each(|c| c.0 = if b.h == 0.0 { f64::NAN } else { c.0 });
        for j in 0..self.n_ws {
            let s = self.inputs[4 * j];
            let out = &mut self.outputs[8 * j..8 * j + 8];
            let cache = &mut self.track_cache[j];
            if cache.0 != s {
                b.geometry.at(s, &mut geo);
                let mut irr = [0.0; 6];
                if let Some(irreg) = &b.irregularity {
                    let x = (s - self.fade_start_m) / self.fade_m.max(1e-9);
                    let w = smooth_ramp(x);
                    if w > 0.0 {
                        let dw = if self.fade_m > 0.0 {
                            smooth_ramp_slope(x) / self.fade_m
                        } else {
                            0.0
                        };
                        let (a, d) = irreg.at_and_slope(s);
                        let val = [
                            0.5 * (a.left_vertical + a.right_vertical),
                            0.5 * (a.left_lateral + a.right_lateral),
                            (a.left_vertical - a.right_vertical) / (2.0 * RAIL_SEMI_SPACING_M),
                        ];
                        let slope = [
                            0.5 * (d.left_vertical + d.right_vertical),
                            0.5 * (d.left_lateral + d.right_lateral),
                            (d.left_vertical - d.right_vertical) / (2.0 * RAIL_SEMI_SPACING_M),
                        ];
                        for k in 0..3 {
                            irr[k] = w * val[k];
                            irr[3 + k] = w * slope[k] + dw * val[k];
                        }
                    }
                }
                cache.0 = s;
                cache.1[..6].copy_from_slice(&irr);
                cache.1[6..].copy_from_slice(&geo);
            }
            let irr = &cache.1[..6];
            let geo = &cache.1[6..];
            out[0] = irr[0];
            out[1] = irr[1];
            out[2] = irr[2];
            out[3] = v * irr[3];
            out[4] = v * irr[4];
            out[5] = v * irr[5];
            out[6] = geo[0];
            out[7] = geo[1];
            if s > b.range.0 && s < b.range.1 && n > 0 {
                let row = &mut self.shapes[n * j..n * (j + 1)];
                let drow = &mut self.slopes[n * j..n * (j + 1)];
                if self.shapes_at[j] != s {
                    b.modes.track_shapes_and_slopes(s, row, drow);
                    self.shapes_at[j] = s;
                }
                let (mut u, mut du) = ([0.0f64; 3], [0.0f64; 3]);
                for (((p, d), &q), &qd) in row.iter().zip(drow.iter()).zip(&self.q).zip(&self.qd) {
                    for c in 0..3 {
                        u[c] += p[c] * q;
                        du[c] += p[c] * qd + v * d[c] * q;
                    }
                }
                for c in 0..3 {
                    out[c] += u[c];
                    out[3 + c] += du[c];
                }
            }
        }
    }

    fn update_monitors(&mut self, h: f64) {
        let Some(b) = self.built.as_ref() else { return };
        let mons = b.modes.monitors();
        for &(slot, mi) in &b.mon_map {
            let sh = &mons[mi].shape;
            let (mut d, mut a) = (0.0, 0.0);
            for k in 0..self.q.len().min(sh.len()) {
                d += sh[k] * self.q[k];
                a += sh[k] * self.qdd[k];
            }
            self.mon[slot] = d;
            self.mon[slot + 1] = a;
            self.mon_peak[slot] = self.mon_peak[slot].max(d.abs());
            if h > 0.0 {
                let fa = b.filter.step(&mut self.mon_filter[slot + 1], a);
                self.mon_peak[slot + 1] = self.mon_peak[slot + 1].max(fa.abs());
            }
        }
    }

    /// Advance the modal equations by `h` with the current inputs (end-of-step loads).
    fn advance(&mut self, h: f64) {
        let Some(b) = self.built.as_mut() else { return };
        let n = self.q.len();
        if b.h != h {
            b.h = h;
            for k in 0..n {
                let (w, z) = (b.omega[k], b.zeta[k]);
                b.inv_s[k] = 1.0 / (1.0 + h * z * w + 0.25 * h * h * w * w);
            }
            b.filter = Butterworth4::new(20.0, 1.0 / h);
        }
        self.modal_force.fill(0.0);
        for j in 0..self.n_ws {
            let s = self.inputs[4 * j];
            if !(s > b.range.0 && s < b.range.1) {
                continue;
            }
            let f = [
                self.inputs[4 * j + 1],
                self.inputs[4 * j + 2],
                self.inputs[4 * j + 3],
            ];
            let row = &mut self.shapes[n * j..n * (j + 1)];
            let drow = &mut self.slopes[n * j..n * (j + 1)];
            if self.shapes_at[j] != s {
                b.modes.track_shapes_and_slopes(s, row, drow);
                self.shapes_at[j] = s;
            }
            for (q, p) in self.modal_force.iter_mut().zip(row.iter()) {
                *q += p[0] * f[0] + p[1] * f[1] + p[2] * f[2];
            }
        }
        for k in 0..n {
            let (w, z) = (b.omega[k], b.zeta[k]);
            let vs = self.qd[k] + 0.5 * h * self.qdd[k];
            let us = self.q[k] + h * self.qd[k] + 0.25 * h * h * self.qdd[k];
            let a = (self.modal_force[k] - 2.0 * z * w * vs - w * w * us) * b.inv_s[k];
            self.qdd[k] = a;
            self.qd[k] = vs + 0.5 * h * a;
            self.q[k] = us + 0.25 * h * h * a;
        }
    }
}

/// C¹ ramp 0 → 1 on [0, 1] (3x² − 2x³).
fn smooth_ramp(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

fn smooth_ramp_slope(x: f64) -> f64 {
    if (0.0..=1.0).contains(&x) {
        6.0 * x * (1.0 - x)
    } else {
        0.0
    }
}

impl Subsystem for BridgeSubsystem {
    fn model_name(&self) -> &str {
        "curvebridge_bridge"
    }

    fn variables(&self) -> &[Variable] {
        &self.vars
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
            let role = *self
                .roles
                .get(r as usize)
                .ok_or(SubsystemError::UnknownValueReference(r))?;
            curvebridge_cosim::check_finite(&self.vars, r, x)?;
            let param = |b: &Self| -> Result<()> {
                if b.built.is_some() {
                    Err(SubsystemError::NotSettable {
                        name: b.vars[r as usize].name.clone(),
                        when: "after initialisation".into(),
                    })
                } else {
                    Ok(())
                }
            };
            match role {
                RealRole::Speed => {
                    param(self)?;
                    self.speed_kmh = x
                }
                RealRole::Damping => {
                    param(self)?;
                    if !(0.0..1.0).contains(&x) {
                        return Err(SubsystemError::InvalidValue {
                            name: "damping_ratio".into(),
                            reason: format!("{x} is not in [0, 1)"),
                        });
                    }
                    self.damping_ratio = x
                }
                RealRole::Cutoff => {
                    param(self)?;
                    self.cutoff_hz = x
                }
                RealRole::FadeStart => {
                    param(self)?;
                    self.fade_start_m = x
                }
                RealRole::FadeLen => {
                    param(self)?;
                    self.fade_m = x.max(0.0)
                }
                RealRole::Input(j, k) => self.inputs[4 * j + k] = x,
                _ => {
                    return Err(SubsystemError::NotSettable {
                        name: self.vars[r as usize].name.clone(),
                        when: "(it is an output)".into(),
                    });
                }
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
            let role = *self
                .roles
                .get(r as usize)
                .ok_or(SubsystemError::UnknownValueReference(r))?;
            *o = match role {
                RealRole::Speed => self.speed_kmh,
                RealRole::Damping => self.damping_ratio,
                RealRole::Cutoff => self.cutoff_hz,
                RealRole::FadeStart => self.fade_start_m,
                RealRole::FadeLen => self.fade_m,
                RealRole::Input(j, k) => self.inputs[4 * j + k],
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
                0 if (0..=6).contains(&x) => self.irr_class = x,
                0 => {
                    return Err(SubsystemError::InvalidValue {
                        name: "irregularity_class".into(),
                        reason: format!("{x} is not 0 (none) or an FRA class 1–6"),
                    });
                }
                1 => self.irr_seed = x,
                2 if x >= 1 => self.min_modes = x,
                2 => {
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
                0 => self.irr_class,
                1 => self.irr_seed,
                2 => self.min_modes,
                _ => return Err(SubsystemError::UnknownValueReference(r)),
            };
        }
        Ok(())
    }

    fn set_string(&mut self, vr: &[u32], values: &[&str]) -> Result<()> {
        check_len("set_string", vr.len(), values.len())?;
        for (&r, &x) in vr.iter().zip(values) {
            if r != 0 {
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
            if r != 0 {
                return Err(SubsystemError::UnknownValueReference(r));
            }
            *o = self.bridge_id.clone();
        }
        Ok(())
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
        let mut w = StateWriter::new(out, TAG, VERSION);
        w.bool(self.built.is_some());
        let mut flat = Vec::new();
        self.snapshot(&mut flat);
        w.f64s(&flat);
        w.f64(self.speed_kmh)
            .f64(self.damping_ratio)
            .f64(self.cutoff_hz)
            .f64(self.fade_start_m)
            .f64(self.fade_m);
        w.i32(self.irr_class)
            .i32(self.irr_seed)
            .i32(self.min_modes)
            .str(&self.bridge_id);
        Ok(())
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = StateReader::new(bytes, TAG, VERSION)?;
        let built = r.bool()?;
        let flat = r.f64s()?;
        let params = (r.f64()?, r.f64()?, r.f64()?, r.f64()?, r.f64()?);
        let ints = (r.i32()?, r.i32()?, r.i32()?);
        let id = r.string()?;
        r.finish()?;
        if built && self.built.is_none() {
            return Err(SubsystemError::State(
                "restore of an initialised state into an uninitialised bridge: initialise first"
                    .into(),
            ));
        }
        if (params, ints, id.as_str())
            != (
                (
                    self.speed_kmh,
                    self.damping_ratio,
                    self.cutoff_hz,
                    self.fade_start_m,
                    self.fade_m,
                ),
                (self.irr_class, self.irr_seed, self.min_modes),
                self.bridge_id.as_str(),
            )
        {
            return Err(SubsystemError::State(
                "state was saved with other parameters".into(),
            ));
        }
        let mut probe = Vec::new();
        self.snapshot(&mut probe);
        if probe.len() != flat.len() {
            return Err(SubsystemError::State(format!(
                "state holds {} values, model has {}",
                flat.len(),
                probe.len()
            )));
        }
        self.restore_snapshot(&flat);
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
