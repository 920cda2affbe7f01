//! One scenario run: check everything (FMUs, parameters, wiring) before
//! anything is written ([`prepare`]), run, and write results.csv and the
//! log into the output directory ([`execute`]); [`summary_json`] is the
//! run's part of a summary. A study adds its own observer, files and
//! summary entries.

use crate::fmu::Fmu;
use crate::master::{self, Both, Demand, Member, Observer, Ordering, Outcome, Settings};
use crate::record::{self, Recorder};
use crate::scenario::{self, Scenario, Value};
use crate::system::{self, Schedule};
use serde_json::json;
use std::collections::HashMap;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering as AtomicOrdering};
use std::sync::{Arc, Mutex};

/// Loaded FMUs, shared by every run in the process (one unpacked copy and
/// one loaded binary per file; many instances of it).
#[derive(Default)]
pub struct FmuCache {
    loaded: Mutex<HashMap<PathBuf, Arc<Fmu>>>,
    /// The Python 3 for FMUs that embed one ([`Fmu::load_with`]).
    python: Option<PathBuf>,
}

impl FmuCache {
    /// A cache whose FMUs that embed Python use `python` (`None`: the one
    /// on PATH).
    pub fn with_python(python: Option<PathBuf>) -> FmuCache {
        FmuCache {
            python,
            ..FmuCache::default()
        }
    }

    pub fn get(&self, path: &Path) -> Result<Arc<Fmu>, String> {
        let key = path
            .canonicalize()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        if let Some(f) = self.loaded.lock().unwrap().get(&key) {
            return Ok(f.clone());
        }
        let f = Arc::new(Fmu::load_with(path, self.python.as_deref())?);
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
    if h > stop_time {
        return Err(format!(
            "step {} s is longer than the run (stop time {} s)",
            num(h),
            num(stop_time)
        ));
    }
    let output_interval = scenario.output_interval;
    rows_every(output_interval, h)?;
    let settings = Settings {
        start: 0.0,
        stop: stop_time,
        step: h,
        ordering: Ordering::Jacobi,
    };
    Ok(Prepared {
        scenario,
        fmus,
        parameters,
        schedule,
        settings,
        output_interval,
    })
}

/// Communication steps between rows of results.csv: the output interval
/// must be a whole number of steps (to 1e-9 of one, the rounding of
/// decimal steps such as 0.1 / 0.01), else the rows would not be at the
/// interval asked for.
pub fn rows_every(interval: f64, step: f64) -> Result<u64, String> {
    let ratio = interval / step;
    let n = ratio.round();
    if n < 1.0 || (ratio - n).abs() > 1e-9 * n {
        return Err(format!(
            "output interval {} s is not a multiple of the step {} s",
            num(interval),
            num(step)
        ));
    }
    Ok(n as u64)
}

/// Bounds on the size of a run, checked before it starts: a tiny step or
/// a far stop time would otherwise run for ever or fill the disk.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// Communication steps.
    pub max_steps: u64,
    /// Rows of results.csv.
    pub max_rows: u64,
}

impl Limits {
    /// Unbounded.
    pub const NONE: Limits = Limits {
        max_steps: u64::MAX,
        max_rows: u64::MAX,
    };
}

impl Prepared {
    /// The run's steps and results rows against `limits`.
    pub fn check_limits(&self, limits: &Limits, csv: bool) -> Result<(), String> {
        let s = &self.settings;
        // In floating point: a step of 1e-300 has more steps than a u64.
        let steps = ((s.stop - s.start) / s.step - 1e-9).ceil().max(0.0);
        if steps > limits.max_steps as f64 {
            return Err(format!(
                "{} steps of {} s to t = {} s exceed the limit of {} steps",
                num(steps),
                num(s.step),
                num(s.stop),
                limits.max_steps
            ));
        }
        let rows = (steps / rows_every(self.output_interval, s.step)? as f64).floor() + 1.0;
        if csv && rows > limits.max_rows as f64 {
            return Err(format!(
                "{} rows of results.csv (every {} s to t = {} s) exceed the limit of {} rows",
                num(rows),
                num(self.output_interval),
                num(s.stop),
                limits.max_rows
            ));
        }
        Ok(())
    }

    /// `message` (an error of this run's FMUs) with where each parameter
    /// it names was set, e.g. the scenario line of a file name that an
    /// FMU cannot open.
    pub fn with_origins(&self, message: String) -> String {
        let named: Vec<String> = self
            .scenario
            .settings
            .iter()
            .filter(|s| names(&message, &s.role) && names(&message, &s.name))
            .map(|s| format!("{}.{} is set at {}", s.role, s.name, s.origin))
            .collect();
        if named.is_empty() {
            message
        } else {
            format!("{message} ({})", named.join(", "))
        }
    }
}

