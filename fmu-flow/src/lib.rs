//! # OceanFlow: the ocean current seen by the kite (paper section 3, eq. 2-13)
//!
//! An FMI 2.0 Co-Simulation FMU that takes [`N_QUERY`] query points
//! `query[i].x/y/z` (m, ground frame: origin at the winch, x downstream, z
//! up) and outputs the flow velocity there, `flow[i].u/v/w` (m/s, ground
//! frame), at the current time. The flow is the low-frequency profile
//! ([`profile`]) plus, optionally, the spectral turbulence of eq. 3-13
//! ([`spectrum`], [`coherence`], [`grid`], [`turbulence`]), combined as in
//! eq. 2 ([`field`]).
//!
//! The field at time t is a pure function of the parameters, t and the query
//! point: nothing is integrated, so every master and every step size sees the
//! same flow, to the last bit for the same seed.
//!
//! Built-in profiles (files in the FMU's `resources/`): `cnaps` (the real
//! CNAPS hindcast, [`CNAPS_FILE`]), `adcp` (a SYNTHETIC ADCP-like record,
//! [`ADCP_FILE`], made by [`adcp`]), `constant`; any other value of
//! `profile` is the path of a profile file in the format of [`profile`].

pub mod adcp;
pub mod coherence;
pub mod field;
pub mod grid;
pub mod params;
pub mod profile;
pub mod spectrum;
pub mod turbulence;

use field::{Field, Notes, Scratch};
use fmi_export::{
    Block, Context, Declarations, DefaultExperiment, Model, ModelInfo, StepFailure, Variables,
};
use kite_interface::contract::{flow_name, query_name};
use kite_interface::{QueryCoordinates, QueryFlow};
use params::FlowParams;
use profile::{Profile, ProfileTable};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// Number of query points (inputs `query[1..=N_QUERY]`, outputs `flow[..]`).
pub use kite_interface::N_QUERY;
/// Default communication step of the FMU's DefaultExperiment, s.
pub const DEFAULT_STEP: f64 = 0.01;
/// Resource file of the built-in `cnaps` profile.
pub const CNAPS_FILE: &str = "cnaps_hatteras_2014.csv";
/// Resource file of the built-in `adcp` profile (synthetic).
pub const ADCP_FILE: &str = "adcp_synthetic_hatteras.csv";
/// Default depth of the winch below the surface: a seabed deployment in
/// 200 m of water (the depth of the synthetic ADCP site and the deepest
/// CNAPS level).
pub const DEFAULT_ORIGIN_DEPTH: f64 = 200.0;
/// Default number of spectral lines over 0.1-1 Hz (see the crate docs for
/// the choice).
pub const DEFAULT_N_FREQUENCIES: usize = 48;

/// Every parameter of the flow, read from the FMU's variables.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// `cnaps`, `adcp`, `constant` or a file path.
    pub profile: String,
    pub time_offset: f64,
    pub constant_speed: f64,
    pub keep_direction: bool,
    pub origin_depth: f64,
    /// `None` when `turbulence.enabled` is false.
    pub turbulence: Option<turbulence::Settings>,
}

impl Params {
    /// The FMU's defaults with the given profile and no turbulence
    /// (for tests, benches and examples that do not go through FMI).
    pub fn with_profile(profile: &str) -> Self {
        Params {
            profile: profile.to_string(),
            turbulence: None,
            ..FlowParams::default()
                .params()
                .expect("the defaults are valid")
        }
    }
}

/// The FMU's default turbulence settings.
pub fn default_turbulence() -> turbulence::Settings {
    params::TurbulenceParams::default()
        .settings()
        .expect("the defaults are valid")
}

/// Load the profile that `p.profile` names; built-ins come from `resources`.
pub fn load_profile(p: &Params, resources: Option<&Path>) -> Result<Profile, String> {
    let builtin = |file: &str| {
        match resources {
        Some(dir) => Ok(dir.join(file)),
        None => Err(format!(
            "profile `{}` needs the FMU's resources folder but the master gave no fmuResourceLocation",
            p.profile
        )),
    }
    };
    let path = match p.profile.as_str() {
        "constant" => return Ok(Profile::Constant(p.constant_speed)),
        "" => return Err("profile is empty: use cnaps, adcp, constant or a file path".into()),
        "cnaps" => builtin(CNAPS_FILE)?,
        "adcp" => builtin(ADCP_FILE)?,
        file => Path::new(file).to_path_buf(),
    };
    Ok(Profile::Table(ProfileTable::read(&path, p.keep_direction)?))
}

