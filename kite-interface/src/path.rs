//! The target path: a Lemniscate of Booth on the sphere around the winch,
//! its path variable `s` and the nearest point `s*` (paper eq. 16), and
//! what a lap is. The controller role's parameters `path.a`, `path.b`,
//! `path.mean_elevation`, `path.mean_azimuth` ([`Lemniscate`]) set it; the
//! stock controller follows it and a master (kitesim's metrics) measures
//! any controller against it with this same code.
//!
//! The path `Gamma(s)` is drawn on the sphere of radius |x| (the kite's
//! distance from the winch), parametrised by `s` in [0, 1) (one figure-8
//! lap per unit of `s`; the kite flies towards increasing `s`). With
//! `st = 2 pi s` when the mean elevation `phi0` is negative (kite below a
//! surface platform) and `st = 2 pi (1 - s)` otherwise (seabed
//! deployment), and `k = (a/b)^2`:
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
//! `s*` ([`closest_point`]) minimises the angle `alpha(s)` between `x` and
//! `Gamma(s)`: Newton's iteration started at the previous `s*` and kept
//! within a narrow bracket around it (so the kite stays on its branch where
//! the two branches of the figure-8 cross); if it leaves the bracket or does
//! not converge, a golden-section search on the bracket and then a sampled
//! search over a wider window; a global search over the whole path at the
//! start and whenever the kite is lost (`alpha` above the relocation angle).
//!
//! A lap ([`LapTracker`]) ends each time the unwrapped `s*` reaches the next
//! whole number; [`Tracker`] puts the two together for a master, with the
//! stock controller's rule for a kite behind the winch.

