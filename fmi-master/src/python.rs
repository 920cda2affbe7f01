//! FMUs whose binary embeds CPython (pythonfmu's): the binary leaves the
//! `Py*` symbols undefined, expecting its host to have libpython loaded
//! (as fmpy, itself a Python program, has). [`needs_python`] reads the
//! binary's dynamic symbols; [`load_libpython`] finds a Python 3 (the one
//! given, else `python3`, then `python`, on PATH), asks it where its
//! shared libpython is, and loads that library with RTLD_GLOBAL before the
//! FMU's binary is loaded, so that the binary's symbols resolve to it.
//!
//! The embedded interpreter is initialised by the FMU (Py_Initialize) with
//! this process as its program, so it finds its standard library only
//! through the prefix compiled into libpython, and a virtual environment's
//! packages not at all. So PYTHONHOME (the Python's base prefix) is set
//! when its standard library is not where libpython would look, and
//! PYTHONPATH (the environment's site-packages, for the packages the
//! model imports, e.g. numpy) when the Python is a virtual environment;
//! each only if unset, and once a process (the values stay set, so a later
//! FMU finds them set). The `pythonfmu` package itself need not be in that
//! Python: `pythonfmu build` copies it into the FMU's `resources/`, which
//! the binary puts on `sys.path`; only an FMU without that copy needs a
//! Python that has it. These are the only
//! changes to the process besides the library itself, which is never
//! unloaded (RTLD_NODELETE: the interpreter's threads and exit handlers
//! outlive any one FMU).

use serde::Deserialize;
use std::path::{Path, PathBuf};

/// Whether the shared library at `so` needs a host-loaded libpython:
/// it has undefined dynamic symbols of the Python C API.
/// A file that is no shared library needs none: loading it says what it
/// is.
pub fn needs_python(so: &Path) -> Result<bool, String> {
    let data = std::fs::read(so).map_err(|e| format!("{}: {e}", so.display()))?;
    Ok(needs_python_bytes(&data))
}

/// What a Python says of itself (the answer of [`QUERY`]).
#[derive(Debug, Deserialize)]
struct Facts {
    version: String,
    libdir: String,
    instsoname: String,
    ldlibrary: String,
    prefix: String,
    base_prefix: String,
    /// Where libpython looks for the standard library by default.
    stdlib_default: String,
    stdlib: String,
    site: Vec<String>,
    /// The folder holding the `pythonfmu` package, if it can be imported.
    pythonfmu: Option<String>,
}

/// Asked of the Python in a subprocess; prints [`Facts`] as JSON.
const QUERY: &str = r#"
import importlib.util, json, os, site, sys, sysconfig
v = lambda k: sysconfig.get_config_var(k) or ""
spec = importlib.util.find_spec("pythonfmu")
print(json.dumps({
    "version": sys.version.split()[0],
    "libdir": v("LIBDIR"), "instsoname": v("INSTSONAME"), "ldlibrary": v("LDLIBRARY"),
    "prefix": sys.prefix, "base_prefix": sys.base_prefix,
    "stdlib_default": v("LIBDEST"), "stdlib": os.path.dirname(os.__file__),
    "site": site.getsitepackages() if hasattr(site, "getsitepackages") else [],
    "pythonfmu": os.path.dirname(os.path.dirname(spec.origin)) if spec and spec.origin else None,
}))
"#;

/// The Python to use: `given`, else `python3`, then `python`, on PATH.
fn find_python(given: Option<&Path>) -> Result<PathBuf, String> {
    if let Some(p) = given {
        return if p.is_file() {
            Ok(p.to_path_buf())
        } else {
            Err(format!("--python {}: no such file", p.display()))
        };
    }
    let path = std::env::var_os("PATH").unwrap_or_default();
    for name in ["python3", "python"] {
        for dir in std::env::split_paths(&path) {
            let p = dir.join(name);
            if p.is_file() {
                return Ok(p);
            }
        }
    }
    Err(
        "no python3 or python on PATH (install a Python 3 with pythonfmu, or give --python PATH)"
            .into(),
    )
}

fn ask(python: &Path) -> Result<Facts, String> {
    let o = std::process::Command::new(python)
        .args(["-c", QUERY])
        .stdin(std::process::Stdio::null())
        .output()
        .map_err(|e| format!("{}: cannot run it: {e}", python.display()))?;
    let text = String::from_utf8_lossy(&o.stdout);
    if !o.status.success() {
        let err = String::from_utf8_lossy(&o.stderr);
        let last = err.lines().last().unwrap_or("").trim();
        return Err(format!(
            "{}: is it a Python 3? it failed ({}){}",
            python.display(),
            o.status,
            if last.is_empty() {
                String::new()
            } else {
                format!(": {last}")
            }
        ));
    }
    serde_json::from_str(text.trim()).map_err(|e| {
        format!(
            "{}: unexpected answer ({e}); is it a Python 3?",
            python.display()
        )
    })
}

