//! `report.md`: the study's headline figures set beside the seed's (§4, Fig. 13–14):
//! share of cases over 100 % by speed, the levels that occur and the most frequent one,
//! which response governs, how the amplitude reading changes them and, with several
//! irregularity realisations, how stable the labels are. [`render`] joins one named part
//! per section.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use crate::assess::{AmplitudeRule, Check};
use crate::case::CaseRecord;
use crate::config::{IrregularityLayout, LabelStatistic};
use crate::results::StudyResults;

fn pct(n: usize, d: usize) -> String {
    if d == 0 {
        "–".into()
    } else {
        format!("{:.1} %", 100.0 * n as f64 / d as f64)
    }
}

/// Counts of each level 0–10 (the case labels).
pub fn level_counts(records: &[CaseRecord]) -> [usize; 11] {
    level_counts_under(records, None)
}

/// Counts of each level 0–10 under `rule` (`None`: the study's reading).
fn level_counts_under(records: &[CaseRecord], rule: Option<AmplitudeRule>) -> [usize; 11] {
    let mut c = [0usize; 11];
    for r in records {
        let label = rule.map_or_else(|| r.label(), |x| r.label_under(x));
        c[label.level as usize] += 1;
    }
    c
}

/// The report text.
pub fn render(res: &StudyResults, figures: &[PathBuf], root: &Path, extra: &str) -> String {
    let mut s = header(res);
    if res.records.is_empty() {
        s.push_str("No case results yet.\n");
    } else {
        for part in [
            by_speed(res),
            levels(&res.records),
            governing(&res.records),
            other_reading(res),
            realisations(&res.records),
            cost(&res.records),
            figure_links(figures, root),
        ] {
            s.push_str(&part);
        }
    }
    s.push_str(&included(root));
    s.push_str(extra);
    s
}

/// Sections kept beside the campaign: the seed-to-seed label stability
/// (`stability.md` in the campaign folder or its parent, written by `curvebridge
/// stability --out`) and the comparison with other campaigns (`comparison.md` in the
/// campaign folder, written by `curvebridge compare --out`).
fn included(root: &Path) -> String {
    let mut s = String::new();
    let read = |p: &Path| std::fs::read_to_string(p).ok();
    let stability = read(&root.join(STABILITY_FILE))
        .or_else(|| root.parent().and_then(|p| read(&p.join(STABILITY_FILE))));
    if let Some(t) = stability {
        s.push_str("\n## Label stability seed to seed (`stability.md`)\n\n");
        s.push_str(t.trim_end());
        s.push('\n');
    }
    if let Some(t) = read(&root.join(COMPARISON_FILE)) {
        s.push_str("\n## Beside the other campaign and the seed (`comparison.md`)\n\n");
        s.push_str(t.trim_end());
        s.push('\n');
    }
    s
}

/// The stability table's file name ([`included`]).
pub const STABILITY_FILE: &str = "stability.md";
/// The comparison's file name ([`included`]).
pub const COMPARISON_FILE: &str = "comparison.md";

/// Title, campaign size and set-up.
fn header(res: &StudyResults) -> String {
    let (m, c) = (&res.meta, &res.meta.config);
    let mut s = String::from("# curvebridge study report\n\n");
    let speeds: Vec<String> = m.speeds_kmh.iter().map(|v| v.to_string()).collect();
    let state = if res.is_complete() {
        " (complete)".to_string()
    } else {
        format!(
            " — **{} missing** (run `curvebridge study --resume`)",
            res.missing.len()
        )
    };
    let _ = writeln!(
        s,
        "{} bridges × {} speeds ({} km/h) = {} cases; {} stored{state}.  ",
        m.bridges.len(),
        m.speeds_kmh.len(),
        speeds.join(", "),
        m.total_cases,
        res.records.len(),
    );
    let irregularity = match (c.irregularity_class, c.irregularity_layout) {
        (0, _) => "none".to_string(),
        (k, IrregularityLayout::Abutment) => {
            format!("FRA class {k}, one realisation laid from each bridge's first abutment")
        }
        (k, IrregularityLayout::Route) => {
            format!("FRA class {k}, a draw per bridge at route chainage")
        }
    };
    let samples = match (c.irregularity_samples, c.label) {
        (1, _) => String::new(),
        (n, LabelStatistic::Mean) => format!(" × {n} realisations, labelled by their mean"),
        (n, LabelStatistic::Quantile(q)) => {
            format!(" × {n} realisations, labelled by their {q} quantile")
        }
    };
    let _ = writeln!(
        s,
        "Irregularity {irregularity}{samples}, study seed {}, dt = {} s, amplitude read as {}; set-up fingerprint `{}`.\n",
        c.seed,
        c.dt_s,
        match c.amplitude {
            AmplitudeRule::HalfPeakToPeak => "single amplitude (max − min)/2",
            AmplitudeRule::MaxAbs => "max |u|",
        },
        m.fingerprint
    );
    s
}

