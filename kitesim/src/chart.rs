//! Charts as PNG and SVG (plotters): lines or markers, and a heat map.
//!
//! Text without system libraries: plotters' `ab_glyph` feature draws the
//! glyphs in pure Rust from DejaVu Sans, embedded by the `dejavu` crate
//! (DejaVu/Bitstream Vera font licence: free to bundle and redistribute).
//! No fontconfig, no freetype.

use plotters::coord::types::RangedCoordf64;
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

/// The colour bar's range: the values' (padded), or around a constant
/// field's value +-1 % (at least +-0.01), so that the bar's labels differ
/// (a range of a few ulps has every label the same rounded number).
fn colour_range(vals: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let (lo, hi) = vals
        .clone()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if lo.is_finite() && hi - lo <= 1e-9 * lo.abs().max(1.0) {
        let half = (0.01 * lo.abs()).max(0.01);
        return (lo - half, lo + half);
    }
    range(vals)
}

/// Axis tick text: "2" for lap 2 (not "2.0"), "0.3" for 0.30000000000000004.
/// Draw `$c` with `$draw` into `dir/stem.png` and `dir/stem.svg`.
macro_rules! write_both {
    ($dir:expr, $stem:expr, $draw:ident, $c:expr) => {{
        register_font();
        let png = $dir.join(format!("{}.png", $stem));
        let svg = $dir.join(format!("{}.svg", $stem));
        $draw(BitMapBackend::new(&png, SIZE).into_drawing_area(), $c)?;
        $draw(SVGBackend::new(&svg, SIZE).into_drawing_area(), $c)
    }};
}

type Plane<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Axes with a title and labelled ticks over `xr` x `yr`.
fn axes<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    title: &str,
    labels: (&str, &str),
    (xr, yr): ((f64, f64), (f64, f64)),
    mesh: bool,
) -> Result<Plane<'a, DB>, String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("plot {title:?}: {e:?}");
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
        .map_err(e)?;
    let mut m = chart.configure_mesh();
    if !mesh {
        m.disable_mesh();
    }
    m.x_desc(labels.0)
        .y_desc(labels.1)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(e)?;
    Ok(chart)
}

/// The legend of a chart of more than one series.
fn legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut Plane<'a, DB>,
    title: &str,
) -> Result<(), String> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .draw()
        .map_err(|e| format!("plot {title:?}: {e:?}"))
}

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
    let mut chart = axes(&root, c.title, (c.x_label, c.y_label), (xr, yr), true)?;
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
        legend(&mut chart, c.title)?;
    }
    root.present().map_err(e)
}

/// Write `dir/stem.png` and `dir/stem.svg`.
pub fn chart(dir: &Path, stem: &str, c: &Chart) -> Result<(), String> {
    write_both!(dir, stem, draw, c)
}

/// The i-th series' colour: the four of [`COLORS`], then plotters'
/// 99-colour palette.
fn colour(i: usize) -> RGBColor {
    match COLORS.get(i) {
        Some(c) => *c,
        None => {
            let (r, g, b) = Palette99::pick(i - COLORS.len()).rgb();
            RGBColor(r, g, b)
        }
    }
}

/// A named series of means with their intervals: (x, mean, low, high).
pub type Band = (String, Vec<(f64, f64, f64, f64)>);

/// Means with interval bars, one colour per series.
pub struct IntervalChart<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub series: &'a [Band],
    /// Join each series' means by a line (x values of a grid; not for
    /// scattered random samples).
    pub lines: bool,
}

fn draw_intervals<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    c: &IntervalChart,
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("plot {:?}: {e:?}", c.title);
    root.fill(&WHITE).map_err(e)?;
    let pts = || c.series.iter().flat_map(|s| s.1.iter());
    let xr = range(pts().map(|p| p.0));
    let yr = range(pts().flat_map(|p| [p.2, p.3]));
    let mut chart = axes(&root, c.title, (c.x_label, c.y_label), (xr, yr), true)?;
    for (i, (name, pts)) in c.series.iter().enumerate() {
        let col = colour(i);
        let pts: Vec<_> = pts
            .iter()
            .copied()
            .filter(|p| [p.0, p.1, p.2, p.3].iter().all(|v| v.is_finite()))
            .collect();
        chart
            .draw_series(
                pts.iter()
                    .map(|p| ErrorBar::new_vertical(p.0, p.2, p.1, p.3, col.stroke_width(2), 10)),
            )
            .map_err(e)?;
        let series = if c.lines {
            chart
                .draw_series(LineSeries::new(
                    pts.iter().map(|p| (p.0, p.1)),
                    col.stroke_width(1),
                ))
                .map_err(e)?
        } else {
            chart
                .draw_series(pts.iter().map(|p| Circle::new((p.0, p.1), 3, col.filled())))
                .map_err(e)?
        };
        series
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(3)));
    }
    if c.series.len() > 1 {
        legend(&mut chart, c.title)?;
    }
    root.present().map_err(e)
}

