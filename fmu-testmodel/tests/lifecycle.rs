//! Discard and the status queries, reset, panics, many instances in many
//! threads, and the committed model description.
mod common;
use common::*;
use fmu_testmodel::MassSpringDamper;
use std::ffi::CStr;

const H: f64 = 0.01;

#[test]
fn status_queries_tell_the_truth_before_during_and_after_a_discard() {
    let mut i = Inst::new("d");
    assert_eq!(i.set_real("test.discard_at", 0.025), OK);
    i.init(0.0);
    assert_eq!(i.status(DO_STEP_STATUS), (OK, OK));
    assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, 0.0));
    assert_eq!(i.bool_status(TERMINATED), (OK, false));
    let mut p = std::ptr::null();
    assert_eq!(
        unsafe { fmi::fmi2GetStringStatus(i.c, PENDING_STATUS, &mut p) },
        OK
    );
    assert_eq!(
        unsafe { CStr::from_ptr(p) }.to_str().unwrap(),
        "no asynchronous step is pending"
    );

    assert_eq!(i.step(0.0, H), OK);
    assert_eq!(i.step(H, H), OK);
    let saved = i.get_state();
    assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, 2.0 * H));
    let before = i.all_values();

    // The step from 0.02 reaches 0.025: discard.
    assert_eq!(i.step(2.0 * H, H), DISCARD);
    let r = i.records().pop().unwrap();
    assert_eq!(
        (r.status, r.category.as_str()),
        (DISCARD, "logStatusDiscard")
    );
    assert_eq!(
        r.message,
        "fmi2DoStep at t = 0.02: test.discard_at = 0.025 reached"
    );
    assert_eq!(i.status(DO_STEP_STATUS), (OK, DISCARD));
    assert_eq!(
        i.real_status(LAST_SUCCESSFUL_TIME),
        (OK, 2.0 * H),
        "the start of the failed step"
    );
    assert_eq!(
        i.bool_status(TERMINATED),
        (OK, true),
        "the model asks to stop"
    );
    assert_eq!(
        i.all_values(),
        before,
        "outputs are those of the last good point"
    );
    assert_eq!(i.step(2.0 * H, H), ERROR, "no step in stepFailed");

    // The master's way on: go back and take a shorter step.
    assert_eq!(i.set_state(saved), OK);
    assert_eq!(i.bool_status(TERMINATED), (OK, false));
    assert_eq!(i.status(DO_STEP_STATUS), (OK, OK));
    assert_eq!(i.step(2.0 * H, 0.004), OK);
    assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, 2.0 * H + 0.004));
    assert_eq!(i.step(2.0 * H + 0.004, 0.004), DISCARD);
    // Or terminate: the queries still answer.
    assert_eq!(i.terminate(), OK);
    assert_eq!(i.bool_status(TERMINATED), (OK, true));
    assert_eq!(i.status(DO_STEP_STATUS), (OK, DISCARD));
    i.free_state(saved);
}

/// A lone run with the given mass: the reference for the comparisons.
fn lone_run(m: f64, n: usize) -> Vec<[u64; 4]> {
    let mut i = Inst::new("lone");
    assert_eq!(i.set_real("m", m), OK);
    i.init(0.0);
    trajectory(&mut i, 0, n, H)
}

