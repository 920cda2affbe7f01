//! # kite-vehicle: the reference ocean kite's geometry and hydrodynamics
//!
//! Shared by the plant FMU (`fmu-kite`, forces on the rigid body) and the
//! controller (`fmu-controller`, control allocation of paper eq. 21,
//! `M_net = M_o + A delta`). Nothing here integrates anything: it maps the
//! apparent flow at each lifting surface and the control deflections to the
//! hydrodynamic force and moment on the kite.
//!
//! ## Body frame (used by every vector in this crate)
//! The frame of the reference code (`docs/REFERENCE_KITE.md`), so that its
//! numbers are used unchanged:
//! - origin at the centre of mass (CM), which is also the wing's leading
//!   edge at the root; the tether is attached (bridle) at the CM;
//! - **x aft** (from the nose towards the tail), **y to starboard**,
//!   **z up** (the side the wing lifts to at positive angle of attack);
//!   right-handed (x cross y = z).
//!
//! A kite with the identity attitude in the ground frame of INTERFACE.md
//! (x downstream, z up) points its nose upstream into the flow and sees the
//! flow coming from the nose: apparent flow `(+U, 0, 0)` in body axes.
//!
//! Angles of the apparent flow `v` (flow velocity minus the velocity of the
//! point, body axes):
//! - angle of attack `alpha = atan2(v_z, v_x)` (flow coming from below the
//!   wing is positive),
//! - side-slip `beta = asin(v_y / |v|)` (flow going towards starboard, i.e.
//!   coming from the port side, is positive).
//!
//! Moments are about the CM in body axes: `M_x > 0` lifts the starboard
//! wing, `M_y > 0` lifts the nose, `M_z > 0` swings the tail to starboard
//! (nose to port).
//!
//! ## Surfaces
//! Four lifting surfaces ([`SurfaceId`]), each with its own aerodynamic
//! centre (AC), its own apparent flow and its own row pair of the AVL table
//! ([`SurfaceTable`], `data/kite/surfaces_avl.csv`). A surface's own frame is
//! the body frame rotated about body x by the surface's `roll` angle: the
//! half-wings by -/+ dihedral (port/starboard), the horizontal stabilizer
//! not at all (its -13.5 deg incidence is already in its table column), the
//! vertical stabilizer by -90 deg so that its normal (the direction of its
//! positive lift) is body +y. The surface's angle of attack is measured in
//! the plane normal to its span axis; lift is normal to the apparent flow
//! and to the span axis, drag is along the loading flow, both with its
//! dynamic pressure and the surface's own reference area (10 m^2 for all
//! four: the table is normalised by it). The loading flow
//! ([`DynamicPressure`], parameter `vehicle.dynamic_pressure`) is by default
//! the crossflow, the apparent flow less its spanwise part (the
//! independence principle: the AVL tables were computed without side-slip,
//! and a spanwise flow carries no lift), or the whole apparent flow (the
//! reference code's form, up to 11 % more load at a 0.35 rad side-slip).
//! Sweep and taper are inside the AVL coefficients, not in the geometry.
//!
//! ## Control deflections (radians; the fits use degrees inside)
//! `deflections = [aileron, elevator, rudder]`, each clipped to
//! `Vehicle::deflection_limit` (+-30 deg), increments `dC = a2*d^2 + a1*d`
//! with `d` in degrees added to the surface's CL and CD:
//! - aileron `delta_a > 0`: starboard half-wing gets `+delta_a`, port gets
//!   `-delta_a`: more lift starboard, less port, so `M_x > 0` (starboard
//!   wing up);
//! - elevator `delta_e > 0`: more lift on the horizontal stabilizer: tail
//!   up, `M_y < 0` (nose down);
//! - rudder `delta_r > 0`: more lift on the fin towards starboard: tail to
//!   starboard, `M_z > 0` (nose to port).
//!
//! Everything else (gravity, buoyancy, tether) belongs to the plant.

pub mod added_mass;
mod angle;
mod hydro;
mod table;
mod vehicle;

pub use added_mass::added_mass;
pub use angle::atan2;
pub use hydro::{
    control_increments, flow_angles, hydro_loads, moment_linearization, surface_axes, surface_load,
    surface_loads, surface_loads_at, surface_loads_with_axes, Linearization, Loads, SurfaceAxes,
    SurfaceLoad,
};
pub use table::{Coefficients, SurfaceTable, TableError};
pub use vehicle::{
    surface_ac_positions, ControlIncrement, DynamicPressure, Surface, SurfaceId, Vehicle,
    VehicleError, AILERON, CONTROL_NAMES, ELEVATOR, RUDDER,
};

/// Re-exported so that users name the same vector type.
pub use nalgebra::{Matrix3, Vector3};
