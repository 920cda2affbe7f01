//! One FMU instance: the model, the variable values and the FMI 2.0
//! Co-Simulation state machine (FMI 2.0.4, section 4.2.4).

use crate::logging::{Category, Logger};
use crate::vars::{Causality, Declarations, Kind, Values};
use crate::{Context, Model};
use serde::{Deserialize, Serialize};
use std::ffi::CString;
use std::path::PathBuf;
use std::sync::Arc;

/// The states of FMI 2.0.4 figure 4.2.4 (`stepInProgress` and
/// `stepCanceled` cannot occur: steps are synchronous).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl Phase {
    #[inline]
    fn bit(self) -> u16 {
        1 << (self as u16)
    }
    pub fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "instantiated",
            Phase::InitializationMode => "initializationMode",
            Phase::StepComplete => "stepComplete",
            Phase::StepFailed => "stepFailed",
            Phase::Terminated => "terminated",
            Phase::Error => "error",
            Phase::Fatal => "fatal",
        }
    }
}

/// A set of phases in which a call is allowed.
#[derive(Clone, Copy)]
pub struct Allowed(u16);

impl Allowed {
    pub const fn of(phases: &[Phase]) -> Self {
        let mut bits = 0;
        let mut i = 0;
        while i < phases.len() {
            bits |= 1 << (phases[i] as u16);
            i += 1;
        }
        Allowed(bits)
    }
    #[inline]
    pub fn contains(self, p: Phase) -> bool {
        self.0 & p.bit() != 0
    }
}

