//! Statistics of the generated turbulence at grid nodes, over long windows
//! and several seeds, with tolerances derived from the number of
//! independent samples (4 standard errors).
//!
//! For a line k of a node, eq. 12-13 give `a_k sin(2 pi f_k t + phi)` with
//! `E a_k^2 = 2 g_k sigma^2` (g_k: the line's share of the band variance).
//! Over a window that holds a whole number of periods of every line and of
//! every difference and sum of two line frequencies, a node's sample
//! variance is exactly `sum_k a_k^2 / 2`, whose spread over random phases is
//! at most `sigma^2 sqrt(sum_k g_k^2)` per node (Var |sum_l c_l e^{i theta_l}|^2
//! = (sum c^2)^2 - sum c^4). Nodes 1 km apart are independent (coherence
//! exp(-350)), so each seed gives several independent samples.
use fmu_flow::field::{Field, Scratch};
use fmu_flow::grid::{Axis, Grid};
use fmu_flow::spectrum::Band;
use fmu_flow::turbulence::Settings;
use fmu_flow::{build_field, default_turbulence, Params};

const U: f64 = 1.43;

fn settings(lines: usize, y: Axis, z: Axis, seed: i32) -> Settings {
    Settings {
        intensity: 0.1,
        band: Band::new(0.1, 1.0, lines).unwrap(),
        p: 0.6,
        q: 0.3,
        decay: 5.0,
        grid: Grid { y, z },
        seed,
    }
}

fn field(s: &Settings) -> Field {
    let mut p = Params::with_profile("constant");
    p.constant_speed = U;
    p.turbulence = Some(s.clone());
    build_field(&p, None).unwrap()
}

/// Velocity series at every node: `[node][sample] -> [u, v, w]`.
fn node_series(f: &Field, dt: f64, m: usize) -> Vec<Vec<[f64; 3]>> {
    let grid = &f.turbulence.as_ref().unwrap().grid;
    let pts: Vec<[f64; 3]> = (0..grid.len())
        .map(|j| {
            let (y, z) = grid.node(j);
            [0.0, y, z]
        })
        .collect();
    let mut buf = vec![[0.0; 3]; pts.len()];
    let mut scratch = Scratch::default();
    let samples: Vec<Vec<[f64; 3]>> = (0..m)
        .map(|i| {
            f.evaluate(i as f64 * dt, &pts, &mut buf, &mut scratch)
                .unwrap();
            buf.clone()
        })
        .collect();
    (0..pts.len())
        .map(|j| samples.iter().map(|s| s[j]).collect())
        .collect()
}

/// Each line's share of the band variance, `f^(-5/3) df` normalised by the
/// integral of eq. 4 (independent of the crate's spectrum code).
fn shares(lines: usize) -> (Vec<f64>, Vec<f64>) {
    let df = 0.9 / lines as f64;
    let f: Vec<f64> = (0..lines).map(|k| 0.1 + (k as f64 + 0.5) * df).collect();
    let integral = 1.5 * (0.1f64.powf(-2.0 / 3.0) - 1.0);
    let g = f
        .iter()
        .map(|f| f.powf(-5.0 / 3.0) * df / integral)
        .collect();
    (f, g)
}

fn mean(x: impl Iterator<Item = f64>) -> f64 {
    let v: Vec<f64> = x.collect();
    v.iter().sum::<f64>() / v.len() as f64
}

/// 45 lines over 0.1-1 Hz: df = 0.02 Hz and lines at 0.11 + 0.02 k Hz, so a
/// 400 s window holds whole periods of all lines, differences and sums.
const LINES: usize = 45;
const T_WINDOW: f64 = 400.0;
const DT: f64 = 0.1;

