//! The fixed-step co-simulation loop.
//!
//! # Ordering: Jacobi stepping from a consistent communication point
//! At each communication point t_k every FMU holds its state at t_k. The
//! master first resolves the coupled outputs at t_k in the dependency order
//! of [`crate::system::Schedule`]: state-only outputs are read, fed to the
//! inputs they connect to, then outputs with direct feedthrough from those
//! inputs are read, and so on. Then every FMU steps from t_k to t_k + h
//! with its inputs held (zero-order hold), in any order, since no FMU sees
//! another's t_{k+1} values.
//!
//! Why Jacobi is the default: (1) the result does not depend on the order
//! of the FMUs, so a replacement FMU sees exactly what the one it replaces
//! saw; (2) each input is the source's value at the same instant t_k,
//! which is what a sampled system on real hardware sees; (3) an FMU that
//! is an algebraic function of its inputs is resolved exactly at t_k by the
//! feedthrough pass; (4) the stepping is simple to reproduce bit for bit in
//! another master. [`Ordering::GaussSeidel`] is there to show that a
//! system does not depend on the master's order.
//!
//! Time of step k is `t0 + k*h` (not an accumulated sum), so every master
//! that does the same gets the same communication points to the last bit.

use crate::clock::Clock;
use crate::fmu::{CallError, Fmu};
use crate::md::VarType;
use crate::scenario::Value;
use crate::system::{Schedule, Stage, VarRef};
use crate::unit::{Source, Unit};
use std::collections::HashMap;
use std::time::Duration;

/// One FMU in a run: its role, the FMU (by default a loaded one), and the
/// parameter values to set before initialisation.
pub struct Member<'a, S: Source = Fmu> {
    pub role: String,
    pub fmu: &'a S,
    pub parameters: Vec<(usize, Value)>,
}

/// Current values of every output, by type.
#[derive(Default, Debug)]
pub struct Store {
    pub real: Vec<f64>,
    pub int: Vec<i32>,
    pub string: Vec<String>,
    /// Output -> (family, index in its vector). Booleans live in `int`.
    pub slot: HashMap<VarRef, (VarType, usize)>,
    /// Columns in declaration order: (role.name-free output name, ref).
    pub columns: Vec<(String, VarRef)>,
}

impl Store {
    fn new<S: Source>(members: &[Member<S>]) -> Store {
        let mut s = Store::default();
        for (m, mem) in members.iter().enumerate() {
            for (var, v) in mem.fmu.md().outputs() {
                let r = VarRef { member: m, var };
                let fam = v.ty.family();
                let idx = match fam {
                    VarType::Real => push(&mut s.real, 0.0),
                    VarType::String => push(&mut s.string, String::new()),
                    _ => push(&mut s.int, 0),
                };
                s.slot.insert(r, (fam, idx));
                s.columns.push((v.name.clone(), r));
            }
        }
        s
    }

    /// The Real output called `name`, if any.
    pub fn real_slot(&self, name: &str) -> Option<usize> {
        self.columns
            .iter()
            .find(|(n, _)| n == name)
            .and_then(|(_, r)| match self.slot[r] {
                (VarType::Real, i) => Some(i),
                _ => None,
            })
    }

    /// Integer or Real output `name` as f64 reader.
    pub fn numeric(&self, name: &str) -> Option<(VarType, usize)> {
        self.columns
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, r)| self.slot[r])
            .filter(|(t, _)| *t != VarType::String)
    }

    pub fn value_f64(&self, (t, i): (VarType, usize)) -> f64 {
        match t {
            VarType::Real => self.real[i],
            _ => self.int[i] as f64,
        }
    }

    /// The (type, index) of every column, in column order.
    pub fn column_slots(&self) -> Vec<(VarType, usize)> {
        self.columns.iter().map(|(_, r)| self.slot[r]).collect()
    }

    /// Append the text of the value in `slot` (shortest round-trip form for
    /// Reals, so results.csv holds the exact values).
    pub fn write_text(&self, (t, i): (VarType, usize), out: &mut Vec<u8>) {
        use std::io::Write;
        let _ = match t {
            VarType::Real if self.real[i].is_finite() => {
                out.extend_from_slice(ryu::Buffer::new().format_finite(self.real[i]).as_bytes());
                Ok(())
            }
            VarType::Real => write!(out, "{}", self.real[i]),
            VarType::String => out.write_all(self.string[i].as_bytes()),
            _ => write!(out, "{}", self.int[i]),
        };
    }
}

