//! The FMI 2.0.4 Co-Simulation state table (section 4.2.4) through the real
//! entry points: every function with a component in every reachable state.
//! An allowed call succeeds and moves to the state the standard says; a
//! forbidden one returns fmi2Error, logs `<function>: may not be called in
//! state <state>` and leaves the instance in `error` (or `fatal`).
mod common;
use common::*;
use std::ffi::{c_char, c_int, c_void};
use std::ptr::{null, null_mut};

/// The states an instance can be in (`stepInProgress` and `stepCanceled`
/// need asynchronous steps, which the layer does not offer), with the
/// letter the table below uses.
#[derive(Clone, Copy, Debug, PartialEq)]
enum S {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}
use S::*;
const STATES: [S; 7] = [
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
];

impl S {
    fn letter(self) -> char {
        match self {
            Instantiated => 'I',
            Init => 'N',
            StepComplete => 'C',
            StepFailed => 'F',
            Terminated => 'T',
            Error => 'E',
            Fatal => 'X',
        }
    }
    /// The name the layer logs (the standard's).
    fn name(self) -> &'static str {
        match self {
            Instantiated => "instantiated",
            Init => "initializationMode",
            StepComplete => "stepComplete",
            StepFailed => "stepFailed",
            Terminated => "terminated",
            Error => "error",
            Fatal => "fatal",
        }
    }
}

/// A fresh instance in state `s`, its log emptied.
fn reach(s: S) -> Inst {
    let mut i = Inst::new("sm");
    match s {
        Instantiated => {}
        Init => {
            assert_eq!(i.setup(0.0), OK);
            assert_eq!(i.enter_init(), OK);
        }
        StepComplete => i.init(0.0),
        StepFailed => {
            assert_eq!(i.set_real("test.discard_at", 0.005), OK);
            i.init(0.0);
            assert_eq!(i.step(0.0, 0.01), DISCARD);
        }
        Terminated => {
            i.init(0.0);
            assert_eq!(i.terminate(), OK);
        }
        Error => {
            i.init(0.0);
            assert_eq!(i.step(1.0, 0.01), ERROR, "a step at the wrong time");
        }
        Fatal => {
            assert_eq!(i.set_real("test.panic_at", 0.005), OK);
            i.init(0.0);
            assert_eq!(i.step(0.0, 0.01), FATAL);
        }
    }
    i.log.take();
    i
}

/// The state an instance is in, read destructively: `fmi2CancelStep` is
/// allowed in no reachable state, so it always reports the current one
/// (and then leaves the instance in `error`).
fn probe(i: &mut Inst) -> String {
    i.log.take();
    assert_eq!(unsafe { fmi::fmi2CancelStep(i.c) }, ERROR);
    let msg = i.last_error();
    msg.strip_prefix("fmi2CancelStep: may not be called in state ")
        .unwrap_or_else(|| panic!("unexpected probe message {msg:?}"))
        .to_string()
}

/// Inputs a call may need: a valid FMU state and its serialized bytes,
/// made by another instance of the same FMU.
struct Donor {
    inst: Inst,
    state: *mut c_void,
    bytes: Vec<u8>,
}

impl Donor {
    fn new() -> Self {
        let mut inst = reach(StepComplete);
        let state = inst.get_state();
        let bytes = inst.serialize(state);
        Donor { inst, state, bytes }
    }
}

