//! The vehicle: mass properties, surfaces and control limits (body frame of
//! the crate doc), with the reference kite of `docs/REFERENCE_KITE.md` as
//! [`Vehicle::default`].

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Index of the aileron in a deflection array `[aileron, elevator, rudder]`.
pub const AILERON: usize = 0;
/// Index of the elevator in a deflection array.
pub const ELEVATOR: usize = 1;
/// Index of the rudder in a deflection array.
pub const RUDDER: usize = 2;

/// Names of the controls in deflection-array order.
pub const CONTROL_NAMES: [&str; 3] = ["aileron", "elevator", "rudder"];

/// The four lifting surfaces, in the order used by every `[_; 4]` array of
/// this crate (and by the plant's query points 2..5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum SurfaceId {
    PortWing = 0,
    StarboardWing = 1,
    HorizontalStabilizer = 2,
    VerticalStabilizer = 3,
}

impl SurfaceId {
    pub const ALL: [SurfaceId; 4] = [
        SurfaceId::PortWing,
        SurfaceId::StarboardWing,
        SurfaceId::HorizontalStabilizer,
        SurfaceId::VerticalStabilizer,
    ];

    /// Short names, as in the CSV column prefixes, in [`Self::ALL`] order.
    pub const NAMES: [&'static str; 4] = ["portWing", "stbdWing", "hStab", "vStab"];

    /// Short name, as in the CSV column prefixes.
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    /// Which control acts on this surface and with which sign: the port
    /// half-wing sees `-delta_a`, the starboard one `+delta_a`.
    #[inline]
    pub fn control(self) -> (usize, f64) {
        match self {
            SurfaceId::PortWing => (AILERON, -1.0),
            SurfaceId::StarboardWing => (AILERON, 1.0),
            SurfaceId::HorizontalStabilizer => (ELEVATOR, 1.0),
            SurfaceId::VerticalStabilizer => (RUDDER, 1.0),
        }
    }
}

/// One lifting surface.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Surface {
    /// Aerodynamic centre, body frame, m.
    pub aero_centre: Vector3<f64>,
    /// Rotation of the surface frame about body x, rad (see the crate doc):
    /// its span axis is `(0, cos, sin)` and its normal `(0, -sin, cos)`.
    pub roll: f64,
    /// Reference area of its coefficients, m^2.
    pub area: f64,
    /// Geometric chord of the surface's strips in the added-mass model
    /// ([`crate::added_mass`]), m: the mean chord, span / aspect ratio.
    pub chord: f64,
    /// Geometric span of the surface (one half-wing for the wings), m; the
    /// aerodynamic centre is at its middle.
    pub span: f64,
}

/// `(sin, cos)` with exact zeros at multiples of 90 deg: `cos(-pi/2)` is
/// 6e-17 in floating point, which would give the fin a spurious side force
/// in perfectly symmetric flow.
fn sin_cos_exact(angle: f64) -> (f64, f64) {
    let (s, c) = angle.sin_cos();
    let snap = |x: f64| if x.abs() < 1e-15 { 0.0 } else { x };
    (snap(s), snap(c))
}

impl Surface {
    /// Span axis (unit, body frame).
    pub fn span_axis(&self) -> Vector3<f64> {
        let (s, c) = sin_cos_exact(self.roll);
        Vector3::new(0.0, c, s)
    }
    /// Normal (unit, body frame): the direction of positive lift when the
    /// flow comes along body +x.
    pub fn normal(&self) -> Vector3<f64> {
        let (s, c) = sin_cos_exact(self.roll);
        Vector3::new(0.0, -s, c)
    }
}

/// Quadratic control-surface increment `dC = a2*d^2 + a1*d`, `d` in degrees.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControlIncrement {
    /// `[a2, a1]` of the lift coefficient increment.
    pub dcl: [f64; 2],
    /// `[a2, a1]` of the drag coefficient increment.
    pub dcd: [f64; 2],
}

impl ControlIncrement {
    /// `(dCL, dCD)` at deflection `d_deg` (degrees).
    #[inline]
    pub fn at(&self, d_deg: f64) -> (f64, f64) {
        (
            (self.dcl[0] * d_deg + self.dcl[1]) * d_deg,
            (self.dcd[0] * d_deg + self.dcd[1]) * d_deg,
        )
    }
    /// `(dCL/dd, dCD/dd)` per degree at `d_deg`.
    pub fn slope(&self, d_deg: f64) -> (f64, f64) {
        (
            2.0 * self.dcl[0] * d_deg + self.dcl[1],
            2.0 * self.dcd[0] * d_deg + self.dcd[1],
        )
    }
}