/// The output layout of a run of `members` (the same as the run's store).
pub fn layout<S: Source>(members: &[Member<S>]) -> Store {
    Store::new(members)
}

fn push<T>(v: &mut Vec<T>, x: T) -> usize {
    v.push(x);
    v.len() - 1
}

/// Receives every communication point (after the feedthrough pass).
pub trait Observer {
    fn sample(&mut self, k: u64, t: f64, store: &Store);

    /// The outputs it reads: `None` (the default) for every output at every
    /// point. Outputs no connection needs are then read only where asked.
    fn demand(&self) -> Option<Demand> {
        None
    }

    /// Whether the run should end after this point (the default: never).
    fn done(&self) -> bool {
        false
    }
}

/// Two observers of one run (e.g. the results file and a study's
/// statistics): each sees every point; what they read is the union.
pub struct Both<'a, 'b>(pub &'a mut dyn Observer, pub &'b mut dyn Observer);

impl Observer for Both<'_, '_> {
    fn sample(&mut self, k: u64, t: f64, store: &Store) {
        self.0.sample(k, t, store);
        self.1.sample(k, t, store);
    }

    fn demand(&self) -> Option<Demand> {
        let (a, b) = (self.0.demand()?, self.1.demand()?);
        let mut always = a.always;
        for s in b.always {
            if !always.contains(&s) {
                always.push(s);
            }
        }
        Some(Demand {
            every: a.every.min(b.every),
            always,
        })
    }

    fn done(&self) -> bool {
        self.0.done() || self.1.done()
    }
}

/// What an [`Observer`] reads of the store.
#[derive(Clone, Debug)]
pub struct Demand {
    /// Every output is read at the points `k` with `k % every == 0`.
    pub every: u64,
    /// Slots read at every point (besides those connections need).
    pub always: Vec<(VarType, usize)>,
}

#[derive(Clone, Debug)]
pub struct Settings {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub ordering: Ordering,
}

/// How the FMUs step from one communication point to the next.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Ordering {
    /// Outputs resolved in feedthrough order at t_k, then every FMU steps
    /// with its inputs held (the module doc says why this is the default).
    #[default]
    Jacobi,
    /// The FMUs in member order, each fed from the latest outputs right
    /// before its own step (an FMU sees the t_{k+1} outputs of those
    /// before it); the observer sees the outputs read at t_k before the
    /// steps.
    GaussSeidel,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    Completed,
    /// An FMU returned fmi2Discard (e.g. a physical stop of its model):
    /// the run ends there.
    Discarded {
        time: f64,
        role: String,
        message: String,
    },
    /// fmi2Error / fmi2Fatal (or a failed get/set).
    Failed {
        time: f64,
        role: String,
        message: String,
    },
    /// Stopped from outside (a signal) before the stop time.
    Interrupted {
        time: f64,
    },
}

#[derive(Clone, Debug, Default)]
pub struct Timing {
    pub wall: Duration,
    pub steps: u64,
    /// Time inside the FMUs: each member's doStep, then all get/set calls.
    pub in_fmu: Vec<(String, Duration)>,
    /// Time spent in the observer (recording, statistics).
    pub observer: Duration,
}

impl Timing {
    pub fn fmu_total(&self) -> Duration {
        self.in_fmu.iter().map(|(_, d)| *d).sum()
    }

    /// Share of the wall time spent outside the FMUs.
    pub fn master_share(&self) -> f64 {
        let w = self.wall.as_secs_f64();
        if w > 0.0 {
            (w - self.fmu_total().as_secs_f64()).max(0.0) / w
        } else {
            0.0
        }
    }
}

pub struct Report {
    pub outcome: Outcome,
    pub end_time: f64,
    pub timing: Timing,
    /// Messages the FMUs logged (role, status, text), at most MAX_LOG.
    pub log: Vec<(String, i32, String)>,
}

const MAX_LOG: usize = 10_000;

/// The default communication step: the FMUs' DefaultExperiment stepSize.
/// FMI 2.0 CS steps all FMUs over the same interval, so where they differ
/// the smallest is taken: every FMU then steps at least as finely as its
/// author found accurate.
pub fn default_step<S: Source>(members: &[Member<S>]) -> Result<f64, String> {
    members
        .iter()
        .filter_map(|m| m.fmu.md().default_step)
        .filter(|h| *h > 0.0)
        .reduce(f64::min)
        .ok_or_else(|| "no FMU declares a DefaultExperiment stepSize: give --step".to_string())
}

