//! Physics of the plant (issue 4, "Tests that can fail"), on the Rust
//! `Plant` directly.

use fmu_kite::model::layout::{put3, v3, Layout};
use fmu_kite::study::{reference_table, OpenLoop};
use fmu_kite::{Inputs, Method, Params, Plant};
use kite_vehicle::DynamicPressure;
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

/// Place the kite at `x` with attitude `r`, velocity `v`, rates `w`, and
/// the tether nodes evenly on the straight line to it, at rest.
fn place(plant: &mut Plant, x: Vector3<f64>, r: Matrix3<f64>, v: Vector3<f64>, w: Vector3<f64>) {
    let n = plant.links();
    let lay = Layout { n };
    let mut y = plant.state().to_vec();
    for j in 1..=n {
        put3(&mut y, lay.pos(j), &(x * (j as f64 / n as f64)));
        put3(&mut y, lay.vel(j), &Vector3::zeros());
    }
    put3(&mut y, lay.vel(n), &v);
    let q = UnitQuaternion::from_matrix(&r);
    let qi = lay.quat();
    y[qi..qi + 4].copy_from_slice(&[q.w, q.i, q.j, q.k]);
    put3(&mut y, lay.omega(), &w);
    plant.set_state(&y);
}

fn run(plant: &mut Plant, u: &Inputs, seconds: f64, comm: f64) {
    for _ in 0..(seconds / comm).round() as usize {
        plant.advance(u, comm).unwrap();
    }
}

/// No fluid to speak of (1e-9 of water: forces below 1e-9 of the real
/// ones), no gravity, no buoyancy.
fn vacuum(mut p: Params) -> Params {
    p.vehicle.fluid_density = 1e-9;
    p.vehicle.gravity = 0.0;
    p
}

#[test]
fn spinning_free_body_conserves_momentum_and_energy() {
    let mut p = vacuum(Params::default());
    p.solver.max_step = 1e-3;
    let mut plant = Plant::new(p, reference_table()).unwrap();
    // Kite at 60 % of the tether length: every link slack.
    let r = *UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0)
        .to_rotation_matrix()
        .matrix();
    let w = Vector3::new(0.4, 1.2, -0.7);
    place(
        &mut plant,
        Vector3::new(60.0, 0.0, 40.0),
        r,
        Vector3::zeros(),
        w,
    );
    let inertia = plant.params.vehicle.inertia;
    let momentum = |pl: &Plant| pl.attitude() * (inertia * pl.omega());
    let energy = |pl: &Plant| 0.5 * pl.omega().dot(&(inertia * pl.omega()));
    let (h0, e0) = (momentum(&plant), energy(&plant));
    run(&mut plant, &Inputs::uniform(Vector3::zeros()), 20.0, 0.01);
    let (h1, e1) = (momentum(&plant), energy(&plant));
    // ROS2 has local error O(h^3): with |w| h = 1.5e-3 per step the drift
    // over 20000 steps stays near 1e-6; 1e-5 leaves a margin.
    assert!((h1 - h0).norm() < 1e-5 * h0.norm(), "{h0:?} -> {h1:?}");
    assert!((e1 - e0).abs() < 1e-5 * e0, "{e0} -> {e1}");
    // Not a trivial rotation: the rates changed (Ixz and the asymmetric
    // inertia make it tumble).
    assert!((plant.omega() - w).norm() > 0.1);
}

/// Total mechanical energy of the kite + tether in a "vacuum" with
/// gravity: kinetic, spring and gravitational (the net weight of every
/// node: lumped link masses; the kite's buoyancy factor 1 cancels its own).
fn mechanical_energy(pl: &Plant, g: f64) -> f64 {
    let p = &pl.params;
    let n = pl.links();
    let lay = Layout { n };
    let area = std::f64::consts::FRAC_PI_4 * p.tether.diameter.powi(2);
    let len = pl.tether_length();
    let m_link = p.tether.density * area * len / n as f64;
    let k = p.tether.youngs_modulus * area / len * n as f64;
    let rest = len / n as f64;
    let y = pl.state();
    let mut e = 0.5 * pl.omega().dot(&(p.vehicle.inertia * pl.omega()));
    for j in 1..=n {
        let m = if j == n {
            p.vehicle.mass + 0.5 * m_link
        } else {
            m_link
        };
        let v = v3(y, lay.vel(j));
        e += 0.5 * m * v.norm_squared();
        let m_grav = if j == n { 0.5 * m_link } else { m_link };
        e += m_grav * g * pl.node(j).z;
    }
    for i in 1..=n {
        let stretch = ((pl.node(i) - pl.node(i - 1)).norm() - rest).max(0.0);
        e += 0.5 * k * stretch * stretch;
    }
    e
}

