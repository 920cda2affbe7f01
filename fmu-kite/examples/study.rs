//! Convergence and integrator studies of the plant (numbers in the crate
//! docs). `cargo run --release -p fmu-kite --example study -- [steps|links|methods] [N]`
use fmu_kite::study::OpenLoop;
use fmu_kite::Method;
use std::time::Instant;

fn run(links: usize, method: Method, step: f64) {
    let mut c = OpenLoop::default();
    c.params.tether.links = links;
    c.params.solver.method = method;
    c.params.solver.max_step = step;
    let t0 = Instant::now();
    match c.run() {
        Ok(m) => {
            let wall = t0.elapsed().as_secs_f64();
            println!(
                "N={links:2} {method:?} h={step:.2e}: mean power {:.1} W, mean tension {:.1} N (min {:.0} N), lap {:.3} s, {:.0}x real time",
                m.power, m.tension, m.min_tension, m.lap_time, m.end_time / wall
            );
        }
        Err(e) => println!("N={links:2} {method:?} h={step:.2e}: failed: {e}"),
    }
}

fn main() {
    let what = std::env::args().nth(1).unwrap_or_else(|| "steps".into());
    let n = std::env::args()
        .nth(2)
        .map(|s| s.parse().expect("N"))
        .unwrap_or(fmu_kite::DEFAULT_LINKS);
    match what.as_str() {
        "steps" => {
            for h in [0.01, 0.005, 0.0025, 0.00125] {
                run(n, Method::Ros2, h);
            }
        }
        "links" => {
            for links in [1, 2, 3, 4, 5, 6, 8, 12, 20, 27] {
                run(links, Method::Ros2, 0.0025);
            }
        }
        "methods" => {
            for h in [0.01, 0.005, 0.0025] {
                run(n, Method::ImplicitEuler, h);
            }
            for h in [4e-4, 2e-4, 1e-4, 5e-5] {
                run(n, Method::Rk4, h);
            }
        }
        "speed" => {
            // 600 simulated seconds of the plant alone at the defaults (run
            // it under `perf stat -e task-clock` for the CPU time).
            let mut c = OpenLoop::default();
            c.params.tether.links = n;
            let mut plant = fmu_kite::Plant::new(c.params.clone(), fmu_kite::study::reference_table()).unwrap();
            let mut u = fmu_kite::Inputs::uniform(nalgebra::Vector3::new(c.flow_speed, 0.0, 0.0));
            u.deflections = c.deflections;
            let t0 = Instant::now();
            for _ in 0..60_000 {
                plant.advance(&u, fmu_kite::DEFAULT_COMM_STEP).unwrap();
            }
            let wall = t0.elapsed().as_secs_f64();
            println!("N={n}: 600 s simulated in {wall:.3} s wall: {:.0}x real time", 600.0 / wall);
        }
        "one" => {
            let arg = |i: usize| std::env::args().nth(i).expect("one N METHOD STEP");
            let method = fmu_kite::Method::from_code(arg(3).parse().unwrap()).expect("method 0..2");
            run(n, method, arg(4).parse().unwrap());
        }
        other => eprintln!(
            "unknown study `{other}`: steps [N] | links | methods [N] | speed [N] | one N METHOD STEP"
        ),
    }
}
