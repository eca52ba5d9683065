//! `report.md`: the study's headline figures set beside the seed's (§4, Fig. 13–14):
//! share of cases over 100 % by speed, the levels that occur and the most frequent one,
//! which response governs — and how the amplitude reading changes them.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use crate::assess::{AmplitudeRule, Check, level_of};
use crate::case::CaseRecord;
use crate::results::StudyResults;

/// Evaluation value of a record under the other amplitude reading.
fn max_ratio_under(r: &CaseRecord, rule: AmplitudeRule) -> f64 {
    let a = &r.assessment;
    let pick = |d: &crate::assess::DispReading| match rule {
        AmplitudeRule::HalfPeakToPeak => d.half_peak_to_peak_mm / d.limit_mm,
        AmplitudeRule::MaxAbs => d.max_abs_mm / d.limit_mm,
    };
    let pier = a.pier_top_lateral_disp.as_ref().map(pick).unwrap_or(0.0);
    [
        pick(&a.midspan_lateral_disp),
        pier,
        a.ratios[2],
        a.ratios[3],
    ]
    .into_iter()
    .fold(0.0, f64::max)
}

fn pct(n: usize, d: usize) -> String {
    if d == 0 {
        "–".into()
    } else {
        format!("{:.1} %", 100.0 * n as f64 / d as f64)
    }
}

/// Counts of each level 0–10.
pub fn level_counts(records: &[CaseRecord]) -> [usize; 11] {
    let mut c = [0usize; 11];
    for r in records {
        c[r.assessment.level as usize] += 1;
    }
    c
}

/// The report text.
pub fn render(res: &StudyResults, figures: &[PathBuf], root: &Path, extra: &str) -> String {
    let m = &res.meta;
    let c = &m.config;
    let recs = &res.records;
    let mut s = String::new();
    let _ = writeln!(s, "# curvebridge study report\n");
    let _ = writeln!(
        s,
        "{} bridges × {} speeds ({} km/h) = {} cases; {} stored{}.  ",
        m.bridges.len(),
        m.speeds_kmh.len(),
        m.speeds_kmh
            .iter()
            .map(|v| v.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        m.total_cases,
        recs.len(),
        if res.is_complete() {
            " (complete)".to_string()
        } else {
            format!(
                " — **{} missing** (run `curvebridge study --resume`)",
                res.missing.len()
            )
        }
    );
    let irregularity = if c.irregularity_class == 0 {
        "none".to_string()
    } else {
        format!("FRA class {}", c.irregularity_class)
    };
    let _ = writeln!(
        s,
        "Irregularity {irregularity}, study seed {}, dt = {} s, amplitude read as {}; set-up fingerprint `{}`.\n",
        c.seed,
        c.dt_s,
        match c.amplitude {
            AmplitudeRule::HalfPeakToPeak => "single amplitude (max − min)/2",
            AmplitudeRule::MaxAbs => "max |u|",
        },
        m.fingerprint
    );
    if recs.is_empty() {
        s.push_str("No case results yet.\n");
        s.push_str(extra);
        return s;
    }

    // By speed.
    let _ = writeln!(
        s,
        "## Exceedances by speed (seed: only at 70 and 80 km/h)\n"
    );
    let _ = writeln!(
        s,
        "| speed (km/h) | cases | over 100 % | mean evaluation value | highest | governing: midspan disp / pier-top disp / lateral acc / vertical acc |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for &v in &m.speeds_kmh {
        let at: Vec<&CaseRecord> = recs.iter().filter(|r| r.speed_kmh == v).collect();
        if at.is_empty() {
            continue;
        }
        let over = at.iter().filter(|r| r.assessment.max_ratio >= 1.0).count();
        let mean = at.iter().map(|r| r.assessment.max_ratio).sum::<f64>() / at.len() as f64;
        let hi = at
            .iter()
            .map(|r| r.assessment.max_ratio)
            .fold(0.0, f64::max);
        let gov: Vec<String> = Check::ALL
            .iter()
            .map(|ch| {
                at.iter()
                    .filter(|r| r.assessment.governing == *ch)
                    .count()
                    .to_string()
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

    // Levels.
    let counts = level_counts(recs);
    let occurring: Vec<usize> = (0..=10).filter(|&l| counts[l] > 0).collect();
    let most = (0..=10).max_by_key(|&l| (counts[l], l)).unwrap_or(0);
    let rarest = occurring
        .iter()
        .copied()
        .min_by_key(|&l| (counts[l], l))
        .unwrap_or(0);
    let _ = writeln!(
        s,
        "\n## Performance levels (seed: 5 labels occur, 8 most frequent, 6 rarest)\n"
    );
    let _ = writeln!(s, "| level | evaluation value | cases | share |");
    let _ = writeln!(s, "|---|---|---|---|");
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
    let _ = writeln!(
        s,
        "\n{} levels occur ({}); the most frequent is {most}, the rarest {rarest}.",
        occurring.len(),
        occurring
            .iter()
            .map(|l| l.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );

    // Governing response.
    let over: Vec<&CaseRecord> = recs
        .iter()
        .filter(|r| r.assessment.max_ratio >= 1.0)
        .collect();
    let _ = writeln!(
        s,
        "\n## Governing response (seed: mainly pier-top lateral displacement)\n"
    );
    let _ = writeln!(
        s,
        "| response | governs (all cases) | governs (cases over 100 %) |"
    );
    let _ = writeln!(s, "|---|---|---|");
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

    // The other amplitude reading.
    let other = match c.amplitude {
        AmplitudeRule::HalfPeakToPeak => AmplitudeRule::MaxAbs,
        AmplitudeRule::MaxAbs => AmplitudeRule::HalfPeakToPeak,
    };
    let other_over = recs
        .iter()
        .filter(|r| max_ratio_under(r, other) >= 1.0)
        .count();
    let mut other_levels = [0usize; 11];
    for r in recs {
        other_levels[level_of(max_ratio_under(r, other)) as usize] += 1;
    }
    let other_occ: Vec<String> = (0..=10)
        .filter(|&l| other_levels[l] > 0)
        .map(|l| format!("{l}: {}", other_levels[l]))
        .collect();
    let _ = writeln!(
        s,
        "\n## Under the other amplitude reading ({})\n\n{} of {} cases ({}) would exceed 100 %; levels {}.",
        match other {
            AmplitudeRule::MaxAbs => "max |u|, the seed's \"maximum lateral displacement\"",
            AmplitudeRule::HalfPeakToPeak => "single amplitude, the inspection practice",
        },
        other_over,
        recs.len(),
        pct(other_over, recs.len()),
        other_occ.join(", ")
    );

    // Timing.
    let total: f64 = recs.iter().map(|r| r.responses.wall_time_s).sum();
    let steps: usize = recs.iter().map(|r| r.responses.steps).sum();
    let _ = writeln!(
        s,
        "\n## Cost\n\nSolver time summed over the {} stored cases: {:.1} s (mean {:.3} s per case, {} time steps in all).",
        recs.len(),
        total,
        total / recs.len() as f64,
        steps
    );

    if !figures.is_empty() {
        let _ = writeln!(s, "\n## Figures\n");
        for f in figures
            .iter()
            .filter(|f| f.extension().is_some_and(|e| e == "svg"))
        {
            let rel = f.strip_prefix(root).unwrap_or(f);
            let _ = writeln!(s, "![{}]({})", rel.display(), rel.display());
        }
    }
    s.push_str(extra);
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
