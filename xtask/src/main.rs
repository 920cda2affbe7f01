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
//! - `run`:  the main job: package, then run the standard scenario;
//! - `wheel`: package, build the shipped `kitesim`, and write the
//!   pip-installable `target/wheels/oceankite-<version>-<tags>.whl`
//!   (`wheel.rs`);
//! - `new-controller NAME`: a new controller crate (modelIdentifier NAME)
//!   copied from `controller-template/`, with its model description
//!   (`new_controller.rs`).
//!
//! What ships, the FMUs' libraries and the `kitesim` that `run` and the
//! Python tests use, is built for glibc 2.17 (`zig.rs`); the Rust tests
//! are host builds.

mod discover;
mod new_controller;
mod wheel;
mod zig;

use discover::{FmuCrate, Workspace};
use fmi_export::package::PackageInfo;
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use zig::Zig;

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
    // No task reads input: an inherited stdin (a pipe of whatever runs
    // xtask) reached rustc's target probe, which reads its program from
    // stdin, and failed the build.
    let status = cmd
        .stdin(std::process::Stdio::null())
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
fn build_all(
    ws: &Workspace,
    zig: &Zig,
    only: &[String],
) -> Result<Vec<(FmuCrate, PackageInfo)>, String> {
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
            let info = ws.build(zig, &c)?;
            Ok((c, info))
        })
        .collect()
}

fn write_md(ws: &Workspace, zig: &Zig, only: &[String]) -> Result<(), String> {
    let dir = ws.root.join("modelDescription");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    for (_, info) in build_all(ws, zig, only)? {
        let path = dir.join(format!("{}.xml", info.model_identifier));
        std::fs::write(&path, &info.model_description)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// The crate of the layer's test model, which the wheel does not ship.
const TEST_MODEL_CRATE: &str = "fmu-testmodel";

/// Package the FMU crates (those named in `only`, or all) into
/// `target/fmu`; returns each crate's name and .fmu.
fn package(ws: &Workspace, zig: &Zig, only: &[String]) -> Result<Vec<(String, PathBuf)>, String> {
    let built = build_all(ws, zig, only)?;
    let mut written = Vec::new();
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
        written.push((c.name.clone(), fmu));
    }
    Ok(written)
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

/// A virtual environment at `dir`, made with the machine's python3, with
/// `packages` installed by pip. pip runs only when they differ from those
/// it last installed there (`wanted`, kept in a stamp file), so that only
/// the first run needs PyPI.
fn venv(dir: &Path, packages: &[OsString], wanted: &str) -> Result<PathBuf, String> {
    let py = dir.join("bin").join("python");
    let stamp = dir.join("requirements.installed");
    if !py.exists() {
        let mut c = Command::new("python3");
        c.args(["-m", "venv"]).arg(dir);
        run(c)?;
    }
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(wanted) {
        let mut c = Command::new(&py);
        c.args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
        ])
        .args(packages);
        run(c).map_err(|e| {
            format!(
                "cannot install {} into {} (is PyPI reachable? only the first run needs it): {e}",
                wanted.split_whitespace().collect::<Vec<_>>().join(" "),
                dir.display()
            )
        })?;
        std::fs::write(&stamp, wanted).map_err(|e| format!("{}: {e}", stamp.display()))?;
    }
    Ok(py)
}

/// The tests' virtual environment `.venv`, with tests/python/requirements.txt.
fn venv_python(root: &Path) -> Result<PathBuf, String> {
    let req = root.join("tests").join("python").join("requirements.txt");
    let wanted = std::fs::read_to_string(&req).map_err(|e| format!("{}: {e}", req.display()))?;
    venv(
        &root.join(".venv"),
        &["-r".into(), req.into_os_string()],
        &wanted,
    )
}

/// Build `kitesim` as it ships, for glibc 2.17 like the FMUs, and return
/// its path.
fn kitesim(ws: &Workspace, zig: &Zig) -> Result<PathBuf, String> {
    let mut build = zig.cargo(&ws.root, "build");
    build.args(["--quiet", "-p", "kitesim"]);
    run(build)?;
    Ok(Zig::out_dir(&ws.target).join("kitesim"))
}

fn test(ws: &Workspace, zig: &Zig) -> Result<(), String> {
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
    let fmus = package(ws, zig, &[])?;
    let kitesim = kitesim(ws, zig)?;
    let wheel = write_wheel(ws, &fmus, &kitesim)?;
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
        .env("KITESIM_BIN", kitesim)
        .env("OCEANKITE_WHEEL", wheel)
        .args(["-m", "pytest", "-q", "tests/python"])
        // pytest's own temporary folders under target/, emptied at each
        // run, so that the tests leave nothing in the system's /tmp.
        .arg(format!("--basetemp={}", ws.target.join("pytest").display()));
    let result = run(pytest);
    let _ = std::fs::remove_dir_all(&tmp);
    result
}

