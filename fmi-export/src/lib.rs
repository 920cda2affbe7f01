//! # fmi-export: the FMI 2.0 Co-Simulation layer of every FMU in this project
//!
//! A model is a type implementing [`Model`]: it declares its variables once
//! (in [`Model::new`]), computes its initial state from its parameters
//! ([`Model::initialize`]) and advances one communication step
//! ([`Model::do_step`]). [`export_fmu!`] then emits the 34 `fmi2*` C entry
//! points for that type; everything FMI (the state machine of FMI 2.0.4
//! section 4.2.4, argument checks, logging, FMU state get/set/serialize,
//! resource URIs, panic containment) lives here once.
//!
//! ```ignore
//! fmi_export::export_fmu!(my_crate::MyModel);
//! ```
//!
//! There is no global mutable state: every instance owns all its data, so
//! many instances may live in one process, each driven from its own thread.

pub mod api;
pub mod checks;
pub mod doc;
pub mod files;
mod instance;
pub mod local;
mod logging;
pub mod package;
pub mod params;
mod state;
pub mod units;
pub mod uri;
pub mod vars;
pub mod xml;

pub use logging::Category;
pub use params::{Block, Variables};
pub use state::{edit_payload, payload};
pub use vars::Kind;
pub use vars::{Bool, Declarations, Int, Real, Str, Values, VarRef};

use serde::{de::DeserializeOwned, Serialize};
use std::path::{Path, PathBuf};

/// The FMI 2.0 C types this layer exports, shared with masters.
pub use fmi2_types as fmi2;
pub use fmi2_types::Status;

/// `DefaultExperiment` of the model description.
#[derive(Clone, Copy, Debug)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

/// What a model says about itself, besides its variables.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    pub model_name: &'static str,
    /// Also the name of the shared library and of the `.fmu` file.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub default_experiment: DefaultExperiment,
    /// HTML fragment placed in `documentation/index.html` before the
    /// generated variable table: what the FMU models, its equations, frames.
    pub documentation: &'static str,
    /// Data files shipped in the FMU's `resources/` folder, as paths relative
    /// to the workspace root; each lands in `resources/` under its file name.
    pub resources: &'static [&'static str],
}

/// Why a step did not complete.
#[derive(Clone, Debug, PartialEq)]
pub enum StepFailure {
    /// The model cannot continue physically (e.g. the kite hit the seabed):
    /// `fmi2Discard`, the instance enters `stepFailed` and reports
    /// `fmi2Terminated = true`.
    Discard(String),
    /// A computational error: `fmi2Error`.
    Error(String),
}

/// What the model sees during a call: the variable values, the time, the
/// resources folder and a logger.
pub struct Context<'a> {
    /// Values of every declared variable; index with a handle: `ctx.v[h]`.
    pub v: &'a mut Values,
    /// Current communication point (start of the step inside `do_step`).
    pub time: f64,
    /// Stop time given by `fmi2SetupExperiment`, if any.
    pub stop_time: Option<f64>,
    pub(crate) logger: &'a logging::Logger,
    pub(crate) resources: Option<&'a Path>,
    pub(crate) outputs_deferred: bool,
    pub(crate) outputs_current: bool,
}

impl Context<'_> {
    /// Log an informational message (category `logEvents`).
    pub fn info(&self, msg: &str) {
        self.logger.log(Category::Events, msg);
    }
    /// Log a warning (category `logStatusWarning`).
    pub fn warn(&self, msg: &str) {
        self.logger.log(Category::Warning, msg);
    }
    /// The FMU's unpacked `resources/` folder, when the master gave one.
    pub fn resources(&self) -> Option<&Path> {
        self.resources
    }
    /// Called in [`Model::do_step`] instead of writing the outputs at
    /// `t + h`: the layer then calls [`Model::update_outputs`] (with
    /// `ctx.time = t + h`) when the master next reads a value, or sets an
    /// input and then reads, so outputs that feed through from inputs are
    /// computed once per communication point instead of twice. The NaN/inf
    /// check of the outputs moves with them to that read. No effect outside
    /// `do_step`.
    pub fn defer_outputs(&mut self) {
        self.outputs_deferred = true;
    }
    /// In [`Model::do_step`]: true when no value has been set since the
    /// model last computed its outputs (in `initialize`, `update_outputs`
    /// or the previous `do_step`), so whatever it derived from the inputs
    /// and parameters then still holds. A model whose outputs feed through
    /// from its inputs can then reuse that work in the step instead of
    /// repeating it. False everywhere else.
    pub fn outputs_current(&self) -> bool {
        self.outputs_current
    }
    /// Path of a file in the resources folder, or an error naming it.
    pub fn resource(&self, name: &str) -> Result<PathBuf, String> {
        match self.resources {
            Some(dir) => Ok(dir.join(name)),
            None => Err(format!(
                "resource `{name}` needed but the master gave no fmuResourceLocation"
            )),
        }
    }
}

