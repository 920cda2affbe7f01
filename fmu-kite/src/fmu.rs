//! The FMI face of the plant: variables, initialisation, steps, faults.

use crate::params::{PlantParams, N_QUERY};
use crate::plant::{Inputs, Plant};
use fmi_export::{
    Block, Context, Declarations, DefaultExperiment, Model, ModelInfo, StepFailure, Variables,
};
use kite_interface::attitude::euler_of;
use kite_interface::contract::{flow_name, CTRL_NAMES, QUERY_AXES};
use kite_interface::{load_surface_table, QueryCoordinates, QueryFlow, QueryPoint};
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

/// The inputs: the flow at the query points and the controller's commands.
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct InputVars {
    #[var(nested, prefix = "flow", indexed)]
    pub flow: [QueryFlow; N_QUERY],
    /// {label} deflection (sign convention in the documentation), clipped to vehicle.{label}.limit
    #[var(names = CTRL_NAMES, labels = CONTROL_NAMES, unit = "rad")]
    pub deflections: [f64; 3],
    /// commanded spool speed, + = out
    #[var(name = "ctrl.winch_speed", unit = "m/s")]
    pub winch_speed: f64,
}

impl InputVars {
    fn inputs(&self) -> Inputs {
        Inputs {
            flow: self.flow.each_ref().map(velocity),
            deflections: self.deflections,
            winch_speed: self.winch_speed,
        }
    }
}

fn velocity(f: &QueryFlow) -> Vector3<f64> {
    Vector3::new(f.u, f.v, f.w)
}

/// The outputs.
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct OutputVars {
    #[var(nested, prefix = "query", indexed)]
    pub query: [QueryCoordinates; N_QUERY],
    /// centre of mass, ground {label}
    #[var(names = ["kite.x", "kite.y", "kite.z"], labels = QUERY_AXES, unit = "m")]
    pub position: [f64; 3],
    /// velocity of the centre of mass, ground {label}
    #[var(names = ["kite.vx", "kite.vy", "kite.vz"], labels = QUERY_AXES, unit = "m/s")]
    pub velocity: [f64; 3],
    /// roll of R = Rz(yaw) Ry(pitch) Rx(roll), body x aft / y starboard / z up; + = starboard wing up
    #[var(name = "kite.roll", unit = "rad")]
    pub roll: f64,
    /// pitch (same sequence); + = nose up
    #[var(name = "kite.pitch", unit = "rad")]
    pub pitch: f64,
    /// yaw (same sequence); 0 = nose upstream (-x ground)
    #[var(name = "kite.yaw", unit = "rad")]
    pub yaw: f64,
    /// attitude quaternion, body to ground
    #[var(names = ["kite.quat_w", "kite.quat_x", "kite.quat_y", "kite.quat_z"], unit = "1")]
    pub quat: [f64; 4],
    /// body angular rate about body {label}
    #[var(names = ["kite.p", "kite.q", "kite.r"], labels = ["x (aft)", "y (starboard)", "z (up)"], unit = "rad/s")]
    pub rates: [f64; 3],
    /// angle of attack at the CM, atan2(v_z, v_x) of the apparent flow in body axes
    #[var(name = "kite.alpha", unit = "rad")]
    pub alpha: f64,
    /// side-slip at the CM, asin(v_y/|v|) of the apparent flow in body axes (+ = flow towards starboard)
    #[var(name = "kite.beta", unit = "rad")]
    pub beta: f64,
    /// speed of the CM over ground
    #[var(name = "kite.speed", unit = "m/s")]
    pub speed: f64,
    /// flow speed at the CM (query point 1)
    #[var(name = "kite.flow_speed", unit = "m/s")]
    pub flow_speed: f64,
    /// flow at the CM, ground {label}
    #[var(names = ["kite.flow_u", "kite.flow_v", "kite.flow_w"], labels = QUERY_AXES, unit = "m/s")]
    pub flow: [f64; 3],
    /// elevation of the bridle, atan2(z, sqrt(x^2+y^2))
    #[var(name = "kite.elevation", unit = "rad")]
    pub elevation: f64,
    /// azimuth of the bridle, atan2(y, x)
    #[var(name = "kite.azimuth", unit = "rad")]
    pub azimuth: f64,
    /// depth of the CM below the sea surface, site.origin_depth - z
    #[var(name = "kite.depth", unit = "m")]
    pub depth: f64,
    /// unspooled tether length
    #[var(name = "tether.length", unit = "m")]
    pub length: f64,
    /// tension of the link at the winch
    #[var(name = "tether.tension", unit = "N")]
    pub tension: f64,
    /// tension of the link at the kite
    #[var(name = "tether.tension_kite", unit = "N")]
    pub tension_kite: f64,
    /// largest link strain (negative = all slack)
    #[var(name = "tether.strain", unit = "1")]
    pub strain: f64,
    /// actual spool speed, + = out
    #[var(name = "winch.speed", unit = "m/s")]
    pub spool_speed: f64,
    /// mechanical power at the winch, tether.tension * winch.speed (paper eq. 1)
    #[var(name = "power", unit = "W")]
    pub power: f64,
    /// 0 ok, 1 seabed reached, 2 sea surface reached, 3 tether over-strained, 4 reeled in; non-zero comes with fmi2Discard
    #[var(name = "kite.status")]
    pub status: i32,
}

