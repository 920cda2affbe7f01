//! fmi-master: a fixed-step FMI 2.0 Co-Simulation master for any FMUs
//! wired by name (every input is fed by the one output of another FMU with
//! the same name). It knows no particular system: a study adds its
//! observers, files and scenario keys on top.
//!
//! - [`fmu`]: unpack, read the modelDescription ([`md`]), load the binary,
//!   call the C ABI (the variadic logger is a small C shim, `c/logger.c`);
//!   [`python`]: the libpython that a pythonfmu FMU's binary expects;
//! - [`local`]: models of the fmi-export layer run in this process through
//!   the same C-ABI code path; both behind the [`unit`] traits;
//! - [`system`]: wiring by name and the interface checks;
//! - [`master`]: the stepping loop and its ordering (Jacobi with the
//!   feedthrough resolved at each communication point; see there why);
//! - [`scenario`]: scenario files (TOML) and the typing of parameters;
//! - [`run`]: a checked, prepared run of a scenario, executed into an
//!   output directory; [`record`]: results.csv; [`ssp`]: SSP 1.0 export;
//! - [`input`]: bounded reading of the text files a run is given.

mod clock;
pub mod fmu;
pub mod local;
pub mod master;
pub mod md;
#[cfg(unix)]
pub mod python;
pub mod record;
pub mod run;
pub mod scenario;
pub mod ssp;
pub mod system;
pub mod unit;
