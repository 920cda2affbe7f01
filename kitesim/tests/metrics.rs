//! The metrics of a run (summary.json `metrics`) and `kitesim compare`, on
//! the packaged kite FMUs.

mod common;
use common::*;
use kitesim::metrics::NAMES;
use std::path::Path;

fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

fn kite_fmus() {
    for f in ["KitePlant.fmu", "OceanFlow.fmu", "KiteController.fmu"] {
        let p = fmu_dir().join(f);
        assert!(p.exists(), "{} missing: run `cargo xtask fmu`", p.display());
    }
}

#[test]
fn metrics_of_a_real_run_are_plausible_and_its_laps_are_the_stock_controllers() {
    kite_fmus();
    let d = tempfile::tempdir().unwrap();
    // Every step recorded: the controller's path.lap at every point.
    let (code, out, err) = kitesim(
        &[
            "run",
            "defaults",
            "--stop",
            "450",
            "--interval",
            "0.01",
            "--no-plots",
            "--out",
            "o",
        ],
        d.path(),
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("defaults: mean power "), "{out}");
    let s = summary(&d.path().join("o"));
    let m = s["metrics"].as_object().unwrap();
    assert_eq!(m.keys().collect::<Vec<_>>(), NAMES, "{m:?}");
    let get = |n: &str| {
        m[n].as_f64()
            .unwrap_or_else(|| panic!("{n} = {} is not a number", m[n]))
    };
    for n in NAMES {
        assert!(get(n).is_finite(), "{n}");
    }
    let laps = get("laps");
    assert!(
        laps >= 4.0 && laps == s["laps"].as_f64().unwrap(),
        "{laps} laps"
    );
    assert_eq!(get("mean_power_kw"), s["mean_power_kw"].as_f64().unwrap());
    assert_eq!(
        get("power_coefficient"),
        s["power_coefficient"].as_f64().unwrap()
    );
    let window = s["metrics_window"].as_str().unwrap();
    assert!(window.starts_with("complete laps 3..="), "{window}");
    // Plausible for the converged model in 1.43 m/s: ~20 kW, Cp ~1.3, the
    // path held within a few degrees, tension of tens of kN, the kite tens
    // of metres above the seabed (125 m of tether at 0.3 rad in 200 m of
    // water), the spooling back where it started after each lap.
    let within = |n: &str, lo: f64, hi: f64| {
        let v = get(n);
        assert!(v >= lo && v <= hi, "{n} = {v} not in [{lo}, {hi}]");
    };
    within("mean_power_kw", 5.0, 50.0);
    within("power_coefficient", 0.5, 2.5);
    within("rms_path_error_deg", 0.1, 5.0);
    within("max_path_error_deg", get("rms_path_error_deg"), 20.0);
    within("max_sideslip_deg", 0.5, 40.0);
    within("saturation_share", 0.0, 1.0);
    within("rms_surface_rate_deg_s", 0.01, 100.0);
    within("tension_max_kn", 5.0, 500.0);
    within("min_clearance_m", 5.0, 200.0);
    within("tether_length_drift_m_per_lap", -1.0, 1.0);

    // The plant-side laps are the stock controller's path.lap, to the step:
    // each lap starts and ends where path.lap rises.
    let (h, rows) = read_csv(&d.path().join("o/results.csv"));
    let col = |name: &str| h.iter().position(|c| c == name).unwrap();
    let (t, lap) = (col("time"), col("path.lap"));
    let rises: Vec<f64> = rows
        .windows(2)
        .filter(|w| w[1][lap].parse::<i64>().unwrap() > w[0][lap].parse::<i64>().unwrap())
        .map(|w| w[1][t].parse().unwrap())
        .collect();
    let details = s["lap_details"].as_array().unwrap();
    let bounds: Vec<f64> = details
        .iter()
        .map(|l| l["t_start"].as_f64().unwrap())
        .chain(details.last().map(|l| l["t_end"].as_f64().unwrap()))
        .collect();
    assert_eq!(bounds, rises, "lap boundaries against path.lap's rises");
    let last: i64 = rows.last().unwrap()[lap].parse().unwrap();
    assert_eq!(
        last as f64,
        laps + 1.0,
        "path.lap counts the launch lap too"
    );
}

#[test]
fn a_failed_run_says_so_first_and_has_null_metrics() {
    let (d, a, b) = coupled_pair();
    let sc = pair_scenario(d.path(), &a, &b, "");
    let (code, out, err) = kitesim(
        &[
            "run",
            sc.to_str().unwrap(),
            "--out",
            "o",
            "--stop",
            "1",
            "--set",
            "a.test.panic_at=0.5",
        ],
        d.path(),
    );
    assert_eq!(code, 1, "{err}");
    let first = out.lines().next().unwrap_or("");
    assert!(first.starts_with("FAILED at t = 0."), "{out}");
    assert!(!out.contains("mean power"), "{out}");
    assert!(err.contains("FAILED at t = 0."), "{err}");
    let s = summary(&d.path().join("o"));
    assert_eq!(s["status"], "error");
    let m = s["metrics"].as_object().unwrap();
    assert_eq!(m.keys().collect::<Vec<_>>(), NAMES);
    assert!(m.values().all(|v| v.is_null()), "{m:?}");
}

