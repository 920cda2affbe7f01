//! The course controller through the FMI layer: its declarations are the
//! contract's and its commands answer the inputs of the same instant.

use fmi_export::local::Local;
use fmu_course::CourseController;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

#[test]
fn committed_model_description_matches() {
    fmi_export::check_committed_model_description::<CourseController>(&root()).unwrap();
}

#[test]
fn plays_the_controller_role_of_the_contract() {
    let mut d = fmi_export::Declarations::new();
    let _ = <CourseController as fmi_export::Model>::new(&mut d);
    let problems = kite_interface::Role::Controller.check_declarations(&d);
    assert!(problems.is_empty(), "{problems:?}");
}

#[test]
fn commands_answer_the_inputs_of_the_same_instant() {
    let resources = root().join("data/kite");
    let mut c: Local<CourseController> = Local::new("ctrl", Some(resources.as_path()));
    c.init(0.0).unwrap();
    let aileron = |c: &mut Local<CourseController>| c.get_real("ctrl.aileron").unwrap();
    // At the centre of the figure-8 (the default kite.x/y/z), flying
    // along the path at 7 m/s into a 1.43 m/s flow, wings level.
    let shape = fmu_controller::path::Lemniscate {
        a: 0.8,
        b: 1.6,
        mean_elevation: 0.3,
        mean_azimuth: 0.0,
    };
    let x = shape.point(0.0, 125.0);
    let v = 7.0 * shape.tangent(0.0, 125.0).normalize();
    for (k, name) in ["kite.x", "kite.y", "kite.z"].iter().enumerate() {
        c.set_real(name, x[k]).unwrap();
    }
    for (k, name) in ["kite.vx", "kite.vy", "kite.vz"].iter().enumerate() {
        c.set_real(name, v[k]).unwrap();
    }
    c.set_real("kite.flow_u", 1.43).unwrap();
    // Nose along the velocity (body x aft), wings level on the sphere.
    let (z, xa) = (x.normalize(), -v.normalize());
    let y = z.cross(&xa);
    let euler = [y.z.atan2(z.z), (-xa.z).asin(), xa.y.atan2(xa.x)];
    for (k, name) in ["kite.roll", "kite.pitch", "kite.yaw"].iter().enumerate() {
        c.set_real(name, euler[k]).unwrap();
    }
    let level = aileron(&mut c);
    assert!(level.abs() < 0.2, "saturated: {level}");
    // Rolling the starboard wing up (about the aft x axis) raises the
    // tangent roll: the aileron answers at once, rolling it back.
    c.set_real("kite.roll", euler[0] + 0.05).unwrap();
    let rolled = aileron(&mut c);
    assert!(rolled < level - 0.01, "{level} {rolled}");
    c.step(0.0, 0.01).unwrap();
}
