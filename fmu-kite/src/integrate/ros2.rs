//! ROS2, the two-stage Rosenbrock W-method of order 2 (Verwer et al. 1999):
//! `W k1 = f(y0)`, `W k2 = f(y0 + h k1) - 2 k1`, `y = y0 + h (3 k1 + k2) / 2`,
//! `W = I - gamma h J`.

use super::{axpy, Integrator, Stages, System};

/// ROS2's gamma = 1 + 1/sqrt(2) (L-stable).
const GAMMA: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;

pub struct Ros2;

impl Integrator for Ros2 {
    const ESTIMATES_ERROR: bool = true;

    fn step<S: System>(
        sys: &mut S,
        y0: &[f64],
        y: &mut [f64],
        h: f64,
        refresh: bool,
        s: Stages,
    ) -> Result<(), String> {
        let Stages {
            k1,
            k2,
            k3: y1,
            k4: err,
            tmp,
        } = s;
        let size = y0.len();
        let gh = GAMMA * h;
        sys.rhs(y0, tmp, refresh);
        if refresh {
            sys.factor(gh)?;
        }
        sys.solve(gh, tmp, k1);
        axpy(y1, y0, h, k1);
        sys.rhs(y1, tmp, false);
        for i in 0..size {
            tmp[i] -= 2.0 * k1[i];
        }
        sys.solve(gh, tmp, k2);
        // Embedded first-order solution y0 + h k1: the difference
        // h (k1 + k2) / 2 estimates the local error; filtered by W^-1
        // (Shampine), which damps the estimate in stiff, L-stably damped
        // modes and amplifies it in a mode near W's singularity.
        let o = &mut y[..size];
        for i in 0..size {
            o[i] = y0[i] + h * (1.5 * k1[i] + 0.5 * k2[i]);
            tmp[i] = 0.5 * h * (k1[i] + k2[i]);
        }
        sys.solve(gh, tmp, err);
        Ok(())
    }
}
