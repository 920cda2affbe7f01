//! The winch: spool length and speed follow `L' = u`,
//! `u' = (u_cmd - u) / tau`, the command and the acceleration clipped to
//! their optional limits.

use crate::params::WinchParams;

/// `(L', u')` at spool speed `spool` for the command `cmd`.
pub fn spool_rates(wp: &WinchParams, cmd: f64, spool: f64) -> (f64, f64) {
    let mut cmd = cmd;
    if wp.max_speed > 0.0 {
        cmd = cmd.clamp(-wp.max_speed, wp.max_speed);
    }
    let mut acc = (cmd - spool) / wp.time_constant;
    if wp.max_accel > 0.0 {
        acc = acc.clamp(-wp.max_accel, wp.max_accel);
    }
    (spool, acc)
}
