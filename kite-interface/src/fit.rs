//! Can an FMU fill a role of the standard system? [`fit`] compares one
//! FMU's declarations with its role's [`RoleSpec`] and with what the FMUs
//! of the other roles offer, and says every way it falls short, one
//! [`Problem`] each: an error where the system cannot run (or would run
//! wrong), a warning where it runs but deserves a look. `kitesim check
//! ROLE=PATH` prints them.

use crate::contract::{Causality, Declared, Role, RoleSpec, Type};

/// How bad a [`Problem`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// The FMU cannot fill the role.
    Error,
    /// It can; something deserves a look.
    Warning,
}

/// One way an FMU falls short of its role, in a sentence.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    pub severity: Severity,
    pub text: String,
}

/// One FMU as its modelDescription declares it.
#[derive(Clone, Debug, Default)]
pub struct Candidate<'a> {
    pub variables: Vec<Declared<'a>>,
    /// Per variable, in the same order: for an output, the indices (into
    /// `variables`) of the inputs it depends on directly
    /// (ModelStructure/Outputs); `None` = not declared, which FMI 2.0
    /// defines as every input.
    pub dependencies: Vec<Option<Vec<usize>>>,
    /// DefaultExperiment stepSize.
    pub default_step: Option<f64>,
    /// The modelDescription's generationTool ("" when none).
    pub generation_tool: &'a str,
}

impl Candidate<'_> {
    fn find(&self, name: &str) -> Option<&Declared<'_>> {
        self.variables.iter().find(|d| d.name == name)
    }

    fn outputs(&self) -> impl Iterator<Item = (usize, &Declared<'_>)> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, d)| d.causality == "output")
    }
}

/// How the stock controller declares its commands' dependencies, and what
/// a pythonfmu controller can do (pythonfmu 0.7 writes no `dependencies`
/// attribute, which means every input, and has no way to declare them).
const FEEDTHROUGH_FIX: &str = "fix: compute the commands from the inputs of the same instant and declare that they depend on them; \
in Rust (fmi-export) declare the outputs with `Block::outputs(d, &inputs.vrs().collect::<Vec<_>>())` and compute them in `Model::update_outputs`, as fmu-controller/src/vars.rs does; \
in pythonfmu compute them in the getters (`Real(\"ctrl.aileron\", causality=Fmi2Causality.output, getter=...)`) and remove `dependencies=\"\"` from modelDescription.xml (pythonfmu 0.7 writes none: every input)";

/// Every way `fmu` falls short of `role` in a system with `others` (the
/// FMUs of the other roles).
pub fn fit(role: Role, fmu: &Candidate, others: &[(Role, &Candidate)]) -> Vec<Problem> {
    let spec = role.spec();
    let mut out = Vec::new();
    let mut unitless = Vec::new();
    contract_variables(&spec, fmu, &mut out, &mut unitless);
    inputs_fed(role, fmu, others, &mut out);
    outputs_unique(fmu, others, &mut out);
    other_unitless(&spec, fmu, &mut unitless);
    if !unitless.is_empty() {
        out.push(warning(format!(
            "{} Real{} declare no unit (the contract's in brackets; FMI 2.0 does not require units and the master accepts them): {}",
            unitless.len(),
            if unitless.len() == 1 { "" } else { "s" },
            unitless.join(", ")
        )));
    }
    if role == Role::Controller {
        feedthrough(&spec, fmu, &mut out);
    }
    step(fmu, others, &mut out);
    out.sort_by_key(|p| p.severity);
    out
}

fn error(text: String) -> Problem {
    Problem {
        severity: Severity::Error,
        text,
    }
}

fn warning(text: String) -> Problem {
    Problem {
        severity: Severity::Warning,
        text,
    }
}

/// The contract's variables of the role: present, with its causality,
/// type and unit.
fn contract_variables(
    spec: &RoleSpec,
    fmu: &Candidate,
    out: &mut Vec<Problem>,
    unitless: &mut Vec<String>,
) {
    let role = spec.role.name();
    for v in &spec.variables {
        let want = crate::contract::causality_name(v.causality);
        let Some(d) = fmu.find(&v.name) else {
            if v.required {
                out.push(error(format!(
                    "`{}` missing: the contract's {role} declares it as {want} {}{} ({})",
                    v.name,
                    crate::contract::type_name(v.ty),
                    v.unit.map(|u| format!(" [{u}]")).unwrap_or_default(),
                    v.description
                )));
            }
            continue;
        };
        if d.causality != want {
            // A controller may leave out any of the plant's outputs, and
            // use their names for its own locals; only an output would
            // clash with the plant's.
            if v.required || d.causality == "output" {
                out.push(error(causality_words(spec.role, v, d.causality)));
            }
            continue;
        }
        let ty = crate::contract::type_name(v.ty);
        if d.ty != ty {
            out.push(error(format!(
                "`{}` is {}; the contract says {ty}",
                v.name, d.ty
            )));
            continue;
        }
        match (v.unit, d.unit.filter(|u| !u.is_empty())) {
            (Some(want), None) if v.ty == Type::Real => {
                unitless.push(format!("`{}` [{want}]", v.name))
            }
            (Some(want), Some(got)) if v.ty == Type::Real && got != want => {
                out.push(error(format!(
                    "`{}` has unit \"{got}\"; the contract says \"{want}\"",
                    v.name
                )))
            }
            _ => {}
        }
    }
}

