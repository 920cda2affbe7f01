//! The FMI face of KitePlant through the in-process harness (same code
//! path as the C ABI): contract, feedthrough, bad input, faults.

use fmi_export::local::Local;
use fmi_export::Status;
use fmu_kite::KitePlant;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn plant() -> Local<KitePlant> {
    Local::new("kite", Some(&root().join("data/kite")))
}

fn uniform_flow(k: &mut Local<KitePlant>, u: f64) {
    for i in 1..=fmu_kite::N_QUERY {
        k.set_real(&format!("flow[{i}].u"), u).unwrap();
    }
}

#[test]
fn committed_model_description_is_current() {
    fmi_export::check_committed_model_description::<KitePlant>(&root()).unwrap();
}

#[test]
fn plays_the_plant_role_of_the_contract() {
    let mut d = fmi_export::Declarations::new();
    let _ = <KitePlant as fmi_export::Model>::new(&mut d);
    let problems = kite_interface::Role::Plant.check_declarations(&d);
    assert!(problems.is_empty(), "{problems:?}");
}

#[test]
fn contract_names_exist() {
    let k = plant();
    let d = k.declarations();
    let mut names: Vec<String> = [
        "kite.x",
        "kite.y",
        "kite.z",
        "kite.vx",
        "kite.vy",
        "kite.vz",
        "kite.roll",
        "kite.pitch",
        "kite.yaw",
        "kite.p",
        "kite.q",
        "kite.r",
        "kite.alpha",
        "kite.beta",
        "kite.speed",
        "kite.flow_speed",
        "kite.flow_u",
        "kite.flow_v",
        "kite.flow_w",
        "tether.length",
        "tether.tension",
        "winch.speed",
        "power",
        "ctrl.aileron",
        "ctrl.elevator",
        "ctrl.rudder",
        "ctrl.winch_speed",
        "tether.initial_length",
        "init.elevation",
        "init.azimuth",
        "init.speed",
        "kite.status",
    ]
    .map(String::from)
    .to_vec();
    for i in 1..=32 {
        for c in ["x", "y", "z"] {
            names.push(format!("query[{i}].{c}"));
        }
        for c in ["u", "v", "w"] {
            names.push(format!("flow[{i}].{c}"));
        }
    }
    for n in names {
        assert!(d.by_name(&n).is_some(), "missing `{n}`");
    }
}

#[test]
fn initial_state_and_query_points() {
    let mut k = plant();
    uniform_flow(&mut k, 1.43);
    k.init(0.0).unwrap();
    let g = |k: &mut Local<KitePlant>, n: &str| k.get_real(n).unwrap();
    let (x, z) = (g(&mut k, "kite.x"), g(&mut k, "kite.z"));
    assert!((x.hypot(z) - 125.0).abs() < 1e-9 && (z.atan2(x) - 0.3).abs() < 1e-12);
    assert!(
        (g(&mut k, "kite.vy") - 11.5 / 2.0 * 1.43).abs() < 1e-12,
        "along increasing azimuth"
    );
    assert_eq!(g(&mut k, "query[1].x"), x);
    // Point 3 (starboard AC) lies 2.5 m from point 2 (port AC) times 2.
    let p = |k: &mut Local<KitePlant>, i: usize| {
        nalgebra::Vector3::new(
            g(k, &format!("query[{i}].x")),
            g(k, &format!("query[{i}].y")),
            g(k, &format!("query[{i}].z")),
        )
    };
    assert!(((p(&mut k, 3) - p(&mut k, 2)).norm() - 5.0).abs() < 1e-9);
    // Link 1 midpoint halfway to the bridle; unused points repeat the CM.
    assert!((p(&mut k, 6).norm() - 12.5).abs() < 1e-9, "5 links of 25 m");
    assert_eq!(p(&mut k, 32), p(&mut k, 1));
    // Power = tension x spool speed (spool at rest at t = 0).
    assert_eq!(g(&mut k, "power"), 0.0);
}

#[test]
fn flow_feeds_through_and_power_is_tension_times_speed() {
    let mut k = plant();
    uniform_flow(&mut k, 1.43);
    k.set_real("ctrl.winch_speed", 0.5).unwrap();
    k.init(0.0).unwrap();
    let mut t = 0.0;
    for _ in 0..300 {
        k.step(t, 0.01).unwrap();
        t += 0.01;
    }
    let tension = k.get_real("tether.tension").unwrap();
    let speed = k.get_real("winch.speed").unwrap();
    assert!(tension > 1e4 && speed > 0.4);
    assert_eq!(k.get_real("power").unwrap(), tension * speed);
    k.set_real("flow[1].u", 2.0).unwrap();
    assert_eq!(k.get_real("kite.flow_u").unwrap(), 2.0);
    assert_eq!(k.get_real("kite.flow_speed").unwrap(), 2.0);
    assert_eq!(k.get_integer("kite.status").unwrap(), 0);
}

fn init_error(name: &str, value: f64) -> String {
    let mut k = plant();
    k.set_real(name, value).unwrap();
    k.init(0.0).unwrap_err().message
}

