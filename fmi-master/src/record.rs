//! What a run writes: `results.csv`, every output of the system at the
//! output interval (the columns are the system's outputs, in member and
//! declaration order), streamed to the file: nothing of it is kept in
//! memory.

use crate::master::{Demand, Observer, Store};
use crate::md::VarType;
use std::io::Write;
use std::path::{Path, PathBuf};

pub struct Recorder {
    csv: Option<std::io::BufWriter<std::fs::File>>,
    csv_error: Option<String>,
    every: u64,
    header_written: bool,
    column_slots: Vec<(VarType, usize)>,
    /// Reused buffer of one CSV row.
    field: Vec<u8>,
}

impl Recorder {
    /// `csv_path`: where to stream results (None = no CSV); `every`: record
    /// a row every so many communication steps.
    pub fn new(csv_path: Option<&Path>, every: u64) -> Result<Recorder, String> {
        let csv = match csv_path {
            Some(p) => Some(std::io::BufWriter::with_capacity(
                1 << 20,
                std::fs::File::create(p).map_err(|e| format!("{}: {e}", p.display()))?,
            )),
            None => None,
        };
        Ok(Recorder {
            csv,
            csv_error: None,
            every: every.max(1),
            header_written: false,
            column_slots: Vec::new(),
            field: Vec::new(),
        })
    }

    /// One CSV row, built in a reused buffer: numbers as they are, text
    /// quoted where RFC 4180 needs it.
    fn write_row(&mut self, t: f64, store: &Store) {
        let Some(w) = self.csv.as_mut() else { return };
        let row = &mut self.field;
        row.clear();
        if !self.header_written {
            row.extend_from_slice(b"time");
            for (n, _) in &store.columns {
                row.push(b',');
                push_text(row, n.as_bytes());
            }
            row.push(b'\n');
            self.header_written = true;
            self.column_slots = store.column_slots();
        }
        row.extend_from_slice(ryu::Buffer::new().format(t).as_bytes());
        let mut text = Vec::new();
        for &slot in &self.column_slots {
            row.push(b',');
            if slot.0 == VarType::String {
                text.clear();
                store.write_text(slot, &mut text);
                push_text(row, &text);
            } else {
                store.write_text(slot, row);
            }
        }
        row.push(b'\n');
        if let Err(e) = w.write_all(row) {
            self.csv_error.get_or_insert(e.to_string());
        }
    }

    /// Flush the CSV; Err if any write failed.
    pub fn finish(&mut self) -> Result<(), String> {
        if let Some(w) = self.csv.as_mut() {
            if let Err(e) = w.flush() {
                self.csv_error.get_or_insert(e.to_string());
            }
        }
        match self.csv_error.take() {
            Some(e) => Err(format!("writing results.csv: {e}")),
            None => Ok(()),
        }
    }
}

impl Observer for Recorder {
    /// Every output at the rows, nothing in between.
    fn demand(&self) -> Option<Demand> {
        Some(Demand {
            every: self.every,
            always: Vec::new(),
        })
    }

    fn sample(&mut self, k: u64, t: f64, store: &Store) {
        if k % self.every == 0 {
            self.write_row(t, store);
        }
    }
}

/// Write `bytes` to `path` through a temporary name, so that a file that
/// exists is complete.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let tmp = partial(path);
    let mut f = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    f.write_all(bytes)
        .map_err(|e| format!("{}: {e}", tmp.display()))?;
    drop(f);
    std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}

pub fn partial(path: &Path) -> PathBuf {
    let mut s = path.as_os_str().to_owned();
    s.push(".partial");
    PathBuf::from(s)
}

/// A text field, quoted if it holds a comma, quote or line break.
fn push_text(row: &mut Vec<u8>, text: &[u8]) {
    if text
        .iter()
        .any(|c| matches!(c, b',' | b'"' | b'\n' | b'\r'))
    {
        row.push(b'"');
        for &c in text {
            if c == b'"' {
                row.push(b'"');
            }
            row.push(c);
        }
        row.push(b'"');
    } else {
        row.extend_from_slice(text);
    }
}
