//! The control law (the template's `law.rs`): one sample of the course
//! controller, guidance, turn law, scheduled roll and yaw loops,
//! allocation and spooling, with their memory, its tuning ([`Tuning`]),
//! the inputs it reads ([`LawInputs`]) and its diagnostics
//! ([`Diagnostics`]).
//!
//! [`Law::sample`] maps the kite's state at a communication point to the
//! commands at that point (zero delay); the FMU keeps the memory only in
//! `fmi2DoStep` (see `lib.rs`).

use crate::attitude::{AttitudeInputs, AttitudeParams, AttitudeState};
use crate::guidance::guide;
use crate::schedule::ScheduleParams;
use crate::turn::{turn, TurnParams};
use fmi_export::params::Scope;
use fmi_export::Variables;
use fmu_controller::allocation::{allocate, SurfaceModel};
use fmu_controller::controller::Safe;
use fmu_controller::geometry::{SphereFrame, V3};
use fmu_controller::lap::LapTracker;
use fmu_controller::path::{Lemniscate, PathParams};
use fmu_controller::roll::{tangent_roll, tangent_roll_rate};
use fmu_controller::spool::{SpoolParams, SpoolState};
use kite_interface::attitude::body_to_ground;
use kite_interface::controller::{Commands, ContractParams};
use kite_interface::{ControlParams, SurfaceParams, VehicleParams};
use kite_vehicle::{
    hydro_loads, SurfaceId, SurfaceTable, Vehicle, AILERON, CONTROL_NAMES, ELEVATOR, RUDDER,
};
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

/// The controller's own tuning (its parameters besides the contract's; a
/// scenario sets them under `[tuning.CourseController]`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct Tuning {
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
    pub spool: SpoolTuning,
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

/// The paper's spooling controller (section 4.2, eq. 22-31; the stock
/// controller's [`fmu_controller::spool`], unchanged), its settings
/// besides the contract's `spool.mean_length`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
#[vars(validate = SpoolTuning::widths)]
pub struct SpoolTuning {
    /// intra-cycle spooling on (off: winch speed 0, reel-out elevator)
    #[var(name = "enabled", default = true, tunable)]
    pub enabled: bool,
    /// sc: centre of the first reel-in window in s (the second is at 0.5 + sc); 0 < sc < 0.5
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
    /// u_spool / lap-mean flow speed at the kite (paper eq. 24: one third)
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

impl SpoolTuning {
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

    /// The stock spooling controller's parameters with the contract's
    /// mean tether length.
    pub fn params(&self, mean_length: f64) -> SpoolParams {
        SpoolParams {
            enabled: self.enabled,
            mean_length,
            centre: self.centre,
            initial_width: self.initial_width,
            width_min: self.width_min,
            width_max: self.width_max,
            speed_fraction: self.speed_fraction,
            length_gain: self.length_gain,
            elevator_in: self.elevator_in,
            elevator_out: self.elevator_out,
        }
    }
}

/// Everything one sample uses: the contract's parameters and the tuning,
/// in the types of the levels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    pub shape: Lemniscate,
    pub tuning: Tuning,
    pub spool: SpoolParams,
}

impl Params {
    pub fn new(contract: &ContractParams, tuning: &Tuning) -> Params {
        let c = &contract.path;
        Params {
            shape: Lemniscate {
                a: c.a,
                b: c.b,
                mean_elevation: c.mean_elevation,
                mean_azimuth: c.mean_azimuth,
            },
            tuning: *tuning,
            spool: tuning.spool.params(contract.mean_length),
        }
    }

    /// The closest-point search's settings.
    pub fn search(&self) -> PathParams {
        PathParams {
            shape: self.shape,
            alpha0: BRANCH_TOLERANCE,
            search_window: self.tuning.search_window,
            relocate_angle: self.tuning.relocate_angle,
        }
    }
}

/// The controller's model of the kite (`vehicle.*`, the plant's
/// declarations of these parameters, defaults the reference kite): the
/// surfaces for the allocation and the lift of the turn law, the mass for
/// the turn law.
#[derive(Clone, Debug, PartialEq, Variables)]
#[vars(custom_default)]
pub struct ModelVehicle {
    #[var(like = VehicleParams.mass)]
    pub mass: f64,
    #[var(like = VehicleParams.fluid_density)]
    pub fluid_density: f64,
    #[var(nested, names = SurfaceId::NAMES)]
    pub surfaces: [SurfaceParams; 4],
    #[var(nested, names = CONTROL_NAMES)]
    pub controls: [ControlParams; 3],
    #[var(like = VehicleParams.surface_file)]
    pub surface_file: String,
    #[var(like = VehicleParams.dynamic_pressure)]
    pub dynamic_pressure: String,
}

