//! Fly the three FMUs and print a trace: the tool of the gains and
//! communication-step study (documented in the crate's README section of
//! the FMU documentation).
//!
//! [TRACE=seconds] [KITE_MASTER=gauss-seidel] cargo run --release -p fmu-controller --example fly -- [h] [duration] [name=value ...]
//! where name is `ctrl:<var>`, `plant:<var>` or `flow:<var>` (Real
//! parameters), e.g. `ctrl:moment.roll.kp=3e5`.

#[path = "../tests/system/mod.rs"]
#[allow(dead_code)]
mod system;

use system::{flight::fly, Setup, System, Value, CTRL, PLANT};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let h: f64 = args.first().map_or(0.01, |a| a.parse().unwrap());
    let duration: f64 = args.get(1).map_or(120.0, |a| a.parse().unwrap());
    let mut setup = Setup::default();
    for a in args.iter().skip(2) {
        let (k, v) = a.split_once('=').expect("name=value");
        let (who, name) = k.split_once(':').expect("ctrl:|plant:|flow:");
        let name: &'static str = Box::leak(name.to_string().into_boxed_str());
        let val = match v {
            "true" => Value::Bool(true),
            "false" => Value::Bool(false),
            _ => match v.parse::<f64>() {
                Ok(x)
                    if name.contains("seed")
                        || name.contains("links")
                        || name.contains("n_frequencies") =>
                {
                    Value::Int(x as i32)
                }
                Ok(x) => Value::Real(x),
                Err(_) => Value::Str(Box::leak(v.to_string().into_boxed_str())),
            },
        };
        match who {
            "ctrl" => setup.ctrl.push((name, val)),
            "plant" => setup.plant.push((name, val)),
            _ => setup.flow.push((name, val)),
        }
    }
    let mut sys = System::new(&setup, h).unwrap();
    // KITE_MASTER=gauss-seidel: plant, flow, controller in sequence.
    sys.gauss_seidel = std::env::var("KITE_MASTER").is_ok_and(|m| m == "gauss-seidel");
    if std::env::var("TRACE").is_ok() {
        let names_c = [
            "path.s",
            "path.angle_error",
            "path.gamma",
            "path.gamma_des",
            "roll.xi",
            "roll.xi_des",
            "ctrl.aileron",
            "ctrl.rudder",
            "ctrl.elevator",
            "ctrl.winch_speed",
        ];
        let names_p = [
            "kite.x",
            "kite.y",
            "kite.z",
            "kite.speed",
            "tether.length",
            "power",
            "kite.alpha",
            "kite.beta",
        ];
        let vc: Vec<u32> = names_c.iter().map(|n| sys.vr(CTRL, n)).collect();
        let vp: Vec<u32> = names_p.iter().map(|n| sys.vr(PLANT, n)).collect();
        let every = (std::env::var("TRACE")
            .unwrap()
            .parse::<f64>()
            .unwrap_or(1.0)
            / h)
            .round() as usize;
        let (mut bc, mut bp) = (vec![0.0; vc.len()], vec![0.0; vp.len()]);
        let steps = (duration / h).round() as usize;
        println!("t {} {}", names_c.join(" "), names_p.join(" "));
        for k in 0..steps {
            if let Err(e) = sys.step() {
                println!("stopped: {e}");
                break;
            }
            if k % every.max(1) == 0 {
                sys.get(CTRL, &vc, &mut bc);
                sys.get(PLANT, &vp, &mut bp);
                let f = |v: &[f64]| {
                    v.iter()
                        .map(|x| format!("{x:.4}"))
                        .collect::<Vec<_>>()
                        .join(" ")
                };
                let lap = sys.integer(CTRL, "path.lap");
                println!("{:.2} {} {} lap={lap}", sys.t, f(&bc), f(&bp));
            }
        }
        return;
    }
    let t0 = std::time::Instant::now();
    let s = fly(&mut sys, duration, 1, usize::MAX);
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
