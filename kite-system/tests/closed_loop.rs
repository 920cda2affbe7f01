//! Closed loop: KitePlant + OceanFlow + KiteController through the FMI
//! layer, wired by name and stepped by fmi-master. Release mode keeps
//! these to about a minute on two cores; the numbers are printed
//! (`--nocapture`).

use fmi_export::Model;
use fmi_master::scenario::Value;
use fmu_controller::KiteController;
use kite_system::flight::{fly, Summary};
use kite_system::{connected_inputs, Setup, System, CTRL, FLOW, PLANT};

/// The paper's constant-flow result (Table 2): 26.4 kW at 1.43 m/s.
const PAPER_POWER: f64 = 26_400.0;
const PAPER_FLOW: f64 = 1.43;
/// Reference area of the power coefficient, m^2, and water density.
const AREA: f64 = 10.0;
const RHO: f64 = 1000.0;

fn default_step() -> f64 {
    KiteController::info().default_experiment.step_size
}

fn report(name: &str, s: &Summary) {
    let paper_cp = PAPER_POWER / (0.5 * RHO * AREA * PAPER_FLOW.powi(3));
    println!(
        "{name}: {:.0} s simulated, {} laps (mean {:.1} s), RMS path angle {:.2} deg (max {:.2}), \
         largest tether drift per lap {:.3} m, mean power {:.1} kW at {:.3} m/s, \
         Cp = P/(0.5 rho A v^3) = {:.3} (paper {:.3} = 26.4 kW at 1.43 m/s), lost: {:?}",
        s.time,
        s.laps,
        s.lap_times.iter().sum::<f64>() / s.lap_times.len().max(1) as f64,
        s.rms_angle_deg,
        s.max_angle_deg,
        s.max_drift_per_lap(),
        s.mean_power / 1e3,
        s.mean_flow_speed,
        s.power_coefficient(RHO, AREA),
        paper_cp,
        s.lost
    );
}

#[test]
fn defaults_wired_by_name_fly_twenty_laps_on_the_path() {
    // Nothing set: every FMU at its defaults (constant 1.43 m/s, 125 m,
    // seabed deployment), the controller's default step.
    let sys = System::new(&Setup::default(), default_step()).unwrap();
    // The name rule connects every input of every FMU.
    assert_eq!(connected_inputs(&sys, CTRL), 17);
    for u in [PLANT, FLOW] {
        assert!(connected_inputs(&sys, u) > 0);
    }
    // Two laps to settle from the initial state (the first, partial lap
    // and the first full lap, flown before any lap statistics exist), then
    // 20 laps in a row.
    let s = fly(&sys, 4000.0, 3, 20);
    report("constant flow, defaults", &s);
    assert!(s.lost.is_none(), "{:?}", s.lost);
    assert!(s.laps >= 20, "{} laps", s.laps);
    assert!(
        s.rms_angle_deg <= 3.0,
        "RMS path angle {} deg",
        s.rms_angle_deg
    );
    assert!(s.max_drift_per_lap() <= 1.0, "{:?}", s.lap_start_lengths);
    assert!(s.mean_power > 0.0);
}

#[test]
fn twice_the_default_step_still_flies() {
    // Margin of the sampled loop: with the roll derivative filtered over
    // 5 default steps it flies up to 8 times the default step (the study
    // in the FMU documentation); twice is checked here.
    let sys = System::new(&Setup::default(), 2.0 * default_step()).unwrap();
    let s = fly(&sys, 600.0, 1, usize::MAX);
    report("constant flow, twice the default step", &s);
    assert!(s.lost.is_none(), "{:?}", s.lost);
    assert!(s.laps >= 3 && s.rms_angle_deg <= 3.0);
}

#[test]
fn defaults_fly_with_added_mass() {
    // The plant's added mass (8.6 t in heave, 10x Ixx in roll) against a
    // controller tuned without it: seven minutes, laps of about 91 s.
    let mut setup = Setup::default();
    setup.plant.push(("hydro.added_mass", Value::Boolean(true)));
    let sys = System::new(&setup, default_step()).unwrap();
    let s = fly(&sys, 420.0, 1, usize::MAX);
    report("constant flow, added mass", &s);
    assert!(s.lost.is_none(), "{:?}", s.lost);
    assert!(s.laps >= 2 && s.rms_angle_deg <= 3.0, "{} laps", s.laps);
    assert!(s.mean_power > 0.0);
}

