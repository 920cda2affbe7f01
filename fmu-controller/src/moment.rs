//! Level 3, desired moments (the equation after paper eq. 20).
//!
//! - Roll: PID on the tangent-roll error `e_xi = xi - xi_des`. Its
//!   derivative is the paper's `de_xi/dt = d xi/dt - d xi_des/dt`:
//!   `d xi/dt` from the body rates ([`crate::roll::tangent_roll_rate`], no
//!   differencing delay; through the PID's filter `tau`) and `d xi_des/dt`
//!   as the backward difference of the commanded roll through its own
//!   first-order filter (`command_rate_tau`, why in `src/vars.rs`).
//!   The `- kd d xi_des/dt` part feeds the command's rate forward: without
//!   it the tangent roll lags a moving command by `(c + kd) / kp` (c the
//!   wing's own roll damping, ~0.8-1.4 MN m s at 7-9 m/s), with it by
//!   `c / kp`. `moment.roll.derivative_of_error = false` takes the
//!   derivative of `xi` alone (no kick from steps of `xi_des`, slower).
//! - Pitch: no moment demand; the spooling mode sets the elevator
//!   ([`crate::spool`]).
//! - Yaw: PID on the side-slip angle `beta` with set-point 0.
//!
//! Moments are about the CM in the kite-vehicle body frame (x aft,
//! y starboard, z up): `M_x > 0` lifts the starboard wing (raises `xi`),
//! `M_z > 0` swings the nose to port, which turns the kite into a flow
//! coming from port (`beta > 0`). Hence `M_x = -PID(e_xi)` and
//! `M_z = +PID(beta)`; the paper's signs assume its own axes.

use crate::geometry::V3;
use crate::pid::{PidGains, PidState};
use fmi_export::Variables;
use serde::{Deserialize, Serialize};

/// Tuning of level 3 (parameters `moment.roll.*`, `moment.yaw.*`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct MomentParams {
    #[var(
        nested,
        prefix = "roll",
        label = "the tangent-roll error xi - xi_des",
        default = PidGains {
            kp: 630_254.0,
            ki: 0.0,
            kd: 630_254.0,
            tau: crate::vars::ROLL_TAU,
            i_limit: 1.0e6,
        }
    )]
    pub roll: PidGains,
    // Yaw stiffness 2e5 N m/rad, not the reference code's 5,729.6: the
    // allocation cancels the kite's own static yaw moment (M_o, eq. 21;
    // about 8e5 N m/rad of side-slip at 8 m/s), so the PID gain is the
    // whole stiffness. 5,729.6 lets beta drift (slower laps, 45 % more
    // path error, 17 % less power), 8e5 drives the rudder into its limits
    // at 10 ms (study in the documentation).
    #[var(
        nested,
        prefix = "yaw",
        label = "the side-slip angle beta",
        default = PidGains {
            kp: crate::vars::YAW_KP,
            ki: 0.0,
            kd: 0.0,
            tau: 0.001,
            i_limit: 1.0e5,
        }
    )]
    pub yaw: PidGains,
    /// roll derivative of the error xi - xi_des (the paper's), else of xi
    /// alone
    #[var(name = "roll.derivative_of_error", default = true, tunable)]
    pub roll_derivative_of_error: bool,
    /// time constant of the first-order filter on d xi_des/dt in the roll
    /// derivative (0 = none)
    #[var(
        name = "roll.command_rate_tau",
        unit = "s",
        default = crate::vars::COMMAND_RATE_TAU,
        tunable,
        check = fmi_export::checks::non_negative
    )]
    pub command_rate_tau: f64,
}

/// Memory of level 3.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MomentState {
    pub roll: PidState,
    pub yaw: PidState,
    /// xi_des at the previous sample (for its backward difference).
    pub last_xi_des: Option<f64>,
    /// Filtered `d xi_des/dt`, rad/s.
    pub xi_des_rate: f64,
}

/// What level 3 reads at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MomentInputs {
    pub xi: f64,
    pub xi_des: f64,
    pub xi_rate: f64,
    pub beta: f64,
    /// Time since the previous sample, s.
    pub h: Option<f64>,
    /// The aileron / rudder was saturated at the previous sample.
    pub roll_saturated: bool,
    pub yaw_saturated: bool,
}

impl MomentState {
    /// Desired moment about the CM, body frame, N m (`y` component 0).
    pub fn update(&mut self, p: &MomentParams, i: &MomentInputs) -> V3 {
        let e_xi = i.xi - i.xi_des;
        let xi_des_rate = self.command_rate(p, i);
        let roll = self.roll.update(
            &p.roll,
            e_xi,
            Some(i.xi_rate - xi_des_rate),
            i.h,
            i.roll_saturated,
        );
        let yaw = self.yaw.update(&p.yaw, i.beta, None, i.h, i.yaw_saturated);
        V3::new(-roll, 0.0, yaw)
    }

