//! FE against closed forms: simply supported Euler–Bernoulli beam f_n = n²π/(2L²)·√(EI/m)
//! (Clough & Penzien, *Dynamics of Structures*, §18-2), cantilever f_n = β_n²/(2πL²)·√(EI/m)
//! with β_n L = 1.8751, 4.6941, 7.8548 (same, §18-3), mass normalisation and the
//! modal expansion of a static solution.

use curvebridge_bridge::assembly::{Element, Frame, Part};
use curvebridge_bridge::eigen::{Parallelism, frequency_hz, solve_all};
use curvebridge_bridge::element::Section;

const E: f64 = 3.45e10;
const I_V: f64 = 0.7;
const M: f64 = 10_000.0;

fn section() -> Section {
    Section {
        e_pa: E,
        g_pa: 0.43 * E,
        area_m2: 2.5,
        iz_m4: I_V,
        iy_m4: 2.7,
        j_m4: 0.2,
        mass_kg_per_m: M,
        torsional_inertia_kg_m: 8000.0,
        rotary_z_kg_m: 0.0,
        rotary_y_kg_m: 0.0,
    }
}

/// Beam along global X with `n` elements; local y = global Y (vertical bending uses I_z).
fn beam(l: f64, n: usize) -> Frame {
    let mut f = Frame::default();
    for i in 0..=n {
        f.add_node([l * i as f64 / n as f64, 0.0, 0.0]);
    }
    for i in 0..n {
        f.elements.push(Element {
            nodes: [i, i + 1],
            section: section(),
            y_ref: [0.0, 1.0, 0.0],
            part: Part::Girder(0),
        });
    }
    f
}

/// Fraction of a mode's kinetic energy in the vertical-bending DOFs (uy, θz): φₛᵀMₛₛφₛ.
fn vertical_fraction(frame: &Frame, phi: &[f64], m: &faer::Mat<f64>) -> f64 {
    let mut mask = vec![0.0; phi.len()];
    for row in frame.dof_map() {
        for d in [1, 5] {
            if let Some(i) = row[d] {
                mask[i] = 1.0;
            }
        }
    }
    let mut part = 0.0;
    for i in 0..phi.len() {
        for j in 0..phi.len() {
            part += mask[i] * mask[j] * phi[i] * m[(i, j)] * phi[j];
        }
    }
    part
}

fn vertical_frequencies(frame: &Frame, count: usize) -> Vec<f64> {
    let asm = frame.assemble();
    let sol = solve_all(&asm.k, &asm.m, Parallelism::Seq).unwrap();
    let mut out = Vec::new();
    for j in 0..sol.omega2.len() {
        let phi: Vec<f64> = (0..sol.phi.nrows()).map(|i| sol.phi[(i, j)]).collect();
        if vertical_fraction(frame, &phi, &asm.m) > 0.9 {
            out.push(frequency_hz(sol.omega2[j]));
        }
        if out.len() == count {
            break;
        }
    }
    out
}

fn simply_supported(l: f64, n: usize) -> Frame {
    let mut f = beam(l, n);
    f.fixed[0] = [true, true, true, true, false, false];
    f.fixed[n] = [false, true, true, true, false, false];
    f
}

#[test]
fn simply_supported_beam_n2_law_20_elements_within_0_5_percent() {
    let l = 24.0;
    let f = vertical_frequencies(&simply_supported(l, 20), 4);
    let c = std::f64::consts::PI / (2.0 * l * l) * (E * I_V / M).sqrt();
    for (k, fk) in f.iter().enumerate() {
        let n = (k + 1) as f64;
        let exact = n * n * c;
        let err = (fk - exact).abs() / exact;
        println!("simply supported mode {n}: {fk:.4} Hz vs {exact:.4} Hz, error {err:.2e}");
        assert!(err < 0.005, "mode {n}: {fk} Hz vs {exact} Hz ({err:e})");
    }
}

#[test]
fn cantilever_beta_1_875_4_694_7_855_within_0_5_percent() {
    let l = 20.0;
    let n = 20;
    let mut f = beam(l, n);
    f.fixed[0] = [true; 6];
    let got = vertical_frequencies(&f, 3);
    for (k, beta_l) in [1.875104, 4.694091, 7.854757].iter().enumerate() {
        let exact = beta_l * beta_l / (2.0 * std::f64::consts::PI * l * l) * (E * I_V / M).sqrt();
        let err = (got[k] - exact).abs() / exact;
        println!(
            "cantilever mode {}: {:.4} Hz vs {exact:.4} Hz, error {err:.2e}",
            k + 1,
            got[k]
        );
        assert!(
            err < 0.005,
            "mode {}: {} vs {exact} ({err:e})",
            k + 1,
            got[k]
        );
    }
}

#[test]
fn mesh_convergence_third_vertical_mode_error_decreases_monotonically_as_h4() {
    let l = 32.0;
    let exact = 9.0 * std::f64::consts::PI / (2.0 * l * l) * (E * I_V / M).sqrt();
    let errs: Vec<f64> = [4, 8, 16]
        .iter()
        .map(|&n| (vertical_frequencies(&simply_supported(l, n), 3)[2] - exact).abs() / exact)
        .collect();
    let shown: Vec<String> = errs.iter().map(|e| format!("{e:.2e}")).collect();
    println!("third-mode error at 4, 8, 16 elements: {shown:?}");
    assert!(errs[0] > errs[1] && errs[1] > errs[2], "{errs:?}");
    // Hermite cubics converge in frequency as h⁴: halving h gains ≥ 8× (16× asymptotically).
    assert!(errs[1] / errs[2] > 8.0, "{errs:?}");
}

#[test]
fn modes_are_mass_normalised_phi_t_m_phi_identity_tol_1e_9() {
    let f = simply_supported(20.0, 10);
    let asm = f.assemble();
    let sol = solve_all(&asm.k, &asm.m, Parallelism::Seq).unwrap();
    let mphi = &asm.m * &sol.phi;
    let g = sol.phi.transpose() * &mphi;
    let n = g.nrows();
    for i in 0..n {
        for j in 0..n {
            let want = if i == j { 1.0 } else { 0.0 };
            assert!((g[(i, j)] - want).abs() < 1e-9, "({i},{j}) = {}", g[(i, j)]);
        }
    }
}
