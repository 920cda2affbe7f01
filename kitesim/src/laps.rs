//! Lap statistics of a kite run, taken at every communication step, not
//! only at the recorded rows.
//!
//! A lap starts where the controller's `path.lap` output increases (or,
//! for a controller without it, where `path.s` in [0, 1) wraps around).
//! Means are over complete laps, leaving out the first `skip_laps` (the
//! spooling controller adapts its reel-in window after each lap, so the
//! first lap flies the initial guess). Without enough complete laps the
//! means are over the whole run and the summary says so.

use fmi_master::master::{Demand, Observer, Store};
use fmi_master::md::VarType;
use serde::Serialize;

/// Fluid density and kite reference area of the paper's Table 1 (A_r =
/// 10 m^2; sea water 1000 kg/m^3 as in docs/REFERENCE_KITE.md), for the power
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

/// The lap statistics of one run, an observer of the master.
pub struct Laps {
    power: Option<(VarType, usize)>,
    flow: Option<(VarType, usize)>,
    lap_var: Option<(VarType, usize)>,
    s_var: Option<(VarType, usize)>,
    last_lap_value: Option<f64>,
    lap_start: Option<f64>,
    current: Sums,
    total: Sums,
    pub laps: Vec<Lap>,
}

impl Laps {
    /// The statistics of a system with `store_columns`' outputs.
    pub fn new(store_columns: &Store) -> Laps {
        Laps {
            power: store_columns.numeric("power"),
            flow: store_columns.numeric("kite.flow_speed"),
            lap_var: store_columns.numeric("path.lap"),
            s_var: store_columns.numeric("path.s"),
            last_lap_value: None,
            lap_start: None,
            current: Sums::default(),
            total: Sums::default(),
            laps: Vec::new(),
        }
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

impl Observer for Laps {
    /// Power, flow and the lap counter at every point, no full rows.
    fn demand(&self) -> Option<Demand> {
        Some(Demand {
            every: u64::MAX,
            always: [self.power, self.flow, self.lap_var, self.s_var]
                .into_iter()
                .flatten()
                .collect(),
        })
    }

    fn sample(&mut self, _k: u64, t: f64, store: &Store) {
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
