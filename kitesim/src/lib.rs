//! kitesim: a fixed-step FMI 2.0 Co-Simulation master for the ocean-kite
//! system (and any FMI 2.0 CS FMUs wired by the name rule of INTERFACE.md).
//!
//! - [`fmu`]: unpack, read the modelDescription ([`md`]), load the binary,
//!   call the C ABI (types and the variadic logger's C shim from
//!   `fmi2-types`);
//! - [`system`]: wiring by name and the interface checks;
//! - [`master`]: the stepping loop and its ordering (Jacobi with the
//!   feedthrough resolved at each communication point; see there why);
//! - [`scenario`], [`run`], [`results`], [`plots`], [`ssp`], [`table2`]:
//!   the command line's jobs.

mod clock;
pub mod flowplane;
pub mod fmu;
pub mod master;
pub mod md;
pub mod plots;
pub mod results;
pub mod run;
pub mod scenario;
pub mod ssp;
pub mod system;
pub mod table2;

use std::path::PathBuf;

/// The scenario directory: `$KITESIM_SCENARIOS`, else the workspace's
/// `scenarios/`.
pub fn scenario_dir() -> PathBuf {
    std::env::var_os("KITESIM_SCENARIOS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios")))
}

/// The FMU directory: `$KITE_FMU_DIR`, else `$CARGO_TARGET_DIR/fmu`, else
/// the workspace's `target/fmu` (where `cargo xtask fmu` packages).
pub fn fmu_dir() -> PathBuf {
    if let Some(d) = std::env::var_os("KITE_FMU_DIR") {
        return PathBuf::from(d);
    }
    if let Some(d) = std::env::var_os("CARGO_TARGET_DIR") {
        return PathBuf::from(d).join("fmu");
    }
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu"))
}

/// Resolve SCENARIO: an existing file path, or a name in `dir`.
pub fn scenario_path(arg: &str, dir: &std::path::Path) -> Result<PathBuf, String> {
    let p = PathBuf::from(arg);
    if p.is_file() {
        return Ok(p);
    }
    let named = dir.join(format!("{arg}.toml"));
    if named.is_file() {
        return Ok(named);
    }
    Err(format!(
        "scenario {arg:?}: no such file, and no {} (see `kitesim list`)",
        named.display()
    ))
}
