//! Flying the system and summarising the flight per lap.

use super::{System, CTRL, PLANT};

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

struct Probes {
    plant: Vec<u32>,
    ctrl: Vec<u32>,
    safe: u32,
}

/// Fly for at most `duration` s or until `laps` laps after `warmup` lap
/// boundaries have been completed.
pub fn fly(sys: &mut System, duration: f64, warmup: usize, laps: usize) -> Summary {
    let pr = Probes {
        plant: ["tether.length", "power", "kite.flow_speed"]
            .map(|n| sys.vr(PLANT, n))
            .to_vec(),
        ctrl: ["path.s", "path.angle_error"]
            .map(|n| sys.vr(CTRL, n))
            .to_vec(),
        safe: sys.vr(CTRL, "status.safe_mode"),
    };
    let (mut pv, mut cv) = ([0.0; 3], [0.0; 2]);
    let mut sum = Summary::default();
    let (mut boundaries, mut last_lap) = (0usize, sys.integer(CTRL, "path.lap"));
    let (mut sq, mut n, mut p_int, mut u_int, mut t_lap) = (0.0, 0usize, 0.0, 0.0, 0.0);
    let mut t_boundary = sys.t;
    let steps = (duration / sys.h).round() as usize;
    for _ in 0..steps {
        if let Err(e) = sys.step() {
            sum.lost = Some(e);
            break;
        }
        sys.get(PLANT, &pr.plant, &mut pv);
        sys.get(CTRL, &pr.ctrl, &mut cv);
        let lap = sys.integer(CTRL, "path.lap");
        let angle = cv[1].to_degrees();
        if angle > LOST_ANGLE_DEG {
            sum.lost = Some(format!(
                "t = {:.2} s: path angle error {angle:.1} deg",
                sys.t
            ));
        } else if sys.boolean(CTRL, pr.safe) {
            sum.lost = Some(format!("t = {:.2} s: controller in safe mode", sys.t));
        } else if sys.t - t_boundary > STALL_TIME {
            sum.lost = Some(format!("t = {:.2} s: no lap for {STALL_TIME} s", sys.t));
        }
        if sum.lost.is_some() {
            break;
        }
        if lap != last_lap {
            boundaries += 1;
            t_boundary = sys.t;
            last_lap = lap;
            if boundaries > warmup {
                sum.lap_start_lengths.push(pv[0]);
                if boundaries > warmup + 1 {
                    sum.lap_times.push(sys.t - t_lap);
                }
                t_lap = sys.t;
            }
            if sum.lap_start_lengths.len() > laps {
                break;
            }
        }
        if boundaries > warmup {
            sq += angle * angle;
            n += 1;
            sum.max_angle_deg = sum.max_angle_deg.max(angle);
            p_int += pv[1] * sys.h;
            u_int += pv[2] * sys.h;
        }
    }
    sum.time = sys.t;
    sum.laps = sum.lap_start_lengths.len().saturating_sub(1);
    let counted: f64 = sum.lap_times.iter().sum();
    if n > 0 && counted > 0.0 {
        sum.rms_angle_deg = (sq / n as f64).sqrt();
        sum.mean_power = p_int / (n as f64 * sys.h);
        sum.mean_flow_speed = u_int / (n as f64 * sys.h);
    }
    sum
}