/// What a successful call leaves behind.
#[derive(Clone, Copy)]
enum After {
    Same,
    Goes(S),
    /// The function is not supported: fmi2Error with this text, then `error`.
    Fails(&'static str),
    /// The status cannot be given: fmi2Discard with this text, state kept.
    Discards(&'static str),
}

struct Row {
    name: &'static str,
    /// Letters of the states where the standard allows the call.
    allowed: &'static str,
    after: After,
    call: fn(*mut c_void, &mut Donor) -> c_int,
}

const ALL_STATES: &str = "INCFTE";

/// The table. Rows follow the standard's (and the Modelica Reference-FMUs')
/// masks restricted to the reachable states.
fn table() -> Vec<Row> {
    use After::*;
    unsafe fn get_state_and_free(c: *mut c_void, d: &mut Donor) -> c_int {
        let mut s = null_mut();
        let st = fmi::fmi2GetFMUstate(c, &mut s);
        if !s.is_null() {
            d.inst.free_state(s);
        }
        st
    }
    vec![
        Row {
            name: "fmi2SetDebugLogging",
            allowed: ALL_STATES,
            after: Same,
            call: |c, _| unsafe { fmi::fmi2SetDebugLogging(c, 1, 0, null()) },
        },
        Row {
            name: "fmi2SetupExperiment",
            allowed: "I",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) },
        },
        Row {
            name: "fmi2EnterInitializationMode",
            allowed: "I",
            after: Goes(Init),
            call: |c, _| unsafe { fmi::fmi2EnterInitializationMode(c) },
        },
        Row {
            name: "fmi2ExitInitializationMode",
            allowed: "N",
            after: Goes(StepComplete),
            call: |c, _| unsafe { fmi::fmi2ExitInitializationMode(c) },
        },
        Row {
            name: "fmi2Terminate",
            allowed: "CF",
            after: Goes(Terminated),
            call: |c, _| unsafe { fmi::fmi2Terminate(c) },
        },
        Row {
            name: "fmi2Reset",
            allowed: ALL_STATES,
            after: Goes(Instantiated),
            call: |c, _| unsafe { fmi::fmi2Reset(c) },
        },
        Row {
            name: "fmi2GetReal",
            allowed: "NCFTE",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2GetReal(c, &vr("x"), 1, &mut 0.0) },
        },
        Row {
            name: "fmi2GetInteger",
            allowed: "NCFTE",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2GetInteger(c, &vr("steps"), 1, &mut 0) },
        },
        Row {
            name: "fmi2GetBoolean",
            allowed: "NCFTE",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2GetBoolean(c, &vr("damping.enabled"), 1, &mut 0) },
        },
        Row {
            name: "fmi2GetString",
            allowed: "NCFTE",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2GetString(c, &vr("tag"), 1, &mut null()) },
        },
        // `c` and `damping.enabled` are tunable parameters (settable in all
        // three states); no Integer or String variable is, so those rows
        // set none (nvr = 0): the row is about the state only.
        Row {
            name: "fmi2SetReal",
            allowed: "INC",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2SetReal(c, &vr("c"), 1, &0.7) },
        },
        Row {
            name: "fmi2SetInteger",
            allowed: "INC",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2SetInteger(c, null(), 0, null()) },
        },
        Row {
            name: "fmi2SetBoolean",
            allowed: "INC",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2SetBoolean(c, &vr("damping.enabled"), 1, &0) },
        },
        Row {
            name: "fmi2SetString",
            allowed: "INC",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2SetString(c, null(), 0, null()) },
        },
        Row {
            name: "fmi2GetFMUstate",
            allowed: ALL_STATES,
            after: Same,
            call: |c, d| unsafe { get_state_and_free(c, d) },
        },
        Row {
            name: "fmi2SetFMUstate",
            allowed: ALL_STATES,
            after: Goes(StepComplete),
            call: |c, d| unsafe { fmi::fmi2SetFMUstate(c, d.state) },
        },
        Row {
            name: "fmi2FreeFMUstate",
            allowed: ALL_STATES,
            after: Same,
            call: |c, _| unsafe { fmi::fmi2FreeFMUstate(c, &mut null_mut()) },
        },
        Row {
            name: "fmi2SerializedFMUstateSize",
            allowed: ALL_STATES,
            after: Same,
            call: |c, d| unsafe { fmi::fmi2SerializedFMUstateSize(c, d.state, &mut 0) },
        },
        Row {
            name: "fmi2SerializeFMUstate",
            allowed: ALL_STATES,
            after: Same,
            call: |c, d| unsafe {
                let mut buf = vec![0u8; d.bytes.len()];
                fmi::fmi2SerializeFMUstate(c, d.state, buf.as_mut_ptr() as *mut c_char, buf.len())
            },
        },
        Row {
            name: "fmi2DeSerializeFMUstate",
            allowed: ALL_STATES,
            after: Same,
            call: |c, d| unsafe {
                let mut s = null_mut();
                let st = fmi::fmi2DeSerializeFMUstate(
                    c,
                    d.bytes.as_ptr() as *const c_char,
                    d.bytes.len(),
                    &mut s,
                );
                if !s.is_null() {
                    d.inst.free_state(s);
                }
                st
            },
        },
        Row {
            name: "fmi2GetDirectionalDerivative",
            allowed: "NCFTE",
            after: Fails("not supported (providesDirectionalDerivative is false)"),
            call: |c, _| unsafe {
                fmi::fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut())
            },
        },
        Row {
            name: "fmi2SetRealInputDerivatives",
            allowed: "INC",
            after: Fails("not supported (canInterpolateInputs is false)"),
            call: |c, _| unsafe { fmi::fmi2SetRealInputDerivatives(c, null(), 0, null(), null()) },
        },
        Row {
            name: "fmi2GetRealOutputDerivatives",
            allowed: "CFTE",
            after: Fails("not supported (maxOutputDerivativeOrder is 0)"),
            call: |c, _| unsafe {
                fmi::fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut())
            },
        },
        Row {
            name: "fmi2DoStep",
            allowed: "C",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2DoStep(c, 0.0, 0.01, 1) },
        },
        // Only in stepInProgress.
        Row {
            name: "fmi2CancelStep",
            allowed: "",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2CancelStep(c) },
        },
        Row {
            name: "fmi2GetStatus",
            allowed: "CFT",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2GetStatus(c, DO_STEP_STATUS, &mut 0) },
        },
        Row {
            name: "fmi2GetRealStatus",
            allowed: "CFT",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2GetRealStatus(c, LAST_SUCCESSFUL_TIME, &mut 0.0) },
        },
        // FMI 2.0 defines no Integer status kind: a discard where allowed.
        Row {
            name: "fmi2GetIntegerStatus",
            allowed: "CFT",
            after: Discards("status kind 0 (fmi2DoStepStatus) is answered by fmi2GetStatus"),
            call: |c, _| unsafe { fmi::fmi2GetIntegerStatus(c, DO_STEP_STATUS, &mut 0) },
        },
        Row {
            name: "fmi2GetBooleanStatus",
            allowed: "CFT",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2GetBooleanStatus(c, TERMINATED, &mut 0) },
        },
        Row {
            name: "fmi2GetStringStatus",
            allowed: "CFT",
            after: Same,
            call: |c, _| unsafe { fmi::fmi2GetStringStatus(c, PENDING_STATUS, &mut null()) },
        },
    ]
}

