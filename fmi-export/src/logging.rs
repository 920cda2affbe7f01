//! Logging through the master's `fmi2CallbackLogger`.
//!
//! Rules (FMI 2.0.4, 2.1.5): with `loggingOn = false` only errors and fatal
//! errors reach the master (it needs them to know why a call failed); with
//! `loggingOn = true` a message is passed on when its category is enabled.
//! At instantiation every category but `logCalls` is enabled;
//! `fmi2SetDebugLogging(c, on, 0, NULL)` enables all of them, and a list
//! enables exactly the listed ones (`logAll` stands for all).

use fmi2_types::{CallbackLogger as LoggerFn, Status};
use std::ffi::{c_int, c_void, CString};

/// The log categories declared in every modelDescription.xml.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// Informational messages of the model (set-up, chosen options).
    Events = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    /// A trace of every FMI call.
    Calls = 5,
}

impl Category {
    pub const ALL: [Category; 6] = [
        Category::Events,
        Category::Warning,
        Category::Discard,
        Category::Error,
        Category::Fatal,
        Category::Calls,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::Warning => "logStatusWarning",
            Category::Discard => "logStatusDiscard",
            Category::Error => "logStatusError",
            Category::Fatal => "logStatusFatal",
            Category::Calls => "logCalls",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            Category::Events => "Informational messages of the model",
            Category::Warning => "Messages of calls that return fmi2Warning",
            Category::Discard => "Messages of calls that return fmi2Discard",
            Category::Error => "Messages of calls that return fmi2Error",
            Category::Fatal => "Messages of calls that return fmi2Fatal",
            Category::Calls => "A trace of every FMI function call",
        }
    }

    fn status(self) -> c_int {
        match self {
            Category::Events | Category::Calls => Status::Ok,
            Category::Warning => Status::Warning,
            Category::Discard => Status::Discard,
            Category::Error => Status::Error,
            Category::Fatal => Status::Fatal,
        }
        .raw()
    }

    #[inline]
    fn bit(self) -> u32 {
        1 << (self as u32)
    }
}

/// Name of the pseudo-category that enables every category.
pub const LOG_ALL: &str = "logAll";

/// Where an in-process harness ([`crate::local::Local`]) collects messages.
pub type Sink = std::sync::Arc<std::sync::Mutex<Vec<(Category, String)>>>;

/// The logging state of one instance.
pub(crate) struct Logger {
    pub(crate) callback: Option<LoggerFn>,
    pub(crate) sink: Option<Sink>,
    pub(crate) env: *mut c_void,
    pub(crate) instance_name: CString,
    pub(crate) logging_on: bool,
    pub(crate) enabled: u32,
}

// The environment pointer is the master's; the FMI standard lets the master
// use an instance from any one thread at a time, which is all we need.
unsafe impl Send for Logger {}

impl Logger {
    pub(crate) fn new(callback: Option<LoggerFn>, env: *mut c_void, name: &str, on: bool) -> Self {
        let instance_name = CString::new(name.replace('\0', "")).unwrap_or_default();
        let enabled = Category::ALL
            .iter()
            .filter(|c| **c != Category::Calls)
            .fold(0, |acc, c| acc | c.bit());
        Logger {
            callback,
            sink: None,
            env,
            instance_name,
            logging_on: on,
            enabled,
        }
    }

    #[inline]
    pub(crate) fn enabled(&self, cat: Category) -> bool {
        matches!(cat, Category::Error | Category::Fatal)
            || (self.logging_on && self.enabled & cat.bit() != 0)
    }

    #[inline]
    pub(crate) fn log(&self, cat: Category, msg: &str) {
        // Inlined test: a disabled category (logCalls, normally) costs
        // one branch per call.
        if self.enabled(cat) {
            self.emit(cat, msg);
        }
    }

    fn emit(&self, cat: Category, msg: &str) {
        if let Some(sink) = &self.sink {
            if let Ok(mut v) = sink.lock() {
                v.push((cat, msg.to_string()));
            }
        }
        let Some(cb) = self.callback else { return };
        let msg = CString::new(msg.replace('\0', " ")).unwrap_or_default();
        let cat_name = CString::new(cat.name()).unwrap_or_default();
        // The message goes in as an argument of "%s" so that a '%' in it is
        // never read as a format directive by the master's printf.
        unsafe {
            cb(
                self.env,
                self.instance_name.as_ptr(),
                cat.status(),
                cat_name.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        };
    }

    /// `fmi2SetDebugLogging`. Returns the unknown category name on error.
    pub(crate) fn set_debug_logging(&mut self, on: bool, cats: &[String]) -> Result<(), String> {
        let mut mask = 0;
        for name in cats {
            if name == LOG_ALL {
                mask = u32::MAX;
            } else if let Some(c) = Category::ALL.iter().find(|c| c.name() == name) {
                mask |= c.bit();
            } else {
                return Err(name.clone());
            }
        }
        self.logging_on = on;
        self.enabled = if cats.is_empty() { u32::MAX } else { mask };
        Ok(())
    }
}
