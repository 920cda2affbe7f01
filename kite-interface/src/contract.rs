//! The roles of the system and the variables each must have: the tables of
//! docs/INTERFACE.md as data. A master or a checker (`kitesim check
//! ROLE=PATH`) compares an FMU's modelDescription with [`Role::spec`];
//! `docs/contract.json` is [`contract_json`], for tools outside Rust.

use crate::query::N_QUERY;
use kite_vehicle::CONTROL_NAMES;
use serde::Serialize;

/// A part of the system that an FMU plays.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    Plant,
    Flow,
    Controller,
}

/// FMI 2.0 base type (the XML element name).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
}

/// FMI 2.0 causality (the XML attribute value).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Causality {
    Input,
    Output,
    Parameter,
}

/// One variable a role must have (or, for a controller's inputs, may use).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Var {
    pub name: String,
    #[serde(rename = "type")]
    pub ty: Type,
    pub causality: Causality,
    /// FMI unit of a Real; `None` for the other types.
    pub unit: Option<&'static str>,
    pub description: &'static str,
    /// For an input: the role whose same-named output feeds it.
    pub provided_by: Option<Role>,
    /// False for inputs a role may leave out (a controller uses any subset
    /// of the plant's outputs).
    pub required: bool,
}

/// What one role must provide and may read.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RoleSpec {
    pub role: Role,
    pub model_identifier: &'static str,
    #[serde(rename = "crate")]
    pub crate_name: &'static str,
    pub variables: Vec<Var>,
}

/// `ctrl.<control>`, in [`CONTROL_NAMES`] order.
pub const CTRL_NAMES: [&str; 3] = ["ctrl.aileron", "ctrl.elevator", "ctrl.rudder"];

/// `ctrl.<control>` of control `k` in [`CONTROL_NAMES`] order.
pub fn ctrl_name(k: usize) -> String {
    CTRL_NAMES[k].to_string()
}
/// The winch command.
pub const WINCH_SPEED: &str = "ctrl.winch_speed";
/// Ground axes of `query[i].*` and the flow components of `flow[i].*`.
pub const QUERY_AXES: [&str; 3] = ["x", "y", "z"];
pub const FLOW_COMPONENTS: [&str; 3] = ["u", "v", "w"];

/// `query[i].<axis>`, i = 1..=N_QUERY.
pub fn query_name(i: usize, axis: usize) -> String {
    format!("query[{i}].{}", QUERY_AXES[axis])
}
/// `flow[i].<component>`, i = 1..=N_QUERY.
pub fn flow_name(i: usize, component: usize) -> String {
    format!("flow[{i}].{}", FLOW_COMPONENTS[component])
}

fn real(name: &str, c: Causality, unit: &'static str, d: &'static str) -> Var {
    Var {
        name: name.to_string(),
        ty: Type::Real,
        causality: c,
        unit: Some(unit),
        description: d,
        provided_by: None,
        required: true,
    }
}

fn typed(name: &str, ty: Type, d: &'static str) -> Var {
    Var {
        unit: None,
        ty,
        ..real(name, Causality::Parameter, "", d)
    }
}

fn from(role: Role, required: bool, v: Var) -> Var {
    Var {
        causality: Causality::Input,
        provided_by: Some(role),
        required,
        ..v
    }
}

fn query_points(c: Causality) -> Vec<Var> {
    (1..=N_QUERY)
        .flat_map(|i| {
            (0..3).map(move |k| real(&query_name(i, k), c, "m", "query point, ground frame"))
        })
        .collect()
}

fn flow_at_points(c: Causality) -> Vec<Var> {
    (1..=N_QUERY)
        .flat_map(|i| {
            (0..3).map(move |k| {
                real(
                    &flow_name(i, k),
                    c,
                    "m/s",
                    "flow velocity at the query point, ground frame",
                )
            })
        })
        .collect()
}