#[test]
fn the_table_covers_every_function_with_a_component() {
    // 34 functions: these 30 plus fmi2GetTypesPlatform, fmi2GetVersion,
    // fmi2Instantiate and fmi2FreeInstance (tested in every state below).
    let t = table();
    assert_eq!(t.len(), 30);
    let mut names: Vec<_> = t.iter().map(|r| r.name).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), 30);
}

#[test]
fn every_call_in_every_state_follows_the_standard() {
    let mut donor = Donor::new();
    let mut checked = 0;
    for row in table() {
        for s in STATES {
            let mut i = reach(s);
            let status = (row.call)(i.c, &mut donor);
            let here = format!("{} in state {}", row.name, s.name());
            if row.allowed.contains(s.letter()) {
                match row.after {
                    After::Discards(text) => {
                        assert_eq!(status, DISCARD, "{here}");
                        let last = i.records().pop().unwrap();
                        assert_eq!(last.category, "logStatusDiscard", "{here}");
                        assert!(
                            last.message.starts_with(row.name) && last.message.contains(text),
                            "{here}: {}",
                            last.message
                        );
                        assert_eq!(probe(&mut i), s.name(), "{here}");
                    }
                    After::Fails(text) => {
                        assert_eq!(status, ERROR, "{here}");
                        let msg = i.last_error();
                        assert!(
                            msg.starts_with(row.name) && msg.contains(text),
                            "{here}: {msg}"
                        );
                        assert_eq!(probe(&mut i), "error", "{here}");
                    }
                    after => {
                        assert_eq!(status, OK, "{here}: {:?}", i.errors());
                        assert!(i.errors().is_empty(), "{here}: {:?}", i.errors());
                        let expect = match after {
                            After::Goes(next) => next,
                            _ => s,
                        };
                        assert_eq!(probe(&mut i), expect.name(), "{here}");
                    }
                }
            } else {
                assert_eq!(status, ERROR, "{here} must be refused");
                assert_eq!(
                    i.last_error(),
                    format!("{}: may not be called in state {}", row.name, s.name()),
                    "{here}"
                );
                let next = if s == Fatal { Fatal } else { Error };
                assert_eq!(
                    probe(&mut i),
                    next.name(),
                    "{here}: state after the refusal"
                );
            }
            checked += 1;
            // fmi2FreeInstance is allowed in every state, fatal included.
            drop(i);
        }
    }
    assert_eq!(checked, 30 * 7);
    let state = donor.state;
    donor.inst.free_state(state);
}