/// A wrong causality explained: who needs the variable, and as what.
fn causality_words(role: Role, v: &crate::contract::Var, got: &str) -> String {
    let head = format!("`{}` is declared {got}", v.name);
    match v.causality {
        Causality::Output => {
            let readers: Vec<&str> = Role::ALL
                .into_iter()
                .filter(|r| {
                    r.spec()
                        .variables
                        .iter()
                        .any(|x| x.name == v.name && x.causality == Causality::Input && x.required)
                })
                .map(Role::name)
                .collect();
            match readers.as_slice() {
                [] => format!(
                    "{head}; the contract has it as an output of the {}",
                    role.name()
                ),
                r => format!("{head}; the {} needs it as an output", r.join(" and the ")),
            }
        }
        Causality::Input => {
            let from = v.provided_by.map_or("another role", Role::name);
            if got == "output" {
                format!(
                    "{head}; it is the {from}'s output, which the {} may read as an input",
                    role.name()
                )
            } else {
                format!(
                    "{head}; the {} reads it as an input, fed by the {from}'s output of that name",
                    role.name()
                )
            }
        }
        Causality::Parameter => format!(
            "{head}; the contract has it as a parameter (scenarios set it before initialisation)"
        ),
    }
}

/// Every input of the FMU is fed by one output of another role, of its
/// type and unit.
fn inputs_fed(role: Role, fmu: &Candidate, others: &[(Role, &Candidate)], out: &mut Vec<Problem>) {
    for d in fmu.variables.iter().filter(|d| d.causality == "input") {
        let source = others
            .iter()
            .find_map(|(r, o)| o.find(d.name).map(|x| (*r, x)))
            .filter(|(_, x)| x.causality == "output");
        let Some((from, src)) = source else {
            out.push(error(unfed(role, d.name, others)));
            continue;
        };
        if src.ty != d.ty {
            out.push(error(format!(
                "input `{}` is {}; the {}'s output of that name is {}",
                d.name,
                d.ty,
                from.name(),
                src.ty
            )));
            continue;
        }
        if let (Some(a), Some(b)) = (
            d.unit.filter(|u| !u.is_empty()),
            src.unit.filter(|u| !u.is_empty()),
        ) {
            if a != b {
                out.push(error(format!(
                    "input `{}` has unit \"{a}\"; the {}'s output of that name has \"{b}\"",
                    d.name,
                    from.name()
                )));
            }
        }
    }
}

/// The similarity (Jaro-Winkler, 0..1) above which a name offered by
/// another role is suggested for a misnamed input: `kite.rol` finds
/// `kite.roll` (0.98) and `tether.lenght` `tether.length` (0.98), while
/// unrelated names of this system stay below 0.8.
const SUGGEST_ABOVE: f64 = 0.8;

/// Why an input is fed by nobody, with the nearest name the others offer.
fn unfed(role: Role, name: &str, others: &[(Role, &Candidate)]) -> String {
    let head = format!("input `{name}` is fed by no other role");
    if let Some((r, d)) = others
        .iter()
        .find_map(|(r, o)| o.find(name).map(|d| (*r, d)))
    {
        return format!(
            "{head}: the {} declares `{name}` as {}, not as an output",
            r.name(),
            d.causality
        );
    }
    let best = others
        .iter()
        .flat_map(|(r, o)| o.outputs().map(move |(_, d)| (*r, d.name)))
        .map(|(r, n)| (strsim::jaro_winkler(name, n), r, n))
        .filter(|(s, _, _)| *s > SUGGEST_ABOVE)
        .max_by(|a, b| a.0.total_cmp(&b.0));
    let roles: Vec<&str> = others.iter().map(|(r, _)| r.name()).collect();
    match best {
        Some((_, r, n)) => format!("{head}; did you mean `{n}` (an output of the {})?", r.name()),
        None if roles.is_empty() => format!("{head} (no other role given)"),
        None => format!(
            "{head}: no output of the {} has that name, and none is close (the {} reads only what they output)",
            roles.join(" or the "),
            role.name()
        ),
    }
}

