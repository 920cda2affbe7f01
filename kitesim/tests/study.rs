//! `kitesim study`: study files and their errors, the expansion and its
//! plan (study.json, the protocol a Dask client runs from), resume after
//! a killed process, and the plan's commands reproducing the runs.
//! Short runs (stop = 20 s) of the standard FMUs (`cargo xtask fmu`).

mod common;
use common::{fmu_dir, kitesim};
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// `kitesim study P --out OUT EXTRA...` in `cwd`.
fn kitesim_study(p: &Path, out: &Path, extra: &[&str], cwd: &Path) -> (i32, String, String) {
    let mut args = vec!["study", p.to_str().unwrap(), "--out", out.to_str().unwrap()];
    args.extend(extra);
    kitesim(&args, cwd)
}

/// A study file in a fresh directory (under target/, removed at the end).
fn study(text: &str) -> (tempfile::TempDir, PathBuf) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/test-study");
    std::fs::create_dir_all(&root).unwrap();
    let d = tempfile::tempdir_in(root).unwrap();
    let p = d.path().join("study.toml");
    std::fs::write(&p, text).unwrap();
    (d, p)
}

/// A run's `kitesim` arguments in study.json.
fn argv(run: &serde_json::Value) -> Vec<&str> {
    let args = run["argv"].as_array().unwrap();
    args.iter().map(|a| a.as_str().unwrap()).collect()
}

fn plan(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("study.json")).unwrap()).unwrap()
}

#[test]
fn errors_name_the_study_file_and_line_before_any_run() {
    let cases = [
        ("scenario = \"defaults\"\nstop = 20\nstops = 3\n", "study.toml:3: unknown field `stops`"),
        (
            "scenario = \"defaults\"\n[grid]\n\"controller.path.nonexistent\" = [1.0, 2.0]\n",
            "study.toml:3: controller.path.nonexistent: KiteController has no variable of that name",
        ),
        (
            "scenario = \"defaults\"\n[set]\n\"plant.tether.links\" = 2.5\n",
            "study.toml:3: plant.tether.links: expected an Integer value, found float",
        ),
        (
            "scenario = \"defaults\"\n\n[[linked]]\n\"plant.tether.links\" = [5, 30]\n",
            "study.toml:4: plant.tether.links = 30: above the declared max 27 of KitePlant",
        ),
        (
            "scenario = \"defaults\"\n[random]\nn = 4\nseed = 1\n\"flow.turbulence.intensity\" = [-0.1, 0.2]\n",
            "study.toml:5: flow.turbulence.intensity = -0.1: below the declared min 0 of OceanFlow",
        ),
        (
            "scenario = \"defaults\"\n[bind]\nlength = [\"plant.tether.initial_length\", \"controller.spool.mean_lenght\"]\n[grid]\nlength = [100, 150]\n",
            "study.toml:5: controller.spool.mean_lenght: KiteController has no variable of that name",
        ),
        (
            "scenario = \"defaults\"\n[set]\n\"nobody.x\" = 1\n",
            "study.toml:3: no FMU has the role \"nobody\"",
        ),
        (
            "scenario = \"defaults\"\nseeds = [1, 2]\n[set]\n\"flow.turbulence.seed\" = 3\n",
            "study.toml:4: flow.turbulence.seed is set by seeds",
        ),
        ("scenarios = [\"defaults\", \"nope\"]\n", "study.toml:1: scenario \"nope\": no such file"),
    ];
    for (text, needle) in cases {
        let (d, p) = study(text);
        let out = d.path().join("out");
        let (code, _, err) = kitesim_study(&p, &out, &[], d.path());
        assert_eq!(code, 2, "{text}: {err}");
        assert!(
            err.lines().count() == 1 && err.contains(needle),
            "{text}: {err:?} lacks {needle:?}"
        );
        assert!(!out.join("runs.csv").exists() && !out.join("study.json").exists());
    }
}

