//! The sweep: a study's cases (bridges × speeds), selected by `--quick` and `--shard K/N`,
//! run in parallel on a local rayon pool, each result stored atomically as it finishes so a
//! run can be interrupted and resumed (`--resume` runs only what is missing).
//!
//! The case runner is injected (`Fn(&Case) -> Result<CaseOutput>`): the real one
//! (`runner::SolverRunner`) runs the modal analysis and the coupled simulation; tests pass
//! cheap deterministic fakes. Results depend only on the case, never on thread count,
//! case order or shard.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use curvebridge_track::Route;
use rayon::prelude::*;

use crate::case::{Case, CaseOutput, CaseRecord};
use crate::config::{QuickBridges, QuickSubset, StudyConfig};
use crate::inventory::Inventory;
use crate::store::{META_SCHEMA, OutDir, StudyMeta, fingerprint, write_atomic};
use crate::{Result, StudyError};

/// A case runner.
pub type Runner<'a> = dyn Fn(&Case) -> Result<CaseOutput> + Sync + 'a;

/// A study set up from its config: inputs loaded, fingerprint computed.
#[derive(Debug, Clone)]
pub struct Study {
    pub config: StudyConfig,
    pub inventory: Inventory,
    pub route: Route,
    /// Text of the train file when the config names one.
    pub train_text: Option<String>,
    pub fingerprint: String,
}

fn read(path: &std::path::Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| StudyError::io(path, e))
}

impl Study {
    /// Load the inventory, route and train the config names (or the embedded defaults).
    pub fn new(config: StudyConfig) -> Result<Study> {
        let inventory = match &config.inventory {
            Some(p) => Inventory::from_path(p)?,
            None => Inventory::embedded_default(),
        };
        let route_text = config.route.as_deref().map(read).transpose()?;
        let route = match (&config.route, &route_text) {
            (Some(p), Some(text)) => Route::from_toml_str(text, &p.display().to_string())
                .map_err(|e| StudyError::Input(e.to_string()))?,
            _ => Route::embedded_default(),
        };
        let train_text = config.train.as_deref().map(read).transpose()?;
        let inventory_csv = inventory.to_csv_string();
        let inputs = [
            inventory_csv.as_str(),
            route_text.as_deref().unwrap_or("embedded route"),
            train_text.as_deref().unwrap_or("embedded train"),
        ];
        let fingerprint = fingerprint(&config, &inputs);
        Ok(Study {
            config,
            inventory,
            route,
            train_text,
            fingerprint,
        })
    }

    /// A study from inputs already in memory (`inputs`: the route and train texts, for the
    /// fingerprint).
    pub fn from_parts(
        config: StudyConfig,
        inventory: Inventory,
        route: Route,
        inputs: &[&str],
    ) -> Study {
        let inventory_csv = inventory.to_csv_string();
        let mut all = vec![inventory_csv.as_str()];
        all.extend(inputs);
        let fingerprint = fingerprint(&config, &all);
        Study {
            config,
            inventory,
            route,
            train_text: None,
            fingerprint,
        }
    }

    /// Mark the set-up with the runner that computes it (e.g. `solver`, `synthetic`), so
    /// results of different runners are never mixed in one folder.
    pub fn with_runner_tag(mut self, tag: &str) -> Study {
        self.fingerprint = format!(
            "{:016x}",
            crate::case::fnv1a(&format!("{}|runner {tag}", self.fingerprint))
        );
        self
    }