/// An output name offered by two roles is an error of the wiring.
fn outputs_unique(fmu: &Candidate, others: &[(Role, &Candidate)], out: &mut Vec<Problem>) {
    for (_, d) in fmu.outputs() {
        for (r, o) in others {
            if o.find(d.name).is_some_and(|x| x.causality == "output") {
                out.push(error(format!(
                    "output `{}` is also an output of the {}: an input is fed by the one output of its name",
                    d.name,
                    r.name()
                )));
            }
        }
    }
}

/// The FMU's other inputs and outputs that are Reals without a unit (the
/// contract's are listed by [`contract_variables`]). Units matter where a
/// value crosses to another FMU; a tuning parameter of one model only is
/// its author's business.
fn other_unitless(spec: &RoleSpec, fmu: &Candidate, unitless: &mut Vec<String>) {
    for d in &fmu.variables {
        let interface = matches!(d.causality, "input" | "output");
        let in_contract = spec.variables.iter().any(|v| v.name == d.name);
        if interface && !in_contract && d.ty == "Real" && d.unit.is_none_or(str::is_empty) {
            unitless.push(format!("`{}`", d.name));
        }
    }
}

/// The commands must depend on the inputs of the same instant: a command
/// that declares none is read before the inputs are set, one
/// communication step late.
fn feedthrough(spec: &RoleSpec, fmu: &Candidate, out: &mut Vec<Problem>) {
    let has_inputs = fmu.variables.iter().any(|d| d.causality == "input");
    let commands: Vec<(usize, &Declared)> = fmu
        .outputs()
        .filter(|(_, d)| {
            spec.variables
                .iter()
                .any(|v| v.name == d.name && v.causality == Causality::Output)
        })
        .collect();
    let dep = |i: usize| fmu.dependencies.get(i).cloned().flatten();
    let late: Vec<String> = commands
        .iter()
        .filter(|(i, _)| dep(*i).is_some_and(|d| d.is_empty()))
        .map(|(_, d)| format!("`{}`", d.name))
        .collect();
    if has_inputs && !late.is_empty() {
        out.push(warning(format!(
            "{} declare{} no dependency on any input (dependencies=\"\"): the master reads {} before it sets this instant's inputs, so the plant gets {} one communication step late; {FEEDTHROUGH_FIX}",
            late.join(", "),
            if late.len() == 1 { "s" } else { "" },
            if late.len() == 1 { "it" } else { "them" },
            if late.len() == 1 { "it" } else { "them" },
        )));
    }
    let undeclared = commands
        .iter()
        .any(|(i, _)| fmu.dependencies.get(*i).is_none_or(|d| d.is_none()));
    if has_inputs && undeclared && fmu.generation_tool.starts_with("PythonFMU") {
        out.push(warning(
            "made with PythonFMU, which declares every output dependent on every input: the master sets this instant's inputs, then reads the commands, so they must be computed from the inputs in the getters; commands computed in do_step reach the plant one communication step late (the modelDescription cannot show which)".to_string(),
        ));
    }
}

