//! `kitesim compare`: controllers side by side. Every scenario asked for
//! is flown with every controller (the stock `KiteController.fmu` as
//! `stock` unless `--no-stock`), the runs in parallel threads
//! ([`crate::run::parallel`], as `kitesim table2`), and each is measured by
//! the plant-side metrics of [`crate::metrics`], which no controller's own
//! outputs enter.
//!
//! Into DIR: `compare.csv` (`scenario,controller,status`, then
//! [`crate::metrics::NAMES`]), `compare.md` (the same as a table, and what
//! stopped), and per scenario `DIR/SCENARIO/` with the overlay figures
//! (`path`: the flown paths in azimuth/elevation on the target figure-8,
//! `lap_power`: mean power per lap, `tension`: tether tension; the paths
//! and the tension over each run's last two complete laps) and one
//! directory per controller with its run (results.csv, summary.json).

use crate::chart::{chart, Chart};
use crate::laps::Lap;
use crate::metrics::NAMES;
use crate::run::{self, FmuCache, Options, Prepared};
use fmi_master::record;
use fmi_master::scenario::Scenario;
use std::path::{Path, PathBuf};

/// The stock controller's name in the comparison.
pub const STOCK: &str = "stock";

/// One controller of the comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    pub name: String,
    pub fmu: PathBuf,
}

/// `NAME=PATH` of `--controller`: a name of letters, digits, `_`, `-`
/// and `.` (it names a directory and a column value), an existing file.
pub fn parse_controller(arg: &str) -> Result<Controller, String> {
    let (name, path) = arg
        .split_once('=')
        .ok_or_else(|| format!("--controller {arg:?}: expected NAME=PATH"))?;
    let ok = |c: char| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.');
    if name.is_empty() || !name.chars().all(ok) || name.starts_with('.') {
        return Err(format!(
            "--controller {arg:?}: the name must be letters, digits, `_`, `-` or `.` (not first)"
        ));
    }
    let fmu = PathBuf::from(path);
    if !fmu.is_file() {
        return Err(format!(
            "--controller {name}: {} is not a file",
            fmu.display()
        ));
    }
    Ok(Controller {
        name: name.to_string(),
        fmu,
    })
}

/// The controllers of `--controller` arguments, the stock one first
/// (`stock`: its FMU, or `None` with `--no-stock`). Names are unique.
pub fn controllers(args: &[String], stock: Option<PathBuf>) -> Result<Vec<Controller>, String> {
    let mut all: Vec<Controller> = stock
        .map(|fmu| Controller {
            name: STOCK.into(),
            fmu,
        })
        .into_iter()
        .collect();
    for a in args {
        let c = parse_controller(a)?;
        if all.iter().any(|o| o.name == c.name) {
            let why = if c.name == STOCK {
                " (the stock controller's; --no-stock frees it)"
            } else {
                ""
            };
            return Err(format!("--controller {}: name given twice{why}", c.name));
        }
        all.push(c);
    }
    if all.is_empty() {
        return Err("nothing to compare: --no-stock and no --controller NAME=PATH".into());
    }
    Ok(all)
}

pub struct Request<'a> {
    /// Scenario names or files.
    pub scenarios: &'a [String],
    pub controllers: &'a [Controller],
    pub out: &'a Path,
    /// `--fmu` (of the other roles), `--set`, stop, step, limits.
    pub batch: run::Batch<'a>,
}

/// One run of the comparison.
pub struct Row {
    pub scenario: String,
    pub controller: String,
    /// summary.json's status (`completed`, `error`, `discarded`,
    /// `interrupted`), or `failed` for a run that could not run.
    pub status: String,
    /// The terminal line of the run, or the error.
    pub line: String,
    /// summary.json's `metrics` (null values for a run that did not
    /// complete).
    pub metrics: serde_json::Value,
    pub laps: Vec<Lap>,
    /// The run's directory.
    pub dir: PathBuf,
    /// The scenario's target path, for the figure.
    pub target: Option<Vec<(f64, f64)>>,
}

