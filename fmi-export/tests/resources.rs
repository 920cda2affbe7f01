//! A model reads a file from its resources folder, whatever form of
//! `fmuResourceLocation` the master sends; a missing file is an error that
//! names it.

// `export_fmu!` reads the calling crate's `export` feature, which only FMU
// crates declare.
#![allow(unexpected_cfgs)]

use fmi_export::api::CallbackFunctions;
use fmi_export::local::Local;
use fmi_export::{
    Context, Declarations, DefaultExperiment, Model, ModelInfo, Real, Status, StepFailure,
};
use serde::{Deserialize, Serialize};
use std::ffi::CString;
use std::path::{Path, PathBuf};

/// Outputs the number written in `resources/gain.txt`.
#[derive(Clone, Serialize, Deserialize)]
struct Reader {
    /// Handles do not serialize: declared again after a restore.
    #[serde(skip, default = "Reader::fresh_gain")]
    gain: Real,
}

impl Reader {
    fn fresh_gain() -> Real {
        Self::new(&mut Declarations::new()).gain
    }
}

impl Model for Reader {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Reader",
            model_identifier: "Reader",
            description: "reads resources/gain.txt",
            author: "tests",
            version: "1",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                tolerance: 1e-6,
                step_size: 0.1,
            },
            documentation: "",
            resources: &[],
        }
    }
    fn new(d: &mut Declarations) -> Self {
        Reader {
            gain: d.real("gain").output().depends_on(&[]).build(),
        }
    }
    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        let path = ctx.resource("gain.txt")?;
        let text =
            std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        ctx.v[self.gain] = text
            .trim()
            .parse()
            .map_err(|e| format!("{}:1: {e}", path.display()))?;
        Ok(())
    }
    fn do_step(&mut self, _: &mut Context, _: f64, _: f64) -> Result<(), StepFailure> {
        Ok(())
    }
}
fmi_export::export_fmu!(Reader);

/// A resources folder whose path needs percent-escapes (a space, é),
/// removed with the returned guard (also when the test fails).
fn resources(content: Option<&str>) -> (tempfile::TempDir, PathBuf) {
    let case = tempfile::Builder::new()
        .prefix("fmi export tests é ")
        .tempdir()
        .unwrap();
    let dir = case.path().join("resources");
    std::fs::create_dir_all(&dir).unwrap();
    if let Some(c) = content {
        std::fs::write(dir.join("gain.txt"), c).unwrap();
    }
    (case, dir)
}

/// `file:` URI with every byte outside the unreserved set percent-escaped.
fn escaped(path: &Path, prefix: &str) -> String {
    let mut s = String::from(prefix);
    for b in path.to_str().unwrap().bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

/// Instantiate through the C entry point with `uri`, initialize, read gain.
fn gain_via_abi(uri: &str) -> Result<f64, i32> {
    let cb = CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let guid = CString::new(fmi_export::guid::<Reader>()).unwrap();
    let uri = CString::new(uri).unwrap();
    unsafe {
        let c = __fmi2_exports::fmi2Instantiate(
            c"r".as_ptr(),
            1,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        let mut status = __fmi2_exports::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        status = status.max(__fmi2_exports::fmi2EnterInitializationMode(c));
        status = status.max(__fmi2_exports::fmi2ExitInitializationMode(c));
        let mut x = f64::NAN;
        if status == 0 {
            status = __fmi2_exports::fmi2GetReal(c, &0, 1, &mut x);
        }
        __fmi2_exports::fmi2FreeInstance(c);
        if status == 0 {
            Ok(x)
        } else {
            Err(status)
        }
    }
}

#[test]
fn every_uri_form_reaches_the_file() {
    let (_case, dir) = resources(Some("2.5\n"));
    let plain = dir.to_str().unwrap();
    for uri in [
        escaped(&dir, "file://"),
        escaped(&dir, "file:"),
        escaped(&dir, "file://localhost"),
        escaped(&dir, "file://") + "/",
        format!("file://{}", plain.replace(' ', "%20")),
    ] {
        assert_eq!(gain_via_abi(&uri), Ok(2.5), "{uri}");
    }
}

#[test]
fn a_missing_or_bad_file_is_an_error_naming_it() {
    let (_case, dir) = resources(None);
    assert_eq!(gain_via_abi(&escaped(&dir, "file://")), Err(3));
    let mut m = Local::<Reader>::new("r", Some(&dir));
    let e = m.init(0.0).unwrap_err();
    assert_eq!(e.status, Status::Error);
    assert!(
        e.message
            .contains(&format!("{}", dir.join("gain.txt").display())),
        "{}",
        e.message
    );

    let (_case, dir) = resources(Some("two"));
    let mut m = Local::<Reader>::new("r", Some(&dir));
    let e = m.init(0.0).unwrap_err();
    assert!(
        e.message.contains("gain.txt:1: invalid float literal"),
        "{}",
        e.message
    );

    let mut m = Local::<Reader>::new("r", None);
    let e = m.init(0.0).unwrap_err();
    assert!(
        e.message
            .contains("resource `gain.txt` needed but the master gave no fmuResourceLocation"),
        "{}",
        e.message
    );
}

#[test]
fn the_local_harness_reads_it_too() {
    let (_case, dir) = resources(Some("-4"));
    let mut m = Local::<Reader>::new("r", Some(&dir));
    m.init(0.0).unwrap();
    assert_eq!(m.get_real("gain").unwrap(), -4.0);
    assert_eq!(m.step(0.0, 0.1).unwrap(), Status::Ok);
    let e = m.get_real("nope").unwrap_err();
    assert_eq!(e.message, "no variable `nope`");
}
