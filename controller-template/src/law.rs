//! The control law: THE FILE TO EDIT. [`Law::sample`] maps the inputs at
//! one communication point to the commands at that point, given the
//! memory of the previous samples.
//!
//! The template's law, in four lines:
//! 1. path following: the closest path point `s*` (the contract's search,
//!    [`kite_interface::path::closest_point`]), and a
//!    desired direction that blends the path's tangent with the direction
//!    towards it (all towards it beyond `track.distance` from the path);
//! 2. course to bank: a tangent-roll set-point proportional to the course
//!    error (the velocity angle on the sphere, from local east towards
//!    local north), saturated;
//! 3. surfaces: aileron from a PD law on the tangent-roll error, rudder
//!    against the side-slip, both scaled by `(roll.ref_speed / speed)^2`
//!    since a surface's moment grows with the dynamic pressure;
//! 4. winch: reel out at `spool.speed_fraction` of the flow speed through
//!    the fast middle of the figure-8, where the tension is high, and reel
//!    in at the same speed in a window around each lobe end with the
//!    elevator down (less lift, less tension), plus a weak pull of the
//!    tether length towards `spool.mean_length`; at the end of each lap
//!    the window grows if the tether came back long and shrinks if short,
//!    so that reeling out and in cancel over a lap.
//!
//! Signs (docs/INTERFACE.md): body x aft, y starboard, z up; the tangent
//! roll `xi > 0` when the starboard wing points away from the winch, which
//! tilts the lift to port and turns the kite to port (its velocity angle
//! grows); aileron > 0 rolls the starboard wing up (raises `xi`); rudder
//! > 0 swings the nose to port, into a flow from port (`beta > 0`).

use fmi_export::checks::positive;
use fmi_export::Variables;
use kite_interface::attitude::body_to_ground;
use kite_interface::controller::{Commands, ContractParams, Inputs};
use kite_interface::path::{closest_point, Search};
use kite_interface::sphere::V3;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The template's own tuning (its parameters; a scenario sets them under
/// `[tuning.TemplateController]`).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct Tuning {
    /// distance from the path beyond which the desired direction points straight at it (13.1 m: the stock controller's 6 deg at 125 m)
    #[var(name = "track.distance", unit = "m", default = 13.1, tunable, check = positive)]
    pub distance: f64,
    /// tangent-roll set-point per rad of course error
    #[var(name = "roll.k_course", unit = "1", default = 0.4, tunable)]
    pub k_course: f64,
    /// largest tangent-roll set-point, either way
    #[var(name = "roll.xi_max", unit = "rad", default = 20f64.to_radians(), tunable, check = positive)]
    pub xi_max: f64,
    /// aileron per rad of tangent-roll error at roll.ref_speed
    #[var(name = "roll.kp", unit = "1", default = 3.0, tunable)]
    pub kp: f64,
    /// aileron per rad/s of tangent-roll rate at roll.ref_speed
    #[var(name = "roll.kd", unit = "s", default = 1.5, tunable)]
    pub kd: f64,
    /// rudder per rad of side-slip at roll.ref_speed
    #[var(name = "yaw.k_beta", unit = "1", default = 0.58, tunable)]
    pub k_beta: f64,
    /// kite speed at which the surface gains hold as given
    #[var(name = "roll.ref_speed", unit = "m/s", default = 7.0, check = positive)]
    pub ref_speed: f64,
    /// largest deflection commanded, every surface (the reference kite's limit)
    #[var(name = "surface_limit", unit = "rad", default = 30f64.to_radians(), check = positive)]
    pub surface_limit: f64,
    /// winch speed / flow speed at the kite, reeling out or in (1/3: the classic optimum of reel-out)
    #[var(name = "spool.speed_fraction", unit = "1", default = 1.0 / 3.0, tunable)]
    pub speed_fraction: f64,
    /// half-width in s of the reel-in window around each lobe end (s = 0.25, 0.75) in the first lap
    #[var(name = "spool.window", unit = "1", default = 0.125, tunable, check = window)]
    pub window: f64,
    /// change of the window at the end of a lap per metre of tether length above spool.mean_length, 1/m
    #[var(name = "spool.window_gain", default = 0.002, tunable)]
    pub window_gain: f64,
    /// winch speed per metre of tether length away from spool.mean_length, 1/s
    #[var(name = "spool.length_gain", default = 0.02, tunable)]
    pub length_gain: f64,
    /// elevator while reeling out (high angle of attack)
    #[var(name = "spool.elevator_out", unit = "rad", default = 0.0, tunable)]
    pub elevator_out: f64,
    /// elevator while reeling in (nose down: low angle of attack, low tension)
    #[var(name = "spool.elevator_in", unit = "rad", default = 23f64.to_radians(), tunable)]
    pub elevator_in: f64,
}

