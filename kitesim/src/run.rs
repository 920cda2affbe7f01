//! One kite run: fmi-master's checked run ([`prepare`]) executed with the
//! lap statistics beside the results file, then the figures and
//! summary.json (the master's entries plus mean power, flow, Cp and laps).

use crate::laps::{self, Lap, Laps, Means};
use crate::scenario::Study;
use fmi_master::master::{self, Outcome};
use fmi_master::record;
pub use fmi_master::run::{prepare, FmuCache, Prepared};
use serde_json::json;
use std::path::PathBuf;

/// The numbers of a finished run.
pub struct Finished {
    pub summary: serde_json::Value,
    pub means: Means,
    pub outcome: Outcome,
    pub laps: Vec<Lap>,
}

pub struct Options {
    pub out: PathBuf,
    pub plots: bool,
    pub progress: bool,
    pub csv: bool,
}

/// Run and write everything into `opts.out`: results.csv and log.txt (the
/// master), the figures and summary.json. A run that an FMU stops still
/// writes its results so far, with the reason in summary.json.
pub fn execute(p: &Prepared, opts: &Options) -> Result<Finished, String> {
    let study = Study::of(&p.scenario)?;
    let mut laps = Laps::new(&master::layout(&p.members()));
    let run = fmi_master::run::execute(
        p,
        &fmi_master::run::Options {
            out: opts.out.clone(),
            progress: opts.progress,
            csv: opts.csv,
        },
        &mut laps,
        &crate::figures::SERIES,
    )?;
    let means = laps.means(study.skip_laps);
    if opts.plots {
        crate::figures::run_plots(&opts.out, p, &run.recorder, &laps.laps)?;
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

/// The one-line result of a run for the terminal.
pub fn describe(f: &Finished) -> String {
    let head = format!(
        "mean power {:.2} kW, mean flow {:.3} m/s, {} laps",
        f.means.power_kw,
        f.means.flow_mps,
        f.laps.len()
    );
    match &f.outcome {
        Outcome::Completed => head,
        Outcome::Discarded {
            time,
            role,
            message,
        } => format!("{head}; STOPPED at t = {time} s: {role} discarded the step: {message}"),
        Outcome::Failed {
            time,
            role,
            message,
        } => format!("{head}; FAILED at t = {time} s in {role}: {message}"),
    }
}
