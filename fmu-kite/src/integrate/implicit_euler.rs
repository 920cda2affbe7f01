//! Linearly implicit Euler (first order): `W k = f(y0)`, `y = y0 + h k`,
//! `W = I - h J`.

use super::{axpy, Integrator, Stages, System};

pub struct ImplicitEuler;

impl Integrator for ImplicitEuler {
    const ESTIMATES_ERROR: bool = false;

    fn step<S: System>(
        sys: &mut S,
        y0: &[f64],
        y: &mut [f64],
        h: f64,
        refresh: bool,
        s: Stages,
    ) -> Result<(), String> {
        sys.rhs(y0, s.tmp, refresh);
        if refresh {
            sys.factor(h)?;
        }
        sys.solve(h, s.tmp, s.k1);
        axpy(y, y0, h, s.k1);
        Ok(())
    }
}