/// The FMU's default step against the system's: the master steps every
/// FMU at the smallest default step of them all.
fn step(fmu: &Candidate, others: &[(Role, &Candidate)], out: &mut Vec<Problem>) {
    let system = others
        .iter()
        .filter_map(|(_, o)| o.default_step)
        .filter(|h| *h > 0.0)
        .reduce(f64::min);
    let Some(system) = system else {
        return;
    };
    match fmu.default_step {
        None => out.push(warning(format!(
            "declares no DefaultExperiment stepSize; the system steps at the other roles' {system} s"
        ))),
        Some(h) if h < system => out.push(warning(format!(
            "default step {h} s is below the system's {system} s: the whole system would step at {h} s, {:.3}x the work (give --step {system} to keep the system's)",
            system / h
        ))),
        Some(h) if h > system => out.push(warning(format!(
            "default step {h} s; the system steps at {system} s, the other roles' default, so this FMU is stepped {:.3}x as often as its author chose",
            h / system
        ))),
        Some(_) => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contract::{causality_name, type_name};

    /// Every variable of `role`'s contract, as declared by a correct FMU.
    fn correct(role: Role) -> Vec<(String, &'static str, &'static str, Option<&'static str>)> {
        role.spec()
            .variables
            .iter()
            .map(|v| {
                (
                    v.name.clone(),
                    causality_name(v.causality),
                    type_name(v.ty),
                    v.unit,
                )
            })
            .collect()
    }

    fn candidate<'a>(
        vars: &'a [(String, &'static str, &'static str, Option<&'static str>)],
        step: f64,
    ) -> Candidate<'a> {
        Candidate {
            variables: vars
                .iter()
                .map(|(n, c, t, u)| Declared {
                    name: n,
                    causality: c,
                    ty: t,
                    unit: *u,
                })
                .collect(),
            dependencies: vars
                .iter()
                .map(|(_, c, _, _)| (*c == "output").then(Vec::new))
                .collect(),
            default_step: Some(step),
            generation_tool: "",
        }
    }

    /// The plant and flow as the contract declares them.
    fn others<'a>(
        plant: &'a [(String, &'static str, &'static str, Option<&'static str>)],
        flow: &'a [(String, &'static str, &'static str, Option<&'static str>)],
    ) -> [(Role, Candidate<'a>); 2] {
        [
            (Role::Plant, candidate(plant, 0.01)),
            (Role::Flow, candidate(flow, 0.01)),
        ]
    }

    fn texts(p: &[Problem]) -> Vec<String> {
        p.iter()
            .map(|p| format!("{:?}: {}", p.severity, p.text))
            .collect()
    }

    fn check(ctrl: &Candidate) -> Vec<String> {
        let (plant, flow) = (correct(Role::Plant), correct(Role::Flow));
        let o = others(&plant, &flow);
        let refs: Vec<(Role, &Candidate)> = o.iter().map(|(r, c)| (*r, c)).collect();
        texts(&fit(Role::Controller, ctrl, &refs))
    }

    #[test]
    fn the_contract_fills_its_role_with_feedthrough() {
        let vars = correct(Role::Controller);
        let mut c = candidate(&vars, 0.01);
        let inputs: Vec<usize> = (0..vars.len()).filter(|&i| vars[i].1 == "input").collect();
        for (i, v) in vars.iter().enumerate() {
            c.dependencies[i] = (v.1 == "output").then(|| inputs.clone());
        }
        assert_eq!(check(&c), Vec::<String>::new());
        // No dependencies: one step late.
        let late = check(&candidate(&vars, 0.01));
        assert_eq!(late.len(), 1, "{late:?}");
        assert!(late[0].starts_with("Warning: `ctrl.aileron`, `ctrl.elevator`, `ctrl.rudder`, `ctrl.winch_speed` declare no dependency"), "{late:?}");
    }

    #[test]
    fn each_shortfall_is_one_line() {
        let mut vars = correct(Role::Controller);
        let set = |vars: &mut Vec<(String, _, _, _)>, name: &str, c, u| {
            let v = vars.iter_mut().find(|v| v.0 == name).unwrap();
            v.1 = c;
            v.3 = u;
        };
        set(&mut vars, "ctrl.aileron", "local", Some("rad"));
        set(&mut vars, "ctrl.rudder", "output", Some("deg"));
        set(&mut vars, "ctrl.elevator", "output", None);
        vars.retain(|v| v.0 != "path.a" && v.0 != "kite.roll");
        vars.push(("kite.rol".into(), "input", "Real", Some("rad")));
        vars.push(("gain".into(), "parameter", "Real", None));
        vars.push(("sonar.range".into(), "output", "Real", None));
        let c = candidate(&vars, 0.02);
        let p = check(&c);
        let want = [
            "Error: `ctrl.aileron` is declared local; the plant needs it as an output",
            "Error: `ctrl.rudder` has unit \"deg\"; the contract says \"rad\"",
            "Error: `path.a` missing: the contract's controller declares it as parameter Real [1] (Lemniscate of Booth parameters)",
            "Error: input `kite.rol` is fed by no other role; did you mean `kite.roll` (an output of the plant)?",
            "Warning: 2 Reals declare no unit (the contract's in brackets; FMI 2.0 does not require units and the master accepts them): `ctrl.elevator` [rad], `sonar.range`",
            "Warning: default step 0.02 s; the system steps at 0.01 s, the other roles' default, so this FMU is stepped 2.000x as often as its author chose",
        ];
        for w in want {
            assert!(p.iter().any(|x| x == w), "{w:?} not in {p:#?}");
        }
        assert_eq!(p.len(), want.len() + 1, "{p:#?}");
    }

    #[test]
    fn an_unrelated_name_gets_no_suggestion() {
        let mut vars = correct(Role::Controller);
        vars.push(("sonar.range".into(), "input", "Real", Some("m")));
        let p = check(&candidate(&vars, 0.01));
        assert!(
            p.iter().any(|x| x.contains("input `sonar.range` is fed by no other role: no output of the plant or the flow has that name")),
            "{p:#?}"
        );
    }
}
