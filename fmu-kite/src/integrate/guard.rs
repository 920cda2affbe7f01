//! The sub-steps of a communication step, the reuse of W and the
//! divergence guard: a sub-step whose local error estimate exceeds the
//! tolerances is rejected and redone as two halves.

use super::{Integrator, Stages, System};
use serde::{Deserialize, Serialize};

/// Largest age of the W matrix of the implicit methods, s.
pub const W_REFRESH: f64 = 0.1;

/// Halvings of a rejected sub-step before the step fails: 10/3 ms becomes
/// 0.2 ms, 1/30 of the kite's fastest rotational time scales (Ixx / |dM/dp|
/// = 6 ms in roll; 6 ms for the stalled-tail pitch mode).
pub const MAX_HALVINGS: u32 = 4;

/// Relative tolerance of the local error estimate per sub-step (the
/// absolute ones are the model's, [`System::abs_tolerance`]). A divergence
/// guard, not an accuracy control: resolved flight stays below 0.15 of the
/// tolerances in the launch transient and below 0.012 after it (adcp-125,
/// msr-125, 300 s), so that ordinary runs are not changed by a bit; the
/// diverging step of the stalled tail reached 8e3 to 1e6.
const RTOL: f64 = 0.1;

/// Index of the vectors in [`Scratch::buf`].
const K4: usize = 3;
const Y0: usize = 5;

/// Advances a [`System`]'s state. Its W bookkeeping is part of the FMU
/// state: W is reused over several steps, so a restored state must carry
/// it to reproduce the run bit for bit.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Stepper {
    /// Internal step W was built for (0 = no valid W) and its age, s.
    step: f64,
    age: f64,
    #[serde(skip)]
    scratch: Scratch,
}

/// Stage vectors (not part of the FMU state).
#[derive(Clone, Debug, Default)]
struct Scratch {
    /// k1, k2, k3, k4, tmp and y0 (the state at the start of the sub-step),
    /// each a state long.
    buf: Vec<f64>,
    /// Absolute tolerance of each state component.
    atol: Vec<f64>,
}

impl Scratch {
    fn get(&self, i: usize) -> &[f64] {
        let size = self.atol.len();
        &self.buf[i * size..(i + 1) * size]
    }
}

/// Why a step failed.
#[derive(Debug)]
pub enum StepError {
    /// The method could not be applied (e.g. a singular W).
    Failed(String),
    Diverged(Divergence),
}

/// A sub-step rejected after [`MAX_HALVINGS`] halvings.
#[derive(Debug)]
pub struct Divergence {
    /// Its length, s.
    pub step: f64,
    /// The state component with the largest ratio of local error estimate
    /// to tolerance and that ratio; `None` when the state became non-finite.
    pub worst: Option<(usize, f64)>,
}

impl Divergence {
    /// What diverged, state components named by `name`.
    pub fn describe(&self, name: impl Fn(usize) -> String) -> String {
        let what = match self.worst {
            Some((i, err)) => format!(
                "{}: local error estimate {err:.3e} times its tolerance",
                name(i)
            ),
            None => "the state became non-finite".into(),
        };
        format!(
            "integration diverged at internal step {:.3e} s (after {MAX_HALVINGS} halvings): {what}",
            self.step
        )
    }
}

/// Number of equal sub-steps of at most `max_step` in a communication step
/// `h`. A ratio within 1e-9 above a whole number counts as that number: masters
/// form h_k = t_{k+1} - t_k, which lands a few ulps above or below h, and the
/// sub-step count must not flip between 3 and 4 on such rounding.
pub fn substeps(h: f64, max_step: f64) -> usize {
    ((h / max_step) * (1.0 - 1e-9)).ceil().max(1.0) as usize
}

/// Most sub-steps one communication step may take: a step must return in
/// bounded time, and a sub-step of the plant costs 1-10 us (1 to 27 tether
/// links), so this is at most a few seconds of CPU.
pub const MAX_SUBSTEPS: f64 = 1e6;

