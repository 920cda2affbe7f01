//! Lap detection on the path variable `s*` in [0, 1).
//!
//! `s*` wraps from just below 1 to just above 0 once per lap. The tracker
//! unwraps it (each change is taken the short way round the unit circle)
//! and counts a lap when the unwrapped value first reaches the next
//! integer. A kite that drifts back over `s = 0` and forward again does not
//! count twice, and the lap index only ever grows.
//!
//! A lap is *valid* (its statistics may tune the spooling controller) only
//! if it was flown in full: the first, partial lap is not, nor a lap during
//! which `s*` jumped (a global relocation or a change larger than
//! `max_jump` between two samples: the kite was lost).

use crate::geometry::wrap_half;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LapTracker {
    s_prev: f64,
    unwrapped: f64,
    next_boundary: f64,
    /// Laps completed so far.
    pub laps: i32,
    valid: bool,
}

/// What one sample of `s*` did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LapStep {
    /// `s*` at the previous sample (the region the elapsed time belongs to).
    pub s_prev: f64,
    /// Signed progress since the previous sample.
    pub ds: f64,
    /// `Some(valid)` when a lap ended at this sample.
    pub completed: Option<bool>,
}

impl LapTracker {
    /// Start at `s0`; the lap in progress is partial, hence invalid.
    pub fn new(s0: f64) -> Self {
        LapTracker {
            s_prev: s0,
            unwrapped: s0,
            next_boundary: s0.floor() + 1.0,
            laps: 0,
            valid: false,
        }
    }

    /// Feed the next `s*`; `relocated`: it came from a global search.
    pub fn update(&mut self, s: f64, relocated: bool, max_jump: f64) -> LapStep {
        let ds = wrap_half(s - self.s_prev);
        let step = LapStep {
            s_prev: self.s_prev,
            ds,
            completed: None,
        };
        if relocated || ds.abs() > max_jump {
            self.valid = false;
        }
        self.unwrapped += ds;
        self.s_prev = s;
        if self.unwrapped >= self.next_boundary {
            let valid = self.valid;
            self.laps += 1;
            self.next_boundary = self.unwrapped.floor() + 1.0;
            self.valid = true;
            return LapStep {
                completed: Some(valid),
                ..step
            };
        }
        step
    }

    /// Mark the lap in progress as unusable (e.g. while in safe mode).
    pub fn invalidate(&mut self) {
        self.valid = false;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(t: &mut LapTracker, s: impl IntoIterator<Item = f64>) -> Vec<bool> {
        s.into_iter()
            .filter_map(|s| {
                t.update(crate::geometry::wrap_unit(s), false, 0.05)
                    .completed
            })
            .collect()
    }

    #[test]
    fn counts_wraps_once_and_the_first_lap_is_partial() {
        let mut t = LapTracker::new(0.6);
        let laps = run(&mut t, (1..=2405).map(|i| 0.6 + i as f64 * 0.001));
        // 0.6 -> 3.0: crosses 1, 2 and 3.
        assert_eq!(laps, vec![false, true, true]);
        assert_eq!(t.laps, 3);
    }

    #[test]
    fn dithering_across_the_wrap_counts_once() {
        let mut t = LapTracker::new(0.99);
        let path = [0.995, 0.001, 0.998, 0.999, 0.002, 0.997, 0.004, 0.01];
        assert_eq!(run(&mut t, path).len(), 1);
        assert_eq!(t.laps, 1);
    }

    #[test]
    fn a_jump_invalidates_the_lap_in_progress() {
        let mut t = LapTracker::new(0.0);
        run(&mut t, (1..=1050).map(|i| i as f64 * 0.001)); // lap 1 (partial)
        t.update(0.35, false, 0.05); // jump of 0.3
        let laps = run(&mut t, (351..=2050).map(|i| i as f64 * 0.001));
        assert_eq!(laps, vec![false, true]);
    }
}
