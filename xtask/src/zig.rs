//! The build of what ships: every FMU's library and `kitesim` are linked
//! against the symbol versions of glibc 2.17 (Rust's own minimum), so that
//! they load on any Linux with that glibc or newer (RHEL/CentOS 7, Ubuntu
//! 14.04 and on), not only on one as new as the build machine. A host build takes the newest version of each symbol
//! (`hypot@GLIBC_2.35` on a recent glibc); cargo-zigbuild links instead
//! against zig's stubs of the glibc asked for. Both tools come from PyPI,
//! pinned, into `.venv-build`: installed once, then used offline.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The target the shipped binaries are built for (the FMUs' `linux64`).
pub const TARGET: &str = "x86_64-unknown-linux-gnu";
/// The oldest glibc the shipped binaries load on.
pub const GLIBC: &str = "2.17";
const TOOLS: [&str; 2] = ["cargo-zigbuild==0.24.1", "ziglang==0.17.1"];

/// cargo-zigbuild with its zig, ready to build.
pub struct Zig {
    venv: PathBuf,
    /// zig's and cargo-zigbuild's caches, kept under cargo's target
    /// directory rather than in the user's home or the system's /tmp.
    cache: PathBuf,
}

impl Zig {
    /// The pinned tools in `ROOT/.venv-build`, installed there first unless
    /// they already are; caches under `target`.
    pub fn install(root: &Path, target: &Path) -> Result<Zig, String> {
        let venv = root.join(".venv-build");
        crate::venv(&venv, &TOOLS.map(Into::into), &TOOLS.join("\n"))?;
        Ok(Zig {
            venv,
            cache: target.join("zig"),
        })
    }

    /// `cargo-zigbuild SUBCOMMAND --release --target TARGET.GLIBC` in `dir`.
    pub fn cargo(&self, dir: &Path, subcommand: &str) -> Command {
        let mut c = Command::new(self.venv.join("bin").join("cargo-zigbuild"));
        c.current_dir(dir)
            .arg(subcommand)
            .args(["--release", "--target", &format!("{TARGET}.{GLIBC}")])
            // The venv's python finds the venv's zig (`python -m ziglang`).
            .env(
                "CARGO_ZIGBUILD_PYTHON_PATH",
                self.venv.join("bin").join("python"),
            )
            .env("CARGO_ZIGBUILD_CACHE_DIR", &self.cache)
            .env("ZIG_GLOBAL_CACHE_DIR", self.cache.join("global"))
            .env("ZIG_LOCAL_CACHE_DIR", self.cache.join("local"));
        c
    }

    /// Where the binaries built by `cargo` land, under cargo's `target`.
    pub fn out_dir(target: &Path) -> PathBuf {
        target.join(TARGET).join("release")
    }
}
