//! Moving coordinate systems of the wheelsets and the transformation of bridge mode
//! shapes into them, seed eq. (1)–(3).
//!
//! A moving frame o_i x_i y_i z_i sits on the track centreline at the wheelset chainage
//! S_i: x along the tangent, y normal to the canted track plane (up), z lateral to the
//! right in the track plane. [`lambda`] is the rotation Λ of eq. (2): its rows are the
//! moving axes in global components, so v_local = Λ v_global.
//!
//! Sign mapping to the seed: eq. (2) as printed tilts y towards +z for γ > 0 (the left
//! rail higher), because the seed's ρ > 0 curves towards +z. With this crate's
//! conventions (ρ > 0 left, γ > 0 right rail higher) the same rotation is
//! Λ(α, γ) = Λ_seed(α, −γ); [`lambda_seed`] is eq. (2) verbatim.
//!
//! Eq. (3): the bridge centroid node B (global position) is expressed in the moving
//! frame, (x, y, z)_{i,B} = Λ (B − O_i); the mode shape rotated to the moving frame,
//! φ_{i,B} = blockdiag(Λ, Λ) φ (eq. 1), is carried to the track point by the rigid arm
//! R(y_{i,B}, z_{i,B}) (the torsion θ_x adds z·θ_x to the vertical and −y·θ_x to the
//! lateral displacement).

use crate::TrackPoint;

/// 3 × 3 matrix, row major.
pub type Mat3 = [[f64; 3]; 3];
/// 6 × 6 matrix, row major.
pub type Mat6 = [[f64; 6]; 6];
/// Mode-shape (or displacement) vector (u_x, u_y, u_z, θ_x, θ_y, θ_z): m and rad.
pub type Dof6 = [f64; 6];

/// Seed eq. (2) verbatim: rotation by α about the vertical, then γ about the tangent,
/// with the seed's sign of γ (γ > 0 lowers the +z side).
pub fn lambda_seed(alpha: f64, gamma: f64) -> Mat3 {
    let (sa, ca) = alpha.sin_cos();
    let (sg, cg) = gamma.sin_cos();
    [
        [ca, 0.0, sa],
        [-sa * sg, cg, ca * sg],
        [-sa * cg, -sg, ca * cg],
    ]
}

/// Λ for this crate's conventions: heading `alpha` (rad, from X towards Z) and cant angle
/// `gamma` (rad, right rail higher positive). Rows: x (tangent), y (track normal), z
/// (lateral right, in the track plane).
pub fn lambda(alpha: f64, gamma: f64) -> Mat3 {
    lambda_seed(alpha, -gamma)
}

/// Seed eq. (3), the rigid-arm matrix from the centroid node B to the track point, with
/// (y, z) the position of B in the moving frame (m).
pub fn rigid_arm(y_b: f64, z_b: f64) -> Mat6 {
    let mut r = [[0.0; 6]; 6];
    for (i, row) in r.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    r[1][3] = z_b;
    r[2][3] = -y_b;
    r
}

/// y = A x.
pub fn mul3(a: &Mat3, x: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2])
}

/// y = Aᵀ x.
pub fn mul3_t(a: &Mat3, x: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|j| a[0][j] * x[0] + a[1][j] * x[1] + a[2][j] * x[2])
}

/// y = A x for 6 × 6.
pub fn mul6(a: &Mat6, x: &Dof6) -> Dof6 {
    let mut y = [0.0; 6];
    for (yi, row) in y.iter_mut().zip(a) {
        *yi = row.iter().zip(x).map(|(a, b)| a * b).sum();
    }
    y
}

/// The moving frame of one wheelset at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingFrame {
    /// Chainage S_i (m).
    pub s: f64,
    /// Origin O_i on the track centreline, global (X, Y, Z) (m).
    pub origin: [f64; 3],
    /// Λ: rows are the moving axes in global components.
    pub lambda: Mat3,
}

