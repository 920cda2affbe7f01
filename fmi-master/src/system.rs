//! Wiring FMUs by the name rule of INTERFACE.md and checking the interface.
//!
//! Every input of one FMU is fed by the one output of another FMU with
//! exactly the same name. Checked here, each failure naming the variables:
//! an input no other FMU outputs, an output name offered by two FMUs, a
//! connection whose base types or two declared units differ, and an
//! algebraic loop (a cycle through direct-feedthrough outputs, which a
//! fixed-step master cannot resolve without iteration). A connection with
//! a unit on one side only is accepted (FMI 2.0 does not require units)
//! and reported in [`Schedule::warnings`], one line per pair of FMUs.
//!
//! The result is a [`Schedule`]: the order in which outputs are read and
//! inputs are written at every communication point so that each input gets
//! the output value of the same instant, feedthrough included (see
//! `master.rs` for why).

use crate::md::{ModelDescription, VarType};
use std::collections::HashMap;

/// Where a value lives: member (FMU) index and variable index in its
/// modelDescription.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct VarRef {
    pub member: usize,
    pub var: usize,
}

#[derive(Clone, Debug)]
pub struct Connection {
    pub from: VarRef,
    pub to: VarRef,
    pub ty: VarType,
}

/// One batch of fmi2Get or fmi2Set calls on one member.
#[derive(Clone, Debug)]
pub enum Stage {
    /// Read these outputs (variable indices) of `member`.
    Get { member: usize, vars: Vec<usize> },
    /// Write these connections (indices into `Schedule::connections`), all
    /// into inputs of `member`.
    Set {
        member: usize,
        connections: Vec<usize>,
    },
}

#[derive(Clone, Debug)]
pub struct Schedule {
    pub connections: Vec<Connection>,
    pub stages: Vec<Stage>,
    /// What was accepted but deserves a look (connections with a unit on
    /// one side only), one line per pair of FMUs.
    pub warnings: Vec<String>,
}

/// Wire `members` (role name, modelDescription) by the name rule.
pub fn wire(members: &[(&str, &ModelDescription)]) -> Result<Schedule, String> {
    let mut offered: HashMap<&str, VarRef> = HashMap::new();
    for (m, (role, md)) in members.iter().enumerate() {
        for (var, v) in md.outputs() {
            if let Some(prev) = offered.insert(&v.name, VarRef { member: m, var }) {
                let other = members[prev.member].0;
                return Err(if other == *role {
                    format!("output `{}` is declared twice by {role}", v.name)
                } else {
                    format!(
                        "output `{}` is offered twice: by {other} and by {role}",
                        v.name
                    )
                });
            }
        }
    }
    let mut connections = Vec::new();
    let mut errors = Vec::new();
    // (source member, destination member) -> the inputs concerned.
    let mut unitless: std::collections::BTreeMap<(usize, usize), Vec<&str>> = Default::default();
    for (m, (role, md)) in members.iter().enumerate() {
        for (var, v) in md.inputs() {
            let Some(&from) = offered.get(v.name.as_str()).filter(|f| f.member != m) else {
                errors.push(format!(
                    "input `{}` of {role} is not connected: no other FMU outputs that name",
                    v.name
                ));
                continue;
            };
            let (src_role, src_md) = members[from.member];
            let src = &src_md.variables[from.var];
            if src.ty.family() != v.ty.family() {
                errors.push(format!(
                    "type mismatch: output `{}` of {src_role} is {}, input `{}` of {role} is {}",
                    src.name,
                    src.ty.name(),
                    v.name,
                    v.ty.name()
                ));
            } else if src.unit != v.unit && (src.unit.is_empty() || v.unit.is_empty()) {
                unitless
                    .entry((from.member, m))
                    .or_default()
                    .push(v.name.as_str());
                connections.push(Connection {
                    from,
                    to: VarRef { member: m, var },
                    ty: v.ty.family(),
                });
            } else if src.unit != v.unit {
                let show = |u: &str| {
                    if u.is_empty() {
                        "no unit".to_string()
                    } else {
                        format!("unit \"{u}\"")
                    }
                };
                errors.push(format!(
                    "unit mismatch: output `{}` of {src_role} has {}, input `{}` of {role} has {}",
                    src.name,
                    show(&src.unit),
                    v.name,
                    show(&v.unit)
                ));
            } else {
                connections.push(Connection {
                    from,
                    to: VarRef { member: m, var },
                    ty: v.ty.family(),
                });
            }
        }
    }
    if !errors.is_empty() {
        return Err(errors.join("; "));
    }
    let stages = schedule(members, &connections)?;
    let warnings = unitless
        .into_iter()
        .map(|((from, to), names)| unit_warning(members[from].0, members[to].0, &names))
        .collect();
    Ok(Schedule {
        connections,
        stages,
        warnings,
    })
}

/// How many names a warning lists before "and N more".
const LISTED: usize = 4;

