//! Running a study's missing runs in threads of this process (one loaded
//! copy of each FMU, as `kitesim table2`): a run is what `kitesim run
//! --no-plots` does, into DIR/runs/<run_id>/, whose summary.json (written
//! last, through a temporary name) marks it done. A constant-flow run
//! starts when its partner has finished.
//!
//! DIR/study.log gets a line when a run starts and when it ends, so that
//! what ran when can be read afterwards.

use super::expand::Run;
use crate::run::{self, FmuCache, Options};
use indicatif::{ProgressBar, ProgressStyle};
use std::collections::{HashMap, VecDeque};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::Instant;

/// Whether a run has to be run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    /// No summary.json, an unreadable one, or one of an interrupted run.
    Missing,
    Done,
}

pub fn run_dir(out: &Path, id: &str) -> PathBuf {
    out.join("runs").join(id)
}

/// A run's summary.json, if it is there and readable.
pub fn summary(out: &Path, id: &str) -> Option<serde_json::Value> {
    let text = std::fs::read_to_string(run_dir(out, id).join("summary.json")).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    v.get("status")?.as_str()?;
    Some(v)
}

pub fn status(v: &serde_json::Value) -> &str {
    v["status"].as_str().unwrap_or("")
}

pub fn state(out: &Path, id: &str) -> State {
    match summary(out, id) {
        Some(v) if status(&v) != "interrupted" => State::Done,
        _ => State::Missing,
    }
}

pub struct Context<'a> {
    pub out: &'a Path,
    pub fmu_dir: &'a Path,
    pub threads: usize,
    pub keep_results: bool,
    pub cancel: Arc<AtomicUsize>,
    pub cache: &'a FmuCache,
}

impl Context<'_> {
    fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed) != 0
    }
}

/// What an invocation ran.
#[derive(Debug, Default)]
pub struct Ran {
    pub total: usize,
    pub already_done: usize,
    pub ran: usize,
    pub failed: usize,
    pub wall_s: f64,
    /// Simulated seconds of the runs ran.
    pub simulated_s: f64,
    pub interrupted: bool,
}

impl Ran {
    pub fn line(&self) -> String {
        let rate = if self.wall_s > 0.0 {
            self.simulated_s / self.wall_s
        } else {
            0.0
        };
        let mut s = format!(
            "{} runs: {} done before, {} ran ({} did not complete) in {:.1} s, {:.0} simulated s per wall s",
            self.total, self.already_done, self.ran, self.failed, self.wall_s, rate
        );
        if self.interrupted {
            s += "; INTERRUPTED: run the same command again to run the rest";
        }
        s
    }
}

/// The runs in waiting: ready ones, and those waiting for a partner.
struct Queue {
    ready: VecDeque<usize>,
    waiting: HashMap<usize, Vec<usize>>,
    running: usize,
}

/// Run every run that is missing, on `ctx.threads` threads.
pub fn run_all(runs: &[Run], ctx: &Context) -> Ran {
    let start = Instant::now();
    let todo: Vec<usize> = (0..runs.len())
        .filter(|&i| state(ctx.out, &runs[i].run_id) == State::Missing)
        .collect();
    let pending: std::collections::HashSet<usize> = todo.iter().copied().collect();
    let mut q = Queue {
        ready: VecDeque::new(),
        waiting: HashMap::new(),
        running: 0,
    };
    for &i in &todo {
        match &runs[i].needs {
            Some(n) if pending.contains(&n.index) => q.waiting.entry(n.index).or_default().push(i),
            _ => q.ready.push_back(i),
        }
    }
    // Partners first, so that their constant-flow runs can start early.
    let waited = std::mem::take(&mut q.waiting);
    q.ready
        .make_contiguous()
        .sort_by_key(|i| !waited.contains_key(i));
    q.waiting = waited;
    let bar = progress(todo.len());
    let queue = (Mutex::new(q), Condvar::new());
    let tally = Mutex::new(Ran {
        total: runs.len(),
        already_done: runs.len() - todo.len(),
        ..Ran::default()
    });
    let log = Mutex::new(
        std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(ctx.out.join("study.log"))
            .ok(),
    );
    let note = |line: String| {
        if let Some(f) = log.lock().unwrap().as_mut() {
            let _ = f.write_all(format!("{line}\n").as_bytes());
        }
    };
    let work = |i: usize| {
        let r = &runs[i];
        note(format!("start {}", r.run_id));
        let (outcome, line, simulated) = run_one(runs, i, ctx);
        note(format!("end {} {outcome}", r.run_id));
        let shown = format!("{} {}: {line}", r.run_id, label(r));
        bar.suspend(|| eprintln!("{shown}"));
        let mut t = tally.lock().unwrap();
        if outcome != "skipped" {
            t.ran += 1;
            t.simulated_s += simulated;
        }
        if !["completed", "skipped", "interrupted"].contains(&outcome.as_str()) {
            t.failed += 1;
        }
        bar.set_message(format!("{} failed", t.failed));
        bar.inc(1);
    };
    std::thread::scope(|sc| {
        for _ in 0..ctx.threads.max(1) {
            sc.spawn(|| {
                while let Some(i) = next(&queue, ctx) {
                    work(i);
                    let (lock, cv) = &queue;
                    let mut q = lock.lock().unwrap();
                    q.running -= 1;
                    if let Some(deps) = q.waiting.remove(&i) {
                        q.ready.extend(deps);
                    }
                    cv.notify_all();
                }
            });
        }
    });
    bar.finish_and_clear();
    let mut t = tally.into_inner().unwrap();
    t.wall_s = start.elapsed().as_secs_f64();
    t.interrupted = ctx.cancelled();
    t
}

