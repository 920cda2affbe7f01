//! Loading an FMI 2.0 Co-Simulation FMU: unpack the zip into a temporary
//! directory, read its modelDescription, load its binary with libloading, and
//! drive instances through the C ABI.

use crate::md::{self, ModelDescription};
use fmi2_types::functions as f;
use fmi2_types::logger::Recorder;
use fmi2_types::{CallbackFunctions, Status, Type};
use std::ffi::{c_char, c_int, CStr, CString};
use std::path::{Path, PathBuf};

pub use fmi2_types::logger::Record as LogMessage;

type Component = f::Component;

macro_rules! fmi_functions {
    ($($field:ident : $sym:literal : $ty:ty;)*) => {
        /// The fmi2 entry points a co-simulation master calls.
        struct Functions { $($field: $ty,)* }

        impl Functions {
            unsafe fn load(lib: &libloading::Library) -> Result<Self, String> {
                Ok(Functions { $($field: *lib.get::<$ty>($sym.as_bytes())
                    .map_err(|e| format!("binary lacks {}: {e}", $sym))?,)* })
            }
        }
    };
}

fmi_functions! {
    instantiate: "fmi2Instantiate": f::InstantiateFn;
    free_instance: "fmi2FreeInstance": f::FreeInstanceFn;
    set_debug_logging: "fmi2SetDebugLogging": f::SetDebugLoggingFn;
    setup_experiment: "fmi2SetupExperiment": f::SetupExperimentFn;
    enter_init: "fmi2EnterInitializationMode": f::EnterInitializationModeFn;
    exit_init: "fmi2ExitInitializationMode": f::ExitInitializationModeFn;
    terminate: "fmi2Terminate": f::TerminateFn;
    get_real: "fmi2GetReal": f::GetRealFn;
    get_integer: "fmi2GetInteger": f::GetIntegerFn;
    get_boolean: "fmi2GetBoolean": f::GetBooleanFn;
    get_string: "fmi2GetString": f::GetStringFn;
    set_real: "fmi2SetReal": f::SetRealFn;
    set_integer: "fmi2SetInteger": f::SetIntegerFn;
    set_boolean: "fmi2SetBoolean": f::SetBooleanFn;
    set_string: "fmi2SetString": f::SetStringFn;
    do_step: "fmi2DoStep": f::DoStepFn;
}

/// The largest modelDescription.xml read: this project's are 40-200 KB;
/// large tool-exported models reach a few MB.
const MAX_MODEL_DESCRIPTION: u64 = 64 << 20;

/// The modelDescription of the FMU at `path`, read from the zip without
/// unpacking it or loading its binary; errors name the file.
pub fn read_model_description(path: &Path) -> Result<ModelDescription, String> {
    use std::io::Read;
    let err = |m: String| format!("{}: {m}", path.display());
    let file = std::fs::File::open(path).map_err(|e| err(e.to_string()))?;
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| err(format!("not a valid FMU zip: {e}")))?;
    let entry = zip
        .by_name("modelDescription.xml")
        .map_err(|e| err(format!("no modelDescription.xml: {e}")))?;
    let mut xml = String::new();
    entry
        .take(MAX_MODEL_DESCRIPTION + 1)
        .read_to_string(&mut xml)
        .map_err(|e| err(format!("modelDescription.xml: {e}")))?;
    if xml.len() as u64 > MAX_MODEL_DESCRIPTION {
        return Err(err(format!(
            "modelDescription.xml is larger than {MAX_MODEL_DESCRIPTION} bytes"
        )));
    }
    md::parse(&xml).map_err(|e| err(format!("modelDescription.xml {e}")))
}

/// One unpacked and loaded FMU; any number of instances may be made of it,
/// from any thread (FMI 2.0 allows several instances per process unless
/// canBeInstantiatedOnlyOncePerProcess, which the caller is told via `md`).
pub struct Fmu {
    pub path: PathBuf,
    pub md: ModelDescription,
    /// Unpacked content; removed when the Fmu is dropped.
    dir: tempfile::TempDir,
    f: Functions,
    // Dropped after the functions: their pointers point into it.
    _lib: libloading::Library,
    /// The libpython the binary needs ([`crate::python`]), if it does.
    _python: Option<libloading::Library>,
}

// SAFETY: the function table is plain code pointers; FMI 2.0 instances are
// independent, and each Instance is used by one thread at a time.
unsafe impl Send for Fmu {}
unsafe impl Sync for Fmu {}

impl Fmu {
    /// Unpack and load `path`; every error names the file.
    pub fn load(path: &Path) -> Result<Fmu, String> {
        Fmu::load_with(path, None)
    }

