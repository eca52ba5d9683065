//! Modal analysis of a bridge model: K·φ = ω²·M·φ for all modes (faer dense EVD after
//! Cholesky reduction, `eigen`), selection of the modes below the cut-off (at least
//! `min_modes`), classes (`classify`), monitors and track-level shapes (`shapes`).
//! Damping: modal, the same ratio ζ for every mode (default 2 %, the usual VBI choice
//! for prestressed concrete, docs/references.md §5.2 [K]; 2–5 % is the quoted range).

use crate::assembly::Frame;
use crate::classify::{Classifier, EnergySplit, ModeClass};
use crate::eigen::{self, frequency_hz};
use crate::element::{self, cross, dot};
use crate::geometry::{Centreline, UP, plan, right_of, track_frame};
use crate::model::{BridgeModel, ModelOptions};
use crate::shapes::TrackShapes;
use crate::{BridgeError, BridgeSpec, ModalBasis, ModalSettings, Mode, Monitor, MonitorKind};
use faer::Mat;

/// Knots per girder element for the track-shape splines.
const KNOTS_PER_ELEMENT: usize = 4;

/// A solved bridge: the model, every eigenpair, and what was derived for the track.
pub struct Analysis {
    pub model: BridgeModel,
    pub dof: Vec<[Option<usize>; 6]>,
    /// ω² of all modes, ascending (rad²/s²).
    pub omega2: Vec<f64>,
    /// Mass-normalised mode shapes (columns) over the free DOFs.
    pub phi: Mat<f64>,
    /// Number of modes kept in the basis.
    pub n_selected: usize,
    /// Classes of the selected modes.
    pub classes: Vec<ModeClass>,
    /// Energy splits of the selected modes.
    pub splits: Vec<EnergySplit>,
    /// The basis for the coupled solver.
    pub basis: ModalBasis,
    /// Curve radius at the midspan of the bridge, capped (m).
    pub radius_m: f64,
}

/// Radius written for a tangent (|ρ| below 1/this): a large finite cap (m).
pub const RADIUS_CAP_M: f64 = 1.0e5;

impl Analysis {
    /// Build, solve and post-process.
    pub fn new(
        spec: &BridgeSpec,
        line: &dyn Centreline,
        settings: &ModalSettings,
        opts: &ModelOptions,
    ) -> Result<Analysis, BridgeError> {
        settings.validate()?;
        crate::model::validate(spec, f64::INFINITY)?;
        let model = BridgeModel::build(spec, line, opts)?;
        let asm = model.frame.assemble();
        let sol = eigen::solve_all(&asm.k, &asm.m, opts.parallelism)?;
        let n_all = sol.omega2.len();
        let below = sol
            .omega2
            .iter()
            .filter(|w| frequency_hz(**w) < settings.cutoff_hz)
            .count();
        let n_selected = below.max(settings.min_modes).min(n_all);
        let dof = asm.dof;
        let classifier = Classifier::new(&model.frame, pier_axes(&model));
        let splits: Vec<EnergySplit> = (0..n_selected)
            .map(|j| classifier.split(&dof, &column(&sol.phi, j)))
            .collect();
        let classes: Vec<ModeClass> = splits.iter().map(EnergySplit::class).collect();
        let modes = (0..n_selected)
            .map(|j| Mode {
                frequency_hz: frequency_hz(sol.omega2[j]),
                damping_ratio: settings.damping_ratio,
                class: classes[j],
            })
            .collect();
        let mid = line.at(spec.start_chainage_m + 0.5 * spec.n_spans as f64 * spec.span_m);
        let radius_m = if mid.curvature.abs() > 1.0 / RADIUS_CAP_M {
            1.0 / mid.curvature.abs()
        } else {
            RADIUS_CAP_M
        };
        let mut a = Analysis {
            model,
            dof,
            omega2: sol.omega2,
            phi: sol.phi,
            n_selected,
            classes,
            splits,
            basis: ModalBasis {
                modes,
                monitors: Vec::new(),
                start_chainage_m: spec.start_chainage_m,
                end_chainage_m: spec.start_chainage_m + spec.n_spans as f64 * spec.span_m,
                shapes: TrackShapes::default(),
            },
            radius_m,
        };
        a.basis.monitors = a.monitors(line);
        a.basis.shapes = a.track_shapes(spec, line);
        Ok(a)
    }

    /// Mode `j` over the free DOFs.
    pub fn mode(&self, j: usize) -> Vec<f64> {
        column(&self.phi, j)
    }

    /// Energy split of every mode from `from` on, in ascending order, until `done`
    /// returns true; the classifier is built once.
    pub fn classify_from(&self, from: usize, mut visit: impl FnMut(usize, EnergySplit) -> bool) {
        let classifier = Classifier::new(&self.model.frame, pier_axes(&self.model));
        for j in from..self.omega2.len() {
            if visit(j, classifier.split(&self.dof, &self.mode(j))) {
                return;
            }
        }
    }

