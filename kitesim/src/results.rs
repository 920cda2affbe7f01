//! What a run writes: `results.csv` (every output at the output interval),
//! lap statistics and `summary.json`.
//!
//! Statistics are taken at every communication step, not only at the
//! recorded rows. A lap starts where the controller's `path.lap` output
//! increases (or, for a controller without it, where `path.s` in [0, 1)
//! wraps around). Means are over complete laps, leaving out the first
//! `skip_laps` (the spooling controller adapts its reel-in window after
//! each lap, so the first lap flies the initial guess). Without enough
//! complete laps the means are over the whole run and the summary says so.

use crate::master::{Demand, Observer, Store};
use crate::md::VarType;
use serde::Serialize;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Fluid density and kite reference area of the paper's Table 1 (A_r =
/// 10 m^2; sea water 1000 kg/m^3 as in REFERENCE_KITE.md), for the power
/// coefficient P / (0.5 rho A v^3) that compares cases with different flow.
pub const RHO: f64 = 1000.0;
pub const AREA: f64 = 10.0;

pub fn power_coefficient(power_kw: f64, flow_mps: f64) -> f64 {
    power_kw * 1e3 / (0.5 * RHO * AREA * flow_mps.powi(3))
}

#[derive(Clone, Debug, Serialize)]
pub struct Lap {
    pub index: usize,
    pub t_start: f64,
    pub t_end: f64,
    pub mean_power_kw: f64,
    pub mean_flow_mps: f64,
}

#[derive(Default, Clone, Copy)]
struct Sums {
    power: f64,
    flow: f64,
    n: u64,
}

/// Series kept in memory for the plots (at the output interval).
pub const PLOT_SERIES: [&str; 8] = [
    "kite.flow_speed",
    "kite.speed",
    "tether.tension",
    "power",
    "kite.x",
    "kite.y",
    "kite.z",
    "tether.length",
];

pub struct Recorder {
    csv: Option<std::io::BufWriter<std::fs::File>>,
    csv_error: Option<String>,
    every: u64,
    power: Option<(VarType, usize)>,
    flow: Option<(VarType, usize)>,
    lap_var: Option<(VarType, usize)>,
    s_var: Option<(VarType, usize)>,
    last_lap_value: Option<f64>,
    lap_start: Option<f64>,
    current: Sums,
    total: Sums,
    pub laps: Vec<Lap>,
    /// Plot series: time, then one vector per PLOT_SERIES name found.
    pub series_t: Vec<f64>,
    pub series: Vec<(String, (VarType, usize), Vec<f64>)>,
    header_written: bool,
    column_slots: Vec<(VarType, usize)>,
    /// Reused buffer of one CSV row.
    field: Vec<u8>,
}

impl Recorder {
    /// `csv_path`: where to stream results (None = no CSV); `every`: record
    /// a row every so many communication steps.
    pub fn new(
        csv_path: Option<&Path>,
        every: u64,
        store_columns: &Store,
    ) -> Result<Recorder, String> {
        let csv = match csv_path {
            Some(p) => Some(std::io::BufWriter::with_capacity(
                1 << 20,
                std::fs::File::create(p).map_err(|e| format!("{}: {e}", p.display()))?,
            )),
            None => None,
        };
        let series = PLOT_SERIES
            .iter()
            .filter_map(|n| {
                store_columns
                    .numeric(n)
                    .map(|s| (n.to_string(), s, Vec::new()))
            })
            .collect();
        Ok(Recorder {
            csv,
            csv_error: None,
            every: every.max(1),
            power: store_columns.numeric("power"),
            flow: store_columns.numeric("kite.flow_speed"),
            lap_var: store_columns.numeric("path.lap"),
            s_var: store_columns.numeric("path.s"),
            last_lap_value: None,
            lap_start: None,
            current: Sums::default(),
            total: Sums::default(),
            laps: Vec::new(),
            series_t: Vec::new(),
            series,
            header_written: false,
            column_slots: Vec::new(),
            field: Vec::new(),
        })
    }

    fn lap_boundary(&mut self, store: &Store) -> bool {
        let (var, wraps) = match (self.lap_var, self.s_var) {
            (Some(v), _) => (v, false),
            (None, Some(v)) => (v, true),
            _ => return false,
        };
        let x = store.value_f64(var);
        let prev = self.last_lap_value.replace(x);
        match prev {
            None => false,
            Some(p) if wraps => x < p - 0.5,
            Some(p) => x > p,
        }
    }

