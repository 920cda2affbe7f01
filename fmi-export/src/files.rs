//! Reading the text files a model or a master is given (profiles, scenario
//! files, model descriptions), bounded: a path to a device or a FIFO
//! (`/dev/zero`), or a file far larger than its kind ever is, is an error,
//! not a read until memory runs out or a wait for ever.

use std::io::Read;
use std::path::Path;

/// The text of the regular file `path` of at most `max` bytes, without a
/// leading UTF-8 byte order mark; errors name the file.
pub fn read_text(path: &Path, max: u64) -> Result<String, String> {
    let err = |m: String| format!("{}: {m}", path.display());
    // Before opening: opening a FIFO waits for a writer.
    let cannot = |e: std::io::Error| err(format!("cannot read: {e}"));
    let meta = std::fs::metadata(path).map_err(cannot)?;
    if !meta.is_file() {
        return Err(err("not a regular file".into()));
    }
    if meta.len() > max {
        return Err(err(format!(
            "{} bytes, above the limit of {max} bytes for this file",
            meta.len()
        )));
    }
    let f = std::fs::File::open(path).map_err(cannot)?;
    let mut bytes = Vec::new();
    f.take(max + 1).read_to_end(&mut bytes).map_err(cannot)?;
    if bytes.len() as u64 > max {
        return Err(err(format!("grew above {max} bytes while read")));
    }
    let text = String::from_utf8(bytes).map_err(|e| err(format!("not UTF-8 text: {e}")))?;
    Ok(match text.strip_prefix('\u{feff}') {
        Some(rest) => rest.to_string(),
        None => text,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_large_files_and_byte_order_marks() {
        let e = read_text(Path::new("/dev/zero"), 1024).unwrap_err();
        assert_eq!(e, "/dev/zero: not a regular file");
        let d = tempfile::tempdir().unwrap();
        let p = d.path().join("t.txt");
        std::fs::write(&p, "\u{feff}a = 1\n").unwrap();
        assert_eq!(read_text(&p, 1024).unwrap(), "a = 1\n");
        let e = read_text(&p, 4).unwrap_err();
        assert!(
            e.ends_with("t.txt: 9 bytes, above the limit of 4 bytes for this file"),
            "{e}"
        );
        std::fs::write(&p, b"\xff\xfe").unwrap();
        assert!(read_text(&p, 1024).unwrap_err().contains("not UTF-8"));
    }
}
