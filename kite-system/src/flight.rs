//! Flying the system and summarising the flight per lap.

use crate::System;
use fmi_master::master::{Demand, Observer, Outcome, Store};
use fmi_master::md::VarType;

/// Largest angle between the kite and Gamma(s*) still under control, rad.
pub const LOST_ANGLE_DEG: f64 = 20.0;
/// Longest time without completing a lap, s (laps take 60-110 s).
pub const STALL_TIME: f64 = 300.0;

/// One flight, reduced to what the tests check and report.
#[derive(Clone, Debug, Default)]
pub struct Summary {
    /// Simulated time, s.
    pub time: f64,
    /// Complete laps after the warm-up.
    pub laps: usize,
    /// RMS and maximum of path.angle_error over those laps, deg.
    pub rms_angle_deg: f64,
    pub max_angle_deg: f64,
    /// Tether length at each counted lap start, m.
    pub lap_start_lengths: Vec<f64>,
    /// Duration of each counted lap, s.
    pub lap_times: Vec<f64>,
    /// Mean power and flow speed at the kite over the counted laps.
    pub mean_power: f64,
    pub mean_flow_speed: f64,
    /// Why control was lost, if it was: a path angle error above
    /// LOST_ANGLE_DEG, a plant discard (surface, seabed, tether), an FMU
    /// error, the controller's safe mode, or no lap for STALL_TIME (the kite
    /// stopped flying cross-current).
    pub lost: Option<String>,
}

impl Summary {
    /// Largest |change of tether length| from one lap start to the next.
    pub fn max_drift_per_lap(&self) -> f64 {
        self.lap_start_lengths
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .fold(0.0, f64::max)
    }
    /// Power coefficient P / (0.5 rho A v^3), v = mean flow at the kite.
    pub fn power_coefficient(&self, rho: f64, area: f64) -> f64 {
        self.mean_power / (0.5 * rho * area * self.mean_flow_speed.powi(3))
    }
}

type Slot = (VarType, usize);

/// The flight's bookkeeping at every communication point.
struct Flight {
    h: f64,
    warmup: usize,
    laps: usize,
    /// tether.length, power, kite.flow_speed, path.s, path.angle_error,
    /// path.lap, status.safe_mode.
    slots: [Slot; 7],
    sum: Summary,
    boundaries: usize,
    last_lap: f64,
    sq: f64,
    n: usize,
    p_int: f64,
    u_int: f64,
    t_lap: f64,
    t_boundary: f64,
    done: bool,
}

impl Flight {
    fn new(store: &Store, h: f64, warmup: usize, laps: usize) -> Result<Flight, String> {
        let slot = |n: &str| store.numeric(n).ok_or(format!("no output `{n}`"));
        Ok(Flight {
            h,
            warmup,
            laps,
            slots: [
                slot("tether.length")?,
                slot("power")?,
                slot("kite.flow_speed")?,
                slot("path.s")?,
                slot("path.angle_error")?,
                slot("path.lap")?,
                slot("status.safe_mode")?,
            ],
            sum: Summary::default(),
            boundaries: 0,
            last_lap: 0.0,
            sq: 0.0,
            n: 0,
            p_int: 0.0,
            u_int: 0.0,
            t_lap: 0.0,
            t_boundary: 0.0,
            done: false,
        })
    }

    fn summary(mut self) -> Summary {
        let sum = &mut self.sum;
        sum.laps = sum.lap_start_lengths.len().saturating_sub(1);
        let counted: f64 = sum.lap_times.iter().sum();
        if self.n > 0 && counted > 0.0 {
            sum.rms_angle_deg = (self.sq / self.n as f64).sqrt();
            sum.mean_power = self.p_int / (self.n as f64 * self.h);
            sum.mean_flow_speed = self.u_int / (self.n as f64 * self.h);
        }
        self.sum
    }
}

impl Observer for Flight {
    fn demand(&self) -> Option<Demand> {
        Some(Demand {
            every: u64::MAX,
            always: self.slots.to_vec(),
        })
    }

    fn done(&self) -> bool {
        self.done
    }

    /// The flight after each step (the point k = 0 is the start).
    fn sample(&mut self, k: u64, t: f64, store: &Store) {
        let v = self.slots.map(|s| store.value_f64(s));
        let (length, power, flow, angle, lap) = (v[0], v[1], v[2], v[4].to_degrees(), v[5]);
        self.sum.time = t;
        if k == 0 {
            (self.last_lap, self.t_boundary) = (lap, t);
            return;
        }
        let sum = &mut self.sum;
        if angle > LOST_ANGLE_DEG {
            sum.lost = Some(format!("t = {t:.2} s: path angle error {angle:.1} deg"));
        } else if v[6] != 0.0 {
            sum.lost = Some(format!("t = {t:.2} s: controller in safe mode"));
        } else if t - self.t_boundary > STALL_TIME {
            sum.lost = Some(format!("t = {t:.2} s: no lap for {STALL_TIME} s"));
        }
        if sum.lost.is_some() {
            self.done = true;
            return;
        }
        if lap != self.last_lap {
            self.boundaries += 1;
            self.t_boundary = t;
            self.last_lap = lap;
            if self.boundaries > self.warmup {
                sum.lap_start_lengths.push(length);
                if self.boundaries > self.warmup + 1 {
                    sum.lap_times.push(t - self.t_lap);
                }
                self.t_lap = t;
            }
            if sum.lap_start_lengths.len() > self.laps {
                self.done = true;
                return;
            }
        }
        if self.boundaries > self.warmup {
            self.sq += angle * angle;
            self.n += 1;
            sum.max_angle_deg = sum.max_angle_deg.max(angle);
            self.p_int += power * self.h;
            self.u_int += flow * self.h;
        }
    }
}

/// Fly for at most `duration` s or until `laps` laps after `warmup` lap
/// boundaries have been completed.
pub fn fly(sys: &System, duration: f64, warmup: usize, laps: usize) -> Summary {
    let mut f = match Flight::new(&sys.layout(), sys.h, warmup, laps) {
        Ok(f) => f,
        Err(e) => {
            return Summary {
                lost: Some(e),
                ..Summary::default()
            }
        }
    };
    match sys.run(duration, &mut f) {
        Ok(r) => match r.outcome {
            Outcome::Completed => {}
            Outcome::Discarded {
                time,
                role,
                message,
            }
            | Outcome::Failed {
                time,
                role,
                message,
            } => f.sum.lost = Some(format!("t = {time:.2} s, {role}: {message}")),
            Outcome::Interrupted { time } => {
                f.sum.lost = Some(format!("t = {time:.2} s: interrupted"))
            }
        },
        Err(e) => f.sum.lost = Some(e),
    }
    f.summary()
}
