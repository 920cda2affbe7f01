//! The generic bodies of the FMI 2.0 entry points. [`crate::export_fmu!`]
//! instantiates them for one model type under their C names.
//!
//! Every function
//! - catches panics (a panic becomes `fmi2Fatal` with a logged message, the
//!   instance enters `fatal` and the host process lives on),
//! - checks the state machine row of FMI 2.0.4 section 4.2.4,
//! - checks its arguments before touching the instance, so that a rejected
//!   call changes no value,
//! - logs each failure naming the function and, where there is one, the
//!   variable; then the instance is in `error` (2.1.3: from there only
//!   `fmi2Get*`, `fmi2SetFMUstate`, `fmi2Reset` and `fmi2FreeInstance`).
//!
//! # Safety
//! Each `unsafe fn` here is the body of the `fmi2*` function of the same
//! name and has that function's contract in the FMI 2.0 standard: `c` is
//! null or an instance this model's `fmi2Instantiate` returned and that is
//! not yet freed; every array pointer is null or valid for `n` elements;
//! strings are NUL-terminated. Null pointers are checked and rejected; the
//! rest cannot be checked from inside a C call.
// The contract above is the same for every function, so it is written once.
#![allow(clippy::missing_safety_doc)]

use crate::instance::{allowed, Allowed, Instance, Phase, Sim};
use crate::logging::Category;
use crate::state::{self, Snapshot};
use crate::vars::{Causality, Declarations, Kind, SetPhase, Variable};
use crate::{Model, StepFailure};
use fmi2_types::{Status, StatusKind, Type};
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

pub use fmi2_types::CallbackFunctions;

type Outcome = Result<Status, String>;

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Run the body of `func` on instance `c`, in one of the `ok` phases.
unsafe fn call<M: Model>(
    c: *mut c_void,
    func: &str,
    ok: Allowed,
    body: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> c_int {
    if c.is_null() {
        return Status::Error.raw();
    }
    let inst = c as *mut Instance<M>;
    let result = catch_unwind(AssertUnwindSafe(|| {
        let inst = &mut *inst;
        inst.log(Category::Calls, func);
        if !ok.contains(inst.sim.phase) {
            return Err(format!(
                "may not be called in state {}",
                inst.sim.phase.name()
            ));
        }
        body(inst)
    }));
    let inst = &mut *inst;
    match result {
        Ok(Ok(status)) => status.raw(),
        Ok(Err(msg)) => {
            inst.log(Category::Error, &format!("{func}: {msg}"));
            if inst.sim.phase != Phase::Fatal {
                inst.sim.phase = Phase::Error;
            }
            Status::Error.raw()
        }
        Err(p) => {
            inst.sim.phase = Phase::Fatal;
            let msg = format!("{func}: internal error (panic): {}", panic_text(&*p));
            let _ = catch_unwind(AssertUnwindSafe(|| inst.log(Category::Fatal, &msg)));
            Status::Fatal.raw()
        }
    }
}

unsafe fn c_str<'a>(p: *const c_char, what: &str) -> Result<&'a str, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    CStr::from_ptr(p)
        .to_str()
        .map_err(|_| format!("{what} is not valid UTF-8"))
}

unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL but nvr = {n}"));
    }
    Ok(std::slice::from_raw_parts(p, n))
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL but nvr = {n}"));
    }
    Ok(std::slice::from_raw_parts_mut(p, n))
}

