//! Two-node 12-DOF 3D Euler–Bernoulli frame element: stiffness and consistent mass (with
//! rotary and torsional inertia) in local axes, and the rotation to global axes.
//!
//! Reference: J. S. Przemieniecki, *Theory of Matrix Structural Analysis* (1968), §5.6
//! (stiffness) and §11.3 (consistent mass, rotary inertia). Local DOF order per node:
//! `[u, v, w, θx, θy, θz]`, local x from node 1 to node 2, y and z principal axes.
//! Bending in the x–y plane uses `(v, θz)` with θz = v′; bending in the x–z plane uses
//! `(w, θy)` with θy = −w′, i.e. the same 4×4 matrices conjugated by diag(1, −1, 1, −1).

/// Cross-section and material of a beam element (SI units).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Section {
    /// Young's modulus E (Pa).
    pub e_pa: f64,
    /// Shear modulus G (Pa).
    pub g_pa: f64,
    /// Area A (m²), for axial stiffness.
    pub area_m2: f64,
    /// Second moment for bending in the local x–y plane, I_z (m⁴).
    pub iz_m4: f64,
    /// Second moment for bending in the local x–z plane, I_y (m⁴).
    pub iy_m4: f64,
    /// St Venant torsion constant J (m⁴).
    pub j_m4: f64,
    /// Translational mass per length (kg/m), including non-structural mass.
    pub mass_kg_per_m: f64,
    /// Mass moment of inertia about the element axis per length (kg·m).
    pub torsional_inertia_kg_m: f64,
    /// Rotary inertia per length for x–y bending, ρ I_z (kg·m); 0 for a Bernoulli beam.
    pub rotary_z_kg_m: f64,
    /// Rotary inertia per length for x–z bending, ρ I_y (kg·m).
    pub rotary_y_kg_m: f64,
}

/// Local 12×12 matrix, row-major.
pub type Mat12 = [[f64; 12]; 12];

/// Indices of the x–y bending DOFs `(v1, θz1, v2, θz2)`.
const XY: [usize; 4] = [1, 5, 7, 11];
/// Indices of the x–z bending DOFs `(w1, θy1, w2, θy2)`.
const XZ: [usize; 4] = [2, 4, 8, 10];
/// Sign change θy = −w′.
const XZ_SIGN: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

/// Cubic Hermite bending stiffness in the (v, θ) convention, per unit EI.
fn bending_stiffness(l: f64) -> [[f64; 4]; 4] {
    let (l2, l3) = (l * l, l * l * l);
    [
        [12.0 / l3, 6.0 / l2, -12.0 / l3, 6.0 / l2],
        [6.0 / l2, 4.0 / l, -6.0 / l2, 2.0 / l],
        [-12.0 / l3, -6.0 / l2, 12.0 / l3, -6.0 / l2],
        [6.0 / l2, 2.0 / l, -6.0 / l2, 4.0 / l],
    ]
}

/// Consistent translational bending mass per unit mass-per-length.
fn bending_mass(l: f64) -> [[f64; 4]; 4] {
    let c = l / 420.0;
    let l2 = l * l;
    [
        [156.0 * c, 22.0 * l * c, 54.0 * c, -13.0 * l * c],
        [22.0 * l * c, 4.0 * l2 * c, 13.0 * l * c, -3.0 * l2 * c],
        [54.0 * c, 13.0 * l * c, 156.0 * c, -22.0 * l * c],
        [-13.0 * l * c, -3.0 * l2 * c, -22.0 * l * c, 4.0 * l2 * c],
    ]
}

/// Consistent rotary-inertia bending mass per unit ρI.
fn rotary_mass(l: f64) -> [[f64; 4]; 4] {
    let c = 1.0 / (30.0 * l);
    let l2 = l * l;
    [
        [36.0 * c, 3.0 * l * c, -36.0 * c, 3.0 * l * c],
        [3.0 * l * c, 4.0 * l2 * c, -3.0 * l * c, -l2 * c],
        [-36.0 * c, -3.0 * l * c, 36.0 * c, -3.0 * l * c],
        [3.0 * l * c, -l2 * c, -3.0 * l * c, 4.0 * l2 * c],
    ]
}

fn add_pair(m: &mut Mat12, i: usize, j: usize, diag: f64, off: f64) {
    m[i][i] += diag;
    m[j][j] += diag;
    m[i][j] += off;
    m[j][i] += off;
}

fn add_bending(m: &mut Mat12, idx: [usize; 4], sign: [f64; 4], k: &[[f64; 4]; 4], f: f64) {
    for a in 0..4 {
        for b in 0..4 {
            m[idx[a]][idx[b]] += f * sign[a] * sign[b] * k[a][b];
        }
    }
}

