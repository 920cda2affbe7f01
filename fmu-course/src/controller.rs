//! One sample of the course controller: guidance, turn law, scheduled
//! roll and yaw loops, allocation and spooling, with their memory.
//!
//! [`Core::sample`] maps the kite's state at a communication point to the
//! commands at that point (zero delay); the FMU commits the memory only in
//! `fmi2DoStep` (see `lib.rs`).

use crate::attitude::{AttitudeInputs, AttitudeParams, AttitudeState};
use crate::guidance::guide;
use crate::schedule::ScheduleParams;
use crate::turn::{turn, TurnParams};
use fmi_export::Variables;
use fmu_controller::allocation::{allocate, SurfaceModel};
use fmu_controller::controller::Safe;
use fmu_controller::geometry::{SphereFrame, V3};
use fmu_controller::lap::LapTracker;
use fmu_controller::path::{Lemniscate, PathParams};
use fmu_controller::roll::{tangent_roll, tangent_roll_rate};
use fmu_controller::spool::{SpoolParams, SpoolState};
use kite_interface::attitude::body_to_ground;
use kite_vehicle::{hydro_loads, SurfaceTable, Vehicle};
use serde::{Deserialize, Serialize};

/// Where the two branches of the figure-8 are this close (angle from the
/// kite), the closest-point search picks the one the kite flies along
/// (the stock controller's rule, with its 6 deg).
pub const BRANCH_TOLERANCE: f64 = 0.10471975511965977;

/// Everything the controller reads from the plant at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Centre of mass, ground frame, m.
    pub position: V3,
    /// Velocity of the CM, ground frame, m/s.
    pub velocity: V3,
    /// Roll, pitch, yaw (z-y-x, [`body_to_ground`]), rad.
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
    pub shape: Lemniscate,
    /// width in s of the local search for s* around the previous s*
    #[var(name = "path.search_window", unit = "1", default = 0.5, tunable, check = window)]
    pub search_window: f64,
    /// angle from the path above which a global search relocates s*
    #[var(name = "path.relocate_angle", unit = "rad", default = 10f64.to_radians(), tunable)]
    pub relocate_angle: f64,
    /// largest change of s* between two samples counted as flight along the
    /// path (larger: the lap's statistics are not used by the spooling)
    #[var(name = "path.max_jump", unit = "1", default = 0.05, tunable)]
    pub max_s_jump: f64,
    #[var(nested, prefix = "guidance")]
    pub turn: TurnParams,
    #[var(nested, prefix = "schedule")]
    pub schedule: ScheduleParams,
    #[var(nested)]
    pub attitude: AttitudeParams,
    #[var(nested, prefix = "spool")]
    pub spool: SpoolParams,
    /// apparent speed below which the surfaces are left neutral (no
    /// authority)
    #[var(name = "alloc.min_speed", unit = "m/s", default = 0.1, tunable)]
    pub min_allocation_speed: f64,
}

fn window(w: f64) -> Result<(), String> {
    match w > 0.0 && w <= 1.0 {
        true => Ok(()),
        false => Err("must be in (0, 1]".into()),
    }
}

impl Params {
    /// The closest-point search's settings.
    pub fn search(&self) -> PathParams {
        PathParams {
            shape: self.shape,
            alpha0: BRANCH_TOLERANCE,
            search_window: self.search_window,
            relocate_angle: self.relocate_angle,
        }
    }
}

/// The kite as the controller models it: the allocation's linearisation
/// and the lift of the turn law come from the same surfaces.
#[derive(Clone, Serialize, Deserialize)]
pub struct KiteModel {
    pub vehicle: Vehicle,
    pub table: SurfaceTable,
    pub surfaces: SurfaceModel,
}

impl KiteModel {
    pub fn new(vehicle: Vehicle, table: SurfaceTable) -> Self {
        let surfaces = SurfaceModel::new(vehicle.clone(), table.clone());
        KiteModel {
            vehicle,
            table,
            surfaces,
        }
    }

    /// Hydrodynamic force normal to the apparent flow `v_app` (body frame)
    /// with aileron and rudder neutral and the elevator at `elevator`, N.
    pub fn lift(&self, v_app: &V3, elevator: f64) -> f64 {
        let f = hydro_loads(
            &self.vehicle,
            &self.table,
            &[*v_app; 4],
            [0.0, elevator, 0.0],
        )
        .force_body;
        match v_app.try_normalize(1e-9) {
            Some(u) => (f - u * f.dot(&u)).norm(),
            None => 0.0,
        }
    }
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
    pub cross_track: f64,
    pub curvature: f64,
    pub gamma: f64,
    pub gamma_ref: f64,
    pub accel_des: f64,
    pub xi: f64,
    pub xi_des: f64,
    pub lift: f64,
    /// Desired moment, body frame, N m.
    pub moment_des: [f64; 3],
    pub dynamic_pressure: f64,
    pub spool_width: f64,
    pub spool_speed: f64,
    pub length_setpoint: f64,
    pub spool_mode: i32,
    pub allocation_solved: bool,
    pub saturated: [bool; 3],
    pub safe: Option<Safe>,
}

/// Memory carried from sample to sample.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Core {
    last_s: Option<f64>,
    laps: Option<LapTracker>,
    spool: Option<SpoolState>,
    attitude: AttitudeState,
    last_flow_speed: f64,
}

