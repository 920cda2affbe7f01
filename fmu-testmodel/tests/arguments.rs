//! Every argument check of the layer through the real entry points: each
//! bad argument gives fmi2Error with a logged message naming the function
//! and the variable, and changes no value.
mod common;
use common::*;
use std::ffi::{c_char, c_int, CString};
use std::ptr::{null, null_mut};

fn in_instantiated(_: &mut Inst) {}
fn in_init(i: &mut Inst) {
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
}
/// StepComplete after a few steps with a force, so values are not defaults.
fn in_step_complete(i: &mut Inst) {
    i.init(0.0);
    trajectory(i, 0, 5, 0.01);
}
const SETUPS: [(&str, Setup); 3] = [
    ("instantiated", in_instantiated),
    ("initializationMode", in_init),
    ("stepComplete", in_step_complete),
];

/// `bad` is refused after `setup`: fmi2Error, a message containing every
/// fragment, the instance in `error`, and every value equal to that of a
/// twin that had the same history but not the bad call.
fn refused(setup: fn(&mut Inst), bad: impl Fn(&mut Inst) -> c_int, fragments: &[&str]) {
    let (mut a, mut twin) = (Inst::new("a"), Inst::new("a"));
    setup(&mut a);
    setup(&mut twin);
    a.log.take();
    assert_eq!(
        bad(&mut a),
        ERROR,
        "expected a refusal containing {fragments:?}"
    );
    let msg = a.last_error();
    for f in fragments {
        assert!(msg.contains(f), "message {msg:?} lacks {f:?}");
    }
    // Both into `error` (where fmi2Get* is allowed) the same harmless way.
    assert_eq!(unsafe { fmi::fmi2CancelStep(twin.c) }, ERROR);
    a.log.take();
    assert_eq!(unsafe { fmi::fmi2CancelStep(a.c) }, ERROR);
    assert!(
        a.last_error().ends_with("in state error"),
        "{}",
        a.last_error()
    );
    assert_eq!(
        a.all_values(),
        twin.all_values(),
        "the refused call changed a value: {msg}"
    );
}

fn accepted(setup: fn(&mut Inst), good: impl Fn(&mut Inst) -> c_int) {
    let mut a = Inst::new("a");
    setup(&mut a);
    assert_eq!(good(&mut a), OK, "{:?}", a.errors());
}

#[test]
fn null_arrays_with_nonzero_length() {
    let x = vr("x");
    for (_, setup) in &SETUPS[1..] {
        refused(
            *setup,
            |i| unsafe { fmi::fmi2GetReal(i.c, null(), 1, &mut 0.0) },
            &["fmi2GetReal", "vr is NULL"],
        );
        refused(
            *setup,
            |i| unsafe { fmi::fmi2GetReal(i.c, &x, 1, null_mut()) },
            &["fmi2GetReal", "value is NULL"],
        );
        refused(
            *setup,
            |i| unsafe { fmi::fmi2GetInteger(i.c, null(), 1, &mut 0) },
            &["fmi2GetInteger", "vr is NULL"],
        );
        refused(
            *setup,
            |i| unsafe { fmi::fmi2GetInteger(i.c, &vr("steps"), 1, null_mut()) },
            &["value is NULL"],
        );
        refused(
            *setup,
            |i| unsafe { fmi::fmi2GetBoolean(i.c, null(), 1, &mut 0) },
            &["fmi2GetBoolean", "vr is NULL"],
        );
        refused(
            *setup,
            |i| unsafe { fmi::fmi2GetBoolean(i.c, &vr("damping.enabled"), 1, null_mut()) },
            &["value is NULL"],
        );
        refused(
            *setup,
            |i| unsafe { fmi::fmi2GetString(i.c, null(), 1, &mut null()) },
            &["fmi2GetString", "vr is NULL"],
        );
        refused(
            *setup,
            |i| unsafe { fmi::fmi2GetString(i.c, &vr("tag"), 1, null_mut()) },
            &["value is NULL"],
        );
    }
    for (_, setup) in SETUPS {
        let c = vr("c");
        refused(
            setup,
            |i| unsafe { fmi::fmi2SetReal(i.c, null(), 1, &1.0) },
            &["fmi2SetReal", "vr is NULL"],
        );
        refused(
            setup,
            |i| unsafe { fmi::fmi2SetReal(i.c, &c, 1, null()) },
            &["fmi2SetReal", "value is NULL"],
        );
        refused(
            setup,
            |i| unsafe { fmi::fmi2SetInteger(i.c, null(), 1, &1) },
            &["fmi2SetInteger", "vr is NULL"],
        );
        refused(
            setup,
            |i| unsafe { fmi::fmi2SetBoolean(i.c, null(), 1, &1) },
            &["fmi2SetBoolean", "vr is NULL"],
        );
        refused(
            setup,
            |i| unsafe { fmi::fmi2SetBoolean(i.c, &vr("damping.enabled"), 1, null()) },
            &["value is NULL"],
        );
        refused(
            setup,
            |i| unsafe { fmi::fmi2SetString(i.c, null(), 1, &c"s".as_ptr()) },
            &["fmi2SetString", "vr is NULL"],
        );
    }
    // One NULL string among the values: named by its variable.
    refused(
        in_instantiated,
        |i| unsafe { fmi::fmi2SetString(i.c, &vr("label"), 1, &null()) },
        &["`label`", "NULL"],
    );
}

