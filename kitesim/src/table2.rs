//! `kitesim table2`: the paper's eight cases, run in parallel threads (all
//! instances in this one process, one loaded copy of each FMU), printed
//! beside the paper's Table 2.
//!
//! The two constant-flow cases fly at the mean flow speed that their
//! turbulent partner measured at the kite (the paper's method), so they run
//! after it: `profile.constant_speed` is set from the partner's result.
//!
//! Every case runs twice: in the paper's model (the scenario as written,
//! its `[paper.*]` settings included: one tether link, the authors' four
//! turbulence lines; `DIR/table2.csv`, runs in `DIR/SCENARIO`) and in the
//! converged model (those settings dropped, the FMUs' defaults;
//! `DIR/table2_converged.csv`, runs in `DIR/converged/SCENARIO`). The
//! paper's Table 2 is compared with the first; the second says what a
//! resolved tether and turbulence spectrum change.

use crate::laps::{self, Lap};
use crate::paper::{table2, PaperCase};
use crate::run::{self, FmuCache, Options};
use fmi_master::record;
use fmi_master::scenario::Scenario;
use std::path::{Path, PathBuf};

/// Which model a case runs in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Model {
    /// The scenario as written, `[paper.*]` settings included.
    Paper,
    /// The `[paper.*]` settings dropped: the FMUs' converged defaults.
    Converged,
}

pub const MODELS: [Model; 2] = [Model::Paper, Model::Converged];

impl Model {
    /// Where this model's runs go under the table's output directory.
    pub fn dir(self, out: &Path) -> PathBuf {
        match self {
            Model::Paper => out.to_path_buf(),
            Model::Converged => out.join("converged"),
        }
    }

    fn csv_name(self) -> &'static str {
        match self {
            Model::Paper => "table2.csv",
            Model::Converged => "table2_converged.csv",
        }
    }

    fn title(self) -> &'static str {
        match self {
            Model::Paper => "Paper's model (scenario files as written: one tether link, four turbulence lines)",
            Model::Converged => "Converged model (FMU defaults for the [paper.*] settings: resolved tether and turbulence spectrum)",
        }
    }
}

pub struct Row {
    pub model: Model,
    pub case: &'static str,
    pub tether: u32,
    pub scenario: &'static str,
    pub result: Result<(f64, f64, Vec<Lap>, String), String>,
}

pub struct Request<'a> {
    pub batch: run::Batch<'a>,
    pub out: &'a Path,
}

fn load(req: &Request, model: Model, name: &str) -> Result<Scenario, String> {
    let path = req.batch.scenario_dir.join(format!("{name}.toml"));
    req.batch.load(&path, |s| {
        if model == Model::Converged {
            crate::scenario::converged(s);
        }
        Ok(())
    })
}

fn run_case(
    req: &Request,
    cache: &FmuCache,
    model: Model,
    name: &str,
    constant_speed: Option<f64>,
) -> Result<(f64, f64, Vec<Lap>, String), String> {
    let mut s = load(req, model, name)?;
    if let Some(v) = constant_speed {
        s.add_set(&format!("flow.profile.constant_speed={v}"))?;
    }
    if req.batch.cancel.load(std::sync::atomic::Ordering::Relaxed) != 0 {
        return Err("not run: interrupted".into());
    }
    let p = req.batch.prepare(s, cache)?;
    let out = model.dir(req.out).join(name);
    let f = run::execute(
        &p,
        &Options {
            limits: req.batch.limits,
            cancel: Some(req.batch.cancel.clone()),
            ..Options::new(out)
        },
    )?;
    let line = run::describe(&f);
    match f.outcome {
        fmi_master::master::Outcome::Completed => {
            Ok((f.means.flow_mps, f.means.power_kw, f.laps, line))
        }
        _ => Err(line),
    }
}

