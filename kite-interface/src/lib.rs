//! # kite-interface: the contract between the kite's FMUs
//!
//! What the plant (KitePlant), the flow (OceanFlow) and any controller
//! agree on, in one place (docs/INTERFACE.md is its prose and is checked
//! against this crate):
//! - [`query`]: the query-point layout (CM, surface i, link j) and
//!   [`N_QUERY`];
//! - [`attitude`]: the z-y-x Euler convention of `kite.roll/pitch/yaw`;
//! - [`sphere`]: the ground frame's sphere around the winch (azimuth,
//!   elevation, the tangent plane and its velocity angle);
//! - [`path`]: the target figure-8 (the controller role's `path.*`
//!   parameters), its path variable `s`, the nearest point `s*` and laps;
//! - [`vehicle`]: the `vehicle.*` parameter block and the rule that finds
//!   `vehicle.surface_file`;
//! - [`contract`]: the roles (plant, flow, controller) and the variables
//!   each must have, with their types, causalities, units and which role
//!   feeds each input; `docs/contract.json` is its JSON form;
//! - [`fit`]: whether one FMU can fill a role, every shortfall in a
//!   sentence (`kitesim check`).

pub mod attitude;
pub mod contract;
pub mod fit;
pub mod path;
pub mod query;
pub mod sphere;
pub mod vehicle;

pub use contract::Role;
pub use query::{QueryCoordinates, QueryFlow, QueryPoint, MAX_LINKS, N_QUERY};
pub use vehicle::{load_surface_table, ControlParams, SurfaceParams, VehicleParams};