use Phase::*;
/// Rows of the FMI 2.0.4 Co-Simulation state table.
pub mod allowed {
    use super::*;
    pub const SET_DEBUG_LOGGING: Allowed = Allowed::of(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const SETUP_EXPERIMENT: Allowed = Allowed::of(&[Instantiated]);
    pub const ENTER_INIT: Allowed = Allowed::of(&[Instantiated]);
    pub const EXIT_INIT: Allowed = Allowed::of(&[InitializationMode]);
    pub const TERMINATE: Allowed = Allowed::of(&[StepComplete, StepFailed]);
    pub const RESET: Allowed = Allowed::of(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const GET: Allowed = Allowed::of(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const SET: Allowed = Allowed::of(&[Instantiated, InitializationMode, StepComplete]);
    /// In `error` too (footnote 7 of the table: for diagnosis), as in the
    /// Modelica Reference-FMUs.
    pub const GET_FMU_STATE: Allowed = Allowed::of(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    /// Restoring a state is the standard's way out of `error` (2.1.8).
    pub const SET_FMU_STATE: Allowed = Allowed::of(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const FMU_STATE_HANDLING: Allowed = Allowed::of(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const DO_STEP: Allowed = Allowed::of(&[StepComplete]);
    pub const STATUS: Allowed = Allowed::of(&[StepComplete, StepFailed, Terminated]);
    pub const UNSUPPORTED: Allowed = Allowed::of(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    // The rows of the functions this layer does not support: in these
    // states they fail with "not supported", elsewhere with the state.
    pub const GET_DIRECTIONAL_DERIVATIVE: Allowed = Allowed::of(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const SET_REAL_INPUT_DERIVATIVES: Allowed =
        Allowed::of(&[Instantiated, InitializationMode, StepComplete]);
    pub const GET_REAL_OUTPUT_DERIVATIVES: Allowed =
        Allowed::of(&[StepComplete, StepFailed, Terminated, Error]);
    /// Only in `stepInProgress`, which never occurs (steps are synchronous).
    pub const CANCEL_STEP: Allowed = Allowed::of(&[]);
}

/// Everything one instance owns.
pub(crate) struct Instance<M: Model> {
    pub(crate) decl: Arc<Declarations>,
    pub(crate) guid: String,
    pub(crate) logger: Logger,
    pub(crate) resources: Option<PathBuf>,
    pub(crate) sim: Sim<M>,
    /// Keeps the strings returned by `fmi2GetString` alive until the next call.
    pub(crate) string_out: Vec<CString>,
    pub(crate) status_out: CString,
}

/// The part of an instance that an FMU state captures.
#[derive(Clone, Serialize, Deserialize)]
pub(crate) struct Sim<M> {
    pub(crate) phase: Phase,
    pub(crate) time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) values: Values,
    pub(crate) model: M,
    /// Parameters or inputs changed since the last `initialize`.
    pub(crate) init_dirty: bool,
    /// Inputs changed since the outputs were last computed.
    pub(crate) inputs_dirty: bool,
    /// The model asked to stop (after `fmi2Discard`).
    pub(crate) terminated: bool,
    pub(crate) last_step_status: i32,
}

impl<M: Model> Sim<M> {
    pub(crate) fn fresh(decl: &mut Declarations) -> Self {
        let model = M::new(decl);
        Sim {
            phase: Instantiated,
            time: 0.0,
            stop_time: None,
            values: decl.start_values(),
            model,
            init_dirty: true,
            inputs_dirty: false,
            terminated: false,
            last_step_status: 0,
        }
    }
}

impl<M: Model> Instance<M> {
    pub(crate) fn new(logger: Logger, resources: Option<PathBuf>) -> Self {
        let mut decl = Declarations::new();
        let sim = Sim::fresh(&mut decl);
        let guid = crate::xml::guid(&M::info(), &decl);
        Instance {
            decl: Arc::new(decl),
            guid,
            logger,
            resources,
            sim,
            string_out: Vec::new(),
            status_out: CString::default(),
        }
    }

    pub(crate) fn log(&self, cat: Category, msg: &str) {
        self.logger.log(cat, msg);
    }

    /// Run `f` with a model context. The borrow of the model is split from
    /// the values so the model can read and write both.
    pub(crate) fn with_model<R>(&mut self, f: impl FnOnce(&mut M, &mut Context) -> R) -> R {
        self.with_model_deferring(false, f).0
    }

    /// [`Self::with_model`] for a step: tells the model whether its last
    /// outputs are current ([`Context::outputs_current`]) and returns
    /// whether it called [`Context::defer_outputs`].
    pub(crate) fn with_model_deferring<R>(
        &mut self,
        outputs_current: bool,
        f: impl FnOnce(&mut M, &mut Context) -> R,
    ) -> (R, bool) {
        let Sim {
            values,
            model,
            time,
            stop_time,
            ..
        } = &mut self.sim;
        let mut ctx = Context {
            v: values,
            time: *time,
            stop_time: *stop_time,
            logger: &self.logger,
            resources: self.resources.as_deref(),
            outputs_deferred: false,
            outputs_current,
        };
        let r = f(model, &mut ctx);
        (r, ctx.outputs_deferred)
    }

    /// Bring derived values up to date before the master reads them.
    pub(crate) fn refresh(&mut self) -> Result<(), String> {
        match self.sim.phase {
            InitializationMode if self.sim.init_dirty => {
                self.with_model(|m, ctx| m.initialize(ctx))?;
                self.check_outputs()?;
                self.sim.init_dirty = false;
            }
            // Terminated too: after a step whose outputs were deferred, or
            // inputs set before fmi2Terminate, the values read must be current.
            StepComplete | Terminated if self.sim.inputs_dirty => {
                self.with_model(|m, ctx| m.update_outputs(ctx))?;
                self.check_outputs()?;
                self.sim.inputs_dirty = false;
            }
            _ => {}
        }
        Ok(())
    }

    /// A Real output the model left NaN or infinite is a model error,
    /// reported instead of being handed to the master.
    pub(crate) fn check_outputs(&self) -> Result<(), String> {
        let values = &self.sim.values;
        let slots = self.decl.real_output_slots();
        let Some(&bad) = slots.iter().find(|&&s| !values.real_slot(s).is_finite()) else {
            return Ok(());
        };
        let v = self
            .decl
            .variables()
            .iter()
            .find(|v| v.kind == Kind::Real && v.causality == Causality::Output && v.slot == bad)
            .expect("every Real output slot belongs to a Real output");
        Err(format!(
            "the model computed `{}` = {}",
            v.name,
            values.real_slot(bad)
        ))
    }
}
