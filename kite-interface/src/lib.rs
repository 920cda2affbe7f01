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
//! - [`controller`]: the controller role's inputs, commands and contract
//!   parameters as `#[derive(Variables)]` structs, for controllers built
//!   on `fmi-export`;
//! - [`contract`]: the roles (plant, flow, controller) and the variables
//!   each must have, with their types, causalities, units and which role
//!   feeds each input; `docs/contract.json` is its JSON form;
//! - [`fit`]: whether one FMU can fill a role, every shortfall in a
//!   sentence (`kitesim check`);
//! - [`files`]: which parameters name files (`*_file`) and when a value
//!   is a path, for the masters that ship a run's files.

pub mod attitude;
pub mod contract;
pub mod controller;
pub mod files;
pub mod fit;
pub mod path;
pub mod query;
pub mod sphere;
pub mod vehicle;

pub use contract::Role;
pub use query::{QueryCoordinates, QueryFlow, QueryPoint, MAX_LINKS, N_QUERY};
pub use vehicle::{load_surface_table, ControlParams, SurfaceParams, VehicleParams};
