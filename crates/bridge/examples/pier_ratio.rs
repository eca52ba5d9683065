//! Pier top / ground-level lateral modal displacement ratio of the first pier-lateral
//! mode (seed Table 1 column 3: 2.63 for 20 m, 2.84 for 24 m spans) against Δh:
//! `cargo run --release -p curvebridge-bridge --example pier_ratio -- SPAN H`.
use curvebridge_bridge::geometry::CircleAlignment;
use curvebridge_bridge::*;

fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .map(|s| s.parse().unwrap())
        .collect();
    let (span, h) = (a[0], a[1]);
    for dh in [1.0, 2.0, 4.0, 6.0, 8.0, 12.0] {
        let spec = BridgeSpec {
            id: "r".into(),
            start_chainage_m: 50.0,
            n_spans: 3,
            span_m: span,
            pier_heights_m: vec![h; 2],
            girder_b2_m: 1.8,
            pier_b2_m: 1.8,
            delta_h_m: dh,
        };
        let line = CircleAlignment {
            curvature: 1.0 / 400.0,
            cant: 0.0,
        };
        let an = Analysis::new(
            &spec,
            &line,
            &ModalSettings::default(),
            &ModelOptions::default(),
        )
        .unwrap();
        let mut out = None;
        an.classify_from(0, |j, split| {
            if split.pier_family() == Some(ModeClass::PierLateral) {
                out = Some(j);
                return true;
            }
            false
        });
        let j = out.unwrap();
        let p = &an.model.piers[0];
        let d = |n: usize| {
            let q = an.node_shape(j, n);
            q[0] * p.transverse[0] + q[2] * p.transverse[2]
        };
        // nodes[0] is the fixity point at depth H + Δh, nodes[1] the ground (depth H).
        let ratio = d(*p.nodes.last().unwrap()) / d(p.nodes[1]);
        println!(
            "span {span} H {h} Δh {dh}: f {:.3} Hz, top/ground {ratio:.2}",
            eigen::frequency_hz(an.omega2[j])
        );
    }
}
