//! The divergence guard of ROS2 (`Plant::advance`, integrate/guard.rs): a sub-step
//! whose W^-1-filtered local error estimate exceeds the tolerances is
//! redone in halves, and fails with an error naming the state component when
//! halving cannot follow, instead of passing on a finite but absurd state.

use fmu_kite::study::reference_table;
use fmu_kite::{Inputs, Params, Plant};
use nalgebra::Vector3;
use serde::Deserialize;

/// A plant state and the held inputs of one communication step, recorded
/// from `kitesim run adcp-50 --set controller.path.mean_elevation=0.5 --set
/// plant.init.elevation=0.5` at t = 34.88 s: the controller has just
/// saturated the elevator (0.401 rad), the stalled tail reverses the pitch
/// damping (dM/dq = +3.4e5 N m s against Iyy = 2081 kg m^2, an unstable
/// mode of 164 /s), and gamma h lambda = 0.93 sits next to the pole of ROS2's
/// stability function at 1: before the guard, one 10 ms step turned
/// q = -0.15 rad/s into 1e19 rad/s and the depth into 1e17 m.
#[derive(Deserialize)]
struct Recorded {
    plant: Plant,
    flow: Vec<[f64; 3]>,
    deflections: [f64; 3],
    winch_speed: f64,
    h: f64,
}

fn recorded() -> (Plant, Inputs, f64) {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/stalled_tail_state.json"
    );
    let text = std::fs::read_to_string(path).expect("read the recorded state");
    let r: Recorded = serde_json::from_str(&text).expect("parse the recorded state");
    let mut u = Inputs::uniform(Vector3::zeros());
    for (f, v) in u.flow.iter_mut().zip(&r.flow) {
        *f = Vector3::from(*v);
    }
    u.deflections = r.deflections;
    u.winch_speed = r.winch_speed;
    (r.plant, u, r.h)
}

#[test]
fn stalled_tail_step_follows_the_fine_step_solution() {
    let (mut plant, u, h) = recorded();
    // Reference: the same step in 0.2 ms sub-steps, where gamma h lambda =
    // 0.06 and ROS2 needs no rejection.
    let mut fine = plant.clone();
    fine.params.solver.max_step = plant.params.solver.max_step / 16.0;
    fine.advance(&u, h).unwrap();
    plant.advance(&u, h).unwrap();
    let dv = (plant.kite_velocity() - fine.kite_velocity()).norm();
    let dw = (plant.omega() - fine.omega()).norm();
    let dx = (plant.kite_position() - fine.kite_position()).norm();
    println!(
        "v {:?} vs {:?}, w {:?} vs {:?}",
        plant.kite_velocity(),
        fine.kite_velocity(),
        plant.omega(),
        fine.omega()
    );
    // The guard bounds each sub-step's local error by its tolerances (1 m/s,
    // 1 rad/s, 10 %), it does not make 1.7-3.3 ms sub-steps accurate in a
    // 164 /s mode: measured 0.034 m/s, 0.11 rad/s, 0.17 mm (q changes by
    // 0.2 rad/s in this step; unguarded it was off by 1e19 rad/s).
    assert!(dv < 0.1 && dw < 0.3 && dx < 0.01, "dv {dv} dw {dw} dx {dx}");
}

#[test]
fn unfollowable_state_is_an_error_naming_the_component() {
    let mut plant = Plant::new(Params::default(), reference_table()).unwrap();
    let mut y = plant.state().to_vec();
    let q = 6 * plant.links() + 4 + 1;
    y[q] = 1e4;
    plant.set_state(&y);
    let u = Inputs::uniform(Vector3::new(1.5, 0.0, 0.0));
    let err = plant.advance(&u, 0.01).unwrap_err();
    println!("{err}");
    assert!(err.contains("integration diverged"), "{err}");
    assert!(err.contains("kite"), "{err}");
}
