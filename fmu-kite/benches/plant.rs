//! Cost of one simulated second of the plant alone (10 ms communication
//! steps, inputs held), at the default settings and against N and the
//! integration method. Real-time factor = 1 s / (time per iteration).
//!
//! Measured in the thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`), not the
//! wall clock: on a shared machine the wall clock counts the time the
//! thread waits for a core (measured: 270 to 980 us per simulated second
//! at N = 5 in the same run under a load of 4).
use bench_clock::{thread_cpu, ThreadCpu};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fmi_export::local::Local;
use fmu_kite::study::reference_table;
use fmu_kite::{Inputs, KitePlant, Method, Params, Plant, DEFAULT_COMM_STEP};
use nalgebra::Vector3;
use std::path::Path;
use std::time::Duration;

/// A plant flying open-loop loops (see `study::OpenLoop`) after 20 s.
fn flying(links: usize, method: Method, step: f64) -> (Plant, Inputs) {
    let mut p = Params::default();
    p.tether.links = links;
    p.solver.method = method;
    p.solver.max_step = step;
    let mut plant = Plant::new(p, reference_table()).unwrap();
    let mut u = Inputs::uniform(Vector3::new(1.43, 0.0, 0.0));
    u.deflections = [0.02, 0.0, 0.0];
    for _ in 0..2000 {
        plant.advance(&u, DEFAULT_COMM_STEP).unwrap();
    }
    (plant, u)
}

fn one_second(plant: &mut Plant, u: &Inputs) {
    for _ in 0..100 {
        plant.advance(u, DEFAULT_COMM_STEP).unwrap();
    }
}

fn bench(c: &mut Criterion<ThreadCpu>) {
    let mut g = c.benchmark_group("plant_1s");
    let default_step = fmu_kite::DEFAULT_INTERNAL_STEP;
    for links in [1, 2, 5, 10, 20, 27] {
        let (plant, u) = flying(links, Method::Ros2, default_step);
        g.bench_with_input(BenchmarkId::new("ros2_N", links), &links, |b, _| {
            b.iter_batched_ref(
                || plant.clone(),
                |p| one_second(p, &u),
                criterion::BatchSize::SmallInput,
            )
        });
    }
    let n = fmu_kite::DEFAULT_LINKS;
    // Explicit RK4 at the largest step that is stable for N = 5 (measured:
    // 4e-4 s diverges, 2e-4 s runs).
    for (name, method, step) in [
        ("rk4_2e-4", Method::Rk4, 2e-4),
        ("implicit_euler_3.3e-3", Method::ImplicitEuler, default_step),
    ] {
        let (plant, u) = flying(n, method, step);
        g.bench_function(name, |b| {
            b.iter_batched_ref(
                || plant.clone(),
                |p| one_second(p, &u),
                criterion::BatchSize::SmallInput,
            )
        });
    }
    g.finish();

    // The whole FMI path: 96 flow inputs set, outputs read every step. A
    // fresh instance per sample; the winch sits mid-water (100 m deep in
    // 200 m) so that the open-loop loops, which drift towards elevation 0,
    // stay in the water however long criterion runs.
    let res = Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/kite");
    c.bench_function("fmu_1s_default", |b| {
        b.iter_custom(|seconds| {
            let mut k = Local::<KitePlant>::new("bench", Some(&res));
            let decl = k.declarations();
            let vr = |n: &str| decl.by_name(n).unwrap().vr;
            let flow: Vec<u32> = (1..=32)
                .flat_map(|i| ["u", "v", "w"].map(|c| vr(&format!("flow[{i}].{c}"))))
                .collect();
            let outs: Vec<u32> = ["kite.x", "kite.y", "kite.z", "tether.tension", "power"]
                .map(vr)
                .to_vec();
            let mut values = vec![0.0; flow.len()];
            for v in values.iter_mut().step_by(3) {
                *v = 1.43;
            }
            k.set_reals(&flow, &values).unwrap();
            k.set_real("ctrl.aileron", 0.02).unwrap();
            k.set_real("site.origin_depth", 100.0).unwrap();
            k.set_real("site.water_depth", 200.0).unwrap();
            k.init(0.0).unwrap();
            let mut out = vec![0.0; outs.len()];
            let mut t = 0.0;
            let start = thread_cpu();
            for _ in 0..seconds * 100 {
                k.set_reals(&flow, &values).unwrap();
                k.step(t, DEFAULT_COMM_STEP).unwrap();
                k.get_reals(&outs, &mut out).unwrap();
                t += DEFAULT_COMM_STEP;
            }
            thread_cpu() - start
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .with_measurement(ThreadCpu)
        .sample_size(20)
        .measurement_time(Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
