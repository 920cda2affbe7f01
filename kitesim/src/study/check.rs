//! Every parameter of a study against the FMUs' modelDescriptions before
//! any run starts: the name exists, is a parameter, the value's type fits
//! and it lies within the declared min/max; and each scenario with each
//! controller is prepared once (FMUs loaded, system wired).

use super::file::{Param, StudyFile};
use crate::run::{self, FmuCache};
use fmi_master::md::Variable;
use fmi_master::scenario::{typed, Scenario, Setting, Value};
use std::path::{Path, PathBuf};

/// A scenario of the study, loaded.
#[derive(Clone, Debug)]
pub struct ScenarioInfo {
    pub name: String,
    pub path: PathBuf,
    /// The scenario file whose run's mean flow this one flies at.
    pub constant_flow_of: Option<PathBuf>,
    /// role -> FMU file, as the scenario resolves them.
    pub fmus: Vec<(String, PathBuf)>,
    /// The files the scenario's own settings name by a path, with each
    /// controller of the study (its tunings may name others).
    pub files: Vec<ScenarioFile>,
}

/// A file a scenario's setting names: `role.name` reads `path`.
#[derive(Clone, Debug)]
pub struct ScenarioFile {
    pub controller: String,
    pub role: String,
    pub name: String,
    pub path: PathBuf,
}

/// Load a scenario of the study with a controller's FMU.
pub fn scenario(
    path: &Path,
    fmu_dir: &Path,
    controller: Option<&Path>,
) -> Result<Scenario, String> {
    let mut s = crate::scenario::load(path, fmu_dir)?;
    if let Some(c) = controller {
        s.replace_fmu(&format!("{}={}", super::CONTROLLER_ROLE, c.display()))?;
    }
    Ok(s)
}

/// Check the study against its FMUs; the scenarios, loaded.
pub fn check(f: &StudyFile, fmu_dir: &Path, cache: &FmuCache) -> Result<Vec<ScenarioInfo>, String> {
    let mut infos = Vec::new();
    for sref in &f.scenarios {
        let s = crate::scenario::load(&sref.path, fmu_dir)
            .map_err(|e| format!("{e} (scenario of {})", sref.origin))?;
        let study = crate::scenario::Study::of(&s)?;
        let dir = sref.path.parent().unwrap_or(Path::new("/"));
        let mut files = Vec::new();
        for c in &f.controllers {
            let s = scenario(&sref.path, fmu_dir, c.fmu.as_deref())?;
            let with = |e: String| format!("scenario {}, controller {}: {e}", s.name, c.name);
            check_values(f, &s, cache).map_err(with)?;
            // Each scenario's system once, with the study's fixed settings:
            // FMUs load, the system wires, the run fits the limits.
            let mut s2 = s.clone();
            for (p, v) in &f.set {
                for (role, name) in &p.targets {
                    s2.add_set(&f.set_arg(role, name, v))?;
                }
            }
            let p = run::prepare(s2, cache, f.stop, None).map_err(with)?;
            p.check_limits(&run::LIMITS, true).map_err(with)?;
            files.extend(scenario_files(&p.scenario, &c.name).map_err(with)?);
        }
        infos.push(ScenarioInfo {
            name: s.name.clone(),
            path: sref.path.clone(),
            constant_flow_of: study
                .constant_flow_of
                .map(|n| dir.join(format!("{n}.toml"))),
            fmus: s.fmus.clone(),
            files,
        });
    }
    Ok(infos)
}

/// The files the scenario's settings (its tunings applied) name by a
/// path, relative to the working directory as in `kitesim run`; those the
/// study sets are not the scenario's.
fn scenario_files(s: &Scenario, controller: &str) -> Result<Vec<ScenarioFile>, String> {
    let mut files = Vec::new();
    for x in s.settings.iter().filter(|x| x.origin != "--set") {
        let toml::Value::String(v) = &x.value else {
            continue;
        };
        let Some(p) = kite_interface::files::named_path(&x.name, v) else {
            continue;
        };
        let path = std::path::absolute(p).map_err(|e| format!("{}: {v}: {e}", x.origin))?;
        if !path.is_file() {
            return Err(format!(
                "{}: {}.{} = {v}: {} is not a file",
                x.origin,
                x.role,
                x.name,
                path.display()
            ));
        }
        files.push(ScenarioFile {
            controller: controller.into(),
            role: x.role.clone(),
            name: x.name.clone(),
            path,
        });
    }
    Ok(files)
}

