//! One sample of the whole controller: the four levels of the flight
//! controller and the spooling controller, with their memory.
//!
//! [`Core::sample`] maps the kite's state at a communication point to the
//! commands at that point (zero delay); the FMU commits the memory it
//! returns only in `fmi2DoStep`, so that any number of reads before the
//! step give the same answer (see `lib.rs`).

use crate::allocation::{allocate, SurfaceModel};
use crate::geometry::{SphereFrame, V3};
use crate::lap::LapTracker;
use crate::moment::{MomentInputs, MomentParams, MomentState};
use crate::path::{follow, PathParams};
use crate::roll::{desired_tangent_roll, tangent_roll, tangent_roll_rate, RollParams};
use crate::spool::{SpoolParams, SpoolState};
use fmi_export::Variables;
use kite_interface::attitude::body_to_ground;
use serde::{Deserialize, Serialize};

/// Everything the controller reads from the plant at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Centre of mass, ground frame, m.
    pub position: V3,
    /// Velocity of the CM, ground frame, m/s.
    pub velocity: V3,
    /// Roll, pitch, yaw (z-y-x sequence, [`body_to_ground`]), rad.
    pub euler: [f64; 3],
    /// Body angular rates p, q, r, rad/s.
    pub rates: V3,
    /// Side-slip at the CM, rad.
    pub beta: f64,
    /// Flow velocity at the CM, ground frame, m/s.
    pub flow: V3,
    /// Unspooled tether length, m.
    pub tether_length: f64,
}

/// All tuning.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct Params {
    #[var(nested, prefix = "path")]
    pub path: PathParams,
    /// largest change of s* between two samples counted as flight along the
    /// path (larger: the lap's statistics are not used)
    #[var(name = "path.max_jump", unit = "1", default = 0.05, tunable)]
    pub max_s_jump: f64,
    #[var(nested, prefix = "roll")]
    pub roll: RollParams,
    #[var(nested, prefix = "moment")]
    pub moment: MomentParams,
    #[var(nested, prefix = "spool")]
    pub spool: SpoolParams,
    /// apparent speed below which the surfaces are left neutral (no
    /// authority)
    #[var(name = "alloc.min_speed", unit = "m/s", default = 0.1, tunable)]
    pub min_allocation_speed: f64,
}

/// Commands and diagnostics of one sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Output {
    /// `[aileron, elevator, rudder]`, rad.
    pub deflections: [f64; 3],
    /// m/s, + = out.
    pub winch_speed: f64,
    pub s: f64,
    pub laps: i32,
    pub angle_error: f64,
    pub gamma: f64,
    pub gamma_des: f64,
    pub xi: f64,
    pub xi_des: f64,
    /// Desired moment, body frame, N m.
    pub moment_des: [f64; 3],
    pub spool_width: f64,
    pub spool_speed: f64,
    pub length_setpoint: f64,
    /// +1 out, -1 in, 0 spooling disabled or safe mode.
    pub spool_mode: i32,
    pub allocation_solved: bool,
    pub saturated: [bool; 3],
    /// Why the safe command (neutral surfaces, winch held) was given, if it
    /// was.
    pub safe: Option<Safe>,
}

/// Why a sample got the safe command (`status.safe_mode`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Safe {
    /// More than 90 deg from the centre of the figure-8: no path to
    /// follow. The memory of the levels is reset.
    BehindWinch,
    /// `tether.length` <= 0 (e.g. a master's zero before the first real
    /// input): the sample is ignored, the memory is left as it was.
    TetherLength(f64),
    /// The kite at the winch, where its direction is undefined: ignored
    /// like [`Safe::TetherLength`].
    AtWinch(V3),
}

