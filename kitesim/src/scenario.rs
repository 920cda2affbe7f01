//! Scenario files: TOML, one per standard case under `scenarios/`.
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
//! [paper.plant]                # settings of the paper authors' model: applied
//! "tether.links" = 1           # like [parameters], but dropped for the
//!                              # converged model (Scenario::converged)
//! ```
//! Unknown keys and wrong types are errors naming the file and line.
//!
//! `[paper.ROLE]` holds what makes the FMUs reproduce the paper's own
//! (coarser) model rather than the converged one: the one-link tether, the
//! authors' four turbulence lines. A scenario runs with them; `kitesim
//! table2` also runs every case without them, at the FMUs' defaults for
//! those names. A name may not be in both tables of a role.

use crate::md::{Causality, ModelDescription, VarType};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The three roles of the standard system and their default FMU files.
pub const STANDARD_ROLES: [(&str, &str); 3] = [
    ("plant", "KitePlant.fmu"),
    ("flow", "OceanFlow.fmu"),
    ("controller", "KiteController.fmu"),
];

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
struct File {
    description: String,
    stop_time: f64,
    step: Option<f64>,
    #[serde(default = "default_interval")]
    output_interval: f64,
    #[serde(default = "default_skip_laps")]
    skip_laps: usize,
    constant_flow_of: Option<String>,
    #[serde(default)]
    fmus: BTreeMap<String, String>,
    #[serde(default)]
    parameters: Tables,
    #[serde(default)]
    paper: Tables,
}

/// role -> parameter name -> value (with where it was written).
type Tables = BTreeMap<String, BTreeMap<String, toml::Spanned<toml::Value>>>;

fn default_interval() -> f64 {
    0.1
}

fn default_skip_laps() -> usize {
    1
}

/// A parameter value as written, with where it was written.
#[derive(Clone, Debug)]
pub struct Setting {
    pub role: String,
    pub name: String,
    pub value: toml::Value,
    /// "file:line" or "--set".
    pub origin: String,
    /// From a `[paper.ROLE]` table: part of the paper's model, dropped by
    /// [`Scenario::converged`].
    pub paper: bool,
}

#[derive(Clone, Debug)]
pub struct Scenario {
    pub name: String,
    pub description: String,
    pub stop_time: f64,
    pub step: Option<f64>,
    pub output_interval: f64,
    pub skip_laps: usize,
    pub constant_flow_of: Option<String>,
    /// role -> FMU path (resolved).
    pub fmus: Vec<(String, PathBuf)>,
    pub settings: Vec<Setting>,
}

fn line_of(text: &str, pos: usize) -> usize {
    text[..pos.min(text.len())].matches('\n').count() + 1
}