#[test]
fn unknown_value_references() {
    let n = decl().variables().len() as u32;
    for bad in [n, n + 1, 999, u32::MAX] {
        let text = format!("value reference {bad} does not exist");
        let t = text.as_str();
        refused(
            in_step_complete,
            |i| unsafe { fmi::fmi2GetReal(i.c, &bad, 1, &mut 0.0) },
            &["fmi2GetReal", t],
        );
        refused(
            in_step_complete,
            |i| unsafe { fmi::fmi2GetInteger(i.c, &bad, 1, &mut 0) },
            &["fmi2GetInteger", t],
        );
        refused(
            in_step_complete,
            |i| unsafe { fmi::fmi2GetBoolean(i.c, &bad, 1, &mut 0) },
            &["fmi2GetBoolean", t],
        );
        refused(
            in_step_complete,
            |i| unsafe { fmi::fmi2GetString(i.c, &bad, 1, &mut null()) },
            &["fmi2GetString", t],
        );
        refused(
            in_step_complete,
            |i| unsafe { fmi::fmi2SetReal(i.c, &bad, 1, &1.0) },
            &["fmi2SetReal", t],
        );
        refused(
            in_step_complete,
            |i| unsafe { fmi::fmi2SetInteger(i.c, &bad, 1, &1) },
            &["fmi2SetInteger", t],
        );
        refused(
            in_step_complete,
            |i| unsafe { fmi::fmi2SetBoolean(i.c, &bad, 1, &1) },
            &["fmi2SetBoolean", t],
        );
        refused(
            in_step_complete,
            |i| unsafe { fmi::fmi2SetString(i.c, &bad, 1, &c"s".as_ptr()) },
            &["fmi2SetString", t],
        );
        // A good reference before the bad one is not written either.
        refused(
            in_step_complete,
            |i| i.set_reals(&[vr("F"), bad], &[5.0, 1.0]),
            &[t],
        );
    }
}

