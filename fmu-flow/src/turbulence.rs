//! The high-frequency turbulence of the paper's eq. 10-13 on the inlet-plane
//! grid, after Pyakurel et al. (2017) (the Veers method of wind engineering).
//!
//! For every spectral line k (frequency `f_k`, see [`crate::spectrum`]) and
//! every component m in (u, v, w):
//!
//! - eq. 10: the cross-spectral matrix `S^m_ij(f_k) = 2 C_ij(f_k) G_m(f_k) df`,
//!   with `C` the coherence of eq. 9 ([`crate::coherence`]). Because `sigma_m`
//!   and so `G_m` scale with each node's mean speed, the cross spectrum is
//!   `S_ij = 2 C_ij sqrt(G_i G_j) df`, which factors as
//!   `D C D` with `D = diag(sqrt(2 G_i df))`;
//! - eq. 11: its Cholesky factor `H = D L` with `L L^T = C` (nalgebra's
//!   Cholesky, one factorisation per line shared by u, v and w since they
//!   have the same coherence);
//! - eq. 12: `m*_kj = sum_{l <= j} H_jl exp(i theta^m_kl)` with independent
//!   phases `theta^m_kl` uniform in [0, 2 pi) for each component, line and
//!   node. (The paper prints `H_lj`; with H lower triangular as eq. 11 builds
//!   it, the sum over `l <= j` needs `H_jl`.) The authors' code took w's
//!   phases from v's; here every component has its own;
//! - eq. 13: `m_j(t) = sum_k |m*_kj| sin(2 pi f_k t + arg m*_kj)`, evaluated
//!   as `sum_k Re(m*_kj) sin(2 pi f_k t) + Im(m*_kj) cos(2 pi f_k t)`.
//!
//! With random phases, `E|m*_kj|^2 = S_jj = 2 G_j(f_k) df`, so node j's
//! variance is `sum_k G_j(f_k) df` (the band variance `sigma_m^2` up to the
//! midpoint-rule error) and the covariance between nodes i and j is
//! `sum_k C_ij(f_k) G(f_k) df`.
//!
//! The coefficients are stored per unit of mean speed (`sigma_m / U`): the
//! caller multiplies the interpolated field by the current low-frequency
//! speed at the query point (see the crate documentation). The field is a
//! pure function of (settings, reference speeds, t): no time stepping.
//!
//! Phases come from ChaCha20 (`rand_chacha`, a portable generator with a
//! stable stream) seeded with `turbulence.seed` sign-extended to 64 bits;
//! each phase is `2 pi (next_u64 >> 11) 2^-53`, drawn line by line, then
//! component u, v, w, then node in grid order. Sines and exponentials use
//! the `libm` crate (pure Rust, the same bits on every platform), so the
//! same seed gives the same field to the last bit on every master.

use crate::coherence::decay_rate;
use crate::grid::Grid;
use crate::spectrum::{sigma_per_speed, Band};
use nalgebra::DMatrix;
use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// Memory the set-up may use (coherence matrices, factor and coefficients).
pub const MEMORY_LIMIT_BYTES: f64 = 1024.0 * 1024.0 * 1024.0;

/// Everything the turbulence depends on besides the mean speeds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    /// T of eq. 7-8.
    pub intensity: f64,
    pub band: Band,
    /// sigma_v / sigma_u and sigma_w / sigma_u of eq. 8.
    pub p: f64,
    pub q: f64,
    /// R_c of eq. 9.
    pub decay: f64,
    pub grid: Grid,
    pub seed: i32,
}

/// The generated field.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Turbulence {
    pub grid: Grid,
    /// Line frequencies, Hz.
    pub freqs: Vec<f64>,
    /// Per node, per component, per line: the coefficients of
    /// `sin(2 pi f_k t)` and `cos(2 pi f_k t)`, in m/s per m/s of mean speed.
    coef: Vec<f64>,
}

/// Bytes the set-up of `n` nodes and `lines` lines needs.
pub fn memory_bytes(n: usize, lines: usize) -> f64 {
    let (n, lines) = (n as f64, lines as f64);
    // Dense matrix for the factorisation, three packed triangles (rates,
    // ratio, running coherence), phase and product columns, coefficients.
    8.0 * (n * n + 1.5 * n * (n + 1.0) + 12.0 * n + 6.0 * n * lines)
}

