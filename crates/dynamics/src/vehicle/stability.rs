//! Hunting stability of one vehicle on straight, level, smooth rigid track: every
//! wheelset displaced laterally by `y0` at rest in the suspension, then the full model
//! (nonlinear creep with saturation, flange contact, wedge friction) run at constant
//! speed; the ratio of the largest wheelset lateral displacement over the last second to
//! `y0` says whether the motion decays (< 1) or settles into a limit cycle (hunting). The
//! critical speed is the lowest speed at which it no longer decays, found by bisection.

use super::{RailInput, Vehicle, VehicleParams};
use crate::DynamicsError;

/// Largest wheelset lateral displacement over the last second of `seconds`, over `y0`.
pub fn lateral_decay(
    p: &VehicleParams,
    speed_m_s: f64,
    y0: f64,
    seconds: f64,
) -> Result<f64, DynamicsError> {
    let h = 1e-3;
    let mut veh = Vehicle::new(p, speed_m_s, h)?;
    let nw = veh.n_wheelsets();
    let rails = vec![RailInput::default(); nw];
    veh.equilibrate(&rails)?;
    for w in 0..nw {
        let i = veh.wheelset_lateral(w);
        veh.state.u[i] = y0;
    }
    let steps = (seconds / h).round() as usize;
    let tail = (1.0 / h).round() as usize;
    let mut peak: f64 = 0.0;
    for k in 0..steps {
        veh.step(&rails);
        if k + tail >= steps {
            for w in 0..nw {
                peak = peak.max(veh.state.u[veh.wheelset_lateral(w)].abs());
            }
        }
    }
    Ok(peak / y0)
}

/// Lowest speed in [lo, hi] (m/s) at which a `y0` disturbance no longer decays within
/// `seconds` (decay ratio ≥ 0.5), to `tol` (m/s); `hi` if it decays up to there.
pub fn critical_speed(
    p: &VehicleParams,
    lo: f64,
    hi: f64,
    y0: f64,
    seconds: f64,
    tol: f64,
) -> Result<f64, DynamicsError> {
    let unstable = |v: f64| lateral_decay(p, v, y0, seconds).map(|r| r >= 0.5);
    if !unstable(hi)? {
        return Ok(hi);
    }
    let (mut a, mut b) = (lo, hi);
    while b - a > tol {
        let m = 0.5 * (a + b);
        if unstable(m)? {
            b = m;
        } else {
            a = m;
        }
    }
    Ok(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_vehicle_is_stable_at_the_campaigns_80_kmh_on_tangent_track() {
        // Reference: the Zhuan 8A bogie's construction speed is 100 km/h and the DF4's
        // maximum speed 100 km/h (docs/references.md §1.1, §1.3): in service both run
        // stably at 80 km/h, the campaign's top speed. A 3 mm disturbance must decay to
        // below half within 20 s.
        for name in ["c62-empty", "c62-loaded", "df4"] {
            let p = VehicleParams::embedded(name).unwrap();
            let r = lateral_decay(&p, 80.0 / 3.6, 3e-3, 20.0).unwrap();
            assert!(r < 0.5, "{name}: decay ratio {r}");
        }
    }

    #[test]
    #[ignore = "prints the critical speeds (a few seconds in release)"]
    fn print_critical_speeds() {
        for name in ["c62-empty", "c62-loaded", "df4"] {
            let p = VehicleParams::embedded(name).unwrap();
            let v = critical_speed(&p, 5.0, 70.0, 3e-3, 20.0, 0.5).unwrap();
            println!("{name}: critical speed {:.1} km/h", 3.6 * v);
        }
    }
}