#[test]
fn bad_parameters_name_the_variable() {
    for (name, v) in [
        ("tether.initial_length", 0.0),
        ("tether.initial_length", -5.0),
        ("vehicle.mass", -1.0),
        ("vehicle.hStab.area", 0.0),
        ("tether.diameter", 0.0),
        ("winch.time_constant", 0.0),
    ] {
        let msg = init_error(name, v);
        assert!(msg.contains(name), "{name} = {v}: {msg}");
    }
    let mut k = plant();
    assert!(k.set_integer("tether.links", 0).is_err(), "below min");
    assert!(k.set_real("flow[3].v", f64::NAN).is_err(), "NaN input");
}

#[test]
fn broken_surface_file_names_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.csv");
    let good = std::fs::read_to_string(root().join("data/kite/surfaces_avl.csv")).unwrap();
    let mut lines: Vec<&str> = good.lines().collect();
    lines[5] = "1.0,0.1,abc,0,0,0,0,0,0";
    std::fs::write(&path, lines.join("\n")).unwrap();
    let mut k = plant();
    k.set_string("vehicle.surface_file", path.to_str().unwrap())
        .unwrap();
    let msg = k.init(0.0).unwrap_err().message;
    assert!(msg.contains(&format!("{}:6:", path.display())), "{msg}");
    let mut k = plant();
    k.set_string("vehicle.surface_file", "missing.csv").unwrap();
    assert!(k.init(0.0).unwrap_err().message.contains("missing.csv"));
}

/// Step until a Discard (or `limit` seconds); returns (status, message).
fn run_to_fault(k: &mut Local<KitePlant>, limit: f64) -> (i32, String) {
    let mut t = 0.0;
    while t < limit {
        match k.step(t, 0.01) {
            Ok(_) => t += 0.01,
            Err(e) => {
                assert_eq!(e.status, Status::Discard, "{e}");
                return (k.get_integer("kite.status").unwrap(), e.message);
            }
        }
    }
    (k.get_integer("kite.status").unwrap(), String::new())
}

#[test]
fn heavy_kite_hits_the_seabed() {
    let mut k = plant();
    k.set_real("vehicle.buoyancy_factor", 0.5).unwrap();
    k.set_real("init.speed", 0.0).unwrap();
    k.init(0.0).unwrap();
    let (code, msg) = run_to_fault(&mut k, 120.0);
    assert_eq!(code, 1, "{msg}");
    assert!(msg.contains("seabed"));
    assert!(k.messages().iter().any(|m| m.contains("seabed")), "logged");
}

#[test]
fn buoyant_kite_breaches_the_surface() {
    let mut k = plant();
    k.set_real("vehicle.buoyancy_factor", 1.5).unwrap();
    k.set_real("init.speed", 0.0).unwrap();
    k.set_real("site.origin_depth", 50.0).unwrap();
    k.set_real("site.water_depth", 50.0).unwrap();
    k.init(0.0).unwrap();
    let (code, msg) = run_to_fault(&mut k, 120.0);
    assert_eq!(code, 2, "{msg}");
    assert!(msg.contains("surface"));
}

#[test]
fn over_strain_is_discarded() {
    let mut k = plant();
    uniform_flow(&mut k, 1.43);
    k.set_real("tether.max_strain", 0.002).unwrap();
    k.init(0.0).unwrap();
    let (code, msg) = run_to_fault(&mut k, 60.0);
    assert_eq!(code, 3, "{msg}");
    assert!(msg.contains("over-strained"));
}

#[test]
fn start_outside_the_water_is_an_error() {
    let msg = init_error("init.elevation", -0.2);
    assert!(
        msg.contains("seabed") && msg.contains("init.elevation"),
        "{msg}"
    );
}

#[test]
fn fmu_state_round_trip_reproduces_the_run() {
    let mut k = plant();
    uniform_flow(&mut k, 1.43);
    k.init(0.0).unwrap();
    for i in 0..100 {
        k.step(i as f64 * 0.01, 0.01).unwrap();
    }
    let saved = k.serialize_state().unwrap();
    let run = |k: &mut Local<KitePlant>| {
        for i in 100..200 {
            k.step(i as f64 * 0.01, 0.01).unwrap();
        }
        k.get_real("tether.tension").unwrap()
    };
    let a = run(&mut k);
    k.restore_state(&saved).unwrap();
    assert_eq!(run(&mut k), a, "bit-identical after restoring the state");
}

/// The String-valued choices are read into their values: a text that
/// names none is an error naming the variable and the choices.
#[test]
fn an_unknown_model_choice_is_an_error_naming_the_choices() {
    let mut k = plant();
    k.set_string("tether.drag_model", "axial").unwrap();
    let e = k.init(0.0).unwrap_err();
    assert!(
        e.message
            .contains("tether.drag_model = axial: must be `crossflow` or `reference`"),
        "{}",
        e.message
    );
    let mut k = plant();
    k.set_string("tether.damper", "reference").unwrap();
    k.set_string("tether.drag_model", "reference").unwrap();
    assert!(k
        .init(0.0)
        .unwrap_err()
        .message
        .contains("tether.damper = reference"));
}
