//! Hostile input to the command line: runs too long to finish, settings
//! that contradict each other, FMUs that point outside themselves, signals
//! during a run, a failed run into an earlier run's directory.

mod common;
use common::*;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn kitesim_in(args: &[&str], cwd: &Path, tmp: Option<&Path>) -> Command {
    let mut c = kitesim_command(args, cwd);
    if let Some(t) = tmp {
        c.env("TMPDIR", t);
    }
    c
}

/// The one line of `stderr`, which must start with "kitesim: ".
fn one_line(stderr: &str) -> String {
    let lines: Vec<&str> = stderr.lines().filter(|l| !l.is_empty()).collect();
    assert_eq!(lines.len(), 1, "expected one line, got {stderr:?}");
    assert!(lines[0].starts_with("kitesim: "), "{stderr:?}");
    lines[0].to_string()
}

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// The pair's scenario with `extra` keys at the top.
fn pair(extra_top: &str) -> (tempfile::TempDir, PathBuf) {
    let (d, a, b) = coupled_pair();
    let p = d.path().join("pair.toml");
    let text = format!(
        "description = \"pair\"\n{extra_top}\n[fmus]\na = \"{}\"\nb = \"{}\"\n",
        a.display(),
        b.display()
    );
    std::fs::write(&p, text).unwrap();
    (d, p)
}

#[test]
fn runs_beyond_the_limits_are_refused_before_they_start() {
    let (d, sc) = pair("stop_time = 5.0\nstep = 0.001\noutput_interval = 0.01");
    let s = sc.to_str().unwrap();
    let cases: [(&[&str], &str); 4] = [
        (&["--step", "1e-300"], "steps of 1e-300 s to t = 5 s"),
        (&["--stop", "1e300"], "steps of 0.001 s to t = 1e300 s"),
        (&["--max-steps", "4999"], "exceed the limit of 4999 steps"),
        (&["--max-rows", "500"], "501 rows of results.csv"),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["run", s, "--out", "o", "--no-plots"];
        args.extend(extra);
        let t0 = Instant::now();
        let (code, _, err) = kitesim(&args, d.path());
        assert_eq!(code, 2, "{extra:?}: {err}");
        let line = one_line(&err);
        assert!(
            line.contains(needle) && line.contains("--max-steps N, --max-rows N"),
            "{extra:?}: {line}"
        );
        assert!(t0.elapsed() < Duration::from_secs(10), "{extra:?} ran");
        assert!(!d.path().join("o").exists(), "{extra:?} wrote output");
    }
    // The flags raise the limits.
    let (code, _, err) = kitesim(
        &[
            "run",
            s,
            "--out",
            "o",
            "--no-plots",
            "--max-steps",
            "5000",
            "--max-rows",
            "501",
        ],
        d.path(),
    );
    assert_eq!(code, 0, "{err}");
    // A scenario file's own stop and step are bounded alike.
    let (d, sc) = pair("stop_time = 1e9\nstep = 1e-9");
    let (code, _, err) = kitesim(&["run", sc.to_str().unwrap(), "--no-plots"], d.path());
    assert_eq!(code, 2);
    assert!(one_line(&err).contains("1e18 steps"), "{err}");
}

#[test]
fn contradictory_times_are_one_line_errors() {
    let (d, sc) = pair("stop_time = 5.0\nstep = 0.01\noutput_interval = 0.1");
    let s = sc.to_str().unwrap();
    let cases: [(&[&str], &str); 7] = [
        (
            &["--stop", "1", "--step", "5"],
            "step 5 s is longer than the run (stop time 1 s)",
        ),
        (
            &["--stop", "-1"],
            "kitesim: --stop must be a positive finite number of seconds, got -1",
        ),
        (
            &["--step", "0"],
            "kitesim: --step must be a positive finite number of seconds, got 0",
        ),
        (
            &["--interval", "nan"],
            "kitesim: --interval must be a positive finite number of seconds, got nan",
        ),
        (
            &["--max-steps", "0"],
            "kitesim: --max-steps must be a whole number of at least 1, got 0",
        ),
        (
            &["--interval", "0.015"],
            "output interval 0.015 s is not a multiple of the step 0.01 s",
        ),
        (
            &["--interval", "0.005"],
            "output interval 0.005 s is not a multiple of the step 0.01 s",
        ),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["run", s, "--out", "o", "--no-plots"];
        args.extend(extra);
        let (code, _, err) = kitesim(&args, d.path());
        assert_eq!(code, 2, "{extra:?}: {err}");
        assert!(one_line(&err).contains(needle), "{extra:?}: {err}");
        assert!(!d.path().join("o").exists());
    }
}

#[test]
fn a_model_identifier_that_is_a_path_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let evil = d.path().join("evil.fmu");
    derive(
        &msd(),
        &evil,
        &[(
            r#"modelIdentifier="MassSpringDamper""#,
            r#"modelIdentifier="/abs/path/MassSpringDamper""#,
        )],
    );
    let text = format!(
        "description = \"x\"\nstop_time = 1.0\n[fmus]\na = \"{}\"\n",
        evil.display()
    );
    std::fs::write(d.path().join("s.toml"), text).unwrap();
    let (code, _, err) = kitesim(&["run", "s.toml", "--out", "o"], d.path());
    assert_eq!(code, 2);
    let line = one_line(&err);
    assert!(
        line.contains(r#"modelIdentifier "/abs/path/MassSpringDamper" is not a C identifier"#),
        "{line}"
    );
}

