//! The command line: bad input is one line naming the problem, a non-zero
//! exit code, and nothing written that looks complete.

mod common;
use common::*;

fn assert_one_line_error(stderr: &str, needle: &str) {
    let lines: Vec<&str> = stderr.lines().filter(|l| !l.is_empty()).collect();
    assert_eq!(lines.len(), 1, "expected one line, got {stderr:?}");
    assert!(
        lines[0].starts_with("kitesim: ") && lines[0].contains(needle),
        "{stderr:?} lacks {needle:?}"
    );
}

#[test]
fn bad_input_is_a_one_line_error_and_writes_nothing() {
    let (d, a, b) = coupled_pair();
    let dir = d.path();
    let sc = pair_scenario(dir, &a, &b, "");
    let s = sc.to_str().unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec!["--set".into(), "a.nonexistent=1".into()],
            "a.nonexistent: MassSpringDamper has no variable of that name",
        ),
        (
            vec!["--set".into(), "a.k=soft".into()],
            "a.k: \"soft\" is not a Real",
        ),
        (
            vec!["--set".into(), "a.x_A=1".into()],
            "a.x_A: is not a parameter",
        ),
        (
            vec![
                "--fmu".into(),
                format!("a={}", dir.join("missing.fmu").display()),
            ],
            "missing.fmu does not exist",
        ),
        (
            vec!["--fmu".into(), "nobody=x.fmu".into()],
            "no role \"nobody\"",
        ),
    ];
    for (extra, needle) in cases {
        let out = dir.join("out-bad");
        let mut args = vec!["run", s, "--out", out.to_str().unwrap()];
        args.extend(extra.iter().map(|x| x.as_str()));
        let (code, _, err) = kitesim(&args, dir);
        assert_ne!(code, 0);
        assert_one_line_error(&err, needle);
        assert!(!out.exists(), "{needle}: output written");
    }
    // A corrupt FMU.
    let corrupt = dir.join("corrupt.fmu");
    std::fs::write(&corrupt, b"not a zip").unwrap();
    let (code, _, err) = kitesim(
        &[
            "run",
            s,
            "--fmu",
            &format!("a={}", corrupt.display()),
            "--out",
            "o",
        ],
        dir,
    );
    assert_ne!(code, 0);
    assert_one_line_error(&err, "corrupt.fmu: not a valid FMU zip");
}

#[test]
fn scenario_file_errors_name_file_and_line() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("s.toml");
    std::fs::write(
        &p,
        "description = \"x\"\nstop_time = 10.0\nstepsize = 0.1\n",
    )
    .unwrap();
    let (code, _, err) = kitesim(&["run", p.to_str().unwrap()], d.path());
    assert_ne!(code, 0);
    assert_one_line_error(&err, "s.toml:3: unknown field `stepsize`");
    std::fs::write(&p, "description = \"x\"\nstop_time = true\n").unwrap();
    let (code, _, err) = kitesim(&["run", p.to_str().unwrap()], d.path());
    assert_ne!(code, 0);
    assert_one_line_error(&err, "s.toml:2:");
}

#[test]
fn unconnected_inputs_are_named() {
    let (d, a, _b) = coupled_pair();
    let text = format!(
        "description = \"x\"\nstop_time = 1.0\n[fmus]\na = \"{}\"\n",
        a.display()
    );
    let p = d.path().join("alone.toml");
    std::fs::write(&p, text).unwrap();
    let (code, _, err) = kitesim(&["run", p.to_str().unwrap(), "--out", "o"], d.path());
    assert_ne!(code, 0);
    assert_one_line_error(&err, "input `x_B` of a is not connected");
    assert!(!d.path().join("o").exists());
}

