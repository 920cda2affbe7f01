//! `kitesim check ROLE=PATH`: the stock FMUs fill their roles; copies of
//! the stock controller whose modelDescription.xml was edited get the
//! lines and exit codes of their faults.

mod common;
use common::*;
use std::io::Read;
use std::path::{Path, PathBuf};

fn kitesim(args: &[&str]) -> (i32, String, String) {
    common::kitesim(args, Path::new("."))
}

fn stock(file: &str) -> PathBuf {
    let p = fmu_dir().join(file);
    assert!(p.exists(), "{} missing: run `cargo xtask fmu`", p.display());
    p
}

fn model_description(fmu: &Path) -> String {
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut s = String::new();
    z.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut s)
        .unwrap();
    s
}

/// In the element of variable `name`, the first `from` after its name
/// becomes `to`.
fn edit_var(xml: &str, name: &str, from: &str, to: &str) -> String {
    let at = xml
        .find(&format!("name=\"{name}\""))
        .unwrap_or_else(|| panic!("{name} not in the modelDescription"));
    let rel = xml[at..].find(from).expect("edit target after the name");
    format!("{}{to}{}", &xml[..at + rel], &xml[at + rel + from.len()..])
}

/// A copy of the stock controller with its modelDescription.xml made by
/// `edit`; the tool's output and exit code for it.
fn check_edited(edit: impl Fn(&str) -> String) -> (i32, String, PathBuf, tempfile::TempDir) {
    let src = stock("KiteController.fmu");
    let d = tempfile::tempdir().unwrap();
    let dst = d.path().join("Alt.fmu");
    let xml = model_description(&src);
    let new = edit(&xml);
    assert_ne!(new, xml, "the edit changed nothing");
    derive(&src, &dst, &[(&xml, &new)]);
    let (code, out, err) = kitesim(&["check", &format!("controller={}", dst.display())]);
    assert!(err.is_empty(), "{err}");
    (code, out, dst, d)
}

fn has_line(out: &str, line: &str) {
    assert!(out.lines().any(|l| l == line), "{line:?} not in\n{out}");
}

#[test]
fn the_stock_fmus_fill_their_roles() {
    let (c, p, f) = (
        stock("KiteController.fmu"),
        stock("KitePlant.fmu"),
        stock("OceanFlow.fmu"),
    );
    let args = [
        format!("controller={}", c.display()),
        format!("plant={}", p.display()),
        format!("flow={}", f.display()),
    ];
    let (code, out, err) = kitesim(&["check", &args[0], &args[1], &args[2]]);
    assert_eq!(code, 0, "{out}{err}");
    for (a, role) in args.iter().zip(["controller", "plant", "flow"]) {
        let path = a.split_once('=').unwrap().1;
        has_line(
            &out,
            &format!("ok: {role} {path}: can fill the role (0 warnings)"),
        );
    }
    assert_eq!(out.lines().count(), 3, "{out}");
    // One alone, against the standard FMUs of the FMU directory.
    let (code, out, _) = kitesim(&["check", &args[0]]);
    assert_eq!((code, out.lines().count()), (0, 1), "{out}");
}

#[test]
fn a_missing_output_cannot_fill_the_role() {
    let (code, out, dst, _d) =
        check_edited(|x| x.replace("name=\"ctrl.rudder\"", "name=\"ctrl.rudder_cmd\""));
    assert_eq!(code, 2, "{out}");
    has_line(&out, &format!("error: controller {}: `ctrl.rudder` missing: the contract's controller declares it as output Real [rad] (control-surface deflection)", dst.display()));
    assert!(!out.contains("ok:"), "{out}");
}

#[test]
fn a_local_command_is_explained() {
    let (code, out, dst, _d) = check_edited(|x| {
        edit_var(
            x,
            "ctrl.aileron",
            "causality=\"output\"",
            "causality=\"local\"",
        )
    });
    assert_eq!(code, 2, "{out}");
    has_line(&out, &format!("error: controller {}: `ctrl.aileron` is declared local; the plant needs it as an output", dst.display()));
}

#[test]
fn a_misnamed_input_gets_a_did_you_mean() {
    let (code, out, dst, _d) =
        check_edited(|x| x.replace("name=\"kite.roll\"", "name=\"kite.rol\""));
    assert_eq!(code, 2, "{out}");
    has_line(&out, &format!("error: controller {}: input `kite.rol` is fed by no other role; did you mean `kite.roll` (an output of the plant)?", dst.display()));
}

#[test]
fn a_wrong_unit_is_an_error_and_no_unit_a_warning() {
    let (code, out, dst, _d) =
        check_edited(|x| edit_var(x, "ctrl.aileron", "unit=\"rad\"", "unit=\"deg\""));
    assert_eq!(code, 2, "{out}");
    has_line(
        &out,
        &format!(
            "error: controller {}: `ctrl.aileron` has unit \"deg\"; the contract says \"rad\"",
            dst.display()
        ),
    );
    let (code, out, dst, _d) = check_edited(|x| {
        let x = edit_var(x, "ctrl.elevator", " unit=\"rad\"", "");
        edit_var(&x, "kite.yaw", " unit=\"rad\"", "")
    });
    assert_eq!(code, 0, "{out}");
    let p = dst.display();
    has_line(&out, &format!("warning: controller {p}: 2 Reals declare no unit (the contract's in brackets; FMI 2.0 does not require units and the master accepts them): `kite.yaw` [rad], `ctrl.elevator` [rad]"));
    has_line(
        &out,
        &format!("ok: controller {p}: can fill the role (1 warning)"),
    );
}

#[test]
fn commands_without_dependencies_warn_of_a_step_of_delay() {
    let (code, out, dst, _d) = check_edited(|x| {
        let deps = x
            .split("dependencies=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        x.replace(&format!("dependencies=\"{deps}\""), "dependencies=\"\"")
    });
    assert_eq!(code, 0, "{out}");
    let line = out.lines().find(|l| l.starts_with("warning:")).expect(&out);
    assert!(line.starts_with(&format!("warning: controller {}: `ctrl.aileron`, `ctrl.elevator`, `ctrl.rudder`, `ctrl.winch_speed` declare no dependency on any input (dependencies=\"\"): the master reads them before it sets this instant's inputs, so the plant gets them one communication step late; fix:", dst.display())), "{line}");
    assert!(
        line.contains("fmu-controller/src/vars.rs") && line.contains("pythonfmu"),
        "{line}"
    );
}

#[test]
fn unreadable_files_and_bad_arguments_are_one_line_errors() {
    let d = tempfile::tempdir().unwrap();
    let junk = d.path().join("junk.fmu");
    std::fs::write(&junk, b"not a zip").unwrap();
    let cases = [
        (
            format!("controller={}", junk.display()),
            "not a valid FMU zip",
        ),
        (
            format!("controller={}", d.path().join("none.fmu").display()),
            "none.fmu",
        ),
        (
            "pilot=x.fmu".to_string(),
            "no role \"pilot\" (roles: plant, flow, controller)",
        ),
        ("controller".to_string(), "expected ROLE=PATH"),
    ];
    for (arg, needle) in cases {
        let (code, out, err) = kitesim(&["check", &arg]);
        assert_eq!(code, 2, "{arg}: {out}{err}");
        let lines: Vec<&str> = err.lines().collect();
        assert_eq!(lines.len(), 1, "{err}");
        assert!(
            lines[0].starts_with("kitesim: ") && lines[0].contains(needle),
            "{err}"
        );
    }
}