/// The next run to start, once one is ready; None when all are done or
/// the study is interrupted.
fn next(queue: &(Mutex<Queue>, Condvar), ctx: &Context) -> Option<usize> {
    let (lock, cv) = queue;
    let mut q = lock.lock().unwrap();
    loop {
        if ctx.cancelled() {
            return None;
        }
        if let Some(i) = q.ready.pop_front() {
            q.running += 1;
            return Some(i);
        }
        if q.running == 0 {
            return None;
        }
        q = cv.wait(q).unwrap();
    }
}

fn progress(n: usize) -> ProgressBar {
    let bar = ProgressBar::new(n as u64);
    if let Ok(style) = ProgressStyle::with_template(
        "[{elapsed_precise}] {wide_bar} {pos}/{len} runs, {msg}, ETA {eta}",
    ) {
        bar.set_style(style);
    }
    bar.set_message("0 failed");
    // The clock and ETA move between the runs' ends too.
    bar.enable_steady_tick(std::time::Duration::from_millis(500));
    bar
}

/// A run for the terminal: scenario, controller, seed, values.
pub fn label(r: &Run) -> String {
    let mut s = format!("{} {}", r.scenario, r.controller);
    if let Some(seed) = r.seed {
        s += &format!(" seed {seed}");
    }
    for (k, v) in &r.values {
        s += &format!(" {k}={}", super::check::text(v));
    }
    s
}

/// Run `runs[i]`: (its status, a line for the terminal, the simulated
/// seconds). "skipped": not started (its partner was interrupted).
fn run_one(runs: &[Run], i: usize, ctx: &Context) -> (String, String, f64) {
    let r = &runs[i];
    let dir = run_dir(ctx.out, &r.run_id);
    let constant = match &r.needs {
        None => Ok(None),
        Some(n) => match summary(ctx.out, &n.run_id) {
            None => {
                return (
                    "skipped".into(),
                    "not run: its partner did not run".into(),
                    0.0,
                )
            }
            Some(v) if status(&v) == "interrupted" => {
                return (
                    "skipped".into(),
                    "not run: its partner was interrupted".into(),
                    0.0,
                )
            }
            Some(v) => match (status(&v), v[&n.from].as_f64()) {
                ("completed", Some(x)) if x.is_finite() => Ok(Some(x)),
                (st, _) => Err(format!(
                    "its partner {} ({}) did not complete (status {st:?}), so it has no {}",
                    n.run_id,
                    label(&runs[n.index]),
                    n.from
                )),
            },
        },
    };
    let result = constant.and_then(|c| execute(r, c, &dir, ctx));
    match result {
        Ok((status, line, sim)) => (status, line, sim),
        Err(e) => {
            let _ = std::fs::create_dir_all(&dir);
            run::record_failure(&dir, &e);
            ("failed".into(), format!("FAILED: {e}"), 0.0)
        }
    }
}

fn execute(
    r: &Run,
    constant: Option<f64>,
    dir: &Path,
    ctx: &Context,
) -> Result<(String, String, f64), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut s = super::check::scenario(&r.scenario_path, ctx.fmu_dir, r.controller_fmu.as_deref())?;
    for a in r
        .sets
        .iter()
        .cloned()
        .chain(constant.and_then(|c| r.needs_set(c)))
    {
        s.add_set(&a)?;
    }
    let p = run::prepare(s, ctx.cache, r.stop, None)?;
    let f = run::execute(
        &p,
        &Options {
            plots: false,
            csv: ctx.keep_results,
            cancel: Some(ctx.cancel.clone()),
            ..Options::new(dir.to_path_buf())
        },
    )?;
    let status = status(&f.summary).to_string();
    let sim = f.summary["end_time"].as_f64().unwrap_or(0.0);
    Ok((status, run::describe(&f), sim))
}
