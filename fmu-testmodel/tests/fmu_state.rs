//! FMU state get/set/free/serialize/deserialize: a restored state continues
//! bit-identically, in the same instance or another; corrupted, truncated
//! and foreign byte strings and foreign state pointers are refused.
mod common;
use common::*;
use fmi_export::{Context, Declarations, DefaultExperiment, Model, ModelInfo, Real, StepFailure};
use serde::{Deserialize, Serialize};
use std::ffi::c_char;

const H: f64 = 0.01;

fn running(name: &str) -> Inst {
    let mut i = Inst::new(name);
    assert_eq!(i.set_real("m", 1.7), OK);
    i.init(0.0);
    i
}

#[test]
fn restoring_a_state_in_the_same_instance_continues_bit_identically() {
    let mut i = running("a");
    trajectory(&mut i, 0, 40, H);
    let s = i.get_state();
    let values = i.all_values();
    let first = trajectory(&mut i, 40, 60, H);
    assert_eq!(i.set_state(s), OK);
    assert_eq!(i.all_values(), values);
    let again = trajectory(&mut i, 40, 60, H);
    assert_eq!(first, again);
    // A state may be restored any number of times.
    assert_eq!(i.set_state(s), OK);
    assert_eq!(trajectory(&mut i, 40, 60, H), first);
    i.free_state(s);
}

#[test]
fn a_serialized_state_continues_bit_identically_in_a_fresh_instance() {
    let mut a = running("a");
    trajectory(&mut a, 0, 40, H);
    let s = a.get_state();
    let bytes = a.serialize(s);
    assert_eq!(a.serialize(s), bytes, "serialization is deterministic");
    a.free_state(s);
    let values = a.all_values();
    let expect = trajectory(&mut a, 40, 60, H);

    // Another instance, still in `instantiated`, takes the state over.
    let mut b = Inst::new("b");
    let (st, s) = b.deserialize(&bytes);
    assert_eq!(st, OK, "{:?}", b.errors());
    assert_eq!(b.set_state(s), OK);
    b.free_state(s);
    assert_eq!(b.all_values(), values);
    assert_eq!(trajectory(&mut b, 40, 60, H), expect);
}

#[test]
fn get_fmu_state_overwrites_a_given_state() {
    let mut i = running("a");
    let mut s = i.get_state();
    trajectory(&mut i, 0, 10, H);
    let before = s;
    assert_eq!(unsafe { fmi::fmi2GetFMUstate(i.c, &mut s) }, OK);
    assert_eq!(s, before, "the same state object is reused");
    let expect = trajectory(&mut i, 10, 10, H);
    assert_eq!(i.set_state(s), OK);
    assert_eq!(trajectory(&mut i, 10, 10, H), expect);
    i.free_state(s);
}

#[test]
fn a_state_from_before_initialization_restores_the_parameters_and_the_mode() {
    let mut i = Inst::new("a");
    assert_eq!(i.set_real("k", 4.0), OK);
    let s = i.get_state();
    i.init(0.0);
    trajectory(&mut i, 0, 5, H);
    assert_eq!(i.set_state(s), OK);
    // Back in `instantiated`: set-up is allowed again, and k kept.
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.real("k"), 4.0);
    assert_eq!(i.real("omega0"), 2.0);
    i.free_state(s);
}

/// A state that one instance serialized, refused by a fresh one.
fn refuses(bytes: &[u8], fragment: &str) {
    let mut i = Inst::new("r");
    let (st, s) = i.deserialize(bytes);
    assert_eq!(
        st,
        ERROR,
        "{} bytes accepted (expected {fragment:?})",
        bytes.len()
    );
    assert!(s.is_null());
    let msg = i.last_error();
    assert!(
        msg.starts_with("fmi2DeSerializeFMUstate: ") && msg.contains(fragment),
        "{msg:?} lacks {fragment:?}"
    );
}

fn good_bytes() -> Vec<u8> {
    let mut a = running("a");
    trajectory(&mut a, 0, 3, H);
    let s = a.get_state();
    let b = a.serialize(s);
    a.free_state(s);
    b
}

#[test]
fn every_single_byte_corruption_is_refused() {
    let good = good_bytes();
    // One instance for all: fmi2DeSerializeFMUstate is allowed in `error`.
    let mut i = Inst::new("r");
    for pos in 0..good.len() {
        for flip in [0x01u8, 0x80, 0xff] {
            let mut bad = good.clone();
            bad[pos] ^= flip;
            let (st, s) = i.deserialize(&bad);
            assert_eq!(st, ERROR, "byte {pos} ^ {flip:#x} accepted");
            assert!(s.is_null());
        }
    }
    let (st, s) = i.deserialize(&good);
    assert_eq!(st, OK, "the good bytes still deserialize");
    i.free_state(s);
}

