//! The FMI face of the plant: variables, initialisation, steps, faults.

use crate::params::{PlantParams, N_QUERY};
use crate::plant::{Inputs, Plant};
use fmi_export::{
    Block, Context, Declarations, DefaultExperiment, Int, Model, ModelInfo, Real, StepFailure,
};
use kite_interface::attitude::euler_of;
use kite_interface::contract::{ctrl_name, flow_name, query_name, QUERY_AXES, WINCH_SPEED};
use kite_interface::{load_surface_table, QueryPoint};
use kite_vehicle::{atan2, flow_angles, SurfaceId, CONTROL_NAMES};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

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

/// Handles of the outputs.
#[derive(Clone)]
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

/// Handles of the variables: the same for every instance, so not part of
/// the FMU state (rebuilt by declaring again after a state is restored).
#[derive(Clone)]
struct Vars {
    params: Block<PlantParams>,
    flow_in: Vec<[Real; 3]>,
    ctrl: [Real; 3],
    winch_cmd: Real,
    out: Outputs,
}

/// The KitePlant model.
#[derive(Clone, Serialize, Deserialize)]
pub struct KitePlant {
    #[serde(skip, default = "Vars::rebuild")]
    vars: Vars,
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
    fn inputs(&self, ctx: &Context) -> Inputs {
        let mut u = Inputs::uniform(Vector3::zeros());
        for (f, h) in u.flow.iter_mut().zip(&self.vars.flow_in) {
            *f = Vector3::new(ctx.v[h[0]], ctx.v[h[1]], ctx.v[h[2]]);
        }
        u.deflections = self.vars.ctrl.map(|h| ctx.v[h]);
        u.winch_speed = ctx.v[self.vars.winch_cmd];
        u
    }

    /// Outputs that feed through from `flow[1]`.
    fn write_feedthrough(&self, ctx: &mut Context) {
        let Some(plant) = &self.plant else { return };
        let o = &self.vars.out;
        let flow = Vector3::new(
            ctx.v[self.vars.flow_in[0][0]],
            ctx.v[self.vars.flow_in[0][1]],
            ctx.v[self.vars.flow_in[0][2]],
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
        let o = &self.vars.out;
        let (x, v, r) = (
            plant.kite_position(),
            plant.kite_velocity(),
            plant.attitude(),
        );
        let veh = &plant.params.vehicle;
        let mut points = [x; N_QUERY];
        for (id, surf) in SurfaceId::ALL.iter().zip(&veh.surfaces) {
            points[QueryPoint::Surface(*id).index()] = x + r * surf.aero_centre;
        }
        let n = plant.links();
        let bridle = x + r * veh.tether_attachment;
        let mut lower = Vector3::zeros();
        for i in 1..=n {
            let upper = if i == n { bridle } else { plant.node(i) };
            points[QueryPoint::Link(i).index()] = 0.5 * (lower + upper);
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
        for (h, e) in o.euler.iter().zip(euler_of(&r)) {
            ctx.v[*h] = e;
        }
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
        let kite_z = points[..QueryPoint::Link(1).index()].iter().map(|p| p.z);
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
        let o = &self.vars.out;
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
        KitePlant {
            vars: Vars::declare(d),
            plant: None,
        }
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        let declared = self.vars.params.read(ctx.v)?;
        let table = load_surface_table(ctx, &declared.vehicle.surface_file)?;
        self.plant = Some(Plant::new(declared.params(), table)?);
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

impl Vars {
    fn declare(d: &mut Declarations) -> Vars {
        let params = Block::declare_by_kind(d);
        let flow_in: Vec<[Real; 3]> = (1..=N_QUERY)
            .map(|i| {
                [0, 1, 2].map(|k| {
                    d.real(&flow_name(i, k))
                        .input(0.0)
                        .unit("m/s")
                        .description(&format!(
                            "flow velocity at query point {i}, ground {}",
                            QUERY_AXES[k]
                        ))
                        .build()
                })
            })
            .collect();
        let ctrl = [0, 1, 2].map(|k| {
            let c = CONTROL_NAMES[k];
            d.real(&ctrl_name(k)).input(0.0).unit("rad")
                .description(&format!("{c} deflection (sign convention in the documentation), clipped to vehicle.{c}.limit"))
                .build()
        });
        let winch_cmd = d
            .real(WINCH_SPEED)
            .input(0.0)
            .unit("m/s")
            .description("commanded spool speed, + = out")
            .build();
        let f1 = flow_in[0];
        let fd: [&dyn fmi_export::VarRef; 3] = [&f1[0], &f1[1], &f1[2]];
        let query = (1..=N_QUERY)
            .map(|i| {
                [0, 1, 2].map(|k| {
                    out(
                        d,
                        &query_name(i, k),
                        "m",
                        &format!("query point {i}, ground {}", QUERY_AXES[k]),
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
        Vars {
            params,
            flow_in,
            ctrl,
            winch_cmd,
            out: outputs,
        }
    }

    fn rebuild() -> Vars {
        Vars::declare(&mut Declarations::new())
    }
}
