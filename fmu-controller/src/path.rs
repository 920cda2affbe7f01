//! Level 1, path following (paper eq. 14-17).
//!
//! The target path `Gamma(s)` is a Lemniscate of Booth drawn on the sphere
//! of radius |x| (the kite's distance from the winch), parametrised by the
//! path variable `s` in [0, 1) (one figure-8 lap per unit of `s`; the kite
//! flies towards increasing `s`). With `st = 2 pi s` when the mean
//! elevation `phi0` is negative (kite below a surface platform) and
//! `st = 2 pi (1 - s)` otherwise (seabed deployment), and `k = (a/b)^2`:
//!
//! ```text
//! lambda(st) = lambda0 + a sin(st) / (1 + k cos^2 st)
//! phi(st)    = phi0 + k sin(st) cos(st) / (1 + k cos^2 st)
//! Gamma(s)   = |x| [cos lambda cos phi, sin lambda cos phi, sin phi]
//! ```
//!
//! so `s = 0` and `s = 0.5` are the crossing point at (`lambda0`, `phi0`)
//! and `s = 0.25`, `0.75` the ends of the two lobes (azimuth `lambda0 +- a`).
//!
//! - `s*` (eq. 16) minimises the angle `alpha(s)` between `x` and
//!   `Gamma(s)`: Newton's iteration started at the previous `s*` and kept
//!   within a narrow bracket around it (so the kite stays on its branch
//!   where the two branches of the figure-8 cross); if it leaves the bracket
//!   or does not converge, a golden-section search on the bracket and then
//!   a sampled search over a wider window; a global search over the whole
//!   path at the start and whenever the kite is lost (`alpha` above the
//!   relocation angle).
//! - `p_perp` (eq. 14): unit vector in the tangent plane at `x` towards
//!   `Gamma(s*)`; `p_par` (eq. 15): unit tangent `dGamma/ds` at `s*`.
//! - `v_des` (eq. 17): `(1 - w) p_par + w p_perp` with
//!   `w = min(alpha(s*), alpha_0) / alpha_0`; its velocity angle
//!   `gamma(v_des)` (eq. 18) is the output of this level.

use crate::geometry::{angle_between, wrap_unit, SphereFrame, V3};
use fmi_export::Variables;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The figure-8 (parameters `path.a`, `path.b`, `path.mean_elevation`,
/// `path.mean_azimuth`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct Lemniscate {
    /// Lemniscate of Booth: a_booth (half-width in azimuth, rad)
    #[var(name = "a", unit = "1", default = 0.8, check = crate::vars::positive)]
    pub a: f64,
    /// Lemniscate of Booth: b_booth ((a/b)^2 sets the height)
    #[var(name = "b", unit = "1", default = 1.6, check = crate::vars::positive)]
    pub b: f64,
    /// elevation of the figure-8's centre (< 0 below a surface platform;
    /// the sign also sets the direction of travel)
    #[var(name = "mean_elevation", unit = "rad", default = 0.3)]
    pub mean_elevation: f64,
    /// azimuth of the figure-8's centre
    #[var(name = "mean_azimuth", unit = "rad", default = 0.0)]
    pub mean_azimuth: f64,
}

/// Spherical angles of the path and their derivatives in `s`.
struct Angles {
    lambda: f64,
    phi: f64,
    dlambda: f64,
    dphi: f64,
}

/// `Gamma(s)` on the unit sphere and its first two derivatives in `s`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathJet {
    pub g: V3,
    pub dg: V3,
    pub ddg: V3,
}

impl Lemniscate {
    /// The Lemniscate's own parameter `st` at path variable `s` and
    /// `dst/ds`: `st = 2 pi s` below a surface platform (mean elevation < 0),
    /// else `2 pi (1 - s)` (the reference's direction of travel).
    fn st(&self, s: f64) -> (f64, f64) {
        if self.mean_elevation < 0.0 {
            (2.0 * PI * s, 2.0 * PI)
        } else {
            (2.0 * PI * (1.0 - s), -2.0 * PI)
        }
    }

