//! # CourseController: course-angle tracking flight control of the ocean kite
//!
//! A second controller design for the same plant (modelIdentifier
//! `CourseController`), in the style of the airborne-wind-energy
//! controllers: the path gives a course, a turn law asks for the path
//! curvature that flies it, and the roll and yaw loops that realise the
//! turn have their gains scheduled on the dynamic pressure at the kite.
//! The design, its reasons, equations and references are in the crate's
//! README.md.
//!
//! 1. [`guidance`]: closest path point (the stock search), the path's
//!    course, signed cross-track distance and geodesic curvature, and the
//!    line-of-sight course reference;
//! 2. [`turn`]: curvature demand -> lateral acceleration -> tangent roll,
//!    by inverting the lift;
//! 3. [`attitude`]: roll and yaw moments, [`schedule`]d on `q`;
//! 4. the stock controller's allocation (paper eq. 21) and intra-cycle
//!    spooling (paper eq. 22-31), unchanged: the comparison with the stock
//!    controller measures the flight control alone.
//!
//! [`controller`] runs one sample of all of them. Sampling is the stock
//! controller's: the commands are a function of the inputs at the same
//! communication point (direct feedthrough, no delay), the memory is
//! committed by `fmi2DoStep`.

// `!(x > 0.0)` is deliberate throughout: it rejects NaN as well.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod attitude;
pub mod controller;
pub mod guidance;
pub mod schedule;
pub mod turn;

mod doc;
mod vars;

pub use vars::{InputVars, OutputVars};

use controller::{Core, KiteModel, Output};
use fmi_export::{Context, Declarations, DefaultExperiment, Model, ModelInfo, StepFailure};
use serde::{Deserialize, Serialize};
use vars::Vars;

/// Default communication step, s: the system's (the stock controller's
/// step study).
pub const DEFAULT_STEP: f64 = 0.01;

/// The CourseController FMU.
#[derive(Clone, Serialize, Deserialize)]
pub struct CourseController {
    #[serde(skip, default = "Vars::rebuild")]
    vars: Vars,
    /// The kite model (`None` before initialisation).
    kite: Option<KiteModel>,
    core: Core,
    /// Time from the last committed sample to the next one.
    h_prev: Option<f64>,
    /// The input whose safe mode was announced in the log.
    safe_logged: Option<String>,
    /// The sample at the current communication point, not yet committed
    /// (computed once however often the master reads; committed by
    /// `fmi2DoStep` if nothing was set since). Not part of the FMU state.
    #[serde(skip)]
    pending: Option<(Core, Output)>,
}

impl CourseController {
    fn sample(&mut self, ctx: &Context) -> Result<Output, String> {
        let p = self.vars.params(ctx)?;
        let inputs = self.vars.inputs(ctx)?;
        let kite = self
            .kite
            .as_ref()
            .ok_or_else(|| "surface table not loaded (instance not initialised)".to_string())?;
        let mut core = self.core.clone();
        let out = core.sample(&p, kite, &inputs, self.h_prev)?;
        self.pending = Some((core, out));
        Ok(out)
    }

    fn publish_sample(&mut self, ctx: &mut Context) -> Result<(), String> {
        let out = self.sample(ctx)?;
        self.log_safe_mode(ctx, &out);
        self.vars.write_outputs(ctx, &out);
        Ok(())
    }

    /// Announce the safe command, once per entry into it.
    fn log_safe_mode(&mut self, ctx: &Context, out: &Output) {
        let input = out.safe.map(|w| w.input().to_string());
        if let Some(why) = out.safe.filter(|_| input != self.safe_logged) {
            ctx.warn(&format!("t = {} s: {}", ctx.time, why.message()));
        }
        self.safe_logged = input;
    }
}

impl Model for CourseController {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "CourseController",
            model_identifier: "CourseController",
            description:
                "Course-angle tracking flight controller of the ocean kite (line-of-sight \
                          guidance, curvature-demand turn law, roll and yaw loops scheduled on \
                          dynamic pressure, linearised allocation) with the paper's intra-cycle \
                          spooling",
            author: "ocean-kite FMU developers",
            version: env!("CARGO_PKG_VERSION"),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 600.0,
                tolerance: 1e-6,
                step_size: DEFAULT_STEP,
            },
            documentation: doc::HTML,
            resources: &["data/kite/surfaces_avl.csv", "data/README.md"],
        }
    }

    fn new(d: &mut Declarations) -> Self {
        CourseController {
            vars: Vars::declare(d),
            kite: None,
            core: Core::default(),
            h_prev: None,
            safe_logged: None,
            pending: None,
        }
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.kite = Some(self.vars.kite(ctx)?);
        self.core = Core::default();
        self.h_prev = None;
        self.safe_logged = None;
        self.pending = None;
        self.publish_sample(ctx)
    }

    fn update_outputs(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.publish_sample(ctx)
    }

    fn check_state(&self) -> Result<(), String> {
        self.kite.as_ref().map_or(Ok(()), |k| k.surfaces.check())
    }

    fn do_step(&mut self, ctx: &mut Context, _t: f64, h: f64) -> Result<(), StepFailure> {
        let run = |m: &mut Self, ctx: &mut Context| -> Result<(), String> {
            let now = match &m.pending {
                Some((_, out)) if ctx.outputs_current() => *out,
                _ => m.sample(ctx)?,
            };
            m.log_safe_mode(ctx, &now);
            if let Some((core, _)) = m.pending.take() {
                m.core = core;
            }
            m.h_prev = match now.safe {
                Some(why) if why.ignored() => m.h_prev.map(|h_prev| h_prev + h),
                _ => Some(h),
            };
            ctx.defer_outputs();
            Ok(())
        };
        run(self, ctx).map_err(StepFailure::Error)
    }
}

fmi_export::export_fmu!(CourseController);
