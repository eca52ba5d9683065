//! Modal analysis of a 5-span 32 m bridge on 20 m piers (474 DOFs, R = 400 m): build,
//! assemble, full EVD, classification, monitors and track-shape splines; plus one
//! `track_shapes` lookup (the coupled solver calls it ~20 times per step).
//! Run: `cargo bench -p curvebridge-bridge --bench modal`.

use criterion::{Criterion, criterion_group, criterion_main};
use curvebridge_bridge::geometry::CircleAlignment;
use curvebridge_bridge::*;
use std::hint::black_box;

fn spec() -> BridgeSpec {
    BridgeSpec {
        id: "bench".into(),
        start_chainage_m: 50.0,
        n_spans: 5,
        span_m: 32.0,
        pier_heights_m: vec![20.0; 4],
        girder_b2_m: 1.8,
        pier_b2_m: 1.8,
        delta_h_m: 0.0,
    }
}

fn bench(c: &mut Criterion) {
    let line = CircleAlignment {
        curvature: 1.0 / 400.0,
        cant: 0.06,
    };
    let s = spec();
    let settings = ModalSettings::default();
    for (name, par) in [("seq", Parallelism::Seq), ("rayon", Parallelism::Rayon)] {
        let opts = ModelOptions {
            parallelism: par,
            ..ModelOptions::default()
        };
        c.bench_function(&format!("modal_5x32m_on_20m_piers_{name}"), |b| {
            b.iter(|| Analysis::new(black_box(&s), &line, &settings, &opts).unwrap())
        });
    }
    let a = Analysis::new(&s, &line, &settings, &ModelOptions::default()).unwrap();
    let mut out = vec![[0.0; 3]; a.basis.modes.len()];
    let mut x = 50.0;
    c.bench_function("track_shapes_lookup", |b| {
        b.iter(|| {
            x = if x > 205.0 { 50.0 } else { x + 0.731 };
            a.basis.track_shapes(black_box(x), &mut out);
            out[0][0]
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
