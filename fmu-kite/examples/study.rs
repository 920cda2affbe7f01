//! Convergence and integrator studies of the plant (numbers in the crate
//! docs). `cargo run --release -p fmu-kite --example study -- [steps|links|methods] [N]`;
//! `speed N [added_mass]`, `roll N [aileron_rad]` (with and without added mass).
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

/// Roll rate at 1 ms intervals over 3 s from the initial state (constant
/// 1.43 m/s flow, no reel-out) with the aileron held at `aileron`.
fn roll_rates(aileron: f64, added_mass: bool) -> Vec<f64> {
    let mut c = OpenLoop::default();
    c.params.hydro.added_mass = added_mass;
    let mut plant = fmu_kite::Plant::new(c.params, fmu_kite::study::reference_table()).unwrap();
    let mut u = fmu_kite::Inputs::uniform(nalgebra::Vector3::new(c.flow_speed, 0.0, 0.0));
    u.deflections = [aileron, 0.0, 0.0];
    (0..3000)
        .map(|_| {
            plant.advance(&u, 1e-3).unwrap();
            plant.omega().x
        })
        .collect()
}

/// Step aileron: the roll rate minus that of the same start at zero
/// aileron; its peak, the time of the peak and the time to 63 % of it.
fn roll_response(aileron: f64, added_mass: bool) {
    let base = roll_rates(0.0, added_mass);
    let p: Vec<f64> = roll_rates(aileron, added_mass)
        .iter()
        .zip(&base)
        .map(|(a, b)| a - b)
        .collect();
    let (k_peak, peak) =
        p.iter().enumerate().fold(
            (0, 0.0_f64),
            |b, (k, &v)| if v.abs() > b.1.abs() { (k, v) } else { b },
        );
    let k63 = p.iter().position(|v| v.abs() >= 0.63 * peak.abs()).unwrap();
    let ms = |k: usize| (k + 1) as f64;
    println!(
        "added_mass={added_mass}: aileron {aileron} rad: peak dp {peak:.4} rad/s at {} ms, 63 % at {} ms, dp(0.1 s) {:.4}, dp(1 s) {:.4} rad/s",
        ms(k_peak),
        ms(k63),
        p[99],
        p[999]
    );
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
            c.params.hydro.added_mass = std::env::args().nth(3).is_some_and(|a| a == "added_mass");
            let mut plant = fmu_kite::Plant::new(c.params.clone(), fmu_kite::study::reference_table()).unwrap();
            let mut u = fmu_kite::Inputs::uniform(nalgebra::Vector3::new(c.flow_speed, 0.0, 0.0));
            u.deflections = c.deflections;
            let t0 = Instant::now();
            for _ in 0..60_000 {
                plant.advance(&u, fmu_kite::DEFAULT_COMM_STEP).unwrap();
            }
            let wall = t0.elapsed().as_secs_f64();
            println!(
                "N={n} added_mass={}: 600 s simulated in {wall:.3} s wall: {:.0}x real time",
                c.params.hydro.added_mass,
                600.0 / wall
            );
        }
        "roll" => {
            let aileron = std::env::args().nth(3).map_or(0.1, |a| a.parse().expect("rad"));
            for on in [false, true] {
                roll_response(aileron, on);
            }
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