/// The wheel of the packaged FMUs (but the test model) and `kitesim`,
/// into `target/wheels`.
fn write_wheel(
    ws: &Workspace,
    fmus: &[(String, PathBuf)],
    kitesim: &Path,
) -> Result<PathBuf, String> {
    let inputs = wheel::Inputs {
        root: &ws.root,
        version: env!("CARGO_PKG_VERSION"),
        kitesim,
        fmus: fmus
            .iter()
            .filter(|(c, _)| c != TEST_MODEL_CRATE)
            .map(|(_, f)| f.clone())
            .collect(),
    };
    let path = wheel::write(&inputs, &ws.target.join("wheels"))?;
    println!("wrote {}", path.display());
    Ok(path)
}

fn wheel_task(ws: &Workspace, zig: &Zig) -> Result<(), String> {
    let fmus = package(ws, zig, &[])?;
    let kitesim = kitesim(ws, zig)?;
    write_wheel(ws, &fmus, &kitesim).map(|_| ())
}

fn run_main(ws: &Workspace, zig: &Zig) -> Result<(), String> {
    package(ws, zig, &[])?;
    // The master, built like the FMUs, runs the default system on the
    // FMUs just packaged.
    let exe = kitesim(ws, zig)?;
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

/// `new-controller NAME`: create the crate, then generate its model
/// description as `md` does (which builds it).
fn new_controller(root: &Path, args: &[String]) -> Result<(), String> {
    let [name] = args else {
        return Err(
            "usage: cargo xtask new-controller NAME (the modelIdentifier, e.g. CourseController)"
                .into(),
        );
    };
    let names = new_controller::Names::of(name)?;
    let dir = new_controller::create(root, &names)?;
    println!("created {}", dir.display());
    // The workspace read again: it has one crate more.
    let made = Workspace::at(root).and_then(|ws| {
        let zig = Zig::install(&ws.root, &ws.target)?;
        write_md(&ws, &zig, std::slice::from_ref(&names.krate))
    });
    if let Err(e) = made {
        return Err(format!(
            "{e}\n{} is left as made: fix it and run `cargo xtask md {}`",
            dir.display(),
            names.krate
        ));
    }
    println!(
        "next: edit {}/src/law.rs, then `cargo xtask fmu {}` and \
         `kitesim run defaults --fmu controller=target/fmu/{}.fmu`",
        names.krate, names.krate, names.model_identifier
    );
    Ok(())
}

fn main() -> ExitCode {
    let task = std::env::args().nth(1).unwrap_or_default();
    let crates: Vec<String> = std::env::args().skip(2).collect();
    if task == "new-controller" {
        return match new_controller(&root(), &crates) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("xtask {task}: {e}");
                ExitCode::FAILURE
            }
        };
    }
    let result = Workspace::at(&root()).and_then(|ws| {
        let zig = || Zig::install(&ws.root, &ws.target);
        match task.as_str() {
            "fmu" => package(&ws, &zig()?, &crates).map(|_| ()),
            "md" => write_md(&ws, &zig()?, &crates),
            "test" => test(&ws, &zig()?),
            "run" => run_main(&ws, &zig()?),
            "wheel" => wheel_task(&ws, &zig()?),
            _ => Err(format!(
                "unknown task `{task}`; tasks: fmu, md, test, run, wheel, new-controller"
            )),
        }
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask {task}: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A venv whose python fails as pip does without network, with the
    /// stamp of `installed` if any.
    fn offline_venv(installed: Option<&str>) -> tempfile::TempDir {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::Builder::new()
            .prefix("xtask-venv-")
            .tempdir()
            .unwrap();
        let py = dir.path().join("bin").join("python");
        std::fs::create_dir_all(py.parent().unwrap()).unwrap();
        std::fs::write(
            &py,
            "#!/bin/sh\necho 'ERROR: No matching distribution' >&2\nexit 1\n",
        )
        .unwrap();
        std::fs::set_permissions(&py, std::fs::Permissions::from_mode(0o755)).unwrap();
        if let Some(s) = installed {
            std::fs::write(dir.path().join("requirements.installed"), s).unwrap();
        }
        dir
    }

    #[test]
    fn installed_packages_need_no_pip() {
        let dir = offline_venv(Some("a==1\nb==2"));
        let py = venv(dir.path(), &["a==1".into(), "b==2".into()], "a==1\nb==2").unwrap();
        assert_eq!(py, dir.path().join("bin").join("python"));
    }

    #[test]
    fn pip_failing_is_an_error_naming_the_packages_and_pypi() {
        for installed in [None, Some("a==0\nb==2")] {
            let dir = offline_venv(installed);
            let e = venv(dir.path(), &["a==1".into(), "b==2".into()], "a==1\nb==2").unwrap_err();
            assert!(
                e.starts_with("cannot install a==1 b==2 into ") && e.contains("PyPI"),
                "{e}"
            );
            let stamp = std::fs::read_to_string(dir.path().join("requirements.installed")).ok();
            assert_eq!(
                stamp.as_deref(),
                installed,
                "stamp written after a failed pip"
            );
        }
    }
}
