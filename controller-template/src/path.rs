//! The target figure-8 and the kite's place on it: a small version of
//! the stock controller's `path` module (no Newton iteration, no
//! analytic derivatives), enough for a path-following law.
//!
//! The path is the contract's Lemniscate of Booth on the sphere of the
//! kite's distance from the winch, parametrised by `s` in [0, 1), one lap
//! per unit, flown towards increasing `s`. With `st = 2 pi s` below a
//! surface platform (mean elevation < 0) and `st = 2 pi (1 - s)` otherwise,
//! and `k = (a/b)^2`:
//!
//! ```text
//! azimuth(s)   = mean_azimuth   + a sin(st) / (1 + k cos^2 st)
//! elevation(s) = mean_elevation + k sin(st) cos(st) / (1 + k cos^2 st)
//! ```
//!
//! `s = 0` and `0.5` are the crossing point at the centre, `0.25` and
//! `0.75` the ends of the two lobes.

use kite_interface::controller::PathShape;
use nalgebra::Vector3;
use std::f64::consts::PI;

pub type V3 = Vector3<f64>;

/// Samples of the whole path in a global search (0.25 % of a lap apart:
/// far finer than a lobe, so each local minimum has its own sample).
const GLOBAL_SAMPLES: usize = 400;
/// Half-width in `s` of the local search around the last `s*`: a kite at
/// 10 m/s on a 600 m lap moves 0.0002 per 10 ms step, and the other branch
/// at the crossing point is 0.5 away.
const LOCAL_WINDOW: f64 = 0.02;
const LOCAL_SAMPLES: usize = 41;
/// Angle from the path beyond which the local search is not trusted and a
/// global search relocates `s*`.
const RELOCATE_ANGLE: f64 = 0.17;

/// Unit vector from the winch towards the path point at `s`.
pub fn direction(p: &PathShape, s: f64) -> V3 {
    let st = if p.mean_elevation < 0.0 {
        2.0 * PI * s
    } else {
        2.0 * PI * (1.0 - s)
    };
    let k = (p.a / p.b).powi(2);
    let (sn, cs) = st.sin_cos();
    let d = 1.0 + k * cs * cs;
    let (sl, cl) = (p.mean_azimuth + p.a * sn / d).sin_cos();
    let (sp, cp) = (p.mean_elevation + k * sn * cs / d).sin_cos();
    V3::new(cl * cp, sl * cp, sp)
}

/// Unit tangent of the path at `s`, in the direction of travel (central
/// difference).
pub fn tangent(p: &PathShape, s: f64) -> V3 {
    let e = 1e-6;
    (direction(p, s + e) - direction(p, s - e)).normalize()
}

/// Angle between the kite's direction `u` (unit) and the path at `s`.
pub fn angle_to(p: &PathShape, u: &V3, s: f64) -> f64 {
    let g = direction(p, s);
    u.cross(&g).norm().atan2(u.dot(&g))
}

/// `s` in [0, 1).
pub fn wrap(s: f64) -> f64 {
    s.rem_euclid(1.0)
}

/// The path point closest to the kite's direction `u` (unit), as
/// `(s*, angle)`: a search around the last `s*` when there is one, a
/// global search at the start or when the kite is lost. Near the crossing
/// point both branches are close, and the global search takes the one
/// whose tangent best matches the kite's velocity `v`.
pub fn closest(p: &PathShape, u: &V3, v: &V3, last: Option<f64>) -> (f64, f64) {
    if let Some(s0) = last {
        let found = search(p, u, s0 - LOCAL_WINDOW, 2.0 * LOCAL_WINDOW, LOCAL_SAMPLES);
        if found.1 <= RELOCATE_ANGLE {
            return found;
        }
    }
    global(p, u, v)
}

fn global(p: &PathShape, u: &V3, v: &V3) -> (f64, f64) {
    let n = GLOBAL_SAMPLES;
    let angles: Vec<f64> = (0..n)
        .map(|i| angle_to(p, u, i as f64 / n as f64))
        .collect();
    let best = angles.iter().copied().fold(f64::INFINITY, f64::min);
    let heading = v.try_normalize(1e-9).unwrap_or_else(V3::zeros);
    (0..n)
        // the local minima, within 0.05 rad of the best
        .filter(|&i| {
            let a = angles[i];
            a <= angles[(i + n - 1) % n] && a <= angles[(i + 1) % n] && a <= best + 0.05
        })
        .map(|i| {
            let step = 1.0 / n as f64;
            search(p, u, i as f64 * step - step, 2.0 * step, 11)
        })
        .max_by(|a, b| {
            let along = |s: f64| tangent(p, s).dot(&heading);
            along(a.0).total_cmp(&along(b.0))
        })
        .unwrap_or((0.0, PI))
}

/// The smallest angle among `samples` points of `[lo, lo + width]`,
/// refined by golden-section search between its neighbours.
fn search(p: &PathShape, u: &V3, lo: f64, width: f64, samples: usize) -> (f64, f64) {
    let step = width / (samples - 1) as f64;
    let f = |s: f64| angle_to(p, u, s);
    let i = (0..samples)
        .min_by(|&i, &j| f(lo + i as f64 * step).total_cmp(&f(lo + j as f64 * step)))
        .unwrap_or(0);
    let centre = lo + i as f64 * step;
    let (mut a, mut b) = (centre - step, centre + step);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    while b - a > 1e-9 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if f(c) < f(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let s = 0.5 * (a + b);
    (wrap(s), f(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape(mean_elevation: f64) -> PathShape {
        PathShape {
            mean_elevation,
            ..PathShape::default()
        }
    }

    #[test]
    fn crossing_and_lobe_ends() {
        let p = shape(0.3);
        let d = direction(&p, 0.0);
        assert!((d.z.asin() - 0.3).abs() < 1e-12 && d.y.abs() < 1e-12);
        let end = direction(&p, 0.25);
        assert!((end.y.atan2(end.x).abs() - 0.8).abs() < 1e-12);
    }

    #[test]
    fn a_point_on_the_path_is_found_on_its_branch() {
        for phi0 in [0.3, -0.3] {
            let p = shape(phi0);
            for s in [0.0, 0.1, 0.5, 0.74, 0.9] {
                let u = direction(&p, s);
                let v = tangent(&p, s);
                let (found, angle) = closest(&p, &u, &v, None);
                let ds = (found - s + 0.5).rem_euclid(1.0) - 0.5;
                assert!(ds.abs() < 1e-6 && angle < 1e-6, "{phi0} {s}: {found}");
                let (tracked, _) = closest(&p, &u, &v, Some(wrap(s - 0.005)));
                assert!(((tracked - s + 0.5).rem_euclid(1.0) - 0.5).abs() < 1e-6);
            }
        }
    }
}
