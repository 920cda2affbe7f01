//! A small co-simulation master for the closed-loop tests: KitePlant,
//! OceanFlow and KiteController through `fmi_export::local::Local` (the C
//! entry points' code path), wired by the name rule of INTERFACE.md.
//!
//! Communication step k, all FMUs at t_k:
//! 1. flow: query points <- plant (the flow feeds through: its outputs are
//!    the flow at these points at t_k);
//! 2. plant: flow[i] <- flow (so that the plant's `kite.flow_*`, which feed
//!    through from flow[1], are those of t_k);
//! 3. controller: its inputs <- plant (commands at t_k, no delay: the
//!    controller's commands feed through from its inputs);
//! 4. plant: ctrl.* <- controller;
//! 5. every FMU steps from t_k to t_k + h with its inputs held.
//!
//! Every input therefore sees its source at the same communication point
//! (no artificial delay, nothing extrapolated), which is the sampled-data
//! loop the controller is designed for. `gauss_seidel` switches to the
//! sequential order plant -> flow -> controller, which the controller's
//! feed-through makes give the same commands (a closed-loop test).

pub mod flight;

use fmi_export::local::{CallError, Local};
use fmi_export::vars::{Causality, Declarations};
use fmi_export::{Kind, Model, Status};
use fmu_controller::KiteController;
use fmu_flow::OceanFlow;
use fmu_kite::KitePlant;
use std::path::{Path, PathBuf};

/// What the master needs of an FMU instance.
pub trait Unit {
    fn decl(&self) -> &Declarations;
    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), CallError>;
    fn set(&mut self, vrs: &[u32], v: &[f64]) -> Result<(), CallError>;
    fn step(&mut self, t: f64, h: f64) -> Result<Status, CallError>;
    fn integer(&mut self, name: &str) -> Result<i32, CallError>;
    fn boolean(&mut self, vr: u32) -> Result<bool, CallError>;
}

impl<M: Model> Unit for Local<M> {
    fn decl(&self) -> &Declarations {
        self.declarations()
    }
    fn get(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), CallError> {
        self.get_reals(vrs, out)
    }
    fn set(&mut self, vrs: &[u32], v: &[f64]) -> Result<(), CallError> {
        self.set_reals(vrs, v)
    }
    fn step(&mut self, t: f64, h: f64) -> Result<Status, CallError> {
        Local::step(self, t, h)
    }
    fn integer(&mut self, name: &str) -> Result<i32, CallError> {
        self.get_integer(name)
    }
    fn boolean(&mut self, vr: u32) -> Result<bool, CallError> {
        let name = self
            .declarations()
            .get(vr)
            .map(|v| v.name.clone())
            .unwrap_or_default();
        self.get_boolean(&name)
    }
}

pub const PLANT: usize = 0;
pub const FLOW: usize = 1;
pub const CTRL: usize = 2;
const NAMES: [&str; 3] = ["KitePlant", "OceanFlow", "KiteController"];
/// Input exchange order of one communication step (see the module doc).
const ORDER: [usize; 4] = [FLOW, PLANT, CTRL, PLANT];

/// Connections into one FMU from one source: value references.
struct Wire {
    src: usize,
    src_vr: Vec<u32>,
    dst_vr: Vec<u32>,
}

/// A parameter value for one FMU before initialisation.
pub enum Value {
    Real(f64),
    Int(i32),
    Bool(bool),
    Str(&'static str),
}

/// The folder with the data files an FMU ships in its resources (the
/// files named by its `ModelInfo::resources`, copied once).
fn resources<M: Model>() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let info = M::info();
    let dir = std::env::temp_dir().join(format!(
        "fmu-controller-tests-{}-resources",
        info.model_identifier
    ));
    std::fs::create_dir_all(&dir).unwrap();
    for r in info.resources {
        let src = root.join(r);
        let dst = dir.join(src.file_name().unwrap());
        if !dst.exists() {
            // Per thread: the tests of one binary run in parallel threads
            // of one process, and may copy the same file at once.
            let tmp = dst.with_extension(format!(
                "tmp{}-{:?}",
                std::process::id(),
                std::thread::current().id()
            ));
            std::fs::copy(&src, &tmp).unwrap();
            std::fs::rename(&tmp, &dst).unwrap();
        }
    }
    dir
}

fn instantiate<M: Model>(params: &[(&str, Value)]) -> Result<Local<M>, CallError> {
    let mut u = Local::<M>::new(M::info().model_identifier, Some(&resources::<M>()));
    for (name, v) in params {
        match v {
            Value::Real(x) => u.set_real(name, *x)?,
            Value::Int(x) => u.set_integer(name, *x)?,
            Value::Bool(x) => u.set_boolean(name, *x)?,
            Value::Str(x) => u.set_string(name, x)?,
        }
    }
    u.init(0.0)?;
    Ok(u)
}

/// The three FMUs, wired.
pub struct System {
    units: Vec<Box<dyn Unit>>,
    wires: [Vec<Wire>; 3],
    pub t: f64,
    pub h: f64,
    /// Step with [`System::step_gauss_seidel`] instead of the default order.
    pub gauss_seidel: bool,
}

