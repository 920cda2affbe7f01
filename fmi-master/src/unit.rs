//! What the master drives: a [`Source`] of instances (an FMU and its
//! modelDescription) and the [`Unit`] instance itself, one fmi2 call per
//! method. Two implementations: a loaded shared library
//! ([`crate::fmu::Fmu`], [`crate::fmu::Instance`]) and a model of the
//! fmi-export layer run in this process ([`crate::local::InProcess`]),
//! through the same C-ABI functions its exported FMU calls.
//!
//! The master is generic over the source: a run of loaded FMUs calls the
//! library through its function table directly, with no virtual call.

use crate::fmu::{CallError, LogMessage};
use crate::md::ModelDescription;
use std::ffi::c_int;

/// One FMI 2.0 Co-Simulation instance.
pub trait Unit {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), CallError>;
    fn enter_initialization_mode(&mut self) -> Result<(), CallError>;
    fn exit_initialization_mode(&mut self) -> Result<(), CallError>;
    /// fmi2DoStep; Ok(status) for OK/Warning, Err with the logged message
    /// for Discard, Error, Fatal and Pending.
    fn do_step(&mut self, t: f64, h: f64) -> Result<c_int, CallError>;
    fn terminate(&mut self) -> Result<(), CallError>;
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<(), CallError>;
    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<(), CallError>;
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), CallError>;
    fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<(), CallError>;
    /// fmi2Boolean is a C int; values are 0 or 1.
    fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), CallError>;
    fn set_boolean(&mut self, vr: &[u32], v: &[i32]) -> Result<(), CallError>;
    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<(), CallError>;
    fn set_string(&mut self, vr: &[u32], v: &[String]) -> Result<(), CallError>;
    /// Messages logged since the last call, drained.
    fn take_log(&self) -> Vec<LogMessage>;
}

/// An FMU the master can make instances of.
pub trait Source {
    type Unit<'a>: Unit
    where
        Self: 'a;
    fn md(&self) -> &ModelDescription;
    /// Where the FMU comes from (a file, a model in this process), for
    /// messages.
    fn origin(&self) -> String;
    /// A Co-Simulation instance (not yet initialised).
    fn instantiate(&self, name: &str) -> Result<Self::Unit<'_>, String>;
}

/// Forwarding, so that instances of different in-process models run as one
/// system.
impl<U: Unit + ?Sized> Unit for Box<U> {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), CallError> {
        (**self).setup_experiment(start, stop)
    }
    fn enter_initialization_mode(&mut self) -> Result<(), CallError> {
        (**self).enter_initialization_mode()
    }
    fn exit_initialization_mode(&mut self) -> Result<(), CallError> {
        (**self).exit_initialization_mode()
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<c_int, CallError> {
        (**self).do_step(t, h)
    }
    fn terminate(&mut self) -> Result<(), CallError> {
        (**self).terminate()
    }
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<(), CallError> {
        (**self).get_real(vr, out)
    }
    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<(), CallError> {
        (**self).set_real(vr, v)
    }
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        (**self).get_integer(vr, out)
    }
    fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<(), CallError> {
        (**self).set_integer(vr, v)
    }
    fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        (**self).get_boolean(vr, out)
    }
    fn set_boolean(&mut self, vr: &[u32], v: &[i32]) -> Result<(), CallError> {
        (**self).set_boolean(vr, v)
    }
    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<(), CallError> {
        (**self).get_string(vr, out)
    }
    fn set_string(&mut self, vr: &[u32], v: &[String]) -> Result<(), CallError> {
        (**self).set_string(vr, v)
    }
    fn take_log(&self) -> Vec<LogMessage> {
        (**self).take_log()
    }
}

/// A loaded shared library.
impl Source for crate::fmu::Fmu {
    type Unit<'a> = crate::fmu::Instance<'a>;

    fn md(&self) -> &ModelDescription {
        &self.md
    }

    fn origin(&self) -> String {
        self.path.display().to_string()
    }

    fn instantiate(&self, name: &str) -> Result<Self::Unit<'_>, String> {
        crate::fmu::Fmu::instantiate(self, name)
    }
}

impl Unit for crate::fmu::Instance<'_> {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), CallError> {
        Self::setup_experiment(self, start, stop)
    }
    fn enter_initialization_mode(&mut self) -> Result<(), CallError> {
        Self::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> Result<(), CallError> {
        Self::exit_initialization_mode(self)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<c_int, CallError> {
        Self::do_step(self, t, h)
    }
    fn terminate(&mut self) -> Result<(), CallError> {
        Self::terminate(self)
    }
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<(), CallError> {
        Self::get_real(self, vr, out)
    }
    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<(), CallError> {
        Self::set_real(self, vr, v)
    }
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        Self::get_integer(self, vr, out)
    }
    fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<(), CallError> {
        Self::set_integer(self, vr, v)
    }
    fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        Self::get_boolean(self, vr, out)
    }
    fn set_boolean(&mut self, vr: &[u32], v: &[i32]) -> Result<(), CallError> {
        Self::set_boolean(self, vr, v)
    }
    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<(), CallError> {
        Self::get_string(self, vr, out)
    }
    fn set_string(&mut self, vr: &[u32], v: &[String]) -> Result<(), CallError> {
        Self::set_string(self, vr, v)
    }
    fn take_log(&self) -> Vec<LogMessage> {
        Self::take_log(self)
    }
}
