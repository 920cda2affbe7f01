//! One kite run: fmi-master's checked run ([`prepare`]) executed with the
//! lap statistics beside the results file, then the figures and
//! summary.json (the master's entries plus mean power, flow, Cp, laps and
//! the [`crate::metrics`]); [`parallel`] runs many on worker threads.

use crate::laps::{self, Lap, Laps, Means, Setup};
use crate::scenario::Study;
use fmi_master::master::{self, Outcome};
use fmi_master::record;
pub use fmi_master::run::{prepare, FmuCache, Limits, Prepared};
use serde_json::json;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// The default bounds of a run, 100 times the longest standard scenario
/// (2000 s at 0.01 s: 200,000 steps, about 2.5 s of this machine's time)
/// in steps: 20 million steps, about 4 minutes. In rows of results.csv
/// 50 times (20,001 rows of 245 columns, 4.4 KB each): a million rows,
/// 4.4 GB, about what one reads whole into memory; a longer run wants a
/// longer output interval.
pub const LIMITS: Limits = Limits {
    max_steps: 20_000_000,
    max_rows: 1_000_000,
};

/// Every file a run writes into its directory, besides the figures
/// ([`crate::figures::STEMS`], PNG and SVG).
const FILES: [&str; 2] = ["summary.json", "system.ssp"];

/// The names of every file a run writes.
pub fn outputs() -> Vec<String> {
    let figures = crate::figures::STEMS
        .iter()
        .flat_map(|s| [format!("{s}.png"), format!("{s}.svg")]);
    fmi_master::run::OUTPUTS
        .iter()
        .chain(&FILES)
        .map(|s| s.to_string())
        .chain(figures)
        .collect()
}

/// Remove what an earlier run left in `dir` (and its `.partial` files),
/// so that the directory holds only what this run writes.
pub fn clear_outputs(dir: &Path) -> Result<(), String> {
    for name in outputs() {
        let p = dir.join(&name);
        for f in [record::partial(&p), p] {
            match std::fs::remove_file(&f) {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                    return Err(format!("{}: {e}", f.display()))
                }
                _ => {}
            }
        }
    }
    Ok(())
}

/// A command that failed before or while running into `dir`: if `dir`
/// exists, what an earlier run left there is removed and summary.json
/// says `status: "failed"` with the error.
pub fn record_failure(dir: &Path, message: &str) {
    if !dir.is_dir() || clear_outputs(dir).is_err() {
        return;
    }
    let text = json!({"status": "failed", "message": message}).to_string();
    let _ = record::write_atomic(&dir.join("summary.json"), text.as_bytes());
}

/// The numbers of a finished run.
pub struct Finished {
    pub summary: serde_json::Value,
    pub means: Means,
    pub outcome: Outcome,
    pub laps: Vec<Lap>,
}

pub struct Options {
    pub out: PathBuf,
    /// The figures (they read results.csv back, so they need `csv`).
    pub plots: bool,
    pub progress: bool,
    pub csv: bool,
    pub limits: Limits,
    /// Ends the run at the next step once nonzero (the signal handler's).
    pub cancel: Option<Arc<AtomicUsize>>,
}

impl Options {
    /// Into `out`: results.csv and the figures, no progress bar, the
    /// default limits, no cancel flag.
    pub fn new(out: PathBuf) -> Options {
        Options {
            out,
            plots: true,
            progress: false,
            csv: true,
            limits: LIMITS,
            cancel: None,
        }
    }
}

/// Run and write everything into `opts.out`: results.csv and log.txt (the
/// master), the figures and summary.json; what an earlier run left there
/// is removed first. A run that an FMU stops (or a signal interrupts)
/// still writes its results so far, with the reason in summary.json.
pub fn execute(p: &Prepared, opts: &Options) -> Result<Finished, String> {
    let study = Study::of(&p.scenario)?;
    if opts.plots && !opts.csv {
        return Err("the figures are drawn from results.csv: they need it".into());
    }
    p.check_limits(&opts.limits, opts.csv)?;
    clear_outputs(&opts.out)?;
    let setup = Setup::of(p);
    let has_controller = p.fmus.iter().any(|(role, _)| role == "controller");
    if setup.path.is_none() && has_controller {
        eprintln!(
            "kitesim: warning: {}: the controller has no path.a, path.b, path.mean_elevation, \
             path.mean_azimuth (contract parameters): no laps, no path error, statistics over \
             the whole run",
            p.scenario.name
        );
    }
    let mut laps = Laps::new(&master::layout(&p.members()), setup);
    let run = fmi_master::run::execute(
        p,
        &fmi_master::run::Options {
            out: opts.out.clone(),
            progress: opts.progress,
            csv: opts.csv,
            limits: opts.limits,
            cancel: opts.cancel.clone(),
        },
        &mut laps,
    )?;
    let means = laps.means(study.skip_laps);
    let interrupted = matches!(run.report.outcome, Outcome::Interrupted { .. });
    if opts.plots && !interrupted {
        crate::figures::run_plots(&opts.out, p, &laps.laps)?;
    }
    let mut summary = fmi_master::run::summary_json(p, &run.report);
    summary.extend(
        [
            ("mean_power_kw", json!(means.power_kw)),
            ("mean_flow_mps", json!(means.flow_mps)),
            (
                "power_coefficient",
                json!(laps::power_coefficient(means.power_kw, means.flow_mps)),
            ),
            (
                "power_coefficient_basis",
                json!({"rho_kg_m3": laps::RHO, "area_m2": laps::AREA}),
            ),
            ("statistics_window", json!(means.window)),
            ("laps", json!(laps.laps.len())),
            ("laps_used", json!(means.laps_used)),
            (
                "lap_mean_power_kw",
                json!(laps
                    .laps
                    .iter()
                    .map(|l| l.mean_power_kw)
                    .collect::<Vec<_>>()),
            ),
            ("lap_details", json!(laps.laps)),
            (
                "metrics",
                metrics(&laps, &means, study.skip_laps, &run.report.outcome),
            ),
            (
                "metrics_window",
                json!(metrics_window(&means, &run.report.outcome)),
            ),
        ]
        .map(|(k, v)| (k.to_string(), v)),
    );
    let summary = serde_json::Value::Object(summary);
    let text = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    record::write_atomic(&opts.out.join("summary.json"), text.as_bytes())?;
    Ok(Finished {
        summary,
        means,
        outcome: run.report.outcome,
        laps: laps.laps,
    })
}

