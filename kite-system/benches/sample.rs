//! Cost of one communication step of the controller FMU as a master drives
//! it, through the FMI layer's code path (`fmi_export::local::Local`, the
//! same as the C entry points):
//! - `*/set+get+doStep`: set the 17 inputs, get the four commands, step
//!   10 ms (the Jacobi master of kitesim and of the closed-loop tests);
//! - `*/set+doStep`: set the inputs and step without reading the
//!   feed-through outputs first (a Gauss-Seidel master that reads them
//!   after the step).
//!
//! The inputs replay the first 120 s of the closed-loop defaults run (three
//! FMUs, recorded once at start-up), so the controller sees a launch, real
//! tracking errors, lap ends and spooling. At the end of the recording the
//! controller is instantiated afresh, outside the timed part.
//!
//! Each benchmark runs twice: `wall/...` (wall-clock time) and `cpu/...`
//! (the thread's CPU time, `CLOCK_THREAD_CPUTIME_ID`): on a shared machine
//! the wall time also counts the other jobs, the CPU time is the cost on
//! one core.
//!
//! `cargo bench -p kite-system --bench sample`

use bench_clock::{thread_cpu, ThreadCpu};
use criterion::measurement::Measurement;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fmi_export::local::Local;
use fmi_export::params::declarations_of;
use fmi_export::Kind;
use fmi_master::master::{Demand, Observer, Store};
use fmi_master::md::VarType;
use fmu_controller::{InputVars, KiteController, DEFAULT_STEP};
use kite_system::{Setup, System};
use std::path::Path;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// The controller's inputs, in its declaration order.
fn input_names() -> Vec<String> {
    let d = declarations_of::<InputVars>();
    d.variables().iter().map(|v| v.name.clone()).collect()
}
const COMMANDS: [&str; 4] = [
    "ctrl.aileron",
    "ctrl.elevator",
    "ctrl.rudder",
    "ctrl.winch_speed",
];
/// Length of the recording, s.
const RECORDED: f64 = 120.0;

/// Keeps the controller's inputs (the plant outputs of the same names) at
/// every communication point, up to `steps` points.
struct Recording {
    slots: Vec<(VarType, usize)>,
    steps: usize,
    inputs: Vec<Vec<f64>>,
}

impl Observer for Recording {
    fn demand(&self) -> Option<Demand> {
        Some(Demand {
            every: u64::MAX,
            always: self.slots.clone(),
        })
    }

    fn sample(&mut self, _k: u64, _t: f64, store: &Store) {
        if self.inputs.len() < self.steps {
            self.inputs
                .push(self.slots.iter().map(|s| store.value_f64(*s)).collect());
        }
    }

    fn done(&self) -> bool {
        self.inputs.len() == self.steps
    }
}

/// The controller's inputs at every communication point of the closed-loop
/// defaults run.
fn record() -> Vec<Vec<f64>> {
    let sys = System::new(&Setup::default(), DEFAULT_STEP).unwrap();
    let store = sys.layout();
    let mut rec = Recording {
        slots: input_names()
            .iter()
            .map(|n| store.numeric(n).unwrap())
            .collect(),
        steps: (RECORDED / DEFAULT_STEP).round() as usize,
        inputs: Vec::new(),
    };
    sys.run(RECORDED, &mut rec).unwrap();
    rec.inputs
}

struct Controller {
    fmu: Local<KiteController>,
    inputs: Vec<u32>,
    commands: Vec<u32>,
    k: usize,
}

impl Controller {
    fn new() -> Controller {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let mut fmu = Local::<KiteController>::new("bench", Some(&root.join("data/kite")));
        fmu.init(0.0).unwrap();
        let vr = |n: &str| fmu.vr(n, Kind::Real).unwrap();
        let inputs = input_names().iter().map(|n| vr(n)).collect();
        let commands = COMMANDS.iter().map(|n| vr(n)).collect();
        Controller {
            fmu,
            inputs,
            commands,
            k: 0,
        }
    }

    /// Communication step `k` of the recording.
    fn step(&mut self, x: &[f64], get: bool) {
        let mut out = [0.0; 4];
        self.fmu.set_reals(&self.inputs, x).unwrap();
        if get {
            self.fmu.get_reals(&self.commands, &mut out).unwrap();
        }
        self.fmu
            .step(self.k as f64 * DEFAULT_STEP, DEFAULT_STEP)
            .unwrap();
        black_box(out);
        self.k += 1;
    }
}

/// `iters` communication steps, timed by `clock`; the restarts at the end
/// of the recording are not timed.
fn run(
    trace: &[Vec<f64>],
    c: &mut Controller,
    iters: u64,
    get: bool,
    clock: fn() -> Duration,
) -> Duration {
    let mut total = Duration::ZERO;
    let mut left = iters as usize;
    while left > 0 {
        if c.k == trace.len() {
            *c = Controller::new();
        }
        let n = left.min(trace.len() - c.k);
        let t0 = clock();
        for _ in 0..n {
            let x = &trace[c.k];
            c.step(x, get);
        }
        total += clock() - t0;
        left -= n;
    }
    total
}

fn all<M: Measurement<Value = Duration> + 'static>(
    c: &mut Criterion<M>,
    pre: &str,
    clock: fn() -> Duration,
) {
    let trace = trace();
    for (name, get) in [("set+get+doStep", true), ("set+doStep", false)] {
        let mut ctrl = Controller::new();
        c.bench_function(&format!("{pre}/{name}"), |b| {
            b.iter_custom(|iters| run(trace, &mut ctrl, iters, get, clock))
        });
    }
}

fn trace() -> &'static [Vec<f64>] {
    static TRACE: OnceLock<Vec<Vec<f64>>> = OnceLock::new();
    TRACE.get_or_init(record)
}

fn wall_clock() -> Duration {
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now).elapsed()
}

fn wall(c: &mut Criterion) {
    all(c, "wall", wall_clock);
}

fn cpu(_: &mut Criterion) {
    let mut c = Criterion::default()
        .configure_from_args()
        .with_measurement(ThreadCpu);
    all(&mut c, "cpu", thread_cpu);
}

criterion_group!(benches, wall, cpu);
criterion_main!(benches);