#[test]
fn undamped_tether_conserves_mechanical_energy() {
    let mut p = vacuum(Params::default());
    p.vehicle.gravity = 9.81;
    p.tether.damping_ratio = 0.0;
    p.tether.cd_normal = 0.0;
    p.tether.links = 3;
    // Explicit RK4 (no numerical damping) well inside its stability limit.
    p.solver.method = Method::Rk4;
    p.solver.max_step = 1e-4;
    let mut plant = Plant::new(p, reference_table()).unwrap();
    // A stretched tether (0.2 %) and a sideways swing.
    let x = Vector3::new(100.0, 0.0, 75.0) * 1.002;
    place(
        &mut plant,
        x,
        Matrix3::identity(),
        Vector3::new(0.0, 3.0, 0.0),
        Vector3::zeros(),
    );
    let e0 = mechanical_energy(&plant, 9.81);
    let mut e_max_dev: f64 = 0.0;
    let u = Inputs::uniform(Vector3::zeros());
    for _ in 0..500 {
        plant.advance(&u, 0.01).unwrap();
        e_max_dev = e_max_dev.max((mechanical_energy(&plant, 9.81) - e0).abs());
    }
    let kinetic0 = 0.5 * 945.35 * 9.0;
    // Springs and gravity exchange kJ with the kite, and the links go
    // slack and taut again (a kink in the spring force, O(h^2) error per
    // transition): RK4 at 1e-4 s holds the total to 4e-7 of it (measured
    // 6.5e-3 J of 16 kJ; 0.068 J at 2e-4 s, 0.004 J at 5e-5 s).
    assert!(
        e_max_dev < 1e-6 * e0.abs().max(kinetic0),
        "deviation {e_max_dev} of {e0}"
    );
}

#[test]
fn neutral_kite_without_flow_stays_at_rest() {
    let mut p = Params::default();
    p.tether.density = p.vehicle.fluid_density; // neutral tether too
    let mut plant = Plant::new(p, reference_table()).unwrap();
    let x0 = Vector3::new(80.0, 10.0, 50.0);
    place(
        &mut plant,
        x0,
        Matrix3::identity(),
        Vector3::zeros(),
        Vector3::zeros(),
    );
    run(&mut plant, &Inputs::uniform(Vector3::zeros()), 30.0, 0.01);
    assert!(
        (plant.kite_position() - x0).norm() < 1e-9,
        "{:?}",
        plant.kite_position()
    );
    assert!(plant.kite_velocity().norm() < 1e-9 && plant.omega().norm() < 1e-9);
}

/// The kite held static in the flow by its tether, symmetric about the
/// x-z plane: identity attitude (nose upstream) at azimuth 0; returns the
/// plant and its mean winch tension over the last 20 s.
fn static_kite(flow: f64, seconds: f64, rudder: f64) -> (Plant, f64) {
    let mut p = Params::default();
    p.tether.density = p.vehicle.fluid_density;
    let mut plant = Plant::new(p, reference_table()).unwrap();
    let el: f64 = 0.5;
    let x = Vector3::new(el.cos(), 0.0, el.sin()) * 125.0;
    place(
        &mut plant,
        x,
        Matrix3::identity(),
        Vector3::zeros(),
        Vector3::zeros(),
    );
    let mut u = Inputs::uniform(Vector3::new(flow, 0.0, 0.0));
    u.deflections[2] = rudder;
    run(&mut plant, &u, seconds - 20.0, 0.01);
    let mut sum = 0.0;
    for _ in 0..2000 {
        plant.advance(&u, 0.01).unwrap();
        sum += plant.diagnostics().tension_winch;
    }
    (plant, sum / 2000.0)
}