impl Default for ModelVehicle {
    fn default() -> Self {
        let v = VehicleParams::default();
        ModelVehicle {
            mass: v.mass,
            fluid_density: v.fluid_density,
            surfaces: v.surfaces,
            controls: v.controls,
            surface_file: v.surface_file,
            dynamic_pressure: v.dynamic_pressure,
        }
    }
}

impl ModelVehicle {
    pub fn vehicle(&self) -> Result<kite_vehicle::Vehicle, String> {
        let p = VehicleParams {
            mass: self.mass,
            fluid_density: self.fluid_density,
            surfaces: self.surfaces.clone(),
            controls: self.controls.clone(),
            dynamic_pressure: self.dynamic_pressure.clone(),
            ..VehicleParams::default()
        };
        let v = p.vehicle();
        v.validate()
            .map_err(|e| format!("vehicle.* parameters: {e}"))?;
        Ok(v)
    }
}

/// What the law reads: the contract's inputs and the flow at the kite,
/// which the allocation and the turn law need as a vector (the plant's
/// outputs `kite.flow_u/v/w`).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct LawInputs {
    #[var(nested)]
    pub contract: kite_interface::controller::Inputs,
    /// flow velocity at the centre of mass, ground frame
    #[var(names = ["kite.flow_u", "kite.flow_v", "kite.flow_w"], unit = "m/s")]
    pub flow: [f64; 3],
}

impl LawInputs {
    pub fn inputs(&self) -> Inputs {
        let c = &self.contract;
        Inputs {
            position: V3::from(c.position),
            velocity: V3::from(c.velocity),
            euler: c.euler,
            rates: V3::from(c.rates),
            beta: c.beta,
            flow: V3::from(self.flow),
            tether_length: c.tether_length,
        }
    }
}

impl Output {
    /// The contract's commands.
    pub fn commands(&self) -> Commands {
        Commands {
            aileron: self.deflections[AILERON],
            elevator: self.deflections[ELEVATOR],
            rudder: self.deflections[RUDDER],
            winch_speed: self.winch_speed,
        }
    }
}

/// Diagnostics: the outputs besides the commands (`path.s` and `path.lap`
/// as the stock controller has them).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct Diagnostics {
    /// path variable s* of the closest path point, in [0, 1)
    #[var(name = "path.s", unit = "1")]
    pub s: f64,
    /// laps completed (forward crossings of s = 0)
    #[var(name = "path.lap")]
    pub lap: i32,
    /// angle between the kite and Gamma(s*) seen from the winch
    #[var(name = "path.angle_error", unit = "rad")]
    pub angle_error: f64,
    /// signed cross-track distance to the path, > 0: the path lies to the left (seen from outside)
    #[var(name = "path.cross_track", unit = "m")]
    pub cross_track: f64,
    /// geodesic curvature of the path at s*, > 0: turning left
    #[var(name = "path.curvature", unit = "1/m")]
    pub curvature: f64,
    /// course (velocity angle) of the kite, from local east towards local north
    #[var(name = "course.gamma", unit = "rad")]
    pub gamma: f64,
    /// course reference of the line-of-sight law
    #[var(name = "course.gamma_ref", unit = "rad")]
    pub gamma_ref: f64,
    /// lateral acceleration the turn law asks for, > 0: to the left
    #[var(name = "course.accel_des", unit = "m/s2")]
    pub accel_des: f64,
    /// hydrodynamic force normal to the apparent flow (the turn law's lift)
    #[var(name = "course.lift", unit = "N")]
    pub lift: f64,
    /// tangent roll angle, > 0: starboard wing away from the winch
    #[var(name = "roll.xi", unit = "rad")]
    pub xi: f64,
    /// desired tangent roll of the turn law
    #[var(name = "roll.xi_des", unit = "rad")]
    pub xi_des: f64,
    /// desired hydrodynamic moment about body x (aft)
    #[var(name = "moment.roll_des", unit = "N.m")]
    pub roll_des: f64,
    /// desired hydrodynamic moment about body z (up)
    #[var(name = "moment.yaw_des", unit = "N.m")]
    pub yaw_des: f64,
    /// dynamic pressure of the apparent flow at the kite, the schedule's variable
    #[var(name = "schedule.dynamic_pressure", unit = "Pa")]
    pub dynamic_pressure: f64,
    /// s_w: half-width in s of the reel-in windows of the lap in progress (paper eq. 29)
    #[var(name = "spool.width", unit = "1")]
    pub width: f64,
    /// u_spool: nominal spool speed of the lap in progress
    #[var(name = "spool.speed", unit = "m/s")]
    pub speed: f64,
    /// tether-length set-point l_T,SP(s) (paper eq. 31)
    #[var(name = "spool.length_setpoint", unit = "m")]
    pub length_setpoint: f64,
    /// +1 reeling out, -1 reeling in, 0 spooling off or safe mode
    #[var(name = "spool.mode")]
    pub mode: i32,
    /// the allocation had flow enough to solve for aileron and rudder (false: both neutral)
    #[var(name = "alloc.solved")]
    pub solved: bool,
    /// bit mask of clipped deflections: 1 aileron, 2 elevator, 4 rudder
    #[var(name = "alloc.saturated")]
    pub saturated: i32,
    /// safe command (neutral surfaces, reel-out elevator, winch held): kite more than 90 deg from the figure-8's centre, or tether.length <= 0 or kite at the winch (input ignored)
    #[var(name = "status.safe_mode")]
    pub safe_mode: bool,
}

