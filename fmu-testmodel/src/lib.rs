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
    Bool, Context, Declarations, DefaultExperiment, Int, Model, ModelInfo, Real, StepFailure, Str,
};
use serde::{Deserialize, Serialize};

#[derive(Clone, Serialize, Deserialize)]
pub struct MassSpringDamper {
    m: Real,
    k: Real,
    c: Real,
    x0: Real,
    v0: Real,
    substeps: Int,
    damping: Bool,
    label: Str,
    panic_at: Real,
    discard_at: Real,
    nan_at: Real,
    f: Real,
    x: Real,
    v: Real,
    a: Real,
    energy: Real,
    steps: Int,
    tag: Str,
    omega0: Real,
    /// Integrated state (x, v).
    state: [f64; 2],
    n_steps: i32,
}

impl MassSpringDamper {
    fn accel(&self, ctx: &Context, s: [f64; 2]) -> f64 {
        let c = if ctx.v[self.damping] {
            ctx.v[self.c]
        } else {
            0.0
        };
        (ctx.v[self.f] - ctx.v[self.k] * s[0] - c * s[1]) / ctx.v[self.m]
    }

    fn write_outputs(&self, ctx: &mut Context) {
        let [x, v] = self.state;
        let a = self.accel(ctx, self.state);
        ctx.v[self.x] = x;
        ctx.v[self.v] = v;
        ctx.v[self.a] = a;
        ctx.v[self.energy] = 0.5 * ctx.v[self.m] * v * v + 0.5 * ctx.v[self.k] * x * x;
        ctx.v[self.steps] = self.n_steps;
        let tag = format!("{}#{}", ctx.v.string(self.label), self.n_steps);
        ctx.v.set_string(self.tag, &tag);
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
        let f = d
            .real("F")
            .input(0.0)
            .unit("N")
            .description("external force")
            .build();
        MassSpringDamper {
            m: d.real("m").parameter(1.0).unit("kg").min(1e-9).description("mass").build(),
            k: d.real("k").parameter(10.0).unit("N/m").min(0.0).description("spring stiffness").build(),
            c: d.real("c").parameter(0.5).tunable().unit("N.s/m").min(0.0).description("damping coefficient").build(),
            x0: d.real("x0").parameter(1.0).unit("m").description("initial position").build(),
            v0: d.real("v0").parameter(0.0).unit("m/s").description("initial velocity").build(),
            substeps: d.integer("substeps").parameter(10).min(1).max(100_000).description("RK4 sub-steps per communication step").build(),
            damping: d.boolean("damping.enabled").parameter(true).tunable().description("damping on").build(),
            label: d.string("label").parameter("spring").description("text echoed in `tag`").build(),
            panic_at: d.real("test.panic_at").parameter(-1.0).unit("s").description("test hook: panic in the step that reaches this time (negative = never)").build(),
            discard_at: d.real("test.discard_at").parameter(-1.0).unit("s").description("test hook: fmi2Discard from the step that reaches this time (negative = never)").build(),
            nan_at: d.real("test.nan_at").parameter(-1.0).unit("s").description("test hook: make `x` NaN in the step that reaches this time (negative = never)").build(),
            f,
            x: d.real("x").output().unit("m").description("position").depends_on(&[]).build(),
            v: d.real("v").output().unit("m/s").description("velocity").depends_on(&[]).build(),
            // `a` feeds through from F within a communication point.
            a: d.real("a").output().unit("m/s2").description("acceleration").depends_on(&[&f]).build(),
            energy: d.real("energy").output().unit("N.m").description("kinetic + spring energy").depends_on(&[]).build(),
            steps: d.integer("steps").output().description("communication steps taken").depends_on(&[]).build(),
            tag: d.string("tag").output().description("label#steps").depends_on(&[]).build(),
            omega0: d.real("omega0").calculated_parameter().unit("rad/s").description("undamped natural angular frequency sqrt(k/m)").build(),
            state: [0.0; 2],
            n_steps: 0,
        }
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.state = [ctx.v[self.x0], ctx.v[self.v0]];
        self.n_steps = 0;
        ctx.v[self.omega0] = (ctx.v[self.k] / ctx.v[self.m]).sqrt();
        ctx.info(&format!(
            "initialized: omega0 = {} rad/s",
            ctx.v[self.omega0]
        ));
        self.write_outputs(ctx);
        Ok(())
    }

    fn update_outputs(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.write_outputs(ctx);
        Ok(())
    }

    fn do_step(&mut self, ctx: &mut Context, t: f64, h: f64) -> Result<(), StepFailure> {
        let reaches = |at: f64| at >= 0.0 && t + h >= at;
        if reaches(ctx.v[self.panic_at]) {
            panic!("test.panic_at = {} reached", ctx.v[self.panic_at]);
        }
        if reaches(ctx.v[self.discard_at]) {
            return Err(StepFailure::Discard(format!(
                "test.discard_at = {} reached",
                ctx.v[self.discard_at]
            )));
        }
        let n = ctx.v[self.substeps];
        let dt = h / n as f64;
        let f = |s: [f64; 2]| [s[1], self.accel(ctx, s)];
        let mut s = self.state;
        for _ in 0..n {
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
        self.write_outputs(ctx);
        if reaches(ctx.v[self.nan_at]) {
            ctx.v[self.x] = f64::NAN;
        }
        Ok(())
    }
}

fmi_export::export_fmu!(MassSpringDamper);
