//! # CourseController: course-angle tracking flight control of the ocean kite
//!
//! A second controller design for the same plant (modelIdentifier
//! `CourseController`), made from the controller template (`cargo xtask
//! new-controller`), in the style of the airborne-wind-energy controllers:
//! the path gives a course, a turn law asks for the path curvature that
//! flies it, and the roll and yaw loops that realise the turn have their
//! gains scheduled on the dynamic pressure at the kite. The design, its
//! reasons, equations, references and its comparison with the stock
//! controller are in the crate's README.md.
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
//! [`law`] runs one sample of all of them.
//!
//! ## Timing
//! The commands are a function of the inputs at the same communication
//! point (they declare a dependency on every input): a master that sets
//! the inputs at `t_k` and then reads gets the commands for `t_k`. The
//! sample is computed when the outputs are read (`update_outputs`) on a
//! copy of the memory, and `fmi2DoStep` keeps that copy.

// `!(x > 0.0)` is deliberate throughout: it rejects NaN as well.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod attitude;
pub mod guidance;
pub mod law;
pub mod schedule;
pub mod turn;

mod doc;

use fmi_export::{Block, Context, Declarations, DefaultExperiment, Model, ModelInfo, StepFailure};
use kite_interface::controller::{Commands, ContractParams};
use law::{Diagnostics, KiteModel, Law, LawInputs, ModelVehicle, Output, Params, Tuning};
use serde::{Deserialize, Serialize};

/// Default communication step, s (the system's).
pub const DEFAULT_STEP: f64 = 0.01;

/// Where the variables sit (the same for every instance).
#[derive(Clone)]
struct Vars {
    contract: Block<ContractParams>,
    tuning: Block<Tuning>,
    vehicle: Block<ModelVehicle>,
    inputs: Block<LawInputs>,
    commands: Block<Commands>,
    diagnostics: Block<Diagnostics>,
}

impl Vars {
    fn declare(d: &mut Declarations) -> Vars {
        let contract = Block::declare(d);
        let tuning = Block::declare(d);
        let vehicle = Block::declare_under(d, "vehicle");
        let inputs = Block::inputs(d);
        // Every output is a function of the inputs at the same instant.
        let deps: Vec<u32> = inputs.vrs().collect();
        Vars {
            contract,
            tuning,
            vehicle,
            inputs,
            commands: Block::outputs(d, &deps),
            diagnostics: Block::outputs(d, &deps),
        }
    }

    fn rebuild() -> Vars {
        Vars::declare(&mut Declarations::new())
    }
}

/// The CourseController FMU.
#[derive(Clone, Serialize, Deserialize)]
pub struct CourseController {
    #[serde(skip, default = "Vars::rebuild")]
    vars: Vars,
    /// The kite model (`None` before initialisation).
    kite: Option<KiteModel>,
    /// The memory after the last step.
    law: Law,
    /// Time from the last kept sample to the next one.
    h_prev: Option<f64>,
    /// The input whose safe mode was announced in the log.
    safe_logged: Option<String>,
    /// The memory and outputs of the sample at the current inputs, not yet
    /// kept.
    #[serde(skip)]
    pending: Option<(Law, Output)>,
}

impl CourseController {
    /// Compute the sample of the current inputs on a copy of the memory.
    fn sample(&mut self, ctx: &Context) -> Result<Output, String> {
        let contract = self.vars.contract.read(ctx.v)?;
        let tuning = self.vars.tuning.read(ctx.v)?;
        let inputs = self.vars.inputs.read(ctx.v)?.inputs();
        let kite = self
            .kite
            .as_ref()
            .ok_or_else(|| "surface table not loaded (instance not initialised)".to_string())?;
        let mut next = self.law.clone();
        let out = next.sample(&Params::new(&contract, &tuning), kite, &inputs, self.h_prev)?;
        self.pending = Some((next, out));
        Ok(out)
    }

    /// Compute and write the outputs for the current inputs.
    fn publish(&mut self, ctx: &mut Context) -> Result<(), String> {
        let out = self.sample(ctx)?;
        self.log_safe_mode(ctx, &out);
        self.vars.commands.write(ctx.v, &out.commands());
        self.vars.diagnostics.write(ctx.v, &Diagnostics::of(&out));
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
            // data/README.md travels along as resources/README.md: the provenance.
            resources: &["data/kite/surfaces_avl.csv", "data/README.md"],
        }
    }

    fn new(d: &mut Declarations) -> Self {
        CourseController {
            vars: Vars::declare(d),
            kite: None,
            law: Law::default(),
            h_prev: None,
            safe_logged: None,
            pending: None,
        }
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        let p = self.vars.vehicle.read(ctx.v)?;
        let table = kite_interface::load_surface_table(ctx, &p.surface_file)?;
        self.kite = Some(KiteModel::new(p.vehicle()?, table));
        self.law = Law::default();
        self.h_prev = None;
        self.safe_logged = None;
        self.pending = None;
        self.publish(ctx)
    }

    fn update_outputs(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.publish(ctx)
    }

    fn check_state(&self) -> Result<(), String> {
        self.kite.as_ref().map_or(Ok(()), |k| k.surfaces.check())
    }

    fn do_step(&mut self, ctx: &mut Context, _t: f64, h: f64) -> Result<(), StepFailure> {
        let run = |m: &mut Self, ctx: &mut Context| -> Result<(), String> {
            // The sample of these inputs, unless something was set since it
            // was computed.
            let now = match &m.pending {
                Some((_, out)) if ctx.outputs_current() => *out,
                _ => m.sample(ctx)?,
            };
            m.log_safe_mode(ctx, &now);
            if let Some((next, _)) = m.pending.take() {
                m.law = next;
            }
            // The next sample is `h` after this one, or after an ignored
            // one `h` further from the last kept sample.
            m.h_prev = match now.safe {
                Some(why) if why.ignored() => m.h_prev.map(|h_prev| h_prev + h),
                _ => Some(h),
            };
            // The outputs at t + h are computed when the master reads them.
            ctx.defer_outputs();
            Ok(())
        };
        run(self, ctx).map_err(StepFailure::Error)
    }
}

fmi_export::export_fmu!(CourseController);
