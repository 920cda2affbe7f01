//! Study files (TOML): what to run, read and checked for its own
//! consistency (the FMUs are checked in [`super::check`]).
//!
//! ```toml
//! scenario = "msr-125"            # or: scenarios = ["msr-125", "adcp-125"]
//! stop = 600                      # optional, else each scenario's stop time
//! seeds = [1, 2, 3, 4]            # optional: sets flow.turbulence.seed
//! controllers = { stock = "", alt = "path/to/Alt.fmu" }   # optional; "" is the stock FMU
//! [bind]                          # optional: one name for several parameters
//! "tether_length" = ["plant.tether.initial_length", "controller.spool.mean_length"]
//! [set]                           # fixed settings, "ROLE.NAME" = value
//! "controller.path.mean_azimuth" = 0.0
//! [grid]                          # full factorial over each list
//! "controller.path.mean_elevation" = [0.2, 0.3, 0.4]
//! [[linked]]                      # varied together: lists of equal length
//! "plant.tether.initial_length" = [100, 150, 200]
//! "controller.spool.mean_length" = [100, 150, 200]
//! [random]                        # Latin hypercube, seeded
//! n = 20
//! seed = 7
//! "controller.path.b" = [1.2, 2.0]
//! ```
//! A parameter is `ROLE.NAME` or a name of `[bind]`, which sets each of
//! its `ROLE.NAME`s to the same value. Paths (scenario files, controller
//! FMUs, the value of a parameter that names a file by a path, such as
//! `plant.vehicle.surface_file`) are relative to the study file. Every
//! error names file:line.

use indexmap::IndexMap;
use serde::Deserialize;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// The largest study file read (a hand-written one is a few KB).
const MAX_FILE: u64 = 4 << 20;

type List = Spanned<Vec<Spanned<toml::Value>>>;

/// The file as written.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    scenario: Option<Spanned<String>>,
    scenarios: Option<Spanned<Vec<Spanned<String>>>>,
    stop: Option<Spanned<f64>>,
    seeds: Option<Spanned<Vec<Spanned<i64>>>>,
    controllers: Option<Spanned<IndexMap<String, Spanned<String>>>>,
    #[serde(default)]
    bind: IndexMap<String, Spanned<Vec<Spanned<String>>>>,
    #[serde(default)]
    set: IndexMap<String, Spanned<toml::Value>>,
    #[serde(default)]
    grid: IndexMap<String, List>,
    #[serde(default)]
    linked: Vec<Spanned<IndexMap<String, List>>>,
    random: Option<Spanned<IndexMap<String, Spanned<toml::Value>>>>,
}

/// A study's parameter: a `ROLE.NAME` or a `[bind]` name, with the FMU
/// parameters it sets.
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    /// As written: the column of runs.csv.
    pub name: String,
    /// (role, FMU variable name) it sets.
    pub targets: Vec<(String, String)>,
    /// "file:line" of where it is given a value.
    pub origin: String,
}

/// A parameter and its values.
#[derive(Clone, Debug)]
pub struct Axis {
    pub param: Param,
    pub values: Vec<toml::Value>,
}

/// `[random]`: `n` Latin-hypercube samples of the ranges, seeded.
#[derive(Clone, Debug)]
pub struct Random {
    pub n: usize,
    pub seed: u64,
    /// (parameter, low, high).
    pub ranges: Vec<(Param, f64, f64)>,
}

/// A controller of the study: its name, and its FMU (None: the stock FMU
/// the scenario names).
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    pub name: String,
    pub fmu: Option<PathBuf>,
    pub origin: String,
}

/// A scenario of the study: a name in the scenario directory or a file
/// path relative to the study file, resolved.
#[derive(Clone, Debug)]
pub struct ScenarioRef {
    pub path: PathBuf,
    pub origin: String,
}

