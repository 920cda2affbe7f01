//! Metrics of a run that do not depend on the controller's own outputs:
//! everything is measured on the plant's outputs (and the commands the
//! plant receives), against the contract's path and vehicle limits, so
//! any two controllers are measured alike.
//!
//! Window: the complete laps after the scenario's `skip_laps` (the laps of
//! the mean power, [`crate::laps`]); `laps` counts every complete lap. With
//! no complete lap after `skip_laps` the window is the whole run, and
//! summary.json says so (`metrics_window`). A run that did not complete
//! (an FMU's error or discard, a signal) has every metric null.

use serde_json::{json, Value};

/// The metrics, in the order of summary.json's `metrics` object and of the
/// columns of `kitesim compare`'s compare.csv (and a study's runs.csv).
pub const NAMES: [&str; 11] = [
    "laps",
    "mean_power_kw",
    "power_coefficient",
    "rms_path_error_deg",
    "max_path_error_deg",
    "max_sideslip_deg",
    "saturation_share",
    "rms_surface_rate_deg_s",
    "tension_max_kn",
    "min_clearance_m",
    "tether_length_drift_m_per_lap",
];

/// What the metrics sum over one lap (or the whole run), at every
/// communication point.
#[derive(Clone, Copy, Debug)]
pub struct Sums {
    /// Points.
    pub n: u64,
    /// Points with a path angle (the path is known and the kite is not at
    /// the winch), the sum of its squares and its largest value, rad.
    pub angle_n: u64,
    pub angle_sq: f64,
    pub angle_max: f64,
    /// Largest |kite.beta|, rad.
    pub beta_max: f64,
    /// Points with a surface at its limit, and points where that is known.
    pub saturated: u64,
    pub saturation_n: u64,
    /// Sum of the squared rates of the three deflections (rad/s)^2 and how
    /// many rates (three per point after the first).
    pub rate_sq: f64,
    pub rate_n: u64,
    /// Largest tether.tension, N.
    pub tension_max: f64,
    /// Smallest clearance of the centre of mass to the seabed or the
    /// surface, m.
    pub clearance_min: f64,
}

impl Default for Sums {
    fn default() -> Sums {
        Sums {
            n: 0,
            angle_n: 0,
            angle_sq: 0.0,
            angle_max: f64::NEG_INFINITY,
            beta_max: f64::NEG_INFINITY,
            saturated: 0,
            saturation_n: 0,
            rate_sq: 0.0,
            rate_n: 0,
            tension_max: f64::NEG_INFINITY,
            clearance_min: f64::INFINITY,
        }
    }
}

/// One communication point as the metrics see it (`None`: not available).
#[derive(Clone, Copy, Debug, Default)]
pub struct Point {
    /// Angle between the kite and the nearest point of the path, rad.
    pub angle: Option<f64>,
    pub beta: Option<f64>,
    /// Whether any surface is at its limit.
    pub saturated: Option<bool>,
    /// Rates of the three deflections, rad/s (from the second point on).
    pub rates: Option<[f64; 3]>,
    pub tension: Option<f64>,
    pub clearance: Option<f64>,
}

impl Sums {
    pub fn add(&mut self, p: &Point) {
        self.n += 1;
        if let Some(a) = p.angle {
            self.angle_n += 1;
            self.angle_sq += a * a;
            self.angle_max = self.angle_max.max(a);
        }
        if let Some(b) = p.beta {
            self.beta_max = self.beta_max.max(b.abs());
        }
        if let Some(s) = p.saturated {
            self.saturation_n += 1;
            self.saturated += s as u64;
        }
        if let Some(r) = p.rates {
            self.rate_n += 3;
            self.rate_sq += r.iter().map(|x| x * x).sum::<f64>();
        }
        if let Some(t) = p.tension {
            self.tension_max = self.tension_max.max(t);
        }
        if let Some(c) = p.clearance {
            self.clearance_min = self.clearance_min.min(c);
        }
    }