    /// The first mode of the pier-lateral family and, for pier `pier`, the ratio of its
    /// transverse modal displacement at the top to that at the ground (seed Table 1's
    /// "modal displacement ratio between pier top and bottom"); `None` without piers or
    /// without such a mode.
    pub fn first_pier_lateral(&self, pier: usize) -> Option<(usize, f64)> {
        let p = self.model.piers.get(pier)?;
        let mut found = None;
        self.classify_from(0, |j, split| {
            let hit = split.pier_family() == Some(crate::ModeClass::PierLateral);
            if hit {
                found = Some(j);
            }
            hit
        });
        let j = found?;
        let transverse = |n: usize| {
            let q = self.node_shape(j, n);
            q[0] * p.transverse[0] + q[2] * p.transverse[2]
        };
        Some((j, transverse(*p.nodes.last()?) / transverse(p.ground_node)))
    }

    /// Nodal values (global `[ux, uy, uz, θx, θy, θz]`) of mode `j` at `node`.
    pub fn node_shape(&self, j: usize, node: usize) -> [f64; 6] {
        self.dof[node].map(|i| i.map_or(0.0, |i| self.phi[(i, j)]))
    }

    fn monitors(&self, line: &dyn Centreline) -> Vec<Monitor> {
        let n = self.n_selected;
        let mut out = Vec::new();
        let horizontal_normal = |s: f64| {
            let p = line.at(s);
            right_of([p.heading.cos(), 0.0, p.heading.sin()])
        };
        for (i, span) in self.model.spans.iter().enumerate() {
            let node = span.nodes[span.nodes.len() / 2];
            let nrm = horizontal_normal(0.5 * (span.chord.s_start + span.chord.s_end));
            let lat = (0..n)
                .map(|j| dot3(&self.node_shape(j, node), nrm))
                .collect();
            let ver = (0..n)
                .map(|j| dot3(&self.node_shape(j, node), UP))
                .collect();
            out.push(Monitor {
                name: format!("span{i}_midspan_lateral"),
                kind: MonitorKind::MidspanLateral,
                index: i,
                shape: lat,
            });
            out.push(Monitor {
                name: format!("span{i}_midspan_vertical"),
                kind: MonitorKind::MidspanVertical,
                index: i,
                shape: ver,
            });
        }
        for (j, pier) in self.model.piers.iter().enumerate() {
            let top = pier.nodes[pier.nodes.len() - 1];
            let nrm = horizontal_normal(pier.s);
            out.push(Monitor {
                name: format!("pier{j}_top_lateral"),
                kind: MonitorKind::PierTopLateral,
                index: j,
                shape: (0..n)
                    .map(|m| dot3(&self.node_shape(m, top), nrm))
                    .collect(),
            });
        }
        out
    }

    /// Track-level shapes (seed eq. 3 rigid arm, eq. 2 frame) at the spline knots.
    fn track_shapes(&self, spec: &BridgeSpec, line: &dyn Centreline) -> TrackShapes {
        let n = self.n_selected;
        let frame = &self.model.frame;
        let h_rail = self.model.rail_above_centroid_m;
        let cols: Vec<Vec<f64>> = (0..n).map(|j| self.mode(j)).collect();
        let mut values = Vec::with_capacity(self.model.spans.len());
        for span in &self.model.spans {
            let ne = span.elements.len();
            let intervals = KNOTS_PER_ELEMENT * ne;
            let le = span.chord.length / ne as f64;
            let mut knots = Vec::with_capacity(intervals + 1);
            for k in 0..=intervals {
                let s = span.chord.s_start + spec.span_m * k as f64 / intervals as f64;
                let p = line.at(s);
                let xi = span.chord.project(plan(&p)).clamp(0.0, span.chord.length);
                let e = ((xi / le) as usize).min(ne - 1);
                let el = &frame.elements[span.elements[e]];
                let (l, r) = frame.element_geometry(el);
                let local_xi = ((xi - e as f64 * le) / l).clamp(0.0, 1.0);
                let c = span.chord.point(xi);
                let arm = [p.x - c[0], h_rail - c[1], p.z - c[2]];
                let [xt, yt, zt] = track_frame(&p);
                let row: Vec<[f64; 3]> = cols
                    .iter()
                    .map(|x| {
                        let qg = Frame::gather(&self.dof, el.nodes, x);
                        let ql = element::vec_to_local(&qg, &r);
                        let (ul, tl) = element::interpolate_local(&ql, l, local_xi);
                        let u = to_global(ul, &r);
                        let th = to_global(tl, &r);
                        let t = cross(th, arm);
                        let up = [u[0] + t[0], u[1] + t[1], u[2] + t[2]];
                        [dot(yt, up), dot(zt, up), dot(xt, th)]
                    })
                    .collect();
                knots.push(row);
            }
            values.push(knots);
        }
        TrackShapes::from_knots(spec.start_chainage_m, spec.span_m, n, &values)
    }
}

fn pier_axes(model: &BridgeModel) -> Vec<[[f64; 3]; 3]> {
    model
        .piers
        .iter()
        .map(|p| [p.longitudinal, UP, p.transverse])
        .collect()
}

fn column(m: &Mat<f64>, j: usize) -> Vec<f64> {
    (0..m.nrows()).map(|i| m[(i, j)]).collect()
}

fn dot3(q: &[f64; 6], d: [f64; 3]) -> f64 {
    q[0] * d[0] + q[1] * d[1] + q[2] * d[2]
}

/// Local 3-vector → global: Rᵀ v.
fn to_global(v: [f64; 3], r: &[[f64; 3]; 3]) -> [f64; 3] {
    let mut g = [0.0; 3];
    for (i, row) in r.iter().enumerate() {
        for c in 0..3 {
            g[c] += row[c] * v[i];
        }
    }
    g
}
