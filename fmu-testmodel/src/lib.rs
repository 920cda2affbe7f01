//! `MassSpringDamper`: the FMU that tests the FMI layer.
//!
//! m x'' = F - k x - c x', integrated with classic RK4 on `substeps` equal
//! sub-steps per communication step, F held over the step. It uses every
//! base type and every causality the layer supports (the calculated
//! parameter `omega0` is logged as a `logEvents` message at
//! initialization), has one output with
//! direct feedthrough (`a` depends on `F`), and has fault hooks
//! (`test.*_at`) so the layer's panic, discard and NaN handling can be
//! exercised through the real C ABI. It is never part of the kite system.

use fmi_export::{
    Block, Context, Declarations, DefaultExperiment, Model, ModelInfo, Real, StepFailure, Variables,
};
use serde::{Deserialize, Serialize};

/// The input.
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct Input {
    /// external force
    #[var(name = "F", unit = "N")]
    pub f: f64,
}

/// The parameters.
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct Params {
    /// mass
    #[var(name = "m", unit = "kg", default = 1.0, min = 1e-9)]
    pub m: f64,
    /// spring stiffness
    #[var(name = "k", unit = "N/m", default = 10.0, min = 0.0)]
    pub k: f64,
    /// damping coefficient
    #[var(name = "c", unit = "N.s/m", default = 0.5, min = 0.0, tunable)]
    pub c: f64,
    /// initial position
    #[var(name = "x0", unit = "m", default = 1.0)]
    pub x0: f64,
    /// initial velocity
    #[var(name = "v0", unit = "m/s")]
    pub v0: f64,
    /// RK4 sub-steps per communication step
    #[var(name = "substeps", default = 10, min = 1, max = 100_000)]
    pub substeps: i32,
    /// damping on
    #[var(name = "damping.enabled", default = true, tunable)]
    pub damping: bool,
    /// text echoed in `tag`
    #[var(name = "label", default = "spring")]
    pub label: String,
    /// test hook: panic in the step that reaches this time (negative = never)
    #[var(name = "test.panic_at", unit = "s", default = -1.0)]
    pub panic_at: f64,
    /// test hook: fmi2Discard from the step that reaches this time (negative = never)
    #[var(name = "test.discard_at", unit = "s", default = -1.0)]
    pub discard_at: f64,
    /// test hook: make `x` NaN in the step that reaches this time (negative = never)
    #[var(name = "test.nan_at", unit = "s", default = -1.0)]
    pub nan_at: f64,
}

/// The outputs.
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct Outputs {
    /// position
    #[var(name = "x", unit = "m")]
    pub x: f64,
    /// velocity
    #[var(name = "v", unit = "m/s")]
    pub v: f64,
    /// acceleration
    #[var(name = "a", unit = "m/s2")]
    pub a: f64,
    /// kinetic + spring energy
    #[var(name = "energy", unit = "N.m")]
    pub energy: f64,
    /// communication steps taken
    #[var(name = "steps")]
    pub steps: i32,
    /// label#steps
    #[var(name = "tag")]
    pub tag: String,
}

/// Where the variables sit: rebuilt by declaring again, never serialized.
#[derive(Clone)]
struct Vars {
    input: Block<Input>,
    params: Block<Params>,
    outputs: Block<Outputs>,
    /// A calculated parameter, declared with the builder (the derive
    /// declares parameters, inputs and outputs).
    omega0: Real,
}

impl Vars {
    fn declare(d: &mut Declarations) -> Vars {
        let input = Block::inputs(d);
        let params = Block::declare(d);
        let outputs = Block::outputs(d, &[]);
        // `a` feeds through from F within a communication point.
        d.set_dependencies(d.vr_of("a"), &[d.vr_of("F")]);
        let omega0 = d
            .real("omega0")
            .calculated_parameter()
            .unit("rad/s")
            .description("undamped natural angular frequency sqrt(k/m)")
            .build();
        Vars {
            input,
            params,
            outputs,
            omega0,
        }
    }

    fn rebuild() -> Vars {
        Vars::declare(&mut Declarations::new())
    }
}

