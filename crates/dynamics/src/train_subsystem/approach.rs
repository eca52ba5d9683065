//! The shared approach: a vehicle equal to one ahead of it in the consist takes that
//! one's recorded motion at the end of the rigid approach instead of running the approach
//! itself.
//!
//! Before the bridge the rails are rigid track: the same function of chainage under
//! every wheelset (geometry, cant and irregularity are laid along the line). Two equal
//! vehicles that enter the dynamic window on their own (both start before
//! `dynamic_from_m`, from the same steady-curving equilibrium on smooth track) therefore
//! follow the same motion as a function of chainage; they differ only in where the time
//! grid samples it. So only the first vehicle of each kind that enters the window on its
//! own (the *leader*) runs the approach. It records its state at the three steps around `approach_shared_to_m` (its
//! *template*). A later equal vehicle (a *follower*) waits, reads no rails, until its
//! leading wheelset passes that chainage. It then starts its step from the leader's state
//! at its own start chainage, interpolated linearly between the two recorded samples
//! that bracket it: an error of order (v·h)², the order of Newmark's own error. Its
//! running safety peaks are then the leader's up to there (the same motion), and it
//! integrates itself from then on, onto and over the bridge.
//!
//! The parameter's default (−1e9 m, before every window) leaves every vehicle running
//! its own approach. `simulate` sets it [`crate::settings::SHARED_APPROACH_END_M`] before
//! the bridge. A follower whose leader has no bracketing samples (a master that restored
//! a state from before the leader's recording and skipped it) enters the window from
//! equilibrium as before; [`TrainSubsystem::shared_approach_fallbacks`] counts those.

use super::TrainSubsystem;
use super::state::fresh_stamp;
use crate::vehicle::{Consist, VehicleState};

/// Samples a template keeps: the steps whose leading-wheelset chainage lies in
/// [end − 2·v·h, end + v·h), what a follower's start chainage in [end − v·h, end) needs.
pub(super) const SAMPLES: usize = 3;

/// A leader's recorded states around the end of the shared approach.
#[derive(Debug, Clone)]
pub(super) struct Template {
    /// Chainage of the leader's leading wheelset at each sample (NaN: empty).
    pub at: [f64; SAMPLES],
    pub states: Vec<VehicleState>,
    /// Changes with every recorded sample (the `state` module's stamps).
    pub stamp: u64,
}

impl Template {
    /// No samples yet, shaped as `like`.
    pub(super) fn empty(like: &VehicleState) -> Template {
        Template {
            at: [f64::NAN; SAMPLES],
            states: vec![like.clone(); SAMPLES],
            stamp: fresh_stamp(),
        }
    }

    /// The slot for a sample at chainage `c` (samples `dx` apart): the one already
    /// holding that step, else an empty one, else the farthest behind.
    fn slot_for(&self, c: f64, dx: f64) -> usize {
        let same = self.at.iter().position(|&a| (a - c).abs() < 0.5 * dx);
        let empty = || self.at.iter().position(|a| a.is_nan());
        let oldest = || {
            (0..SAMPLES)
                .min_by(|&i, &j| self.at[i].total_cmp(&self.at[j]))
                .expect("SAMPLES > 0")
        };
        same.or_else(empty).unwrap_or_else(oldest)
    }

    /// The samples bracketing chainage `s` (`at[a] ≤ s < at[b]`, one step apart) and the
    /// weight of `b`.
    fn bracket(&self, s: f64, dx: f64) -> Option<(usize, usize, f64)> {
        let pick = |keep: &dyn Fn(f64) -> bool, better: &dyn Fn(f64, f64) -> bool| {
            (0..SAMPLES)
                .filter(|&k| keep(self.at[k]))
                .reduce(|i, j| if better(self.at[j], self.at[i]) { j } else { i })
        };
        let a = pick(&|c| c <= s, &|x, y| x > y)?;
        let b = pick(&|c| c > s, &|x, y| x < y)?;
        let span = self.at[b] - self.at[a];
        (span < 1.5 * dx).then(|| (a, b, (s - self.at[a]) / span))
    }
}

/// Per vehicle of `consist`, the first vehicle equal to it when that is an earlier one.
pub(super) fn twins(consist: &Consist) -> Vec<Option<usize>> {
    let v = &consist.vehicles;
    (0..v.len())
        .map(|i| v[..i].iter().position(|q| *q == v[i]))
        .collect()
}

/// Per vehicle, the index of its kind's template when its kind has more than one
/// vehicle (kinds numbered in consist order), from [`twins`].
pub(super) fn kinds(twins: &[Option<usize>]) -> Vec<Option<usize>> {
    let mut next = 0;
    let first: Vec<Option<usize>> = (0..twins.len())
        .map(|i| {
            twins.contains(&Some(i)).then(|| {
                next += 1;
                next - 1
            })
        })
        .collect();
    twins
        .iter()
        .enumerate()
        .map(|(i, t)| first[t.unwrap_or(i)])
        .collect()
}

