//! The bridge FMU's model library: the track–bridge subsystem of `curvebridge-dynamics` (route,
//! irregularity, bridge by modal superposition), built from the FMU's resources:
//!
//! * `route.toml` — the route alignment (curvebridge-track schema);
//! * `bridges.json` — every bridge the `bridge_id` parameter may choose (a JSON list of
//!   `BridgeSpec`, the study inventory by default);
//! * `interface.json` — `{"wheelsets": N, "bridge_id": "B10"}`: the number of wheelset
//!   blocks of the coupling interface and the default bridge;
//! * or, instead of the route and the bridges, `beam.json` — one closed-form simply
//!   supported span on straight track (`Beam`), for verification against Frýba's solution.
//!
//! The cdylib `fmu/bridge` is one `export_fmu!(build)` line over this crate; the
//! `curvebridge fmu` command (`src/cli/fmu.rs`) depends on this crate to write the
//! resources and generate the model description with this same `build`, so the XML and the
//! binary's GUID check cannot disagree.

use std::path::Path;

use curvebridge_bridge::BridgeSpec;
use curvebridge_fmi2::{DefaultExperiment, Model, ModelInfo};

pub const ROUTE_FILE: &str = "route.toml";
pub const BRIDGES_FILE: &str = "bridges.json";
pub const INTERFACE_FILE: &str = "interface.json";
pub const BEAM_FILE: &str = "beam.json";
/// Three 24 m spans on the 400 m arc, piers of about 12.5 m.
pub const DEFAULT_BRIDGE_ID: &str = "B10";
pub const MODEL_IDENTIFIER: &str = "bridge";

/// `interface.json`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Interface {
    /// Number of wheelset blocks (`wheelset[0]` … `wheelset[N-1]`).
    pub wheelsets: usize,
    /// Start value of the `bridge_id` parameter.
    pub bridge_id: String,
}

/// `beam.json`: a closed-form simply supported span on straight track (vertical modes).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Beam {
    /// Span (m).
    pub span_m: f64,
    /// Mass per length (kg/m).
    pub mass_per_m: f64,
    /// Vertical bending stiffness (N·m²).
    pub ei_vertical_nm2: f64,
    /// Number of vertical modes.
    pub n_modes: usize,
    /// Modal damping ratio (–).
    pub damping_ratio: f64,
}

/// The resource files of a closed-form beam bridge FMU.
pub fn beam_resources(beam: &Beam, wheelsets: usize) -> Result<Vec<(String, Vec<u8>)>, String> {
    if !(beam.span_m > 0.0 && beam.mass_per_m > 0.0 && beam.ei_vertical_nm2 > 0.0)
        || beam.n_modes == 0
        || !(0.0..1.0).contains(&beam.damping_ratio)
    {
        return Err(format!(
            "beam {beam:?}: span, mass, stiffness and modes must be > 0, damping in [0, 1)"
        ));
    }
    let interface = Interface {
        wheelsets,
        bridge_id: String::new(),
    };
    Ok(vec![
        (
            BEAM_FILE.into(),
            serde_json::to_vec_pretty(beam).map_err(|e| e.to_string())?,
        ),
        (
            INTERFACE_FILE.into(),
            serde_json::to_vec_pretty(&interface).map_err(|e| e.to_string())?,
        ),
    ])
}

/// The embedded default route (the seed's S-curve).
pub fn default_route_toml() -> &'static str {
    curvebridge_track::route::DEFAULT_ROUTE_TOML
}

/// The resource files of a bridge FMU. Every input is parsed and checked here, so a bad
/// file is reported by `curvebridge fmu`, not by the first importer.
pub fn resources(
    route_toml: &str,
    route_origin: &str,
    bridges: &[BridgeSpec],
    bridge_id: &str,
    wheelsets: usize,
) -> Result<Vec<(String, Vec<u8>)>, String> {
    curvebridge_track::Route::from_toml_str(route_toml, route_origin)
        .map_err(|e| format!("{route_origin}: {e}"))?;
    if !bridges.iter().any(|b| b.id == bridge_id) {
        return Err(format!(
            "bridge id '{bridge_id}' is not among the {} bridges",
            bridges.len()
        ));
    }
    if wheelsets == 0 {
        return Err("the interface needs at least one wheelset".into());
    }
    let bridges_json = serde_json::to_vec_pretty(bridges).map_err(|e| e.to_string())?;
    let interface = serde_json::to_vec_pretty(&Interface {
        wheelsets,
        bridge_id: bridge_id.to_string(),
    })
    .map_err(|e| e.to_string())?;
    Ok(vec![
        (ROUTE_FILE.into(), route_toml.as_bytes().to_vec()),
        (BRIDGES_FILE.into(), bridges_json),
        (INTERFACE_FILE.into(), interface),
    ])
}

/// The parsed resources.
pub struct Inputs {
    pub route: curvebridge_track::Route,
    pub bridges: Vec<BridgeSpec>,
    pub interface: Interface,
}

fn read(dir: &Path, file: &str) -> Result<String, String> {
    let p = dir.join(file);
    std::fs::read_to_string(&p).map_err(|e| format!("cannot read resource '{}': {e}", p.display()))
}

