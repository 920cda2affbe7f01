//! What `cargo xtask fmu` packages besides the binary, asked of the binary
//! itself: `export_fmu!` adds one C function that is not part of FMI,
//! [`SYMBOL`], returning [`PackageInfo`] as JSON. The packaging tool loads
//! each built FMU library and calls it, so it needs no dependency on (and
//! no edit for) any FMU crate.

use crate::{Model, ModelInfo};
use serde::{Deserialize, Serialize};
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Name of the packaging function in the FMU library.
pub const SYMBOL: &str = "fmi_export_package_info";

/// Signature of [`SYMBOL`]: writes the JSON and a NUL into `buf` when
/// `size` is large enough and returns the size it needs (bytes including
/// the NUL); 0 if the model panicked.
pub type PackageInfoFn = unsafe extern "C" fn(buf: *mut c_char, size: usize) -> usize;

/// Everything an `.fmu` holds besides the binary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PackageInfo {
    pub model_identifier: String,
    pub model_description: String,
    pub documentation: String,
    /// Paths relative to the workspace root; each lands in `resources/`
    /// under its file name.
    pub resources: Vec<String>,
}

/// The package of model `M`.
pub fn package_info<M: Model>() -> PackageInfo {
    let info: ModelInfo = M::info();
    PackageInfo {
        model_identifier: info.model_identifier.to_string(),
        model_description: crate::model_description::<M>(),
        documentation: crate::documentation::<M>(),
        resources: info.resources.iter().map(|r| r.to_string()).collect(),
    }
}

/// The body of [`SYMBOL`] for model `M`.
///
/// # Safety
/// `buf` is NULL or points to `size` writable bytes.
pub unsafe fn write_package_info<M: Model>(buf: *mut c_char, size: usize) -> usize {
    let json = catch_unwind(AssertUnwindSafe(|| {
        serde_json::to_string(&package_info::<M>()).unwrap_or_default()
    }));
    let Ok(json) = json else { return 0 };
    if json.is_empty() {
        return 0;
    }
    let needed = json.len() + 1;
    if !buf.is_null() && size >= needed {
        std::ptr::copy_nonoverlapping(json.as_ptr(), buf as *mut u8, json.len());
        *buf.add(json.len()) = 0;
    }
    needed
}

/// Ask a loaded FMU library for its package: the caller's side of
/// [`SYMBOL`].
///
/// # Safety
/// `f` is [`SYMBOL`] of an FMU built with this crate.
pub unsafe fn read_package_info(f: PackageInfoFn) -> Result<PackageInfo, String> {
    let needed = f(std::ptr::null_mut(), 0);
    if needed == 0 {
        return Err(format!("{SYMBOL} failed (the model panicked)"));
    }
    let mut buf = vec![0u8; needed];
    if f(buf.as_mut_ptr() as *mut c_char, needed) != needed {
        return Err(format!("{SYMBOL} changed its answer between two calls"));
    }
    buf.pop();
    let json = String::from_utf8(buf).map_err(|e| format!("{SYMBOL}: {e}"))?;
    serde_json::from_str(&json).map_err(|e| format!("{SYMBOL}: {e}"))
}
