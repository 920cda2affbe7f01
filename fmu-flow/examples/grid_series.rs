//! The pyconturb comparison case: a 10 x 10 grid (10 m spacing), u, v, w,
//! 600 s at 10 Hz, with pyconturb's 3001 frequencies (the rfft bins
//! 0, 1/600, ..., 5 Hz; the DC bin carries only the mean, so 3000 spectral
//! lines at k / 600 Hz, k = 1..3000), paper defaults otherwise (T = 0.1,
//! P = Q = 0.1, R_c = 5, U = 1.43 m/s).
//!
//! Prints one JSON object: set-up and series times (s) and the statistics of
//! the generated u, v, w against eq. 8. `fmu-flow/bench/pyconturb_compare.py`
//! runs it next to pyconturb.
//!
//! `cargo run --release -p fmu-flow --example grid_series`
use fmu_flow::grid::{Axis, Grid};
use fmu_flow::spectrum::{sigma_per_speed, Band};
use fmu_flow::turbulence::{Settings, Turbulence};
use std::time::Instant;

const U: f64 = 1.43;
const NT: usize = 6000;
const DT: f64 = 0.1;

fn main() {
    let t_total = NT as f64 * DT;
    let lines = NT / 2;
    let settings = Settings {
        intensity: 0.1,
        band: Band::new(0.5 / t_total, (lines as f64 + 0.5) / t_total, lines).unwrap(),
        p: 0.1,
        q: 0.1,
        decay: 5.0,
        grid: Grid {
            y: Axis::new("y", -45.0, 45.0, 10).unwrap(),
            z: Axis::new("z", 10.0, 100.0, 10).unwrap(),
        },
        seed: 1,
    };
    let u_ref = vec![U; settings.grid.len()];
    let t0 = Instant::now();
    let turb = Turbulence::new(&settings, &u_ref).unwrap();
    let setup = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let series = turb.grid_series(DT, NT);
    let generate = t1.elapsed().as_secs_f64();
    // Variance of each component over all nodes, against eq. 8 and the
    // lines' share of the band variance.
    let sigma = sigma_per_speed(0.1, 0.1, 0.1).map(|s| s * U);
    let share: f64 = settings.band.line_variances().iter().sum();
    let mut var = [0.0; 3];
    for (i, x) in series.chunks_exact(NT).enumerate() {
        let mean = x.iter().sum::<f64>() / NT as f64;
        var[i % 3] += x.iter().map(|v| (U * (v - mean)).powi(2)).sum::<f64>() / NT as f64;
    }
    let n = settings.grid.len() as f64;
    let ratio: Vec<String> = (0..3)
        .map(|c| format!("{:.4}", (var[c] / n).sqrt() / (sigma[c] * share.sqrt())))
        .collect();
    // One realisation's variance spreads by up to sqrt(sum g_k^2) (relative;
    // see tests/turbulence.rs), its std by half that: here the lowest lines,
    // fully coherent over the grid, carry most of the variance.
    let g = settings.band.line_variances();
    let spread = 0.5 * g.iter().map(|g| g * g).sum::<f64>().sqrt() / share;
    println!(
        "{{\"nodes\": {}, \"components\": 3, \"samples\": {NT}, \"lines\": {lines}, \
         \"setup_s\": {setup:.4}, \"series_s\": {generate:.4}, \"total_s\": {:.4}, \
         \"std_over_expected_uvw\": [{}], \"std_relative_spread_one_seed\": {spread:.3}}}",
        settings.grid.len(),
        setup + generate,
        ratio.join(", ")
    );
}
