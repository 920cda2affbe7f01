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
                "N={links:2} {method:?} h={step:.2e}: mean power {:.1} W, mean tension {:.1} N, lap {:.3} s, {:.0}x real time",
                m.power, m.tension, m.lap_time, m.end_time / wall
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
            for h in [4e-4, 2e-4, 1e-4] {
                run(n, Method::Rk4, h);
            }
        }
        "one" => {
            let arg = |i: usize| std::env::args().nth(i).expect("one N METHOD STEP");
            let method = fmu_kite::Method::from_code(arg(3).parse().unwrap()).expect("method 0..2");
            run(n, method, arg(4).parse().unwrap());
        }
        other => eprintln!(
            "unknown study `{other}`: steps [N] | links | methods [N] | one N METHOD STEP"
        ),
    }
}
