//! Hunting stability of one vehicle on straight, level, smooth rigid track: every
//! wheelset displaced laterally by `y0` at rest in the suspension, then the full model
//! (nonlinear creep with saturation, flange contact, wedge friction) run at constant
//! speed; the ratio of the largest wheelset lateral displacement over the last second to
//! `y0` says whether the motion decays (< 1) or settles into a limit cycle (hunting). The
//! critical speed is the lowest speed at which it no longer decays, found by bisection.

use super::{RailInput, Vehicle, VehicleParams};
use crate::DynamicsError;

/// Time step of the stability runs (s): the coupled runs' default.
const STEP_S: f64 = 1e-3;

/// Vehicle `p` at `speed_m_s` in equilibrium on straight, level, smooth rigid rails, and
/// those rails.
fn on_tangent_track(
    p: &VehicleParams,
    speed_m_s: f64,
) -> Result<(Vehicle, Vec<RailInput>), DynamicsError> {
    let mut veh = Vehicle::new(p, speed_m_s, STEP_S)?;
    let rails = vec![RailInput::default(); veh.n_wheelsets()];
    veh.equilibrate(&rails)?;
    Ok((veh, rails))
}

/// Largest wheelset lateral displacement over the last second of `seconds`, over `y0`.
pub fn lateral_decay(
    p: &VehicleParams,
    speed_m_s: f64,
    y0: f64,
    seconds: f64,
) -> Result<f64, DynamicsError> {
    let (mut veh, rails) = on_tangent_track(p, speed_m_s)?;
    let (h, nw) = (STEP_S, veh.n_wheelsets());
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

/// Frequency (Hz) of the leading wheelset's lateral motion over the last `tail_s` of a
/// `seconds` run at `speed_m_s` from a `y0` disturbance, from its zero crossings (the
/// hunting frequency when the run settles into a limit cycle); `None` below two crossings.
pub fn lateral_frequency_hz(
    p: &VehicleParams,
    speed_m_s: f64,
    y0: f64,
    seconds: f64,
    tail_s: f64,
) -> Result<Option<f64>, DynamicsError> {
    let (mut veh, rails) = on_tangent_track(p, speed_m_s)?;
    let h = STEP_S;
    let i = veh.wheelset_lateral(0);
    let y_eq = veh.state.u[i];
    veh.state.u[i] = y_eq + y0;
    let steps = (seconds / h).round() as usize;
    let from = steps.saturating_sub((tail_s / h).round() as usize);
    let (mut last, mut crossings) = (f64::NAN, Vec::new());
    for k in 0..steps {
        veh.step(&rails);
        let y = veh.state.u[i] - y_eq;
        if k >= from && last.is_finite() && last < 0.0 && y >= 0.0 {
            crossings.push(k as f64 * h + h * last / (last - y));
        }
        last = y;
    }
    Ok((crossings.len() >= 2)
        .then(|| (crossings.len() - 1) as f64 / (crossings[crossings.len() - 1] - crossings[0])))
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
    fn loaded_c62_and_df4_are_stable_at_the_campaigns_80_kmh_on_tangent_track() {
        // Reference: the Zhuan 8A bogie's construction speed is 100 km/h and the DF4's
        // maximum speed 100 km/h (docs/references.md §1.1, §1.3): loaded wagons and the
        // locomotive run stably at 80 km/h, the campaign's top speed. A 3 mm disturbance
        // must decay to below half within 20 s.
        for name in ["c62-loaded", "df4"] {
            let p = VehicleParams::embedded(name).unwrap();
            let r = lateral_decay(&p, 80.0 / 3.6, 3e-3, 20.0).unwrap();
            assert!(r < 0.5, "{name}: decay ratio {r}");
        }
    }

    #[test]
    fn empty_c62_hunts_from_the_published_onset_zhai_wang_chen_2008_tol_10_percent() {
        // Reference (docs/references.md §1.5): an empty wagon on Zhuan 8A bogies hunts
        // strongly on straight track at 75 km/h in a field test, and a nonlinear model of
        // it gives a critical speed of 78 km/h (Zhai, Wang, Chen 2008). Tolerance 10 % on
        // 78 km/h. The wheel conicity is not independent of this figure: it is the middle
        // of the LM worn tread's 0.1–0.2 range, where the onset comes out (with 0.1 it is
        // 94 km/h), so this test guards that choice; the hunting frequency (below) is the
        // independent check.
        let p = VehicleParams::embedded("c62-empty").unwrap();
        let v = 3.6 * critical_speed(&p, 5.0, 70.0, 3e-3, 20.0, 0.5).unwrap();
        assert!((v - 78.0).abs() <= 0.1 * 78.0, "critical speed {v} km/h");
        // Stable below the onset, hunting above it (60 km/h, 85 km/h).
        assert!(lateral_decay(&p, 60.0 / 3.6, 3e-3, 20.0).unwrap() < 0.5);
        assert!(lateral_decay(&p, 85.0 / 3.6, 3e-3, 20.0).unwrap() >= 0.5);
    }

    #[test]
    fn empty_c62_hunting_frequency_against_the_field_test_tol_25_percent() {
        // Reference: the field test's carbody hunting frequency, 2.69 Hz at 75 km/h
        // (wavelength 7.7 m; Zhai, Wang, Chen 2008, docs/references.md §1.5). Our limit
        // cycle just above the onset runs at 2.1 Hz: 21 % low (the model's kinematic
        // wavelength is longer; a worn profile's conicity rises at small amplitudes, which
        // the constant equivalent conicity does not have). Tolerance 25 %, stated as the
        // model's known error, not a target.
        let p = VehicleParams::embedded("c62-empty").unwrap();
        let f = lateral_frequency_hz(&p, 80.0 / 3.6, 3e-3, 20.0, 5.0)
            .unwrap()
            .expect("a limit cycle at 80 km/h");
        assert!((f - 2.69).abs() <= 0.25 * 2.69, "hunting frequency {f} Hz");
    }

    #[test]
    #[ignore = "prints the critical speeds (a few seconds in release)"]
    fn print_critical_speeds() {
        for name in ["c62-empty", "c62-loaded", "df4"] {
            let p = VehicleParams::embedded(name).unwrap();
            let v = critical_speed(&p, 5.0, 70.0, 3e-3, 20.0, 0.5).unwrap();
            let f = lateral_frequency_hz(&p, v + 0.5, 3e-3, 20.0, 5.0).unwrap();
            println!(
                "{name}: critical speed {:.1} km/h, limit cycle {f:?} Hz",
                3.6 * v
            );
        }
    }
}
