//! Guidance: the course the kite should fly, from the path.
//!
//! On the sphere of radius `R = |x|` (the stock controller's geometry,
//! [`fmu_controller::geometry`]: `u_lambda` local east, `u_phi` local
//! north, `u_r` outward), at the closest path point `s*` (the stock
//! controller's search, [`fmu_controller::path::closest_point`], eq. 16):
//!
//! - the path's course `gamma_p`: the velocity angle (eq. 18, from local
//!   east towards local north) of the path tangent, carried to the kite's
//!   tangent plane;
//! - the signed cross-track distance `d = (Gamma(s*) - x) . n`, m, with
//!   `n = u_r x t` the left normal of the path tangent `t` (`d > 0`: the
//!   path lies to the left of the direction of travel, seen from outside);
//! - line-of-sight guidance (Fossen's lookahead steering; on the sphere as
//!   in Rapp et al. 2019): `gamma_ref = gamma_p + atan(d / Delta)`, with the
//!   lookahead `Delta` in metres, so that the approach to the path has the
//!   same shape at every tether length;
//! - the path's geodesic curvature `kappa = det[g, g', g''] / (R |g'|^3)`
//!   (`g` the path on the unit sphere, `'` = d/ds; `kappa > 0`: the path
//!   turns left), the turn the kite must fly on the path itself.
//!
//! Positive angles and curvatures turn left, towards increasing `gamma`:
//! counter-clockwise about `u_r` seen from outside the sphere.

use fmu_controller::geometry::{wrap_pi, SphereFrame, V3};
use fmu_controller::path::{closest_point, Lemniscate, PathParams};

/// The kite's course and the path's, at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Guidance {
    /// `s*`, in [0, 1).
    pub s: f64,
    /// Angle between the kite and `Gamma(s*)` seen from the winch, rad.
    pub angle_error: f64,
    /// `s*` came from a global search.
    pub relocated: bool,
    /// Course of the path at `s*`, rad.
    pub gamma_path: f64,
    /// Signed cross-track distance, m (> 0: the path is to the left).
    pub cross_track: f64,
    /// Geodesic curvature of the path at `s*`, 1/m (> 0: turns left).
    pub curvature: f64,
    /// Course reference of the line-of-sight law, rad.
    pub gamma_ref: f64,
}

/// Geodesic curvature of the path at `s` on the sphere of radius `radius`,
/// 1/m: `det[g, g', g''] / |g'|^3` on the unit sphere, divided by `radius`.
pub fn geodesic_curvature(shape: &Lemniscate, s: f64, radius: f64) -> f64 {
    let j = shape.jet(s);
    let speed = j.dg.norm();
    j.g.dot(&j.dg.cross(&j.ddg)) / (speed * speed * speed * radius)
}

