//! The FMU through the FMI layer (in-process harness, same code path as the
//! C ABI): defaults, feed-through, step-size independence, errors, logging,
//! state restore.
use fmi_export::local::Local;
use fmi_export::{Kind, Status};
use fmu_flow::{OceanFlow, N_QUERY};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn instance() -> Local<OceanFlow> {
    Local::new("flow", Some(&root().join("data/flow")))
}

fn vrs(f: &Local<OceanFlow>, pattern: &str, comps: [&str; 3]) -> Vec<u32> {
    (1..=N_QUERY)
        .flat_map(|i| comps.map(|c| f.vr(&format!("{pattern}[{i}].{c}"), Kind::Real).unwrap()))
        .collect()
}

/// A kite at (100, 40, 40) and a tether from the winch: 32 points.
fn points(t: f64) -> Vec<f64> {
    (0..N_QUERY)
        .flat_map(|i| {
            let s = (i as f64 + 1.0) / N_QUERY as f64;
            [100.0 * s + t, 40.0 * s - 0.3 * t, 40.0 * s + 0.1 * t]
        })
        .collect()
}

fn turbulent(f: &mut Local<OceanFlow>, profile: &str) {
    f.set_string("profile", profile).unwrap();
    f.set_boolean("turbulence.enabled", true).unwrap();
    f.set_integer("turbulence.ny", 11).unwrap();
    f.set_integer("turbulence.nz", 6).unwrap();
    f.set_real("turbulence.y_min", -50.0).unwrap();
    f.set_real("turbulence.y_max", 50.0).unwrap();
    f.set_real("turbulence.z_max", 50.0).unwrap();
}

#[test]
fn model_description_is_committed() {
    fmi_export::check_committed_model_description::<OceanFlow>(&root()).unwrap();
}

#[test]
fn plays_the_flow_role_of_the_contract() {
    let mut d = fmi_export::Declarations::new();
    let _ = <OceanFlow as fmi_export::Model>::new(&mut d);
    let problems = kite_interface::Role::Flow.check_declarations(&d);
    assert!(problems.is_empty(), "{problems:?}");
}

#[test]
fn defaults_are_the_constant_1_43_m_s_case_with_feed_through() {
    let mut f = instance();
    f.init(0.0).unwrap();
    let (q, out) = (
        vrs(&f, "query", ["x", "y", "z"]),
        vrs(&f, "flow", ["u", "v", "w"]),
    );
    // Set points and read at the same communication point, without a step.
    f.set_reals(&q, &points(0.0)).unwrap();
    let mut v = vec![0.0; out.len()];
    f.get_reals(&out, &mut v).unwrap();
    for c in v.chunks(3) {
        assert_eq!(c, [1.43, 0.0, 0.0]);
    }
    assert_eq!(f.get_string("profile").unwrap(), "constant");
    assert!(!f.get_boolean("turbulence.enabled").unwrap());
    assert_eq!(f.get_real("origin_depth").unwrap(), 200.0);
    assert!(f.get_integer("turbulence.n_frequencies").unwrap() > 4);
}

/// The flow at t depends only on t and the points, not on the steps taken:
/// steps of 1/8 s and 1/32 s (exact binary fractions, so both runs reach
/// the same times exactly), points set every 1/8 s, agree to the last bit,
/// and equal the field evaluated directly.
#[test]
fn different_step_sizes_give_bit_identical_flow() {
    let run = |substeps: usize| -> Vec<Vec<f64>> {
        let mut f = instance();
        turbulent(&mut f, "cnaps");
        f.init(0.0).unwrap();
        let (q, out) = (
            vrs(&f, "query", ["x", "y", "z"]),
            vrs(&f, "flow", ["u", "v", "w"]),
        );
        let h = 0.125 / substeps as f64;
        let mut rows = Vec::new();
        for i in 0..16 {
            f.set_reals(&q, &points(0.125 * i as f64)).unwrap();
            for j in 0..substeps {
                f.step(0.125 * i as f64 + j as f64 * h, h).unwrap();
            }
            let mut v = vec![0.0; out.len()];
            f.get_reals(&out, &mut v).unwrap();
            rows.push(v);
        }
        rows
    };
    let (coarse, fine) = (run(1), run(4));
    let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
    assert!(coarse.iter().zip(&fine).all(|(a, b)| same(a, b)));
    let mut p = fmu_flow::Params::with_profile("cnaps");
    let mut s = fmu_flow::default_turbulence();
    s.grid = fmu_flow::grid::Grid {
        y: fmu_flow::grid::Axis::new("y", -50.0, 50.0, 11).unwrap(),
        z: fmu_flow::grid::Axis::new("z", 0.0, 50.0, 6).unwrap(),
    };
    p.turbulence = Some(s);
    let field = fmu_flow::build_field(&p, Some(&root().join("data/flow"))).unwrap();
    let mut scratch = fmu_flow::field::Scratch::default();
    for (i, row) in coarse.iter().enumerate() {
        let pts: Vec<[f64; 3]> = points(0.125 * i as f64)
            .chunks(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect();
        let mut out = vec![[0.0; 3]; N_QUERY];
        field
            .evaluate(0.125 * (i + 1) as f64, &pts, &mut out, &mut scratch)
            .unwrap();
        assert!(same(row, &out.concat()), "step {i}");
    }
}

#[test]
fn turbulence_changes_the_flow_and_the_seed_matters() {
    let flow_at = |seed: i32| {
        let mut f = instance();
        turbulent(&mut f, "adcp");
        f.set_integer("turbulence.seed", seed).unwrap();
        f.init(0.0).unwrap();
        let q = vrs(&f, "query", ["x", "y", "z"]);
        f.set_reals(&q, &points(0.0)).unwrap();
        f.step(0.0, 1.0).unwrap();
        f.get_real("flow[32].u").unwrap()
    };
    let (a, b, c) = (flow_at(1), flow_at(1), flow_at(2));
    assert_eq!(a.to_bits(), b.to_bits());
    assert_ne!(a, c);
}

#[test]
fn a_bad_profile_file_is_an_fmi2error_naming_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.csv");
    std::fs::write(&file, "# x\ntime_s,depth_m,u_mps,v_mps\n0,0,1,1\n0,0,1,1\n").unwrap();
    let mut f = instance();
    f.set_string("profile", file.to_str().unwrap()).unwrap();
    let e = f.init(0.0).unwrap_err();
    assert_eq!(e.status, Status::Error);
    assert!(
        e.message.contains("bad.csv") && e.message.contains("line 4"),
        "{}",
        e.message
    );
}