impl Safe {
    /// The input(s) that caused it, as named in the model description.
    pub fn input(&self) -> &'static str {
        match self {
            Safe::BehindWinch => "kite.x/y/z (behind the winch)",
            Safe::TetherLength(_) => "tether.length",
            Safe::AtWinch(_) => "kite.x/y/z",
        }
    }

    /// The sample was ignored: the memory was not touched.
    pub fn ignored(&self) -> bool {
        !matches!(self, Safe::BehindWinch)
    }

    /// The warning for the log.
    pub fn message(&self) -> String {
        match self {
            Safe::BehindWinch => "kite behind the winch (more than 90 deg from the centre of the \
                                  figure-8): safe command (neutral surfaces, winch held) until it \
                                  is back"
                .to_string(),
            Safe::TetherLength(l) => format!(
                "tether.length = {l} m is not > 0: input ignored (controller memory unchanged), \
                 safe command (neutral surfaces, winch held) until it is"
            ),
            Safe::AtWinch(x) => format!(
                "kite.x/y/z = {:?} m: the kite is at the winch, its direction is undefined: \
                 input ignored (controller memory unchanged), safe command (neutral surfaces, \
                 winch held) until it is away",
                x.as_slice()
            ),
        }
    }
}

/// Memory carried from sample to sample.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Core {
    last_s: Option<f64>,
    laps: Option<LapTracker>,
    spool: Option<SpoolState>,
    moment: MomentState,
    saturated: [bool; 3],
    last_flow_speed: f64,
}

/// Non-finite input (an FMI error, naming the input). The FMI layer
/// already rejects non-finite sets; this guards the Rust API.
fn check(i: &Inputs) -> Result<(), String> {
    let finite = |name: &str, v: &[f64]| {
        if v.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(format!("{name} is not finite: {v:?}"))
        }
    };
    finite("kite.x/y/z", i.position.as_slice())?;
    finite("kite.vx/vy/vz", i.velocity.as_slice())?;
    finite("kite.roll/pitch/yaw", &i.euler)?;
    finite("kite.p/q/r", i.rates.as_slice())?;
    finite("kite.beta", &[i.beta])?;
    finite("kite.flow_u/v/w", i.flow.as_slice())?;
    finite("tether.length", &[i.tether_length])?;
    finite_norms(i)
}

/// Finite inputs whose lengths overflow (`kite.x = 1e308`): the controller
/// works with the distance, speed and flow speed, so each vector's norm must
/// be finite too; no kite is 1e154 m away or that fast.
fn finite_norms(i: &Inputs) -> Result<(), String> {
    for (name, v) in [
        ("kite.x/y/z", &i.position),
        ("kite.vx/vy/vz", &i.velocity),
        ("kite.p/q/r", &i.rates),
        ("kite.flow_u/v/w", &i.flow),
    ] {
        if !v.norm().is_finite() {
            return Err(format!(
                "{name} = {:?}: the vector's length overflows (is not finite)",
                v.as_slice()
            ));
        }
    }
    Ok(())
}

/// Finite input no kite can have: a tether length <= 0 or a kite at the
/// winch (1 mm), such as the zeros some masters (fmpy's `simulate_ssp`)
/// feed before the first real outputs.
fn degenerate(i: &Inputs) -> Option<Safe> {
    if !(i.tether_length > 0.0) {
        Some(Safe::TetherLength(i.tether_length))
    } else if !(i.position.norm() >= 1e-3) {
        Some(Safe::AtWinch(i.position))
    } else {
        None
    }
}