/// Run the cases of both models on `threads` worker threads
/// ([`run::parallel`]); rows in Table 2's order, the paper's model first.
/// The turbulent cases run first, then the constant-flow cases at their
/// partners' mean flow.
pub fn run_all(req: &Request, threads: usize) -> Vec<Row> {
    let cache = req.batch.cache();
    let cases = table2();
    let n = cases.len();
    let job = |job: usize, constant: Option<Result<f64, String>>| -> Row {
        let (model, i) = (MODELS[job / n], job % n);
        let PaperCase {
            case,
            tether_m: tether,
            scenario,
            ..
        } = &cases[i];
        let (case, tether, scenario) = (case.as_str(), *tether, scenario.as_str());
        let result = match constant {
            Some(Err(e)) => Err(e),
            Some(Ok(v)) => run_case(req, &cache, model, scenario, Some(v)),
            None => run_case(req, &cache, model, scenario, None),
        };
        let tag = if model == Model::Paper {
            ""
        } else {
            " (converged)"
        };
        match &result {
            Ok((.., line)) => eprintln!("{scenario}{tag}: {line}"),
            Err(e) => eprintln!("{scenario}{tag}: {e}"),
        }
        Row {
            model,
            case,
            tether,
            scenario,
            result,
        }
    };
    let (turbulent, constant): (Vec<usize>, Vec<usize>) =
        (0..MODELS.len() * n).partition(|&job| partner(job % n).is_none());
    let first = run::parallel(turbulent.len(), threads, |k| job(turbulent[k], None));
    let second = run::parallel(constant.len(), threads, |k| {
        let c = constant[k];
        let i = c % n;
        let twin = partner(i).map(|j| c - i + j);
        let speed = twin.map(|t| {
            match turbulent
                .iter()
                .position(|&x| x == t)
                .map(|k| &first[k].result)
            {
                Some(Ok((flow, ..))) => Ok(*flow),
                _ => Err(format!(
                    "{} did not complete, so its constant-flow twin has no speed",
                    cases[t % n].scenario
                )),
            }
        });
        job(c, speed)
    });
    let mut rows: Vec<(usize, Row)> = turbulent
        .into_iter()
        .zip(first)
        .chain(constant.into_iter().zip(second))
        .collect();
    rows.sort_by_key(|r| r.0);
    rows.into_iter().map(|r| r.1).collect()
}

/// The turbulent case whose mean flow a constant case flies at.
fn partner(i: usize) -> Option<usize> {
    let cases = table2();
    let target = cases[i].scenario.strip_prefix("const-")?;
    cases.iter().position(|c| c.scenario == target)
}

fn cp(power_kw: f64, flow: f64) -> f64 {
    laps::power_coefficient(power_kw, flow)
}

/// One model's rows: its CSV text and its Markdown table and ratios.
fn table(model: Model, rows: &[Row]) -> (String, String) {
    let mut csv = String::from("case,tether_m,mean_flow_mps,mean_power_kw\n");
    let mut md = format!(
        "### {}\n\n| case | tether (m) | flow ours (m/s) | flow paper | power ours (kW) | power paper | Cp ours | Cp paper | Cp ours / paper |\n|---|---|---|---|---|---|---|---|---|\n",
        model.title()
    );
    let rows: Vec<&Row> = rows.iter().filter(|r| r.model == model).collect();
    let mut notes = String::new();
    for (r, c) in rows.iter().zip(table2()) {
        let (pf, pp) = (c.flow_mps, c.power_kw);
        match &r.result {
            Ok((f, p, ..)) => {
                csv += &format!("{},{},{f},{p}\n", r.case, r.tether);
                md += &format!(
                    "| {} | {} | {f:.3} | {pf} | {p:.2} | {pp} | {:.3} | {:.3} | {:+.1} % |\n",
                    r.case,
                    r.tether,
                    cp(*p, *f),
                    cp(pp, pf),
                    100.0 * (cp(*p, *f) / cp(pp, pf) - 1.0)
                );
            }
            Err(e) => {
                csv += &format!("{},{},,\n", r.case, r.tether);
                md += &format!(
                    "| {} | {} | stopped | {pf} | stopped | {pp} | - | {:.3} | - |\n",
                    r.case,
                    r.tether,
                    cp(pp, pf)
                );
                notes += &format!("- {}: {e}\n", r.scenario);
            }
        }
    }
    if !notes.is_empty() {
        md += &format!("\nRuns that did not complete:\n\n{notes}");
    }
    md += "\nTurbulent / constant-flow mean power:\n\n";
    // The paper's ratios are those of its powers (its text rounds them
    // alike: 90.5 % and 87.2 %).
    let cases = table2();
    for (i, c) in cases.iter().enumerate() {
        let Some(t) = partner(i).map(|j| &cases[j]) else {
            continue;
        };
        let (turb, cons) = (t.scenario.as_str(), c.scenario.as_str());
        let paper = format!("{:.1}", 100.0 * t.power_kw / c.power_kw);
        let get = |s: &str| {
            rows.iter()
                .find(|r| r.scenario == s)
                .and_then(|r| r.result.as_ref().ok())
        };
        match (get(turb), get(cons)) {
            (Some(t), Some(c)) => {
                md += &format!("- {turb}: {:.1} % (paper {paper} %)\n", 100.0 * t.1 / c.1)
            }
            _ => md += &format!("- {turb}: not available (paper {paper} %)\n"),
        }
    }
    (csv, md)
}