impl OutputVars {
    /// The outputs that feed through from `flow[1]` (the flow at the CM).
    fn set_feedthrough(&mut self, plant: &Plant, flow: Vector3<f64>) {
        let app = plant.attitude().transpose() * (flow - plant.kite_velocity());
        (self.alpha, self.beta) = flow_angles(&app);
        self.flow_speed = flow.norm();
        self.flow = flow.into();
    }

    fn fault_message(&self) -> String {
        match self.status {
            status::SURFACE => format!(
                "kite reached the sea surface (CM depth {:.2} m)",
                self.depth
            ),
            status::SEABED => format!("kite reached the seabed (CM depth {:.2} m)", self.depth),
            status::OVER_STRAIN => format!(
                "tether over-strained: link strain {:.4} > tether.max_strain (tension {:.0} N)",
                self.strain, self.tension
            ),
            _ => format!("tether reeled in below {MIN_TETHER_LENGTH} m"),
        }
    }
}

/// The query points of the plant's state: the CM, the surfaces'
/// aerodynamic centres and the tether links' midpoints.
fn query_points(plant: &Plant) -> [Vector3<f64>; N_QUERY] {
    let (x, r) = (plant.kite_position(), plant.attitude());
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
    points
}

/// The fault status of the plant's state: the kite's own points (CM and
/// ACs) against surface and seabed, the tether's strain and length.
fn fault_status(plant: &Plant, points: &[Vector3<f64>], max_strain: f64) -> i32 {
    let site = &plant.params.site;
    let kite_z = points[..QueryPoint::Link(1).index()].iter().map(|p| p.z);
    let (zmin, zmax) = kite_z.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), z| {
        (a.min(z), b.max(z))
    });
    if zmax > site.origin_depth {
        status::SURFACE
    } else if zmin < site.origin_depth - site.water_depth {
        status::SEABED
    } else if max_strain > plant.params.tether.max_strain {
        status::OVER_STRAIN
    } else if plant.tether_length() < MIN_TETHER_LENGTH {
        status::REELED_IN
    } else {
        status::OK
    }
}

/// Every output of the plant's state, with the flow `flow_cm` at the CM.
fn outputs_of(plant: &Plant, flow_cm: Vector3<f64>) -> OutputVars {
    let diag = plant.diagnostics();
    let (x, v, r) = (
        plant.kite_position(),
        plant.kite_velocity(),
        plant.attitude(),
    );
    let points = query_points(plant);
    let b = x + r * plant.params.vehicle.tether_attachment;
    let [roll, pitch, yaw] = euler_of(&r);
    let mut o = OutputVars {
        query: points.map(|p| QueryCoordinates {
            x: p.x,
            y: p.y,
            z: p.z,
        }),
        position: x.into(),
        velocity: v.into(),
        roll,
        pitch,
        yaw,
        quat: plant.quaternion(),
        rates: plant.omega().into(),
        alpha: 0.0,
        beta: 0.0,
        speed: v.norm(),
        flow_speed: 0.0,
        flow: [0.0; 3],
        elevation: atan2(b.z, (b.x * b.x + b.y * b.y).sqrt()),
        azimuth: atan2(b.y, b.x),
        depth: plant.params.site.origin_depth - x.z,
        length: plant.tether_length(),
        tension: diag.tension_winch,
        tension_kite: diag.tension_kite,
        strain: diag.max_strain,
        spool_speed: plant.spool_speed(),
        power: diag.tension_winch * plant.spool_speed(),
        status: fault_status(plant, &points, diag.max_strain),
    };
    o.set_feedthrough(plant, flow_cm);
    o
}

