//! Project tasks, run as `cargo xtask <task>`:
//!
//! - `fmu`:  build every FMU crate (every workspace crate with
//!   `[package.metadata.fmu]`) in release mode and package each into
//!   `target/fmu/<modelIdentifier>.fmu` (modelDescription.xml, binary,
//!   resources, generated documentation); a crate that fails is an error;
//!   `cargo xtask fmu fmu-flow` packages only the crates named;
//! - `md`:   regenerate the committed `modelDescription/*.xml` from the Rust
//!   declarations (a test fails while they differ);
//! - `test`: everything: fmt and clippy checks, package, Rust tests,
//!   Python tests in `.venv`;
//! - `run`:  the main job: package, then run the standard scenario.

mod discover;

use discover::{FmuCrate, Workspace};
use fmi_export::package::PackageInfo;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn cargo(dir: &Path) -> Command {
    let mut c = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
    c.current_dir(dir);
    c
}

fn run(mut cmd: Command) -> Result<(), String> {
    let status = cmd
        .status()
        .map_err(|e| format!("cannot start {cmd:?}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{cmd:?} failed ({status})"))
    }
}

/// Build the FMU crates of the workspace (those named in `only`, or all)
/// and ask each for its package; any failure names the crate.
fn build_all(ws: &Workspace, only: &[String]) -> Result<Vec<(FmuCrate, PackageInfo)>, String> {
    let crates = ws.fmu_crates()?;
    if crates.is_empty() {
        return Err("no crate has [package.metadata.fmu]".into());
    }
    if let Some(n) = only.iter().find(|n| !crates.iter().any(|c| &c.name == *n)) {
        return Err(format!("`{n}` is not an FMU crate of this workspace"));
    }
    crates
        .into_iter()
        .filter(|c| only.is_empty() || only.contains(&c.name))
        .map(|c| {
            let info = ws.build(&c)?;
            Ok((c, info))
        })
        .collect()
}

fn write_md(ws: &Workspace, only: &[String]) -> Result<(), String> {
    let dir = ws.root.join("modelDescription");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    for (_, info) in build_all(ws, only)? {
        let path = dir.join(format!("{}.xml", info.model_identifier));
        std::fs::write(&path, &info.model_description)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn package(ws: &Workspace, only: &[String]) -> Result<(), String> {
    let built = build_all(ws, only)?;
    let out_dir = ws.target.join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    for (c, info) in built {
        let committed = ws
            .root
            .join("modelDescription")
            .join(format!("{}.xml", info.model_identifier));
        if std::fs::read_to_string(&committed).ok().as_deref()
            != Some(info.model_description.as_str())
        {
            return Err(format!(
                "{}: {} is missing or differs from the Rust declarations: run `cargo xtask md` and commit it",
                c.name,
                committed.display()
            ));
        }
        let fmu = out_dir.join(format!("{}.fmu", info.model_identifier));
        write_fmu(&ws.root, &fmu, &info, &ws.library(&c))
            .map_err(|e| format!("{}: {e}", c.name))?;
        println!("packaged {}", fmu.display());
    }
    Ok(())
}

fn write_fmu(root: &Path, fmu: &Path, info: &PackageInfo, so: &Path) -> Result<(), String> {
    use std::io::Write;
    let read = |p: &Path| std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()));
    // Write to a temporary name first so that a failed run never leaves a
    // half-written .fmu that looks complete.
    let tmp = fmu.with_extension("fmu.partial");
    let file = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, bytes: &[u8]| -> Result<(), String> {
        zip.start_file(name, opts).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())
    };
    add("modelDescription.xml", info.model_description.as_bytes())?;
    add(
        &format!("binaries/linux64/{}.so", info.model_identifier),
        &read(so)?,
    )?;
    add("documentation/index.html", info.documentation.as_bytes())?;
    for res in &info.resources {
        let src = root.join(res);
        let name = src
            .file_name()
            .ok_or_else(|| format!("resource {res:?} has no file name"))?
            .to_string_lossy()
            .to_string();
        add(&format!("resources/{name}"), &read(&src)?)?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    std::fs::rename(&tmp, fmu).map_err(|e| e.to_string())
}

fn venv_python(root: &Path) -> Result<PathBuf, String> {
    let venv = root.join(".venv");
    let py = venv.join("bin").join("python");
    let req = root.join("tests").join("python").join("requirements.txt");
    let stamp = venv.join("requirements.installed");
    let wanted = std::fs::read_to_string(&req).map_err(|e| format!("{}: {e}", req.display()))?;
    if !py.exists() {
        let mut c = Command::new("python3");
        c.args(["-m", "venv"]).arg(&venv);
        run(c)?;
    }
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(wanted.as_str()) {
        let mut c = Command::new(&py);
        c.args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "-r",
        ])
        .arg(&req);
        run(c)?;
        std::fs::write(&stamp, wanted).map_err(|e| e.to_string())?;
    }
    Ok(py)
}

fn test(ws: &Workspace) -> Result<(), String> {
    // Style first: they take seconds and fail the most often.
    let mut fmt = cargo(&ws.root);
    fmt.args(["fmt", "--all", "--check"]);
    run(fmt)?;
    let mut clippy = cargo(&ws.root);
    clippy.args([
        "clippy",
        "--release",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ]);
    run(clippy)?;
    package(ws, &[])?;
    let mut rust = cargo(&ws.root);
    rust.args(["test", "--workspace", "--release"]);
    run(rust)?;
    let py = venv_python(&ws.root)?;
    // Every temporary file of the Python tests and what they start (fmpy's
    // unpacked FMUs, kitesim's) goes under target/, emptied before and
    // after, so that the tests leave nothing in the system's /tmp even
    // where a library does not clean up after a failed call.
    let tmp = ws.target.join("pytest-tmp");
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut pytest = Command::new(py);
    pytest
        .current_dir(&ws.root)
        .env("TMPDIR", &tmp)
        .env("KITE_FMU_DIR", ws.target.join("fmu"))
        .args(["-m", "pytest", "-q", "tests/python"])
        // pytest's own temporary folders under target/, emptied at each
        // run, so that the tests leave nothing in the system's /tmp.
        .arg(format!("--basetemp={}", ws.target.join("pytest").display()));
    let result = run(pytest);
    let _ = std::fs::remove_dir_all(&tmp);
    result
}

fn run_main(ws: &Workspace) -> Result<(), String> {
    package(ws, &[])?;
    // The master, built in release like the FMUs, runs the default system
    // on the FMUs just packaged.
    let mut build = cargo(&ws.root);
    build.args(["build", "--release", "--quiet", "-p", "kitesim"]);
    run(build)?;
    let exe = ws.target.join("release").join("kitesim");
    let out = ws.root.join("out").join("defaults");
    let mut sim = Command::new(exe);
    sim.current_dir(&ws.root)
        .env("KITE_FMU_DIR", ws.target.join("fmu"))
        .args(["run", "defaults", "--out"])
        .arg(&out);
    run(sim)?;
    println!("results in {}", out.display());
    Ok(())
}

fn main() -> ExitCode {
    let task = std::env::args().nth(1).unwrap_or_default();
    let crates: Vec<String> = std::env::args().skip(2).collect();
    let result = Workspace::at(&root()).and_then(|ws| match task.as_str() {
        "fmu" => package(&ws, &crates),
        "md" => write_md(&ws, &crates),
        "test" => test(&ws),
        "run" => run_main(&ws),
        _ => Err(format!("unknown task `{task}`; tasks: fmu, md, test, run")),
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask {task}: {e}");
            ExitCode::FAILURE
        }
    }
}
