//! The `kitesim` command line. Every error is one line on stderr and a
//! non-zero exit code.

use clap::{Args, Parser, Subcommand};
use fmi_master::master::Outcome;
use fmi_master::scenario::Scenario;
use fmi_master::ssp;
use kitesim::run::{self, FmuCache, Options};
use kitesim::{scenario_dir, scenario_path, table2};
use std::path::PathBuf;
use std::process::ExitCode;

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
    #[arg(long)]
    stop: Option<f64>,
    /// Communication step in seconds (default: the FMUs' default step).
    #[arg(long)]
    step: Option<f64>,
    /// Directory of the packaged FMUs (default: $KITE_FMU_DIR, else $CARGO_TARGET_DIR/fmu, else target/fmu).
    #[arg(long)]
    fmu_dir: Option<PathBuf>,
    /// Directory of the scenario files (default: $KITESIM_SCENARIOS, else the workspace's scenarios/).
    #[arg(long)]
    scenarios: Option<PathBuf>,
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
        /// Seconds between rows of results.csv (default: the scenario's).
        #[arg(long)]
        interval: Option<f64>,
        /// Skip the figures.
        #[arg(long)]
        no_plots: bool,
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

fn main() -> ExitCode {
    let cli = Cli::parse();
    match dispatch(cli.command) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("kitesim: {e}");
            ExitCode::from(2)
        }
    }
}

fn load(arg: &str, c: &Common) -> Result<Scenario, String> {
    let dir = c.scenarios.clone().unwrap_or_else(scenario_dir);
    let fmu_dir = c.fmu_dir.clone().unwrap_or_else(kitesim::fmu_dir);
    let mut s = kitesim::scenario::load(&scenario_path(arg, &dir)?, &fmu_dir)?;
    for f in &c.fmus {
        s.replace_fmu(f)?;
    }
    for a in &c.sets {
        s.add_set(a)?;
    }
    Ok(s)
}

fn dispatch(cmd: Command) -> Result<ExitCode, String> {
    match cmd {
        Command::List { scenarios } => list(&scenarios.unwrap_or_else(scenario_dir)),
        Command::Run {
            scenario,
            out,
            interval,
            no_plots,
            common,
        } => {
            let mut s = load(&scenario, &common)?;
            if let Some(i) = interval {
                if !(i > 0.0 && i.is_finite()) {
                    return Err(format!(
                        "--interval {i}: must be a positive number of seconds"
                    ));
                }
                s.output_interval = i;
            }
            let out = out.unwrap_or_else(|| PathBuf::from("out").join(&s.name));
            let cache = FmuCache::default();
            let p = run::prepare(s, &cache, common.stop, common.step)?;
            let f = run::execute(
                &p,
                &Options {
                    out: out.clone(),
                    plots: !no_plots,
                    progress: true,
                    csv: true,
                },
            )?;
            ssp::write(&p, &out.join("system.ssp"), TOOL)?;
            let t = &f.summary["timing"];
            say!("{}: {}", p.scenario.name, run::describe(&f));
            say!(
                "  {} steps of {} s in {:.3} s: {:.0}x real time, {:.2} us/step, master share {:.1} % (recording {:.1} %)",
                t["steps"], p.settings.step, t["wall_s"].as_f64().unwrap_or(0.0), t["real_time_factor"].as_f64().unwrap_or(0.0),
                t["us_per_step"].as_f64().unwrap_or(0.0), 100.0 * t["master_share"].as_f64().unwrap_or(0.0),
                100.0 * t["recording_share"].as_f64().unwrap_or(0.0)
            );
            say!("  results in {}", out.display());
            Ok(match f.outcome {
                Outcome::Completed => ExitCode::SUCCESS,
                _ => ExitCode::from(1),
            })
        }
        Command::Table2 {
            out,
            threads,
            common,
        } => {
            let out = out.unwrap_or_else(table2::default_out);
            let scen = common.scenarios.clone().unwrap_or_else(scenario_dir);
            let fmu_dir = common.fmu_dir.clone().unwrap_or_else(kitesim::fmu_dir);
            let req = table2::Request {
                scenarios: &scen,
                fmu_dir: &fmu_dir,
                out: &out,
                stop: common.stop,
                step: common.step,
                fmu_overrides: &common.fmus,
                sets: &common.sets,
            };
            let n = threads.unwrap_or_else(|| {
                std::thread::available_parallelism()
                    .map(|n| n.get())
                    .unwrap_or(1)
            });
            let rows = table2::run_all(&req, n);
            let md = table2::write(&out, &rows)?;
            say!("{md}");
            say!("results in {}", out.display());
            Ok(if rows.iter().all(|r| r.result.is_ok()) {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            })
        }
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
            let cache = FmuCache::default();
            let p = run::prepare(s, &cache, common.stop, common.step)?;
            ssp::write(&p, &out, TOOL)?;
            say!("wrote {}", out.display());
            Ok(ExitCode::SUCCESS)
        }
    }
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
