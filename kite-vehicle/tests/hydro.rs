//! Physics of the per-surface loads against the table and the documented
//! sign conventions.

use kite_vehicle::*;

fn table() -> SurfaceTable {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/kite/surfaces_avl.csv");
    SurfaceTable::from_csv_path(p).expect("reference table parses")
}

/// The same body-frame flow at every surface.
fn uniform(v: Vector3<f64>) -> [Vector3<f64>; 4] {
    [v; 4]
}

/// Flow of speed `u` at angle of attack `alpha` (rad), no side-slip.
fn at_alpha(u: f64, alpha: f64) -> Vector3<f64> {
    Vector3::new(u * alpha.cos(), 0.0, u * alpha.sin())
}

#[test]
fn reference_table_shape() {
    let t = table();
    let (lo, hi) = t.alpha_range();
    assert!((lo.to_degrees() + 55.0).abs() < 1e-9 && (hi.to_degrees() - 55.0).abs() < 1e-9);
    // Row alpha = 0: hStab CL -0.202496 (incidence inside the table).
    assert!((t.lookup(2, 0.0).cl + 0.202496).abs() < 1e-12);
}

#[test]
fn default_vehicle_is_valid_and_serialises() {
    let v = Vehicle::default();
    v.validate().unwrap();
    let json = serde_json::to_string(&v).unwrap();
    let back: Vehicle = serde_json::from_str(&json).unwrap();
    assert_eq!(back, v);
    let mut bad = v.clone();
    bad.surfaces[2].area = 0.0;
    assert!(bad.validate().unwrap_err().0.contains("hStab.area"));
    bad = v.clone();
    bad.mass = -1.0;
    assert!(bad.validate().unwrap_err().0.contains("mass"));
}

#[test]
fn surface_force_is_table_times_q_times_area() {
    let (v, t) = (Vehicle::default(), table());
    // Grid point alpha = 4.71429 deg of the file.
    let alpha = 4.71429f64.to_radians();
    let u = 3.0;
    let loads = surface_loads(&v, &t, &uniform(at_alpha(u, alpha)), [0.0; 3]);
    let q = 0.5 * 1000.0 * u * u;
    // Horizontal stabilizer: its plane is the body x-z plane, so lift is
    // exactly normal to the flow in that plane.
    let h = &loads[SurfaceId::HorizontalStabilizer as usize];
    let (cl, cd) = (-0.132817, 0.013940);
    let lift = Vector3::new(-alpha.sin(), 0.0, alpha.cos());
    let drag = at_alpha(1.0, alpha);
    let expect = q * 10.0 * (cl * lift + cd * drag);
    assert!(
        (h.force - expect).norm() < 1e-9 * expect.norm(),
        "{:?} vs {expect:?}",
        h.force
    );
    // Starboard half-wing: dihedral 2 deg, so its own alpha is smaller by a
    // factor cos(2 deg) in tan, and lift tilts inboard by 2 deg.
    let s = &loads[SurfaceId::StarboardWing as usize];
    let a_own = (alpha.tan() * 2f64.to_radians().cos()).atan();
    assert!((s.alpha - a_own).abs() < 1e-12);
    let c = t.lookup(1, a_own);
    // Its crossflow: the flow less its (sin 2 deg) part along the tilted span.
    let flow = at_alpha(u, alpha);
    let span = surface_axes(&v)[1].span;
    let q_n = 0.5 * 1000.0 * (flow - flow.dot(&span) * span).norm_squared();
    assert!(q_n < q && q_n > 0.999 * q);
    assert!(
        (s.force.norm() - q_n * 10.0 * (c.cl.powi(2) + c.cd.powi(2)).sqrt()).abs()
            < 1e-9 * s.force.norm()
    );
    assert!(
        s.force.y < 0.0,
        "lift of the starboard half-wing tilts inboard"
    );
}

#[test]
fn symmetric_flow_gives_no_roll_yaw_or_side_force() {
    let (v, t) = (Vehicle::default(), table());
    for a in [-0.3, 0.0, 0.1, 0.25] {
        let l = hydro_loads(&v, &t, &uniform(at_alpha(2.0, a)), [0.0, 0.2, 0.0]);
        // Exactly: the half-wings are mirror images and the fin's axes are
        // exact at -90 deg.
        assert_eq!(l.force_body.y, 0.0);
        assert_eq!((l.moment_body.x, l.moment_body.z), (0.0, 0.0));
    }
}

