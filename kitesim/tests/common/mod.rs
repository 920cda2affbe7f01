//! Test FMUs made from the packaged MassSpringDamper: the same binary with
//! variables renamed (and units changed) in its modelDescription, so that
//! two copies wire to each other by the name rule.
#![allow(dead_code)]

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

pub fn fmu_dir() -> PathBuf {
    kitesim::fmu_dir()
}

/// `kitesim ARGS` in `cwd` with the packaged FMUs, stdin closed.
pub fn kitesim_command(args: &[&str], cwd: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_kitesim"));
    c.args(args)
        .current_dir(cwd)
        .env("KITE_FMU_DIR", fmu_dir())
        .stdin(Stdio::null());
    c
}

/// A finished command's (exit code, stdout, stderr); -1 for a signal.
pub fn outcome(c: &mut Command) -> (i32, String, String) {
    let o = c.output().unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into(),
        String::from_utf8_lossy(&o.stderr).into(),
    )
}

/// [`kitesim_command`], run to its end.
pub fn kitesim(args: &[&str], cwd: &Path) -> (i32, String, String) {
    outcome(&mut kitesim_command(args, cwd))
}

/// The packaged MassSpringDamper.fmu; a missing one fails the test.
pub fn msd() -> PathBuf {
    let p = fmu_dir().join("MassSpringDamper.fmu");
    assert!(
        p.exists(),
        "{} missing: run `cargo xtask fmu fmu-testmodel`",
        p.display()
    );
    p
}

/// Copy `src` to `dst`, applying text replacements to modelDescription.xml.
pub fn derive(src: &Path, dst: &Path, edits: &[(&str, &str)]) {
    let mut zin = zip::ZipArchive::new(std::fs::File::open(src).unwrap()).unwrap();
    let mut zout = zip::ZipWriter::new(std::fs::File::create(dst).unwrap());
    for i in 0..zin.len() {
        let mut f = zin.by_index(i).unwrap();
        let name = f.name().to_string();
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            let mut text = String::from_utf8(bytes).unwrap();
            for (a, b) in edits {
                assert!(
                    text.contains(a),
                    "edit target {a:?} not in modelDescription"
                );
                text = text.replacen(a, b, 1);
            }
            bytes = text.into_bytes();
        }
        zout.start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        zout.write_all(&bytes).unwrap();
    }
    zout.finish().unwrap();
}

/// Two oscillators coupled through their positions: A's force input is B's
/// position and B's force input is A's position (units edited to match:
/// the coupling has a stiffness of 1 N/m, folded into the unit change).
/// Returns (dir, path of A, path of B).
pub fn coupled_pair() -> (tempfile::TempDir, PathBuf, PathBuf) {
    let d = tempfile::tempdir().unwrap();
    let a = d.path().join("A.fmu");
    let b = d.path().join("B.fmu");
    let rename = |p: &str| {
        vec![
            (r#"name="F""#.to_string(), format!(r#"name="in_{p}""#)),
            (r#"name="x""#.to_string(), format!(r#"name="x_{p}""#)),
            (r#"name="v""#.to_string(), format!(r#"name="v_{p}""#)),
            (r#"name="a""#.to_string(), format!(r#"name="a_{p}""#)),
            (
                r#"name="energy""#.to_string(),
                format!(r#"name="energy_{p}""#),
            ),
            (
                r#"name="steps""#.to_string(),
                format!(r#"name="steps_{p}""#),
            ),
            (r#"name="tag""#.to_string(), format!(r#"name="tag_{p}""#)),
        ]
    };
    // A's input is named after B's position and vice versa; their unit
    // becomes m so that the connection's units agree.
    let mut ea = rename("A");
    ea[0].1 = r#"name="x_B""#.into();
    ea.push((
        r#"<Real unit="N" start="0.0"/>"#.into(),
        r#"<Real unit="m" start="0.0"/>"#.into(),
    ));
    let mut eb = rename("B");
    eb[0].1 = r#"name="x_A""#.into();
    eb.push((
        r#"<Real unit="N" start="0.0"/>"#.into(),
        r#"<Real unit="m" start="0.0"/>"#.into(),
    ));
    let refs = |v: &Vec<(String, String)>| {
        v.iter()
            .map(|(a, b)| (a.clone(), b.clone()))
            .collect::<Vec<_>>()
    };
    let (ea, eb) = (refs(&ea), refs(&eb));
    derive(
        &msd(),
        &a,
        &ea.iter()
            .map(|(x, y)| (x.as_str(), y.as_str()))
            .collect::<Vec<_>>(),
    );
    derive(
        &msd(),
        &b,
        &eb.iter()
            .map(|(x, y)| (x.as_str(), y.as_str()))
            .collect::<Vec<_>>(),
    );
    (d, a, b)
}

/// A scenario file for the pair.
pub fn pair_scenario(dir: &Path, a: &Path, b: &Path, extra: &str) -> PathBuf {
    let p = dir.join("pair.toml");
    let text = format!(
        "description = \"two coupled oscillators\"\nstop_time = 5.0\nstep = 0.001\noutput_interval = 0.01\n\
         [fmus]\na = \"{}\"\nb = \"{}\"\n{extra}",
        a.display(),
        b.display()
    );
    std::fs::write(&p, text).unwrap();
    p
}

pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let h = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(String::from).collect())
        .collect();
    (h, rows)
}