impl Diagnostics {
    pub fn of(o: &Output) -> Self {
        Diagnostics {
            s: o.s,
            lap: o.laps,
            angle_error: o.angle_error,
            cross_track: o.cross_track,
            curvature: o.curvature,
            gamma: o.gamma,
            gamma_ref: o.gamma_ref,
            accel_des: o.accel_des,
            lift: o.lift,
            xi: o.xi,
            xi_des: o.xi_des,
            roll_des: o.moment_des[0],
            yaw_des: o.moment_des[2],
            dynamic_pressure: o.dynamic_pressure,
            width: o.spool_width,
            speed: o.spool_speed,
            length_setpoint: o.length_setpoint,
            mode: o.spool_mode,
            solved: o.allocation_solved,
            saturated: o
                .saturated
                .iter()
                .enumerate()
                .map(|(i, &s)| (s as i32) << i)
                .sum(),
            safe_mode: o.safe.is_some(),
        }
    }
}

/// The kite as the controller models it: the allocation's linearisation
/// and the lift of the turn law come from the same surfaces.
#[derive(Clone, Serialize, Deserialize)]
pub struct KiteModel {
    pub surfaces: SurfaceModel,
}

impl KiteModel {
    pub fn new(vehicle: Vehicle, table: SurfaceTable) -> Self {
        KiteModel {
            surfaces: SurfaceModel::new(vehicle, table),
        }
    }

    pub fn vehicle(&self) -> &Vehicle {
        self.surfaces.vehicle()
    }

    /// Hydrodynamic force normal to the apparent flow `v_app` (body frame)
    /// with aileron and rudder neutral and the elevator at `elevator`, N.
    pub fn lift(&self, v_app: &V3, elevator: f64) -> f64 {
        let f = hydro_loads(
            self.surfaces.vehicle(),
            self.surfaces.table(),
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
pub struct Law {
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

impl Law {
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
            p.tuning.turn.lookahead,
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
            let step = laps.update(g.s, g.relocated, p.tuning.max_s_jump);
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
        let scale = p
            .tuning
            .schedule
            .at(v_app.norm(), kite.vehicle().fluid_density);
        let lift = kite.lift(&v_app_body, sc.elevator);
        let v_t = frame.tangential(&i.velocity).norm();
        let gamma = frame.velocity_angle(&i.velocity);
        let tn = turn(
            &p.tuning.turn,
            gamma,
            g.gamma_ref,
            g.curvature,
            v_t,
            lift,
            kite.vehicle().mass,
        );

        // Roll and yaw.
        let y_k = r * V3::y();
        let omega = r * i.rates;
        let xi = tangent_roll(&frame, &y_k);
        let m_des = self.attitude.update(
            &p.tuning.attitude,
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
            p.tuning.min_allocation_speed,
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
