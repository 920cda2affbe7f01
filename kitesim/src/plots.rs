//! Figures like the paper's, as PNG and SVG (plotters).
//!
//! Text without system libraries: plotters' `ab_glyph` feature draws the
//! glyphs in pure Rust from DejaVu Sans, embedded by the `dejavu` crate
//! (DejaVu/Bitstream Vera font licence: free to bundle and redistribute).
//! No fontconfig, no freetype.

use crate::results::{Lap, Recorder};
use crate::run::Prepared;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        // The font bytes are static and valid, so registration only fails
        // if ab_glyph cannot parse DejaVu, which the tests would catch.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

const SIZE: (u32, u32) = (900, 520);
const COLORS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

/// A named line of (x, y) points.
pub type Line = (String, Vec<(f64, f64)>);

pub struct Chart<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub lines: &'a [Line],
    /// Draw points (markers) instead of lines, e.g. one value per lap.
    pub markers: bool,
    /// Equal scaling of both axes (a path in a plane).
    pub equal_axes: bool,
}

fn range(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-9 + lo.abs() * 1e-6);
    (lo - pad, hi + pad)
}

/// Axis tick text: "2" for lap 2 (not "2.0"), "0.3" for 0.30000000000000004.
fn tick(v: &f64) -> String {
    format!("{}", (v * 1e9).round() / 1e9)
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, c: &Chart) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("plot {:?}: {e:?}", c.title);
    root.fill(&WHITE).map_err(e)?;
    let mut xr = range(c.lines.iter().flat_map(|l| l.1.iter().map(|p| p.0)));
    let mut yr = range(c.lines.iter().flat_map(|l| l.1.iter().map(|p| p.1)));
    if c.equal_axes {
        let half = 0.5 * (xr.1 - xr.0).max((yr.1 - yr.0) * SIZE.0 as f64 / SIZE.1 as f64);
        let (xm, ym) = (0.5 * (xr.0 + xr.1), 0.5 * (yr.0 + yr.1));
        let half_y = half * SIZE.1 as f64 / SIZE.0 as f64;
        xr = (xm - half, xm + half);
        yr = (ym - half_y, ym + half_y);
    }
    let mut chart = ChartBuilder::on(&root)
        .caption(c.title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(c.x_label)
        .y_desc(c.y_label)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(e)?;
    for (i, (name, pts)) in c.lines.iter().enumerate() {
        let col = COLORS[i % COLORS.len()];
        let pts = pts
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite());
        let series = if c.markers {
            chart
                .draw_series(pts.map(|p| Circle::new(p, 4, col.filled())))
                .map_err(e)?
        } else {
            chart
                .draw_series(LineSeries::new(pts, col.stroke_width(2)))
                .map_err(e)?
        };
        series
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(3)));
    }
    if c.lines.len() > 1 {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()
            .map_err(e)?;
    }
    root.present().map_err(e)
}

/// Write `dir/stem.png` and `dir/stem.svg`.
pub fn chart(dir: &Path, stem: &str, c: &Chart) -> Result<(), String> {
    register_font();
    let png = dir.join(format!("{stem}.png"));
    let svg = dir.join(format!("{stem}.svg"));
    draw(BitMapBackend::new(&png, SIZE).into_drawing_area(), c)?;
    draw(SVGBackend::new(&svg, SIZE).into_drawing_area(), c)
}

/// A heat map of `values[iz][iy]` on the y-z plane (Fig. 3).
pub fn heatmap(
    dir: &Path,
    stem: &str,
    title: &str,
    ys: &[f64],
    zs: &[f64],
    values: &[Vec<f64>],
) -> Result<(), String> {
    register_font();
    let png = dir.join(format!("{stem}.png"));
    let svg = dir.join(format!("{stem}.svg"));
    draw_heat(
        BitMapBackend::new(&png, SIZE).into_drawing_area(),
        title,
        ys,
        zs,
        values,
    )?;
    draw_heat(
        SVGBackend::new(&svg, SIZE).into_drawing_area(),
        title,
        ys,
        zs,
        values,
    )
}

