//! The figures of one run, like the paper's: Fig. 4-6 over two laps, the
//! power, the mean power per lap, the flown path against the target
//! figure-8, and Fig. 3 ([`crate::flowplane`]).

use crate::chart::{chart, Chart};
use crate::laps::Lap;
use fmi_master::record::{series, Recorder};
use fmi_master::run::Prepared;
use std::path::Path;

/// Series kept in memory for the figures (at the output interval).
pub const SERIES: [&str; 8] = [
    "kite.flow_speed",
    "kite.speed",
    "tether.tension",
    "power",
    "kite.x",
    "kite.y",
    "kite.z",
    "tether.length",
];

/// Two complete laps for Fig. 4-6: the last two complete laps of the
/// statistics window (the flight has settled there).
fn two_laps(laps: &[Lap]) -> Option<(f64, f64)> {
    match laps.len() {
        0 => None,
        1 => Some((laps[0].t_start, laps[0].t_end)),
        n => Some((laps[n - 2].t_start, laps[n - 1].t_end)),
    }
}

/// The plots of one run.
pub fn run_plots(dir: &Path, p: &Prepared, rec: &Recorder, laps: &[Lap]) -> Result<(), String> {
    let t = &rec.series_t;
    let (t0, t1) = two_laps(laps).unwrap_or((
        t.first().copied().unwrap_or(0.0),
        t.last().copied().unwrap_or(0.0),
    ));
    let window = |name: &str, scale: f64| -> Option<Vec<(f64, f64)>> {
        let v = series(rec, name)?;
        Some(
            t.iter()
                .zip(v)
                .filter(|(t, _)| **t >= t0 && **t <= t1)
                .map(|(t, v)| (*t, v * scale))
                .collect(),
        )
    };
    let what = if laps.is_empty() {
        "whole run"
    } else {
        "two laps"
    };
    let figs = [
        (
            "fig4_flow_speed",
            "kite.flow_speed",
            1.0,
            "Flow speed at the kite's centre of mass",
            "flow speed (m/s)",
        ),
        (
            "fig5_kite_speed",
            "kite.speed",
            1.0,
            "Kite speed",
            "kite speed (m/s)",
        ),
        (
            "fig6_tether_tension",
            "tether.tension",
            1e-3,
            "Tether tension at the winch",
            "tension (kN)",
        ),
        (
            "power",
            "power",
            1e-3,
            "Mechanical power at the winch",
            "power (kW)",
        ),
    ];
    for (stem, name, scale, title, ylabel) in figs {
        if let Some(pts) = window(name, scale) {
            let title = format!("{title} ({what}), {}", p.scenario.name);
            chart(
                dir,
                stem,
                &Chart {
                    title: &title,
                    x_label: "time (s)",
                    y_label: ylabel,
                    lines: &[(name.to_string(), pts)],
                    markers: false,
                    equal_axes: false,
                },
            )?;
        }
    }
    if !laps.is_empty() {
        let pts: Vec<(f64, f64)> = laps
            .iter()
            .map(|l| (l.index as f64, l.mean_power_kw))
            .collect();
        let title = format!("Mean power per lap, {}", p.scenario.name);
        chart(
            dir,
            "lap_power",
            &Chart {
                title: &title,
                x_label: "lap",
                y_label: "mean power (kW)",
                lines: &[(p.scenario.name.clone(), pts)],
                markers: true,
                equal_axes: false,
            },
        )?;
    }
    path_plot(dir, p, rec, laps)?;
    // Fig. 3 needs a flow FMU with the standard query interface; without
    // one (or if it refuses the plane's points) the run's results stand.
    if let Err(e) = crate::flowplane::fig3(dir, p, t1) {
        eprintln!("kitesim: warning: {e}");
    }
    Ok(())
}

/// The flown path against the target figure-8, in azimuth/elevation
/// (degrees): lambda = atan2(y, x), phi = atan2(z, sqrt(x^2 + y^2)).
fn path_plot(dir: &Path, p: &Prepared, rec: &Recorder, laps: &[Lap]) -> Result<(), String> {
    let (Some(x), Some(y), Some(z)) = (
        series(rec, "kite.x"),
        series(rec, "kite.y"),
        series(rec, "kite.z"),
    ) else {
        return Ok(());
    };
    let start = laps.first().map(|l| l.t_start).unwrap_or(0.0);
    let flown: Vec<(f64, f64)> = rec
        .series_t
        .iter()
        .enumerate()
        .filter(|(_, t)| **t >= start)
        .map(|(i, _)| {
            (
                y[i].atan2(x[i]).to_degrees(),
                z[i].atan2(x[i].hypot(y[i])).to_degrees(),
            )
        })
        .collect();
    let mut lines = vec![("flown".to_string(), flown)];
    if let Some(target) = booth_target(p) {
        lines.push(("target (Lemniscate of Booth)".to_string(), target));
    }
    let title = format!("Flown path and target figure-8, {}", p.scenario.name);
    chart(
        dir,
        "path",
        &Chart {
            title: &title,
            x_label: "azimuth (deg)",
            y_label: "elevation (deg)",
            lines: &lines,
            markers: false,
            equal_axes: true,
        },
    )
}

/// The controller's target path from its parameters (docs/REFERENCE_KITE.md:
/// lambda(st) = lambda0 + a sin(st) / (1 + (a/b)^2 cos^2(st)),
/// phi(st) = phi0 + (a/b)^2 sin(st) cos(st) / (1 + (a/b)^2 cos^2(st))).
fn booth_target(p: &Prepared) -> Option<Vec<(f64, f64)>> {
    let a = p.real_parameter("controller", "path.a")?;
    let b = p.real_parameter("controller", "path.b")?;
    let phi0 = p.real_parameter("controller", "path.mean_elevation")?;
    let lam0 = p.real_parameter("controller", "path.mean_azimuth")?;
    let r2 = (a / b).powi(2);
    Some(
        (0..=400)
            .map(|i| {
                let st = std::f64::consts::TAU * i as f64 / 400.0;
                let d = 1.0 + r2 * st.cos().powi(2);
                (
                    (lam0 + a * st.sin() / d).to_degrees(),
                    (phi0 + r2 * st.sin() * st.cos() / d).to_degrees(),
                )
            })
            .collect(),
    )
}