/// Build the flow field of `p` (profile plus generated turbulence).
pub fn build_field(p: &Params, resources: Option<&Path>) -> Result<Field, String> {
    let profile = load_profile(p, resources)?;
    let mut field = Field {
        profile,
        origin_depth: p.origin_depth,
        time_offset: p.time_offset,
        turbulence: None,
    };
    field
        .check_time(0.0)
        .map_err(|e| format!("profile.time_offset: {e}"))?;
    if let Some(s) = &p.turbulence {
        turbulence::check_budget(s)?;
        let z = (0..s.grid.len()).map(|j| s.grid.node(j).1);
        let u_ref = Field::node_speeds(&field.profile, p.origin_depth, p.time_offset, z)?;
        field.turbulence = Some(turbulence::Turbulence::new(s, &u_ref)?);
    }
    Ok(field)
}

/// The inputs: `query[1..=N_QUERY]`.
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct Inputs {
    #[var(nested, prefix = "query", indexed)]
    pub query: [QueryCoordinates; N_QUERY],
}

/// The outputs: `flow[i]` at `query[i]`.
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct Outputs {
    #[var(nested, prefix = "flow", indexed)]
    pub flow: [QueryFlow; N_QUERY],
}

/// Where the variables sit: the same for every instance, so not part of
/// the FMU state (rebuilt by declaring again after a state is restored).
#[derive(Clone)]
struct Vars {
    inputs: Block<Inputs>,
    outputs: Block<Outputs>,
    params: Block<FlowParams>,
}

impl Vars {
    fn declare(d: &mut Declarations) -> Vars {
        let inputs = Block::inputs(d);
        let outputs = Block::outputs(d, &[]);
        // The flow at a point depends on that point only.
        for i in 1..=N_QUERY {
            let q: Vec<u32> = (0..3).map(|k| d.vr_of(&query_name(i, k))).collect();
            for k in 0..3 {
                d.set_dependencies(d.vr_of(&flow_name(i, k)), &q);
            }
        }
        let params = Block::declare(d);
        Vars {
            inputs,
            outputs,
            params,
        }
    }

    fn rebuild() -> Vars {
        Vars::declare(&mut Declarations::new())
    }
}

/// The FMU model.
#[derive(Clone, Serialize, Deserialize)]
pub struct OceanFlow {
    #[serde(skip, default = "Vars::rebuild")]
    vars: Vars,
    /// Out-of-range cases already logged (each is logged once).
    logged: Notes,
    /// The field and the parameters it was built from; rebuilt (it depends
    /// only on the parameters) after a state restore.
    #[serde(skip)]
    built: Option<(Params, Arc<Field>)>,
    #[serde(skip)]
    scratch: Scratch,
}

impl OceanFlow {
    fn params(&self, ctx: &Context) -> Result<Params, String> {
        self.vars.params.read(ctx.v)?.params()
    }

    /// The field for the current parameters, built only when they changed.
    fn field(&mut self, ctx: &Context) -> Result<Arc<Field>, String> {
        let p = self.params(ctx)?;
        if let Some((built_from, f)) = &self.built {
            if *built_from == p {
                return Ok(f.clone());
            }
        }
        let f = Arc::new(build_field(&p, ctx.resources())?);
        if let Some(s) = &p.turbulence {
            ctx.info(&format!(
                "turbulence generated: {} x {} nodes, {} lines from {} to {} Hz, seed {}",
                s.grid.y.n, s.grid.z.n, s.band.n, s.band.f_min, s.band.f_max, s.seed
            ));
        }
        self.built = Some((p, f.clone()));
        Ok(f)
    }

    /// The field built at initialisation (or rebuilt after a state was
    /// deserialised). Every parameter is fixed, so after initialisation the
    /// parameters cannot differ from the ones it was built from.
    fn current_field(&mut self, ctx: &Context) -> Result<Arc<Field>, String> {
        match &self.built {
            Some((_, f)) => Ok(f.clone()),
            None => self.field(ctx),
        }
    }

    /// Write `flow[i]` at time `t` for the current `query[i]`.
    fn write_outputs(&mut self, ctx: &mut Context, t: f64) -> Result<(), String> {
        let field = self.current_field(ctx)?;
        let inputs = self.vars.inputs.read(ctx.v)?;
        let points = inputs.query.map(|q| [q.x, q.y, q.z]);
        let mut out = [[0.0; 3]; N_QUERY];
        let notes = field.evaluate(t, &points, &mut out, &mut self.scratch)?;
        let flow = out.map(|[u, v, w]| QueryFlow { u, v, w });
        self.vars.outputs.write(ctx.v, &Outputs { flow });
        self.log_new_notes(ctx, &field, &points, notes);
        Ok(())
    }