/// One FMI 2.0 Co-Simulation model.
///
/// The layer owns the variable values ([`Values`]); the model owns its
/// internal state (everything it integrates) and must be `Clone` and serde
/// serialisable so that `fmi2GetFMUstate` and `fmi2SerializeFMUstate` work
/// for free.
pub trait Model: Clone + Serialize + DeserializeOwned + Send + 'static {
    /// Static description of the model.
    fn info() -> ModelInfo;

    /// Declare every variable and keep their handles. Called at
    /// `fmi2Instantiate`, `fmi2Reset` and by the packaging tool; must be
    /// cheap and must not read files.
    fn new(vars: &mut Declarations) -> Self;

    /// Compute the initial state and every output from the parameters and
    /// inputs. Called when the master reads a value in initialization mode and
    /// at `fmi2ExitInitializationMode` (each time only if something was set
    /// since), so it must depend only on the values in `ctx`. An `Err` is
    /// `fmi2Error` with that message.
    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String>;

    /// Recompute the outputs that depend directly on inputs (those declared
    /// with `depends_on`), called before a `fmi2Get*` that follows a
    /// `fmi2Set*` of an input at the same communication point, and after a
    /// step that called [`Context::defer_outputs`] (then every output).
    fn update_outputs(&mut self, _ctx: &mut Context) -> Result<(), String> {
        Ok(())
    }

    /// Advance from `t` (= `ctx.time`) to `t + h` with the inputs held, and
    /// write the outputs at `t + h` (or call [`Context::defer_outputs`] to
    /// have them written by `update_outputs` when they are read).
    fn do_step(&mut self, ctx: &mut Context, t: f64, h: f64) -> Result<(), StepFailure>;

    /// Check the invariants of a model decoded from a serialized FMU state
    /// (lengths, finiteness) before it is used: its bytes may have been
    /// changed and re-checksummed. The layer has already checked the
    /// storage shape and the parameter and input values. An `Err` rejects
    /// the state.
    fn check_state(&self) -> Result<(), String> {
        Ok(())
    }
}

/// The GUID of a model: a hash of its interface, so that it changes whenever
/// a variable is added, removed, renamed or changes type, causality,
/// variability, unit, start value or value reference.
pub fn guid<M: Model>() -> String {
    let mut d = Declarations::new();
    let _ = M::new(&mut d);
    xml::guid(&M::info(), &d)
}

/// The `modelDescription.xml` of a model.
pub fn model_description<M: Model>() -> String {
    let mut d = Declarations::new();
    let _ = M::new(&mut d);
    xml::model_description(&M::info(), &d)
}

/// The `documentation/index.html` of a model.
pub fn documentation<M: Model>() -> String {
    let mut d = Declarations::new();
    let _ = M::new(&mut d);
    doc::index_html(&M::info(), &d)
}

/// Test helper for model crates: the committed
/// `modelDescription/<modelIdentifier>.xml` must equal the generated one.
pub fn check_committed_model_description<M: Model>(workspace_root: &Path) -> Result<(), String> {
    let info = M::info();
    let path = workspace_root
        .join("modelDescription")
        .join(format!("{}.xml", info.model_identifier));
    let committed = std::fs::read_to_string(&path)
        .map_err(|e| format!("{}: {e} (run `cargo xtask md`)", path.display()))?;
    if committed != model_description::<M>() {
        return Err(format!(
            "{} differs from the variables declared in Rust: run `cargo xtask md` and commit",
            path.display()
        ));
    }
    Ok(())
}

