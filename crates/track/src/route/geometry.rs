//! Closed-form and quadrature geometry of one element: heading, curvature, cant height and
//! plan position at a local abscissa u (m from the element start).
//!
//! With dα/ds = −ρ (crate conventions) and ρ(u) = ρ₀ + (ρ₁ − ρ₀)u/L:
//! α(u) = α₀ − ρ₀u − (ρ₁ − ρ₀)u²/(2L); X' = cos α, Z' = sin α.
//! Constant curvature integrates exactly as a chord of length u·sinc(θ/2) at the mean
//! heading α₀ − θ/2 (θ = ρu), which is stable as ρ → 0. A clothoid's positions are
//! tabulated at nodes ≤ 2 m apart by 8-point Gauss–Legendre quadrature (exact for
//! degree-15 polynomials); a query integrates from the node below by the 4-point rule.
//! Over 2 m α changes by < 0.01 rad on curves of R ≥ 200 m, so both errors are at
//! rounding level (validated against Simpson in the tests).

use super::{Element, ElementKind};

/// Largest spacing of the tabulated clothoid nodes (m).
const NODE_SPACING_M: f64 = 2.0;

/// Gauss–Legendre 8-point abscissae on [−1, 1] (positive half) and weights: tables.
const GL8_X: [f64; 4] = [
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
const GL8_W: [f64; 4] = [
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_5,
    0.101_228_536_290_376_3,
];
/// Gauss–Legendre 4-point rule: queries within one ≤ 2 m node interval, where the
/// integrand's 8th derivative is ~(ρ)⁸ ≈ 10⁻²¹ 1/m⁸ and the rule's error is far below 1e-12 m.
const GL4_X: [f64; 2] = [0.339_981_043_584_856_3, 0.861_136_311_594_052_6];
const GL4_W: [f64; 2] = [0.652_145_154_862_546_1, 0.347_854_845_137_453_9];

/// Signed curvature (1/m) at u.
pub(super) fn curvature(e: &Element, u: f64) -> f64 {
    let l = e.length_m();
    e.curvature_start_1_per_m + (e.curvature_end_1_per_m - e.curvature_start_1_per_m) * u / l
}

/// Heading (rad) at u.
pub(super) fn heading(e: &Element, u: f64) -> f64 {
    let l = e.length_m();
    let k0 = e.curvature_start_1_per_m;
    let dk = e.curvature_end_1_per_m - k0;
    e.heading_start_rad - (k0 * u + dk * u * u / (2.0 * l))
}

/// Signed superelevation (m) at u: linear ramp.
pub(super) fn cant_height(e: &Element, u: f64) -> f64 {
    let l = e.length_m();
    e.cant_start_m + (e.cant_end_m - e.cant_start_m) * u / l
}

fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// ∫ₐᵇ (cos α, sin α) du by the Gauss–Legendre rule with abscissae `xs` and weights `ws`
/// (positive halves).
fn quadrature(e: &Element, a: f64, b: f64, xs: &[f64], ws: &[f64]) -> [f64; 2] {
    let half = 0.5 * (b - a);
    let mid = 0.5 * (a + b);
    let (mut dx, mut dz) = (0.0, 0.0);
    for (x, w) in xs.iter().zip(ws) {
        for u in [mid - half * x, mid + half * x] {
            let (s, c) = heading(e, u).sin_cos();
            dx += w * c;
            dz += w * s;
        }
    }
    [dx * half, dz * half]
}

/// Tabulated plan positions of one element (empty unless it is a transition).
#[derive(Debug, Clone)]
pub(super) struct Table {
    /// Node spacing (m).
    h: f64,
    /// Positions at u = j·h, j = 0..=m.
    nodes: Vec<[f64; 2]>,
}

impl Table {
    pub(super) fn new(e: &Element) -> Table {
        if e.kind != ElementKind::Transition {
            return Table {
                h: 0.0,
                nodes: Vec::new(),
            };
        }
        let l = e.length_m();
        let m = (l / NODE_SPACING_M).ceil().max(1.0) as usize;
        let h = l / m as f64;
        let mut nodes = Vec::with_capacity(m + 1);
        let mut p = [e.x_start_m, e.z_start_m];
        nodes.push(p);
        for j in 0..m {
            let d = quadrature(e, j as f64 * h, (j + 1) as f64 * h, &GL8_X, &GL8_W);
            p = [p[0] + d[0], p[1] + d[1]];
            nodes.push(p);
        }
        Table { h, nodes }
    }

    /// Plan position (X, Z) at u.
    pub(super) fn position(&self, e: &Element, u: f64) -> [f64; 2] {
        if self.nodes.is_empty() {
            let theta = e.curvature_start_1_per_m * u;
            let chord = u * sinc(0.5 * theta);
            let (s, c) = (e.heading_start_rad - 0.5 * theta).sin_cos();
            return [e.x_start_m + chord * c, e.z_start_m + chord * s];
        }
        let j = ((u / self.h).floor().max(0.0) as usize).min(self.nodes.len() - 2);
        let a = j as f64 * self.h;
        let d = quadrature(e, a, u, &GL4_X, &GL4_W);
        [self.nodes[j][0] + d[0], self.nodes[j][1] + d[1]]
    }

    /// Plan position at the end of the element.
    pub(super) fn end(&self, e: &Element) -> [f64; 2] {
        match self.nodes.last() {
            Some(p) => *p,
            None => self.position(e, e.length_m()),
        }
    }
}
