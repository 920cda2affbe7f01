//! fmi2Instantiate's checks, and logging through the master's callback:
//! the instance name, `loggingOn`, and fmi2SetDebugLogging's categories.
mod common;
use common::*;
use std::ffi::{c_char, CString};
use std::ptr::null;

fn refused_instantiate(
    name: Option<&str>,
    kind: i32,
    guid: Option<&str>,
    res: Option<&str>,
    fragments: &[&str],
) {
    for logging_on in [false, true] {
        let a = instantiate(name, kind, guid, res, logging_on);
        assert!(a.c.is_null(), "instantiate must fail: {fragments:?}");
        let recs = a.log.records();
        let r = recs
            .last()
            .unwrap_or_else(|| panic!("nothing logged for {fragments:?}"));
        assert_eq!((r.status, r.category.as_str()), (ERROR, "logStatusError"));
        assert!(r.message.starts_with("fmi2Instantiate: "), "{}", r.message);
        for f in fragments {
            assert!(r.message.contains(f), "{:?} lacks {f:?}", r.message);
        }
    }
}

#[test]
fn wrong_guid_type_name_or_resources_are_refused() {
    let g = guid();
    let g = g.to_str().unwrap();
    let res = Some("file:///tmp/r");
    refused_instantiate(
        Some("i"),
        CO_SIMULATION,
        Some("{00000000-0000-0000-0000-000000000000}"),
        res,
        &[
            "fmuGUID {00000000-0000-0000-0000-000000000000} does not match",
            g,
        ],
    );
    refused_instantiate(
        Some("i"),
        CO_SIMULATION,
        Some(""),
        res,
        &["fmuGUID", "does not match"],
    );
    refused_instantiate(Some("i"), CO_SIMULATION, None, res, &["fmuGUID is NULL"]);
    refused_instantiate(
        Some("i"),
        0,
        Some(g),
        res,
        &["fmuType 0", "only fmi2CoSimulation"],
    );
    refused_instantiate(Some("i"), 2, Some(g), res, &["fmuType 2"]);
    refused_instantiate(
        Some(""),
        CO_SIMULATION,
        Some(g),
        res,
        &["instanceName is NULL or empty"],
    );
    refused_instantiate(
        None,
        CO_SIMULATION,
        Some(g),
        res,
        &["instanceName is NULL or empty"],
    );
    for bad in [
        "http://example.com/r",
        "file://otherhost/r",
        "not a uri",
        "ftp:/r",
    ] {
        refused_instantiate(
            Some("i"),
            CO_SIMULATION,
            Some(g),
            Some(bad),
            &[&format!("resource location `{bad}`")],
        );
    }
}

#[test]
fn null_callbacks_give_null_without_crashing() {
    let g = guid();
    let c = unsafe {
        fmi::fmi2Instantiate(
            c"i".as_ptr(),
            CO_SIMULATION,
            g.as_ptr(),
            null(),
            std::ptr::null(),
            0,
            1,
        )
    };
    assert!(c.is_null());
}

#[test]
fn a_null_logger_is_allowed() {
    let g = guid();
    let cb = fmi_export::api::CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let c = unsafe {
        fmi::fmi2Instantiate(c"i".as_ptr(), CO_SIMULATION, g.as_ptr(), null(), &cb, 0, 1)
    };
    assert!(!c.is_null());
    // Errors with nowhere to go are still errors.
    assert_eq!(unsafe { fmi::fmi2DoStep(c, 0.0, 0.1, 1) }, ERROR);
    unsafe { fmi::fmi2FreeInstance(c) };
}

#[test]
fn resource_uris_in_the_forms_masters_send() {
    let g = guid();
    let g = g.to_str().unwrap();
    for uri in [
        "file:///tmp/fmu/resources",
        "file:///tmp/fmu/resources/",
        "file:/tmp/fmu/resources",
        "file://localhost/tmp/fmu/resources",
        "file:///tmp/my%20fmu/r%C3%A9sources",
        "",
    ] {
        let a = instantiate(Some("i"), CO_SIMULATION, Some(g), Some(uri), true);
        assert!(!a.c.is_null(), "{uri}: {:?}", a.log.records());
        unsafe { fmi::fmi2FreeInstance(a.c) };
    }
    let a = instantiate(Some("i"), CO_SIMULATION, Some(g), None, true);
    assert!(!a.c.is_null(), "a NULL location (no resources) is fine");
    unsafe { fmi::fmi2FreeInstance(a.c) };
}

/// One run that logs something in every category the model and layer
/// produce: an event (initialization), a refused call, a discard.
fn run(i: &mut Inst) {
    assert_eq!(i.set_real("test.discard_at", 0.015), OK);
    i.init(0.0);
    assert_eq!(i.step(0.0, 0.01), OK);
    assert_eq!(i.step(5.0, 0.01), ERROR);
    assert_eq!(i.reset(), OK);
    assert_eq!(i.set_real("test.discard_at", 0.015), OK);
    i.init(0.0);
    assert_eq!(i.step(0.0, 0.01), OK);
    assert_eq!(i.step(0.01, 0.01), DISCARD);
}