/// A study file, read and checked on its own.
#[derive(Clone, Debug)]
pub struct StudyFile {
    /// Absolute.
    pub path: PathBuf,
    pub scenarios: Vec<ScenarioRef>,
    pub stop: Option<f64>,
    pub seeds: Option<(Vec<i64>, String)>,
    pub controllers: Vec<Controller>,
    pub set: Vec<(Param, toml::Value)>,
    pub grid: Vec<Axis>,
    pub linked: Vec<Vec<Axis>>,
    pub random: Option<Random>,
}

impl StudyFile {
    /// The file a value of the FMU parameter `name` names by a path
    /// ([`kite_interface::files`]), relative to the study file.
    pub fn file_of(&self, name: &str, v: &toml::Value) -> Option<PathBuf> {
        let toml::Value::String(s) = v else {
            return None;
        };
        let p = kite_interface::files::named_path(name, s)?;
        Some(self.path.parent().unwrap_or(Path::new("/")).join(p))
    }

    /// `ROLE.NAME=VALUE` for `--set`, a file's path resolved.
    pub fn set_arg(&self, role: &str, name: &str, v: &toml::Value) -> String {
        match self.file_of(name, v) {
            Some(p) => format!("{role}.{name}={}", p.display()),
            None => format!("{role}.{name}={}", super::check::text(v)),
        }
    }

    /// The varied parameters, in the order of runs.csv: `[grid]`, each
    /// `[[linked]]`, `[random]`, each in the order written.
    pub fn varied(&self) -> Vec<&Param> {
        let grid = self.grid.iter().map(|a| &a.param);
        let linked = self.linked.iter().flatten().map(|a| &a.param);
        let random = self
            .random
            .iter()
            .flat_map(|r| r.ranges.iter().map(|x| &x.0));
        grid.chain(linked).chain(random).collect()
    }
}

fn line_of(text: &str, pos: usize) -> usize {
    text[..pos.min(text.len())].matches('\n').count() + 1
}

/// Where things are written in one file.
struct Src<'a> {
    path: &'a Path,
    text: &'a str,
}

impl Src<'_> {
    fn at(&self, span: std::ops::Range<usize>) -> String {
        format!("{}:{}", self.path.display(), line_of(self.text, span.start))
    }
}

/// Read a study file; `scenario_dir` resolves scenario names.
pub fn load(path: &Path, scenario_dir: &Path) -> Result<StudyFile, String> {
    let path = path
        .canonicalize()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let text = fmi_export::files::read_text(&path, MAX_FILE)?;
    let raw: Raw = toml::from_str(&text).map_err(|e| {
        let line = e
            .span()
            .map(|s| format!(":{}", line_of(&text, s.start)))
            .unwrap_or_default();
        format!("{}{line}: {}", path.display(), e.message().trim_end())
    })?;
    let src = Src {
        path: &path,
        text: &text,
    };
    let base = path.parent().unwrap_or(Path::new("/")).to_path_buf();
    let scenarios = scenarios(&raw, &src, &base, scenario_dir)?;
    let stop = match &raw.stop {
        Some(s) if !(*s.get_ref() > 0.0 && s.get_ref().is_finite()) => {
            return Err(format!(
                "{}: stop must be a positive number of seconds",
                src.at(s.span())
            ))
        }
        s => s.as_ref().map(|s| *s.get_ref()),
    };
    let seeds = match &raw.seeds {
        None => None,
        Some(s) => {
            let values: Vec<i64> = s.get_ref().iter().map(|v| *v.get_ref()).collect();
            if values.is_empty() {
                return Err(format!("{}: seeds: the list is empty", src.at(s.span())));
            }
            if let Some(d) = repeated(&values) {
                return Err(format!(
                    "{}: seeds: {} is listed twice",
                    src.at(s.span()),
                    values[d]
                ));
            }
            Some((values, src.at(s.span())))
        }
    };
    let controllers = controllers(&raw, &src, &base)?;
    let binds = binds(&raw, &src)?;
    let param = |name: &str, origin: String| resolve(name, origin, &binds);
    let mut set = Vec::new();
    for (name, v) in &raw.set {
        set.push((param(name, src.at(v.span()))?, v.get_ref().clone()));
    }
    let mut grid = Vec::new();
    for (name, list) in &raw.grid {
        grid.push(axis(name, list, &src, "[grid]", &param)?);
    }
    let mut linked = Vec::new();
    for table in &raw.linked {
        let axes = table
            .get_ref()
            .iter()
            .map(|(name, list)| axis(name, list, &src, "[[linked]]", &param))
            .collect::<Result<Vec<_>, _>>()?;
        let Some(first) = axes.first() else {
            return Err(format!(
                "{}: [[linked]] has no parameter",
                src.at(table.span())
            ));
        };
        if let Some(a) = axes.iter().find(|a| a.values.len() != first.values.len()) {
            return Err(format!(
                "{}: [[linked]]: {} has {} values, {} has {}: linked lists must be of equal length",
                a.param.origin,
                a.param.name,
                a.values.len(),
                first.param.name,
                first.values.len()
            ));
        }
        linked.push(axes);
    }
    let random = raw
        .random
        .as_ref()
        .map(|r| random(r, &src, &param))
        .transpose()?;
    let f = StudyFile {
        path: path.clone(),
        scenarios,
        stop,
        seeds,
        controllers,
        set,
        grid,
        linked,
        random,
    };
    once_each(&f)?;
    Ok(f)
}