/// Where the variables sit: the same for every instance, so not part of
/// the FMU state (rebuilt by declaring again after a state is restored).
#[derive(Clone)]
struct Vars {
    params: Block<PlantParams>,
    inputs: Block<InputVars>,
    outputs: Block<OutputVars>,
}

impl Vars {
    fn declare(d: &mut Declarations) -> Vars {
        let params = Block::declare_by_kind(d);
        let inputs = Block::inputs(d);
        let outputs = Block::outputs(d, &[]);
        // What the flow at the CM (query point 1) sets within a step.
        let cm: [u32; 3] = [0, 1, 2].map(|k| d.vr_of(&flow_name(1, k)));
        for name in ["kite.alpha", "kite.beta", "kite.flow_speed"] {
            d.set_dependencies(d.vr_of(name), &cm);
        }
        for (c, vr) in ["u", "v", "w"].iter().zip(cm) {
            d.set_dependencies(d.vr_of(&format!("kite.flow_{c}")), &[vr]);
        }
        Vars {
            params,
            inputs,
            outputs,
        }
    }

    fn rebuild() -> Vars {
        Vars::declare(&mut Declarations::new())
    }
}

/// The KitePlant model.
#[derive(Clone, Serialize, Deserialize)]
pub struct KitePlant {
    #[serde(skip, default = "Vars::rebuild")]
    vars: Vars,
    plant: Option<Plant>,
}

impl KitePlant {
    fn inputs(&self, ctx: &Context) -> Result<InputVars, String> {
        self.vars.inputs.read(ctx.v)
    }

    /// Every output from the state; returns them (their status is the
    /// fault status).
    fn write_outputs(&self, ctx: &mut Context) -> Result<Option<OutputVars>, String> {
        let Some(plant) = &self.plant else {
            return Ok(None);
        };
        let flow_cm = velocity(&self.inputs(ctx)?.flow[0]);
        let o = outputs_of(plant, flow_cm);
        self.vars.outputs.write(ctx.v, &o);
        Ok(Some(o))
    }

    /// The outputs that feed through from `flow[1]`, for new inputs.
    fn write_feedthrough(&self, ctx: &mut Context) -> Result<(), String> {
        let Some(plant) = &self.plant else {
            return Ok(());
        };
        let mut o = self.vars.outputs.read(ctx.v)?;
        o.set_feedthrough(plant, velocity(&self.inputs(ctx)?.flow[0]));
        self.vars.outputs.write(ctx.v, &o);
        Ok(())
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
        match self.write_outputs(ctx)? {
            Some(o) if o.status != status::OK => Err(format!(
                "initial state invalid (check init.elevation, tether.initial_length, site.*): {}",
                o.fault_message()
            )),
            _ => Ok(()),
        }
    }

    fn update_outputs(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.write_feedthrough(ctx)
    }

    fn check_state(&self) -> Result<(), String> {
        self.plant.as_ref().map_or(Ok(()), Plant::check_state)
    }

    fn do_step(&mut self, ctx: &mut Context, _t: f64, h: f64) -> Result<(), StepFailure> {
        let u = self.inputs(ctx).map_err(StepFailure::Error)?.inputs();
        let plant = self
            .plant
            .as_mut()
            .ok_or_else(|| StepFailure::Error("not initialised".into()))?;
        plant.advance(&u, h).map_err(StepFailure::Error)?;
        match self.write_outputs(ctx).map_err(StepFailure::Error)? {
            Some(o) if o.status != status::OK => {
                let msg = o.fault_message();
                ctx.warn(&msg);
                Err(StepFailure::Discard(msg))
            }
            _ => Ok(()),
        }
    }
}