impl Turbulence {
    /// Generate the field for `s` with node mean speeds `u_ref` (m/s, one per
    /// grid node, from the low-frequency profile at the nodes' depths).
    pub fn new(s: &Settings, u_ref: &[f64]) -> Result<Self, String> {
        let n = s.grid.len();
        assert_eq!(u_ref.len(), n, "one mean speed per node");
        let lines = s.band.n;
        let need = memory_bytes(n, lines);
        if need > MEMORY_LIMIT_BYTES {
            return Err(format!(
                "turbulence: {} x {} nodes and {lines} frequencies need {:.0} MiB, above the limit of {:.0} MiB; \
                 use fewer nodes (turbulence.ny, turbulence.nz) or frequencies (turbulence.n_frequencies)",
                s.grid.y.n,
                s.grid.z.n,
                need / 1048576.0,
                MEMORY_LIMIT_BYTES / 1048576.0
            ));
        }
        let freqs = s.band.frequencies();
        let amp: Vec<f64> = s
            .band
            .line_variances()
            .iter()
            .map(|v| (2.0 * v).sqrt())
            .collect();
        let sigma = sigma_per_speed(s.intensity, s.p, s.q);
        let mut coh = Coherence::new(s, u_ref, freqs[0]);
        let mut rng = ChaCha20Rng::seed_from_u64(s.seed as i64 as u64);
        let mut mat = DMatrix::<f64>::zeros(n, n);
        let mut phases = DMatrix::<f64>::zeros(n, 6);
        let mut prod = DMatrix::<f64>::zeros(n, 6);
        let mut coef = vec![0.0; n * 6 * lines];
        for k in 0..lines {
            draw_phases(&mut rng, &mut phases);
            if coh.is_identity() {
                // Every off-diagonal entry is 0: L = I exactly, so L * phases
                // = phases (the result the factorisation would give, bit for bit).
                prod.copy_from(&phases);
            } else {
                coh.fill_lower(&mut mat);
                let chol =
                    nalgebra::Cholesky::new(mat).ok_or_else(|| not_positive(s, freqs[k], k))?;
                let l = chol.unpack();
                l.mul_to(&phases, &mut prod);
                mat = l;
            }
            store_line(&mut coef, &prod, k, lines, amp[k], &sigma);
            coh.next_line();
        }
        Ok(Turbulence {
            grid: s.grid.clone(),
            freqs,
            coef,
        })
    }

    /// Number of spectral lines.
    pub fn lines(&self) -> usize {
        self.freqs.len()
    }

    /// `[sin(2 pi f_k t), cos(2 pi f_k t)]` for every line, interleaved, into
    /// `out` (length `2 * lines`). The phase is reduced to one period before
    /// the sine so that large times keep their accuracy.
    pub fn phasors(&self, t: f64, out: &mut [f64]) {
        for (k, &f) in self.freqs.iter().enumerate() {
            let cycles = f * t;
            let (s, c) = libm::sincos(TAU * (cycles - cycles.floor()));
            out[2 * k] = s;
            out[2 * k + 1] = c;
        }
    }

    /// Fluctuation (u, v, w) at node `j` per unit mean speed, from phasors
    /// of [`Self::phasors`].
    pub fn node(&self, j: usize, phasors: &[f64]) -> [f64; 3] {
        let w = 2 * self.lines();
        let c = &self.coef[j * 3 * w..(j + 1) * 3 * w];
        [
            dot(&c[..w], phasors),
            dot(&c[w..2 * w], phasors),
            dot(&c[2 * w..], phasors),
        ]
    }

    /// The field at every node at times `i dt`, i = 0..m, as
    /// `[node][component][time]` (per unit mean speed). When every line is a
    /// harmonic of `1 / (m dt)` below the Nyquist frequency this is an inverse
    /// real FFT (the same sums as eq. 13, to rounding); otherwise eq. 13 is
    /// summed directly.
    pub fn grid_series(&self, dt: f64, m: usize) -> Vec<f64> {
        match self.harmonics(dt, m) {
            Some(q) => self.series_fft(&q, m),
            None => self.series_direct(dt, m),
        }
    }

    /// FFT bin of every line, if all are harmonics of `1 / (m dt)` in 1..=m/2.
    fn harmonics(&self, dt: f64, m: usize) -> Option<Vec<usize>> {
        self.freqs
            .iter()
            .map(|&f| {
                let q = f * dt * m as f64;
                let r = q.round();
                ((q - r).abs() < 1e-9 * q.max(1.0) && r >= 1.0 && r <= (m / 2) as f64)
                    .then_some(r as usize)
            })
            .collect()
    }

    fn series_fft(&self, bins: &[usize], m: usize) -> Vec<f64> {
        use realfft::num_complex::Complex;
        let mut planner = realfft::RealFftPlanner::<f64>::new();
        let inverse = planner.plan_fft_inverse(m);
        let mut spec = inverse.make_input_vec();
        let mut scratch = inverse.make_scratch_vec();
        let w = 2 * self.lines();
        let mut out = vec![0.0; self.grid.len() * 3 * m];
        for (series, c) in out.chunks_exact_mut(m).zip(self.coef.chunks_exact(w)) {
            spec.iter_mut().for_each(|x| *x = Complex::new(0.0, 0.0));
            for (k, &q) in bins.iter().enumerate() {
                let (re, im) = (c[2 * k], c[2 * k + 1]);
                // x_n = sum X_q e^{i 2 pi q n / m} over the Hermitian
                // spectrum: each 0 < q < m/2 counts twice, Nyquist once
                // (where the sine vanishes at the samples).
                spec[q] = if 2 * q == m {
                    Complex::new(im, 0.0)
                } else {
                    Complex::new(0.5 * im, -0.5 * re)
                };
            }
            inverse
                .process_with_scratch(&mut spec, series, &mut scratch)
                .expect("spectrum of the right length with real DC and Nyquist bins");
        }
        out
    }

