//! Everything the plant needs besides its state: vehicle, tether, winch,
//! site and solver settings. Each FMU parameter is one field here (or in
//! `kite_interface::VehicleParams`): name, default, unit, range, checks
//! and description (its doc comment).

use fmi_export::checks::{non_negative, positive};
use fmi_export::params::{IntEnum, Scope};
use fmi_export::Variables;
use kite_interface::VehicleParams;
use kite_vehicle::Vehicle;
use serde::{Deserialize, Serialize};

pub use kite_interface::{MAX_LINKS, N_QUERY};

/// Lumped-mass tether (docs/REFERENCE_KITE.md "Tether").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct TetherParams {
    /// number of tether links N (query points 6..5+N are their midpoints)
    #[var(name = "tether.links", default = crate::DEFAULT_LINKS, min = 1, max = MAX_LINKS, check = links_in_range)]
    pub links: usize,
    /// tether diameter
    #[var(name = "tether.diameter", unit = "m", default = 0.0144, check = positive)]
    pub diameter: f64,
    /// Young's modulus
    #[var(name = "tether.youngs_modulus", unit = "Pa", default = 50e9, check = positive)]
    pub youngs_modulus: f64,
    /// tether material density
    #[var(name = "tether.density", unit = "kg/m3", default = 1300.0, check = positive)]
    pub density: f64,
    /// normal drag coefficient of a link
    #[var(name = "tether.cd_normal", unit = "1", default = 0.5, check = non_negative)]
    pub cd_normal: f64,
    /// zeta of c = 2 zeta sqrt(k m_kite), k = EA/L
    #[var(name = "tether.damping_ratio", unit = "1", default = 0.75, check = non_negative)]
    pub damping_ratio: f64,
    /// link strain beyond which the tether counts as snapped (fmi2Discard)
    // The reference gives no breaking load, and its EA (8.1 MN) already puts
    // the reference kite at about 3 % strain in steady cross-current loops
    // (250 kN); 10 % is far beyond any regular flight and flags a snap or a
    // numerical runaway.
    #[var(name = "tether.max_strain", unit = "1", default = 0.1, check = positive)]
    pub max_strain: f64,
    /// drag on a link: `crossflow` (0.5 rho Cd d l |v_n| v_n, the flow
    /// normal to the link) or `reference` (the reference code's
    /// 0.5 rho Cd d l |e x v| v along the flow, with a spurious axial part)
    // The cross-flow principle is what a cylinder feels (no axial pressure
    // drag); the reference form adds about 1.5 kN along the tether at the
    // default flight. The scenarios' [paper.plant] keep the reference form.
    #[var(name = "tether.drag_model", default = DragModel::Crossflow)]
    pub drag_model: DragModel,
    /// what a link's damper resists: `strain_rate` (dl/dt - L'/N, the link's
    /// elongation less the rest length the winch pays out) or
    /// `elongation_rate` (dl/dt, the reference code's form)
    // The reference form also damps the paying out itself: c L' (5.9 kN at
    // 0.5 m/s on the 125 m default tether) against the reel-out and for it
    // on the reel-in. The scenarios' [paper.plant] keep the reference form.
    #[var(name = "tether.damper", default = Damper::StrainRate)]
    pub damper: Damper,
}

fmi_export::string_enum! {
    /// The values of `tether.damper` (model/tether.rs has the equations).
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
    #[serde(rename_all = "snake_case")]
    pub enum Damper {
        StrainRate = "strain_rate",
        ElongationRate = "elongation_rate",
    }
}

fmi_export::string_enum! {
    /// The values of `tether.drag_model` (model/tether.rs has the equations).
    #[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
    #[serde(rename_all = "snake_case")]
    pub enum DragModel {
        Crossflow = "crossflow",
        Reference = "reference",
    }
}

impl TetherParams {
    /// Cross-section area, m^2.
    pub fn area(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * self.diameter * self.diameter
    }
}

/// Winch: first-order lag from the command to the spool speed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct WinchParams {
    /// first-order lag from ctrl.winch_speed to winch.speed
    #[var(name = "winch.time_constant", unit = "s", default = 1.0, check = positive)]
    pub time_constant: f64,
    /// limit of |ctrl.winch_speed| (0 = none)
    #[var(name = "winch.max_speed", unit = "m/s", default = 0.0, check = non_negative)]
    pub max_speed: f64,
    /// limit of |d winch.speed/dt| (0 = none)
    #[var(name = "winch.max_accel", unit = "m/s2", default = 0.0, check = non_negative)]
    pub max_accel: f64,
}

/// Where the ground frame sits in the water column. Default: a seabed
/// deployment, the winch on the seabed; 200 m is the deepest level of the
/// shipped CNAPS profiles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Variables)]
#[vars(validate = Site::seabed_below_origin)]
pub struct Site {
    /// depth of the ground-frame origin below the sea surface: depth =
    /// origin_depth - z; set it to the flow FMU's origin_depth
    #[var(name = "site.origin_depth", unit = "m", default = 200.0, check = non_negative)]
    pub origin_depth: f64,
    /// depth of the seabed below the sea surface (>= site.origin_depth)
    #[var(name = "site.water_depth", unit = "m", default = 200.0)]
    pub water_depth: f64,
}

impl Site {
    fn seabed_below_origin(&self, s: &Scope) -> Result<(), String> {
        if self.water_depth.is_finite() && self.water_depth >= self.origin_depth {
            return Ok(());
        }
        Err(format!(
            "{} = {}: must be >= {} = {}",
            s.name(Self::WATER_DEPTH),
            self.water_depth,
            s.name(Self::ORIGIN_DEPTH),
            self.origin_depth
        ))
    }
}