fn window(w: f64) -> Result<(), String> {
    match (0.0..=0.25).contains(&w) {
        true => Ok(()),
        false => Err("must be in [0, 0.25]".into()),
    }
}

/// What the law reads at one sample: the contract's inputs and the
/// template's one extra input (another plant output, by its name).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct LawInputs {
    #[var(nested)]
    pub contract: Inputs,
    /// flow speed at the centre of mass
    #[var(name = "kite.flow_speed", unit = "m/s", default = 1.43)]
    pub flow_speed: f64,
}

/// Diagnostics: outputs besides the commands (`path.s` and `path.lap` are
/// what kitesim counts laps by).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct Diagnostics {
    /// path variable s* of the closest path point, in [0, 1)
    #[var(name = "path.s", unit = "1")]
    pub s: f64,
    /// laps completed (forward crossings of s = 0)
    #[var(name = "path.lap")]
    pub lap: i32,
    /// angle between the kite and the closest path point, seen from the winch
    #[var(name = "path.angle_error", unit = "rad")]
    pub angle_error: f64,
    /// tangent roll angle, > 0: starboard wing away from the winch
    #[var(name = "roll.xi", unit = "rad")]
    pub xi: f64,
    /// tangent roll set-point
    #[var(name = "roll.xi_des", unit = "rad")]
    pub xi_des: f64,
    /// +1 reeling out, -1 reeling in, 0 holding (no path to follow)
    #[var(name = "spool.mode")]
    pub mode: i32,
}

/// Memory from sample to sample (part of the FMU state).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Law {
    /// s* at the last sample, for the local search and the lap count.
    last_s: Option<f64>,
    laps: i32,
    /// The kite has flown through s = 0.5 since the last lap was counted
    /// (a kite wavering about s = 0 counts one lap).
    halfway: bool,
    /// The reel-in window of this lap (`None`: `spool.window`).
    window: Option<f64>,
}

