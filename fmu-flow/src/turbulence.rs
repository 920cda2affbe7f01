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
//!   as `sum_k Re(m*_kj) sin(2 pi f_k t) + Im(m*_kj) cos(2 pi f_k t)`: the
//!   phase rotation of every node and line (`Re`, `Im`) is fixed at set-up,
//!   so one time costs one sine/cosine pair per line (shared by all nodes)
//!   and three dot products per node. The lines are equally spaced, so the
//!   pairs come from a few direct sines and a rotation by `2 pi df t`
//!   between them ([`Turbulence::phasors`]).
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
use crate::grid::{Cell, Grid};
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
    /// Their spacing (the bin width), Hz.
    df: f64,
    /// Per node, per component, per line: the coefficients of
    /// `sin(2 pi f_k t)` and `cos(2 pi f_k t)`, in m/s per m/s of mean speed.
    coef: Vec<f64>,
    /// Per node j: the band-averaged correlation (see [`Self::cell_norm`])
    /// with its neighbours `+y`, `+z`, `+y+z`, and between `+y` and `+z`.
    neighbours: Vec<[f64; 4]>,
}

/// Band-averaged correlations of every node with its `+y`, `+z` and `+y+z`
/// neighbours and between its `+y` and `+z` neighbours (0 where a neighbour
/// does not exist; [`Turbulence::cell_norm`] never reads those).
fn neighbour_correlations(s: &Settings, u_ref: &[f64]) -> Vec<[f64; 4]> {
    let (ny, nz) = (s.grid.y.n, s.grid.z.n);
    let freqs = s.band.frequencies();
    let var = s.band.line_variances();
    let total: f64 = var.iter().sum();
    let rho = |i: usize, j: usize| {
        let rate = decay_rate(s.decay, s.grid.distance(i, j), 0.5 * (u_ref[i] + u_ref[j]));
        freqs
            .iter()
            .zip(&var)
            .map(|(&f, &g)| g * libm::exp(-rate * f))
            .sum::<f64>()
            / total
    };
    (0..ny * nz)
        .map(|j| {
            let (iy, iz) = (j % ny, j / ny);
            let (east, up) = (iy + 1 < ny, iz + 1 < nz);
            [
                if east { rho(j, j + 1) } else { 0.0 },
                if up { rho(j, j + ny) } else { 0.0 },
                if east && up { rho(j, j + ny + 1) } else { 0.0 },
                if east && up { rho(j + 1, j + ny) } else { 0.0 },
            ]
        })
        .collect()
}

/// Bytes the set-up of `n` nodes and `lines` lines needs.
pub fn memory_bytes(n: usize, lines: usize) -> f64 {
    let (n, lines) = (n as f64, lines as f64);
    // Dense matrix for the factorisation, three packed triangles (rates,
    // ratio, running coherence), phase and product columns, coefficients.
    8.0 * (n * n + 1.5 * n * (n + 1.0) + 16.0 * n + 6.0 * n * lines)
}

/// Declared maximum of `turbulence.ny` and `turbulence.nz`: one line over a
/// single row of this many nodes is 4.2e10 operations and 0.5 GiB, inside
/// both budgets below; [`check_budget`] bounds their product.
pub const MAX_AXIS_NODES: i32 = 5000;

/// Floating-point operations the set-up may take: a factorisation of
/// `n^3 / 3` per line. At the ~2.5 GFLOP/s of one core that is about 20 s, so
/// that `fmi2ExitInitializationMode` returns in bounded time.
pub const WORK_LIMIT_FLOPS: f64 = 5e10;

/// Floating-point operations of the set-up of `n` nodes and `lines` lines
/// (the factorisations; lines of an uncorrelated grid skip theirs, so this
/// is an upper bound).
pub fn work_flops(n: usize, lines: usize) -> f64 {
    let n = n as f64;
    lines as f64 * n * n * n / 3.0
}

