//! Level 1, path following (paper eq. 14-17).
//!
//! The target path `Gamma(s)`, its path variable `s` in [0, 1) and the
//! search for `s*` (eq. 16) are the contract's, [`kite_interface::path`]
//! (the same code measures any controller in kitesim); this level adds:
//!
//! - `p_perp` (eq. 14): unit vector in the tangent plane at `x` towards
//!   `Gamma(s*)`; `p_par` (eq. 15): unit tangent `dGamma/ds` at `s*`.
//! - `v_des` (eq. 17): `(1 - w) p_par + w p_perp` with
//!   `w = min(alpha(s*), alpha_0) / alpha_0`; its velocity angle
//!   `gamma(v_des)` (eq. 18) is the output of this level.

use crate::geometry::{SphereFrame, V3};
use fmi_export::Variables;
use kite_interface::path::{self, Search};
pub use kite_interface::path::{Lemniscate, PathJet};
use serde::{Deserialize, Serialize};

/// Tuning of level 1 (parameters `path.*`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct PathParams {
    #[var(nested)]
    pub shape: Lemniscate,
    /// alpha_0 of eq. 17: angle from the path beyond which v_des points
    /// straight at it
    #[var(
        name = "alpha0",
        unit = "rad",
        default = 6f64.to_radians(),
        tunable,
        check = fmi_export::checks::positive
    )]
    pub alpha0: f64,
    /// width in s of the local search for s* around the previous s*
    #[var(name = "search_window", unit = "1", default = 0.5, tunable, check = window)]
    pub search_window: f64,
    /// angle from the path above which a global search relocates s*
    #[var(name = "relocate_angle", unit = "rad", default = 10f64.to_radians(), tunable)]
    pub relocate_angle: f64,
}

fn window(w: f64) -> Result<(), String> {
    match w > 0.0 && w <= 1.0 {
        true => Ok(()),
        false => Err("must be in (0, 1]".into()),
    }
}

/// Result of level 1 at one position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathCommand {
    /// s*, in [0, 1).
    pub s: f64,
    /// alpha(s*), rad.
    pub angle_error: f64,
    /// Whether a global search set `s*`.
    pub relocated: bool,
    pub p_perp: V3,
    pub p_par: V3,
    /// Desired velocity direction of eq. 17 (not normalised).
    pub v_des: V3,
    /// gamma(v_des), rad.
    pub gamma_des: f64,
}

impl PathParams {
    /// The search for `s*` with this tuning (alpha_0 separates the
    /// branches in the global search).
    pub fn search(&self) -> Search {
        Search {
            window: self.search_window,
            relocate_angle: self.relocate_angle,
            branch_angle: self.alpha0,
        }
    }
}

/// `s*` of eq. 16 and whether the global search set it
/// ([`kite_interface::path::closest_point`] with this tuning).
pub fn closest_point(p: &PathParams, x: &V3, velocity: &V3, last: Option<f64>) -> (f64, f64, bool) {
    path::closest_point(&p.shape, &p.search(), x, velocity, last)
}

/// Level 1 at position `x` and velocity `velocity` (ground frame) given the
/// previous `s*`.
pub fn follow(
    p: &PathParams,
    x: &V3,
    velocity: &V3,
    frame: &SphereFrame,
    last: Option<f64>,
) -> PathCommand {
    let (s, angle_error, relocated) = closest_point(p, x, velocity, last);
    let r = frame.radius;
    let gamma = p.shape.jet(s);
    let p_par = gamma.dg.normalize();
    let towards = frame.tangential(&(r * gamma.g - x));
    // On the path the perpendicular direction is undefined, and its weight
    // in eq. 17 is zero anyway.
    let p_perp = if towards.norm() > 1e-9 * r {
        towards.normalize()
    } else {
        p_par
    };
    let w = angle_error.min(p.alpha0) / p.alpha0;
    let v_des = (1.0 - w) * p_par + w * p_perp;
    PathCommand {
        s,
        angle_error,
        relocated,
        p_perp,
        p_par,
        v_des,
        gamma_des: frame.velocity_angle(&v_des),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(phi0: f64) -> PathParams {
        PathParams {
            shape: Lemniscate {
                a: 0.8,
                b: 1.6,
                mean_elevation: phi0,
                mean_azimuth: 0.1,
            },
            alpha0: 6f64.to_radians(),
            search_window: 0.5,
            relocate_angle: 10f64.to_radians(),
        }
    }

    #[test]
    fn on_the_path_v_des_is_the_tangent() {
        let p = params(0.3);
        let s0 = 0.1;
        let x = p.shape.point(s0, 125.0);
        let f = SphereFrame::at(&x).unwrap();
        let c = follow(&p, &x, &V3::zeros(), &f, Some(s0));
        assert!(c.angle_error < 1e-6);
        let t = p.shape.tangent(s0, 125.0).normalize();
        assert!((c.v_des.normalize() - t).norm() < 1e-4);
        assert!((c.gamma_des - f.velocity_angle(&t)).abs() < 1e-4);
    }

    #[test]
    fn far_off_the_path_v_des_points_at_the_closest_point() {
        let p = params(0.3);
        // 20 deg above the crossing point: farther than alpha_0 from
        // everything, so v_des = p_perp: straight towards Gamma(s*).
        let x = 125.0 * SphereFrame::from_angles(1.0, 0.1, 0.3 + 0.35).u_r;
        let f = SphereFrame::at(&x).unwrap();
        let c = follow(&p, &x, &V3::zeros(), &f, None);
        assert!(c.angle_error > p.alpha0);
        assert!((c.v_des - c.p_perp).norm() < 1e-12);
        let towards = f.tangential(&(p.shape.point(c.s, 125.0) - x)).normalize();
        assert!((c.p_perp - towards).norm() < 1e-12);
        // Gamma(s*) lies below: the desired course points south-ish.
        assert!(c.gamma_des < 0.0);
    }

    #[test]
    fn halfway_inside_alpha0_the_weights_are_equal() {
        let p = params(0.3);
        let s0 = 0.4;
        let g = p.shape.direction(s0);
        let n = g.cross(&p.shape.tangent(s0, 1.0).normalize());
        let x = 125.0 * (g + (0.5 * p.alpha0).tan() * n).normalize();
        let f = SphereFrame::at(&x).unwrap();
        let c = follow(&p, &x, &V3::zeros(), &f, Some(s0));
        assert!((c.angle_error - 0.5 * p.alpha0).abs() < 1e-6);
        assert!((c.v_des - 0.5 * (c.p_par + c.p_perp)).norm() < 1e-6);
    }
}
