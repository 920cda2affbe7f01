//! `cargo xtask wheel`: one pip-installable wheel,
//! `target/wheels/oceankite-<version>-py3-none-manylinux2014_x86_64.whl`,
//! holding the Python package `python/oceankite`, the shipped `kitesim`
//! (glibc 2.17, as `zig.rs` builds it) in `oceankite/bin/`, every
//! packaged FMU but the layer's test model in `oceankite/fmu/` and the
//! standard scenarios in `oceankite/scenarios/`.
//!
//! A wheel is a zip (PEP 427, the binary distribution format): the
//! package's files, then `<name>-<version>.dist-info/` with METADATA (core
//! metadata 2.1, from `python/pyproject.toml`'s `[project]`), WHEEL (the
//! tag; not purelib, since it holds a binary), entry_points.txt (the
//! `kitesim` script, a wrapper that execs the packaged binary with the
//! packaged FMUs and scenarios) and RECORD (every file's sha256, in
//! unpadded urlsafe base64, and size). The tag `manylinux2014_x86_64`
//! (PEP 599) is glibc 2.17 on x86_64, what the binaries are linked for.
//! Entries carry a fixed date, so the same inputs give the same wheel.

use base64::Engine;
use sha2::{Digest, Sha256};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The import name and distribution name.
pub const NAME: &str = "oceankite";
/// PEP 425 tag: any Python 3, no ABI, glibc 2.17 on x86_64.
pub const TAG: &str = "py3-none-manylinux2014_x86_64";

/// What goes into the wheel, found by the caller.
pub struct Inputs<'a> {
    pub root: &'a Path,
    pub version: &'a str,
    pub kitesim: &'a Path,
    /// The .fmu files to ship.
    pub fmus: Vec<PathBuf>,
}

/// A file of the wheel: its path inside the zip, bytes, and whether it is
/// executable.
struct Entry {
    name: String,
    bytes: Vec<u8>,
    exec: bool,
}

fn read(p: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()))
}

/// Every file under `dir` (sorted, recursively) whose name passes `keep`.
fn files(dir: &Path, keep: &dyn Fn(&Path) -> bool) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n != "__pycache__") {
                out.extend(files(&p, keep)?);
            }
        } else if keep(&p) {
            out.push(p);
        }
    }
    Ok(out)
}

/// `[project]` of python/pyproject.toml, the metadata's one source.
fn project(root: &Path) -> Result<toml::Table, String> {
    let path = root.join("python").join("pyproject.toml");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let doc: toml::Table = text
        .parse()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    match doc.get("project") {
        Some(toml::Value::Table(t)) => Ok(t.clone()),
        _ => Err(format!("{}: no [project] table", path.display())),
    }
}

fn strings(t: &toml::Table, key: &str) -> Vec<String> {
    match t.get(key) {
        Some(toml::Value::Array(a)) => a
            .iter()
            .filter_map(|v| v.as_str().map(str::to_string))
            .collect(),
        _ => Vec::new(),
    }
}

/// Core metadata 2.1 of `[project]` (PEP 621 names) at `version`, with
/// python/README.md as the description.
fn metadata(root: &Path, p: &toml::Table, version: &str) -> Result<String, String> {
    let field = |k: &str| p.get(k).and_then(|v| v.as_str()).unwrap_or_default();
    let mut m = format!(
        "Metadata-Version: 2.1\nName: {NAME}\nVersion: {version}\nSummary: {}\n",
        field("description")
    );
    if let Some(l) = p
        .get("license")
        .and_then(|v| v.get("text"))
        .and_then(|v| v.as_str())
    {
        m += &format!("License: {l}\n");
    }
    m += &format!("Requires-Python: {}\n", field("requires-python"));
    for d in strings(p, "dependencies") {
        m += &format!("Requires-Dist: {d}\n");
    }
    if let Some(toml::Value::Table(extras)) = p.get("optional-dependencies") {
        for (extra, _) in extras {
            m += &format!("Provides-Extra: {extra}\n");
            for d in strings(extras, extra) {
                m += &format!("Requires-Dist: {d}; extra == \"{extra}\"\n");
            }
        }
    }
    let readme = root.join("python").join("README.md");
    m += "Description-Content-Type: text/markdown\n\n";
    m += &std::fs::read_to_string(&readme).map_err(|e| format!("{}: {e}", readme.display()))?;
    Ok(m)
}

/// entry_points.txt: `[project.scripts]` as console scripts.
fn entry_points(p: &toml::Table) -> String {
    let mut s = String::from("[console_scripts]\n");
    if let Some(toml::Value::Table(scripts)) = p.get("scripts") {
        for (name, target) in scripts {
            s += &format!("{name} = {}\n", target.as_str().unwrap_or_default());
        }
    }
    s
}

/// The `__version__` of the Python package must be the workspace's.
fn check_version(root: &Path, version: &str) -> Result<(), String> {
    let path = root.join("python").join(NAME).join("_paths.py");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    if !text.contains(&format!("__version__ = \"{version}\"")) {
        return Err(format!(
            "{}: __version__ is not the workspace's version {version}",
            path.display()
        ));
    }
    Ok(())
}

