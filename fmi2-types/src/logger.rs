//! The master's side of logging: the C shim `c/logger.c` formats each
//! message of the variadic `fmi2CallbackLogger`, and a [`Recorder`] keeps
//! what it receives. kitesim and the tests that drive FMUs through their C
//! entry points both use it.
//!
//! ```ignore
//! let rec = Recorder::new();
//! let cb = Box::new(rec.callbacks());     // must outlive the instance
//! let c = fmi2Instantiate(name, 1, guid, res, &*cb, 0, 1);
//! assert!(rec.take().iter().any(|r| r.message.contains("...")));
//! ```

use crate::CallbackFunctions;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

extern "C" {
    /// Formats `fmt` with its arguments (vsnprintf, any length) and passes
    /// the text to the sink at the start of `env` (an [`Env`]).
    fn fmi2_types_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        fmt: *const c_char,
        ...
    );
    fn fmi2_types_calloc(n: usize, size: usize) -> *mut c_void;
    fn fmi2_types_free(p: *mut c_void);
}

/// One message as the master saw it (NULL strings read as "").
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub instance: String,
    /// The `fmi2Status` the FMU logged with.
    pub status: c_int,
    pub category: String,
    pub message: String,
}

type Sink = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// The component environment; its first field is the sink the C shim
/// calls (layout shared with `struct fmi2_types_env` in c/logger.c).
#[repr(C)]
struct Env {
    sink: Sink,
    records: Mutex<Vec<Record>>,
}

unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let env = &*(env as *const Env);
    let r = Record {
        instance: text(instance),
        status,
        category: text(category),
        message: text(message),
    };
    if let Ok(mut v) = env.records.lock() {
        v.push(r);
    }
}

/// Collects the messages of the instances it is the environment of. The
/// box keeps the address handed to C stable when the recorder moves.
pub struct Recorder {
    env: Box<Env>,
}

impl Default for Recorder {
    fn default() -> Self {
        Self::new()
    }
}

impl Recorder {
    pub fn new() -> Self {
        Recorder {
            env: Box::new(Env {
                sink,
                records: Mutex::new(Vec::new()),
            }),
        }
    }

    /// `fmi2CallbackFunctions` with the C logger, calloc/free and this
    /// recorder as the component environment. FMI 2.0 lets an FMU keep the
    /// pointer it is given, so the caller keeps the struct (e.g. boxed) as
    /// long as the instance, and the recorder too.
    pub fn callbacks(&self) -> CallbackFunctions {
        CallbackFunctions {
            logger: Some(fmi2_types_logger),
            allocate_memory: Some(fmi2_types_calloc),
            free_memory: Some(fmi2_types_free),
            step_finished: None,
            component_environment: &*self.env as *const Env as *mut c_void,
        }
    }

    /// Every message so far.
    pub fn records(&self) -> Vec<Record> {
        self.env
            .records
            .lock()
            .map(|v| v.clone())
            .unwrap_or_default()
    }

    /// Every message so far, and forget them.
    pub fn take(&self) -> Vec<Record> {
        self.env
            .records
            .lock()
            .map(|mut v| std::mem::take(&mut *v))
            .unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shim_formats_and_records() {
        let rec = Recorder::new();
        let cb = rec.callbacks();
        let long = "x".repeat(5000);
        let long_c = std::ffi::CString::new(long.clone()).unwrap();
        unsafe {
            let log = cb.logger.unwrap();
            log(
                cb.component_environment,
                c"inst".as_ptr(),
                2,
                c"logStatusDiscard".as_ptr(),
                c"%s at %d%%".as_ptr(),
                c"stop".as_ptr(),
                7 as c_int,
            );
            log(
                cb.component_environment,
                std::ptr::null(),
                0,
                std::ptr::null(),
                c"%s".as_ptr(),
                long_c.as_ptr(),
            );
        }
        let r = rec.take();
        assert_eq!(r.len(), 2);
        assert_eq!(
            r[0],
            Record {
                instance: "inst".into(),
                status: 2,
                category: "logStatusDiscard".into(),
                message: "stop at 7%".into(),
            }
        );
        assert_eq!((r[1].instance.as_str(), r[1].message.len()), ("", 5000));
        assert!(rec.records().is_empty());
    }
}
