//! Fig. 3 through the real OceanFlow FMU: the plane is sampled through the
//! FMU's own query interface.

mod common;
use fmi_master::master::{Ordering, Settings};
use fmi_master::scenario::Value;
use fmi_master::system::Schedule;
use kitesim::run::{FmuCache, Prepared};

#[test]
fn fig3_samples_the_flow_fmu_on_the_y_z_plane() {
    let path = common::fmu_dir().join("OceanFlow.fmu");
    assert!(
        path.exists(),
        "{} missing: package fmu-flow",
        path.display()
    );
    let cache = FmuCache::default();
    let flow = cache.get(&path).unwrap();
    let var = |n: &str| flow.md.variables.iter().position(|v| v.name == n).unwrap();
    let d = tempfile::tempdir().unwrap();
    let text = "description = \"flow only\"\nstop_time = 1.0\n[fmus]\nflow = \"OceanFlow.fmu\"\n";
    std::fs::write(d.path().join("f.toml"), text).unwrap();
    let scenario = kitesim::scenario::load(&d.path().join("f.toml"), &common::fmu_dir()).unwrap();
    let p = Prepared {
        scenario,
        fmus: vec![("flow".into(), flow.clone())],
        parameters: vec![vec![(var("turbulence.enabled"), Value::Boolean(true))]],
        schedule: Schedule {
            connections: vec![],
            stages: vec![],
            warnings: vec![],
        },
        settings: Settings {
            start: 0.0,
            stop: 10.0,
            step: 0.01,
            ordering: Ordering::Jacobi,
        },
        output_interval: 0.1,
    };
    kitesim::flowplane::fig3(d.path(), &p, 10.0).unwrap();
    let png = std::fs::read(d.path().join("fig3_flow_plane.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}

/// Each value of the plane is the flow at that point (the FMU queried at
/// that one point by a fresh instance): rows are z, columns y.
#[test]
fn the_plane_holds_the_flow_at_each_point() {
    let path = common::fmu_dir().join("OceanFlow.fmu");
    let flow = FmuCache::default().get(&path).unwrap();
    let var = |n: &str| flow.md.variables.iter().position(|v| v.name == n).unwrap();
    let parameters = [
        (var("profile"), Value::String("constant".into())),
        (var("turbulence.enabled"), Value::Boolean(true)),
    ];
    let (ys, zs) = ([-10.0, -5.0, 0.0, 5.0, 10.0], [20.0, 25.0, 30.0]);
    let u = kitesim::flowplane::sample(&*flow, &parameters, 3.0, &ys, &zs)
        .unwrap()
        .unwrap();
    assert_eq!((u.len(), u[0].len()), (3, 5));
    let one = kitesim::flowplane::sample(&*flow, &parameters, 3.0, &[5.0], &[25.0])
        .unwrap()
        .unwrap();
    assert!((u[1][3] - one[0][0]).abs() <= 5e-7, "{u:?} {one:?}");
    assert!(
        u.iter().flatten().all(|x| x.is_finite() && *x > 0.0),
        "{u:?}"
    );
}
