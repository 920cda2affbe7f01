//! The FMU's variables: declaration, and conversion to and from the
//! controller's types.

use crate::controller::{Inputs, Output, Params};
use crate::geometry::V3;
use crate::moment::MomentParams;
use crate::path::{Lemniscate, PathParams};
use crate::pid::PidGains;
use crate::roll::RollParams;
use crate::spool::SpoolParams;
use fmi_export::{Bool, Context, Declarations, Int, Real, Str, VarRef};
use kite_vehicle::{SurfaceId, SurfaceTable, Vehicle};
use serde::{Deserialize, Serialize};

/// Name of the surface table in the FMU's resources.
pub const TABLE_RESOURCE: &str = "surfaces_avl.csv";

/// Default yaw stiffness, N m per rad of side-slip (see `Vars::declare`).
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

fn deg(x: f64) -> f64 {
    x.to_radians()
}

#[derive(Clone, Serialize, Deserialize)]
struct PidVars {
    kp: Real,
    ki: Real,
    kd: Real,
    tau: Real,
    i_limit: Real,
}

#[derive(Clone, Serialize, Deserialize)]
struct SurfaceVars {
    x: Real,
    y: Real,
    z: Real,
    roll: Real,
    area: Real,
}

#[derive(Clone, Serialize, Deserialize)]
struct ControlVars {
    dcl: [Real; 2],
    dcd: [Real; 2],
    limit: Real,
}

#[derive(Clone, Serialize, Deserialize)]
struct InputVars {
    pos: [Real; 3],
    vel: [Real; 3],
    euler: [Real; 3],
    rates: [Real; 3],
    beta: Real,
    flow: [Real; 3],
    length: Real,
}

#[derive(Clone, Serialize, Deserialize)]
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

/// Handles of every variable.
#[derive(Clone, Serialize, Deserialize)]
pub struct Vars {
    a: Real,
    b: Real,
    phi0: Real,
    lambda0: Real,
    alpha0: Real,
    window: Real,
    relocate: Real,
    max_jump: Real,
    k_gamma: Real,
    xi_min: Real,
    xi_max: Real,
    roll: PidVars,
    roll_d_error: Bool,
    command_rate_tau: Real,
    yaw: PidVars,
    spool_enabled: Bool,
    mean_length: Real,
    centre: Real,
    width0: Real,
    width_min: Real,
    width_max: Real,
    fraction: Real,
    length_gain: Real,
    elevator_in: Real,
    elevator_out: Real,
    min_speed: Real,
    density: Real,
    surfaces: [SurfaceVars; 4],
    controls: [ControlVars; 3],
    table: Str,
    inp: InputVars,
    out: OutputVars,
}

fn param(d: &mut Declarations, name: &str, v: f64, unit: &str, text: &str) -> Real {
    let b = d.real(name).parameter(v).tunable().description(text);
    if unit.is_empty() { b } else { b.unit(unit) }.build()
}

fn fixed(d: &mut Declarations, name: &str, v: f64, unit: &str, text: &str) -> Real {
    let b = d.real(name).parameter(v).description(text);
    if unit.is_empty() { b } else { b.unit(unit) }.build()
}