/// The one line for the connections from `from` into `to` with a unit on
/// one side only.
fn unit_warning(from: &str, to: &str, names: &[&str]) -> String {
    let mut list = names
        .iter()
        .take(LISTED)
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ");
    if names.len() > LISTED {
        list += &format!(" and {} more", names.len() - LISTED);
    }
    let n = names.len();
    let s = if n == 1 { "" } else { "s" };
    format!(
        "{n} connection{s} from {from} to {to} with a unit on one side only, accepted (FMI 2.0 does not require units): {list}"
    )
}

/// Feedthrough depth of every output and input: an output that depends on
/// no input has level 0; an input has its source's level + 1; an output has
/// the highest level of the inputs it depends on.
struct Levels<'a> {
    members: &'a [(&'a str, &'a ModelDescription)],
    source: HashMap<VarRef, VarRef>,
    level: HashMap<VarRef, usize>,
    /// DFS path, for naming an algebraic loop.
    path: Vec<VarRef>,
}

impl Levels<'_> {
    fn name(&self, r: VarRef) -> String {
        let (role, md) = self.members[r.member];
        format!("{role}.{}", md.variables[r.var].name)
    }

    fn of(&mut self, r: VarRef) -> Result<usize, String> {
        if let Some(&l) = self.level.get(&r) {
            return Ok(l);
        }
        if let Some(i) = self.path.iter().position(|&p| p == r) {
            let mut names: Vec<String> = self.path[i..].iter().map(|&p| self.name(p)).collect();
            names.push(self.name(r));
            return Err(format!(
                "algebraic loop through direct feedthrough: {}",
                names.join(" -> ")
            ));
        }
        self.path.push(r);
        let md = self.members[r.member].1;
        let l = if let Some(&src) = self.source.get(&r) {
            self.of(src)? + 1
        } else {
            let mut l = 0;
            for (inp, _) in md.inputs() {
                if md.feeds_through(r.var, inp) {
                    l = l.max(self.of(VarRef {
                        member: r.member,
                        var: inp,
                    })?);
                }
            }
            l
        };
        self.path.pop();
        self.level.insert(r, l);
        Ok(l)
    }
}

