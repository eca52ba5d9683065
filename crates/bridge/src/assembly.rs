//! A generic 3D frame: nodes with 6 DOFs (global `[ux, uy, uz, θx, θy, θz]`), beam
//! elements, massless 6-DOF spring links with rigid arms, point masses and supports;
//! assembly of the global stiffness K and consistent mass M over the free DOFs.
//!
//! Spring links model bearings and foundation springs: a link joins a point P to node A
//! (and node B, or the ground) through rigid arms r = P − X, so the relative motion
//! at P is `(u_A + θ_A × r_A) − (u_B + θ_B × r_B)` (the rigid-arm constraint of seed
//! eq. 3), resolved in the link's own axes where the spring stiffnesses are diagonal.

use crate::element::{self, Mat12, Section};
use faer::Mat;

/// Which part of the structure an element or mass belongs to (for energy bookkeeping).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// Span girder `i`.
    Girder(usize),
    /// Pier `i` (shaft, cap, foundation).
    Pier(usize),
}

/// A beam element between two nodes.
#[derive(Debug, Clone)]
pub struct Element {
    pub nodes: [usize; 2],
    pub section: Section,
    /// Reference vector for the local y axis (global).
    pub y_ref: [f64; 3],
    pub part: Part,
}

/// A massless spring link (bearing, foundation spring).
#[derive(Debug, Clone)]
pub struct Link {
    /// Node on the first side.
    pub a: usize,
    /// Node on the second side, or `None` for the ground.
    pub b: Option<usize>,
    /// Global position of the spring (m).
    pub point: [f64; 3],
    /// Link axes as rows (global unit vectors).
    pub axes: [[f64; 3]; 3],
    /// Translational stiffness along the axes (N/m), then rotational about them (N·m/rad).
    pub k: [f64; 6],
    pub part: Part,
}

/// A lumped mass at a node.
#[derive(Debug, Clone)]
pub struct PointMass {
    pub node: usize,
    /// Mass (kg).
    pub mass_kg: f64,
    /// Rotary inertia tensor in global axes (kg·m²).
    pub inertia_kg_m2: [[f64; 3]; 3],
    pub part: Part,
}

/// The frame model.
#[derive(Debug, Clone, Default)]
pub struct Frame {
    /// Node positions (global, m).
    pub nodes: Vec<[f64; 3]>,
    pub elements: Vec<Element>,
    pub links: Vec<Link>,
    pub masses: Vec<PointMass>,
    /// Fixed DOFs per node (`true` = fixed).
    pub fixed: Vec<[bool; 6]>,
}

/// Assembled matrices over the free DOFs, with the DOF map.
pub struct Assembled {
    pub k: Mat<f64>,
    pub m: Mat<f64>,
    /// Free-DOF index of (node, dof), `None` if fixed.
    pub dof: Vec<[Option<usize>; 6]>,
}

impl Frame {
    /// Add a node and return its index.
    pub fn add_node(&mut self, p: [f64; 3]) -> usize {
        self.nodes.push(p);
        self.fixed.push([false; 6]);
        self.nodes.len() - 1
    }

    /// Number of free DOFs.
    pub fn n_free(&self) -> usize {
        self.fixed.iter().flatten().filter(|f| !**f).count()
    }

    /// The DOF map: free index of every (node, dof).
    pub fn dof_map(&self) -> Vec<[Option<usize>; 6]> {
        let mut next = 0;
        self.fixed
            .iter()
            .map(|f| {
                let mut row = [None; 6];
                for d in 0..6 {
                    if !f[d] {
                        row[d] = Some(next);
                        next += 1;
                    }
                }
                row
            })
            .collect()
    }

    /// Length and local axes of element `e`.
    pub fn element_geometry(&self, e: &Element) -> (f64, [[f64; 3]; 3]) {
        let (p1, p2) = (self.nodes[e.nodes[0]], self.nodes[e.nodes[1]]);
        let l = element::norm(element::sub(p2, p1));
        (l, element::local_axes(p1, p2, e.y_ref))
    }

