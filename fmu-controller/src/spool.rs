//! The intra-cycle spooling controller (paper section 4.2, eq. 22-31).
//!
//! The lap `s in [0, 1)` is cut into five regions by
//! `S = [sc - s_w, sc + s_w, 0.5 + sc - s_w, 0.5 + sc + s_w, 1]` (eq. 29;
//! `sc = 0.25`, the lobe ends where the tension is low): reel in inside the
//! two windows of half-width `s_w` (eq. 30), reel out elsewhere, both at the
//! spool speed `u_spool`, one third of the last lap's mean flow speed at
//! the kite (eq. 24); until a valid lap has been measured, of the flow
//! speed at the kite at the latest sample (not of the first sample alone: a
//! master may hand the controller a zero flow once at the start, as fmpy's
//! `simulate_ssp` does, which would stop the winch for the whole first lap).
//!
//! Net-zero spooling (eq. 22), written in the path variable with the mean
//! `ds/dt` of each region over the last lap, `sdot_i` (eq. 25-28): the time
//! spent in region i is `len_i / sdot_i` and the reeled length
//! `u_spool * sum_i sign_i len_i / sdot_i` must vanish. With the region
//! lengths of eq. 29 this is linear in `s_w`:
//!
//! ```text
//! s_w = [sc/sdot_1 + 0.5/sdot_3 + (0.5 - sc)/sdot_5]
//!       / [1/sdot_1 + 2/sdot_2 + 2/sdot_3 + 2/sdot_4 + 1/sdot_5]
//! ```
//!
//! (`s_w = 1/8` for uniform speed), clipped to `[width_min, width_max]`.
//!
//! The tether-length set-point (eq. 31) integrates the switched command
//! over the path, `l_SP(s) = l_T0 + sum_i sign_i u_spool |[0, s] in region i| / sdot_i`,
//! and a proportional loop tracks it: `u_T = sign u_spool + k_l (l_SP - l_T)`,
//! kept >= 0 while reeling out and <= 0 while reeling in. Until a valid lap
//! has given `sdot`, the set-point uses the ds/dt of the kite's initial
//! motion along the path in every region (or is `l_T0` if it moves
//! backwards or not at all).
//!
//! The elevator trims the kite: `elevator_out` (high angle of attack) while
//! reeling out, `elevator_in` (low angle of attack) while reeling in.

use fmi_export::params::Scope;
use fmi_export::Variables;
use serde::{Deserialize, Serialize};

/// Number of spooling regions of one lap.
pub const REGIONS: usize = 5;
/// Out, in, out, in, out.
pub const SIGN: [f64; REGIONS] = [1.0, -1.0, 1.0, -1.0, 1.0];

/// Tuning of the spooling controller (parameters `spool.*`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
#[vars(validate = SpoolParams::widths)]
pub struct SpoolParams {
    /// intra-cycle spooling on (off: winch speed 0, reel-out elevator)
    #[var(name = "enabled", default = true, tunable)]
    pub enabled: bool,
    /// l_T0 of eq. 31: mean tether length set-point
    #[var(name = "mean_length", unit = "m", default = 125.0, check = fmi_export::checks::positive)]
    pub mean_length: f64,
    /// sc: centre of the first reel-in window in s (the second is at 0.5 +
    /// sc); 0 < sc < 0.5
    #[var(name = "centre", unit = "1", default = 0.25, check = centre)]
    pub centre: f64,
    /// s_w of the first laps, before a valid lap has been measured
    #[var(name = "initial_width", unit = "1", default = 0.125)]
    pub initial_width: f64,
    /// lower clip of the solved s_w
    #[var(name = "width_min", unit = "1", default = 0.0, tunable)]
    pub width_min: f64,
    /// upper clip of the solved s_w (at most min(sc, 0.5 - sc))
    #[var(name = "width_max", unit = "1", default = 0.25, tunable)]
    pub width_max: f64,
    /// u_spool / lap-mean flow speed at the kite (eq. 24: one third)
    #[var(name = "speed_fraction", unit = "1", default = 1.0 / 3.0, tunable)]
    pub speed_fraction: f64,
    /// k_l: winch speed per metre of tether-length error, 1/s
    #[var(name = "length_gain", default = 0.1, tunable)]
    pub length_gain: f64,
    /// elevator while reeling in (low angle of attack)
    #[var(name = "elevator_in", unit = "rad", default = 23f64.to_radians(), tunable)]
    pub elevator_in: f64,
    /// elevator while reeling out (high angle of attack)
    #[var(name = "elevator_out", unit = "rad", default = 0.0, tunable)]
    pub elevator_out: f64,
}

