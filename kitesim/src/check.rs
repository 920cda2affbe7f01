//! `kitesim check ROLE=PATH...`: can each FMU fill its role in the
//! standard system? The other roles are played by the FMUs given on the
//! same command line, else by the standard FMUs of the FMU directory. The
//! judgement is the contract crate's ([`kite_interface::fit`]); this
//! module reads the modelDescriptions and prints one problem per line:
//!
//! ```text
//! error: controller alt.fmu: `ctrl.aileron` is declared local; the plant needs it as an output
//! warning: controller alt.fmu: 17 Reals declare no unit, ...
//! ok: controller alt.fmu: can fill the role (1 warning)
//! ```

use crate::scenario::STANDARD_ROLES;
use fmi_master::md::ModelDescription;
use kite_interface::contract::Declared;
use kite_interface::fit::{self, Candidate, Problem, Severity};
use kite_interface::Role;
use std::path::{Path, PathBuf};

/// What `check` found: the lines to print, and whether every FMU can
/// fill its role.
pub struct Report {
    pub lines: Vec<String>,
    pub fits: bool,
}

/// One FMU to check, or one of the others.
struct Member {
    role: Role,
    path: PathBuf,
    md: ModelDescription,
}

/// `ROLE=PATH` of the command line.
fn target(arg: &str) -> Result<(Role, PathBuf), String> {
    let (role, path) = arg
        .split_once('=')
        .ok_or_else(|| format!("{arg:?}: expected ROLE=PATH (e.g. controller=alt.fmu)"))?;
    let r = Role::from_name(role).ok_or_else(|| {
        let names: Vec<&str> = Role::ALL.iter().map(|r| r.name()).collect();
        format!("{arg:?}: no role {role:?} (roles: {})", names.join(", "))
    })?;
    Ok((r, PathBuf::from(path)))
}

fn read(role: Role, path: PathBuf) -> Result<Member, String> {
    let md = fmi_master::fmu::read_model_description(&path)
        .map_err(|e| format!("{}: {e}", role.name()))?;
    Ok(Member { role, path, md })
}

/// The standard FMU of `role` in `fmu_dir`.
fn standard(role: Role, fmu_dir: &Path) -> Result<Member, String> {
    let file = STANDARD_ROLES
        .iter()
        .find(|(r, _)| *r == role.name())
        .map(|(_, f)| fmu_dir.join(f))
        .ok_or_else(|| format!("no standard FMU for the {}", role.name()))?;
    if !file.exists() {
        return Err(format!(
            "{}: {} does not exist (package the FMUs with `cargo xtask fmu`, give --fmu-dir DIR, or {}=PATH)",
            role.name(),
            file.display(),
            role.name()
        ));
    }
    read(role, file)
}

/// The contract crate's view of a modelDescription.
fn candidate(md: &ModelDescription) -> Candidate<'_> {
    Candidate {
        variables: md
            .variables
            .iter()
            .map(|v| Declared {
                name: &v.name,
                causality: v.causality.xml_name(),
                ty: v.ty.name(),
                unit: (!v.unit.is_empty()).then_some(v.unit.as_str()),
            })
            .collect(),
        dependencies: md
            .variables
            .iter()
            .map(|v| v.dependencies.clone())
            .collect(),
        default_step: md.default_step,
        generation_tool: &md.generation_tool,
    }
}

/// Check every `ROLE=PATH` of `args` against the others (those given,
/// else the standard FMUs of `fmu_dir`). Unreadable files and bad
/// arguments are errors; shortfalls are lines of the report.
/// An FMU whose binary embeds Python (pythonfmu's) is also checked for
/// the Python that would run it (`python`, else the one on PATH).
pub fn check(args: &[String], fmu_dir: &Path, python: Option<&Path>) -> Result<Report, String> {
    let mut given: Vec<Member> = Vec::new();
    for a in args {
        let (role, path) = target(a)?;
        if given.iter().any(|m| m.role == role) {
            return Err(format!(
                "{a:?}: the {} is given twice (one FMU per role)",
                role.name()
            ));
        }
        given.push(read(role, path)?);
    }
    let mut standard_ones = Vec::new();
    for role in Role::ALL {
        if !given.iter().any(|m| m.role == role) {
            standard_ones.push(standard(role, fmu_dir)?);
        }
    }
    let all: Vec<&Member> = given.iter().chain(&standard_ones).collect();
    let cands: Vec<(Role, Candidate)> = all.iter().map(|m| (m.role, candidate(&m.md))).collect();
    let mut lines = Vec::new();
    let mut fits = true;
    for (i, m) in given.iter().enumerate() {
        let others: Vec<(Role, &Candidate)> = cands
            .iter()
            .filter(|(r, _)| *r != m.role)
            .map(|(r, c)| (*r, c))
            .collect();
        let mut problems = fit::fit(m.role, &cands[i].1, &others);
        if let Some(e) = python_problem(m, python)? {
            problems.insert(0, e);
        }
        let head = format!("{} {}", m.role.name(), m.path.display());
        for p in &problems {
            let word = match p.severity {
                Severity::Error => "error",
                Severity::Warning => "warning",
            };
            lines.push(format!("{word}: {head}: {}", p.text));
        }
        let errors = problems
            .iter()
            .filter(|p| p.severity == Severity::Error)
            .count();
        if errors == 0 {
            let w = problems.len();
            lines.push(format!(
                "ok: {head}: can fill the role ({w} warning{})",
                if w == 1 { "" } else { "s" }
            ));
        }
        fits &= errors == 0;
    }
    Ok(Report { lines, fits })
}

/// The binary of `m` for this platform, if it embeds Python, against the
/// Python that would run it.
fn python_problem(m: &Member, python: Option<&Path>) -> Result<Option<Problem>, String> {
    use std::io::Read;
    let name = format!(
        "binaries/{}/{}{}",
        fmi_master::fmu::platform_dir(),
        m.md.model_identifier,
        std::env::consts::DLL_SUFFIX
    );
    let err = |e: String| format!("{} {}: {e}", m.role.name(), m.path.display());
    let file = std::fs::File::open(&m.path).map_err(|e| err(e.to_string()))?;
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| err(format!("not a valid FMU zip: {e}")))?;
    let Ok(entry) = zip.by_name(&name) else {
        return Ok(Some(Problem {
            severity: Severity::Error,
            text: format!("no binary for this platform: {name} missing"),
        }));
    };
    let mut data = Vec::new();
    entry
        .take(MAX_BINARY)
        .read_to_end(&mut data)
        .map_err(|e| err(format!("{name}: {e}")))?;
    if !fmi_master::python::needs_python_bytes(&data) {
        return Ok(None);
    }
    let bundled = zip
        .file_names()
        .any(|n| n == fmi_master::fmu::BUNDLED_PYTHONFMU);
    Ok(fmi_master::python::probe(python, bundled)
        .err()
        .map(|e| Problem {
            severity: Severity::Error,
            text: format!("the binary embeds Python (pythonfmu): {e}"),
        }))
}

/// The largest binary read for its symbols (this project's are 2-10 MB).
const MAX_BINARY: u64 = 1 << 30;
