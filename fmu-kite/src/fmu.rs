//! The FMI face of the plant: variables, initialisation, steps, faults.

use crate::params::{Method, Params, N_QUERY};
use crate::plant::{Inputs, Plant};
use fmi_export::{
    Context, Declarations, DefaultExperiment, Int, Model, ModelInfo, Real, StepFailure, Str,
};
use kite_vehicle::{atan2, flow_angles, SurfaceId, SurfaceTable, CONTROL_NAMES};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// `kite.status` codes.
pub mod status {
    pub const OK: i32 = 0;
    /// A kite point (CM or a surface AC) is below the seabed.
    pub const SEABED: i32 = 1;
    /// A kite point is above the sea surface.
    pub const SURFACE: i32 = 2;
    /// A tether link stretched beyond `tether.max_strain`.
    pub const OVER_STRAIN: i32 = 3;
    /// The tether is reeled in to less than [`super::MIN_TETHER_LENGTH`].
    pub const REELED_IN: i32 = 4;
}

/// Shortest tether the plant simulates, m.
pub const MIN_TETHER_LENGTH: f64 = 1.0;

/// A Real parameter: name, unit, description and where it lives in
/// [`Params`] (its default is read from `Params::default()`).
struct RealParam {
    name: String,
    unit: &'static str,
    desc: String,
    get: Box<dyn Fn(&Params) -> f64>,
    set: Setter,
    /// Declared minimum, where a range is needed for the value to work.
    min: Option<f64>,
}

impl RealParam {
    fn with_min(self, min: f64) -> Self {
        RealParam {
            min: Some(min),
            ..self
        }
    }
}

/// Smallest `solver.max_step`, s: 200 times below RK4's stable step of
/// 2e-4 s (the stiffest setting, BENCHMARKS.md), so every step that
/// integrates correctly is allowed, and a 1 s communication step stays
/// within [`crate::plant::MAX_SUBSTEPS`] sub-steps.
pub const MIN_MAX_STEP: f64 = 1e-6;

type Setter = Box<dyn Fn(&mut Params, f64)>;

macro_rules! rp {
    ($name:expr, $unit:expr, $desc:expr, |$p:ident| $field:expr) => {
        RealParam {
            name: $name.to_string(),
            unit: $unit,
            desc: $desc.to_string(),
            get: Box::new(move |$p: &Params| $field),
            set: Box::new(move |$p: &mut Params, v: f64| $field = v),
            min: None,
        }
    };
}

