//! One MassSpringDamper instance driven through the real entry points
//! `fmu_testmodel::__fmi2_exports::fmi2*` (the C ABI signatures), with a C
//! variadic logger that records what a master would see.
#![allow(dead_code)]

use fmi2_types::logger::{Record, Recorder};
use fmi2_types::{Status, StatusKind};
use fmi_export::api::CallbackFunctions;
use fmi_export::{Declarations, Model};
use fmu_testmodel::MassSpringDamper;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};

pub use fmu_testmodel::__fmi2_exports as fmi;

/// The raw `c_int`s the entry points take and return.
pub const OK: c_int = Status::Ok.raw();
pub const DISCARD: c_int = Status::Discard.raw();
pub const ERROR: c_int = Status::Error.raw();
pub const FATAL: c_int = Status::Fatal.raw();
pub const CO_SIMULATION: c_int = fmi2_types::Type::CoSimulation.raw();

pub const DO_STEP_STATUS: c_int = StatusKind::DoStepStatus as c_int;
pub const PENDING_STATUS: c_int = StatusKind::PendingStatus as c_int;
pub const LAST_SUCCESSFUL_TIME: c_int = StatusKind::LastSuccessfulTime as c_int;
pub const TERMINATED: c_int = StatusKind::Terminated as c_int;

pub fn guid() -> CString {
    CString::new(fmi_export::guid::<MassSpringDamper>()).unwrap()
}

pub fn decl() -> Declarations {
    let mut d = Declarations::new();
    let _ = MassSpringDamper::new(&mut d);
    d
}