/// Emit the 34 FMI 2.0 Co-Simulation entry points for one model type.
/// Use once, in the FMU crate's `lib.rs`.
///
/// The functions always exist as Rust functions in `__fmi2_exports` (tests
/// and in-process masters call them through the real C ABI signatures), but
/// get their unmangled C names only when the FMU crate is compiled with
/// `--cfg fmi_export`. `cargo xtask fmu` builds each FMU as a cdylib with
/// that flag (on the FMU crate alone); everywhere else several FMU crates
/// can be linked into one binary without duplicate `fmi2*` symbols. The cfg
/// is checked in the crate that expands the macro, so every FMU crate
/// declares it in its Cargo.toml:
///
/// ```toml
/// [lints.rust]
/// unexpected_cfgs = { level = "warn", check-cfg = ["cfg(fmi_export)"] }
/// ```
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        #[doc(hidden)]
        pub mod __fmi2_exports {
            use super::*;
            use ::std::os::raw::{c_char, c_int, c_uint, c_void};
            use $crate::api as a;
            type M = $model;

            /// Not an FMI function: the package (modelDescription,
            /// documentation, resources) for `cargo xtask fmu`; see
            /// `fmi_export::package`.
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi_export_package_info(
                buf: *mut c_char,
                size: usize,
            ) -> usize {
                $crate::package::write_package_info::<M>(buf, size)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                a::types_platform()
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                a::version()
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: *mut c_void,
                on: c_int,
                n: usize,
                cats: *const *const c_char,
            ) -> c_int {
                a::set_debug_logging::<M>(c, on, n, cats)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: *const c_char,
                kind: c_int,
                guid: *const c_char,
                res: *const c_char,
                cb: *const a::CallbackFunctions,
                visible: c_int,
                logging_on: c_int,
            ) -> *mut c_void {
                a::instantiate::<M>(name, kind, guid, res, cb, visible, logging_on)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
                a::free_instance::<M>(c)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: *mut c_void,
                tol_defined: c_int,
                tol: f64,
                start: f64,
                stop_defined: c_int,
                stop: f64,
            ) -> c_int {
                a::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> c_int {
                a::enter_initialization_mode::<M>(c)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> c_int {
                a::exit_initialization_mode::<M>(c)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: *mut c_void) -> c_int {
                a::terminate::<M>(c)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: *mut c_void) -> c_int {
                a::reset::<M>(c)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: *mut c_void,
                vr: *const c_uint,
                n: usize,
                v: *mut f64,
            ) -> c_int {
                a::get_real::<M>(c, vr, n, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: *mut c_void,
                vr: *const c_uint,
                n: usize,
                v: *mut c_int,
            ) -> c_int {
                a::get_integer::<M>(c, vr, n, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: *mut c_void,
                vr: *const c_uint,
                n: usize,
                v: *mut c_int,
            ) -> c_int {
                a::get_boolean::<M>(c, vr, n, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: *mut c_void,
                vr: *const c_uint,
                n: usize,
                v: *mut *const c_char,
            ) -> c_int {
                a::get_string::<M>(c, vr, n, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: *mut c_void,
                vr: *const c_uint,
                n: usize,
                v: *const f64,
            ) -> c_int {
                a::set_real::<M>(c, vr, n, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: *mut c_void,
                vr: *const c_uint,
                n: usize,
                v: *const c_int,
            ) -> c_int {
                a::set_integer::<M>(c, vr, n, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: *mut c_void,
                vr: *const c_uint,
                n: usize,
                v: *const c_int,
            ) -> c_int {
                a::set_boolean::<M>(c, vr, n, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: *mut c_void,
                vr: *const c_uint,
                n: usize,
                v: *const *const c_char,
            ) -> c_int {
                a::set_string::<M>(c, vr, n, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: *mut c_void, s: *mut *mut c_void) -> c_int {
                a::get_fmu_state::<M>(c, s)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: *mut c_void, s: *mut c_void) -> c_int {
                a::set_fmu_state::<M>(c, s)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: *mut c_void,
                s: *mut *mut c_void,
            ) -> c_int {
                a::free_fmu_state::<M>(c, s)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: *mut c_void,
                s: *mut c_void,
                size: *mut usize,
            ) -> c_int {
                a::serialized_fmu_state_size::<M>(c, s, size)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: *mut c_void,
                s: *mut c_void,
                buf: *mut c_char,
                size: usize,
            ) -> c_int {
                a::serialize_fmu_state::<M>(c, s, buf, size)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: *mut c_void,
                buf: *const c_char,
                size: usize,
                s: *mut *mut c_void,
            ) -> c_int {
                a::deserialize_fmu_state::<M>(c, buf, size, s)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: *mut c_void,
                _u: *const c_uint,
                _nu: usize,
                _z: *const c_uint,
                _nz: usize,
                _dv: *const f64,
                _dz: *mut f64,
            ) -> c_int {
                a::unsupported::<M>(
                    c,
                    "fmi2GetDirectionalDerivative",
                    "providesDirectionalDerivative is false",
                )
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: *mut c_void,
                _vr: *const c_uint,
                _n: usize,
                _order: *const c_int,
                _v: *const f64,
            ) -> c_int {
                a::unsupported::<M>(
                    c,
                    "fmi2SetRealInputDerivatives",
                    "canInterpolateInputs is false",
                )
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: *mut c_void,
                _vr: *const c_uint,
                _n: usize,
                _order: *const c_int,
                _v: *mut f64,
            ) -> c_int {
                a::unsupported::<M>(
                    c,
                    "fmi2GetRealOutputDerivatives",
                    "maxOutputDerivativeOrder is 0",
                )
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: *mut c_void,
                t: f64,
                h: f64,
                no_prior: c_int,
            ) -> c_int {
                a::do_step::<M>(c, t, h, no_prior)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: *mut c_void) -> c_int {
                a::unsupported::<M>(
                    c,
                    "fmi2CancelStep",
                    "canRunAsynchronuously is false: no step is ever pending",
                )
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: *mut c_void,
                kind: c_int,
                v: *mut c_int,
            ) -> c_int {
                a::get_status::<M>(c, kind, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: *mut c_void,
                kind: c_int,
                v: *mut f64,
            ) -> c_int {
                a::get_real_status::<M>(c, kind, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: *mut c_void,
                kind: c_int,
                v: *mut c_int,
            ) -> c_int {
                a::get_integer_status::<M>(c, kind, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: *mut c_void,
                kind: c_int,
                v: *mut c_int,
            ) -> c_int {
                a::get_boolean_status::<M>(c, kind, v)
            }
            #[cfg_attr(fmi_export, no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: *mut c_void,
                kind: c_int,
                v: *mut *const c_char,
            ) -> c_int {
                a::get_string_status::<M>(c, kind, v)
            }

            // The signatures of fmi2FunctionTypes.h, which masters load
            // these symbols as: checked when the FMU crate compiles.
            const _: () = {
                use $crate::fmi2::functions as f;
                let _: $crate::package::PackageInfoFn = fmi_export_package_info;
                let _: f::GetTypesPlatformFn = fmi2GetTypesPlatform;
                let _: f::GetVersionFn = fmi2GetVersion;
                let _: f::SetDebugLoggingFn = fmi2SetDebugLogging;
                let _: f::InstantiateFn = fmi2Instantiate;
                let _: f::FreeInstanceFn = fmi2FreeInstance;
                let _: f::SetupExperimentFn = fmi2SetupExperiment;
                let _: f::EnterInitializationModeFn = fmi2EnterInitializationMode;
                let _: f::ExitInitializationModeFn = fmi2ExitInitializationMode;
                let _: f::TerminateFn = fmi2Terminate;
                let _: f::ResetFn = fmi2Reset;
                let _: f::GetRealFn = fmi2GetReal;
                let _: f::GetIntegerFn = fmi2GetInteger;
                let _: f::GetBooleanFn = fmi2GetBoolean;
                let _: f::GetStringFn = fmi2GetString;
                let _: f::SetRealFn = fmi2SetReal;
                let _: f::SetIntegerFn = fmi2SetInteger;
                let _: f::SetBooleanFn = fmi2SetBoolean;
                let _: f::SetStringFn = fmi2SetString;
                let _: f::GetFmuStateFn = fmi2GetFMUstate;
                let _: f::SetFmuStateFn = fmi2SetFMUstate;
                let _: f::FreeFmuStateFn = fmi2FreeFMUstate;
                let _: f::SerializedFmuStateSizeFn = fmi2SerializedFMUstateSize;
                let _: f::SerializeFmuStateFn = fmi2SerializeFMUstate;
                let _: f::DeSerializeFmuStateFn = fmi2DeSerializeFMUstate;
                let _: f::GetDirectionalDerivativeFn = fmi2GetDirectionalDerivative;
                let _: f::SetRealInputDerivativesFn = fmi2SetRealInputDerivatives;
                let _: f::GetRealOutputDerivativesFn = fmi2GetRealOutputDerivatives;
                let _: f::DoStepFn = fmi2DoStep;
                let _: f::CancelStepFn = fmi2CancelStep;
                let _: f::GetStatusFn = fmi2GetStatus;
                let _: f::GetRealStatusFn = fmi2GetRealStatus;
                let _: f::GetIntegerStatusFn = fmi2GetIntegerStatus;
                let _: f::GetBooleanStatusFn = fmi2GetBooleanStatus;
                let _: f::GetStringStatusFn = fmi2GetStringStatus;
            };
        }
    };
}