/// Exceedances, mean and highest evaluation value and the governing response, per speed.
fn by_speed(res: &StudyResults) -> String {
    let mut s = String::from("## Exceedances by speed (seed: only at 70 and 80 km/h)\n\n");
    s.push_str("| speed (km/h) | cases | over 100 % | mean evaluation value | highest | governing: midspan disp / pier-top disp / lateral acc / vertical acc |\n|---|---|---|---|---|---|\n");
    for &v in &res.meta.speeds_kmh {
        let at: Vec<&CaseRecord> = res.records.iter().filter(|r| r.speed_kmh == v).collect();
        if at.is_empty() {
            continue;
        }
        let values: Vec<f64> = at.iter().map(|r| r.label().max_ratio).collect();
        let over = values.iter().filter(|&&x| x >= 1.0).count();
        let mean = values.iter().sum::<f64>() / at.len() as f64;
        let hi = values.iter().copied().fold(0.0, f64::max);
        let gov: Vec<String> = Check::ALL
            .iter()
            .map(|ch| {
                let n = at.iter().filter(|r| r.assessment.governing == *ch).count();
                n.to_string()
            })
            .collect();
        let _ = writeln!(
            s,
            "| {v} | {} | {over} ({}) | {:.1} % | {:.1} % | {} |",
            at.len(),
            pct(over, at.len()),
            100.0 * mean,
            100.0 * hi,
            gov.join(" / ")
        );
    }
    s
}

/// The levels that occur, the most frequent and the rarest.
fn levels(recs: &[CaseRecord]) -> String {
    let counts = level_counts(recs);
    let occurring: Vec<usize> = (0..=10).filter(|&l| counts[l] > 0).collect();
    let most = (0..=10).max_by_key(|&l| (counts[l], l)).unwrap_or(0);
    let rarest = occurring
        .iter()
        .copied()
        .min_by_key(|&l| (counts[l], l))
        .unwrap_or(0);
    let mut s = String::from(
        "\n## Performance levels (seed: 5 labels occur, 8 most frequent, 6 rarest)\n\n| level | evaluation value | cases | share |\n|---|---|---|---|\n",
    );
    for &l in &occurring {
        let band = if l == 10 {
            "≥ 100 %".to_string()
        } else {
            format!("{}–{} %", 10 * l, 10 * (l + 1))
        };
        let _ = writeln!(
            s,
            "| {l} | {band} | {} | {} |",
            counts[l],
            pct(counts[l], recs.len())
        );
    }
    let list: Vec<String> = occurring.iter().map(|l| l.to_string()).collect();
    let _ = writeln!(
        s,
        "\n{} levels occur ({}); the most frequent is {most}, the rarest {rarest}.",
        occurring.len(),
        list.join(", ")
    );
    s
}

/// Which response governs, over all cases and over the exceedances.
fn governing(recs: &[CaseRecord]) -> String {
    let over: Vec<&CaseRecord> = recs.iter().filter(|r| r.label().max_ratio >= 1.0).collect();
    let mut s = String::from(
        "\n## Governing response (seed: mainly pier-top lateral displacement)\n\n| response | governs (all cases) | governs (cases over 100 %) |\n|---|---|---|\n",
    );
    for ch in Check::ALL {
        let all = recs.iter().filter(|r| r.assessment.governing == ch).count();
        let ov = over.iter().filter(|r| r.assessment.governing == ch).count();
        let _ = writeln!(
            s,
            "| {} | {all} ({}) | {ov} |",
            ch.label(),
            pct(all, recs.len())
        );
    }
    s
}

/// Exceedances and levels under the other amplitude reading.
fn other_reading(res: &StudyResults) -> String {
    let recs = &res.records;
    let other = match res.meta.config.amplitude {
        AmplitudeRule::HalfPeakToPeak => AmplitudeRule::MaxAbs,
        AmplitudeRule::MaxAbs => AmplitudeRule::HalfPeakToPeak,
    };
    let over = recs
        .iter()
        .filter(|r| r.label_under(other).max_ratio >= 1.0)
        .count();
    let counts = level_counts_under(recs, Some(other));
    let occ: Vec<String> = (0..=10)
        .filter(|&l| counts[l] > 0)
        .map(|l| format!("{l}: {}", counts[l]))
        .collect();
    format!(
        "\n## Under the other amplitude reading ({})\n\n{over} of {} cases ({}) would exceed 100 %; levels {}. `curvebridge learn --amplitude {}` relabels the dataset so.\n",
        match other {
            AmplitudeRule::MaxAbs => "max |u|, the seed's \"maximum lateral displacement\"",
            AmplitudeRule::HalfPeakToPeak => "single amplitude, the inspection practice",
        },
        recs.len(),
        pct(over, recs.len()),
        occ.join(", "),
        match other {
            AmplitudeRule::MaxAbs => "max_abs",
            AmplitudeRule::HalfPeakToPeak => "half_peak_to_peak",
        }
    )
}

