//! # KiteController: flight and spooling control of the ocean kite
//!
//! The controller of the paper's section 4 as an FMI 2.0 Co-Simulation FMU
//! (modelIdentifier `KiteController`). Its inputs are plant outputs of the
//! same names (INTERFACE.md); its outputs are `ctrl.aileron`,
//! `ctrl.elevator`, `ctrl.rudder` (rad) and `ctrl.winch_speed` (m/s,
//! + = out), plus diagnostics.
//!
//! Four levels of flight control, one module each, and the spooling
//! controller:
//! 1. [`path`]: s* (eq. 16), p_perp (eq. 14), p_par (eq. 15), v_des
//!    (eq. 17), gamma (eq. 18);
//! 2. [`roll`]: tangent roll xi (eq. 19) and xi_des (eq. 20);
//! 3. [`moment`]: desired roll and yaw moments ([`pid`]);
//! 4. [`allocation`]: deflections from the linearised surface moments
//!    (eq. 21) of the shared [`kite_vehicle`] model;
//!
//! and [`spool`] (eq. 22-31) with [`lap`] detection. [`controller`] runs
//! one sample of all of them.
//!
//! ## Sampling
//! The commands at a communication point are a function of the inputs at
//! that point and of the memory of the previous samples, so the command
//! outputs declare a direct dependency on the inputs: a master that sets
//! the inputs at `t_k` and reads the outputs gets the commands for `t_k`
//! with no delay (`update_outputs`), however often it reads. The sample is
//! computed once per communication point and inputs: `fmi2DoStep` commits
//! it (integrators, filters, lap statistics, the last `s*`) if the inputs
//! and parameters are still those it was computed from, and computes it
//! otherwise; the outputs after the step (the commands for the held inputs
//! at `t_k + h`) are computed when the master reads them.
//!
//! ## Defaults, gains and communication step
//! Defaults are the reference code's (docs/REFERENCE_KITE.md) except the yaw
//! stiffness (`moment.yaw.kp` = 2e5 N m/rad, why in `src/vars.rs`); the default
//! communication step is 10 ms. The study behind both (steps from 1 ms to
//! 100 ms, gain variations) is in the FMU's documentation (`src/doc.rs`) and is
//! reproduced with `cargo run --release -p kite-system --example fly`.
//! The closed-loop tests (`kite-system/tests/closed_loop.rs`) fly the three
//! FMUs.

// `!(x > 0.0)` is deliberate throughout: it rejects NaN as well.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod allocation;
pub mod controller;
pub mod geometry;
pub mod lap;
pub mod moment;
pub mod path;
pub mod pid;
pub mod roll;
pub mod spool;

mod doc;
mod vars;

pub use vars::{InputVars, OutputVars};

use allocation::SurfaceModel;
use controller::{Core, Output};
use fmi_export::{Context, Declarations, DefaultExperiment, Model, ModelInfo, StepFailure};
use serde::{Deserialize, Serialize};
use vars::Vars;

/// Default communication step, s (see the step study in the documentation).
pub const DEFAULT_STEP: f64 = 0.01;

/// The KiteController FMU.
#[derive(Clone, Serialize, Deserialize)]
pub struct KiteController {
    #[serde(skip, default = "Vars::rebuild")]
    vars: Vars,
    /// The allocation's surface model (`None` before initialisation).
    surfaces: Option<SurfaceModel>,
    core: Core,
    /// Time from the last committed sample to the next one (`None` before
    /// the first: a sample with degenerate input is not committed).
    h_prev: Option<f64>,
    /// The input whose safe mode was announced in the log (once per entry).
    safe_logged: Option<String>,
    /// The sample at the current communication point (memory after it, and
    /// its outputs), not yet committed: computed once for the feed-through
    /// outputs, however often the master reads them, and committed by
    /// `fmi2DoStep` when no value has been set since
    /// ([`Context::outputs_current`]; a master may set inputs or tunable
    /// parameters after reading). Committing or resetting the memory drops
    /// it. Not part of the FMU state: recomputed on demand.
    #[serde(skip)]
    pending: Option<(Core, Output)>,
}

impl KiteController {
    /// The outputs of the sample at the current inputs and parameters,
    /// `h_prev` after the last committed one, on a copy of the memory, kept
    /// as pending.
    fn sample(&mut self, ctx: &Context) -> Result<Output, String> {
        let p = self.vars.params(ctx)?;
        let inputs = self.vars.inputs(ctx)?;
        let surfaces = self
            .surfaces
            .as_ref()
            .ok_or_else(|| "surface table not loaded (instance not initialised)".to_string())?;
        let mut core = self.core.clone();
        let out = core.sample(&p, surfaces, &inputs, self.h_prev)?;
        self.pending = Some((core, out));
        Ok(out)
    }

    /// Write the outputs of the sample at the current inputs.
    fn publish_sample(&mut self, ctx: &mut Context) -> Result<(), String> {
        let out = self.sample(ctx)?;
        self.publish(ctx, &out);
        Ok(())
    }

    fn publish(&mut self, ctx: &mut Context, out: &Output) {
        self.log_safe_mode(ctx, out);
        self.vars.write_outputs(ctx, out);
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

impl Model for KiteController {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "KiteController",
            model_identifier: "KiteController",
            description: "Hierarchical flight controller (path following, tangent roll, desired moments, \
                          control allocation) and intra-cycle spooling controller of the ocean kite \
                          (Reed et al., section 4, eq. 14-31)",
            author: "ocean-kite FMU developers",
            version: env!("CARGO_PKG_VERSION"),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 600.0,
                tolerance: 1e-6,
                step_size: DEFAULT_STEP,
            },
            documentation: doc::HTML,
            // data/README.md travels along as resources/README.md: the provenance.
            resources: &["data/kite/surfaces_avl.csv", "data/README.md"],
        }
    }

    fn new(d: &mut Declarations) -> Self {
        KiteController {
            vars: Vars::declare(d),
            surfaces: None,
            core: Core::default(),
            h_prev: None,
            safe_logged: None,
            pending: None,
        }
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        let (vehicle, table) = self.vars.vehicle(ctx)?;
        self.surfaces = Some(SurfaceModel::new(vehicle, table));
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
        self.surfaces.as_ref().map_or(Ok(()), SurfaceModel::check)
    }

    fn do_step(&mut self, ctx: &mut Context, _t: f64, h: f64) -> Result<(), StepFailure> {
        let run = |m: &mut Self, ctx: &mut Context| -> Result<(), String> {
            // The pending sample is this point's if nothing was set since
            // the outputs were computed from it.
            let now = match &m.pending {
                Some((_, out)) if ctx.outputs_current() => *out,
                _ => m.sample(ctx)?,
            };
            m.log_safe_mode(ctx, &now);
            // Commit: the memory after the sample (after an ignored sample
            // the memory as it was) ...
            if let Some((core, _)) = m.pending.take() {
                m.core = core;
            }
            // ... and the next sample is `h` after this one, or after an
            // ignored one `h` further from the last committed sample.
            m.h_prev = match now.safe {
                Some(why) if why.ignored() => m.h_prev.map(|h_prev| h_prev + h),
                _ => Some(h),
            };
            // The outputs at t + h are those of the inputs held now until
            // the master sets new ones: computed when read (once, however
            // often; a master that sets the inputs first gets those).
            ctx.defer_outputs();
            Ok(())
        };
        run(self, ctx).map_err(StepFailure::Error)
    }
}

fmi_export::export_fmu!(KiteController);
