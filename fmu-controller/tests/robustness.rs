//! States that once made KiteController panic (found by the C API fuzzer,
//! tests/python/test_fuzz.py): each must be rejected or step without one.

use fmi_export::local::Local;
use fmi_export::Status;
use fmu_controller::KiteController;
use std::path::Path;

/// `state` with the payload bytes from `at` replaced by `x` and the
/// checksum recomputed (the format is documented: anyone can do this).
fn with_f64(state: &[u8], at: usize, x: f64) -> Vec<u8> {
    fmi_export::edit_payload(state, |p| p[at..at + 8].copy_from_slice(&x.to_le_bytes())).unwrap()
}

/// A state whose vehicle deflection limit was changed to a negative value
/// (checksum recomputed) made the allocation's `clamp(-l, l)` panic in the
/// next DoStep. Every float of the payload overwritten by a huge negative
/// value: the state is rejected, or the step is OK or an error, never fatal.
#[test]
fn a_changed_state_with_a_valid_checksum_never_panics() {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/kite");
    let mut c = Local::<KiteController>::new("ctrl", Some(&data));
    for (name, x) in [("kite.x", 110.0), ("kite.z", 40.0), ("kite.vy", 8.0)] {
        c.set_real(name, x).unwrap();
    }
    c.set_real("kite.flow_u", 1.43).unwrap();
    c.set_real("tether.length", 125.0).unwrap();
    c.init(0.0).unwrap();
    c.step(0.0, 0.01).unwrap();
    let state = c.serialize_state().unwrap();
    let payload = fmi_export::payload(&state).unwrap().len();
    let mut rejected = 0;
    for at in 0..payload - 8 {
        match c.restore_state(&with_f64(&state, at, -1e30)) {
            Err(e) => {
                assert_eq!(e.status, Status::Error, "bytes {at}..: {e}");
                rejected += 1;
            }
            Ok(()) => {
                if let Err(e) = c.step(0.01, 0.01) {
                    assert_ne!(e.status, Status::Fatal, "bytes {at}..: {e}");
                }
            }
        }
        c.restore_state(&state).unwrap();
    }
    assert!(rejected > 0);
}
