//! A cheap clock to attribute the run's wall time to each FMU call.
//!
//! A step of the kite system is ~10 us and the master reads the clock about
//! 15 times per step (around every get/set batch and doStep). `Instant::now`
//! costs ~20-25 ns (vDSO clock_gettime), which alone would be 3-4 % of a step
//! and count as master time. On x86_64 the time-stamp counter costs a few ns;
//! it runs at a constant rate on every CPU this runs on (`constant_tsc`), and
//! the ticks are converted to seconds with the rate measured over the run
//! against `Instant`, so no frequency is assumed. Elsewhere `Instant` is used.

use std::time::{Duration, Instant};

pub struct Clock {
    start: Instant,
    start_ticks: u64,
}

impl Clock {
    pub fn start() -> Clock {
        let start = Instant::now();
        let mut c = Clock {
            start,
            start_ticks: 0,
        };
        c.start_ticks = c.now();
        c
    }

    /// Ticks since an arbitrary origin; only differences mean anything.
    #[inline]
    pub fn now(&self) -> u64 {
        #[cfg(target_arch = "x86_64")]
        {
            // SAFETY: RDTSC exists on every x86_64 CPU and has no
            // preconditions.
            unsafe { core::arch::x86_64::_rdtsc() }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            self.start.elapsed().as_nanos() as u64
        }
    }

    /// Wall time since `start`, and a converter of tick counts to durations
    /// at the rate measured over that time.
    pub fn finish(&self) -> (Duration, impl Fn(u64) -> Duration) {
        let ticks = self.now().wrapping_sub(self.start_ticks).max(1) as f64;
        let wall = self.start.elapsed();
        let seconds_per_tick = wall.as_secs_f64() / ticks;
        (wall, move |t: u64| {
            Duration::from_secs_f64(t as f64 * seconds_per_tick)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_convert_to_the_wall_time_they_span() {
        let c = Clock::start();
        let a = c.now();
        std::thread::sleep(Duration::from_millis(30));
        let b = c.now();
        let (wall, to_duration) = c.finish();
        let span = to_duration(b - a).as_secs_f64();
        assert!(
            span >= 0.029 && span <= wall.as_secs_f64() + 1e-6,
            "{span} of {wall:?}"
        );
    }
}