/// One fmi2Get/fmi2Set batch of one base type, with the store slots of its
/// values, compiled once from the schedule so the loop neither allocates
/// nor looks anything up.
struct Batch {
    member: usize,
    set: bool,
    ty: VarType,
    vrs: Vec<u32>,
    /// Store slots: read into (get) or read from (set).
    slots: Vec<usize>,
    /// The same as runs of consecutive slots, `(first slot, length)` in
    /// batch order: most batches are one or two runs (a block of outputs
    /// wired to a block of inputs), copied as slices.
    runs: Vec<(usize, usize)>,
}

/// Whether every value is finite, in about one instruction per value:
/// `x * 0` is 0 for a finite x and NaN for NaN or an infinity, and NaN
/// stays NaN through the sums; four lanes so that the sums vectorise.
fn all_finite(xs: &[f64]) -> bool {
    let mut acc = [0.0f64; 4];
    let mut chunks = xs.chunks_exact(4);
    for c in &mut chunks {
        for k in 0..4 {
            acc[k] += c[k] * 0.0;
        }
    }
    for (k, x) in chunks.remainder().iter().enumerate() {
        acc[k] += x * 0.0;
    }
    acc[0] + acc[1] + acc[2] + acc[3] == 0.0
}

/// Runs of consecutive values in `slots` (see [`Batch::runs`]).
fn runs(slots: &[usize]) -> Vec<(usize, usize)> {
    let mut out: Vec<(usize, usize)> = Vec::new();
    for &s in slots {
        match out.last_mut() {
            Some((first, len)) if *first + *len == s => *len += 1,
            _ => out.push((s, 1)),
        }
    }
    out
}

/// The batches of one communication point: `(needed, extra)`. `needed`
/// holds every set and, in feedthrough order, the gets of the outputs that
/// `keep` asks for; `extra` the gets of the other outputs, which are read
/// after the pass when the observer wants every output.
fn compile<S: Source>(
    schedule: &Schedule,
    members: &[Member<S>],
    store: &Store,
    keep: &dyn Fn(&VarRef) -> bool,
) -> (Vec<Batch>, Vec<Batch>) {
    let (mut needed, mut extra) = (Vec::new(), Vec::new());
    for st in &schedule.stages {
        if let Stage::Get { member, vars } = st {
            let refs = |want: bool| -> Vec<usize> {
                vars.iter()
                    .copied()
                    .filter(|&var| {
                        keep(&VarRef {
                            member: *member,
                            var,
                        }) == want
                    })
                    .collect()
            };
            for (dst, vars) in [(&mut needed, refs(true)), (&mut extra, refs(false))] {
                let stage = Stage::Get {
                    member: *member,
                    vars,
                };
                dst.extend(compile_stage(&stage, schedule, members, store));
            }
        } else {
            needed.extend(compile_stage(st, schedule, members, store));
        }
    }
    (needed, extra)
}

fn compile_stage<S: Source>(
    st: &Stage,
    schedule: &Schedule,
    members: &[Member<S>],
    store: &Store,
) -> Vec<Batch> {
    let mut out = Vec::new();
    for ty in [
        VarType::Real,
        VarType::Integer,
        VarType::Boolean,
        VarType::String,
    ] {
        let (member, set, pairs): (usize, bool, Vec<(u32, usize)>) = match st {
            Stage::Get { member, vars } => {
                let md = members[*member].fmu.md();
                let pairs = vars
                    .iter()
                    .filter(|&&v| md.variables[v].ty.family() == ty)
                    .map(|&v| {
                        (
                            md.variables[v].vr,
                            store.slot[&VarRef {
                                member: *member,
                                var: v,
                            }]
                                .1,
                        )
                    })
                    .collect();
                (*member, false, pairs)
            }
            Stage::Set {
                member,
                connections,
            } => {
                let md = members[*member].fmu.md();
                let pairs = connections
                    .iter()
                    .map(|&c| &schedule.connections[c])
                    .filter(|c| c.ty == ty)
                    .map(|c| (md.variables[c.to.var].vr, store.slot[&c.from].1))
                    .collect();
                (*member, true, pairs)
            }
        };
        if !pairs.is_empty() {
            let (vrs, slots): (Vec<u32>, Vec<usize>) = pairs.into_iter().unzip();
            out.push(Batch {
                member,
                set,
                ty,
                vrs,
                runs: runs(&slots),
                slots,
            });
        }
    }
    out
}

