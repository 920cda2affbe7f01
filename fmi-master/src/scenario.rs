//! Scenario files: TOML, one run of a system each.
//!
//! ```toml
//! description = "two coupled oscillators"
//! stop_time = 3000.0          # s
//! # step = 0.01               # s; default: the FMUs' default step
//! output_interval = 0.1       # s between rows of results.csv
//!
//! [fmus]                      # the system: role = file (a name in the FMU
//! a = "Oscillator.fmu"        # directory, or a path relative to this
//! b = "Oscillator.fmu"        # file); without [fmus]: Format::default_fmus
//!
//! [parameters.b]              # role -> parameter name -> value
//! x0 = -0.5
//! ```
//! Unknown keys and wrong types are errors naming the file and line.
//!
//! A study adds to this through its [`Format`]: top-level keys of its own
//! (kept as written in [`Scenario::extra`], for the study to read), and
//! *layers*: parameter tables like `[parameters.ROLE]` under another name,
//! applied like them but marked, so that a run can drop a layer
//! ([`Scenario::drop_layer`]) and keep the FMUs' defaults for those names.
//! A name may not be set in two tables of a role.
//!
//! *Tunings* are parameters of one model rather than of a role:
//! `[tuning.MODEL]` (and, in a layer, `[LAYER.tuning.MODEL]`) applies to
//! whichever role's FMU has the modelIdentifier `MODEL`, and to none when no
//! member has it (no error: a scenario may carry the tunings of several
//! models of a role, and any other FMU flies it). `[parameters.ROLE]` then
//! holds only what every FMU of the role understands.
//!
//! ```toml
//! [parameters.b]
//! x0 = -0.5                   # every oscillator has x0
//! [tuning.Oscillator]
//! damping = 0.1               # only this model has damping
//! ```
//! A `--set` of the same name wins over a tuning; a tuning of a name that a
//! table of the role also sets is an error naming both lines.

use crate::md::{Causality, ModelDescription, VarType};
use serde::de::{self, DeserializeSeed, MapAccess, Visitor};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// What a study adds to the scenario file format.
#[derive(Clone, Copy, Debug)]
pub struct Format {
    /// The system of a file without `[fmus]`: (role, file in the FMU
    /// directory).
    pub default_fmus: &'static [(&'static str, &'static str)],
    /// Parameter tables besides `[parameters]`, in the order applied.
    pub layers: &'static [&'static str],
    /// The study's own top-level keys.
    pub keys: &'static [&'static str],
}

/// The keys every scenario file may have, in the order error messages
/// list them: these four, a format's own keys, then the tables.
const KEYS: [&str; 4] = ["description", "stop_time", "step", "output_interval"];

/// role (or modelIdentifier) -> parameter name -> value (with where it
/// was written).
type Tables = BTreeMap<String, BTreeMap<String, toml::Spanned<toml::Value>>>;

/// The table of tunings, in `[tuning.MODEL]` and `[LAYER.tuning.MODEL]`.
pub const TUNING: &str = "tuning";

/// A parameter table (`[parameters]` or a layer): the roles' tables and
/// the `tuning` table of models.
#[derive(Default)]
struct Section {
    roles: Tables,
    tunings: Tables,
}

impl<'de> Deserialize<'de> for Section {
    fn deserialize<D: de::Deserializer<'de>>(d: D) -> Result<Section, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Section;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("tables of parameters by role")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Section, A::Error> {
                let mut s = Section::default();
                while let Some(key) = map.next_key::<String>()? {
                    if key == TUNING {
                        s.tunings = map.next_value()?;
                    } else {
                        s.roles.insert(key, map.next_value()?);
                    }
                }
                Ok(s)
            }
        }
        d.deserialize_map(V)
    }
}

/// A scenario file as read.
#[derive(Default)]
struct File {
    description: Option<String>,
    stop_time: Option<f64>,
    step: Option<f64>,
    output_interval: Option<f64>,
    fmus: BTreeMap<String, String>,
    /// `parameters`, then each layer: (table name, tables).
    tables: Vec<(String, Section)>,
    /// `[tuning.MODEL]`.
    tunings: Tables,
    extra: Vec<(String, toml::Spanned<toml::Value>)>,
}

/// A top-level key: one of the format's, else an error at the key.
struct Key<'f>(&'f Format);

impl<'de> DeserializeSeed<'de> for Key<'_> {
    type Value = String;

    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<String, D::Error> {
        let key = String::deserialize(d)?;
        let known = KEYS
            .iter()
            .chain(self.0.keys)
            .chain(&["fmus", "parameters", TUNING])
            .chain(self.0.layers);
        if known.clone().any(|k| *k == key) {
            return Ok(key);
        }
        let expected: Vec<String> = known.map(|k| format!("`{k}`")).collect();
        Err(de::Error::custom(format!(
            "unknown field `{key}`, expected one of {}",
            expected.join(", ")
        )))
    }
}