/// Hydrodynamic options of the plant (docs/REFERENCE_KITE.md "Added mass").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct HydroParams {
    /// strip-theory added mass of the four surfaces on the kite's
    /// translational and rotational accelerations (equations in the FMU
    /// documentation)
    // On by default: in water it is 9x the kite's mass in heave and 11x
    // its roll inertia, real physics that the converged model keeps; the
    // controller, tuned without it, flies as well with it (Cp 1.412 against
    // 1.426, RMS path angle 1.71 against 1.74 deg at the 10 ms step) and
    // still at a 0.1-0.2 s step, where it loses the path without.
    // The reference code had none: the scenarios' [paper.plant] turn it off.
    #[var(name = "hydro.added_mass", default = true)]
    pub added_mass: bool,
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

impl IntEnum for Method {
    fn code(self) -> i32 {
        self as i32
    }
    fn from_code(code: i32) -> Option<Method> {
        match code {
            0 => Some(Method::Ros2),
            1 => Some(Method::Rk4),
            2 => Some(Method::ImplicitEuler),
            _ => None,
        }
    }
    fn codes() -> &'static str {
        "0 (ROS2), 1 (RK4) or 2 (implicit Euler)"
    }
}

impl Method {
    pub fn from_code(code: i32) -> Option<Method> {
        <Method as IntEnum>::from_code(code)
    }
}

/// Smallest `solver.max_step`, s: 200 times below RK4's stable step of
/// 2e-4 s (the stiffest setting), so every step that integrates correctly
/// is allowed, and a 1 s communication step stays within
/// [`crate::integrate::MAX_SUBSTEPS`] sub-steps.
pub const MIN_MAX_STEP: f64 = 1e-6;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct Solver {
    /// 0 = ROS2 (2nd-order Rosenbrock-W, implicit in the tether), 1 =
    /// explicit RK4, 2 = linearly implicit Euler
    #[var(name = "solver.method", default = Method::Ros2, min = 0, max = 2)]
    pub method: Method,
    /// largest internal integration step
    ///
    /// A communication step is cut into equal sub-steps no longer than this.
    #[var(
        name = "solver.max_step",
        unit = "s",
        default = crate::DEFAULT_INTERNAL_STEP,
        min = MIN_MAX_STEP,
        check = positive,
        description = "largest internal integration step"
    )]
    pub max_step: f64,
}

/// Initial condition (INTERFACE.md).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct Initial {
    /// unspooled tether length at t = 0 (> 0)
    #[var(name = "tether.initial_length", unit = "m", default = 125.0, check = positive)]
    pub tether_length: f64,
    /// initial elevation of the bridle, atan2(z, sqrt(x^2+y^2))
    #[var(name = "init.elevation", unit = "rad", default = 0.3, check = within_pi)]
    pub elevation: f64,
    /// initial azimuth of the bridle, atan2(y, x)
    #[var(name = "init.azimuth", unit = "rad", default = 0.0, check = within_pi)]
    pub azimuth: f64,
    /// initial kite speed, along increasing azimuth in the tangent plane
    /// (default (11.5/2)*1.43)
    #[var(name = "init.speed", unit = "m/s", default = 11.5 / 2.0 * 1.43, check = non_negative)]
    pub speed: f64,
}

/// All parameters of the plant, as its physics reads them.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub vehicle: Vehicle,
    pub tether: TetherParams,
    pub winch: WinchParams,
    pub site: Site,
    pub solver: Solver,
    pub init: Initial,
    pub hydro: HydroParams,
}

/// Every FMU parameter of the plant, in the order of their fields (the
/// FMU declares the Reals first, then the Integers and the String).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct PlantParams {
    #[var(nested)]
    pub init: Initial,
    #[var(nested, prefix = "vehicle")]
    pub vehicle: VehicleParams,
    #[var(nested)]
    pub tether: TetherParams,
    #[var(nested)]
    pub winch: WinchParams,
    #[var(nested)]
    pub site: Site,
    #[var(nested)]
    pub solver: Solver,
    #[var(nested)]
    pub hydro: HydroParams,
}

impl PlantParams {
    /// The physics' view (the surface file aside).
    pub fn params(&self) -> Params {
        Params {
            vehicle: self.vehicle.vehicle(),
            tether: self.tether.clone(),
            winch: self.winch.clone(),
            site: self.site.clone(),
            solver: self.solver.clone(),
            init: self.init.clone(),
            hydro: self.hydro.clone(),
        }
    }
}

fn links_in_range(n: usize) -> Result<(), String> {
    match (1..=MAX_LINKS).contains(&n) {
        true => Ok(()),
        false => Err(format!("must be in 1..={MAX_LINKS}")),
    }
}

fn within_pi(v: f64) -> Result<(), String> {
    match v.is_finite() && v.abs() <= std::f64::consts::PI {
        true => Ok(()),
        false => Err("must be finite, |value| <= pi".into()),
    }
}

impl Params {
    /// Check every number; the message names the FMU parameter.
    pub fn validate(&self) -> Result<(), String> {
        self.vehicle.validate().map_err(|e| e.0)?;
        let root = Scope::default();
        self.tether.check_in(&root)?;
        self.winch.check_in(&root)?;
        self.site.check_in(&root)?;
        self.solver.check_in(&root)?;
        self.hydro.check_in(&root)?;
        self.init.check_in(&root)
    }
}