/// Gauss-Seidel: the gets of the outputs wired into member `m`, then the
/// sets of its inputs.
fn feed_batches<S: Source>(
    m: usize,
    schedule: &Schedule,
    members: &[Member<S>],
    store: &Store,
) -> Vec<Batch> {
    let into: Vec<usize> = (0..schedule.connections.len())
        .filter(|&c| schedule.connections[c].to.member == m)
        .collect();
    let mut out = Vec::new();
    for src in 0..members.len() {
        let vars: Vec<usize> = into
            .iter()
            .map(|&c| schedule.connections[c].from)
            .filter(|f| f.member == src)
            .map(|f| f.var)
            .collect();
        if !vars.is_empty() {
            let get = Stage::Get { member: src, vars };
            out.extend(compile_stage(&get, schedule, members, store));
        }
    }
    let set = Stage::Set {
        member: m,
        connections: into,
    };
    out.extend(compile_stage(&set, schedule, members, store));
    out
}

struct Runner<'f, 'm, S: Source> {
    members: &'m [Member<'f, S>],
    inst: Vec<S::Unit<'f>>,
    /// The needed batches, then the extra ones ([`compile`]), then (Gauss-
    /// Seidel) the feeds of each member.
    batches: Vec<Batch>,
    n_needed: usize,
    /// Gauss-Seidel: the batches that feed member m before its step.
    feeds: Vec<std::ops::Range<usize>>,
    store: Store,
    clock: Clock,
    /// Clock ticks in each member's fmi2DoStep.
    in_fmu: Vec<u64>,
    /// Clock ticks in each member's fmi2Get/fmi2Set calls of the
    /// feedthrough passes (where feedthrough outputs are computed).
    exchange_time: Vec<u64>,
    /// Ticks in the reads of the outputs no connection needs (timed at
    /// every results row: sampling them would alias with the row interval).
    extra_time: Vec<u64>,
    log: Vec<(String, i32, String)>,
    buf_real: Vec<f64>,
    buf_int: Vec<i32>,
    buf_str: Vec<String>,
}

/// A failed call: which member, and the error.
type Fail = (usize, CallError);

impl<S: Source> Runner<'_, '_, S> {
    fn drain_log(&mut self) {
        for (m, inst) in self.inst.iter().enumerate() {
            for msg in inst.take_log() {
                if self.log.len() < MAX_LOG {
                    self.log.push((
                        self.members[m].role.clone(),
                        msg.status,
                        format!("[{}] {}", msg.category, msg.message),
                    ));
                }
            }
        }
    }

    fn set_parameters(&mut self, m: usize) -> Result<(), CallError> {
        let md = self.members[m].fmu.md();
        for (var, v) in &self.members[m].parameters {
            let vr = [md.variables[*var].vr];
            let inst = &mut self.inst[m];
            match v {
                Value::Real(x) => inst.set_real(&vr, &[*x])?,
                Value::Integer(i) => inst.set_integer(&vr, &[*i])?,
                Value::Boolean(b) => inst.set_boolean(&vr, &[*b as i32])?,
                Value::String(s) => inst.set_string(&vr, std::slice::from_ref(s))?,
            }
        }
        Ok(())
    }

    /// Run the feedthrough pass at one communication point.
    /// `timing`: this point is one of those timed ([`TIMING_EVERY`]).
    fn exchange(&mut self, timing: bool) -> Result<(), Fail> {
        self.batches_in(0..self.n_needed, timing.then_some(false))
    }

    /// Read the outputs no connection needs (for a full observer sample),
    /// always timed.
    fn read_extra(&mut self) -> Result<(), Fail> {
        self.batches_in(self.n_needed..self.batches.len(), Some(true))
    }

    /// `timed`: `None` untimed, `Some(extra)` timed into the extra or the
    /// exchange accumulator.
    fn batches_in(
        &mut self,
        range: std::ops::Range<usize>,
        timed: Option<bool>,
    ) -> Result<(), Fail> {
        for i in range {
            if !self.finite_set(i) {
                return Err(self.not_finite(i));
            }
            self.batch(i, timed)
                .map_err(|e| (self.batches[i].member, e))?;
        }
        Ok(())
    }

    /// Before Reals are set into an FMU: whether each is finite (else the
    /// failure is the FMU that output it, [`Runner::not_finite`]). A batch
    /// of several runs is gathered into `buf_real` here, where
    /// [`Runner::batch`] sets it from, so that the check is one pass over
    /// contiguous values.
    fn finite_set(&mut self, i: usize) -> bool {
        let b = &self.batches[i];
        if !b.set || b.ty != VarType::Real {
            return true;
        }
        let real = &self.store.real;
        if let [(first, len)] = b.runs[..] {
            return all_finite(&real[first..first + len]);
        }
        self.buf_real.clear();
        for &(first, len) in &b.runs {
            self.buf_real.extend_from_slice(&real[first..first + len]);
        }
        all_finite(&self.buf_real)
    }

