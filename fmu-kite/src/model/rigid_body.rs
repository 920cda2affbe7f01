//! The translational bodies and the kite's rotation:
//! - `m_j x_j'' = F_j` for the tether nodes and the kite's centre of mass,
//!   the kite's `F = R F_hydro + (B - m g) z + F_tether` (ground);
//! - Euler's equations `I w' = M - w x I w` with the full inertia tensor,
//!   M the hydrodynamic, buoyancy and tether moments (body);
//! - the attitude quaternion (body to ground) `q' = q (0, w) / 2`.

use super::layout::arr3;
use super::tether::LinkConstants;
use kite_vehicle::Vehicle;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// Translational masses of an interior tether node (two half links) and of
/// the kite body (the kite and half of the last link).
pub fn body_masses(veh: &Vehicle, lc: &LinkConstants) -> (f64, f64) {
    (lc.mass, veh.mass + 0.5 * lc.mass)
}

/// Body-to-ground rotation of the quaternion at `y[i..i + 4]`.
pub fn rotation(y: &[f64], i: usize) -> Matrix3<f64> {
    let q = Quaternion::new(y[i], y[i + 1], y[i + 2], y[i + 3]);
    UnitQuaternion::new_unchecked(q)
        .to_rotation_matrix()
        .into_inner()
}

/// Scale the quaternion `q` to unit length.
pub fn normalize_quaternion(q: &mut [f64]) {
    let norm = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    for v in q {
        *v /= norm;
    }
}

/// Net of gravity and buoyancy (ground; the weight acts at the centre of
/// mass) and the buoyancy's moment about it (body) at attitude `r`.
pub fn weight_and_buoyancy(veh: &Vehicle, r: &Matrix3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let up_body = r.row(2).transpose();
    let buoy = veh.buoyancy();
    let force = Vector3::new(0.0, 0.0, buoy - veh.weight());
    (force, veh.buoyancy_centre.cross(&(buoy * up_body)))
}

/// `dx = v` and `dv = F / m` in place: `dv` holds the node forces and gets
/// the accelerations; the kite body's force is `f_kite`.
pub fn translation(
    dx: &mut [[f64; 3]],
    dv: &mut [[f64; 3]],
    v: &[[f64; 3]],
    (node_mass, kite_mass): (f64, f64),
    f_kite: &Vector3<f64>,
) {
    let n = dv.len();
    let inv_node = 1.0 / node_mass;
    for f in &mut dv[..n - 1] {
        *f = f.map(|c| c * inv_node);
    }
    dv[n - 1] = arr3(&(f_kite * (1.0 / kite_mass)));
    for (d, v) in dx.iter_mut().zip(v) {
        *d = *v;
    }
}

/// `q' = q (0, w) / 2` into `dq` for the quaternion `q` and body rates `w`.
pub fn quaternion_rate(q: &[f64], w: &Vector3<f64>, dq: &mut [f64]) {
    let (qw, qx, qy, qz) = (q[0], q[1], q[2], q[3]);
    dq[0] = 0.5 * (-qx * w.x - qy * w.y - qz * w.z);
    dq[1] = 0.5 * (qw * w.x + qy * w.z - qz * w.y);
    dq[2] = 0.5 * (qw * w.y + qz * w.x - qx * w.z);
    dq[3] = 0.5 * (qw * w.z + qx * w.y - qy * w.x);
}

/// Euler's equations: `w' = I^-1 (M - w x I w)`.
pub fn angular_acceleration(
    inertia: &Matrix3<f64>,
    inertia_inv: &Matrix3<f64>,
    m: &Vector3<f64>,
    w: &Vector3<f64>,
) -> Vector3<f64> {
    let iw = inertia * w;
    inertia_inv * (m - w.cross(&iw))
}