    pub fn merge(&mut self, o: &Sums) {
        self.n += o.n;
        self.angle_n += o.angle_n;
        self.angle_sq += o.angle_sq;
        self.angle_max = self.angle_max.max(o.angle_max);
        self.beta_max = self.beta_max.max(o.beta_max);
        self.saturated += o.saturated;
        self.saturation_n += o.saturation_n;
        self.rate_sq += o.rate_sq;
        self.rate_n += o.rate_n;
        self.tension_max = self.tension_max.max(o.tension_max);
        self.clearance_min = self.clearance_min.min(o.clearance_min);
    }
}

/// The window's numbers besides its sums.
pub struct Window {
    /// Complete laps of the run.
    pub laps: usize,
    pub mean_power_kw: f64,
    pub power_coefficient: f64,
    /// Tether length change over the window per lap (m), if the window is
    /// made of laps.
    pub drift_m_per_lap: Option<f64>,
}

/// A finite number, else null.
fn number(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

fn ratio(a: f64, n: u64) -> f64 {
    if n > 0 {
        a / n as f64
    } else {
        f64::NAN
    }
}

/// The `metrics` object, keys in [`NAMES`] order; `None` (a run that did
/// not complete): every value null.
pub fn to_json(m: Option<(&Window, &Sums)>) -> Value {
    let Some((w, s)) = m else {
        return Value::Object(NAMES.iter().map(|n| (n.to_string(), Value::Null)).collect());
    };
    let deg = f64::to_degrees;
    let values = [
        json!(w.laps),
        number(w.mean_power_kw),
        number(w.power_coefficient),
        number(deg(ratio(s.angle_sq, s.angle_n).sqrt())),
        number(deg(s.angle_max)),
        number(deg(s.beta_max)),
        number(ratio(s.saturated as f64, s.saturation_n)),
        number(deg(ratio(s.rate_sq, s.rate_n).sqrt())),
        number(s.tension_max / 1e3),
        number(s.clearance_min),
        number(w.drift_m_per_lap.unwrap_or(f64::NAN)),
    ];
    Value::Object(
        NAMES
            .iter()
            .zip(values)
            .map(|(n, v)| (n.to_string(), v))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_of_two_laps_merge_to_the_sums_of_both() {
        let p = |a: f64, sat: bool, t: f64| Point {
            angle: Some(a),
            beta: Some(-a),
            saturated: Some(sat),
            rates: Some([a, 0.0, 0.0]),
            tension: Some(t),
            clearance: Some(10.0 - a),
        };
        let (mut one, mut two, mut all) = (Sums::default(), Sums::default(), Sums::default());
        for (s, q) in [
            (&mut one, p(0.01, true, 5e3)),
            (&mut two, p(0.03, false, 7e3)),
        ] {
            s.add(&q);
            all.add(&q);
        }
        one.merge(&two);
        let w = Window {
            laps: 2,
            mean_power_kw: 20.0,
            power_coefficient: 1.3,
            drift_m_per_lap: None,
        };
        let (a, b) = (to_json(Some((&w, &one))), to_json(Some((&w, &all))));
        assert_eq!(a, b);
        let keys: Vec<&String> = a.as_object().unwrap().keys().collect();
        assert_eq!(keys, NAMES, "summary.json keeps NAMES' order");
        assert_eq!(a["saturation_share"], 0.5);
        assert_eq!(a["tension_max_kn"], 7.0);
        assert_eq!(a["min_clearance_m"], 9.97);
        let rms = (0.5f64 * (0.01 * 0.01 + 0.03 * 0.03)).sqrt().to_degrees();
        assert!((a["rms_path_error_deg"].as_f64().unwrap() - rms).abs() < 1e-12);
        assert!((a["max_sideslip_deg"].as_f64().unwrap() - 0.03f64.to_degrees()).abs() < 1e-12);
        assert_eq!(a["tether_length_drift_m_per_lap"], Value::Null);
        // A run that did not complete: every metric null, none missing.
        let none = to_json(None);
        assert!(NAMES.iter().all(|n| none[*n].is_null()));
    }
}