impl MovingFrame {
    /// Frame at a track point, with the centreline at global height `y_m` (m).
    pub fn at(point: &TrackPoint, y_m: f64) -> MovingFrame {
        MovingFrame {
            s: point.s,
            origin: [point.x, y_m, point.z],
            lambda: lambda(point.heading, point.cant),
        }
    }
    /// Global vector → moving components.
    pub fn to_local(&self, v: [f64; 3]) -> [f64; 3] {
        mul3(&self.lambda, v)
    }
    /// Moving components → global vector.
    pub fn to_global(&self, v: [f64; 3]) -> [f64; 3] {
        mul3_t(&self.lambda, v)
    }
    /// Seed eq. (3), first part: position of a global point relative to O_i in the
    /// moving frame (m).
    pub fn local_position(&self, p: [f64; 3]) -> [f64; 3] {
        self.to_local([
            p[0] - self.origin[0],
            p[1] - self.origin[1],
            p[2] - self.origin[2],
        ])
    }
    /// Seed eq. (1): a global 6-dof mode-shape vector in the moving frame, λ φ.
    pub fn mode_to_local(&self, phi: &Dof6) -> Dof6 {
        let t = self.to_local([phi[0], phi[1], phi[2]]);
        let r = self.to_local([phi[3], phi[4], phi[5]]);
        [t[0], t[1], t[2], r[0], r[1], r[2]]
    }
    /// Seed eq. (1) and (3): the mode shape of the centroid node at global position
    /// `node`, carried to the track point O_i and expressed in the moving frame.
    pub fn mode_at_track(&self, node: [f64; 3], phi: &Dof6) -> Dof6 {
        let b = self.local_position(node);
        mul6(&rigid_arm(b[1], b[2]), &self.mode_to_local(phi))
    }
}