    /// Log each kind of out-of-range point the first time it occurs.
    fn log_new_notes(&mut self, ctx: &Context, field: &Field, points: &[[f64; 3]], n: Notes) {
        let old = self.logged;
        let first = |pred: &dyn Fn(&[f64; 3]) -> bool| {
            points.iter().position(pred).map_or(String::new(), |i| {
                let p = points[i];
                format!("query[{}] at ({}, {}, {}) m", i + 1, p[0], p[1], p[2])
            })
        };
        let depth = |p: &[f64; 3]| field.origin_depth - p[2];
        if n.above_surface && !old.above_surface {
            ctx.warn(&format!(
                "{} is above the sea surface (z > origin_depth = {} m): it gets the flow of the \
                 shallowest data; logged once",
                first(&|p| depth(p) < 0.0),
                field.origin_depth
            ));
        }
        if n.above_data && !old.above_data {
            ctx.warn(&format!(
                "a query point at depth {} m is shallower than the shallowest valid datum of the \
                 profile: it gets that datum's value (held, not extrapolated); logged once",
                points.iter().map(depth).fold(f64::INFINITY, f64::min)
            ));
        }
        if n.below_data && !old.below_data {
            ctx.warn(&format!(
                "a query point at depth {} m is deeper than the deepest datum of the profile: it \
                 gets the deepest value (held, not extrapolated); logged once",
                points.iter().map(depth).fold(f64::NEG_INFINITY, f64::max)
            ));
        }
        if n.outside_grid && !old.outside_grid {
            if let Some(turb) = &field.turbulence {
                ctx.warn(&format!(
                    "{} is outside the turbulence grid: it gets the turbulence of the nearest \
                     point of the grid's edge; logged once",
                    first(&|p| turb.grid.cell(p[1], p[2]).outside)
                ));
            }
        }
        self.logged = Notes {
            above_surface: old.above_surface | n.above_surface,
            above_data: old.above_data | n.above_data,
            below_data: old.below_data | n.below_data,
            outside_grid: old.outside_grid | n.outside_grid,
        };
    }
}

impl Model for OceanFlow {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "OceanFlow",
            model_identifier: "OceanFlow",
            description: "Ocean current at the kite's query points: low-frequency profile (CNAPS, \
                          synthetic ADCP, constant or a file) plus the spectral turbulence of eq. 3-13",
            author: "ocean-kite FMU developers",
            version: env!("CARGO_PKG_VERSION"),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 600.0,
                tolerance: 1e-6,
                step_size: DEFAULT_STEP,
            },
            documentation: include_str!("../doc/OceanFlow.html"),
            // data/README.md travels along as resources/README.md: the provenance.
            resources: &["data/flow/cnaps_hatteras_2014.csv", "data/flow/adcp_synthetic_hatteras.csv", "data/README.md"],
        }
    }

    fn new(d: &mut Declarations) -> Self {
        OceanFlow {
            vars: Vars::declare(d),
            logged: Notes::default(),
            built: None,
            scratch: Scratch::default(),
        }
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        self.logged = Notes::default();
        let field = self.field(ctx)?;
        let start = ctx.time;
        field
            .check_time(start)
            .map_err(|e| format!("start time: {e}"))?;
        if let Some(stop) = ctx.stop_time {
            field
                .check_time(stop)
                .map_err(|e| format!("stop time: {e}"))?;
        }
        self.write_outputs(ctx, start)
    }

    fn update_outputs(&mut self, ctx: &mut Context) -> Result<(), String> {
        let t = ctx.time;
        self.write_outputs(ctx, t)
    }

    /// Nothing is integrated: the step only checks that `t + h` lies inside
    /// the profile data and leaves the outputs to `update_outputs`, which
    /// the layer calls at `t + h` when they are read, i.e. once per
    /// communication point, after the master has set the new query points.
    fn do_step(&mut self, ctx: &mut Context, t: f64, h: f64) -> Result<(), StepFailure> {
        let field = self.current_field(ctx).map_err(StepFailure::Error)?;
        field.check_time(t + h).map_err(StepFailure::Error)?;
        ctx.defer_outputs();
        Ok(())
    }
}

fmi_export::export_fmu!(OceanFlow);
