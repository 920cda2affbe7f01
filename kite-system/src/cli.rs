//! The fly tool of the examples (`kite-system/examples/fly.rs` for the
//! stock controller, `fmu-course/examples/fly_course.rs` for
//! CourseController): fly the system in one process and print a trace or
//! the flight summary, for the gains and communication-step studies.
//!
//! Arguments `[h] [duration] [name=value ...]`, name `ctrl:<var>`,
//! `plant:<var>` or `flow:<var>`; `TRACE=seconds`, `KITE_MASTER=gauss-seidel`.

use crate::{flight::fly, Setup, System};
use fmi_master::master::{Demand, Observer, Outcome, Store};
use fmi_master::md::VarType;
use fmi_master::scenario::Value;

/// Prints the named outputs every `every` communication points.
struct Trace {
    slots: Vec<(VarType, usize)>,
    lap: (VarType, usize),
    every: u64,
}

impl Observer for Trace {
    fn demand(&self) -> Option<Demand> {
        let mut always = self.slots.clone();
        always.push(self.lap);
        Some(Demand {
            every: u64::MAX,
            always,
        })
    }

    fn sample(&mut self, k: u64, t: f64, store: &Store) {
        if k == 0 || (k - 1) % self.every != 0 {
            return;
        }
        let v: Vec<String> = self
            .slots
            .iter()
            .map(|&s| format!("{:.4}", store.value_f64(s)))
            .collect();
        let lap = store.value_f64(self.lap);
        println!("{t:.2} {} lap={lap}", v.join(" "));
    }
}

/// The fly tool: `[h] [duration] [name=value ...]` from the command line,
/// the system from `build` (the stock controller's or another's), and with
/// `TRACE=seconds` a trace of the plant's outputs and of `trace` (the
/// controller's outputs), else the flight summary.
pub fn main(build: impl Fn(&Setup, f64) -> Result<System, String>, trace: &[&str]) {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let h: f64 = args.first().map_or(0.01, |a| a.parse().unwrap());
    let duration: f64 = args.get(1).map_or(120.0, |a| a.parse().unwrap());
    let mut setup = Setup::default();
    for a in args.iter().skip(2) {
        let (k, v) = a.split_once('=').expect("name=value");
        let (who, name) = k.split_once(':').expect("ctrl:|plant:|flow:");
        let name: &'static str = Box::leak(name.to_string().into_boxed_str());
        let val = match v {
            "true" => Value::Boolean(true),
            "false" => Value::Boolean(false),
            _ => match v.parse::<f64>() {
                Ok(x)
                    if name.contains("seed")
                        || name.contains("links")
                        || name.contains("n_frequencies") =>
                {
                    Value::Integer(x as i32)
                }
                Ok(x) => Value::Real(x),
                Err(_) => Value::String(v.to_string()),
            },
        };
        match who {
            "ctrl" => setup.ctrl.push((name, val)),
            "plant" => setup.plant.push((name, val)),
            _ => setup.flow.push((name, val)),
        }
    }
    let mut sys = build(&setup, h).unwrap();
    // KITE_MASTER=gauss-seidel: plant, flow, controller in sequence.
    sys.gauss_seidel = std::env::var("KITE_MASTER").is_ok_and(|m| m == "gauss-seidel");
    if std::env::var("TRACE").is_ok() {
        let names_c = trace;
        let names_p = [
            "kite.x",
            "kite.y",
            "kite.z",
            "kite.speed",
            "tether.length",
            "power",
            "kite.alpha",
            "kite.beta",
            "tether.tension",
        ];
        let store = sys.layout();
        let slot = |n: &&str| {
            store
                .numeric(n)
                .unwrap_or_else(|| panic!("no output `{n}`"))
        };
        let every = (std::env::var("TRACE")
            .unwrap()
            .parse::<f64>()
            .unwrap_or(1.0)
            / h)
            .round() as u64;
        let mut trace = Trace {
            slots: names_c.iter().chain(&names_p).map(slot).collect(),
            lap: slot(&"path.lap"),
            every: every.max(1),
        };
        println!("t {} {}", names_c.join(" "), names_p.join(" "));
        match sys.run(duration, &mut trace).map(|r| r.outcome) {
            Ok(Outcome::Completed) => {}
            Ok(o) => println!("stopped: {o:?}"),
            Err(e) => println!("stopped: {e}"),
        }
        return;
    }
    let t0 = std::time::Instant::now();
    let s = fly(&sys, duration, 1, usize::MAX);
    println!(
        "h={h} t={:.0}s laps={} rms={:.2}deg max={:.2}deg drift_max={:.3}m power={:.0}W flow={:.3} Cp={:.3} lost={:?} wall={:.1}s",
        s.time, s.laps, s.rms_angle_deg, s.max_angle_deg, s.max_drift_per_lap(), s.mean_power, s.mean_flow_speed,
        s.power_coefficient(1000.0, 10.0), s.lost, t0.elapsed().as_secs_f64()
    );
    println!(
        "lap times: {:?}",
        s.lap_times
            .iter()
            .map(|x| (x * 10.0).round() / 10.0)
            .collect::<Vec<_>>()
    );
    println!(
        "lap start lengths: {:?}",
        s.lap_start_lengths
            .iter()
            .map(|x| (x * 100.0).round() / 100.0)
            .collect::<Vec<_>>()
    );
}