    /// One CSV row, built in a reused buffer: numbers as they are, text
    /// quoted where RFC 4180 needs it.
    fn write_row(&mut self, t: f64, store: &Store) {
        let Some(w) = self.csv.as_mut() else { return };
        let row = &mut self.field;
        row.clear();
        if !self.header_written {
            row.extend_from_slice(b"time");
            for (n, _) in &store.columns {
                row.push(b',');
                push_text(row, n.as_bytes());
            }
            row.push(b'\n');
            self.header_written = true;
            self.column_slots = store.column_slots();
        }
        row.extend_from_slice(ryu::Buffer::new().format(t).as_bytes());
        let mut text = Vec::new();
        for &slot in &self.column_slots {
            row.push(b',');
            if slot.0 == VarType::String {
                text.clear();
                store.write_text(slot, &mut text);
                push_text(row, &text);
            } else {
                store.write_text(slot, row);
            }
        }
        row.push(b'\n');
        if let Err(e) = w.write_all(row) {
            self.csv_error.get_or_insert(e.to_string());
        }
    }

    /// Flush the CSV; Err if any write failed.
    pub fn finish(&mut self) -> Result<(), String> {
        if let Some(w) = self.csv.as_mut() {
            if let Err(e) = w.flush() {
                self.csv_error.get_or_insert(e.to_string());
            }
        }
        match self.csv_error.take() {
            Some(e) => Err(format!("writing results.csv: {e}")),
            None => Ok(()),
        }
    }

    /// Mean power (kW), mean flow (m/s), complete laps used, and the window.
    pub fn means(&self, skip_laps: usize) -> Means {
        let used: Vec<&Lap> = self.laps.iter().filter(|l| l.index > skip_laps).collect();
        if used.is_empty() {
            let n = self.total.n.max(1) as f64;
            return Means {
                power_kw: self.total.power / n / 1e3,
                flow_mps: self.total.flow / n,
                laps_used: 0,
                window: "whole run (not enough complete laps)".into(),
            };
        }
        // Laps are equal-step samples, so weight each by its duration.
        let (mut p, mut f, mut d) = (0.0, 0.0, 0.0);
        for l in &used {
            let dt = l.t_end - l.t_start;
            p += l.mean_power_kw * dt;
            f += l.mean_flow_mps * dt;
            d += dt;
        }
        Means {
            power_kw: p / d,
            flow_mps: f / d,
            laps_used: used.len(),
            window: format!(
                "complete laps {}..={} (t = {} .. {} s)",
                used[0].index,
                used[used.len() - 1].index,
                used[0].t_start,
                used[used.len() - 1].t_end
            ),
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Means {
    pub power_kw: f64,
    pub flow_mps: f64,
    pub laps_used: usize,
    pub window: String,
}

impl Observer for Recorder {
    /// Every output at the rows; power, flow and the lap counter (for the
    /// lap statistics) at every point.
    fn demand(&self) -> Option<Demand> {
        Some(Demand {
            every: self.every,
            always: [self.power, self.flow, self.lap_var, self.s_var]
                .into_iter()
                .flatten()
                .collect(),
        })
    }

    fn sample(&mut self, k: u64, t: f64, store: &Store) {
        if k % self.every == 0 {
            self.write_row(t, store);
            self.series_t.push(t);
            for (_, slot, v) in self.series.iter_mut() {
                v.push(store.value_f64(*slot));
            }
        }
        if self.lap_boundary(store) {
            if let Some(t0) = self.lap_start {
                let n = self.current.n.max(1) as f64;
                self.laps.push(Lap {
                    index: self.laps.len() + 1,
                    t_start: t0,
                    t_end: t,
                    mean_power_kw: self.current.power / n / 1e3,
                    mean_flow_mps: self.current.flow / n,
                });
            }
            self.lap_start = Some(t);
            self.current = Sums::default();
        }
        let p = self.power.map(|s| store.value_f64(s)).unwrap_or(f64::NAN);
        let f = self.flow.map(|s| store.value_f64(s)).unwrap_or(f64::NAN);
        for s in [&mut self.current, &mut self.total] {
            s.power += p;
            s.flow += f;
            s.n += 1;
        }
    }
}

/// Write `bytes` to `path` through a temporary name, so that a file that
/// exists is complete.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let tmp = partial(path);
    let mut f = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    f.write_all(bytes)
        .map_err(|e| format!("{}: {e}", tmp.display()))?;
    drop(f);
    std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}

pub fn partial(path: &Path) -> PathBuf {
    let mut s = path.as_os_str().to_owned();
    s.push(".partial");
    PathBuf::from(s)
}

/// A text field, quoted if it holds a comma, quote or line break.
fn push_text(row: &mut Vec<u8>, text: &[u8]) {
    if text
        .iter()
        .any(|c| matches!(c, b',' | b'"' | b'\n' | b'\r'))
    {
        row.push(b'"');
        for &c in text {
            if c == b'"' {
                row.push(b'"');
            }
            row.push(c);
        }
        row.push(b'"');
    } else {
        row.extend_from_slice(text);
    }
}
