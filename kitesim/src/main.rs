//! The `kitesim` command line. Every error is one line on stderr and a
//! non-zero exit code.

use clap::{Args, Parser, Subcommand};
use fmi_master::master::Outcome;
use fmi_master::scenario::Scenario;
use fmi_master::ssp;
use kitesim::run::{self, FmuCache, Limits, Options};
use kitesim::{compare, scenario_dir, scenario_path, table2};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

#[derive(Parser)]
#[command(
    name = "kitesim",
    version,
    about = "FMI 2.0 co-simulation master for the ocean-kite FMUs"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Args, Clone)]
struct Common {
    /// Replace the FMU of a role (plant, flow, controller): ROLE=PATH.
    #[arg(long = "fmu", value_name = "ROLE=PATH")]
    fmus: Vec<String>,
    /// Set a parameter: FMU.NAME=VALUE (FMU is the role, e.g. flow.turbulence.seed=3).
    #[arg(long = "set", value_name = "FMU.NAME=VALUE")]
    sets: Vec<String>,
    /// Stop time in seconds (default: the scenario's).
    #[arg(long, allow_negative_numbers = true, value_parser = seconds)]
    stop: Option<f64>,
    /// Communication step in seconds (default: the FMUs' default step).
    #[arg(long, allow_negative_numbers = true, value_parser = seconds)]
    step: Option<f64>,
    /// Refuse a run of more communication steps (default 20000000).
    #[arg(long, value_name = "N", value_parser = count)]
    max_steps: Option<u64>,
    /// Refuse a run of more rows of results.csv (default 1000000).
    #[arg(long, value_name = "N", value_parser = count)]
    max_rows: Option<u64>,
    #[command(flatten)]
    places: Places,
}

/// Where the FMUs, the scenarios and the Python of pythonfmu FMUs are.
#[derive(Args, Clone)]
struct Places {
    /// Directory of the packaged FMUs (default: $KITE_FMU_DIR, else $CARGO_TARGET_DIR/fmu, else target/fmu).
    #[arg(long = "fmu-dir", value_name = "FMU_DIR")]
    fmu_dir_arg: Option<PathBuf>,
    /// Directory of the scenario files (default: $KITESIM_SCENARIOS, else the workspace's scenarios/).
    #[arg(long = "scenarios", value_name = "SCENARIOS")]
    scenarios_arg: Option<PathBuf>,
    /// The Python 3 whose libpython a pythonfmu FMU is run with (default: python3, then python, on PATH).
    #[arg(long, value_name = "PATH")]
    python: Option<PathBuf>,
}

impl Places {
    fn fmu_dir(&self) -> PathBuf {
        self.fmu_dir_arg.clone().unwrap_or_else(kitesim::fmu_dir)
    }
    fn scenarios(&self) -> PathBuf {
        self.scenarios_arg.clone().unwrap_or_else(scenario_dir)
    }
}

#[derive(Subcommand)]
enum Command {
    /// List the scenarios, one line each.
    List {
        #[arg(long)]
        scenarios: Option<PathBuf>,
    },
    /// Run a scenario (a name from `kitesim list` or a scenario file).
    Run {
        scenario: String,
        /// Output directory (default: out/SCENARIO).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Seconds between rows of results.csv, a multiple of the step
        /// (default: the scenario's).
        #[arg(long, allow_negative_numbers = true, value_parser = seconds)]
        interval: Option<f64>,
        /// Skip the figures.
        #[arg(long)]
        no_plots: bool,
        /// Write no results.csv (and so no figures): summary.json,
        /// log.txt and system.ssp only, as a study's run needs.
        #[arg(long)]
        no_results: bool,
        #[command(flatten)]
        common: Common,
    },
    /// Run the paper's eight Table 2 cases in parallel and compare.
    Table2 {
        /// Output directory (default: out/table2).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        #[command(flatten)]
        common: Common,
    },
    /// Fly controllers in scenarios side by side (the stock one as `stock`)
    /// and compare them by the plant-side metrics.
    Compare {
        /// Scenario names (see `kitesim list`) or files.
        scenarios: Vec<String>,
        /// A controller FMU to compare: NAME=PATH (NAME names its column
        /// value and run directory).
        #[arg(long = "controller", value_name = "NAME=PATH")]
        controllers: Vec<String>,
        /// Leave the stock controller out.
        #[arg(long)]
        no_stock: bool,
        /// Output directory (default: out/compare).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        #[command(flatten)]
        common: Common,
    },
    /// Can each FMU fill its role in the standard system? One problem a
    /// line; exit 0 when every one can (warnings allowed), 2 when not.
    Check {
        /// The FMU to check and its role (plant, flow, controller).
        #[arg(value_name = "ROLE=PATH", required = true)]
        targets: Vec<String>,
        /// Directory of the standard FMUs that play the other roles
        /// (default: as for `run`).
        #[arg(long)]
        fmu_dir: Option<PathBuf>,
        /// The Python 3 whose libpython a pythonfmu FMU is run with
        /// (default: python3, then python, on PATH).
        #[arg(long, value_name = "PATH")]
        python: Option<PathBuf>,
    },
    /// Run a study file's runs (sweeps, Monte Carlo) in parallel; resumable.
    Study {
        /// The study file (TOML).
        file: PathBuf,
        /// Output directory: study.json, runs.csv, runs/RUN_ID/summary.json, figures.
        #[arg(long)]
        out: PathBuf,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        /// Keep each run's results.csv.
        #[arg(long)]
        keep_results: bool,
        /// Check and expand the study, write DIR/study.json, run nothing.
        #[arg(long)]
        plan: bool,
        #[command(flatten)]
        places: Places,
    },
    /// Write a scenario as an SSP 1.0 file (SystemStructure.ssd plus FMUs).
    Ssp {
        scenario: String,
        /// Output file (default: out/SCENARIO.ssp).
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        common: Common,
    },
}