/// The index of the first value that repeats an earlier one.
fn repeated<T: PartialEq>(values: &[T]) -> Option<usize> {
    (1..values.len()).find(|&i| values[..i].contains(&values[i]))
}

fn scenarios(raw: &Raw, src: &Src, base: &Path, dir: &Path) -> Result<Vec<ScenarioRef>, String> {
    let names: Vec<&Spanned<String>> = match (&raw.scenario, &raw.scenarios) {
        (Some(_), Some(s)) => {
            return Err(format!(
                "{}: give either scenario or scenarios, not both",
                src.at(s.span())
            ))
        }
        (Some(s), None) => vec![s],
        (None, Some(s)) if s.get_ref().is_empty() => {
            return Err(format!(
                "{}: scenarios: the list is empty",
                src.at(s.span())
            ))
        }
        (None, Some(s)) => s.get_ref().iter().collect(),
        (None, None) => {
            return Err(format!(
                "{}: no scenario: give scenario = \"NAME\" or scenarios = [...]",
                src.path.display()
            ))
        }
    };
    let mut out: Vec<ScenarioRef> = Vec::new();
    for n in names {
        let origin = src.at(n.span());
        let name = n.get_ref();
        // A name is looked up in the scenario directory; a path (a .toml
        // file or with a directory) is relative to the study file.
        let path = if name.ends_with(".toml") || name.contains('/') {
            base.join(name)
        } else {
            dir.join(format!("{name}.toml"))
        };
        if !path.is_file() {
            return Err(format!(
                "{origin}: scenario {name:?}: no such file {} (see `kitesim list`)",
                path.display()
            ));
        }
        if let Some(o) = out.iter().find(|o| o.path == path) {
            return Err(format!(
                "{origin}: scenario {name:?} is listed twice (also at {})",
                o.origin
            ));
        }
        out.push(ScenarioRef { path, origin });
    }
    Ok(out)
}

fn controllers(raw: &Raw, src: &Src, base: &Path) -> Result<Vec<Controller>, String> {
    let Some(table) = &raw.controllers else {
        return Ok(vec![Controller {
            name: "stock".into(),
            fmu: None,
            origin: src.path.display().to_string(),
        }]);
    };
    if table.get_ref().is_empty() {
        return Err(format!(
            "{}: controllers: the table is empty",
            src.at(table.span())
        ));
    }
    let mut out = Vec::new();
    for (name, file) in table.get_ref() {
        let origin = src.at(file.span());
        // The name is a directory of the bundle and a column value.
        let ok = !name.is_empty()
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
            && !name.starts_with('.');
        if !ok {
            return Err(format!(
                "{origin}: controller name {name:?}: use letters, digits, '_', '-' and '.'"
            ));
        }
        let fmu = match file.get_ref().as_str() {
            "" => None,
            f => {
                let p = base.join(f);
                if !p.is_file() {
                    return Err(format!(
                        "{origin}: controller {name}: no such FMU {}",
                        p.display()
                    ));
                }
                Some(p)
            }
        };
        out.push(Controller {
            name: name.clone(),
            fmu,
            origin,
        });
    }
    Ok(out)
}

