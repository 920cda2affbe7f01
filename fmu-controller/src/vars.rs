//! The FMU's variables: declaration, and conversion to and from the
//! controller's types.

use crate::controller::{Inputs, Output, Params};
use crate::geometry::V3;
use fmi_export::{Block, Context, Declarations, Variables};
use kite_interface::{ControlParams, SurfaceParams, VehicleParams};
use kite_vehicle::{SurfaceId, SurfaceTable, Vehicle, AILERON, CONTROL_NAMES, ELEVATOR, RUDDER};

/// Default yaw stiffness, N m per rad of side-slip (see `MomentParams`).
pub const YAW_KP: f64 = 2.0e5;

/// Filter of the roll derivative (the measured `d xi/dt`), s. The
/// reference's 1 ms is a continuous-time filter; sampled every 10 ms the
/// rate loop is then at `kd h / Ixx` = 1 and flies up to a 25 ms step, and
/// the raw difference of the command (the derivative of the error) makes
/// it unstable. 50 ms (5 steps, a pole at 20 rad/s, far above the roll
/// loop's ~0.5 rad/s) flies up to an 80 ms step.
pub const ROLL_TAU: f64 = 0.05;

/// Filter of `d xi_des/dt` in the roll derivative, s. The command is
/// sampled every 10 ms and follows the course angle, which the roll itself
/// turns; the roll filter above already keeps that loop stable (its raw
/// difference with the reference's 1 ms filter flies no Table 2 case).
/// 0.2 s puts this filter's pole (5 rad/s) above the path's rates (a lobe
/// end in 1.2 s at 50 m: ~2.6 rad/s) and far enough below the sampling that
/// a one-step delay on every connection (libcosim's stepping) moves the
/// mean power by 0.2 % rather than 1 % (study in the documentation).
pub const COMMAND_RATE_TAU: f64 = 0.2;

/// The allocation's vehicle (`vehicle.*`, declared under that prefix): the
/// plant's declarations of these parameters, defaults the reference kite.
#[derive(Clone, Debug, PartialEq, Variables)]
#[vars(custom_default)]
pub struct AllocationVehicle {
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

impl Default for AllocationVehicle {
    fn default() -> Self {
        let v = VehicleParams::default();
        AllocationVehicle {
            fluid_density: v.fluid_density,
            surfaces: v.surfaces,
            controls: v.controls,
            surface_file: v.surface_file,
            dynamic_pressure: v.dynamic_pressure,
        }
    }
}

impl AllocationVehicle {
    /// The vehicle (the reference kite's mass properties, which the
    /// allocation does not use), validated.
    pub fn vehicle(&self) -> Result<Vehicle, String> {
        let p = VehicleParams {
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

/// The outputs: the commands (the plant's inputs of these names) and the
/// diagnostics of every level.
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
    /// path variable s* of the closest path point (eq. 16), in [0, 1)
    #[var(name = "path.s", unit = "1")]
    pub s: f64,
    /// laps completed (forward crossings of s = 0)
    #[var(name = "path.lap")]
    pub lap: i32,
    /// alpha(s*): angle between the kite and Gamma(s*) seen from the winch
    #[var(name = "path.angle_error", unit = "rad")]
    pub angle_error: f64,
    /// velocity angle of the kite (eq. 18), from local east towards local north
    #[var(name = "path.gamma", unit = "rad")]
    pub gamma: f64,
    /// desired velocity angle gamma(v_des) (eq. 17-18)
    #[var(name = "path.gamma_des", unit = "rad")]
    pub gamma_des: f64,
    /// tangent roll angle (eq. 19), > 0: starboard wing away from the winch
    #[var(name = "roll.xi", unit = "rad")]
    pub xi: f64,
    /// desired tangent roll angle (eq. 20)
    #[var(name = "roll.xi_des", unit = "rad")]
    pub xi_des: f64,
    /// desired hydrodynamic moment about body x (aft)
    #[var(name = "moment.roll_des", unit = "N.m")]
    pub roll_des: f64,
    /// desired hydrodynamic moment about body z (up)
    #[var(name = "moment.yaw_des", unit = "N.m")]
    pub yaw_des: f64,
    /// s_w: half-width in s of the reel-in windows of the lap in progress (eq. 29)
    #[var(name = "spool.width", unit = "1")]
    pub width: f64,
    /// u_spool: nominal spool speed of the lap in progress
    #[var(name = "spool.speed", unit = "m/s")]
    pub speed: f64,
    /// tether-length set-point l_T,SP(s) (eq. 31)
    #[var(name = "spool.length_setpoint", unit = "m")]
    pub length_setpoint: f64,
    /// +1 reeling out, -1 reeling in, 0 spooling off or safe mode
    #[var(name = "spool.mode")]
    pub mode: i32,
    /// the allocation had flow enough to solve eq. 21 (false: aileron and rudder neutral)
    #[var(name = "alloc.solved")]
    pub solved: bool,
    /// bit mask of clipped deflections: 1 aileron, 2 elevator, 4 rudder
    #[var(name = "alloc.saturated")]
    pub saturated: i32,
    /// safe command (neutral surfaces, reel-out elevator, winch held): kite more than 90 deg from the figure-8's centre (behind the winch), or tether.length <= 0 or kite at the winch (input ignored, memory unchanged)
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
            gamma: o.gamma,
            gamma_des: o.gamma_des,
            xi: o.xi,
            xi_des: o.xi_des,
            roll_des: o.moment_des[0],
            yaw_des: o.moment_des[2],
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

/// Where every variable sits: the same for every instance, so not part
/// of the FMU state (rebuilt by declaring again after a state is restored).
#[derive(Clone)]
pub struct Vars {
    params: Block<Params>,
    vehicle: Block<AllocationVehicle>,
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

    /// The tuning, checked.
    pub fn params(&self, ctx: &Context) -> Result<Params, String> {
        self.params.read(ctx.v)
    }

    pub fn inputs(&self, ctx: &Context) -> Result<Inputs, String> {
        Ok(self.inputs.read(ctx.v)?.inputs())
    }

    /// The allocation's vehicle from the `vehicle.*` parameters, and the
    /// surface table `vehicle.surface_file` names.
    pub fn vehicle(&self, ctx: &Context) -> Result<(Vehicle, SurfaceTable), String> {
        let p = self.vehicle.read(ctx.v)?;
        let table = kite_interface::load_surface_table(ctx, &p.surface_file)?;
        Ok((p.vehicle()?, table))
    }

    pub fn write_outputs(&self, ctx: &mut Context, o: &Output) {
        self.outputs.write(ctx.v, &OutputVars::of(o));
    }
}
