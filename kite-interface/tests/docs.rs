//! docs/INTERFACE.md and docs/contract.json against the crate: the tables
//! and the inputs named in the text must list exactly the variables of
//! `Role::spec`, with their units and types, and the JSON must be
//! `contract_json()` (rewrite it with `UPDATE_CONTRACT=1 cargo test -p
//! kite-interface`).

use kite_interface::contract::{contract_json, Causality, Role, Type, Var};
use kite_interface::N_QUERY;
use std::collections::BTreeSet;
use std::path::PathBuf;

fn docs() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs")
}

fn interface_md() -> String {
    std::fs::read_to_string(docs().join("INTERFACE.md")).unwrap()
}

fn section<'a>(doc: &'a str, title: &str) -> &'a str {
    let start = doc
        .find(title)
        .unwrap_or_else(|| panic!("INTERFACE.md lacks {title}"));
    let end = doc[start + 1..]
        .find("\n## ")
        .map_or(doc.len(), |e| start + 1 + e);
    &doc[start..end]
}

/// `query[i].x/y/z` -> query[1].x .. query[N].z; `a.b/c` -> a.b, a.c.
fn expand(token: &str) -> Vec<String> {
    let mut names = vec![token.to_string()];
    if let Some((head, tail)) = token.rsplit_once('.').filter(|_| token.contains('/')) {
        names = tail.split('/').map(|t| format!("{head}.{t}")).collect();
    }
    if token.contains("[i]") {
        names = names
            .iter()
            .flat_map(|n| (1..=N_QUERY).map(move |i| n.replace("[i]", &format!("[{i}]"))))
            .collect();
    }
    names
}

fn backticked(text: &str) -> Vec<String> {
    text.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// Rows of the markdown tables in `text` that name variables.
fn rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .filter(|l| l.starts_with('|') && l.contains('`'))
        .map(|l| {
            l.trim()
                .trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect()
}

type Entry = (String, Option<String>, &'static str);

fn entries<'a>(vars: impl Iterator<Item = &'a Var>) -> BTreeSet<Entry> {
    vars.map(|v| (v.name.clone(), v.unit.map(str::to_string), type_of(v.ty)))
        .collect()
}

fn type_of(t: Type) -> &'static str {
    kite_interface::contract::type_name(t)
}

fn of(role: Role, c: Causality) -> Vec<Var> {
    role.spec()
        .variables
        .into_iter()
        .filter(|v| v.causality == c)
        .collect()
}

#[test]
fn plant_outputs_table_is_the_plant_role() {
    let doc = interface_md();
    let mut table = BTreeSet::new();
    for r in rows(section(&doc, "## Plant `KitePlant`")) {
        for tok in backticked(&r[0]) {
            for n in expand(&tok) {
                table.insert((n, Some(r[1].clone()), "Real"));
            }
        }
    }
    assert_eq!(table, entries(of(Role::Plant, Causality::Output).iter()));
}

#[test]
fn parameters_table_is_every_role_parameter() {
    let doc = interface_md();
    for role in Role::ALL {
        let mut table = BTreeSet::new();
        for r in rows(section(&doc, "## Parameters every standard scenario sets")) {
            if r[0] != role.name() {
                continue;
            }
            let ty = ["String", "Boolean", "Integer"]
                .into_iter()
                .find(|t| r[1].contains(&format!("({t})")))
                .unwrap_or("Real");
            let unit = (ty == "Real").then(|| r[2].clone());
            for tok in backticked(&r[1]) {
                table.insert((tok, unit.clone(), ty));
            }
        }
        assert_eq!(
            table,
            entries(of(role, Causality::Parameter).iter()),
            "{}",
            role.name()
        );
    }
}

#[test]
fn inputs_named_in_the_text_are_the_required_inputs() {
    let doc = interface_md();
    for (role, title) in [
        (Role::Plant, "## Plant `KitePlant`"),
        (Role::Flow, "## Flow field `OceanFlow`"),
    ] {
        let text = section(&doc, title);
        let line = text.split("Inputs:").nth(1).unwrap();
        let line = &line[..line.find("Outputs").unwrap_or(line.len())];
        let named: BTreeSet<String> = backticked(line).iter().flat_map(|t| expand(t)).collect();
        let spec: BTreeSet<String> = of(role, Causality::Input)
            .into_iter()
            .filter(|v| v.required)
            .map(|v| v.name)
            .collect();
        assert_eq!(named, spec, "{}", role.name());
    }
    let ctrl = section(&doc, "## Controller `KiteController`");
    let outputs = ctrl.split("Outputs:").nth(1).unwrap();
    let named = backticked(&outputs[..outputs.find("plus").unwrap_or(outputs.len())]);
    let spec: Vec<String> = of(Role::Controller, Causality::Output)
        .into_iter()
        .map(|v| v.name)
        .collect();
    assert_eq!(named, spec);
}

#[test]
fn every_input_is_fed_by_a_same_named_output() {
    for role in Role::ALL {
        for v in of(role, Causality::Input) {
            let src = v.provided_by.unwrap();
            let out = of(src, Causality::Output);
            let o = out
                .iter()
                .find(|o| o.name == v.name)
                .unwrap_or_else(|| panic!("{}", v.name));
            assert_eq!((o.ty, o.unit), (v.ty, v.unit), "{}", v.name);
        }
    }
}

#[test]
fn contract_json_is_current() {
    let path = docs().join("contract.json");
    let want = contract_json();
    if std::env::var_os("UPDATE_CONTRACT").is_some() {
        std::fs::write(&path, &want).unwrap();
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "docs/contract.json differs from kite_interface::contract: run \
         `UPDATE_CONTRACT=1 cargo test -p kite-interface` and commit it"
    );
}

fn controllers_md() -> String {
    std::fs::read_to_string(docs().join("CONTROLLERS.md")).unwrap()
}

/// The (name, unit) rows of the table under `title` in CONTROLLERS.md.
fn guide_table(title: &str) -> BTreeSet<(String, Option<String>)> {
    let doc = controllers_md();
    rows(section(&doc, title))
        .iter()
        .flat_map(|r| {
            backticked(&r[0])
                .into_iter()
                .map(|n| (n, Some(r[1].clone())))
                .collect::<Vec<_>>()
        })
        .collect()
}

fn names_units(vars: &[Var]) -> BTreeSet<(String, Option<String>)> {
    vars.iter()
        .map(|v| (v.name.clone(), v.unit.map(str::to_string)))
        .collect()
}

#[test]
fn controller_guide_inputs_are_the_plant_outputs_but_the_query_points() {
    let plant: Vec<Var> = of(Role::Plant, Causality::Output)
        .into_iter()
        .filter(|v| !v.name.starts_with("query["))
        .collect();
    assert_eq!(
        guide_table("## What a controller may read"),
        names_units(&plant)
    );
    // Every input the contract gives the controller is in that table.
    let table = guide_table("## What a controller may read");
    for v in of(Role::Controller, Causality::Input) {
        assert!(table.contains(&(v.name.clone(), v.unit.map(str::to_string))));
    }
}

#[test]
fn controller_guide_commands_and_parameters_are_the_contract() {
    assert_eq!(
        guide_table("## What a controller must output"),
        names_units(&of(Role::Controller, Causality::Output))
    );
    assert_eq!(
        guide_table("## The parameters every scenario sets"),
        names_units(&of(Role::Controller, Causality::Parameter))
    );
}
