//! The FMU's variables: declaration, and conversion to and from the
//! controller's types.

use crate::controller::{Inputs, KiteModel, Output, Params};
use fmi_export::{Block, Context, Declarations, Variables};
use fmu_controller::geometry::V3;
use kite_interface::{ControlParams, SurfaceParams, VehicleParams};
use kite_vehicle::{SurfaceId, AILERON, CONTROL_NAMES, ELEVATOR, RUDDER};

/// `x > 0` (and not NaN), for `#[var(check = ..)]`.
pub(crate) fn positive(x: f64) -> Result<(), String> {
    match x > 0.0 {
        true => Ok(()),
        false => Err("must be > 0".into()),
    }
}

/// `x >= 0` (and not NaN), for `#[var(check = ..)]`.
pub(crate) fn non_negative(x: f64) -> Result<(), String> {
    match x >= 0.0 {
        true => Ok(()),
        false => Err("must be >= 0".into()),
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
    fn vehicle(&self) -> Result<kite_vehicle::Vehicle, String> {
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

/// Initial guess of the kite position (the plant's default start: 125 m
/// of tether at 0.3 rad elevation, downstream), before the first input.
fn start_position() -> [f64; 3] {
    let r0 = 125.0f64;
    [r0 * 0.3f64.cos(), 0.0, r0 * 0.3f64.sin()]
}

/// The inputs: the plant's outputs of these names.
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct InputVars {
    /// kite centre of mass, ground frame
    #[var(names = ["kite.x", "kite.y", "kite.z"], unit = "m", default = start_position())]
    pub position: [f64; 3],
    /// velocity of the centre of mass, ground frame
    #[var(names = ["kite.vx", "kite.vy", "kite.vz"], unit = "m/s")]
    pub velocity: [f64; 3],
    /// {label} angle, z-y-x Euler sequence (body to ground R = Rz(yaw) Ry(pitch) Rx(roll)), body x aft, y starboard, z up
    #[var(names = ["kite.roll", "kite.pitch", "kite.yaw"], labels = ["roll", "pitch", "yaw"], unit = "rad")]
    pub euler: [f64; 3],
    /// body angular rate about body x, y, z
    #[var(names = ["kite.p", "kite.q", "kite.r"], unit = "rad/s")]
    pub rates: [f64; 3],
    /// side-slip at the centre of mass, asin(v_app,y / |v_app|), positive for flow from port
    #[var(name = "kite.beta", unit = "rad")]
    pub beta: f64,
    /// flow velocity at the centre of mass, ground frame
    #[var(names = ["kite.flow_u", "kite.flow_v", "kite.flow_w"], unit = "m/s")]
    pub flow: [f64; 3],
    /// unspooled tether length
    #[var(name = "tether.length", unit = "m", default = 125.0)]
    pub tether_length: f64,
}

impl InputVars {
    fn inputs(&self) -> Inputs {
        Inputs {
            position: V3::from(self.position),
            velocity: V3::from(self.velocity),
            euler: self.euler,
            rates: V3::from(self.rates),
            beta: self.beta,
            flow: V3::from(self.flow),
            tether_length: self.tether_length,
        }
    }
}

/// The outputs: the commands and the diagnostics of every level.
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct OutputVars {
    /// aileron deflection; > 0: starboard half-wing +delta, port -delta (rolls the starboard wing up)
    #[var(name = "ctrl.aileron", unit = "rad")]
    pub aileron: f64,
    /// elevator deflection; > 0: more tail lift, nose down
    #[var(name = "ctrl.elevator", unit = "rad")]
    pub elevator: f64,
    /// rudder deflection; > 0: fin lift to starboard, nose to port
    #[var(name = "ctrl.rudder", unit = "rad")]
    pub rudder: f64,
    /// commanded winch speed, positive = spool out
    #[var(name = "ctrl.winch_speed", unit = "m/s")]
    pub winch_speed: f64,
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

impl OutputVars {
    fn of(o: &Output) -> Self {
        OutputVars {
            aileron: o.deflections[AILERON],
            elevator: o.deflections[ELEVATOR],
            rudder: o.deflections[RUDDER],
            winch_speed: o.winch_speed,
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

/// Where every variable sits (the same for every instance; rebuilt after a
/// state is restored).
#[derive(Clone)]
pub struct Vars {
    params: Block<Params>,
    vehicle: Block<ModelVehicle>,
    inputs: Block<InputVars>,
    outputs: Block<OutputVars>,
}

impl Vars {
    pub fn declare(d: &mut Declarations) -> Vars {
        let params = Block::declare(d);
        let vehicle = Block::declare_under(d, "vehicle");
        let inputs = Block::inputs(d);
        // Every command is a function of the inputs at the same instant.
        let deps: Vec<u32> = inputs.vrs().collect();
        let outputs = Block::outputs(d, &deps);
        Vars {
            params,
            vehicle,
            inputs,
            outputs,
        }
    }

    pub fn rebuild() -> Vars {
        Vars::declare(&mut Declarations::new())
    }

    pub fn params(&self, ctx: &Context) -> Result<Params, String> {
        self.params.read(ctx.v)
    }

    pub fn inputs(&self, ctx: &Context) -> Result<Inputs, String> {
        Ok(self.inputs.read(ctx.v)?.inputs())
    }

    /// The controller's kite model from the `vehicle.*` parameters and the
    /// surface table `vehicle.surface_file` names.
    pub fn kite(&self, ctx: &Context) -> Result<KiteModel, String> {
        let p = self.vehicle.read(ctx.v)?;
        let table = kite_interface::load_surface_table(ctx, &p.surface_file)?;
        Ok(KiteModel::new(p.vehicle()?, table))
    }

    pub fn write_outputs(&self, ctx: &mut Context, o: &Output) {
        self.outputs.write(ctx.v, &OutputVars::of(o));
    }
}