/// Write `dir/stem.png` and `dir/stem.svg` of means with intervals.
pub fn intervals(dir: &Path, stem: &str, c: &IntervalChart) -> Result<(), String> {
    write_both!(dir, stem, draw_intervals, c)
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
    let labels = ["y (m)", "z (m)", "u (m/s)"];
    heat_map(dir, stem, title, labels, ys, zs, values)
}

/// A heat map of `values[iz][iy]` over equally spaced `ys` and `zs`,
/// with the labels of y, z and the colour bar; a NaN cell is left white.
pub fn heat_map(
    dir: &Path,
    stem: &str,
    title: &str,
    labels: [&str; 3],
    ys: &[f64],
    zs: &[f64],
    values: &[Vec<f64>],
) -> Result<(), String> {
    let h = Heat {
        title,
        labels,
        ys,
        zs,
        v: values,
    };
    write_both!(dir, stem, draw_heat, &h)
}

/// The cells of sorted centres: each from the midpoint with its left
/// neighbour to that with its right one (the outer ones as wide as their
/// neighbour's half); a lone centre gets a width of 1.
fn cells(c: &[f64]) -> Vec<(f64, f64)> {
    let n = c.len();
    if n < 2 {
        return c.iter().map(|&x| (x - 0.5, x + 0.5)).collect();
    }
    let mid = |i: usize| 0.5 * (c[i] + c[i + 1]);
    (0..n)
        .map(|i| {
            let lo = if i == 0 {
                c[0] - (mid(0) - c[0])
            } else {
                mid(i - 1)
            };
            let hi = if i + 1 == n {
                c[n - 1] + (c[n - 1] - mid(n - 2))
            } else {
                mid(i)
            };
            (lo, hi)
        })
        .collect()
}

struct Heat<'a> {
    title: &'a str,
    labels: [&'a str; 3],
    ys: &'a [f64],
    zs: &'a [f64],
    v: &'a [Vec<f64>],
}

fn draw_heat<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, h: &Heat) -> Result<(), String> {
    let (title, ys, zs, v) = (h.title, h.ys, h.zs, h.v);
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("plot {title:?}: {e:?}");
    root.fill(&WHITE).map_err(e)?;
    let (main, bar) = root.split_horizontally(SIZE.0 - 130);
    let (lo, hi) = colour_range(v.iter().flatten().copied());
    let (ey, ez) = (cells(ys), cells(zs));
    let extent = ((ey[0].0, ey[ey.len() - 1].1), (ez[0].0, ez[ez.len() - 1].1));
    let mut chart = axes(&main, title, (h.labels[0], h.labels[1]), extent, false)?;
    let color = |x: f64| ViridisRGB::get_color_normalized(x, lo, hi);
    chart
        .draw_series(ez.iter().enumerate().flat_map(|(iz, &(z0, z1))| {
            ey.iter().enumerate().map(move |(iy, &(y0, y1))| {
                let c = match v[iz][iy] {
                    x if x.is_finite() => color(x),
                    _ => WHITE,
                };
                Rectangle::new([(y0, z0), (y1, z1)], c.filled())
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
        .y_desc(h.labels[2])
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_field_has_distinct_colour_bar_labels() {
        let d = tempfile::tempdir().unwrap();
        let (ys, zs) = ([-100.0, 0.0, 100.0], [-200.0, -100.0]);
        let grid = vec![vec![1.43; 3]; 2];
        heatmap(d.path(), "c", "constant", &ys, &zs, &grid).unwrap();
        let svg = std::fs::read_to_string(d.path().join("c.svg")).unwrap();
        // The numbers of the colour bar: labels that are not the axes' y or z.
        let labels: Vec<f64> = svg
            .split("</text>")
            .filter_map(|t| t.rsplit('>').next()?.trim().parse::<f64>().ok())
            .filter(|v| (1.0..2.0).contains(v) && v.fract() != 0.0)
            .collect();
        assert!(labels.len() >= 3, "{labels:?}");
        let mut distinct = labels.clone();
        distinct.dedup();
        assert_eq!(distinct.len(), labels.len(), "repeated labels {labels:?}");
        assert!(labels.contains(&1.43), "{labels:?}");
    }
}