/// `[bind]`: name -> its (role, name) targets and where it is written.
type Binds = Vec<(String, Vec<(String, String)>, String)>;

fn binds(raw: &Raw, src: &Src) -> Result<Binds, String> {
    let mut out = Binds::new();
    for (name, list) in &raw.bind {
        let origin = src.at(list.span());
        if list.get_ref().is_empty() {
            return Err(format!("{origin}: [bind] {name}: the list is empty"));
        }
        let mut targets = Vec::new();
        for t in list.get_ref() {
            let target = role_name(t.get_ref()).ok_or_else(|| {
                format!(
                    "{}: [bind] {name}: {:?} is not ROLE.NAME",
                    src.at(t.span()),
                    t.get_ref()
                )
            })?;
            if targets.contains(&target) {
                return Err(format!(
                    "{}: [bind] {name}: {} is listed twice",
                    src.at(t.span()),
                    t.get_ref()
                ));
            }
            targets.push(target);
        }
        out.push((name.clone(), targets, origin));
    }
    Ok(out)
}

fn role_name(s: &str) -> Option<(String, String)> {
    let (role, name) = s.split_once('.')?;
    (!role.is_empty() && !name.is_empty()).then(|| (role.to_string(), name.to_string()))
}

/// A parameter as written: a `[bind]` name, else `ROLE.NAME`.
fn resolve(name: &str, origin: String, binds: &Binds) -> Result<Param, String> {
    if let Some((_, targets, _)) = binds.iter().find(|b| b.0 == name) {
        return Ok(Param {
            name: name.to_string(),
            targets: targets.clone(),
            origin,
        });
    }
    let target = role_name(name).ok_or_else(|| {
        format!("{origin}: {name:?}: expected ROLE.NAME (e.g. plant.tether.initial_length) or a name of [bind]")
    })?;
    Ok(Param {
        name: name.to_string(),
        targets: vec![target],
        origin,
    })
}

fn axis(
    name: &str,
    list: &List,
    src: &Src,
    table: &str,
    param: &dyn Fn(&str, String) -> Result<Param, String>,
) -> Result<Axis, String> {
    let origin = src.at(list.span());
    let values: Vec<toml::Value> = list.get_ref().iter().map(|v| v.get_ref().clone()).collect();
    if values.is_empty() {
        return Err(format!("{origin}: {table} {name}: the list is empty"));
    }
    if let Some(i) = repeated(&values) {
        return Err(format!(
            "{}: {table} {name}: {} is listed twice",
            src.at(list.get_ref()[i].span()),
            values[i]
        ));
    }
    Ok(Axis {
        param: param(name, origin)?,
        values,
    })
}