#[test]
fn reset_from_every_state_then_a_rerun_gives_the_same_result() {
    let expect = lone_run(2.0, 50);
    // (how to get into the state, the state's name)
    let into: [(&str, Setup); 6] = [
        ("instantiated", |_| {}),
        ("initializationMode", |i| {
            i.setup(0.0);
            i.enter_init();
        }),
        ("stepComplete", |i| {
            i.init(0.0);
            trajectory(i, 0, 10, H);
        }),
        ("stepFailed", |i| {
            i.set_real("test.discard_at", 0.001);
            i.init(0.0);
            assert_eq!(i.step(0.0, H), DISCARD);
        }),
        ("terminated", |i| {
            i.init(0.0);
            trajectory(i, 0, 3, H);
            i.terminate();
        }),
        ("error", |i| {
            i.init(0.0);
            assert_eq!(i.step(9.0, H), ERROR);
        }),
    ];
    for (state, go) in into {
        let mut i = Inst::new("r");
        // Parameters changed before the reset must return to their defaults.
        assert_eq!(i.set_real("k", 3.0), OK);
        assert_eq!(i.set_string("label", "changed"), OK);
        go(&mut i);
        assert_eq!(i.reset(), OK, "reset from {state}: {:?}", i.errors());
        assert_eq!(
            i.setup(0.0),
            OK,
            "after reset from {state} the instance is instantiated"
        );
        assert_eq!(i.enter_init(), OK);
        assert_eq!(i.real("k"), 10.0, "{state}");
        assert_eq!(i.string("label"), "spring", "{state}");
        assert_eq!(i.real("test.discard_at"), -1.0, "{state}");
        assert_eq!(i.reset(), OK);
        assert_eq!(i.set_real("m", 2.0), OK);
        i.init(0.0);
        assert_eq!(
            trajectory(&mut i, 0, 50, H),
            expect,
            "rerun after reset from {state}"
        );
    }
}

#[test]
fn a_panic_is_fatal_with_a_message_and_the_process_lives_on() {
    let mut i = Inst::new("p");
    assert_eq!(i.set_real("test.panic_at", 0.03), OK);
    i.init(0.0);
    assert_eq!(i.step(0.0, H), OK);
    assert_eq!(i.step(H, H), OK);
    assert_eq!(i.step(2.0 * H, H), FATAL);
    let r = i.records().pop().unwrap();
    assert_eq!((r.status, r.category.as_str()), (FATAL, "logStatusFatal"));
    assert_eq!(
        r.message,
        "fmi2DoStep: internal error (panic): test.panic_at = 0.03 reached"
    );
    // Nothing else works; freeing does.
    assert_eq!(i.step(3.0 * H, H), ERROR);
    assert_eq!(i.reset(), ERROR);
    assert_eq!(i.set_state(std::ptr::null_mut()), ERROR);
    assert!(i.last_error().ends_with("may not be called in state fatal"));
    drop(i);
    // And a new instance runs as if nothing happened.
    assert_eq!(lone_run(1.0, 20), lone_run(1.0, 20));
}

#[test]
fn a_panic_in_one_thread_leaves_the_others_alone() {
    let expect = lone_run(1.3, 200);
    let handles: Vec<_> = (0..4)
        .map(|k| {
            std::thread::spawn(move || {
                let mut i = Inst::new(&format!("t{k}"));
                assert_eq!(i.set_real("m", 1.3), OK);
                if k == 2 {
                    assert_eq!(i.set_real("test.panic_at", 0.5), OK);
                }
                i.init(0.0);
                let mut out = Vec::new();
                for n in 0..200 {
                    let t = n as f64 * H;
                    i.set_real("F", (3.0 * t).sin());
                    match i.step(t, H) {
                        OK => out.push(n),
                        FATAL => return None,
                        s => panic!("status {s}"),
                    }
                }
                Some(trajectory_tail(&mut i))
            })
        })
        .collect();
    let results: Vec<_> = handles
        .into_iter()
        .map(|h| h.join().expect("thread lives"))
        .collect();
    assert!(
        results[2].is_none(),
        "thread 2's instance panicked and reported fatal"
    );
    for (k, r) in results.iter().enumerate().filter(|(k, _)| *k != 2) {
        assert_eq!(r.unwrap(), expect[199], "thread {k}");
    }
}

