//! The train FMU's model library: the train subsystem of `curvebridge-dynamics` (vehicles and
//! wheel–rail contact), built from the FMU's resources: `train.toml`, the consist
//! (curvebridge-dynamics schema), with any vehicle files it names (`file = "..."`) copied
//! beside it. The train needs no route: curvature and cant arrive as inputs per wheelset.
//!
//! The cdylib `fmu/train` is one `export_fmu!(build)` line over this crate; the
//! `curvebridge fmu` command depends on this crate to write the resources and generate the
//! model description with this same `build`.

use std::path::Path;

use curvebridge_dynamics::Consist;
use curvebridge_fmi2::{DefaultExperiment, Model, ModelInfo};

pub const TRAIN_FILE: &str = "train.toml";
pub const MODEL_IDENTIFIER: &str = "train";

/// The embedded default consist (1 DF4 + 10 loaded C62 + 10 empty C62).
pub fn default_train_toml() -> &'static str {
    curvebridge_dynamics::vehicle::params::DEFAULT_CONSIST_TOML
}

/// Vehicle files a consist names (`file = "..."` lines; every one must be a relative path
/// inside the consist's directory). Parsing the copied result checks nothing was missed.
fn vehicle_files(text: &str, origin: &str) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let l = line.split('#').next().unwrap_or("").trim();
        let Some(rest) = l.strip_prefix("file") else {
            continue;
        };
        let Some(value) = rest.trim_start().strip_prefix('=') else {
            continue;
        };
        let v = value.trim().trim_matches(|c| c == '"' || c == '\'');
        if v.is_empty() || v.starts_with('/') || v.contains('\\') || v.split('/').any(|p| p == "..")
        {
            return Err(format!(
                "{origin}:{}: vehicle file '{v}' must be a relative path below the consist's directory",
                i + 1
            ));
        }
        out.push(v.to_string());
    }
    Ok(out)
}

/// Number of wheelsets of a consist.
pub fn wheelsets(text: &str, origin: &str, base_dir: Option<&Path>) -> Result<usize, String> {
    Ok(Consist::from_toml_str(text, origin, base_dir)
        .map_err(|e| e.to_string())?
        .n_wheelsets())
}

/// The resource files of a train FMU: the consist and the vehicle files it names.
pub fn resources(
    text: &str,
    origin: &str,
    base_dir: Option<&Path>,
) -> Result<Vec<(String, Vec<u8>)>, String> {
    Consist::from_toml_str(text, origin, base_dir).map_err(|e| e.to_string())?;
    let mut files = vec![(TRAIN_FILE.to_string(), text.as_bytes().to_vec())];
    for f in vehicle_files(text, origin)? {
        let p = base_dir.map_or_else(|| Path::new(&f).to_path_buf(), |d| d.join(&f));
        let bytes = std::fs::read(&p)
            .map_err(|e| format!("{origin}: cannot read '{}': {e}", p.display()))?;
        files.push((f, bytes));
    }
    Ok(files)
}

/// The FMU constructor (see `curvebridge_fmi2::Constructor`).
pub fn build(dir: &Path) -> Result<Model, curvebridge_fmi2::ModelError> {
    let p = dir.join(TRAIN_FILE);
    let text = std::fs::read_to_string(&p)
        .map_err(|e| format!("cannot read resource '{}': {e}", p.display()))?;
    let consist = Consist::from_toml_str(&text, &format!("resources/{TRAIN_FILE}"), Some(dir))
        .map_err(|e| e.to_string())?;
    let subsystem = curvebridge_dynamics::train_subsystem::TrainSubsystem::new(consist);
    Ok(Model {
        info: ModelInfo {
            model_identifier: MODEL_IDENTIFIER.into(),
            description: "curvebridge train subsystem: multibody vehicles of a consist with \
                          wheel–rail contact on curves, driven by the rail motion, curvature \
                          and cant under each wheelset"
                .into(),
            default_experiment: Some(DefaultExperiment {
                start_time: 0.0,
                stop_time: 10.0,
                step_size: 1e-3,
            }),
        },
        subsystem: Box::new(subsystem),
    })
}

/// The interface description of `documentation/index.html`.
pub fn about_html() -> String {
    "<h2>Interface</h2>\n<p>Per wheelset <code>j</code> (0 … N−1, front to back): outputs the \
     chainage <code>wheelset[j].s</code> (m) and the wheel–rail forces on the track \
     <code>wheelset[j].Fy</code> (vertical), <code>.Fz</code> (lateral) (N) and <code>.Mx</code> \
     (roll, N.m) in the moving track frame (x forward, y up, z right); inputs the rail displacement <code>wheelset[j].rail_y</code> (vertical), \
     <code>.rail_z</code> (lateral) (m), <code>.rail_roll</code> (rad) and velocity <code>.rail_vy</code>, \
     <code>.rail_vz</code> (m/s), <code>.rail_vroll</code> (rad/s) under the wheelset and the \
     local <code>.curvature</code> (1/m) and <code>.cant</code> (rad). The names equal those of \
     the bridge FMU: connect by name; any track or bridge model giving these inputs can drive \
     this train.</p>"
        .to_string()
}
