//! Speed of the flow field (targets of issue 3, one core):
//! - `*/eval/*`: one communication step of 32 query points at the default
//!   settings with turbulence on; per-point cost = time / 32 (target
//!   <= 0.5 us per point);
//! - `*/setup/default`: generating the default grid (target < 0.2 s);
//! - `*/setup/nodes/*`, `*/setup/lines/*`, `*/eval_lines/*`: how the costs grow
//!   with grid nodes and spectral lines.
//!
//! - `*/fmu_step/msr-125`: one whole communication step of the FMU as the
//!   `msr-125` scenario drives it (CNAPS profile with turbulence, surface
//!   platform): `fmi2SetReal` of the 96 query inputs, `fmi2GetReal` of the
//!   96 flow outputs, `fmi2DoStep` (with the layer's checks), through the
//!   layer's entry points (`fmi_export::local::Local`, the code path of the
//!   C ABI); target <= 2 us per step. The points follow the plant's layout at
//!   N = 5 links: centre of mass, 4 surface aerodynamic centres, 5 link
//!   midpoints, the centre of mass again in the 22 unused slots, on a kite
//!   flying a figure-8 at 125 m. `cpu/fmu_step_cold/msr-125`: the same
//!   step with the caches flushed before it.
//!
//! Each benchmark runs twice: `wall/...` (wall-clock time) and `cpu/...`
//! (the thread's CPU time, `CLOCK_THREAD_CPUTIME_ID`): on a shared machine
//! the wall time also counts the other jobs, the CPU time is the cost on
//! one core.
//!
//! `cargo bench -p fmu-flow --bench flow`
use bench_clock::{thread_cpu, ThreadCpu};
use criterion::measurement::Measurement;
use criterion::{black_box, criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion};
use fmi_export::local::Local;
use fmi_export::Kind;
use fmu_flow::field::{Field, Scratch};
use fmu_flow::{build_field, default_turbulence, grid, spectrum, OceanFlow, Params, N_QUERY};
use std::path::Path;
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

fn bench_eval<M: Measurement + 'static>(
    c: &mut Criterion<M>,
    name: String,
    field: &Field,
    pts: &[[f64; 3]],
) {
    let mut scratch = Scratch::default();
    let mut out = vec![[0.0; 3]; pts.len()];
    let mut t = 0.0;
    c.bench_function(&name, |b| {
        b.iter(|| {
            t += 0.01;
            field
                .evaluate(black_box(t), black_box(pts), &mut out, &mut scratch)
                .unwrap();
            black_box(&out);
        })
    });
}

fn eval<M: Measurement + 'static>(c: &mut Criterion<M>, pre: &str) {
    let field = field_with(default_turbulence());
    bench_eval(
        c,
        format!("{pre}/eval/32_points_kite_and_tether"),
        &field,
        &kite_points(),
    );
    bench_eval(
        c,
        format!("{pre}/eval/32_points_32_cells"),
        &field,
        &scattered_points(),
    );
    let plain = build_field(&Params::with_profile("constant"), None).unwrap();
    bench_eval(
        c,
        format!("{pre}/eval/32_points_no_turbulence"),
        &plain,
        &kite_points(),
    );
}

fn eval_lines<M: Measurement + 'static>(c: &mut Criterion<M>, pre: &str) {
    let mut g = c.benchmark_group(format!("{pre}/eval_lines"));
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

/// The plant's 32 query points (N = 5 links) at time `t` of a figure-8 at
/// 125 m below a surface platform (elevation -0.3 rad, azimuth +-0.5 rad).
fn msr125_points(t: f64) -> [f64; 3 * N_QUERY] {
    let w = std::f64::consts::TAU / 30.0;
    let (az, el) = (0.5 * (w * t).sin(), -0.3 + 0.1 * (2.0 * w * t).sin());
    let cm = [
        125.0 * el.cos() * az.cos(),
        125.0 * el.cos() * az.sin(),
        125.0 * el.sin(),
    ];
    // Aerodynamic centres of docs/REFERENCE_KITE.md (body x aft, y starboard, z
    // up), with the body axes taken along the ground axes.
    let acs = [
        [0.44372, -2.5, 0.0873],
        [0.44372, 2.5, 0.0873],
        [6.125, 0.0, 0.0],
        [6.40295, 0.0, 1.0],
    ];
    let mut p = [[0.0; 3]; N_QUERY];
    p.iter_mut().for_each(|q| *q = cm);
    for (q, a) in p[1..5].iter_mut().zip(&acs) {
        *q = [cm[0] + a[0], cm[1] + a[1], cm[2] + a[2]];
    }
    for (i, q) in p[5..10].iter_mut().enumerate() {
        let f = (i as f64 + 0.5) / 5.0;
        *q = cm.map(|c| c * f);
    }
    let mut flat = [0.0; 3 * N_QUERY];
    for (f, q) in flat.chunks_exact_mut(3).zip(&p) {
        f.copy_from_slice(q);
    }
    flat
}