/// Read and check the resources.
pub fn read_inputs(dir: &Path) -> Result<Inputs, String> {
    let route_origin = format!("resources/{ROUTE_FILE}");
    let route = curvebridge_track::Route::from_toml_str(&read(dir, ROUTE_FILE)?, &route_origin)
        .map_err(|e| format!("{route_origin}: {e}"))?;
    let bridges: Vec<BridgeSpec> = serde_json::from_str(&read(dir, BRIDGES_FILE)?)
        .map_err(|e| format!("resources/{BRIDGES_FILE}: {e}"))?;
    let interface: Interface = serde_json::from_str(&read(dir, INTERFACE_FILE)?)
        .map_err(|e| format!("resources/{INTERFACE_FILE}: {e}"))?;
    if !bridges.iter().any(|b| b.id == interface.bridge_id) {
        return Err(format!(
            "resources/{INTERFACE_FILE}: bridge_id '{}' is not in resources/{BRIDGES_FILE}",
            interface.bridge_id
        ));
    }
    Ok(Inputs {
        route,
        bridges,
        interface,
    })
}

/// The FMU constructor (see `curvebridge_fmi2::Constructor`).
pub fn build(dir: &Path) -> Result<Model, curvebridge_fmi2::ModelError> {
    if dir.join(BEAM_FILE).exists() {
        return build_beam(dir);
    }
    let mut inputs = read_inputs(dir)?;
    // The subsystem's `bridge_id` starts at its first bridge: put the default first.
    let k = inputs
        .bridges
        .iter()
        .position(|b| b.id == inputs.interface.bridge_id)
        .unwrap_or(0);
    inputs.bridges[..=k].rotate_right(1);
    let subsystem = curvebridge_dynamics::bridge_subsystem::BridgeSubsystem::new(
        inputs.route,
        inputs.bridges,
        inputs.interface.wheelsets,
    );
    Ok(model(Box::new(subsystem)))
}

fn build_beam(dir: &Path) -> Result<Model, curvebridge_fmi2::ModelError> {
    let beam: Beam = serde_json::from_str(&read(dir, BEAM_FILE)?)
        .map_err(|e| format!("resources/{BEAM_FILE}: {e}"))?;
    let interface: Interface = serde_json::from_str(&read(dir, INTERFACE_FILE)?)
        .map_err(|e| format!("resources/{INTERFACE_FILE}: {e}"))?;
    let mut b = curvebridge_dynamics::AnalyticBeam::vertical_only(
        beam.span_m,
        beam.mass_per_m,
        beam.ei_vertical_nm2,
        beam.n_modes,
    );
    b.damping_ratio = beam.damping_ratio;
    let subsystem = curvebridge_dynamics::BridgeSubsystem::with_modes(
        curvebridge_dynamics::TrackGeometry::Uniform {
            curvature: 0.0,
            cant: 0.0,
        },
        curvebridge_dynamics::BridgeModes::analytic(b),
        interface.wheelsets,
    );
    Ok(model(Box::new(subsystem)))
}

fn model(subsystem: Box<dyn curvebridge_cosim::Subsystem>) -> Model {
    Model {
        info: ModelInfo {
            model_identifier: MODEL_IDENTIFIER.into(),
            description: "curvebridge track–bridge subsystem: route, track irregularity and a \
                          multi-span bridge on a curve (modal superposition), loaded by the \
                          wheel–rail forces of N wheelsets"
                .into(),
            default_experiment: Some(DefaultExperiment {
                start_time: 0.0,
                stop_time: 10.0,
                step_size: 1e-3,
            }),
        },
        subsystem,
    }
}

/// The interface description of `documentation/index.html`.
pub fn about_html() -> String {
    "<h2>Interface</h2>\n<p>Per wheelset <code>j</code> (0 … N−1, front to back): inputs \
     <code>wheelset[j].s</code> (chainage, m) and the wheel–rail forces on the track \
     <code>wheelset[j].Fy</code> (vertical), <code>.Fz</code> (lateral) (N) and <code>.Mx</code> \
     (roll, N.m) in the moving track frame (x forward, y up, z right); outputs the rail displacement <code>wheelset[j].rail_y</code> (vertical), \
     <code>.rail_z</code> (lateral) (m), <code>.rail_roll</code> (rad) and velocity <code>.rail_vy</code>, \
     <code>.rail_vz</code> (m/s), <code>.rail_vroll</code> (rad/s) under the wheelset, \
     irregularity included, and the local <code>.curvature</code> (1/m) and <code>.cant</code> \
     (rad). The names equal those of the train FMU: connect by name. Monitored responses of \
     every span and pier and their running peaks are outputs too. Parameters choose the \
     bridge (<code>bridge_id</code>, any bridge of <code>resources/bridges.json</code>), the \
     speed, the irregularity class and seed, the damping and the mode cut-off.</p>\n\
     <p>No output depends directly on an input within a step (ModelStructure \
     <code>dependencies=\"\"</code>).</p>"
        .to_string()
}