fn trajectory_tail(i: &mut Inst) -> [u64; 4] {
    let (s, v) = i.get_reals(&[vr("x"), vr("v"), vr("a"), vr("energy")]);
    assert_eq!(s, OK);
    [
        v[0].to_bits(),
        v[1].to_bits(),
        v[2].to_bits(),
        v[3].to_bits(),
    ]
}

#[test]
fn many_instances_in_many_threads_match_lone_runs() {
    let masses = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0];
    let expect: Vec<_> = masses.iter().map(|m| lone_run(*m, 300)).collect();
    let handles: Vec<_> = masses
        .iter()
        .map(|&m| {
            std::thread::spawn(move || {
                // Two instances per thread, stepped interleaved.
                let mut a = Inst::new("a");
                let mut b = Inst::new("b");
                for i in [&mut a, &mut b] {
                    assert_eq!(i.set_real("m", m), OK);
                    i.init(0.0);
                }
                let (mut ta, mut tb) = (Vec::new(), Vec::new());
                for n in 0..300 {
                    ta.extend(trajectory(&mut a, n, 1, H));
                    tb.extend(trajectory(&mut b, n, 1, H));
                }
                (ta, tb)
            })
        })
        .collect();
    for (h, e) in handles.into_iter().zip(&expect) {
        let (ta, tb) = h.join().unwrap();
        assert_eq!(&ta, e);
        assert_eq!(&tb, e);
    }
}

#[test]
fn an_instance_can_move_to_another_thread() {
    let expect = lone_run(1.0, 100);
    let mut i = Inst::new("mover");
    assert_eq!(i.set_real("m", 1.0), OK);
    i.init(0.0);
    let first = trajectory(&mut i, 0, 50, H);
    let (i, second) = std::thread::spawn(move || {
        let mut i = i;
        let second = trajectory(&mut i, 50, 50, H);
        (i, second)
    })
    .join()
    .unwrap();
    drop(i);
    assert_eq!([first, second].concat(), expect);
}

#[test]
fn the_oscillator_is_right() {
    // Undamped, x = x0 cos(omega0 t), omega0 = sqrt(k/m) = sqrt(10); RK4 with
    // 10 sub-steps of 1 ms: global error ~ (omega0 dt)^4 omega0 t ~ 1e-10.
    let mut i = Inst::new("phys");
    assert_eq!(i.set_boolean("damping.enabled", false), OK);
    i.init(0.0);
    for n in 0..500 {
        assert_eq!(i.step(n as f64 * H, H), OK);
    }
    let t = 500.0 * H;
    let w = 10f64.sqrt();
    assert!((i.real("x") - (w * t).cos()).abs() < 1e-9);
    assert!((i.real("v") + w * (w * t).sin()).abs() < 1e-8);
    // Energy is conserved to the same order.
    assert!((i.real("energy") - 5.0).abs() < 1e-8);
    assert_eq!(i.integer("steps"), 500);
    assert_eq!(i.string("tag"), "spring#500");
    assert_eq!(i.real("omega0"), w);
}

#[test]
fn direct_feedthrough_output_follows_its_input_within_a_communication_point() {
    let mut i = Inst::new("ft");
    i.init(0.0);
    let a0 = i.real("a");
    assert_eq!(i.set_real("F", 4.0), OK);
    // a = (F - k x - c v) / m: F enters with weight 1/m = 1.
    assert_eq!(i.real("a"), a0 + 4.0);
    assert_eq!(i.real("x"), 1.0, "x does not depend on F within the point");
}

#[test]
fn the_committed_model_description_matches_the_declarations() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap();
    fmi_export::check_committed_model_description::<MassSpringDamper>(root).unwrap();
}

/// Models that fail where MassSpringDamper cannot: while being created,
/// and with a NaN output at initialization.
mod broken {
    use fmi_export::{
        Context, Declarations, DefaultExperiment, Model, ModelInfo, Real, StepFailure,
    };
    use serde::{Deserialize, Serialize};