    /// The failure of a batch that holds a NaN or infinity: the FMU that
    /// output it (a NaN command is the controller's fault, not that of the
    /// plant that would refuse it), naming the variable.
    fn not_finite(&self, i: usize) -> Fail {
        let b = &self.batches[i];
        let real = &self.store.real;
        let (k, &slot) = b
            .slots
            .iter()
            .enumerate()
            .find(|(_, &s)| !real[s].is_finite())
            .expect("a non-finite value is in one of the batch's slots");
        let from = self
            .store
            .slot
            .iter()
            .find(|(_, &(ty, s))| ty == VarType::Real && s == slot)
            .map(|(r, _)| *r)
            .expect("every Real slot belongs to an output");
        let md = self.members[b.member].fmu.md();
        let to = md
            .variables
            .iter()
            .find(|v| v.vr == b.vrs[k] && v.causality == crate::md::Causality::Input)
            .map_or("?", |v| v.name.as_str());
        let (src, dst) = (
            &self.members[from.member].role,
            &self.members[b.member].role,
        );
        let name = &self.members[from.member].fmu.md().variables[from.var].name;
        (
            from.member,
            CallError {
                status: fmi2_types::Status::Error.raw(),
                message: format!(
                    "{src}: output `{name}` is {}; not set into input `{to}` of {dst}",
                    real[slot]
                ),
            },
        )
    }

    /// One get or set batch. The clock brackets the FMU call alone (two
    /// reads per call): the master's copying between the store and the call
    /// buffers is the master's own time.
    fn batch(&mut self, i: usize, timed_into: Option<bool>) -> Result<(), CallError> {
        let b = &self.batches[i];
        let inst = &mut self.inst[b.member];
        let st = &mut self.store;
        let clock = &self.clock;
        let mut spent = timed_into.map(|extra| {
            if extra {
                &mut self.extra_time[b.member]
            } else {
                &mut self.exchange_time[b.member]
            }
        });
        let mut timed = |call: &mut dyn FnMut() -> Result<(), CallError>| {
            let Some(spent) = spent.as_mut() else {
                return call();
            };
            let t0 = clock.now();
            let r = call();
            **spent += clock.span(t0, clock.now());
            r
        };
        let n = b.vrs.len();
        match (b.ty, b.set) {
            // One run of slots (the usual case): straight into / out of the
            // store, no copy.
            (VarType::Real, false) if b.runs.len() == 1 => {
                let (first, len) = b.runs[0];
                let dst = &mut st.real[first..first + len];
                timed(&mut || inst.get_real(&b.vrs, dst))?;
            }
            (VarType::Real, true) if b.runs.len() == 1 => {
                let (first, len) = b.runs[0];
                let src = &st.real[first..first + len];
                timed(&mut || inst.set_real(&b.vrs, src))?;
            }
            (VarType::Real, false) => {
                self.buf_real.resize(n, 0.0);
                let buf = &mut self.buf_real;
                timed(&mut || inst.get_real(&b.vrs, buf))?;
                let mut k = 0;
                for &(first, len) in &b.runs {
                    st.real[first..first + len].copy_from_slice(&self.buf_real[k..k + len]);
                    k += len;
                }
            }
            (VarType::Real, true) => {
                // Gathered from the store by `finite_set`.
                let buf = &self.buf_real;
                timed(&mut || inst.set_real(&b.vrs, buf))?;
            }
            (VarType::String, false) => {
                self.buf_str.resize(n, String::new());
                let buf = &mut self.buf_str;
                timed(&mut || inst.get_string(&b.vrs, buf))?;
                for (k, &s) in b.slots.iter().enumerate() {
                    st.string[s] = std::mem::take(&mut self.buf_str[k]);
                }
            }
            (VarType::String, true) => {
                self.buf_str.clear();
                self.buf_str
                    .extend(b.slots.iter().map(|&s| st.string[s].clone()));
                let buf = &self.buf_str;
                timed(&mut || inst.set_string(&b.vrs, buf))?;
            }
            (ty, false) => {
                self.buf_int.resize(n, 0);
                let buf = &mut self.buf_int;
                if ty == VarType::Boolean {
                    timed(&mut || inst.get_boolean(&b.vrs, buf))?;
                } else {
                    timed(&mut || inst.get_integer(&b.vrs, buf))?;
                }
                for (k, &s) in b.slots.iter().enumerate() {
                    st.int[s] = self.buf_int[k];
                }
            }
            (ty, true) => {
                self.buf_int.clear();
                self.buf_int.extend(b.slots.iter().map(|&s| st.int[s]));
                let buf = &self.buf_int;
                if ty == VarType::Boolean {
                    timed(&mut || inst.set_boolean(&b.vrs, buf))?;
                } else {
                    timed(&mut || inst.set_integer(&b.vrs, buf))?;
                }
            }
        }
        Ok(())
    }
}