/// [`substeps`], or an error when `h / max_step` exceeds [`MAX_SUBSTEPS`]
/// (checked in floating point, before the count could saturate to a loop
/// that never ends).
pub fn bounded_substeps(h: f64, max_step: f64) -> Result<usize, String> {
    let ratio = h / max_step;
    if ratio.is_nan() || ratio > MAX_SUBSTEPS {
        return Err(format!(
            "a communication step of {h:e} s needs {ratio:e} sub-steps of at most {max_step:e} s, \
             more than the {MAX_SUBSTEPS:e} one step may take"
        ));
    }
    Ok(substeps(h, max_step))
}

fn is_finite(y: &[f64]) -> bool {
    y.iter().fold(true, |ok, v| ok & v.is_finite())
}

impl Stepper {
    /// Advance `y` by `h` with method `I`, in equal sub-steps no longer than
    /// `max_step`. The implicit methods rebuild W when the sub-step length
    /// changes and otherwise every [`W_REFRESH`] s: a W-method keeps its
    /// order with an outdated matrix, and in 100 ms the kite turns by less
    /// than 0.1 rad (mean power changes by 0.004 % against a refresh every
    /// 10 ms).
    ///
    /// A sub-step of a method with an error estimate (ROS2) whose estimate
    /// exceeds the tolerances, or of any method whose state becomes
    /// non-finite, is rejected and redone as two halves, down to
    /// [`MAX_HALVINGS`] halvings; beyond that the step fails naming the
    /// diverging state component, instead of passing on a finite but absurd
    /// state.
    pub fn advance<I: Integrator, S: System>(
        &mut self,
        sys: &mut S,
        y: &mut [f64],
        h: f64,
        max_step: f64,
    ) -> Result<(), StepError> {
        let n = bounded_substeps(h, max_step).map_err(StepError::Failed)?;
        let dt = h / n as f64;
        for _ in 0..n {
            self.checked_substep::<I, S>(sys, y, dt, 0)?;
        }
        Ok(())
    }

    /// Whether a decoded stepper can be used: its W bookkeeping is finite.
    pub fn check(&self) -> Result<(), String> {
        match self.step.is_finite() && self.age.is_finite() {
            true => Ok(()),
            false => Err("the integrator's W step or age is not finite".into()),
        }
    }

    /// The state at the start of the last sub-step.
    pub fn start(&self) -> &[f64] {
        self.scratch.get(Y0)
    }

    fn checked_substep<I: Integrator, S: System>(
        &mut self,
        sys: &mut S,
        y: &mut [f64],
        dt: f64,
        halvings: u32,
    ) -> Result<(), StepError> {
        // A master's h_k = t_{k+1} - t_k differs from h in the last bits; a W
        // matrix built for a sub-step within 1e-9 of dt is as good (a W-method
        // keeps its order with an approximate matrix), so rounding does not
        // force a rebuild every step.
        let refresh = (self.step - dt).abs() > 1e-9 * dt || self.age >= W_REFRESH - 1e-12;
        if refresh {
            (self.step, self.age) = (dt, 0.0);
        }
        self.age += dt;
        if self
            .substep::<I, S>(sys, y, dt, refresh)
            .map_err(StepError::Failed)?
        {
            return Ok(());
        }
        if halvings == MAX_HALVINGS {
            return Err(StepError::Diverged(Divergence {
                step: dt,
                worst: self.worst(y),
            }));
        }
        y.copy_from_slice(self.scratch.get(Y0));
        for _ in 0..2 {
            self.checked_substep::<I, S>(sys, y, 0.5 * dt, halvings + 1)?;
        }
        Ok(())
    }