fn centre(sc: f64) -> Result<(), String> {
    match sc > 0.0 && sc < 0.5 {
        true => Ok(()),
        false => Err("must be in (0, 0.5)".into()),
    }
}

impl SpoolParams {
    fn widths(&self, s: &Scope) -> Result<(), String> {
        let w_lim = self.centre.min(0.5 - self.centre);
        if self.width_min >= 0.0 && self.width_min <= self.width_max && self.width_max <= w_lim {
            return Ok(());
        }
        Err(format!(
            "{} = {}: needs 0 <= {} <= {} <= min(sc, 0.5 - sc)",
            s.name(Self::WIDTH_MAX),
            self.width_max,
            s.name(Self::WIDTH_MIN),
            s.name(Self::WIDTH_MAX)
        ))
    }
}

/// Region boundaries `[0, S_1, .., S_4, 1]` of eq. 29.
pub fn boundaries(centre: f64, width: f64) -> [f64; REGIONS + 1] {
    let c2 = 0.5 + centre;
    [
        0.0,
        centre - width,
        centre + width,
        c2 - width,
        c2 + width,
        1.0,
    ]
}

/// Region index of `s` in [0, 1).
pub fn region(centre: f64, width: f64, s: f64) -> usize {
    let b = boundaries(centre, width);
    (1..REGIONS).take_while(|&i| s >= b[i]).count()
}

/// s_w solving eq. 28 for the `sdot` of the last lap (unclipped).
pub fn solve_width(centre: f64, sdot: &[f64; REGIONS]) -> f64 {
    let inv = sdot.map(|v| 1.0 / v);
    let num = centre * inv[0] + 0.5 * inv[2] + (0.5 - centre) * inv[4];
    let den = inv[0] + 2.0 * (inv[1] + inv[2] + inv[3]) + inv[4];
    num / den
}

/// Net reeled length over a lap per unit spool speed (s), for the regions
/// of `width` and the speeds `sdot`: zero at the solved width.
pub fn net_spool_time(centre: f64, width: f64, sdot: &[f64; REGIONS]) -> f64 {
    let b = boundaries(centre, width);
    (0..REGIONS)
        .map(|i| SIGN[i] * (b[i + 1] - b[i]) / sdot[i])
        .sum()
}

/// l_SP(s) of eq. 31.
pub fn length_setpoint(
    l0: f64,
    u_spool: f64,
    centre: f64,
    width: f64,
    sdot: &[f64; REGIONS],
    s: f64,
) -> f64 {
    let b = boundaries(centre, width);
    let reeled: f64 = (0..REGIONS)
        .map(|i| SIGN[i] * ((s.min(b[i + 1]) - b[i]).max(0.0)) / sdot[i])
        .sum();
    l0 + u_spool * reeled
}

/// Statistics of the lap in progress.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct LapStats {
    time: [f64; REGIONS],
    progress: [f64; REGIONS],
    flow_time_integral: f64,
}

/// Memory of the spooling controller.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpoolState {
    /// s_w of the lap in progress.
    pub width: f64,
    /// u_spool, m/s.
    pub u_spool: f64,
    /// Mean ds/dt per region from the last valid lap.
    pub sdot: Option<[f64; REGIONS]>,
    /// `u_spool` comes from a valid lap's mean flow speed.
    flow_measured: bool,
    stats: LapStats,
}

/// Command of one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpoolCommand {
    /// Winch speed, m/s, + = out.
    pub winch_speed: f64,
    pub elevator: f64,
    pub length_setpoint: f64,
    /// +1 reeling out, -1 reeling in, 0 disabled.
    pub mode: i32,
}

impl SpoolState {
    /// Initial state; `flow_speed`: flow speed at the kite at the start,
    /// which sets `u_spool` until the next sample ([`Self::assume_flow_speed`]).
    pub fn new(p: &SpoolParams, flow_speed: f64) -> Self {
        SpoolState {
            width: p.initial_width.clamp(p.width_min, p.width_max),
            u_spool: p.speed_fraction * flow_speed,
            sdot: None,
            flow_measured: false,
            stats: LapStats::default(),
        }
    }

    /// Until a valid lap has given the lap-mean flow speed of eq. 24, the
    /// flow speed at the kite now stands in for it.
    pub fn assume_flow_speed(&mut self, p: &SpoolParams, flow_speed: f64) {
        if !self.flow_measured {
            self.u_spool = p.speed_fraction * flow_speed;
        }
    }