/// The SSP files' generationTool.
const TOOL: &str = concat!("kitesim ", env!("CARGO_PKG_VERSION"));

/// `println!` that ignores a closed stdout (e.g. piped into `head`).
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

/// A time argument: a positive finite number of seconds.
fn seconds(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(x) if x > 0.0 && x.is_finite() => Ok(x),
        _ => Err("must be a positive finite number of seconds".into()),
    }
}

/// A limit argument: a whole number of at least 1.
fn count(s: &str) -> Result<u64, String> {
    match s.trim().parse::<u64>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err("must be a whole number of at least 1".into()),
    }
}

fn main() -> ExitCode {
    // Before any thread: FMUs unpack into memory where that is possible.
    if let Some(d) = kitesim::memory_unpack_dir() {
        std::env::set_var("TMPDIR", d);
    }
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => return usage_error(e),
    };
    let signal = match on_signals() {
        Ok(s) => s,
        Err(e) => {
            eprintln!("kitesim: {e}");
            return ExitCode::from(2);
        }
    };
    let code = match dispatch(cli.command, &signal) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("kitesim: {e}");
            ExitCode::from(2)
        }
    };
    // After a signal the run has stopped and cleaned up: exit as the
    // signal's default action would have (128 + its number).
    match signal.load(Ordering::Relaxed) {
        0 => code,
        sig => ExitCode::from(128 + sig as u8),
    }
}

/// A bad value of an argument in one line ("--stop must be a positive
/// finite number of seconds, got -1"); other usage errors (and --help) as
/// clap prints them.
fn usage_error(e: clap::Error) -> ExitCode {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    let text = |k| match e.get(k) {
        Some(ContextValue::String(s)) => Some(s.clone()),
        _ => None,
    };
    let arg = text(ContextKind::InvalidArg);
    let value = text(ContextKind::InvalidValue);
    match (e.kind(), arg, value, std::error::Error::source(&e)) {
        (ErrorKind::ValueValidation, Some(arg), Some(value), Some(why)) => {
            let name = arg.split_whitespace().next().unwrap_or(&arg);
            eprintln!("kitesim: {name} {why}, got {value}");
            ExitCode::from(2)
        }
        _ => e.exit(),
    }
}

/// SIGINT and SIGTERM end a run at its next step (the FMUs' unpacked
/// folders are removed, the partial results and status written); a second
/// one ends the process at once. The flag holds the signal's number.
fn on_signals() -> Result<Arc<AtomicUsize>, String> {
    use signal_hook::consts::{SIGINT, SIGTERM};
    use signal_hook::flag;
    let which = Arc::new(AtomicUsize::new(0));
    let again = Arc::new(AtomicBool::new(false));
    for sig in [SIGINT, SIGTERM] {
        // The shutdown is armed first: it fires only if `again` was set by
        // an earlier signal.
        flag::register_conditional_shutdown(sig, 128 + sig, again.clone())
            .and_then(|_| flag::register(sig, again.clone()))
            .and_then(|_| flag::register_usize(sig, which.clone(), sig as usize))
            .map_err(|e| format!("cannot handle signal {sig}: {e}"))?;
    }
    Ok(which)
}

