//! Roll and yaw: the moments that fly the turn law's tangent roll and turn
//! rate, their gains scheduled on dynamic pressure ([`crate::schedule`]).
//!
//! Body frame of the vehicle model (x aft, y starboard, z up); `M_x > 0`
//! lifts the starboard wing (raises `xi`), `M_z > 0` swings the nose to
//! port (left).
//!
//! ```text
//! M_x = -( kp_xi Sq e + kd_xi Sv de/dt ),   e = xi - xi_des
//! M_z =   kp_beta Sq beta + kd_r Sv (r_des - omega . u_r)
//! ```
//!
//! `Sq = q / q_ref`, `Sv = v / v_ref`. The roll derivative is the error's,
//! `d xi/dt` from the body rates (no differencing delay) less the
//! backward difference of `xi_des` through a first-order filter
//! (`roll.command_rate_tau`), the sum through the filter `roll.tau`: sampled
//! every 10 ms the derivative gain needs that filter (the stock
//! controller's study: without it, `kd h / Ixx` near 1 and more). The yaw
//! loop holds the side-slip at zero (the allocation cancels the kite's own
//! static yaw moment, so `kp_beta` is the whole stiffness) and damps the
//! nose's turn rate about the outward normal towards the turn law's
//! `r_des = a_des / v_t`: the nose is turned with the track instead of
//! being dragged round by the side-slip, which is what skids the kite at
//! the lobe ends.

use crate::schedule::Scale;
use fmi_export::Variables;
use fmu_controller::geometry::V3;
use serde::{Deserialize, Serialize};

/// Gains at the reference speed (parameters `roll.*`, `yaw.*`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct AttitudeParams {
    /// kp_xi: roll moment per rad of tangent-roll error at the reference speed (times q/q_ref)
    #[var(name = "roll.kp", unit = "N.m", default = 1.0e6, tunable)]
    pub roll_kp: f64,
    /// kd_xi: roll moment per rad/s of tangent-roll error rate at the reference speed, N m s (times v/v_ref)
    #[var(name = "roll.kd", default = 3.0e5, tunable)]
    pub roll_kd: f64,
    /// time constant of the filter on the roll derivative
    #[var(name = "roll.tau", unit = "s", default = 0.05, tunable, check = fmi_export::checks::non_negative)]
    pub roll_tau: f64,
    /// time constant of the filter on d xi_des/dt
    #[var(name = "roll.command_rate_tau", unit = "s", default = 0.2, tunable, check = fmi_export::checks::non_negative)]
    pub command_rate_tau: f64,
    /// kp_beta: yaw moment per rad of side-slip at the reference speed (times q/q_ref)
    #[var(name = "yaw.kp", unit = "N.m", default = 1.0e5, tunable)]
    pub yaw_kp: f64,
    /// kd_r: yaw moment per rad/s of turn-rate error at the reference speed, N m s (times v/v_ref)
    #[var(name = "yaw.kd", default = 4.0e5, tunable)]
    pub yaw_kd: f64,
}

/// Memory of the roll loop.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AttitudeState {
    last_xi_des: Option<f64>,
    /// Filtered `d xi_des/dt`, rad/s.
    xi_des_rate: f64,
    /// Filtered `de/dt`, rad/s.
    error_rate: Option<f64>,
}

/// What the loops read at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeInputs {
    pub xi: f64,
    pub xi_des: f64,
    /// `d xi/dt` from the body rates, rad/s.
    pub xi_rate: f64,
    pub beta: f64,
    /// Turn rate of the body about the outward normal, rad/s.
    pub turn_rate: f64,
    /// The turn law's `r_des`, rad/s.
    pub turn_rate_des: f64,
    /// Time since the previous sample (`None` at the first).
    pub h: Option<f64>,
}

/// First-order low-pass factor `exp(-h / tau)` (0: no filter).
fn decay(h: f64, tau: f64) -> f64 {
    if tau > 0.0 {
        (-h / tau).exp()
    } else {
        0.0
    }
}