impl Scenario {
    /// Read a scenario file; `fmu_dir` resolves bare FMU file names.
    pub fn load(path: &Path, fmu_dir: &Path) -> Result<Scenario, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let f: File = toml::from_str(&text).map_err(|e| {
            let line = e
                .span()
                .map(|s| format!(":{}", line_of(&text, s.start)))
                .unwrap_or_default();
            format!("{}{line}: {}", path.display(), e.message())
        })?;
        let at = |line: usize| format!("{}:{line}", path.display());
        if !(f.stop_time > 0.0 && f.stop_time.is_finite()) {
            return Err(format!(
                "{}: stop_time must be a positive number",
                path.display()
            ));
        }
        if !(f.output_interval > 0.0 && f.output_interval.is_finite()) {
            return Err(format!(
                "{}: output_interval must be a positive number",
                path.display()
            ));
        }
        if let Some(h) = f.step {
            if !(h > 0.0 && h.is_finite()) {
                return Err(format!(
                    "{}: step must be a positive number",
                    path.display()
                ));
            }
        }
        let base = path.parent().unwrap_or(Path::new("."));
        // A [fmus] table lists the whole system; without one, the standard
        // three FMUs from the FMU directory.
        let fmus: Vec<(String, PathBuf)> = if f.fmus.is_empty() {
            STANDARD_ROLES
                .iter()
                .map(|(r, file)| (r.to_string(), fmu_dir.join(file)))
                .collect()
        } else {
            f.fmus
                .iter()
                .map(|(role, file)| (role.clone(), resolve_fmu(file, base, fmu_dir)))
                .collect()
        };
        let mut settings: Vec<Setting> = Vec::new();
        for (paper, tables) in [(false, f.parameters), (true, f.paper)] {
            let section = if paper { "paper" } else { "parameters" };
            for (role, table) in tables {
                if !fmus.iter().any(|(r, _)| *r == role) {
                    return Err(format!(
                        "{}: [{section}.{role}]: no FMU has the role {role:?}",
                        path.display()
                    ));
                }
                for (name, v) in table {
                    let line = line_of(&text, v.span().start);
                    if let Some(o) = settings.iter().find(|o| o.role == role && o.name == name) {
                        return Err(format!(
                            "{}: {role}.{name} is set in both [parameters.{role}] ({}) and [paper.{role}]",
                            at(line),
                            o.origin
                        ));
                    }
                    settings.push(Setting {
                        role: role.clone(),
                        name,
                        value: v.into_inner(),
                        origin: at(line),
                        paper,
                    });
                }
            }
        }
        Ok(Scenario {
            name: path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default(),
            description: f.description,
            stop_time: f.stop_time,
            step: f.step,
            output_interval: f.output_interval,
            skip_laps: f.skip_laps,
            constant_flow_of: f.constant_flow_of,
            fmus,
            settings,
        })
    }

    /// The converged model: drop the `[paper.ROLE]` settings, so those
    /// parameters keep the FMUs' defaults.
    pub fn converged(&mut self) {
        self.settings.retain(|s| !s.paper);
    }

    /// Apply `--fmu ROLE=PATH`.
    pub fn replace_fmu(&mut self, arg: &str) -> Result<(), String> {
        let (role, path) = arg
            .split_once('=')
            .ok_or_else(|| format!("--fmu {arg}: expected ROLE=PATH"))?;
        let roles: Vec<String> = self.fmus.iter().map(|(r, _)| r.clone()).collect();
        let slot = self
            .fmus
            .iter_mut()
            .find(|(r, _)| r == role)
            .ok_or_else(|| {
                format!(
                    "--fmu {arg}: no role {role:?} (roles: {})",
                    roles.join(", ")
                )
            })?;
        slot.1 = PathBuf::from(path);
        Ok(())
    }

    /// Apply `--set ROLE.NAME=VALUE` (NAME may contain dots). The value is
    /// kept as text and typed against the modelDescription later.
    pub fn add_set(&mut self, arg: &str) -> Result<(), String> {
        let (lhs, value) = arg
            .split_once('=')
            .ok_or_else(|| format!("--set {arg}: expected FMU.NAME=VALUE"))?;
        let (role, name) = lhs
            .split_once('.')
            .ok_or_else(|| format!("--set {arg}: expected FMU.NAME=VALUE"))?;
        if !self.fmus.iter().any(|(r, _)| r == role) {
            return Err(format!("--set {arg}: no FMU has the role {role:?}"));
        }
        // A later setting of the same name wins; drop the earlier one so the
        // summary lists what was used.
        self.settings
            .retain(|s| !(s.role == role && s.name == name));
        self.settings.push(Setting {
            role: role.into(),
            name: name.into(),
            value: toml::Value::String(value.into()),
            origin: "--set".into(),
            paper: false,
        });
        Ok(())
    }
}

fn resolve_fmu(file: &str, base: &Path, fmu_dir: &Path) -> PathBuf {
    let p = Path::new(file);
    if p.is_absolute() {
        p.to_path_buf()
    } else if p.components().count() == 1 {
        fmu_dir.join(p)
    } else {
        base.join(p)
    }
}

/// A typed value for one FMU variable.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    pub fn to_json(&self) -> serde_json::Value {
        match self {
            Value::Real(x) => serde_json::json!(x),
            Value::Integer(i) => serde_json::json!(i),
            Value::Boolean(b) => serde_json::json!(b),
            Value::String(s) => serde_json::json!(s),
        }
    }

    /// The value as SSP/FMI text.
    pub fn text(&self) -> String {
        match self {
            Value::Real(x) => format!("{x:?}"),
            Value::Integer(i) => i.to_string(),
            Value::Boolean(b) => b.to_string(),
            Value::String(s) => s.clone(),
        }
    }
}

/// Type a setting against the FMU's modelDescription: returns the variable
/// index and the value, or an error naming where the setting was written.
pub fn typed(s: &Setting, md: &ModelDescription) -> Result<(usize, Value), String> {
    let err = |m: String| format!("{}: {}.{}: {m}", s.origin, s.role, s.name);
    let (idx, var) = md
        .variables
        .iter()
        .enumerate()
        .find(|(_, v)| v.name == s.name)
        .ok_or_else(|| {
            err(format!(
                "{} has no variable of that name",
                md.model_identifier
            ))
        })?;
    if var.causality != Causality::Parameter {
        return Err(err(format!(
            "is not a parameter of {} (causality {:?})",
            md.model_identifier, var.causality
        )));
    }
    let from_text = matches!(s.origin.as_str(), "--set");
    let wrong = |found: &str| err(format!("expected {} value, found {found}", article(var.ty)));
    let v = match (&s.value, var.ty.family()) {
        (toml::Value::String(t), ty) if from_text => parse_text(t, ty).map_err(&err)?,
        (toml::Value::Float(x), VarType::Real) => Value::Real(*x),
        (toml::Value::Integer(i), VarType::Real) => Value::Real(*i as f64),
        (toml::Value::Integer(i), VarType::Integer) => Value::Integer(
            i32::try_from(*i).map_err(|_| err(format!("{i} does not fit an fmi2Integer")))?,
        ),
        (toml::Value::Boolean(b), VarType::Boolean) => Value::Boolean(*b),
        (toml::Value::String(t), VarType::String) => Value::String(t.clone()),
        (other, _) => return Err(wrong(other.type_str())),
    };
    if let Value::Real(x) = v {
        if !x.is_finite() {
            return Err(err(format!("{x} is not a finite number")));
        }
    }
    Ok((idx, v))
}

