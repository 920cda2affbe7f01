//! The low-frequency current profile V(z, t) of the paper's eq. 2 (section 3.1).
//!
//! A profile is either the `constant` one (uniform speed along +x) or a table
//! of measured or modelled profiles read from a profile file (the built-in
//! `cnaps` and `adcp` profiles are such files, shipped in the FMU's
//! `resources/`).
//!
//! # Profile file format (CSV, UTF-8)
//! ```text
//! # any number of comment lines starting with '#'
//! time_s,depth_m,u_mps,v_mps
//! 0,0,1.08389,1.15297
//! 0,25,1.06993,1.12713
//! ...
//! ```
//! - one row per (time, depth) bin; the header row names the first four
//!   columns exactly so; further columns are ignored;
//! - `time_s`: seconds since the start of the record, `depth_m`: metres below
//!   the sea surface (positive down); both finite;
//! - rows are grouped by time: times never decrease from one row to the next,
//!   and within one time the depths increase strictly;
//! - `u_mps`, `v_mps`: the two horizontal velocity components (m/s). An empty
//!   field or `NaN` in either marks an invalid bin (as ADCP files mark the
//!   bins near the surface); invalid bins are skipped, every profile needs at
//!   least one valid bin;
//! - a file with a single time is time-invariant.
//!
//! # Direction
//! By default the whole horizontal speed `sqrt(u^2 + v^2)` points along the
//! ground frame's +x (what the paper's authors did: x is the mean flow
//! direction). With `profile.keep_direction` the file's `u_mps` becomes the
//! ground x component and `v_mps` the ground y component.
//!
//! # Interpolation and out-of-range points
//! Linear in depth within each profile, then linear in time between the two
//! profiles around the requested time. A depth above the shallowest valid bin
//! of a profile (including points above the sea surface, depth < 0) takes
//! that bin's value; a depth below the deepest valid bin takes the deepest
//! value (held constant, never extrapolated). [`Clamp`] tells the caller so
//! that it can log it. A time outside the record is an error.

use serde::{Deserialize, Serialize};
use std::path::Path;

/// The largest profile file read: a decade of hourly profiles at 40 depth
/// levels is about 140 MB (the shipped CNAPS file, 245 KB, holds days).
pub const MAX_FILE_BYTES: u64 = 256 << 20;

/// Horizontal velocity (ground x, y) in m/s.
pub type Horizontal = [f64; 2];

/// How a depth was brought into the data range (for logging).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Clamp {
    /// The point is above the sea surface (depth < 0).
    pub above_surface: bool,
    /// The point is shallower than the shallowest valid datum (but in water).
    pub above_data: bool,
    /// The point is deeper than the deepest valid datum.
    pub below_data: bool,
}

impl Clamp {
    fn merge(&mut self, o: Clamp) {
        self.above_surface |= o.above_surface;
        self.above_data |= o.above_data;
        self.below_data |= o.below_data;
    }
}

/// A table of profiles read from a file.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ProfileTable {
    /// File name used in messages.
    pub source: String,
    /// Time of each profile, strictly increasing.
    pub times: Vec<f64>,
    /// Profile p owns the bins `start[p]..start[p + 1]`.
    start: Vec<usize>,
    /// Depth of each valid bin, strictly increasing within a profile.
    depth: Vec<f64>,
    /// Velocity of each valid bin.
    vel: Vec<Horizontal>,
    /// `p1` of the last [`ProfileTable::slice`], tried first.
    #[serde(skip)]
    hint: Hint,
}

/// A search hint: simulation time moves forward in small steps, so the
/// profile interval of the last look-up nearly always holds the next time.
/// It only saves the binary search; the result never depends on it. Atomic
/// (relaxed) so that a shared table stays `Sync`.
#[derive(Debug, Default)]
struct Hint(std::sync::atomic::AtomicUsize);

impl Clone for Hint {
    fn clone(&self) -> Self {
        Hint(self.get().into())
    }
}

