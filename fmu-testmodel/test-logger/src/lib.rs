//! A real C variadic `fmi2CallbackLogger` for tests that drive an FMU
//! through its C entry points, and a [`Recorder`] that keeps every message
//! it receives (instance name, status, category, formatted text).
//!
//! ```ignore
//! let rec = Recorder::new();
//! let cb = rec.callbacks();
//! let c = fmi2Instantiate(name, 1, guid, res, &cb, 0, 1);
//! assert!(rec.records().iter().any(|r| r.message.contains("...")));
//! ```

use fmi_export::api::CallbackFunctions;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

/// One message as the master saw it.
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub instance: String,
    pub status: i32,
    pub category: String,
    pub message: String,
}

type SinkFn = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// Layout of `fmi_test_env` in `c/logger.c`.
#[repr(C)]
struct Env {
    sink: SinkFn,
    ctx: *mut c_void,
}

extern "C" {
    /// Formats `format` with its arguments (vsnprintf) and passes the text
    /// to the sink of the `fmi_test_env` that `env` points to.
    pub fn fmi_test_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn sink(
    ctx: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let records = &*(ctx as *const Mutex<Vec<Record>>);
    let r = Record {
        instance: text(instance),
        status,
        category: text(category),
        message: text(message),
    };
    if let Ok(mut v) = records.lock() {
        v.push(r);
    }
}

/// Collects the messages of the instances it is the environment of. The
/// boxes keep the addresses handed to C stable when the recorder moves.
pub struct Recorder {
    env: Box<Env>,
    records: Box<Mutex<Vec<Record>>>,
}

// The raw pointer in `env` points into `records`, owned by the recorder.
unsafe impl Send for Recorder {}

impl Default for Recorder {
    fn default() -> Self {
        Self::new()
    }
}

impl Recorder {
    pub fn new() -> Self {
        let records = Box::new(Mutex::new(Vec::new()));
        let env = Box::new(Env {
            sink,
            ctx: &*records as *const Mutex<Vec<Record>> as *mut c_void,
        });
        Recorder { env, records }
    }

    /// `fmi2CallbackFunctions` with the C logger and this recorder as the
    /// component environment (no memory callbacks: the FMUs declare
    /// `canNotUseMemoryManagementFunctions`).
    pub fn callbacks(&self) -> CallbackFunctions {
        CallbackFunctions {
            logger: Some(fmi_test_logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*self.env as *const Env as *mut c_void,
        }
    }

    /// Every message so far.
    pub fn records(&self) -> Vec<Record> {
        self.records.lock().map(|v| v.clone()).unwrap_or_default()
    }

    /// Every message so far, and forget them.
    pub fn take(&self) -> Vec<Record> {
        self.records
            .lock()
            .map(|mut v| std::mem::take(&mut *v))
            .unwrap_or_default()
    }
}
