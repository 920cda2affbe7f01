//! The master against real FMUs through the C ABI: two MassSpringDamper
//! copies wired to each other by name.

mod common;
use common::*;
use fmi_master::master::Outcome;
use kitesim::run::{self, FmuCache, Options};
use kitesim::scenario::load;

/// Exact-enough solution of the coupled pair (m = 1, k = 10, c = 0.5,
/// coupling 1 N/m): RK4 with a step far below the master's.
fn reference(t_end: f64, xa0: f64, xb0: f64) -> (f64, f64) {
    let f = |s: [f64; 4]| {
        [
            s[1],
            s[2] - 10.0 * s[0] - 0.5 * s[1],
            s[3],
            s[0] - 10.0 * s[2] - 0.5 * s[3],
        ]
    };
    let n = 200_000;
    let h = t_end / n as f64;
    let mut s = [xa0, 0.0, xb0, 0.0];
    for _ in 0..n {
        let k1 = f(s);
        let k2 = f(std::array::from_fn(|i| s[i] + 0.5 * h * k1[i]));
        let k3 = f(std::array::from_fn(|i| s[i] + 0.5 * h * k2[i]));
        let k4 = f(std::array::from_fn(|i| s[i] + h * k3[i]));
        s = std::array::from_fn(|i| s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    }
    (s[0], s[2])
}

fn run_pair(step: f64, extra: &str) -> (tempfile::TempDir, kitesim::run::Finished) {
    let (d, a, b) = coupled_pair();
    let sc = pair_scenario(d.path(), &a, &b, extra);
    let s = load(&sc, d.path()).unwrap();
    let cache = FmuCache::default();
    let p = run::prepare(s, &cache, None, Some(step)).unwrap();
    let out = d.path().join("out");
    let f = run::execute(
        &p,
        &Options {
            plots: false,
            ..Options::new(out)
        },
    )
    .unwrap();
    (d, f)
}

fn final_positions(d: &std::path::Path) -> (f64, f64, f64) {
    let (h, rows) = read_csv(&d.join("out/results.csv"));
    let col = |n: &str| h.iter().position(|x| x == n).unwrap();
    let last = rows.last().unwrap();
    (
        last[0].parse().unwrap(),
        last[col("x_A")].parse().unwrap(),
        last[col("x_B")].parse().unwrap(),
    )
}

#[test]
fn coupled_pair_converges_at_first_order_to_the_exact_solution() {
    // The coupling is a zero-order hold of the partner's position at t_k,
    // so the error must fall linearly with the step.
    let extra = "[parameters.b]\nx0 = -0.5\n";
    let mut errs = Vec::new();
    for h in [0.002, 0.001] {
        let (d, f) = run_pair(h, extra);
        assert_eq!(f.outcome, Outcome::Completed);
        let (t, xa, xb) = final_positions(d.path());
        assert_eq!(t, 5.0);
        let (ra, rb) = reference(5.0, 1.0, -0.5);
        errs.push((xa - ra).abs().max((xb - rb).abs()));
    }
    let ratio = errs[0] / errs[1];
    assert!(errs[1] < 5e-3, "error {errs:?}");
    assert!(
        (1.7..2.3).contains(&ratio),
        "first order expected, errors {errs:?}, ratio {ratio}"
    );
}

#[test]
fn an_fmu_error_stops_the_run_with_time_and_message_and_keeps_results() {
    let (d, f) = run_pair(0.001, "[parameters.a]\n\"test.panic_at\" = 1.5\n");
    match &f.outcome {
        Outcome::Failed {
            time,
            role,
            message,
        } => {
            assert_eq!(role, "a");
            assert!((time - 1.5).abs() < 1.5e-3, "stopped at {time}");
            assert!(
                message.contains("fmi2DoStep returned fmi2Fatal")
                    && message.contains("test.panic_at = 1.5 reached"),
                "{message}"
            );
        }
        o => panic!("expected a failure, got {o:?}"),
    }
    let (t, ..) = final_positions(d.path());
    assert!(
        (1.48..1.5).contains(&t),
        "results up to the stop, last row at {t}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("out/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["status"], "error");
    assert!(summary["message"]
        .as_str()
        .unwrap()
        .contains("test.panic_at"));
}

#[test]
fn a_discard_is_a_stop_with_its_reason() {
    let (_d, f) = run_pair(0.001, "[parameters.b]\n\"test.discard_at\" = 0.25\n");
    match &f.outcome {
        Outcome::Discarded {
            time,
            role,
            message,
        } => {
            assert_eq!(role, "b");
            assert!((time - 0.25).abs() < 1.5e-3);
            assert!(
                message.contains("test.discard_at = 0.25 reached"),
                "{message}"
            );
        }
        o => panic!("expected a discard, got {o:?}"),
    }
}

#[test]
fn parallel_runs_in_one_process_match_a_serial_run_bit_for_bit() {
    let (d, a, b) = coupled_pair();
    let cache = FmuCache::default();
    let run_one = |i: usize| {
        let dir = d.path().join(format!("case{i}"));
        std::fs::create_dir_all(&dir).unwrap();
        let sc = pair_scenario(&dir, &a, &b, "[parameters.b]\nx0 = -0.5\n");
        let p = run::prepare(load(&sc, &dir).unwrap(), &cache, Some(2.0), None).unwrap();
        run::execute(
            &p,
            &Options {
                plots: false,
                ..Options::new(dir.join("out"))
            },
        )
        .unwrap();
        std::fs::read(dir.join("out/results.csv")).unwrap()
    };
    let serial = run_one(99);
    let parallel: Vec<Vec<u8>> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..4).map(|i| s.spawn(move || run_one(i))).collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for p in parallel {
        assert!(p == serial, "a parallel run differs from the serial one");
    }
}

#[test]
fn default_step_is_the_fmus_default_experiment_step() {
    let (d, a, b) = coupled_pair();
    let text = format!(
        "description = \"d\"\nstop_time = 0.1\n[fmus]\na = \"{}\"\nb = \"{}\"\n",
        a.display(),
        b.display()
    );
    std::fs::write(d.path().join("s.toml"), text).unwrap();
    let p = run::prepare(
        load(&d.path().join("s.toml"), d.path()).unwrap(),
        &FmuCache::default(),
        None,
        None,
    )
    .unwrap();
    assert_eq!(p.settings.step, 0.01);
}