/// The physical direction a local DOF belongs to, for energy bookkeeping.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LocalPart {
    /// u (axial).
    Axial,
    /// v, θz: bending in the local x–y plane.
    BendingXY,
    /// w, θy: bending in the local x–z plane.
    BendingXZ,
    /// θx (torsion).
    Torsion,
}

/// Which [`LocalPart`] local DOF `i` (0..12) belongs to.
pub fn local_part(i: usize) -> LocalPart {
    match i % 6 {
        0 => LocalPart::Axial,
        1 | 5 => LocalPart::BendingXY,
        2 | 4 => LocalPart::BendingXZ,
        _ => LocalPart::Torsion,
    }
}

/// Local stiffness matrix of an element of length `l` (m).
pub fn local_stiffness(s: &Section, l: f64) -> Mat12 {
    let mut k = [[0.0; 12]; 12];
    let ea = s.e_pa * s.area_m2 / l;
    add_pair(&mut k, 0, 6, ea, -ea);
    let gj = s.g_pa * s.j_m4 / l;
    add_pair(&mut k, 3, 9, gj, -gj);
    let kb = bending_stiffness(l);
    add_bending(&mut k, XY, [1.0; 4], &kb, s.e_pa * s.iz_m4);
    add_bending(&mut k, XZ, XZ_SIGN, &kb, s.e_pa * s.iy_m4);
    k
}

/// Local consistent mass matrix of an element of length `l` (m).
pub fn local_mass(s: &Section, l: f64) -> Mat12 {
    let mut m = [[0.0; 12]; 12];
    let ma = s.mass_kg_per_m * l / 6.0;
    add_pair(&mut m, 0, 6, 2.0 * ma, ma);
    let mt = s.torsional_inertia_kg_m * l / 6.0;
    add_pair(&mut m, 3, 9, 2.0 * mt, mt);
    let mb = bending_mass(l);
    add_bending(&mut m, XY, [1.0; 4], &mb, s.mass_kg_per_m);
    add_bending(&mut m, XZ, XZ_SIGN, &mb, s.mass_kg_per_m);
    let mr = rotary_mass(l);
    add_bending(&mut m, XY, [1.0; 4], &mr, s.rotary_z_kg_m);
    add_bending(&mut m, XZ, XZ_SIGN, &mr, s.rotary_y_kg_m);
    m
}

/// Local axes of an element as rows `[ex, ey, ez]` in global coordinates: ex along the
/// element, ey the component of `y_ref` normal to ex, ez = ex × ey.
pub fn local_axes(p1: [f64; 3], p2: [f64; 3], y_ref: [f64; 3]) -> [[f64; 3]; 3] {
    let ex = normalize(sub(p2, p1));
    let d = dot(y_ref, ex);
    let ey = normalize([
        y_ref[0] - d * ex[0],
        y_ref[1] - d * ex[1],
        y_ref[2] - d * ex[2],
    ]);
    let ez = cross(ex, ey);
    [ex, ey, ez]
}

/// Rotate a local 12×12 matrix to global axes: `Tᵀ A T` with T = blockdiag(R, R, R, R).
pub fn to_global(a: &Mat12, r: &[[f64; 3]; 3]) -> Mat12 {
    // (A T) then Tᵀ (A T), exploiting the 3×3 block structure.
    let mut at = [[0.0; 12]; 12];
    for i in 0..12 {
        for bj in 0..4 {
            for c in 0..3 {
                let mut acc = 0.0;
                for k in 0..3 {
                    acc += a[i][3 * bj + k] * r[k][c];
                }
                at[i][3 * bj + c] = acc;
            }
        }
    }
    let mut g = [[0.0; 12]; 12];
    for bi in 0..4 {
        for c in 0..3 {
            for j in 0..12 {
                let mut acc = 0.0;
                for k in 0..3 {
                    acc += r[k][c] * at[3 * bi + k][j];
                }
                g[3 * bi + c][j] = acc;
            }
        }
    }
    g
}

/// Global 12-vector → local 12-vector: `T v`.
pub fn vec_to_local(v: &[f64; 12], r: &[[f64; 3]; 3]) -> [f64; 12] {
    let mut out = [0.0; 12];
    for b in 0..4 {
        for i in 0..3 {
            out[3 * b + i] = (0..3).map(|k| r[i][k] * v[3 * b + k]).sum();
        }
    }
    out
}

