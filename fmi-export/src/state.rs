//! FMU states: `fmi2GetFMUstate` copies and their serialized form.
//!
//! A serialized state is
//! `MAGIC (8 bytes) | guid length (u32 LE) | guid | payload length (u64 LE) |
//! CRC-32 of the payload (u32 LE) | payload (postcard)`.
//! Deserialisation checks every part, so a truncated, corrupted or foreign
//! byte string (another model's, another interface version's) is rejected
//! with a message instead of being trusted.

use crate::instance::Sim;
use crate::vars::{Causality, Declarations, Kind};
use crate::Model;

const MAGIC: &[u8; 8] = b"KFMUST01";

/// What an `fmi2FMUstate` pointer points to. `tag` guards against a pointer
/// from another model type being passed in; `repr(C)` keeps it the first
/// field for every `M`, so it is read from the same place whatever model
/// made the pointer (Rust may otherwise reorder fields per `M`).
#[repr(C)]
pub(crate) struct Snapshot<M> {
    tag: u64,
    pub(crate) sim: Sim<M>,
}

impl<M: Model> Snapshot<M> {
    pub(crate) fn new(sim: Sim<M>, guid: &str) -> Self {
        Snapshot {
            tag: tag_of(guid),
            sim,
        }
    }
    pub(crate) fn is_of(&self, guid: &str) -> bool {
        self.tag == tag_of(guid)
    }
}

fn tag_of(guid: &str) -> u64 {
    guid.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x100_0000_01b3)
    })
}

/// Where the payload of the serialized state `bytes` starts, if its header
/// is complete.
fn payload_start(bytes: &[u8]) -> Option<usize> {
    let glen = u32::from_le_bytes(bytes.get(8..12)?.try_into().ok()?) as usize;
    let start = (8 + 4 + 8 + 4usize).checked_add(glen)?;
    (bytes.len() >= start).then_some(start)
}

/// The payload of the serialized state `bytes` (`None`: no complete header).
pub fn payload(bytes: &[u8]) -> Option<&[u8]> {
    Some(&bytes[payload_start(bytes)?..])
}

/// `bytes` with `edit` applied to its payload and the checksum recomputed
/// (`None`: no complete header). The format is documented, so anyone can do
/// this: tests and fuzzers use it to show that a decoded state is checked,
/// not trusted.
pub fn edit_payload(bytes: &[u8], edit: impl FnOnce(&mut [u8])) -> Option<Vec<u8>> {
    let start = payload_start(bytes)?;
    let mut out = bytes.to_vec();
    edit(&mut out[start..]);
    let crc = crc32fast::hash(&out[start..]);
    out[start - 4..start].copy_from_slice(&crc.to_le_bytes());
    Some(out)
}

pub(crate) fn serialize<M: Model>(sim: &Sim<M>, guid: &str) -> Result<Vec<u8>, String> {
    let payload =
        postcard::to_allocvec(sim).map_err(|e| format!("cannot serialize the state: {e}"))?;
    let mut out = Vec::with_capacity(payload.len() + 64);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

pub(crate) fn deserialize<M: Model>(bytes: &[u8], guid: &str) -> Result<Sim<M>, String> {
    let mut r = Reader { bytes, pos: 0 };
    if r.take(8)? != MAGIC {
        return Err("not a serialized state of this FMU (bad magic bytes)".into());
    }
    let glen = u32::from_le_bytes(r.take(4)?.try_into().unwrap()) as usize;
    let their_guid = r.take(glen)?;
    if their_guid != guid.as_bytes() {
        return Err(format!(
            "the state belongs to another FMU or interface version (guid {}, this FMU is {guid})",
            String::from_utf8_lossy(their_guid)
        ));
    }
    let plen = u64::from_le_bytes(r.take(8)?.try_into().unwrap()) as usize;
    let crc = u32::from_le_bytes(r.take(4)?.try_into().unwrap());
    let payload = r.take(plen)?;
    if r.pos != bytes.len() {
        return Err(format!(
            "{} trailing bytes after the state",
            bytes.len() - r.pos
        ));
    }
    if crc32fast::hash(payload) != crc {
        return Err("the state is corrupted (checksum mismatch)".into());
    }
    postcard::from_bytes(payload).map_err(|e| format!("the state does not decode: {e}"))
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|e| *e <= self.bytes.len());
        let end =
            end.ok_or_else(|| format!("the state is truncated ({} bytes)", self.bytes.len()))?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
}

/// Check a decoded state before it is used: the checksum only proves that
/// the bytes are the ones written, not that they were written by this FMU
/// (the format is documented, so anyone can recompute it). A state must have
/// this FMU's storage shape, a finite time, a model state its own check
/// accepts, and parameters and inputs that `fmi2Set*` would have accepted.
/// Variable handles cannot be in it: they do not serialize (a model
/// rebuilds them by declaring again), so no index comes from the bytes.
pub(crate) fn check_decoded<M: Model>(sim: &Sim<M>, decl: &Declarations) -> Result<(), String> {
    if !sim.values.matches(decl) {
        return Err("the state's variables do not match this FMU".into());
    }
    sim.model.check_state()?;
    if !sim.time.is_finite() || sim.stop_time.is_some_and(|t| !t.is_finite()) {
        return Err(format!(
            "the state's time {} or stop time {:?} is not finite",
            sim.time, sim.stop_time
        ));
    }
    for v in decl.variables() {
        if !matches!(v.causality, Causality::Parameter | Causality::Input) {
            continue;
        }
        let x = match v.kind {
            Kind::Real => sim.values.real_slot(v.slot),
            Kind::Integer => sim.values.int_slot(v.slot) as f64,
            _ => continue,
        };
        if !x.is_finite() || v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
            return Err(format!(
                "the state's `{}` (value reference {}) = {x} is not finite or outside its range",
                v.name, v.vr
            ));
        }
    }
    Ok(())
}