    /// Every case of the campaign, bridge-major (inventory order) then by speed as listed.
    pub fn cases(&self) -> Vec<Case> {
        let mut speeds = self.config.speeds_kmh.clone();
        speeds.sort_by(f64::total_cmp);
        let mut out = Vec::new();
        for row in self.inventory.rows() {
            let seeds = crate::setup::realisation_seeds(&self.config, &row.id);
            let origin = crate::setup::irregularity_origin_m(self.config.irregularity_layout, row);
            for &speed_kmh in &speeds {
                out.push(Case {
                    index: out.len(),
                    row: row.clone(),
                    speed_kmh,
                    irregularity_class: self.config.irregularity_class,
                    irregularity_seed: seeds[0],
                    more_irregularity_seeds: seeds[1..].to_vec(),
                    irregularity_origin_m: origin,
                    dt_s: self.config.dt_s,
                });
            }
        }
        out
    }

    /// The folder's `study.json` for this study.
    pub fn meta(&self) -> StudyMeta {
        let mut speeds = self.config.speeds_kmh.clone();
        speeds.sort_by(f64::total_cmp);
        StudyMeta {
            schema: META_SCHEMA,
            fingerprint: self.fingerprint.clone(),
            config: self.config.clone(),
            bridges: self.inventory.rows().iter().map(|r| r.id.clone()).collect(),
            total_cases: self.inventory.len() * speeds.len(),
            speeds_kmh: speeds,
        }
    }
}

/// Shard `k` of `n` (1-based): cases whose index ≡ k − 1 (mod n).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Shard, String> {
        let bad = || format!("{s:?}: expected K/N with 1 ≤ K ≤ N, e.g. 3/8");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let (k, n): (usize, usize) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if k == 0 || n == 0 || k > n {
            return Err(bad());
        }
        Ok(Shard { k, n })
    }
}

/// The cases to run: the quick subset if asked, then this shard's share.
pub fn select(
    cases: Vec<Case>,
    quick: Option<&QuickSubset>,
    shard: Option<Shard>,
) -> Result<Vec<Case>> {
    let mut cases = cases;
    if let Some(q) = quick {
        let mut order: Vec<String> = Vec::new();
        for c in &cases {
            if !order.contains(&c.row.id) {
                order.push(c.row.id.clone());
            }
        }
        let bridges: Vec<String> = match &q.bridges {
            QuickBridges::First(n) => order.iter().take(*n).cloned().collect(),
            QuickBridges::Ids(ids) => {
                if let Some(missing) = ids.iter().find(|id| !order.contains(id)) {
                    return Err(StudyError::Input(format!(
                        "quick.bridges: no bridge {missing:?} in the inventory"
                    )));
                }
                ids.clone()
            }
        };
        cases.retain(|c| bridges.contains(&c.row.id) && q.speeds_kmh.contains(&c.speed_kmh));
        if cases.is_empty() {
            return Err(StudyError::Input(
                "quick: no case of the campaign matches quick.bridges × quick.speeds_kmh (quick speeds must be among speeds_kmh)".into(),
            ));
        }
    }
    if let Some(s) = shard {
        cases.retain(|c| c.index % s.n == s.k - 1);
    }
    Ok(cases)
}

/// How to run.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Worker threads; 0 = all cores.
    pub jobs: usize,
    /// Skip cases already stored (else stored results of the selected cases are an error).
    pub resume: bool,
    /// Stop after this many new cases (a time-boxed run; `--resume` continues it).
    pub max_new_cases: Option<usize>,
}

/// Progress of a run, for a progress bar.
#[derive(Debug)]
pub enum Event<'a> {
    /// Before the first case: selected cases, how many are already stored, how many to run.
    Planned {
        selected: usize,
        done: usize,
        to_run: usize,
    },
    /// A case finished and is stored.
    Finished(&'a CaseRecord),
    /// A case failed (its record is not written; `--resume` retries it).
    Failed { key: &'a str, error: &'a str },
}

/// What a run did.
#[derive(Debug, Clone, Default)]
pub struct RunSummary {
    pub selected: usize,
    /// Already stored, skipped (`--resume`).
    pub skipped: usize,
    /// Run and stored now.
    pub ran: usize,
    /// (case key, error) of failed cases.
    pub failed: Vec<(String, String)>,
    /// Cases left unrun because `max_new_cases` was reached.
    pub deferred: usize,
    /// Wall time of the run (s).
    pub wall_s: f64,
    /// Sum of the per-case solver wall times of the cases run now (s).
    pub case_time_s: f64,
}