    pub fn info(id: &'static str) -> ModelInfo {
        ModelInfo {
            model_name: id,
            model_identifier: id,
            description: "a broken model for the layer's tests",
            author: "",
            version: "1",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                tolerance: 1e-6,
                step_size: 0.1,
            },
            documentation: "",
            resources: &[],
        }
    }

    pub mod panics_in_new {
        use super::*;
        #[derive(Clone, Serialize, Deserialize)]
        pub struct PanicsInNew;
        impl Model for PanicsInNew {
            fn info() -> ModelInfo {
                info("PanicsInNew")
            }
            fn new(_: &mut Declarations) -> Self {
                panic!("cannot declare my variables")
            }
            fn initialize(&mut self, _: &mut Context) -> Result<(), String> {
                Ok(())
            }
            fn do_step(&mut self, _: &mut Context, _: f64, _: f64) -> Result<(), StepFailure> {
                Ok(())
            }
        }
        fmi_export::export_fmu!(PanicsInNew);
    }

    pub mod nan_at_init {
        use super::*;
        #[derive(Clone, Serialize, Deserialize)]
        pub struct NanAtInit {
            /// Handles do not serialize: declared again after a restore.
            #[serde(skip, default = "NanAtInit::fresh_y")]
            pub y: Real,
        }
        impl NanAtInit {
            fn fresh_y() -> Real {
                Self::new(&mut Declarations::new()).y
            }
        }
        impl Model for NanAtInit {
            fn info() -> ModelInfo {
                info("NanAtInit")
            }
            fn new(d: &mut Declarations) -> Self {
                NanAtInit {
                    y: d.real("y").output().depends_on(&[]).build(),
                }
            }
            fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
                ctx.v[self.y] = f64::NAN;
                Ok(())
            }
            fn do_step(&mut self, _: &mut Context, _: f64, _: f64) -> Result<(), StepFailure> {
                Ok(())
            }
        }
        fmi_export::export_fmu!(NanAtInit);
    }
}

#[test]
fn a_panic_while_instantiating_gives_null_and_a_fatal_message() {
    use broken::panics_in_new::__fmi2_exports as p;
    let rec = fmi2_types::logger::Recorder::new();
    let cb = rec.callbacks();
    let c = unsafe {
        p::fmi2Instantiate(
            c"new".as_ptr(),
            CO_SIMULATION,
            c"{any}".as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        )
    };
    assert!(c.is_null());
    let r = rec.records().pop().expect("a message");
    assert_eq!(
        (r.instance.as_str(), r.status, r.category.as_str()),
        ("new", FATAL, "logStatusFatal")
    );
    assert_eq!(
        r.message,
        "fmi2Instantiate: internal error (panic): cannot declare my variables"
    );
}

#[test]
fn a_nan_output_at_initialization_is_never_handed_out() {
    use broken::nan_at_init::{__fmi2_exports as n, NanAtInit};
    let rec = fmi2_types::logger::Recorder::new();
    let cb = rec.callbacks();
    let guid = std::ffi::CString::new(fmi_export::guid::<NanAtInit>()).unwrap();
    unsafe {
        for read_first in [true, false] {
            let c = n::fmi2Instantiate(
                c"nan".as_ptr(),
                CO_SIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
            );
            assert!(!c.is_null());
            assert_eq!(n::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(n::fmi2EnterInitializationMode(c), OK);
            let mut y = 1.0;
            if read_first {
                assert_eq!(n::fmi2GetReal(c, &0, 1, &mut y), ERROR);
                assert_eq!(
                    rec.records().pop().unwrap().message,
                    "fmi2GetReal: the model computed `y` = NaN"
                );
            } else {
                assert_eq!(n::fmi2ExitInitializationMode(c), ERROR);
                assert_eq!(
                    rec.records().pop().unwrap().message,
                    "fmi2ExitInitializationMode: the model computed `y` = NaN"
                );
            }
            n::fmi2FreeInstance(c);
        }
    }
}