#[test]
fn symmetric_kite_in_symmetric_flow_stays_symmetric() {
    let (plant, tension) = static_kite(1.5, 40.0, 0.0);
    let (x, w) = (plant.kite_position(), plant.omega());
    // Only rounding breaks the symmetry (the forward-difference W matrix
    // is not exactly mirror-symmetric): 1 um and 1 urad/s; a physical
    // asymmetry, 0.6 deg of rudder below, moves the kite by metres.
    assert!(x.y.abs() < 1e-6, "y = {}", x.y);
    assert!(
        w.x.abs() < 1e-6 && w.z.abs() < 1e-6,
        "p, r = {}, {}",
        w.x,
        w.z
    );
    assert!(tension > 1000.0, "the flow loads the tether: {tension} N");
    let (steered, _) = static_kite(1.5, 40.0, 0.01);
    assert!(
        steered.kite_position().y.abs() > 0.1,
        "y = {}",
        steered.kite_position().y
    );
}

#[test]
fn steady_tension_grows_with_flow_speed_squared() {
    // Neutral kite and tether: every force scales with U^2, so the steady
    // state is self-similar up to the tether strain (< 1e-3 here).
    // Mean over the last 20 s of 120 s: the slow tether-pendulum motion
    // left from the start averages out.
    let (_, a) = static_kite(1.5, 120.0, 0.0);
    let (_, b) = static_kite(3.0, 120.0, 0.0);
    assert!(
        (b / a - 4.0).abs() < 0.01 * 4.0,
        "ratio {} ({a} N, {b} N)",
        b / a
    );
}

/// Mid-span sag of a hanging tether of length `len` between supports at
/// the same height `span` apart: `len = 2 a sinh(span / 2a)`,
/// `sag = a (cosh(span / 2a) - 1)`.
fn catenary_sag(len: f64, span: f64) -> f64 {
    let (mut lo, mut hi) = (1e-3, 1e6);
    for _ in 0..200 {
        let a = 0.5 * (lo + hi);
        if 2.0 * a * (span / (2.0 * a)).sinh() > len {
            lo = a;
        } else {
            hi = a;
        }
    }
    let a = 0.5 * (lo + hi);
    a * ((span / (2.0 * a)).cosh() - 1.0)
}