/// An instance with msr-125's flow parameters, initialised at t = 0, and
/// the value references of `query[..]` and `flow[..]`.
fn msr125_instance() -> (Local<OceanFlow>, Vec<u32>, Vec<u32>) {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/flow");
    let mut f = Local::<OceanFlow>::new("flow", Some(&data));
    // The flow parameters of scenarios/msr-125.toml.
    f.set_string("profile", "cnaps").unwrap();
    f.set_real("profile.time_offset", 868570.0).unwrap();
    f.set_boolean("turbulence.enabled", true).unwrap();
    f.set_real("turbulence.z_min", -70.1).unwrap();
    f.set_real("turbulence.z_max", 0.0).unwrap();
    f.set_real("origin_depth", 0.0).unwrap();
    f.init(0.0).unwrap();
    let vrs = |pattern: &str, comps: [&str; 3]| -> Vec<u32> {
        (1..=N_QUERY)
            .flat_map(|i| comps.map(|c| format!("{pattern}[{i}].{c}")))
            .map(|name| f.vr(&name, Kind::Real).unwrap())
            .collect()
    };
    let (query, flow) = (vrs("query", ["x", "y", "z"]), vrs("flow", ["u", "v", "w"]));
    (f, query, flow)
}

fn fmu_step<M: Measurement + 'static>(c: &mut Criterion<M>, pre: &str) {
    let (mut f, query, flow) = msr125_instance();
    let h = 0.01;
    let mut out = [0.0; 3 * N_QUERY];
    let mut k = 0u64;
    c.bench_function(&format!("{pre}/fmu_step/msr-125"), |b| {
        b.iter_batched_ref(
            // The points of step k, untimed (the master's buffer).
            || {
                k += 1;
                (k - 1, msr125_points((k - 1) as f64 * h))
            },
            |(k, points)| {
                f.set_reals(&query, &points[..]).unwrap();
                f.get_reals(&flow, &mut out).unwrap();
                f.step(*k as f64 * h, h).unwrap();
                black_box(&out);
            },
            BatchSize::SmallInput,
        )
    });
}

fn setup<M: Measurement + 'static>(c: &mut Criterion<M>, pre: &str) {
    let mut g = c.benchmark_group(format!("{pre}/setup"));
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

fn wall(c: &mut Criterion) {
    all(c, "wall");
}

/// `cpu/fmu_step_cold/msr-125`: the step of `fmu_step` with the caches
/// flushed before it (an 8 MiB write, untimed), as in a master where the
/// plant and the controller run between two calls of the flow. Thread CPU
/// time of the step alone, less the cost of reading the clock.
fn fmu_step_cold(c: &mut Criterion<ThreadCpu>) {
    let (mut f, query, flow) = msr125_instance();
    let h = 0.01;
    let mut out = [0.0; 3 * N_QUERY];
    let mut junk = vec![0u8; 8 << 20];
    let clock = (0..1000)
        .map(|_| {
            let t0 = thread_cpu();
            thread_cpu() - t0
        })
        .min()
        .unwrap();
    let mut k = 0u64;
    let mut g = c.benchmark_group("cpu/fmu_step_cold");
    g.sample_size(20);
    g.bench_function("msr-125", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                junk.iter_mut()
                    .step_by(64)
                    .for_each(|x| *x = x.wrapping_add(1));
                let points = msr125_points(k as f64 * h);
                let t0 = thread_cpu();
                f.set_reals(&query, &points).unwrap();
                f.get_reals(&flow, &mut out).unwrap();
                f.step(k as f64 * h, h).unwrap();
                total += (thread_cpu() - t0).saturating_sub(clock);
                black_box(&out);
                k += 1;
            }
            total
        })
    });
    g.finish();
}

fn cpu(_: &mut Criterion) {
    let mut c = Criterion::default()
        .configure_from_args()
        .with_measurement(ThreadCpu);
    fmu_step_cold(&mut c);
    all(&mut c, "cpu");
}

fn all<M: Measurement + 'static>(c: &mut Criterion<M>, pre: &str) {
    fmu_step(c, pre);
    eval(c, pre);
    eval_lines(c, pre);
    setup(c, pre);
}

criterion_group!(benches, wall, cpu);
criterion_main!(benches);