fn random(
    r: &Spanned<IndexMap<String, Spanned<toml::Value>>>,
    src: &Src,
    param: &dyn Fn(&str, String) -> Result<Param, String>,
) -> Result<Random, String> {
    let at = src.at(r.span());
    let whole = |key: &str| -> Result<u64, String> {
        match r.get_ref().get(key) {
            None => Err(format!("{at}: [random] needs {key} = N")),
            Some(v) => match v.get_ref() {
                toml::Value::Integer(i) if *i >= 0 => Ok(*i as u64),
                _ => Err(format!(
                    "{}: [random] {key}: expected a non-negative integer",
                    src.at(v.span())
                )),
            },
        }
    };
    let n = whole("n")?;
    let seed = whole("seed")?;
    if n == 0 {
        return Err(format!(
            "{}: [random] n: must be at least 1",
            src.at(r.get_ref()["n"].span())
        ));
    }
    let mut ranges = Vec::new();
    for (name, v) in r.get_ref() {
        if name == "n" || name == "seed" {
            continue;
        }
        let origin = src.at(v.span());
        let number = |x: &toml::Value| match x {
            toml::Value::Float(f) if f.is_finite() => Some(*f),
            toml::Value::Integer(i) => Some(*i as f64),
            _ => None,
        };
        let bounds = match v.get_ref() {
            toml::Value::Array(a) if a.len() == 2 => number(&a[0]).zip(number(&a[1])),
            _ => None,
        };
        let Some((lo, hi)) = bounds.filter(|(lo, hi)| lo < hi) else {
            return Err(format!(
                "{origin}: [random] {name}: expected [LOW, HIGH], two numbers with LOW < HIGH"
            ));
        };
        ranges.push((param(name, origin)?, lo, hi));
    }
    if ranges.is_empty() {
        return Err(format!("{at}: [random] has no parameter range"));
    }
    Ok(Random {
        n: n as usize,
        seed,
        ranges,
    })
}