#[test]
fn expansion_counts_and_the_plan_follow_the_protocol() {
    let (d, p) = study("");
    let alt = d.path().join("Alt.fmu");
    std::fs::copy(fmu_dir().join("KiteController.fmu"), &alt).unwrap();
    std::fs::write(
        &p,
        r#"scenarios = ["msr-125", "const-msr-125"]
stop = 20
seeds = [1, 2, 3]
controllers = { stock = "", alt = "Alt.fmu" }
[bind]
tether_length = ["plant.tether.initial_length", "controller.spool.mean_length"]
[set]
"controller.path.mean_azimuth" = 0.0
[grid]
"controller.path.mean_elevation" = [-0.25, -0.3]
"controller.path.a" = [0.7, 0.8, 0.9]
[[linked]]
tether_length = [100, 150]
"plant.init.speed" = [8.0, 8.5]
[random]
n = 4
seed = 7
"controller.path.b" = [1.2, 2.0]
"#,
    )
    .unwrap();
    let out = d.path().join("out");
    let (code, stdout, err) = kitesim_study(&p, &out, &["--plan"], d.path());
    assert_eq!(code, 0, "{err}");
    // scenarios x controllers x seeds x grid x linked x random
    let n = 2 * 2 * 3 * (2 * 3) * 2 * 4;
    assert!(stdout.contains(&format!("{n} runs (0 done)")), "{stdout}");
    let planned = plan(&out);
    let varied = [
        "controller.path.mean_elevation",
        "controller.path.a",
        "tether_length",
        "plant.init.speed",
        "controller.path.b",
    ];
    assert_eq!(planned["varied"], serde_json::json!(varied));
    let mut columns = vec!["run_id", "scenario", "controller", "seed"];
    columns.extend(varied);
    columns.push("status");
    columns.extend(kitesim::metrics::NAMES);
    assert_eq!(planned["columns"], serde_json::json!(columns));
    assert_eq!(
        planned["study_file"],
        p.canonicalize().unwrap().display().to_string()
    );
    let runs = planned["runs"].as_array().unwrap();
    assert_eq!(runs.len(), n);
    let ids: Vec<&str> = runs.iter().map(|r| r["run_id"].as_str().unwrap()).collect();
    let mut sorted = ids.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted, ids, "run_ids sorted and unique");
    let by_id: HashMap<&str, &serde_json::Value> = runs
        .iter()
        .map(|r| (r["run_id"].as_str().unwrap(), r))
        .collect();
    let mut random_values = std::collections::BTreeSet::new();
    for r in runs {
        let mut keys: Vec<&str> = r.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        keys.sort();
        assert_eq!(
            keys,
            [
                "argv",
                "controller",
                "files",
                "needs",
                "run_id",
                "scenario",
                "seed",
                "values"
            ]
        );
        let id = r["run_id"].as_str().unwrap();
        assert!(
            id.len() == 16 && id.chars().all(|c| c.is_ascii_hexdigit()),
            "{id}"
        );
        let files = r["files"].as_object().unwrap();
        for (k, v) in files {
            assert!(k.starts_with("scenarios/") || k.starts_with("fmu/"), "{k}");
            assert!(
                Path::new(v.as_str().unwrap()).is_absolute()
                    && Path::new(v.as_str().unwrap()).is_file()
            );
        }
        let argv = argv(r);
        assert_eq!(
            argv[..6],
            [
                "run",
                &format!("scenarios/{}.toml", r["scenario"].as_str().unwrap()),
                "--scenarios",
                "scenarios",
                "--fmu-dir",
                "fmu"
            ]
        );
        assert_eq!(argv[argv.len() - 3..], ["--stop", "20", "--no-plots"]);
        let seed = r["seed"].as_i64().unwrap();
        assert!(argv.contains(&format!("flow.turbulence.seed={seed}").as_str()));
        let length = &r["values"]["tether_length"];
        assert!(argv.contains(&format!("plant.tether.initial_length={length}").as_str()));
        assert!(argv.contains(&format!("controller.spool.mean_length={length}").as_str()));
        if r["controller"] == "alt" {
            assert!(files.contains_key("fmu/alt/Alt.fmu"));
            assert!(argv
                .windows(2)
                .any(|w| w == ["--fmu", "controller=fmu/alt/Alt.fmu"]));
        } else {
            assert!(files.contains_key("fmu/KiteController.fmu"));
        }
        random_values.insert(r["values"]["controller.path.b"].as_f64().unwrap().to_bits());
        // Every constant-flow run flies after its turbulent partner: the
        // run of msr-125 with the same controller, seed and values.
        if r["scenario"] == "const-msr-125" {
            assert!(files.contains_key("scenarios/msr-125.toml"));
            let needs = &r["needs"];
            assert_eq!(needs["set"], "flow.profile.constant_speed");
            assert_eq!(needs["from"], "mean_flow_mps");
            let partner = by_id[needs["run_id"].as_str().unwrap()];
            assert_eq!(partner["scenario"], "msr-125");
            for k in ["controller", "seed", "values"] {
                assert_eq!(partner[k], r[k]);
            }
        } else {
            assert!(r["needs"].is_null());
        }
    }
    assert_eq!(random_values.len(), 4, "four Latin-hypercube samples");
    // The plan runs nothing; planned again, the ids are the same.
    assert_eq!(std::fs::read_dir(out.join("runs")).unwrap().count(), 0);
    assert!(!out.join("runs.csv").exists());
    let out2 = d.path().join("out2");
    kitesim_study(&p, &out2, &["--plan"], d.path());
    assert_eq!(plan(&out2)["runs"], plan(&out)["runs"]);
}