pub fn types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn version() -> *const c_char {
    c"2.0".as_ptr()
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    name: *const c_char,
    kind: c_int,
    guid: *const c_char,
    resources: *const c_char,
    cb: *const CallbackFunctions,
    _visible: c_int,
    logging_on: c_int,
) -> *mut c_void {
    if cb.is_null() {
        return std::ptr::null_mut();
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        let cb = &*cb;
        // Masters may pass names in a legacy 8-bit encoding: keep them.
        let name_str = if name.is_null() {
            String::new()
        } else {
            CStr::from_ptr(name).to_string_lossy().into_owned()
        };
        let name_str = name_str.as_str();
        let logger = crate::logging::Logger::new(
            cb.logger,
            cb.component_environment,
            name_str,
            logging_on != 0,
        );
        let fail = |msg: String| {
            logger.log(Category::Error, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        if name.is_null() || name_str.is_empty() {
            return fail("instanceName is NULL or empty".into());
        }
        if kind != Type::CoSimulation.raw() {
            return fail(format!(
                "fmuType {kind} requested; this FMU supports only fmi2CoSimulation (1)"
            ));
        }
        let inst = Instance::<M>::new(logger, None);
        let own_guid = inst.guid.clone();
        let logger = &inst.logger;
        let fail = |msg: String| {
            logger.log(Category::Error, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        match c_str(guid, "fmuGUID") {
            Ok(g) if g == own_guid => {}
            Ok(g) => {
                return fail(format!(
                    "fmuGUID {g} does not match this binary's {own_guid} (modelDescription.xml from another version?)"
                ))
            }
            Err(e) => return fail(e),
        }
        let resources = if resources.is_null() || *resources == 0 {
            None
        } else {
            match c_str(resources, "fmuResourceLocation").and_then(crate::uri::resource_dir) {
                Ok(dir) => Some(dir),
                Err(e) => return fail(e),
            }
        };
        let inst = Instance { resources, ..inst };
        Box::into_raw(Box::new(inst)) as *mut c_void
    }));
    result.unwrap_or_else(|p| {
        // No instance to log through: tell the master with its callbacks.
        let msg = format!(
            "fmi2Instantiate: internal error (panic): {}",
            panic_text(&*p)
        );
        let _ = catch_unwind(AssertUnwindSafe(|| {
            let name = if name.is_null() {
                String::new()
            } else {
                CStr::from_ptr(name).to_string_lossy().into_owned()
            };
            let cb = &*cb;
            crate::logging::Logger::new(cb.logger, cb.component_environment, &name, true)
                .log(Category::Fatal, &msg);
        }));
        std::ptr::null_mut()
    })
}

pub unsafe fn free_instance<M: Model>(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        drop(Box::from_raw(c as *mut Instance<M>))
    }));
}