/// summary.json's `metrics`: over the window of the means, null for a run
/// that did not complete (its numbers would describe a flight cut short).
fn metrics(laps: &Laps, means: &Means, skip_laps: usize, outcome: &Outcome) -> serde_json::Value {
    if *outcome != Outcome::Completed {
        return crate::metrics::to_json(None);
    }
    let (sums, drift) = laps.window_metrics(skip_laps);
    let w = crate::metrics::Window {
        laps: laps.laps.len(),
        mean_power_kw: means.power_kw,
        power_coefficient: laps::power_coefficient(means.power_kw, means.flow_mps),
        drift_m_per_lap: drift,
    };
    crate::metrics::to_json(Some((&w, &sums)))
}

/// What the metrics are over, in words.
fn metrics_window(means: &Means, outcome: &Outcome) -> String {
    if *outcome != Outcome::Completed {
        return "none: the run did not complete".into();
    }
    format!(
        "{}; laps: every complete lap, counted from the plant's kite.x/y/z on the scenario's path",
        means.window
    )
}

/// The one-line result of a run for the terminal: the means of a
/// completed run; for any other, what stopped it first and no mean power.
pub fn describe(f: &Finished) -> String {
    let laps = f.laps.len();
    match &f.outcome {
        Outcome::Completed => format!(
            "mean power {:.2} kW, mean flow {:.3} m/s, {laps} laps",
            f.means.power_kw, f.means.flow_mps,
        ),
        Outcome::Discarded {
            time,
            role,
            message,
        } => format!("STOPPED at t = {time} s: {role} discarded the step: {message}"),
        Outcome::Failed {
            time,
            role,
            message,
        } => format!("FAILED at t = {time} s in {role}: {message}"),
        Outcome::Interrupted { time } => format!("INTERRUPTED at t = {time} s"),
    }
}

/// The run's line on the terminal: `NAME: ` and the means of a completed
/// run; any other starts with what stopped it ([`describe`]).
pub fn result_line(f: &Finished, name: &str) -> String {
    match f.outcome {
        Outcome::Completed => format!("{name}: {}", describe(f)),
        _ => format!(
            "{}; {name}: no result ({} laps flown)",
            describe(f),
            f.laps.len()
        ),
    }
}

/// What a command of many runs (table2, compare) takes from its command
/// line for each of them: where the scenarios and FMUs are, the
/// `--fmu`/`--set` overrides, stop and step, the limits, the Python of
/// pythonfmu FMUs, and the flag that ends them.
pub struct Batch<'a> {
    pub scenario_dir: PathBuf,
    pub fmu_dir: PathBuf,
    pub stop: Option<f64>,
    pub step: Option<f64>,
    /// `--fmu ROLE=PATH`.
    pub fmu_overrides: &'a [String],
    /// `--set ROLE.NAME=VALUE`.
    pub sets: &'a [String],
    pub limits: Limits,
    /// Ends the runs once nonzero (the signal handler's).
    pub cancel: Arc<AtomicUsize>,
    /// The Python whose libpython pythonfmu FMUs run with (None: PATH's).
    pub python: Option<PathBuf>,
}

impl Batch<'_> {
    /// The scenario file `path`: `edit` (the command's own change), then
    /// the `--fmu` and `--set` overrides.
    pub fn load(
        &self,
        path: &Path,
        edit: impl FnOnce(&mut fmi_master::scenario::Scenario) -> Result<(), String>,
    ) -> Result<fmi_master::scenario::Scenario, String> {
        let mut s = crate::scenario::load(path, &self.fmu_dir)?;
        edit(&mut s)?;
        for f in self.fmu_overrides {
            s.replace_fmu(f)?;
        }
        for a in self.sets {
            s.add_set(a)?;
        }
        Ok(s)
    }

    /// The FMUs' cache for the runs.
    pub fn cache(&self) -> FmuCache {
        FmuCache::with_python(self.python.clone())
    }

    /// `p` prepared with the batch's stop and step.
    pub fn prepare(
        &self,
        s: fmi_master::scenario::Scenario,
        cache: &FmuCache,
    ) -> Result<Prepared, String> {
        prepare(s, cache, self.stop, self.step)
    }
}

/// `run(j)` for every job `j` in `0..jobs` on `threads` worker threads
/// (each takes the next job in order); the results in job order.
pub fn parallel<T: Send>(jobs: usize, threads: usize, run: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<T>>> = Mutex::new((0..jobs).map(|_| None).collect());
    std::thread::scope(|sc| {
        for _ in 0..threads.clamp(1, jobs.max(1)) {
            sc.spawn(|| loop {
                let j = next.fetch_add(1, Ordering::Relaxed);
                if j >= jobs {
                    break;
                }
                let r = run(j);
                results.lock().unwrap()[j] = Some(r);
            });
        }
    });
    results
        .into_inner()
        .unwrap()
        .into_iter()
        .map(|r| r.expect("every job ran"))
        .collect()
}
