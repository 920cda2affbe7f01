//! The FMU's variables: declaration, and conversion to and from the
//! controller's types.

use crate::controller::{Inputs, Output, Params};
use crate::geometry::V3;
use fmi_export::{Block, Bool, Context, Declarations, Int, Real, VarRef, Variables};
use kite_interface::contract::{ctrl_name, WINCH_SPEED};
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

/// The allocation's vehicle (`vehicle.*`): the plant's parameters of these
/// names, defaults the reference kite.
#[derive(Clone, Debug, PartialEq, Variables)]
#[vars(custom_default)]
pub struct AllocationVehicle {
    /// water density of the allocation's surface model
    #[var(name = "vehicle.fluid_density", unit = "kg/m3")]
    pub fluid_density: f64,
    #[var(nested, prefix = "vehicle", names = SurfaceId::NAMES)]
    pub surfaces: [SurfaceParams; 4],
    #[var(nested, prefix = "vehicle", names = CONTROL_NAMES)]
    pub controls: [ControlParams; 3],
    /// lift/drag table of the four surfaces (CSV, format of
    /// data/kite/surfaces_avl.csv): a file name in the FMU's resources, or a
    /// path (the plant's rule for its parameter of this name)
    #[var(name = "vehicle.surface_file")]
    pub surface_file: String,
}

impl Default for AllocationVehicle {
    fn default() -> Self {
        let v = VehicleParams::default();
        AllocationVehicle {
            fluid_density: v.fluid_density,
            surfaces: v.surfaces,
            controls: v.controls,
            surface_file: v.surface_file,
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
            ..VehicleParams::default()
        };
        let v = p.vehicle();
        v.validate()
            .map_err(|e| format!("vehicle.* parameters: {e}"))?;
        Ok(v)
    }
}

#[derive(Clone)]
struct InputVars {
    pos: [Real; 3],
    vel: [Real; 3],
    euler: [Real; 3],
    rates: [Real; 3],
    beta: Real,
    flow: [Real; 3],
    length: Real,
}

#[derive(Clone)]
struct OutputVars {
    aileron: Real,
    elevator: Real,
    rudder: Real,
    winch: Real,
    s: Real,
    lap: Int,
    angle_error: Real,
    gamma: Real,
    gamma_des: Real,
    xi: Real,
    xi_des: Real,
    m_roll: Real,
    m_yaw: Real,
    width: Real,
    speed: Real,
    setpoint: Real,
    mode: Int,
    solved: Bool,
    saturated: Int,
    safe: Bool,
}

/// Handles of every variable: the same for every instance, so not part
/// of the FMU state (rebuilt by declaring again after a state is restored).
#[derive(Clone)]
pub struct Vars {
    params: Block<Params>,
    vehicle: Block<AllocationVehicle>,
    inp: InputVars,
    out: OutputVars,
}

fn input(d: &mut Declarations, name: &str, start: f64, unit: &str, text: &str) -> Real {
    d.real(name)
        .input(start)
        .unit(unit)
        .description(text)
        .build()
}

