//! Lap statistics and metrics of a kite run, taken at every communication
//! step, not only at the recorded rows.
//!
//! Laps come from the plant, not from the controller: at every point the
//! kite's nearest point `s*` on the scenario's Lemniscate
//! ([`kite_interface::path`], the controller role's contract parameters
//! `path.a`, `path.b`, `path.mean_elevation`, `path.mean_azimuth` as the
//! scenario or the FMU's defaults set them) is found from `kite.x/y/z` and
//! `kite.vx/vy/vz` by the stock controller's own search, and a lap ends
//! where `s*` passes a whole number. Any controller's laps are counted
//! alike, and the stock controller's are its `path.lap` to the step. The
//! search's settings are the stock defaults ([`Search::default`]): a
//! scenario's stock tuning (`path.alpha0` of the 50 m cases) enters only
//! the global search's choice between the branches at the crossing, at
//! the start and after the kite was lost, and every standard scenario's
//! laps are the same either way.
//!
//! Means are over complete laps, leaving out the first `skip_laps` (the
//! spooling controller adapts its reel-in window after each lap, so the
//! first lap flies the initial guess). Without enough complete laps the
//! means are over the whole run and the summary says so. The metrics
//! ([`crate::metrics`]) are summed lap by lap over the same window.

use crate::metrics::{Point, Sums as MetricSums};
use fmi_master::master::{Demand, Observer, Store};
use fmi_master::md::VarType;
use fmi_master::run::Prepared;
use kite_interface::contract::CTRL_NAMES;
use kite_interface::path::{Lemniscate, Search, Tracker};
use kite_interface::sphere::V3;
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
    metrics: MetricSums,
}

impl Sums {
    fn add(&mut self, power: f64, flow: f64, m: &Point) {
        self.power += power;
        self.flow += flow;
        self.n += 1;
        self.metrics.add(m);
    }
}

/// What the laps and metrics know of the system before the run: the
/// path, the surfaces' limits and the site, from the FMUs' parameters.
#[derive(Clone, Debug, Default)]
pub struct Setup {
    /// The controller role's path parameters; `None` without them (no
    /// laps, no path angle).
    pub path: Option<Lemniscate>,
    /// The plant's `vehicle.<control>.limit`, rad.
    pub limits: Option<[f64; 3]>,
    /// The plant's `site.origin_depth` and `site.water_depth`, m.
    pub site: Option<(f64, f64)>,
}

impl Setup {
    /// From a prepared run: the effective parameters (settings, else the
    /// FMUs' start values).
    pub fn of(p: &Prepared) -> Setup {
        let ctrl = |n: &str| p.real_parameter("controller", n);
        let plant = |n: &str| p.real_parameter("plant", n);
        let path = (|| {
            Some(Lemniscate {
                a: ctrl("path.a")?,
                b: ctrl("path.b")?,
                mean_elevation: ctrl("path.mean_elevation")?,
                mean_azimuth: ctrl("path.mean_azimuth")?,
            })
        })();
        let limits = (|| {
            // ctrl.<control> is clipped to vehicle.<control>.limit.
            let l = |k: usize| {
                let control = CTRL_NAMES[k].trim_start_matches("ctrl.");
                plant(&format!("vehicle.{control}.limit"))
            };
            Some([l(0)?, l(1)?, l(2)?])
        })();
        let site = (|| Some((plant("site.origin_depth")?, plant("site.water_depth")?)))();
        Setup { path, limits, site }
    }
}

type Slot = (VarType, usize);

/// The lap statistics and metric sums of one run, an observer of the
/// master.
pub struct Laps {
    power: Option<Slot>,
    flow: Option<Slot>,
    position: Option<[Slot; 3]>,
    velocity: Option<[Slot; 3]>,
    beta: Option<Slot>,
    ctrl: Option<[Slot; 3]>,
    tension: Option<Slot>,
    depth: Option<Slot>,
    length: Option<Slot>,
    setup: Setup,
    tracker: Option<Tracker>,
    /// The previous point's time and applied deflections.
    last_deflections: Option<(f64, [f64; 3])>,
    /// Start time and tether length of the lap in progress.
    lap_start: Option<(f64, f64)>,
    current: Sums,
    total: Sums,
    pub laps: Vec<Lap>,
    /// Each complete lap's metric sums and tether length at its start and
    /// end, m (parallel to `laps`).
    lap_metrics: Vec<(MetricSums, f64, f64)>,
}

fn three(store: &Store, names: [&str; 3]) -> Option<[Slot; 3]> {
    Some([
        store.numeric(names[0])?,
        store.numeric(names[1])?,
        store.numeric(names[2])?,
    ])
}