/// table2.csv (paper's model), table2_converged.csv, table2.md (both) and
/// the per-lap comparison figures (paper's model); returns the Markdown.
pub fn write(out: &Path, rows: &[Row]) -> Result<String, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut md = String::new();
    for model in MODELS {
        let (csv, text) = table(model, rows);
        record::write_atomic(&out.join(model.csv_name()), csv.as_bytes())?;
        if !md.is_empty() {
            md += "\n";
        }
        md += &text;
    }
    let rows: Vec<&Row> = rows.iter().filter(|r| r.model == Model::Paper).collect();
    record::write_atomic(&out.join("table2.md"), md.as_bytes())?;
    paper_figures(out, &rows)?;
    for (stem, turb, cons) in [
        ("fig7_msr_lap_power", "msr-125", "const-msr-125"),
        ("fig8_adcp_lap_power", "adcp-125", "const-adcp-125"),
    ] {
        let laps = |s: &str| -> Option<(String, Vec<(f64, f64)>)> {
            let r = rows.iter().find(|r| r.scenario == s)?;
            let laps = &r.result.as_ref().ok()?.2;
            Some((
                s.to_string(),
                laps.iter()
                    .map(|l| (l.index as f64, l.mean_power_kw))
                    .collect(),
            ))
        };
        let lines: Vec<_> = [laps(turb), laps(cons)].into_iter().flatten().collect();
        if !lines.is_empty() {
            let title = format!("Mean power per lap: {turb} against constant flow");
            crate::chart::chart(
                out,
                stem,
                &crate::chart::Chart {
                    title: &title,
                    x_label: "lap",
                    y_label: "mean power (kW)",
                    lines: &lines,
                    markers: true,
                    equal_axes: false,
                },
            )?;
        }
    }
    Ok(md)
}

/// Columns `names` of a results.csv between t0 and t1, time shifted to t0.
fn read_window(
    path: &Path,
    names: &[&str],
    t0: f64,
    t1: f64,
) -> Result<Vec<Vec<(f64, f64)>>, String> {
    let cols = crate::figures::read_columns(path, names, &|_, t| t >= t0 && t <= t1)?;
    Ok(cols
        .into_iter()
        .map(|c| c.into_iter().map(|(t, v)| (t - t0, v)).collect())
        .collect())
}

/// Fig. 4-6 as in the paper: MSR and ADCP (125 m) on one figure, over the
/// last two complete laps of each run, time from the start of those laps.
fn paper_figures(out: &Path, rows: &[&Row]) -> Result<(), String> {
    let figs = [
        (
            "fig4_flow_speed",
            "kite.flow_speed",
            1.0,
            "Flow speed at the kite's centre of mass, two laps",
            "flow speed (m/s)",
        ),
        (
            "fig5_kite_speed",
            "kite.speed",
            1.0,
            "Kite speed, two laps",
            "kite speed (m/s)",
        ),
        (
            "fig6_tether_tension",
            "tether.tension",
            1e-3,
            "Tether tension at the winch, two laps",
            "tension (kN)",
        ),
    ];
    let names: Vec<&str> = figs.iter().map(|f| f.1).collect();
    let mut data = Vec::new();
    for scen in ["msr-125", "adcp-125"] {
        let Some(Row {
            result: Ok((_, _, laps, _)),
            ..
        }) = rows.iter().find(|r| r.scenario == scen)
        else {
            continue;
        };
        if laps.len() < 2 {
            continue;
        }
        let (t0, t1) = (laps[laps.len() - 2].t_start, laps[laps.len() - 1].t_end);
        data.push((
            scen,
            read_window(&out.join(scen).join("results.csv"), &names, t0, t1)?,
        ));
    }
    if data.is_empty() {
        return Ok(());
    }
    for (k, (stem, _, scale, title, ylabel)) in figs.iter().enumerate() {
        let lines: Vec<crate::chart::Line> = data
            .iter()
            .map(|(s, cols)| {
                (
                    s.to_string(),
                    cols[k].iter().map(|&(t, v)| (t, v * scale)).collect(),
                )
            })
            .collect();
        let c = crate::chart::Chart {
            title,
            x_label: "time from the start of the two laps (s)",
            y_label: ylabel,
            lines: &lines,
            markers: false,
            equal_axes: false,
        };
        crate::chart::chart(out, stem, &c)?;
    }
    Ok(())
}