/// Every Real parameter, in declaration order.
fn real_params() -> Vec<RealParam> {
    let mut v = vec![
        rp!("tether.initial_length", "m", "unspooled tether length at t = 0 (> 0)", |p| p.init.tether_length),
        rp!("init.elevation", "rad", "initial elevation of the bridle, atan2(z, sqrt(x^2+y^2))", |p| p.init.elevation),
        rp!("init.azimuth", "rad", "initial azimuth of the bridle, atan2(y, x)", |p| p.init.azimuth),
        rp!("init.speed", "m/s", "initial kite speed, along increasing azimuth in the tangent plane (default (11.5/2)*1.43)", |p| p.init.speed),
        rp!("vehicle.mass", "kg", "kite mass", |p| p.vehicle.mass),
        rp!("vehicle.Ixx", "kg.m2", "moment of inertia about body x (aft), about the CM", |p| p.vehicle.inertia[(0, 0)]),
        rp!("vehicle.Iyy", "kg.m2", "moment of inertia about body y (starboard)", |p| p.vehicle.inertia[(1, 1)]),
        rp!("vehicle.Izz", "kg.m2", "moment of inertia about body z (up)", |p| p.vehicle.inertia[(2, 2)]),
        RealParam {
            name: "vehicle.Ixz".into(),
            unit: "kg.m2",
            desc: "product of inertia sum(m x z); the tensor holds -Ixz off the diagonal (Ixy = Iyz = 0)".into(),
            get: Box::new(|p: &Params| -p.vehicle.inertia[(0, 2)]),
            set: Box::new(|p: &mut Params, v: f64| {
                p.vehicle.inertia[(0, 2)] = -v;
                p.vehicle.inertia[(2, 0)] = -v;
            }),
            min: None,
        },
        rp!("vehicle.fluid_density", "kg/m3", "water density (kite, buoyancy and tether)", |p| p.vehicle.fluid_density),
        rp!("vehicle.buoyancy_factor", "1", "buoyancy / weight (1 = neutrally buoyant)", |p| p.vehicle.buoyancy_factor),
        rp!("vehicle.buoyancy_centre_x", "m", "centre of buoyancy, body x", |p| p.vehicle.buoyancy_centre.x),
        rp!("vehicle.buoyancy_centre_y", "m", "centre of buoyancy, body y", |p| p.vehicle.buoyancy_centre.y),
        rp!("vehicle.buoyancy_centre_z", "m", "centre of buoyancy, body z", |p| p.vehicle.buoyancy_centre.z),
        rp!("vehicle.gravity", "m/s2", "gravitational acceleration", |p| p.vehicle.gravity),
        rp!("vehicle.tether_attachment_x", "m", "bridle point, body x", |p| p.vehicle.tether_attachment.x),
        rp!("vehicle.tether_attachment_y", "m", "bridle point, body y", |p| p.vehicle.tether_attachment.y),
        rp!("vehicle.tether_attachment_z", "m", "bridle point, body z", |p| p.vehicle.tether_attachment.z),
    ];
    for id in SurfaceId::ALL {
        let (s, n) = (id as usize, id.name());
        v.push(rp!(
            format!("vehicle.{n}.ac_x"),
            "m",
            format!("{n} aerodynamic centre, body x"),
            |p| p.vehicle.surfaces[s].aero_centre.x
        ));
        v.push(rp!(
            format!("vehicle.{n}.ac_y"),
            "m",
            format!("{n} aerodynamic centre, body y"),
            |p| p.vehicle.surfaces[s].aero_centre.y
        ));
        v.push(rp!(
            format!("vehicle.{n}.ac_z"),
            "m",
            format!("{n} aerodynamic centre, body z"),
            |p| p.vehicle.surfaces[s].aero_centre.z
        ));
        v.push(rp!(
            format!("vehicle.{n}.roll"),
            "rad",
            format!("{n} surface frame rotation about body x (dihedral; -pi/2 for the fin)"),
            |p| p.vehicle.surfaces[s].roll
        ));
        v.push(rp!(
            format!("vehicle.{n}.area"),
            "m2",
            format!("{n} reference area of its coefficients (> 0)"),
            |p| p.vehicle.surfaces[s].area
        ));
    }
    for (c, n) in CONTROL_NAMES.iter().enumerate() {
        v.push(rp!(
            format!("vehicle.{n}.limit"),
            "rad",
            format!("{n} deflection limit (symmetric)"),
            |p| p.vehicle.deflection_limit[c]
        ));
        v.push(rp!(
            format!("vehicle.{n}.dCL_a2"),
            "1",
            format!("{n} lift increment a2 of a2*d^2 + a1*d, d in degrees"),
            |p| p.vehicle.controls[c].dcl[0]
        ));
        v.push(rp!(
            format!("vehicle.{n}.dCL_a1"),
            "1",
            format!("{n} lift increment a1 (per degree)"),
            |p| p.vehicle.controls[c].dcl[1]
        ));
        v.push(rp!(
            format!("vehicle.{n}.dCD_a2"),
            "1",
            format!("{n} drag increment a2 (per degree^2)"),
            |p| p.vehicle.controls[c].dcd[0]
        ));
        v.push(rp!(
            format!("vehicle.{n}.dCD_a1"),
            "1",
            format!("{n} drag increment a1 (per degree)"),
            |p| p.vehicle.controls[c].dcd[1]
        ));
    }
    v.extend([
        rp!("tether.diameter", "m", "tether diameter", |p| p.tether.diameter),
        rp!("tether.youngs_modulus", "Pa", "Young's modulus", |p| p.tether.youngs_modulus),
        rp!("tether.density", "kg/m3", "tether material density", |p| p.tether.density),
        rp!("tether.cd_normal", "1", "normal drag coefficient of a link", |p| p.tether.cd_normal),
        rp!("tether.damping_ratio", "1", "zeta of c = 2 zeta sqrt(k m_kite), k = EA/L", |p| p.tether.damping_ratio),
        rp!("tether.max_strain", "1", "link strain beyond which the tether counts as snapped (fmi2Discard)", |p| p.tether.max_strain),
        rp!("winch.time_constant", "s", "first-order lag from ctrl.winch_speed to winch.speed", |p| p.winch.time_constant),
        rp!("winch.max_speed", "m/s", "limit of |ctrl.winch_speed| (0 = none)", |p| p.winch.max_speed),
        rp!("winch.max_accel", "m/s2", "limit of |d winch.speed/dt| (0 = none)", |p| p.winch.max_accel),
        rp!("site.origin_depth", "m", "depth of the ground-frame origin below the sea surface: depth = origin_depth - z; set it to the flow FMU's origin_depth", |p| p.site.origin_depth),
        rp!("site.water_depth", "m", "depth of the seabed below the sea surface (>= site.origin_depth)", |p| p.site.water_depth),
        rp!("solver.max_step", "s", "largest internal integration step", |p| p.solver.max_step)
            .with_min(MIN_MAX_STEP),
    ]);
    v
}

