//! One scenario run: check everything (FMUs, parameters, wiring) before
//! anything is written ([`prepare`]), run, and write results.csv and the
//! log into the output directory ([`execute`]); [`summary_json`] is the
//! run's part of a summary. A study adds its own observer, files and
//! summary entries.

use crate::fmu::Fmu;
use crate::master::{self, Both, Member, Observer, Ordering, Outcome, Settings};
use crate::record::{self, Recorder};
use crate::scenario::{self, Scenario, Value};
use crate::system::{self, Schedule};
use serde_json::json;
use std::collections::HashMap;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// Loaded FMUs, shared by every run in the process (one unpacked copy and
/// one loaded binary per file; many instances of it).
#[derive(Default)]
pub struct FmuCache {
    loaded: Mutex<HashMap<PathBuf, Arc<Fmu>>>,
}

impl FmuCache {
    pub fn get(&self, path: &Path) -> Result<Arc<Fmu>, String> {
        let key = path
            .canonicalize()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        if let Some(f) = self.loaded.lock().unwrap().get(&key) {
            return Ok(f.clone());
        }
        let f = Arc::new(Fmu::load(path)?);
        self.loaded.lock().unwrap().insert(key, f.clone());
        Ok(f)
    }
}

/// A checked run, ready to start.
pub struct Prepared {
    pub scenario: Scenario,
    pub fmus: Vec<(String, Arc<Fmu>)>,
    pub parameters: Vec<Vec<(usize, Value)>>,
    pub schedule: Schedule,
    pub settings: Settings,
    pub output_interval: f64,
}

impl Prepared {
    pub fn members(&self) -> Vec<Member<'_>> {
        self.fmus
            .iter()
            .zip(&self.parameters)
            .map(|((role, f), p)| Member {
                role: role.clone(),
                fmu: &**f,
                parameters: p.clone(),
            })
            .collect()
    }

    /// Effective value of a Real parameter (the setting, else the start).
    pub fn real_parameter(&self, role: &str, name: &str) -> Option<f64> {
        let m = self.fmus.iter().position(|(r, _)| r == role)?;
        let md = &self.fmus[m].1.md;
        let idx = md.variables.iter().position(|v| v.name == name)?;
        match self.parameters[m].iter().find(|(i, _)| *i == idx) {
            Some((_, Value::Real(x))) => Some(*x),
            _ => md.variables[idx].start.as_deref()?.parse().ok(),
        }
    }

    pub fn parameters_json(&self) -> serde_json::Value {
        let mut all = serde_json::Map::new();
        for ((role, f), ps) in self.fmus.iter().zip(&self.parameters) {
            let mut m = serde_json::Map::new();
            for (i, v) in ps {
                m.insert(f.md.variables[*i].name.clone(), v.to_json());
            }
            all.insert(role.clone(), serde_json::Value::Object(m));
        }
        serde_json::Value::Object(all)
    }
}

/// Load the FMUs, type the parameters and wire the system: every input
/// error is found here, before any file is written.
pub fn prepare(
    scenario: Scenario,
    cache: &FmuCache,
    stop: Option<f64>,
    step: Option<f64>,
) -> Result<Prepared, String> {
    let mut fmus = Vec::new();
    for (role, path) in &scenario.fmus {
        if !path.exists() {
            return Err(format!("{role}: {} does not exist (package the FMUs with `cargo xtask fmu`, or give --fmu {role}=PATH)", path.display()));
        }
        fmus.push((
            role.clone(),
            cache.get(path).map_err(|e| format!("{role}: {e}"))?,
        ));
    }
    let mut parameters = vec![Vec::new(); fmus.len()];
    for s in &scenario.settings {
        let m = fmus
            .iter()
            .position(|(r, _)| *r == s.role)
            .ok_or_else(|| format!("{}: no FMU has the role {:?}", s.origin, s.role))?;
        let (idx, v) = scenario::typed(s, &fmus[m].1.md)?;
        parameters[m].retain(|(i, _)| *i != idx);
        parameters[m].push((idx, v));
    }
    let mds: Vec<(&str, &crate::md::ModelDescription)> =
        fmus.iter().map(|(r, f)| (r.as_str(), &f.md)).collect();
    let schedule = system::wire(&mds)?;
    let stop_time = stop.unwrap_or(scenario.stop_time);
    if !(stop_time > 0.0 && stop_time.is_finite()) {
        return Err(format!(
            "--stop {stop_time}: must be a positive number of seconds"
        ));
    }
    let members: Vec<Member> = fmus
        .iter()
        .map(|(r, f)| Member {
            role: r.clone(),
            fmu: &**f,
            parameters: vec![],
        })
        .collect();
    let h = match step.or(scenario.step) {
        Some(h) if h > 0.0 && h.is_finite() => h,
        Some(h) => return Err(format!("step {h}: must be a positive number of seconds")),
        None => master::default_step(&members)?,
    };
    let settings = Settings {
        start: 0.0,
        stop: stop_time,
        step: h,
        ordering: Ordering::Jacobi,
    };
    let output_interval = scenario.output_interval;
    Ok(Prepared {
        scenario,
        fmus,
        parameters,
        schedule,
        settings,
        output_interval,
    })
}

pub struct Options {
    pub out: PathBuf,
    pub progress: bool,
    pub csv: bool,
}

/// A run that reached its end or was stopped by an FMU.
pub struct Executed {
    pub report: master::Report,
    pub recorder: Recorder,
}