// `!(x > 0.0)` is deliberate: it rejects NaN as well.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::sphere::{angle_between, wrap_half, wrap_unit, SphereFrame, V3};
use fmi_export::checks::positive;
use fmi_export::Variables;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The figure-8 (parameters `path.a`, `path.b`, `path.mean_elevation`,
/// `path.mean_azimuth`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Variables)]
pub struct Lemniscate {
    /// Lemniscate of Booth: a_booth (half-width in azimuth, rad)
    #[var(name = "a", unit = "1", default = 0.8, check = positive)]
    pub a: f64,
    /// Lemniscate of Booth: b_booth ((a/b)^2 sets the height)
    #[var(name = "b", unit = "1", default = 1.6, check = positive)]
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
pub fn golden_section(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> (f64, f64) {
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

/// How `s*` is searched besides the path itself: the stock controller's
/// `path.search_window`, `path.relocate_angle` and `path.alpha0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Search {
    /// Width in `s` of the sampled local search around the previous `s*`.
    pub window: f64,
    /// Angle from the path (rad) above which a global search relocates `s*`.
    pub relocate_angle: f64,
    /// In the global search, the local minima of alpha within this angle
    /// (rad) of the smallest are candidates; the kite's velocity picks one.
    pub branch_angle: f64,
}

impl Default for Search {
    /// The stock controller's defaults: window 0.5, relocation at 10 deg,
    /// branches within 6 deg (its alpha_0).
    fn default() -> Search {
        Search {
            window: 0.5,
            relocate_angle: 10f64.to_radians(),
            branch_angle: 6f64.to_radians(),
        }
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

/// The global search: among the local minima of alpha within the branch
/// angle of the smallest, the one whose tangent best matches the kite's velocity.
/// Near the crossing point both branches are that close, and the kite's
/// direction of flight tells which one it is on (at rest: the smallest).
fn global_closest(shape: &Lemniscate, search: &Search, x: &V3, velocity: &V3) -> (f64, f64) {
    let minima = shape.local_minima(x, GLOBAL_SAMPLES);
    let best = minima.iter().map(|m| m.1).fold(f64::INFINITY, f64::min);
    let v = velocity.try_normalize(1e-9).unwrap_or_else(V3::zeros);
    let alignment = |s: f64| shape.tangent(s, 1.0).normalize().dot(&v);
    minima
        .into_iter()
        .filter(|m| m.1 <= best + search.branch_angle)
        .max_by(|a, b| {
            alignment(a.0)
                .total_cmp(&alignment(b.0))
                .then(b.1.total_cmp(&a.1))
        })
        .unwrap_or((0.0, PI))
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
fn track(shape: &Lemniscate, search: &Search, x: &V3, prev: f64) -> (f64, f64) {
    let (lo, hi) = (prev - TRACK_BRACKET, prev + TRACK_BRACKET);
    if let Some(s) = newton(shape, &x.normalize(), prev, lo, hi) {
        let s = wrap_unit(s);
        return (s, shape.angle_to(x, s));
    }
    let (s, a) = golden_section(|s| shape.angle_to(x, s), lo, hi, S_TOLERANCE);
    if s - lo > 2.0 * S_TOLERANCE && hi - s > 2.0 * S_TOLERANCE {
        return (wrap_unit(s), a);
    }
    shape.closest(x, prev, search.window, LOCAL_SAMPLES)
}

/// `s*` of eq. 16 and whether the global search set it: the local search
/// around `last`, unless there is none or the kite is lost (alpha above the
/// relocation angle), then the global search if it finds a closer point.
pub fn closest_point(
    shape: &Lemniscate,
    search: &Search,
    x: &V3,
    velocity: &V3,
    last: Option<f64>,
) -> (f64, f64, bool) {
    let Some(prev) = last else {
        let (s, a) = global_closest(shape, search, x, velocity);
        return (s, a, true);
    };
    let (s, a) = track(shape, search, x, prev);
    if a <= search.relocate_angle {
        return (s, a, false);
    }
    let (sg, ag) = global_closest(shape, search, x, velocity);
    if ag < a {
        (sg, ag, true)
    } else {
        (s, a, false)
    }
}

/// Lap detection on `s*` in [0, 1). `s*` wraps from just below 1 to just
/// above 0 once per lap. The tracker unwraps it (each change is taken the
/// short way round the unit circle) and counts a lap when the unwrapped
/// value first reaches the next integer. A kite that drifts back over
/// `s = 0` and forward again does not count twice, and the lap count only
/// ever grows.
///
/// A lap is *valid* (its statistics may tune a spooling controller) only if
/// it was flown in full: the first, partial lap is not, nor a lap during
/// which `s*` jumped (a global relocation or a change larger than
/// `max_jump` between two samples: the kite was lost).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LapTracker {
    s_prev: f64,
    unwrapped: f64,
    next_boundary: f64,
    /// Laps completed so far.
    pub laps: i32,
    valid: bool,
}

/// What one sample of `s*` did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LapStep {
    /// `s*` at the previous sample (the region the elapsed time belongs to).
    pub s_prev: f64,
    /// Signed progress since the previous sample.
    pub ds: f64,
    /// `Some(valid)` when a lap ended at this sample.
    pub completed: Option<bool>,
}

impl LapTracker {
    /// Start at `s0`; the lap in progress is partial, hence invalid.
    pub fn new(s0: f64) -> Self {
        LapTracker {
            s_prev: s0,
            unwrapped: s0,
            next_boundary: s0.floor() + 1.0,
            laps: 0,
            valid: false,
        }
    }

    /// Feed the next `s*`; `relocated`: it came from a global search.
    pub fn update(&mut self, s: f64, relocated: bool, max_jump: f64) -> LapStep {
        let ds = wrap_half(s - self.s_prev);
        let step = LapStep {
            s_prev: self.s_prev,
            ds,
            completed: None,
        };
        if relocated || ds.abs() > max_jump {
            self.valid = false;
        }
        self.unwrapped += ds;
        self.s_prev = s;
        if self.unwrapped >= self.next_boundary {
            let valid = self.valid;
            self.laps += 1;
            self.next_boundary = self.unwrapped.floor() + 1.0;
            self.valid = true;
            return LapStep {
                completed: Some(valid),
                ..step
            };
        }
        step
    }

    /// Mark the lap in progress as unusable (e.g. while in safe mode).
    pub fn invalidate(&mut self) {
        self.valid = false;
    }
}

/// `s*` and laps of a flight, sample by sample: what the stock controller
/// computes from its inputs, for a master that measures any controller.
/// The kite behind the winch (more than 90 deg from the centre of the
/// figure-8) has no nearest point; the next sample after it searches the
/// whole path, as the stock controller does.
#[derive(Clone, Debug)]
pub struct Tracker {
    pub shape: Lemniscate,
    pub search: Search,
    last: Option<f64>,
    laps: Option<LapTracker>,
}

/// The nearest point at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fix {
    /// `s*`, in [0, 1).
    pub s: f64,
    /// alpha(s*), the angle between the kite and `Gamma(s*)` seen from the
    /// winch, rad.
    pub angle: f64,
    /// A lap ended at this sample.
    pub lap_ended: bool,
}

impl Tracker {
    pub fn new(shape: Lemniscate, search: Search) -> Tracker {
        Tracker {
            shape,
            search,
            last: None,
            laps: None,
        }
    }

    /// The sample at kite position `x` and velocity `v` (ground frame, m
    /// and m/s). `None` when the kite is within 1 mm of the winch (no
    /// direction: the sample is ignored) or behind it (the search starts
    /// over).
    pub fn update(&mut self, x: &V3, v: &V3) -> Option<Fix> {
        if !(x.norm() >= 1e-3) {
            return None;
        }
        if x.dot(&self.shape.centre()) <= 0.0 {
            self.last = None;
            return None;
        }
        let (s, angle, relocated) = closest_point(&self.shape, &self.search, x, v, self.last);
        self.last = Some(s);
        let lap_ended = match self.laps.as_mut() {
            None => {
                self.laps = Some(LapTracker::new(s));
                false
            }
            Some(l) => l.update(s, relocated, f64::INFINITY).completed.is_some(),
        };
        Some(Fix {
            s,
            angle,
            lap_ended,
        })
    }

    /// Lap ends so far (the first, partial lap's included: a controller's
    /// `path.lap`).
    pub fn lap_ends(&self) -> i32 {
        self.laps.map_or(0, |l| l.laps)
    }
}
#[cfg(test)]
mod tests {
    use super::*;

    /// The reference path, centred at azimuth 0.1, and the stock
    /// controller's alpha_0.
    struct Params {
        shape: Lemniscate,
        alpha0: f64,
    }

    fn params(phi0: f64) -> Params {
        Params {
            shape: Lemniscate {
                a: 0.8,
                b: 1.6,
                mean_elevation: phi0,
                mean_azimuth: 0.1,
            },
            alpha0: 6f64.to_radians(),
        }
    }

    fn closest(p: &Params, x: &V3, v: &V3, last: Option<f64>) -> (f64, f64, bool) {
        closest_point(&p.shape, &Search::default(), x, v, last)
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
            let (s, a, relocated) = closest(&p, &x, &V3::zeros(), Some(wrap_unit(s0 + 0.1)));
            assert!(!relocated);
            let ds = crate::sphere::wrap_half(s - s0).abs();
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
        let (s, _, _) = closest(&p, &x, &V3::zeros(), Some(0.49));
        assert!((s - 0.5).abs() < 1e-4, "{s}");
        let (s, _, _) = closest(&p, &x, &V3::zeros(), Some(0.98));
        assert!(crate::sphere::wrap_half(s).abs() < 1e-4, "{s}");
    }

    #[test]
    fn global_search_at_the_crossing_takes_the_branch_of_the_velocity() {
        let p = params(0.3);
        let x = 125.0 * p.shape.centre();
        let f = SphereFrame::at(&x).unwrap();
        // Seabed path: through the centre towards -azimuth at s = 0 and
        // towards +azimuth at s = 0.5.
        let (s, a, relocated) = closest(&p, &x, &(8.0 * f.u_lambda), None);
        assert!(relocated && (s - 0.5).abs() < 1e-4 && a < 1e-6, "{s}");
        let (s, _, _) = closest(&p, &x, &(-8.0 * f.u_lambda), None);
        assert!(crate::sphere::wrap_half(s).abs() < 1e-4, "{s}");
        // Every local minimum is found: the crossing twice.
        let m = p.shape.local_minima(&x, 101);
        assert!(m.iter().filter(|m| m.1 < 1e-6).count() == 2, "{m:?}");
    }

    #[test]
    fn lost_kite_is_relocated_by_the_global_search() {
        let p = params(0.3);
        // Near the lobe end at s = 0.75, but the last s* is at 0.25.
        let x = 125.0 * p.shape.direction(0.75);
        let (s, a, relocated) = closest(&p, &x, &V3::zeros(), Some(0.25));
        assert!(relocated && (s - 0.75).abs() < 1e-4 && a < 1e-6, "{s} {a}");
    }

    fn run(t: &mut LapTracker, s: impl IntoIterator<Item = f64>) -> Vec<bool> {
        s.into_iter()
            .filter_map(|s| t.update(crate::sphere::wrap_unit(s), false, 0.05).completed)
            .collect()
    }

    #[test]
    fn counts_wraps_once_and_the_first_lap_is_partial() {
        let mut t = LapTracker::new(0.6);
        let laps = run(&mut t, (1..=2405).map(|i| 0.6 + i as f64 * 0.001));
        // 0.6 -> 3.0: crosses 1, 2 and 3.
        assert_eq!(laps, vec![false, true, true]);
        assert_eq!(t.laps, 3);
    }

    #[test]
    fn dithering_across_the_wrap_counts_once() {
        let mut t = LapTracker::new(0.99);
        let path = [0.995, 0.001, 0.998, 0.999, 0.002, 0.997, 0.004, 0.01];
        assert_eq!(run(&mut t, path).len(), 1);
        assert_eq!(t.laps, 1);
    }

    #[test]
    fn a_jump_invalidates_the_lap_in_progress() {
        let mut t = LapTracker::new(0.0);
        run(&mut t, (1..=1050).map(|i| i as f64 * 0.001)); // lap 1 (partial)
        t.update(0.35, false, 0.05); // jump of 0.3
        let laps = run(&mut t, (351..=2050).map(|i| i as f64 * 0.001));
        assert_eq!(laps, vec![false, true]);
    }

    #[test]
    fn tracker_counts_the_laps_of_a_kite_on_the_path_and_restarts_behind_the_winch() {
        let p = params(0.3).shape;
        let mut t = Tracker::new(p, Search::default());
        let (mut ends, mut s) = (0, 0.1);
        // 2.5 laps at ds = 0.002 per sample, 125 m out, flying along the path.
        for _ in 0..1250 {
            let x = p.point(s, 125.0);
            let f = t.update(&x, &p.tangent(s, 125.0)).unwrap();
            assert!(crate::sphere::wrap_half(f.s - s).abs() < 1e-6 && f.angle < 1e-6);
            ends += f.lap_ended as i32;
            s = wrap_unit(s + 0.002);
        }
        assert_eq!((ends, t.lap_ends()), (2, 2));
        // Behind the winch: no fix, and the next one is a global search.
        assert!(t.update(&(-125.0 * p.centre()), &V3::zeros()).is_none());
        assert!(t.update(&V3::zeros(), &V3::zeros()).is_none());
        let x = p.point(0.6, 125.0);
        let f = t.update(&x, &p.tangent(0.6, 125.0)).unwrap();
        assert!((f.s - 0.6).abs() < 1e-6 && !f.lap_ended);
    }
}