#[test]
fn a_failed_run_leaves_only_its_own_status_in_an_earlier_runs_directory() {
    let (d, sc) = pair("stop_time = 1.0\nstep = 0.001\noutput_interval = 0.01");
    let s = sc.to_str().unwrap();
    let out = d.path().join("res");
    let (code, _, err) = kitesim(&["run", s, "--out", "res"], d.path());
    assert_eq!(code, 0, "{err}");
    assert!(out.join("results.csv").exists());
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    // Bad input, then a failure in the middle of the run.
    for (extra, status) in [
        (&["--set", "a.k=soft"][..], "failed"),
        (&["--set", "a.test.panic_at=0.5"][..], "error"),
    ] {
        let mut args = vec!["run", s, "--out", "res"];
        args.extend(extra);
        let (code, stdout, err) = kitesim(&args, d.path());
        assert_ne!(code, 0);
        let sum = summary(&out);
        assert_eq!(sum["status"], status, "{extra:?}");
        let mut left: Vec<String> = std::fs::read_dir(&out)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        left.sort();
        if status == "failed" {
            let line = one_line(&err);
            assert!(sum["message"].as_str().unwrap().contains("a.k"), "{sum}");
            assert!(line.contains("\"soft\" is not a Real"), "{line}");
            assert_eq!(left, ["notes.txt", "summary.json"]);
        } else {
            // Reported on stderr as well as stdout, results so far kept.
            assert!(stdout.contains("FAILED at t = 0."), "{stdout}");
            assert!(
                err.contains("kitesim: pair: ") && err.contains("FAILED at t = 0."),
                "{err}"
            );
            let (_, rows) = read_csv(&out.join("results.csv"));
            assert!(
                rows.len() < 52,
                "{} rows: not the earlier run's",
                rows.len()
            );
        }
        assert!(left.iter().all(|n| !n.ends_with(".partial")), "{left:?}");
    }
}

/// Start a long run of the pair with its temporary files in `tmp`, and
/// wait until its FMUs are unpacked there.
fn start_long_run(dir: &Path, sc: &Path, tmp: &Path) -> Child {
    let child = kitesim_in(
        &[
            "run",
            sc.to_str().unwrap(),
            "--out",
            "long",
            "--stop",
            "10000",
            "--interval",
            "1",
        ],
        dir,
        Some(tmp),
    )
    .stdout(Stdio::null())
    .stderr(Stdio::null())
    .spawn()
    .unwrap();
    let t0 = Instant::now();
    while unpacked(tmp).len() < 2 {
        assert!(t0.elapsed() < Duration::from_secs(20), "FMUs not unpacked");
        std::thread::sleep(Duration::from_millis(20));
    }
    // Into the stepping loop.
    std::thread::sleep(Duration::from_millis(300));
    child
}

fn unpacked(tmp: &Path) -> Vec<PathBuf> {
    std::fs::read_dir(tmp)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| {
            e.file_name()
                .to_string_lossy()
                .starts_with("fmi-master-fmu-")
        })
        .map(|e| e.path())
        .collect()
}

#[test]
fn sigterm_and_sigint_stop_the_run_and_remove_the_unpacked_fmus() {
    // 10^7 steps of the pair: about 20 s if not stopped.
    let (d, sc) = pair("stop_time = 1.0\nstep = 0.001");
    for (sig, code) in [("TERM", 143), ("INT", 130)] {
        let tmp = tempfile::tempdir().unwrap();
        let mut child = start_long_run(d.path(), &sc, tmp.path());
        let t0 = Instant::now();
        let kill = Command::new("kill")
            .args([format!("-{sig}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(kill.success());
        let status = child.wait().unwrap();
        assert!(
            t0.elapsed() < Duration::from_secs(10),
            "SIG{sig}: slow stop"
        );
        assert_eq!(status.code(), Some(code), "SIG{sig}: {status:?}");
        assert_eq!(unpacked(tmp.path()), Vec::<PathBuf>::new(), "SIG{sig}");
        let out = d.path().join("long");
        let sum = summary(&out);
        assert_eq!(sum["status"], "interrupted", "SIG{sig}");
        let end = sum["end_time"].as_f64().unwrap();
        assert!(end > 0.0 && end < 10000.0, "SIG{sig}: end {end}");
        assert!(
            out.join("results.csv").exists(),
            "SIG{sig}: no partial results"
        );
    }
}

#[test]
fn a_missing_surface_file_names_the_scenario_line_and_no_line_of_its_own() {
    let plant = fmu_dir().join("KitePlant.fmu");
    assert!(
        plant.exists(),
        "{} missing: package fmu-kite",
        plant.display()
    );
    let d = tempfile::tempdir().unwrap();
    let text = "description = \"x\"\nstop_time = 1.0\n[parameters.plant]\n\
                \"vehicle.surface_file\" = \"/nonexistent/surfaces.csv\"\n";
    std::fs::write(d.path().join("s.toml"), text).unwrap();
    let (code, _, err) = kitesim(&["run", "s.toml", "--out", "o"], d.path());
    assert_eq!(code, 2);
    let line = one_line(&err);
    assert!(
        line.contains("/nonexistent/surfaces.csv: cannot read")
            && line.contains("plant.vehicle.surface_file is set at s.toml:4"),
        "{line}"
    );
    assert!(!line.contains(":0:"), "{line}");
}

/// Every file a run of the kite writes is one that the next run into the
/// same directory removes first ([`kitesim::run::outputs`]).
#[test]
fn every_file_a_run_writes_is_known() {
    let d = tempfile::tempdir().unwrap();
    let (code, _, err) = kitesim(
        &["run", "defaults", "--stop", "200", "--out", "o"],
        d.path(),
    );
    assert_eq!(code, 0, "{err}");
    let known = kitesim::run::outputs();
    let mut n = 0;
    for e in std::fs::read_dir(d.path().join("o")).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(known.contains(&name), "{name} is not in run::outputs()");
        n += 1;
    }
    assert_eq!(n, known.len(), "a file of run::outputs() was not written");
}