/// Reads a [`File`] of a format.
struct Reader<'f>(&'f Format);

impl<'de> DeserializeSeed<'de> for Reader<'_> {
    type Value = File;

    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<File, D::Error> {
        d.deserialize_map(self)
    }
}

impl<'de> Visitor<'de> for Reader<'_> {
    type Value = File;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a scenario table")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<File, A::Error> {
        let mut f = File {
            tables: std::iter::once("parameters")
                .chain(self.0.layers.iter().copied())
                .map(|n| (n.to_string(), Section::default()))
                .collect(),
            ..File::default()
        };
        while let Some(key) = map.next_key_seed(Key(self.0))? {
            match key.as_str() {
                "description" => f.description = Some(map.next_value()?),
                "stop_time" => f.stop_time = Some(map.next_value()?),
                "step" => f.step = Some(map.next_value()?),
                "output_interval" => f.output_interval = Some(map.next_value()?),
                "fmus" => f.fmus = map.next_value()?,
                TUNING => f.tunings = map.next_value()?,
                k => match f.tables.iter_mut().find(|(n, _)| n == k) {
                    Some((_, t)) => *t = map.next_value()?,
                    None => f.extra.push((key, map.next_value()?)),
                },
            }
        }
        if f.description.is_none() {
            return Err(de::Error::missing_field("description"));
        }
        if f.stop_time.is_none() {
            return Err(de::Error::missing_field("stop_time"));
        }
        Ok(f)
    }
}

const DEFAULT_INTERVAL: f64 = 0.1;

/// The largest scenario file read: the standard ones are 1-4 KB; a
/// thousand times a long one leaves room for any hand-written case.
const MAX_FILE: u64 = 4 << 20;

/// A parameter value as written, with where it was written.
#[derive(Clone, Debug)]
pub struct Setting {
    pub role: String,
    pub name: String,
    pub value: toml::Value,
    /// "file:line" or "--set".
    pub origin: String,
    /// The layer table it comes from (None: `[parameters]` or `--set`).
    pub layer: Option<String>,
}

/// A parameter of one model, as written: applied to every role whose FMU
/// has the modelIdentifier ([`Scenario::apply_tunings`]).
#[derive(Clone, Debug)]
pub struct Tuning {
    pub model_identifier: String,
    pub name: String,
    pub value: toml::Value,
    /// "file:line".
    pub origin: String,
    /// The layer table it comes from (None: `[tuning.MODEL]`).
    pub layer: Option<String>,
}

/// A study's own top-level value, as written.
#[derive(Clone, Debug)]
pub struct Extra {
    pub value: toml::Value,
    /// "file:line".
    pub origin: String,
}

#[derive(Clone, Debug)]
pub struct Scenario {
    pub name: String,
    pub description: String,
    pub stop_time: f64,
    pub step: Option<f64>,
    pub output_interval: f64,
    /// role -> FMU path (resolved).
    pub fmus: Vec<(String, PathBuf)>,
    pub settings: Vec<Setting>,
    /// The tunings, not yet applied to a role.
    pub tunings: Vec<Tuning>,
    /// The format's own keys that the file sets.
    pub extra: BTreeMap<String, Extra>,
}

fn line_of(text: &str, pos: usize) -> usize {
    text[..pos.min(text.len())].matches('\n').count() + 1
}