fn limits(c: &Common) -> Limits {
    Limits {
        max_steps: c.max_steps.unwrap_or(run::LIMITS.max_steps),
        max_rows: c.max_rows.unwrap_or(run::LIMITS.max_rows),
    }
}

/// The command line's part of every run of table2 and compare.
fn batch<'a>(c: &'a Common, signal: &Arc<AtomicUsize>) -> run::Batch<'a> {
    run::Batch {
        scenario_dir: c.places.scenarios(),
        fmu_dir: c.places.fmu_dir(),
        stop: c.stop,
        step: c.step,
        fmu_overrides: &c.fmus,
        sets: &c.sets,
        limits: limits(c),
        cancel: signal.clone(),
        python: c.places.python.clone(),
    }
}

/// The limits' error with the flags that raise them.
fn check_limits(p: &run::Prepared, l: &Limits, csv: bool) -> Result<(), String> {
    p.check_limits(l, csv)
        .map_err(|e| format!("{e} (--max-steps N, --max-rows N raise the limits)"))
}

fn load(arg: &str, c: &Common) -> Result<Scenario, String> {
    let (dir, fmu_dir) = (c.places.scenarios(), c.places.fmu_dir());
    let mut s = kitesim::scenario::load(&scenario_path(arg, &dir)?, &fmu_dir)?;
    for f in &c.fmus {
        s.replace_fmu(f)?;
    }
    for a in &c.sets {
        s.add_set(a)?;
    }
    Ok(s)
}

