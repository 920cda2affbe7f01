//! Per-call cost of the FMI layer on the hot path of a co-simulation step:
//! `fmi2SetReal` / `fmi2GetReal` of 1, 10 and 40 values and one
//! `fmi2DoStep` of MassSpringDamper (10 RK4 sub-steps), all through the C
//! ABI functions `fmu_testmodel::__fmi2_exports::fmi2*` with logging off
//! (the normal case of a master in production).
//!
//! Each benchmark runs twice: `wall/...` (wall-clock time) and `cpu/...`
//! (the thread's CPU time, `CLOCK_THREAD_CPUTIME_ID`, which on a shared
//! machine does not count the other jobs).
//!
//! `cargo bench -p fmu-testmodel --bench getset`
use bench_clock::ThreadCpu;
use criterion::measurement::Measurement;
use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use fmi_export::api::CallbackFunctions;
use fmi_export::{Declarations, Model};
use fmu_testmodel::{__fmi2_exports as fmi, MassSpringDamper};
use std::ffi::{c_void, CString};
use std::ptr::null_mut;

/// An instance in `stepComplete` at t = 0 (no logger: only errors would log).
struct Instance {
    c: *mut c_void,
    _cb: Box<CallbackFunctions>,
}

impl Instance {
    fn new() -> Self {
        let cb = Box::new(CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: null_mut(),
        });
        let name = CString::new("bench").unwrap();
        let guid = CString::new(fmi_export::guid::<MassSpringDamper>()).unwrap();
        unsafe {
            let c = fmi::fmi2Instantiate(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                std::ptr::null(),
                &*cb,
                0,
                0,
            );
            assert!(!c.is_null());
            assert_eq!(fmi::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(fmi::fmi2EnterInitializationMode(c), 0);
            assert_eq!(fmi::fmi2ExitInitializationMode(c), 0);
            Instance { c, _cb: cb }
        }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe { fmi::fmi2FreeInstance(self.c) }
    }
}

/// `n` value references cycling through `names`.
fn vrs(names: &[&str], n: usize) -> Vec<u32> {
    let mut d = Declarations::new();
    let _ = MassSpringDamper::new(&mut d);
    let vr: Vec<u32> = names.iter().map(|s| d.by_name(s).unwrap().vr).collect();
    (0..n).map(|i| vr[i % vr.len()]).collect()
}

fn set_get<M: Measurement + 'static>(c: &mut Criterion<M>, pre: &str) {
    let inst = Instance::new();
    // Settable in stepComplete: the input F and the tunable parameter c
    // (both with a range check: c has min = 0).
    let mut g = c.benchmark_group(format!("{pre}/fmi2SetReal"));
    for n in [1, 10, 40] {
        let vr = vrs(&["F", "c"], n);
        let val = vec![0.25; n];
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| unsafe {
                let s = fmi::fmi2SetReal(inst.c, vr.as_ptr(), n, black_box(val.as_ptr()));
                assert_eq!(s, 0);
            })
        });
    }
    g.finish();
    // Read the outputs and parameters after a step (no input set since, so
    // no model code runs: the layer's cost alone).
    unsafe { assert_eq!(fmi::fmi2DoStep(inst.c, 0.0, 0.01, 1), 0) };
    let mut g = c.benchmark_group(format!("{pre}/fmi2GetReal"));
    for n in [1, 10, 40] {
        let vr = vrs(&["x", "v", "a", "energy", "m", "k", "c", "F"], n);
        let mut out = vec![0.0; n];
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| unsafe {
                let s = fmi::fmi2GetReal(inst.c, vr.as_ptr(), n, out.as_mut_ptr());
                assert_eq!(s, 0);
                black_box(&out);
            })
        });
    }
    g.finish();
}

fn do_step<M: Measurement + 'static>(c: &mut Criterion<M>, pre: &str) {
    let inst = Instance::new();
    // Damping off: criterion runs millions of steps, and a damped state
    // decays into subnormal numbers, which made every step ~50x slower.
    let damping = vrs(&["damping.enabled"], 1);
    unsafe { assert_eq!(fmi::fmi2SetBoolean(inst.c, damping.as_ptr(), 1, &0), 0) };
    let h = 0.01;
    let mut k = 0u64;
    c.bench_function(&format!("{pre}/fmi2DoStep"), |b| {
        b.iter(|| unsafe {
            let s = fmi::fmi2DoStep(inst.c, k as f64 * h, h, 1);
            assert_eq!(s, 0);
            k += 1;
        })
    });
}

fn all<M: Measurement + 'static>(c: &mut Criterion<M>, pre: &str) {
    set_get(c, pre);
    do_step(c, pre);
}

fn wall(c: &mut Criterion) {
    all(c, "wall");
}

fn cpu(_: &mut Criterion) {
    let mut c = Criterion::default()
        .configure_from_args()
        .with_measurement(ThreadCpu);
    all(&mut c, "cpu");
}

criterion_group!(benches, wall, cpu);
criterion_main!(benches);
