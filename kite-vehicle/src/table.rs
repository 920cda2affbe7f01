//! The lift/drag table of the four surfaces against angle of attack
//! (`data/kite/surfaces_avl.csv`: vortex-lattice results, all on the same
//! 10 m^2 reference area, drag including induced drag and 0.01).

use serde::{Deserialize, Serialize};
use std::path::Path;

/// Header the table must start with (after `#` comment lines).
const HEADER: [&str; 9] = [
    "alpha_deg",
    "portWing_CL",
    "portWing_CD",
    "stbdWing_CL",
    "stbdWing_CD",
    "hStab_CL",
    "hStab_CD",
    "vStab_CL",
    "vStab_CD",
];

/// A table error, displayed as `file:line: message`.
#[derive(Clone, Debug, PartialEq)]
pub struct TableError {
    pub file: String,
    /// 1-based line; 0 when the error concerns the whole file.
    pub line: usize,
    pub message: String,
}

impl std::fmt::Display for TableError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self.line {
            0 => write!(f, "{}: {}", self.file, self.message),
            n => write!(f, "{}:{n}: {}", self.file, self.message),
        }
    }
}

/// The largest table file read: the shipped one is 3 KB, a table every
/// 0.01 deg over +-180 deg (36,000 rows of ~100 bytes) 3.6 MB.
pub const MAX_FILE_BYTES: u64 = 16 << 20;
impl std::error::Error for TableError {}

/// Lift and drag coefficient of one surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    pub cl: f64,
    pub cd: f64,
}

/// Coefficients of the four surfaces on a strictly increasing alpha grid,
/// linearly interpolated, alpha clipped to the grid's range.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "TableData", into = "TableData")]
pub struct SurfaceTable {
    /// Grid, rad, strictly increasing.
    alpha: Vec<f64>,
    /// `[CL, CD]` of each surface at each grid point.
    rows: Vec<[[f64; 2]; 4]>,
    /// Mean grid spacing: first guess of the interval of an alpha.
    mean_step: f64,
    /// `1 / mean_step` and the intervals in the form the lookup uses (it
    /// runs for every surface at every stage of the plant's integrator).
    inv_mean_step: f64,
    segments: Vec<Segment>,
}

/// Interval `i` of the grid: `1 / (alpha[i+1] - alpha[i])` and, per
/// surface, `[CL_i, CL_{i+1} - CL_i, CD_i, CD_{i+1} - CD_i]`.
#[derive(Clone, Debug, PartialEq)]
struct Segment {
    inv_width: f64,
    coef: [[f64; 4]; 4],
}

/// The serialised form of [`SurfaceTable`]: the grid; the derived fields
/// are rebuilt (and the grid checked) when it is read back.
#[derive(Clone, Serialize, Deserialize)]
struct TableData {
    alpha: Vec<f64>,
    rows: Vec<[[f64; 2]; 4]>,
}

impl TryFrom<TableData> for SurfaceTable {
    type Error = String;
    fn try_from(d: TableData) -> Result<Self, String> {
        let increasing = d.alpha.windows(2).all(|w| w[0] < w[1]);
        if d.alpha.len() < 2 || d.rows.len() != d.alpha.len() || !increasing {
            return Err("surface table: needs >= 2 strictly increasing alpha rows".into());
        }
        Ok(SurfaceTable::with_grid(d.alpha, d.rows))
    }
}

impl From<SurfaceTable> for TableData {
    fn from(t: SurfaceTable) -> Self {
        TableData {
            alpha: t.alpha,
            rows: t.rows,
        }
    }
}

/// The text of a regular file of at most [`MAX_FILE_BYTES`]: a device
/// (`/dev/zero`) or a FIFO would be read for ever, or waited on.
fn read_bounded(path: &Path) -> Result<String, String> {
    use std::io::Read;
    let meta = std::fs::metadata(path).map_err(|e| format!("cannot read: {e}"))?;
    if !meta.is_file() {
        return Err("not a regular file".into());
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(format!(
            "{} bytes, above the limit of {MAX_FILE_BYTES}",
            meta.len()
        ));
    }
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_FILE_BYTES).read_to_string(&mut text))
        .map_err(|e| format!("cannot read: {e}"))?;
    Ok(text)
}

