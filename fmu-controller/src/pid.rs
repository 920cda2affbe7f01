//! A sampled PID with a filtered derivative and anti-windup, for level 3.
//!
//! At sample k, `h` seconds after the previous sample:
//! - integral: backward rectangle, `I_k = I_{k-1} + e_k h`, by conditional
//!   integration (frozen while the actuator the channel drives is
//!   saturated and integrating would push it further) and clamped to
//!   `|ki I| <= i_limit`;
//! - derivative: of a rate supplied by the caller (measured, no sampling
//!   delay) or else the backward difference of the error, through a
//!   first-order low-pass of time constant `tau` discretised exactly,
//!   `D_k = a D_{k-1} + (1 - a) raw_k` with `a = exp(-h / tau)`;
//! - output `u_k = kp e_k + ki I_k + kd D_k`.

use fmi_export::Variables;
use serde::{Deserialize, Serialize};

/// Gains and limits of one channel (parameters `moment.<channel>.*`; the
/// channel's defaults and `{label}`, what its error is, come from
/// [`crate::moment::MomentParams`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct PidGains {
    /// proportional gain on {label}, N m per rad
    #[var(name = "kp", unit = "N.m", tunable)]
    pub kp: f64,
    /// integral gain on {label}, N m per (rad s)
    #[var(name = "ki", tunable)]
    pub ki: f64,
    /// derivative gain on {label}, N m s per rad
    #[var(name = "kd", tunable)]
    pub kd: f64,
    /// time constant of the derivative's first-order filter (0 = none)
    #[var(name = "tau", unit = "s", tunable, check = fmi_export::checks::non_negative)]
    pub tau: f64,
    /// anti-windup: largest |ki * integral|
    #[var(name = "i_limit", unit = "N.m", tunable)]
    pub i_limit: f64,
}

/// Memory of one channel between samples.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PidState {
    pub integral: f64,
    pub derivative: f64,
    pub last_error: Option<f64>,
}

impl PidState {
    /// Output at a new sample. `h`: time since the previous sample (`None`
    /// at the first one); `rate`: de/dt if known; `saturated`: the
    /// actuator was at its limit at the previous sample.
    pub fn update(
        &mut self,
        g: &PidGains,
        e: f64,
        rate: Option<f64>,
        h: Option<f64>,
        saturated: bool,
    ) -> f64 {
        let raw = match (rate, h, self.last_error) {
            (Some(r), _, _) => r,
            (None, Some(h), Some(e0)) if h > 0.0 => (e - e0) / h,
            _ => 0.0,
        };
        let a = match h {
            Some(h) if g.tau > 0.0 && self.last_error.is_some() => (-h / g.tau).exp(),
            _ => 0.0,
        };
        self.derivative = a * self.derivative + (1.0 - a) * raw;
        if let Some(h) = h {
            let unsaturated = g.kp * e + g.ki * self.integral + g.kd * self.derivative;
            let pushes_further = unsaturated * g.ki * e > 0.0;
            if !(saturated && pushes_further) {
                self.integral += e * h;
            }
            if g.ki != 0.0 {
                let lim = (g.i_limit / g.ki).abs();
                self.integral = self.integral.clamp(-lim, lim);
            }
        }
        self.last_error = Some(e);
        g.kp * e + g.ki * self.integral + g.kd * self.derivative
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gains() -> PidGains {
        PidGains {
            kp: 2.0,
            ki: 0.5,
            kd: 0.1,
            tau: 0.05,
            i_limit: 1.0,
        }
    }

    #[test]
    fn proportional_and_first_sample() {
        let mut s = PidState::default();
        let g = PidGains {
            ki: 0.0,
            kd: 0.0,
            ..gains()
        };
        assert_eq!(s.update(&g, 0.3, None, None, false), 0.6);
    }

    #[test]
    fn integral_of_a_constant_error_is_linear_until_the_limit() {
        let mut s = PidState::default();
        let g = PidGains {
            kp: 0.0,
            kd: 0.0,
            ..gains()
        };
        s.update(&g, 1.0, None, None, false);
        for _ in 0..10 {
            s.update(&g, 1.0, None, Some(0.1), false);
        }
        assert!((s.integral - 1.0).abs() < 1e-12);
        for _ in 0..100 {
            s.update(&g, 1.0, None, Some(0.1), false);
        }
        // i_limit / ki = 2.
        assert!((s.integral - 2.0).abs() < 1e-12);
    }

    #[test]
    fn saturation_freezes_the_integral_only_when_it_would_grow() {
        let g = PidGains { kd: 0.0, ..gains() };
        let mut s = PidState {
            integral: 0.5,
            ..Default::default()
        };
        s.update(&g, 1.0, None, Some(0.1), true);
        assert_eq!(s.integral, 0.5);
        // An error of the other sign unwinds it even while saturated.
        let mut s = PidState {
            integral: 0.5,
            ..Default::default()
        };
        s.update(&g, -0.1, None, Some(0.1), true);
        assert!((s.integral - 0.49).abs() < 1e-12);
    }

    #[test]
    fn filtered_derivative_of_a_ramp_converges_to_the_slope() {
        let g = PidGains {
            kp: 0.0,
            ki: 0.0,
            kd: 1.0,
            ..gains()
        };
        let mut s = PidState::default();
        let h = 0.01;
        let mut u = 0.0;
        for k in 0..200 {
            u = s.update(&g, 3.0 * k as f64 * h, None, (k > 0).then_some(h), false);
        }
        assert!((u - 3.0).abs() < 1e-9, "{u}");
        // A step is smoothed with time constant tau: after one sample the
        // filtered value is (1 - exp(-h/tau)) of the raw difference.
        let mut s = PidState::default();
        s.update(&g, 0.0, None, None, false);
        let u = s.update(&g, 1.0, None, Some(h), false);
        assert!((u - (1.0 - (-h / g.tau).exp()) / h).abs() < 1e-9);
    }

    #[test]
    fn supplied_rate_is_used_without_delay_when_unfiltered() {
        let g = PidGains {
            kp: 0.0,
            ki: 0.0,
            kd: 2.0,
            tau: 0.0,
            i_limit: 0.0,
        };
        let mut s = PidState::default();
        assert_eq!(s.update(&g, 5.0, Some(0.7), None, false), 1.4);
    }
}