impl Hint {
    fn get(&self) -> usize {
        self.0.load(std::sync::atomic::Ordering::Relaxed)
    }
    fn set(&self, i: usize) {
        self.0.store(i, std::sync::atomic::Ordering::Relaxed)
    }
}

/// The low-frequency profile.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub enum Profile {
    /// Uniform speed along +x at every depth and time.
    Constant(f64),
    Table(ProfileTable),
}

/// The two profiles around one time and the weight of the later one.
#[derive(Clone, Copy, Debug)]
pub struct TimeSlice {
    p0: usize,
    p1: usize,
    w: f64,
}

impl Profile {
    /// Velocity at `depth` (m below the surface) and record time `time`.
    pub fn velocity(&self, depth: f64, time: f64) -> Result<(Horizontal, Clamp), String> {
        match self {
            Profile::Constant(u) => Ok(([*u, 0.0], surface_clamp(depth))),
            Profile::Table(t) => {
                let s = t.slice(time)?;
                Ok(t.velocity_in(&s, depth))
            }
        }
    }
}

fn surface_clamp(depth: f64) -> Clamp {
    Clamp {
        above_surface: depth < 0.0,
        ..Clamp::default()
    }
}

impl ProfileTable {
    /// First and last time of the record.
    pub fn time_range(&self) -> (f64, f64) {
        (self.times[0], *self.times.last().unwrap())
    }

    /// Number of profiles.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Always false: a table holds at least one profile.
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// The profiles around `time`; an error names the file and the range.
    pub fn slice(&self, time: f64) -> Result<TimeSlice, String> {
        let (t0, t1) = self.time_range();
        if self.times.len() == 1 {
            return Ok(TimeSlice {
                p0: 0,
                p1: 0,
                w: 0.0,
            });
        }
        if !(t0..=t1).contains(&time) {
            return Err(format!(
                "{}: time {time} s is outside the data ({t0} to {t1} s); \
                 check profile.time_offset and the simulation's start and stop times",
                self.source
            ));
        }
        // First profile strictly after `time`, kept inside 1..len-1.
        let last = self.times.len() - 1;
        let h = self.hint.get();
        let p1 = if (1..=last).contains(&h) && self.times[h - 1] <= time && time < self.times[h] {
            h
        } else {
            self.times.partition_point(|&x| x <= time).clamp(1, last)
        };
        self.hint.set(p1);
        let p0 = p1 - 1;
        let w = (time - self.times[p0]) / (self.times[p1] - self.times[p0]);
        Ok(TimeSlice { p0, p1, w })
    }

