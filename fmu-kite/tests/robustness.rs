//! Inputs that once made KitePlant hang or panic (found by the C API fuzzer,
//! tests/python/test_fuzz.py): each must be an FMI error naming its cause.

use fmi_export::local::Local;
use fmi_export::Status;
use fmu_kite::KitePlant;
use std::path::Path;
use std::time::{Duration, Instant};

fn plant() -> Local<KitePlant> {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/kite");
    let mut k = Local::new("kite", Some(&data));
    for i in 1..=fmu_kite::N_QUERY {
        k.set_real(&format!("flow[{i}].u"), 1.43).unwrap();
    }
    k
}

#[test]
fn a_max_step_below_its_declared_minimum_is_rejected_when_set() {
    let mut k = plant();
    let e = k.set_real("solver.max_step", 1e-300).unwrap_err();
    assert_eq!(e.status, Status::Error);
    assert!(
        e.message.contains("solver.max_step") && e.message.contains("range"),
        "{e}"
    );
}

/// `ceil(h / max_step)` saturated to usize::MAX sub-steps: DoStep never
/// returned. A step beyond the sub-step budget is an error, at once.
#[test]
fn a_step_beyond_the_sub_step_budget_is_an_error_not_a_hang() {
    let mut k = plant();
    k.set_real("solver.max_step", fmu_kite::params::MIN_MAX_STEP)
        .unwrap();
    k.init(0.0).unwrap();
    let start = Instant::now();
    let e = k.step(0.0, 10.0).unwrap_err();
    assert_eq!(e.status, Status::Error);
    assert!(e.message.contains("solver.max_step"), "{e}");
    let mut k = plant();
    k.init(0.0).unwrap();
    let e = k.step(0.0, 1e9).unwrap_err();
    assert!(e.message.contains("sub-steps"), "{e}");
    assert!(start.elapsed() < Duration::from_secs(5));
}

/// `state` with payload byte `at` set to `b` and the checksum recomputed.
fn with_byte(state: &[u8], at: usize, b: u8) -> Vec<u8> {
    fmi_export::edit_payload(state, |p| p[at] = b).unwrap()
}

/// A state with one payload byte changed and its CRC-32 recomputed was
/// accepted, and the next DoStep indexed the values with a handle read from
/// the bytes (`index out of bounds: the len is 293`). A decoded state is
/// checked before it is used: every such state is rejected or steps
/// without a panic.
#[test]
fn a_changed_state_with_a_valid_checksum_never_panics() {
    let mut k = plant();
    k.init(0.0).unwrap();
    for i in 0..3 {
        k.step(i as f64 * 0.01, 0.01).unwrap();
    }
    let state = k.serialize_state().unwrap();
    let payload = fmi_export::payload(&state).unwrap().len();
    assert_eq!(with_byte(&state, 0, state[state.len() - payload]), state);
    let (mut rejected, mut stepped) = (0, 0);
    for at in 0..payload {
        let old = state[state.len() - payload + at];
        // Bit 6: a varint length or index moves by 64, a float changes.
        {
            let b = old ^ 0x40;
            match k.restore_state(&with_byte(&state, at, b)) {
                Err(e) => {
                    assert_eq!(e.status, Status::Error, "byte {at} = {b}: {e}");
                    rejected += 1;
                }
                Ok(()) => {
                    if let Err(e) = k.step(0.03, 0.01) {
                        assert_ne!(e.status, Status::Fatal, "byte {at} = {b}: {e}");
                    }
                    stepped += 1;
                }
            }
            // Back to the saved state (also the way out of `error`).
            k.restore_state(&state).unwrap();
        }
    }
    assert!(
        rejected > 0 && stepped > 0,
        "{rejected} rejected, {stepped} stepped"
    );
}