/// Value reference of a variable of MassSpringDamper.
pub fn vr(name: &str) -> u32 {
    decl()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// The outcome of `fmi2Instantiate`: the component (maybe NULL) and what
/// was logged.
pub struct Attempt {
    pub c: *mut c_void,
    pub log: Recorder,
    cb: Box<CallbackFunctions>,
}

pub fn instantiate(
    name: Option<&str>,
    kind: c_int,
    guid: Option<&str>,
    resources: Option<&str>,
    logging_on: bool,
) -> Attempt {
    let log = Recorder::new();
    let cb = Box::new(log.callbacks());
    let name = name.map(|s| CString::new(s).unwrap());
    let guid = guid.map(|s| CString::new(s).unwrap());
    let res = resources.map(|s| CString::new(s).unwrap());
    let p = |s: &Option<CString>| s.as_ref().map_or(null(), |s| s.as_ptr());
    let c = unsafe {
        fmi::fmi2Instantiate(
            p(&name),
            kind,
            p(&guid),
            p(&res),
            &*cb,
            0,
            logging_on as c_int,
        )
    };
    Attempt { c, log, cb }
}

/// Brings an instance into some state.
pub type Setup = fn(&mut Inst);

/// A live instance, freed on drop.
pub struct Inst {
    pub c: *mut c_void,
    pub log: Recorder,
    _cb: Box<CallbackFunctions>,
}

unsafe impl Send for Inst {}

impl Inst {
    pub fn new(name: &str) -> Self {
        Self::with_logging(name, true)
    }

    pub fn with_logging(name: &str, logging_on: bool) -> Self {
        let g = guid();
        let a = instantiate(
            Some(name),
            CO_SIMULATION,
            Some(g.to_str().unwrap()),
            Some("file:///tmp/msd/resources"),
            logging_on,
        );
        assert!(!a.c.is_null(), "instantiate failed: {:?}", a.log.records());
        Inst {
            c: a.c,
            log: a.log,
            _cb: a.cb,
        }
    }

    /// The messages logged with status fmi2Error or fmi2Fatal.
    pub fn errors(&self) -> Vec<String> {
        self.log
            .records()
            .into_iter()
            .filter(|r| r.status >= ERROR)
            .map(|r| r.message)
            .collect()
    }

    pub fn last_error(&self) -> String {
        self.errors().pop().unwrap_or_default()
    }

    pub fn records(&self) -> Vec<Record> {
        self.log.records()
    }

    pub fn setup(&mut self, start: f64) -> c_int {
        unsafe { fmi::fmi2SetupExperiment(self.c, 0, 0.0, start, 0, 0.0) }
    }
    pub fn enter_init(&mut self) -> c_int {
        unsafe { fmi::fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit_init(&mut self) -> c_int {
        unsafe { fmi::fmi2ExitInitializationMode(self.c) }
    }
    /// Setup at `start`, enter and exit initialization mode; all must be OK.
    pub fn init(&mut self, start: f64) {
        assert_eq!(self.setup(start), OK);
        assert_eq!(self.enter_init(), OK);
        assert_eq!(self.exit_init(), OK, "{:?}", self.errors());
    }
    pub fn step(&mut self, t: f64, h: f64) -> c_int {
        unsafe { fmi::fmi2DoStep(self.c, t, h, 1) }
    }
    pub fn terminate(&mut self) -> c_int {
        unsafe { fmi::fmi2Terminate(self.c) }
    }
    pub fn reset(&mut self) -> c_int {
        unsafe { fmi::fmi2Reset(self.c) }
    }

    pub fn set_reals(&mut self, vrs: &[u32], x: &[f64]) -> c_int {
        assert_eq!(vrs.len(), x.len());
        unsafe { fmi::fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), x.as_ptr()) }
    }
    pub fn set_real(&mut self, name: &str, x: f64) -> c_int {
        self.set_reals(&[vr(name)], &[x])
    }
    pub fn get_reals(&mut self, vrs: &[u32]) -> (c_int, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe { fmi::fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    /// A Real that must be readable.
    pub fn real(&mut self, name: &str) -> f64 {
        let (s, v) = self.get_reals(&[vr(name)]);
        assert_eq!(s, OK, "{:?}", self.errors());
        v[0]
    }
    pub fn set_integer(&mut self, name: &str, x: i32) -> c_int {
        unsafe { fmi::fmi2SetInteger(self.c, &vr(name), 1, &x) }
    }
    pub fn integer(&mut self, name: &str) -> i32 {
        let mut x = 0;
        assert_eq!(
            unsafe { fmi::fmi2GetInteger(self.c, &vr(name), 1, &mut x) },
            OK
        );
        x
    }
    pub fn set_boolean(&mut self, name: &str, x: bool) -> c_int {
        unsafe { fmi::fmi2SetBoolean(self.c, &vr(name), 1, &(x as c_int)) }
    }
    pub fn set_string(&mut self, name: &str, x: &str) -> c_int {
        let s = CString::new(x).unwrap();
        unsafe { fmi::fmi2SetString(self.c, &vr(name), 1, &s.as_ptr()) }
    }
    pub fn string(&mut self, name: &str) -> String {
        let mut p: *const c_char = null();
        assert_eq!(
            unsafe { fmi::fmi2GetString(self.c, &vr(name), 1, &mut p) },
            OK
        );
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }

    /// Every variable's value, as text that is exact for Reals (bit
    /// patterns), so two snapshots compare bit-identically. Must be called
    /// in a state where fmi2Get* is allowed.
    pub fn all_values(&mut self) -> Vec<String> {
        let d = decl();
        let mut out = Vec::new();
        for v in d.variables() {
            let r = v.vr;
            let text = unsafe {
                match v.kind {
                    fmi_export::Kind::Real => {
                        let mut x = 0.0;
                        assert_eq!(fmi::fmi2GetReal(self.c, &r, 1, &mut x), OK);
                        format!("{:016x}", x.to_bits())
                    }
                    fmi_export::Kind::Integer => {
                        let mut x = 0;
                        assert_eq!(fmi::fmi2GetInteger(self.c, &r, 1, &mut x), OK);
                        x.to_string()
                    }
                    fmi_export::Kind::Boolean => {
                        let mut x = 0;
                        assert_eq!(fmi::fmi2GetBoolean(self.c, &r, 1, &mut x), OK);
                        x.to_string()
                    }
                    fmi_export::Kind::String => {
                        let mut p: *const c_char = null();
                        assert_eq!(fmi::fmi2GetString(self.c, &r, 1, &mut p), OK);
                        CStr::from_ptr(p).to_string_lossy().into_owned()
                    }
                }
            };
            out.push(format!("{}={text}", v.name));
        }
        out
    }

    pub fn get_state(&mut self) -> *mut c_void {
        let mut s = null_mut();
        assert_eq!(unsafe { fmi::fmi2GetFMUstate(self.c, &mut s) }, OK);
        assert!(!s.is_null());
        s
    }
    pub fn set_state(&mut self, s: *mut c_void) -> c_int {
        unsafe { fmi::fmi2SetFMUstate(self.c, s) }
    }
    pub fn free_state(&mut self, mut s: *mut c_void) {
        assert_eq!(unsafe { fmi::fmi2FreeFMUstate(self.c, &mut s) }, OK);
        assert!(s.is_null(), "fmi2FreeFMUstate must set the pointer to NULL");
    }
    pub fn serialize(&mut self, s: *mut c_void) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(
            unsafe { fmi::fmi2SerializedFMUstateSize(self.c, s, &mut size) },
            OK
        );
        let mut buf = vec![0u8; size];
        let st =
            unsafe { fmi::fmi2SerializeFMUstate(self.c, s, buf.as_mut_ptr() as *mut c_char, size) };
        assert_eq!(st, OK, "{:?}", self.errors());
        buf
    }
    /// `fmi2DeSerializeFMUstate`: the status and the new state (NULL on
    /// failure).
    pub fn deserialize(&mut self, bytes: &[u8]) -> (c_int, *mut c_void) {
        let mut s = null_mut();
        let st = unsafe {
            fmi::fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const c_char,
                bytes.len(),
                &mut s,
            )
        };
        (st, s)
    }

    pub fn bool_status(&mut self, kind: c_int) -> (c_int, bool) {
        let mut v = -1;
        let s = unsafe { fmi::fmi2GetBooleanStatus(self.c, kind, &mut v) };
        (s, v == 1)
    }
    pub fn real_status(&mut self, kind: c_int) -> (c_int, f64) {
        let mut v = f64::NAN;
        let s = unsafe { fmi::fmi2GetRealStatus(self.c, kind, &mut v) };
        (s, v)
    }
    pub fn status(&mut self, kind: c_int) -> (c_int, c_int) {
        let mut v = -1;
        let s = unsafe { fmi::fmi2GetStatus(self.c, kind, &mut v) };
        (s, v)
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { fmi::fmi2FreeInstance(self.c) }
    }
}

/// Run steps `first..first + n` of size `h` (step k starts at k h, so
/// runs split anywhere meet the same communication points bit for bit) and
/// record the (x, v, a, energy) bit patterns after each.
pub fn trajectory(inst: &mut Inst, first: usize, n: usize, h: f64) -> Vec<[u64; 4]> {
    let vrs = [vr("x"), vr("v"), vr("a"), vr("energy")];
    let mut out = Vec::with_capacity(n);
    for k in first..first + n {
        let t = k as f64 * h;
        // A time-varying force, so that inputs matter for the comparison.
        assert_eq!(inst.set_real("F", (3.0 * t).sin()), OK);
        assert_eq!(inst.step(t, h), OK, "{:?}", inst.errors());
        let (s, v) = inst.get_reals(&vrs);
        assert_eq!(s, OK);
        out.push([
            v[0].to_bits(),
            v[1].to_bits(),
            v[2].to_bits(),
            v[3].to_bits(),
        ]);
    }
    out
}