    /// Velocity at `depth` in the time slice `s`.
    pub fn velocity_in(&self, s: &TimeSlice, depth: f64) -> (Horizontal, Clamp) {
        let (a, mut clamp) = self.in_profile(s.p0, depth);
        if s.w == 0.0 {
            return (a, clamp);
        }
        let (b, c1) = self.in_profile(s.p1, depth);
        clamp.merge(c1);
        let w = s.w;
        ([a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1])], clamp)
    }

    /// Linear interpolation in depth within profile `p`, held at its ends.
    fn in_profile(&self, p: usize, depth: f64) -> (Horizontal, Clamp) {
        let d = &self.depth[self.start[p]..self.start[p + 1]];
        let v = &self.vel[self.start[p]..self.start[p + 1]];
        let mut clamp = surface_clamp(depth);
        if depth <= d[0] {
            clamp.above_data = depth >= 0.0 && depth < d[0];
            return (v[0], clamp);
        }
        let last = d.len() - 1;
        if depth >= d[last] {
            clamp.below_data = depth > d[last];
            return (v[last], clamp);
        }
        let i = d.partition_point(|&x| x <= depth).clamp(1, last);
        let w = (depth - d[i - 1]) / (d[i] - d[i - 1]);
        let (a, b) = (v[i - 1], v[i]);
        ([a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1])], clamp)
    }

    /// Read a profile file (format in the module documentation), of at
    /// most [`MAX_FILE_BYTES`].
    pub fn read(path: &Path, keep_direction: bool) -> Result<Self, String> {
        let name = path.display().to_string();
        let text = fmi_export::files::read_text(path, MAX_FILE_BYTES)
            .map_err(|e| format!("profile file {e}"))?;
        Self::parse(&name, &text, keep_direction)
    }

    /// Parse the text of a profile file (a leading UTF-8 byte order mark
    /// skipped); `source` names it in messages.
    pub fn parse(source: &str, text: &str, keep_direction: bool) -> Result<Self, String> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut t = ProfileTable {
            source: source.to_string(),
            times: Vec::new(),
            start: vec![0],
            depth: Vec::new(),
            vel: Vec::new(),
            hint: Hint::default(),
        };
        let mut header_seen = false;
        // Line of the first row of the current profile, for messages.
        let mut profile_line = 0;
        let mut last_depth = f64::NEG_INFINITY;
        for (i, raw) in text.lines().enumerate() {
            let line = i + 1;
            let at = |msg: String| format!("profile file `{source}`, line {line}: {msg}");
            let row = raw.trim();
            if row.is_empty() || row.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = row.split(',').map(str::trim).collect();
            if !header_seen {
                if fields.len() < 4 || fields[..4] != ["time_s", "depth_m", "u_mps", "v_mps"] {
                    return Err(at(format!(
                        "expected the header `time_s,depth_m,u_mps,v_mps`, found `{row}`"
                    )));
                }
                header_seen = true;
                continue;
            }
            if fields.len() < 4 {
                return Err(at(format!("expected 4 fields, found {}", fields.len())));
            }
            let time = finite(fields[0], "time_s").map_err(at)?;
            let depth = finite(fields[1], "depth_m").map_err(at)?;
            let (u, v) = (
                optional(fields[2], "u_mps").map_err(at)?,
                optional(fields[3], "v_mps").map_err(at)?,
            );
            match t.times.last() {
                Some(&prev) if time < prev => {
                    return Err(at(format!(
                    "time {time} s is before the previous time {prev} s: times must not decrease"
                )))
                }
                Some(&prev) if time == prev => {
                    if depth <= last_depth {
                        return Err(at(format!(
                            "depth {depth} m does not increase after {last_depth} m within time {time} s"
                        )));
                    }
                }
                _ => {
                    t.close_profile(source, profile_line)?;
                    t.times.push(time);
                    profile_line = line;
                }
            }
            last_depth = depth;
            if let (Some(u), Some(v)) = (u, v) {
                t.depth.push(depth);
                t.vel.push(if keep_direction {
                    [u, v]
                } else {
                    [libm::hypot(u, v), 0.0]
                });
            }
        }
        if !header_seen {
            return Err(format!(
                "profile file `{source}`: no header `time_s,depth_m,u_mps,v_mps` and no data"
            ));
        }
        if t.times.is_empty() {
            return Err(format!("profile file `{source}`: no data rows"));
        }
        t.close_profile(source, profile_line)?;
        Ok(t)
    }

    /// Finish the current profile (if any): it needs a valid bin.
    fn close_profile(&mut self, source: &str, line: usize) -> Result<(), String> {
        if self.times.len() == self.start.len() - 1 {
            return Ok(()); // no open profile
        }
        if self.depth.len() == *self.start.last().unwrap() {
            return Err(format!(
                "profile file `{source}`, line {line}: the profile at time {} s has no valid bin",
                self.times.last().unwrap()
            ));
        }
        self.start.push(self.depth.len());
        Ok(())
    }
}

fn finite(field: &str, what: &str) -> Result<f64, String> {
    match field.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(format!("{what} `{field}` is not a finite number")),
    }
}

/// A velocity component: `None` for an invalid bin (empty or NaN).
fn optional(field: &str, what: &str) -> Result<Option<f64>, String> {
    if field.is_empty() || field.eq_ignore_ascii_case("nan") {
        return Ok(None);
    }
    match field.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(Some(x)),
        _ => Err(format!(
            "{what} `{field}` is neither a finite number nor empty/NaN (invalid bin)"
        )),
    }
}