impl Core {
    /// Commands at one sample, `h` seconds after the previous one (`None`
    /// at the first), advancing the memory in `self`.
    pub fn sample(
        &mut self,
        p: &Params,
        surfaces: &SurfaceModel,
        i: &Inputs,
        h: Option<f64>,
    ) -> Result<Output, String> {
        check(i)?;
        if let Some(why) = degenerate(i) {
            return Ok(self.ignore(p, i, why));
        }
        let frame = SphereFrame::at(&i.position)
            .ok_or_else(|| format!("kite.x/y/z = {:?}: no direction", i.position.as_slice()))?;
        let flow_speed = i.flow.norm();
        let first_sample = self.spool.is_none();
        let spool = *self
            .spool
            .get_or_insert_with(|| SpoolState::new(&p.spool, flow_speed));
        if i.position.dot(&p.path.shape.centre()) <= 0.0 {
            return Ok(self.behind_the_winch(p, spool, i));
        }

        // Level 1 and lap bookkeeping.
        let path = follow(&p.path, &i.position, &i.velocity, &frame, self.last_s);
        self.last_s = Some(path.s);
        let laps = self.laps.get_or_insert_with(|| LapTracker::new(path.s));
        let mut spool = spool;
        spool.assume_flow_speed(&p.spool, flow_speed);
        if first_sample {
            // ds/dt of the initial motion along the path stands in for the
            // region means until a lap has been measured.
            let along = i.velocity.dot(&path.p_par);
            spool.assume_uniform_sdot(along / p.path.shape.tangent(path.s, frame.radius).norm());
        }
        if let Some(h) = h {
            let step = laps.update(path.s, path.relocated, p.max_s_jump);
            spool.record(&p.spool, step.s_prev, step.ds, h, self.last_flow_speed);
            if let Some(valid) = step.completed {
                spool.end_lap(&p.spool, valid);
            }
        }
        let lap_count = laps.laps;
        self.last_flow_speed = flow_speed;
        self.spool = Some(spool);
        let sc = spool.command(&p.spool, path.s, i.tether_length);

        // Level 2.
        let r = body_to_ground(i.euler);
        let y_k = r * V3::y();
        let gamma = frame.velocity_angle(&i.velocity);
        let xi = tangent_roll(&frame, &y_k);
        let xi_rate = tangent_roll_rate(&frame, &y_k, &(r * i.rates), &i.velocity);
        let xi_des = desired_tangent_roll(&p.roll, gamma, path.gamma_des);

        // Level 3.
        let m_des = self.moment.update(
            &p.moment,
            &MomentInputs {
                xi,
                xi_des,
                xi_rate,
                beta: i.beta,
                h,
                roll_saturated: self.saturated[0],
                yaw_saturated: self.saturated[2],
            },
        );

        // Level 4.
        let v_app_body = r.transpose() * (i.flow - i.velocity);
        let a = allocate(
            surfaces,
            &v_app_body,
            &m_des,
            sc.elevator,
            p.min_allocation_speed,
        );
        self.saturated = a.saturated;

        Ok(Output {
            deflections: a.deflections,
            winch_speed: sc.winch_speed,
            s: path.s,
            laps: lap_count,
            angle_error: path.angle_error,
            gamma,
            gamma_des: path.gamma_des,
            xi,
            xi_des,
            moment_des: [m_des.x, m_des.y, m_des.z],
            spool_width: spool.width,
            spool_speed: spool.u_spool,
            length_setpoint: sc.length_setpoint,
            spool_mode: sc.mode,
            allocation_solved: a.solved,
            saturated: a.saturated,
            safe: None,
        })
    }

    /// The kite is behind the winch (more than 90 deg from the centre of
    /// the figure-8): no path to follow. The safe command; the memory of the
    /// levels is reset so that the path is searched globally once the kite
    /// is back, and the lap in progress is not used for statistics.
    fn behind_the_winch(&mut self, p: &Params, spool: SpoolState, i: &Inputs) -> Output {
        self.last_s = None;
        self.moment = MomentState::default();
        self.saturated = [false; 3];
        if let Some(l) = self.laps.as_mut() {
            l.invalidate();
        }
        self.safe_command(p, &spool, i, Safe::BehindWinch)
    }