    /// `Gamma(s)/|x|`, `dGamma/ds /|x|` and `d^2Gamma/ds^2 /|x|`: with
    /// `D = 1 + k cos^2 st`, the angles' derivatives in `st` by the
    /// quotient rule, then `g(lambda, phi)` differentiated twice by the
    /// chain rule (`g_phiphi = -g`).
    pub fn jet(&self, s: f64) -> PathJet {
        let (st, dst) = self.st(s);
        let k = (self.a / self.b).powi(2);
        let (sn, cs) = st.sin_cos();
        let d = 1.0 + k * cs * cs;
        let d1 = -2.0 * k * sn * cs;
        let d2 = -2.0 * k * (cs * cs - sn * sn);
        // lambda - lambda0 = a sin(st) / D
        let nl = cs * d - sn * d1;
        let l1 = self.a * nl / (d * d);
        let l2 = self.a * (-sn * (d + d2) * d - 2.0 * nl * d1) / (d * d * d);
        // phi - phi0 = k n / D with n = sin(st) cos(st)
        let (n, n1, n2) = (sn * cs, cs * cs - sn * sn, -4.0 * sn * cs);
        let np = n1 * d - n * d1;
        let p1 = k * np / (d * d);
        let p2 = k * ((n2 * d - n * d2) * d - 2.0 * np * d1) / (d * d * d);
        let (dl, dp) = (dst * l1, dst * p1);
        let (ddl, ddp) = (dst * dst * l2, dst * dst * p2);
        let (sl, cl) = (self.mean_azimuth + self.a * sn / d).sin_cos();
        let (sp, cp) = (self.mean_elevation + k * n / d).sin_cos();
        let g = V3::new(cl * cp, sl * cp, sp);
        let g_l = V3::new(-sl * cp, cl * cp, 0.0);
        let g_p = V3::new(-cl * sp, -sl * sp, cp);
        let g_ll = V3::new(-cl * cp, -sl * cp, 0.0);
        let g_lp = V3::new(sl * sp, -cl * sp, 0.0);
        PathJet {
            g,
            dg: g_l * dl + g_p * dp,
            ddg: g_ll * (dl * dl) + g_lp * (2.0 * dl * dp) - g * (dp * dp) + g_l * ddl + g_p * ddp,
        }
    }

    fn angles(&self, s: f64) -> Angles {
        let (st, dst) = self.st(s);
        let k = (self.a / self.b).powi(2);
        let (sn, cs) = st.sin_cos();
        let d = 1.0 + k * cs * cs;
        let dd = -2.0 * k * sn * cs;
        Angles {
            lambda: self.mean_azimuth + self.a * sn / d,
            phi: self.mean_elevation + k * sn * cs / d,
            dlambda: dst * self.a * (cs * d - sn * dd) / (d * d),
            dphi: dst * k * ((cs * cs - sn * sn) * d - sn * cs * dd) / (d * d),
        }
    }

    /// Unit direction of `Gamma(s)` (the point on the unit sphere).
    pub fn direction(&self, s: f64) -> V3 {
        let a = self.angles(s);
        SphereFrame::from_angles(1.0, a.lambda, a.phi).u_r
    }

    /// `Gamma(s)` on the sphere of radius `radius`.
    pub fn point(&self, s: f64, radius: f64) -> V3 {
        radius * self.direction(s)
    }

    /// `dGamma/ds` on the sphere of radius `radius`.
    pub fn tangent(&self, s: f64, radius: f64) -> V3 {
        let a = self.angles(s);
        let f = SphereFrame::from_angles(radius, a.lambda, a.phi);
        radius * (f.u_lambda * a.phi.cos() * a.dlambda + f.u_phi * a.dphi)
    }

    /// Centre of the figure-8 (unit vector).
    pub fn centre(&self) -> V3 {
        SphereFrame::from_angles(1.0, self.mean_azimuth, self.mean_elevation).u_r
    }

    /// alpha(s) of eq. 16: the angle between `x` and `Gamma(s)`.
    pub fn angle_to(&self, x: &V3, s: f64) -> f64 {
        angle_between(x, &self.direction(s))
    }

