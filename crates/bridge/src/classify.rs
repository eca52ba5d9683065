//! Mode classes for the design features of seed §3.2: each mode is assigned to the
//! girder or the pier family, and to a dominant direction within it.
//!
//! Rule (documented in docs/bridge.md):
//! 1. **Where**: the part holding more of the mode's *strain* energy — the girders, or
//!    the piers with their foundations; the bearings between them are neutral (a girder
//!    swaying on its bearings over stiff piers stores energy mostly in the bearings, and
//!    so does a short pier swaying under its girders). Strain energy is used rather than
//!    kinetic energy because in a pier sway mode the girders ride rigidly on the pier
//!    tops and carry most of the kinetic energy, while the deformation is in the pier.
//!    Ties (no pier, or girders as rigid bodies on abutments) go to the girder.
//! 2. **Direction**: within that part, the direction holding most of the *kinetic*
//!    energy: element energies split exactly by the local blocks of the consistent mass
//!    (axial, bending in each plane, torsion); girder: vertical, lateral, torsional
//!    (longitudinal exists but is no feature family); pier: longitudinal, lateral,
//!    torsional (vertical likewise).

use crate::assembly::{Frame, Part};
use crate::element;

/// The class of a mode.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum ModeClass {
    GirderVertical,
    GirderLateral,
    GirderTorsional,
    GirderLongitudinal,
    PierLongitudinal,
    PierLateral,
    PierTorsional,
    PierVertical,
    /// Not classified (e.g. a basis built from tabulated shapes).
    #[default]
    Unclassified,
}

impl ModeClass {
    /// Stable name, as in JSON.
    pub fn name(self) -> &'static str {
        match self {
            ModeClass::GirderVertical => "girder_vertical",
            ModeClass::GirderLateral => "girder_lateral",
            ModeClass::GirderTorsional => "girder_torsional",
            ModeClass::GirderLongitudinal => "girder_longitudinal",
            ModeClass::PierLongitudinal => "pier_longitudinal",
            ModeClass::PierLateral => "pier_lateral",
            ModeClass::PierTorsional => "pier_torsional",
            ModeClass::PierVertical => "pier_vertical",
            ModeClass::Unclassified => "unclassified",
        }
    }
}

/// Energy split of one mode.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct EnergySplit {
    /// Strain energy in the girders, in the piers + foundations, and in the bearings
    /// (relative units).
    pub strain_girder: f64,
    pub strain_pier: f64,
    pub strain_bearing: f64,
    /// Kinetic energy of the girders by direction [vertical, lateral, torsional, longitudinal].
    pub kinetic_girder: [f64; 4],
    /// Kinetic energy of the piers by direction [longitudinal, lateral, torsional, vertical].
    pub kinetic_pier: [f64; 4],
}

/// Share of a mode's strain energy the piers must hold for the mode to count in a pier
/// feature family (see [`EnergySplit::pier_family`]).
pub const PIER_FAMILY_STRAIN_SHARE: f64 = 0.25;

fn argmax(v: &[f64; 4]) -> usize {
    (0..4).max_by(|&a, &b| v[a].total_cmp(&v[b])).unwrap_or(0)
}

impl EnergySplit {
    /// Share of the strain energy held by the piers and foundations (–).
    pub fn pier_strain_share(&self) -> f64 {
        let total = self.strain_girder + self.strain_pier + self.strain_bearing;
        if total > 0.0 {
            self.strain_pier / total
        } else {
            0.0
        }
    }

    /// The pier feature family this mode counts in, if any: when the piers hold at
    /// least [`PIER_FAMILY_STRAIN_SHARE`] of its strain energy, the pier direction with
    /// the most kinetic energy (longitudinal, lateral, torsional; vertical counts in
    /// none). On short stiff piers no mode is pier-dominated, yet the girder sway modes
    /// that bend the piers are what the pier features describe; a mode may so count both
    /// as its (majority) class and in a pier family.
    pub fn pier_family(&self) -> Option<ModeClass> {
        if self.pier_strain_share() < PIER_FAMILY_STRAIN_SHARE {
            return None;
        }
        [
            Some(ModeClass::PierLongitudinal),
            Some(ModeClass::PierLateral),
            Some(ModeClass::PierTorsional),
            None,
        ][argmax(&self.kinetic_pier)]
    }

    /// The class by the rule of the module doc.
    pub fn class(&self) -> ModeClass {
        if self.strain_girder >= self.strain_pier {
            [
                ModeClass::GirderVertical,
                ModeClass::GirderLateral,
                ModeClass::GirderTorsional,
                ModeClass::GirderLongitudinal,
            ][argmax(&self.kinetic_girder)]
        } else {
            [
                ModeClass::PierLongitudinal,
                ModeClass::PierLateral,
                ModeClass::PierTorsional,
                ModeClass::PierVertical,
            ][argmax(&self.kinetic_pier)]
        }
    }
}

/// Local DOF indices of each part, in the order [x–y bending, x–z bending, torsion, axial].
const PART_DOFS: [&[usize]; 4] = [&[1, 5, 7, 11], &[2, 4, 8, 10], &[3, 9], &[0, 6]];