/// A number as a person writes it: 5, 0.001, 1e300, 1e-300.
fn num(x: f64) -> String {
    if x == 0.0 || (1e-6..1e15).contains(&x.abs()) {
        x.to_string()
    } else {
        format!("{x:e}")
    }
}

/// Whether `text` holds `word` as a whole name (not inside a longer one).
fn names(text: &str, word: &str) -> bool {
    let part = |c: char| c.is_alphanumeric() || matches!(c, '_' | '.' | '[' | ']');
    text.match_indices(word).any(|(i, _)| {
        !text[..i].chars().next_back().is_some_and(part)
            && !text[i + word.len()..].chars().next().is_some_and(part)
    })
}

pub struct Options {
    pub out: PathBuf,
    pub progress: bool,
    pub csv: bool,
    pub limits: Limits,
    /// Ends the run at the next communication point once nonzero (e.g.
    /// set by a signal handler); the outcome is then Interrupted.
    pub cancel: Option<Arc<AtomicUsize>>,
}

/// The files [`execute`] writes into the output directory (each also
/// under a `.partial` name while it is written).
pub const OUTPUTS: [&str; 2] = ["results.csv", "log.txt"];

/// Ends a run when its flag (if any) is set.
struct Cancel(Option<Arc<AtomicUsize>>);

impl Observer for Cancel {
    fn sample(&mut self, _k: u64, _t: f64, _store: &crate::master::Store) {}

    fn demand(&self) -> Option<Demand> {
        Some(Demand {
            every: u64::MAX,
            always: Vec::new(),
        })
    }

    fn done(&self) -> bool {
        self.0
            .as_ref()
            .is_some_and(|f| f.load(AtomicOrdering::Relaxed) != 0)
    }
}

/// A run that reached its end or was stopped by an FMU.
pub struct Executed {
    pub report: master::Report,
}

/// Run and write results.csv and log.txt into `opts.out`; `study` sees
/// every communication point too. Files are written under temporary
/// names and renamed when complete; a run that an FMU stops still writes
/// its results so far.
pub fn execute(p: &Prepared, opts: &Options, study: &mut dyn Observer) -> Result<Executed, String> {
    p.check_limits(&opts.limits, opts.csv)?;
    let every = rows_every(p.output_interval, p.settings.step)?;
    std::fs::create_dir_all(&opts.out).map_err(|e| format!("{}: {e}", opts.out.display()))?;
    let members = p.members();
    let csv_path = opts.out.join("results.csv");
    let csv_tmp = record::partial(&csv_path);
    let mut rec = Recorder::new(opts.csv.then_some(csv_tmp.as_path()), every)?;
    let progress_on = opts.progress && std::io::stderr().is_terminal();
    let mut bar = Progress::new(progress_on, p.settings.stop);
    let mut cancel = Cancel(opts.cancel.clone());
    let report = master::run(
        &members,
        &p.schedule,
        &p.settings,
        &mut Both(&mut Both(&mut rec, study), &mut cancel),
        &mut |t| bar.update(t),
    );
    bar.done();
    let mut report = match report {
        Ok(r) => r,
        Err(e) => {
            let _ = std::fs::remove_file(&csv_tmp);
            return Err(p.with_origins(e));
        }
    };
    if cancel.done() && report.outcome == Outcome::Completed && report.end_time < p.settings.stop {
        report.outcome = Outcome::Interrupted {
            time: report.end_time,
        };
    }
    rec.finish()?;
    if opts.csv {
        std::fs::rename(&csv_tmp, &csv_path).map_err(|e| format!("{}: {e}", csv_path.display()))?;
    }
    // The wiring's warnings first: they hold before the first step.
    let wiring = p
        .schedule
        .warnings
        .iter()
        .map(|w| format!("master [warning] {w}\n"));
    let log: String = wiring
        .chain(
            report
                .log
                .iter()
                .map(|(r, s, m)| format!("{r} [{}] {m}\n", fmi2_types::Status::name_of(*s))),
        )
        .collect();
    record::write_atomic(&opts.out.join("log.txt"), log.as_bytes())?;
    Ok(Executed { report })
}

/// The run's entries of summary.json: the scenario, how it ended, the
/// settings, the wiring's warnings, parameters, FMUs and timing.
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
        Outcome::Interrupted { time } => (
            "interrupted",
            "stopped by a signal".to_string(),
            Some(*time),
            None,
        ),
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
        "warnings": p.schedule.warnings,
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