    /// Minimise alpha over the window `[centre - width/2, centre + width/2]`
    /// (wrapped): `samples` evenly spaced evaluations pick the best sample,
    /// then a golden-section search on the bracket of its two neighbours.
    /// The sampling makes the search safe where alpha has several minima in
    /// the window; the bracket is then unimodal for any sensible spacing.
    /// Returns `(s*, alpha(s*))`.
    pub fn closest(&self, x: &V3, centre: f64, width: f64, samples: usize) -> (f64, f64) {
        let n = samples.max(3);
        let lo = centre - 0.5 * width;
        let step = width / (n - 1) as f64;
        let f = |s: f64| self.angle_to(x, s);
        let (mut best, mut best_f) = (0, f64::INFINITY);
        for i in 0..n {
            let fi = f(lo + i as f64 * step);
            if fi < best_f {
                (best, best_f) = (i, fi);
            }
        }
        let a = lo + best.saturating_sub(1) as f64 * step;
        let b = lo + (best + 1).min(n - 1) as f64 * step;
        let (s, fs) = golden_section(f, a, b, S_TOLERANCE);
        if fs < best_f {
            (wrap_unit(s), fs)
        } else {
            (wrap_unit(lo + best as f64 * step), best_f)
        }
    }

    /// Every local minimum of alpha over the whole path: `samples` evenly
    /// spaced evaluations around the circle, each sample not above its
    /// neighbours refined by golden-section search on its bracket.
    pub fn local_minima(&self, x: &V3, samples: usize) -> Vec<(f64, f64)> {
        let n = samples.max(3);
        let step = 1.0 / n as f64;
        let f = |s: f64| self.angle_to(x, s);
        let fs: Vec<f64> = (0..n).map(|i| f(i as f64 * step)).collect();
        (0..n)
            .filter(|&i| fs[i] <= fs[(i + n - 1) % n] && fs[i] <= fs[(i + 1) % n])
            .map(|i| {
                let c = i as f64 * step;
                let (s, a) = golden_section(f, c - step, c + step, S_TOLERANCE);
                if a < fs[i] {
                    (wrap_unit(s), a)
                } else {
                    (c, fs[i])
                }
            })
            .collect()
    }
}

/// Minimum of `f` on `[a, b]` by golden-section search to an interval of
/// `tol`; returns `(x, f(x))`.
fn golden_section(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> (f64, f64) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    while (b - a).abs() > tol {
        if fc < fd {
            (b, d, fd) = (d, c, fc);
            c = b - r * (b - a);
            fc = f(c);
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + r * (b - a);
            fd = f(d);
        }
    }
    let x = 0.5 * (a + b);
    (x, f(x))
}

/// Tuning of level 1 (parameters `path.*`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct PathParams {
    #[var(nested)]
    pub shape: Lemniscate,
    /// alpha_0 of eq. 17: angle from the path beyond which v_des points
    /// straight at it
    #[var(
        name = "alpha0",
        unit = "rad",
        default = 6f64.to_radians(),
        tunable,
        check = crate::vars::positive
    )]
    pub alpha0: f64,
    /// width in s of the local search for s* around the previous s*
    #[var(name = "search_window", unit = "1", default = 0.5, tunable, check = window)]
    pub search_window: f64,
    /// angle from the path above which a global search relocates s*
    #[var(name = "relocate_angle", unit = "rad", default = 10f64.to_radians(), tunable)]
    pub relocate_angle: f64,
}

fn window(w: f64) -> Result<(), String> {
    match w > 0.0 && w <= 1.0 {
        true => Ok(()),
        false => Err("must be in (0, 1]".into()),
    }
}

/// Samples of the local and of the global search (spacing 0.025 over the
/// default window of 0.5 and 0.01 over the whole path: both far finer than
/// the lobes of the figure-8, so each bracket holds one minimum).
const LOCAL_SAMPLES: usize = 21;
/// Resolution of s* (1e-9 of a lap: micrometres on a 125 m sphere).
const S_TOLERANCE: f64 = 1e-9;
/// Half-width of the first, narrow bracket around the previous s*: about
/// 100 times the change of s* in a 10 ms step.
const TRACK_BRACKET: f64 = 0.01;
const GLOBAL_SAMPLES: usize = 101;