impl TrainSubsystem {
    /// Whether the shared approach is on: it ends inside the line the window integrates.
    fn sharing(&self) -> bool {
        self.shared_to > self.dyn_from
    }

    /// Whether vehicle `i` enters the dynamic window on its own (it starts before it).
    fn enters_window(&self, i: usize) -> bool {
        self.chainage(self.first_ws[i], self.t0) < self.dyn_from
    }

    /// Find each follower's leader: the first vehicle of its kind that enters the window
    /// on its own (module doc). Once the parameters are final (initialisation, restore).
    pub(super) fn find_leaders(&mut self) {
        let n = self.kind.len();
        self.leader = vec![None; n];
        self.is_leader = vec![false; n];
        if !self.sharing() {
            return;
        }
        let own: Vec<bool> = (0..n).map(|i| self.enters_window(i)).collect();
        for i in 0..n {
            let Some(k) = self.kind[i].filter(|_| own[i]) else {
                continue;
            };
            if let Some(l) = (0..i).find(|&j| own[j] && self.kind[j] == Some(k)) {
                self.leader[i] = Some(l);
                self.is_leader[l] = true;
            }
        }
    }

    /// The leader whose template vehicle `i` takes, if it is a follower (module doc;
    /// known once the subsystem is initialised).
    #[inline]
    pub fn leader_of(&self, i: usize) -> Option<usize> {
        self.leader.get(i).copied().flatten()
    }

    /// Chainage of vehicle `i`'s leading wheelset at which it starts to be integrated: the
    /// end of the shared approach for a follower, else the window's start.
    pub(super) fn enters_at(&self, i: usize) -> f64 {
        if self.leader_of(i).is_some() {
            self.shared_to
        } else {
            self.dyn_from
        }
    }

    /// After vehicle `i`'s step to `t_end`: when it is a leader near the end of the
    /// shared approach, record its state (module doc).
    pub(super) fn record_template(&mut self, i: usize) {
        let Some(k) = self.kind[i].filter(|_| self.is_leader[i]) else {
            return;
        };
        let dx = self.speed.m_s() * self.h;
        let c = self.chainage(self.first_ws[i], self.t_end);
        if !(c >= self.shared_to - 2.0 * dx && c < self.shared_to + dx) {
            return;
        }
        let t = &mut self.templates[k];
        let slot = t.slot_for(c, dx);
        t.at[slot] = c;
        t.states[slot].clone_from(&self.vehicles[i].state);
        t.stamp = fresh_stamp();
    }

    /// Put follower `i` (leader `l`) in its leader's state at its own chainage at the
    /// start of the current step; whether the template had the samples for it.
    pub(super) fn take_template(&mut self, i: usize, l: usize) -> bool {
        let Some(k) = self.kind[l] else {
            return false;
        };
        let dx = self.speed.m_s() * self.h;
        let s = self.chainage(self.first_ws[i], self.t);
        let t = &self.templates[k];
        let Some((a, b, w)) = t.bracket(s, dx) else {
            self.shared_fallbacks += 1;
            return false;
        };
        let (sa, sb) = (&t.states[a], &t.states[b]);
        let st = &mut self.vehicles[i].state;
        for ((dst, pa), pb) in st.parts_mut().into_iter().zip(sa.parts()).zip(sb.parts()) {
            for ((x, &ya), &yb) in dst.iter_mut().zip(pa).zip(pb) {
                *x = ya + w * (yb - ya);
            }
        }
        st.peaks = sa.peaks;
        true
    }

    /// How many followers entered the window from equilibrium because their leader's
    /// template lacked the samples (module doc); 0 in a run stepped in order.
    pub fn shared_approach_fallbacks(&self) -> usize {
        self.shared_fallbacks
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_number_the_repeated_vehicles_in_consist_order() {
        // Vehicles A B B A C B: A is kind 0, B kind 1, C (alone) none.
        let twins = [None, None, Some(1), Some(0), None, Some(1)];
        assert_eq!(
            kinds(&twins),
            [Some(0), Some(1), Some(1), Some(0), None, Some(1)]
        );
    }

    #[test]
    fn a_bracket_is_two_samples_one_step_apart_around_the_chainage() {
        let like = VehicleState::at_rest(1, 0, 0);
        let mut t = Template::empty(&like);
        let dx = 0.02;
        for c in [10.0, 10.02, 10.04] {
            let k = t.slot_for(c, dx);
            t.at[k] = c;
        }
        let (a, b, w) = t.bracket(10.025, dx).unwrap();
        assert_eq!((t.at[a], t.at[b]), (10.02, 10.04));
        assert!((w - 0.25).abs() < 1e-9, "{w}");
        assert!(t.bracket(10.05, dx).is_none() && t.bracket(9.99, dx).is_none());
        // A repeated step replaces its own sample; a fourth replaces the oldest.
        assert_eq!(t.at[t.slot_for(10.020_000_1, dx)], 10.02);
        assert_eq!(t.at[t.slot_for(10.06, dx)], 10.0);
    }
}
