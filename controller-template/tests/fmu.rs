//! The template through the FMI layer: its declarations are the contract's
//! and its commands answer the inputs of the same instant.

use controller_template::TemplateController;
use fmi_export::local::Local;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

#[test]
fn committed_model_description_matches() {
    fmi_export::check_committed_model_description::<TemplateController>(&root()).unwrap();
}

#[test]
fn plays_the_controller_role_of_the_contract() {
    let mut d = fmi_export::Declarations::new();
    let _ = <TemplateController as fmi_export::Model>::new(&mut d);
    let problems = kite_interface::Role::Controller.check_declarations(&d);
    assert!(problems.is_empty(), "{problems:?}");
}

#[test]
fn commands_answer_the_inputs_of_the_same_instant() {
    let mut c: Local<TemplateController> = Local::new("ctrl", None);
    c.init(0.0).unwrap();
    let aileron = |c: &mut Local<TemplateController>| c.get_real("ctrl.aileron").unwrap();
    // At the centre of the figure-8 (the default kite.x/y/z), flying along
    // the path at 7 m/s, wings level.
    let shape = kite_interface::controller::PathShape::default();
    let v = 7.0 * shape.tangent(0.0, 1.0).normalize();
    for (name, x) in ["kite.vx", "kite.vy", "kite.vz"].iter().zip(v.iter()) {
        c.set_real(name, *x).unwrap();
    }
    let level = aileron(&mut c);
    assert!(level.abs() < 0.2, "saturated: {level}");
    // Rolling the starboard wing up (about the aft x axis) raises the
    // tangent roll: the aileron answers at once, rolling it back.
    c.set_real("kite.roll", 0.05).unwrap();
    let rolled = aileron(&mut c);
    assert!(rolled < level - 0.01, "{level} {rolled}");
    c.step(0.0, 0.01).unwrap();
}