/// Result of level 1 at one position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathCommand {
    /// s*, in [0, 1).
    pub s: f64,
    /// alpha(s*), rad.
    pub angle_error: f64,
    /// Whether a global search set `s*`.
    pub relocated: bool,
    pub p_perp: V3,
    pub p_par: V3,
    /// Desired velocity direction of eq. 17 (not normalised).
    pub v_des: V3,
    /// gamma(v_des), rad.
    pub gamma_des: f64,
}

/// The global search: among the local minima of alpha within alpha_0 of
/// the smallest, the one whose tangent best matches the kite's velocity.
/// Near the crossing point both branches are that close, and the kite's
/// direction of flight tells which one it is on (at rest: the smallest).
fn global_closest(p: &PathParams, x: &V3, velocity: &V3) -> (f64, f64) {
    let minima = p.shape.local_minima(x, GLOBAL_SAMPLES);
    let best = minima.iter().map(|m| m.1).fold(f64::INFINITY, f64::min);
    let v = velocity.try_normalize(1e-9).unwrap_or_else(V3::zeros);
    let alignment = |s: f64| p.shape.tangent(s, 1.0).normalize().dot(&v);
    minima
        .into_iter()
        .filter(|m| m.1 <= best + p.alpha0)
        .max_by(|a, b| {
            alignment(a.0)
                .total_cmp(&alignment(b.0))
                .then(b.1.total_cmp(&a.1))
        })
        .unwrap_or((0.0, std::f64::consts::PI))
}

/// Newton steps of [`newton`] before it gives up (from the previous `s*`
/// it needs 2-4: the error squares at every step).
const NEWTON_ITERATIONS: usize = 8;
/// A Newton step this small ends the iteration: the error left after it is
/// of the order of the step squared times |c'''/c''| (below 1e-12 for any
/// sensible figure-8), far inside [`S_TOLERANCE`].
const NEWTON_STEP: f64 = 1e-8;

/// Newton's iteration for the maximum of `c(s) = u . Gamma(s)/|x|` (`u`
/// the unit vector of `x`), started at `start` and kept inside `(lo, hi)`.
/// `c = cos alpha`, so `d(alpha^2)/ds = -(2 alpha / sin alpha) dc/ds`
/// vanishes exactly where `dc/ds` does, and `c`, unlike `alpha`, is smooth
/// on the path. `None` if an iterate leaves the bracket, `c` is not concave
/// there (not near a maximum) or it does not converge.
pub fn newton(shape: &Lemniscate, u: &V3, start: f64, lo: f64, hi: f64) -> Option<f64> {
    let mut s = start;
    for _ in 0..NEWTON_ITERATIONS {
        let j = shape.jet(s);
        let (c1, c2) = (u.dot(&j.dg), u.dot(&j.ddg));
        if !(c2 < 0.0) {
            return None;
        }
        let step = -c1 / c2;
        s += step;
        if !(s > lo && s < hi) {
            return None;
        }
        if step.abs() <= NEWTON_STEP {
            return Some(s);
        }
    }
    None
}

/// The local search: Newton's iteration from the previous `s*` (where the
/// kite almost always still is) within a narrow bracket around it; failing
/// that, a golden-section search on the bracket, and the sampled search
/// over the whole window when the minimum lies on the bracket's edge.
fn track(p: &PathParams, x: &V3, prev: f64) -> (f64, f64) {
    let (lo, hi) = (prev - TRACK_BRACKET, prev + TRACK_BRACKET);
    if let Some(s) = newton(&p.shape, &x.normalize(), prev, lo, hi) {
        let s = wrap_unit(s);
        return (s, p.shape.angle_to(x, s));
    }
    let (s, a) = golden_section(|s| p.shape.angle_to(x, s), lo, hi, S_TOLERANCE);
    if s - lo > 2.0 * S_TOLERANCE && hi - s > 2.0 * S_TOLERANCE {
        return (wrap_unit(s), a);
    }
    p.shape.closest(x, prev, p.search_window, LOCAL_SAMPLES)
}

