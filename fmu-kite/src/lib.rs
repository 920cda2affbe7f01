//! # KitePlant: the ocean kite plant FMU (paper section 2)
//!
//! A rigid kite (6 DOF, unit-quaternion attitude, full inertia tensor) with
//! four lifting surfaces, each in its own apparent flow (crate
//! `kite-vehicle`), gravity and buoyancy with their own centres, a
//! lumped-mass tether of N non-compressive spring-damper links
//! ([`tether`]), a first-order winch and the power of paper eq. 1,
//! `P = |F_thr| * u_T` (tension at the winch times spool speed).
//!
//! ## Frames
//! Ground: origin at the winch, x downstream (along the mean flow), z up,
//! y = z x x (INTERFACE.md). Body: x aft, y starboard, z up, origin at the
//! centre of mass (the frame of `kite-vehicle`). Euler angles: body-to-ground
//! rotation `R = Rz(yaw) Ry(pitch) Rx(roll)`; all zero = nose pointing
//! upstream (-x ground), wings level, lift up. Positive roll lifts the
//! starboard wing, positive pitch lifts the nose.
//!
//! ## Query points (K = [`N_QUERY`] = 32)
//! 1 = centre of mass; 2 = port half-wing AC; 3 = starboard half-wing AC;
//! 4 = horizontal stabilizer AC; 5 = vertical stabilizer AC; 6..5+N = the
//! midpoints of tether links 1..N (link 1 at the winch); the unused points
//! N+6..32 repeat the centre of mass. The surfaces and links use the flow of
//! their own point; `kite.alpha`, `kite.beta`, `kite.flow_*` use point 1.
//! Inputs are held over a communication step (the points move a few cm in a
//! 10 ms step).

pub mod fmu;
pub mod params;
pub mod plant;
pub mod study;
pub mod tether;

pub use fmu::KitePlant;
pub use params::{Method, Params, MAX_LINKS, N_QUERY};
pub use plant::{Diagnostics, Inputs, Plant};

/// Default number of tether links (convergence study in the crate docs).
pub const DEFAULT_LINKS: usize = 5;
/// Default largest internal step, s.
pub const DEFAULT_INTERNAL_STEP: f64 = 2.5e-3;
/// Default communication step, s.
pub const DEFAULT_COMM_STEP: f64 = 0.01;

fmi_export::export_fmu!(crate::KitePlant);
