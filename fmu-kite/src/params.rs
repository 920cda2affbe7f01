//! Everything the plant needs besides its state: vehicle, tether, winch,
//! site and solver settings, validated with messages that name the FMU
//! parameter.

use kite_vehicle::Vehicle;
use serde::{Deserialize, Serialize};

/// Number of query points `query[1..=32]` (INTERFACE.md: K >= 16).
pub const N_QUERY: usize = 32;
/// Query points 6..=32 serve the tether links, so at most 27 links.
pub const MAX_LINKS: usize = N_QUERY - 5;

/// Lumped-mass tether (REFERENCE_KITE.md "Tether").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TetherParams {
    /// Number of links N (N = 1: one link from winch to kite, the authors' runs).
    pub links: usize,
    /// m.
    pub diameter: f64,
    /// Pa.
    pub youngs_modulus: f64,
    /// kg/m^3.
    pub density: f64,
    /// Normal drag coefficient of the cylinder.
    pub cd_normal: f64,
    /// zeta of `c = 2 zeta sqrt(k m_kite)`.
    pub damping_ratio: f64,
    /// Strain (elongation / rest length) of any link beyond which the tether
    /// counts as snapped: the step is discarded.
    pub max_strain: f64,
}

impl Default for TetherParams {
    fn default() -> Self {
        TetherParams {
            links: crate::DEFAULT_LINKS,
            diameter: 0.0144,
            youngs_modulus: 50e9,
            density: 1300.0,
            cd_normal: 0.5,
            damping_ratio: 0.75,
            // The reference gives no breaking load, and its EA (8.1 MN)
            // already puts the reference kite at about 3 % strain in
            // steady cross-current loops (250 kN); 10 % is far beyond any
            // regular flight and flags a snap or a numerical runaway.
            max_strain: 0.1,
        }
    }
}

impl TetherParams {
    /// Cross-section area, m^2.
    pub fn area(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * self.diameter * self.diameter
    }
}

/// Winch: first-order lag from the command to the spool speed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WinchParams {
    /// s.
    pub time_constant: f64,
    /// |command| is clipped to this, m/s; 0 = no limit.
    pub max_speed: f64,
    /// |d speed/dt| is clipped to this, m/s^2; 0 = no limit.
    pub max_accel: f64,
}

impl Default for WinchParams {
    fn default() -> Self {
        WinchParams {
            time_constant: 1.0,
            max_speed: 0.0,
            max_accel: 0.0,
        }
    }
}

/// Where the ground frame sits in the water column.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Site {
    /// Depth of the ground-frame origin (winch) below the sea surface, m:
    /// depth of a point = `origin_depth - z` (same definition and value as
    /// the flow FMU's `origin_depth`).
    pub origin_depth: f64,
    /// Depth of the seabed below the sea surface, m (>= origin_depth).
    pub water_depth: f64,
}

impl Default for Site {
    fn default() -> Self {
        // Seabed deployment: the winch sits on the seabed. 200 m is the
        // deepest level of the shipped CNAPS profiles.
        Site {
            origin_depth: 200.0,
            water_depth: 200.0,
        }
    }
}

/// Integration scheme inside a communication step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Method {
    /// Two-stage L-stable Rosenbrock-W method ROS2 (order 2), implicit in
    /// the tether links.
    Ros2 = 0,
    /// Classic explicit Runge-Kutta of order 4.
    Rk4 = 1,
    /// Linearly implicit Euler (order 1), implicit in the tether links.
    ImplicitEuler = 2,
}

impl Method {
    pub fn from_code(code: i32) -> Option<Method> {
        match code {
            0 => Some(Method::Ros2),
            1 => Some(Method::Rk4),
            2 => Some(Method::ImplicitEuler),
            _ => None,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Solver {
    pub method: Method,
    /// Largest internal step, s; a communication step is cut into equal
    /// sub-steps no longer than this.
    pub max_step: f64,
}

impl Default for Solver {
    fn default() -> Self {
        Solver {
            method: Method::Ros2,
            max_step: crate::DEFAULT_INTERNAL_STEP,
        }
    }
}

/// Initial condition (INTERFACE.md).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Initial {
    /// m.
    pub tether_length: f64,
    /// rad.
    pub elevation: f64,
    /// rad.
    pub azimuth: f64,
    /// m/s, along increasing azimuth.
    pub speed: f64,
}

impl Default for Initial {
    fn default() -> Self {
        Initial {
            tether_length: 125.0,
            elevation: 0.3,
            azimuth: 0.0,
            speed: 11.5 / 2.0 * 1.43,
        }
    }
}

/// All parameters of the plant.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub vehicle: Vehicle,
    pub tether: TetherParams,
    pub winch: WinchParams,
    pub site: Site,
    pub solver: Solver,
    pub init: Initial,
}

fn positive(name: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(format!("{name} = {v}: must be finite and > 0"))
    }
}

fn non_negative(name: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(format!("{name} = {v}: must be finite and >= 0"))
    }
}

impl Params {
    /// Check every number; the message names the FMU parameter.
    pub fn validate(&self) -> Result<(), String> {
        self.vehicle.validate().map_err(|e| e.0)?;
        let t = &self.tether;
        if !(1..=MAX_LINKS).contains(&t.links) {
            return Err(format!(
                "tether.links = {}: must be in 1..={MAX_LINKS}",
                t.links
            ));
        }
        positive("tether.diameter", t.diameter)?;
        positive("tether.youngs_modulus", t.youngs_modulus)?;
        positive("tether.density", t.density)?;
        non_negative("tether.cd_normal", t.cd_normal)?;
        non_negative("tether.damping_ratio", t.damping_ratio)?;
        positive("tether.max_strain", t.max_strain)?;
        positive("winch.time_constant", self.winch.time_constant)?;
        non_negative("winch.max_speed", self.winch.max_speed)?;
        non_negative("winch.max_accel", self.winch.max_accel)?;
        non_negative("site.origin_depth", self.site.origin_depth)?;
        if !(self.site.water_depth.is_finite() && self.site.water_depth >= self.site.origin_depth) {
            return Err(format!(
                "site.water_depth = {}: must be >= site.origin_depth = {}",
                self.site.water_depth, self.site.origin_depth
            ));
        }
        positive("solver.max_step", self.solver.max_step)?;
        positive("tether.initial_length", self.init.tether_length)?;
        for (name, v) in [
            ("init.elevation", self.init.elevation),
            ("init.azimuth", self.init.azimuth),
        ] {
            if !(v.is_finite() && v.abs() <= std::f64::consts::PI) {
                return Err(format!("{name} = {v}: must be finite, |value| <= pi"));
            }
        }
        non_negative("init.speed", self.init.speed)
    }
}
