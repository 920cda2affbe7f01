//! Geometry on the sphere of radius |x| around the winch (paper Fig. 1),
//! on which the target path ([`crate::path`]) is drawn.
//!
//! Ground frame of INTERFACE.md: origin at the winch, x downstream, z up,
//! y = z cross x. A kite position `x` has azimuth `lambda = atan2(y, x)` and
//! elevation `phi = atan2(z, sqrt(x^2 + y^2))`. At `x` the sphere has the
//! orthonormal frame
//! - `u_r`: radially outward (the direction the lift of a kite flying
//!   cross-current points to),
//! - `u_lambda` ("local east"): direction of increasing azimuth,
//! - `u_phi` ("local north"): direction of increasing elevation,
//!
//! with `u_lambda x u_phi = u_r`. The plane spanned by `u_lambda` and
//! `u_phi` is the paper's *tangent plane*.

// `!(x > 0.0)` is deliberate: it rejects NaN as well.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::Vector3;
use std::f64::consts::PI;

pub type V3 = Vector3<f64>;

/// The local frame of the sphere at one position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereFrame {
    /// |x|, m.
    pub radius: f64,
    pub u_r: V3,
    pub u_lambda: V3,
    pub u_phi: V3,
}

impl SphereFrame {
    /// Frame at `x`; `None` at the origin, where it is undefined. Built
    /// from the components (no trigonometry): `u_r = x / |x|`, `u_lambda =
    /// (-y, x, 0) / rho`, `u_phi = u_r x u_lambda` with `rho = hypot(x, y)`;
    /// on the vertical axis (`rho = 0`) at azimuth 0, like `atan2(0, 0)`.
    pub fn at(x: &V3) -> Option<SphereFrame> {
        let radius = x.norm();
        if !(radius > 0.0) || !radius.is_finite() {
            return None;
        }
        let rho = x.x.hypot(x.y);
        if !(rho > 0.0) {
            return Some(Self::from_angles(radius, 0.0, x.z.atan2(0.0)));
        }
        let (cl, sl) = (x.x / rho, x.y / rho);
        let (cp, sp) = (rho / radius, x.z / radius);
        Some(SphereFrame {
            radius,
            u_r: x / radius,
            u_lambda: V3::new(-sl, cl, 0.0),
            u_phi: V3::new(-cl * sp, -sl * sp, cp),
        })
    }

    /// Frame at the point of spherical angles (`lambda`, `phi`).
    pub fn from_angles(radius: f64, lambda: f64, phi: f64) -> SphereFrame {
        let (sl, cl) = lambda.sin_cos();
        let (sp, cp) = phi.sin_cos();
        SphereFrame {
            radius,
            u_r: V3::new(cl * cp, sl * cp, sp),
            u_lambda: V3::new(-sl, cl, 0.0),
            u_phi: V3::new(-cl * sp, -sl * sp, cp),
        }
    }

    /// Azimuth `lambda = atan2(y, x)`, rad.
    pub fn azimuth(&self) -> f64 {
        self.u_r.y.atan2(self.u_r.x)
    }

    /// Elevation `phi = atan2(z, hypot(x, y))`, rad.
    pub fn elevation(&self) -> f64 {
        self.u_r.z.atan2(self.u_r.x.hypot(self.u_r.y))
    }

    /// Component of `v` in the tangent plane.
    pub fn tangential(&self, v: &V3) -> V3 {
        v - self.u_r * v.dot(&self.u_r)
    }

    /// Velocity angle gamma of `v` (paper eq. 18): the angle of its
    /// tangent-plane component measured from local east towards local north.
    /// The quadrant-correct form of `atan(v.u_phi / v.u_lambda)`.
    pub fn velocity_angle(&self, v: &V3) -> f64 {
        v.dot(&self.u_phi).atan2(v.dot(&self.u_lambda))
    }
}

/// Angle between two vectors, robust near 0 and pi: `atan2(|a x b|, a.b)`.
pub fn angle_between(a: &V3, b: &V3) -> f64 {
    a.cross(b).norm().atan2(a.dot(b))
}

/// `x` wrapped into [-pi, pi).
pub fn wrap_pi(x: f64) -> f64 {
    (x + PI).rem_euclid(2.0 * PI) - PI
}

/// `x` wrapped into [0, 1).
pub fn wrap_unit(x: f64) -> f64 {
    let w = x.rem_euclid(1.0);
    // rem_euclid can return exactly 1.0 for tiny negative x.
    if w >= 1.0 {
        0.0
    } else {
        w
    }
}

/// `x` wrapped into [-0.5, 0.5): the shortest signed distance on a unit
/// circle of path variable.
pub fn wrap_half(x: f64) -> f64 {
    (x + 0.5).rem_euclid(1.0) - 0.5
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_frame_is_orthonormal_and_right_handed() {
        let x = V3::new(100.0, -30.0, 40.0);
        let f = SphereFrame::at(&x).unwrap();
        assert!((f.u_r - x / x.norm()).norm() < 1e-15);
        assert!((f.u_lambda.cross(&f.u_phi) - f.u_r).norm() < 1e-15);
        assert!(f.u_lambda.dot(&f.u_phi).abs() < 1e-15);
        // u_lambda and u_phi are the derivatives of the position in lambda
        // and phi (normalised).
        let e = 1e-6;
        let p = |l: f64, ph: f64| SphereFrame::from_angles(1.0, l, ph).u_r;
        let (az, el) = (f.azimuth(), f.elevation());
        let dl = (p(az + e, el) - p(az - e, el)) / (2.0 * e);
        let dp = (p(az, el + e) - p(az, el - e)) / (2.0 * e);
        assert!((dl.normalize() - f.u_lambda).norm() < 1e-8);
        assert!((dp.normalize() - f.u_phi).norm() < 1e-8);
        assert!(SphereFrame::at(&V3::zeros()).is_none());
        // The frame of the components is the frame of the angles.
        let g = SphereFrame::from_angles(f.radius, az, el);
        for (a, b) in [(f.u_r, g.u_r), (f.u_lambda, g.u_lambda), (f.u_phi, g.u_phi)] {
            assert!((a - b).norm() < 1e-15);
        }
        // On the vertical axis: azimuth 0.
        let up = SphereFrame::at(&V3::new(0.0, 0.0, 2.0)).unwrap();
        assert_eq!(up, SphereFrame::from_angles(2.0, 0.0, PI / 2.0));
    }

    #[test]
    fn velocity_angle_of_east_north_west() {
        let f = SphereFrame::at(&V3::new(1.0, 0.0, 0.0)).unwrap();
        assert!(f.velocity_angle(&V3::new(0.0, 1.0, 0.0)).abs() < 1e-15);
        assert!((f.velocity_angle(&V3::new(0.0, 0.0, 1.0)) - PI / 2.0).abs() < 1e-15);
        assert!((f.velocity_angle(&V3::new(0.0, -1.0, 0.0)).abs() - PI).abs() < 1e-15);
    }

    #[test]
    fn wraps() {
        assert!((wrap_pi(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert_eq!(wrap_unit(-1e-18), 0.0);
        assert!((wrap_unit(1.25) - 0.25).abs() < 1e-15);
        assert!((wrap_half(0.01 - 0.98) - 0.03).abs() < 1e-12);
        assert!((wrap_half(0.98 - 0.01) + 0.03).abs() < 1e-12);
    }
}
