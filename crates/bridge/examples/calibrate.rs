//! Calibrate I_v and I_lat of the 20 m and 24 m girders to seed Table 1 (one span on its
//! bearings, straight track): `cargo run --release --example calibrate`.
use curvebridge_bridge::catalogue::GirderType;
use curvebridge_bridge::geometry::CircleAlignment;
use curvebridge_bridge::*;

fn first(an: &Analysis, c: ModeClass) -> f64 {
    an.basis
        .modes
        .iter()
        .find(|m| m.class == c)
        .map(|m| m.frequency_hz)
        .unwrap()
}

fn main() {
    for (span, fv, fl) in [(20.0, 6.16, 12.06), (24.0, 5.12, 8.45)] {
        let mut g = GirderType::for_span(span).unwrap();
        if let Some(j) = std::env::args().nth(1) {
            g.j_m4 = j.parse().unwrap();
        }
        let spec = BridgeSpec {
            id: "cal".into(),
            start_chainage_m: 10.0,
            n_spans: 1,
            span_m: span,
            pier_heights_m: vec![],
            girder_b2_m: 1.8,
            pier_b2_m: 1.8,
            delta_h_m: 0.0,
        };
        let line = CircleAlignment {
            curvature: 0.0,
            cant: 0.0,
        };
        for _ in 0..8 {
            let opts = ModelOptions {
                girder: Some(g),
                ..Default::default()
            };
            let an = Analysis::new(&spec, &line, &ModalSettings::default(), &opts).unwrap();
            let (v, l) = (
                first(&an, ModeClass::GirderVertical),
                first(&an, ModeClass::GirderLateral),
            );
            for m in an.basis.modes.iter().take(6) {
                print!("{:.2}:{} ", m.frequency_hz, m.class.name());
            }
            println!();
            println!(
                "{span}: Iv {:.4} Ilat {:.4} -> {v:.3} {l:.3}",
                g.i_vertical_m4, g.i_lateral_m4
            );
            g.i_vertical_m4 *= (fv / v).powi(2);
            g.i_lateral_m4 *= (fl / l).powi(2);
        }
    }
}