/// The memory and work budgets, checked from the settings alone, before
/// anything of the grid's size is allocated (the mean speeds per node are the
/// first such allocation).
pub fn check_budget(s: &Settings) -> Result<(), String> {
    let (n, lines) = (s.grid.len(), s.band.n);
    let nodes = format!(
        "{} x {} nodes and {lines} frequencies",
        s.grid.y.n, s.grid.z.n
    );
    let fewer =
        "use fewer nodes (turbulence.ny, turbulence.nz) or frequencies (turbulence.n_frequencies)";
    let need = memory_bytes(n, lines);
    if need > MEMORY_LIMIT_BYTES {
        return Err(format!(
            "turbulence: {nodes} need {:.0} MiB, above the limit of {:.0} MiB; {fewer}",
            need / 1048576.0,
            MEMORY_LIMIT_BYTES / 1048576.0
        ));
    }
    let work = work_flops(n, lines);
    if work > WORK_LIMIT_FLOPS {
        return Err(format!(
            "turbulence: {nodes} need {work:.1e} floating-point operations to set up, above the \
             limit of {WORK_LIMIT_FLOPS:.0e}; {fewer}"
        ));
    }
    Ok(())
}

impl Turbulence {
    /// Generate the field for `s` with node mean speeds `u_ref` (m/s, one per
    /// grid node, from the low-frequency profile at the nodes' depths).
    pub fn new(s: &Settings, u_ref: &[f64]) -> Result<Self, String> {
        let n = s.grid.len();
        assert_eq!(u_ref.len(), n, "one mean speed per node");
        let lines = s.band.n;
        check_budget(s)?;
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
            df: s.band.df(),
            coef,
            neighbours: neighbour_correlations(s, u_ref),
        })
    }

    /// `sqrt(sum_ij w_i w_j rho_ij)` over the cell's nodes: the standard
    /// deviation of the bilinear interpolation `sum_i w_i m_i` in units of
    /// a node's. `rho_ij` is the correlation of nodes i and j over the band,
    /// `sum_k G(f_k) C_ij(f_k) / sum_k G(f_k)` (eq. 9-10). Dividing the
    /// interpolation by it gives every point of the plane the variance of a
    /// node, sigma_m^2 (eq. 7-8): the coherence length `U / (R_c f)`, 0.3-1.4 m
    /// at 1.4 m/s over 0.2-0.9 Hz, is far below a grid spacing of metres, so
    /// neighbouring nodes are nearly uncorrelated and plain interpolation
    /// would leave (2/3)^2 of the variance on average (1/4 at a cell's
    /// centre). At a node it is exactly 1: the nodes keep their values.
    pub fn cell_norm(&self, cell: &Cell) -> f64 {
        // Corners as Grid::cell gives them: a, b = a + y step, c = a + z
        // step, d = both; along an axis with one node the step is 0.
        let [a, b, c, d] = cell.nodes;
        let [wa, wb, wc, wd] = cell.weights;
        let nb = &self.neighbours;
        let pick = |same: bool, rho: f64| if same { 1.0 } else { rho };
        let ab = pick(b == a, nb[a][0]);
        let ac = pick(c == a, nb[a][1]);
        let (ad, bc) = match (b == a, c == a) {
            (false, false) => (nb[a][2], nb[a][3]),
            (true, _) => (ac, ac),
            (false, true) => (ab, ab),
        };
        let cd = pick(d == c, nb[c][0]);
        let bd = pick(d == b, nb[b][1]);
        let s = wa * wa
            + wb * wb
            + wc * wc
            + wd * wd
            + 2.0 * (wa * (wb * ab + wc * ac + wd * ad) + wb * (wc * bc + wd * bd) + wc * wd * cd);
        s.sqrt()
    }

    /// Number of spectral lines.
    pub fn lines(&self) -> usize {
        self.freqs.len()
    }

    /// `[sin(2 pi f_k t), cos(2 pi f_k t)]` for every line, interleaved, into
    /// `out` (length `2 * lines`).
    ///
    /// Every [`PHASOR_BLOCK`]-th line gets a direct `libm::sincos`; the other
    /// lines of its block are rotated from it by powers of `r = exp(i 2 pi df
    /// t)` (the lines are `df` apart): lines 1-3 of the block by `r`, `r^2`,
    /// `r^3` in turn, then four independent chains (lines j, j + 4, j + 8,
    /// j + 12) by `r^4`, one complex product per line instead of a sine and a
    /// cosine, without one long chain of dependent products. Both phases are
    /// reduced to one period before the sine so that large times keep their
    /// accuracy. The rotation recurs over lines at one fixed t, never over
    /// time, so the result is a function of t alone: the same bits for every
    /// master and step size. A line is at most 6 products (and `r^4` two
    /// squarings) from its direct sine, each a few roundings: the pairs are
    /// within ~1e-14 of direct sines, plus the rounding of `f t` itself,
    /// which limits the direct sines as much (tested; the field's values are
    /// ~0.1 m/s).
    pub fn phasors(&self, t: f64, out: &mut [f64]) {
        let turn = |f: f64| {
            let cycles = f * t;
            let (s, c) = libm::sincos(TAU * (cycles - cycles.floor()));
            Rot { c, s }
        };
        let r = turn(self.df);
        let r2 = r.then(r);
        let r4 = r2.then(r2);
        for (block, pairs) in out.chunks_mut(2 * PHASOR_BLOCK).enumerate() {
            let z0 = turn(self.freqs[block * PHASOR_BLOCK]);
            let z1 = z0.then(r);
            let z2 = z1.then(r);
            let mut z = [z0, z1, z2, z2.then(r)];
            for quad in pairs.chunks_mut(8) {
                for (pair, zj) in quad.chunks_exact_mut(2).zip(z.iter_mut()) {
                    pair[0] = zj.s;
                    pair[1] = zj.c;
                    *zj = zj.then(r4);
                }
            }
        }
    }

    /// Fluctuation (u, v, w) at node `j` per unit mean speed, from phasors
    /// of [`Self::phasors`].
    pub fn node(&self, j: usize, phasors: &[f64]) -> [f64; 3] {
        let w = 2 * self.lines();
        let c = &self.coef[j * 3 * w..(j + 1) * 3 * w];
        let (u, vw) = c.split_at(w);
        let (v, w_) = vw.split_at(w);
        dot3([u, v, w_], phasors)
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

/// Lines per direct sine in [`Turbulence::phasors`].
pub const PHASOR_BLOCK: usize = 16;

/// A rotation `c + i s` (a unit complex number).
#[derive(Clone, Copy)]
struct Rot {
    c: f64,
    s: f64,
}

impl Rot {
    /// This rotation followed by `r` (the complex product).
    fn then(self, r: Rot) -> Rot {
        Rot {
            c: self.c * r.c - self.s * r.s,
            s: self.s * r.c + self.c * r.s,
        }
    }
}

/// Partial sums per dot product in [`dot3`].
const LANES: usize = 8;

/// The dot products of `a[0]`, `a[1]`, `a[2]` with `b` in one pass (b is
/// loaded once for the three). Each uses [`LANES`] partial sums, lane `l`
/// summing the products at indices `l mod LANES` in order, then
/// `((s0 + s1) + (s2 + s3)) + ((s4 + s5) + (s6 + s7))`, then the tail in
/// order: a fixed order, so the result is reproducible, with 24 independent
/// accumulators so that the adds do not wait on each other. The AVX path
/// computes exactly these sums (lane l of its vectors is partial sum l; no
/// fused multiply-add), so every x86-64 CPU gets the same bits.
fn dot3(a: [&[f64]; 3], b: &[f64]) -> [f64; 3] {
    assert!(a.iter().all(|x| x.len() == b.len()));
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: the CPU has AVX, and all four slices have b's length.
        return unsafe { dot3_avx(a, b) };
    }
    dot3_portable(a, b)
}