impl Law {
    /// The commands and diagnostics for inputs `i`; updates the memory
    /// (the FMU calls it on a copy and keeps the copy at the step).
    pub fn sample(
        &mut self,
        c: &ContractParams,
        t: &Tuning,
        i: &LawInputs,
    ) -> Result<(Commands, Diagnostics), String> {
        let x = V3::from(i.contract.position);
        let v = V3::from(i.contract.velocity);
        let r = x.norm();
        let centre = c.path.direction(0.0);
        let usable = i.contract.tether_length > 0.0 && r > 1e-3 && x.dot(&centre) > 0.0;
        if !usable {
            // No path to follow (a master's zeros before the first real
            // input, or the kite behind the winch): hold.
            return Ok(self.hold(t));
        }
        let u_r = x / r;
        let (azimuth, elevation) = (x.y.atan2(x.x), (x.z / r).asin());
        let u_east = V3::new(-azimuth.sin(), azimuth.cos(), 0.0);
        let u_north = V3::new(
            -azimuth.cos() * elevation.sin(),
            -azimuth.sin() * elevation.sin(),
            elevation.cos(),
        );

        // 1. Path following.
        let (s, angle, _) = closest_point(&c.path, &Search::default(), &x, &v, self.last_s);
        let window = *self.window.get_or_insert(t.window);
        self.halfway |= (0.4..0.6).contains(&s);
        if let Some(last) = self.last_s {
            // A forward crossing of s = 0 ends a lap: widen the reel-in
            // window if the lap left the tether long, narrow it if short,
            // so that reeling in and out cancel over a lap.
            if last > 0.75 && s < 0.25 && self.halfway {
                self.laps += 1;
                self.halfway = false;
                let long = i.contract.tether_length - c.mean_length;
                self.window = Some((window + t.window_gain * long).clamp(0.0, 0.25));
            }
        }
        self.last_s = Some(s);
        let along = c.path.tangent(s, 1.0).normalize();
        let towards = c.path.point(s, r) - x;
        let towards = towards - u_r * towards.dot(&u_r);
        let w = (angle * r / t.distance).min(1.0);
        let desired = match towards.try_normalize(1e-9) {
            Some(perp) => (1.0 - w) * along + w * perp,
            None => along,
        };

        // 2. Course error to tangent-roll set-point.
        let course = |d: &V3| d.dot(&u_north).atan2(d.dot(&u_east));
        let error = (course(&desired) - course(&v) + PI).rem_euclid(2.0 * PI) - PI;
        let xi_des = (t.k_course * error).clamp(-t.xi_max, t.xi_max);

        // 3. Surfaces: tangent roll xi = asin(y_k . u_r) and its rate from
        // the body rates (d y_k/dt = omega x y_k) and the kite's motion.
        let rot = body_to_ground(i.contract.euler);
        let y_k = rot * V3::y();
        let omega = rot * V3::from(i.contract.rates);
        let sin_xi = y_k.dot(&u_r).clamp(-1.0, 1.0);
        let xi = sin_xi.asin();
        let du_r = (v - u_r * v.dot(&u_r)) / r;
        let xi_rate = (omega.cross(&y_k).dot(&u_r) + y_k.dot(&du_r))
            / (1.0 - sin_xi * sin_xi).sqrt().max(1e-6);
        let speed = v.norm().max(0.5 * t.ref_speed);
        let scale = (t.ref_speed / speed).powi(2);
        let limit = |d: f64| d.clamp(-t.surface_limit, t.surface_limit);
        let beta = i.contract.beta;
        let aileron = limit(scale * (-t.kp * (xi - xi_des) - t.kd * xi_rate));
        let rudder = limit(scale * t.k_beta * beta);

        // 4. Winch: reel in around the lobe ends (s = 0.25, 0.75).
        let lobe_end = (s - 0.25).abs() < window || (s - 0.75).abs() < window;
        let (sign, elevator) = match lobe_end {
            true => (-1.0, t.elevator_in),
            false => (1.0, t.elevator_out),
        };
        let pull = t.length_gain * (c.mean_length - i.contract.tether_length);
        let winch = sign * t.speed_fraction * i.flow_speed.max(0.0) + pull;
        Ok((
            Commands {
                aileron,
                elevator: limit(elevator),
                rudder,
                winch_speed: if sign > 0.0 {
                    winch.max(0.0)
                } else {
                    winch.min(0.0)
                },
            },
            Diagnostics {
                s,
                lap: self.laps,
                angle_error: angle,
                xi,
                xi_des,
                mode: sign as i32,
            },
        ))
    }

    /// Neutral surfaces, reel-out elevator, winch held; the memory is kept.
    fn hold(&self, t: &Tuning) -> (Commands, Diagnostics) {
        (
            Commands {
                elevator: t.elevator_out,
                ..Commands::default()
            },
            Diagnostics {
                s: self.last_s.unwrap_or(0.0),
                lap: self.laps,
                ..Diagnostics::default()
            },
        )
    }
}