impl Laps {
    /// The statistics of a system with `store_columns`' outputs.
    pub fn new(store_columns: &Store, setup: Setup) -> Laps {
        let s = store_columns;
        let position = three(s, ["kite.x", "kite.y", "kite.z"]);
        let velocity = three(s, ["kite.vx", "kite.vy", "kite.vz"]);
        let tracker = match (&setup.path, position, velocity) {
            (Some(path), Some(_), Some(_)) => Some(Tracker::new(*path, Search::default())),
            _ => None,
        };
        Laps {
            power: s.numeric("power"),
            flow: s.numeric("kite.flow_speed"),
            position,
            velocity,
            beta: s.numeric("kite.beta"),
            ctrl: three(s, CTRL_NAMES),
            tension: s.numeric("tether.tension"),
            depth: s.numeric("kite.depth"),
            length: s.numeric("tether.length"),
            setup,
            tracker,
            last_deflections: None,
            lap_start: None,
            current: Sums::default(),
            total: Sums::default(),
            laps: Vec::new(),
            lap_metrics: Vec::new(),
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

    /// The metric sums over the window of [`Laps::means`] and the tether
    /// length drift per lap over it (`None` for the whole run).
    pub fn window_metrics(&self, skip_laps: usize) -> (MetricSums, Option<f64>) {
        let used: Vec<&(MetricSums, f64, f64)> = self
            .laps
            .iter()
            .zip(&self.lap_metrics)
            .filter(|(l, _)| l.index > skip_laps)
            .map(|(_, m)| m)
            .collect();
        let (Some(first), Some(last)) = (used.first(), used.last()) else {
            return (self.total.metrics, None);
        };
        let mut sums = MetricSums::default();
        for m in &used {
            sums.merge(&m.0);
        }
        (sums, Some((last.2 - first.1) / used.len() as f64))
    }

    /// Lap ends seen (the first, partial lap's included), as a
    /// controller's `path.lap` counts them.
    pub fn lap_ends(&self) -> i32 {
        self.tracker.as_ref().map_or(0, Tracker::lap_ends)
    }

    fn vector(store: &Store, s: Option<[Slot; 3]>) -> Option<V3> {
        s.map(|s| {
            V3::new(
                store.value_f64(s[0]),
                store.value_f64(s[1]),
                store.value_f64(s[2]),
            )
        })
    }

    /// The metrics' point at `t`; advances the path search.
    fn point(&mut self, t: f64, store: &Store) -> (Point, bool) {
        let get = |s: Option<Slot>| s.map(|s| store.value_f64(s));
        let x = Self::vector(store, self.position);
        let fix = match (&mut self.tracker, x, Self::vector(store, self.velocity)) {
            (Some(tr), Some(x), Some(v)) => tr.update(&x, &v),
            _ => None,
        };
        let deflections = self.ctrl.map(|c| {
            let d = c.map(|s| store.value_f64(s));
            match self.setup.limits {
                Some(l) => [0, 1, 2].map(|k| d[k].clamp(-l[k], l[k])),
                None => d,
            }
        });
        let saturated = match (deflections, self.setup.limits) {
            (Some(d), Some(l)) => Some((0..3).any(|k| d[k].abs() >= l[k])),
            _ => None,
        };
        let rates = match (self.last_deflections, deflections) {
            (Some((t0, d0)), Some(d)) if t > t0 => {
                Some([0, 1, 2].map(|k| (d[k] - d0[k]) / (t - t0)))
            }
            _ => None,
        };
        if let Some(d) = deflections {
            self.last_deflections = Some((t, d));
        }
        // Depth of the centre of mass below the surface: the plant's
        // kite.depth, else from the site's origin depth.
        let depth = get(self.depth).or_else(|| Some(self.setup.site?.0 - x?.z));
        let clearance = match (depth, self.setup.site) {
            (Some(d), Some((_, water))) => Some(d.min(water - d)),
            _ => None,
        };
        let point = Point {
            angle: fix.map(|f| f.angle),
            beta: get(self.beta),
            saturated,
            rates,
            tension: get(self.tension),
            clearance,
        };
        (point, fix.is_some_and(|f| f.lap_ended))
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
    /// What the laps and metrics read at every point, no full rows.
    fn demand(&self) -> Option<Demand> {
        let mut always: Vec<Slot> = [
            self.power,
            self.flow,
            self.beta,
            self.tension,
            self.depth,
            self.length,
        ]
        .into_iter()
        .flatten()
        .collect();
        for v in [self.position, self.velocity, self.ctrl]
            .into_iter()
            .flatten()
        {
            always.extend(v);
        }
        Some(Demand {
            every: u64::MAX,
            always,
        })
    }

    fn sample(&mut self, _k: u64, t: f64, store: &Store) {
        let (point, lap_ended) = self.point(t, store);
        let length = self.length.map(|s| store.value_f64(s)).unwrap_or(f64::NAN);
        if lap_ended {
            if let Some((t0, l0)) = self.lap_start {
                let n = self.current.n.max(1) as f64;
                self.laps.push(Lap {
                    index: self.laps.len() + 1,
                    t_start: t0,
                    t_end: t,
                    mean_power_kw: self.current.power / n / 1e3,
                    mean_flow_mps: self.current.flow / n,
                });
                self.lap_metrics.push((self.current.metrics, l0, length));
            }
            self.lap_start = Some((t, length));
            self.current = Sums::default();
        }
        let p = self.power.map(|s| store.value_f64(s)).unwrap_or(f64::NAN);
        let f = self.flow.map(|s| store.value_f64(s)).unwrap_or(f64::NAN);
        for s in [&mut self.current, &mut self.total] {
            s.add(p, f, &point);
        }
    }
}