impl Scenario {
    /// Read a scenario file of `format`; `fmu_dir` resolves bare FMU file
    /// names.
    pub fn load(path: &Path, fmu_dir: &Path, format: &Format) -> Result<Scenario, String> {
        let text = fmi_export::files::read_text(path, MAX_FILE)?;
        let f: File = Reader(format)
            .deserialize(toml::Deserializer::new(&text))
            .map_err(|e| {
                let line = e
                    .span()
                    .map(|s| format!(":{}", line_of(&text, s.start)))
                    .unwrap_or_default();
                format!("{}{line}: {}", path.display(), e.message())
            })?;
        let at = |line: usize| format!("{}:{line}", path.display());
        let stop_time = f.stop_time.unwrap_or_default();
        let output_interval = f.output_interval.unwrap_or(DEFAULT_INTERVAL);
        if !(stop_time > 0.0 && stop_time.is_finite()) {
            return Err(format!(
                "{}: stop_time must be a positive number",
                path.display()
            ));
        }
        if !(output_interval > 0.0 && output_interval.is_finite()) {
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
        // A [fmus] table lists the whole system; without one, the format's
        // default system from the FMU directory.
        let fmus: Vec<(String, PathBuf)> = if f.fmus.is_empty() {
            format
                .default_fmus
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
        let mut tunings: Vec<Tuning> = Vec::new();
        let mut sections = vec![(TUNING.to_string(), None, f.tunings)];
        for (section, tables) in f.tables {
            let layer = (section != "parameters").then(|| section.clone());
            if !tables.tunings.is_empty() && layer.is_none() {
                return Err(format!(
                    "{}: [parameters.{TUNING}]: the tunings of a model go in [{TUNING}.MODEL]",
                    path.display()
                ));
            }
            for (role, table) in tables.roles {
                if !fmus.iter().any(|(r, _)| *r == role) {
                    return Err(format!(
                        "{}: [{section}.{role}]: no FMU has the role {role:?}",
                        path.display()
                    ));
                }
                for (name, v) in table {
                    let line = line_of(&text, v.span().start);
                    if let Some(o) = settings.iter().find(|o| o.role == role && o.name == name) {
                        let first = o.layer.as_deref().unwrap_or("parameters");
                        return Err(format!(
                            "{}: {role}.{name} is set in both [{first}.{role}] ({}) and [{section}.{role}]",
                            at(line),
                            o.origin
                        ));
                    }
                    settings.push(Setting {
                        role: role.clone(),
                        name,
                        value: v.into_inner(),
                        origin: at(line),
                        layer: layer.clone(),
                    });
                }
            }
            sections.push((format!("{section}.{TUNING}"), layer, tables.tunings));
        }
        for (section, layer, tables) in sections {
            for (model, table) in tables {
                for (name, v) in table {
                    let origin = at(line_of(&text, v.span().start));
                    if let Some(o) = tunings
                        .iter()
                        .find(|o| o.model_identifier == model && o.name == name)
                    {
                        return Err(format!(
                            "{origin}: {model}.{name} is set in both [{}.{model}] ({}) and [{section}.{model}]",
                            o.layer.as_ref().map_or(TUNING.to_string(), |l| format!("{l}.{TUNING}")),
                            o.origin
                        ));
                    }
                    tunings.push(Tuning {
                        model_identifier: model.clone(),
                        name,
                        value: v.into_inner(),
                        origin,
                        layer: layer.clone(),
                    });
                }
            }
        }
        let extra = f
            .extra
            .into_iter()
            .map(|(k, v)| {
                let origin = at(line_of(&text, v.span().start));
                (
                    k,
                    Extra {
                        value: v.into_inner(),
                        origin,
                    },
                )
            })
            .collect();
        Ok(Scenario {
            name: path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default(),
            description: f.description.unwrap_or_default(),
            stop_time,
            step: f.step,
            output_interval,
            fmus,
            settings,
            tunings,
            extra,
        })
    }

    /// Drop the settings of `layer`, so those parameters keep the FMUs'
    /// defaults.
    pub fn drop_layer(&mut self, layer: &str) {
        self.settings.retain(|s| s.layer.as_deref() != Some(layer));
        self.tunings.retain(|s| s.layer.as_deref() != Some(layer));
    }

    /// Turn the tunings into settings of the roles whose FMU has their
    /// modelIdentifier (`members`: role, modelIdentifier), once the FMUs
    /// are known. A tuning no member's model has is dropped; one of a name
    /// that a `--set` gives is overridden by it; one of a name that a table
    /// of the role also sets is an error naming both lines.
    pub fn apply_tunings(&mut self, members: &[(&str, &str)]) -> Result<(), String> {
        for t in std::mem::take(&mut self.tunings) {
            for (role, _) in members.iter().filter(|(_, m)| *m == t.model_identifier) {
                match self.settings.iter().find(|s| s.role == *role && s.name == t.name) {
                    Some(s) if s.origin == "--set" => continue,
                    Some(s) => {
                        return Err(format!(
                            "{}: {}.{} is set in both [{}.{role}] ({}) and [{TUNING}.{}] ({role} is {})",
                            t.origin,
                            role,
                            t.name,
                            s.layer.as_deref().unwrap_or("parameters"),
                            s.origin,
                            t.model_identifier,
                            t.model_identifier
                        ))
                    }
                    None => self.settings.push(Setting {
                        role: role.to_string(),
                        name: t.name.clone(),
                        value: t.value.clone(),
                        origin: t.origin.clone(),
                        layer: t.layer.clone(),
                    }),
                }
            }
        }
        Ok(())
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
            layer: None,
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

    const STUDY: Format = Format {
        default_fmus: &[("a", "A.fmu")],
        layers: &["variant"],
        keys: &["note"],
    };

    fn load(text: &str) -> Result<Scenario, String> {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("s.toml");
        std::fs::write(&p, text).unwrap();
        Scenario::load(&p, Path::new("/fmu"), &STUDY)
    }

    #[test]
    fn a_format_adds_keys_and_layers() {
        let s = load("description = \"x\"\nstop_time = 1.0\nnote = 3\n[parameters.a]\nk = 1\n[variant.a]\nm = 2\n").unwrap();
        assert_eq!(s.fmus, [("a".to_string(), PathBuf::from("/fmu/A.fmu"))]);
        assert_eq!(s.output_interval, DEFAULT_INTERVAL);
        assert_eq!(s.extra["note"].value, toml::Value::Integer(3));
        assert!(s.extra["note"].origin.ends_with("s.toml:3"));
        let layers: Vec<_> = s.settings.iter().map(|x| x.layer.clone()).collect();
        assert_eq!(layers, [None, Some("variant".to_string())]);
        let mut s = s;
        s.drop_layer("variant");
        assert_eq!(s.settings.len(), 1);
        let e = load("description = \"x\"\nstop_time = 1.0\nnotes = 3\n").unwrap_err();
        assert!(e.contains("s.toml:3: unknown field `notes`"), "{e}");
        assert!(
            e.contains("`output_interval`, `note`, `fmus`, `parameters`, `tuning`, `variant`"),
            "{e}"
        );
        let e = load("description = \"x\"\n").unwrap_err();
        assert!(e.contains("missing field `stop_time`"), "{e}");
    }

    const PAIR: Format = Format {
        default_fmus: &[("a", "A.fmu"), ("b", "B.fmu")],
        layers: &["variant"],
        keys: &[],
    };

    fn load_pair(text: &str) -> Result<Scenario, String> {
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("s.toml");
        std::fs::write(&p, text).unwrap();
        Scenario::load(&p, Path::new("/fmu"), &PAIR)
    }

    fn set_of(s: &Scenario) -> Vec<(String, String, Option<String>, String)> {
        s.settings
            .iter()
            .map(|x| {
                let line = x.origin.rsplit(':').next().unwrap().to_string();
                (x.role.clone(), x.name.clone(), x.layer.clone(), line)
            })
            .collect()
    }

    #[test]
    fn tunings_apply_to_the_roles_of_their_model_only() {
        let text = "description = \"x\"\nstop_time = 1.0\n[parameters.a]\nk = 1\n\
                    [tuning.Osc]\ngain = 2\n[tuning.Other]\nq = 3\n\
                    [variant.tuning.Osc]\nmode = 4\n";
        let mut s = load_pair(text).unwrap();
        assert_eq!(s.tunings.len(), 3);
        // Both roles play Osc; no member is Other: its tuning is dropped.
        s.apply_tunings(&[("a", "Osc"), ("b", "Osc")]).unwrap();
        let v = Some("variant".to_string());
        assert_eq!(
            set_of(&s),
            [
                ("a".into(), "k".into(), None, "4".into()),
                ("a".into(), "gain".into(), None, "6".into()),
                ("b".into(), "gain".into(), None, "6".into()),
                ("a".into(), "mode".into(), v.clone(), "10".into()),
                ("b".into(), "mode".into(), v, "10".into()),
            ]
        );
        assert!(s.tunings.is_empty());
        // Dropping the layer drops its tunings.
        let mut s = load_pair(text).unwrap();
        s.drop_layer("variant");
        s.apply_tunings(&[("a", "Osc"), ("b", "Lin")]).unwrap();
        assert_eq!(set_of(&s).len(), 2);
    }

    #[test]
    fn a_set_overrides_a_tuning_and_a_table_conflicts_with_it() {
        let text = "description = \"x\"\nstop_time = 1.0\n[tuning.Osc]\ngain = 2\n";
        let mut s = load_pair(text).unwrap();
        s.add_set("a.gain=5").unwrap();
        s.apply_tunings(&[("a", "Osc"), ("b", "Lin")]).unwrap();
        assert_eq!(s.settings.len(), 1);
        assert_eq!(s.settings[0].origin, "--set");
        let text = "description = \"x\"\nstop_time = 1.0\n[parameters.a]\ngain = 1\n[tuning.Osc]\ngain = 2\n";
        let mut s = load_pair(text).unwrap();
        let e = s.apply_tunings(&[("a", "Osc")]).unwrap_err();
        assert!(
            e.contains("s.toml:6: a.gain is set in both [parameters.a] (")
                && e.contains("s.toml:4)"),
            "{e}"
        );
        let e = load_pair("description = \"x\"\nstop_time = 1.0\n[tuning.Osc]\ngain = 2\n[variant.tuning.Osc]\ngain = 3\n").unwrap_err();
        assert!(
            e.contains("s.toml:6: Osc.gain is set in both [tuning.Osc]"),
            "{e}"
        );
        let e =
            load_pair("description = \"x\"\nstop_time = 1.0\n[parameters.tuning.Osc]\ngain = 2\n")
                .unwrap_err();
        assert!(e.contains("go in [tuning.MODEL]"), "{e}");
        let e = load_pair("description = \"x\"\nstop_time = 1.0\n[tuning]\nOsc = 2\n").unwrap_err();
        assert!(e.contains("s.toml:4"), "{e}");
    }
}
