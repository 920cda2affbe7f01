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