fn schedule(
    members: &[(&str, &ModelDescription)],
    connections: &[Connection],
) -> Result<Vec<Stage>, String> {
    let mut lv = Levels {
        members,
        source: connections.iter().map(|c| (c.to, c.from)).collect(),
        level: HashMap::new(),
        path: Vec::new(),
    };
    let mut out_levels = Vec::new();
    for (m, (_, md)) in members.iter().enumerate() {
        for (var, _) in md.outputs() {
            out_levels.push((lv.of(VarRef { member: m, var })?, m, var));
        }
    }
    let in_levels: Vec<(usize, usize)> = connections
        .iter()
        .enumerate()
        .map(|(i, c)| Ok((lv.of(c.to)?, i)))
        .collect::<Result<_, String>>()?;
    let max = out_levels.iter().map(|o| o.0).max().unwrap_or(0);
    let mut stages = Vec::new();
    for l in 0..=max {
        for m in 0..members.len() {
            let vars: Vec<usize> = out_levels
                .iter()
                .filter(|o| o.0 == l && o.1 == m)
                .map(|o| o.2)
                .collect();
            if !vars.is_empty() {
                stages.push(Stage::Get { member: m, vars });
            }
        }
        for m in 0..members.len() {
            let conns: Vec<usize> = in_levels
                .iter()
                .filter(|&&(il, c)| il == l + 1 && connections[c].to.member == m)
                .map(|&(_, c)| c)
                .collect();
            if !conns.is_empty() {
                stages.push(Stage::Set {
                    member: m,
                    connections: conns,
                });
            }
        }
    }
    Ok(stages)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::md;

    /// A modelDescription with the given (name, causality, type, unit,
    /// dependencies) variables.
    pub(crate) fn fake(
        id: &str,
        vars: &[(&str, &str, &str, &str, Option<&str>)],
    ) -> ModelDescription {
        let mut s = format!(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="{id}" guid="g"><CoSimulation modelIdentifier="{id}"/><ModelVariables>"#
        );
        for (i, (n, c, t, u, _)) in vars.iter().enumerate() {
            s += &format!(
                r#"<ScalarVariable name="{n}" valueReference="{i}" causality="{c}"><{t} unit="{u}"/></ScalarVariable>"#
            );
        }
        s += "</ModelVariables><ModelStructure><Outputs>";
        for (i, (_, c, _, _, d)) in vars.iter().enumerate() {
            if *c == "output" {
                match d {
                    Some(d) => s += &format!(r#"<Unknown index="{}" dependencies="{d}"/>"#, i + 1),
                    None => s += &format!(r#"<Unknown index="{}"/>"#, i + 1),
                }
            }
        }
        s += "</Outputs></ModelStructure></fmiModelDescription>";
        md::parse(&s).unwrap()
    }

    fn body() -> ModelDescription {
        // q depends on state only; speed feeds through from field (index 1).
        fake(
            "P",
            &[
                ("field", "input", "Real", "m/s", None),
                ("ctrl", "input", "Real", "rad", None),
                ("q", "output", "Real", "m", Some("")),
                ("speed", "output", "Real", "m/s", Some("1")),
            ],
        )
    }

    fn source() -> ModelDescription {
        fake(
            "F",
            &[
                ("q", "input", "Real", "m", None),
                ("field", "output", "Real", "m/s", Some("1")),
            ],
        )
    }

    fn pilot() -> ModelDescription {
        fake(
            "C",
            &[
                ("speed", "input", "Real", "m/s", None),
                ("ctrl", "output", "Real", "rad", Some("1")),
            ],
        )
    }

    #[test]
    fn feedthrough_is_resolved_in_dependency_order() {
        let (p, f, c) = (body(), source(), pilot());
        let s = wire(&[("body", &p), ("source", &f), ("pilot", &c)]).unwrap();
        assert_eq!(s.connections.len(), 4);
        assert!(s.warnings.is_empty(), "{:?}", s.warnings);
        let order: Vec<String> = s
            .stages
            .iter()
            .map(|st| match st {
                Stage::Get { member, vars } => format!("get{member}:{vars:?}"),
                Stage::Set {
                    member,
                    connections,
                } => format!("set{member}:{}", connections.len()),
            })
            .collect();
        // q (level 0) -> source.q (1) -> source.field (1) -> body.field (2) ->
        // body.speed (2) -> pilot.speed (3) -> ctrl (3) -> body.ctrl (4)
        assert_eq!(
            order,
            [
                "get0:[2]", "set1:1", "get1:[1]", "set0:1", "get0:[3]", "set2:1", "get2:[1]",
                "set0:1"
            ]
        );
    }

    #[test]
    fn interface_errors_name_the_variables() {
        let p = body();
        let f = source();
        let e = wire(&[("body", &p), ("source", &f)]).unwrap_err();
        assert!(e.contains("input `ctrl` of body is not connected"), "{e}");
        let twice = fake("G", &[("field", "output", "Real", "m/s", Some(""))]);
        let e = wire(&[("body", &p), ("source", &f), ("gust", &twice)]).unwrap_err();
        assert_eq!(e, "output `field` is offered twice: by source and by gust");
        let c_deg = fake(
            "C",
            &[
                ("speed", "input", "Real", "m/s", None),
                ("ctrl", "output", "Real", "deg", Some("")),
            ],
        );
        let e = wire(&[("body", &p), ("source", &f), ("pilot", &c_deg)]).unwrap_err();
        assert!(e.contains(r#"unit mismatch: output `ctrl` of pilot has unit "deg", input `ctrl` of body has unit "rad""#), "{e}");
        let c_none = fake(
            "C",
            &[
                ("speed", "input", "Real", "", None),
                ("ctrl", "output", "Real", "", Some("")),
            ],
        );
        let s = wire(&[("body", &p), ("source", &f), ("pilot", &c_none)]).unwrap();
        assert_eq!(s.connections.len(), 4);
        assert_eq!(
            s.warnings,
            [
                "1 connection from body to pilot with a unit on one side only, accepted (FMI 2.0 does not require units): `speed`",
                "1 connection from pilot to body with a unit on one side only, accepted (FMI 2.0 does not require units): `ctrl`",
            ]
        );
        let c_int = fake(
            "C",
            &[
                ("speed", "input", "Real", "m/s", None),
                ("ctrl", "output", "Integer", "", Some("")),
            ],
        );
        let e = wire(&[("body", &p), ("source", &f), ("pilot", &c_int)]).unwrap_err();
        assert!(
            e.contains(
                "type mismatch: output `ctrl` of pilot is Integer, input `ctrl` of body is Real"
            ),
            "{e}"
        );
    }

    #[test]
    fn unitless_connections_are_one_line_per_pair() {
        let names = ["a", "b", "c", "d", "e", "f"];
        assert_eq!(
            unit_warning("plant", "controller", &names),
            "6 connections from plant to controller with a unit on one side only, accepted (FMI 2.0 does not require units): `a`, `b`, `c`, `d` and 2 more"
        );
    }

    #[test]
    fn algebraic_loops_are_named() {
        // The body's q feeding through from the field closes q -> field -> q.
        let p = fake(
            "P",
            &[
                ("field", "input", "Real", "m/s", None),
                ("q", "output", "Real", "m", None),
            ],
        );
        let f = source();
        let e = wire(&[("body", &p), ("source", &f)]).unwrap_err();
        assert!(e.starts_with("algebraic loop through direct feedthrough: body.q -> body.field -> source.field -> source.q -> body.q"), "{e}");
    }
}