/// The values of the study (fixed, varied, seeds, the constant flow) for
/// every FMU parameter they set.
fn check_values(f: &StudyFile, s: &Scenario, cache: &FmuCache) -> Result<(), String> {
    let mut checks: Vec<(&Param, toml::Value)> = Vec::new();
    for (p, v) in &f.set {
        checks.push((p, v.clone()));
    }
    for a in f.grid.iter().chain(f.linked.iter().flatten()) {
        checks.extend(a.values.iter().map(|v| (&a.param, v.clone())));
    }
    for (p, lo, hi) in f.random.iter().flat_map(|r| &r.ranges) {
        checks.push((p, toml::Value::Float(*lo)));
        checks.push((p, toml::Value::Float(*hi)));
    }
    let seed_param;
    if let Some((seeds, origin)) = &f.seeds {
        seed_param = Param {
            name: "seeds".into(),
            targets: vec![(super::SEED.0.into(), super::SEED.1.into())],
            origin: origin.clone(),
        };
        checks.extend(
            seeds
                .iter()
                .map(|s| (&seed_param, toml::Value::Integer(*s))),
        );
    }
    for (p, v) in checks {
        for (role, name) in &p.targets {
            let setting = Setting {
                role: role.clone(),
                name: name.clone(),
                value: v.clone(),
                origin: p.origin.clone(),
                layer: None,
            };
            let fmu = model(s, role, &p.origin, cache)?;
            let md = &fmu.md;
            let (idx, value) = typed(&setting, md)?;
            within(&value, &md.variables[idx], &md.model_identifier)
                .map_err(|e| format!("{}: {role}.{name} = {}: {e}", p.origin, text(&v)))?;
            if let Some(file) = f.file_of(name, &v).filter(|file| !file.is_file()) {
                return Err(format!(
                    "{}: {role}.{name} = {}: {} is not a file",
                    p.origin,
                    text(&v),
                    file.display()
                ));
            }
        }
    }
    Ok(())
}

/// The modelDescription of a role's FMU.
fn model(
    s: &Scenario,
    role: &str,
    origin: &str,
    cache: &FmuCache,
) -> Result<std::sync::Arc<fmi_master::fmu::Fmu>, String> {
    let Some((_, path)) = s.fmus.iter().find(|(r, _)| r == role) else {
        let roles: Vec<&str> = s.fmus.iter().map(|(r, _)| r.as_str()).collect();
        return Err(format!(
            "{origin}: no FMU has the role {role:?} (roles: {})",
            roles.join(", ")
        ));
    };
    if !path.exists() {
        return Err(format!(
            "{role}: {} does not exist (package the FMUs with `cargo xtask fmu`, or give --fmu-dir)",
            path.display()
        ));
    }
    cache.get(path).map_err(|e| format!("{role}: {e}"))
}

/// A Real or Integer value against the variable's declared min and max.
pub fn within(v: &Value, var: &Variable, model: &str) -> Result<(), String> {
    let x = match v {
        Value::Real(x) => *x,
        Value::Integer(i) => *i as f64,
        _ => return Ok(()),
    };
    let bound = |b: &Option<String>| b.as_deref().and_then(|t| t.trim().parse::<f64>().ok());
    if let Some(min) = bound(&var.min).filter(|m| x < *m) {
        return Err(format!("below the declared min {min} of {model}"));
    }
    if let Some(max) = bound(&var.max).filter(|m| x > *m) {
        return Err(format!("above the declared max {max} of {model}"));
    }
    Ok(())
}

/// A value as `--set` text, read back to the same value: a Real as the
/// shortest text that round-trips.
pub fn text(v: &toml::Value) -> String {
    match v {
        toml::Value::Float(x) => format!("{x:?}"),
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}