#[test]
fn wrong_types() {
    // (variable, its type) for one variable of each type.
    let vars = [
        ("x", "Real"),
        ("steps", "Integer"),
        ("damping.enabled", "Boolean"),
        ("tag", "String"),
    ];
    for (name, kind) in vars {
        let r = vr(name);
        let what = format!("`{name}` (value reference {r}) is of type {kind}, not ");
        let w = what.as_str();
        if kind != "Real" {
            refused(
                in_step_complete,
                |i| unsafe { fmi::fmi2GetReal(i.c, &r, 1, &mut 0.0) },
                &["fmi2GetReal", w, "not Real"],
            );
            refused(
                in_instantiated,
                |i| unsafe { fmi::fmi2SetReal(i.c, &r, 1, &1.0) },
                &["fmi2SetReal", w],
            );
        }
        if kind != "Integer" {
            refused(
                in_step_complete,
                |i| unsafe { fmi::fmi2GetInteger(i.c, &r, 1, &mut 0) },
                &["fmi2GetInteger", w, "not Integer"],
            );
            refused(
                in_instantiated,
                |i| unsafe { fmi::fmi2SetInteger(i.c, &r, 1, &1) },
                &["fmi2SetInteger", w],
            );
        }
        if kind != "Boolean" {
            refused(
                in_step_complete,
                |i| unsafe { fmi::fmi2GetBoolean(i.c, &r, 1, &mut 0) },
                &["fmi2GetBoolean", w, "not Boolean"],
            );
            refused(
                in_instantiated,
                |i| unsafe { fmi::fmi2SetBoolean(i.c, &r, 1, &1) },
                &["fmi2SetBoolean", w],
            );
        }
        if kind != "String" {
            refused(
                in_step_complete,
                |i| unsafe { fmi::fmi2GetString(i.c, &r, 1, &mut null()) },
                &["fmi2GetString", w, "not String"],
            );
            refused(
                in_instantiated,
                |i| unsafe { fmi::fmi2SetString(i.c, &r, 1, &c"s".as_ptr()) },
                &["fmi2SetString", w],
            );
        }
    }
}

#[test]
fn outputs_and_calculated_parameters_are_never_settable() {
    for (state, setup) in SETUPS {
        for (name, what) in [
            ("x", "an output"),
            ("a", "an output"),
            ("omega0", "a calculated parameter"),
        ] {
            let text = format!(
                "`{name}` (value reference {}) is {what} and cannot be set in state {state}",
                vr(name)
            );
            refused(setup, |i| i.set_real(name, 1.0), &["fmi2SetReal", &text]);
        }
        refused(
            setup,
            |i| i.set_integer("steps", 3),
            &["fmi2SetInteger", "`steps`", "an output", state],
        );
        refused(
            setup,
            |i| i.set_string("tag", "t"),
            &["fmi2SetString", "`tag`", "an output", state],
        );
    }
}

#[test]
fn fixed_parameters_only_before_the_first_step() {
    for (_, setup) in &SETUPS[..2] {
        accepted(*setup, |i| i.set_real("m", 2.0));
        accepted(*setup, |i| i.set_integer("substeps", 20));
        accepted(*setup, |i| i.set_string("label", "other"));
    }
    let s = "in state stepComplete";
    refused(
        in_step_complete,
        |i| i.set_real("m", 2.0),
        &[
            "fmi2SetReal",
            "`m` (value reference 1) is a fixed parameter",
            s,
        ],
    );
    refused(
        in_step_complete,
        |i| i.set_integer("substeps", 20),
        &["fmi2SetInteger", "`substeps`", "fixed parameter", s],
    );
    refused(
        in_step_complete,
        |i| i.set_string("label", "x"),
        &["fmi2SetString", "`label`", "fixed parameter", s],
    );
    // Tunable parameters and inputs are settable in all three states.
    for (_, setup) in SETUPS {
        accepted(setup, |i| i.set_real("c", 0.9));
        accepted(setup, |i| i.set_boolean("damping.enabled", false));
        accepted(setup, |i| i.set_real("F", 2.0));
    }
}

#[test]
fn non_finite_reals_into_inputs_and_parameters() {
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (_, setup) in SETUPS {
            for name in ["F", "c"] {
                let text = format!(
                    "`{name}` (value reference {}) cannot be set to {x}",
                    vr(name)
                );
                refused(setup, |i| i.set_real(name, x), &["fmi2SetReal", &text]);
            }
        }
        for (_, setup) in &SETUPS[..2] {
            refused(
                *setup,
                |i| i.set_real("m", x),
                &["fmi2SetReal", "`m`", "cannot be set to"],
            );
        }
        // The good values before the bad one in the same call stay unset.
        refused(
            in_step_complete,
            |i| i.set_reals(&[vr("F"), vr("c")], &[3.0, x]),
            &["`c`"],
        );
    }
}

