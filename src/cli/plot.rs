//! `curvebridge plot`: a response's time history with its amplitude spectrum — from a
//! history CSV, for one study case (run with history), or the seed's field-validation case.

use std::path::PathBuf;

use curvebridge_study::config::StudyConfig;
use curvebridge_study::figures::{history_figure, save_history};
use curvebridge_study::history::{History, Signal};
use curvebridge_study::runner::{SolverRunner, history_of};
use curvebridge_study::sweep::Study;

/// Arguments of `curvebridge plot`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:\n  \
    curvebridge plot --bridge B07 --speed 80 --out b07-80.svg\n  \
    curvebridge plot --bridge B07 --speed 80 --response pier_top --out b07-pier.png\n  \
    curvebridge plot --field-case --out field.svg      # seed Fig. 9-10: DF4 + 20 empty C62, 35 km/h, 24 m span\n  \
    curvebridge simulate --bridge B07 --speed 80 --out h.csv && curvebridge plot --history h.csv --out h.svg\n\n\
    The figure has two panels: the time history and its single-sided amplitude spectrum\n\
    (record minus its mean, up to --f-max Hz). The format follows the extension (.svg, .png).")]
pub struct Args {
    /// Bridge id of the inventory to simulate (with --speed).
    #[arg(long, conflicts_with_all = ["history", "field_case"])]
    pub bridge: Option<String>,
    /// Inventory CSV (default: the embedded 80 bridges).
    #[arg(long, requires = "bridge")]
    pub inventory: Option<PathBuf>,
    /// Train speed (km/h).
    #[arg(long, requires = "bridge")]
    pub speed: Option<f64>,
    /// Plot a column of this history CSV (first column: time in s).
    #[arg(long, conflicts_with = "field_case")]
    pub history: Option<PathBuf>,
    /// The seed's field-validation case (Fig. 9-10).
    #[arg(long)]
    pub field_case: bool,
    /// Response column (exact name or a part of it); default: midspan lateral displacement.
    #[arg(long)]
    pub response: Option<String>,
    /// Highest frequency of the spectrum (Hz).
    #[arg(long, default_value_t = 30.0)]
    pub f_max: f64,
    /// Output figure (.svg or .png).
    #[arg(long)]
    pub out: PathBuf,
}

/// Run `curvebridge plot`.
pub fn run(args: Args) -> anyhow::Result<()> {
    if !(args.f_max.is_finite() && args.f_max > 0.0) {
        anyhow::bail!("--f-max {}: must be a positive frequency in Hz", args.f_max);
    }
    let (title, signal): (String, Signal) = if let Some(path) = &args.history {
        let h = History::from_path(path)?;
        (
            format!("{}", path.display()),
            h.signal(args.response.as_deref())?,
        )
    } else if args.field_case {
        use curvebridge_study::field_case::{FIELD_RESPONSE, FIELD_TRAIN_TOML, field_case};
        let consist =
            curvebridge_dynamics::Consist::from_toml_str(FIELD_TRAIN_TOML, "field train", None)?;
        let runner = SolverRunner::new(curvebridge_track::Route::embedded_default(), Some(consist));
        let case = field_case();
        let sim = runner.simulate(&case, true)?;
        let response = args.response.as_deref().unwrap_or(FIELD_RESPONSE);
        (
            format!(
                "Field case: DF4 + 20 empty C62 at {} km/h over 3 × 24 m on R = 400 m (cf. seed Fig. 9–10)",
                case.speed_kmh
            ),
            history_of(&sim)?.signal(Some(response))?,
        )
    } else if let Some(id) = &args.bridge {
        let mut config = StudyConfig::default();
        if let Some(p) = &args.inventory {
            config.inventory = Some(p.clone());
        }
        let study = Study::new(config)?;
        let Some(speed) = args.speed else {
            anyhow::bail!("--bridge {id}: give the train speed with --speed (km/h)")
        };
        study.inventory.get(id)?;
        let mut case = study
            .cases()
            .into_iter()
            .find(|c| &c.row.id == id)
            .expect("the bridge has cases");
        case.speed_kmh = speed;
        let runner = SolverRunner::for_study(&study)?;
        let sim = runner.simulate(&case, true)?;
        (
            format!(
                "Bridge {id} at {speed} km/h (FRA class {}, study seed {})",
                case.irregularity_class, study.config.seed
            ),
            history_of(&sim)?.signal(args.response.as_deref())?,
        )
    } else {
        anyhow::bail!("say what to plot: --bridge ID --speed V, --history FILE or --field-case")
    };
    let figure = history_figure(
        &title,
        &signal.name,
        &signal.unit,
        &signal.t,
        &signal.y,
        args.f_max,
    )?;
    save_history(&figure, &args.out)?;
    println!("wrote {}", args.out.display());
    Ok(())
}