/// Handles of the outputs.
#[derive(Clone, Serialize, Deserialize)]
struct Outputs {
    query: Vec<[Real; 3]>,
    pos: [Real; 3],
    vel: [Real; 3],
    euler: [Real; 3],
    quat: [Real; 4],
    rates: [Real; 3],
    alpha: Real,
    beta: Real,
    speed: Real,
    flow_speed: Real,
    flow: [Real; 3],
    elevation: Real,
    azimuth: Real,
    depth: Real,
    length: Real,
    tension: Real,
    tension_kite: Real,
    strain: Real,
    spool: Real,
    power: Real,
    status: Int,
}

/// The KitePlant model.
#[derive(Clone, Serialize, Deserialize)]
pub struct KitePlant {
    reals: Vec<Real>,
    links: Int,
    method: Int,
    surface_file: Str,
    flow_in: Vec<[Real; 3]>,
    ctrl: [Real; 3],
    winch_cmd: Real,
    out: Outputs,
    plant: Option<Plant>,
}

fn out(
    d: &mut Declarations,
    name: &str,
    unit: &str,
    desc: &str,
    deps: &[&dyn fmi_export::VarRef],
) -> Real {
    d.real(name)
        .output()
        .unit(unit)
        .description(desc)
        .depends_on(deps)
        .build()
}

impl KitePlant {
    fn params(&self, ctx: &Context) -> Result<Params, String> {
        let mut p = Params::default();
        for (h, spec) in self.reals.iter().zip(real_params()) {
            (spec.set)(&mut p, ctx.v[*h]);
        }
        let links = ctx.v[self.links];
        if links < 1 || links as usize > crate::MAX_LINKS {
            return Err(format!(
                "tether.links = {links}: must be in 1..={}",
                crate::MAX_LINKS
            ));
        }
        p.tether.links = links as usize;
        let code = ctx.v[self.method];
        p.solver.method = Method::from_code(code).ok_or_else(|| {
            format!("solver.method = {code}: must be 0 (ROS2), 1 (RK4) or 2 (implicit Euler)")
        })?;
        Ok(p)
    }

    fn table(&self, ctx: &Context) -> Result<SurfaceTable, String> {
        let name = ctx.v.string(self.surface_file).to_string();
        let path = if name.contains('/') || name.contains('\\') {
            Path::new(&name).to_path_buf()
        } else {
            ctx.resource(&name)
                .map_err(|e| format!("vehicle.surface_file = `{name}`: {e}"))?
        };
        SurfaceTable::from_csv_path(&path).map_err(|e| format!("vehicle.surface_file: {e}"))
    }

    fn inputs(&self, ctx: &Context) -> Inputs {
        let mut u = Inputs::uniform(Vector3::zeros());
        for (f, h) in u.flow.iter_mut().zip(&self.flow_in) {
            *f = Vector3::new(ctx.v[h[0]], ctx.v[h[1]], ctx.v[h[2]]);
        }
        u.deflections = self.ctrl.map(|h| ctx.v[h]);
        u.winch_speed = ctx.v[self.winch_cmd];
        u
    }