#[test]
fn values_outside_min_max() {
    refused(
        in_instantiated,
        |i| i.set_real("m", 0.0),
        &[
            "fmi2SetReal",
            "`m` = 0 is outside its range [0.000000001, inf]",
        ],
    );
    refused(
        in_init,
        |i| i.set_real("k", -1.0),
        &["`k` = -1 is outside its range [0, inf]"],
    );
    refused(
        in_step_complete,
        |i| i.set_real("c", -0.1),
        &["`c` = -0.1 is outside its range"],
    );
    refused(
        in_instantiated,
        |i| i.set_integer("substeps", 0),
        &[
            "fmi2SetInteger",
            "`substeps` = 0 is outside its range [1, 100000]",
        ],
    );
    refused(
        in_instantiated,
        |i| i.set_integer("substeps", 100_001),
        &["`substeps` = 100001"],
    );
    // The bounds themselves are inside.
    accepted(in_instantiated, |i| i.set_real("k", 0.0));
    accepted(in_instantiated, |i| i.set_integer("substeps", 100_000));
    accepted(in_instantiated, |i| i.set_integer("substeps", 1));
}

#[test]
fn steps_must_be_contiguous_finite_and_positive() {
    let refused_step = |t: f64, h: f64, fragments: &[&str]| {
        refused(in_step_complete, |i| i.step(t, h), fragments);
    };
    // in_step_complete leaves the instance at t = 0.05.
    let at = "but the instance is at time 0.05";
    refused_step(
        0.5,
        0.01,
        &["fmi2DoStep", "currentCommunicationPoint = 0.5", at],
    );
    refused_step(0.04, 0.01, &["currentCommunicationPoint = 0.04", at]);
    refused_step(0.0, 0.01, &[at]);
    for h in [0.0, -0.01, f64::NAN, f64::INFINITY] {
        refused_step(
            0.05,
            h,
            &[
                "fmi2DoStep",
                &format!("communicationStepSize = {h}"),
                "a step > 0",
            ],
        );
    }
    for t in [f64::NAN, f64::INFINITY] {
        refused_step(
            t,
            0.01,
            &["fmi2DoStep", &format!("currentCommunicationPoint = {t}")],
        );
    }
    // A repeated step is refused too.
    fn one_more(i: &mut Inst) {
        in_step_complete(i);
        assert_eq!(i.step(0.05, 0.01), OK);
    }
    refused(
        one_more,
        |i| i.step(0.05, 0.01),
        &[
            "currentCommunicationPoint = 0.05",
            "at time 0.060000000000000005",
        ],
    );
}

#[test]
fn no_step_past_a_defined_stop_time() {
    fn until(i: &mut Inst) {
        assert_eq!(
            unsafe { fmi::fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 1, 0.05) },
            OK
        );
        assert_eq!(i.enter_init(), OK);
        assert_eq!(i.exit_init(), OK);
        trajectory(i, 0, 4, 0.01);
    }
    refused(
        until,
        |i| i.step(0.04, 0.02),
        &[
            "fmi2DoStep: the step from 0.04 to 0.06",
            "passes stopTime = 0.05",
        ],
    );
    // The last step may end on stopTime up to rounding.
    accepted(until, |i| i.step(0.04, 0.01));
    accepted(until, |i| i.step(0.04, 0.010_000_000_000_001));
    // Without a stop time any step is fine.
    accepted(in_step_complete, |i| i.step(0.05, 100.0));
}

#[test]
fn variable_step_sizes_and_rounded_communication_points() {
    let mut i = Inst::new("v");
    i.init(0.0);
    let mut t = 0.0;
    for h in [0.01, 0.003, 0.1, 1e-6, 0.25, 0.0371] {
        assert_eq!(i.step(t, h), OK, "{:?}", i.errors());
        t += h;
        assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, t));
    }
    // A master that computes t = n * h rather than summing: off by rounding.
    let n_h = t + 1e-13;
    assert!(n_h != t);
    assert_eq!(i.step(n_h, 0.01), OK, "{:?}", i.errors());
}