    /// `d xi_des/dt` for the roll derivative: the backward difference of
    /// the command through a first-order low-pass discretised exactly
    /// (0 while the derivative is of `xi` alone; the filter runs either
    /// way, so switching the parameter mid-run starts from a current rate).
    fn command_rate(&mut self, p: &MomentParams, i: &MomentInputs) -> f64 {
        if let (Some(h), Some(last)) = (i.h, self.last_xi_des) {
            if h > 0.0 {
                let a = if p.command_rate_tau > 0.0 {
                    (-h / p.command_rate_tau).exp()
                } else {
                    0.0
                };
                self.xi_des_rate = a * self.xi_des_rate + (1.0 - a) * (i.xi_des - last) / h;
            }
        }
        self.last_xi_des = Some(i.xi_des);
        if p.roll_derivative_of_error {
            self.xi_des_rate
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> MomentParams {
        let g = |kp, kd| PidGains {
            kp,
            ki: 0.0,
            kd,
            tau: 0.0,
            i_limit: 0.0,
        };
        MomentParams {
            roll: g(630_254.0, 630_254.0),
            yaw: g(5_729.6, 0.0),
            roll_derivative_of_error: false,
            command_rate_tau: 0.0,
        }
    }

    #[test]
    fn the_command_rate_is_low_passed_with_its_own_time_constant() {
        let p = MomentParams {
            roll_derivative_of_error: true,
            command_rate_tau: 0.2,
            ..params()
        };
        let mut m = MomentState::default();
        let a = (-0.01f64 / 0.2).exp();
        for k in 0..=200 {
            let i = MomentInputs {
                xi: 0.0,
                xi_des: 0.005 * k as f64,
                xi_rate: 0.0,
                beta: 0.0,
                h: (k > 0).then_some(0.01),
                roll_saturated: false,
                yaw_saturated: false,
            };
            m.update(&p, &i);
            // A 0.5 rad/s ramp seen through exp(-h/tau) per step since k = 1.
            let expect = if k == 0 { 0.0 } else { 0.5 * (1.0 - a.powi(k)) };
            assert!((m.xi_des_rate - expect).abs() < 1e-12, "k = {k}");
        }
    }

    #[test]
    fn the_roll_derivative_of_the_error_feeds_the_command_rate_forward() {
        let p = MomentParams {
            roll_derivative_of_error: true,
            ..params()
        };
        let at = |xi_des: f64, h| MomentInputs {
            xi: 0.0,
            xi_des,
            xi_rate: 0.0,
            beta: 0.0,
            h,
            roll_saturated: false,
            yaw_saturated: false,
        };
        let (mut with, mut without) = (MomentState::default(), MomentState::default());
        // A command ramping at 0.5 rad/s, sampled every 10 ms.
        for k in 0..3 {
            let h = (k > 0).then_some(0.01);
            let xi_des = 0.005 * k as f64;
            let m = with.update(&p, &at(xi_des, h));
            let m0 = without.update(&params(), &at(xi_des, h));
            // e = -xi_des; de/dt = -0.5 rad/s once two samples are known.
            let rate = if k == 0 { 0.0 } else { -0.5 };
            assert!(
                (m.x + 630_254.0 * (-xi_des + rate)).abs() < 1e-6,
                "k = {k}: {}",
                m.x
            );
            assert!((m0.x - 630_254.0 * xi_des).abs() < 1e-6);
        }
    }

    #[test]
    fn starboard_too_high_asks_for_a_starboard_down_moment() {
        let mut s = MomentState::default();
        let m = s.update(
            &params(),
            &MomentInputs {
                xi: 0.1,
                xi_des: 0.0,
                xi_rate: 0.02,
                beta: 0.0,
                h: None,
                roll_saturated: false,
                yaw_saturated: false,
            },
        );
        assert!((m.x + 630_254.0 * 0.12).abs() < 1e-6 && m.y == 0.0 && m.z == 0.0);
    }

    #[test]
    fn side_slip_from_port_asks_for_nose_to_port() {
        let mut s = MomentState::default();
        let i = MomentInputs {
            xi: 0.0,
            xi_des: 0.0,
            xi_rate: 0.0,
            beta: 0.05,
            h: None,
            roll_saturated: false,
            yaw_saturated: false,
        };
        let m = s.update(&params(), &i);
        assert!((m.z - 5_729.6 * 0.05).abs() < 1e-9 && m.x == 0.0);
    }
}
