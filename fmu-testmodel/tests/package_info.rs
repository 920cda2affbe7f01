//! The packaging function `export_fmu!` adds: `cargo xtask fmu` builds an
//! FMU from what it answers, so it must be the model's own
//! modelDescription, documentation and resources.

use fmi_export::package::{package_info, read_package_info};
use fmu_testmodel::{__fmi2_exports as fmi, MassSpringDamper};

#[test]
fn the_c_function_answers_the_package_of_the_model() {
    let got = unsafe { read_package_info(fmi::fmi_export_package_info) }.unwrap();
    assert_eq!(got, package_info::<MassSpringDamper>());
    assert_eq!(got.model_identifier, "MassSpringDamper");
    assert_eq!(
        got.model_description,
        fmi_export::model_description::<MassSpringDamper>()
    );
    assert!(got.documentation.contains("<html"), "{}", got.documentation);
}

#[test]
fn a_short_buffer_is_left_alone_and_told_the_size() {
    let needed = unsafe { fmi::fmi_export_package_info(std::ptr::null_mut(), 0) };
    let mut buf = vec![7 as std::ffi::c_char; 16];
    let again = unsafe { fmi::fmi_export_package_info(buf.as_mut_ptr(), buf.len()) };
    assert_eq!(needed, again);
    assert!(needed > 16);
    assert!(buf.iter().all(|&b| b == 7));
}