#[test]
fn setup_experiment_arguments() {
    let call = |start: f64, stop_defined: c_int, stop: f64| {
        move |i: &mut Inst| unsafe {
            fmi::fmi2SetupExperiment(i.c, 0, 0.0, start, stop_defined, stop)
        }
    };
    refused(
        in_instantiated,
        call(f64::NAN, 0, 0.0),
        &["fmi2SetupExperiment", "startTime = NaN"],
    );
    refused(
        in_instantiated,
        call(1.0, 1, 0.5),
        &["fmi2SetupExperiment", "stopTime = 0.5", "startTime = 1"],
    );
    refused(in_instantiated, call(0.0, 1, f64::NAN), &["stopTime = NaN"]);
    accepted(in_instantiated, call(1.0, 1, 1.0));
    // The start time becomes the instance's time.
    let mut i = Inst::new("s");
    assert_eq!(call(2.5, 1, 10.0)(&mut i), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(i.real_status(LAST_SUCCESSFUL_TIME), (OK, 2.5));
    assert_eq!(i.step(0.0, 0.1), ERROR);
}

#[test]
fn fmu_state_arguments() {
    refused(
        in_step_complete,
        |i| unsafe { fmi::fmi2GetFMUstate(i.c, null_mut()) },
        &["fmi2GetFMUstate", "FMUstate is NULL"],
    );
    refused(
        in_step_complete,
        |i| unsafe { fmi::fmi2SetFMUstate(i.c, null_mut()) },
        &["fmi2SetFMUstate", "FMUstate is NULL"],
    );
    refused(
        in_step_complete,
        |i| unsafe { fmi::fmi2FreeFMUstate(i.c, null_mut()) },
        &["fmi2FreeFMUstate", "FMUstate is NULL"],
    );
    refused(
        in_step_complete,
        |i| unsafe { fmi::fmi2SerializedFMUstateSize(i.c, null_mut(), &mut 0) },
        &["fmi2SerializedFMUstateSize", "FMUstate is NULL"],
    );
    refused(
        in_step_complete,
        |i| {
            let s = i.get_state();
            let st = unsafe { fmi::fmi2SerializedFMUstateSize(i.c, s, null_mut()) };
            unsafe { fmi::fmi2FreeFMUstate(i.c, &mut { s }) };
            st
        },
        &["fmi2SerializedFMUstateSize", "size is NULL"],
    );
    refused(
        in_step_complete,
        |i| {
            let s = i.get_state();
            let n = i.serialize(s).len();
            let mut buf = vec![0u8; n - 1];
            let st = unsafe {
                fmi::fmi2SerializeFMUstate(i.c, s, buf.as_mut_ptr() as *mut c_char, n - 1)
            };
            unsafe { fmi::fmi2FreeFMUstate(i.c, &mut { s }) };
            st
        },
        &["fmi2SerializeFMUstate", "is too small"],
    );
    refused(
        in_step_complete,
        |i| {
            let s = i.get_state();
            let n = i.serialize(s).len();
            let st = unsafe { fmi::fmi2SerializeFMUstate(i.c, s, null_mut(), n) };
            unsafe { fmi::fmi2FreeFMUstate(i.c, &mut { s }) };
            st
        },
        &["fmi2SerializeFMUstate", "serializedState is NULL"],
    );
    refused(
        in_step_complete,
        |i| unsafe { fmi::fmi2DeSerializeFMUstate(i.c, null(), 10, &mut null_mut()) },
        &["fmi2DeSerializeFMUstate", "serializedState is NULL"],
    );
    refused(
        in_step_complete,
        |i| unsafe { fmi::fmi2DeSerializeFMUstate(i.c, c"x".as_ptr(), 1, null_mut()) },
        &["fmi2DeSerializeFMUstate", "FMUstate is NULL"],
    );
}

#[test]
fn status_query_arguments() {
    refused(
        in_step_complete,
        |i| unsafe { fmi::fmi2GetStatus(i.c, DO_STEP_STATUS, null_mut()) },
        &["fmi2GetStatus", "value is NULL"],
    );
    refused(
        in_step_complete,
        |i| unsafe { fmi::fmi2GetRealStatus(i.c, LAST_SUCCESSFUL_TIME, null_mut()) },
        &["fmi2GetRealStatus", "value is NULL"],
    );
    refused(
        in_step_complete,
        |i| unsafe { fmi::fmi2GetBooleanStatus(i.c, TERMINATED, null_mut()) },
        &["fmi2GetBooleanStatus", "value is NULL"],
    );
    refused(
        in_step_complete,
        |i| unsafe { fmi::fmi2GetStringStatus(i.c, PENDING_STATUS, null_mut()) },
        &["fmi2GetStringStatus", "value is NULL"],
    );
    // Each kind is answered by its own function only; asked of another, the
    // status "cannot be retrieved": fmi2Discard, nothing written, state kept.
    let kinds = [
        (DO_STEP_STATUS, "fmi2DoStepStatus", "fmi2GetStatus"),
        (PENDING_STATUS, "fmi2PendingStatus", "fmi2GetStringStatus"),
        (
            LAST_SUCCESSFUL_TIME,
            "fmi2LastSuccessfulTime",
            "fmi2GetRealStatus",
        ),
        (TERMINATED, "fmi2Terminated", "fmi2GetBooleanStatus"),
    ];
    for (kind, name, by) in kinds {
        let mut i = Inst::new("s");
        in_step_complete(&mut i);
        let mut calls: Vec<(&str, c_int)> = Vec::new();
        let (mut iv, mut rv, mut sv) = (-7, -7.0, null());
        unsafe {
            calls.push(("fmi2GetStatus", fmi::fmi2GetStatus(i.c, kind, &mut iv)));
            calls.push((
                "fmi2GetIntegerStatus",
                fmi::fmi2GetIntegerStatus(i.c, kind, &mut iv),
            ));
            calls.push((
                "fmi2GetRealStatus",
                fmi::fmi2GetRealStatus(i.c, kind, &mut rv),
            ));
            calls.push((
                "fmi2GetBooleanStatus",
                fmi::fmi2GetBooleanStatus(i.c, kind, &mut iv),
            ));
            calls.push((
                "fmi2GetStringStatus",
                fmi::fmi2GetStringStatus(i.c, kind, &mut sv),
            ));
        }
        let discards: Vec<String> = i
            .records()
            .into_iter()
            .filter(|r| r.category == "logStatusDiscard")
            .map(|r| r.message)
            .collect();
        for (func, status) in &calls {
            if *func == by {
                assert_eq!(*status, OK, "{func}({name})");
            } else {
                assert_eq!(*status, DISCARD, "{func}({name})");
                let text = format!(
                    "{func}: status kind {kind} ({name}) is answered by {by}, not by {func}"
                );
                assert!(discards.contains(&text), "{discards:?} lacks {text}");
            }
        }
        assert!(i.errors().is_empty());
        // The state is kept: stepping goes on.
        assert_eq!(i.step(0.05, 0.01), OK);
    }
    refused(
        in_step_complete,
        |i| i.status(7).0,
        &["unknown fmi2StatusKind 7"],
    );
}

#[test]
fn debug_logging_arguments() {
    refused(
        in_instantiated,
        |i| unsafe { fmi::fmi2SetDebugLogging(i.c, 1, 2, null()) },
        &["fmi2SetDebugLogging", "categories is NULL"],
    );
    refused(
        in_instantiated,
        |i| unsafe { fmi::fmi2SetDebugLogging(i.c, 1, 1, &null()) },
        &["fmi2SetDebugLogging", "a category is NULL"],
    );
    // The unknown name is quoted verbatim: the message reaches the
    // master's printf as an argument, never as the format.
    let bad = CString::new("logNoSuch%d%s%%").unwrap();
    refused(
        in_instantiated,
        |i| unsafe { fmi::fmi2SetDebugLogging(i.c, 1, 1, &bad.as_ptr()) },
        &["fmi2SetDebugLogging: unknown log category `logNoSuch%d%s%%`"],
    );
}

#[test]
fn a_nan_output_is_an_error_naming_it() {
    let mut i = Inst::new("nan");
    assert_eq!(i.set_real("test.nan_at", 0.02), OK);
    i.init(0.0);
    assert_eq!(i.step(0.0, 0.01), OK);
    assert_eq!(i.step(0.01, 0.01), ERROR);
    assert_eq!(i.last_error(), "fmi2DoStep: the model computed `x` = NaN");
}