fn categories(i: &Inst) -> Vec<String> {
    let mut c: Vec<String> = i.records().into_iter().map(|r| r.category).collect();
    c.sort();
    c.dedup();
    c
}

#[test]
fn every_message_carries_the_instance_name_and_a_matching_status() {
    let mut i = Inst::new("kite #1");
    unsafe { fmi::fmi2SetDebugLogging(i.c, 1, 0, null()) };
    run(&mut i);
    let recs = i.records();
    assert!(recs.len() > 10);
    for r in recs {
        assert_eq!(r.instance, "kite #1");
        let status = match r.category.as_str() {
            "logEvents" | "logCalls" => OK,
            "logStatusWarning" => 1,
            "logStatusDiscard" => DISCARD,
            "logStatusError" => ERROR,
            "logStatusFatal" => FATAL,
            other => panic!("undeclared category {other}"),
        };
        assert_eq!(r.status, status, "{r:?}");
    }
}

#[test]
fn logging_off_passes_only_errors() {
    let mut i = Inst::with_logging("quiet", false);
    run(&mut i);
    assert_eq!(categories(&i), ["logStatusError"]);
    assert_eq!(i.last_error(), "fmi2DoStep: currentCommunicationPoint = 5 but the instance is at time 0.01 (steps must be contiguous)");
}

#[test]
fn logging_on_passes_every_category_but_the_call_trace() {
    let mut i = Inst::with_logging("loud", true);
    run(&mut i);
    assert_eq!(
        categories(&i),
        ["logEvents", "logStatusDiscard", "logStatusError"]
    );
    let recs = i.records();
    assert!(recs.iter().any(|r| r.category == "logEvents"
        && r.message == format!("initialized: omega0 = {} rad/s", 10f64.sqrt())));
    assert!(recs.iter().any(|r| r.category == "logStatusDiscard"
        && r.message == "fmi2DoStep at t = 0.01: test.discard_at = 0.015 reached"));
}

fn set_debug_logging(i: &mut Inst, on: bool, cats: &[&str]) {
    let cs: Vec<CString> = cats.iter().map(|c| CString::new(*c).unwrap()).collect();
    let ptrs: Vec<*const c_char> = cs.iter().map(|c| c.as_ptr()).collect();
    let p = if ptrs.is_empty() {
        null()
    } else {
        ptrs.as_ptr()
    };
    assert_eq!(
        unsafe { fmi::fmi2SetDebugLogging(i.c, on as i32, ptrs.len(), p) },
        OK
    );
}

#[test]
fn set_debug_logging_selects_categories() {
    let cases: [(bool, &[&str], &[&str]); 7] = [
        (
            true,
            &[],
            &[
                "logCalls",
                "logEvents",
                "logStatusDiscard",
                "logStatusError",
            ],
        ),
        (
            true,
            &["logAll"],
            &[
                "logCalls",
                "logEvents",
                "logStatusDiscard",
                "logStatusError",
            ],
        ),
        (true, &["logCalls"], &["logCalls", "logStatusError"]),
        (
            true,
            &["logStatusDiscard"],
            &["logStatusDiscard", "logStatusError"],
        ),
        (
            true,
            &["logEvents", "logStatusWarning"],
            &["logEvents", "logStatusError"],
        ),
        (false, &[], &["logStatusError"]),
        (false, &["logAll"], &["logStatusError"]),
    ];
    for (on, cats, expect) in cases {
        // Switching on works even for an instance made with loggingOn false.
        for start_on in [false, true] {
            let mut i = Inst::with_logging("d", start_on);
            set_debug_logging(&mut i, on, cats);
            run(&mut i);
            assert_eq!(categories(&i), expect, "loggingOn {on}, {cats:?}");
        }
    }
}

#[test]
fn the_call_trace_names_each_call() {
    let mut i = Inst::new("t");
    set_debug_logging(&mut i, true, &["logCalls"]);
    i.init(0.0);
    let calls: Vec<String> = i.records().into_iter().map(|r| r.message).collect();
    assert_eq!(
        calls,
        [
            "fmi2SetupExperiment",
            "fmi2EnterInitializationMode",
            "fmi2ExitInitializationMode"
        ]
    );
}

#[test]
fn an_instance_name_in_a_legacy_encoding_is_kept() {
    // "Düse" in Latin-1: not UTF-8, still a valid C string.
    let name = CString::new(vec![b'D', 0xFC, b's', b'e']).unwrap();
    let rec = fmi2_types::logger::Recorder::new();
    let cb = rec.callbacks();
    let g = guid();
    let c = unsafe {
        fmi::fmi2Instantiate(name.as_ptr(), CO_SIMULATION, g.as_ptr(), null(), &cb, 0, 0)
    };
    assert!(!c.is_null());
    assert_eq!(unsafe { fmi::fmi2DoStep(c, 0.0, 0.1, 1) }, ERROR);
    assert_eq!(rec.records().pop().unwrap().instance, "D\u{fffd}se");
    unsafe { fmi::fmi2FreeInstance(c) };
}