fn draw_heat<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    ys: &[f64],
    zs: &[f64],
    v: &[Vec<f64>],
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("plot {title:?}: {e:?}");
    root.fill(&WHITE).map_err(e)?;
    let (main, bar) = root.split_horizontally(SIZE.0 - 130);
    let (lo, hi) = range(v.iter().flatten().copied());
    let dy = if ys.len() > 1 { ys[1] - ys[0] } else { 1.0 };
    let dz = if zs.len() > 1 { zs[1] - zs[0] } else { 1.0 };
    let mut chart = ChartBuilder::on(&main)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(
            ys[0] - dy / 2.0..ys[ys.len() - 1] + dy / 2.0,
            zs[0] - dz / 2.0..zs[zs.len() - 1] + dz / 2.0,
        )
        .map_err(e)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("y (m)")
        .y_desc("z (m)")
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(e)?;
    let color = |x: f64| ViridisRGB::get_color_normalized(x, lo, hi);
    chart
        .draw_series(zs.iter().enumerate().flat_map(|(iz, &z)| {
            ys.iter().enumerate().map(move |(iy, &y)| {
                Rectangle::new(
                    [(y - dy / 2.0, z - dz / 2.0), (y + dy / 2.0, z + dz / 2.0)],
                    color(v[iz][iy]).filled(),
                )
            })
        }))
        .map_err(e)?;
    let mut cb = ChartBuilder::on(&bar)
        .margin_top(45)
        .margin_bottom(57)
        .margin_right(10)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..1.0, lo..hi)
        .map_err(e)?;
    cb.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc("u (m/s)")
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(e)?;
    let n = 100;
    cb.draw_series((0..n).map(|i| {
        let a = lo + (hi - lo) * i as f64 / n as f64;
        let b = lo + (hi - lo) * (i + 1) as f64 / n as f64;
        Rectangle::new([(0.0, a), (1.0, b)], color(0.5 * (a + b)).filled())
    }))
    .map_err(e)?;
    root.present().map_err(e)
}

/// Two complete laps for Fig. 4-6: the last two complete laps of the
/// statistics window (the flight has settled there).
fn two_laps(laps: &[Lap]) -> Option<(f64, f64)> {
    match laps.len() {
        0 => None,
        1 => Some((laps[0].t_start, laps[0].t_end)),
        n => Some((laps[n - 2].t_start, laps[n - 1].t_end)),
    }
}

fn series<'a>(rec: &'a Recorder, name: &str) -> Option<&'a [f64]> {
    rec.series
        .iter()
        .find(|s| s.0 == name)
        .map(|s| s.2.as_slice())
}

/// The plots of one run.
pub fn run_plots(dir: &Path, p: &Prepared, rec: &Recorder) -> Result<(), String> {
    let t = &rec.series_t;
    let (t0, t1) = two_laps(&rec.laps).unwrap_or((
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
    let what = if rec.laps.is_empty() {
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
    if !rec.laps.is_empty() {
        let pts: Vec<(f64, f64)> = rec
            .laps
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
    path_plot(dir, p, rec)?;
    // Fig. 3 needs a flow FMU with the standard query interface; without
    // one (or if it refuses the plane's points) the run's results stand.
    if let Err(e) = crate::flowplane::fig3(dir, p, t1) {
        eprintln!("kitesim: warning: {e}");
    }
    Ok(())
}

/// The flown path against the target figure-8, in azimuth/elevation
/// (degrees): lambda = atan2(y, x), phi = atan2(z, sqrt(x^2 + y^2)).
fn path_plot(dir: &Path, p: &Prepared, rec: &Recorder) -> Result<(), String> {
    let (Some(x), Some(y), Some(z)) = (
        series(rec, "kite.x"),
        series(rec, "kite.y"),
        series(rec, "kite.z"),
    ) else {
        return Ok(());
    };
    let start = rec.laps.first().map(|l| l.t_start).unwrap_or(0.0);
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

/// The controller's target path from its parameters (REFERENCE_KITE.md:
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
