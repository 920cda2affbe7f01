//! Level 2, tangent roll (paper eq. 18-20).
//!
//! The tangent roll angle `xi` (eq. 19) is the angle between the kite's
//! starboard axis `y_k` and the tangent plane of the sphere at the kite:
//! `tan xi = y_k . (u_lambda x u_phi) / sqrt((y_k . u_phi)^2 + (y_k . u_lambda)^2)`,
//! i.e. `xi > 0` when the starboard wing points away from the winch.
//!
//! Sign convention (ours, stated once): with the lift pointing outward
//! (a kite flying cross-current), `xi > 0` tilts the lift towards the port
//! side, so the kite turns to port and its velocity angle `gamma` (eq. 18,
//! measured from local east towards local north) increases. The saturated
//! proportional law of eq. 20 is therefore written
//! `xi_des = clamp(k_gamma * wrap(gamma(v_des) - gamma(v)), xi_min, xi_max)`:
//! a kite whose course lies clockwise of the desired one banks to port. The
//! paper prints the difference the other way round; with its (unstated)
//! orientation of `xi` both describe the same negative feedback.

use crate::geometry::{wrap_pi, SphereFrame, V3};
use fmi_export::params::Scope;
use fmi_export::Variables;
use serde::{Deserialize, Serialize};

/// Tuning of level 2 (parameters `roll.*`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
#[vars(validate = RollParams::ordered)]
pub struct RollParams {
    /// k_gamma of eq. 20, rad of tangent roll per rad of course error
    #[var(name = "k_gamma", unit = "1", default = 0.2, tunable)]
    pub k_gamma: f64,
    /// lower limit of xi_des (eq. 20)
    #[var(name = "xi_min", unit = "rad", default = (-20f64).to_radians(), tunable)]
    pub xi_min: f64,
    /// upper limit of xi_des (eq. 20)
    #[var(name = "xi_max", unit = "rad", default = 20f64.to_radians(), tunable)]
    pub xi_max: f64,
}

impl RollParams {
    fn ordered(&self, s: &Scope) -> Result<(), String> {
        match self.xi_min <= self.xi_max {
            true => Ok(()),
            false => Err(format!(
                "{} = {}: must be <= {}",
                s.name(Self::XI_MIN),
                self.xi_min,
                s.name(Self::XI_MAX)
            )),
        }
    }
}

/// Tangent roll angle xi of eq. 19, rad.
pub fn tangent_roll(frame: &SphereFrame, y_k: &V3) -> f64 {
    let out = y_k.dot(&frame.u_lambda.cross(&frame.u_phi));
    out.atan2(y_k.dot(&frame.u_phi).hypot(y_k.dot(&frame.u_lambda)))
}

/// Time derivative of xi from the kite's state (no differencing, so no
/// sampling delay): `xi = asin(y_k . u_r)` with `dy_k/dt = omega x y_k`
/// (omega: angular velocity, ground axes) and `du_r/dt` = tangential
/// velocity / |x|.
pub fn tangent_roll_rate(frame: &SphereFrame, y_k: &V3, omega: &V3, velocity: &V3) -> f64 {
    let dy = omega.cross(y_k);
    let du_r = frame.tangential(velocity) / frame.radius;
    let s = y_k.dot(&frame.u_r);
    let c = (1.0 - s * s).max(0.0).sqrt();
    if c < 1e-9 {
        return 0.0;
    }
    (dy.dot(&frame.u_r) + y_k.dot(&du_r)) / c
}

/// xi_des of eq. 20 from the actual and the desired velocity angle.
pub fn desired_tangent_roll(p: &RollParams, gamma: f64, gamma_des: f64) -> f64 {
    (p.k_gamma * wrap_pi(gamma_des - gamma)).clamp(p.xi_min, p.xi_max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use kite_interface::attitude::body_to_ground;
    use nalgebra::{Rotation3, Unit};

    #[test]
    fn xi_of_a_kite_banked_about_its_course() {
        // Kite at (lambda, phi) = (0.2, 0.3), nose along local east, lift
        // outward, then rolled by 15 deg about its (aft) x axis, which
        // raises the starboard wing: xi = +15 deg.
        let f = SphereFrame::from_angles(125.0, 0.2, 0.3);
        let x_aft = -f.u_lambda;
        let z_up = f.u_r;
        let y_stbd = z_up.cross(&x_aft);
        let roll = Rotation3::from_axis_angle(&Unit::new_normalize(x_aft), 15f64.to_radians());
        let xi = tangent_roll(&f, &(roll * y_stbd));
        assert!((xi - 15f64.to_radians()).abs() < 1e-12, "{xi}");
        // eq. 19 equals asin(y_k . u_r).
        let y = roll * y_stbd;
        assert!((xi - y.dot(&f.u_r).asin()).abs() < 1e-12);
    }

    #[test]
    fn xi_from_euler_angles_at_the_identity_attitude() {
        // Identity attitude: body y = ground y. At azimuth 0 the ground y is
        // local east (in the tangent plane): xi = 0; at azimuth 90 deg it is
        // radial: xi = 90 deg.
        let y = body_to_ground([0.0; 3]) * V3::y();
        assert!(tangent_roll(&SphereFrame::from_angles(1.0, 0.0, 0.4), &y).abs() < 1e-15);
        let f = SphereFrame::from_angles(1.0, std::f64::consts::FRAC_PI_2, 0.0);
        assert!((tangent_roll(&f, &y) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn xi_rate_matches_a_finite_difference() {
        let x0 = V3::new(110.0, 20.0, 50.0);
        let v = V3::new(0.5, -6.0, 3.0);
        let omega = V3::new(0.3, -0.2, 0.5);
        let r0 = Rotation3::from_euler_angles(0.4, -0.3, 1.2);
        let xi_at = |t: f64| {
            let r = Rotation3::new(omega * t) * r0;
            let f = SphereFrame::at(&(x0 + v * t)).unwrap();
            tangent_roll(&f, &(r * V3::y()))
        };
        let e = 1e-6;
        let fd = (xi_at(e) - xi_at(-e)) / (2.0 * e);
        let f = SphereFrame::at(&x0).unwrap();
        let rate = tangent_roll_rate(&f, &(r0 * V3::y()), &omega, &v);
        assert!((rate - fd).abs() < 1e-7, "{rate} vs {fd}");
    }

    #[test]
    fn xi_des_is_saturated_proportional() {
        let p = RollParams {
            k_gamma: 0.2,
            xi_min: -20f64.to_radians(),
            xi_max: 20f64.to_radians(),
        };
        assert!((desired_tangent_roll(&p, 0.1, 0.6) - 0.1).abs() < 1e-15);
        assert!((desired_tangent_roll(&p, 0.6, 0.1) + 0.1).abs() < 1e-15);
        assert_eq!(desired_tangent_roll(&p, 0.0, 3.0), p.xi_max);
        // Across the +-pi seam the shorter way round counts.
        let d = desired_tangent_roll(&p, 3.1, -3.1);
        assert!((d - 0.2 * (2.0 * std::f64::consts::PI - 6.2)).abs() < 1e-12);
    }
}