/// A study's lines of study.log: (event, run_id).
fn log(out: &Path) -> Vec<(String, String)> {
    std::fs::read_to_string(out.join("study.log"))
        .unwrap_or_default()
        .lines()
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            Some((w.next()?.to_string(), w.next()?.to_string()))
        })
        .collect()
}

const RESUME: &str = r#"scenario = "defaults"
stop = 20
seeds = [1, 2, 3, 4]
[grid]
"controller.path.mean_elevation" = [0.25, 0.3, 0.35]
"plant.tether.initial_length" = [100, 125]
"#;

fn run_study(p: &Path, out: &Path, threads: &str) {
    let (code, _, err) = kitesim_study(p, out, &["--threads", threads], p.parent().unwrap());
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_killed_study_resumes_with_no_run_lost_or_run_twice() {
    let (d, p) = study(RESUME);
    let n = 4 * 3 * 2;
    let out = d.path().join("out");
    // The killed process leaves its unpacked FMUs: here, not in /tmp.
    let tmp = d.path().join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_kitesim"))
        .args([
            "study",
            p.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--threads",
            "1",
        ])
        .env("KITE_FMU_DIR", fmu_dir())
        .env("TMPDIR", &tmp)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    while log(&out).iter().filter(|(e, _)| e == "end").count() < 3 {
        assert!(t0.elapsed().as_secs() < 120, "the study did not get going");
        assert!(
            child.try_wait().unwrap().is_none(),
            "the study ended before it was killed"
        );
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let before = log(&out);
    let ended: Vec<&String> = before
        .iter()
        .filter(|(e, _)| e == "end")
        .map(|x| &x.1)
        .collect();
    assert!(
        ended.len() < n,
        "every run ended before the kill: nothing to resume"
    );
    run_study(&p, &out, "2");
    let after = &log(&out)[before.len()..];
    for (e, id) in after {
        assert!(!(e == "start" && ended.contains(&id)), "{id} ran twice");
    }
    let mut ends: BTreeMap<String, usize> = BTreeMap::new();
    for (e, id) in log(&out) {
        if e == "end" {
            *ends.entry(id).or_default() += 1;
        }
    }
    assert!(ends.values().all(|&k| k == 1), "{ends:?}");
    let csv = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    assert_eq!(csv.lines().count(), n + 1);
    assert_eq!(csv.matches(",completed,").count(), n, "{csv}");
    // The same command again runs nothing.
    let lines = log(&out).len();
    run_study(&p, &out, "2");
    assert_eq!(log(&out).len(), lines);
    // As a clean run in one go.
    let clean = d.path().join("clean");
    run_study(&p, &clean, "1");
    assert_eq!(
        std::fs::read_to_string(clean.join("runs.csv")).unwrap(),
        csv
    );
    for fig in [
        "mean_power_kw-vs-plant.tether.initial_length",
        "power_coefficient-vs-controller.path.mean_elevation",
        "laps-map-controller.path.mean_elevation-plant.tether.initial_length",
    ] {
        for ext in ["png", "svg"] {
            assert!(
                out.join(format!("figures/{fig}.{ext}")).is_file(),
                "{fig}.{ext}"
            );
        }
    }
}

#[cfg(unix)]
#[test]
fn ctrl_c_stops_cleanly_and_the_rerun_completes() {
    // Runs of 100 s (about 0.1 s each): the signal comes mid-run.
    let (d, p) = study("scenario = \"defaults\"\nstop = 100\nseeds = [1, 2, 3, 4]\n");
    let out = d.path().join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_kitesim"))
        .args([
            "study",
            p.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--threads",
            "2",
        ])
        .env("KITE_FMU_DIR", fmu_dir())
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    while log(&out).is_empty() {
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    std::thread::sleep(std::time::Duration::from_millis(30));
    Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert_eq!(child.wait().unwrap().code(), Some(130));
    let csv = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    assert!(csv.contains(",interrupted,"), "{csv}");
    assert!(
        !csv.contains(",completed,") || csv.contains(",missing,"),
        "{csv}"
    );
    run_study(&p, &out, "2");
    let csv = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    assert_eq!(csv.matches(",completed,").count(), 4, "{csv}");
    // Every run completed once: the interrupted ones ran again.
    let text = std::fs::read_to_string(out.join("study.log")).unwrap();
    let mut completed: BTreeMap<&str, usize> = BTreeMap::new();
    for l in text
        .lines()
        .filter(|l| l.starts_with("end ") && l.ends_with(" completed"))
    {
        *completed
            .entry(l.split_whitespace().nth(1).unwrap())
            .or_default() += 1;
    }
    assert_eq!(completed.len(), 4, "{text}");
    assert!(completed.values().all(|&k| k == 1), "{text}");
    assert!(text.contains(" interrupted\n"), "{text}");
}

/// What a Dask worker does with a run of study.json: its files under a
/// fresh directory, `kitesim ARGV --out out` there.
fn run_as_worker(run: &serde_json::Value, extra: &[String]) -> serde_json::Value {
    let (d, _) = study("");
    for (k, v) in run["files"].as_object().unwrap() {
        let dst = d.path().join(k);
        std::fs::create_dir_all(dst.parent().unwrap()).unwrap();
        std::fs::copy(v.as_str().unwrap(), dst).unwrap();
    }
    let mut argv: Vec<String> = run["argv"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a.as_str().unwrap().to_string())
        .collect();
    argv.extend(extra.iter().cloned());
    argv.extend(["--out".into(), "out".into()]);
    let args: Vec<&str> = argv.iter().map(|a| a.as_str()).collect();
    let o = Command::new(env!("CARGO_BIN_EXE_kitesim"))
        .args(&args)
        .current_dir(d.path())
        .env_remove("KITE_FMU_DIR")
        .env_remove("KITESIM_SCENARIOS")
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_str(&std::fs::read_to_string(d.path().join("out/summary.json")).unwrap())
        .unwrap()
}

#[test]
fn the_plans_commands_reproduce_the_runs() {
    let (d, p) = study("scenarios = [\"msr-125\", \"const-msr-125\"]\nstop = 20\nseeds = [5]\n[grid]\n\"controller.path.a\" = [0.8]\n");
    let out = d.path().join("out");
    run_study(&p, &out, "2");
    let plan = plan(&out);
    let summary = |id: &str| -> serde_json::Value {
        serde_json::from_str(
            &std::fs::read_to_string(out.join("runs").join(id).join("summary.json")).unwrap(),
        )
        .unwrap()
    };
    for r in plan["runs"].as_array().unwrap() {
        let mine = summary(r["run_id"].as_str().unwrap());
        let dir = out.join("runs").join(r["run_id"].as_str().unwrap());
        assert!(
            !dir.join("results.csv").exists(),
            "results.csv only with --keep-results"
        );
        let extra = match r["needs"].as_object() {
            None => vec![],
            Some(n) => {
                let partner = summary(n["run_id"].as_str().unwrap());
                let v = partner[n["from"].as_str().unwrap()].as_f64().unwrap();
                vec![
                    "--set".into(),
                    format!("{}={v}", n["set"].as_str().unwrap()),
                ]
            }
        };
        let theirs = run_as_worker(r, &extra);
        for k in [
            "status",
            "mean_power_kw",
            "mean_flow_mps",
            "power_coefficient",
            "laps",
            "parameters",
            "end_time",
        ] {
            assert_eq!(mine[k], theirs[k], "{k} of {}", r["run_id"]);
        }
    }
    let ratios = std::fs::read_to_string(out.join("ratios.csv")).unwrap();
    assert_eq!(ratios.lines().count(), 2, "{ratios}");
    assert!(ratios.starts_with("turbulent_run_id,constant_run_id,turbulent,constant,controller,seed,controller.path.a,turbulent_mean_power_kw,constant_mean_power_kw,ratio\n"), "{ratios}");
    assert!(out.join("ratios_summary.csv").is_file());
    assert!(out
        .join("figures/mean_power_kw-vs-controller.path.a.png")
        .is_file());
}

#[test]
fn a_constant_flow_run_whose_partner_failed_fails_naming_it() {
    let (d, p) = study("scenarios = [\"msr-125\", \"const-msr-125\"]\nstop = 20\nseeds = [1]\n");
    let out = d.path().join("out");
    let args = [
        "study",
        p.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--keep-results",
    ];
    let (code, _, err) = kitesim(&args, d.path());
    assert_eq!(code, 0, "{err}");
    let runs = plan(&out)["runs"].as_array().unwrap().clone();
    let constant = runs.iter().find(|r| !r["needs"].is_null()).unwrap();
    let partner = constant["needs"]["run_id"].as_str().unwrap();
    let dir = |id: &str| out.join("runs").join(id);
    assert!(
        dir(partner).join("results.csv").is_file(),
        "--keep-results keeps results.csv"
    );
    // The partner as a run that an FMU stopped; the constant run not yet run.
    std::fs::write(
        dir(partner).join("summary.json"),
        r#"{"status": "error", "message": "x"}"#,
    )
    .unwrap();
    std::fs::remove_dir_all(dir(constant["run_id"].as_str().unwrap())).unwrap();
    let (code, _, _) = kitesim(&args, d.path());
    assert_eq!(code, 1);
    let s: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir(constant["run_id"].as_str().unwrap()).join("summary.json"))
            .unwrap(),
    )
    .unwrap();
    assert_eq!(s["status"], "failed");
    let m = s["message"].as_str().unwrap();
    assert!(
        m.contains(partner) && m.contains("msr-125 stock seed 1") && m.contains("\"error\""),
        "{m}"
    );
    let csv = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    assert!(csv.contains(",error,") && csv.contains(",failed,"), "{csv}");
}

/// The surface table at `dir/rel`: the FMUs' own one with every lift
/// coefficient times `cl_scale`.
fn surface_table(dir: &Path, rel: &str, cl_scale: f64) {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/kite/surfaces_avl.csv");
    let text = std::fs::read_to_string(src).unwrap();
    let mut lines = text.lines();
    let head = lines.next().unwrap();
    let cl: Vec<bool> = head.split(',').map(|c| c.ends_with("_CL")).collect();
    let mut out = format!("{head}\n");
    for l in lines {
        let row: Vec<String> = l
            .split(',')
            .zip(&cl)
            .map(|(x, &is_cl)| match is_cl {
                true => format!("{:.6}", x.parse::<f64>().unwrap() * cl_scale),
                false => x.to_string(),
            })
            .collect();
        out += &(row.join(",") + "\n");
    }
    let p = dir.join(rel);
    std::fs::create_dir_all(p.parent().unwrap()).unwrap();
    std::fs::write(p, out).unwrap();
}

const SURFACES: &str = r#"scenario = "defaults"
stop = 20
[bind]
"surfaces" = ["plant.vehicle.surface_file", "controller.vehicle.surface_file"]
[grid]
"surfaces" = ["surfaces_avl.csv", "tables/a/s.csv", "tables/b/s.csv"]
"#;

/// A file a parameter names by a path (relative to the study file) is
/// read from there whatever the working directory, travels in the run's
/// bundle (so a worker without the study's folder runs it), and its
/// content is part of the run's id; a bare name is the FMUs' resource.
#[test]
fn a_file_a_parameter_names_travels_with_its_runs() {
    let (d, p) = study(SURFACES);
    surface_table(d.path(), "tables/a/s.csv", 1.0);
    surface_table(d.path(), "tables/b/s.csv", 0.8);
    let elsewhere = d.path().join("elsewhere");
    std::fs::create_dir(&elsewhere).unwrap();
    let out = d.path().join("out");
    let (code, _, err) = kitesim_study(&p, &out, &[], &elsewhere);
    assert_eq!(code, 0, "{err}");
    let spec = plan(&out);
    let runs = spec["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 3);
    let mut power = BTreeMap::new();
    for r in runs {
        let id = r["run_id"].as_str().unwrap();
        let table = r["values"]["surfaces"].as_str().unwrap();
        let shipped = r["files"]
            .as_object()
            .unwrap()
            .iter()
            .find(|(k, _)| k.starts_with("files/"));
        let Some((key, file)) = shipped else {
            assert_eq!(table, "surfaces_avl.csv", "{r}");
            power.insert(
                table.to_string(),
                summary_of(&out, id)["mean_power_kw"].as_f64().unwrap(),
            );
            continue;
        };
        assert!(key.ends_with("/s.csv"), "{key}");
        assert_eq!(
            Path::new(file.as_str().unwrap()).canonicalize().unwrap(),
            d.path().join(table).canonicalize().unwrap()
        );
        let argv = argv(r);
        for role in ["plant", "controller"] {
            assert!(argv.contains(&format!("{role}.vehicle.surface_file={key}").as_str()));
        }
        let mine = summary_of(&out, id);
        assert_eq!(mine["status"], "completed", "{mine}");
        let theirs = run_as_worker(r, &[]);
        for k in ["status", "mean_power_kw", "laps", "end_time"] {
            assert_eq!(mine[k], theirs[k], "{k} of {table}");
        }
        power.insert(table.to_string(), mine["mean_power_kw"].as_f64().unwrap());
    }
    // The copy flies as the FMUs' own table, to the last bit; the
    // changed one does not: each run read its own file.
    assert_eq!(power["tables/a/s.csv"], power["surfaces_avl.csv"]);
    assert_ne!(power["tables/b/s.csv"], power["tables/a/s.csv"]);

    // Another table under the same name: a new run; the other keeps its id.
    let ids = |out: &Path| -> BTreeMap<String, String> {
        plan(out)["runs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| {
                let table = r["values"]["surfaces"].as_str().unwrap().to_string();
                (table, r["run_id"].as_str().unwrap().to_string())
            })
            .collect()
    };
    let before = ids(&out);
    surface_table(d.path(), "tables/b/s.csv", 0.9);
    let (code, _, err) = kitesim_study(&p, &out, &["--plan"], &elsewhere);
    assert_eq!(code, 0, "{err}");
    let after = ids(&out);
    assert_eq!(after["tables/a/s.csv"], before["tables/a/s.csv"]);
    assert_ne!(after["tables/b/s.csv"], before["tables/b/s.csv"]);

    // A scenario's own table (relative to the working directory, as in
    // `kitesim run`) travels too, as a --set of its place in the bundle.
    let defaults = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/defaults.toml");
    let own = std::fs::read_to_string(defaults).unwrap()
        + "\n[parameters.plant]\n\"vehicle.surface_file\" = \"tables/a/s.csv\"\n";
    std::fs::write(d.path().join("own.toml"), own).unwrap();
    let p3 = d.path().join("own-study.toml");
    std::fs::write(&p3, "scenario = \"own.toml\"\nstop = 20\n").unwrap();
    let out3 = d.path().join("out3");
    run_study(&p3, &out3, "1");
    let r = &plan(&out3)["runs"][0];
    let key = r["files"]
        .as_object()
        .unwrap()
        .keys()
        .find(|k| k.starts_with("files/") && k.ends_with("/s.csv"))
        .expect("the scenario's table is in the run's files");
    let set = format!("plant.vehicle.surface_file={key}");
    assert!(
        r["argv"].as_array().unwrap().iter().any(|a| a == &set),
        "{r}"
    );
    assert_eq!(
        run_as_worker(r, &[])["mean_power_kw"],
        power["tables/a/s.csv"]
    );

    // A file that is not there: the study's line, before any run.
    std::fs::remove_file(d.path().join("tables/b/s.csv")).unwrap();
    let out2 = d.path().join("out2");
    let (code, _, err) = kitesim_study(&p, &out2, &[], &elsewhere);
    assert_ne!(code, 0);
    assert!(
        err.contains("study.toml:6: plant.vehicle.surface_file = tables/b/s.csv: ")
            && err.contains("tables/b/s.csv is not a file"),
        "{err}"
    );
    assert!(!out2.join("runs").exists(), "a run started");
}

fn summary_of(out: &Path, id: &str) -> serde_json::Value {
    let p = out.join("runs").join(id).join("summary.json");
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

/// Two studies on one directory would run the same missing runs: the
/// second stops before it writes anything, unless its parent holds the
/// lock for it (the Dask client).
#[test]
fn a_second_study_on_the_same_directory_stops_with_an_error() {
    let (d, p) = study("scenario = \"defaults\"\nstop = 20\n");
    let out = d.path().join("out");
    std::fs::create_dir_all(&out).unwrap();
    let held = std::fs::File::create(out.join("study.lock")).unwrap();
    rustix::fs::flock(&held, rustix::fs::FlockOperation::LockExclusive).unwrap();
    let (code, _, err) = kitesim_study(&p, &out, &[], d.path());
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("study.lock: another study is running in"),
        "{err}"
    );
    assert!(!out.join("study.json").exists());
    let o = Command::new(env!("CARGO_BIN_EXE_kitesim"))
        .args(["study", p.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .env("KITE_FMU_DIR", fmu_dir())
        .env("KITESIM_STUDY_LOCK", out.join("study.lock"))
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    drop(held);
    let (code, stdout, err) = kitesim_study(&p, &out, &[], d.path());
    assert_eq!(code, 0, "{err}");
    assert!(stdout.contains("1 runs: 1 done before, 0 ran"), "{stdout}");
}