    /// One sub-step of length `h`; returns whether it is accepted: the new
    /// state is finite and, for a method with an error estimate, that is
    /// within the tolerances.
    fn substep<I: Integrator, S: System>(
        &mut self,
        sys: &mut S,
        y: &mut [f64],
        h: f64,
        refresh: bool,
    ) -> Result<bool, String> {
        let size = y.len();
        let s = &mut self.scratch;
        if s.atol.len() != size {
            s.buf = vec![0.0; 6 * size];
            s.atol = (0..size).map(|i| sys.abs_tolerance(i)).collect();
        }
        let (k1, rest) = s.buf.split_at_mut(size);
        let (k2, rest) = rest.split_at_mut(size);
        let (k3, rest) = rest.split_at_mut(size);
        let (k4, rest) = rest.split_at_mut(size);
        let (tmp, y0) = rest.split_at_mut(size);
        y0.copy_from_slice(y);
        let stages = Stages {
            k1,
            k2,
            k3,
            k4,
            tmp,
        };
        I::step(sys, y0, y, h, refresh, stages)?;
        sys.project(y);
        Ok(is_finite(y) && (!I::ESTIMATES_ERROR || self.error_within_tolerance()))
    }

    /// Whether every ratio of [`Stepper::error_estimate`] is <= 1 (false
    /// for NaN), without dividing: the test of every sub-step.
    fn error_within_tolerance(&self) -> bool {
        let s = &self.scratch;
        let (e, y0, atol) = (s.get(K4), s.get(Y0), &s.atol[..]);
        let size = atol.len();
        let (e, y0) = (&e[..size], &y0[..size]);
        let mut ok = true;
        for i in 0..size {
            ok &= e[i].abs() <= atol[i] + RTOL * y0[i].abs();
        }
        ok
    }

    /// Largest `|err_i| / (atol_i + RTOL |y_i|)` of the last sub-step and
    /// the index of that component. The bound is a divergence guard, not an
    /// accuracy control: ROS2's stability function has a pole at
    /// `h lambda = 1/gamma`, so a mode with a positive real eigenvalue near
    /// `1/(gamma h)` (e.g. the pitch damping reversed by a stalled tail,
    /// `dM/dq > 0`) is amplified by orders of magnitude in one step while
    /// the state stays finite. In resolved flight the estimate is far below
    /// the tolerances (see [`RTOL`]).
    fn error_estimate(&self) -> (f64, usize) {
        let s = &self.scratch;
        let mut worst = (0.0, 0);
        for (i, ((e, y), atol)) in s.get(K4).iter().zip(s.get(Y0)).zip(&s.atol).enumerate() {
            let r = e.abs() / (atol + RTOL * y.abs());
            if r > worst.0 || r.is_nan() {
                worst = (r, i);
            }
        }
        worst
    }

    /// [`Divergence::worst`] of the rejected sub-step that ended at `y`.
    fn worst(&self, y: &[f64]) -> Option<(usize, f64)> {
        let (err, i) = self.error_estimate();
        (is_finite(y) && err.is_finite()).then_some((i, err))
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn rounding_of_the_master_step_does_not_change_the_count() {
        let m = crate::DEFAULT_INTERNAL_STEP;
        for h in [0.01, 0.00999999999999801, 0.010000000000002] {
            assert_eq!(super::substeps(h, m), 3, "h = {h:e}");
        }
        assert_eq!(super::substeps(0.0101, m), 4);
        assert_eq!(super::substeps(1e-4, m), 1);
    }

    #[test]
    fn a_step_beyond_the_sub_step_budget_is_an_error_not_an_endless_loop() {
        let m = crate::DEFAULT_INTERNAL_STEP;
        assert_eq!(super::bounded_substeps(0.01, m), Ok(3));
        for (h, max_step) in [(0.01, 1e-300), (1e9, m), (1e308, m), (f64::INFINITY, m)] {
            let e = super::bounded_substeps(h, max_step).unwrap_err();
            assert!(e.contains("sub-steps"), "{e}");
        }
    }
}