/// Run and write results.csv and log.txt into `opts.out`; `study` sees
/// every communication point too, `series` are the outputs kept in memory
/// at the rows. Files are written under temporary names and renamed when
/// complete; a run that an FMU stops still writes its results so far.
pub fn execute(
    p: &Prepared,
    opts: &Options,
    study: &mut dyn Observer,
    series: &[&str],
) -> Result<Executed, String> {
    std::fs::create_dir_all(&opts.out).map_err(|e| format!("{}: {e}", opts.out.display()))?;
    let members = p.members();
    let csv_path = opts.out.join("results.csv");
    let csv_tmp = record::partial(&csv_path);
    let every = (p.output_interval / p.settings.step).round().max(1.0) as u64;
    // The store's columns are known before the run.
    let layout = master::layout(&members);
    let mut rec = Recorder::new(
        opts.csv.then_some(csv_tmp.as_path()),
        every,
        &layout,
        series,
    )?;
    let progress_on = opts.progress && std::io::stderr().is_terminal();
    let mut bar = Progress::new(progress_on, p.settings.stop);
    let report = master::run(
        &members,
        &p.schedule,
        &p.settings,
        &mut Both(&mut rec, study),
        &mut |t| bar.update(t),
    );
    bar.done();
    let report = match report {
        Ok(r) => r,
        Err(e) => {
            let _ = std::fs::remove_file(&csv_tmp);
            return Err(e);
        }
    };
    rec.finish()?;
    if opts.csv {
        std::fs::rename(&csv_tmp, &csv_path).map_err(|e| format!("{}: {e}", csv_path.display()))?;
    }
    let log: String = report
        .log
        .iter()
        .map(|(r, s, m)| format!("{r} [{}] {m}\n", fmi2_types::Status::name_of(*s)))
        .collect();
    record::write_atomic(&opts.out.join("log.txt"), log.as_bytes())?;
    Ok(Executed {
        report,
        recorder: rec,
    })
}

/// The run's entries of summary.json: the scenario, how it ended, the
/// settings, parameters, FMUs and timing.
pub fn summary_json(
    p: &Prepared,
    r: &master::Report,
) -> serde_json::Map<String, serde_json::Value> {
    let (status, message, at, role) = match &r.outcome {
        Outcome::Completed => ("completed", String::new(), None, None),
        Outcome::Discarded {
            time,
            role,
            message,
        } => (
            "discarded",
            message.clone(),
            Some(*time),
            Some(role.clone()),
        ),
        Outcome::Failed {
            time,
            role,
            message,
        } => ("error", message.clone(), Some(*time), Some(role.clone())),
    };
    let sim = r.end_time - p.settings.start;
    let wall = r.timing.wall.as_secs_f64();
    let fmu_s: serde_json::Map<String, serde_json::Value> = r
        .timing
        .in_fmu
        .iter()
        .map(|(role, d)| (role.clone(), json!(d.as_secs_f64())))
        .collect();
    let v = json!({
        "scenario": p.scenario.name,
        "description": p.scenario.description,
        "status": status,
        "message": message,
        "stopped_at": at,
        "stopped_by": role,
        "start_time": p.settings.start,
        "stop_time": p.settings.stop,
        "end_time": r.end_time,
        "step": p.settings.step,
        "ordering": "jacobi, outputs resolved in feedthrough order at each communication point",
        "parameters": p.parameters_json(),
        "fmus": p.fmus.iter().map(|(role, f)| (role.clone(), json!({
            "path": f.path.display().to_string(),
            "model_identifier": f.md.model_identifier,
            "guid": f.md.guid,
        }))).collect::<serde_json::Map<_, _>>(),
        "timing": {
            "wall_s": wall,
            "steps": r.timing.steps,
            "real_time_factor": if wall > 0.0 { sim / wall } else { 0.0 },
            "us_per_step": if r.timing.steps > 0 { wall * 1e6 / r.timing.steps as f64 } else { 0.0 },
            "fmu_s": fmu_s,
            "recording_s": r.timing.observer.as_secs_f64(),
            "master_share": r.timing.master_share(),
            // The part of master_share spent in the observers (writing
            // results.csv rows, series, a study's statistics), apart from
            // the coupling.
            "recording_share": if wall > 0.0 { r.timing.observer.as_secs_f64() / wall } else { 0.0 },
        },
    });
    match v {
        serde_json::Value::Object(m) => m,
        _ => serde_json::Map::new(),
    }
}

/// A one-line progress bar on a terminal; nothing when piped.
struct Progress {
    on: bool,
    stop: f64,
    last: std::time::Instant,
}

impl Progress {
    fn new(on: bool, stop: f64) -> Progress {
        Progress {
            on,
            stop,
            last: std::time::Instant::now(),
        }
    }

    fn update(&mut self, t: f64) {
        if !self.on || self.last.elapsed().as_millis() < 200 {
            return;
        }
        self.last = std::time::Instant::now();
        let frac = (t / self.stop).clamp(0.0, 1.0);
        let n = (frac * 40.0) as usize;
        eprint!(
            "\r[{}{}] {:5.1}%  t = {t:.1} s",
            "#".repeat(n),
            " ".repeat(40 - n),
            frac * 100.0
        );
    }

    fn done(&self) {
        if self.on {
            eprintln!("\r{}\r", " ".repeat(70));
        }
    }
}