#[test]
fn std_of_u_v_w_match_eq_8_at_nodes() {
    let sigma_u = 0.1 * U / (1.0f64 + 0.36 + 0.09).sqrt();
    let sigma = [sigma_u, 0.6 * sigma_u, 0.3 * sigma_u];
    // 180 lines: df = 0.005 Hz, lines at 0.1025 + 0.005 k; 200 s holds whole
    // periods of all lines, differences and sums.
    let lines = 180;
    let (_, g) = shares(lines);
    let band_share: f64 = g.iter().sum();
    let spread = g.iter().map(|g| g * g).sum::<f64>().sqrt();
    let m = (200.0 / DT) as usize;
    let mut var = [Vec::new(), Vec::new(), Vec::new()];
    for seed in 0..16 {
        for series in node_series(&field(&settings(lines, far_y(8), far_z(4), seed)), DT, m) {
            for c in 0..3 {
                let mu = mean(series.iter().map(|v| v[c]));
                var[c].push(mean(series.iter().map(|v| (v[c] - mu).powi(2))));
            }
        }
    }
    for c in 0..3 {
        let n = var[c].len() as f64;
        let want = sigma[c].powi(2) * band_share;
        let got = mean(var[c].iter().copied());
        let tol = 4.0 * sigma[c].powi(2) * spread / n.sqrt();
        assert!(tol < 0.03 * want, "too few samples: {tol} vs {want}");
        assert!(
            (got - want).abs() <= tol,
            "component {c}: variance {got} vs {want} +- {tol}"
        );
    }
    // The midpoint lines hold the band variance sigma^2 to the quadrature
    // error of the midpoint rule, (df^2 / 24) * integral of G'', for the
    // default 48 lines.
    let (_, g48) = shares(48);
    let df: f64 = 0.9 / 48.0;
    let g2 = (5.0 / 3.0) * (8.0 / 3.0) * (3.0 / 8.0) * (0.1f64.powf(-8.0 / 3.0) - 1.0);
    let bound = df * df / 24.0 * g2 / (1.5 * (0.1f64.powf(-2.0 / 3.0) - 1.0));
    let share48: f64 = g48.iter().sum();
    assert!(
        (1.0 - share48).abs() <= bound && bound < 0.005,
        "{share48} {bound}"
    );
}

/// The variance of eq. 7-8 holds between the nodes too, not only at them:
/// the interpolation is scaled by the standard deviation it would have
/// (plain bilinear weights would leave a quarter of it at a cell's centre
/// of independent nodes). Two grids: nodes 1 km apart (independent) and
/// 0.1 m apart (coherence 0.6-0.95 over the band, eq. 9).
#[test]
fn std_of_u_matches_eq_8_between_nodes() {
    let sigma_u = 0.1 * U / (1.0f64 + 0.36 + 0.09).sqrt();
    let (_, g) = shares(LINES);
    let want = sigma_u.powi(2) * g.iter().sum::<f64>();
    let spread = g.iter().map(|g| g * g).sum::<f64>().sqrt();
    let m = (T_WINDOW / DT) as usize;
    let near = |n: usize| Axis::new("y", 0.0, 0.1 * (n - 1) as f64, n).unwrap();
    for (name, y, z, step) in [
        ("independent", far_y(4), far_z(3), 1000.0),
        (
            "coherent",
            near(4),
            Axis::new("z", 0.0, 0.2, 3).unwrap(),
            0.1,
        ),
    ] {
        // Cell centres, edge midpoints and a quarter point of every cell.
        let mut pts = Vec::new();
        for iy in 0..3 {
            for iz in 0..2 {
                for (fy, fz) in [(0.5, 0.5), (0.5, 0.0), (0.0, 0.5), (0.25, 0.75)] {
                    pts.push([0.0, (iy as f64 + fy) * step, (iz as f64 + fz) * step]);
                }
            }
        }
        let mut var = Vec::new();
        for seed in 0..24 {
            let f = field(&settings(LINES, y.clone(), z.clone(), seed));
            let mut scratch = Scratch::default();
            let mut series = vec![Vec::with_capacity(m); pts.len()];
            let mut buf = vec![[0.0; 3]; pts.len()];
            for i in 0..m {
                f.evaluate(i as f64 * DT, &pts, &mut buf, &mut scratch)
                    .unwrap();
                for (s, v) in series.iter_mut().zip(&buf) {
                    s.push(v[0]);
                }
            }
            for s in series {
                let mu = mean(s.iter().copied());
                var.push(mean(s.iter().map(|u| (u - mu).powi(2))));
            }
        }
        let got = mean(var.iter().copied());
        // Points of one cell share nodes: count cells x seeds as independent.
        let tol = 4.0 * sigma_u.powi(2) * spread / (6.0 * 24.0f64).sqrt();
        assert!(
            (got - want).abs() <= tol && tol < 0.1 * want,
            "{name}: variance {got} vs {want} +- {tol}"
        );
    }
}