/// The first existing shared libpython among where a Python's build puts
/// it (its base prefix's lib/ first: a relocated Python's LIBDIR is where
/// it was built).
fn libpython(f: &Facts) -> Option<PathBuf> {
    let dirs = [
        Path::new(&f.base_prefix).join("lib"),
        PathBuf::from(&f.libdir),
    ];
    let names = [&f.instsoname, &f.ldlibrary];
    names
        .iter()
        .filter(|n| n.contains(".so"))
        .flat_map(|n| dirs.iter().map(move |d| d.join(n)))
        .find(|p| p.is_file())
}

fn same_dir(a: &str, b: &str) -> bool {
    match (Path::new(a).canonicalize(), Path::new(b).canonicalize()) {
        (Ok(x), Ok(y)) => x == y,
        _ => a == b,
    }
}

/// Set `key` to `value` unless it is set.
fn set_if_unset(key: &str, value: &std::ffi::OsStr) {
    if std::env::var_os(key).is_none() {
        // The process's environment: read by the interpreter at
        // Py_Initialize, which the FMU calls later.
        std::env::set_var(key, value);
    }
}

/// Whether the binary in `data` (a shared library's bytes) needs a
/// host-loaded libpython; see [`needs_python`].
pub fn needs_python_bytes(data: &[u8]) -> bool {
    use object::{Object, ObjectSymbol};
    object::File::parse(data).is_ok_and(|file| {
        file.dynamic_symbols().any(|s| {
            s.is_undefined()
                && s.name()
                    .is_ok_and(|n| n.starts_with("Py") || n.starts_with("_Py"))
        })
    })
}

/// Whether [`load_libpython`] would find what it needs (a Python 3 with
/// a shared libpython, that imports pythonfmu unless the FMU brings its
/// own: `bundled`), without loading anything; `Ok` holds which Python and
/// library.
pub fn probe(python: Option<&Path>, bundled: bool) -> Result<String, String> {
    let (exe, f, lib) = resolve(python, bundled)?;
    Ok(format!(
        "{} (Python {}), {}",
        exe.display(),
        f.version,
        lib.display()
    ))
}

/// The Python, what it says of itself, and its shared libpython.
fn resolve(python: Option<&Path>, bundled: bool) -> Result<(PathBuf, Facts, PathBuf), String> {
    let exe = find_python(python)?;
    let f = ask(&exe)?;
    let who = format!("{} (Python {})", exe.display(), f.version);
    if !f.version.starts_with('3') {
        return Err(format!("{who}: not a Python 3"));
    }
    if f.pythonfmu.is_none() && !bundled {
        return Err(format!(
            "{who} has no pythonfmu package, and the FMU brings none (no resources/pythonfmu/): `{} -m pip install pythonfmu`, or give --python PATH of a Python that has it",
            exe.display()
        ));
    }
    let lib = libpython(&f).ok_or_else(|| {
        format!(
            "{who} has no shared libpython ({} in {} or {}/lib), which the FMU's binary needs: use a Python built with --enable-shared (pyenv: PYTHON_CONFIGURE_OPTS=--enable-shared), or give --python PATH",
            if f.instsoname.is_empty() { "libpython3.so" } else { &f.instsoname },
            f.libdir,
            f.base_prefix
        )
    })?;
    Ok((exe, f, lib))
}

/// Load the shared libpython of `python` (or of the Python on PATH) with
/// RTLD_GLOBAL, after checking that it can import pythonfmu unless the FMU
/// brings its own (`bundled`); errors name what is missing.
pub fn load_libpython(python: Option<&Path>, bundled: bool) -> Result<libloading::Library, String> {
    let (exe, f, lib) = resolve(python, bundled)?;
    let who = format!("{} (Python {})", exe.display(), f.version);
    if !same_dir(&f.stdlib_default, &f.stdlib) {
        set_if_unset("PYTHONHOME", f.base_prefix.as_ref());
    }
    if f.prefix != f.base_prefix {
        let paths = std::env::join_paths(&f.site).map_err(|e| format!("{who}: {e}"))?;
        set_if_unset("PYTHONPATH", &paths);
    }
    use libloading::os::unix::{Library, RTLD_GLOBAL, RTLD_NOW};
    // Never unloaded: see the module documentation. (dlfcn.h's values.)
    #[cfg(target_os = "macos")]
    const RTLD_NODELETE: std::ffi::c_int = 0x80;
    #[cfg(not(target_os = "macos"))]
    const RTLD_NODELETE: std::ffi::c_int = 0x1000;
    // SAFETY: loading libpython runs its initialisers, which start no
    // interpreter (the FMU does, with Py_Initialize).
    let l = unsafe { Library::open(Some(&lib), RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE) }
        .map_err(|e| format!("{who}: cannot load {}: {e}", lib.display()))?;
    Ok(l.into())
}
