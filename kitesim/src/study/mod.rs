//! `kitesim study FILE --out DIR`: sweeps and Monte Carlo runs from a study
//! file, run in parallel threads of this process, resumable.
//!
//! - [`file`]: the study file (TOML), read and checked on its own;
//! - [`check`]: every parameter against the FMUs' modelDescriptions,
//!   before any run starts;
//! - [`expand`]: the runs (scenarios x controllers x seeds x grid x
//!   linked x random), each with a `run_id`, the hash of its complete
//!   specification (the bytes of every file it reads included), and what
//!   `kitesim run` command reproduces it (`argv`, `files`: study.json,
//!   which a Dask client runs from);
//! - [`run`]: the runs that have no summary.json yet, in threads, a
//!   constant-flow run after its turbulent partner;
//! - [`output`]: runs.csv, ratios.csv and the figures, from the runs'
//!   summary.json files.
//!
//! DIR holds study.json (the expanded study: what a Dask client runs
//! from), runs/<run_id>/summary.json (and results.csv with
//! `--keep-results`), study.log, runs.csv, ratios.csv,
//! ratios_summary.csv and figures/.

pub mod check;
pub mod expand;
pub mod file;
pub mod output;
pub mod run;
pub mod stats;

use crate::run::FmuCache;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::AtomicUsize;
use std::sync::Arc;

// The kite's part of a study: everything else here knows no kite.

/// The parameter `seeds` sets: (role, name).
pub const SEED: (&str, &str) = ("flow", "turbulence.seed");

/// The role `controllers` replaces the FMU of.
pub const CONTROLLER_ROLE: &str = "controller";

/// A constant-flow scenario (`constant_flow_of` names its partner) flies
/// at the mean flow its partner measured: this parameter is set to this
/// entry of the partner's summary.json.
pub const CONSTANT_FLOW: (&str, &str) = ("flow.profile.constant_speed", "mean_flow_mps");

/// The metric columns of runs.csv (the plant-side metrics), read from the
/// runs' summary.json ([`output::metric`]: its `metrics` object, else its
/// top level).
pub const METRICS: &[&str] = &crate::metrics::NAMES;

/// The metric of the turbulent/constant ratio (ratios.csv).
pub const RATIO_METRIC: &str = "mean_power_kw";

/// `println!` that ignores a closed stdout (e.g. piped into `head`).
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

/// What `kitesim study` is asked.
pub struct Request {
    pub file: PathBuf,
    pub out: PathBuf,
    pub threads: usize,
    pub keep_results: bool,
    pub plan: bool,
    pub fmu_dir: PathBuf,
    pub scenarios: PathBuf,
    /// Ends the runs once nonzero (the signal handler's).
    pub cancel: Arc<AtomicUsize>,
    /// The Python whose libpython pythonfmu FMUs run with here (None:
    /// PATH's; a Dask worker's runs use the worker's PATH).
    pub python: Option<PathBuf>,
}

/// `kitesim study`: check and expand the study, write study.json; unless
/// `plan`, run what is missing and write runs.csv, ratios.csv and the
/// figures. Exit 0 when every run completed, 1 when some did not.
pub fn main(req: &Request) -> Result<ExitCode, String> {
    // Canonical, so that study.json names each file one way.
    let abs = |p: &Path| {
        p.canonicalize()
            .or_else(|_| std::path::absolute(p))
            .map_err(|e| format!("{}: {e}", p.display()))
    };
    let (fmu_dir, scen_dir) = (abs(&req.fmu_dir)?, abs(&req.scenarios)?);
    let study = file::load(&req.file, &scen_dir)?;
    let cache = FmuCache::with_python(req.python.clone());
    let infos = check::check(&study, &fmu_dir, &cache)?;
    let runs = expand::expand(&study, &infos, &fmu_dir)?;
    std::fs::create_dir_all(req.out.join("runs"))
        .map_err(|e| format!("{}: {e}", req.out.display()))?;
    let _lock = lock(&req.out)?;
    expand::write_plan(&req.out, &study, &runs)?;
    let done = runs
        .iter()
        .filter(|r| run::state(&req.out, &r.run_id) == run::State::Done)
        .count();
    if req.plan {
        say!(
            "{} runs ({done} done); plan in {}",
            runs.len(),
            req.out.join("study.json").display()
        );
        return Ok(ExitCode::SUCCESS);
    }
    let ran = run::run_all(
        &runs,
        &run::Context {
            out: &req.out,
            fmu_dir: &fmu_dir,
            threads: req.threads,
            keep_results: req.keep_results,
            cancel: req.cancel.clone(),
            cache: &cache,
        },
    );
    let table = output::write_all(&req.out, &study, &runs)?;
    say!("{}", ran.line());
    say!("{}", table.text.trim_end());
    say!("results in {}", req.out.display());
    Ok(if table.all_completed {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// The lock a study holds on its directory while it plans, runs and
/// writes there: two studies on one DIR would run the same missing runs.
pub const LOCK_FILE: &str = "study.lock";
/// Set by a client that holds DIR/study.lock itself (`python -m
/// oceankite.study`) to that file's path, for the kitesim it starts.
pub const LOCK_HELD: &str = "KITESIM_STUDY_LOCK";

/// DIR/study.lock, locked for this process (the kernel lets go of it when
/// the process ends, however it ends).
fn lock(out: &Path) -> Result<Option<std::fs::File>, String> {
    let path = out.join(LOCK_FILE);
    let f = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    use rustix::fs::{flock, FlockOperation};
    match flock(&f, FlockOperation::NonBlockingLockExclusive) {
        Ok(()) => Ok(Some(f)),
        Err(rustix::io::Errno::WOULDBLOCK) if held_by_parent(&path) => Ok(None),
        Err(rustix::io::Errno::WOULDBLOCK) => Err(format!(
            "{}: another study is running in {} (it holds {LOCK_FILE}); wait for it to end, or give another --out",
            path.display(),
            out.display()
        )),
        Err(e) => Err(format!("{}: cannot lock: {e}", path.display())),
    }
}

fn held_by_parent(path: &Path) -> bool {
    let same = |a: &Path| a.canonicalize().ok() == path.canonicalize().ok();
    std::env::var_os(LOCK_HELD).is_some_and(|v| same(Path::new(&v)))
}
