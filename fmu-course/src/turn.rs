//! The turn law: from the course error to the tangent roll that flies it.
//!
//! The kite is asked for a path curvature, the path's own plus a
//! correction that removes the course error over `l_chi` metres of flight:
//!
//! ```text
//! kappa_des = kappa_path + wrap(gamma_ref - gamma) / l_chi          (1/m)
//! a_des     = v_t^2 kappa_des                                        (m/s^2, > 0 left)
//! ```
//!
//! (`v_t`, the kite's speed in the tangent plane), with `kappa_des`
//! limited to `1 / r_min`, the tightest turn the kite flies. Written as a curvature
//! the law is the same at every speed: the kite flies the same track in
//! space whatever the flow, which is what the schedule on dynamic pressure
//! keeps for the inner loops ([`crate::schedule`]).
//!
//! The lateral force comes from tilting the lift out of the radial
//! plane: the tangent roll `xi` (eq. 19 of the paper, > 0 turns left)
//! gives `L sin xi` across the track, so the turn is inverted as in the
//! cascaded AWE controllers (Rapp et al. 2019; Jehle & Schmehl 2014,
//! where the course rate is inverted for the steering input):
//!
//! ```text
//! xi_des = asin(clamp(m a_des / L, -sin xi_max, sin xi_max))
//! ```
//!
//! with `L` the hydrodynamic force normal to the apparent flow, from the
//! allocation's surface model at the current apparent flow (so it grows
//! with q and with the angle of attack the spooling mode sets), `m` the
//! kite's mass (neutrally buoyant: no weight to hold). The buoyant kite
//! turns with little roll: at 5.5 m/s and L = 60 kN, a lobe end of 6.8 m
//! needs 4 deg.

use fmi_export::Variables;
use fmu_controller::geometry::wrap_pi;
use serde::{Deserialize, Serialize};

/// Tuning of the guidance and the turn law (parameters `guidance.*`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct TurnParams {
    /// Delta of the line-of-sight law: cross-track distance at which the course reference is 45 deg off the path's
    #[var(name = "lookahead", unit = "m", default = 8.0, tunable, check = fmi_export::checks::positive)]
    pub lookahead: f64,
    /// l_chi: distance of flight over which a course error is turned out
    #[var(name = "turn_length", unit = "m", default = 10.0, tunable, check = fmi_export::checks::positive)]
    pub turn_length: f64,
    /// r_min: radius of the tightest turn asked for (the curvature demand is limited to 1/r_min)
    #[var(name = "min_turn_radius", unit = "m", default = 4.0, tunable, check = fmi_export::checks::positive)]
    pub min_turn_radius: f64,
    /// largest |xi_des|, the tangent roll of the tightest turn asked for
    #[var(name = "xi_max", unit = "rad", default = 20f64.to_radians(), tunable, check = fmi_export::checks::positive)]
    pub xi_max: f64,
}

/// What the turn law asks for at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turn {
    /// Desired lateral acceleration, m/s^2 (> 0 left).
    pub accel: f64,
    /// Desired course rate relative to the sphere, `a_des / v_t`, rad/s.
    pub rate: f64,
    /// Desired tangent roll, rad.
    pub xi_des: f64,
}

/// The turn law at course `gamma`, reference `gamma_ref`, path curvature
/// `curvature` (1/m), tangential speed `v_t` (m/s), lift `lift` (N) and
/// mass `mass` (kg). Without lift (or speed) it asks for no roll.
pub fn turn(
    p: &TurnParams,
    gamma: f64,
    gamma_ref: f64,
    curvature: f64,
    v_t: f64,
    lift: f64,
    mass: f64,
) -> Turn {
    let limit = 1.0 / p.min_turn_radius;
    let kappa = (curvature + wrap_pi(gamma_ref - gamma) / p.turn_length).clamp(-limit, limit);
    let accel = v_t * v_t * kappa;
    let limit = p.xi_max.min(std::f64::consts::FRAC_PI_2).sin();
    let xi_des = if lift > 0.0 && lift.is_finite() {
        (mass * accel / lift).clamp(-limit, limit).asin()
    } else {
        0.0
    };
    Turn {
        accel,
        rate: if v_t > 0.0 { accel / v_t } else { 0.0 },
        xi_des,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> TurnParams {
        TurnParams {
            lookahead: 8.0,
            turn_length: 10.0,
            min_turn_radius: 6.5,
            xi_max: 20f64.to_radians(),
        }
    }

    #[test]
    fn on_course_the_path_curvature_is_flown_with_the_lift_tilted() {
        // A turn tighter than r_min is flown at r_min.
        let tight = turn(&p(), 0.3, 0.3, 1.0 / 2.7, 5.5, 60e3, 945.35);
        assert!((tight.accel - 5.5 * 5.5 / 6.5).abs() < 1e-12);
        // The 6.8 m lobe end at 5.5 m/s with 60 kN of lift: 4.0 deg.
        let t = turn(&p(), 0.3, 0.3, 1.0 / 6.8, 5.5, 60e3, 945.35);
        assert!((t.accel - 5.5 * 5.5 / 6.8).abs() < 1e-12);
        assert!(
            (t.xi_des.to_degrees() - 4.0).abs() < 0.1,
            "{}",
            t.xi_des.to_degrees()
        );
        // The other lobe: the mirror image.
        let u = turn(&p(), 0.3, 0.3, -1.0 / 6.8, 5.5, 60e3, 945.35);
        assert_eq!(u.xi_des, -t.xi_des);
    }

    #[test]
    fn the_same_track_at_every_speed() {
        // Twice the speed, four times the lift (q): the same roll.
        let a = turn(&p(), 0.0, 0.4, 0.02, 5.0, 50e3, 945.35);
        let b = turn(&p(), 0.0, 0.4, 0.02, 10.0, 200e3, 945.35);
        assert!((a.xi_des - b.xi_des).abs() < 1e-15);
        assert!((b.rate - 2.0 * a.rate).abs() < 1e-12);
    }

    #[test]
    fn course_errors_turn_the_short_way_and_the_roll_is_limited() {
        // Reference just across the +-pi seam, to the left.
        let t = turn(&p(), 3.1, -3.1, 0.0, 6.0, 60e3, 945.35);
        assert!(t.accel > 0.0 && t.xi_des > 0.0);
        let big = turn(&p(), 0.0, -2.0, 0.0, 6.0, 1e3, 945.35);
        assert!((big.xi_des + p().xi_max).abs() < 1e-12);
        assert_eq!(turn(&p(), 0.0, 1.0, 0.0, 6.0, 0.0, 945.35).xi_des, 0.0);
        assert_eq!(turn(&p(), 0.0, 1.0, 0.0, 0.0, 6e4, 945.35).rate, 0.0);
    }
}