#[derive(Clone, Serialize, Deserialize)]
pub struct MassSpringDamper {
    #[serde(skip, default = "Vars::rebuild")]
    vars: Vars,
    /// Integrated state (x, v).
    state: [f64; 2],
    n_steps: i32,
}

/// m x'' = F - k x - c x'.
fn accel(p: &Params, f: f64, s: [f64; 2]) -> f64 {
    let c = if p.damping { p.c } else { 0.0 };
    (f - p.k * s[0] - c * s[1]) / p.m
}

impl MassSpringDamper {
    fn known(&self, ctx: &Context) -> Result<(Params, f64), String> {
        Ok((
            self.vars.params.read(ctx.v)?,
            self.vars.input.read(ctx.v)?.f,
        ))
    }

    fn write_outputs(&self, ctx: &mut Context) -> Result<(), String> {
        let (p, f) = self.known(ctx)?;
        let [x, v] = self.state;
        let o = Outputs {
            x,
            v,
            a: accel(&p, f, self.state),
            energy: 0.5 * p.m * v * v + 0.5 * p.k * x * x,
            steps: self.n_steps,
            tag: format!("{}#{}", p.label, self.n_steps),
        };
        self.vars.outputs.write(ctx.v, &o);
        Ok(())
    }
}

impl Model for MassSpringDamper {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "MassSpringDamper",
            model_identifier: "MassSpringDamper",
            description: "Damped mass-spring oscillator that tests the FMI export layer",
            author: "ocean-kite FMU developers",
            version: env!("CARGO_PKG_VERSION"),
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 10.0, tolerance: 1e-6, step_size: 0.01 },
            documentation: "<p>m x'' = F - k x - c x', classic RK4 on <code>substeps</code> sub-steps per \
                communication step with the input force held. Exists to test the FMI layer only.</p>",
            resources: &[],
        }
    }

    fn new(d: &mut Declarations) -> Self {
        MassSpringDamper {
            vars: Vars::declare(d),
            state: [0.0; 2],
            n_steps: 0,
        }
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        let p = self.vars.params.read(ctx.v)?;
        self.state = [p.x0, p.v0];
        self.n_steps = 0;
        let omega0 = (p.k / p.m).sqrt();
        ctx.v[self.vars.omega0] = omega0;
        ctx.info(&format!("initialized: omega0 = {omega0} rad/s"));
        self.write_outputs(ctx)
    }

    fn update_outputs(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.write_outputs(ctx)
    }

    fn do_step(&mut self, ctx: &mut Context, t: f64, h: f64) -> Result<(), StepFailure> {
        let (p, f) = self.known(ctx).map_err(StepFailure::Error)?;
        let reaches = |at: f64| at >= 0.0 && t + h >= at;
        if reaches(p.panic_at) {
            panic!("test.panic_at = {} reached", p.panic_at);
        }
        if reaches(p.discard_at) {
            return Err(StepFailure::Discard(format!(
                "test.discard_at = {} reached",
                p.discard_at
            )));
        }
        let dt = h / p.substeps as f64;
        let f = |s: [f64; 2]| [s[1], accel(&p, f, s)];
        let mut s = self.state;
        for _ in 0..p.substeps {
            let k1 = f(s);
            let k2 = f([s[0] + 0.5 * dt * k1[0], s[1] + 0.5 * dt * k1[1]]);
            let k3 = f([s[0] + 0.5 * dt * k2[0], s[1] + 0.5 * dt * k2[1]]);
            let k4 = f([s[0] + dt * k3[0], s[1] + dt * k3[1]]);
            for i in 0..2 {
                s[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        self.state = s;
        self.n_steps += 1;
        self.write_outputs(ctx).map_err(StepFailure::Error)?;
        if reaches(p.nan_at) {
            let mut o = self.vars.outputs.read(ctx.v).map_err(StepFailure::Error)?;
            o.x = f64::NAN;
            self.vars.outputs.write(ctx.v, &o);
        }
        Ok(())
    }
}

fmi_export::export_fmu!(MassSpringDamper);