    /// Degenerate input ([`degenerate`]): the safe command, and no trace in
    /// the memory (lap detection, s*, integrators, spooling statistics), so
    /// that the next real sample is the one a run without it would take.
    fn ignore(&self, p: &Params, i: &Inputs, why: Safe) -> Output {
        let spool = self
            .spool
            .unwrap_or_else(|| SpoolState::new(&p.spool, i.flow.norm()));
        self.safe_command(p, &spool, i, why)
    }

    /// Neutral surfaces with the reel-out elevator, the winch held.
    fn safe_command(&self, p: &Params, spool: &SpoolState, i: &Inputs, why: Safe) -> Output {
        Output {
            deflections: [0.0, p.spool.elevator_out, 0.0],
            winch_speed: 0.0,
            laps: self.laps.map_or(0, |l| l.laps),
            spool_width: spool.width,
            spool_speed: spool.u_spool,
            length_setpoint: i.tether_length.max(0.0),
            angle_error: std::f64::consts::PI,
            safe: Some(why),
            ..Output::default()
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::path::Lemniscate;
    use crate::pid::PidGains;

    /// The reference controller (docs/REFERENCE_KITE.md) for unit tests.
    pub(crate) fn params() -> Params {
        let pid = |kp, kd| PidGains {
            kp,
            ki: 0.0,
            kd,
            tau: 0.001,
            i_limit: 0.0,
        };
        Params {
            path: PathParams {
                shape: Lemniscate {
                    a: 0.8,
                    b: 1.6,
                    mean_elevation: 0.3,
                    mean_azimuth: 0.0,
                },
                alpha0: 6f64.to_radians(),
                search_window: 0.5,
                relocate_angle: 10f64.to_radians(),
            },
            roll: RollParams {
                k_gamma: 0.2,
                xi_min: -0.35,
                xi_max: 0.35,
            },
            moment: MomentParams {
                roll: PidGains {
                    tau: crate::vars::ROLL_TAU,
                    ..pid(630_254.0, 630_254.0)
                },
                yaw: pid(2e5, 0.0),
                roll_derivative_of_error: true,
                command_rate_tau: crate::vars::COMMAND_RATE_TAU,
            },
            spool: SpoolParams {
                enabled: true,
                mean_length: 125.0,
                centre: 0.25,
                initial_width: 0.125,
                width_min: 0.0,
                width_max: 0.25,
                speed_fraction: 1.0 / 3.0,
                length_gain: 0.1,
                elevator_in: 23f64.to_radians(),
                elevator_out: 0.0,
            },
            max_s_jump: 0.05,
            min_allocation_speed: 0.1,
        }
    }

    /// A kite moved exactly along the path (wings level, lift outward)
    /// with a ds/dt that is slow at the lobe ends, and a perfect winch.
    #[test]
    fn kinematic_laps_solve_the_width_and_keep_the_tether_length() {
        let p = params();
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/kite/surfaces_avl.csv");
        let table = kite_vehicle::SurfaceTable::from_csv_path(path).unwrap();
        let surfaces = SurfaceModel::new(kite_vehicle::Vehicle::default(), table);
        let sdot = |s: f64| 0.011 - 0.003 * (4.0 * std::f64::consts::PI * s).cos();
        let (h, mut s, mut length) = (0.01, 0.02, 125.0);
        let mut core = Core::default();
        let mut prev = None;
        let mut starts = Vec::new();
        let mut last = None;
        while starts.len() < 7 {
            let x = p.path.shape.point(s, length);
            let t = p.path.shape.tangent(s, length);
            let v = t * sdot(s);
            let (z, xa) = (x.normalize(), -t.normalize());
            let y = z.cross(&xa);
            let i = Inputs {
                position: x,
                velocity: v,
                euler: [y.z.atan2(z.z), (-xa.z).asin(), xa.y.atan2(xa.x)],
                rates: V3::zeros(),
                beta: 0.0,
                flow: V3::new(1.5, 0.0, 0.0),
                tether_length: length,
            };
            let out = core.sample(&p, &surfaces, &i, prev).unwrap();
            assert!(out.angle_error < 1e-4 && out.safe.is_none());
            if last != Some(out.laps) {
                starts.push((out.laps, length, out.spool_width));
                last = Some(out.laps);
            }
            length += out.winch_speed * h;
            s = crate::geometry::wrap_unit(s + sdot(s) * h);
            prev = Some(h);
        }
        // The width solved from the region means of this profile.
        let b = crate::spool::boundaries(0.25, 0.125);
        let mean: [f64; 5] = std::array::from_fn(|k| {
            // time-weighted mean of sdot over region k = length / time
            let n = 10_000;
            let ds = (b[k + 1] - b[k]) / n as f64;
            let time: f64 = (0..n)
                .map(|j| ds / sdot(b[k] + (j as f64 + 0.5) * ds))
                .sum();
            (b[k + 1] - b[k]) / time
        });
        let w = crate::spool::solve_width(0.25, &mean);
        // starts: (lap index, length, width) at the start of laps 0..4; lap
        // 1 (the first full one) yields the width used from lap 2 on.
        assert_eq!(
            starts.iter().map(|s| s.0).collect::<Vec<_>>(),
            (0..7).collect::<Vec<_>>()
        );
        assert!(
            (starts[2].2 - w).abs() < 2e-3,
            "width {} vs {w}",
            starts[2].2
        );
        // Laps 0-1 run on the initial ds/dt (here the slowest, at s = 0.02),
        // lap 2 on the measured region means: every lap start stays within
        // 0.5 m of l_T0, and once the means are in use the length repeats
        // from lap to lap far inside the 1 m the closed loop must meet.
        let drift: Vec<f64> = starts.windows(2).map(|w| (w[1].1 - w[0].1).abs()).collect();
        assert!(
            starts.iter().all(|s| (s.1 - 125.0).abs() < 0.5),
            "{starts:?}"
        );
        assert!(drift[3..].iter().all(|&d| d < 0.1), "{starts:?}");
        assert!(drift[4..].iter().all(|&d| d < 0.01), "{starts:?}");
        assert!((starts[6].1 - 125.0).abs() < 0.1, "{starts:?}");
    }

    /// Finite inputs whose length overflows to inf are an error naming the
    /// input, not a panic (the sphere frame of an infinite radius).
    #[test]
    fn huge_finite_inputs_are_an_error_naming_them() {
        let p = params();
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/kite/surfaces_avl.csv");
        let table = kite_vehicle::SurfaceTable::from_csv_path(path).unwrap();
        let surfaces = SurfaceModel::new(kite_vehicle::Vehicle::default(), table);
        let base = Inputs {
            position: V3::new(100.0, 0.0, 50.0),
            velocity: V3::new(0.0, 5.0, 0.0),
            euler: [0.0; 3],
            rates: V3::zeros(),
            beta: 0.0,
            flow: V3::new(1.5, 0.0, 0.0),
            tether_length: 125.0,
        };
        let cases = [
            (
                "kite.x/y/z",
                Inputs {
                    position: V3::new(1e308, 0.0, 0.0),
                    ..base
                },
            ),
            (
                "kite.x/y/z",
                Inputs {
                    position: V3::new(0.0, -1e308, 1e308),
                    ..base
                },
            ),
            (
                "kite.vx/vy/vz",
                Inputs {
                    velocity: V3::new(1e308, 1e308, 0.0),
                    ..base
                },
            ),
            (
                "kite.flow_u/v/w",
                Inputs {
                    flow: V3::new(-1e308, 0.0, -1e308),
                    ..base
                },
            ),
        ];
        for (name, i) in cases {
            let e = Core::default()
                .sample(&p, &surfaces, &i, Some(0.01))
                .unwrap_err();
            assert!(e.starts_with(name) && e.contains("overflows"), "{e}");
        }
        assert!(Core::default().sample(&p, &surfaces, &base, None).is_ok());
    }
}
