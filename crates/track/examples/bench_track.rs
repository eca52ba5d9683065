//! Timing of the hot paths of curvebridge-track (run in release):
//!
//! ```text
//! cargo run --release -p curvebridge-track --example bench_track
//! ```
//!
//! - `Route::point` over the whole seed S-curve (tangents, arcs, clothoids);
//! - `Irregularity::at_and_slope` as the coupled solver calls it: 90 wheelsets every 1 ms
//!   for 40 000 steps at 80 km/h;
//! - `Irregularity::generate` of a class-5 sample over the whole route (9.11 km) and 2 km.

use curvebridge_track::{Irregularity, IrregularityParams, Route};
use std::hint::black_box;
use std::time::Instant;

fn per_call(label: &str, calls: usize, f: impl FnOnce()) {
    let t = Instant::now();
    f();
    let dt = t.elapsed().as_secs_f64();
    println!(
        "{label:<52} {calls:>10} calls {:>9.1} ms  {:>7.1} ns/call",
        dt * 1e3,
        dt / calls as f64 * 1e9
    );
}

fn main() {
    let route = Route::embedded_default();
    let n = 2_000_000;
    let len = route.length();
    per_call("Route::point, whole S-curve", n, || {
        let mut acc = 0.0;
        for k in 0..n {
            let p = route.point(black_box(k as f64 * len / n as f64));
            acc += p.x + p.cant;
        }
        black_box(acc);
    });
    let arc = &route.elements()[1];
    per_call("Route::point, inside a clothoid", n, || {
        let mut acc = 0.0;
        for k in 0..n {
            let p = route.point(black_box(arc.start_m + (k % 5000) as f64 * 0.01));
            acc += p.x;
        }
        black_box(acc);
    });

    for (label, length) in [
        ("Irregularity::generate class 5, 2 km", 2000.0),
        ("Irregularity::generate class 5, 9.11 km", len),
    ] {
        let p = IrregularityParams::fra(5, length, 1);
        per_call(label, 1, || {
            black_box(Irregularity::generate(&p).unwrap());
        });
    }
    let irr = Irregularity::generate(&IrregularityParams::fra(5, len, 1)).unwrap();
    let (wheelsets, steps, dt, v) = (90, 40_000, 1e-3, 80.0 / 3.6);
    per_call(
        "at_and_slope: 90 wheelsets × 40 000 steps",
        wheelsets * steps,
        || {
            let mut acc = 0.0;
            for step in 0..steps {
                let head = 500.0 + v * step as f64 * dt;
                for w in 0..wheelsets {
                    let (r, d) = irr.at_and_slope(black_box(head - 3.2 * w as f64));
                    acc += r.left_vertical + d.right_lateral;
                }
            }
            black_box(acc);
        },
    );
}