    /// Outputs that feed through from `flow[1]`.
    fn write_feedthrough(&self, ctx: &mut Context) {
        let Some(plant) = &self.plant else { return };
        let o = &self.out;
        let flow = Vector3::new(
            ctx.v[self.flow_in[0][0]],
            ctx.v[self.flow_in[0][1]],
            ctx.v[self.flow_in[0][2]],
        );
        let app = plant.attitude().transpose() * (flow - plant.kite_velocity());
        let (alpha, beta) = flow_angles(&app);
        ctx.v[o.alpha] = alpha;
        ctx.v[o.beta] = beta;
        ctx.v[o.flow_speed] = flow.norm();
        for k in 0..3 {
            ctx.v[o.flow[k]] = flow[k];
        }
    }

    /// Every output from the state; returns the fault status.
    fn write_outputs(&mut self, ctx: &mut Context) -> i32 {
        let Some(plant) = &self.plant else {
            return status::OK;
        };
        let diag = plant.diagnostics();
        let o = &self.out;
        let (x, v, r) = (
            plant.kite_position(),
            plant.kite_velocity(),
            plant.attitude(),
        );
        let veh = &plant.params.vehicle;
        let mut points = [x; N_QUERY];
        for (s, surf) in veh.surfaces.iter().enumerate() {
            points[1 + s] = x + r * surf.aero_centre;
        }
        let n = plant.links();
        let bridle = x + r * veh.tether_attachment;
        let mut lower = Vector3::zeros();
        for i in 1..=n {
            let upper = if i == n { bridle } else { plant.node(i) };
            points[4 + i] = 0.5 * (lower + upper);
            lower = upper;
        }
        for (h, p) in o.query.iter().zip(&points) {
            for k in 0..3 {
                ctx.v[h[k]] = p[k];
            }
        }
        for k in 0..3 {
            ctx.v[o.pos[k]] = x[k];
            ctx.v[o.vel[k]] = v[k];
            ctx.v[o.rates[k]] = plant.omega()[k];
        }
        ctx.v[o.euler[0]] = atan2(r[(2, 1)], r[(2, 2)]);
        ctx.v[o.euler[1]] = (-r[(2, 0)]).clamp(-1.0, 1.0).asin();
        ctx.v[o.euler[2]] = atan2(r[(1, 0)], r[(0, 0)]);
        for (h, q) in o.quat.iter().zip(plant.quaternion()) {
            ctx.v[*h] = q;
        }
        ctx.v[o.speed] = v.norm();
        let b = bridle;
        ctx.v[o.elevation] = atan2(b.z, (b.x * b.x + b.y * b.y).sqrt());
        ctx.v[o.azimuth] = atan2(b.y, b.x);
        let site = &plant.params.site;
        ctx.v[o.depth] = site.origin_depth - x.z;
        ctx.v[o.length] = plant.tether_length();
        ctx.v[o.tension] = diag.tension_winch;
        ctx.v[o.tension_kite] = diag.tension_kite;
        ctx.v[o.strain] = diag.max_strain;
        ctx.v[o.spool] = plant.spool_speed();
        ctx.v[o.power] = diag.tension_winch * plant.spool_speed();
        // Faults: the kite's own points (CM and ACs) against surface and seabed.
        let kite_z = points[..5].iter().map(|p| p.z);
        let (zmin, zmax) = kite_z.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), z| {
            (a.min(z), b.max(z))
        });
        let code = if zmax > site.origin_depth {
            status::SURFACE
        } else if zmin < site.origin_depth - site.water_depth {
            status::SEABED
        } else if diag.max_strain > plant.params.tether.max_strain {
            status::OVER_STRAIN
        } else if plant.tether_length() < MIN_TETHER_LENGTH {
            status::REELED_IN
        } else {
            status::OK
        };
        ctx.v[o.status] = code;
        self.write_feedthrough(ctx);
        code
    }

    fn fault_message(&self, ctx: &Context, code: i32) -> String {
        let o = &self.out;
        match code {
            status::SURFACE => format!(
                "kite reached the sea surface (CM depth {:.2} m)",
                ctx.v[o.depth]
            ),
            status::SEABED => format!("kite reached the seabed (CM depth {:.2} m)", ctx.v[o.depth]),
            status::OVER_STRAIN => format!(
                "tether over-strained: link strain {:.4} > tether.max_strain (tension {:.0} N)",
                ctx.v[o.strain], ctx.v[o.tension]
            ),
            _ => format!("tether reeled in below {MIN_TETHER_LENGTH} m"),
        }
    }
}