fn load(req: &Request, arg: &str, c: &Controller) -> Result<Scenario, String> {
    let path = crate::scenario_path(arg, &req.batch.scenario_dir)?;
    req.batch.load(&path, |s| {
        s.replace_fmu(&format!("controller={}", c.fmu.display()))
    })
}

/// Check and prepare every run (every scenario with every controller)
/// before any starts: a bad argument stops the command before it writes.
fn prepare_all(req: &Request, cache: &FmuCache) -> Result<Vec<Prepared>, String> {
    let mut all = Vec::new();
    for arg in req.scenarios {
        for c in req.controllers {
            let s = load(req, arg, c).map_err(|e| format!("{arg} with {}: {e}", c.name))?;
            let p = req
                .batch
                .prepare(s, cache)
                .map_err(|e| format!("{arg} with {}: {e}", c.name))?;
            p.check_limits(&req.batch.limits, true)
                .map_err(|e| format!("{arg} with {}: {e}", c.name))?;
            all.push(p);
        }
    }
    // One name per scenario (its runs go into DIR/NAME).
    let names: Vec<&str> = all
        .iter()
        .step_by(req.controllers.len().max(1))
        .map(|p| p.scenario.name.as_str())
        .collect();
    if let Some(n) = names
        .iter()
        .enumerate()
        .find_map(|(i, n)| names[..i].contains(n).then_some(n))
    {
        return Err(format!("scenario {n} given twice"));
    }
    Ok(all)
}

/// Run every scenario with every controller on `threads` threads; rows in
/// scenario order, then controller order.
pub fn run_all(req: &Request, threads: usize) -> Result<Vec<Row>, String> {
    let cache = req.batch.cache();
    let prepared = prepare_all(req, &cache)?;
    let nc = req.controllers.len();
    Ok(run::parallel(prepared.len(), threads, |j| {
        let p = &prepared[j];
        let c = &req.controllers[j % nc];
        let dir = req.out.join(&p.scenario.name).join(&c.name);
        let opts = Options {
            plots: false,
            limits: req.batch.limits,
            cancel: Some(req.batch.cancel.clone()),
            ..Options::new(dir.clone())
        };
        let target = crate::figures::booth_target(p);
        let row = |status: &str, line: String, metrics, laps| Row {
            scenario: p.scenario.name.clone(),
            controller: c.name.clone(),
            status: status.to_string(),
            line,
            metrics,
            laps,
            dir: dir.clone(),
            target: target.clone(),
        };
        let r = match run::execute(p, &opts) {
            Ok(f) => {
                let status = f.summary["status"].as_str().unwrap_or("error").to_string();
                let line = run::describe(&f);
                row(&status, line, f.summary["metrics"].clone(), f.laps)
            }
            Err(e) => {
                run::record_failure(&dir, &e);
                row("failed", e, crate::metrics::to_json(None), Vec::new())
            }
        };
        eprintln!("{} with {}: {}", r.scenario, r.controller, r.line);
        r
    }))
}

/// A metric as text: integers as they are, others to 4 significant
/// digits (the CSV keeps every digit).
fn short(v: &serde_json::Value) -> String {
    match v.as_f64() {
        None => "-".into(),
        Some(_) if v.is_u64() || v.is_i64() => v.to_string(),
        Some(0.0) => "0".into(),
        Some(x) => {
            let digits = (3 - x.abs().log10().floor() as i32).clamp(0, 6) as usize;
            format!("{x:.digits$}")
        }
    }
}

/// compare.csv: one row per run, the metrics in [`NAMES`] order, empty
/// where null.
pub fn csv_text(rows: &[Row]) -> String {
    let mut out = String::from("scenario,controller,status");
    for n in NAMES {
        out += ",";
        out += n;
    }
    out += "\n";
    for r in rows {
        out += &format!("{},{},{}", r.scenario, r.controller, r.status);
        for n in NAMES {
            out += ",";
            if !r.metrics[n].is_null() {
                out += &r.metrics[n].to_string();
            }
        }
        out += "\n";
    }
    out
}

