//! An in-process harness for Rust tests and Rust masters: one instance of a
//! model driven through the very functions the C entry points call (same
//! state machine, same argument checks), addressed by variable name, with
//! the log collected in memory.
//!
//! ```ignore
//! let mut k = Local::<MyModel>::new("kite", Some(&resources_dir));
//! k.set_real("tether.initial_length", 125.0)?;
//! k.init(0.0)?;
//! k.step(0.0, 0.01)?;
//! let x = k.get_real("kite.x")?;
//! ```

use crate::api;
use crate::instance::Instance;
use crate::logging::{Category, Logger, Sink};
use crate::vars::{Declarations, Kind};
use crate::{Model, Status};
use std::ffi::{c_int, c_void, CStr, CString};
use std::path::Path;

/// One instance of `M`, owned by the caller.
pub struct Local<M: Model> {
    inst: *mut Instance<M>,
    sink: Sink,
}

// The instance owns all its data (no shared state), like an FMU instance
// handed to one thread at a time.
unsafe impl<M: Model> Send for Local<M> {}

/// The layer returns only valid codes; anything else would be a fault.
fn status(code: c_int) -> Status {
    Status::from_raw(code).unwrap_or(Status::Fatal)
}

/// Error of a harness call: the FMI status and the messages it logged.
#[derive(Clone, Debug, PartialEq)]
pub struct CallError {
    pub status: Status,
    pub message: String,
}

impl std::fmt::Display for CallError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{:?}: {}", self.status, self.message)
    }
}
impl std::error::Error for CallError {}

impl<M: Model> Local<M> {
    /// Instantiate with logging on (every category but `logCalls`).
    pub fn new(name: &str, resources: Option<&Path>) -> Self {
        let sink = Sink::default();
        let mut logger = Logger::new(None, std::ptr::null_mut(), name, true);
        logger.sink = Some(sink.clone());
        let inst = Box::new(Instance::<M>::new(logger, resources.map(Path::to_path_buf)));
        Local {
            inst: Box::into_raw(inst),
            sink,
        }
    }

    fn c(&self) -> *mut c_void {
        self.inst as *mut c_void
    }

    /// Every message logged so far, as `category: text`.
    pub fn messages(&self) -> Vec<String> {
        self.sink
            .lock()
            .map(|v| {
                v.iter()
                    .map(|(c, m)| format!("{}: {m}", c.name()))
                    .collect()
            })
            .unwrap_or_default()
    }

    fn check(&self, code: c_int) -> Result<Status, CallError> {
        let s = status(code);
        if s <= Status::Warning {
            return Ok(s);
        }
        let message = self
            .sink
            .lock()
            .ok()
            .and_then(|v| {
                v.iter()
                    .rev()
                    .find(|(c, _)| *c != Category::Calls)
                    .map(|(_, m)| m.clone())
            })
            .unwrap_or_default();
        Err(CallError { status: s, message })
    }

    /// The declarations of this instance's model.
    pub fn declarations(&self) -> &Declarations {
        unsafe { &(*self.inst).decl }
    }

    /// Value reference of a variable, checking its type.
    pub fn vr(&self, name: &str, kind: Kind) -> Result<u32, CallError> {
        match self.declarations().by_name(name) {
            Some(v) if v.kind == kind => Ok(v.vr),
            Some(v) => Err(CallError {
                status: Status::Error,
                message: format!(
                    "`{name}` is a {}, not a {}",
                    v.kind.xml_name(),
                    kind.xml_name()
                ),
            }),
            None => Err(CallError {
                status: Status::Error,
                message: format!("no variable `{name}`"),
            }),
        }
    }

