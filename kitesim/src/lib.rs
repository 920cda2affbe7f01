//! kitesim: the ocean-kite study on top of fmi-master (the general FMI 2.0
//! Co-Simulation master, which knows no kite): the standard system and its
//! scenario keys, lap statistics, Table 2 and the paper's figures.
//!
//! - [`scenario`]: the study's scenario format (the standard three FMUs,
//!   `[paper.ROLE]`, `skip_laps`);
//! - [`run`]: a run of a scenario: the master's results plus the lap
//!   statistics ([`laps`]), the figures ([`figures`], [`flowplane`] for
//!   Fig. 3, drawn with [`chart`]) and summary.json;
//! - [`metrics`]: what a run is measured by, from the plant's outputs alone;
//! - [`table2`]: the paper's eight cases against its Table 2 ([`paper`]);
//! - [`compare`]: controllers side by side in scenarios;
//! - [`check`]: whether an FMU can fill a role (`kitesim check`);
//! - [`study`]: sweeps and Monte Carlo runs from a study file.

pub mod chart;
pub mod check;
pub mod compare;
pub mod figures;
pub mod flowplane;
pub mod laps;
pub mod metrics;
pub mod paper;
pub mod run;
pub mod scenario;
pub mod study;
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

/// Where FMUs are unpacked when `$TMPDIR` is not set: `/dev/shm`, if it is
/// a writable tmpfs that allows executables (the FMU's binary is loaded
/// from there), else None (the system's temporary directory). Unpacking
/// into memory rather than onto a busy disk takes a run's start-up from
/// about 100 ms to about 30 ms (BENCHMARKS.md, tests/bench_study.sh).
pub fn memory_unpack_dir() -> Option<PathBuf> {
    if std::env::var_os("TMPDIR").is_some() {
        return None;
    }
    let mounts = std::fs::read_to_string("/proc/mounts").ok()?;
    let usable = mounts.lines().any(|l| {
        let f: Vec<&str> = l.split_whitespace().collect();
        f.len() > 3
            && f[1] == "/dev/shm"
            && f[2] == "tmpfs"
            && !f[3].split(',').any(|o| o == "noexec" || o == "ro")
    });
    if !usable {
        return None;
    }
    let probe = PathBuf::from(format!("/dev/shm/kitesim-probe-{}", std::process::id()));
    std::fs::create_dir(&probe).ok()?;
    std::fs::remove_dir(&probe).ok()?;
    Some(PathBuf::from("/dev/shm"))
}
