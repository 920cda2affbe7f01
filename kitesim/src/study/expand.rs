//! The runs of a study: scenarios x controllers x seeds x grid x linked x
//! random, each with its `run_id` and the `kitesim run` command (with the
//! files it reads) that reproduces it anywhere: DIR/study.json.

use super::check::ScenarioInfo;
use super::file::{Param, StudyFile};
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use serde_json::json;
use sha2::{Digest, Sha256};
use std::collections::{BTreeMap, HashMap, HashSet};
use std::path::{Path, PathBuf};

/// A constant-flow run's partner: the run whose summary.json entry `from`
/// is set as `set` before this run starts.
#[derive(Clone, Debug)]
pub struct Needs {
    pub run_id: String,
    /// The partner's index in the runs.
    pub index: usize,
    pub set: String,
    pub from: String,
}

/// One run of the study.
#[derive(Clone, Debug)]
pub struct Run {
    pub run_id: String,
    pub scenario: String,
    pub scenario_path: PathBuf,
    pub controller: String,
    /// The controller's FMU (None: the scenario's).
    pub controller_fmu: Option<PathBuf>,
    pub seed: Option<i64>,
    /// The varied parameters' values, in the columns' order.
    pub values: Vec<(String, toml::Value)>,
    /// `--set ROLE.NAME=VALUE` arguments, in order.
    pub sets: Vec<String>,
    pub stop: Option<f64>,
    /// Bundle path -> file on this machine.
    pub files: BTreeMap<String, PathBuf>,
    /// `kitesim` arguments, with bundle paths.
    pub argv: Vec<String>,
    pub needs: Option<Needs>,
}

impl Run {
    /// The `--set` of the partner's measured value.
    pub fn needs_set(&self, value: f64) -> Option<String> {
        self.needs.as_ref().map(|n| format!("{}={value}", n.set))
    }
}

/// The points of the varied parameters: grid (full factorial) x each
/// linked group x the random samples, in that order.
pub fn points(f: &StudyFile) -> Vec<Vec<(Param, toml::Value)>> {
    let mut pts: Vec<Vec<(Param, toml::Value)>> = vec![Vec::new()];
    let mut times = |choices: Vec<Vec<(Param, toml::Value)>>| {
        pts = pts
            .iter()
            .flat_map(|p| {
                choices.iter().map(move |c| {
                    let mut q = p.clone();
                    q.extend(c.iter().cloned());
                    q
                })
            })
            .collect();
    };
    for a in &f.grid {
        times(
            a.values
                .iter()
                .map(|v| vec![(a.param.clone(), v.clone())])
                .collect(),
        );
    }
    for group in &f.linked {
        let n = group[0].values.len();
        times(
            (0..n)
                .map(|i| {
                    group
                        .iter()
                        .map(|a| (a.param.clone(), a.values[i].clone()))
                        .collect()
                })
                .collect(),
        );
    }
    if let Some(r) = &f.random {
        let samples = latin_hypercube(r.n, r.ranges.len(), r.seed);
        times(
            samples
                .iter()
                .map(|s| {
                    r.ranges
                        .iter()
                        .zip(s)
                        .map(|((p, lo, hi), u)| (p.clone(), toml::Value::Float(lo + (hi - lo) * u)))
                        .collect()
                })
                .collect(),
        );
    }
    pts
}

/// `n` points of the unit cube in `dims` dimensions, one in each of the
/// `n` strata of every dimension, placed at random within it (ChaCha8
/// seeded with `seed`).
pub fn latin_hypercube(n: usize, dims: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut pts = vec![vec![0.0; dims]; n];
    for d in 0..dims {
        let mut strata: Vec<usize> = (0..n).collect();
        strata.shuffle(&mut rng);
        for (p, k) in pts.iter_mut().zip(strata) {
            p[d] = (k as f64 + rng.gen::<f64>()) / n as f64;
        }
    }
    pts
}

/// The sha256 of files, read once each.
#[derive(Default)]
struct Hashes(HashMap<PathBuf, String>);