/// The controller's commands (outputs of the controller, inputs of the
/// plant).
fn commands(c: Causality) -> Vec<Var> {
    let mut v: Vec<Var> = (0..3)
        .map(|k| real(&ctrl_name(k), c, "rad", "control-surface deflection"))
        .collect();
    v.push(real(
        WINCH_SPEED,
        c,
        "m/s",
        "winch speed command, positive = spool out",
    ));
    v
}

/// The plant's outputs of INTERFACE.md's table (besides the query points).
fn plant_state() -> Vec<Var> {
    use Causality::Output as O;
    let mut v = Vec::new();
    let mut xyz = |names: [&str; 3], unit, d| v.extend(names.map(|n| real(n, O, unit, d)));
    xyz(
        ["kite.x", "kite.y", "kite.z"],
        "m",
        "centre of mass, ground frame",
    );
    xyz(
        ["kite.vx", "kite.vy", "kite.vz"],
        "m/s",
        "velocity of the centre of mass, ground frame",
    );
    xyz(
        ["kite.flow_u", "kite.flow_v", "kite.flow_w"],
        "m/s",
        "flow velocity at the centre of mass, ground frame",
    );
    xyz(
        ["kite.roll", "kite.pitch", "kite.yaw"],
        "rad",
        "attitude (documented sequence)",
    );
    xyz(
        ["kite.p", "kite.q", "kite.r"],
        "rad/s",
        "body angular rates",
    );
    v.extend([
        real(
            "kite.alpha",
            O,
            "rad",
            "angle of attack at the centre of mass",
        ),
        real("kite.beta", O, "rad", "side-slip at the centre of mass"),
        real("kite.speed", O, "m/s", "speed over ground"),
        real(
            "kite.flow_speed",
            O,
            "m/s",
            "flow speed at the centre of mass",
        ),
        real(
            "kite.elevation",
            O,
            "rad",
            "elevation of the bridle seen from the winch, atan2(z, sqrt(x^2 + y^2))",
        ),
        real(
            "kite.azimuth",
            O,
            "rad",
            "azimuth of the bridle seen from the winch, atan2(y, x)",
        ),
        real(
            "kite.depth",
            O,
            "m",
            "depth of the centre of mass below the sea surface",
        ),
        real("tether.length", O, "m", "unspooled tether length"),
        real("tether.tension", O, "N", "tension magnitude at the winch"),
        real(
            "winch.speed",
            O,
            "m/s",
            "actual spool speed, positive = out",
        ),
        real(
            "power",
            O,
            "W",
            "mechanical power at the winch, paper eq. 1",
        ),
    ]);
    v
}

/// The inputs the reference controller reads (a controller may read any
/// subset of the plant's outputs; these are the ones it is wired to by
/// default).
fn controller_inputs() -> Vec<Var> {
    let names = [
        "kite.x",
        "kite.y",
        "kite.z",
        "kite.vx",
        "kite.vy",
        "kite.vz",
        "kite.roll",
        "kite.pitch",
        "kite.yaw",
        "kite.p",
        "kite.q",
        "kite.r",
        "kite.beta",
        "kite.flow_u",
        "kite.flow_v",
        "kite.flow_w",
        "tether.length",
    ];
    plant_state()
        .into_iter()
        .filter(|v| names.contains(&v.name.as_str()))
        .map(|v| from(Role::Plant, false, v))
        .collect()
}

impl Role {
    pub const ALL: [Role; 3] = [Role::Plant, Role::Flow, Role::Controller];

