//! # KitePlant: the ocean kite plant FMU (paper section 2)
//!
//! A rigid kite (6 DOF, unit-quaternion attitude, full inertia tensor) with
//! four lifting surfaces, each in its own apparent flow (crate
//! `kite-vehicle`), gravity and buoyancy with their own centres, a
//! lumped-mass tether of N non-compressive spring-damper links
//! ([`model::tether`]), a first-order winch and the power of paper eq. 1,
//! `P = |F_thr| * u_T` (tension at the winch times spool speed).
//!
//! ## Frames
//! Ground: origin at the winch, x downstream (along the mean flow), z up,
//! y = z x x (INTERFACE.md). Body: x aft, y starboard, z up, origin at the
//! centre of mass (the frame of `kite-vehicle`). Euler angles: body-to-ground
//! rotation `R = Rz(yaw) Ry(pitch) Rx(roll)`; all zero = nose pointing
//! upstream (-x ground), wings level, lift up. Positive roll lifts the
//! starboard wing, positive pitch lifts the nose.
//!
//! ## Query points (K = [`N_QUERY`] = 32)
//! 1 = centre of mass; 2 = port half-wing AC; 3 = starboard half-wing AC;
//! 4 = horizontal stabilizer AC; 5 = vertical stabilizer AC; 6..5+N = the
//! midpoints of tether links 1..N (link 1 at the winch); the unused points
//! N+6..32 repeat the centre of mass. The surfaces and links use the flow of
//! their own point; `kite.alpha`, `kite.beta`, `kite.flow_*` use point 1.
//! Inputs are held over a communication step (the points move a few cm in a
//! 10 ms step).
//!
//! The equations, parameters, initial state and faults are described in
//! `src/doc.html` (the FMU's `documentation/index.html`).
//!
//! ## Studies (open-loop flight, [`study::OpenLoop`])
//! Uniform 1.43 m/s flow, aileron 0.02 rad, reel-out U/3 = 0.477 m/s: the
//! kite flies loops of about 12 s; means over laps 3..12, lap boundaries
//! interpolated in the course angle. Reproduce with
//! `cargo run --release -p fmu-kite --example study -- steps|links|methods`.
//!
//! Internal step (ROS2, N = 5): mean power 41298.9 / 41394.6 / 41435.9 /
//! 41450.6 W at h = 10 / 5 / 2.5 / 1.25 ms: halving changes it by 0.23 %,
//! 0.100 %, 0.035 %; at the default h = 10/3 ms, 41423.3 W against
//! 41446.4 W at 5/3 ms: **0.056 %** (test
//! `open_loop_flight_converges_in_the_internal_step`). With N = 1 the
//! changes are 0.10 % at 10 ms and 0.016 % at 5 ms: the stiff part is the
//! light, strongly damped tether nodes (damping rate ~2e4 1/s at N = 5).
//!
//! Integrators (N = 5): explicit RK4 diverges at 4e-4 s, is wrong at 2e-4 s
//! (43786.5 W, the tension touching 0) and at 1e-4 s (38390.9 W, 7 % off,
//! at the edge of stability of the node damping) and agrees at 5e-5 s
//! (41456.3 W, 0.014 % from ROS2 at 1.25 ms), at ~80,000 right-hand-side
//! evaluations per simulated second against ~640 for ROS2 at the default
//! step (2 per step plus the W refresh every 100 ms). Linearly implicit
//! Euler is first order: 40750.1 / 41064.3 / 41250.5 W at 10 / 5 / 2.5 ms.
//!
//! Number of links (ROS2, h = 2.5 ms), mean power / mean tension:
//!
//! | N | power (W) | tension (N) | power vs N = 27 |
//! |---|---|---|---|
//! | 1 | 55490.9 | 116414.4 | +35.1 % |
//! | 2 | 43642.7 | 91558.1 | +6.3 % |
//! | 3 | 42147.4 | 88421.2 | +2.6 % |
//! | 4 | 41656.6 | 87391.4 | +1.4 % |
//! | 5 | 41435.9 | 86928.4 | +0.90 % |
//! | 6 | 41317.5 | 86680.0 | +0.61 % |
//! | 8 | 41200.8 | 86435.2 | +0.33 % |
//! | 12 | 41118.1 | 86261.7 | +0.13 % |
//! | 20 | 41075.9 | 86173.3 | +0.03 % |
//! | 27 | 41065.3 | 86150.9 | 0 |
//!
//! The error falls like 1/N^2 (one link, the authors' setting, lumps the
//! tether drag at the midpoint with half the kite speed and under-counts
//! it: +35 % power). Default N = 5: the smallest N within 1 % of the
//! converged mean power and tension, at less than half the cost of N = 27.
//!
//! ## Speed
//! Measured by `target/release/examples/study speed 5` (600 s of the
//! open-loop flight, N = 5, 10 ms steps; target 3000x real time) and
//! `cargo bench -p fmu-kite --bench plant` (thread CPU time per simulated
//! second against N, the methods, and through the FMI layer); the figures
//! are in `BENCHMARKS.md`.
//!
//! Per internal step (10/3 ms): two right-hand sides, three
//! block-tridiagonal solves with W (factored once per refresh, every
//! [`integrate::W_REFRESH`] s, and reused by both stages and by the W^-1
//! filtered error estimate of the divergence guard), one error test.
//! What makes it fast without changing the physics: slices of
//! 3-vectors instead of index helpers, the products `gh S_i`,
//! `gh dF/dw (I - gh dM/dw)^-1 I` formed once per W, an error test without
//! divisions, the control increments once per right-hand side, table
//! intervals with precomputed slopes, fdlibm's atan2 (`kite_vehicle::atan2`,
//! within 2 ulp of libm at a third of its cost), one division less per
//! surface, no memcpy calls for small copies.
//!
//! A master's Get after Set costs the plant only `update_outputs`, the
//! feed-through outputs `kite.alpha`, `kite.beta`, `kite.flow_*`: one
//! rotation matrix, `R^T (flow - v)`, a square root, atan2 and asin; the
//! rest of that time is the FMI layer's.

pub mod fmu;
pub mod integrate;
pub mod model;
pub mod params;
pub mod plant;
pub mod study;

pub use fmu::KitePlant;
pub use params::{Method, Params, MAX_LINKS, N_QUERY};
pub use plant::{Diagnostics, Inputs, Plant};

/// Default number of tether links (convergence study in the crate docs).
pub const DEFAULT_LINKS: usize = 5;
/// Default largest internal step, s.
pub const DEFAULT_INTERNAL_STEP: f64 = DEFAULT_COMM_STEP / 3.0;
/// Default communication step, s.
pub const DEFAULT_COMM_STEP: f64 = 0.01;

fmi_export::export_fmu!(crate::KitePlant);
