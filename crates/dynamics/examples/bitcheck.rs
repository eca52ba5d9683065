//! Is a speed-up pure? Runs two cases (one 32 m span at 40 km/h; three 32 m spans on
//! 25 m piers at 80 km/h, where the empty wagons hunt) with every history recorded and
//! prints a 64-bit FNV-1a hash of the bits of every history value and every vehicle's
//! safety peaks. Equal hashes before and after a change: the change moved no bit.
//! `cargo run --release -p curvebridge-dynamics --example bitcheck`
use curvebridge_bridge::BridgeSpec;
use curvebridge_dynamics::{RunOptions, SimulationCase, Speed, simulate_with};
use curvebridge_track::{IrregularityParams, Route};

fn main() {
    let route = Route::single_curve(400.0, 96.0).expect("route");
    for (spans, span, piers, kmh, seed) in [
        (1usize, 32.0, vec![], 40.0, 1u64),
        (3, 32.0, vec![25.0, 25.0], 80.0, 4),
    ] {
        let spec = BridgeSpec::on_test_curve("w", spans, span, piers, 1.8, 1.0);
        let mut case = SimulationCase::new(spec, Speed::from_kmh(kmh).expect("speed"));
        case.irregularity = Some(IrregularityParams::fra(5, route.length(), seed));
        let opts = RunOptions {
            route: route.clone(),
            record_history: true,
            ..RunOptions::default()
        };
        let t = std::time::Instant::now();
        let o = simulate_with(&case, &opts, &mut |_, _| {}).expect("run");
        let mut h: u64 = 0xcbf29ce484222325;
        let mut eat = |x: f64| {
            for b in x.to_bits().to_le_bytes() {
                h ^= b as u64;
                h = h.wrapping_mul(0x100000001b3);
            }
        };
        for c in &o.history {
            for &v in &c.values {
                eat(v);
            }
        }
        for s in &o.vehicle_safety {
            eat(s.derailment_coefficient);
            eat(s.wheel_unloading);
            eat(s.wheelset_lateral_force_n);
            eat(s.carbody_lateral_acc);
            eat(s.carbody_vertical_acc);
            eat(s.contact_loss_steps);
        }
        println!(
            "{spans}x{span} {kmh} km/h: hash {h:016x}  passes {:.4}  {:.3} s",
            o.mean_coupling_iterations,
            t.elapsed().as_secs_f64()
        );
    }
}