fn article(t: VarType) -> &'static str {
    match t.family() {
        VarType::Real => "a Real",
        VarType::Integer | VarType::Enumeration => "an Integer",
        VarType::Boolean => "a Boolean",
        VarType::String => "a String",
    }
}

fn parse_text(t: &str, ty: VarType) -> Result<Value, String> {
    match ty {
        VarType::Real => t
            .trim()
            .parse::<f64>()
            .map(Value::Real)
            .map_err(|_| format!("{t:?} is not a Real")),
        VarType::Integer | VarType::Enumeration => t
            .trim()
            .parse::<i32>()
            .map(Value::Integer)
            .map_err(|_| format!("{t:?} is not an Integer")),
        VarType::Boolean => match t.trim() {
            "true" | "1" => Ok(Value::Boolean(true)),
            "false" | "0" => Ok(Value::Boolean(false)),
            _ => Err(format!("{t:?} is not a Boolean (true/false)")),
        },
        VarType::String => Ok(Value::String(t.to_string())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(text: &str) -> (tempfile::TempDir, PathBuf) {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("case.toml");
        std::fs::write(&p, text).unwrap();
        (d, p)
    }

    #[test]
    fn unknown_keys_and_wrong_types_name_file_and_line() {
        let (_d, p) = write("description = \"x\"\nstop_time = 10.0\nstop_tme = 3\n");
        let e = Scenario::load(&p, Path::new("/fmu")).unwrap_err();
        assert!(e.contains("case.toml:3:") && e.contains("stop_tme"), "{e}");
        let (_d, p) = write("description = \"x\"\nstop_time = \"ten\"\n");
        let e = Scenario::load(&p, Path::new("/fmu")).unwrap_err();
        assert!(e.contains("case.toml:2:"), "{e}");
    }

    #[test]
    fn parameters_are_typed_against_the_model_description() {
        let text =
            "description = \"x\"\nstop_time = 10.0\n[parameters.plant]\nk = 3\nlabel = 2.5\n";
        let (_d, p) = write(text);
        let s = Scenario::load(&p, Path::new("/fmu")).unwrap();
        assert_eq!(
            s.fmus[0],
            ("plant".into(), PathBuf::from("/fmu/KitePlant.fmu"))
        );
        let xml = r#"<fmiModelDescription fmiVersion="2.0" guid="g"><CoSimulation modelIdentifier="M"/><ModelVariables>
<ScalarVariable name="k" valueReference="0" causality="parameter"><Real/></ScalarVariable>
<ScalarVariable name="label" valueReference="1" causality="parameter"><String/></ScalarVariable>
</ModelVariables></fmiModelDescription>"#;
        let md = crate::md::parse(xml).unwrap();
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
        let mut s = Scenario::load(&p, Path::new("/fmu")).unwrap();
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
        let mut s = Scenario::load(&p, Path::new("/fmu")).unwrap();
        let names = |s: &Scenario| -> Vec<(String, bool)> {
            s.settings
                .iter()
                .map(|x| (x.name.clone(), x.paper))
                .collect()
        };
        assert_eq!(names(&s), [("k".into(), false), ("links".into(), true)]);
        assert!(s.settings[1].origin.ends_with("case.toml:6"));
        s.converged();
        assert_eq!(names(&s), [("k".into(), false)]);
        let (_d, p) = write("description = \"x\"\nstop_time = 10.0\n[parameters.plant]\nk = 3\n[paper.plant]\nk = 1\n");
        let e = Scenario::load(&p, Path::new("/fmu")).unwrap_err();
        assert!(e.contains("case.toml:6: plant.k is set in both"), "{e}");
        let (_d, p) = write("description = \"x\"\nstop_time = 10.0\n[paper.nobody]\nk = 1\n");
        let e = Scenario::load(&p, Path::new("/fmu")).unwrap_err();
        assert!(e.contains("[paper.nobody]: no FMU has the role"), "{e}");
    }

    /// Every setting of every standard scenario names a parameter of the
    /// committed modelDescription of its FMU, with a value of its type.
    #[test]
    fn standard_scenarios_set_existing_parameters() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let mut n = 0;
        for e in std::fs::read_dir(root.join("scenarios")).unwrap() {
            let path = e.unwrap().path();
            if path.extension().is_none_or(|x| x != "toml") {
                continue;
            }
            let s = Scenario::load(&path, Path::new("/fmu")).unwrap();
            for set in &s.settings {
                let (_, fmu) = s.fmus.iter().find(|(r, _)| *r == set.role).unwrap();
                let stem = fmu.file_stem().unwrap().to_string_lossy();
                let xml = root.join("modelDescription").join(format!("{stem}.xml"));
                let md = crate::md::parse(&std::fs::read_to_string(&xml).unwrap()).unwrap();
                typed(set, &md).unwrap_or_else(|e| panic!("{e}"));
                n += 1;
            }
        }
        assert!(n > 50, "only {n} settings checked");
    }
}
