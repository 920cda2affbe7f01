//! The kite study's scenario files: fmi-master's format
//! ([`fmi_master::scenario`]) with the study's keys.
//!
//! ```toml
//! description = "MSR (CNAPS) flow, surface platform, 125 m tether"
//! stop_time = 3000.0          # s
//! # step = 0.01               # s; default: the FMUs' default step
//! output_interval = 0.1       # s between rows of results.csv
//! skip_laps = 1               # complete laps left out of the means
//! # constant flow at the mean speed that another scenario's run saw:
//! # constant_flow_of = "msr-125"
//!
//! [fmus]                      # the system: role = file (a name in the FMU
//! plant = "KitePlant.fmu"     # directory, or a path relative to this file);
//! flow = "OceanFlow.fmu"      # without [fmus]: the standard three
//! controller = "KiteController.fmu"
//!
//! [parameters.flow]           # role -> parameter name -> value
//! profile = "cnaps"
//! "turbulence.enabled" = true
//!
//! [tuning.KiteController]     # settings of one model: applied to the role
//! "path.alpha0" = 0.26         # whose FMU has this modelIdentifier, if any
//!
//! [paper.plant]                # settings of the paper authors' model: applied
//! "tether.links" = 1           # like [parameters], but dropped for the
//!                              # converged model (converged)
//! [paper.tuning.KiteController]
//! "vehicle.dynamic_pressure" = "total"
//! ```
//! Unknown keys and wrong types are errors naming the file and line.
//!
//! `[paper.ROLE]` holds what makes the FMUs reproduce the paper's own
//! (coarser) model rather than the converged one: the one-link tether, the
//! authors' four turbulence lines. A scenario runs with them; `kitesim
//! table2` also runs every case without them, at the FMUs' defaults for
//! those names. A name may not be in both tables of a role.

use fmi_master::scenario::{Format, Scenario};
use std::path::Path;

/// The three roles of the standard system and their default FMU files.
pub const STANDARD_ROLES: [(&str, &str); 3] = [
    ("plant", "KitePlant.fmu"),
    ("flow", "OceanFlow.fmu"),
    ("controller", "KiteController.fmu"),
];

/// The layer of the paper authors' model.
pub const PAPER: &str = "paper";

pub const FORMAT: Format = Format {
    default_fmus: &STANDARD_ROLES,
    layers: &[PAPER],
    keys: &["skip_laps", "constant_flow_of"],
};

/// The study's keys of a scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Study {
    /// Complete laps left out of the means (default 1).
    pub skip_laps: usize,
    /// The scenario whose mean flow a constant-flow case flies at.
    pub constant_flow_of: Option<String>,
}

impl Study {
    pub fn of(s: &Scenario) -> Result<Study, String> {
        let mut study = Study {
            skip_laps: 1,
            constant_flow_of: None,
        };
        for (key, x) in &s.extra {
            let wrong = |what: &str| {
                format!(
                    "{}: {key}: expected {what}, found {}",
                    x.origin,
                    x.value.type_str()
                )
            };
            match (key.as_str(), &x.value) {
                ("skip_laps", toml::Value::Integer(n)) => {
                    study.skip_laps =
                        usize::try_from(*n).map_err(|_| wrong("a non-negative integer"))?
                }
                ("skip_laps", _) => return Err(wrong("a non-negative integer")),
                ("constant_flow_of", toml::Value::String(n)) => {
                    study.constant_flow_of = Some(n.clone())
                }
                ("constant_flow_of", _) => return Err(wrong("a string")),
                _ => {}
            }
        }
        Ok(study)
    }
}

/// Read a scenario file of the study; `fmu_dir` resolves bare FMU names.
/// `constant_flow_of` must name a scenario beside the file.
pub fn load(path: &Path, fmu_dir: &Path) -> Result<Scenario, String> {
    let s = Scenario::load(path, fmu_dir, &FORMAT)?;
    if let Some(other) = Study::of(&s)?.constant_flow_of {
        let dir = path.parent().unwrap_or(Path::new("."));
        let file = dir.join(format!("{other}.toml"));
        if !file.is_file() {
            return Err(format!(
                "{}: constant_flow_of = {other:?}: no such scenario ({} does not exist)",
                s.extra["constant_flow_of"].origin,
                file.display()
            ));
        }
    }
    Ok(s)
}