fn declare_pid(
    d: &mut Declarations,
    ch: &str,
    what: &str,
    kp: f64,
    kd: f64,
    tau: f64,
    i_limit: f64,
) -> PidVars {
    let n = |s: &str| format!("moment.{ch}.{s}");
    PidVars {
        kp: param(
            d,
            &n("kp"),
            kp,
            "N.m",
            &format!("proportional gain on {what}, N m per rad"),
        ),
        ki: param(
            d,
            &n("ki"),
            0.0,
            "",
            &format!("integral gain on {what}, N m per (rad s)"),
        ),
        kd: param(
            d,
            &n("kd"),
            kd,
            "",
            &format!("derivative gain on {what}, N m s per rad"),
        ),
        tau: param(
            d,
            &n("tau"),
            tau,
            "s",
            "time constant of the derivative's first-order filter (0 = none)",
        ),
        i_limit: param(
            d,
            &n("i_limit"),
            i_limit,
            "N.m",
            "anti-windup: largest |ki * integral|",
        ),
    }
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
        let v = Vehicle::default();
        let a = fixed(
            d,
            "path.a",
            0.8,
            "1",
            "Lemniscate of Booth: a_booth (half-width in azimuth, rad)",
        );
        let b = fixed(
            d,
            "path.b",
            1.6,
            "1",
            "Lemniscate of Booth: b_booth ((a/b)^2 sets the height)",
        );
        let phi0 = fixed(d, "path.mean_elevation", 0.3, "rad", "elevation of the figure-8's centre (< 0 below a surface platform; the sign also sets the direction of travel)");
        let lambda0 = fixed(
            d,
            "path.mean_azimuth",
            0.0,
            "rad",
            "azimuth of the figure-8's centre",
        );
        let alpha0 = param(
            d,
            "path.alpha0",
            deg(6.0),
            "rad",
            "alpha_0 of eq. 17: angle from the path beyond which v_des points straight at it",
        );
        let window = param(
            d,
            "path.search_window",
            0.5,
            "1",
            "width in s of the local search for s* around the previous s*",
        );
        let relocate = param(
            d,
            "path.relocate_angle",
            deg(10.0),
            "rad",
            "angle from the path above which a global search relocates s*",
        );
        let max_jump = param(d, "path.max_jump", 0.05, "1", "largest change of s* between two samples counted as flight along the path (larger: the lap's statistics are not used)");
        let k_gamma = param(
            d,
            "roll.k_gamma",
            0.2,
            "1",
            "k_gamma of eq. 20, rad of tangent roll per rad of course error",
        );
        let xi_min = param(
            d,
            "roll.xi_min",
            deg(-20.0),
            "rad",
            "lower limit of xi_des (eq. 20)",
        );
        let xi_max = param(
            d,
            "roll.xi_max",
            deg(20.0),
            "rad",
            "upper limit of xi_des (eq. 20)",
        );
        let roll = declare_pid(
            d,
            "roll",
            "the tangent-roll error xi - xi_des",
            630_254.0,
            630_254.0,
            ROLL_TAU,
            1.0e6,
        );
        // Yaw stiffness 2e5 N m/rad, not the reference code's 5,729.6: the
        // allocation cancels the kite's own static yaw moment (M_o, eq. 21;
        // about 8e5 N m/rad of side-slip at 8 m/s), so the PID gain is the
        // whole stiffness. 5,729.6 lets beta drift (slower laps, 45 % more
        // path error, 17 % less power), 8e5 drives the rudder into its limits
        // at 10 ms (study in the documentation).
        let yaw = declare_pid(
            d,
            "yaw",
            "the side-slip angle beta",
            YAW_KP,
            0.0,
            0.001,
            1.0e5,
        );
        let roll_d_error = d
            .boolean("moment.roll.derivative_of_error")
            .parameter(true)
            .tunable()
            .description("roll derivative of the error xi - xi_des (the paper's), else of xi alone")
            .build();
        let command_rate_tau = param(
            d,
            "moment.roll.command_rate_tau",
            COMMAND_RATE_TAU,
            "s",
            "time constant of the first-order filter on d xi_des/dt in the roll derivative (0 = none)",
        );
        let spool_enabled = d
            .boolean("spool.enabled")
            .parameter(true)
            .tunable()
            .description("intra-cycle spooling on (off: winch speed 0, reel-out elevator)")
            .build();
        let mean_length = fixed(
            d,
            "spool.mean_length",
            125.0,
            "m",
            "l_T0 of eq. 31: mean tether length set-point",
        );
        let centre = fixed(
            d,
            "spool.centre",
            0.25,
            "1",
            "sc: centre of the first reel-in window in s (the second is at 0.5 + sc); 0 < sc < 0.5",
        );
        let width0 = fixed(
            d,
            "spool.initial_width",
            0.125,
            "1",
            "s_w of the first laps, before a valid lap has been measured",
        );
        let width_min = param(
            d,
            "spool.width_min",
            0.0,
            "1",
            "lower clip of the solved s_w",
        );
        let width_max = param(
            d,
            "spool.width_max",
            0.25,
            "1",
            "upper clip of the solved s_w (at most min(sc, 0.5 - sc))",
        );
        let fraction = param(
            d,
            "spool.speed_fraction",
            1.0 / 3.0,
            "1",
            "u_spool / lap-mean flow speed at the kite (eq. 24: one third)",
        );
        let length_gain = param(
            d,
            "spool.length_gain",
            0.1,
            "",
            "k_l: winch speed per metre of tether-length error, 1/s",
        );
        let elevator_in = param(
            d,
            "spool.elevator_in",
            deg(23.0),
            "rad",
            "elevator while reeling in (low angle of attack)",
        );
        let elevator_out = param(
            d,
            "spool.elevator_out",
            0.0,
            "rad",
            "elevator while reeling out (high angle of attack)",
        );
        let min_speed = param(
            d,
            "alloc.min_speed",
            0.1,
            "m/s",
            "apparent speed below which the surfaces are left neutral (no authority)",
        );
        let density = fixed(
            d,
            "vehicle.fluid_density",
            v.fluid_density,
            "kg/m3",
            "water density of the allocation's surface model",
        );
        let surfaces = SurfaceId::ALL.map(|id| {
            let s = &v.surfaces[id as usize];
            let n = |k: &str| format!("vehicle.{}.{k}", id.name());
            let ac = s.aero_centre;
            SurfaceVars {
                x: fixed(
                    d,
                    &n("ac_x"),
                    ac.x,
                    "m",
                    "aerodynamic centre, body frame (x aft)",
                ),
                y: fixed(
                    d,
                    &n("ac_y"),
                    ac.y,
                    "m",
                    "aerodynamic centre, body frame (y starboard)",
                ),
                z: fixed(
                    d,
                    &n("ac_z"),
                    ac.z,
                    "m",
                    "aerodynamic centre, body frame (z up)",
                ),
                roll: fixed(
                    d,
                    &n("roll"),
                    s.roll,
                    "rad",
                    "rotation of the surface frame about body x (dihedral; -90 deg for the fin)",
                ),
                area: fixed(
                    d,
                    &n("area"),
                    s.area,
                    "m2",
                    "reference area of its table coefficients",
                ),
            }
        });
        let controls = ["aileron", "elevator", "rudder"].map(|c| {
            let k = match c {
                "aileron" => 0,
                "elevator" => 1,
                _ => 2,
            };
            let ci = &v.controls[k];
            let n = |s: &str| format!("vehicle.{c}.{s}");
            ControlVars {
                dcl: [
                    fixed(
                        d,
                        &n("dCL_a2"),
                        ci.dcl[0],
                        "1",
                        "dCL = a2 d^2 + a1 d (d in degrees): a2",
                    ),
                    fixed(
                        d,
                        &n("dCL_a1"),
                        ci.dcl[1],
                        "1",
                        "dCL = a2 d^2 + a1 d (d in degrees): a1",
                    ),
                ],
                dcd: [
                    fixed(
                        d,
                        &n("dCD_a2"),
                        ci.dcd[0],
                        "1",
                        "dCD = a2 d^2 + a1 d (d in degrees): a2",
                    ),
                    fixed(
                        d,
                        &n("dCD_a1"),
                        ci.dcd[1],
                        "1",
                        "dCD = a2 d^2 + a1 d (d in degrees): a1",
                    ),
                ],
                limit: fixed(
                    d,
                    &n("limit"),
                    v.deflection_limit[k],
                    "rad",
                    "deflection limit (symmetric)",
                ),
            }
        });
        let table = d.string("vehicle.surface_file").parameter(TABLE_RESOURCE).description("lift/drag table of the four surfaces (CSV, format of data/kite/surfaces_avl.csv): a file name in the FMU's resources, or a path (the plant's rule for its parameter of this name)").build();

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
            aileron: real_out(d, "ctrl.aileron", "rad", "aileron deflection; > 0: starboard half-wing +delta, port -delta (rolls the starboard wing up)"),
            elevator: real_out(d, "ctrl.elevator", "rad", "elevator deflection; > 0: more tail lift, nose down"),
            rudder: real_out(d, "ctrl.rudder", "rad", "rudder deflection; > 0: fin lift to starboard, nose to port"),
            winch: real_out(d, "ctrl.winch_speed", "m/s", "commanded winch speed, positive = spool out"),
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
            a,
            b,
            phi0,
            lambda0,
            alpha0,
            window,
            relocate,
            max_jump,
            k_gamma,
            xi_min,
            xi_max,
            roll,
            roll_d_error,
            command_rate_tau,
            yaw,
            spool_enabled,
            mean_length,
            centre,
            width0,
            width_min,
            width_max,
            fraction,
            length_gain,
            elevator_in,
            elevator_out,
            min_speed,
            density,
            surfaces,
            controls,
            table,
            inp,
            out,
        }
    }

    /// The tuning, checked.
    pub fn params(&self, ctx: &Context) -> Result<Params, String> {
        let v = |h: Real| ctx.v[h];
        let pid = |p: &PidVars| PidGains {
            kp: v(p.kp),
            ki: v(p.ki),
            kd: v(p.kd),
            tau: v(p.tau),
            i_limit: v(p.i_limit),
        };
        let p = Params {
            path: PathParams {
                shape: Lemniscate {
                    a: v(self.a),
                    b: v(self.b),
                    mean_elevation: v(self.phi0),
                    mean_azimuth: v(self.lambda0),
                },
                alpha0: v(self.alpha0),
                search_window: v(self.window),
                relocate_angle: v(self.relocate),
            },
            roll: RollParams {
                k_gamma: v(self.k_gamma),
                xi_min: v(self.xi_min),
                xi_max: v(self.xi_max),
            },
            moment: MomentParams {
                roll: pid(&self.roll),
                yaw: pid(&self.yaw),
                roll_derivative_of_error: ctx.v[self.roll_d_error],
                command_rate_tau: v(self.command_rate_tau),
            },
            spool: SpoolParams {
                enabled: ctx.v[self.spool_enabled],
                mean_length: v(self.mean_length),
                centre: v(self.centre),
                initial_width: v(self.width0),
                width_min: v(self.width_min),
                width_max: v(self.width_max),
                speed_fraction: v(self.fraction),
                length_gain: v(self.length_gain),
                elevator_in: v(self.elevator_in),
                elevator_out: v(self.elevator_out),
            },
            max_s_jump: v(self.max_jump),
            min_allocation_speed: v(self.min_speed),
        };
        validate(&p)?;
        Ok(p)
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

    /// The allocation's vehicle from the `vehicle.*` parameters.
    pub fn vehicle(&self, ctx: &Context) -> Result<Vehicle, String> {
        let mut v = Vehicle {
            fluid_density: ctx.v[self.density],
            ..Vehicle::default()
        };
        for (s, h) in v.surfaces.iter_mut().zip(&self.surfaces) {
            s.aero_centre = V3::new(ctx.v[h.x], ctx.v[h.y], ctx.v[h.z]);
            s.roll = ctx.v[h.roll];
            s.area = ctx.v[h.area];
        }
        for (k, h) in self.controls.iter().enumerate() {
            v.controls[k].dcl = h.dcl.map(|x| ctx.v[x]);
            v.controls[k].dcd = h.dcd.map(|x| ctx.v[x]);
            v.deflection_limit[k] = ctx.v[h.limit];
        }
        v.validate()
            .map_err(|e| format!("vehicle.* parameters: {e}"))?;
        Ok(v)
    }

    /// The surface table named by `vehicle.surface_file`: a name without a
    /// directory is a file of the FMU's resources, anything else a path.
    pub fn load_table(&self, ctx: &Context) -> Result<SurfaceTable, String> {
        let name = ctx.v.string(self.table).to_string();
        let path = if name.contains('/') || name.contains('\\') {
            std::path::PathBuf::from(&name)
        } else {
            ctx.resource(&name)
                .map_err(|e| format!("vehicle.surface_file = `{name}`: {e}"))?
        };
        SurfaceTable::from_csv_path(&path).map_err(|e| format!("vehicle.surface_file: {e}"))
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

/// Reject tuning the controller cannot work with, naming the parameter.
fn validate(p: &Params) -> Result<(), String> {
    let err = |name: &str, why: &str, x: f64| Err(format!("{name} = {x}: {why}"));
    let s = &p.path.shape;
    if !(s.a > 0.0) {
        return err("path.a", "must be > 0", s.a);
    }
    if !(s.b > 0.0) {
        return err("path.b", "must be > 0", s.b);
    }
    if !(p.path.alpha0 > 0.0) {
        return err("path.alpha0", "must be > 0", p.path.alpha0);
    }
    if !(p.path.search_window > 0.0 && p.path.search_window <= 1.0) {
        return err(
            "path.search_window",
            "must be in (0, 1]",
            p.path.search_window,
        );
    }
    if !(p.roll.xi_min <= p.roll.xi_max) {
        return err("roll.xi_min", "must be <= roll.xi_max", p.roll.xi_min);
    }
    let sp = &p.spool;
    if !(sp.centre > 0.0 && sp.centre < 0.5) {
        return err("spool.centre", "must be in (0, 0.5)", sp.centre);
    }
    let w_lim = sp.centre.min(0.5 - sp.centre);
    if !(sp.width_min >= 0.0 && sp.width_min <= sp.width_max && sp.width_max <= w_lim) {
        return err(
            "spool.width_max",
            "needs 0 <= spool.width_min <= spool.width_max <= min(sc, 0.5 - sc)",
            sp.width_max,
        );
    }
    if !(sp.mean_length > 0.0) {
        return err("spool.mean_length", "must be > 0", sp.mean_length);
    }
    for (name, g) in [
        ("moment.roll.tau", p.moment.roll.tau),
        ("moment.yaw.tau", p.moment.yaw.tau),
        ("moment.roll.command_rate_tau", p.moment.command_rate_tau),
    ] {
        if !(g >= 0.0) {
            return err(name, "must be >= 0", g);
        }
    }
    Ok(())
}