/// Guidance at position `x` and velocity `v` (ground frame), the previous
/// `s*` in `last`; `search` holds the path and the closest-point search's
/// settings, `lookahead` is `Delta`, m.
pub fn guide(
    search: &PathParams,
    lookahead: f64,
    x: &V3,
    v: &V3,
    frame: &SphereFrame,
    last: Option<f64>,
) -> Guidance {
    let (s, angle_error, relocated) = closest_point(search, x, v, last);
    let jet = search.shape.jet(s);
    // The tangent at Gamma(s*), carried to the kite's tangent plane (the
    // two planes differ by angle_error).
    let t = frame.tangential(&jet.dg);
    let t = t.try_normalize(1e-12).unwrap_or(frame.u_lambda);
    let gamma_path = frame.velocity_angle(&t);
    let left = frame.u_r.cross(&t);
    let cross_track = (frame.radius * jet.g - x).dot(&left);
    Guidance {
        s,
        angle_error,
        relocated,
        gamma_path,
        cross_track,
        curvature: geodesic_curvature(&search.shape, s, frame.radius),
        gamma_ref: wrap_pi(gamma_path + (cross_track / lookahead).atan()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn search(phi0: f64) -> PathParams {
        PathParams {
            shape: Lemniscate {
                a: 0.8,
                b: 1.6,
                mean_elevation: phi0,
                mean_azimuth: 0.0,
            },
            alpha0: crate::law::BRANCH_TOLERANCE,
            search_window: 0.5,
            relocate_angle: 10f64.to_radians(),
        }
    }

    /// The curvature is that of the path's points: the turn of the unit
    /// tangent per metre, measured by finite differences along the path,
    /// about the outward normal.
    #[test]
    fn curvature_is_the_turn_of_the_tangent_per_metre() {
        for phi0 in [0.3, -0.3] {
            let p = search(phi0).shape;
            let r = 125.0;
            for i in 0..50 {
                let s = (i as f64 + 0.31) / 50.0;
                let e = 1e-5;
                let t = |s: f64| p.tangent(s, r).normalize();
                let arc = (p.point(s + e, r) - p.point(s - e, r)).norm();
                let dt = t(s + e) - t(s - e);
                let u_r = p.direction(s);
                let turn = u_r.cross(&t(s)).dot(&dt) / arc;
                let k = geodesic_curvature(&p, s, r);
                assert!(
                    (k - turn).abs() < 1e-6 * (1.0 + k.abs()),
                    "s = {s}: {k} vs {turn}"
                );
            }
        }
    }

    /// The lobe ends are the tightest turns: radius 6.8 m at 125 m for
    /// a = 0.8, b = 1.6 (kitesim/README.md), and the two lobes turn in
    /// opposite senses.
    #[test]
    fn lobe_ends_turn_opposite_ways_with_the_documented_radius() {
        let p = search(0.3).shape;
        let (k1, k2) = (
            geodesic_curvature(&p, 0.25, 125.0),
            geodesic_curvature(&p, 0.75, 125.0),
        );
        assert!(k1 * k2 < 0.0, "{k1} {k2}");
        for k in [k1, k2] {
            assert!(
                (1.0 / k.abs() - 6.8).abs() < 0.1,
                "radius {}",
                1.0 / k.abs()
            );
        }
        // At the crossing the path is nearly straight (a great circle's
        // geodesic curvature is 0).
        assert!(geodesic_curvature(&p, 0.0, 125.0).abs() < 0.2 * k1.abs());
    }

    /// A kite to the right of the path (the path to its left) is sent left
    /// of the path's course, by atan(d / Delta), and one on the path flies
    /// the path's course.
    #[test]
    fn line_of_sight_turns_towards_the_path() {
        let sp = search(0.3);
        let r = 125.0;
        for s0 in [0.1, 0.4, 0.6, 0.9] {
            let g = sp.shape.direction(s0);
            let t = sp.shape.tangent(s0, 1.0).normalize();
            let left = g.cross(&t);
            for (d, side) in [(5.0, -1.0), (5.0, 1.0), (0.0, 1.0)] {
                // `side` = -1: the kite is right of the path.
                let x = r * (g + side * (d / r) * left).normalize();
                let f = SphereFrame::at(&x).unwrap();
                let v = 6.0 * f.tangential(&t).normalize();
                let gd = guide(&sp, 8.0, &x, &v, &f, Some(s0));
                assert!((gd.cross_track + side * d).abs() < 0.01, "{gd:?}");
                let want = gd.gamma_path + (gd.cross_track / 8.0).atan();
                assert!(wrap_pi(gd.gamma_ref - want).abs() < 1e-9);
                let course = f.velocity_angle(&v);
                assert!(wrap_pi(gd.gamma_path - course).abs() < 1e-3);
                if d > 0.0 {
                    // Left of the course when the path is to the left.
                    assert!(-side * wrap_pi(gd.gamma_ref - course) > 0.5, "{gd:?}");
                }
            }
        }
        // Far off the path (0.3 rad above the crossing, 35 m from the
        // nearest branch) the reference points almost across it.
        let x = r * SphereFrame::from_angles(1.0, 0.0, 0.3 + 0.3).u_r;
        let f = SphereFrame::at(&x).unwrap();
        let gd = guide(&sp, 8.0, &x, &V3::zeros(), &f, None);
        assert!(gd.cross_track.abs() > 30.0, "{gd:?}");
        assert!(
            wrap_pi(gd.gamma_ref - gd.gamma_path).abs() > 0.4 * PI,
            "{gd:?}"
        );
    }
}