/// `n` nodes 1 km apart along y (independent of each other).
fn far_y(n: usize) -> Axis {
    Axis::new("y", 0.0, 1000.0 * (n - 1) as f64, n).unwrap()
}
fn far_z(n: usize) -> Axis {
    Axis::new("z", 0.0, 1000.0 * (n - 1) as f64, n).unwrap()
}

#[test]
fn mean_speed_at_nodes_is_the_profile() {
    // A window that is not a whole number of periods (377 s): the mean of a
    // sine of amplitude a over T has the spread a sqrt(2) / (2 pi f T) at most.
    let (f, g) = shares(LINES);
    let sigma_u = 0.1 * U / 1.45f64.sqrt();
    let t = 377.0;
    let spread2: f64 = f
        .iter()
        .zip(&g)
        .map(|(f, g)| 2.0 * g * sigma_u * sigma_u * 2.0 / (std::f64::consts::TAU * f * t).powi(2))
        .sum();
    let mut means = Vec::new();
    for seed in 10..16 {
        let s = settings(LINES, far_y(8), far_z(4), seed);
        for series in node_series(&field(&s), DT, (t / DT) as usize) {
            means.push(mean(series.iter().map(|v| v[0])));
        }
    }
    let got = mean(means.iter().copied());
    let tol = 4.0 * (spread2 / means.len() as f64).sqrt();
    assert!((got - U).abs() <= tol, "mean u {got} vs {U} +- {tol}");
}

/// Fourier power of `x` at frequency `f` (window of whole periods: exact).
fn power_at(x: &[f64], f: f64, dt: f64) -> f64 {
    let (mut c, mut s) = (0.0, 0.0);
    for (i, v) in x.iter().enumerate() {
        let a = std::f64::consts::TAU * f * i as f64 * dt;
        c += v * a.cos();
        s += v * a.sin();
    }
    let n = x.len() as f64;
    2.0 * (c * c + s * s) / (n * n)
}

#[test]
fn spectrum_has_the_minus_5_3_slope_inside_the_band() {
    let (f, _) = shares(LINES);
    let m = (T_WINDOW / DT) as usize;
    let mut power = vec![0.0; LINES];
    let mut samples = 0;
    for seed in 20..24 {
        let s = settings(LINES, far_y(8), far_z(4), seed);
        for series in node_series(&field(&s), DT, m) {
            let u: Vec<f64> = series.iter().map(|v| v[0] - U).collect();
            for (k, fk) in f.iter().enumerate() {
                power[k] += power_at(&u, *fk, DT);
            }
            samples += 1;
        }
    }
    // Least-squares slope of log power against log f.
    let lx: Vec<f64> = f.iter().map(|f| f.ln()).collect();
    let ly: Vec<f64> = power.iter().map(|p| p.ln()).collect();
    let (mx, my) = (mean(lx.iter().copied()), mean(ly.iter().copied()));
    let sxx: f64 = lx.iter().map(|x| (x - mx).powi(2)).sum();
    let slope = lx
        .iter()
        .zip(&ly)
        .map(|(x, y)| (x - mx) * (y - my))
        .sum::<f64>()
        / sxx;
    // Each line's power has a relative spread of at most 1 per sample
    // (exponential at worst), so log power has the spread 1/sqrt(samples).
    let tol = 4.0 / (samples as f64).sqrt() / sxx.sqrt();
    assert!((slope + 5.0 / 3.0).abs() <= tol, "slope {slope} +- {tol}");
}