    /// Until a lap has been measured, take `sdot` (> 0) in every region
    /// for the set-point of eq. 31 (ignored if not positive and finite).
    pub fn assume_uniform_sdot(&mut self, sdot: f64) {
        if self.sdot.is_none() && sdot > 0.0 && sdot.is_finite() {
            self.sdot = Some([sdot; REGIONS]);
        }
    }

    /// Credit `dt` seconds, the path progress `ds` and the flow speed to
    /// the region of `s` (where the kite was during that time).
    pub fn record(&mut self, p: &SpoolParams, s: f64, ds: f64, dt: f64, flow_speed: f64) {
        let i = region(p.centre, self.width, s);
        self.stats.time[i] += dt;
        self.stats.progress[i] += ds;
        self.stats.flow_time_integral += flow_speed * dt;
    }

    /// End of a lap: if it was `valid`, take its mean ds/dt per region and
    /// mean flow speed and solve for the next width; start new statistics.
    pub fn end_lap(&mut self, p: &SpoolParams, valid: bool) {
        let st = std::mem::take(&mut self.stats);
        let duration: f64 = st.time.iter().sum();
        let progress: f64 = st.progress.iter().sum();
        if !valid || !(duration > 0.0) || !(progress > 0.0) {
            return;
        }
        // A region the kite crossed too fast to be sampled (or not forward)
        // gets the lap mean.
        let mean = progress / duration;
        let sdot: [f64; REGIONS] = std::array::from_fn(|i| {
            let v = st.progress[i] / st.time[i];
            if st.time[i] > 0.0 && v > 0.0 {
                v
            } else {
                mean
            }
        });
        self.u_spool = p.speed_fraction * st.flow_time_integral / duration;
        self.flow_measured = true;
        self.width = solve_width(p.centre, &sdot).clamp(p.width_min, p.width_max);
        self.sdot = Some(sdot);
    }