#[test]
fn compare_of_the_stock_controller_with_its_copy_gives_identical_metrics() {
    kite_fmus();
    let d = tempfile::tempdir().unwrap();
    let copy = d.path().join("Copy.fmu");
    std::fs::copy(fmu_dir().join("KiteController.fmu"), &copy).unwrap();
    let arg = format!("copy={}", copy.display());
    let (code, out, err) = kitesim(
        &[
            "compare",
            "defaults",
            "--controller",
            &arg,
            "--stop",
            "200",
            "--out",
            "c",
        ],
        d.path(),
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("| defaults | stock | completed |"), "{out}");
    let c = d.path().join("c");
    let (h, rows) = read_csv(&c.join("compare.csv"));
    let mut want = vec!["scenario", "controller", "status"];
    want.extend(NAMES);
    assert_eq!(h, want);
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0][..3], ["defaults", "stock", "completed"]);
    assert_eq!(rows[1][..3], ["defaults", "copy", "completed"]);
    // 200 s are two complete laps, none after skip_laps: the metrics are
    // over the whole run, which has no drift per lap.
    for (n, v) in NAMES.iter().zip(&rows[0][3..]) {
        let drift = *n == "tether_length_drift_m_per_lap";
        assert!(v.is_empty() == drift, "{n} = {v:?}");
    }
    assert_eq!(
        rows[0][3..],
        rows[1][3..],
        "the copy flies exactly as the stock"
    );
    assert!(c.join("compare.md").exists());
    for f in ["path", "lap_power", "tension"] {
        for ext in ["png", "svg"] {
            let p = c.join("defaults").join(format!("{f}.{ext}"));
            assert!(p.exists(), "{} missing", p.display());
        }
    }
    assert!(c.join("defaults/copy/results.csv").exists());
}

#[test]
fn bad_compare_arguments_are_one_line_errors() {
    kite_fmus();
    let d = tempfile::tempdir().unwrap();
    let ctrl = fmu_dir().join("KiteController.fmu");
    let good = format!("alt={}", ctrl.display());
    let stock = format!("stock={}", ctrl.display());
    let bad_fmu = format!("controller={}", ctrl.display());
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["--controller", &good], "name at least one scenario"),
        (
            vec!["defaults", "--controller", "alt"],
            "expected NAME=PATH",
        ),
        (
            vec!["defaults", "--controller", &stock],
            "stock: name given twice",
        ),
        (vec!["defaults", "--no-stock"], "nothing to compare"),
        (
            vec!["defaults", "--controller", "x=/nonexistent.fmu"],
            "is not a file",
        ),
        (
            vec!["nonesuch", "--controller", &good],
            "scenario \"nonesuch\"",
        ),
        (
            vec!["defaults", "--fmu", &bad_fmu],
            "--controller NAME=PATH",
        ),
        (
            vec!["defaults", "defaults", "--no-stock", "--controller", &good],
            "scenario defaults given twice",
        ),
    ];
    for (args, needle) in cases {
        let mut all = vec!["compare", "--out", "c", "--stop", "1"];
        all.extend(&args);
        let (code, _, err) = kitesim(&all, d.path());
        assert_eq!(code, 2, "{args:?}: {err}");
        let lines: Vec<&str> = err.lines().filter(|l| !l.is_empty()).collect();
        assert_eq!(lines.len(), 1, "{args:?}: {err:?}");
        assert!(
            lines[0].starts_with("kitesim: ") && lines[0].contains(needle),
            "{args:?}: {err:?} lacks {needle:?}"
        );
        assert!(!d.path().join("c").exists(), "{args:?} wrote output");
    }
}

#[test]
fn a_discarded_kite_run_says_stopped_first_and_has_null_metrics() {
    kite_fmus();
    let d = tempfile::tempdir().unwrap();
    // A figure-8 centred 0.02 rad above a seabed winch: the kite reaches
    // the seabed within seconds and the plant discards the step.
    let (code, out, err) = kitesim(
        &[
            "run",
            "defaults",
            "--stop",
            "100",
            "--no-plots",
            "--out",
            "o",
            "--set",
            "controller.path.mean_elevation=0.02",
        ],
        d.path(),
    );
    assert_eq!(code, 1, "{err}");
    let first = out.lines().next().unwrap_or("");
    assert!(
        first.starts_with("STOPPED at t = ") && first.contains("seabed"),
        "{out}"
    );
    assert!(!out.contains("mean power"), "{out}");
    let s = summary(&d.path().join("o"));
    assert_eq!(s["status"], "discarded");
    assert!(NAMES.iter().all(|n| s["metrics"][*n].is_null()), "{s}");
}

#[test]
fn a_controller_without_the_contract_path_is_warned_about_and_counts_no_laps() {
    kite_fmus();
    let d = tempfile::tempdir().unwrap();
    let ctrl = d.path().join("NoPath.fmu");
    derive(
        &fmu_dir().join("KiteController.fmu"),
        &ctrl,
        &[(r#"name="path.a""#, r#"name="path.width""#)],
    );
    let arg = format!("controller={}", ctrl.display());
    let (code, _, err) = kitesim(
        &[
            "run",
            "defaults",
            "--stop",
            "100",
            "--no-plots",
            "--out",
            "o",
            "--fmu",
            &arg,
        ],
        d.path(),
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("warning: defaults: the controller has no path.a"),
        "{err}"
    );
    let s = summary(&d.path().join("o"));
    assert_eq!(s["metrics"]["laps"], 0);
    assert!(s["metrics"]["rms_path_error_deg"].is_null());
    assert!(s["metrics"]["mean_power_kw"].as_f64().unwrap() > 0.0);
    assert!(s["metrics_window"]
        .as_str()
        .unwrap()
        .starts_with("whole run"));
}