impl AttitudeState {
    /// Desired moment about the CM, body frame, N m (`y` component 0).
    pub fn update(&mut self, p: &AttitudeParams, s: &Scale, i: &AttitudeInputs) -> V3 {
        if let (Some(h), Some(last)) = (i.h, self.last_xi_des) {
            if h > 0.0 {
                let a = decay(h, p.command_rate_tau);
                self.xi_des_rate = a * self.xi_des_rate + (1.0 - a) * (i.xi_des - last) / h;
            }
        }
        self.last_xi_des = Some(i.xi_des);
        let raw = i.xi_rate - self.xi_des_rate;
        let rate = match (i.h, self.error_rate) {
            (Some(h), Some(prev)) if h > 0.0 => {
                let a = decay(h, p.roll_tau);
                a * prev + (1.0 - a) * raw
            }
            _ => raw,
        };
        self.error_rate = Some(rate);
        let e = i.xi - i.xi_des;
        let roll = -(p.roll_kp * s.q * e + p.roll_kd * s.v * rate);
        let yaw = p.yaw_kp * s.q * i.beta + p.yaw_kd * s.v * (i.turn_rate_des - i.turn_rate);
        V3::new(roll, 0.0, yaw)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> AttitudeParams {
        AttitudeParams {
            roll_kp: 1.0e6,
            roll_kd: 3.0e5,
            roll_tau: 0.0,
            command_rate_tau: 0.0,
            yaw_kp: 1.0e5,
            yaw_kd: 5.0e4,
        }
    }

    fn at(xi: f64, xi_des: f64, h: Option<f64>) -> AttitudeInputs {
        AttitudeInputs {
            xi,
            xi_des,
            xi_rate: 0.0,
            beta: 0.0,
            turn_rate: 0.0,
            turn_rate_des: 0.0,
            h,
        }
    }

    #[test]
    fn starboard_too_high_asks_for_starboard_down_scaled_with_q() {
        let unit = Scale {
            q: 1.0,
            v: 1.0,
            dynamic_pressure: 12_500.0,
        };
        let fast = Scale {
            q: 4.0,
            v: 2.0,
            dynamic_pressure: 50_000.0,
        };
        let m1 = AttitudeState::default().update(&p(), &unit, &at(0.1, 0.0, None));
        let m4 = AttitudeState::default().update(&p(), &fast, &at(0.1, 0.0, None));
        assert!((m1.x + 1.0e5).abs() < 1e-6 && m1.y == 0.0 && m1.z == 0.0);
        assert!((m4.x - 4.0 * m1.x).abs() < 1e-6);
    }

    #[test]
    fn the_derivative_feeds_the_command_rate_forward_and_scales_with_v() {
        let s = Scale {
            q: 1.0,
            v: 2.0,
            dynamic_pressure: 0.0,
        };
        let mut st = AttitudeState::default();
        st.update(&p(), &s, &at(0.0, 0.0, None));
        // xi_des ramps at 0.5 rad/s, xi stays: de/dt = -0.5 rad/s.
        let m = st.update(&p(), &s, &at(0.0, 0.005, Some(0.01)));
        let want = -(1.0e6 * -0.005 + 3.0e5 * 2.0 * -0.5);
        assert!((m.x - want).abs() < 1e-6, "{} vs {want}", m.x);
    }

    #[test]
    fn side_slip_from_port_and_a_late_turn_both_swing_the_nose_to_port() {
        let s = Scale {
            q: 1.0,
            v: 1.0,
            dynamic_pressure: 0.0,
        };
        let i = AttitudeInputs {
            beta: 0.05,
            ..at(0.0, 0.0, None)
        };
        let m = AttitudeState::default().update(&p(), &s, &i);
        assert!((m.z - 5.0e3).abs() < 1e-9 && m.x == 0.0);
        let late = AttitudeInputs {
            turn_rate_des: 0.4,
            turn_rate: 0.1,
            ..at(0.0, 0.0, None)
        };
        let m = AttitudeState::default().update(&p(), &s, &late);
        assert!((m.z - 5.0e4 * 0.3).abs() < 1e-9);
    }
}