#[test]
fn little_energy_outside_the_band() {
    // Hann-windowed periodogram over 600 s at 10 Hz (not a whole number of
    // periods): everything beyond 4 bins outside [f_min, f_max] is window
    // leakage, below 1e-3 of the total for a Hann window.
    let s = settings(
        48,
        Axis::new("y", 0.0, 3000.0, 4).unwrap(),
        Axis::new("z", 0.0, 10.0, 1).unwrap(),
        3,
    );
    let turb = field(&s).turbulence.unwrap();
    let m = 6000;
    let series = turb.grid_series(0.1, m);
    let mut planner = realfft::RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(m);
    let (mut inside, mut outside) = (0.0, 0.0);
    for x in series.chunks_exact(m) {
        let mut w: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(i, v)| v * (1.0 - (std::f64::consts::TAU * i as f64 / m as f64).cos()) / 2.0)
            .collect();
        let mut spec = fft.make_output_vec();
        fft.process(&mut w, &mut spec).unwrap();
        for (q, c) in spec.iter().enumerate() {
            let f = q as f64 / (m as f64 * 0.1);
            let p = c.norm_sqr();
            if !(0.1 - 4.0 / 600.0..=1.0 + 4.0 / 600.0).contains(&f) {
                outside += p;
            } else {
                inside += p;
            }
        }
    }
    let frac = outside / (inside + outside);
    assert!(frac < 1e-3, "energy outside the band: {frac}");
}

#[test]
fn correlation_between_nodes_follows_eq_9() {
    // Columns of 9 nodes 1 m apart in z, the columns 1 km apart in y.
    let lines = 180;
    let (f, g) = shares(lines);
    let df = 0.9 / lines as f64;
    let t = 1.0 / df; // 200 s: whole periods of all differences and sums
    let m = (t / DT) as usize;
    let sigma2 = (0.1 * U / 1.45f64.sqrt()).powi(2) * g.iter().sum::<f64>();
    let spread = (2.0 * g.iter().map(|g| g * g).sum::<f64>()).sqrt();
    let lags = [1usize, 2, 4, 8];
    let mut rho = vec![Vec::new(); lags.len()];
    for seed in 0..16 {
        let s = settings(
            lines,
            Axis::new("y", 0.0, 7000.0, 8).unwrap(),
            Axis::new("z", 20.0, 28.0, 9).unwrap(),
            seed,
        );
        let series = node_series(&field(&s), DT, m);
        for col in 0..8 {
            let u =
                |iz: usize| -> Vec<f64> { series[iz * 8 + col].iter().map(|v| v[0] - U).collect() };
            for (li, &lag) in lags.iter().enumerate() {
                let cov = mean((0..9 - lag).map(|iz| {
                    let (a, b) = (u(iz), u(iz + lag));
                    mean(a.iter().zip(&b).map(|(x, y)| x * y))
                }));
                rho[li].push(cov / sigma2);
            }
        }
    }
    for (li, &lag) in lags.iter().enumerate() {
        let want: f64 = f
            .iter()
            .zip(&g)
            .map(|(f, g)| g * (-5.0 * lag as f64 * f / U).exp())
            .sum::<f64>()
            / g.iter().sum::<f64>();
        let got = mean(rho[li].iter().copied());
        let tol = 4.0 * spread / (rho[li].len() as f64).sqrt();
        assert!(
            (got - want).abs() <= tol,
            "lag {lag} m: rho {got} vs {want} +- {tol}"
        );
    }
}

