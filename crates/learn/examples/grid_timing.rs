//! Time one SMO one-vs-rest fit per grid cell (development aid):
//! `cargo run --release -p curvebridge-learn --example grid_timing [-- DATASET]`.
use curvebridge_bridge::FEATURE_NAMES;
use curvebridge_learn::svm::{kernel, ovr};
use curvebridge_learn::{Dataset, scaler::Scaler};
use std::time::Instant;

fn main() {
    let names: Vec<String> = FEATURE_NAMES.iter().map(|s| s.to_string()).collect();
    let path = std::env::args()
        .nth(1)
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| {
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("tests/fixtures/study_like_400.csv")
        });
    let ds = Dataset::from_csv_path(&path, &names).unwrap();
    let classes = ds.classes();
    for k in [1usize, 5, 12, 22] {
        let cols: Vec<usize> = (0..k).collect();
        let x =
            ds.x.select(ndarray::Axis(0), &(0..256).collect::<Vec<_>>())
                .select(ndarray::Axis(1), &cols);
        let z = Scaler::fit(x.view()).transform(x.view());
        let y = &ds.levels[..256];
        let d2 = kernel::sq_dists(z.view());
        for g in [0.001, 0.01, 0.1, 1.0, 10.0] {
            let km = kernel::rbf(&d2, g);
            let mut line = format!("k={k:2} γ={g:6}:");
            for c in [0.1, 1.0, 10.0, 100.0, 1000.0] {
                let t = Instant::now();
                let fit = ovr::fit_on_kernel(&km, y, &classes, c, 1e-3);
                let it: usize = fit.binaries.iter().flatten().map(|b| b.iterations).sum();
                line += &format!("  C={c}: {:.1} ms/{it}", t.elapsed().as_secs_f64() * 1e3);
            }
            println!("{line}");
        }
    }
}