#[test]
fn deflection_signs_as_documented() {
    let (v, t) = (Vehicle::default(), table());
    let flow = uniform(at_alpha(2.0, 0.1));
    let base = hydro_loads(&v, &t, &flow, [0.0; 3]).moment_body;
    let m = |d| hydro_loads(&v, &t, &flow, d).moment_body - base;
    assert!(
        m([0.1, 0.0, 0.0]).x > 0.0,
        "aileron + lifts the starboard wing"
    );
    assert!(m([0.0, 0.1, 0.0]).y < 0.0, "elevator + pitches nose down");
    assert!(
        m([0.0, 0.0, 0.1]).z > 0.0,
        "rudder + swings the tail to starboard"
    );
    // Clipped to +-30 deg.
    let lim = v.deflection_limit[0];
    assert_eq!(m([1.0, 0.0, 0.0]), m([lim, 0.0, 0.0]));
}

#[test]
fn linearization_matches_finite_differences() {
    let (v, t) = (Vehicle::default(), table());
    let flow = [
        Vector3::new(9.0, 0.5, 1.0),
        Vector3::new(9.5, 0.4, 0.8),
        Vector3::new(9.2, 0.6, 0.2),
        Vector3::new(9.1, 0.9, 0.3),
    ];
    let lin = moment_linearization(&v, &t, &flow);
    let h = 1e-6;
    for j in 0..3 {
        let mut d = [0.0; 3];
        d[j] = h;
        let plus = hydro_loads(&v, &t, &flow, d).moment_body;
        d[j] = -h;
        let minus = hydro_loads(&v, &t, &flow, d).moment_body;
        let fd = (plus - minus) / (2.0 * h);
        let col = lin.moment_per_rad.column(j).into_owned();
        assert!(
            (fd - col).norm() < 1e-6 * col.norm(),
            "column {j}: {fd:?} vs {col:?}"
        );
    }
    assert_eq!(lin.loads0, hydro_loads(&v, &t, &flow, [0.0; 3]));
}

#[test]
fn no_flow_no_force() {
    let (v, t) = (Vehicle::default(), table());
    let l = hydro_loads(&v, &t, &uniform(Vector3::zeros()), [0.3, 0.3, 0.3]);
    assert_eq!(l.force_body, Vector3::zeros());
    assert_eq!(l.moment_body, Vector3::zeros());
}

#[test]
fn ac_positions_are_the_reference() {
    let p = surface_ac_positions(&Vehicle::default());
    assert_eq!(p[0], Vector3::new(0.44372, -2.5, 0.08730));
    assert_eq!(p[3], Vector3::new(6.40295, 0.0, 1.0));
}

/// With side-slip, the crossflow load of the horizontal stabilizer (span
/// along body y) is the load of the flow without its y part, at the dynamic
/// pressure `|v_n|^2 / |v|^2` = 4/5 of the whole flow's for v = (2, 1, 0).
#[test]
fn crossflow_dynamic_pressure_drops_the_spanwise_flow() {
    let t = table();
    let total = Vehicle {
        dynamic_pressure: DynamicPressure::Total,
        ..Vehicle::default()
    };
    let cross = Vehicle::default();
    assert_eq!(cross.dynamic_pressure, DynamicPressure::Crossflow);
    let s = SurfaceId::HorizontalStabilizer as usize;
    let axes = surface_axes(&cross);
    let load =
        |v: &Vehicle, flow: Vector3<f64>| surface_load(v, &t, s, &axes[s], (0.0, 0.0), &flow);
    let slipping = Vector3::new(2.0, 1.0, 0.0);
    let normal = Vector3::new(2.0, 0.0, 0.0);
    let (c, w, n) = (
        load(&cross, slipping),
        load(&total, slipping),
        load(&total, normal),
    );
    assert!(
        (c.force - n.force).norm() < 1e-12 * n.force.norm(),
        "{} {}",
        c.force,
        n.force
    );
    assert!((c.dynamic_pressure / w.dynamic_pressure - 0.8).abs() < 1e-12);
    // Lift normal to the span in both; the drag of the whole flow has a
    // spanwise part, the crossflow's none.
    assert!(c.force.y.abs() < 1e-12 * c.force.norm());
    assert!(w.force.y > 0.0);
    // Without side-slip the two are the same to the bit.
    let v = at_alpha(1.5, 0.1);
    assert_eq!(load(&cross, v).force, load(&total, v).force);
}
