//! Closed loop: KitePlant + OceanFlow + CourseController through the FMI
//! layer, wired by name and stepped by fmi-master (kite-system's harness).
//! Release mode keeps these to seconds; the numbers are printed
//! (`--nocapture`).

use fmi_master::scenario::Value;
use fmu_course::CourseController;
use kite_system::flight::{fly, Summary};
use kite_system::{connected_inputs, Setup, System, CTRL};

const STEP: f64 = fmu_course::DEFAULT_STEP;

fn report(name: &str, s: &Summary) {
    println!(
        "{name}: {:.0} s, {} laps, RMS path angle {:.2} deg (max {:.2}), largest tether drift \
         per lap {:.3} m, mean power {:.1} kW at {:.3} m/s, Cp {:.3}, lost: {:?}",
        s.time,
        s.laps,
        s.rms_angle_deg,
        s.max_angle_deg,
        s.max_drift_per_lap(),
        s.mean_power / 1e3,
        s.mean_flow_speed,
        s.power_coefficient(1000.0, 10.0),
        s.lost
    );
}

#[test]
fn defaults_fly_twenty_laps_closer_to_the_path_than_the_stock_controller() {
    // Every FMU at its defaults (constant 1.43 m/s, 125 m, seabed).
    let sys = System::with_controller::<CourseController>(&Setup::default(), STEP).unwrap();
    // The name rule connects the contract's 14 inputs and kite.flow_u/v/w.
    assert_eq!(connected_inputs(&sys, CTRL), 17);
    let s = fly(&sys, 4000.0, 3, 20);
    report("course, defaults", &s);
    let stock = fly(
        &System::new(&Setup::default(), STEP).unwrap(),
        4000.0,
        3,
        20,
    );
    report("stock, defaults", &stock);
    assert!(s.lost.is_none(), "{:?}", s.lost);
    assert!(s.laps >= 20, "{} laps", s.laps);
    // The design's claim: course tracking holds the kite nearer the path.
    assert!(s.rms_angle_deg < stock.rms_angle_deg);
    assert!(s.max_angle_deg < stock.max_angle_deg);
    // The paper's spooling keeps the tether length from lap to lap (the
    // stock controller's criterion, 1 m).
    assert!(s.max_drift_per_lap() <= 1.0, "{:?}", s.lap_start_lengths);
    assert!(s.mean_power > 0.0);
}

/// A turbulent 50 m case below a surface platform in the CNAPS flow (the
/// fastest flow of the standard cases, 1.56 m/s, and the shortest tether,
/// where the stock controller needs its alpha_0 retuned): three seeds,
/// twenty minutes each, without loss of control.
#[test]
fn turbulent_fifty_metres_below_a_platform_without_loss_of_control() {
    let run = |seed: i32| {
        let setup = Setup {
            plant: vec![
                ("site.origin_depth", Value::Real(0.0)),
                ("tether.initial_length", Value::Real(50.0)),
                ("init.elevation", Value::Real(-0.3)),
                ("init.speed", Value::Real(8.97)),
            ],
            flow: vec![
                ("profile", Value::String("cnaps".into())),
                ("origin_depth", Value::Real(0.0)),
                ("turbulence.enabled", Value::Boolean(true)),
                ("turbulence.z_min", Value::Real(-40.0)),
                ("turbulence.z_max", Value::Real(0.0)),
                ("turbulence.seed", Value::Integer(seed)),
            ],
            ctrl: vec![
                ("path.mean_elevation", Value::Real(-0.3)),
                ("spool.mean_length", Value::Real(50.0)),
            ],
        };
        let sys = System::with_controller::<CourseController>(&setup, STEP).unwrap();
        fly(&sys, 1200.0, 2, usize::MAX)
    };
    for seed in 1..=3 {
        let s = run(seed);
        report(&format!("course, turbulent CNAPS 50 m, seed {seed}"), &s);
        assert!(s.lost.is_none(), "seed {seed}: {:?}", s.lost);
        // Laps take 25-30 s here: twenty minutes hold at least 30.
        assert!(s.laps >= 30, "seed {seed}: {} laps", s.laps);
    }
}
