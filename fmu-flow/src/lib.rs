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
pub mod plane;
pub mod profile;
pub mod spectrum;
pub mod turbulence;

use field::{Field, Notes, Scratch};
use fmi_export::{
    Bool, Context, Declarations, DefaultExperiment, Int, Model, ModelInfo, Real, StepFailure, Str,
};
use profile::{Profile, ProfileTable};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// Number of query points (inputs `query[1..=N_QUERY]`, outputs `flow[..]`).
pub const N_QUERY: usize = 32;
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
pub const DEFAULT_N_FREQUENCIES: i32 = 48;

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
    /// The defaults of the FMU with the given turbulence settings
    /// (for tests, benches and examples that do not go through FMI).
    pub fn with_profile(profile: &str) -> Self {
        Params {
            profile: profile.to_string(),
            time_offset: 0.0,
            constant_speed: 1.43,
            keep_direction: false,
            origin_depth: DEFAULT_ORIGIN_DEPTH,
            turbulence: None,
        }
    }
}

/// The paper's turbulence settings with the default grid.
pub fn default_turbulence() -> turbulence::Settings {
    turbulence::Settings {
        intensity: 0.1,
        band: spectrum::Band::new(0.1, 1.0, DEFAULT_N_FREQUENCIES as usize).unwrap(),
        p: 0.1,
        q: 0.1,
        decay: 5.0,
        grid: grid::Grid {
            y: grid::Axis::new("y", -150.0, 150.0, 31).unwrap(),
            z: grid::Axis::new("z", 0.0, 100.0, 11).unwrap(),
        },
        seed: 1,
    }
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

/// The FMU model.
#[derive(Clone, Serialize, Deserialize)]
pub struct OceanFlow {
    query: Vec<[Real; 3]>,
    flow: Vec<[Real; 3]>,
    profile: Str,
    time_offset: Real,
    constant_speed: Real,
    keep_direction: Bool,
    origin_depth: Real,
    enabled: Bool,
    intensity: Real,
    f_min: Real,
    f_max: Real,
    n_frequencies: Int,
    p: Real,
    q: Real,
    decay: Real,
    y_min: Real,
    y_max: Real,
    z_min: Real,
    z_max: Real,
    ny: Int,
    nz: Int,
    seed: Int,
    /// Out-of-range cases already logged (each is logged once).
    logged: Notes,
    /// The field and the parameters it was built from; rebuilt (it depends
    /// only on the parameters) after a state restore.
    #[serde(skip)]
    built: Option<(Params, Arc<Field>)>,
    #[serde(skip)]
    scratch: Scratch,
}

const XYZ: [&str; 3] = ["x", "y", "z"];
const UVW: [&str; 3] = ["u", "v", "w"];

impl OceanFlow {
    fn params(&self, ctx: &Context) -> Result<Params, String> {
        let v = &ctx.v;
        let count = |h: Int, name: &str| -> Result<usize, String> {
            usize::try_from(v[h]).map_err(|_| format!("{name} = {} must be positive", v[h]))
        };
        let turbulence = if v[self.enabled] {
            Some(turbulence::Settings {
                intensity: v[self.intensity],
                band: spectrum::Band::new(
                    v[self.f_min],
                    v[self.f_max],
                    count(self.n_frequencies, "turbulence.n_frequencies")?,
                )?,
                p: v[self.p],
                q: v[self.q],
                decay: v[self.decay],
                grid: grid::Grid {
                    y: grid::Axis::new(
                        "y",
                        v[self.y_min],
                        v[self.y_max],
                        count(self.ny, "turbulence.ny")?,
                    )?,
                    z: grid::Axis::new(
                        "z",
                        v[self.z_min],
                        v[self.z_max],
                        count(self.nz, "turbulence.nz")?,
                    )?,
                },
                seed: v[self.seed],
            })
        } else {
            None
        };
        Ok(Params {
            profile: v.string(self.profile).to_string(),
            time_offset: v[self.time_offset],
            constant_speed: v[self.constant_speed],
            keep_direction: v[self.keep_direction],
            origin_depth: v[self.origin_depth],
            turbulence,
        })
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
        let mut points = [[0.0; 3]; N_QUERY];
        for (p, q) in points.iter_mut().zip(&self.query) {
            *p = [ctx.v[q[0]], ctx.v[q[1]], ctx.v[q[2]]];
        }
        let mut out = [[0.0; 3]; N_QUERY];
        let notes = field.evaluate(t, &points, &mut out, &mut self.scratch)?;
        for (h, o) in self.flow.iter().zip(&out) {
            for c in 0..3 {
                ctx.v[h[c]] = o[c];
            }
        }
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
        let query: Vec<[Real; 3]> = (1..=N_QUERY)
            .map(|i| {
                XYZ.map(|c| {
                    d.real(&format!("query[{i}].{c}"))
                        .input(0.0)
                        .unit("m")
                        .description(&format!(
                            "query point {i}, ground-frame {c} (origin at the winch, x downstream, z up)"
                        ))
                        .build()
                })
            })
            .collect();
        let flow = query
            .iter()
            .enumerate()
            .map(|(i, q)| {
                UVW.map(|c| {
                    d.real(&format!("flow[{}].{c}", i + 1))
                        .output()
                        .unit("m/s")
                        .description(&format!(
                            "flow velocity at query point {}, ground-frame {} component",
                            i + 1,
                            XYZ[UVW.iter().position(|x| *x == c).unwrap()]
                        ))
                        .depends_on(&[&q[0], &q[1], &q[2]])
                        .build()
                })
            })
            .collect();
        let real = |d: &mut Declarations, name: &str, start: f64, unit: &str, desc: &str| {
            let b = d.real(name).parameter(start).description(desc);
            if unit.is_empty() {
                b.build()
            } else {
                b.unit(unit).build()
            }
        };
        OceanFlow {
            query,
            flow,
            profile: d.string("profile").parameter("constant").description(
                "low-frequency profile: `cnaps` (real CNAPS hindcast off Cape Hatteras, 2014), `adcp` \
                 (SYNTHETIC ADCP-like seabed record, see documentation), `constant`, or the path of a \
                 profile file (CSV time_s,depth_m,u_mps,v_mps; see documentation)").build(),
            time_offset: real(d, "profile.time_offset", 0.0, "s",
                "record time of simulation time 0 (seconds since the start of the profile data)"),
            constant_speed: d.real("profile.constant_speed").parameter(1.43).unit("m/s").min(0.0)
                .description("speed of the `constant` profile, along +x").build(),
            keep_direction: d.boolean("profile.keep_direction").parameter(false).description(
                "false: the whole horizontal speed of the profile data points along +x (the paper's \
                 authors' choice); true: the file's u_mps/v_mps become ground x/y").build(),
            origin_depth: d.real("origin_depth").parameter(DEFAULT_ORIGIN_DEPTH).unit("m").min(0.0)
                .description("depth of the ground-frame origin (winch) below the surface; the depth \
                 of a point is origin_depth - z (0 = surface platform; default: seabed in 200 m of \
                 water; with the constant profile it only locates the surface)").build(),
            enabled: d.boolean("turbulence.enabled").parameter(false)
                .description("high-frequency turbulence (eq. 3-13) on or off").build(),
            intensity: d.real("turbulence.intensity").parameter(0.1).unit("1").min(0.0).description(
                "T of eq. 7-8: sqrt(sigma_u^2 + sigma_v^2 + sigma_w^2) / U").build(),
            f_min: d.real("turbulence.f_min").parameter(0.1).unit("Hz").min(0.0)
                .description("lowest frequency of the turbulence band").build(),
            f_max: d.real("turbulence.f_max").parameter(1.0).unit("Hz").min(0.0)
                .description("highest frequency of the turbulence band").build(),
            n_frequencies: d.integer("turbulence.n_frequencies").parameter(DEFAULT_N_FREQUENCIES)
                .min(1).max(1_000_000).description(
                "number of equal frequency bins (one spectral line at each midpoint; 4 = the authors' \
                 setting)").build(),
            p: d.real("turbulence.P").parameter(0.1).unit("1").min(0.0)
                .description("sigma_v / sigma_u (eq. 8)").build(),
            q: d.real("turbulence.Q").parameter(0.1).unit("1").min(0.0)
                .description("sigma_w / sigma_u (eq. 8)").build(),
            decay: d.real("turbulence.coherence_decay").parameter(5.0).unit("1").min(0.0)
                .description("coherence decay constant R_c of eq. 9").build(),
            y_min: real(d, "turbulence.y_min", -150.0, "m", "inlet-plane grid: lowest ground y"),
            y_max: real(d, "turbulence.y_max", 150.0, "m", "inlet-plane grid: highest ground y"),
            z_min: real(d, "turbulence.z_min", 0.0, "m", "inlet-plane grid: lowest ground z"),
            z_max: real(d, "turbulence.z_max", 100.0, "m", "inlet-plane grid: highest ground z"),
            ny: d.integer("turbulence.ny").parameter(31).min(1).max(turbulence::MAX_AXIS_NODES)
                .description("grid nodes along y").build(),
            nz: d.integer("turbulence.nz").parameter(11).min(1).max(turbulence::MAX_AXIS_NODES)
                .description("grid nodes along z").build(),
            seed: d.integer("turbulence.seed").parameter(1)
                .description("seed of the random phases (ChaCha20)").build(),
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