/// The kite as a rigid body with four lifting surfaces (body frame of the
/// crate doc, origin at the CM).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    /// Mass, kg.
    pub mass: f64,
    /// Inertia tensor about the CM, body frame, kg m^2 (off-diagonal
    /// entries are minus the products of inertia).
    pub inertia: Matrix3<f64>,
    /// Density of the surrounding water, kg/m^3.
    pub fluid_density: f64,
    /// Buoyancy / weight (1 = neutrally buoyant).
    pub buoyancy_factor: f64,
    /// Centre of buoyancy, body frame, m.
    pub buoyancy_centre: Vector3<f64>,
    /// Gravitational acceleration, m/s^2.
    pub gravity: f64,
    /// Tether attachment point (bridle), body frame, m.
    pub tether_attachment: Vector3<f64>,
    /// Surfaces in [`SurfaceId`] order.
    pub surfaces: [Surface; 4],
    /// Symmetric limit of each deflection `[aileron, elevator, rudder]`, rad.
    pub deflection_limit: [f64; 3],
    /// Increments of `[aileron, elevator, rudder]` (the aileron's applies to
    /// each half-wing with the sign of [`SurfaceId::control`]).
    pub controls: [ControlIncrement; 3],
    /// Which flow loads a surface (crate `hydro`).
    pub dynamic_pressure: DynamicPressure,
}

/// The flow whose dynamic pressure loads a surface. The surface tables are
/// AVL results at zero side-slip, where the two agree; they differ by
/// `cos^2` of the angle between the flow and the surface's chordwise plane
/// (11 % at the lobe ends' 0.35 rad side-slip).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum DynamicPressure {
    /// The flow normal to the span, `v - (v.s) s` (the independence
    /// principle of swept- and yawed-wing theory: a spanwise flow carries
    /// no lift; Jones 1947, NACA Report 863; Hoerner & Borst "Fluid-Dynamic
    /// Lift" ch. 15): lift and drag from it, with its `0.5 rho |v_n|^2`.
    Crossflow,
    /// The whole apparent flow `0.5 rho |v|^2`, the reference code's form.
    Total,
}

impl DynamicPressure {
    pub const ALL: [DynamicPressure; 2] = [DynamicPressure::Crossflow, DynamicPressure::Total];

    /// The value of the FMU parameter `vehicle.dynamic_pressure`.
    pub fn name(self) -> &'static str {
        match self {
            DynamicPressure::Crossflow => "crossflow",
            DynamicPressure::Total => "total",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        DynamicPressure::ALL.into_iter().find(|d| d.name() == name)
    }
}

/// Invalid vehicle data, naming the field.
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleError(pub String);

impl std::fmt::Display for VehicleError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for VehicleError {}

impl Default for Vehicle {
    /// The reference kite of `docs/REFERENCE_KITE.md`.
    fn default() -> Self {
        let (ixx, iyy, izz, ixz) = (6303.080, 2080.666, 8320.370, 81.875);
        let dihedral = 2f64.to_radians();
        // Chord and span (docs/REFERENCE_KITE.md "Added mass"): wing 10 m
        // span at aspect ratio 10, so 1 m chord, 5 m per half-wing;
        // horizontal stabilizer 0.5 m chord at aspect ratio 8, so 4 m span;
        // vertical stabilizer 0.6 m chord, 2 m span.
        let surface = |x, y, z, roll, chord, span| Surface {
            aero_centre: Vector3::new(x, y, z),
            roll,
            area: 10.0,
            chord,
            span,
        };
        Vehicle {
            mass: 945.35,
            inertia: Matrix3::new(ixx, 0.0, -ixz, 0.0, iyy, 0.0, -ixz, 0.0, izz),
            fluid_density: 1000.0,
            buoyancy_factor: 1.0,
            buoyancy_centre: Vector3::zeros(),
            gravity: 9.81,
            tether_attachment: Vector3::zeros(),
            surfaces: [
                surface(0.44372, -2.5, 0.08730, -dihedral, 1.0, 5.0),
                surface(0.44372, 2.5, 0.08730, dihedral, 1.0, 5.0),
                surface(6.125, 0.0, 0.0, 0.0, 0.5, 4.0),
                surface(6.40295, 0.0, 1.0, -std::f64::consts::FRAC_PI_2, 0.6, 2.0),
            ],
            deflection_limit: [30f64.to_radians(); 3],
            controls: [
                ControlIncrement {
                    dcl: [-6.4e-8, 0.018974],
                    dcd: [4.84e-5, 3.50e-4],
                },
                ControlIncrement {
                    dcl: [6.6e-9, 0.0084464],
                    dcd: [1.758e-5, -7.757e-4],
                },
                ControlIncrement {
                    dcl: [0.0, 0.0038157],
                    dcd: [1.178e-5, 0.0],
                },
            ],
            dynamic_pressure: DynamicPressure::Crossflow,
        }
    }
}