/// The clock is read around the FMU calls at every `TIMING_EVERY`-th
/// communication point only, and their sums are scaled to all points: a
/// clock read costs ~25 ns in this VM, about 0.5 us per point when every
/// call is timed (4 % of a 12 us point). The calls do the same work at
/// every point, so 1 in 8 estimates their shares to well under 0.1 % over
/// thousands of points. (The observer, whose work is uneven, is timed at
/// every point.)
const TIMING_EVERY: u64 = 8;

/// Instantiate, initialise and run `members` wired by `schedule`. Errors
/// before the first step (instantiation, parameters, initialisation) are
/// returned as Err; a failure during stepping ends the run with an Outcome,
/// after the observer has seen every communication point reached.
pub fn run<S: Source>(
    members: &[Member<S>],
    schedule: &Schedule,
    settings: &Settings,
    observer: &mut dyn Observer,
    progress: &mut dyn FnMut(f64),
) -> Result<Report, String> {
    let mut inst = Vec::new();
    for m in members {
        inst.push(m.fmu.instantiate(&m.role)?);
    }
    let store = Store::new(members);
    let demand = observer.demand();
    let mut keep: std::collections::HashSet<VarRef> =
        schedule.connections.iter().map(|c| c.from).collect();
    let every = match &demand {
        Some(d) => {
            keep.extend(
                store
                    .slot
                    .iter()
                    .filter(|(_, s)| d.always.contains(s))
                    .map(|(r, _)| *r),
            );
            d.every.max(1)
        }
        None => 1,
    };
    let (mut batches, extra) = compile(schedule, members, &store, &|r| {
        demand.is_none() || keep.contains(r)
    });
    if settings.ordering == Ordering::GaussSeidel {
        // No feedthrough pass: the point reads outputs only; each member's
        // inputs are fed right before its step.
        batches.retain(|b| !b.set);
    }
    let n_needed = batches.len();
    batches.extend(extra);
    let mut feeds = Vec::new();
    if settings.ordering == Ordering::GaussSeidel {
        for m in 0..members.len() {
            let first = batches.len();
            batches.extend(feed_batches(m, schedule, members, &store));
            feeds.push(first..batches.len());
        }
    }
    let mut r = Runner {
        members,
        inst,
        batches,
        n_needed,
        feeds,
        store,
        clock: Clock::start(),
        in_fmu: vec![0; members.len()],
        exchange_time: vec![0; members.len()],
        extra_time: vec![0; members.len()],
        log: Vec::new(),
        buf_real: Vec::new(),
        buf_int: Vec::new(),
        buf_str: Vec::new(),
    };
    let init_err = |r: &mut Runner<S>, m: usize, e: CallError| {
        r.drain_log();
        format!(
            "initialisation of {} ({}): {}",
            members[m].role,
            members[m].fmu.origin(),
            e.message
        )
    };
    for m in 0..members.len() {
        let res = r.inst[m]
            .setup_experiment(settings.start, Some(settings.stop))
            .and_then(|_| r.set_parameters(m))
            .and_then(|_| r.inst[m].enter_initialization_mode());
        if let Err(e) = res {
            return Err(init_err(&mut r, m, e));
        }
    }
    for m in 0..members.len() {
        if let Err(e) = r.inst[m].exit_initialization_mode() {
            return Err(init_err(&mut r, m, e));
        }
    }
    r.clock = Clock::start();
    let mut observer_ticks = 0u64;
    let n = ((settings.stop - settings.start) / settings.step - 1e-9)
        .ceil()
        .max(0.0) as u64;
    let mut outcome = Outcome::Completed;
    let mut end_time = settings.start;
    let mut k = 0u64;
    let time_of = |k: u64| settings.start + k as f64 * settings.step;
    // Points timed (exchange and observer) and steps timed (doStep).
    let (mut points_timed, mut steps_timed) = (0u64, 0u64);
    loop {
        let t = time_of(k);
        let timing = k % TIMING_EVERY == 0;
        points_timed += timing as u64;
        let pass = r.exchange(timing).and_then(|_| {
            if k % every == 0 {
                r.read_extra()
            } else {
                Ok(())
            }
        });
        if let Err((m, e)) = pass {
            outcome = Outcome::Failed {
                time: t,
                role: members[m].role.clone(),
                message: e.message,
            };
            break;
        }
        // The observer is timed at every point: its work is uneven (a
        // results row every so many points), which sampling would alias.
        let t0 = r.clock.now();
        observer.sample(k, t, &r.store);
        progress(t);
        let mut t1 = r.clock.now();
        observer_ticks += r.clock.span(t0, t1);
        end_time = t;
        if k == n || observer.done() {
            break;
        }
        let h = (time_of(k + 1)).min(settings.stop) - t;
        let mut failed = None;
        steps_timed += timing as u64;
        for m in 0..members.len() {
            let res = match r.feeds.get(m) {
                Some(feed) => r.batches_in(feed.clone(), timing.then_some(false)),
                None => Ok(()),
            }
            .and_then(|_| r.inst[m].do_step(t, h).map_err(|e| (m, e)));
            if timing {
                let t2 = r.clock.now();
                r.in_fmu[m] += r.clock.span(t1, t2);
                t1 = t2;
            }
            if let Err(fail) = res {
                failed = Some(fail);
                break;
            }
        }
        if let Some((m, e)) = failed {
            r.drain_log();
            let (role, message) = (members[m].role.clone(), e.message);
            outcome = if e.status == fmi2_types::Status::Discard.raw() {
                Outcome::Discarded {
                    time: t,
                    role,
                    message,
                }
            } else {
                Outcome::Failed {
                    time: t,
                    role,
                    message,
                }
            };
            break;
        }
        if k % 1024 == 0 {
            r.drain_log();
        }
        k += 1;
    }
    let (wall, to_duration) = r.clock.finish();
    // The sampled points stand for all: scale by points (steps) done over
    // points (steps) timed.
    let scaled = |ticks: u64, done: u64, timed: u64| {
        to_duration(ticks).mul_f64(if timed > 0 {
            done as f64 / timed as f64
        } else {
            0.0
        })
    };
    let points = k + 1;
    let timing = Timing {
        wall,
        steps: k,
        in_fmu: members
            .iter()
            .map(|m| format!("{} doStep", m.role))
            .zip(r.in_fmu.iter().map(|&t| scaled(t, k, steps_timed)))
            .chain(
                members.iter().map(|m| format!("{} get/set", m.role)).zip(
                    r.exchange_time
                        .iter()
                        .zip(&r.extra_time)
                        .map(|(&t, &x)| scaled(t, points, points_timed) + to_duration(x)),
                ),
            )
            .collect(),
        observer: to_duration(observer_ticks),
    };
    if outcome == Outcome::Completed {
        for i in r.inst.iter_mut() {
            // A failed fmi2Terminate after a completed run is reported in
            // the log only: the results are complete.
            let _ = i.terminate();
        }
    }
    r.drain_log();
    Ok(Report {
        outcome,
        end_time,
        timing,
        log: r.log,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::LogMessage;
    use crate::md::{self, ModelDescription};
    use std::ffi::c_int;

    /// A unit with one Real output `cmd` (vr 0) that becomes `bad` from
    /// step `bad_from` on, and one Real input (vr 1) that refuses NaN as
    /// a real FMU would.
    struct Fake {
        md: ModelDescription,
        bad: f64,
        bad_from: u32,
    }

    struct FakeUnit {
        steps: u32,
        bad: f64,
        bad_from: u32,
    }

    fn desc(output: &str, input: &str) -> ModelDescription {
        md::parse(&format!(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="F" guid="g"><CoSimulation modelIdentifier="F"/>
            <DefaultExperiment stepSize="0.1"/><ModelVariables>
            <ScalarVariable name="{output}" valueReference="0" causality="output"><Real unit="1"/></ScalarVariable>
            <ScalarVariable name="{input}" valueReference="1" causality="input"><Real unit="1" start="0"/></ScalarVariable>
            </ModelVariables><ModelStructure><Outputs><Unknown index="1" dependencies=""/></Outputs></ModelStructure></fmiModelDescription>"#
        ))
        .unwrap()
    }

    impl Source for Fake {
        type Unit<'a> = FakeUnit;
        fn md(&self) -> &ModelDescription {
            &self.md
        }
        fn origin(&self) -> String {
            "fake".into()
        }
        fn instantiate(&self, _name: &str) -> Result<FakeUnit, String> {
            Ok(FakeUnit {
                steps: 0,
                bad: self.bad,
                bad_from: self.bad_from,
            })
        }
    }

    fn ok<T>(x: T) -> Result<T, CallError> {
        Ok(x)
    }

    impl Unit for FakeUnit {
        fn setup_experiment(&mut self, _: f64, _: Option<f64>) -> Result<(), CallError> {
            ok(())
        }
        fn enter_initialization_mode(&mut self) -> Result<(), CallError> {
            ok(())
        }
        fn exit_initialization_mode(&mut self) -> Result<(), CallError> {
            ok(())
        }
        fn do_step(&mut self, _: f64, _: f64) -> Result<c_int, CallError> {
            self.steps += 1;
            ok(0)
        }
        fn terminate(&mut self) -> Result<(), CallError> {
            ok(())
        }
        fn get_real(&mut self, _: &[u32], out: &mut [f64]) -> Result<(), CallError> {
            out[0] = if self.steps >= self.bad_from {
                self.bad
            } else {
                1.0
            };
            ok(())
        }
        fn set_real(&mut self, _: &[u32], v: &[f64]) -> Result<(), CallError> {
            if v[0].is_nan() {
                return Err(CallError {
                    status: fmi2_types::Status::Error.raw(),
                    message: "fmi2SetReal: cannot be set to NaN".into(),
                });
            }
            ok(())
        }
        fn get_integer(&mut self, _: &[u32], _: &mut [i32]) -> Result<(), CallError> {
            ok(())
        }
        fn set_integer(&mut self, _: &[u32], _: &[i32]) -> Result<(), CallError> {
            ok(())
        }
        fn get_boolean(&mut self, _: &[u32], _: &mut [i32]) -> Result<(), CallError> {
            ok(())
        }
        fn set_boolean(&mut self, _: &[u32], _: &[i32]) -> Result<(), CallError> {
            ok(())
        }
        fn get_string(&mut self, _: &[u32], _: &mut [String]) -> Result<(), CallError> {
            ok(())
        }
        fn set_string(&mut self, _: &[u32], _: &[String]) -> Result<(), CallError> {
            ok(())
        }
        fn take_log(&self) -> Vec<LogMessage> {
            Vec::new()
        }
    }

    struct Nobody;
    impl Observer for Nobody {
        fn sample(&mut self, _: u64, _: f64, _: &Store) {}
    }

    /// A pilot whose command turns `bad` at its third step, wired into a
    /// body; the run's outcome.
    fn fly(bad: f64, ordering: Ordering) -> Outcome {
        let pilot = Fake {
            md: desc("cmd", "state"),
            bad,
            bad_from: 3,
        };
        let body = Fake {
            md: desc("state", "cmd"),
            bad: 0.0,
            bad_from: u32::MAX,
        };
        let members = [
            Member {
                role: "body".into(),
                fmu: &body,
                parameters: vec![],
            },
            Member {
                role: "pilot".into(),
                fmu: &pilot,
                parameters: vec![],
            },
        ];
        let mds = [("body", &body.md), ("pilot", &pilot.md)];
        let schedule = crate::system::wire(&mds).unwrap();
        let settings = Settings {
            start: 0.0,
            stop: 1.0,
            step: 0.1,
            ordering,
        };
        run(&members, &schedule, &settings, &mut Nobody, &mut |_| {})
            .unwrap()
            .outcome
    }

    #[test]
    fn all_finite_finds_any_nan_or_infinity() {
        for n in 0..11 {
            let ok: Vec<f64> = (0..n).map(|i| i as f64 * -1e300).collect();
            assert!(all_finite(&ok));
            for i in 0..n {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut v = ok.clone();
                    v[i] = bad;
                    assert!(!all_finite(&v), "{v:?}");
                }
            }
        }
    }

    #[test]
    fn a_non_finite_output_is_blamed_on_its_fmu() {
        for ordering in [Ordering::Jacobi, Ordering::GaussSeidel] {
            for (bad, text) in [(f64::NAN, "NaN"), (f64::INFINITY, "inf")] {
                let Outcome::Failed {
                    time,
                    role,
                    message,
                } = fly(bad, ordering)
                else {
                    panic!("{ordering:?} {bad}: not a failure");
                };
                assert_eq!(role, "pilot", "{message}");
                assert_eq!(
                    message,
                    format!("pilot: output `cmd` is {text}; not set into input `cmd` of body")
                );
                assert!((time - 0.3).abs() < 1e-12, "{time}");
            }
        }
        assert_eq!(fly(1.0, Ordering::Jacobi), Outcome::Completed);
    }
}