/// With several realisations per case: how stable the labels are.
fn realisations(recs: &[CaseRecord]) -> String {
    let labels: Vec<_> = recs.iter().map(|r| r.label()).collect();
    let n = labels.iter().map(|l| l.realisations).max().unwrap_or(1);
    if n < 2 {
        return String::new();
    }
    let stable = labels
        .iter()
        .filter(|l| l.level_range.0 == l.level_range.1)
        .count();
    let within_one = labels
        .iter()
        .filter(|l| l.level_range.1 - l.level_range.0 <= 1)
        .count();
    let mixed = labels
        .iter()
        .filter(|l| l.exceedance_share > 0.0 && l.exceedance_share < 1.0)
        .count();
    let mut spread: Vec<f64> = labels.iter().map(|l| l.ln_spread).collect();
    spread.sort_by(f64::total_cmp);
    let median = spread[spread.len() / 2];
    format!(
        "\n## Label stability over {n} irregularity realisations\n\n\
         Every case ran on {n} independent realisations (dataset.csv: `realisations`, \
         `exceedance_share`, `ln_spread`). {stable} of {} cases ({}) get the same level on every \
         realisation, {within_one} ({}) levels within one; {mixed} cases exceed 100 % on some \
         realisations but not all. Median σ of ln(evaluation value) over the realisations: \
         {median:.3} (a 10 % band is 0.1 wide in ln at 100 %).\n",
        recs.len(),
        pct(stable, recs.len()),
        pct(within_one, recs.len()),
    )
}

/// Solver time and steps.
fn cost(recs: &[CaseRecord]) -> String {
    let total: f64 = recs.iter().map(|r| r.responses.wall_time_s).sum();
    let steps: usize = recs.iter().map(|r| r.responses.steps).sum();
    format!(
        "\n## Cost\n\nSolver time summed over the {} stored cases: {:.1} s (mean {:.3} s per case, {} time steps in all, realisation 0).\n",
        recs.len(),
        total,
        total / recs.len() as f64,
        steps
    )
}

/// Links to the SVG figures.
fn figure_links(figures: &[PathBuf], root: &Path) -> String {
    let mut s = String::new();
    let svgs: Vec<&PathBuf> = figures
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "svg"))
        .collect();
    if !svgs.is_empty() {
        s.push_str("\n## Figures\n\n");
        for f in svgs {
            let rel = f.strip_prefix(root).unwrap_or(f);
            let _ = writeln!(s, "![{}]({})", rel.display(), rel.display());
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use crate::case::{Case, CaseOutput};
    use crate::config::StudyConfig;
    use crate::inventory::Inventory;
    use crate::results::StudyResults;
    use crate::runner::synthetic;
    use crate::store::OutDir;
    use crate::sweep::{RunOptions, Study, run};

    /// A runner whose evaluation value is set per case through the lateral acceleration
    /// (every other response made negligible).
    fn controlled(case: &Case) -> crate::Result<CaseOutput> {
        let mut out = synthetic(case)?;
        let ratio = match (case.row.id.as_str(), case.speed_kmh as u32) {
            ("B01", 40) => 0.65,
            ("B01", _) => 0.85,
            ("B02", 40) => 0.85,
            _ => 1.2,
        };
        let sim = &mut out.responses;
        for p in sim
            .midspan_lateral_disp
            .iter_mut()
            .chain(sim.pier_top_lateral_disp.iter_mut())
            .chain(sim.midspan_vertical_acc.iter_mut())
        {
            p.max = 1e-9;
            p.min = -1e-9;
        }
        for p in sim.midspan_lateral_acc.iter_mut() {
            p.max = ratio * 1.4;
            p.min = -0.1;
        }
        Ok(out)
    }

    #[test]
    fn headline_figures_on_hand_set_ratios() {
        // Hand values: evaluation values 0.65, 0.85 | 0.85, 1.2 → levels 6, 8, 8, 10;
        // 3 levels occur, 8 most frequent, 6 rarest (tie with 10 broken to the lower);
        // one exceedance, at 80 km/h, governed by the lateral acceleration.
        let inv =
            Inventory::from_rows(Inventory::embedded_default().rows()[..2].to_vec(), "t").unwrap();
        let config = StudyConfig {
            speeds_kmh: vec![40.0, 80.0],
            ..StudyConfig::default()
        };
        let study = Study::from_parts(
            config,
            inv,
            curvebridge_track::Route::embedded_default(),
            &[],
        );
        let t = tempfile::tempdir().unwrap();
        let out = OutDir::create(t.path()).unwrap();
        run(
            &study,
            &study.cases(),
            &out,
            &RunOptions::default(),
            &controlled,
            &|_| {},
        )
        .unwrap();
        let res = StudyResults::load(&out).unwrap();
        let text = super::render(&res, &[], t.path(), "");
        assert!(
            text.contains("3 levels occur (6, 8, 10); the most frequent is 8, the rarest 6."),
            "{text}"
        );
        assert!(text.contains("| 40 | 2 | 0 (0.0 %) |"), "{text}");
        assert!(text.contains("| 80 | 2 | 1 (50.0 %) |"), "{text}");
        assert!(
            text.contains("| deck lateral acceleration | 4 (100.0 %) | 1 |"),
            "{text}"
        );
        assert_eq!(super::level_counts(&res.records)[8], 2);
    }
}