impl SurfaceTable {
    /// Read and parse a CSV file; errors name the file and line.
    pub fn from_csv_path(path: impl AsRef<Path>) -> Result<Self, TableError> {
        let path = path.as_ref();
        let name = path.display().to_string();
        let text = read_bounded(path).map_err(|message| TableError {
            file: name.clone(),
            line: 0,
            message,
        })?;
        Self::from_csv_str(&text, &name)
    }

    /// Parse CSV text; `file` is the name used in error messages. Lines
    /// starting with `#` and blank lines are skipped; the first other line
    /// must be the header `alpha_deg,portWing_CL,...,vStab_CD`.
    pub fn from_csv_str(text: &str, file: &str) -> Result<Self, TableError> {
        let err = |line: usize, message: String| TableError {
            file: file.to_string(),
            line,
            message,
        };
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (hline, header) = lines.next().ok_or_else(|| err(0, "empty file".into()))?;
        let cols: Vec<&str> = header.split(',').map(str::trim).collect();
        if cols != HEADER {
            return Err(err(hline, format!("header must be `{}`", HEADER.join(","))));
        }
        let mut alpha = Vec::new();
        let mut rows = Vec::new();
        for (n, line) in lines {
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if fields.len() != HEADER.len() {
                return Err(err(
                    n,
                    format!("{} fields, expected {}", fields.len(), HEADER.len()),
                ));
            }
            let mut v = [0.0; 9];
            for (k, f) in fields.iter().enumerate() {
                v[k] = f
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| {
                        err(n, format!("{} = `{f}` is not a finite number", HEADER[k]))
                    })?;
            }
            let a = v[0].to_radians();
            if alpha.last().is_some_and(|&last| a <= last) {
                return Err(err(n, "alpha_deg must increase strictly".into()));
            }
            if !(-180.0..=180.0).contains(&v[0]) {
                return Err(err(n, format!("alpha_deg = {} outside [-180, 180]", v[0])));
            }
            if (0..4).any(|s| v[2 + 2 * s] < 0.0) {
                return Err(err(n, "a drag coefficient is negative".into()));
            }
            alpha.push(a);
            rows.push([0, 1, 2, 3].map(|s| [v[1 + 2 * s], v[2 + 2 * s]]));
        }
        if alpha.len() < 2 {
            return Err(err(0, "needs at least two data rows".into()));
        }
        Ok(SurfaceTable::with_grid(alpha, rows))
    }

    /// The table of a checked grid (at least two points, strictly
    /// increasing) and its derived fields.
    fn with_grid(alpha: Vec<f64>, rows: Vec<[[f64; 2]; 4]>) -> Self {
        let mean_step = (alpha[alpha.len() - 1] - alpha[0]) / (alpha.len() - 1) as f64;
        let segments = (0..alpha.len() - 1)
            .map(|i| Segment {
                inv_width: 1.0 / (alpha[i + 1] - alpha[i]),
                coef: [0, 1, 2, 3].map(|s| {
                    let (a, b) = (rows[i][s], rows[i + 1][s]);
                    [a[0], b[0] - a[0], a[1], b[1] - a[1]]
                }),
            })
            .collect();
        SurfaceTable {
            alpha,
            rows,
            mean_step,
            inv_mean_step: 1.0 / mean_step,
            segments,
        }
    }

    /// Range of the grid, rad.
    #[inline]
    pub fn alpha_range(&self) -> (f64, f64) {
        (self.alpha[0], self.alpha[self.alpha.len() - 1])
    }

    /// Coefficients of `surface` (index in `SurfaceId` order) at `alpha`
    /// (rad), clipped to the grid range, linear in between.
    #[inline]
    pub fn lookup(&self, surface: usize, alpha: f64) -> Coefficients {
        let (i, w) = self.locate(alpha);
        let c = &self.segments[i].coef[surface];
        Coefficients {
            cl: c[0] + w * c[1],
            cd: c[2] + w * c[3],
        }
    }

    /// `dCL/dalpha` (per rad) of `surface` on the segment holding `alpha`;
    /// 0 outside the grid range, where alpha is clipped.
    pub fn lift_slope(&self, surface: usize, alpha: f64) -> f64 {
        let (lo, hi) = self.alpha_range();
        if alpha < lo || alpha > hi {
            return 0.0;
        }
        let (i, _) = self.locate(alpha);
        self.segments[i].coef[surface][1] * self.segments[i].inv_width
    }

    /// Interval index and weight of `alpha`.
    #[inline]
    fn locate(&self, alpha: f64) -> (usize, f64) {
        let n = self.alpha.len();
        let (lo, hi) = self.alpha_range();
        let a = alpha.clamp(lo, hi);
        // Exact on a uniform grid; walks to the right interval otherwise.
        let mut i = (((a - lo) * self.inv_mean_step) as usize).min(n - 2);
        while i > 0 && a < self.alpha[i] {
            i -= 1;
        }
        while i < n - 2 && a > self.alpha[i + 1] {
            i += 1;
        }
        let w = (a - self.alpha[i]) * self.segments[i].inv_width;
        (i, w.clamp(0.0, 1.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const H: &str = "alpha_deg,portWing_CL,portWing_CD,stbdWing_CL,stbdWing_CD,hStab_CL,hStab_CD,vStab_CL,vStab_CD";

    #[test]
    fn interpolates_and_clips() {
        let t = SurfaceTable::from_csv_str(
            &format!("# test\n{H}\n-10,0,0.1,0,0.1,0,0.1,0,0.1\n10,1,0.3,2,0.3,3,0.3,4,0.5\n"),
            "t.csv",
        )
        .unwrap();
        let c = t.lookup(3, 5f64.to_radians());
        assert!((c.cl - 3.0).abs() < 1e-12 && (c.cd - 0.4).abs() < 1e-12);
        assert_eq!(t.lookup(1, 1.0).cl, 2.0);
        assert_eq!(t.lookup(1, -1.0).cl, 0.0);
        let per_rad = 4.0 / 20f64.to_radians();
        assert!((t.lift_slope(3, 0.1) - per_rad).abs() < 1e-9);
        assert_eq!(t.lift_slope(3, 1.0), 0.0);
    }

    #[test]
    fn non_uniform_grid() {
        let t = SurfaceTable::from_csv_str(
            &format!("{H}\n0,0,0,0,0,0,0,0,0\n1,1,0,1,0,1,0,1,0\n3,3,0,3,0,3,0,3,0\n"),
            "t.csv",
        )
        .unwrap();
        for d in [0.0, 0.5, 1.0, 2.0, 2.9, 3.0] {
            assert!(
                (t.lookup(0, f64::to_radians(d)).cl - d).abs() < 1e-12,
                "{d}"
            );
        }
    }

    #[test]
    fn errors_name_file_and_line() {
        let e = SurfaceTable::from_csv_str(
            &format!("{H}\n0,0,0,0,0,0,0,0,0\n1,x,0,0,0,0,0,0,0\n"),
            "s.csv",
        )
        .unwrap_err();
        assert_eq!(e.line, 3);
        assert!(e.to_string().starts_with("s.csv:3: portWing_CL"), "{e}");
        let e = SurfaceTable::from_csv_str(
            &format!("{H}\n1,0,0,0,0,0,0,0,0\n0,0,0,0,0,0,0,0,0\n"),
            "s.csv",
        )
        .unwrap_err();
        assert_eq!(e.line, 3);
        let e = SurfaceTable::from_csv_str("a,b\n", "s.csv").unwrap_err();
        assert_eq!(e.line, 1);
        let e = SurfaceTable::from_csv_str(&format!("{H}\n1,0,0\n"), "s.csv").unwrap_err();
        assert_eq!(e.line, 2);
        let e = SurfaceTable::from_csv_path("/nonexistent/x.csv").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("/nonexistent/x.csv: cannot read:"),
            "no line number for the whole file: {e}"
        );
    }

    #[test]
    fn devices_are_refused_and_a_byte_order_mark_is_skipped() {
        let e = SurfaceTable::from_csv_path("/dev/zero").unwrap_err();
        assert_eq!(e.to_string(), "/dev/zero: not a regular file");
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../data/kite/surfaces_avl.csv"
        ))
        .unwrap();
        let plain = SurfaceTable::from_csv_str(&text, "s.csv").unwrap();
        let bom = SurfaceTable::from_csv_str(&format!("\u{feff}{text}"), "s.csv").unwrap();
        assert_eq!(plain, bom);
    }
}