impl Vehicle {
    /// Weight `mass * gravity`, N.
    #[inline]
    pub fn weight(&self) -> f64 {
        self.mass * self.gravity
    }

    /// Buoyancy force `buoyancy_factor * weight`, N (acts up at
    /// `buoyancy_centre`).
    #[inline]
    pub fn buoyancy(&self) -> f64 {
        self.buoyancy_factor * self.mass * self.gravity
    }

    /// Deflections clipped to the limits.
    #[inline]
    pub fn clip_deflections(&self, d: [f64; 3]) -> [f64; 3] {
        let mut out = d;
        for (o, lim) in out.iter_mut().zip(self.deflection_limit) {
            *o = o.clamp(-lim, lim);
        }
        out
    }

    /// Check every number: positive mass, areas, densities and principal
    /// inertias, a symmetric positive-definite inertia tensor, finite
    /// positions, non-negative limits.
    pub fn validate(&self) -> Result<(), VehicleError> {
        let err = |s: String| Err(VehicleError(s));
        let positive = [("mass", self.mass), ("fluid_density", self.fluid_density)];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return err(format!("vehicle.{name} = {v}: must be finite and > 0"));
            }
        }
        if !(self.gravity.is_finite() && self.gravity >= 0.0) {
            return err(format!(
                "vehicle.gravity = {}: must be finite and >= 0",
                self.gravity
            ));
        }
        if !(self.buoyancy_factor.is_finite() && self.buoyancy_factor >= 0.0) {
            return err(format!(
                "vehicle.buoyancy_factor = {}: must be finite and >= 0",
                self.buoyancy_factor
            ));
        }
        let i = &self.inertia;
        if i.iter().any(|v| !v.is_finite()) || (i - i.transpose()).amax() > 1e-9 * i.amax() {
            return err("vehicle.Ixx/Iyy/Izz/Ixz (inertia): must be finite and symmetric".into());
        }
        if i.cholesky().is_none() {
            return err("vehicle.Ixx/Iyy/Izz/Ixz (inertia): must be positive definite".into());
        }
        for (s, id) in self.surfaces.iter().zip(SurfaceId::ALL) {
            if !(s.area.is_finite() && s.area > 0.0) {
                return err(format!(
                    "vehicle.{}.area = {}: must be > 0",
                    id.name(),
                    s.area
                ));
            }
            for (what, x) in [("chord", s.chord), ("span", s.span)] {
                if !(x.is_finite() && x > 0.0) {
                    return err(format!(
                        "vehicle.{}.{what} = {x}: must be finite and > 0",
                        id.name()
                    ));
                }
            }
            if s.aero_centre
                .iter()
                .chain([&s.roll])
                .any(|v| !v.is_finite())
            {
                return err(format!(
                    "vehicle.{}: non-finite position or roll",
                    id.name()
                ));
            }
        }
        for (k, lim) in self.deflection_limit.iter().enumerate() {
            if !(lim.is_finite() && *lim >= 0.0) {
                return err(format!(
                    "vehicle.deflection_limit[{k}] = {lim}: must be >= 0"
                ));
            }
        }
        let vecs = [self.buoyancy_centre, self.tether_attachment];
        if vecs.iter().any(|v| v.iter().any(|x| !x.is_finite())) {
            return err("vehicle.buoyancy_centre / tether_attachment: non-finite".into());
        }
        Ok(())
    }
}

/// Aerodynamic centres of the four surfaces, body frame, [`SurfaceId`] order.
pub fn surface_ac_positions(v: &Vehicle) -> [Vector3<f64>; 4] {
    [0, 1, 2, 3].map(|i| v.surfaces[i].aero_centre)
}
