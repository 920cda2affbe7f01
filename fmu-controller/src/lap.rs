//! Lap detection on the path variable `s*` in [0, 1): the contract's
//! [`kite_interface::path::LapTracker`] (a lap ends where the unwrapped
//! `s*` reaches the next whole number), so that kitesim counts the laps of
//! any controller as this one does.

pub use kite_interface::path::{LapStep, LapTracker};