#[test]
fn same_seed_gives_bit_identical_series_and_other_seeds_differ() {
    let mk = |seed| {
        let mut s = default_turbulence();
        s.seed = seed;
        s.grid = Grid {
            y: Axis::new("y", -20.0, 20.0, 5).unwrap(),
            z: Axis::new("z", 0.0, 40.0, 5).unwrap(),
        };
        field(&s).turbulence.unwrap().grid_series(0.05, 400)
    };
    let (a, b, c) = (mk(7), mk(7), mk(8));
    assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
    let differ = a.iter().zip(&c).filter(|(x, y)| x != y).count();
    assert!(differ > a.len() * 99 / 100, "{differ} of {}", a.len());
}

#[test]
fn fft_series_equals_the_direct_sum_of_eq_13() {
    // Lines k / 60 Hz (harmonics of the 60 s record at 10 Hz).
    let mut s = settings(
        300,
        Axis::new("y", 0.0, 30.0, 3).unwrap(),
        Axis::new("z", 0.0, 20.0, 2).unwrap(),
        5,
    );
    s.band = Band::new(0.5 / 60.0, 300.5 / 60.0, 300).unwrap();
    let turb = field(&s).turbulence.unwrap();
    let m = 600;
    let fast = turb.grid_series(0.1, m);
    let mut ph = vec![0.0; 2 * turb.lines()];
    let mut worst: f64 = 0.0;
    for i in (0..m).step_by(7) {
        turb.phasors(i as f64 * 0.1, &mut ph);
        for j in 0..turb.grid.len() {
            let v = turb.node(j, &ph);
            for c in 0..3 {
                worst = worst.max((fast[(j * 3 + c) * m + i] - v[c]).abs());
            }
        }
    }
    // Values are ~0.08 per unit speed; both are sums of 300 terms.
    assert!(worst < 1e-12, "{worst}");
}

#[test]
fn field_is_continuous_across_cell_boundaries() {
    let f = field(&settings(
        48,
        Axis::new("y", -40.0, 40.0, 9).unwrap(),
        Axis::new("z", 0.0, 40.0, 5).unwrap(),
        9,
    ));
    let mut scratch = Scratch::default();
    let eps = 1e-9;
    let t = 12.345;
    for (y, z) in [(10.0, 17.0), (-23.0, 20.0), (0.0, 0.0), (40.0, 13.0)] {
        let pts = [[0.0, y - eps, z - eps], [0.0, y + eps, z + eps]];
        let mut out = [[0.0; 3]; 2];
        f.evaluate(t, &pts, &mut out, &mut scratch).unwrap();
        // Node values are O(0.1 m/s) and cells 10 m wide: the field can change
        // by at most ~0.1 * 4 eps / 10 over the 2 eps step.
        for c in 0..3 {
            assert!((out[0][c] - out[1][c]).abs() < 1e-9, "({y}, {z}) {out:?}");
        }
    }
}

#[test]
fn authors_four_bin_setting_is_reproducible() {
    let b = Band::new(0.1, 1.0, 4).unwrap();
    let want = [0.2125, 0.4375, 0.6625, 0.8875];
    for (f, w) in b.frequencies().iter().zip(want) {
        assert!((f - w).abs() < 1e-15, "{f}");
    }
    // With four lines the midpoint rule keeps only 84 % of the band variance.
    let share: f64 = b.line_variances().iter().sum();
    assert!((share - 0.8396).abs() < 1e-3, "{share}");
}

#[test]
fn corrected_eq_5_normalises_the_band_variance() {
    let b = Band::new(0.1, 1.0, 4).unwrap();
    let sigma2 = 0.0123;
    // Midpoint quadrature of G over the band with 1e6 panels.
    let n = 1_000_000;
    let h = 0.9 / n as f64;
    let var: f64 = (0..n)
        .map(|i| b.psd(0.1 + (i as f64 + 0.5) * h, sigma2) * h)
        .sum();
    assert!((var / sigma2 - 1.0).abs() < 1e-6, "{var}");
    // The printed eq. 5 (exponent 5/3 in the bracket) gives 12.5x less.
    let printed = 2.0 * sigma2 / (3.0 * (0.1f64.powf(-5.0 / 3.0) - 1.0));
    let ratio = b.amplitude_constant(sigma2) / printed;
    assert!((ratio - 12.47).abs() < 0.01, "{ratio}");
}