#[test]
fn a_gauss_seidel_master_flies_the_same() {
    // The commands feed through from the inputs and the memory is committed
    // only by fmi2DoStep, so the order plant -> flow -> controller gives the
    // controller the same samples from the second on: in constant flow, the
    // same flight but for the start. The first differs: the plant's first
    // step runs on the command the controller gives before it has seen the
    // plant, and its t = 0 sample is never committed (its inputs change
    // before its first doStep). That transient leaves 0.11 % in the mean
    // power over these 400 s (2 laps): hence 3e-3, not rounding.
    let fly_with = |gauss_seidel: bool| {
        let mut sys = System::new(&Setup::default(), default_step()).unwrap();
        sys.gauss_seidel = gauss_seidel;
        fly(&sys, 400.0, 1, usize::MAX)
    };
    let (jacobi, gs) = (fly_with(false), fly_with(true));
    report("constant flow, Gauss-Seidel master", &gs);
    assert!(gs.lost.is_none() && gs.laps == jacobi.laps);
    assert!((gs.mean_power - jacobi.mean_power).abs() <= 3e-3 * jacobi.mean_power);
}

/// The paper's MSR configuration: CNAPS profile with turbulence, kite
/// below a surface platform (origin at the surface, mean elevation -0.3).
fn turbulent_cnaps(seed: i32) -> Setup {
    Setup {
        plant: vec![
            ("site.origin_depth", Value::Real(0.0)),
            ("init.elevation", Value::Real(-0.3)),
        ],
        flow: vec![
            ("profile", Value::String("cnaps".into())),
            ("origin_depth", Value::Real(0.0)),
            ("turbulence.enabled", Value::Boolean(true)),
            ("turbulence.z_min", Value::Real(-100.0)),
            ("turbulence.z_max", Value::Real(0.0)),
            ("turbulence.seed", Value::Integer(seed)),
        ],
        ctrl: vec![("path.mean_elevation", Value::Real(-0.3))],
    }
}

#[test]
fn turbulent_cnaps_twenty_seeds_thirty_minutes_without_loss_of_control() {
    let seeds: Vec<i32> = (1..=20).collect();
    let run = |seed: i32| {
        let sys = System::new(&turbulent_cnaps(seed), default_step()).unwrap();
        (seed, fly(&sys, 1800.0, 3, usize::MAX))
    };
    // Two threads: the instances own all their data.
    let (a, b) = seeds.split_at(seeds.len() / 2);
    let (a, b) = std::thread::scope(|sc| {
        let ha = sc.spawn(|| a.iter().map(|&s| run(s)).collect::<Vec<_>>());
        let hb = sc.spawn(|| b.iter().map(|&s| run(s)).collect::<Vec<_>>());
        (ha.join().unwrap(), hb.join().unwrap())
    });
    let all: Vec<(i32, Summary)> = a.into_iter().chain(b).collect();
    for (seed, s) in &all {
        report(&format!("turbulent CNAPS, seed {seed}"), s);
    }
    let powers: Vec<f64> = all.iter().map(|(_, s)| s.mean_power).collect();
    let mean = powers.iter().sum::<f64>() / powers.len() as f64;
    let sd =
        (powers.iter().map(|p| (p - mean).powi(2)).sum::<f64>() / (powers.len() - 1) as f64).sqrt();
    println!(
        "turbulent CNAPS, {} seeds: mean power {:.1} kW, seed-to-seed sd {:.1} kW",
        powers.len(),
        mean / 1e3,
        sd / 1e3
    );
    for (seed, s) in &all {
        assert!(s.lost.is_none(), "seed {seed}: {:?}", s.lost);
        assert!(s.laps >= 10, "seed {seed}: {} laps", s.laps);
    }
}