/// Displacement and rotation (local axes) at `xi` ∈ [0, 1] along an element from its
/// local nodal values: Hermite cubics for bending, linear for axial and torsion.
pub fn interpolate_local(q: &[f64; 12], l: f64, xi: f64) -> ([f64; 3], [f64; 3]) {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    let h1 = 1.0 - 3.0 * x2 + 2.0 * x3;
    let h2 = l * (xi - 2.0 * x2 + x3);
    let h3 = 3.0 * x2 - 2.0 * x3;
    let h4 = l * (-x2 + x3);
    // Derivatives d/dx (1/l d/dξ).
    let d1 = (-6.0 * xi + 6.0 * x2) / l;
    let d2 = 1.0 - 4.0 * xi + 3.0 * x2;
    let d3 = (6.0 * xi - 6.0 * x2) / l;
    let d4 = -2.0 * xi + 3.0 * x2;
    let lin = |a: f64, b: f64| (1.0 - xi) * a + xi * b;
    let u = lin(q[0], q[6]);
    let v = h1 * q[1] + h2 * q[5] + h3 * q[7] + h4 * q[11];
    let thz = d1 * q[1] + d2 * q[5] + d3 * q[7] + d4 * q[11];
    // x–z plane: w with slope w′ = −θy.
    let w = h1 * q[2] - h2 * q[4] + h3 * q[8] - h4 * q[10];
    let thy = -(d1 * q[2] - d2 * q[4] + d3 * q[8] - d4 * q[10]);
    let thx = lin(q[3], q[9]);
    ([u, v, w], [thx, thy, thz])
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
pub(crate) fn normalize(a: [f64; 3]) -> [f64; 3] {
    let n = norm(a);
    [a[0] / n, a[1] / n, a[2] / n]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section() -> Section {
        Section {
            e_pa: 3.0e10,
            g_pa: 1.2e10,
            area_m2: 2.0,
            iz_m4: 0.5,
            iy_m4: 1.5,
            j_m4: 0.3,
            mass_kg_per_m: 9000.0,
            torsional_inertia_kg_m: 4000.0,
            rotary_z_kg_m: 100.0,
            rotary_y_kg_m: 300.0,
        }
    }

    #[test]
    fn rigid_body_motions_store_no_strain_energy_reference_kinematics_tol_1e_9() {
        // A rigid rotation about global Z of an element along an arbitrary direction.
        let p1 = [1.0, 2.0, 3.0];
        let p2 = [4.0, 2.5, 1.0];
        let r = local_axes(p1, p2, [0.0, 1.0, 0.0]);
        let l = norm(sub(p2, p1));
        let kg = to_global(&local_stiffness(&section(), l), &r);
        let th = [0.3, -0.2, 0.7];
        let mut q = [0.0; 12];
        for (n, p) in [p1, p2].iter().enumerate() {
            let u = cross(th, *p);
            for i in 0..3 {
                q[6 * n + i] = u[i] + 0.1 * (i as f64 + 1.0);
                q[6 * n + 3 + i] = th[i];
            }
        }
        let scale = kg[2][2];
        for row in &kg {
            let f: f64 = row.iter().zip(q.iter()).map(|(a, b)| a * b).sum();
            assert!(f.abs() < 1e-9 * scale, "force {f}");
        }
    }

    #[test]
    fn consistent_mass_sums_to_element_mass_reference_total_mass_tol_1e_12() {
        let s = section();
        let l = 2.5;
        let m = local_mass(&s, l);
        // Unit rigid translation along local y: qᵀMq = m l.
        let mut q = [0.0; 12];
        q[1] = 1.0;
        q[7] = 1.0;
        let mq: f64 = (0..12)
            .map(|i| (0..12).map(|j| q[i] * m[i][j] * q[j]).sum::<f64>())
            .sum();
        assert!((mq - s.mass_kg_per_m * l).abs() < 1e-12 * mq);
    }

    #[test]
    fn interpolation_reproduces_nodal_values_and_slopes_tol_1e_12() {
        let q = [
            0.1, 0.2, -0.3, 0.01, 0.02, -0.03, 0.4, 0.5, 0.6, 0.04, -0.05, 0.06,
        ];
        let l = 3.0;
        let (u0, t0) = interpolate_local(&q, l, 0.0);
        let (u1, t1) = interpolate_local(&q, l, 1.0);
        for i in 0..3 {
            assert!((u0[i] - q[i]).abs() < 1e-12 && (t0[i] - q[3 + i]).abs() < 1e-12);
            assert!((u1[i] - q[6 + i]).abs() < 1e-12 && (t1[i] - q[9 + i]).abs() < 1e-12);
        }
    }
}