impl Model for KitePlant {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "KitePlant",
            model_identifier: "KitePlant",
            description: "Rigid ocean kite with per-surface hydrodynamics, lumped-mass tether, winch and power (paper section 2)",
            author: "ocean-kite FMU developers",
            version: env!("CARGO_PKG_VERSION"),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 600.0,
                tolerance: 1e-6,
                step_size: crate::DEFAULT_COMM_STEP,
            },
            documentation: include_str!("doc.html"),
            // data/README.md travels along as resources/README.md: the provenance.
            resources: &["data/kite/surfaces_avl.csv", "data/README.md"],
        }
    }

    fn new(d: &mut Declarations) -> Self {
        let defaults = Params::default();
        let reals = real_params()
            .iter()
            .map(|s| {
                let b = d
                    .real(&s.name)
                    .parameter((s.get)(&defaults))
                    .unit(s.unit)
                    .description(&s.desc);
                match s.min {
                    Some(min) => b.min(min).build(),
                    None => b.build(),
                }
            })
            .collect();
        let links = d
            .integer("tether.links")
            .parameter(crate::DEFAULT_LINKS as i32)
            .min(1)
            .max(crate::MAX_LINKS as i32)
            .description("number of tether links N (query points 6..5+N are their midpoints)")
            .build();
        let method = d.integer("solver.method").parameter(0).min(0).max(2)
            .description("0 = ROS2 (2nd-order Rosenbrock-W, implicit in the tether), 1 = explicit RK4, 2 = linearly implicit Euler").build();
        let surface_file = d
            .string("vehicle.surface_file")
            .parameter("surfaces_avl.csv")
            .description("surface coefficient table: a file name in the FMU's resources, or a path")
            .build();
        let flow_in: Vec<[Real; 3]> = (1..=N_QUERY)
            .map(|i| {
                ["u", "v", "w"].map(|c| {
                    d.real(&format!("flow[{i}].{c}"))
                        .input(0.0)
                        .unit("m/s")
                        .description(&format!(
                            "flow velocity at query point {i}, ground {}",
                            ["x", "y", "z"][["u", "v", "w"].iter().position(|x| *x == c).unwrap()]
                        ))
                        .build()
                })
            })
            .collect();
        let ctrl = ["aileron", "elevator", "rudder"].map(|c| {
            d.real(&format!("ctrl.{c}")).input(0.0).unit("rad")
                .description(&format!("{c} deflection (sign convention in the documentation), clipped to vehicle.{c}.limit"))
                .build()
        });
        let winch_cmd = d
            .real("ctrl.winch_speed")
            .input(0.0)
            .unit("m/s")
            .description("commanded spool speed, + = out")
            .build();
        let f1 = flow_in[0];
        let fd: [&dyn fmi_export::VarRef; 3] = [&f1[0], &f1[1], &f1[2]];
        let query = (1..=N_QUERY)
            .map(|i| {
                ["x", "y", "z"].map(|c| {
                    out(
                        d,
                        &format!("query[{i}].{c}"),
                        "m",
                        &format!("query point {i}, ground {c}"),
                        &[],
                    )
                })
            })
            .collect();
        let xyz = |d: &mut Declarations, pre: &str, unit: &str, desc: &str| {
            ["x", "y", "z"].map(|c| {
                out(
                    d,
                    &format!("{pre}{c}"),
                    unit,
                    &format!("{desc}, ground {c}"),
                    &[],
                )
            })
        };
        let pos = xyz(d, "kite.", "m", "centre of mass");
        let vel = xyz(d, "kite.v", "m/s", "velocity of the centre of mass");
        let euler = [
            out(d, "kite.roll", "rad", "roll of R = Rz(yaw) Ry(pitch) Rx(roll), body x aft / y starboard / z up; + = starboard wing up", &[]),
            out(d, "kite.pitch", "rad", "pitch (same sequence); + = nose up", &[]),
            out(d, "kite.yaw", "rad", "yaw (same sequence); 0 = nose upstream (-x ground)", &[]),
        ];
        let quat = ["w", "x", "y", "z"].map(|c| {
            out(
                d,
                &format!("kite.quat_{c}"),
                "1",
                "attitude quaternion, body to ground",
                &[],
            )
        });
        let rates = [("p", "x (aft)"), ("q", "y (starboard)"), ("r", "z (up)")].map(|(n, a)| {
            out(
                d,
                &format!("kite.{n}"),
                "rad/s",
                &format!("body angular rate about body {a}"),
                &[],
            )
        });
        let alpha = out(
            d,
            "kite.alpha",
            "rad",
            "angle of attack at the CM, atan2(v_z, v_x) of the apparent flow in body axes",
            &fd,
        );
        let beta = out(d, "kite.beta", "rad", "side-slip at the CM, asin(v_y/|v|) of the apparent flow in body axes (+ = flow towards starboard)", &fd);
        let speed = out(d, "kite.speed", "m/s", "speed of the CM over ground", &[]);
        let flow_speed = out(
            d,
            "kite.flow_speed",
            "m/s",
            "flow speed at the CM (query point 1)",
            &fd,
        );
        let flow = [("u", 0), ("v", 1), ("w", 2)].map(|(c, k)| {
            d.real(&format!("kite.flow_{c}"))
                .output()
                .unit("m/s")
                .description(&format!("flow at the CM, ground {}", ["x", "y", "z"][k]))
                .depends_on(&[fd[k]])
                .build()
        });
        let outputs = Outputs {
            query,
            pos,
            vel,
            euler,
            quat,
            rates,
            alpha,
            beta,
            speed,
            flow_speed,
            flow,
            elevation: out(d, "kite.elevation", "rad", "elevation of the bridle, atan2(z, sqrt(x^2+y^2))", &[]),
            azimuth: out(d, "kite.azimuth", "rad", "azimuth of the bridle, atan2(y, x)", &[]),
            depth: out(d, "kite.depth", "m", "depth of the CM below the sea surface, site.origin_depth - z", &[]),
            length: out(d, "tether.length", "m", "unspooled tether length", &[]),
            tension: out(d, "tether.tension", "N", "tension of the link at the winch", &[]),
            tension_kite: out(d, "tether.tension_kite", "N", "tension of the link at the kite", &[]),
            strain: out(d, "tether.strain", "1", "largest link strain (negative = all slack)", &[]),
            spool: out(d, "winch.speed", "m/s", "actual spool speed, + = out", &[]),
            power: out(d, "power", "W", "mechanical power at the winch, tether.tension * winch.speed (paper eq. 1)", &[]),
            status: d.integer("kite.status").output().discrete()
                .description("0 ok, 1 seabed reached, 2 sea surface reached, 3 tether over-strained, 4 reeled in; non-zero comes with fmi2Discard")
                .depends_on(&[]).build(),
        };
        KitePlant {
            reals,
            links,
            method,
            surface_file,
            flow_in,
            ctrl,
            winch_cmd,
            out: outputs,
            plant: None,
        }
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        let params = self.params(ctx)?;
        let table = self.table(ctx)?;
        self.plant = Some(Plant::new(params, table)?);
        let code = self.write_outputs(ctx);
        if code != status::OK {
            return Err(format!(
                "initial state invalid (check init.elevation, tether.initial_length, site.*): {}",
                self.fault_message(ctx, code)
            ));
        }
        Ok(())
    }

    fn update_outputs(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.write_feedthrough(ctx);
        Ok(())
    }

    fn check_state(&self) -> Result<(), String> {
        self.plant.as_ref().map_or(Ok(()), Plant::check_state)
    }

    fn do_step(&mut self, ctx: &mut Context, _t: f64, h: f64) -> Result<(), StepFailure> {
        let u = self.inputs(ctx);
        let plant = self
            .plant
            .as_mut()
            .ok_or_else(|| StepFailure::Error("not initialised".into()))?;
        plant.advance(&u, h).map_err(StepFailure::Error)?;
        let code = self.write_outputs(ctx);
        if code != status::OK {
            let msg = self.fault_message(ctx, code);
            ctx.warn(&msg);
            return Err(StepFailure::Discard(msg));
        }
        Ok(())
    }
}