pub fn default_out() -> PathBuf {
    PathBuf::from("out").join("table2")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lap(index: usize, p: f64) -> Lap {
        Lap {
            index,
            t_start: index as f64 * 10.0,
            t_end: index as f64 * 10.0 + 10.0,
            mean_power_kw: p,
            mean_flow_mps: 1.4,
        }
    }

    fn rows() -> Vec<Row> {
        MODELS
            .iter()
            .flat_map(|&model| table2().iter().map(move |c| (model, c)))
            .map(|(model, c)| Row {
                model,
                case: &c.case,
                tether: c.tether_m,
                scenario: &c.scenario,
                result: if c.scenario == "adcp-50" && model == Model::Paper {
                    Err("stopped at t = 3 s".into())
                } else {
                    let p = match (c.scenario.as_str(), model) {
                        ("const-msr-125", _) => 20.0,
                        (_, Model::Paper) => 18.0,
                        (_, Model::Converged) => 15.0,
                    };
                    Ok((1.5, p, vec![lap(1, 1.0)], String::new()))
                },
            })
            .collect()
    }

    #[test]
    fn table_files_hold_every_case_of_both_models_and_the_ratios() {
        let d = tempfile::tempdir().unwrap();
        let md = write(d.path(), &rows()).unwrap();
        let csv = std::fs::read_to_string(d.path().join("table2.csv")).unwrap();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "case,tether_m,mean_flow_mps,mean_power_kw");
        assert_eq!(lines.len(), 9);
        assert_eq!(lines[1], "msr,50,1.5,18");
        assert_eq!(lines[3], "const-msr,125,1.5,20");
        assert_eq!(lines[5], "adcp,50,,");
        let conv = std::fs::read_to_string(d.path().join("table2_converged.csv")).unwrap();
        let lines: Vec<&str> = conv.lines().collect();
        assert_eq!(lines.len(), 9);
        assert_eq!(lines[0], "case,tether_m,mean_flow_mps,mean_power_kw");
        assert_eq!(lines[1], "msr,50,1.5,15");
        assert_eq!(lines[5], "adcp,50,1.5,15");
        assert!(md.contains("- msr-125: 90.0 % (paper 90.5 %)"), "{md}");
        assert!(md.contains("- msr-125: 75.0 % (paper 90.5 %)"), "{md}");
        assert!(md.contains("- adcp-50: stopped at t = 3 s"), "{md}");
        // Cp = 18e3 / (0.5 * 1000 * 10 * 1.5^3) = 1.067; (unrounded) -34.7 %
        assert!(
            md.contains("| msr | 125 | 1.500 | 1.43 | 18.00 | 23.9 | 1.067 | 1.635 | -34.7 % |"),
            "{md}"
        );
        let paper = md.find("### Paper's model").unwrap();
        let converged = md.find("### Converged model").unwrap();
        assert!(paper < converged, "{md}");
        assert!(d.path().join("fig7_msr_lap_power.png").exists());
    }

    #[test]
    fn models_have_their_own_run_directories() {
        let out = Path::new("/x");
        assert_eq!(Model::Paper.dir(out), PathBuf::from("/x"));
        assert_eq!(Model::Converged.dir(out), PathBuf::from("/x/converged"));
    }

    #[test]
    fn constant_cases_follow_their_turbulent_partner() {
        let scenario = |j: usize| table2()[j].scenario.as_str();
        assert_eq!(partner(2).map(scenario), Some("msr-125"));
        assert_eq!(partner(6).map(scenario), Some("adcp-125"));
        assert_eq!(partner(0), None);
    }
}
