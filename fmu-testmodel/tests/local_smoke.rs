//! The in-process harness drives the model through the layer.
use fmi_export::local::Local;
use fmi_export::Status;
use fmu_testmodel::MassSpringDamper;

#[test]
fn undamped_oscillator_matches_the_analytic_solution() {
    let mut m = Local::<MassSpringDamper>::new("msd", None);
    m.set_boolean("damping.enabled", false).unwrap();
    m.init(0.0).unwrap();
    let (h, n) = (0.01, 314);
    for i in 0..n {
        assert_eq!(m.step(i as f64 * h, h).unwrap(), Status::Ok);
    }
    // x = cos(sqrt(k/m) t) with k = 10, m = 1; RK4 with 10 sub-steps of
    // 1 ms has a global error far below 1e-9.
    let t = n as f64 * h;
    let x = m.get_real("x").unwrap();
    assert!((x - (10f64.sqrt() * t).cos()).abs() < 1e-9, "x = {x}");
}

#[test]
fn rejected_calls_say_why() {
    let mut m = Local::<MassSpringDamper>::new("msd", None);
    let e = m.set_real("x", 1.0).unwrap_err();
    assert_eq!(e.status, Status::Error);
    assert!(
        e.message.contains("`x`") && e.message.contains("output"),
        "{}",
        e.message
    );
}