    /// Winch command and elevator at path variable `s` and tether length
    /// `length`.
    pub fn command(&self, p: &SpoolParams, s: f64, length: f64) -> SpoolCommand {
        if !p.enabled {
            return SpoolCommand {
                winch_speed: 0.0,
                elevator: p.elevator_out,
                length_setpoint: length,
                mode: 0,
            };
        }
        let sign = SIGN[region(p.centre, self.width, s)];
        let setpoint = match &self.sdot {
            Some(sdot) => {
                length_setpoint(p.mean_length, self.u_spool, p.centre, self.width, sdot, s)
            }
            None => p.mean_length,
        };
        let u = sign * self.u_spool + p.length_gain * (setpoint - length);
        let reel_out = sign > 0.0;
        SpoolCommand {
            winch_speed: if reel_out { u.max(0.0) } else { u.min(0.0) },
            elevator: if reel_out {
                p.elevator_out
            } else {
                p.elevator_in
            },
            length_setpoint: setpoint,
            mode: if reel_out { 1 } else { -1 },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> SpoolParams {
        crate::controller::tests::params().spool
    }

    #[test]
    fn regions_of_eq_29() {
        let b = boundaries(0.25, 0.1);
        assert_eq!(b, [0.0, 0.15, 0.35, 0.65, 0.85, 1.0]);
        let r: Vec<usize> = [0.0, 0.149, 0.15, 0.34, 0.35, 0.7, 0.85, 0.999]
            .iter()
            .map(|&s| region(0.25, 0.1, s))
            .collect();
        assert_eq!(r, vec![0, 0, 1, 1, 2, 3, 4, 4]);
    }

    #[test]
    fn uniform_speed_gives_an_eighth() {
        assert!((solve_width(0.25, &[0.02; REGIONS]) - 0.125).abs() < 1e-15);
    }

    #[test]
    fn solved_width_gives_zero_net_spooling_for_known_speeds() {
        // Slow at the lobe ends (turns), fast through the middle.
        let sdot = [0.025, 0.012, 0.03, 0.014, 0.022];
        let w = solve_width(0.25, &sdot);
        assert!(w > 0.0 && w < 0.25);
        assert!(net_spool_time(0.25, w, &sdot).abs() < 1e-12);
        // Hand check: num = 0.25/0.025 + 0.5/0.03 + 0.25/0.022,
        // den = 1/0.025 + 2/0.012 + 2/0.03 + 2/0.014 + 1/0.022.
        let num = 10.0 + 50.0 / 3.0 + 0.25 / 0.022;
        let den = 40.0 + 2.0 / 0.012 + 2.0 / 0.03 + 2.0 / 0.014 + 1.0 / 0.022;
        assert!((w - num / den).abs() < 1e-15);
        // The set-point then returns to l_T0 after a lap.
        let l1 = length_setpoint(125.0, 0.5, 0.25, w, &sdot, 1.0);
        assert!((l1 - 125.0).abs() < 1e-9);
    }

    #[test]
    fn simulated_lap_statistics_drive_the_width_to_net_zero() {
        // Fly two laps with a known ds/dt profile; the width solved from the
        // first makes the second lap's reeled length vanish.
        let p = params();
        let sdot_of = |s: f64| 0.02 + 0.01 * (4.0 * std::f64::consts::PI * s).cos();
        let mut st = SpoolState::new(&p, 1.5);
        let fly_lap = |st: &mut SpoolState| {
            let (mut s, dt, mut reeled) = (0.0, 0.001, 0.0);
            while s < 1.0 {
                let ds = sdot_of(s) * dt;
                reeled += SIGN[region(p.centre, st.width, s)] * st.u_spool * dt;
                st.record(&p, s, ds, dt, 1.5);
                s += ds;
            }
            reeled
        };
        fly_lap(&mut st);
        st.end_lap(&p, true);
        assert!((st.u_spool - 0.5).abs() < 1e-9);
        // Measured: the current flow speed no longer stands in for it.
        st.assume_flow_speed(&p, 3.0);
        assert!((st.u_spool - 0.5).abs() < 1e-9);
        let reeled = fly_lap(&mut st);
        // Region means of a smoothly varying speed: the residual is the
        // within-region variation of 1/sdot, far below one region's worth
        // (u_spool * lap time / 5 ~ 5 m).
        assert!(reeled.abs() < 0.05, "reeled {reeled} m over the lap");
    }

    #[test]
    fn winch_command_sign_rules_and_elevator() {
        let p = params();
        let st = SpoolState::new(&p, 1.5);
        let out = st.command(&p, 0.05, 125.0);
        assert_eq!((out.mode, out.elevator), (1, 0.0));
        assert!((out.winch_speed - 0.5).abs() < 1e-12);
        let inn = st.command(&p, 0.25, 125.0);
        assert_eq!((inn.mode, inn.elevator), (-1, p.elevator_in));
        assert!((inn.winch_speed + 0.5).abs() < 1e-12);
        // Far too long while reeling out: the feedback would reel in, but
        // the command stays >= 0.
        assert_eq!(st.command(&p, 0.05, 140.0).winch_speed, 0.0);
        assert_eq!(st.command(&p, 0.25, 110.0).winch_speed, 0.0);
        // Slightly short while reeling out: faster out.
        assert!((st.command(&p, 0.05, 124.0).winch_speed - 0.6).abs() < 1e-12);
    }

    #[test]
    fn initial_sdot_is_taken_only_if_usable_and_nothing_was_measured() {
        let p = params();
        let mut st = SpoolState::new(&p, 1.5);
        st.assume_uniform_sdot(-0.01);
        st.assume_uniform_sdot(f64::NAN);
        assert_eq!(st.sdot, None);
        st.assume_uniform_sdot(0.01);
        assert_eq!(st.sdot, Some([0.01; REGIONS]));
        st.assume_uniform_sdot(0.02);
        assert_eq!(st.sdot, Some([0.01; REGIONS]));
        // Uniform ds/dt: the set-point is the triangle of eq. 31 around
        // l_T0, +u_spool * 0.125 / sdot at the start of the first window.
        let l = st.command(&p, 0.125, 125.0).length_setpoint;
        assert!((l - (125.0 + 0.5 * 0.125 / 0.01)).abs() < 1e-9, "{l}");
    }

    #[test]
    fn before_a_lap_u_spool_follows_the_flow_speed_now() {
        let p = params();
        // A zero flow in the first sample does not stop the winch.
        let mut st = SpoolState::new(&p, 0.0);
        assert_eq!(st.command(&p, 0.05, 125.0).winch_speed, 0.0);
        st.assume_flow_speed(&p, 1.5);
        assert!((st.command(&p, 0.05, 125.0).winch_speed - 0.5).abs() < 1e-12);
        // An invalid lap measures nothing.
        st.end_lap(&p, false);
        st.assume_flow_speed(&p, 3.0);
        assert!((st.u_spool - 1.0).abs() < 1e-12);
    }

    #[test]
    fn invalid_laps_change_nothing() {
        let p = params();
        let mut st = SpoolState::new(&p, 1.5);
        st.record(&p, 0.1, 0.5, 20.0, 3.0);
        st.end_lap(&p, false);
        assert_eq!(st, SpoolState::new(&p, 1.5));
    }
}
