//! Models of the fmi-export layer run in this process: the master drives
//! them through `fmi_export::local::Local`, which calls the very functions
//! the exported C entry points call (same state machine, same checks), so
//! a system of in-process models is the system of their FMUs without the
//! packaging. Their modelDescription is the one the exporter writes.

use crate::fmu::{CallError, LogMessage};
use crate::md::{self, ModelDescription};
use crate::unit::{Source, Unit};
use fmi_export::local::Local;
use fmi_export::{Category, Model};
use std::ffi::c_int;
use std::path::Path;

/// A model type `M` as an FMU the master can instantiate.
pub struct InProcess {
    md: ModelDescription,
    /// The files the model's `ModelInfo::resources` names, as the FMU's
    /// `resources/` folder; removed when dropped.
    resources: tempfile::TempDir,
    make: fn(&str, &Path) -> Box<dyn Unit + Send>,
}

fn make<M: Model>(name: &str, resources: &Path) -> Box<dyn Unit + Send> {
    Box::new(Local::<M>::new(name, Some(resources)))
}

impl InProcess {
    /// `M` with its resources copied from `root` (the directory the
    /// `ModelInfo::resources` paths are relative to).
    pub fn new<M: Model>(root: &Path) -> Result<InProcess, String> {
        let info = M::info();
        let md = md::parse(&fmi_export::model_description::<M>())
            .map_err(|e| format!("{}: modelDescription {e}", info.model_identifier))?;
        let resources = tempfile::Builder::new()
            .prefix("fmi-master-resources-")
            .tempdir()
            .map_err(|e| format!("cannot create a temporary directory: {e}"))?;
        for r in info.resources {
            let src = root.join(r);
            let name = src.file_name().unwrap_or_default();
            std::fs::copy(&src, resources.path().join(name)).map_err(|e| {
                format!("{}: resource {}: {e}", info.model_identifier, src.display())
            })?;
        }
        Ok(InProcess {
            md,
            resources,
            make: make::<M>,
        })
    }
}

impl Source for InProcess {
    type Unit<'a> = Box<dyn Unit + Send>;

    fn md(&self) -> &ModelDescription {
        &self.md
    }

    fn origin(&self) -> String {
        format!("{} (in process)", self.md.model_identifier)
    }

    fn instantiate(&self, name: &str) -> Result<Self::Unit<'_>, String> {
        Ok((self.make)(name, self.resources.path()))
    }
}

/// A harness error as the master's: the function, the status and the
/// message the model logged.
fn call<T>(func: &str, r: Result<T, fmi_export::local::CallError>) -> Result<T, CallError> {
    r.map_err(|e| {
        let status = e.status as c_int;
        CallError {
            status,
            message: format!(
                "{func} returned {}: {}",
                fmi2_types::Status::name_of(status),
                e.message
            ),
        }
    })
}

impl<M: Model> Unit for Local<M> {
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), CallError> {
        call("fmi2SetupExperiment", self.setup(start, stop))
    }
    fn enter_initialization_mode(&mut self) -> Result<(), CallError> {
        call("fmi2EnterInitializationMode", self.enter_init())
    }
    fn exit_initialization_mode(&mut self) -> Result<(), CallError> {
        call("fmi2ExitInitializationMode", self.exit_init())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<c_int, CallError> {
        call("fmi2DoStep", self.step(t, h)).map(|s| s as c_int)
    }
    fn terminate(&mut self) -> Result<(), CallError> {
        call("fmi2Terminate", Local::terminate(self))
    }
    fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<(), CallError> {
        call("fmi2GetReal", self.get_reals(vr, out))
    }
    fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<(), CallError> {
        call("fmi2SetReal", self.set_reals(vr, v))
    }
    fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        call("fmi2GetInteger", self.get_integers(vr, out))
    }
    fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<(), CallError> {
        call("fmi2SetInteger", self.set_integers(vr, v))
    }
    fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        call("fmi2GetBoolean", self.get_booleans(vr, out))
    }
    fn set_boolean(&mut self, vr: &[u32], v: &[i32]) -> Result<(), CallError> {
        call("fmi2SetBoolean", self.set_booleans(vr, v))
    }
    fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<(), CallError> {
        call("fmi2GetString", self.get_strings(vr, out))
    }
    fn set_string(&mut self, vr: &[u32], v: &[String]) -> Result<(), CallError> {
        call("fmi2SetString", self.set_strings(vr, v))
    }
    fn take_log(&self) -> Vec<LogMessage> {
        self.take_messages()
            .into_iter()
            .map(|(c, message)| LogMessage {
                instance: String::new(),
                // The status categories are numbered as the statuses.
                status: if c == Category::Calls { 0 } else { c as c_int },
                category: c.name().to_string(),
                message,
            })
            .collect()
    }
}
