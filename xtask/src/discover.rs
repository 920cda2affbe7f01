//! Finding, building and asking the FMU crates of a workspace.
//!
//! An FMU crate is a workspace member whose Cargo.toml has
//! `[package.metadata.fmu]` (read from `cargo metadata`). Each is built as a
//! cdylib with `--cfg fmi_export` (no feature to declare), and its library's
//! `fmi_export_package_info` (emitted by `fmi_export::export_fmu!`) gives
//! the modelDescription, documentation and resource list, so nothing here
//! names an FMU crate. A marked crate that does not build, or whose library
//! lacks the function, is an error naming it, never skipped.

use crate::{cargo, run, zig::Zig};
use fmi_export::package::{self, PackageInfo, PackageInfoFn};
use std::path::{Path, PathBuf};

pub struct Workspace {
    pub root: PathBuf,
    /// cargo's target directory (honours CARGO_TARGET_DIR).
    pub target: PathBuf,
    packages: Vec<serde_json::Value>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct FmuCrate {
    pub name: String,
    /// Name of the library target (`fmu_kite` for `fmu-kite`).
    lib: String,
}

impl Workspace {
    /// Read the workspace at `root` with `cargo metadata`.
    pub fn at(root: &Path) -> Result<Workspace, String> {
        let mut c = cargo(root);
        c.args(["metadata", "--no-deps", "--format-version", "1"]);
        let out = c
            .output()
            .map_err(|e| format!("cannot start cargo metadata: {e}"))?;
        if !out.status.success() {
            return Err(format!(
                "cargo metadata failed: {}",
                String::from_utf8_lossy(&out.stderr)
            ));
        }
        let meta: serde_json::Value =
            serde_json::from_slice(&out.stdout).map_err(|e| format!("cargo metadata: {e}"))?;
        let text = |key: &str| {
            meta[key]
                .as_str()
                .map(PathBuf::from)
                .ok_or_else(|| format!("cargo metadata has no {key}"))
        };
        Ok(Workspace {
            root: text("workspace_root")?,
            target: text("target_directory")?,
            packages: meta["packages"].as_array().cloned().unwrap_or_default(),
        })
    }

    /// The crates marked `[package.metadata.fmu]`, by name.
    pub fn fmu_crates(&self) -> Result<Vec<FmuCrate>, String> {
        let mut v = self
            .packages
            .iter()
            .filter(|p| !p["metadata"]["fmu"].is_null())
            .map(|p| {
                let name = p["name"].as_str().unwrap_or_default().to_string();
                let lib = p["targets"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .find(|t| {
                        t["kind"]
                            .as_array()
                            .is_some_and(|k| k.iter().any(|k| k == "lib" || k == "cdylib"))
                    })
                    .and_then(|t| t["name"].as_str())
                    .ok_or_else(|| {
                        format!("{name}: marked [package.metadata.fmu] but has no library")
                    })?;
                Ok(FmuCrate {
                    lib: lib.replace('-', "_"),
                    name,
                })
            })
            .collect::<Result<Vec<_>, String>>()?;
        v.sort_by(|a, b| a.name.cmp(&b.name));
        Ok(v)
    }

    /// The shared library `build` leaves.
    pub fn library(&self, c: &FmuCrate) -> PathBuf {
        Zig::out_dir(&self.target).join(format!(
            "{}{}{}",
            std::env::consts::DLL_PREFIX,
            c.lib,
            std::env::consts::DLL_SUFFIX
        ))
    }

    /// Build `c` as the cdylib that goes into its .fmu and ask it for its
    /// package.
    pub fn build(&self, zig: &Zig, c: &FmuCrate) -> Result<PackageInfo, String> {
        // A cdylib with `--cfg fmi_export`: the only build in which the
        // fmi2* functions get their C names (see fmi_export::export_fmu!).
        // Passed after `--`, the flag reaches this crate alone: its
        // dependencies are those of every other build.
        // The library loads here too: zig links for the host's own target.
        let mut build = zig.cargo(&self.root, "rustc");
        build.args(["--quiet", "--crate-type", "cdylib", "-p", &c.name]);
        build.args(["--", "--cfg", "fmi_export"]);
        run(build).map_err(|e| format!("FMU crate `{}` does not build: {e}", c.name))?;
        let so = self.library(c);
        ask(&so).map_err(|e| format!("FMU crate `{}`: {}: {e}", c.name, so.display()))
    }
}

/// Load the library and call its packaging function.
fn ask(so: &Path) -> Result<PackageInfo, String> {
    // SAFETY: loading an FMU library runs its initialisers, as every FMI
    // master does; the symbol has the type export_fmu! gives it.
    unsafe {
        let lib = libloading::Library::new(so).map_err(|e| e.to_string())?;
        let f = lib
            .get::<PackageInfoFn>(package::SYMBOL.as_bytes())
            .map_err(|e| {
                format!(
                    "no {} (not made by fmi_export::export_fmu!?): {e}",
                    package::SYMBOL
                )
            })?;
        package::read_package_info(*f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A workspace with an ordinary crate, an FMU crate that does not
    /// compile and one that compiles but is no FMU library.
    fn workspace() -> tempfile::TempDir {
        let dir = tempfile::Builder::new()
            .prefix("xtask-discover-")
            .tempdir()
            .unwrap();
        let write = |path: &str, text: &str| {
            let p = dir.path().join(path);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(p, text).unwrap();
        };
        write(
            "Cargo.toml",
            "[workspace]\nresolver = \"2\"\nmembers = [\"[!.]*\"]\nexclude = [\"target\"]\n",
        );
        let krate = |name: &str, marked: bool, body: &str| {
            let meta = if marked {
                "[package.metadata.fmu]\n"
            } else {
                ""
            };
            write(
                &format!("{name}/Cargo.toml"),
                &format!("[package]\nname = \"{name}\"\nversion = \"0.1.0\"\nedition = \"2021\"\n\n{meta}"),
            );
            write(&format!("{name}/src/lib.rs"), body);
        };
        krate("plain-lib", false, "pub fn f() {}\n");
        krate(
            "fmu-broken",
            true,
            "compile_error!(\"broken on purpose\");\n",
        );
        krate("fmu-hollow", true, "pub fn f() {}\n");
        dir
    }

    #[test]
    fn marked_crates_are_found_and_a_failing_one_is_an_error() {
        let dir = workspace();
        let ws = Workspace::at(dir.path()).unwrap();
        let names: Vec<_> = ws
            .fmu_crates()
            .unwrap()
            .into_iter()
            .map(|c| c.name)
            .collect();
        assert_eq!(names, ["fmu-broken", "fmu-hollow"]);
        // The project's own tools and caches.
        let project = Workspace::at(&crate::root()).unwrap();
        let zig = Zig::install(&project.root, &project.target).unwrap();
        // `cargo xtask fmu` on this workspace fails at the first one.
        let e = crate::package(&ws, &zig, &[]).unwrap_err();
        assert!(e.contains("FMU crate `fmu-broken` does not build"), "{e}");
        let crates = ws.fmu_crates().unwrap();
        let e = ws.build(&zig, &crates[1]).unwrap_err();
        assert!(
            e.contains("FMU crate `fmu-hollow`") && e.contains(package::SYMBOL),
            "{e}"
        );
        assert!(!ws.target.join("fmu").exists());
        let e = crate::package(&ws, &zig, &["plain-lib".into()]).unwrap_err();
        assert!(e.contains("`plain-lib` is not an FMU crate"), "{e}");
    }
}
