//! Integrators of `y' = f(y)`, the inputs held over a step: the linearly
//! implicit (W-) methods ROS2 (the default) and Euler, explicit RK4, and the
//! sub-stepping of a communication step with its divergence guard
//! ([`Stepper`]). They know nothing of the model: it is a [`System`], and a
//! method is an [`Integrator`] the stepper is monomorphised over.

mod guard;
mod implicit_euler;
mod rk4;
mod ros2;

pub use guard::{
    bounded_substeps, substeps, Divergence, StepError, Stepper, MAX_HALVINGS, MAX_SUBSTEPS,
    W_REFRESH,
};
pub use implicit_euler::ImplicitEuler;
pub use rk4::Rk4;
pub use ros2::Ros2;

/// A model as the integrators see it.
pub trait System {
    /// `dy = f(y)`; with `jacobian`, also the approximate Jacobian J at `y`
    /// that the next [`System::factor`] uses.
    fn rhs(&mut self, y: &[f64], dy: &mut [f64], jacobian: bool);

    /// Factor `W = I - gh J`, J from the last `rhs(.., jacobian = true)`.
    fn factor(&mut self, gh: f64) -> Result<(), String>;

    /// `k = W^-1 r` with the last factored W, its `gh` terms formed for this
    /// `gh` (a W-method keeps its order with a matrix factored for a nearby
    /// step).
    fn solve(&mut self, gh: f64, r: &[f64], k: &mut [f64]);

    /// Bring a new state back onto its manifold (e.g. a unit quaternion).
    fn project(&self, y: &mut [f64]);

    /// Absolute tolerance of state component `i` in the divergence guard.
    fn abs_tolerance(&self, i: usize) -> f64;
}

/// Stage vectors of one step, each a state long.
pub struct Stages<'a> {
    pub k1: &'a mut [f64],
    pub k2: &'a mut [f64],
    pub k3: &'a mut [f64],
    /// RK4's fourth stage; a method with an error estimate leaves it here.
    pub k4: &'a mut [f64],
    pub tmp: &'a mut [f64],
}

/// One step of an integration method.
pub trait Integrator {
    /// Whether [`Integrator::step`] leaves a local error estimate in
    /// [`Stages::k4`] for the divergence guard.
    const ESTIMATES_ERROR: bool;

    /// `y` = the state a step `h` after `y0`. The linearly implicit methods
    /// evaluate J and factor W first when `refresh`, else they reuse the
    /// last W (built for the same `h`).
    fn step<S: System>(
        sys: &mut S,
        y0: &[f64],
        y: &mut [f64],
        h: f64,
        refresh: bool,
        s: Stages,
    ) -> Result<(), String>;
}

/// `out = y + h * k`, element-wise.
fn axpy(out: &mut [f64], y: &[f64], h: f64, k: &[f64]) {
    for ((o, y), k) in out.iter_mut().zip(y).zip(k) {
        *o = y + h * k;
    }
}
