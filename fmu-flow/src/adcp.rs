//! The SYNTHETIC ADCP-like record behind the built-in `adcp` profile.
//!
//! The paper's ADCP record (seabed ADCP about 20 miles east of Cape
//! Hatteras, 10-minute profiles, 4 m bins, top 40 m unusable) is not public
//! in a usable form, so the FMU ships a synthetic stand-in with the same
//! layout, written by [`synthetic_csv`] (`cargo run -p fmu-flow --example
//! make_adcp` regenerates `data/flow/adcp_synthetic_hatteras.csv`; a test
//! checks that the committed file is exactly this output). A real ADCP file
//! converted to the same format (see [`crate::profile`]) can replace it.
//!
//! How it is made, at height h above the seabed (site depth [`SITE_DEPTH`]):
//! - mean speed `U(h) = a (1 - exp(-h / delta)) + s h`: a bottom boundary
//!   layer under a weakly sheared current, with `a`, `delta`, `s` fitted so
//!   that U at the kite's mean height `L sin(0.3 rad)` (the paper-era mean
//!   elevation of the figure-8) is the paper's mean flow at the kite:
//!   1.17, 1.26, 1.27 m/s for tether lengths L = 50, 125, 200 m;
//! - a semidiurnal (M2, 12.4206 h) modulation of the speed of +-8 % and of
//!   the heading of +-0.15 rad around 40 deg north of east (the Gulf
//!   Stream's heading off Cape Hatteras), both over exactly four M2 periods
//!   on average;
//! - white measurement noise of 0.03 m/s on the speed of every bin
//!   (ChaCha20, seed 2014), the order of the noise of 10-minute ensembles of
//!   4 m bins;
//! - bins every 4 m from 6 m above the seabed (transducer height plus blank
//!   distance) to 2 m below the surface; bins shallower than 40 m are
//!   written as invalid (empty u and v), as in real ADCP data.

use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;
use std::f64::consts::TAU;
use std::fmt::Write;

/// Water depth of the synthetic site, m (= the FMU's default origin_depth).
pub const SITE_DEPTH: f64 = 200.0;
/// Profiles every 10 minutes.
pub const INTERVAL: f64 = 600.0;
/// Number of profiles: 300 x 10 min, about four M2 periods.
pub const PROFILES: usize = 300;
/// Depth above which bins are invalid (surface reflections), m.
pub const INVALID_ABOVE: f64 = 40.0;
/// Boundary-layer fit: a (m/s), delta (m), s (1/s); see the module docs.
pub const FIT: (f64, f64, f64) = (1.2471, 5.448, 3.887e-4);
const M2_PERIOD: f64 = 12.4206 * 3600.0;

/// Mean speed at height `h` above the seabed, m/s.
pub fn mean_speed(h: f64) -> f64 {
    let (a, delta, s) = FIT;
    a * (1.0 - libm::exp(-h / delta)) + s * h
}

/// Heights of the bin centres above the seabed, m.
pub fn bin_heights() -> Vec<f64> {
    (0..)
        .map(|i| 6.0 + 4.0 * i as f64)
        .take_while(|h| *h <= SITE_DEPTH - 2.0)
        .collect()
}

/// The whole file, header included.
pub fn synthetic_csv() -> String {
    let mut out = String::new();
    for line in HEADER.lines() {
        writeln!(out, "# {line}").unwrap();
    }
    out.push_str("time_s,depth_m,u_mps,v_mps\n");
    let mut rng = ChaCha20Rng::seed_from_u64(2014);
    let heights = bin_heights();
    for p in 0..PROFILES {
        let t = p as f64 * INTERVAL;
        let phase = TAU * t / M2_PERIOD;
        let factor = 1.0 + 0.08 * libm::sin(phase);
        let heading = 40f64.to_radians() + 0.15 * libm::sin(phase + 1.0);
        // Shallowest bin last in height = first in depth: write by depth.
        for &h in heights.iter().rev() {
            let depth = SITE_DEPTH - h;
            let noise = 0.03 * gaussian(&mut rng);
            if depth < INVALID_ABOVE {
                writeln!(out, "{t},{depth},,").unwrap();
                continue;
            }
            let speed = (mean_speed(h) * factor + noise).max(0.0);
            let (u, v) = (speed * libm::cos(heading), speed * libm::sin(heading));
            writeln!(out, "{t},{depth},{u:.4},{v:.4}").unwrap();
        }
    }
    out
}

/// Standard normal deviate (Box-Muller on two 53-bit uniforms).
fn gaussian(rng: &mut ChaCha20Rng) -> f64 {
    let uniform = |r: &mut ChaCha20Rng| ((r.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
    let (a, b) = (uniform(rng), uniform(rng));
    libm::sqrt(-2.0 * libm::log(a)) * libm::cos(TAU * b)
}

const HEADER: &str = "\
SYNTHETIC ADCP-like current record: NOT MEASURED DATA.
Made by fmu-flow/src/adcp.rs (cargo run -p fmu-flow --example make_adcp), as a stand-in for the seabed
ADCP record of the paper (about 20 miles east of Cape Hatteras NC), which is not public in a usable form.
Site depth 200 m (seabed), 10-minute profiles (300), 4 m bins from 6 m above the seabed; bins shallower
than 40 m are invalid (empty u_mps, v_mps) as in real ADCP data (surface reflections).
Speed at height h above the seabed: U(h) = 1.2471 (1 - exp(-h / 5.448)) + 3.887e-4 h m/s, fitted so that
U(L sin 0.3) = 1.17, 1.26, 1.27 m/s for tether lengths L = 50, 125, 200 m (the paper's mean flow at the
kite, seabed deployment); times (1 + 0.08 sin(2 pi t / 12.4206 h)); heading 40 deg north of east
+ 0.15 sin(2 pi t / 12.4206 h + 1) rad; plus Gaussian noise of 0.03 m/s (ChaCha20, seed 2014).
columns: time_s (s since the start of the record), depth_m (below the surface, positive down),
u_mps (east), v_mps (north). Replace this file by a real ADCP record in the same format.";