    /// The role's name in INTERFACE.md and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Role::Plant => "plant",
            Role::Flow => "flow",
            Role::Controller => "controller",
        }
    }

    pub fn from_name(name: &str) -> Option<Role> {
        Role::ALL.into_iter().find(|r| r.name() == name)
    }

    /// Everything the contract asks of this role.
    pub fn spec(self) -> RoleSpec {
        use Causality::{Output as O, Parameter as P};
        let (model_identifier, crate_name, variables) = match self {
            Role::Plant => {
                let mut v: Vec<Var> = flow_at_points(O)
                    .into_iter()
                    .map(|x| from(Role::Flow, true, x))
                    .collect();
                v.extend(
                    commands(O)
                        .into_iter()
                        .map(|x| from(Role::Controller, true, x)),
                );
                v.extend(query_points(O));
                v.extend(plant_state());
                v.extend([
                    real("tether.initial_length", P, "m", "unspooled length at t = 0"),
                    real(
                        "init.elevation",
                        P,
                        "rad",
                        "initial kite position on the sphere",
                    ),
                    real(
                        "init.azimuth",
                        P,
                        "rad",
                        "initial kite position on the sphere",
                    ),
                    real("init.speed", P, "m/s", "initial kite speed along the path"),
                ]);
                ("KitePlant", "fmu-kite", v)
            }
            Role::Flow => {
                let mut v: Vec<Var> = query_points(O)
                    .into_iter()
                    .map(|x| from(Role::Plant, true, x))
                    .collect();
                v.extend(flow_at_points(O));
                v.extend(flow_parameters());
                ("OceanFlow", "fmu-flow", v)
            }
            Role::Controller => {
                let mut v = controller_inputs();
                v.extend(commands(O));
                v.extend([
                    real("path.a", P, "1", "Lemniscate of Booth parameters"),
                    real("path.b", P, "1", "Lemniscate of Booth parameters"),
                    real(
                        "path.mean_elevation",
                        P,
                        "rad",
                        "centre of the figure-8 (elevation < 0 below a surface platform)",
                    ),
                    real(
                        "path.mean_azimuth",
                        P,
                        "rad",
                        "centre of the figure-8 (elevation < 0 below a surface platform)",
                    ),
                    real(
                        "spool.mean_length",
                        P,
                        "m",
                        "average tether length setpoint l_T,0",
                    ),
                ]);
                ("KiteController", "fmu-controller", v)
            }
        };
        RoleSpec {
            role: self,
            model_identifier,
            crate_name,
            variables,
        }
    }
}

fn flow_parameters() -> Vec<Var> {
    use Causality::Parameter as P;
    let grid = "inlet-plane grid extent, ground frame";
    vec![
        typed(
            "profile",
            Type::String,
            "built-in profile name (`cnaps`, `adcp`, `constant`) or a path to a profile file",
        ),
        real(
            "profile.time_offset",
            P,
            "s",
            "start time inside the profile data",
        ),
        real(
            "profile.constant_speed",
            P,
            "m/s",
            "speed of the `constant` profile",
        ),
        real(
            "origin_depth",
            P,
            "m",
            "depth of the ground-frame origin below the surface (0 = surface platform)",
        ),
        typed(
            "turbulence.enabled",
            Type::Boolean,
            "high-frequency turbulence on or off",
        ),
        real("turbulence.intensity", P, "1", "T of eq. 7 (0.1 = 10 %)"),
        real("turbulence.f_min", P, "Hz", "frequency range"),
        real("turbulence.f_max", P, "Hz", "frequency range"),
        typed(
            "turbulence.n_frequencies",
            Type::Integer,
            "number of frequency bins",
        ),
        real(
            "turbulence.P",
            P,
            "1",
            "sigma_v/sigma_u and sigma_w/sigma_u",
        ),
        real(
            "turbulence.Q",
            P,
            "1",
            "sigma_v/sigma_u and sigma_w/sigma_u",
        ),
        real("turbulence.coherence_decay", P, "1", "R_c of eq. 9"),
        real("turbulence.y_min", P, "m", grid),
        real("turbulence.y_max", P, "m", grid),
        real("turbulence.z_min", P, "m", grid),
        real("turbulence.z_max", P, "m", grid),
        typed("turbulence.ny", Type::Integer, "grid nodes along y and z"),
        typed("turbulence.nz", Type::Integer, "grid nodes along y and z"),
        typed(
            "turbulence.seed",
            Type::Integer,
            "random seed of the phases",
        ),
    ]
}

