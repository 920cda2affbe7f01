//! The figures of one run, like the paper's: Fig. 4-6 over two laps, the
//! power, the mean power per lap, the flown path against the target
//! figure-8, and Fig. 3 ([`crate::flowplane`]).

use crate::chart::{chart, Chart};
use crate::laps::Lap;
use fmi_master::run::Prepared;
use std::path::Path;

/// The figures of a run (each a PNG and an SVG).
pub const STEMS: [&str; 7] = [
    "fig3_flow_plane",
    "fig4_flow_speed",
    "fig5_kite_speed",
    "fig6_tether_tension",
    "power",
    "lap_power",
    "path",
];

/// The outputs the figures read from results.csv.
const SERIES: [&str; 7] = [
    "kite.flow_speed",
    "kite.speed",
    "tether.tension",
    "power",
    "kite.x",
    "kite.y",
    "kite.z",
];

/// At most this many rows are read for a whole-run line (the path, or
/// every series of a run without laps); longer runs are read every n-th
/// row. A 900-pixel-wide figure shows no more, and the standard runs
/// (12,001-20,001 rows) are read whole.
const MAX_POINTS: u64 = 50_000;

/// Columns `names` of the results file `path` at the rows where
/// `keep(row index, time)`: (time, value) per name (empty for a name the
/// file lacks). The file is streamed: only the kept values are held.
pub fn read_columns(
    path: &Path,
    names: &[&str],
    keep: &dyn Fn(u64, f64) -> bool,
) -> Result<Vec<Vec<(f64, f64)>>, String> {
    let err = |e: csv::Error| format!("{}: {e}", path.display());
    let mut r = csv::Reader::from_path(path).map_err(err)?;
    let h = r.headers().map_err(err)?.clone();
    let cols: Vec<Option<usize>> = names
        .iter()
        .map(|n| h.iter().position(|x| x == *n))
        .collect();
    let mut out = vec![Vec::new(); names.len()];
    let mut rec = csv::ByteRecord::new();
    let number = |b: &[u8]| std::str::from_utf8(b).ok()?.parse::<f64>().ok();
    let mut i = 0;
    while r.read_byte_record(&mut rec).map_err(err)? {
        let t = rec.get(0).and_then(number).unwrap_or(f64::NAN);
        if keep(i, t) {
            for (k, c) in cols.iter().enumerate() {
                if let Some(v) = c.and_then(|c| rec.get(c)).and_then(number) {
                    out[k].push((t, v));
                }
            }
        }
        i += 1;
    }
    Ok(out)
}

/// Two complete laps for Fig. 4-6: the last two complete laps of the
/// statistics window (the flight has settled there).
pub(crate) fn two_laps(laps: &[Lap]) -> Option<(f64, f64)> {
    match laps.len() {
        0 => None,
        1 => Some((laps[0].t_start, laps[0].t_end)),
        n => Some((laps[n - 2].t_start, laps[n - 1].t_end)),
    }
}

/// The plots of one run, from its results.csv in `dir`.
pub fn run_plots(dir: &Path, p: &Prepared, laps: &[Lap]) -> Result<(), String> {
    let s = &p.settings;
    let every = fmi_master::run::rows_every(p.output_interval, s.step)?;
    let rows = ((s.stop - s.start) / s.step).ceil() as u64 / every + 1;
    let stride = rows.div_ceil(MAX_POINTS).max(1);
    let window = two_laps(laps);
    let start = laps.first().map(|l| l.t_start).unwrap_or(s.start);
    let inside = |t: f64| window.is_some_and(|(t0, t1)| t >= t0 && t <= t1);
    let cols = read_columns(&dir.join("results.csv"), &SERIES, &|i, t| {
        t >= start && (inside(t) || i % stride == 0)
    })?;
    let what = if laps.is_empty() {
        "whole run"
    } else {
        "two laps"
    };
    let figs = [
        (
            "fig4_flow_speed",
            1.0,
            "Flow speed at the kite's centre of mass",
            "flow speed (m/s)",
        ),
        ("fig5_kite_speed", 1.0, "Kite speed", "kite speed (m/s)"),
        (
            "fig6_tether_tension",
            1e-3,
            "Tether tension at the winch",
            "tension (kN)",
        ),
        ("power", 1e-3, "Mechanical power at the winch", "power (kW)"),
    ];
    for (k, (stem, scale, title, ylabel)) in figs.into_iter().enumerate() {
        if cols[k].is_empty() {
            continue;
        }
        let pts: Vec<(f64, f64)> = cols[k]
            .iter()
            .filter(|(t, _)| window.is_none() || inside(*t))
            .map(|&(t, v)| (t, v * scale))
            .collect();
        let title = format!("{title} ({what}), {}", p.scenario.name);
        chart(
            dir,
            stem,
            &Chart {
                title: &title,
                x_label: "time (s)",
                y_label: ylabel,
                lines: &[(SERIES[k].to_string(), pts)],
                markers: false,
                equal_axes: false,
            },
        )?;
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
    path_plot(dir, p, &cols[4], &cols[5], &cols[6])?;
    // Fig. 3 needs a flow FMU with the standard query interface; without
    // one (or if it refuses the plane's points) the run's results stand.
    let t1 = window
        .map(|w| w.1)
        .or(cols[0].last().map(|p| p.0))
        .unwrap_or(s.start);
    if let Err(e) = crate::flowplane::fig3(dir, p, t1) {
        eprintln!("kitesim: warning: {e}");
    }
    Ok(())
}

/// The flown path against the target figure-8, in azimuth/elevation
/// (degrees): lambda = atan2(y, x), phi = atan2(z, sqrt(x^2 + y^2)).
fn path_plot(
    dir: &Path,
    p: &Prepared,
    x: &[(f64, f64)],
    y: &[(f64, f64)],
    z: &[(f64, f64)],
) -> Result<(), String> {
    if x.is_empty() || x.len() != y.len() || x.len() != z.len() {
        return Ok(());
    }
    let flown: Vec<(f64, f64)> = x
        .iter()
        .zip(y)
        .zip(z)
        .map(|((&(_, x), &(_, y)), &(_, z))| {
            (y.atan2(x).to_degrees(), z.atan2(x.hypot(y)).to_degrees())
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
pub(crate) fn booth_target(p: &Prepared) -> Option<Vec<(f64, f64)>> {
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