impl Vars {
    pub fn declare(d: &mut Declarations) -> Vars {
        let params = Block::declare(d);
        let vehicle = Block::declare(d);
        let xyz = |d: &mut Declarations, p: &str, s: [f64; 3], unit: &str, text: &str| {
            ["x", "y", "z"]
                .iter()
                .zip(s)
                .map(|(c, s0)| input(d, &format!("{p}{c}"), s0, unit, text))
                .collect::<Vec<_>>()
                .try_into()
                .unwrap()
        };
        let r0 = 125.0;
        let start = [r0 * 0.3f64.cos(), 0.0, r0 * 0.3f64.sin()];
        let inp = InputVars {
            pos: xyz(d, "kite.", start, "m", "kite centre of mass, ground frame"),
            vel: ["kite.vx", "kite.vy", "kite.vz"].map(|n| input(d, n, 0.0, "m/s", "velocity of the centre of mass, ground frame")),
            euler: [("kite.roll", "roll"), ("kite.pitch", "pitch"), ("kite.yaw", "yaw")]
                .map(|(n, w)| input(d, n, 0.0, "rad", &format!("{w} angle, z-y-x Euler sequence (body to ground R = Rz(yaw) Ry(pitch) Rx(roll)), body x aft, y starboard, z up"))),
            rates: ["kite.p", "kite.q", "kite.r"].map(|n| input(d, n, 0.0, "rad/s", "body angular rate about body x, y, z")),
            beta: input(d, "kite.beta", 0.0, "rad", "side-slip at the centre of mass, asin(v_app,y / |v_app|), positive for flow from port"),
            flow: ["kite.flow_u", "kite.flow_v", "kite.flow_w"].map(|n| input(d, n, 0.0, "m/s", "flow velocity at the centre of mass, ground frame")),
            length: input(d, "tether.length", r0, "m", "unspooled tether length"),
        };
        let deps: Vec<&dyn VarRef> = inp
            .pos
            .iter()
            .chain(&inp.vel)
            .chain(&inp.euler)
            .chain(&inp.rates)
            .chain([&inp.beta])
            .chain(&inp.flow)
            .chain([&inp.length])
            .map(|r| r as &dyn VarRef)
            .collect();
        let real_out = |d: &mut Declarations, n: &str, unit: &str, text: &str| {
            d.real(n)
                .output()
                .unit(unit)
                .description(text)
                .depends_on(&deps)
                .build()
        };
        let out = OutputVars {
            aileron: real_out(d, &ctrl_name(AILERON), "rad", "aileron deflection; > 0: starboard half-wing +delta, port -delta (rolls the starboard wing up)"),
            elevator: real_out(d, &ctrl_name(ELEVATOR), "rad", "elevator deflection; > 0: more tail lift, nose down"),
            rudder: real_out(d, &ctrl_name(RUDDER), "rad", "rudder deflection; > 0: fin lift to starboard, nose to port"),
            winch: real_out(d, WINCH_SPEED, "m/s", "commanded winch speed, positive = spool out"),
            s: real_out(d, "path.s", "1", "path variable s* of the closest path point (eq. 16), in [0, 1)"),
            lap: d.integer("path.lap").output().description("laps completed (forward crossings of s = 0)").depends_on(&deps).build(),
            angle_error: real_out(d, "path.angle_error", "rad", "alpha(s*): angle between the kite and Gamma(s*) seen from the winch"),
            gamma: real_out(d, "path.gamma", "rad", "velocity angle of the kite (eq. 18), from local east towards local north"),
            gamma_des: real_out(d, "path.gamma_des", "rad", "desired velocity angle gamma(v_des) (eq. 17-18)"),
            xi: real_out(d, "roll.xi", "rad", "tangent roll angle (eq. 19), > 0: starboard wing away from the winch"),
            xi_des: real_out(d, "roll.xi_des", "rad", "desired tangent roll angle (eq. 20)"),
            m_roll: real_out(d, "moment.roll_des", "N.m", "desired hydrodynamic moment about body x (aft)"),
            m_yaw: real_out(d, "moment.yaw_des", "N.m", "desired hydrodynamic moment about body z (up)"),
            width: real_out(d, "spool.width", "1", "s_w: half-width in s of the reel-in windows of the lap in progress (eq. 29)"),
            speed: real_out(d, "spool.speed", "m/s", "u_spool: nominal spool speed of the lap in progress"),
            setpoint: real_out(d, "spool.length_setpoint", "m", "tether-length set-point l_T,SP(s) (eq. 31)"),
            mode: d.integer("spool.mode").output().description("+1 reeling out, -1 reeling in, 0 spooling off or safe mode").depends_on(&deps).build(),
            solved: d.boolean("alloc.solved").output().description("the allocation had flow enough to solve eq. 21 (false: aileron and rudder neutral)").depends_on(&deps).build(),
            saturated: d.integer("alloc.saturated").output().description("bit mask of clipped deflections: 1 aileron, 2 elevator, 4 rudder").depends_on(&deps).build(),
            safe: d.boolean("status.safe_mode").output().description("safe command (neutral surfaces, reel-out elevator, winch held): kite more than 90 deg from the figure-8's centre (behind the winch), or tether.length <= 0 or kite at the winch (input ignored, memory unchanged)").depends_on(&deps).build(),
        };
        Vars {
            params,
            vehicle,
            inp,
            out,
        }
    }

    pub fn rebuild() -> Vars {
        Vars::declare(&mut Declarations::new())
    }

    /// The tuning, checked.
    pub fn params(&self, ctx: &Context) -> Result<Params, String> {
        self.params.read(ctx.v)
    }

    pub fn inputs(&self, ctx: &Context) -> Inputs {
        let v3 = |h: &[Real; 3]| V3::new(ctx.v[h[0]], ctx.v[h[1]], ctx.v[h[2]]);
        let i = &self.inp;
        Inputs {
            position: v3(&i.pos),
            velocity: v3(&i.vel),
            euler: i.euler.map(|h| ctx.v[h]),
            rates: v3(&i.rates),
            beta: ctx.v[i.beta],
            flow: v3(&i.flow),
            tether_length: ctx.v[i.length],
        }
    }

    /// The allocation's vehicle from the `vehicle.*` parameters, and the
    /// surface table `vehicle.surface_file` names.
    pub fn vehicle(&self, ctx: &Context) -> Result<(Vehicle, SurfaceTable), String> {
        let p = self.vehicle.read(ctx.v)?;
        let table = kite_interface::load_surface_table(ctx, &p.surface_file)?;
        Ok((p.vehicle()?, table))
    }

    pub fn write_outputs(&self, ctx: &mut Context, o: &Output) {
        let h = &self.out;
        ctx.v[h.aileron] = o.deflections[0];
        ctx.v[h.elevator] = o.deflections[1];
        ctx.v[h.rudder] = o.deflections[2];
        ctx.v[h.winch] = o.winch_speed;
        ctx.v[h.s] = o.s;
        ctx.v[h.lap] = o.laps;
        ctx.v[h.angle_error] = o.angle_error;
        ctx.v[h.gamma] = o.gamma;
        ctx.v[h.gamma_des] = o.gamma_des;
        ctx.v[h.xi] = o.xi;
        ctx.v[h.xi_des] = o.xi_des;
        ctx.v[h.m_roll] = o.moment_des[0];
        ctx.v[h.m_yaw] = o.moment_des[2];
        ctx.v[h.width] = o.spool_width;
        ctx.v[h.speed] = o.spool_speed;
        ctx.v[h.setpoint] = o.length_setpoint;
        ctx.v[h.mode] = o.spool_mode;
        ctx.v[h.solved] = o.allocation_solved;
        ctx.v[h.saturated] = o
            .saturated
            .iter()
            .enumerate()
            .map(|(i, &s)| (s as i32) << i)
            .sum();
        ctx.v[h.safe] = o.safe.is_some();
    }
}
