//! Fly KitePlant, OceanFlow and CourseController in one process and print
//! a summary or a trace: the tool of the course controller's tuning study
//! (fmu-course/README.md; `kite_system::cli`). `CTRL=stock` flies the stock
//! controller with the same settings.
//!
//! [TRACE=seconds] [CTRL=stock] cargo run --release -p fmu-course --example fly_course -- [h] [duration] [name=value ...]
//! where name is `ctrl:<var>`, `plant:<var>` or `flow:<var>` (Real
//! parameters), e.g. `ctrl:moment.roll.kp=3e5`.

use kite_system::System;

const COMMANDS: [&str; 6] = [
    "roll.xi",
    "roll.xi_des",
    "ctrl.aileron",
    "ctrl.rudder",
    "ctrl.elevator",
    "ctrl.winch_speed",
];

fn main() {
    if std::env::var("CTRL").is_ok_and(|c| c == "stock") {
        let head = ["path.s", "path.angle_error", "path.gamma", "path.gamma_des"];
        let names: Vec<&str> = head.into_iter().chain(COMMANDS).collect();
        kite_system::cli::main(System::new, &names);
    } else {
        let head = [
            "path.s",
            "path.angle_error",
            "course.gamma",
            "course.gamma_ref",
            "path.cross_track",
            "course.accel_des",
            "course.lift",
        ];
        let names: Vec<&str> = head.into_iter().chain(COMMANDS).collect();
        kite_system::cli::main(
            System::with_controller::<fmu_course::CourseController>,
            &names,
        );
    }
}
