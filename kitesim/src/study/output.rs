//! What a study writes from its runs' summary.json files (whoever ran
//! them: this process or a Dask worker): runs.csv, ratios.csv and
//! ratios_summary.csv (constant-flow pairs), and the figures.

use super::expand::Run;
use super::file::StudyFile;
use super::run;
use super::stats::{self, Interval};
use crate::chart::{self, Band, IntervalChart};
use fmi_master::record;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;

/// A metric of a run's summary.json: in its `metrics` object, else at
/// its top level.
pub fn metric<'a>(summary: &'a Value, name: &str) -> Option<&'a Value> {
    summary
        .get("metrics")
        .and_then(|m| m.get(name))
        .or_else(|| summary.get(name))
        .filter(|v| !v.is_null())
}

fn number(summary: &Value, name: &str) -> Option<f64> {
    metric(summary, name)?.as_f64().filter(|x| x.is_finite())
}

/// A JSON value as a CSV field: numbers as serde_json writes them, null
/// as an empty field.
fn field(v: Option<&Value>) -> String {
    match v {
        None | Some(Value::Null) => String::new(),
        Some(Value::String(s)) => s.clone(),
        Some(v) => v.to_string(),
    }
}

/// The result of writing the study's files.
pub struct Written {
    pub all_completed: bool,
    /// For the terminal: status counts and the ratios.
    pub text: String,
}

/// A run's summary.json, or None if the run has none yet.
type Summaries = Vec<Option<Value>>;

fn csv_bytes(rows: &[Vec<String>]) -> Result<Vec<u8>, String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.write_record(r).map_err(|e| e.to_string())?;
    }
    w.into_inner().map_err(|e| e.to_string())
}

/// runs.csv, ratios.csv, ratios_summary.csv and the figures.
pub fn write_all(out: &Path, f: &StudyFile, runs: &[Run]) -> Result<Written, String> {
    let summaries: Summaries = runs.iter().map(|r| run::summary(out, &r.run_id)).collect();
    let mut order: Vec<usize> = (0..runs.len()).collect();
    order.sort_by(|&a, &b| runs[a].run_id.cmp(&runs[b].run_id));
    let mut rows = vec![super::expand::columns(f)];
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    for &i in &order {
        let (r, s) = (&runs[i], &summaries[i]);
        let status = match s {
            Some(s) => run::status(s).to_string(),
            None => "missing".to_string(),
        };
        *counts.entry(status.clone()).or_default() += 1;
        let mut row = vec![
            r.run_id.clone(),
            r.scenario.clone(),
            r.controller.clone(),
            r.seed.map(|s| s.to_string()).unwrap_or_default(),
        ];
        row.extend(r.values.iter().map(|(_, v)| super::check::text(v)));
        row.push(status);
        row.extend(
            super::METRICS
                .iter()
                .map(|m| field(s.as_ref().and_then(|s| metric(s, m)))),
        );
        rows.push(row);
    }
    record::write_atomic(&out.join("runs.csv"), &csv_bytes(&rows)?)?;
    let mut text = String::from("runs:");
    for (k, n) in &counts {
        text += &format!(" {n} {k}");
    }
    text += "\n";
    text += &ratios(out, f, runs, &summaries)?;
    figures(out, f, runs, &summaries)?;
    Ok(Written {
        all_completed: counts.keys().all(|k| k == "completed"),
        text,
    })
}

fn interval_text(i: &Interval) -> String {
    format!(
        "{:.4} (95 % t-interval {:.4} to {:.4}, n = {})",
        i.mean, i.low, i.high, i.n
    )
}

