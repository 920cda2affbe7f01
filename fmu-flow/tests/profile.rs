//! The low-frequency profiles: parsing, interpolation against hand-computed
//! values, every bad-file case, and the shipped data files.
use fmu_flow::profile::{Profile, ProfileTable};
use fmu_flow::{adcp, build_field, Params};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}
fn data() -> PathBuf {
    root().join("data/flow")
}

const SMALL: &str = "\
# two profiles
time_s,depth_m,u_mps,v_mps
0,0,3,4
0,10,6,8
0,20,0,1
100,0,0,2
100,10,,
100,20,0,4
";

#[test]
fn interpolation_matches_hand_computed_values() {
    let t = ProfileTable::parse("small.csv", SMALL, false).unwrap();
    let p = Profile::Table(t);
    let speed = |d: f64, time: f64| p.velocity(d, time).unwrap().0;
    // t = 0, depth 5: halfway between |(3,4)| = 5 and |(6,8)| = 10.
    assert_eq!(speed(5.0, 0.0), [7.5, 0.0]);
    // t = 100 skips the invalid 10 m bin: depth 5 is a quarter of the way
    // from 2 (at 0 m) to 4 (at 20 m).
    assert_eq!(speed(5.0, 100.0), [2.5, 0.0]);
    // t = 25, depth 15: (1 - 0.25) * (10 + 1) / 2 + 0.25 * 3.5 = 5.0.
    let v = speed(15.0, 25.0);
    assert!((v[0] - 5.0).abs() < 1e-12, "{v:?}");
    // Held at the ends, never extrapolated.
    assert_eq!(speed(-3.0, 0.0), [5.0, 0.0]);
    assert_eq!(speed(50.0, 100.0), [4.0, 0.0]);
}

#[test]
fn out_of_range_depths_are_reported() {
    let t = ProfileTable::parse("small.csv", SMALL, false).unwrap();
    let (_, above) = Profile::Table(t.clone()).velocity(-1.0, 0.0).unwrap();
    assert!(above.above_surface);
    let (_, below) = Profile::Table(t).velocity(21.0, 0.0).unwrap();
    assert!(below.below_data && !below.above_surface);
    let adcp = ProfileTable::read(&data().join(fmu_flow::ADCP_FILE), false).unwrap();
    let (v, c) = Profile::Table(adcp).velocity(10.0, 0.0).unwrap();
    assert!(
        c.above_data && !c.above_surface && v[0] > 0.0,
        "{c:?} {v:?}"
    );
}

#[test]
fn keep_direction_keeps_the_components() {
    let t = ProfileTable::parse("small.csv", SMALL, true).unwrap();
    assert_eq!(Profile::Table(t).velocity(5.0, 0.0).unwrap().0, [4.5, 6.0]);
}

#[test]
fn a_time_outside_the_data_is_an_error_naming_the_file() {
    let t = ProfileTable::parse("small.csv", SMALL, false).unwrap();
    let e = Profile::Table(t).velocity(5.0, 100.5).unwrap_err();
    assert!(
        e.contains("small.csv") && e.contains("outside the data"),
        "{e}"
    );
}

/// Each malformed file gives an error with file, line and problem.
#[test]
fn bad_files_name_file_line_and_problem() {
    let cases: &[(&str, &str, &[&str])] = &[
        ("time_s,depth_m,u\n0,0,1\n", "line 1", &["header"]),
        (
            "time_s,depth_m,u_mps,v_mps\n0,0,1,1\n0,x,1,1\n",
            "line 3",
            &["depth_m", "`x`"],
        ),
        (
            "time_s,depth_m,u_mps,v_mps\n0,0,1\n",
            "line 2",
            &["4 fields"],
        ),
        (
            "time_s,depth_m,u_mps,v_mps\n0,0,1,abc\n",
            "line 2",
            &["v_mps", "abc"],
        ),
        (
            "time_s,depth_m,u_mps,v_mps\n0,0,1,1\n0,10,1,1\n0,10,1,1\n",
            "line 4",
            &["depth", "increase"],
        ),
        (
            "time_s,depth_m,u_mps,v_mps\n0,5,1,1\n0,1,1,1\n",
            "line 3",
            &["depth", "increase"],
        ),
        (
            "time_s,depth_m,u_mps,v_mps\n10,0,1,1\n5,0,1,1\n",
            "line 3",
            &["times", "decrease"],
        ),
        (
            "time_s,depth_m,u_mps,v_mps\n0,0,,\n0,5,nan,1\n10,0,1,1\n",
            "line 2",
            &["no valid bin"],
        ),
        (
            "time_s,depth_m,u_mps,v_mps\n0,0,1,1\n10,0,,\n",
            "line 3",
            &["no valid bin"],
        ),
        (
            "time_s,depth_m,u_mps,v_mps\ninf,0,1,1\n",
            "line 2",
            &["time_s", "finite"],
        ),
        ("# only comments\n", "", &["no header"]),
        ("time_s,depth_m,u_mps,v_mps\n", "", &["no data"]),
    ];
    for (text, line, words) in cases {
        let e = ProfileTable::parse("bad.csv", text, false).unwrap_err();
        assert!(e.contains("bad.csv") && e.contains(line), "{text:?}: {e}");
        for w in *words {
            assert!(e.contains(w), "{text:?}: `{w}` missing in: {e}");
        }
    }
}