    /// [`Fmu::load`], with the Python 3 whose libpython a binary that
    /// embeds CPython is given (default: `python3`, then `python`, on
    /// PATH; see [`crate::python`]).
    pub fn load_with(path: &Path, python: Option<&Path>) -> Result<Fmu, String> {
        let err = |m: String| format!("{}: {m}", path.display());
        let file = std::fs::File::open(path).map_err(|e| err(e.to_string()))?;
        let mut zip =
            zip::ZipArchive::new(file).map_err(|e| err(format!("not a valid FMU zip: {e}")))?;
        let dir = tempfile::Builder::new()
            .prefix("fmi-master-fmu-")
            .tempdir()
            .map_err(|e| err(format!("cannot create a temporary directory: {e}")))?;
        zip.extract(dir.path())
            .map_err(|e| err(format!("cannot unpack: {e}")))?;
        let xml_path = dir.path().join("modelDescription.xml");
        let xml = fmi_export::files::read_text(&xml_path, MAX_MODEL_DESCRIPTION)
            .map_err(|e| err(format!("modelDescription.xml: {e}")))?;
        let md = md::parse(&xml).map_err(|e| err(format!("modelDescription.xml {e}")))?;
        let so = dir
            .path()
            .join("binaries")
            .join(platform_dir())
            .join(format!(
                "{}{}",
                md.model_identifier,
                std::env::consts::DLL_SUFFIX
            ));
        if !so.exists() {
            return Err(err(format!(
                "no binary for this platform: {} missing",
                so.strip_prefix(dir.path()).unwrap_or(&so).display()
            )));
        }
        let bundled = dir.path().join(BUNDLED_PYTHONFMU).is_file();
        let python = needs_libpython(&so, python, bundled).map_err(err)?;
        // SAFETY: loading an FMU binary runs its initialisers; that is what
        // every FMI master does.
        let lib = unsafe { libloading::Library::new(&so) }
            .map_err(|e| err(format!("cannot load binary: {e}")))?;
        let f = unsafe { Functions::load(&lib) }.map_err(err)?;
        Ok(Fmu {
            path: path.to_path_buf(),
            md,
            dir,
            f,
            _lib: lib,
            _python: python,
        })
    }

    pub fn resources_uri(&self) -> String {
        url::Url::from_directory_path(self.dir.path().join("resources"))
            .map(|u| u.to_string())
            .unwrap_or_default()
    }

    /// Instantiate a Co-Simulation slave (not yet initialised).
    pub fn instantiate(&self, name: &str) -> Result<Instance<'_>, String> {
        let log = Recorder::new();
        let callbacks = Box::new(log.callbacks());
        let cname = cstring(name)?;
        let guid = cstring(&self.md.guid)?;
        let res = cstring(&self.resources_uri())?;
        // SAFETY: every pointer stays valid for the call; `callbacks` and
        // `log` live in the Instance, as long as the component.
        // loggingOn = 1: warnings and discards carry the reason for a stop
        // (an FMU's default categories; our FMUs leave the call trace off).
        let c = unsafe {
            (self.f.instantiate)(
                cname.as_ptr(),
                Type::CoSimulation.raw(),
                guid.as_ptr(),
                res.as_ptr(),
                &*callbacks,
                0,
                1,
            )
        };
        let mut inst = Instance {
            fmu: self,
            c,
            name: name.to_string(),
            log,
            _callbacks: callbacks,
        };
        if c.is_null() {
            inst.c = std::ptr::null_mut();
            return Err(format!(
                "{name}: fmi2Instantiate failed{}",
                inst.last_message_suffix()
            ));
        }
        Ok(inst)
    }
}

/// Where `pythonfmu build` puts its own copy of the pythonfmu package.
pub const BUNDLED_PYTHONFMU: &str = "resources/pythonfmu/__init__.py";

/// The libpython the binary `so` needs, loaded, if it needs one
/// (`bundled`: the FMU brings its pythonfmu package).
#[cfg(unix)]
fn needs_libpython(
    so: &Path,
    python: Option<&Path>,
    bundled: bool,
) -> Result<Option<libloading::Library>, String> {
    if !crate::python::needs_python(so)? {
        return Ok(None);
    }
    crate::python::load_libpython(python, bundled)
        .map(Some)
        .map_err(|e| format!("the binary embeds Python (pythonfmu): {e}"))
}

#[cfg(not(unix))]
fn needs_libpython(
    _so: &Path,
    _python: Option<&Path>,
    _bundled: bool,
) -> Result<Option<libloading::Library>, String> {
    Ok(None)
}

/// The folder of `binaries/` for this platform (FMI 2.0 section 2.1).
pub fn platform_dir() -> &'static str {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86") => "linux32",
        ("linux", _) => "linux64",
        ("windows", "x86") => "win32",
        ("windows", _) => "win64",
        ("macos", _) => "darwin64",
        _ => "unknown",
    }
}

fn cstring(s: &str) -> Result<CString, String> {
    CString::new(s).map_err(|_| format!("{s:?} contains a NUL byte"))
}

/// A failed FMI call: which function, status, and what the FMU logged.
#[derive(Debug, Clone)]
pub struct CallError {
    pub status: c_int,
    pub message: String,
}

impl std::fmt::Display for CallError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    c: Component,
    pub name: String,
    log: Recorder,
    _callbacks: Box<CallbackFunctions>,
}