#[test]
fn run_writes_results_summary_plots_and_ssp() {
    let (d, a, b) = coupled_pair();
    let sc = pair_scenario(d.path(), &a, &b, "[parameters.b]\nx0 = -0.5\n");
    let (code, out, err) = kitesim(
        &["run", sc.to_str().unwrap(), "--out", "res", "--stop", "1"],
        d.path(),
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("results in res"), "{out}");
    assert!(err.is_empty(), "quiet when piped: {err:?}");
    let res = d.path().join("res");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(res.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["status"], "completed");
    assert_eq!(summary["end_time"], 1.0);
    assert_eq!(summary["parameters"]["b"]["x0"], -0.5);
    for key in [
        "mean_power_kw",
        "mean_flow_mps",
        "laps",
        "lap_mean_power_kw",
    ] {
        assert!(summary.get(key).is_some(), "summary lacks {key}");
    }
    let (h, rows) = read_csv(&res.join("results.csv"));
    assert_eq!(h[0], "time");
    assert!(h.contains(&"x_A".to_string()) && h.contains(&"tag_B".to_string()));
    assert_eq!(rows.len(), 101, "rows every 0.01 s over 1 s");
    assert!(res.join("system.ssp").exists());
    let leftovers: Vec<_> = std::fs::read_dir(&res)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".partial"))
        .collect();
    assert!(leftovers.is_empty());
}

/// `--no-results`: the same summary (but timing) with no results.csv and
/// no figures; a results.csv of an earlier run into the directory goes.
#[test]
fn no_results_writes_the_summary_only() {
    let (d, a, b) = coupled_pair();
    let sc = pair_scenario(d.path(), &a, &b, "[parameters.b]\nx0 = -0.5\n");
    let sc = sc.to_str().unwrap();
    let summary = |dir: &str| {
        let text = std::fs::read_to_string(d.path().join(dir).join("summary.json")).unwrap();
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        v.as_object_mut().unwrap().remove("timing");
        v
    };
    let (code, _, err) = kitesim(&["run", sc, "--out", "full", "--stop", "1"], d.path());
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = kitesim(
        &["run", sc, "--out", "full", "--stop", "1", "--no-results"],
        d.path(),
    );
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = kitesim(
        &["run", sc, "--out", "bare", "--stop", "1", "--no-results"],
        d.path(),
    );
    assert_eq!(code, 0, "{err}");
    for dir in ["full", "bare"] {
        let mut names: Vec<String> = std::fs::read_dir(d.path().join(dir))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names, ["log.txt", "summary.json", "system.ssp"], "{dir}");
    }
    let (code, _, err) = kitesim(
        &["run", sc, "--out", "with", "--stop", "1", "--no-plots"],
        d.path(),
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(summary("bare"), summary("with"));
    assert_eq!(summary("bare")["status"], "completed");
}

#[test]
fn fmu_replaces_a_role() {
    let (d, a, b) = coupled_pair();
    let sc = pair_scenario(d.path(), &a, &b, "");
    let own = d.path().join("own.fmu");
    std::fs::copy(&a, &own).unwrap();
    let arg = format!("a={}", own.display());
    let (code, _, err) = kitesim(
        &[
            "run",
            sc.to_str().unwrap(),
            "--fmu",
            &arg,
            "--out",
            "r",
            "--stop",
            "0.1",
            "--no-plots",
        ],
        d.path(),
    );
    assert_eq!(code, 0, "{err}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.path().join("r/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["fmus"]["a"]["path"], own.display().to_string());
}

#[test]
fn list_shows_every_standard_scenario() {
    let d = tempfile::tempdir().unwrap();
    let (code, out, _) = kitesim(&["list"], d.path());
    assert_eq!(code, 0);
    for name in [
        "defaults",
        "msr-50",
        "msr-125",
        "msr-200",
        "adcp-50",
        "adcp-125",
        "adcp-200",
        "const-msr-125",
        "const-adcp-125",
    ] {
        assert!(
            out.lines()
                .any(|l| l.split_whitespace().next() == Some(name) && !l.contains("invalid")),
            "{name} missing in {out}"
        );
    }
}

#[test]
fn plots_are_png_and_svg_with_text() {
    let d = tempfile::tempdir().unwrap();
    let lines = vec![
        ("a".to_string(), vec![(0.0, 1.0), (1.0, 2.0)]),
        ("b".to_string(), vec![(0.0, 2.0), (1.0, 0.5)]),
    ];
    let c = kitesim::chart::Chart {
        title: "Test chart",
        x_label: "time (s)",
        y_label: "y",
        lines: &lines,
        markers: false,
        equal_axes: false,
    };
    kitesim::chart::chart(d.path(), "t", &c).unwrap();
    let png = std::fs::read(d.path().join("t.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let svg = std::fs::read_to_string(d.path().join("t.svg")).unwrap();
    assert!(svg.contains("Test chart") && svg.contains("time (s)"));
}
