//! A run streams results.csv: the master's and the study's memory does
//! not grow with the length of the run (the FMUs' own allocations, made
//! by their binaries' allocator, are not counted here).

mod common;
use common::*;
use kitesim::run::{self, FmuCache, Options};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The system allocator, counting the bytes live and their peak.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let now = LIVE.fetch_add(l.size(), Ordering::Relaxed) + l.size();
        PEAK.fetch_max(now, Ordering::Relaxed);
        unsafe { System.alloc(l) }
    }

    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE.fetch_sub(l.size(), Ordering::Relaxed);
        unsafe { System.dealloc(p, l) }
    }
}

#[global_allocator]
static A: Counting = Counting;

#[test]
fn memory_does_not_grow_with_the_run() {
    let (d, a, b) = coupled_pair();
    let sc = pair_scenario(d.path(), &a, &b, "");
    let cache = FmuCache::default();
    // Peak bytes above those live before the run, for `stop` seconds at
    // a row every 0.01 s.
    let peak = |stop: f64| {
        let s = kitesim::scenario::load(&sc, d.path()).unwrap();
        let mut p = run::prepare(s, &cache, Some(stop), Some(0.01)).unwrap();
        p.output_interval = 0.01;
        let before = LIVE.load(Ordering::Relaxed);
        PEAK.store(before, Ordering::Relaxed);
        let opts = Options {
            plots: false,
            ..Options::new(d.path().join("out"))
        };
        run::execute(&p, &opts).unwrap();
        PEAK.load(Ordering::Relaxed) - before
    };
    peak(1.0);
    let (short, long) = (peak(10.0), peak(200.0));
    // 19,000 more rows: 8 bytes a row kept would be 152 KB (and twice that
    // while a vector grows).
    assert!(
        long < short + 16_384,
        "peak {short} bytes over 10 s, {long} bytes over 200 s"
    );
}