pub unsafe fn set_debug_logging<M: Model>(
    c: *mut c_void,
    on: c_int,
    n: usize,
    cats: *const *const c_char,
) -> c_int {
    call::<M>(
        c,
        "fmi2SetDebugLogging",
        allowed::SET_DEBUG_LOGGING,
        |inst| {
            let ptrs = slice(cats, n, "categories")?;
            let names = ptrs
                .iter()
                .map(|p| c_str(*p, "a category").map(str::to_string))
                .collect::<Result<Vec<_>, _>>()?;
            inst.logger
                .set_debug_logging(on != 0, &names)
                .map_err(|bad| format!("unknown log category `{bad}`"))?;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn setup_experiment<M: Model>(
    c: *mut c_void,
    _tol_defined: c_int,
    _tol: f64,
    start: f64,
    stop_defined: c_int,
    stop: f64,
) -> c_int {
    call::<M>(
        c,
        "fmi2SetupExperiment",
        allowed::SETUP_EXPERIMENT,
        |inst| {
            if !start.is_finite() {
                return Err(format!("startTime = {start} is not finite"));
            }
            let stop_time = if stop_defined != 0 {
                if !stop.is_finite() || stop < start {
                    return Err(format!(
                        "stopTime = {stop} is not a finite time >= startTime = {start}"
                    ));
                }
                Some(stop)
            } else {
                None
            };
            inst.sim.time = start;
            inst.sim.stop_time = stop_time;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn enter_initialization_mode<M: Model>(c: *mut c_void) -> c_int {
    call::<M>(
        c,
        "fmi2EnterInitializationMode",
        allowed::ENTER_INIT,
        |inst| {
            inst.sim.phase = Phase::InitializationMode;
            inst.sim.init_dirty = true;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn exit_initialization_mode<M: Model>(c: *mut c_void) -> c_int {
    call::<M>(
        c,
        "fmi2ExitInitializationMode",
        allowed::EXIT_INIT,
        |inst| {
            inst.refresh()?;
            inst.check_outputs()?;
            inst.sim.phase = Phase::StepComplete;
            inst.sim.inputs_dirty = false;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn terminate<M: Model>(c: *mut c_void) -> c_int {
    call::<M>(c, "fmi2Terminate", allowed::TERMINATE, |inst| {
        inst.sim.phase = Phase::Terminated;
        Ok(Status::Ok)
    })
}

pub unsafe fn reset<M: Model>(c: *mut c_void) -> c_int {
    call::<M>(c, "fmi2Reset", allowed::RESET, |inst| {
        let mut decl = Declarations::new();
        inst.sim = Sim::fresh(&mut decl);
        inst.decl = Arc::new(decl);
        Ok(Status::Ok)
    })
}

/// Whether every value reference of a get/set call exists and is of type
/// `kind` (the hot path: no allocation, one load per value).
#[inline]
fn all_of_kind(decl: &Declarations, vrs: &[c_uint], kind: Kind) -> bool {
    vrs.iter()
        .all(|&vr| decl.access(vr).is_some_and(|a| a.kind == kind))
}

/// Slot of a value reference that [`check_get`] or [`check_set`] accepted.
#[inline]
fn slot(decl: &Declarations, vr: c_uint) -> u32 {
    decl.access(vr).expect("value reference checked").slot
}

/// Check a get: every value reference exists and has type `kind`; the error
/// names the first that does not.
#[inline]
fn check_get(decl: &Declarations, vrs: &[c_uint], kind: Kind) -> Result<(), String> {
    if all_of_kind(decl, vrs, kind) {
        return Ok(());
    }
    lookup(decl, vrs, kind).map(drop)
}

/// The phase rules of `fmi2SetXXX` that apply in `phase`.
#[inline]
fn set_phase(phase: Phase) -> SetPhase {
    match phase {
        Phase::Instantiated => SetPhase::Instantiated,
        Phase::InitializationMode => SetPhase::Initialization,
        _ => SetPhase::Stepping,
    }
}

/// Check a set of `kind` values (`value(i)` = value i as f64 for the range
/// check, `None` for types without one) in one pass; when something fails,
/// the checks run again in their documented order (every value reference,
/// then settability, then ranges) to name the first problem. Returns which
/// flag to raise.
fn check_set<M: Model>(
    inst: &Instance<M>,
    vrs: &[c_uint],
    kind: Kind,
    value: impl Fn(usize) -> Option<f64>,
) -> Result<SetPhase, String> {
    let phase = set_phase(inst.sim.phase);
    let decl = &*inst.decl;
    let fine = vrs.iter().enumerate().all(|(i, &vr)| {
        decl.access(vr).is_some_and(|a| {
            a.kind == kind && a.settable_in(phase) && value(i).into_iter().all(|x| a.accepts(x))
        })
    });
    if fine {
        return Ok(phase);
    }
    let vars = lookup(decl, vrs, kind)?;
    check_settable(inst, &vars)?;
    for (i, v) in vars.iter().enumerate() {
        if let Some(x) = value(i) {
            check_range(v, x)?;
        }
    }
    Ok(phase)
}

/// Look up every value reference of a get/set call and check its type
/// (the slow path that names what is wrong).
fn lookup<'d>(
    decl: &'d Declarations,
    vrs: &[c_uint],
    kind: Kind,
) -> Result<Vec<&'d Variable>, String> {
    vrs.iter()
        .map(|&vr| {
            let var = decl
                .get(vr)
                .ok_or_else(|| format!("value reference {vr} does not exist"))?;
            if var.kind != kind {
                return Err(format!(
                    "`{}` (value reference {vr}) is of type {}, not {}",
                    var.name,
                    var.kind.xml_name(),
                    kind.xml_name()
                ));
            }
            Ok(var)
        })
        .collect()
}

/// Check that every variable may be set now; returns which flag to raise.
fn check_settable<M: Model>(inst: &Instance<M>, vars: &[&Variable]) -> Result<SetPhase, String> {
    let phase = set_phase(inst.sim.phase);
    for v in vars {
        if !v.settable_in(phase) {
            let what = match (v.causality, v.variability) {
                (Causality::Output, _) => "an output",
                (Causality::CalculatedParameter, _) => "a calculated parameter",
                (Causality::Local, _) => "a local variable",
                (Causality::Parameter, crate::vars::Variability::Fixed) => "a fixed parameter",
                _ => "not settable",
            };
            return Err(format!(
                "`{}` (value reference {}) is {what} and cannot be set in state {}",
                v.name,
                v.vr,
                inst.sim.phase.name()
            ));
        }
    }
    Ok(phase)
}

fn check_range(v: &Variable, x: f64) -> Result<(), String> {
    if !x.is_finite() {
        return Err(format!(
            "`{}` (value reference {}) cannot be set to {x}",
            v.name, v.vr
        ));
    }
    if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
        return Err(format!(
            "`{}` = {x} is outside its range [{}, {}]",
            v.name,
            v.min.map_or("-inf".into(), |m| m.to_string()),
            v.max.map_or("inf".into(), |m| m.to_string())
        ));
    }
    Ok(())
}

fn mark_set<M: Model>(inst: &mut Instance<M>, phase: SetPhase) {
    match phase {
        SetPhase::Stepping => inst.sim.inputs_dirty = true,
        _ => inst.sim.init_dirty = true,
    }
}

pub unsafe fn get_real<M: Model>(
    c: *mut c_void,
    vr: *const c_uint,
    n: usize,
    out: *mut f64,
) -> c_int {
    call::<M>(c, "fmi2GetReal", allowed::GET, |inst| {
        let (vrs, out) = (slice(vr, n, "vr")?, slice_mut(out, n, "value")?);
        check_get(&inst.decl, vrs, Kind::Real)?;
        inst.refresh()?;
        let (decl, values) = (&*inst.decl, &inst.sim.values);
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = values.real_slot(slot(decl, vr));
        }
        Ok(Status::Ok)
    })
}

pub unsafe fn get_integer<M: Model>(
    c: *mut c_void,
    vr: *const c_uint,
    n: usize,
    out: *mut c_int,
) -> c_int {
    call::<M>(c, "fmi2GetInteger", allowed::GET, |inst| {
        let (vrs, out) = (slice(vr, n, "vr")?, slice_mut(out, n, "value")?);
        check_get(&inst.decl, vrs, Kind::Integer)?;
        inst.refresh()?;
        let (decl, values) = (&*inst.decl, &inst.sim.values);
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = values.int_slot(slot(decl, vr));
        }
        Ok(Status::Ok)
    })
}

pub unsafe fn get_boolean<M: Model>(
    c: *mut c_void,
    vr: *const c_uint,
    n: usize,
    out: *mut c_int,
) -> c_int {
    call::<M>(c, "fmi2GetBoolean", allowed::GET, |inst| {
        let (vrs, out) = (slice(vr, n, "vr")?, slice_mut(out, n, "value")?);
        check_get(&inst.decl, vrs, Kind::Boolean)?;
        inst.refresh()?;
        let (decl, values) = (&*inst.decl, &inst.sim.values);
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = values.bool_slot(slot(decl, vr)) as c_int;
        }
        Ok(Status::Ok)
    })
}

pub unsafe fn get_string<M: Model>(
    c: *mut c_void,
    vr: *const c_uint,
    n: usize,
    out: *mut *const c_char,
) -> c_int {
    call::<M>(c, "fmi2GetString", allowed::GET, |inst| {
        let (vrs, out) = (slice(vr, n, "vr")?, slice_mut(out, n, "value")?);
        check_get(&inst.decl, vrs, Kind::String)?;
        inst.refresh()?;
        let (decl, values) = (&*inst.decl, &inst.sim.values);
        inst.string_out = vrs
            .iter()
            .map(|&vr| CString::new(values.string_slot(slot(decl, vr))).unwrap_or_default())
            .collect();
        for (o, s) in out.iter_mut().zip(&inst.string_out) {
            *o = s.as_ptr();
        }
        Ok(Status::Ok)
    })
}

pub unsafe fn set_real<M: Model>(
    c: *mut c_void,
    vr: *const c_uint,
    n: usize,
    val: *const f64,
) -> c_int {
    call::<M>(c, "fmi2SetReal", allowed::SET, |inst| {
        let (vrs, vals) = (slice(vr, n, "vr")?, slice(val, n, "value")?);
        let phase = check_set(inst, vrs, Kind::Real, |i| Some(vals[i]))?;
        let (decl, values) = (&*inst.decl, &mut inst.sim.values);
        for (&vr, &x) in vrs.iter().zip(vals) {
            values.set_real_slot(slot(decl, vr), x);
        }
        mark_set(inst, phase);
        Ok(Status::Ok)
    })
}

pub unsafe fn set_integer<M: Model>(
    c: *mut c_void,
    vr: *const c_uint,
    n: usize,
    val: *const c_int,
) -> c_int {
    call::<M>(c, "fmi2SetInteger", allowed::SET, |inst| {
        let (vrs, vals) = (slice(vr, n, "vr")?, slice(val, n, "value")?);
        let phase = check_set(inst, vrs, Kind::Integer, |i| Some(vals[i] as f64))?;
        let (decl, values) = (&*inst.decl, &mut inst.sim.values);
        for (&vr, &x) in vrs.iter().zip(vals) {
            values.set_int_slot(slot(decl, vr), x);
        }
        mark_set(inst, phase);
        Ok(Status::Ok)
    })
}

pub unsafe fn set_boolean<M: Model>(
    c: *mut c_void,
    vr: *const c_uint,
    n: usize,
    val: *const c_int,
) -> c_int {
    call::<M>(c, "fmi2SetBoolean", allowed::SET, |inst| {
        let (vrs, vals) = (slice(vr, n, "vr")?, slice(val, n, "value")?);
        let phase = check_set(inst, vrs, Kind::Boolean, |_| None)?;
        let (decl, values) = (&*inst.decl, &mut inst.sim.values);
        for (&vr, &x) in vrs.iter().zip(vals) {
            values.set_bool_slot(slot(decl, vr), x != 0);
        }
        mark_set(inst, phase);
        Ok(Status::Ok)
    })
}

pub unsafe fn set_string<M: Model>(
    c: *mut c_void,
    vr: *const c_uint,
    n: usize,
    val: *const *const c_char,
) -> c_int {
    call::<M>(c, "fmi2SetString", allowed::SET, |inst| {
        let (vrs, ptrs) = (slice(vr, n, "vr")?, slice(val, n, "value")?);
        let decl = inst.decl.clone();
        let vars = lookup(&decl, vrs, Kind::String)?;
        let phase = check_settable(inst, &vars)?;
        // Strings are rare and copied anyway: the plain path is fast enough.
        let strs = vars
            .iter()
            .zip(ptrs)
            .map(|(v, p)| c_str(*p, &format!("the value of `{}`", v.name)).map(str::to_string))
            .collect::<Result<Vec<_>, _>>()?;
        for (v, s) in vars.iter().zip(strs) {
            inst.sim.values.set_string_slot(v.slot, s);
        }
        mark_set(inst, phase);
        Ok(Status::Ok)
    })
}

unsafe fn snapshot<'a, M: Model>(
    inst: &Instance<M>,
    s: *mut c_void,
) -> Result<&'a mut Snapshot<M>, String> {
    if s.is_null() {
        return Err("FMUstate is NULL".into());
    }
    let snap = &mut *(s as *mut Snapshot<M>);
    if !snap.is_of(&inst.guid) {
        return Err("FMUstate was not made by this FMU".into());
    }
    Ok(snap)
}

pub unsafe fn get_fmu_state<M: Model>(c: *mut c_void, s: *mut *mut c_void) -> c_int {
    call::<M>(c, "fmi2GetFMUstate", allowed::GET_FMU_STATE, |inst| {
        if s.is_null() {
            return Err("FMUstate is NULL".into());
        }
        if (*s).is_null() {
            *s =
                Box::into_raw(Box::new(Snapshot::new(inst.sim.clone(), &inst.guid))) as *mut c_void;
        } else {
            snapshot(inst, *s)?.sim = inst.sim.clone();
        }
        Ok(Status::Ok)
    })
}

pub unsafe fn set_fmu_state<M: Model>(c: *mut c_void, s: *mut c_void) -> c_int {
    call::<M>(c, "fmi2SetFMUstate", allowed::SET_FMU_STATE, |inst| {
        inst.sim = snapshot(inst, s)?.sim.clone();
        Ok(Status::Ok)
    })
}

pub unsafe fn free_fmu_state<M: Model>(c: *mut c_void, s: *mut *mut c_void) -> c_int {
    call::<M>(c, "fmi2FreeFMUstate", allowed::FMU_STATE_HANDLING, |inst| {
        if s.is_null() {
            return Err("FMUstate is NULL".into());
        }
        if !(*s).is_null() {
            snapshot(inst, *s)?;
            drop(Box::from_raw(*s as *mut Snapshot<M>));
            *s = std::ptr::null_mut();
        }
        Ok(Status::Ok)
    })
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: *mut c_void,
    s: *mut c_void,
    size: *mut usize,
) -> c_int {
    call::<M>(
        c,
        "fmi2SerializedFMUstateSize",
        allowed::FMU_STATE_HANDLING,
        |inst| {
            if size.is_null() {
                return Err("size is NULL".into());
            }
            let snap = snapshot(inst, s)?;
            *size = state::serialize(&snap.sim, &inst.guid)?.len();
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: *mut c_void,
    s: *mut c_void,
    buf: *mut c_char,
    size: usize,
) -> c_int {
    call::<M>(
        c,
        "fmi2SerializeFMUstate",
        allowed::FMU_STATE_HANDLING,
        |inst| {
            let snap = snapshot(inst, s)?;
            let bytes = state::serialize(&snap.sim, &inst.guid)?;
            if size < bytes.len() {
                return Err(format!(
                    "buffer of {size} bytes is too small for {} bytes",
                    bytes.len()
                ));
            }
            let out = slice_mut(buf as *mut u8, bytes.len(), "serializedState")?;
            out.copy_from_slice(&bytes);
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: *mut c_void,
    buf: *const c_char,
    size: usize,
    s: *mut *mut c_void,
) -> c_int {
    call::<M>(
        c,
        "fmi2DeSerializeFMUstate",
        allowed::FMU_STATE_HANDLING,
        |inst| {
            if s.is_null() {
                return Err("FMUstate is NULL".into());
            }
            let bytes = slice(buf as *const u8, size, "serializedState")?;
            let sim: Sim<M> = state::deserialize(bytes, &inst.guid)?;
            state::check_decoded(&sim, &inst.decl)?;
            *s = Box::into_raw(Box::new(Snapshot::new(sim, &inst.guid))) as *mut c_void;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn unsupported<M: Model>(c: *mut c_void, func: &str, why: &str) -> c_int {
    // A call in a state its row forbids is reported as such, like any other.
    let row = match func {
        "fmi2GetDirectionalDerivative" => allowed::GET_DIRECTIONAL_DERIVATIVE,
        "fmi2SetRealInputDerivatives" => allowed::SET_REAL_INPUT_DERIVATIVES,
        "fmi2GetRealOutputDerivatives" => allowed::GET_REAL_OUTPUT_DERIVATIVES,
        "fmi2CancelStep" => allowed::CANCEL_STEP,
        _ => allowed::UNSUPPORTED,
    };
    call::<M>(c, func, row, |_| Err(format!("not supported ({why})")))
}

pub unsafe fn do_step<M: Model>(c: *mut c_void, t: f64, h: f64, _no_prior: c_int) -> c_int {
    call::<M>(c, "fmi2DoStep", allowed::DO_STEP, |inst| {
        if !t.is_finite() || !h.is_finite() || h <= 0.0 {
            return Err(format!(
                "currentCommunicationPoint = {t}, communicationStepSize = {h}: need finite values and a step > 0"
            ));
        }
        // Masters compute communication points by summing or multiplying
        // steps; allow their rounding, not a skipped or repeated step.
        let rounding = |at: f64| 1e-10 * at.abs().max(1.0) + 1e-6 * h;
        if (t - inst.sim.time).abs() > rounding(inst.sim.time) {
            return Err(format!(
                "currentCommunicationPoint = {t} but the instance is at time {} (steps must be contiguous)",
                inst.sim.time
            ));
        }
        // FMI 2.0.4, 2.1.6: computing past a defined stopTime is an error.
        if let Some(stop) = inst.sim.stop_time {
            if t + h > stop + rounding(stop) {
                return Err(format!(
                    "the step from {t} to {} passes stopTime = {stop} given to fmi2SetupExperiment",
                    t + h
                ));
            }
        }
        inst.sim.time = t;
        let current = !inst.sim.inputs_dirty;
        inst.sim.inputs_dirty = false;
        match inst.with_model_deferring(current, |m, ctx| m.do_step(ctx, t, h)) {
            (Ok(()), deferred) => {
                // Deferred outputs are computed and checked when read.
                if !deferred {
                    inst.check_outputs()?;
                }
                inst.sim.inputs_dirty = deferred;
                inst.sim.time = t + h;
                inst.sim.last_step_status = Status::Ok.raw();
                Ok(Status::Ok)
            }
            (Err(StepFailure::Discard(msg)), _) => {
                inst.log(Category::Discard, &format!("fmi2DoStep at t = {t}: {msg}"));
                inst.sim.phase = Phase::StepFailed;
                inst.sim.terminated = true;
                inst.sim.last_step_status = Status::Discard.raw();
                Ok(Status::Discard)
            }
            (Err(StepFailure::Error(msg)), _) => Err(format!("at t = {t}: {msg}")),
        }
    })
}

/// A status kind that `func` cannot answer: fmi2Discard, "if a status is
/// required which cannot be retrieved by the slave it returns fmi2Discard"
/// (FMI 2.0.4, 4.2.3); a kind that does not exist is an illegal argument.
fn unanswered<M: Model>(inst: &Instance<M>, kind: c_int, func: &str) -> Outcome {
    let (name, by) = match StatusKind::from_raw(kind) {
        Some(StatusKind::DoStepStatus) => ("fmi2DoStepStatus", "fmi2GetStatus"),
        Some(StatusKind::PendingStatus) => ("fmi2PendingStatus", "fmi2GetStringStatus"),
        Some(StatusKind::LastSuccessfulTime) => ("fmi2LastSuccessfulTime", "fmi2GetRealStatus"),
        Some(StatusKind::Terminated) => ("fmi2Terminated", "fmi2GetBooleanStatus"),
        None => return Err(format!("unknown fmi2StatusKind {kind}")),
    };
    inst.log(
        Category::Discard,
        &format!("{func}: status kind {kind} ({name}) is answered by {by}, not by {func}"),
    );
    Ok(Status::Discard)
}

pub unsafe fn get_status<M: Model>(c: *mut c_void, kind: c_int, v: *mut c_int) -> c_int {
    call::<M>(c, "fmi2GetStatus", allowed::STATUS, |inst| {
        if v.is_null() {
            return Err("value is NULL".into());
        }
        if StatusKind::from_raw(kind) != Some(StatusKind::DoStepStatus) {
            return unanswered(inst, kind, "fmi2GetStatus");
        }
        *v = inst.sim.last_step_status;
        Ok(Status::Ok)
    })
}

pub unsafe fn get_real_status<M: Model>(c: *mut c_void, kind: c_int, v: *mut f64) -> c_int {
    call::<M>(c, "fmi2GetRealStatus", allowed::STATUS, |inst| {
        if v.is_null() {
            return Err("value is NULL".into());
        }
        if StatusKind::from_raw(kind) != Some(StatusKind::LastSuccessfulTime) {
            return unanswered(inst, kind, "fmi2GetRealStatus");
        }
        *v = inst.sim.time;
        Ok(Status::Ok)
    })
}

/// FMI 2.0 defines no Integer status: every kind is unanswered.
pub unsafe fn get_integer_status<M: Model>(c: *mut c_void, kind: c_int, v: *mut c_int) -> c_int {
    call::<M>(c, "fmi2GetIntegerStatus", allowed::STATUS, |inst| {
        if v.is_null() {
            return Err("value is NULL".into());
        }
        unanswered(inst, kind, "fmi2GetIntegerStatus")
    })
}

pub unsafe fn get_boolean_status<M: Model>(c: *mut c_void, kind: c_int, v: *mut c_int) -> c_int {
    call::<M>(c, "fmi2GetBooleanStatus", allowed::STATUS, |inst| {
        if v.is_null() {
            return Err("value is NULL".into());
        }
        if StatusKind::from_raw(kind) != Some(StatusKind::Terminated) {
            return unanswered(inst, kind, "fmi2GetBooleanStatus");
        }
        *v = inst.sim.terminated as c_int;
        Ok(Status::Ok)
    })
}

pub unsafe fn get_string_status<M: Model>(
    c: *mut c_void,
    kind: c_int,
    v: *mut *const c_char,
) -> c_int {
    call::<M>(c, "fmi2GetStringStatus", allowed::STATUS, |inst| {
        if v.is_null() {
            return Err("value is NULL".into());
        }
        if StatusKind::from_raw(kind) != Some(StatusKind::PendingStatus) {
            return unanswered(inst, kind, "fmi2GetStringStatus");
        }
        // fmi2DoStep never returns fmi2Pending, so no step is ever pending.
        inst.status_out = CString::new("no asynchronous step is pending").unwrap_or_default();
        *v = inst.status_out.as_ptr();
        Ok(Status::Ok)
    })
}