#[test]
fn truncated_extended_and_garbage_bytes_are_refused() {
    let good = good_bytes();
    let mut i = Inst::new("r");
    for n in 0..good.len() {
        let (st, _) = i.deserialize(&good[..n]);
        assert_eq!(st, ERROR, "truncated to {n} bytes accepted");
    }
    refuses(&good[..good.len() - 1], "truncated");
    refuses(&good[..3], "truncated");
    let mut longer = good.clone();
    longer.push(0);
    refuses(&longer, "1 trailing bytes");
    refuses(b"not a state at all, just text", "bad magic bytes");
    // Seeded garbage (a 64-bit LCG, Knuth's MMIX constants).
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    for len in [1usize, 8, 64, 300, 4096] {
        let garbage: Vec<u8> = (0..len)
            .map(|_| {
                x = x
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (x >> 56) as u8
            })
            .collect();
        refuses(&garbage, "");
    }
    // Garbage behind a correct header: the checksum catches it.
    let mut payload_garbage = good.clone();
    let n = payload_garbage.len();
    payload_garbage[n - 5..].copy_from_slice(b"junk!");
    refuses(&payload_garbage, "checksum mismatch");
}

/// Another model, to make foreign states and state pointers.
#[derive(Clone, Serialize, Deserialize)]
struct Other {
    #[serde(skip, default = "Other::rebuild")]
    y: Real,
}
impl Other {
    fn declare(d: &mut Declarations) -> Real {
        d.real("y").output().depends_on(&[]).build()
    }
    fn rebuild() -> Real {
        Other::declare(&mut Declarations::new())
    }
}
impl Model for Other {
    fn info() -> ModelInfo {
        ModelInfo {
            model_name: "Other",
            model_identifier: "Other",
            description: "a second model for foreign-state tests",
            author: "",
            version: "1",
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                tolerance: 1e-6,
                step_size: 0.1,
            },
            documentation: "",
            resources: &[],
        }
    }
    fn new(d: &mut Declarations) -> Self {
        Other {
            y: Other::declare(d),
        }
    }
    fn initialize(&mut self, ctx: &mut Context) -> Result<(), String> {
        ctx.v[self.y] = 1.0;
        Ok(())
    }
    fn do_step(&mut self, _: &mut Context, _: f64, _: f64) -> Result<(), StepFailure> {
        Ok(())
    }
}
fmi_export::export_fmu!(Other);

#[test]
fn states_of_another_fmu_are_refused() {
    let rec = fmi2_types::logger::Recorder::new();
    let cb = rec.callbacks();
    let g = std::ffi::CString::new(fmi_export::guid::<Other>()).unwrap();
    let o = unsafe {
        __fmi2_exports::fmi2Instantiate(c"o".as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 1)
    };
    assert!(!o.is_null());
    let mut os = std::ptr::null_mut();
    assert_eq!(unsafe { __fmi2_exports::fmi2GetFMUstate(o, &mut os) }, OK);
    let mut size = 0;
    assert_eq!(
        unsafe { __fmi2_exports::fmi2SerializedFMUstateSize(o, os, &mut size) },
        OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe {
            __fmi2_exports::fmi2SerializeFMUstate(o, os, bytes.as_mut_ptr() as *mut c_char, size)
        },
        OK
    );

    refuses(&bytes, "belongs to another FMU or interface version");

    // Its state pointer is refused by every function that takes one.
    let mut i = running("m");
    assert_eq!(i.set_state(os), ERROR);
    assert!(
        i.last_error().contains("FMUstate was not made by this FMU"),
        "{}",
        i.last_error()
    );
    let mut i = running("m");
    assert_eq!(
        unsafe { fmi::fmi2SerializedFMUstateSize(i.c, os, &mut size) },
        ERROR
    );
    assert_eq!(
        unsafe { fmi::fmi2SerializeFMUstate(i.c, os, bytes.as_mut_ptr() as *mut c_char, size) },
        ERROR
    );
    let mut p = os;
    assert_eq!(unsafe { fmi::fmi2FreeFMUstate(i.c, &mut p) }, ERROR);
    assert_eq!(p, os, "a refused free leaves the pointer");
    let mut mine = i.get_state();
    let keep = mine;
    assert_eq!(
        unsafe { __fmi2_exports::fmi2GetFMUstate(o, &mut mine) },
        ERROR,
        "no overwriting another FMU's state"
    );
    assert_eq!(mine, keep);

    assert_eq!(unsafe { __fmi2_exports::fmi2FreeFMUstate(o, &mut os) }, OK);
    unsafe { __fmi2_exports::fmi2FreeInstance(o) };
    i.free_state(mine);
}

#[test]
fn states_move_between_instances_of_the_same_fmu() {
    let mut a = running("a");
    trajectory(&mut a, 0, 7, H);
    let s = a.get_state();
    let expect = trajectory(&mut a, 7, 5, H);
    let mut b = Inst::new("b");
    assert_eq!(b.set_state(s), OK);
    assert_eq!(trajectory(&mut b, 7, 5, H), expect);
    b.free_state(s);
}