/// The converged model: drop the `[paper.ROLE]` settings, so those
/// parameters keep the FMUs' defaults.
pub fn converged(s: &mut Scenario) {
    s.drop_layer(PAPER);
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_master::scenario::{typed, Value};
    use std::path::PathBuf;

    fn write(text: &str) -> (tempfile::TempDir, PathBuf) {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("case.toml");
        std::fs::write(&p, text).unwrap();
        (d, p)
    }

    #[test]
    fn unknown_keys_and_wrong_types_name_file_and_line() {
        let (_d, p) = write("description = \"x\"\nstop_time = 10.0\nstop_tme = 3\n");
        let e = load(&p, Path::new("/fmu")).unwrap_err();
        assert!(e.contains("case.toml:3:") && e.contains("stop_tme"), "{e}");
        let (_d, p) = write("description = \"x\"\nstop_time = \"ten\"\n");
        let e = load(&p, Path::new("/fmu")).unwrap_err();
        assert!(e.contains("case.toml:2:"), "{e}");
    }

    #[test]
    fn constant_flow_of_names_a_scenario_beside_the_file() {
        let (d, p) = write(
            "description = \"x\"\nstop_time = 10.0\nconstant_flow_of = \"nonexistent-scenario\"\n",
        );
        let e = load(&p, Path::new("/fmu")).unwrap_err();
        assert!(
            e.contains(
                "case.toml:3: constant_flow_of = \"nonexistent-scenario\": no such scenario"
            ),
            "{e}"
        );
        std::fs::write(d.path().join("nonexistent-scenario.toml"), "").unwrap();
        load(&p, Path::new("/fmu")).unwrap();
    }

    #[test]
    fn parameters_are_typed_against_the_model_description() {
        let text =
            "description = \"x\"\nstop_time = 10.0\n[parameters.plant]\nk = 3\nlabel = 2.5\n";
        let (_d, p) = write(text);
        let s = load(&p, Path::new("/fmu")).unwrap();
        assert_eq!(
            s.fmus[0],
            ("plant".into(), PathBuf::from("/fmu/KitePlant.fmu"))
        );
        let xml = r#"<fmiModelDescription fmiVersion="2.0" guid="g"><CoSimulation modelIdentifier="M"/><ModelVariables>
<ScalarVariable name="k" valueReference="0" causality="parameter"><Real/></ScalarVariable>
<ScalarVariable name="label" valueReference="1" causality="parameter"><String/></ScalarVariable>
</ModelVariables></fmiModelDescription>"#;
        let md = fmi_master::md::parse(xml).unwrap();
        let k = s.settings.iter().find(|x| x.name == "k").unwrap();
        assert_eq!(typed(k, &md).unwrap(), (0, Value::Real(3.0)));
        let l = s.settings.iter().find(|x| x.name == "label").unwrap();
        let e = typed(l, &md).unwrap_err();
        assert!(
            e.contains("case.toml:5: plant.label: expected a String value, found float"),
            "{e}"
        );
    }

    #[test]
    fn set_arguments_are_parsed_by_type() {
        let (_d, p) = write("description = \"x\"\nstop_time = 10.0\n");
        let mut s = load(&p, Path::new("/fmu")).unwrap();
        s.add_set("flow.turbulence.seed=7").unwrap();
        assert_eq!(s.settings[0].name, "turbulence.seed");
        assert!(s
            .add_set("nobody.x=1")
            .unwrap_err()
            .contains("no FMU has the role"));
        assert!(s.add_set("flow").is_err());
    }

    #[test]
    fn paper_tables_are_applied_and_dropped_for_the_converged_model() {
        let text = "description = \"x\"\nstop_time = 10.0\n[parameters.plant]\nk = 3\n[paper.plant]\nlinks = 1\n";
        let (_d, p) = write(text);
        let mut s = load(&p, Path::new("/fmu")).unwrap();
        let names = |s: &Scenario| -> Vec<(String, bool)> {
            s.settings
                .iter()
                .map(|x| (x.name.clone(), x.layer.is_some()))
                .collect()
        };
        assert_eq!(names(&s), [("k".into(), false), ("links".into(), true)]);
        assert!(s.settings[1].origin.ends_with("case.toml:6"));
        converged(&mut s);
        assert_eq!(names(&s), [("k".into(), false)]);
        let (_d, p) = write("description = \"x\"\nstop_time = 10.0\n[parameters.plant]\nk = 3\n[paper.plant]\nk = 1\n");
        let e = load(&p, Path::new("/fmu")).unwrap_err();
        assert!(e.contains("case.toml:6: plant.k is set in both"), "{e}");
        let (_d, p) = write("description = \"x\"\nstop_time = 10.0\n[paper.nobody]\nk = 1\n");
        let e = load(&p, Path::new("/fmu")).unwrap_err();
        assert!(e.contains("[paper.nobody]: no FMU has the role"), "{e}");
    }

    /// The standard scenarios with the tunings applied to the roles whose
    /// model is `model(role)`, each setting typed against the committed
    /// modelDescription of that model; the number of settings typed.
    fn type_standard_scenarios(model: impl Fn(&str) -> String) -> usize {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let mut n = 0;
        for e in std::fs::read_dir(root.join("scenarios")).unwrap() {
            let path = e.unwrap().path();
            if path.extension().is_none_or(|x| x != "toml") {
                continue;
            }
            let mut s = load(&path, Path::new("/fmu")).unwrap();
            let models: Vec<(String, String)> =
                s.fmus.iter().map(|(r, _)| (r.clone(), model(r))).collect();
            let members: Vec<(&str, &str)> = models
                .iter()
                .map(|(r, m)| (r.as_str(), m.as_str()))
                .collect();
            s.apply_tunings(&members).unwrap();
            for set in &s.settings {
                let xml = root
                    .join("modelDescription")
                    .join(format!("{}.xml", model(&set.role)));
                let md = fmi_master::md::parse(&std::fs::read_to_string(&xml).unwrap()).unwrap();
                typed(set, &md).unwrap_or_else(|e| panic!("{e}"));
                n += 1;
            }
        }
        n
    }

    fn stock(role: &str) -> String {
        let (_, file) = STANDARD_ROLES.iter().find(|(r, _)| *r == role).unwrap();
        file.trim_end_matches(".fmu").to_string()
    }

    /// Every setting of every standard scenario names a parameter of the
    /// committed modelDescription of its FMU, with a value of its type; the
    /// stock controller's tunings are among them.
    #[test]
    fn standard_scenarios_set_existing_parameters() {
        let n = type_standard_scenarios(stock);
        assert!(n > 50, "only {n} settings checked");
    }

    /// A controller with only the contract's variables (the template) flies
    /// every standard scenario: its tables set nothing else, and the stock
    /// controller's tunings are not applied to it.
    #[test]
    fn standard_scenarios_set_only_the_contract_on_another_controller() {
        let n = type_standard_scenarios(|role| match role {
            "controller" => "TemplateController".to_string(),
            r => stock(r),
        });
        assert!(n > 50, "only {n} settings checked");
        // The stock controller's tunings were dropped for it.
        assert!(type_standard_scenarios(stock) > n);
    }
}
