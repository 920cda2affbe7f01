//! # TemplateController: a small controller FMU to start from
//!
//! A working controller of the ocean kite built on the contract's
//! declarations ([`kite_interface::controller`]): path following on the
//! contract's figure-8, tangent-roll control by aileron, side-slip by
//! rudder, and a switched reel-out / reel-in winch law. What to edit is in
//! this crate's README: the law is [`law`], its tuning [`law::Tuning`].
//!
//! ## Timing
//! The commands are a function of the inputs at the same communication
//! point (they declare a dependency on every input): a master that sets
//! the inputs at `t_k` and then reads gets the commands for `t_k`. The
//! sample is computed when the outputs are read (`update_outputs`) on a
//! copy of the memory, and `fmi2DoStep` keeps that copy.

pub mod law;

use fmi_export::{Block, Context, Declarations, DefaultExperiment, Model, ModelInfo, StepFailure};
use kite_interface::controller::{Commands, ContractParams};
use law::{Diagnostics, Law, LawInputs, Tuning};
use serde::{Deserialize, Serialize};

/// The HTML fragment of the FMU's documentation/index.html.
const DOC: &str =
    "<h2>TemplateController</h2>\n<p>A small controller of the ocean kite made to be \
copied (<code>cargo xtask new-controller NAME</code>): path following on the contract's \
figure-8, a tangent-roll set-point from the course error, aileron by a PD law on the \
tangent roll, rudder against the side-slip (gains scaled by the inverse square of the \
speed), and a winch that reels out at a fraction of the flow speed through the middle of \
the figure-8 and reels in around the lobe ends with the elevator raised. Commands are \
computed for the inputs at the same communication point.</p>\n";

/// Default communication step, s (the system's).
pub const DEFAULT_STEP: f64 = 0.01;

/// Where the variables sit (the same for every instance).
#[derive(Clone)]
struct Vars {
    contract: Block<ContractParams>,
    tuning: Block<Tuning>,
    inputs: Block<LawInputs>,
    commands: Block<Commands>,
    diagnostics: Block<Diagnostics>,
}

impl Vars {
    fn declare(d: &mut Declarations) -> Vars {
        let contract = Block::declare(d);
        let tuning = Block::declare(d);
        let inputs = Block::inputs(d);
        // Every output is a function of the inputs at the same instant.
        let deps: Vec<u32> = inputs.vrs().collect();
        Vars {
            contract,
            tuning,
            inputs,
            commands: Block::outputs(d, &deps),
            diagnostics: Block::outputs(d, &deps),
        }
    }

    fn rebuild() -> Vars {
        Vars::declare(&mut Declarations::new())
    }
}

/// The TemplateController FMU.
#[derive(Clone, Serialize, Deserialize)]
pub struct TemplateController {
    #[serde(skip, default = "Vars::rebuild")]
    vars: Vars,
    /// The memory after the last step.
    law: Law,
    /// The memory after the sample at the current inputs, not yet kept.
    #[serde(skip)]
    pending: Option<Law>,
}

impl TemplateController {
    /// Compute and write the outputs for the current inputs.
    fn sample(&mut self, ctx: &mut Context) -> Result<(), String> {
        let contract = self.vars.contract.read(ctx.v)?;
        let tuning = self.vars.tuning.read(ctx.v)?;
        let inputs = self.vars.inputs.read(ctx.v)?;
        let mut next = self.law.clone();
        let (commands, diagnostics) = next.sample(&contract, &tuning, &inputs)?;
        self.vars.commands.write(ctx.v, &commands);
        self.vars.diagnostics.write(ctx.v, &diagnostics);
        self.pending = Some(next);
        Ok(())
    }
}

impl Model for TemplateController {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "TemplateController",
            model_identifier: "TemplateController",
            description: "Template controller of the ocean kite: path following, tangent-roll \
                          and side-slip control, switched reel-out / reel-in spooling",
            author: "ocean-kite FMU developers",
            version: env!("CARGO_PKG_VERSION"),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 600.0,
                tolerance: 1e-6,
                step_size: DEFAULT_STEP,
            },
            documentation: DOC,
            resources: &[],
        }
    }

    fn new(d: &mut Declarations) -> Self {
        TemplateController {
            vars: Vars::declare(d),
            law: Law::default(),
            pending: None,
        }
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.law = Law::default();
        self.sample(ctx)
    }

    fn update_outputs(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.sample(ctx)
    }

    fn do_step(&mut self, ctx: &mut Context, _t: f64, _h: f64) -> Result<(), StepFailure> {
        // The sample of these inputs, unless something was set since it
        // was computed.
        if self.pending.is_none() || !ctx.outputs_current() {
            self.sample(ctx).map_err(StepFailure::Error)?;
        }
        if let Some(next) = self.pending.take() {
            self.law = next;
        }
        // The outputs at t + h are computed when the master reads them,
        // from the inputs it sets then.
        ctx.defer_outputs();
        Ok(())
    }
}

fmi_export::export_fmu!(TemplateController);
