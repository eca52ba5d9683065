//! Where the SMO iterations of one task fold go (development aid): task 1's training set,
//! fold 0, every k, γ, class and C with the cross-validation's warm starts;
//! `cargo run --release -p curvebridge-learn --example smo_stats -- DATASET [MODE]`.
//! MODE (the starts): 0 the cross-validation's (the k − 1 solution, at the first k the
//! previous C's), 1 the previous C's, 2 the previous C's scaled, 4/5 the lower objective of
//! those, 6 as 0 but cold at k = 2, else cold. It also counts the binary problems solved
//! twice (same kernel bits, labels, C and start) and the iterations of the problems a
//! smaller C's solution with no α at its bound would answer (it is then optimal for every
//! larger C too).
use curvebridge_bridge::FEATURE_NAMES;
use curvebridge_learn::svm::{kernel, smo};
use curvebridge_learn::{Dataset, cv, fisher, scaler::Scaler};
use ndarray::Axis;
use std::collections::HashSet;
use std::hash::{DefaultHasher, Hash, Hasher};
use std::time::Instant;

fn main() {
    let names: Vec<String> = FEATURE_NAMES.iter().map(|s| s.to_string()).collect();
    let path = std::env::args().nth(1).expect("dataset");
    let mode: usize = std::env::args()
        .nth(2)
        .map(|s| s.parse().unwrap())
        .unwrap_or(0);
    let ds = Dataset::from_csv_path(std::path::Path::new(&path), &names).unwrap();
    let si = ds.feature_index("speed_kmh").unwrap();
    let train: Vec<usize> = (0..ds.len()).filter(|&i| ds.x[[i, si]] != 80.0).collect();
    let xtr = ds.x.select(Axis(0), &train);
    let y: Vec<u32> = train.iter().map(|&i| ds.levels[i]).collect();
    let rank = fisher::ranking(&fisher::fisher_scores(xtr.view(), &y));
    let xtr = xtr.select(Axis(1), &rank);
    let z = Scaler::fit(xtr.view()).transform(xtr.view());
    let classes = cv::classes_of(&y, "t").unwrap();
    let fold = cv::stratified_folds(&y, 5, 2024, "t").unwrap();
    let tr: Vec<usize> = (0..y.len()).filter(|&i| fold[i] != 0).collect();
    let cfg = cv::CvConfig::default();
    let (nc, ng) = (cfg.c_grid.len(), cfg.gamma_grid.len());
    let mut iters = vec![vec![0usize; ng]; nc];
    let mut secs = vec![vec![0f64; ng]; nc];
    let mut state: Vec<Vec<Vec<Option<Vec<f64>>>>> = vec![vec![vec![None; nc]; classes.len()]; ng];
    let mut per_k = Vec::new();
    let mut all = Vec::new();
    let (mut keys, mut repeats, mut answered) = (HashSet::new(), 0usize, 0usize);
    for k in 1..=z.ncols() {
        let before: usize = iters.iter().flatten().sum();
        let zk = z
            .select(Axis(0), &tr)
            .select(Axis(1), &(0..k).collect::<Vec<_>>());
        let d2 = kernel::sq_dists(zk.view());
        for (gi, &g) in cfg.gamma_grid.iter().enumerate() {
            let km = kernel::rbf(&d2, g);
            let mut hk = DefaultHasher::new();
            km.iter().for_each(|v| v.to_bits().hash(&mut hk));
            for (cl, prev) in classes.iter().zip(state[gi].iter_mut()) {
                let yb: Vec<bool> = tr.iter().map(|&i| y[i] == *cl).collect();
                if !yb.iter().any(|&p| p) {
                    continue;
                }
                let mut unbounded = vec![false; nc];
                for (ci, &c) in cfg.c_grid.iter().enumerate() {
                    let own = prev[ci].take();
                    let scaled: Option<Vec<f64>> = (ci > 0).then(|| {
                        let r = c / cfg.c_grid[ci - 1];
                        prev[ci - 1]
                            .as_ref()
                            .unwrap()
                            .iter()
                            .map(|a| (a * r).min(c))
                            .collect()
                    });
                    let start = match mode {
                        0 | 6 if !(mode == 6 && k == 2) => match (&own, ci) {
                            (Some(a), _) => Some(a.clone()),
                            (None, 0) => None,
                            (None, _) => prev[ci - 1].clone(),
                        },
                        1 => {
                            if ci == 0 {
                                own.clone()
                            } else {
                                prev[ci - 1].clone()
                            }
                        }
                        2 => {
                            if ci == 0 {
                                own.clone()
                            } else {
                                scaled.clone()
                            }
                        }
                        4 | 5 => {
                            let mut cands: Vec<Vec<f64>> = Vec::new();
                            cands.extend(own.clone());
                            if ci > 0 {
                                cands.extend(prev[ci - 1].clone());
                                if mode == 5 {
                                    cands.extend(scaled.clone());
                                }
                            }
                            cands
                                .into_iter()
                                .map(|a| (objective(&km, &yb, &a), a))
                                .min_by(|x, y| x.0.total_cmp(&y.0))
                                .map(|x| x.1)
                        }
                        _ => None,
                    };
                    let mut h = hk.clone();
                    (&yb, c.to_bits()).hash(&mut h);
                    start
                        .iter()
                        .flatten()
                        .for_each(|v| v.to_bits().hash(&mut h));
                    repeats += usize::from(!keys.insert(h.finish()));
                    let t = Instant::now();
                    let sol = smo::solve_from(&km, &yb, c, cfg.tol, start.as_deref());
                    secs[ci][gi] += t.elapsed().as_secs_f64();
                    iters[ci][gi] += sol.iterations;
                    all.push((sol.iterations, k, g, c, *cl));
                    if unbounded[..ci].iter().any(|&u| u) {
                        answered += sol.iterations;
                    }
                    unbounded[ci] = sol.coef.iter().all(|a| a.abs() < c);
                    prev[ci] = Some(sol.coef.iter().map(|a| a.abs()).collect());
                }
            }
        }
        per_k.push(iters.iter().flatten().sum::<usize>() - before);
    }
    println!("per k: {per_k:?}");
    all.sort_by_key(|b| std::cmp::Reverse(b.0));
    let n = all.len();
    println!("{} solves; top: {:?}", n, &all[..12]);
    println!(
        "median {:?}, p90 {:?}, p99 {:?}",
        all[n / 2].0,
        all[n / 10].0,
        all[n / 100].0
    );
    let top: usize = all[..n / 100].iter().map(|a| a.0).sum();
    println!("top 1 % solves: {top} iterations");
    let tot: usize = iters.iter().flatten().sum();
    let ts: f64 = secs.iter().flatten().sum();
    println!(
        "binary problems solved twice: {repeats}; iterations of problems a smaller C's \
         unbounded solution answers: {answered} ({:.2} %)",
        100.0 * answered as f64 / tot as f64
    );
    println!("mode {mode}: {tot} iterations, {ts:.2} s");
    for ci in 0..nc {
        let row: Vec<String> = (0..ng)
            .map(|gi| format!("{:>9}/{:.2}s", iters[ci][gi], secs[ci][gi]))
            .collect();
        println!("C={:>6}: {}", cfg.c_grid[ci], row.join(" "));
    }
}

fn objective(k: &[f64], y: &[bool], a: &[f64]) -> f64 {
    let n = y.len();
    let w: Vec<(usize, f64)> = (0..n)
        .filter(|&i| a[i] != 0.0)
        .map(|i| (i, if y[i] { a[i] } else { -a[i] }))
        .collect();
    let mut q = 0.0;
    for &(i, wi) in &w {
        let row = &k[i * n..(i + 1) * n];
        q += wi * w.iter().map(|&(j, wj)| wj * row[j]).sum::<f64>();
    }
    0.5 * q - a.iter().sum::<f64>()
}