/// Parameters of each FMU (plant, flow, controller), by name.
#[derive(Default)]
pub struct Setup {
    pub plant: Vec<(&'static str, Value)>,
    pub flow: Vec<(&'static str, Value)>,
    pub ctrl: Vec<(&'static str, Value)>,
}

impl System {
    pub fn new(setup: &Setup, h: f64) -> Result<System, String> {
        let e = |who: usize| move |err: CallError| format!("{}: {err}", NAMES[who]);
        let units: Vec<Box<dyn Unit>> = vec![
            Box::new(instantiate::<KitePlant>(&setup.plant).map_err(e(PLANT))?),
            Box::new(instantiate::<OceanFlow>(&setup.flow).map_err(e(FLOW))?),
            Box::new(instantiate::<KiteController>(&setup.ctrl).map_err(e(CTRL))?),
        ];
        let wires = [0, 1, 2].map(|dst| wires_into(&units, dst));
        Ok(System {
            units,
            wires,
            t: 0.0,
            h,
            gauss_seidel: false,
        })
    }

    /// Value reference of output/any variable `name` of unit `u`.
    pub fn vr(&self, u: usize, name: &str) -> u32 {
        self.units[u]
            .decl()
            .by_name(name)
            .unwrap_or_else(|| panic!("{} has no `{name}`", NAMES[u]))
            .vr
    }

    pub fn get(&mut self, u: usize, vrs: &[u32], out: &mut [f64]) {
        self.units[u].get(vrs, out).unwrap();
    }

    fn feed(&mut self, dst: usize) -> Result<(), String> {
        for w in 0..self.wires[dst].len() {
            let (src, n) = (self.wires[dst][w].src, self.wires[dst][w].src_vr.len());
            let mut buf = vec![0.0; n];
            let wire = &self.wires[dst][w];
            self.units[src]
                .get(&wire.src_vr, &mut buf)
                .map_err(|e| format!("{}: get: {e}", NAMES[src]))?;
            self.units[dst]
                .set(&wire.dst_vr, &buf)
                .map_err(|e| format!("{}: set: {e}", NAMES[dst]))?;
        }
        Ok(())
    }

    /// Exchange the inputs at `t` (module doc).
    pub fn exchange(&mut self) -> Result<(), String> {
        for dst in ORDER {
            self.feed(dst)?;
        }
        Ok(())
    }

    /// One communication step: exchange, then step every FMU. `Err` names
    /// the FMU and carries its message (a plant discard is a physical stop).
    pub fn step(&mut self) -> Result<(), String> {
        if self.gauss_seidel {
            return self.step_gauss_seidel();
        }
        self.exchange()?;
        for (unit, name) in self.units.iter_mut().zip(NAMES) {
            if let Err(e) = unit.step(self.t, self.h) {
                return Err(format!("t = {:.2} s, {name}: {e}", self.t));
            }
        }
        self.t += self.h;
        Ok(())
    }

    /// One step of a Gauss-Seidel master instead (plant, flow, controller:
    /// each FMU's inputs set from the latest outputs right before its own
    /// step), to show that the loop does not depend on the master's order.
    fn step_gauss_seidel(&mut self) -> Result<(), String> {
        for u in [PLANT, FLOW, CTRL] {
            self.feed(u)?;
            if let Err(e) = self.units[u].step(self.t, self.h) {
                return Err(format!("t = {:.2} s, {}: {e}", self.t, NAMES[u]));
            }
        }
        self.t += self.h;
        Ok(())
    }

    pub fn integer(&mut self, u: usize, name: &str) -> i32 {
        self.units[u].integer(name).unwrap()
    }

    pub fn boolean(&mut self, u: usize, vr: u32) -> bool {
        self.units[u].boolean(vr).unwrap()
    }
}

/// Each Real input of `dst` fed by the one output of the same name of the
/// other FMUs (INTERFACE.md's rule); an input without a source keeps its
/// start value, a name output by two FMUs is a contract violation.
fn wires_into(units: &[Box<dyn Unit>], dst: usize) -> Vec<Wire> {
    let mut wires: Vec<Wire> = Vec::new();
    for v in units[dst].decl().variables() {
        if v.causality != Causality::Input || v.kind != Kind::Real {
            continue;
        }
        let sources: Vec<(usize, u32)> = (0..units.len())
            .filter(|&s| s != dst)
            .filter_map(|s| {
                units[s]
                    .decl()
                    .by_name(&v.name)
                    .filter(|o| o.causality == Causality::Output)
                    .map(|o| (s, o.vr))
            })
            .collect();
        assert!(
            sources.len() <= 1,
            "`{}` is output by more than one FMU",
            v.name
        );
        let Some(&(src, src_vr)) = sources.first() else {
            continue;
        };
        match wires.iter_mut().find(|w| w.src == src) {
            Some(w) => {
                w.src_vr.push(src_vr);
                w.dst_vr.push(v.vr);
            }
            None => wires.push(Wire {
                src,
                src_vr: vec![src_vr],
                dst_vr: vec![v.vr],
            }),
        }
    }
    wires
}

/// Number of inputs of `dst` that the rule connects.
pub fn connected_inputs(sys: &System, dst: usize) -> usize {
    sys.wires[dst].iter().map(|w| w.dst_vr.len()).sum()
}
