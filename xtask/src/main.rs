//! Project tasks, run as `cargo xtask <task>`:
//!
//! - `fmu`:  build every FMU crate in release mode and package each into
//!   `target/fmu/<modelIdentifier>.fmu` (modelDescription.xml, binary,
//!   resources, generated documentation);
//! - `md`:   regenerate the committed `modelDescription/*.xml` from the Rust
//!   declarations (a test fails while they differ);
//! - `test`: everything: package, Rust tests, Python tests in `.venv`;
//! - `run`:  the main job: package, then run the standard scenario.

use fmi_export::ModelInfo;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// One FMU of the workspace: its crate and its model type's functions.
struct Fmu {
    krate: &'static str,
    info: fn() -> ModelInfo,
    xml: fn() -> String,
    html: fn() -> String,
}

macro_rules! fmu {
    ($krate:literal, $model:ty) => {
        Fmu {
            krate: $krate,
            info: <$model as fmi_export::Model>::info,
            xml: fmi_export::model_description::<$model>,
            html: fmi_export::documentation::<$model>,
        }
    };
}

/// Every FMU the workspace packages (those whose feature is on).
/// Add one line per FMU crate, behind its feature.
fn fmus() -> Vec<Fmu> {
    let mut v = Vec::new();
    #[cfg(feature = "fmu-testmodel")]
    v.push(fmu!("fmu-testmodel", fmu_testmodel::MassSpringDamper));
    #[cfg(feature = "fmu-flow")]
    v.push(fmu!("fmu-flow", fmu_flow::OceanFlow));
    #[cfg(feature = "fmu-kite")]
    v.push(fmu!("fmu-kite", fmu_kite::KitePlant));
    #[cfg(feature = "fmu-controller")]
    v.push(fmu!("fmu-controller", fmu_controller::KiteController));
    v
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

fn cargo() -> Command {
    let mut c = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
    c.current_dir(root());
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

fn write_md() -> Result<(), String> {
    let dir = root().join("modelDescription");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    for f in fmus() {
        let path = dir.join(format!("{}.xml", (f.info)().model_identifier));
        std::fs::write(&path, (f.xml)()).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn package() -> Result<(), String> {
    for f in fmus() {
        // A cdylib with the `export` feature: the only build in which the
        // fmi2* functions get their C names (see fmi_export::export_fmu!).
        let mut build = cargo();
        build.args([
            "rustc",
            "--release",
            "--quiet",
            "--crate-type",
            "cdylib",
            "--features",
            "export",
            "-p",
            f.krate,
        ]);
        run(build)?;
    }
    let out_dir = target_dir().join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    for f in fmus() {
        let info = (f.info)();
        let xml = (f.xml)();
        let committed = root()
            .join("modelDescription")
            .join(format!("{}.xml", info.model_identifier));
        if std::fs::read_to_string(&committed).ok().as_deref() != Some(xml.as_str()) {
            return Err(format!(
                "{} is missing or differs from the Rust declarations: run `cargo xtask md` and commit it",
                committed.display()
            ));
        }
        let so = target_dir()
            .join("release")
            .join(format!("lib{}.so", f.krate.replace('-', "_")));
        let fmu = out_dir.join(format!("{}.fmu", info.model_identifier));
        write_fmu(&fmu, &info, &xml, &(f.html)(), &so)?;
        println!("packaged {}", fmu.display());
    }
    Ok(())
}

fn write_fmu(fmu: &Path, info: &ModelInfo, xml: &str, html: &str, so: &Path) -> Result<(), String> {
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
    add("modelDescription.xml", xml.as_bytes())?;
    add(
        &format!("binaries/linux64/{}.so", info.model_identifier),
        &read(so)?,
    )?;
    add("documentation/index.html", html.as_bytes())?;
    for res in info.resources {
        let src = root().join(res);
        let name = src.file_name().unwrap().to_string_lossy().to_string();
        add(&format!("resources/{name}"), &read(&src)?)?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    std::fs::rename(&tmp, fmu).map_err(|e| e.to_string())
}

fn venv_python() -> Result<PathBuf, String> {
    let venv = root().join(".venv");
    let py = venv.join("bin").join("python");
    let req = root().join("tests").join("python").join("requirements.txt");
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

fn test() -> Result<(), String> {
    package()?;
    let mut rust = cargo();
    rust.args(["test", "--workspace", "--release"]);
    run(rust)?;
    let py = venv_python()?;
    let mut pytest = Command::new(py);
    pytest
        .current_dir(root())
        .env("KITE_FMU_DIR", target_dir().join("fmu"))
        .args(["-m", "pytest", "-q", "tests/python"]);
    run(pytest)
}

fn run_main() -> Result<(), String> {
    package()?;
    // The master, built in release like the FMUs, runs the default system
    // on the FMUs just packaged.
    let mut build = cargo();
    build.args(["build", "--release", "--quiet", "-p", "kitesim"]);
    run(build)?;
    let exe = target_dir().join("release").join("kitesim");
    let out = root().join("out").join("defaults");
    let mut sim = Command::new(exe);
    sim.current_dir(root())
        .env("KITE_FMU_DIR", target_dir().join("fmu"))
        .args(["run", "defaults", "--out"])
        .arg(&out);
    run(sim)?;
    println!("results in {}", out.display());
    Ok(())
}

fn main() -> ExitCode {
    let task = std::env::args().nth(1).unwrap_or_default();
    let result = match task.as_str() {
        "fmu" => package(),
        "md" => write_md(),
        "test" => test(),
        "run" => run_main(),
        _ => Err(format!("unknown task `{task}`; tasks: fmu, md, test, run")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask {task}: {e}");
            ExitCode::FAILURE
        }
    }
}
