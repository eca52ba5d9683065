//! The train subsystem's dynamic window against integrating every vehicle over the whole
//! run: peak bridge responses, safety indices and wall time for a few cases.
//! `cargo run --release -p curvebridge-dynamics --example window_check`

use curvebridge_bridge::BridgeSpec;
use curvebridge_dynamics::{RunOptions, SimulationCase, SimulationOutput, Speed, simulate_with};
use curvebridge_track::{IrregularityParams, Route};

fn peaks(o: &SimulationOutput) -> Vec<(String, f64)> {
    let r = &o.result;
    r.midspan_lateral_disp
        .iter()
        .chain(&r.midspan_lateral_acc)
        .chain(&r.midspan_vertical_acc)
        .chain(&r.pier_top_lateral_disp)
        .chain(&o.midspan_vertical_disp)
        .map(|p| (p.name.clone(), p.abs_max()))
        .collect()
}

fn main() {
    let route = Route::single_curve(400.0, 96.0).expect("route");
    for (spans, span, piers, kmh, seed) in [
        (1usize, 32.0, vec![], 40.0, 1u64),
        (1, 32.0, vec![], 80.0, 2),
        (3, 24.0, vec![12.0, 18.0], 60.0, 3),
        (3, 32.0, vec![25.0, 25.0], 80.0, 4),
    ] {
        let spec = BridgeSpec::on_test_curve("w", spans, span, piers, 1.8, 1.0);
        let mut case = SimulationCase::new(spec, Speed::from_kmh(kmh).expect("speed"));
        case.irregularity = Some(IrregularityParams::fra(5, route.length(), seed));
        let mut out = Vec::new();
        for window in [false, true] {
            let mut opts = RunOptions {
                route: route.clone(),
                ..RunOptions::default()
            };
            opts.settings.vehicle_window = window;
            let t = std::time::Instant::now();
            let o = simulate_with(&case, &opts, &mut |_, _| {}).expect("run");
            out.push((t.elapsed().as_secs_f64(), o));
        }
        let (a, b) = (&out[0].1, &out[1].1);
        println!(
            "{spans} x {span} m, {kmh} km/h: full {:.2} s, window {:.2} s",
            out[0].0, out[1].0
        );
        for ((n, x), (_, y)) in peaks(a).iter().zip(peaks(b)) {
            println!("  {n:36} {x:.4e} {y:.4e}  {:+.2} %", 100.0 * (y - x) / x);
        }
        let (sa, sb) = (&a.safety, &b.safety);
        println!(
            "  Q/P {:.3} {:.3}; dP/P {:.3} {:.3}; carbody lat acc {:.3} {:.3}",
            sa.derailment_coefficient,
            sb.derailment_coefficient,
            sa.wheel_unloading,
            sb.wheel_unloading,
            sa.carbody_lateral_acc,
            sb.carbody_lateral_acc
        );
    }
}
