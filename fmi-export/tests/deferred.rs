//! `Context::defer_outputs`: a model that leaves its outputs to
//! `update_outputs` after a step gets them computed once, at the end time of
//! the step, when they are read; the NaN check and FMU states follow.

use fmi_export::local::Local;
use fmi_export::{
    Context, Declarations, DefaultExperiment, Int, Model, ModelInfo, Real, Status, StepFailure,
};
use serde::{Deserialize, Serialize};

/// `y = gain u + t`, computed only in `update_outputs` after a step;
/// `updates` counts the evaluations; `current` is what the last step
/// saw of `Context::outputs_current` (1 or 0).
#[derive(Clone, Serialize, Deserialize)]
struct Algebraic {
    /// Handles do not serialize: declared again after a restore.
    #[serde(skip, default = "Algebraic::handles")]
    h: Handles,
}

#[derive(Clone)]
struct Handles {
    u: Real,
    gain: Real,
    y: Real,
    updates: Int,
    current: Int,
}

impl Algebraic {
    fn handles() -> Handles {
        Algebraic::new(&mut Declarations::new()).h
    }
    fn write(&self, ctx: &mut Context) {
        ctx.v[self.h.y] = ctx.v[self.h.gain] * ctx.v[self.h.u] + ctx.time;
        ctx.v[self.h.updates] += 1;
    }
}

impl Model for Algebraic {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Algebraic",
            model_identifier: "Algebraic",
            description: "y = gain u + t with deferred outputs",
            author: "tests",
            version: "1",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                tolerance: 1e-6,
                step_size: 0.1,
            },
            documentation: "",
            resources: &[],
        }
    }
    fn new(d: &mut Declarations) -> Self {
        let u = d.real("u").input(1.0).build();
        let h = Handles {
            u,
            gain: d.real("gain").parameter(2.0).tunable().build(),
            y: d.real("y").output().depends_on(&[&u]).build(),
            updates: d.integer("updates").output().depends_on(&[]).build(),
            current: d.integer("current").output().depends_on(&[]).build(),
        };
        Algebraic { h }
    }
    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        ctx.v[self.h.updates] = 0;
        self.write(ctx);
        Ok(())
    }
    fn update_outputs(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.write(ctx);
        Ok(())
    }
    fn do_step(&mut self, ctx: &mut Context, _t: f64, _h: f64) -> Result<(), StepFailure> {
        ctx.v[self.h.current] = ctx.outputs_current() as i32;
        ctx.defer_outputs();
        Ok(())
    }
}

fn started() -> Local<Algebraic> {
    let mut m = Local::<Algebraic>::new("alg", None);
    m.init(0.0).unwrap();
    m
}

#[test]
fn outputs_are_computed_once_per_communication_point_at_its_time() {
    let mut m = started();
    let updates0 = m.get_integer("updates").unwrap();
    m.step(0.0, 0.5).unwrap();
    // Read without setting an input: the values at t = 0.5.
    assert_eq!(m.get_real("y").unwrap(), 2.0 * 1.0 + 0.5);
    assert_eq!(m.get_integer("updates").unwrap(), updates0 + 1);
    // A new input at the same point: one more evaluation, then none.
    m.step(0.5, 0.5).unwrap();
    m.set_real("u", 3.0).unwrap();
    assert_eq!(m.get_real("y").unwrap(), 2.0 * 3.0 + 1.0);
    assert_eq!(m.get_real("y").unwrap(), 2.0 * 3.0 + 1.0);
    assert_eq!(m.get_integer("updates").unwrap(), updates0 + 2);
}

#[test]
fn a_deferred_nan_is_an_error_of_the_read_that_computes_it() {
    let mut m = started();
    m.step(0.0, 0.5).unwrap();
    m.set_real("u", 1e308).unwrap();
    m.set_real("gain", 1e10).unwrap();
    let e = m.get_real("y").unwrap_err();
    assert_eq!(e.status, Status::Error);
    assert!(
        e.message.contains("the model computed `y` = inf"),
        "{}",
        e.message
    );
}

#[test]
fn values_read_after_terminate_are_current() {
    let mut m = started();
    m.step(0.0, 0.25).unwrap();
    m.terminate().unwrap();
    assert_eq!(m.get_real("y").unwrap(), 2.0 + 0.25);
}

#[test]
fn a_state_saved_after_a_deferred_step_gives_the_same_outputs() {
    let mut m = started();
    m.step(0.0, 0.5).unwrap();
    let state = m.serialize_state().unwrap();
    let y = m.get_real("y").unwrap();
    m.step(0.5, 0.5).unwrap();
    m.restore_state(&state).unwrap();
    assert_eq!(m.get_real("y").unwrap().to_bits(), y.to_bits());
}

#[test]
fn a_step_is_told_whether_the_outputs_it_left_are_current() {
    let mut m = started();
    // Each read of `current` also brings the outputs up to date (it is a
    // read), so it comes only after the step it reports on.
    let current = |m: &mut Local<Algebraic>| m.get_integer("current").unwrap();
    // Straight after initialisation: the outputs of `initialize` hold.
    m.step(0.0, 0.25).unwrap();
    assert_eq!(current(&mut m), 1);
    // The read above computed this point's outputs.
    m.step(0.25, 0.25).unwrap();
    assert_eq!(current(&mut m), 1);
    // Two steps with no read between: the second one's were never computed.
    m.step(0.5, 0.25).unwrap();
    m.step(0.75, 0.25).unwrap();
    assert_eq!(current(&mut m), 0);
    // Read, then an input set: not current.
    m.set_real("u", 2.0).unwrap();
    m.step(1.0, 0.25).unwrap();
    assert_eq!(current(&mut m), 0);
    // A tunable parameter set after the read counts too.
    m.set_real("gain", 3.0).unwrap();
    m.step(1.25, 0.25).unwrap();
    assert_eq!(current(&mut m), 0);
    m.step(1.5, 0.25).unwrap();
    assert_eq!(current(&mut m), 1);
}
