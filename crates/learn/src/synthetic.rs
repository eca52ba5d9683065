//! Deterministic synthetic labelled datasets, for tests and benchmarks before (or besides)
//! the study's `dataset.csv`.
//!
//! [`study_like`] mimics the study's shape: 80 bridges × 5 speeds (40–80 km/h) = 400 rows,
//! 22 features (speed, span, pier height, radius and 18 modal frequencies that follow the
//! geometry with scatter), 5 occurring levels with level 8 the most and level 6 the least
//! frequent (seed Fig. 14). The level is a noisy function of speed, pier and girder lateral
//! frequencies and radius, so that about 80 % accuracy is reachable, as in the seed.

use std::path::{Path, PathBuf};

use ndarray::Array2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::dataset::Dataset;
use crate::error::{Result, io_err};

fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = rng.random::<f64>().max(1e-300);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// `n` samples of `d` features (named `f1`…) in `classes` Gaussian clusters with unit
/// scatter and means 1.5 apart in the first two features.
pub fn dataset(n: usize, d: usize, classes: u32, seed: u64) -> Dataset {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut x = Array2::zeros((n, d));
    let mut levels = Vec::with_capacity(n);
    for i in 0..n {
        let c = (i as u32) % classes;
        levels.push(c);
        for j in 0..d {
            let shift = if j < 2 {
                1.5 * c as f64 * if j == 0 { 1.0 } else { -0.7 }
            } else {
                0.0
            };
            x[[i, j]] = shift + normal(&mut rng) * (1.0 + j as f64 * 0.1);
        }
    }
    Dataset {
        source: PathBuf::from("<synthetic>"),
        feature_names: (1..=d).map(|j| format!("f{j}")).collect(),
        x,
        levels,
        bridge_ids: (0..n).map(|i| format!("S{i:03}")).collect(),
    }
}

/// The study-shaped synthetic dataset (400 rows); `feature_names` must hold 22 names, the
/// first being the speed in km/h.
pub fn study_like(feature_names: &[String], seed: u64) -> Dataset {
    assert_eq!(feature_names.len(), 22, "22 feature names");
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let speeds: [f64; 5] = [40.0, 50.0, 60.0, 70.0, 80.0];
    let mut rows = Vec::new();
    let mut ratios = Vec::new();
    let mut ids = Vec::new();
    for b in 0..80 {
        let span: f64 = if rng.random::<f64>() < 0.5 {
            24.0
        } else {
            32.0
        };
        let pier: f64 = 6.0 + 24.0 * rng.random::<f64>();
        let radius: f64 = 300.0 + 500.0 * rng.random::<f64>();
        let mut scat = || 1.0 + 0.05 * normal(&mut rng);
        let gv1 = 105.0 / span * scat();
        let gl1 = 150.0 / span * scat();
        let gt1 = 190.0 / span * scat();
        let pl1 = 38.0 / pier.powf(0.9) * scat();
        let pn1 = 45.0 / pier.powf(0.9) * scat();
        let pt1 = 80.0 / pier.powf(0.8) * scat();
        let freqs = [
            gv1,
            gv1 * 3.6 * scat(),
            gv1 * 7.5 * scat(),
            gl1,
            gl1 * 3.1 * scat(),
            gl1 * 6.2 * scat(),
            gt1,
            gt1 * 2.2 * scat(),
            gt1 * 3.4 * scat(),
            pn1,
            pn1 * 4.5 * scat(),
            pn1 * 9.0 * scat(),
            pl1,
            pl1 * 4.2 * scat(),
            pl1 * 8.8 * scat(),
            pt1,
            pt1 * 2.5 * scat(),
            pt1 * 4.1 * scat(),
        ];
        for &v in &speeds {
            // Response ratio grows with speed and with low lateral stiffness of the pier and
            // girder and with a small radius; a bridge-level and a case-level scatter.
            let ratio = 0.25
                + 0.55
                    * (v / 80.0).powi(2)
                    * (1.2 / pl1).powf(0.6)
                    * (2.0 / (gl1 / 3.0)).powf(0.3)
                    * (450.0 / radius).powf(0.35)
                + 0.015 * normal(&mut rng);
            ratios.push(ratio);
            let mut row = vec![v, span, pier, radius];
            row.extend_from_slice(&freqs);
            rows.extend(row);
            ids.push(format!("B{:02}", b + 1));
        }
    }
    // Levels 4–8 at ratio quantiles 12 / 27 / 35 / 60 % (seed Fig. 14: five levels
    // occur, 8 the most and 6 the least frequent).
    let mut sorted = ratios.clone();
    sorted.sort_by(f64::total_cmp);
    let q = |p: f64| sorted[(p * sorted.len() as f64) as usize];
    let cuts = [q(0.12), q(0.27), q(0.35), q(0.60)];
    let levels: Vec<u32> = ratios
        .iter()
        .map(|r| 4 + cuts.iter().filter(|c| r >= c).count() as u32)
        .collect();
    Dataset {
        source: PathBuf::from("<synthetic study-like>"),
        feature_names: feature_names.to_vec(),
        x: Array2::from_shape_vec((levels.len(), 22), rows).expect("400×22"),
        levels,
        bridge_ids: ids,
    }
}

/// Write a dataset as CSV: `bridge_id`, the features, `level`.
pub fn write_csv(ds: &Dataset, path: &Path) -> Result<()> {
    let mut w = csv::Writer::from_path(path).map_err(|e| crate::error::LearnError::Csv {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let mut header = vec!["bridge_id".to_string()];
    header.extend(ds.feature_names.iter().cloned());
    header.push("level".into());
    let csv_err = |e: csv::Error| crate::error::LearnError::Csv {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    w.write_record(&header).map_err(csv_err)?;
    for i in 0..ds.len() {
        let mut rec = vec![ds.bridge_ids[i].clone()];
        rec.extend(ds.x.row(i).iter().map(|v| format!("{v:.6}")));
        rec.push(ds.levels[i].to_string());
        w.write_record(&rec).map_err(csv_err)?;
    }
    w.flush().map_err(io_err(path))
}