/// Non-finite input, or finite input whose vector length overflows: an
/// error naming the input.
fn check(i: &Inputs) -> Result<(), String> {
    let vectors = [
        ("kite.x/y/z", i.position),
        ("kite.vx/vy/vz", i.velocity),
        ("kite.roll/pitch/yaw", V3::from(i.euler)),
        ("kite.p/q/r", i.rates),
        ("kite.flow_u/v/w", i.flow),
    ];
    for (name, v) in vectors {
        if !v.norm().is_finite() {
            return Err(format!(
                "{name} = {:?} is not finite (or its length overflows)",
                v.as_slice()
            ));
        }
    }
    for (name, x) in [("kite.beta", i.beta), ("tether.length", i.tether_length)] {
        if !x.is_finite() {
            return Err(format!("{name} = {x} is not finite"));
        }
    }
    Ok(())
}

/// Finite input no kite can have (a master's zeros before the first real
/// outputs): ignored with the safe command.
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
        kite: &KiteModel,
        i: &Inputs,
        h: Option<f64>,
    ) -> Result<Output, String> {
        check(i)?;
        if let Some(why) = degenerate(i) {
            return Ok(self.safe_command(p, i, why));
        }
        let frame = SphereFrame::at(&i.position)
            .ok_or_else(|| format!("kite.x/y/z = {:?}: no direction", i.position.as_slice()))?;
        let flow_speed = i.flow.norm();
        let first_sample = self.spool.is_none();
        let mut spool = *self
            .spool
            .get_or_insert_with(|| SpoolState::new(&p.spool, flow_speed));
        if i.position.dot(&p.shape.centre()) <= 0.0 {
            // Behind the winch: no path to follow; search globally once back.
            self.last_s = None;
            self.attitude = AttitudeState::default();
            if let Some(l) = self.laps.as_mut() {
                l.invalidate();
            }
            return Ok(self.safe_command(p, i, Safe::BehindWinch));
        }

        // Guidance and lap bookkeeping.
        let search = p.search();
        let g = guide(
            &search,
            p.turn.lookahead,
            &i.position,
            &i.velocity,
            &frame,
            self.last_s,
        );
        self.last_s = Some(g.s);
        let laps = self.laps.get_or_insert_with(|| LapTracker::new(g.s));
        spool.assume_flow_speed(&p.spool, flow_speed);
        if first_sample {
            let t = p.shape.tangent(g.s, frame.radius);
            spool.assume_uniform_sdot(i.velocity.dot(&t.normalize()) / t.norm());
        }
        if let Some(h) = h {
            let step = laps.update(g.s, g.relocated, p.max_s_jump);
            spool.record(&p.spool, step.s_prev, step.ds, h, self.last_flow_speed);
            if let Some(valid) = step.completed {
                spool.end_lap(&p.spool, valid);
            }
        }
        let lap_count = laps.laps;
        self.last_flow_speed = flow_speed;
        self.spool = Some(spool);
        let sc = spool.command(&p.spool, g.s, i.tether_length);

        // Turn law.
        let r = body_to_ground(i.euler);
        let v_app = i.flow - i.velocity;
        let v_app_body = r.transpose() * v_app;
        let scale = p.schedule.at(v_app.norm(), kite.vehicle.fluid_density);
        let lift = kite.lift(&v_app_body, sc.elevator);
        let v_t = frame.tangential(&i.velocity).norm();
        let gamma = frame.velocity_angle(&i.velocity);
        let tn = turn(
            &p.turn,
            gamma,
            g.gamma_ref,
            g.curvature,
            v_t,
            lift,
            kite.vehicle.mass,
        );

        // Roll and yaw.
        let y_k = r * V3::y();
        let omega = r * i.rates;
        let xi = tangent_roll(&frame, &y_k);
        let m_des = self.attitude.update(
            &p.attitude,
            &scale,
            &AttitudeInputs {
                xi,
                xi_des: tn.xi_des,
                xi_rate: tangent_roll_rate(&frame, &y_k, &omega, &i.velocity),
                beta: i.beta,
                turn_rate: omega.dot(&frame.u_r),
                turn_rate_des: tn.rate,
                h,
            },
        );

        // Allocation.
        let a = allocate(
            &kite.surfaces,
            &v_app_body,
            &m_des,
            sc.elevator,
            p.min_allocation_speed,
        );

        Ok(Output {
            deflections: a.deflections,
            winch_speed: sc.winch_speed,
            s: g.s,
            laps: lap_count,
            angle_error: g.angle_error,
            cross_track: g.cross_track,
            curvature: g.curvature,
            gamma,
            gamma_ref: g.gamma_ref,
            accel_des: tn.accel,
            xi,
            xi_des: tn.xi_des,
            lift,
            moment_des: [m_des.x, m_des.y, m_des.z],
            dynamic_pressure: scale.dynamic_pressure,
            spool_width: spool.width,
            spool_speed: spool.u_spool,
            length_setpoint: sc.length_setpoint,
            spool_mode: sc.mode,
            allocation_solved: a.solved,
            saturated: a.saturated,
            safe: None,
        })
    }

    /// Neutral surfaces with the reel-out elevator, the winch held.
    fn safe_command(&self, p: &Params, i: &Inputs, why: Safe) -> Output {
        let spool = self
            .spool
            .unwrap_or_else(|| SpoolState::new(&p.spool, i.flow.norm()));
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