/// The tether hanging between the winch and a (near-immovable) kite at the
/// same height, relaxed to equilibrium by linearly implicit Euler with
/// large steps (its fixed points are the exact equilibria).
fn hanging_sag(links: usize) -> f64 {
    let mut p = Params::default();
    p.tether.links = links;
    p.vehicle.mass = 1e9;
    p.vehicle.inertia *= 1e9 / 945.35;
    p.solver.method = Method::ImplicitEuler;
    p.solver.max_step = 0.5;
    let mut plant = Plant::new(p, reference_table()).unwrap();
    let span = 100.0;
    place(
        &mut plant,
        Vector3::new(span, 0.0, 0.0),
        Matrix3::identity(),
        Vector3::zeros(),
        Vector3::zeros(),
    );
    run(&mut plant, &Inputs::uniform(Vector3::zeros()), 3000.0, 0.5);
    let n = plant.links();
    // Sag at mid-span: lowest node (the chain is symmetric).
    -(0..=n)
        .map(|j| plant.node(j).z)
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn hanging_tether_approaches_the_catenary() {
    let exact = catenary_sag(125.0, 100.0);
    let coarse = (hanging_sag(4) - exact).abs();
    let fine = (hanging_sag(26) - exact).abs();
    // A chain of N equal links sags like the catenary to O(1/N^2); with 26
    // links the lowest node is within 0.5 % of the analytic sag.
    assert!(fine < 0.005 * exact, "sag error {fine} m of {exact} m");
    assert!(fine < coarse, "more links, closer: {fine} vs {coarse}");
}

#[test]
fn winch_lag_length_and_power() {
    let mut plant = Plant::new(Params::default(), reference_table()).unwrap();
    let mut u = Inputs::uniform(Vector3::new(1.43, 0.0, 0.0));
    u.winch_speed = 1.0;
    let l0 = plant.tether_length();
    run(&mut plant, &u, 3.0, 0.01);
    // tau = 1 s: u(t) = 1 - exp(-t), L(t) = L0 + t - (1 - exp(-t)).
    let t: f64 = 3.0;
    assert!(
        (plant.spool_speed() - (1.0 - (-t).exp())).abs() < 1e-6,
        "{}",
        plant.spool_speed()
    );
    let expect = l0 + t - (1.0 - (-t).exp());
    assert!(
        (plant.tether_length() - expect).abs() < 1e-6,
        "{} vs {expect}",
        plant.tether_length()
    );
    // Speed limit.
    let mut p = Params::default();
    p.winch.max_speed = 0.5;
    let mut plant = Plant::new(p, reference_table()).unwrap();
    run(&mut plant, &u, 20.0, 0.01);
    assert!((plant.spool_speed() - 0.5).abs() < 1e-6);
}

#[test]
fn open_loop_flight_converges_in_the_internal_step() {
    // The criterion: halving the internal step changes the mean
    // power over 10 laps by less than 0.1 %, in the circles of the
    // reference code's dynamic pressure (40.5 kW, a steady orbit).
    let mut base = OpenLoop::default();
    base.params.vehicle.dynamic_pressure = DynamicPressure::Total;
    let power = |o: &OpenLoop, halvings: i32| {
        let mut o = o.clone();
        o.params.solver.max_step /= 2f64.powi(halvings);
        o.run().unwrap().power
    };
    let (coarse, fine) = (power(&base, 0), power(&base, 1));
    let rel = (coarse - fine).abs() / fine;
    assert!(rel < 1e-3, "mean power {coarse} vs {fine} W: {rel:e}");
    // With the crossflow pressure (the default) the uncontrolled kite
    // circles at a mean side-slip of 0.77 rad, where its load changes
    // fastest with the attitude: 8.3 kW, 0.17 % from the default step to
    // its half. There the error must shrink with the step (measured
    // 13.8, 4.8, 1.4 W over three halvings: order 1.5).
    let p: Vec<f64> = (0..3).map(|k| power(&OpenLoop::default(), k)).collect();
    let (d1, d2) = ((p[0] - p[1]).abs(), (p[1] - p[2]).abs());
    assert!(d1 > 2.0 * d2, "no convergence: {p:?}");
    // A kite that only hangs in the flow, reeled out at U/3, pulls its own
    // drag: about 0.5 rho (4 x 10 m^2) CD 0.05 (2U/3)^2 = 0.9 kN, 0.4 kW.
    // Circling crosswind it pulls ten times that at least.
    assert!(p[0] > 4e3, "the kite flies and pulls: {} W", p[0]);
}

/// The open-loop start with the aileron at `aileron`, `hydro.added_mass` =
/// `added_mass`, solver `method` at `max_step`.
fn open_loop_start(
    aileron: f64,
    added_mass: bool,
    method: Method,
    max_step: f64,
) -> (Plant, Inputs) {
    let c = OpenLoop::default();
    let mut p = c.params;
    p.hydro.added_mass = added_mass;
    p.solver.method = method;
    p.solver.max_step = max_step;
    let mut u = Inputs::uniform(Vector3::new(c.flow_speed, 0.0, 0.0));
    u.deflections = [aileron, 0.0, 0.0];
    (Plant::new(p, reference_table()).unwrap(), u)
}

#[test]
fn with_added_mass_ros2_converges_to_fine_rk4() {
    // 3 s after a 0.1 rad aileron step, against RK4 at 5e-5 s (converged
    // to 1e-7 m/s). Measured |dv|: 0.028 m/s at the default 3.3 ms step,
    // 0.0027 m/s at 1 ms (without added mass 0.048 and 0.0074).
    let comm = fmu_kite::DEFAULT_COMM_STEP;
    let (mut rk4, u) = open_loop_start(0.1, true, Method::Rk4, 5e-5);
    run(&mut rk4, &u, 3.0, comm);
    let error = |max_step: f64| {
        let (mut ros2, _) = open_loop_start(0.1, true, Method::Ros2, max_step);
        run(&mut ros2, &u, 3.0, comm);
        (ros2.kite_velocity() - rk4.kite_velocity()).norm()
    };
    let (coarse, fine) = (error(fmu_kite::DEFAULT_INTERNAL_STEP), error(1e-3));
    println!("|dv| = {coarse:.2e} m/s at the default step, {fine:.2e} m/s at 1 ms");
    assert!(coarse < 0.05 && fine < coarse / 5.0, "{coarse:e}, {fine:e}");
}

#[test]
fn added_mass_slows_the_roll_rate_response_to_an_aileron_step() {
    // Roll-rate change against the zero-aileron start, 1 ms samples: the
    // roll added inertia (67,300 kg m^2 against Ixx = 6,303) stretches its
    // rise time about tenfold (measured 7 ms -> 57 ms to 63 % of 0.16-0.18
    // rad/s at 0.1 rad).
    let rise = |added_mass: bool| {
        let step = 1e-3;
        let (mut base, u0) = open_loop_start(0.0, added_mass, Method::Ros2, step);
        let (mut plant, u) = open_loop_start(0.1, added_mass, Method::Ros2, step);
        let dp: Vec<f64> = (0..300)
            .map(|_| {
                base.advance(&u0, step).unwrap();
                plant.advance(&u, step).unwrap();
                plant.omega().x - base.omega().x
            })
            .collect();
        let peak = dp.iter().fold(0.0_f64, |m, v| m.max(*v));
        let k63 = dp.iter().position(|v| *v >= 0.63 * peak).unwrap();
        (k63 + 1) as f64 * step
    };
    let (without, with) = (rise(false), rise(true));
    println!("rise to 63 %: {without} s without, {with} s with added mass");
    assert!(
        without < 0.015 && with > 5.0 * without,
        "{without} s, {with} s"
    );
}

#[test]
fn with_added_mass_the_w_solve_tends_to_the_identity() {
    // k = W^-1 r -> r as gh -> 0 for every state component: the kite's
    // body rates couple to its own velocity increment through the O(1)
    // added-mass block, not to another body's.
    use fmu_kite::integrate::System;
    use fmu_kite::model::{added_mass::AddedMass, jacobian::Jacobian, Equations};
    let mut p = OpenLoop::default().params;
    p.hydro.added_mass = true;
    let table = reference_table();
    let y = Plant::new(p.clone(), table.clone())
        .unwrap()
        .state()
        .to_vec();
    let axes = kite_vehicle::surface_axes(&p.vehicle);
    let inertia_inv = p.vehicle.inertia.try_inverse().unwrap();
    let am = AddedMass::new(kite_vehicle::added_mass(&p.vehicle), &p.vehicle.inertia).unwrap();
    let mut u = Inputs::uniform(Vector3::new(1.43, 0.0, 0.0));
    u.deflections = [0.1, 0.0, 0.0];
    let mut jacobian = Jacobian::new(p.tether.links);
    let mut eq = Equations {
        params: &p,
        table: &table,
        axes: &axes,
        inertia_inv: &inertia_inv,
        added_mass: Some(&am),
        u: &u,
        jacobian: &mut jacobian,
    };
    let mut r = vec![0.0; y.len()];
    eq.rhs(&y, &mut r, true);
    let gh = 1e-7;
    eq.factor(gh).unwrap();
    let mut k = vec![0.0; y.len()];
    eq.solve(gh, &r, &mut k);
    let lay = Layout { n: p.tether.links };
    let (kw, rw) = (v3(&k, lay.omega()), v3(&r, lay.omega()));
    assert!((kw - rw).norm() < 1e-4 * rw.norm(), "{kw} vs {rw}");
    let (kv, rv) = (v3(&k, lay.vel(lay.n)), v3(&r, lay.vel(lay.n)));
    assert!((kv - rv).norm() < 1e-4 * rv.norm(), "{kv} vs {rv}");
}