#[test]
fn after_an_error_only_get_state_restore_reset_and_free_work() {
    // The `E` column above in one story: a rejected call, diagnosis, then
    // the two ways out that the standard gives.
    let mut i = reach(StepComplete);
    let saved = i.get_state();
    let before = i.all_values();
    assert_eq!(i.step(5.0, 0.01), ERROR);
    assert_eq!(
        i.all_values(),
        before,
        "fmi2Get* works in error, values unchanged"
    );
    assert_eq!(i.step(0.0, 0.01), ERROR, "no step from error");
    assert_eq!(i.set_state(saved), OK, "fmi2SetFMUstate leaves error");
    assert_eq!(i.step(0.0, 0.01), OK);
    assert_eq!(i.step(7.0, 0.01), ERROR);
    assert_eq!(i.reset(), OK, "fmi2Reset leaves error");
    i.init(0.0);
    assert_eq!(i.step(0.0, 0.01), OK);
    i.free_state(saved);
}

#[test]
fn after_fatal_nothing_but_free_works_and_the_process_lives_on() {
    let mut i = reach(Fatal);
    for row in table() {
        let mut donor = Donor::new();
        assert_eq!((row.call)(i.c, &mut donor), ERROR, "{}", row.name);
        let state = donor.state;
        donor.inst.free_state(state);
    }
    assert_eq!(probe(&mut i), "fatal");
    drop(i);
    // Other instances of the same FMU are unaffected.
    let mut j = reach(StepComplete);
    assert_eq!(j.step(0.0, 0.01), OK);
}

#[test]
fn platform_and_version() {
    let s = |p: *const c_char| unsafe { std::ffi::CStr::from_ptr(p) }.to_str().unwrap();
    assert_eq!(s(fmi::fmi2GetTypesPlatform()), "default");
    assert_eq!(s(fmi::fmi2GetVersion()), "2.0");
}

#[test]
fn a_null_component_is_refused_by_every_function() {
    let mut donor = Donor::new();
    for row in table() {
        assert_eq!((row.call)(null_mut(), &mut donor), ERROR, "{}", row.name);
    }
    unsafe { fmi::fmi2FreeInstance(null_mut()) };
    let state = donor.state;
    donor.inst.free_state(state);
}