/// ratios.csv: the turbulent/constant ratio of [`super::RATIO_METRIC`] of
/// every constant-flow run and its partner (one row per seed);
/// ratios_summary.csv: its mean and 95 % t-interval over the seeds of
/// each pair of scenarios, controller and values. Returns the summary's
/// lines for the terminal.
fn ratios(
    out: &Path,
    f: &StudyFile,
    runs: &[Run],
    summaries: &Summaries,
) -> Result<String, String> {
    let varied: Vec<String> = f.varied().iter().map(|p| p.name.clone()).collect();
    let m = super::RATIO_METRIC;
    let mut head: Vec<String> = [
        "turbulent_run_id",
        "constant_run_id",
        "turbulent",
        "constant",
        "controller",
        "seed",
    ]
    .map(String::from)
    .into();
    head.extend(varied.iter().cloned());
    head.extend([
        format!("turbulent_{m}"),
        format!("constant_{m}"),
        "ratio".into(),
    ]);
    let mut rows: Vec<(Vec<String>, Vec<String>)> = Vec::new();
    let mut groups: BTreeMap<Vec<String>, Vec<f64>> = BTreeMap::new();
    for (i, r) in runs.iter().enumerate() {
        let Some(n) = &r.needs else { continue };
        let t = &runs[n.index];
        let get = |k: usize| {
            summaries[k]
                .as_ref()
                .filter(|s| run::status(s) == "completed")
                .and_then(|s| number(s, m))
        };
        let (pt, pc) = (get(n.index), get(i));
        let ratio = pt.zip(pc).map(|(a, b)| a / b).filter(|x| x.is_finite());
        let values: Vec<String> = r
            .values
            .iter()
            .map(|(_, v)| super::check::text(v))
            .collect();
        let mut key = vec![t.scenario.clone(), r.scenario.clone(), r.controller.clone()];
        key.extend(values.iter().cloned());
        let mut row = vec![
            t.run_id.clone(),
            r.run_id.clone(),
            t.scenario.clone(),
            r.scenario.clone(),
            r.controller.clone(),
            r.seed.map(|s| s.to_string()).unwrap_or_default(),
        ];
        row.extend(values);
        let num = |x: Option<f64>| x.map(|x| x.to_string()).unwrap_or_default();
        row.extend([num(pt), num(pc), num(ratio)]);
        groups.entry(key.clone()).or_default().extend(ratio);
        rows.push((key, row));
    }
    if rows.is_empty() {
        return Ok(String::new());
    }
    // Grouped by pair, controller and values, by seed within.
    rows.sort_by(|a, b| (&a.0, seed_of(&a.1)).cmp(&(&b.0, seed_of(&b.1))));
    let per_seed: Vec<Vec<String>> = std::iter::once(head)
        .chain(rows.into_iter().map(|r| r.1))
        .collect();
    record::write_atomic(&out.join("ratios.csv"), &csv_bytes(&per_seed)?)?;
    let mut head: Vec<String> = ["turbulent", "constant", "controller"]
        .map(String::from)
        .into();
    head.extend(varied.iter().cloned());
    head.extend(["n", "mean_ratio", "ci95_low", "ci95_high"].map(String::from));
    let mut summary = vec![head];
    let mut text = format!("turbulent/constant {m} (mean and 95 % t-interval over seeds):\n");
    for (key, ratios) in &groups {
        let mut row = key.clone();
        match stats::interval(ratios) {
            Some(i) => {
                row.extend([
                    i.n.to_string(),
                    i.mean.to_string(),
                    i.low.to_string(),
                    i.high.to_string(),
                ]);
                text += &format!("  {}: {}\n", key.join(" "), interval_text(&i));
            }
            None => {
                row.extend(["0".into(), String::new(), String::new(), String::new()]);
                text += &format!("  {}: no completed pair\n", key.join(" "));
            }
        }
        summary.push(row);
    }
    record::write_atomic(&out.join("ratios_summary.csv"), &csv_bytes(&summary)?)?;
    Ok(text)
}

fn seed_of(row: &[String]) -> i64 {
    row[5].parse().unwrap_or(i64::MIN)
}

/// A value on a figure's axis: a number (a Boolean as 0/1).
fn axis_value(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        toml::Value::Boolean(b) => Some(f64::from(u8::from(*b))),
        _ => None,
    }
}

/// Which axis of the expansion each varied parameter is on: a grid
/// parameter its own, a `[[linked]]` group one for all of it, `[random]`
/// None (scattered values).
fn axes(f: &StudyFile) -> Vec<Option<usize>> {
    let grid = (0..f.grid.len()).map(Some);
    let linked = f
        .linked
        .iter()
        .enumerate()
        .flat_map(|(j, g)| g.iter().map(move |_| Some(f.grid.len() + j)));
    let random = f.random.iter().flat_map(|r| r.ranges.iter().map(|_| None));
    grid.chain(linked).chain(random).collect()
}

/// The most series of one figure before the other parameters' values are
/// pooled into one series per scenario and controller.
const MAX_SERIES: usize = 8;

/// The completed runs' values of a metric, with their run.
fn completed<'a>(runs: &'a [Run], summaries: &Summaries, m: &str) -> Vec<(&'a Run, f64)> {
    runs.iter()
        .zip(summaries)
        .filter_map(|(r, s)| {
            let s = s.as_ref().filter(|s| run::status(s) == "completed")?;
            Some((r, number(s, m)?))
        })
        .collect()
}

