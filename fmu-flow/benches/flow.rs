//! Speed of the flow field (targets of issue 3, one core):
//! - `eval/*`: one communication step of 32 query points at the default
//!   settings with turbulence on; per-point cost = time / 32 (target
//!   <= 0.5 us per point);
//! - `setup/default`: generating the default grid (target < 0.2 s);
//! - `setup/nodes/*`, `setup/lines/*`, `eval_lines/*`: how the costs grow
//!   with grid nodes and spectral lines.
//!
//! `cargo bench -p fmu-flow --bench flow`
use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use fmu_flow::field::{Field, Scratch};
use fmu_flow::{build_field, default_turbulence, grid, spectrum, Params, N_QUERY};
use std::time::Duration;

fn field_with(settings: fmu_flow::turbulence::Settings) -> Field {
    let mut p = Params::with_profile("constant");
    p.turbulence = Some(settings);
    build_field(&p, None).unwrap()
}

/// A kite at 125 m (elevation 0.3, azimuth 0.4) with 8 points on the kite's
/// surfaces and 24 along the tether: the plant's layout.
fn kite_points() -> Vec<[f64; 3]> {
    let (l, el, az) = (125.0f64, 0.3f64, 0.4f64);
    let kite = [
        l * el.cos() * az.cos(),
        l * el.cos() * az.sin(),
        l * el.sin(),
    ];
    let mut pts = Vec::new();
    for i in 0..8 {
        let s = i as f64 - 3.5;
        pts.push([kite[0] + 0.5 * s, kite[1] + 1.4 * s, kite[2] + 0.2 * s]);
    }
    for i in 0..N_QUERY - 8 {
        let f = (i as f64 + 0.5) / (N_QUERY - 8) as f64;
        pts.push(kite.map(|c| c * f));
    }
    pts
}

/// 32 points in 32 different cells of the default grid: the worst case.
fn scattered_points() -> Vec<[f64; 3]> {
    (0..N_QUERY)
        .map(|i| [0.0, -145.0 + 9.3 * i as f64, 5.0 + 3.0 * (i % 30) as f64])
        .collect()
}

fn bench_eval(c: &mut Criterion, name: &str, field: &Field, pts: &[[f64; 3]]) {
    let mut scratch = Scratch::default();
    let mut out = vec![[0.0; 3]; pts.len()];
    let mut t = 0.0;
    c.bench_function(name, |b| {
        b.iter(|| {
            t += 0.01;
            field
                .evaluate(black_box(t), black_box(pts), &mut out, &mut scratch)
                .unwrap();
            black_box(&out);
        })
    });
}

fn eval(c: &mut Criterion) {
    let field = field_with(default_turbulence());
    bench_eval(c, "eval/32_points_kite_and_tether", &field, &kite_points());
    bench_eval(c, "eval/32_points_32_cells", &field, &scattered_points());
    let plain = build_field(&Params::with_profile("constant"), None).unwrap();
    bench_eval(c, "eval/32_points_no_turbulence", &plain, &kite_points());
}

fn eval_lines(c: &mut Criterion) {
    let mut g = c.benchmark_group("eval_lines");
    for lines in [12, 24, 48, 96, 192] {
        let mut s = default_turbulence();
        s.band = spectrum::Band::new(0.1, 1.0, lines).unwrap();
        let field = field_with(s);
        let pts = scattered_points();
        let mut scratch = Scratch::default();
        let mut out = vec![[0.0; 3]; pts.len()];
        let mut t = 0.0;
        g.bench_with_input(BenchmarkId::from_parameter(lines), &lines, |b, _| {
            b.iter(|| {
                t += 0.01;
                field.evaluate(t, &pts, &mut out, &mut scratch).unwrap();
                black_box(&out);
            })
        });
    }
    g.finish();
}

fn setup(c: &mut Criterion) {
    let mut g = c.benchmark_group("setup");
    g.sample_size(10).measurement_time(Duration::from_secs(4));
    g.bench_function("default", |b| b.iter(|| field_with(default_turbulence())));
    for (ny, nz) in [(11, 5), (16, 7), (21, 9), (31, 11), (41, 13)] {
        let mut s = default_turbulence();
        s.grid = grid::Grid {
            y: grid::Axis::new("y", -150.0, 150.0, ny).unwrap(),
            z: grid::Axis::new("z", 0.0, 100.0, nz).unwrap(),
        };
        g.bench_with_input(BenchmarkId::new("nodes", ny * nz), &s, |b, s| {
            b.iter(|| field_with(s.clone()))
        });
    }
    for lines in [12, 24, 96] {
        let mut s = default_turbulence();
        s.band = spectrum::Band::new(0.1, 1.0, lines).unwrap();
        g.bench_with_input(BenchmarkId::new("lines", lines), &s, |b, s| {
            b.iter(|| field_with(s.clone()))
        });
    }
    g.finish();
}

criterion_group!(benches, eval, eval_lines, setup);
criterion_main!(benches);