/// compare.md: the table, then the runs that did not complete.
pub fn markdown(rows: &[Row], window: &str) -> String {
    let mut md = format!(
        "| scenario | controller | status | {} |\n|---|---|---|{}\n",
        NAMES.join(" | "),
        "---|".repeat(NAMES.len())
    );
    for r in rows {
        let vals: Vec<String> = NAMES.iter().map(|n| short(&r.metrics[*n])).collect();
        md += &format!(
            "| {} | {} | {} | {} |\n",
            r.scenario,
            r.controller,
            r.status,
            vals.join(" | ")
        );
    }
    md += &format!("\n{window}\n");
    let stopped: Vec<String> = rows
        .iter()
        .filter(|r| r.status != "completed")
        .map(|r| format!("- {} with {}: {}\n", r.scenario, r.controller, r.line))
        .collect();
    if !stopped.is_empty() {
        md += &format!(
            "\nRuns that did not complete (metrics null):\n\n{}",
            stopped.concat()
        );
    }
    md
}

/// What the window of the metrics is, for compare.md.
pub const WINDOW: &str = "Metrics over the complete laps after the scenario's `skip_laps` \
(laps: every complete lap), measured on the plant's outputs against the scenario's \
Lemniscate (kitesim/README.md, \"Metrics\"); each run's summary.json says its window.";

/// compare.csv, compare.md and the figures; returns the Markdown.
pub fn write(out: &Path, rows: &[Row]) -> Result<String, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    record::write_atomic(&out.join("compare.csv"), csv_text(rows).as_bytes())?;
    let md = markdown(rows, WINDOW);
    record::write_atomic(&out.join("compare.md"), md.as_bytes())?;
    let mut scenarios: Vec<&str> = rows.iter().map(|r| r.scenario.as_str()).collect();
    scenarios.dedup();
    for s in scenarios {
        let runs: Vec<&Row> = rows.iter().filter(|r| r.scenario == s).collect();
        figures(&out.join(s), s, &runs)?;
    }
    Ok(md)
}

/// The overlay figures of one scenario's runs into `dir`.
fn figures(dir: &Path, scenario: &str, runs: &[&Row]) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let names = ["kite.x", "kite.y", "kite.z", "tether.tension"];
    let (mut paths, mut tension, mut lap_power) = (Vec::new(), Vec::new(), Vec::new());
    let mut targets: Vec<&Vec<(f64, f64)>> = Vec::new();
    for r in runs {
        let csv = r.dir.join("results.csv");
        if !csv.is_file() {
            continue;
        }
        // The last two complete laps (the settled flight), else the run.
        let (t0, t1) =
            crate::figures::two_laps(&r.laps).unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
        let cols = crate::figures::read_columns(&csv, &names, &|_, t| t >= t0 && t <= t1)?;
        let flown: Vec<(f64, f64)> = cols[0]
            .iter()
            .zip(&cols[1])
            .zip(&cols[2])
            .map(|((&(_, x), &(_, y)), &(_, z))| {
                (y.atan2(x).to_degrees(), z.atan2(x.hypot(y)).to_degrees())
            })
            .collect();
        let start = cols[3].first().map_or(0.0, |p| p.0);
        paths.push((r.controller.clone(), flown));
        tension.push((
            r.controller.clone(),
            cols[3]
                .iter()
                .map(|&(t, v)| (t - start, v * 1e-3))
                .collect(),
        ));
        lap_power.push((
            r.controller.clone(),
            r.laps
                .iter()
                .map(|l| (l.index as f64, l.mean_power_kw))
                .collect(),
        ));
        if let Some(t) = &r.target {
            if !targets.contains(&t) {
                targets.push(t);
            }
        }
    }
    for (i, t) in targets.iter().enumerate() {
        let name = match i {
            0 => "target".to_string(),
            _ => format!("target {}", i + 1),
        };
        paths.push((name, (*t).clone()));
    }
    let titles = [
        format!("Flown paths (last two laps) and the target figure-8, {scenario}"),
        format!("Mean power per lap, {scenario}"),
        format!("Tether tension at the winch (last two laps), {scenario}"),
    ];
    let figs = [
        (
            "path",
            Chart {
                title: &titles[0],
                x_label: "azimuth (deg)",
                y_label: "elevation (deg)",
                lines: &paths,
                markers: false,
                equal_axes: true,
            },
        ),
        (
            "lap_power",
            Chart {
                title: &titles[1],
                x_label: "lap",
                y_label: "mean power (kW)",
                lines: &lap_power,
                markers: true,
                equal_axes: false,
            },
        ),
        (
            "tension",
            Chart {
                title: &titles[2],
                x_label: "time from the start of the two laps (s)",
                y_label: "tension (kN)",
                lines: &tension,
                markers: false,
                equal_axes: false,
            },
        ),
    ];
    for (stem, c) in &figs {
        chart(dir, stem, c)?;
    }
    Ok(())
}