/// The wheel's files, the dist-info last but RECORD.
fn entries(i: &Inputs) -> Result<Vec<Entry>, String> {
    check_version(i.root, i.version)?;
    let mut out = Vec::new();
    let pkg = i.root.join("python").join(NAME);
    for p in files(&pkg, &|p| p.extension().is_some_and(|x| x == "py"))? {
        let rel = p.strip_prefix(&pkg).map_err(|e| e.to_string())?;
        out.push(Entry {
            name: format!("{NAME}/{}", rel.to_string_lossy()),
            bytes: read(&p)?,
            exec: false,
        });
    }
    out.push(Entry {
        name: format!("{NAME}/bin/kitesim"),
        bytes: read(i.kitesim)?,
        exec: true,
    });
    for f in &i.fmus {
        let file = f
            .file_name()
            .ok_or_else(|| format!("{}: no file name", f.display()))?;
        out.push(Entry {
            name: format!("{NAME}/fmu/{}", file.to_string_lossy()),
            bytes: read(f)?,
            exec: false,
        });
    }
    let scen = i.root.join("scenarios");
    for p in files(&scen, &|p| p.extension().is_some_and(|x| x == "toml"))? {
        let file = p.file_name().unwrap_or_default().to_string_lossy();
        out.push(Entry {
            name: format!("{NAME}/scenarios/{file}"),
            bytes: read(&p)?,
            exec: false,
        });
    }
    let p = project(i.root)?;
    let info = format!("{NAME}-{}.dist-info", i.version);
    let text = |name: &str, s: String| Entry {
        name: format!("{info}/{name}"),
        bytes: s.into_bytes(),
        exec: false,
    };
    out.push(text("METADATA", metadata(i.root, &p, i.version)?));
    out.push(text(
        "WHEEL",
        format!(
            "Wheel-Version: 1.0\nGenerator: cargo xtask wheel\nRoot-Is-Purelib: false\nTag: {TAG}\n"
        ),
    ));
    out.push(text("entry_points.txt", entry_points(&p)));
    Ok(out)
}

/// RECORD: `path,sha256=<urlsafe base64 without padding>,size` per file,
/// and its own line with neither.
fn record(entries: &[Entry], name: &str) -> String {
    let mut r = String::new();
    for e in entries {
        let digest = Sha256::digest(&e.bytes);
        let b64 = base64::engine::general_purpose::URL_SAFE_NO_PAD.encode(digest);
        r += &format!("{},sha256={b64},{}\n", e.name, e.bytes.len());
    }
    r += &format!("{name},,\n");
    r
}

/// The wheel's file name.
pub fn file_name(version: &str) -> String {
    format!("{NAME}-{version}-{TAG}.whl")
}

/// Write the wheel into `dir` (through a temporary name, so that a wheel
/// that exists is complete) and return its path.
pub fn write(i: &Inputs, dir: &Path) -> Result<PathBuf, String> {
    let mut all = entries(i)?;
    let record_name = format!("{NAME}-{}.dist-info/RECORD", i.version);
    let rec = record(&all, &record_name);
    all.push(Entry {
        name: record_name,
        bytes: rec.into_bytes(),
        exec: false,
    });
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(file_name(i.version));
    let tmp = path.with_extension("whl.partial");
    let file = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    for e in &all {
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .last_modified_time(zip::DateTime::default())
            .unix_permissions(if e.exec { 0o755 } else { 0o644 });
        zip.start_file(e.name.as_str(), opts)
            .map_err(|err| format!("{}: {err}", e.name))?;
        zip.write_all(&e.bytes)
            .map_err(|err| format!("{}: {err}", e.name))?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    std::fs::rename(&tmp, &path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn record_lines_hash_in_urlsafe_base64_without_padding() {
        let e = [Entry {
            name: "a/b.py".into(),
            bytes: b"hello".to_vec(),
            exec: false,
        }];
        // sha256("hello") = 2cf24dba...9824, the wheel spec's encoding.
        assert_eq!(
            record(&e, "x.dist-info/RECORD"),
            "a/b.py,sha256=LPJNul-wow4m6DsqxbninhsWHlwfp0JecwQzYpOLmCQ,5\nx.dist-info/RECORD,,\n"
        );
    }

    #[test]
    fn metadata_carries_the_dependencies_and_extras() {
        let d = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(d.path().join("python")).unwrap();
        std::fs::write(
            d.path().join("python/pyproject.toml"),
            "[project]\nname = \"oceankite\"\ndescription = \"kite\"\nrequires-python = \">=3.11\"\n\
             dependencies = [\"fmpy>=0.3\"]\n[project.optional-dependencies]\ndask = [\"dask>=1\", \"distributed>=1\"]\n\
             [project.scripts]\nkitesim = \"oceankite._kitesim:main\"\n",
        )
        .unwrap();
        std::fs::write(d.path().join("python/README.md"), "# oceankite\n").unwrap();
        let p = project(d.path()).unwrap();
        let m = metadata(d.path(), &p, "1.2.3").unwrap();
        for line in [
            "Name: oceankite",
            "Version: 1.2.3",
            "Requires-Python: >=3.11",
            "Requires-Dist: fmpy>=0.3",
            "Provides-Extra: dask",
            "Requires-Dist: distributed>=1; extra == \"dask\"",
        ] {
            assert!(m.lines().any(|l| l == line), "{line} missing in\n{m}");
        }
        assert!(m.ends_with("\n\n# oceankite\n"), "{m}");
        assert_eq!(
            entry_points(&p),
            "[console_scripts]\nkitesim = oceankite._kitesim:main\n"
        );
    }
}