/// A profile written by a spreadsheet (UTF-8 with a byte order mark) is
/// read; a device is refused at once instead of read until memory runs out.
#[test]
fn a_bom_is_skipped_and_a_device_is_not_read() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bom.csv");
    std::fs::write(
        &file,
        "\u{feff}time_s,depth_m,u_mps,v_mps\n0,0,1,0\n0,100,1,0\n1e6,0,1,0\n1e6,100,1,0\n",
    )
    .unwrap();
    let mut f = instance();
    f.set_string("profile", file.to_str().unwrap()).unwrap();
    f.init(0.0).unwrap();
    let mut f = instance();
    f.set_string("profile", "/dev/zero").unwrap();
    let e = f.init(0.0).unwrap_err();
    assert_eq!(e.status, Status::Error);
    assert!(
        e.message.contains("/dev/zero: not a regular file"),
        "{}",
        e.message
    );
}

#[test]
fn start_or_stop_outside_the_data_is_an_error_at_initialisation() {
    let mut f = instance();
    f.set_string("profile", "cnaps").unwrap();
    f.set_real("profile.time_offset", 999.0 * 3600.0 - 10.0)
        .unwrap();
    f.setup(0.0, Some(60.0)).unwrap();
    f.enter_init().unwrap();
    let e = f.exit_init().unwrap_err();
    assert!(
        e.message.contains("stop time") && e.message.contains("cnaps_hatteras_2014.csv"),
        "{}",
        e.message
    );
}

#[test]
fn stepping_beyond_the_data_is_an_error() {
    let mut f = instance();
    f.set_string("profile", "cnaps").unwrap();
    f.set_real("profile.time_offset", 999.0 * 3600.0 - 1.0)
        .unwrap();
    f.init(0.0).unwrap();
    f.step(0.0, 0.5).unwrap();
    let e = f.step(0.5, 1.0).unwrap_err();
    assert_eq!(e.status, Status::Error);
    assert!(e.message.contains("outside the data"), "{}", e.message);
}

#[test]
fn points_above_the_surface_are_logged_once_and_never_nan() {
    let mut f = instance();
    f.set_string("profile", "adcp").unwrap();
    f.init(0.0).unwrap();
    f.set_real("query[3].z", 250.0).unwrap();
    f.step(0.0, 0.01).unwrap();
    f.step(0.01, 0.01).unwrap();
    let u = f.get_real("flow[3].u").unwrap();
    assert!(u.is_finite() && u > 0.0);
    let warnings: Vec<String> = f
        .messages()
        .into_iter()
        .filter(|m| m.contains("above the sea surface"))
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].contains("query[3]"), "{warnings:?}");
}

#[test]
fn a_restored_state_continues_identically() {
    let mut f = instance();
    turbulent(&mut f, "constant");
    f.init(0.0).unwrap();
    f.set_real("query[1].y", 3.0).unwrap();
    f.step(0.0, 0.5).unwrap();
    let state = f.serialize_state().unwrap();
    f.step(0.5, 0.5).unwrap();
    let a = f.get_real("flow[1].u").unwrap();
    f.restore_state(&state).unwrap();
    f.step(0.5, 0.5).unwrap();
    assert_eq!(a.to_bits(), f.get_real("flow[1].u").unwrap().to_bits());
    // The generated field is not part of the state: it is rebuilt from the
    // parameters, so the state stays small.
    assert!(state.len() < 100_000, "{} bytes", state.len());
}