pub fn default_out() -> PathBuf {
    PathBuf::from("out").join("compare")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controller_arguments_are_checked() {
        let d = tempfile::tempdir().unwrap();
        let f = d.path().join("Alt.fmu");
        std::fs::write(&f, "x").unwrap();
        let arg = |n: &str| format!("{n}={}", f.display());
        let stock = Some(f.clone());
        let ok = controllers(&[arg("alt")], stock.clone()).unwrap();
        assert_eq!(
            ok.iter().map(|c| c.name.as_str()).collect::<Vec<_>>(),
            ["stock", "alt"]
        );
        for (args, stock, needle) in [
            (vec!["alt".to_string()], stock.clone(), "expected NAME=PATH"),
            (vec![arg("a b")], stock.clone(), "the name must be"),
            (vec![arg("stock")], stock.clone(), "stock: name given twice"),
            (vec![arg("x"), arg("x")], None, "x: name given twice"),
            (vec!["x=/nonexistent.fmu".into()], None, "is not a file"),
            (vec![], None, "nothing to compare"),
        ] {
            let e = controllers(&args, stock).unwrap_err();
            assert!(e.contains(needle) && !e.contains('\n'), "{e}");
        }
        assert!(controllers(&[arg("stock")], None).is_ok());
    }

    #[test]
    fn csv_has_the_metrics_columns_and_empty_nulls() {
        let metrics = |x: Option<f64>| {
            serde_json::Value::Object(
                NAMES
                    .iter()
                    .map(|n| {
                        (
                            n.to_string(),
                            x.map_or(serde_json::Value::Null, |x| x.into()),
                        )
                    })
                    .collect(),
            )
        };
        let row = |c: &str, status: &str, x| Row {
            scenario: "defaults".into(),
            controller: c.into(),
            status: status.into(),
            line: "FAILED at t = 3 s in controller: boom".into(),
            metrics: metrics(x),
            laps: Vec::new(),
            dir: PathBuf::from("/nonexistent"),
            target: None,
        };
        let rows = [
            row("stock", "completed", Some(1.5)),
            row("alt", "error", None),
        ];
        let csv = csv_text(&rows);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(
            lines[0],
            format!("scenario,controller,status,{}", NAMES.join(","))
        );
        assert_eq!(
            lines[1],
            format!("defaults,stock,completed{}", ",1.5".repeat(NAMES.len()))
        );
        assert_eq!(
            lines[2],
            format!("defaults,alt,error{}", ",".repeat(NAMES.len()))
        );
        let md = markdown(&rows, WINDOW);
        assert!(md.contains("| defaults | alt | error | - |"), "{md}");
        assert!(
            md.contains("- defaults with alt: FAILED at t = 3 s"),
            "{md}"
        );
    }
}
