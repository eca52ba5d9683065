//! Label stability: how far a case's label is a property of its design rather than of the
//! irregularity draw. Two study folders run on the same cases with different study seeds
//! (independent realisations) are compared for N = 1, 2, 4, 8 … realisations: the label of
//! a case from N realisations is the statistic (mean) of the first N evaluation values of
//! its record, and the table gives, over the cases both folders hold, the share whose
//! levels agree, agree within one level, and σ of ln(r_b / r_a) (sample standard
//! deviation). The single-realisation spread σ_r (root mean square of each case's sample
//! σ of ln r over its realisations) is given beside it: for independent draws
//! σ(ln r_b/r_a) ≈ σ_r √(2/N).

use std::collections::BTreeMap;
use std::fmt::Write as _;

use serde::Serialize;

use crate::assess::{AmplitudeRule, level_of};
use crate::case::{CaseRecord, Label};
use crate::results::StudyResults;
use crate::{Result, StudyError};

/// One row of the table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StabilityRow {
    /// Realisations per label.
    pub n: usize,
    /// Cases compared.
    pub cases: usize,
    /// Share of cases with the same level (fraction).
    pub same_level: f64,
    /// Share within one level.
    pub within_one: f64,
    /// Sample σ of ln(r_b / r_a).
    pub sigma_ln_ratio: f64,
    /// Mean of ln(r_b / r_a).
    pub mean_ln_ratio: f64,
}

/// The stability table of two folders.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stability {
    /// Study seeds of the two folders.
    pub seeds: (u64, u64),
    /// Cases per speed (km/h).
    pub cases_per_speed: Vec<(f64, usize)>,
    /// σ_r of one realisation (over both folders, with every realisation they hold).
    pub sigma_one_realisation: f64,
    pub rows: Vec<StabilityRow>,
}

fn values(r: &CaseRecord, rule: AmplitudeRule) -> Vec<f64> {
    match &r.realisations {
        Some(x) => x.values.iter().map(|v| v.under(rule)).collect(),
        None => vec![r.reading(rule).max_ratio],
    }
}

/// Compare folders `a` and `b` for each N of `ns` (N at most the realisations both hold),
/// under the amplitude reading of `a`.
pub fn compare(a: &StudyResults, b: &StudyResults, ns: &[usize]) -> Result<Stability> {
    let rule = a.meta.config.amplitude;
    let statistic = a.meta.config.label;
    let by_key: BTreeMap<String, &CaseRecord> = b.records.iter().map(|r| (r.key(), r)).collect();
    let pairs: Vec<(&CaseRecord, &CaseRecord)> = a
        .records
        .iter()
        .filter_map(|r| by_key.get(&r.key()).map(|o| (r, *o)))
        .collect();
    if pairs.is_empty() {
        return Err(StudyError::Input(
            "stability: the two folders have no case in common".into(),
        ));
    }
    let mut per_speed: BTreeMap<i64, usize> = BTreeMap::new();
    for (r, _) in &pairs {
        *per_speed
            .entry((r.speed_kmh * 1000.0).round() as i64)
            .or_default() += 1;
    }
    let mut spread2 = 0.0;
    let mut spread_n = 0usize;
    for (ra, rb) in &pairs {
        for r in [ra, rb] {
            let v = values(r, rule);
            if v.len() > 1 {
                spread2 += Label::of(&v, statistic).ln_spread.powi(2);
                spread_n += 1;
            }
        }
    }
    let held = pairs
        .iter()
        .map(|(ra, rb)| values(ra, rule).len().min(values(rb, rule).len()))
        .min()
        .unwrap_or(1);
    let mut rows = Vec::new();
    for &n in ns.iter().filter(|&&n| n >= 1 && n <= held) {
        let (mut same, mut near) = (0usize, 0usize);
        let mut d = Vec::with_capacity(pairs.len());
        for (ra, rb) in &pairs {
            let la = Label::of(&values(ra, rule)[..n], statistic).max_ratio;
            let lb = Label::of(&values(rb, rule)[..n], statistic).max_ratio;
            let (ka, kb) = (level_of(la), level_of(lb));
            same += usize::from(ka == kb);
            near += usize::from(ka.abs_diff(kb) <= 1);
            d.push(lb.max(1e-12).ln() - la.max(1e-12).ln());
        }
        let m = d.len() as f64;
        let mean = d.iter().sum::<f64>() / m;
        let var = d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (m - 1.0).max(1.0);
        rows.push(StabilityRow {
            n,
            cases: pairs.len(),
            same_level: same as f64 / m,
            within_one: near as f64 / m,
            sigma_ln_ratio: var.sqrt(),
            mean_ln_ratio: mean,
        });
    }
    Ok(Stability {
        seeds: (a.meta.config.seed, b.meta.config.seed),
        cases_per_speed: per_speed
            .into_iter()
            .map(|(k, c)| (k as f64 / 1000.0, c))
            .collect(),
        sigma_one_realisation: if spread_n > 0 {
            (spread2 / spread_n as f64).sqrt()
        } else {
            0.0
        },
        rows,
    })
}

impl Stability {
    /// The smallest N whose levels agree in at least `share` of the cases.
    pub fn smallest_n_agreeing(&self, share: f64) -> Option<usize> {
        self.rows
            .iter()
            .find(|r| r.same_level >= share)
            .map(|r| r.n)
    }

    /// The table as Markdown, with a line on the cases and the single-realisation spread.
    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let speeds: Vec<String> = self
            .cases_per_speed
            .iter()
            .map(|(v, c)| format!("{v} km/h: {c}"))
            .collect();
        let cases = self.rows.first().map_or(0, |r| r.cases);
        let _ = writeln!(
            s,
            "{cases} cases ({}), study seeds {} and {} (independent realisations); the label of N realisations is their mean.\n",
            speeds.join(", "),
            self.seeds.0,
            self.seeds.1
        );
        s.push_str("| N realisations | same level | within one level | σ of ln(r₂/r₁) | mean of ln(r₂/r₁) |\n");
        s.push_str("|---|---|---|---|---|\n");
        for r in &self.rows {
            let _ = writeln!(
                s,
                "| {} | {:.1} % | {:.1} % | {:.3} | {:+.3} |",
                r.n,
                100.0 * r.same_level,
                100.0 * r.within_one,
                r.sigma_ln_ratio,
                r.mean_ln_ratio
            );
        }
        let _ = writeln!(
            s,
            "\nσ of ln r of one realisation about its case's mean: {:.3} (independent draws would give σ(ln r₂/r₁) ≈ {:.3} √(2/N)).",
            self.sigma_one_realisation, self.sigma_one_realisation
        );
        s
    }
}
