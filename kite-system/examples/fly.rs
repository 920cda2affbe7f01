//! Fly the three FMUs and print a trace: the tool of the gains and
//! communication-step study (documented in the controller's FMU
//! documentation; `kite_system::cli`).
//!
//! [TRACE=seconds] [KITE_MASTER=gauss-seidel] cargo run --release -p kite-system --example fly -- [h] [duration] [name=value ...]
//! where name is `ctrl:<var>`, `plant:<var>` or `flow:<var>` (Real
//! parameters), e.g. `ctrl:moment.roll.kp=3e5`.

fn main() {
    kite_system::cli::main(
        kite_system::System::new,
        &[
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
        ],
    );
}
