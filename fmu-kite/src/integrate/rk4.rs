//! The classical explicit Runge-Kutta method of order 4.

use super::{axpy, Integrator, Stages, System};

pub struct Rk4;

impl Integrator for Rk4 {
    const ESTIMATES_ERROR: bool = false;

    fn step<S: System>(
        sys: &mut S,
        y0: &[f64],
        y: &mut [f64],
        h: f64,
        _refresh: bool,
        s: Stages,
    ) -> Result<(), String> {
        let Stages {
            k1,
            k2,
            k3,
            k4,
            tmp,
        } = s;
        sys.rhs(y0, k1, false);
        axpy(tmp, y0, 0.5 * h, k1);
        sys.rhs(tmp, k2, false);
        axpy(tmp, y0, 0.5 * h, k2);
        sys.rhs(tmp, k3, false);
        axpy(tmp, y0, h, k3);
        sys.rhs(tmp, k4, false);
        for i in 0..y0.len() {
            let k = k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i];
            y[i] = y0[i] + h / 6.0 * k;
        }
        Ok(())
    }
}