    fn series_direct(&self, dt: f64, m: usize) -> Vec<f64> {
        let n = self.grid.len();
        let mut out = vec![0.0; n * 3 * m];
        let mut ph = vec![0.0; 2 * self.lines()];
        for i in 0..m {
            self.phasors(i as f64 * dt, &mut ph);
            for j in 0..n {
                let v = self.node(j, &ph);
                for (c, x) in v.iter().enumerate() {
                    out[(j * 3 + c) * m + i] = *x;
                }
            }
        }
        out
    }
}

/// The coherence matrix of eq. 9 line after line. With equally spaced
/// lines, `C_ij(f_k + df) = C_ij(f_k) exp(-rate_ij df)`: one product per
/// entry and line instead of one exponential. Entries below 1e-18 are set
/// to 0: next to the unit diagonal they change the factor and the field by
/// less than one rounding of the diagonal (1.1e-16), and kept they would
/// cascade into subnormal numbers inside the factorisation, which made the
/// default set-up six times slower.
struct Coherence {
    n: usize,
    /// Packed lower triangle (column-major, diagonal included).
    current: Vec<f64>,
    ratio: Vec<f64>,
}

impl Coherence {
    fn new(s: &Settings, u_ref: &[f64], f0: f64) -> Self {
        let n = s.grid.len();
        let df = s.band.df();
        let mut current = Vec::with_capacity(n * (n + 1) / 2);
        let mut ratio = Vec::with_capacity(n * (n + 1) / 2);
        for j in 0..n {
            for i in j..n {
                let rate = decay_rate(s.decay, s.grid.distance(i, j), 0.5 * (u_ref[i] + u_ref[j]));
                current.push(flush(libm::exp(-rate * f0)));
                ratio.push(libm::exp(-rate * df));
            }
        }
        Coherence { n, current, ratio }
    }

    fn fill_lower(&self, mat: &mut DMatrix<f64>) {
        let mut p = 0;
        for j in 0..self.n {
            let col = &mut mat.as_mut_slice()[j * self.n..(j + 1) * self.n];
            let len = self.n - j;
            col[j..].copy_from_slice(&self.current[p..p + len]);
            p += len;
        }
    }

    fn next_line(&mut self) {
        for (c, r) in self.current.iter_mut().zip(&self.ratio) {
            *c = flush(*c * r);
        }
    }

    /// True when every off-diagonal entry is 0 (coherence decays with f, so
    /// the high lines of a coarse grid are uncorrelated to double precision).
    fn is_identity(&self) -> bool {
        let mut p = 0;
        for j in 0..self.n {
            let len = self.n - j;
            if self.current[p + 1..p + len].iter().any(|&c| c != 0.0) {
                return false;
            }
            p += len;
        }
        true
    }
}

fn flush(x: f64) -> f64 {
    if x < 1e-18 {
        0.0
    } else {
        x
    }
}

fn not_positive(s: &Settings, f: f64, k: usize) -> String {
    format!(
        "turbulence: the coherence matrix of eq. 9 at f = {f:.6} Hz (line {} of {}) is not positive \
         definite for the {} x {} grid (node spacing dy = {} m, dz = {} m): the nodes are too close \
         for this frequency and turbulence.coherence_decay = {}, or their mean speeds differ too \
         much; use fewer nodes or a wider grid",
        k + 1,
        s.band.n,
        s.grid.y.n,
        s.grid.z.n,
        s.grid.y.step,
        s.grid.z.step,
        s.decay
    )
}

/// Columns (cos theta, sin theta) for u, v, w; one phase per node.
fn draw_phases(rng: &mut ChaCha20Rng, phases: &mut DMatrix<f64>) {
    let n = phases.nrows();
    for m in 0..3 {
        for l in 0..n {
            let theta = TAU * ((rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64));
            let (s, c) = libm::sincos(theta);
            phases[(l, 2 * m)] = c;
            phases[(l, 2 * m + 1)] = s;
        }
    }
}

/// Write line k's coefficients: `Re m*` (of the sine) and `Im m*` (of the
/// cosine), scaled by the line amplitude and sigma_m / U.
fn store_line(
    coef: &mut [f64],
    prod: &DMatrix<f64>,
    k: usize,
    lines: usize,
    amp: f64,
    sigma: &[f64; 3],
) {
    let w = 2 * lines;
    for j in 0..prod.nrows() {
        for m in 0..3 {
            let scale = amp * sigma[m];
            let base = j * 3 * w + m * w + 2 * k;
            coef[base] = scale * prod[(j, 2 * m)];
            coef[base + 1] = scale * prod[(j, 2 * m + 1)];
        }
    }
}

/// Dot product with four independent partial sums (a fixed order, so the
/// result is reproducible, and one that the compiler can vectorise).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut s = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for i in 0..4 {
            s[i] += x[i] * y[i];
        }
    }
    let mut r = 0.0;
    for (x, y) in ra.iter().zip(rb) {
        r += x * y;
    }
    (s[0] + s[1]) + (s[2] + s[3]) + r
}