// SAFETY: an instance is used by one thread at a time (FMI 2.0 allows that).
unsafe impl Send for Instance<'_> {}

impl Instance<'_> {
    /// Messages logged since the last call, drained.
    pub fn take_log(&self) -> Vec<LogMessage> {
        self.log.take()
    }

    fn last_message_suffix(&self) -> String {
        let log = self.take_log();
        match log
            .iter()
            .rev()
            .find(|m| m.status >= Status::Warning.raw())
            .or(log.last())
        {
            Some(m) => format!(": {}", m.message),
            None => String::new(),
        }
    }

    fn check(&self, func: &str, status: c_int) -> Result<c_int, CallError> {
        if matches!(Status::from_raw(status), Some(Status::Ok | Status::Warning)) {
            return Ok(status);
        }
        Err(CallError {
            status,
            message: format!(
                "{}: {func} returned {}{}",
                self.name,
                Status::name_of(status),
                self.last_message_suffix()
            ),
        })
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), CallError> {
        let s = unsafe {
            (self.fmu.f.setup_experiment)(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s).map(drop)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), CallError> {
        let s = unsafe { (self.fmu.f.enter_init)(self.c) };
        self.check("fmi2EnterInitializationMode", s).map(drop)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), CallError> {
        let s = unsafe { (self.fmu.f.exit_init)(self.c) };
        self.check("fmi2ExitInitializationMode", s).map(drop)
    }

    pub fn set_debug_logging(&mut self, on: bool) -> Result<(), CallError> {
        let s = unsafe { (self.fmu.f.set_debug_logging)(self.c, on as c_int, 0, std::ptr::null()) };
        self.check("fmi2SetDebugLogging", s).map(drop)
    }

    /// fmi2DoStep; Ok(status) for OK/Warning, Err with the logged message
    /// for Discard, Error, Fatal and Pending.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<c_int, CallError> {
        let s = unsafe { (self.fmu.f.do_step)(self.c, t, h, 1) };
        self.check("fmi2DoStep", s)
    }

    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<(), CallError> {
        debug_assert_eq!(vr.len(), out.len());
        let s = unsafe { (self.fmu.f.get_real)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s).map(drop)
    }

    pub fn set_real(&mut self, vr: &[u32], v: &[f64]) -> Result<(), CallError> {
        debug_assert_eq!(vr.len(), v.len());
        let s = unsafe { (self.fmu.f.set_real)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) };
        self.check("fmi2SetReal", s).map(drop)
    }

    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        let s =
            unsafe { (self.fmu.f.get_integer)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        self.check("fmi2GetInteger", s).map(drop)
    }

    pub fn set_integer(&mut self, vr: &[u32], v: &[i32]) -> Result<(), CallError> {
        let s = unsafe { (self.fmu.f.set_integer)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) };
        self.check("fmi2SetInteger", s).map(drop)
    }

    /// fmi2Boolean is a C int; values are 0 or 1.
    pub fn get_boolean(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), CallError> {
        let s =
            unsafe { (self.fmu.f.get_boolean)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        self.check("fmi2GetBoolean", s).map(drop)
    }

    pub fn set_boolean(&mut self, vr: &[u32], v: &[i32]) -> Result<(), CallError> {
        let s = unsafe { (self.fmu.f.set_boolean)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) };
        self.check("fmi2SetBoolean", s).map(drop)
    }

    pub fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<(), CallError> {
        let mut ptrs = vec![std::ptr::null::<c_char>(); vr.len()];
        let s =
            unsafe { (self.fmu.f.get_string)(self.c, vr.as_ptr(), vr.len(), ptrs.as_mut_ptr()) };
        self.check("fmi2GetString", s)?;
        for (o, p) in out.iter_mut().zip(ptrs) {
            // SAFETY: FMI 2.0: the strings stay valid until the next call.
            *o = if p.is_null() {
                String::new()
            } else {
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            };
        }
        Ok(())
    }

    pub fn set_string(&mut self, vr: &[u32], v: &[String]) -> Result<(), CallError> {
        let cs: Vec<CString> = v
            .iter()
            .map(|s| cstring(s))
            .collect::<Result<_, _>>()
            .map_err(|message| CallError {
                status: Status::Error.raw(),
                message,
            })?;
        let ptrs: Vec<*const c_char> = cs.iter().map(|c| c.as_ptr()).collect();
        let s = unsafe { (self.fmu.f.set_string)(self.c, vr.as_ptr(), vr.len(), ptrs.as_ptr()) };
        self.check("fmi2SetString", s).map(drop)
    }

    pub fn terminate(&mut self) -> Result<(), CallError> {
        let s = unsafe { (self.fmu.f.terminate)(self.c) };
        self.check("fmi2Terminate", s).map(drop)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        if !self.c.is_null() {
            // SAFETY: the component came from this FMU's fmi2Instantiate.
            unsafe { (self.fmu.f.free_instance)(self.c) };
        }
    }
}