fn quad(a: &element::Mat12, q: &[f64; 12], idx: &[usize]) -> f64 {
    let mut e = 0.0;
    for &i in idx {
        for &j in idx {
            e += q[i] * a[i][j] * q[j];
        }
    }
    e
}

struct CachedElement {
    nodes: [usize; 2],
    axes: [[f64; 3]; 3],
    k: element::Mat12,
    m: element::Mat12,
    part: Part,
}

/// Classifies modes of one frame; element matrices are computed once.
pub struct Classifier<'a> {
    frame: &'a Frame,
    elements: Vec<CachedElement>,
    link_t: Vec<[[f64; 12]; 6]>,
    /// Per pier: [longitudinal, up, transverse] unit vectors.
    pier_axes: Vec<[[f64; 3]; 3]>,
}

impl<'a> Classifier<'a> {
    /// Cache the element matrices of `frame`. Piers have local x up and local y along the
    /// track (see `model`), girders local y up and local z lateral.
    pub fn new(frame: &'a Frame, pier_axes: Vec<[[f64; 3]; 3]>) -> Classifier<'a> {
        let elements = frame
            .elements
            .iter()
            .map(|e| {
                let (l, axes) = frame.element_geometry(e);
                CachedElement {
                    nodes: e.nodes,
                    axes,
                    k: element::local_stiffness(&e.section, l),
                    m: element::local_mass(&e.section, l),
                    part: e.part,
                }
            })
            .collect();
        let link_t = frame
            .links
            .iter()
            .map(|l| frame.link_kinematics(l))
            .collect();
        Classifier {
            frame,
            elements,
            link_t,
            pier_axes,
        }
    }

    /// Energy split of the mode `x` (free-DOF vector).
    pub fn split(&self, dof: &[[Option<usize>; 6]], x: &[f64]) -> EnergySplit {
        let frame = self.frame;
        let mut out = EnergySplit::default();
        for e in &self.elements {
            let q = element::vec_to_local(&Frame::gather(dof, e.nodes, x), &e.axes);
            let strain: f64 = PART_DOFS.iter().map(|p| quad(&e.k, &q, p)).sum();
            let kin = PART_DOFS.map(|p| quad(&e.m, &q, p));
            // Girder: x–y = vertical, x–z = lateral, torsion, axial = longitudinal.
            // Pier (local y along the track): x–y = longitudinal, x–z = lateral,
            // torsion, axial = vertical.
            let (se, ke) = match e.part {
                Part::Girder(_) => (&mut out.strain_girder, &mut out.kinetic_girder),
                Part::Pier(_) => (&mut out.strain_pier, &mut out.kinetic_pier),
            };
            *se += strain;
            for d in 0..4 {
                ke[d] += kin[d];
            }
        }
        for (link, t) in frame.links.iter().zip(&self.link_t) {
            let mut q = [0.0; 12];
            q[..6].copy_from_slice(&Frame::node_values(dof, link.a, x));
            if let Some(b) = link.b {
                q[6..].copy_from_slice(&Frame::node_values(dof, b, x));
            }
            let se: f64 = (0..6)
                .map(|a| {
                    let d: f64 = (0..12).map(|i| t[a][i] * q[i]).sum();
                    link.k[a] * d * d
                })
                .sum();
            match link.part {
                Part::Girder(_) => out.strain_bearing += se,
                Part::Pier(_) => out.strain_pier += se,
            }
        }
        for pm in &frame.masses {
            let Part::Pier(j) = pm.part else { continue };
            let Some(axes) = self.pier_axes.get(j) else {
                continue;
            };
            let v = Frame::node_values(dof, pm.node, x);
            let u = [v[0], v[1], v[2]];
            let th = [v[3], v[4], v[5]];
            let (lon, up, tr) = (axes[0], axes[1], axes[2]);
            let rot_e: f64 = (0..3)
                .map(|a| {
                    (0..3)
                        .map(|b| th[a] * pm.inertia_kg_m2[a][b] * th[b])
                        .sum::<f64>()
                })
                .sum();
            let rv = element::dot(th, up);
            let r_lon = element::dot(th, lon);
            let r_tr = element::dot(th, tr);
            let r_sum = (rv * rv + r_lon * r_lon + r_tr * r_tr).max(1e-300);
            // Translation by axis; rotation about the transverse axis goes with
            // longitudinal sway, about the longitudinal axis with lateral sway.
            out.kinetic_pier[0] +=
                pm.mass_kg * element::dot(u, lon).powi(2) + rot_e * r_tr * r_tr / r_sum;
            out.kinetic_pier[1] +=
                pm.mass_kg * element::dot(u, tr).powi(2) + rot_e * r_lon * r_lon / r_sum;
            out.kinetic_pier[2] += rot_e * rv * rv / r_sum;
            out.kinetic_pier[3] += pm.mass_kg * element::dot(u, up).powi(2);
        }
        out
    }
}
