//! The wiring's warnings through `kitesim run`: a connection with a unit
//! on one side only runs, and says so on stderr, in log.txt and in
//! summary.json `warnings`; two different units stay an error.

mod common;
use common::*;

fn kitesim(args: &[&str]) -> (i32, String, String) {
    common::kitesim(args, std::path::Path::new("."))
}

const WARNING: &str = "1 connection from a to b with a unit on one side only, accepted (FMI 2.0 does not require units): `x_A`";

#[test]
fn a_unit_on_one_side_only_is_a_warning() {
    let (d, a, b) = coupled_pair();
    // B's input x_A loses its unit ("m", A's output keeps it).
    derive(
        &b.clone(),
        &d.path().join("B2.fmu"),
        &[(r#"<Real unit="m" start="0.0"/>"#, r#"<Real start="0.0"/>"#)],
    );
    let sc = pair_scenario(d.path(), &a, &d.path().join("B2.fmu"), "");
    let out = d.path().join("out");
    let (code, _, err) = kitesim(&[
        "run",
        sc.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--no-plots",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(err.trim_end(), format!("kitesim: warning: {WARNING}"));
    let log = std::fs::read_to_string(out.join("log.txt")).unwrap();
    assert_eq!(
        log.lines().next(),
        Some(format!("master [warning] {WARNING}").as_str())
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["warnings"], serde_json::json!([WARNING]));
    assert_eq!(summary["status"], "completed");
}

#[test]
fn two_declared_units_stay_an_error() {
    let (d, a, b) = coupled_pair();
    derive(
        &b.clone(),
        &d.path().join("B2.fmu"),
        &[(
            r#"<Real unit="m" start="0.0"/>"#,
            r#"<Real unit="mm" start="0.0"/>"#,
        )],
    );
    let sc = pair_scenario(d.path(), &a, &d.path().join("B2.fmu"), "");
    let out = d.path().join("out");
    let (code, _, err) = kitesim(&[
        "run",
        sc.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--no-plots",
    ]);
    assert_ne!(code, 0);
    assert!(
        err.contains(
            r#"unit mismatch: output `x_A` of a has unit "m", input `x_A` of b has unit "mm""#
        ),
        "{err}"
    );
}
