//! Gain scheduling on dynamic pressure.
//!
//! A neutrally buoyant kite has no weight to set a speed scale: its
//! hydrodynamic forces and moments grow with the dynamic pressure
//! `q = 0.5 rho |v_app|^2`, its inertial ones with `v^2` as well (rates
//! grow with `v`, accelerations with `v^2`), and its aerodynamic damping
//! moments `c omega` with `v * v`. A flight at apparent speed `v` is then
//! the flight at `v_ref` replayed `v / v_ref` times faster, provided the
//! controller scales the same way: every moment gain on an angle with
//! `q / q_ref`, every moment gain on a rate with `v / v_ref` (=
//! `sqrt(q / q_ref)`). The stock controller's fixed gains do not: with its
//! roll gains the tangent roll lags the command by `(c + kd) / kp`, which
//! grows like `v` while the time to fly a lobe end shrinks like `1 / v`, so
//! the kite flies the turns wider the faster the flow (its power
//! coefficient falls from 1.768 at 1.12 m/s to 1.598 at 1.55 m/s,
//! kitesim/README.md). The tether (elastic, a fixed length scale) and the
//! winch lag (1 s) break the similarity a little; the schedule covers the
//! kite.
//!
//! The gains are given at the reference apparent speed `v_ref` (the N m
//! per rad of the stock controller's parameters) and multiplied by
//! [`Scale::q`] or [`Scale::v`]. The speed is clipped to
//! `[min_speed, max_speed]`: below, at launch or in a stall, the surfaces
//! have little authority and larger gains would only saturate them; above
//! the range no kite of this size flies in these currents.

use fmi_export::params::Scope;
use fmi_export::Variables;
use serde::{Deserialize, Serialize};

/// Where the schedule is anchored and the speeds it covers (parameters
/// `schedule.*`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
#[vars(validate = ScheduleParams::ordered)]
pub struct ScheduleParams {
    /// apparent speed at the kite at which the gains have their nominal values
    #[var(name = "reference_speed", unit = "m/s", default = 5.0, tunable, check = fmi_export::checks::positive)]
    pub reference_speed: f64,
    /// lowest apparent speed the gains are scheduled for (below: held)
    #[var(name = "min_speed", unit = "m/s", default = 2.0, tunable, check = fmi_export::checks::positive)]
    pub min_speed: f64,
    /// highest apparent speed the gains are scheduled for (above: held)
    #[var(name = "max_speed", unit = "m/s", default = 15.0, tunable, check = fmi_export::checks::positive)]
    pub max_speed: f64,
}

impl ScheduleParams {
    fn ordered(&self, s: &Scope) -> Result<(), String> {
        match self.min_speed <= self.max_speed {
            true => Ok(()),
            false => Err(format!(
                "{} = {}: must be <= {}",
                s.name(Self::MIN_SPEED),
                self.min_speed,
                s.name(Self::MAX_SPEED)
            )),
        }
    }
}

/// The scale factors of one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scale {
    /// `q / q_ref` (of the clipped speed): for gains on angles.
    pub q: f64,
    /// `v / v_ref` (of the clipped speed): for gains on rates.
    pub v: f64,
    /// Dynamic pressure of the apparent flow (not clipped), Pa.
    pub dynamic_pressure: f64,
}

impl ScheduleParams {
    /// Scale factors at apparent speed `speed` in a fluid of `density`.
    pub fn at(&self, speed: f64, density: f64) -> Scale {
        // max/min rather than clamp: a master may set min_speed above
        // max_speed (each is only checked positive), and clamp panics then.
        let v = speed.max(self.min_speed).min(self.max_speed) / self.reference_speed;
        Scale {
            q: v * v,
            v,
            dynamic_pressure: 0.5 * density * speed * speed,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> ScheduleParams {
        ScheduleParams {
            reference_speed: 5.0,
            min_speed: 2.0,
            max_speed: 15.0,
        }
    }

    #[test]
    fn gains_scale_with_q_and_v_and_are_held_outside_the_range() {
        let s = p().at(7.5, 1000.0);
        assert!((s.q - 2.25).abs() < 1e-12 && (s.v - 1.5).abs() < 1e-12);
        assert!((s.dynamic_pressure - 28_125.0).abs() < 1e-9);
        assert_eq!(p().at(5.0, 1000.0).q, 1.0);
        assert_eq!(p().at(0.5, 1000.0).q, p().at(2.0, 1000.0).q);
        assert_eq!(p().at(40.0, 1000.0).v, 3.0);
    }

    /// The similarity the schedule keeps: the tangent roll's dominant
    /// closed-loop pole `kp / (c + kd)` (`c`, the wing's roll damping,
    /// grows like `v`) moves like `v`, the rate at which the kite flies
    /// through the path's features.
    #[test]
    fn the_roll_pole_moves_with_the_speed() {
        let (kp, kd, c_ref) = (1.0e6, 2.0e5, 6.0e5);
        let pole = |speed: f64| {
            let s = p().at(speed, 1000.0);
            kp * s.q / (c_ref * s.v + kd * s.v)
        };
        for speed in [3.0, 6.0, 9.0, 12.0] {
            assert!((pole(speed) / pole(5.0) - speed / 5.0).abs() < 1e-12);
        }
    }
}