/// DIR/figures/METRIC-vs-PARAMETER.{png,svg} for each metric and each
/// numeric varied parameter: at each value of the parameter the mean and
/// 95 % t-interval of the completed runs there, over the seeds; one
/// series per scenario, controller and values of the other grid and
/// linked parameters (pooled when that would be more than
/// [`MAX_SERIES`] series, and always over `[random]` ones).
/// DIR/figures/METRIC-map-P-Q.{png,svg}: for each two numeric parameters
/// on different grid or linked axes, the mean over the seeds (and the
/// other parameters) on a map, one per scenario and controller.
fn figures(out: &Path, f: &StudyFile, runs: &[Run], summaries: &Summaries) -> Result<(), String> {
    let dir = out.join("figures");
    let varied = f.varied();
    let axes = axes(f);
    let numeric: Vec<usize> = (0..varied.len())
        .filter(|&k| runs.iter().all(|r| axis_value(&r.values[k].1).is_some()))
        .collect();
    for m in super::METRICS {
        let done = completed(runs, summaries, m);
        if done.is_empty() {
            continue;
        }
        std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        for &k in &numeric {
            against(&dir, m, k, &varied, &axes, &done)?;
        }
        for (i, &k) in numeric.iter().enumerate() {
            for &l in &numeric[i + 1..] {
                if axes[k].is_some() && axes[l].is_some() && axes[k] != axes[l] {
                    map(&dir, m, (k, l), &varied, &done)?;
                }
            }
        }
    }
    Ok(())
}

/// A run's scenario and controller, as a series name.
fn who(r: &Run) -> String {
    format!("{} {}", r.scenario, r.controller)
}

/// Metric `m` against varied parameter `k`.
fn against(
    dir: &Path,
    m: &str,
    k: usize,
    varied: &[&super::file::Param],
    axes: &[Option<usize>],
    done: &[(&Run, f64)],
) -> Result<(), String> {
    let others: Vec<usize> = (0..varied.len())
        .filter(|&j| j != k && axes[j].is_some() && axes[j] != axes[k])
        .collect();
    let name = |r: &Run, split: bool| {
        let mut s = who(r);
        for &j in others.iter().filter(|_| split) {
            s += &format!(" {}={}", varied[j].name, super::check::text(&r.values[j].1));
        }
        s
    };
    let distinct = |split: bool| {
        let mut names: Vec<String> = done.iter().map(|(r, _)| name(r, split)).collect();
        names.sort();
        names.dedup();
        names.len()
    };
    let split = distinct(true) <= MAX_SERIES;
    let mut by: BTreeMap<String, BTreeMap<u64, (f64, Vec<f64>)>> = BTreeMap::new();
    for (r, y) in done {
        let x = axis_value(&r.values[k].1).unwrap_or(f64::NAN);
        let at = by
            .entry(name(r, split))
            .or_default()
            .entry(x.to_bits())
            .or_insert((x, Vec::new()));
        at.1.push(*y);
    }
    let series: Vec<Band> = by
        .into_iter()
        .map(|(name, pts)| {
            let mut v: Vec<(f64, f64, f64, f64)> = pts
                .into_values()
                .filter_map(|(x, ys)| stats::interval(&ys).map(|i| (x, i.mean, i.low, i.high)))
                .collect();
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
            (name, v)
        })
        .collect();
    let p = &varied[k].name;
    let pooled = if split || others.is_empty() {
        "over seeds"
    } else {
        "over seeds and the other parameters"
    };
    let title = format!("{m} against {p}");
    chart::intervals(
        dir,
        &format!("{m}-vs-{p}"),
        &IntervalChart {
            title: &title,
            x_label: p,
            y_label: &format!("{m}: mean, 95 % t-interval {pooled}"),
            series: &series,
            lines: axes[k].is_some(),
        },
    )
}

/// The mean of metric `m` over parameters `k` (x) and `l` (y), a map per
/// scenario and controller.
fn map(
    dir: &Path,
    m: &str,
    (k, l): (usize, usize),
    varied: &[&super::file::Param],
    done: &[(&Run, f64)],
) -> Result<(), String> {
    let mut groups: BTreeMap<String, Vec<(f64, f64, f64)>> = BTreeMap::new();
    for (r, y) in done {
        let x = |j: usize| axis_value(&r.values[j].1).unwrap_or(f64::NAN);
        groups.entry(who(r)).or_default().push((x(k), x(l), *y));
    }
    let one = groups.len() == 1;
    for (g, pts) in groups {
        let sorted = |i: usize| {
            let mut v: Vec<f64> = pts.iter().map(|p| if i == 0 { p.0 } else { p.1 }).collect();
            v.sort_by(f64::total_cmp);
            v.dedup();
            v
        };
        let (xs, ys) = (sorted(0), sorted(1));
        let cell = |x: f64, y: f64| {
            let v: Vec<f64> = pts
                .iter()
                .filter(|p| p.0 == x && p.1 == y)
                .map(|p| p.2)
                .collect();
            stats::interval(&v).map_or(f64::NAN, |i| i.mean)
        };
        let values: Vec<Vec<f64>> = ys
            .iter()
            .map(|&y| xs.iter().map(|&x| cell(x, y)).collect())
            .collect();
        let (p, q) = (&varied[k].name, &varied[l].name);
        let mut stem = format!("{m}-map-{p}-{q}");
        if !one {
            stem += &format!("-{}", g.replace(' ', "-"));
        }
        let title = format!("{m} ({g}), mean over seeds");
        chart::heat_map(dir, &stem, &title, [p, q, m], &xs, &ys, &values)?;
    }
    Ok(())
}