/// One variable as an FMU's modelDescription declares it (the XML's
/// vocabulary: `causality="output"`, element `Real`, `unit="m"`).
#[derive(Clone, Debug, PartialEq)]
pub struct Declared<'a> {
    pub name: &'a str,
    pub causality: &'a str,
    pub ty: &'a str,
    pub unit: Option<&'a str>,
}

impl RoleSpec {
    /// Every way `declared` (one FMU's variables) falls short of the role:
    /// a missing required variable, or one with another causality, type or
    /// unit. Empty when the FMU can play the role.
    pub fn check(&self, declared: &[Declared]) -> Vec<String> {
        let mut problems = Vec::new();
        for v in &self.variables {
            let Some(d) = declared.iter().find(|d| d.name == v.name) else {
                if v.required {
                    problems.push(format!("`{}` missing", v.name));
                }
                continue;
            };
            let want = (causality_name(v.causality), type_name(v.ty), v.unit);
            let unit = if v.ty == Type::Real { d.unit } else { None };
            if (d.causality, d.ty, unit) != want {
                problems.push(format!(
                    "`{}` is {} {} [{}], the contract says {} {} [{}]",
                    v.name,
                    d.causality,
                    d.ty,
                    unit.unwrap_or("-"),
                    want.0,
                    want.1,
                    want.2.unwrap_or("-")
                ));
            }
        }
        problems
    }
}

pub fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Parameter => "parameter",
    }
}

pub fn type_name(t: Type) -> &'static str {
    match t {
        Type::Real => "Real",
        Type::Integer => "Integer",
        Type::Boolean => "Boolean",
        Type::String => "String",
    }
}

/// The machine-readable contract, `docs/contract.json`.
pub fn contract_json() -> String {
    #[derive(Serialize)]
    struct Contract {
        n_query: usize,
        controls: [&'static str; 3],
        euler: &'static str,
        roles: Vec<RoleSpec>,
    }
    let c = Contract {
        n_query: N_QUERY,
        controls: CONTROL_NAMES,
        euler: "body to ground R = Rz(yaw) Ry(pitch) Rx(roll); body x aft, y starboard, z up",
        roles: Role::ALL.map(Role::spec).to_vec(),
    };
    let mut s = serde_json::to_string_pretty(&c).unwrap_or_default();
    s.push('\n');
    s
}

impl Role {
    /// The contract's complaints about a model's declarations (what
    /// [`RoleSpec::check`] says of its modelDescription).
    pub fn check_declarations(self, d: &fmi_export::Declarations) -> Vec<String> {
        let declared: Vec<Declared> = d
            .variables()
            .iter()
            .map(|v| Declared {
                name: &v.name,
                causality: v.causality.xml_name(),
                ty: v.kind.xml_name(),
                unit: v.unit.as_deref(),
            })
            .collect();
        self.spec().check(&declared)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn command_names_follow_the_controls() {
        for (k, c) in CONTROL_NAMES.iter().enumerate() {
            assert_eq!(CTRL_NAMES[k], format!("ctrl.{c}"));
        }
    }

    #[test]
    fn check_finds_missing_and_mismatched_variables() {
        let spec = Role::Controller.spec();
        let ok: Vec<Declared> = spec
            .variables
            .iter()
            .filter(|v| v.required)
            .map(|v| Declared {
                name: &v.name,
                causality: causality_name(v.causality),
                ty: type_name(v.ty),
                unit: v.unit,
            })
            .collect();
        assert!(spec.check(&ok).is_empty());
        let mut bad = ok.clone();
        bad.retain(|d| d.name != "ctrl.rudder");
        bad[0].unit = Some("deg");
        let problems = spec.check(&bad);
        assert_eq!(problems.len(), 2, "{problems:?}");
        assert!(problems.iter().any(|p| p.contains("`ctrl.rudder` missing")));
    }
}