    /// Assemble K and M.
    pub fn assemble(&self) -> Assembled {
        let dof = self.dof_map();
        let n = self.n_free();
        let mut k = Mat::<f64>::zeros(n, n);
        let mut m = Mat::<f64>::zeros(n, n);
        for e in &self.elements {
            let (l, r) = self.element_geometry(e);
            let idx = element_dofs(&dof, e.nodes);
            scatter(
                &mut k,
                &idx,
                &element::to_global(&element::local_stiffness(&e.section, l), &r),
            );
            scatter(
                &mut m,
                &idx,
                &element::to_global(&element::local_mass(&e.section, l), &r),
            );
        }
        for link in &self.links {
            let (idx, kl) = self.link_matrix(link, &dof);
            scatter(&mut k, &idx, &kl);
        }
        for pm in &self.masses {
            for d in 0..3 {
                if let Some(i) = dof[pm.node][d] {
                    m[(i, i)] += pm.mass_kg;
                }
                for e in 0..3 {
                    if let (Some(i), Some(j)) = (dof[pm.node][3 + d], dof[pm.node][3 + e]) {
                        m[(i, j)] += pm.inertia_kg_m2[d][e];
                    }
                }
            }
        }
        Assembled { k, m, dof }
    }

    /// The 6×12 map from the nodal DOFs of a link's two sides to the relative
    /// displacement and rotation at its point, in link axes.
    pub fn link_kinematics(&self, link: &Link) -> [[f64; 12]; 6] {
        let mut t = [[0.0; 12]; 6];
        let sides: [(Option<usize>, f64); 2] = [(Some(link.a), 1.0), (link.b, -1.0)];
        for (side, (node, sign)) in sides.iter().enumerate() {
            let Some(node) = node else { continue };
            let r = element::sub(link.point, self.nodes[*node]);
            // u_P = u + θ × r = u − [r]× θ
            let rx = [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]];
            for (a, axis) in link.axes.iter().enumerate() {
                for c in 0..3 {
                    t[a][6 * side + c] += sign * axis[c];
                    t[3 + a][6 * side + 3 + c] += sign * axis[c];
                    let arm: f64 = (0..3).map(|j| axis[j] * rx[j][c]).sum();
                    t[a][6 * side + 3 + c] -= sign * arm;
                }
            }
        }
        t
    }

    fn link_matrix(&self, link: &Link, dof: &[[Option<usize>; 6]]) -> ([Option<usize>; 12], Mat12) {
        let t = self.link_kinematics(link);
        let mut kl = [[0.0; 12]; 12];
        for i in 0..12 {
            for j in 0..12 {
                kl[i][j] = (0..6).map(|a| t[a][i] * link.k[a] * t[a][j]).sum();
            }
        }
        let mut idx = [None; 12];
        idx[..6].copy_from_slice(&dof[link.a]);
        if let Some(b) = link.b {
            idx[6..].copy_from_slice(&dof[b]);
        }
        (idx, kl)
    }

    /// Nodal 12-vector of an element (global axes) from a free-DOF vector.
    pub fn gather(dof: &[[Option<usize>; 6]], nodes: [usize; 2], x: &[f64]) -> [f64; 12] {
        let mut q = [0.0; 12];
        for (n, node) in nodes.iter().enumerate() {
            for d in 0..6 {
                if let Some(i) = dof[*node][d] {
                    q[6 * n + d] = x[i];
                }
            }
        }
        q
    }

    /// Nodal 6-vector of one node from a free-DOF vector (0 on fixed DOFs).
    pub fn node_values(dof: &[[Option<usize>; 6]], node: usize, x: &[f64]) -> [f64; 6] {
        let mut q = [0.0; 6];
        for d in 0..6 {
            if let Some(i) = dof[node][d] {
                q[d] = x[i];
            }
        }
        q
    }
}

fn element_dofs(dof: &[[Option<usize>; 6]], nodes: [usize; 2]) -> [Option<usize>; 12] {
    let mut idx = [None; 12];
    idx[..6].copy_from_slice(&dof[nodes[0]]);
    idx[6..].copy_from_slice(&dof[nodes[1]]);
    idx
}

fn scatter(target: &mut Mat<f64>, idx: &[Option<usize>; 12], a: &Mat12) {
    for (i, gi) in idx.iter().enumerate() {
        let Some(gi) = gi else { continue };
        for (j, gj) in idx.iter().enumerate() {
            if let Some(gj) = gj {
                target[(*gi, *gj)] += a[i][j];
            }
        }
    }
}
