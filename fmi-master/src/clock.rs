//! A cheap clock to attribute the run's wall time to each FMU call.
//!
//! A communication step of a small system takes ~10 us; the master brackets every FMU call
//! with two reads at one communication point in eight, and the observer at
//! every point ([`crate::master`]). `Instant::now` costs ~20-25 ns (vDSO
//! clock_gettime); the time-stamp counter on x86_64 is cheaper on bare
//! metal (~25 ns measured in this VM all the same), and each bracket has
//! the read cost taken off ([`Clock::span`]). The counter
//! runs at a constant rate on every CPU this runs on (`constant_tsc`), and
//! the ticks are converted to seconds with the rate measured over the run
//! against `Instant`, so no frequency is assumed. Elsewhere `Instant` is used.

use std::time::{Duration, Instant};

pub struct Clock {
    start: Instant,
    start_ticks: u64,
    /// Ticks between two back-to-back reads (the least of many): what a
    /// bracket `now() .. now()` holds besides the work it brackets.
    overhead: u64,
}

impl Clock {
    pub fn start() -> Clock {
        let start = Instant::now();
        let mut c = Clock {
            start,
            start_ticks: 0,
            overhead: 0,
        };
        c.overhead = (0..1000)
            .map(|_| {
                let a = c.now();
                c.now().wrapping_sub(a)
            })
            .min()
            .unwrap_or(0);
        c.start_ticks = c.now();
        c
    }

    /// Ticks of the work between two reads `t0` and `t1`: their difference
    /// less the clock's own cost.
    #[inline]
    pub fn span(&self, t0: u64, t1: u64) -> u64 {
        t1.wrapping_sub(t0).saturating_sub(self.overhead)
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
