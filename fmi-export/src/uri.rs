//! The `fmuResourceLocation` argument of `fmi2Instantiate`.
//!
//! FMI 2.0 gives it as a URI (RFC 3986). Masters send `file:///abs/path`,
//! `file:/abs/path` (fmpy, older tools), `file://localhost/abs/path`, with
//! percent-escapes for spaces and non-ASCII characters, sometimes with a
//! trailing slash and sometimes without. All become a local folder path.

use std::path::PathBuf;

/// Turn a resource location URI into the local folder it names.
pub fn resource_dir(uri: &str) -> Result<PathBuf, String> {
    let parsed =
        url::Url::parse(uri).map_err(|e| format!("resource location `{uri}` is not a URI: {e}"))?;
    if parsed.scheme() != "file" {
        return Err(format!(
            "resource location `{uri}`: only file: URIs are supported, not `{}:`",
            parsed.scheme()
        ));
    }
    match parsed.host_str() {
        None | Some("") | Some("localhost") => {}
        Some(host) => {
            return Err(format!(
                "resource location `{uri}` names remote host `{host}`"
            ))
        }
    }
    // `to_file_path` rejects hosts; the host was checked above, so rebuild
    // the URL without it and let the url crate do the percent-decoding.
    let mut local = parsed.clone();
    let _ = local.set_host(None);
    local
        .to_file_path()
        .map_err(|_| format!("resource location `{uri}` is not a local file path"))
}

#[cfg(test)]
mod tests {
    use super::resource_dir;
    use std::path::Path;

    #[test]
    fn accepts_the_forms_masters_send() {
        for (uri, path) in [
            ("file:///tmp/fmu/resources", "/tmp/fmu/resources"),
            ("file:///tmp/fmu/resources/", "/tmp/fmu/resources/"),
            ("file:/tmp/fmu/resources", "/tmp/fmu/resources"),
            ("file://localhost/tmp/fmu/resources", "/tmp/fmu/resources"),
            (
                "file:///tmp/my%20fmu/r%C3%A9sources",
                "/tmp/my fmu/résources",
            ),
        ] {
            assert_eq!(resource_dir(uri).unwrap(), Path::new(path), "{uri}");
        }
    }

    #[test]
    fn rejects_what_is_not_a_local_folder() {
        for uri in [
            "http://example.com/r",
            "file://otherhost/r",
            "not a uri",
            "",
        ] {
            assert!(resource_dir(uri).is_err(), "{uri}");
        }
    }
}