/// Seed eq. (9) per unit mass, in this crate's convention: the curving terms on a body at
/// curvature `curvature` (1/m, left positive) and cant angle `cant` (rad, right rail up)
/// moving at `speed` (m/s), with gravity `g` (m/s²). Returns (lateral along +z, vertical
/// along +y) in m/s²: lateral = ρv² − g sin γ (centrifugal outwards minus the cant's
/// gravity component towards the low rail; the seed's −ρv² and +g sin γ with its opposite
/// hand), vertical = g(1 − cos γ). Multiply by the mass for the forces of eq. (9); eq. (10)
/// uses the means of ρ and γ over a body's wheelsets.
pub fn curving_accelerations(curvature: f64, cant: f64, speed: f64, g: f64) -> (f64, f64) {
    (
        curvature * speed * speed - g * cant.sin(),
        g * (1.0 - cant.cos()),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn det(a: &Mat3) -> f64 {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    }

    /// Λ of seed eq. (2) is a rotation: ΛΛᵀ = I and det Λ = 1 (tolerance 1e-14).
    #[test]
    fn lambda_is_orthogonal_with_det_one_tol_1e14() {
        for alpha in [-3.0, -1.2, 0.0, 0.3, 2.0, 6.0] {
            for gamma in [-0.1, -0.05, 0.0, 0.07, 0.1] {
                let l = lambda(alpha, gamma);
                for i in 0..3 {
                    for j in 0..3 {
                        let dot: f64 = (0..3).map(|k| l[i][k] * l[j][k]).sum();
                        let want = if i == j { 1.0 } else { 0.0 };
                        assert!((dot - want).abs() < 1e-14, "ΛΛᵀ[{i}][{j}] = {dot}");
                    }
                }
                assert!((det(&l) - 1.0).abs() < 1e-14);
            }
        }
    }

    /// Hand-worked frame (exact to 1e-15): heading 90° points the tangent along +Z; the
    /// lateral axis then points along −X (right of +Z when Y is up), and a right-rail-high
    /// cant tilts the lateral axis upwards and the normal towards the left (+X).
    #[test]
    fn lambda_axes_hand_worked_tol_1e15() {
        let l = lambda(std::f64::consts::FRAC_PI_2, 0.0);
        let want = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]];
        for i in 0..3 {
            for j in 0..3 {
                assert!((l[i][j] - want[i][j]).abs() < 1e-15, "{l:?}");
            }
        }
        let g: f64 = 0.1;
        let l = lambda(0.0, g);
        // z axis (right) rises: its Y component is +sin γ.
        assert!((l[2][1] - g.sin()).abs() < 1e-15);
        // y axis leans left (−Z): its Z component is −sin γ.
        assert!((l[1][2] + g.sin()).abs() < 1e-15);
        // x × y = z.
        let (x, y, z) = (l[0], l[1], l[2]);
        let c = [
            x[1] * y[2] - x[2] * y[1],
            x[2] * y[0] - x[0] * y[2],
            x[0] * y[1] - x[1] * y[0],
        ];
        for k in 0..3 {
            assert!((c[k] - z[k]).abs() < 1e-15);
        }
        // Mapping to the printed eq. (2).
        assert_eq!(lambda(0.4, 0.05), lambda_seed(0.4, -0.05));
    }

    /// Seed eq. (3) on a hand-worked example (exact to 1e-12). Track point O at
    /// (100, 0, 50) m, heading 90° (tangent along +Z), no cant; centroid node B 2 m below
    /// the rail level and 0.5 m to the left of the centreline: B = (100.5, −2, 50) m
    /// (left of +Z is +X). In the moving frame B is at (0, −2, −0.5). A mode with global
    /// translation (u_X, u_Y, u_Z) = (0.3, 1.0, 0.2) and rotations (θ_X, θ_Y, θ_Z) =
    /// (0, 0.1, −0.04) rotates to local u = (0.2, 1.0, −0.3), θ = (−0.04, 0.1, 0).
    /// Rigid arm: u_y = 1.0 + z_B θ_x = 1.0 + (−0.5)(−0.04) = 1.02;
    /// u_z = −0.3 − y_B θ_x = −0.3 − (−2)(−0.04) = −0.38.
    #[test]
    fn eq3_rigid_arm_hand_worked_tol_1e12() {
        let p = TrackPoint {
            s: 1234.0,
            x: 100.0,
            z: 50.0,
            heading: std::f64::consts::FRAC_PI_2,
            curvature: 0.0,
            cant: 0.0,
        };
        let f = MovingFrame::at(&p, 0.0);
        let b = f.local_position([100.5, -2.0, 50.0]);
        for (got, want) in b.iter().zip([0.0, -2.0, -0.5]) {
            assert!((got - want).abs() < 1e-12, "{b:?}");
        }
        let phi = [0.3, 1.0, 0.2, 0.0, 0.1, -0.04];
        let local = f.mode_to_local(&phi);
        for (got, want) in local.iter().zip([0.2, 1.0, -0.3, -0.04, 0.1, 0.0]) {
            assert!((got - want).abs() < 1e-12, "{local:?}");
        }
        let at = f.mode_at_track([100.5, -2.0, 50.0], &phi);
        for (got, want) in at.iter().zip([0.2, 1.02, -0.38, -0.04, 0.1, 0.0]) {
            assert!((got - want).abs() < 1e-12, "{at:?}");
        }
    }

    /// Round trip global → local → global is the identity (1e-14).
    #[test]
    fn frame_round_trip_tol_1e14() {
        let p = TrackPoint {
            s: 0.0,
            x: 3.0,
            z: -4.0,
            heading: 0.7,
            curvature: 0.0025,
            cant: 0.07,
        };
        let f = MovingFrame::at(&p, 1.0);
        let v = [0.3, -1.2, 2.5];
        let back = f.to_global(f.to_local(v));
        for k in 0..3 {
            assert!((back[k] - v[k]).abs() < 1e-14);
        }
    }

    /// Seed eq. (9): at the equilibrium cant sin γ = v²/(gR) the lateral term vanishes
    /// (1e-12); docs/references.md §4 example h = 100 mm, R = 400 m, 80 km/h gives a_u = 0.58 m/s²
    /// (tolerance 0.005, the table's rounding); the terms mirror for a right-hand curve.
    #[test]
    fn eq9_curving_terms_balance_and_physics_example() {
        let g = 9.81;
        let v: f64 = 60.0 / 3.6;
        let gamma = (v * v / (g * 400.0)).asin();
        let (lat, _) = curving_accelerations(1.0 / 400.0, gamma, v, g);
        assert!(lat.abs() < 1e-12);
        let v = 80.0 / 3.6;
        let gamma = (0.1f64 / 1.5).asin();
        let (lat, vert) = curving_accelerations(1.0 / 400.0, gamma, v, g);
        assert!((lat - 0.58).abs() < 0.005, "{lat}");
        assert!((vert - g * (1.0 - gamma.cos())).abs() < 1e-15);
        let (lat_r, vert_r) = curving_accelerations(-1.0 / 400.0, -gamma, v, g);
        assert_eq!((lat_r, vert_r), (-lat, vert));
        // No cant on a left curve: the centrifugal term points outwards, to +z (right).
        assert!(curving_accelerations(1.0 / 400.0, 0.0, v, g).0 > 0.0);
    }
}