fn dispatch(cmd: Command, signal: &Arc<AtomicUsize>) -> Result<ExitCode, String> {
    match cmd {
        Command::List { scenarios } => list(&scenarios.unwrap_or_else(scenario_dir)),
        Command::Run {
            scenario,
            out,
            interval,
            no_plots,
            no_results,
            common,
        } => {
            let mut run_out = out.clone();
            let r = load(&scenario, &common).and_then(|mut s| {
                if let Some(i) = interval {
                    s.output_interval = i;
                }
                let out = out.unwrap_or_else(|| PathBuf::from("out").join(&s.name));
                run_out = Some(out.clone());
                let outputs = (!no_plots && !no_results, !no_results);
                run_scenario(s, &out, outputs, &common, signal)
            });
            // Whatever the command fails at, the output directory is left
            // holding its status, not an earlier run's results.
            if let (Err(e), Some(out)) = (&r, &run_out) {
                run::record_failure(out, e);
            }
            r
        }
        Command::Table2 {
            out,
            threads,
            common,
        } => {
            let out = out.unwrap_or_else(table2::default_out);
            let req = table2::Request {
                batch: batch(&common, signal),
                out: &out,
            };
            let rows = table2::run_all(&req, threads.unwrap_or_else(cores));
            let md = table2::write(&out, &rows)?;
            say!("{md}");
            say!("results in {}", out.display());
            Ok(if rows.iter().all(|r| r.result.is_ok()) {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            })
        }
        Command::Compare {
            scenarios,
            controllers,
            no_stock,
            out,
            threads,
            common,
        } => run_compare(
            &scenarios,
            &controllers,
            no_stock,
            out,
            threads,
            &common,
            signal,
        ),
        Command::Check {
            targets,
            fmu_dir,
            python,
        } => {
            let fmu_dir = fmu_dir.unwrap_or_else(kitesim::fmu_dir);
            let report = kitesim::check::check(&targets, &fmu_dir, python.as_deref())?;
            for l in &report.lines {
                say!("{l}");
            }
            Ok(ExitCode::from(if report.fits { 0 } else { 2 }))
        }
        Command::Study {
            file,
            out,
            threads,
            keep_results,
            plan,
            places,
        } => kitesim::study::main(&kitesim::study::Request {
            file,
            out,
            threads: threads.unwrap_or_else(cores),
            keep_results,
            plan,
            fmu_dir: places.fmu_dir(),
            scenarios: places.scenarios(),
            cancel: signal.clone(),
            python: places.python,
        }),
        Command::Ssp {
            scenario,
            out,
            common,
        } => {
            let s = load(&scenario, &common)?;
            let out = out.unwrap_or_else(|| PathBuf::from("out").join(format!("{}.ssp", s.name)));
            if let Some(d) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
            }
            let cache = FmuCache::with_python(common.places.python.clone());
            let p = run::prepare(s, &cache, common.stop, common.step)?;
            ssp::write(&p, &out, TOOL)?;
            say!("wrote {}", out.display());
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// Worker threads by default: every core.
fn cores() -> usize {
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
}

/// `kitesim compare`: every argument checked, every run prepared, then
/// the runs; exit 1 if any did not complete.
fn run_compare(
    scenarios: &[String],
    controllers: &[String],
    no_stock: bool,
    out: Option<PathBuf>,
    threads: Option<usize>,
    common: &Common,
    signal: &Arc<AtomicUsize>,
) -> Result<ExitCode, String> {
    if scenarios.is_empty() {
        return Err("compare: name at least one scenario (see `kitesim list`)".into());
    }
    if let Some(f) = common.fmus.iter().find(|f| f.starts_with("controller=")) {
        return Err(format!(
            "compare: --fmu {f}: give controllers as --controller NAME=PATH"
        ));
    }
    let fmu_dir = common.places.fmu_dir();
    let stock = (!no_stock).then(|| fmu_dir.join("KiteController.fmu"));
    if let Some(s) = stock.as_ref().filter(|s| !s.is_file()) {
        return Err(format!(
            "compare: the stock controller {} does not exist (package it with `cargo xtask fmu`, or give --no-stock)",
            s.display()
        ));
    }
    let controllers = compare::controllers(controllers, stock)?;
    let out = out.unwrap_or_else(compare::default_out);
    let req = compare::Request {
        scenarios,
        controllers: &controllers,
        out: &out,
        batch: batch(common, signal),
    };
    let rows = compare::run_all(&req, threads.unwrap_or_else(cores))?;
    let md = compare::write(&out, &rows)?;
    say!("{md}");
    say!("results in {}", out.display());
    Ok(if rows.iter().all(|r| r.status == "completed") {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// `kitesim run`: the run into `out`, its SSP file, and its result on the
/// terminal (a run that did not complete also on stderr).
/// `outputs`: (the figures, results.csv).
fn run_scenario(
    s: Scenario,
    out: &Path,
    (plots, csv): (bool, bool),
    common: &Common,
    signal: &Arc<AtomicUsize>,
) -> Result<ExitCode, String> {
    let cache = FmuCache::with_python(common.places.python.clone());
    let p = run::prepare(s, &cache, common.stop, common.step)?;
    for w in &p.schedule.warnings {
        eprintln!("kitesim: warning: {w}");
    }
    let opts = Options {
        plots,
        csv,
        progress: true,
        limits: limits(common),
        cancel: Some(signal.clone()),
        ..Options::new(out.to_path_buf())
    };
    check_limits(&p, &opts.limits, opts.csv)?;
    let f = run::execute(&p, &opts)?;
    let line = run::result_line(&f, &p.scenario.name);
    say!("{line}");
    let name = &p.scenario.name;
    if matches!(f.outcome, Outcome::Interrupted { .. }) {
        eprintln!(
            "kitesim: {name}: {}; partial results in {}",
            run::describe(&f),
            out.display()
        );
        return Ok(ExitCode::from(1));
    }
    ssp::write(&p, &out.join("system.ssp"), TOOL)?;
    if f.outcome != Outcome::Completed {
        eprintln!(
            "kitesim: {name}: {}; results so far in {}",
            run::describe(&f),
            out.display()
        );
        return Ok(ExitCode::from(1));
    }
    let t = &f.summary["timing"];
    say!(
        "  {} steps of {} s in {:.3} s: {:.0}x real time, {:.2} us/step, master share {:.1} % (recording {:.1} %)",
        t["steps"], p.settings.step, t["wall_s"].as_f64().unwrap_or(0.0), t["real_time_factor"].as_f64().unwrap_or(0.0),
        t["us_per_step"].as_f64().unwrap_or(0.0), 100.0 * t["master_share"].as_f64().unwrap_or(0.0),
        100.0 * t["recording_share"].as_f64().unwrap_or(0.0)
    );
    say!("  results in {}", out.display());
    Ok(ExitCode::SUCCESS)
}

fn list(dir: &std::path::Path) -> Result<ExitCode, String> {
    let mut names: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    names.sort();
    for p in names {
        // Listing needs no FMU: resolve FMU names against a dummy dir.
        match kitesim::scenario::load(&p, std::path::Path::new(".")) {
            Ok(s) => say!("{:<16} {}", s.name, s.description),
            Err(e) => say!(
                "{:<16} (invalid: {e})",
                p.file_stem().unwrap_or_default().to_string_lossy()
            ),
        }
    }
    Ok(ExitCode::SUCCESS)
}