/// Check or write the folder's `study.json` and inventory copy.
pub fn prepare_out(study: &Study, out: &OutDir) -> Result<()> {
    let meta = study.meta();
    if let Some(existing) = out.read_meta()?
        && existing.fingerprint != meta.fingerprint
    {
        return Err(StudyError::Input(format!(
            "{}: holds results of another study set-up (fingerprint {} ≠ {}): choose another --out or delete it",
            out.root.display(),
            existing.fingerprint,
            meta.fingerprint
        )));
    }
    out.write_meta(&meta)?;
    write_atomic(
        &out.root.join("inventory.csv"),
        study.inventory.to_csv_string().as_bytes(),
    )
}

/// Run `cases` of `study` into `out`.
pub fn run(
    study: &Study,
    cases: &[Case],
    out: &OutDir,
    opts: &RunOptions,
    runner: &Runner,
    on_event: &(dyn Fn(Event) + Sync),
) -> Result<RunSummary> {
    let start = Instant::now();
    prepare_out(study, out)?;
    let fp = study.fingerprint.as_str();
    let (done, todo): (Vec<&Case>, Vec<&Case>) = cases
        .iter()
        .partition(|c| out.read_case(&c.key(), fp).is_some());
    if !done.is_empty() && !opts.resume {
        return Err(StudyError::Input(format!(
            "{}: already holds {} of the {} selected cases: pass --resume to run only the missing ones, or choose another --out",
            out.root.display(),
            done.len(),
            cases.len()
        )));
    }
    let to_run = opts.max_new_cases.map_or(todo.len(), |m| m.min(todo.len()));
    on_event(Event::Planned {
        selected: cases.len(),
        done: done.len(),
        to_run,
    });
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.jobs)
        .build()
        .map_err(|e| StudyError::Run(format!("thread pool: {e}")))?;
    let started = AtomicUsize::new(0);
    let failed: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());
    let ran = AtomicUsize::new(0);
    let case_time = Mutex::new(0.0f64);
    let io_error: Mutex<Option<StudyError>> = Mutex::new(None);
    pool.install(|| {
        todo.par_iter().with_max_len(1).for_each(|case| {
            if started.fetch_add(1, Ordering::SeqCst) >= to_run {
                return;
            }
            let key = case.key();
            let result = runner(case).and_then(|output| {
                CaseRecord::new(case, output, study.config.amplitude, study.config.label, fp)
            });
            match result {
                Ok(record) => match out.write_case(&record) {
                    Ok(()) => {
                        ran.fetch_add(1, Ordering::SeqCst);
                        *case_time.lock().expect("no panics hold this lock") +=
                            record.responses.wall_time_s;
                        on_event(Event::Finished(&record));
                    }
                    Err(e) => {
                        io_error
                            .lock()
                            .expect("no panics hold this lock")
                            .get_or_insert(e);
                    }
                },
                Err(e) => {
                    let msg = e.to_string();
                    on_event(Event::Failed {
                        key: &key,
                        error: &msg,
                    });
                    failed
                        .lock()
                        .expect("no panics hold this lock")
                        .push((key, msg));
                }
            }
        });
    });
    if let Some(e) = io_error.into_inner().expect("lock") {
        return Err(e);
    }
    let mut failed = failed.into_inner().expect("lock");
    failed.sort();
    Ok(RunSummary {
        selected: cases.len(),
        skipped: done.len(),
        ran: ran.load(Ordering::SeqCst),
        deferred: todo.len() - to_run,
        failed,
        wall_s: start.elapsed().as_secs_f64(),
        case_time_s: case_time.into_inner().expect("lock"),
    })
}

#[cfg(test)]
mod tests;