#[test]
fn a_missing_file_is_an_error_naming_it() {
    let mut p = Params::with_profile("/nonexistent/profile.csv");
    p.time_offset = 0.0;
    let e = build_field(&p, None).unwrap_err();
    assert!(
        e.contains("/nonexistent/profile.csv") && e.contains("cannot read"),
        "{e}"
    );
}

#[test]
fn a_time_offset_outside_the_data_is_an_error() {
    let mut p = Params::with_profile("cnaps");
    p.time_offset = 999.0 * 3600.0 + 1.0;
    let e = build_field(&p, Some(&data())).unwrap_err();
    assert!(
        e.contains("profile.time_offset") && e.contains(fmu_flow::CNAPS_FILE),
        "{e}"
    );
}

/// The CNAPS file: 1000 hourly profiles, 9 depths, and the per-depth means
/// listed in docs/REFERENCE_KITE.md (computed there from the same file).
#[test]
fn cnaps_means_by_depth_match_the_reference() {
    let t = ProfileTable::read(&data().join(fmu_flow::CNAPS_FILE), false).unwrap();
    assert_eq!(t.len(), 1000);
    assert_eq!(t.time_range(), (0.0, 999.0 * 3600.0));
    let p = Profile::Table(t);
    let reference = [1.58, 1.56, 1.43, 1.26, 1.12, 1.00, 0.89, 0.73, 0.52];
    for (i, want) in reference.iter().enumerate() {
        let depth = 25.0 * i as f64;
        let mean: f64 = (0..1000)
            .map(|h| p.velocity(depth, h as f64 * 3600.0).unwrap().0[0])
            .sum::<f64>()
            / 1000.0;
        // The reference is rounded to 0.01 m/s.
        assert!(
            (mean - want).abs() <= 0.005 + 1e-9,
            "depth {depth}: {mean} vs {want}"
        );
    }
}

/// The synthetic ADCP file: its time-mean speed at the kite's mean height
/// (L sin 0.3 above the 200 m seabed) is the paper's within 5 %.
#[test]
fn synthetic_adcp_matches_the_papers_means_at_the_kite() {
    let t = ProfileTable::read(&data().join(fmu_flow::ADCP_FILE), false).unwrap();
    assert_eq!(t.len(), adcp::PROFILES);
    let (t0, t1) = t.time_range();
    assert_eq!(t1 - t0, (adcp::PROFILES - 1) as f64 * 600.0);
    let p = Profile::Table(t);
    for (l, paper) in [(50.0, 1.17), (125.0, 1.26), (200.0, 1.27)] {
        let depth = adcp::SITE_DEPTH - l * 0.3f64.sin();
        let mean: f64 = (0..adcp::PROFILES)
            .map(|i| p.velocity(depth, i as f64 * 600.0).unwrap().0[0])
            .sum::<f64>()
            / adcp::PROFILES as f64;
        let rel = (mean - paper) / paper;
        assert!(
            rel.abs() < 0.05,
            "L = {l}: {mean} vs {paper} ({:.1} %)",
            100.0 * rel
        );
        // The fit itself is exact to the data's 0.01 m/s.
        assert!((adcp::mean_speed(l * 0.3f64.sin()) - paper).abs() < 0.005);
    }
}

#[test]
fn synthetic_adcp_has_invalid_top_40_m_and_says_it_is_synthetic() {
    let text = std::fs::read_to_string(data().join(fmu_flow::ADCP_FILE)).unwrap();
    assert!(text.lines().next().unwrap().contains("SYNTHETIC"));
    for row in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = row.split(',').collect();
        let depth: f64 = f[1].parse().unwrap();
        assert_eq!(depth < 40.0, f[2].is_empty() && f[3].is_empty(), "{row}");
    }
}

#[test]
fn committed_adcp_file_is_the_generators_output() {
    let committed = std::fs::read_to_string(data().join(fmu_flow::ADCP_FILE)).unwrap();
    assert!(
        committed == adcp::synthetic_csv(),
        "data/flow/{} differs from fmu_flow::adcp::synthetic_csv(): run \
         `cargo run -p fmu-flow --example make_adcp`",
        fmu_flow::ADCP_FILE
    );
}
