//! The Euler convention of the `kite.roll/pitch/yaw` variables: body to
//! ground `R = Rz(yaw) Ry(pitch) Rx(roll)` (z-y-x), body x aft, y
//! starboard, z up.

use kite_vehicle::atan2;
use nalgebra::{Matrix3, Rotation3};

/// `R` of the angles `[roll, pitch, yaw]` (nalgebra's `from_euler_angles`
/// is this sequence).
pub fn body_to_ground(euler: [f64; 3]) -> Matrix3<f64> {
    Rotation3::from_euler_angles(euler[0], euler[1], euler[2]).into_inner()
}

/// `[roll, pitch, yaw]` of `R`, pitch in [-pi/2, pi/2]. The plant's own
/// formula rather than nalgebra's `euler_angles` (which divides by
/// cos(pitch) and uses `f64::atan2`): it equals nalgebra's to 1e-15 but
/// not to the last bit, and the published results are from this one.
pub fn euler_of(r: &Matrix3<f64>) -> [f64; 3] {
    [
        atan2(r[(2, 1)], r[(2, 2)]),
        (-r[(2, 0)]).clamp(-1.0, 1.0).asin(),
        atan2(r[(1, 0)], r[(0, 0)]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_round_trips_and_equals_nalgebra() {
        for &(r, p, y) in &[
            (0.1, -0.2, 0.3),
            (-2.9, 1.2, -3.0),
            (1.0, -1.5, 2.5),
            (0.0, 0.0, 0.0),
        ] {
            let m = body_to_ground([r, p, y]);
            let e = euler_of(&m);
            let n = Rotation3::from_matrix_unchecked(m).euler_angles();
            for (a, b) in e.iter().zip([n.0, n.1, n.2]) {
                assert!((a - b).abs() < 1e-15, "{e:?} vs {n:?}");
            }
            for (a, b) in e.iter().zip([r, p, y]) {
                assert!((a - b).abs() < 1e-14, "{e:?}");
            }
        }
    }

    #[test]
    fn rotation_is_z_y_x() {
        let (r, p, y) = (0.3, -0.4, 1.1);
        let rx = Rotation3::from_axis_angle(&nalgebra::Vector3::x_axis(), r);
        let ry = Rotation3::from_axis_angle(&nalgebra::Vector3::y_axis(), p);
        let rz = Rotation3::from_axis_angle(&nalgebra::Vector3::z_axis(), y);
        let want = (rz * ry * rx).into_inner();
        assert!((body_to_ground([r, p, y]) - want).norm() < 1e-15);
    }
}
