//! Generated track irregularity samples shared between runs: a study runs every bridge at
//! five speeds over the same sample, and generating a 9 km class-5 sample (three FFTs of
//! 2^18 points) costs about as much as a tenth of a run. The cache returns the sample of
//! exactly equal [`IrregularityParams`] if it holds one, else generates and keeps it
//! (bounded, oldest dropped first). Results are bit-identical with or without it.
//!
//! The origin (`IrregularityParams::origin_m`) only places a sample on the route, so the
//! cache keys on the parameters read from chainage 0 and hands out a shifted view of the
//! shared grid: a campaign that lays one realisation before every bridge generates it once.

use std::sync::{Arc, Mutex};

use curvebridge_track::{Irregularity, IrregularityParams, TrackError};

/// A bounded, thread-safe store of generated samples keyed by their parameters.
#[derive(Debug)]
pub struct IrregularityCache {
    capacity: usize,
    samples: Mutex<Vec<Arc<Irregularity>>>,
}

impl IrregularityCache {
    /// A cache holding at most `capacity` samples (at least 1).
    pub fn new(capacity: usize) -> IrregularityCache {
        IrregularityCache {
            capacity: capacity.max(1),
            samples: Mutex::new(Vec::new()),
        }
    }

    /// The sample for `p`: shared if held, else generated (outside the lock) and kept.
    pub fn get(&self, p: &IrregularityParams) -> Result<Arc<Irregularity>, TrackError> {
        p.validate()?;
        let key = p.at_route_origin();
        let placed = |s: Arc<Irregularity>| {
            if p.origin_m == 0.0 {
                s
            } else {
                Arc::new(s.with_origin(p.origin_m))
            }
        };
        let find = |v: &Vec<Arc<Irregularity>>| {
            v.iter()
                .find(|s| s.params().as_ref() == Some(&key))
                .cloned()
        };
        if let Some(s) = find(&self.lock()) {
            return Ok(placed(s));
        }
        let fresh = Arc::new(Irregularity::generate(&key)?);
        let mut v = self.lock();
        if let Some(s) = find(&v) {
            return Ok(placed(s)); // another thread made it meanwhile
        }
        if v.len() >= self.capacity {
            v.remove(0);
        }
        v.push(fresh.clone());
        Ok(placed(fresh))
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<Arc<Irregularity>>> {
        // A panic while holding the lock leaves a valid Vec: keep using it.
        self.samples.lock().unwrap_or_else(|e| e.into_inner())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_params_share_one_sample_and_others_get_their_own() {
        let c = IrregularityCache::new(2);
        let p = IrregularityParams::fra(5, 500.0, 7);
        let a = c.get(&p).unwrap();
        let b = c.get(&p).unwrap();
        assert!(Arc::ptr_eq(&a, &b));
        let q = IrregularityParams::fra(5, 500.0, 8);
        let d = c.get(&q).unwrap();
        assert!(!Arc::ptr_eq(&a, &d));
        // Same values as a fresh generation (bit for bit).
        let fresh = Irregularity::generate(&p).unwrap();
        assert_eq!(fresh.at_and_slope(123.4), a.at_and_slope(123.4));
        // An origin shifts a view of the same grid: read at s it is the sample at s − origin.
        let shifted = c
            .get(&IrregularityParams {
                origin_m: 250.0,
                ..p.clone()
            })
            .unwrap();
        assert_eq!(
            shifted.at_and_slope(373.5),
            fresh.at_and_slope(123.5),
            "origin 250 m: read at 373.5 m = the sample at 123.5 m"
        );
        assert!(
            Arc::ptr_eq(&a, &c.get(&p).unwrap()),
            "no new grid for a shift"
        );
        // Capacity 2: a third sample evicts the oldest.
        c.get(&IrregularityParams::fra(5, 500.0, 9)).unwrap();
        assert!(!Arc::ptr_eq(&a, &c.get(&p).unwrap()));
    }
}