/// `s*` of eq. 16 and whether the global search set it: the local search
/// around `last`, unless there is none or the kite is lost (alpha above the
/// relocation angle), then the global search if it finds a closer point.
pub fn closest_point(p: &PathParams, x: &V3, velocity: &V3, last: Option<f64>) -> (f64, f64, bool) {
    let Some(prev) = last else {
        let (s, a) = global_closest(p, x, velocity);
        return (s, a, true);
    };
    let (s, a) = track(p, x, prev);
    if a <= p.relocate_angle {
        return (s, a, false);
    }
    let (sg, ag) = global_closest(p, x, velocity);
    if ag < a {
        (sg, ag, true)
    } else {
        (s, a, false)
    }
}

/// Level 1 at position `x` and velocity `velocity` (ground frame) given the
/// previous `s*`.
pub fn follow(
    p: &PathParams,
    x: &V3,
    velocity: &V3,
    frame: &SphereFrame,
    last: Option<f64>,
) -> PathCommand {
    let (s, angle_error, relocated) = closest_point(p, x, velocity, last);
    let r = frame.radius;
    let gamma = p.shape.jet(s);
    let p_par = gamma.dg.normalize();
    let towards = frame.tangential(&(r * gamma.g - x));
    // On the path the perpendicular direction is undefined, and its weight
    // in eq. 17 is zero anyway.
    let p_perp = if towards.norm() > 1e-9 * r {
        towards.normalize()
    } else {
        p_par
    };
    let w = angle_error.min(p.alpha0) / p.alpha0;
    let v_des = (1.0 - w) * p_par + w * p_perp;
    PathCommand {
        s,
        angle_error,
        relocated,
        p_perp,
        p_par,
        v_des,
        gamma_des: frame.velocity_angle(&v_des),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(phi0: f64) -> PathParams {
        PathParams {
            shape: Lemniscate {
                a: 0.8,
                b: 1.6,
                mean_elevation: phi0,
                mean_azimuth: 0.1,
            },
            alpha0: 6f64.to_radians(),
            search_window: 0.5,
            relocate_angle: 10f64.to_radians(),
        }
    }

    #[test]
    fn shape_matches_the_reference_extents() {
        let p = params(0.3).shape;
        let f = |s: f64| SphereFrame::at(&p.direction(s)).unwrap();
        // Crossing point at s = 0 and 0.5, lobe ends at 0.25 and 0.75.
        for s in [0.0, 0.5] {
            assert!((f(s).azimuth() - 0.1).abs() < 1e-12 && (f(s).elevation() - 0.3).abs() < 1e-12);
        }
        let ends = [f(0.25).azimuth() - 0.1, f(0.75).azimuth() - 0.1];
        assert!((ends[0].abs() - 0.8).abs() < 1e-12 && (ends[0] + ends[1]).abs() < 1e-12);
        // Elevation extent: k sin cos / (1 + k cos^2), max over st.
        let max_phi = (0..10_000)
            .map(|i| f(i as f64 / 10_000.0).elevation() - 0.3)
            .fold(0.0, f64::max);
        assert!((max_phi - 0.1118).abs() < 1e-3, "{max_phi}");
    }

    #[test]
    fn tangent_is_the_derivative_of_the_point() {
        for phi0 in [0.3, -0.2] {
            let p = params(phi0).shape;
            for i in 0..40 {
                let s = i as f64 / 40.0;
                let e = 1e-6;
                let fd = (p.point(s + e, 125.0) - p.point(s - e, 125.0)) / (2.0 * e);
                assert!(
                    (fd - p.tangent(s, 125.0)).norm() < 1e-5 * fd.norm(),
                    "s = {s}"
                );
            }
        }
    }

    #[test]
    fn jet_is_the_point_and_its_derivatives() {
        for phi0 in [0.3, -0.2] {
            let p = params(phi0).shape;
            for i in 0..40 {
                let s = (i as f64 + 0.37) / 40.0;
                let j = p.jet(s);
                assert!((j.g - p.direction(s)).norm() < 1e-15, "s = {s}");
                assert!((j.dg - p.tangent(s, 1.0)).norm() < 1e-13, "s = {s}");
                let e = 1e-6;
                let fd = (p.tangent(s + e, 1.0) - p.tangent(s - e, 1.0)) / (2.0 * e);
                assert!((fd - j.ddg).norm() < 1e-6 * fd.norm(), "s = {s}");
            }
        }
    }

    /// splitmix64: a portable, seeded stream of uniforms in [0, 1).
    fn uniforms(mut state: u64) -> impl FnMut() -> f64 {
        move || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            (z ^ (z >> 31)) as f64 / 2f64.powi(64)
        }
    }

    #[test]
    fn newton_agrees_with_the_golden_section_search() {
        let mut u = uniforms(7);
        let (mut interior, mut converged) = (0, 0);
        for i in 0..20_000 {
            let p = params(if i % 2 == 0 { 0.3 } else { -0.3 });
            // A point up to alpha_0 to either side of the path, the
            // previous s* up to 50 steps of 10 ms behind or ahead (ds/dt
            // ~ 0.011 /s).
            let s0 = u();
            let g = p.shape.direction(s0);
            let side = g.cross(&p.shape.tangent(s0, 1.0)).normalize();
            let x = 125.0 * (g + (p.alpha0 * (2.0 * u() - 1.0)).tan() * side).normalize();
            let prev = s0 + 0.0055 * (2.0 * u() - 1.0);
            let (lo, hi) = (prev - TRACK_BRACKET, prev + TRACK_BRACKET);
            let (sg, ag) = golden_section(|s| p.shape.angle_to(&x, s), lo, hi, 1e-12);
            // Only where the minimum lies inside the bracket must Newton
            // find it.
            if sg - lo < 1e-9 || hi - sg < 1e-9 {
                continue;
            }
            interior += 1;
            let ux = x.normalize();
            let Some(sn) = newton(&p.shape, &ux, prev, lo, hi) else {
                continue;
            };
            converged += 1;
            // Newton's point is stationary to rounding: the Newton step
            // from it (its distance from the root, to first order) is nil.
            let j = p.shape.jet(sn);
            assert!(
                (ux.dot(&j.dg) / ux.dot(&j.ddg)).abs() < 1e-13,
                "{x:?}, {prev}"
            );
            // The golden section compares values of alpha, which carry a
            // rounding error of a few ulp: it cannot resolve s* better than
            // where 0.5 alpha'' ds^2 = 4 eps alpha, with alpha'' =
            // -c''/sin(alpha) at the minimum. That is below 1e-9 except
            // well off the path where alpha is flat (inside a lobe end).
            let an = p.shape.angle_to(&x, sn);
            let resolution = (8.0 * f64::EPSILON * an * an.sin() / -ux.dot(&j.ddg)).sqrt();
            assert!(
                (sn - sg).abs() < 1e-9 + 10.0 * resolution,
                "{x:?}, {prev}: {sn} vs {sg} (resolution {resolution:e})"
            );
            assert!(an <= ag + 1e-15);
        }
        // Newton fails only where it should hand over to the bracketed
        // search: the previous s* far off and the kite inside a lobe end,
        // near its centre of curvature, where alpha is not convex there.
        assert!(
            converged as f64 > 0.99 * interior as f64,
            "{converged} of {interior}"
        );
    }

    #[test]
    fn direction_of_travel_follows_the_reference_convention() {
        // Seabed (phi0 > 0): st = 2 pi (1 - s), so just after s = 0 the
        // azimuth decreases; below a platform (phi0 < 0) it increases.
        let up = params(0.3).shape;
        let down = params(-0.3).shape;
        assert!(up.tangent(0.0, 1.0).y < 0.0 && down.tangent(0.0, 1.0).y > 0.0);
    }

    #[test]
    fn closest_point_finds_the_foot_of_an_offset_point() {
        let p = params(0.3);
        for i in 0..20 {
            let s0 = (i as f64 + 0.3) / 20.0;
            // Offset the path point along the path normal on the sphere.
            let g = p.shape.direction(s0);
            let t = p.shape.tangent(s0, 1.0).normalize();
            let n = g.cross(&t);
            let x = 125.0 * (g + 0.01 * n).normalize();
            let (s, a, relocated) = closest_point(&p, &x, &V3::zeros(), Some(wrap_unit(s0 + 0.1)));
            assert!(!relocated);
            let ds = crate::geometry::wrap_half(s - s0).abs();
            assert!(ds < 1e-4, "s0 = {s0}: s* = {s}");
            assert!((a - 0.01f64.atan()).abs() < 1e-4, "alpha = {a}");
        }
    }

    #[test]
    fn local_search_keeps_the_branch_at_the_crossing() {
        let p = params(0.3);
        // Exactly at the crossing, s = 0 and s = 0.5 are both exact: the
        // previous s* decides.
        let x = 125.0 * p.shape.centre();
        let (s, _, _) = closest_point(&p, &x, &V3::zeros(), Some(0.49));
        assert!((s - 0.5).abs() < 1e-4, "{s}");
        let (s, _, _) = closest_point(&p, &x, &V3::zeros(), Some(0.98));
        assert!(crate::geometry::wrap_half(s).abs() < 1e-4, "{s}");
    }

    #[test]
    fn global_search_at_the_crossing_takes_the_branch_of_the_velocity() {
        let p = params(0.3);
        let x = 125.0 * p.shape.centre();
        let f = SphereFrame::at(&x).unwrap();
        // Seabed path: through the centre towards -azimuth at s = 0 and
        // towards +azimuth at s = 0.5.
        let (s, a, relocated) = closest_point(&p, &x, &(8.0 * f.u_lambda), None);
        assert!(relocated && (s - 0.5).abs() < 1e-4 && a < 1e-6, "{s}");
        let (s, _, _) = closest_point(&p, &x, &(-8.0 * f.u_lambda), None);
        assert!(crate::geometry::wrap_half(s).abs() < 1e-4, "{s}");
        // Every local minimum is found: the crossing twice.
        let m = p.shape.local_minima(&x, 101);
        assert!(m.iter().filter(|m| m.1 < 1e-6).count() == 2, "{m:?}");
    }

    #[test]
    fn lost_kite_is_relocated_by_the_global_search() {
        let p = params(0.3);
        // Near the lobe end at s = 0.75, but the last s* is at 0.25.
        let x = 125.0 * p.shape.direction(0.75);
        let (s, a, relocated) = closest_point(&p, &x, &V3::zeros(), Some(0.25));
        assert!(relocated && (s - 0.75).abs() < 1e-4 && a < 1e-6, "{s} {a}");
    }

    #[test]
    fn on_the_path_v_des_is_the_tangent() {
        let p = params(0.3);
        let s0 = 0.1;
        let x = p.shape.point(s0, 125.0);
        let f = SphereFrame::at(&x).unwrap();
        let c = follow(&p, &x, &V3::zeros(), &f, Some(s0));
        assert!(c.angle_error < 1e-6);
        let t = p.shape.tangent(s0, 125.0).normalize();
        assert!((c.v_des.normalize() - t).norm() < 1e-4);
        assert!((c.gamma_des - f.velocity_angle(&t)).abs() < 1e-4);
    }

    #[test]
    fn far_off_the_path_v_des_points_at_the_closest_point() {
        let p = params(0.3);
        // 20 deg above the crossing point: farther than alpha_0 from
        // everything, so v_des = p_perp: straight towards Gamma(s*).
        let x = 125.0 * SphereFrame::from_angles(1.0, 0.1, 0.3 + 0.35).u_r;
        let f = SphereFrame::at(&x).unwrap();
        let c = follow(&p, &x, &V3::zeros(), &f, None);
        assert!(c.angle_error > p.alpha0);
        assert!((c.v_des - c.p_perp).norm() < 1e-12);
        let towards = f.tangential(&(p.shape.point(c.s, 125.0) - x)).normalize();
        assert!((c.p_perp - towards).norm() < 1e-12);
        // Gamma(s*) lies below: the desired course points south-ish.
        assert!(c.gamma_des < 0.0);
    }

    #[test]
    fn halfway_inside_alpha0_the_weights_are_equal() {
        let p = params(0.3);
        let s0 = 0.4;
        let g = p.shape.direction(s0);
        let n = g.cross(&p.shape.tangent(s0, 1.0).normalize());
        let x = 125.0 * (g + (0.5 * p.alpha0).tan() * n).normalize();
        let f = SphereFrame::at(&x).unwrap();
        let c = follow(&p, &x, &V3::zeros(), &f, Some(s0));
        assert!((c.angle_error - 0.5 * p.alpha0).abs() < 1e-6);
        assert!((c.v_des - 0.5 * (c.p_par + c.p_perp)).norm() < 1e-6);
    }
}