/// Every FMU parameter is set in one place of the study only.
fn once_each(f: &StudyFile) -> Result<(), String> {
    let fixed = f.set.iter().map(|(p, _)| p);
    let mut seen: Vec<(&(String, String), &Param)> = Vec::new();
    for p in fixed.chain(f.varied()) {
        for t in &p.targets {
            if let Some((_, o)) = seen.iter().find(|(x, _)| *x == t) {
                return Err(format!(
                    "{}: {}.{} is set twice (also by {} at {})",
                    p.origin, t.0, t.1, o.name, o.origin
                ));
            }
            seen.push((t, p));
        }
    }
    if let Some((_, origin)) = &f.seeds {
        let (role, name) = super::SEED;
        if let Some((_, p)) = seen.iter().find(|(t, _)| t.0 == role && t.1 == name) {
            return Err(format!(
                "{}: {role}.{name} is set by seeds ({origin}) and by {}",
                p.origin, p.name
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(text: &str) -> (tempfile::TempDir, PathBuf) {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(d.path().join("msr-125.toml"), "").unwrap();
        std::fs::write(d.path().join("adcp-125.toml"), "").unwrap();
        let p = d.path().join("study.toml");
        std::fs::write(&p, text).unwrap();
        (d, p)
    }

    fn err(text: &str) -> String {
        let (d, p) = write(text);
        load(&p, d.path()).unwrap_err()
    }

    #[test]
    fn the_issue_example_is_read_in_order() {
        let (d, p) = write(
            r#"scenario = "msr-125"
stop = 600
seeds = [1, 2, 3, 4]
controllers = { stock = "" }
[set]
"controller.path.mean_azimuth" = 0.0
[grid]
"controller.path.mean_elevation" = [0.2, 0.3, 0.4]
[[linked]]
"plant.tether.initial_length" = [100, 150, 200]
"controller.spool.mean_length" = [100, 150, 200]
[random]
n = 20
seed = 7
"controller.path.b" = [1.2, 2.0]
"#,
        );
        let f = load(&p, d.path()).unwrap();
        assert_eq!(f.stop, Some(600.0));
        assert_eq!(f.seeds.as_ref().unwrap().0, [1, 2, 3, 4]);
        assert_eq!(f.controllers[0].name, "stock");
        let names: Vec<&str> = f.varied().iter().map(|p| p.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "controller.path.mean_elevation",
                "plant.tether.initial_length",
                "controller.spool.mean_length",
                "controller.path.b"
            ]
        );
        let r = f.random.unwrap();
        assert_eq!(
            (r.n, r.seed, r.ranges[0].1, r.ranges[0].2),
            (20, 7, 1.2, 2.0)
        );
        assert!(f.grid[0].param.origin.ends_with("study.toml:8"));
    }

    #[test]
    fn errors_name_file_and_line() {
        let e = err("scenario = \"msr-125\"\nstops = 3\n");
        assert!(
            e.contains("study.toml:2:") && e.contains("unknown field `stops`"),
            "{e}"
        );
        let e = err("scenario = \"msr-125\"\n[grid]\n\"plant.k\" = []\n");
        assert!(
            e.contains("study.toml:3: [grid] plant.k: the list is empty"),
            "{e}"
        );
        let e = err("scenario = \"msr-125\"\n[grid]\n\"plant.k\" = [1, 2, 1]\n");
        assert!(
            e.contains("study.toml:3: [grid] plant.k: 1 is listed twice"),
            "{e}"
        );
        let e = err("scenario = \"nope\"\n");
        assert!(
            e.contains("study.toml:1: scenario \"nope\": no such file"),
            "{e}"
        );
        let e = err(
            "scenario = \"msr-125\"\n\n[[linked]]\n\"plant.a\" = [1, 2]\n\"plant.b\" = [1, 2, 3]\n",
        );
        assert!(
            e.contains("study.toml:5: [[linked]]: plant.b has 3 values, plant.a has 2"),
            "{e}"
        );
        let e = err("scenario = \"msr-125\"\n[random]\nn = 3\n\"plant.a\" = [2, 1]\n");
        assert!(e.contains("study.toml:2: [random] needs seed"), "{e}");
        let e = err("scenario = \"msr-125\"\n[random]\nn = 3\nseed = 1\n\"plant.a\" = [2, 1]\n");
        assert!(
            e.contains("study.toml:5: [random] plant.a: expected [LOW, HIGH]"),
            "{e}"
        );
        let e = err("scenario = \"msr-125\"\n[set]\nlength = 3\n");
        assert!(
            e.contains("study.toml:3: \"length\": expected ROLE.NAME"),
            "{e}"
        );
        let e = err("scenario = \"msr-125\"\nstop = -1\n");
        assert!(e.contains("study.toml:2: stop must be a positive"), "{e}");
        let e = err("scenario = \"msr-125\"\nseeds = [1, \"x\"]\n");
        assert!(e.contains("study.toml:2:"), "{e}");
        let e = err("scenario = \"msr-125\"\ncontrollers = { alt = \"Alt.fmu\" }\n");
        assert!(
            e.contains("study.toml:2: controller alt: no such FMU"),
            "{e}"
        );
        let e = err("scenario = \"msr-125\"\nscenarios = [\"adcp-125\"]\n");
        assert!(
            e.contains("study.toml:2: give either scenario or scenarios"),
            "{e}"
        );
    }

    #[test]
    fn a_parameter_is_set_in_one_place_and_binds_count() {
        let e =
            err("scenario = \"msr-125\"\n[set]\n\"plant.a\" = 1\n[grid]\n\"plant.a\" = [1, 2]\n");
        assert!(
            e.contains("study.toml:5: plant.a is set twice (also by plant.a at ")
                && e.contains("study.toml:3)"),
            "{e}"
        );
        let text = "scenario = \"msr-125\"\n[bind]\nlength = [\"plant.l\", \"controller.l\"]\n[grid]\nlength = [1, 2]\n";
        let (d, p) = write(text);
        let f = load(&p, d.path()).unwrap();
        assert_eq!(f.grid[0].param.name, "length");
        assert_eq!(
            f.grid[0].param.targets,
            [
                ("plant".into(), "l".into()),
                ("controller".into(), "l".into())
            ]
        );
        let e = err(&format!("{text}[set]\n\"controller.l\" = 3\n"));
        assert!(e.contains("study.toml:5: controller.l is set twice"), "{e}");
        let e =
            err("scenario = \"msr-125\"\nseeds = [1]\n[grid]\n\"flow.turbulence.seed\" = [1, 2]\n");
        assert!(
            e.contains("study.toml:4: flow.turbulence.seed is set by seeds ("),
            "{e}"
        );
        let e = err("scenario = \"msr-125\"\n[bind]\nlength = [\"plant\"]\n");
        assert!(
            e.contains("study.toml:3: [bind] length: \"plant\" is not ROLE.NAME"),
            "{e}"
        );
    }
}
