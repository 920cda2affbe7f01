//! The ocean-kite system in one process: KitePlant, OceanFlow and
//! KiteController as fmi-export models ([`fmi_master::local::InProcess`],
//! the C entry points' code path), wired by the name rule of INTERFACE.md
//! and stepped by fmi-master, the master kitesim runs the packaged FMUs
//! with. The closed-loop tests, the `fly` example (the controller's gains
//! and step study) and the controller's `sample` bench fly it.

pub mod cli;
pub mod flight;

use fmi_master::local::InProcess;
use fmi_master::master::{self, Member, Observer, Ordering, Report, Settings, Store};
use fmi_master::scenario::Value;
use fmi_master::system::{self, Schedule};
use fmu_controller::KiteController;
use fmu_flow::OceanFlow;
use fmu_kite::KitePlant;
use std::path::Path;

pub const PLANT: usize = 0;
pub const FLOW: usize = 1;
pub const CTRL: usize = 2;
const ROLES: [&str; 3] = ["plant", "flow", "controller"];

/// Parameters of each FMU (plant, flow, controller), by name.
#[derive(Default)]
pub struct Setup {
    pub plant: Vec<(&'static str, Value)>,
    pub flow: Vec<(&'static str, Value)>,
    pub ctrl: Vec<(&'static str, Value)>,
}

/// The three FMUs, wired.
pub struct System {
    fmus: [InProcess; 3],
    parameters: [Vec<(usize, Value)>; 3],
    schedule: Schedule,
    /// Communication step, s.
    pub h: f64,
    /// Step with a Gauss-Seidel master (plant, flow, controller) instead of
    /// the default Jacobi order.
    pub gauss_seidel: bool,
}

impl System {
    pub fn new(setup: &Setup, h: f64) -> Result<System, String> {
        System::with_controller::<KiteController>(setup, h)
    }

    /// The system with the controller `C` (any fmi-export model that fills
    /// the controller's role, e.g. `fmu_course::CourseController`) in place
    /// of the stock one; `setup.ctrl` names its parameters.
    pub fn with_controller<C: fmi_export::Model>(setup: &Setup, h: f64) -> Result<System, String> {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .ok_or("no workspace root")?;
        let fmus = [
            InProcess::new::<KitePlant>(root)?,
            InProcess::new::<OceanFlow>(root)?,
            InProcess::new::<C>(root)?,
        ];
        let mut parameters: [Vec<(usize, Value)>; 3] = Default::default();
        for (u, set) in [&setup.plant, &setup.flow, &setup.ctrl]
            .into_iter()
            .enumerate()
        {
            let md = fmi_master::unit::Source::md(&fmus[u]);
            for (name, v) in set {
                let i = md
                    .variables
                    .iter()
                    .position(|x| x.name == *name)
                    .ok_or_else(|| format!("{} has no `{name}`", md.model_identifier))?;
                parameters[u].push((i, v.clone()));
            }
        }
        let mds: Vec<_> = ROLES
            .iter()
            .zip(&fmus)
            .map(|(r, f)| (*r, fmi_master::unit::Source::md(f)))
            .collect();
        let schedule = system::wire(&mds)?;
        Ok(System {
            fmus,
            parameters,
            schedule,
            h,
            gauss_seidel: false,
        })
    }

    fn members(&self) -> Vec<Member<'_, InProcess>> {
        (0..3)
            .map(|u| Member {
                role: ROLES[u].to_string(),
                fmu: &self.fmus[u],
                parameters: self.parameters[u].clone(),
            })
            .collect()
    }

    /// Where each output lives in the store the observers see.
    pub fn layout(&self) -> Store {
        master::layout(&self.members())
    }

    /// Fly from t = 0 to `stop` (or until `observer` is done).
    pub fn run(&self, stop: f64, observer: &mut dyn Observer) -> Result<Report, String> {
        let settings = Settings {
            start: 0.0,
            stop,
            step: self.h,
            ordering: if self.gauss_seidel {
                Ordering::GaussSeidel
            } else {
                Ordering::Jacobi
            },
        };
        master::run(
            &self.members(),
            &self.schedule,
            &settings,
            observer,
            &mut |_| {},
        )
    }
}

/// Number of inputs of `dst` that the rule connects.
pub fn connected_inputs(sys: &System, dst: usize) -> usize {
    sys.schedule
        .connections
        .iter()
        .filter(|c| c.to.member == dst)
        .count()
}
