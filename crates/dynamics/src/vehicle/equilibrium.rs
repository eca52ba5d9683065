//! Static / steady-curving equilibrium of one vehicle on given rails (seed §2.1.2: the
//! run starts from it): K u = F(u), the contact forces (creep, gravitational stiffness,
//! flange) nonlinear in the wheelset's lateral position and yaw, solved by Newton's
//! method with the contact Jacobian by finite differences.

use super::{RailInput, SafetyPeaks, Vehicle};
use crate::DynamicsError;
use crate::contact::WheelsetKinematics;
use crate::linalg::matvec_add;

impl Vehicle {
    /// Equilibrium residual F(u) − K u on rails `still` (into `resid`) and its largest
    /// component (N).
    fn residual(&mut self, still: &[RailInput], resid: &mut [f64]) -> f64 {
        // The wheel-load difference depends on the contact's own lateral force (its roll
        // moment r₀ F_z): converge that small fixed point so the residual is a function
        // of u alone.
        for _ in 0..4 {
            self.update_contact(still, None);
        }
        self.assemble_force(still, false);
        resid.copy_from_slice(&self.force);
        let nf = self.m.nf;
        matvec_add(&self.m.kff.a, nf, nf, &self.state.u, resid, -1.0);
        resid.iter().fold(0.0f64, |m, x| m.max(x.abs()))
    }

    /// Put the vehicle in static / steady-curving equilibrium on rails `rails` (rail
    /// velocities ignored): K u = F(u) by fixed-point iteration on the contact terms.
    pub fn equilibrate(&mut self, rails: &[RailInput]) -> Result<(), DynamicsError> {
        let nf = self.m.nf;
        {
            let st = &mut self.state;
            st.u.fill(0.0);
            st.v.fill(0.0);
            st.a.fill(0.0);
            st.fz.fill(0.0);
            st.my.fill(0.0);
            for (w, r) in rails.iter().enumerate() {
                st.up[2 * w] = r.y;
                st.up[2 * w + 1] = r.roll;
                st.vp[2 * w] = 0.0;
                st.vp[2 * w + 1] = 0.0;
                st.ap[2 * w] = 0.0;
                st.ap[2 * w + 1] = 0.0;
                st.rail_z[w] = r.z;
                st.rail_vz[w] = 0.0;
            }
        }
        let still: Vec<RailInput> = rails
            .iter()
            .map(|r| RailInput {
                vy: 0.0,
                vz: 0.0,
                vroll: 0.0,
                ..*r
            })
            .collect();
        // Newton iteration; tangent = K − (nominal creep + local contact Jacobian by
        // finite differences) on each wheelset's (y, ψ) block.
        let mut converged = false;
        let mut du = vec![0.0; nf];
        let mut resid = vec![0.0; nf];
        let mut norm = self.residual(&still, &mut resid);
        for _ in 0..200 {
            let mut kt = self.m.kff.clone();
            for (w, r) in still.iter().enumerate() {
                let i = self.wheelset_lateral(w);
                let base = WheelsetKinematics {
                    y: self.state.u[i] - r.z,
                    vy: 0.0,
                    psi: self.state.u[i + 1],
                    vpsi: 0.0,
                    roll: r.roll,
                    curvature: r.curvature,
                    speed: self.m.speed,
                };
                let f0 = self.m.contact.forces(&base, self.fyt[w], self.fyd[w]);
                for (col, d) in [(0usize, 1e-7), (1usize, 1e-8)] {
                    let mut kin = base;
                    if col == 0 {
                        kin.y += d
                    } else {
                        kin.psi += d
                    }
                    let f1 = self.m.contact.forces(&kin, self.fyt[w], self.fyd[w]);
                    let dfz = (f1.fz - f0.fz) / d;
                    let dmy = (f1.my - f0.my) / d;
                    kt.add(i, i + col, -(self.m.k_nom[col] + dfz));
                    kt.add(i + 1, i + col, -(self.m.k_nom[2 + col] + dmy));
                }
            }
            let kinv = kt.inverse().ok_or_else(|| {
                DynamicsError::Invalid(format!(
                    "{}: singular tangent in equilibrium",
                    self.params.name
                ))
            })?;
            du.fill(0.0);
            matvec_add(&kinv.a, nf, nf, &resid, &mut du, 1.0);
            // Backtracking line search on the residual (the flange and saturation kinks
            // can make full Newton steps cycle).
            let u0 = self.state.u.clone();
            let mut alpha = 1.0;
            loop {
                for ((u, a), d) in self.state.u.iter_mut().zip(&u0).zip(&du) {
                    *u = a + alpha * d;
                }
                let trial = self.residual(&still, &mut resid);
                if trial <= (1.0 - 1e-4 * alpha) * norm || alpha < 1.0 / 256.0 {
                    norm = trial;
                    break;
                }
                alpha *= 0.5;
            }
            let diff = du.iter().fold(0.0f64, |m, d| m.max(alpha * d.abs()));
            let scale = self.state.u.iter().fold(1e-3f64, |m, u| m.max(u.abs()));
            if diff <= 1e-12 * scale || norm <= 1e-9 * self.m.p0 {
                converged = true;
                break;
            }
        }
        if !converged {
            return Err(DynamicsError::Invalid(format!(
                "{}: steady-curving equilibrium did not converge",
                self.params.name
            )));
        }
        self.update_contact(&still, None);
        // Consistent (zero) accelerations: K u = F at equilibrium.
        self.assemble_force(&still, false);
        let mut r = self.force.clone();
        matvec_add(&self.m.kff.a, nf, nf, &self.state.u, &mut r, -1.0);
        let res = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let fscale = self.m.p0;
        if res > 1e-6 * fscale {
            return Err(DynamicsError::Invalid(format!(
                "{}: equilibrium residual {res} N",
                self.params.name
            )));
        }
        self.state.peaks = SafetyPeaks::default();
        Ok(())
    }
}