#[test]
fn bad_grids_are_errors_not_panics() {
    // Two nodes 1e-20 m apart: coherence 1 at every frequency, singular.
    let s = settings(
        8,
        Axis::new("y", 0.0, 1e-20, 2).unwrap(),
        Axis::new("z", 0.0, 10.0, 2).unwrap(),
        1,
    );
    let mut p = Params::with_profile("constant");
    p.turbulence = Some(s);
    let e = build_field(&p, None).unwrap_err();
    assert!(
        e.contains("not positive definite") && e.contains("2 x 2 grid"),
        "{e}"
    );
    // 40 000 nodes: a 12.8 GB matrix, over the 1 GiB limit.
    let s = settings(
        48,
        Axis::new("y", 0.0, 1e3, 200).unwrap(),
        Axis::new("z", 0.0, 1e3, 200).unwrap(),
        1,
    );
    p.turbulence = Some(s);
    let e = build_field(&p, None).unwrap_err();
    assert!(e.contains("MiB") && e.contains("limit"), "{e}");
    // Inverted ranges and empty bands.
    assert!(Axis::new("y", 5.0, 1.0, 3)
        .unwrap_err()
        .contains("turbulence.y_min"));
    assert!(Band::new(1.0, 0.5, 4)
        .unwrap_err()
        .contains("turbulence.f_min"));
}

/// The budgets are checked from the settings, before anything of the
/// grid's size exists: 1e10 nodes (the declared maximum before it was
/// bounded) would otherwise abort on allocating their mean speeds.
#[test]
fn budgets_are_checked_before_allocating() {
    let mut p = Params::with_profile("constant");
    p.turbulence = Some(settings(
        48,
        Axis::new("y", 0.0, 1e3, 100_000).unwrap(),
        Axis::new("z", 0.0, 1e3, 100_000).unwrap(),
        1,
    ));
    let e = build_field(&p, None).unwrap_err();
    assert!(e.contains("MiB") && e.contains("limit"), "{e}");
    // 583 nodes and 6687 lines fit in memory but would factorise for minutes.
    p.turbulence = Some(settings(
        6687,
        Axis::new("y", 0.0, 1e3, 53).unwrap(),
        Axis::new("z", 0.0, 1e3, 11).unwrap(),
        1,
    ));
    let e = build_field(&p, None).unwrap_err();
    assert!(
        e.contains("floating-point operations") && e.contains("turbulence.n_frequencies"),
        "{e}"
    );
}

#[test]
fn phasors_by_rotation_match_direct_sines() {
    // 300 lines: 19 blocks of up to 16, so every position in a block occurs.
    let mut s = settings(
        300,
        Axis::new("y", 0.0, 30.0, 3).unwrap(),
        Axis::new("z", 0.0, 20.0, 2).unwrap(),
        5,
    );
    s.band = Band::new(0.1, 1.0, 300).unwrap();
    let turb = field(&s).turbulence.unwrap();
    let mut ph = vec![0.0; 2 * turb.lines()];
    for t in [0.0, 0.01, 1.234, 77.7, 599.99, 3600.0, 86400.5] {
        turb.phasors(t, &mut ph);
        // The direct sines round f t (f <= 1 Hz) to ~eps t cycles themselves.
        let tol = 1e-14 + 4.0 * std::f64::consts::TAU * f64::EPSILON * t;
        for (k, &f) in turb.freqs.iter().enumerate() {
            let cycles = f * t;
            let (sd, cd) = libm::sincos(std::f64::consts::TAU * (cycles - cycles.floor()));
            let err = (ph[2 * k] - sd).abs().max((ph[2 * k + 1] - cd).abs());
            assert!(err < tol, "t = {t}, line {k}: {err} >= {tol}");
        }
    }
}