/// [`dot3`] in plain Rust (what the compiler makes of it for the CPU).
fn dot3_portable(a: [&[f64]; 3], b: &[f64]) -> [f64; 3] {
    let mut s = [[0.0; LANES]; 3];
    for (c, y) in b.chunks_exact(LANES).enumerate() {
        for (sm, am) in s.iter_mut().zip(&a) {
            for (l, (acc, x)) in sm.iter_mut().zip(&am[c * LANES..]).enumerate() {
                *acc += x * y[l];
            }
        }
    }
    finish(s, a, b)
}

/// Reduce the partial sums of [`dot3`] and add the tail.
fn finish(s: [[f64; LANES]; 3], a: [&[f64]; 3], b: &[f64]) -> [f64; 3] {
    let n = b.len() / LANES * LANES;
    let mut out = [0.0; 3];
    for ((o, p), am) in out.iter_mut().zip(&s).zip(&a) {
        let tail = am[n..].iter().zip(&b[n..]).fold(0.0, |r, (x, y)| r + x * y);
        *o = (((p[0] + p[1]) + (p[2] + p[3])) + ((p[4] + p[5]) + (p[6] + p[7]))) + tail;
    }
    out
}

/// [`dot3`] with 256-bit vectors: partial sums 0-3 in one register, 4-7 in
/// another, per dot product.
///
/// # Safety
/// The CPU must support AVX and every `a[m]` must have `b`'s length.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn dot3_avx(a: [&[f64]; 3], b: &[f64]) -> [f64; 3] {
    use std::arch::x86_64::*;
    let chunks = b.len() / LANES;
    let mut acc = [[_mm256_setzero_pd(); 2]; 3];
    for c in 0..chunks {
        let i = c * LANES;
        let (p0, p1) = (
            _mm256_loadu_pd(b.as_ptr().add(i)),
            _mm256_loadu_pd(b.as_ptr().add(i + 4)),
        );
        for (am, acc) in a.iter().zip(acc.iter_mut()) {
            let x0 = _mm256_loadu_pd(am.as_ptr().add(i));
            let x1 = _mm256_loadu_pd(am.as_ptr().add(i + 4));
            acc[0] = _mm256_add_pd(acc[0], _mm256_mul_pd(x0, p0));
            acc[1] = _mm256_add_pd(acc[1], _mm256_mul_pd(x1, p1));
        }
    }
    // [finish]'s reduction in registers: hadd gives (s0+s1, s4+s5, s2+s3,
    // s6+s7); adding its halves gives (s0+s1)+(s2+s3) and (s4+s5)+(s6+s7).
    let n = chunks * LANES;
    let mut out = [0.0; 3];
    for ((o, acc), am) in out.iter_mut().zip(&acc).zip(&a) {
        let pairs = _mm256_hadd_pd(acc[0], acc[1]);
        let quads = _mm_add_pd(
            _mm256_castpd256_pd128(pairs),
            _mm256_extractf128_pd(pairs, 1),
        );
        let halves = [
            _mm_cvtsd_f64(quads),
            _mm_cvtsd_f64(_mm_unpackhi_pd(quads, quads)),
        ];
        let tail = am[n..].iter().zip(&b[n..]).fold(0.0, |r, (x, y)| r + x * y);
        *o = (halves[0] + halves[1]) + tail;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The AVX path must give the portable path's bits (same sums, same
    /// order), or results would depend on the CPU.
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn avx_and_portable_dot_products_agree_bit_for_bit() {
        if !std::arch::is_x86_feature_detected!("avx") {
            return;
        }
        let mut rng = ChaCha20Rng::seed_from_u64(3);
        let mut r = || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        for n in 0..45 {
            let v: Vec<Vec<f64>> = (0..4).map(|_| (0..n).map(|_| r()).collect()).collect();
            let a = [&v[0][..], &v[1][..], &v[2][..]];
            let fast = unsafe { dot3_avx(a, &v[3]) };
            let plain = dot3_portable(a, &v[3]);
            assert_eq!(fast.map(f64::to_bits), plain.map(f64::to_bits), "n = {n}");
            let exact: f64 = v[0].iter().zip(&v[3]).map(|(x, y)| x * y).sum();
            assert!((plain[0] - exact).abs() < 1e-14, "n = {n}");
        }
    }
}