impl Hashes {
    fn of(&mut self, p: &Path) -> Result<String, String> {
        if let Some(h) = self.0.get(p) {
            return Ok(h.clone());
        }
        let mut f = std::fs::File::open(p).map_err(|e| format!("{}: {e}", p.display()))?;
        let mut h = Sha256::new();
        std::io::copy(&mut f, &mut h).map_err(|e| format!("{}: {e}", p.display()))?;
        let hex = hex(&h.finalize());
        self.0.insert(p.to_path_buf(), hex.clone());
        Ok(hex)
    }
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Add a file to a run's bundle under `key`; the same key must not name
/// two files.
fn bundle(
    files: &mut BTreeMap<String, PathBuf>,
    key: String,
    path: &Path,
) -> Result<String, String> {
    match files.get(&key) {
        Some(p) if p != path => Err(format!(
            "{} and {} would both be {key} in a run's files: rename one",
            p.display(),
            path.display()
        )),
        _ => {
            files.insert(key.clone(), path.to_path_buf());
            Ok(key)
        }
    }
}

/// Add a file a parameter names to a run's bundle, under a key of its
/// content: two files of the same name do not collide.
fn ship(
    files: &mut BTreeMap<String, PathBuf>,
    path: &Path,
    hashes: &mut Hashes,
) -> Result<String, String> {
    let h = hashes.of(path)?;
    bundle(
        files,
        format!("files/{}/{}", &h[..12], file_name(path)),
        path,
    )
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The runs of a study, checked ([`super::check::check`]); in expansion
/// order (scenario, controller, seed, then the points).
pub fn expand(f: &StudyFile, infos: &[ScenarioInfo], fmu_dir: &Path) -> Result<Vec<Run>, String> {
    let points = points(f);
    let seeds: Vec<Option<i64>> = match &f.seeds {
        Some((s, _)) => s.iter().map(|&x| Some(x)).collect(),
        None => vec![None],
    };
    let mut hashes = Hashes::default();
    let mut runs = Vec::new();
    for info in infos {
        for c in &f.controllers {
            for &seed in &seeds {
                for pt in &points {
                    runs.push(run(f, info, c, seed, pt, fmu_dir, &mut hashes)?);
                }
            }
        }
    }
    // Partners first: a constant-flow run's id holds its partner's.
    let mut ids: Vec<Option<String>> = vec![None; runs.len()];
    for pass in [false, true] {
        for i in 0..runs.len() {
            let partner = partner(&runs, infos, i);
            if partner.is_some() != pass {
                continue;
            }
            if let Some(j) = partner {
                let Some(id) = ids[j].clone() else {
                    return Err(format!(
                        "{}: {} flies at the mean flow of {}, which itself flies at another's: such chains are not supported",
                        f.path.display(),
                        runs[i].scenario,
                        runs[j].scenario
                    ));
                };
                runs[i].needs = Some(Needs {
                    run_id: id,
                    index: j,
                    set: super::CONSTANT_FLOW.0.into(),
                    from: super::CONSTANT_FLOW.1.into(),
                });
            }
            let id = run_id(&runs[i], &mut hashes)?;
            ids[i] = Some(id.clone());
            runs[i].run_id = id;
        }
    }
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for (i, r) in runs.iter().enumerate() {
        if let Some(&j) = seen.get(r.run_id.as_str()) {
            return Err(format!(
                "{}: runs {j} and {i} of the study are the same run ({}): a scenario or controller FMU is listed twice",
                f.path.display(),
                r.run_id
            ));
        }
        seen.insert(&r.run_id, i);
    }
    Ok(runs)
}

fn run(
    f: &StudyFile,
    info: &ScenarioInfo,
    c: &super::file::Controller,
    seed: Option<i64>,
    pt: &[(Param, toml::Value)],
    fmu_dir: &Path,
    hashes: &mut Hashes,
) -> Result<Run, String> {
    let mut files = BTreeMap::new();
    let scen = bundle(
        &mut files,
        format!("scenarios/{}", file_name(&info.path)),
        &info.path,
    )?;
    if let Some(other) = &info.constant_flow_of {
        bundle(&mut files, format!("scenarios/{}", file_name(other)), other)?;
    }
    let mut argv: Vec<String> = ["run", &scen, "--scenarios", "scenarios", "--fmu-dir", "fmu"]
        .map(String::from)
        .into();
    for (role, path) in &info.fmus {
        let key = match (&c.fmu, role == super::CONTROLLER_ROLE) {
            (Some(alt), true) => {
                let k = bundle(
                    &mut files,
                    format!("fmu/{}/{}", c.name, file_name(alt)),
                    alt,
                )?;
                argv.extend(["--fmu".into(), format!("{role}={k}")]);
                continue;
            }
            _ if path.parent() == Some(fmu_dir) => format!("fmu/{}", file_name(path)),
            // An FMU the scenario names by a path of its own.
            _ => {
                let k = bundle(&mut files, format!("fmu/{role}/{}", file_name(path)), path)?;
                argv.extend(["--fmu".into(), format!("{role}={k}")]);
                continue;
            }
        };
        bundle(&mut files, key, path)?;
    }
    // Each setting for a run here, and for the command that runs anywhere
    // (the files its value names at their place in the bundle).
    let mut pairs: Vec<(String, String)> = seed
        .map(|s| format!("{}.{}={s}", super::SEED.0, super::SEED.1))
        .map(|a| (a.clone(), a))
        .into_iter()
        .collect();
    let fixed = f.set.iter().map(|(p, v)| (p, v));
    let mut targets = HashSet::new();
    for (p, v) in fixed.chain(pt.iter().map(|(p, v)| (p, v))) {
        for (role, name) in &p.targets {
            targets.insert((role.as_str(), name.as_str()));
            let here = f.set_arg(role, name, v);
            let anywhere = match f.file_of(name, v) {
                Some(path) => format!("{role}.{name}={}", ship(&mut files, &path, hashes)?),
                None => here.clone(),
            };
            pairs.push((here, anywhere));
        }
    }
    let mut args: Vec<String> = Vec::new();
    for x in info.files.iter().filter(|x| x.controller == c.name) {
        if !targets.contains(&(x.role.as_str(), x.name.as_str())) {
            let key = ship(&mut files, &x.path, hashes)?;
            args.push(format!("{}.{}={key}", x.role, x.name));
        }
    }
    let (sets, anywhere): (Vec<String>, Vec<String>) = pairs.into_iter().unzip();
    args.extend(anywhere);
    for a in args {
        argv.extend(["--set".into(), a]);
    }
    if let Some(stop) = f.stop {
        argv.extend(["--stop".into(), stop.to_string()]);
    }
    argv.push("--no-plots".into());
    Ok(Run {
        run_id: String::new(),
        scenario: info.name.clone(),
        scenario_path: info.path.clone(),
        controller: c.name.clone(),
        controller_fmu: c.fmu.clone(),
        seed,
        values: pt
            .iter()
            .map(|(p, v)| (p.name.clone(), v.clone()))
            .collect(),
        sets,
        stop: f.stop,
        files,
        argv,
        needs: None,
    })
}

/// The turbulent run whose mean flow run `i` flies at: the run of its
/// `constant_flow_of` scenario with the same controller, seed and values.
fn partner(runs: &[Run], infos: &[ScenarioInfo], i: usize) -> Option<usize> {
    let r = &runs[i];
    let info = infos.iter().find(|s| s.path == r.scenario_path)?;
    let other = info.constant_flow_of.as_ref()?;
    runs.iter().position(|p| {
        p.scenario_path == *other
            && p.controller == r.controller
            && p.controller_fmu == r.controller_fmu
            && p.seed == r.seed
            && p.values == r.values
    })
}

/// 16 hex digits of the sha256 of the run's complete specification: its
/// arguments, the sha256 of every file it reads, its partner's run_id.
fn run_id(r: &Run, hashes: &mut Hashes) -> Result<String, String> {
    let mut files = BTreeMap::new();
    for (k, p) in &r.files {
        files.insert(k.clone(), hashes.of(p)?);
    }
    // Maps with sorted keys, whatever serde_json's map keeps: the text
    // hashed is canonical.
    let needs = r
        .needs
        .as_ref()
        .map(|n| BTreeMap::from([("from", &n.from), ("run_id", &n.run_id), ("set", &n.set)]));
    let spec = BTreeMap::from([
        ("argv", json!(r.argv)),
        ("files", json!(files)),
        ("needs", json!(needs)),
    ]);
    let text = serde_json::to_string(&spec).map_err(|e| e.to_string())?;
    let digest = Sha256::digest(text.as_bytes());
    Ok(hex(&digest)[..16].to_string())
}

/// The column names of runs.csv.
pub fn columns(f: &StudyFile) -> Vec<String> {
    let head = ["run_id", "scenario", "controller", "seed"].map(String::from);
    let varied = f.varied().into_iter().map(|p| p.name.clone());
    let tail =
        std::iter::once("status".to_string()).chain(super::METRICS.iter().map(|m| m.to_string()));
    head.into_iter().chain(varied).chain(tail).collect()
}

fn value_json(v: &toml::Value) -> serde_json::Value {
    serde_json::to_value(v).unwrap_or(serde_json::Value::Null)
}

/// DIR/study.json: the expanded study, runs sorted by run_id.
pub fn write_plan(out: &Path, f: &StudyFile, runs: &[Run]) -> Result<(), String> {
    let mut sorted: Vec<&Run> = runs.iter().collect();
    sorted.sort_by(|a, b| a.run_id.cmp(&b.run_id));
    let runs: Vec<serde_json::Value> = sorted
        .iter()
        .map(|r| {
            json!({
                "run_id": r.run_id,
                "scenario": r.scenario,
                "controller": r.controller,
                "seed": r.seed,
                "values": r.values.iter().map(|(k, v)| (k.clone(), value_json(v))).collect::<serde_json::Map<_, _>>(),
                "files": r.files.iter().map(|(k, p)| (k.clone(), json!(p.display().to_string()))).collect::<serde_json::Map<_, _>>(),
                "argv": r.argv,
                "needs": r.needs.as_ref().map(|n| json!({"run_id": n.run_id, "set": n.set, "from": n.from})),
            })
        })
        .collect();
    let plan = json!({
        "study_file": f.path.display().to_string(),
        "varied": f.varied().iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
        "columns": columns(f),
        "runs": runs,
    });
    let text = serde_json::to_string_pretty(&plan).map_err(|e| e.to_string())?;
    fmi_master::record::write_atomic(&out.join("study.json"), text.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The hashed text is the protocol's canonical JSON: sorted keys, no
    /// spaces, files by their sha256.
    #[test]
    fn run_id_is_the_hash_of_the_canonical_spec() {
        let d = tempfile::tempdir().unwrap();
        let f = d.path().join("s.toml");
        std::fs::write(&f, "abc").unwrap();
        let r = Run {
            run_id: String::new(),
            scenario: "s".into(),
            scenario_path: f.clone(),
            controller: "stock".into(),
            controller_fmu: None,
            seed: None,
            values: vec![],
            sets: vec![],
            stop: None,
            files: BTreeMap::from([("scenarios/s.toml".to_string(), f)]),
            argv: vec!["run".into(), "scenarios/s.toml".into()],
            needs: Some(Needs {
                run_id: "0123456789abcdef".into(),
                index: 0,
                set: "flow.x".into(),
                from: "y".into(),
            }),
        };
        // sha256("abc")
        let abc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
        let text = format!(
            r#"{{"argv":["run","scenarios/s.toml"],"files":{{"scenarios/s.toml":"{abc}"}},"needs":{{"from":"y","run_id":"0123456789abcdef","set":"flow.x"}}}}"#
        );
        let want = hex(&Sha256::digest(text.as_bytes()))[..16].to_string();
        assert_eq!(run_id(&r, &mut Hashes::default()).unwrap(), want);
    }

    #[test]
    fn latin_hypercube_has_one_point_per_stratum_and_is_seeded() {
        let pts = latin_hypercube(10, 3, 7);
        for d in 0..3 {
            let mut strata: Vec<usize> = pts.iter().map(|p| (p[d] * 10.0) as usize).collect();
            strata.sort();
            assert_eq!(strata, (0..10).collect::<Vec<_>>());
        }
        assert_eq!(pts, latin_hypercube(10, 3, 7));
        assert_ne!(pts, latin_hypercube(10, 3, 8));
    }
}