    /// `fmi2SetupExperiment(start)`, `fmi2EnterInitializationMode`,
    /// `fmi2ExitInitializationMode`.
    pub fn init(&mut self, start: f64) -> Result<(), CallError> {
        self.setup(start, None)?;
        self.enter_init()?;
        self.exit_init()
    }
    pub fn setup(&mut self, start: f64, stop: Option<f64>) -> Result<(), CallError> {
        let code = unsafe {
            api::setup_experiment::<M>(
                self.c(),
                0,
                0.0,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        self.check(code).map(drop)
    }
    pub fn enter_init(&mut self) -> Result<(), CallError> {
        let code = unsafe { api::enter_initialization_mode::<M>(self.c()) };
        self.check(code).map(drop)
    }
    pub fn exit_init(&mut self) -> Result<(), CallError> {
        let code = unsafe { api::exit_initialization_mode::<M>(self.c()) };
        self.check(code).map(drop)
    }
    /// `fmi2DoStep`; `Ok(Status::Ok)`, or `Err` with `Status::Discard` etc.
    pub fn step(&mut self, t: f64, h: f64) -> Result<Status, CallError> {
        let code = unsafe { api::do_step::<M>(self.c(), t, h, 1) };
        self.check(code)
    }
    pub fn terminate(&mut self) -> Result<(), CallError> {
        let code = unsafe { api::terminate::<M>(self.c()) };
        self.check(code).map(drop)
    }
    pub fn reset(&mut self) -> Result<(), CallError> {
        let code = unsafe { api::reset::<M>(self.c()) };
        self.check(code).map(drop)
    }

    /// `fmi2SetReal` on many value references at once (the fast path).
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), values.len());
        let code =
            unsafe { api::set_real::<M>(self.c(), vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(code).map(drop)
    }
    /// `fmi2GetReal` on many value references at once (the fast path).
    pub fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), out.len());
        let code =
            unsafe { api::get_real::<M>(self.c(), vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check(code).map(drop)
    }

    pub fn set_real(&mut self, name: &str, x: f64) -> Result<(), CallError> {
        let vr = self.vr(name, Kind::Real)?;
        self.set_reals(&[vr], &[x])
    }
    pub fn get_real(&mut self, name: &str) -> Result<f64, CallError> {
        let vr = self.vr(name, Kind::Real)?;
        let mut x = [0.0];
        self.get_reals(&[vr], &mut x)?;
        Ok(x[0])
    }
    pub fn set_integer(&mut self, name: &str, x: i32) -> Result<(), CallError> {
        let vr = self.vr(name, Kind::Integer)?;
        let code = unsafe { api::set_integer::<M>(self.c(), &vr, 1, &x) };
        self.check(code).map(drop)
    }
    pub fn get_integer(&mut self, name: &str) -> Result<i32, CallError> {
        let vr = self.vr(name, Kind::Integer)?;
        let mut x = 0;
        let code = unsafe { api::get_integer::<M>(self.c(), &vr, 1, &mut x) };
        self.check(code).map(|_| x)
    }
    pub fn set_boolean(&mut self, name: &str, x: bool) -> Result<(), CallError> {
        let vr = self.vr(name, Kind::Boolean)?;
        let code = unsafe { api::set_boolean::<M>(self.c(), &vr, 1, &(x as c_int)) };
        self.check(code).map(drop)
    }
    pub fn get_boolean(&mut self, name: &str) -> Result<bool, CallError> {
        let vr = self.vr(name, Kind::Boolean)?;
        let mut x = 0;
        let code = unsafe { api::get_boolean::<M>(self.c(), &vr, 1, &mut x) };
        self.check(code).map(|_| x != 0)
    }
    pub fn set_string(&mut self, name: &str, x: &str) -> Result<(), CallError> {
        let vr = self.vr(name, Kind::String)?;
        let s = CString::new(x).map_err(|_| CallError {
            status: Status::Error,
            message: "NUL in string".into(),
        })?;
        let p = s.as_ptr();
        let code = unsafe { api::set_string::<M>(self.c(), &vr, 1, &p) };
        self.check(code).map(drop)
    }
    pub fn get_string(&mut self, name: &str) -> Result<String, CallError> {
        let vr = self.vr(name, Kind::String)?;
        let mut p = std::ptr::null();
        let code = unsafe { api::get_string::<M>(self.c(), &vr, 1, &mut p) };
        self.check(code)?;
        Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }

    /// `fmi2GetInteger` on many value references at once.
    pub fn get_integers(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), out.len());
        let code =
            unsafe { api::get_integer::<M>(self.c(), vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check(code).map(drop)
    }
    /// `fmi2SetInteger` on many value references at once.
    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), values.len());
        let code =
            unsafe { api::set_integer::<M>(self.c(), vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(code).map(drop)
    }
    /// `fmi2GetBoolean` on many value references at once (C ints, 0 or 1).
    pub fn get_booleans(&mut self, vrs: &[u32], out: &mut [c_int]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), out.len());
        let code =
            unsafe { api::get_boolean::<M>(self.c(), vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check(code).map(drop)
    }
    /// `fmi2SetBoolean` on many value references at once (C ints, 0 or 1).
    pub fn set_booleans(&mut self, vrs: &[u32], values: &[c_int]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), values.len());
        let code =
            unsafe { api::set_boolean::<M>(self.c(), vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(code).map(drop)
    }
    /// `fmi2GetString` on many value references at once.
    pub fn get_strings(&mut self, vrs: &[u32], out: &mut [String]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), out.len());
        let mut p = vec![std::ptr::null(); vrs.len()];
        let code =
            unsafe { api::get_string::<M>(self.c(), vrs.as_ptr(), vrs.len(), p.as_mut_ptr()) };
        self.check(code)?;
        for (o, p) in out.iter_mut().zip(p) {
            *o = if p.is_null() {
                String::new()
            } else {
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            };
        }
        Ok(())
    }
    /// `fmi2SetString` on many value references at once.
    pub fn set_strings(&mut self, vrs: &[u32], values: &[String]) -> Result<(), CallError> {
        assert_eq!(vrs.len(), values.len());
        let cs = values
            .iter()
            .map(|v| CString::new(v.as_str()))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| CallError {
                status: Status::Error,
                message: "NUL in string".into(),
            })?;
        let p: Vec<*const std::ffi::c_char> = cs.iter().map(|c| c.as_ptr()).collect();
        let code = unsafe { api::set_string::<M>(self.c(), vrs.as_ptr(), vrs.len(), p.as_ptr()) };
        self.check(code).map(drop)
    }

    /// The messages logged since the last call, drained.
    pub fn take_messages(&self) -> Vec<(Category, String)> {
        self.sink
            .lock()
            .map(|mut v| std::mem::take(&mut *v))
            .unwrap_or_default()
    }

    /// `fmi2GetFMUstate` + `fmi2SerializeFMUstate`.
    pub fn serialize_state(&mut self) -> Result<Vec<u8>, CallError> {
        let mut s = std::ptr::null_mut();
        self.check(unsafe { api::get_fmu_state::<M>(self.c(), &mut s) })?;
        let mut size = 0;
        let r = self.check(unsafe { api::serialized_fmu_state_size::<M>(self.c(), s, &mut size) });
        let mut buf = vec![0u8; size];
        let r = r.and_then(|_| {
            self.check(unsafe {
                api::serialize_fmu_state::<M>(self.c(), s, buf.as_mut_ptr() as *mut _, size)
            })
        });
        self.check(unsafe { api::free_fmu_state::<M>(self.c(), &mut s) })?;
        r.map(|_| buf)
    }

    /// `fmi2DeSerializeFMUstate` + `fmi2SetFMUstate`.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<(), CallError> {
        let mut s = std::ptr::null_mut();
        self.check(unsafe {
            api::deserialize_fmu_state::<M>(
                self.c(),
                bytes.as_ptr() as *const _,
                bytes.len(),
                &mut s,
            )
        })?;
        let r = self.check(unsafe { api::set_fmu_state::<M>(self.c(), s) });
        self.check(unsafe { api::free_fmu_state::<M>(self.c(), &mut s) })?;
        r.map(drop)
    }
}

impl<M: Model> Drop for Local<M> {
    fn drop(&mut self) {
        unsafe { api::free_instance::<M>(self.c()) };
    }
}
