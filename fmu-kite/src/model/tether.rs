//! Lumped-mass tether (paper section 2, after Vermillion et al. 2014):
//! N non-compressive spring-damper links between N+1 nodes, node 0 at the
//! winch (fixed at the ground-frame origin), node N at the kite's bridle.
//!
//! With unspooled length `L`, every link has rest length `L/N` (spooling
//! changes all links evenly), stiffness `k = N * E*A/L` and damping
//! `c = N * 2*zeta*sqrt(E*A/L * m_kite)` (docs/REFERENCE_KITE.md). A link's
//! tension `T = max(0, k*(l - L/N) + c*(dl/dt - L'/N))` when stretched, 0
//! when shorter than its rest length: the tether never pushes. The damper
//! acts on the strain rate (`tether.damper = strain_rate`): the link's
//! elongation rate less the rate at which the winch pays out its rest
//! length (`L'/N`), so a tether reeled out at constant strain carries no
//! damping force. The reference code's form (`elongation_rate`) damps
//! `dl/dt` itself.
//!
//! Drag on a link of direction `e` in the apparent flow `v` (flow at the
//! link's midpoint query point minus the mean of its two nodes'
//! velocities), `tether.drag_model`:
//! - `crossflow` (the cross-flow principle, Hoerner "Fluid-Dynamic Drag"
//!   ch. 3): `0.5*rho*Cd*d*l*|v_n|*v_n` with `v_n = v - (e.v) e`, the flow
//!   normal to the link; no axial force;
//! - `reference` (the reference code's form): `0.5*rho*Cd*d*l*|e x v|*v`,
//!   the same magnitude along `v`, which adds an axial component
//!   `|v_n| (e.v)` that a cylinder in axial flow does not feel.
//!
//! Half the drag goes to each end node. Mass `rho_t*A*L/N` and net buoyancy
//! `g*(rho_w - rho_t)*A*L/N` per link, half on each end node.

use super::layout::{arr3, vec3};
use crate::params::{Damper, DragModel, TetherParams, N_QUERY};
use kite_interface::QueryPoint;
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Per-link constants at the current unspooled length.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinkConstants {
    /// Rest length, m.
    pub rest: f64,
    /// N/m.
    pub k: f64,
    /// N s/m.
    pub c: f64,
    /// kg.
    pub mass: f64,
    /// Upward net buoyancy (negative = sinks), N.
    pub net_up: f64,
    /// `0.5*rho_w*Cd*d`, kg/m^2.
    pub drag_factor: f64,
    /// `1 / rest`, 1/m.
    pub inv_rest: f64,
    /// `L'/N`, the rate at which the winch lengthens each link's rest
    /// length (0 for the `elongation_rate` damper), m/s.
    pub rest_rate: f64,
    /// Drag normal to the link (`crossflow`) or along the flow (`reference`).
    pub crossflow: bool,
}

impl LinkConstants {
    /// The constants at unspooled length `length`, paid out at `spool` m/s.
    pub fn new(
        t: &TetherParams,
        (length, spool): (f64, f64),
        m_kite: f64,
        rho_w: f64,
        g: f64,
    ) -> Self {
        let n = t.links as f64;
        let area = t.area();
        let ea = t.youngs_modulus * area;
        let k_whole = ea / length;
        let rest = length / n;
        let volume = area * rest;
        LinkConstants {
            rest,
            k: k_whole * n,
            c: 2.0 * t.damping_ratio * (k_whole * m_kite).sqrt() * n,
            mass: t.density * volume,
            net_up: g * (rho_w - t.density) * volume,
            drag_factor: 0.5 * rho_w * t.cd_normal * t.diameter,
            inv_rest: n / length,
            rest_rate: match t.damper == Damper::StrainRate {
                true => spool / n,
                false => 0.0,
            },
            crossflow: t.drag_model == DragModel::Crossflow,
        }
    }
}

/// Loads of one link on its two end nodes, and its linearisation.
pub struct LinkLoad {
    /// Tension, N (>= 0).
    pub tension: f64,
    /// (l - rest) / rest.
    pub strain: f64,
    /// Force on the node nearer the winch (the other node gets
    /// `-spring + drag_half + buoyancy_half`).
    pub on_lower: Vector3<f64>,
    pub on_upper: Vector3<f64>,
    /// Unit vector from the lower to the upper node and the length.
    pub dir: Vector3<f64>,
    pub len: f64,
    /// Apparent flow of the link and `0.5*rho*Cd*d*l`.
    pub v_app: Vector3<f64>,
    pub drag_len: f64,
}

impl LinkLoad {
    /// `S = k e e^T + (T/l)(I - e e^T)`: minus d(tension force on the upper
    /// node)/d(x_upper - x_lower), the W-method's stiffness block. It keeps
    /// the taut-link stiffness even when slack, so that a link snapping
    /// taut inside a step stays stable; any W keeps order 2.
    pub fn stiffness(&self, lc: &LinkConstants) -> Matrix3<f64> {
        let eet = self.dir * self.dir.transpose();
        let mut s = lc.k * eet;
        if self.len > 1e-12 {
            s += self.tension / self.len * (Matrix3::identity() - eet);
        }
        s
    }

    /// `D = c e e^T`, the damping block.
    pub fn damping(&self, lc: &LinkConstants) -> Matrix3<f64> {
        lc.c * self.dir * self.dir.transpose()
    }

    /// Minus d(half drag on either end node)/d(velocity of either end
    /// node): the drag `f |e x v| v` (f = 0.5 rho Cd d l) has
    /// `d/dv = f (|e x v| I + v v_n^T / |e x v|)`, `v_n = v - (e.v) e`, and
    /// the apparent flow holds half of each node's velocity: a quarter.
    ///
    /// The cross-flow drag `f |v_n| v_n`, `v_n = P v` with `P = I - e e^T`,
    /// has `d/dv = f (|v_n| P + v_n v_n^T / |v_n|)`.
    pub fn drag_damping(&self, lc: &LinkConstants) -> Matrix3<f64> {
        let v = self.v_app;
        let vn = v - self.dir.dot(&v) * self.dir;
        let cross = vn.norm();
        if cross < 1e-9 {
            return Matrix3::zeros();
        }
        let d = if lc.crossflow {
            let p = Matrix3::identity() - self.dir * self.dir.transpose();
            cross * p + vn * vn.transpose() / cross
        } else {
            cross * Matrix3::identity() + v * vn.transpose() / cross
        };
        0.25 * self.drag_len * d
    }
}

/// Loads of one link between nodes at `xa` (winch side) and `xb`.
#[inline(always)]
pub fn link_load(
    lc: &LinkConstants,
    (xa, va): (&Vector3<f64>, &Vector3<f64>),
    (xb, vb): (&Vector3<f64>, &Vector3<f64>),
    flow: &Vector3<f64>,
) -> LinkLoad {
    let d = xb - xa;
    let len = d.norm();
    let e = if len > 1e-12 {
        d * (1.0 / len)
    } else {
        Vector3::zeros()
    };
    let stretch = len - lc.rest;
    let tension = if stretch > 0.0 {
        (lc.k * stretch + lc.c * (e.dot(&(vb - va)) - lc.rest_rate)).max(0.0)
    } else {
        0.0
    };
    let v_app = flow - 0.5 * (va + vb);
    let drag_len = lc.drag_factor * len;
    let v_n = v_app - e.dot(&v_app) * e;
    let drag = if lc.crossflow {
        drag_len * v_n.norm() * v_n
    } else {
        drag_len * v_n.norm() * v_app
    };
    let half = 0.5 * drag + Vector3::new(0.0, 0.0, 0.5 * lc.net_up);
    LinkLoad {
        tension,
        strain: stretch * lc.inv_rest,
        on_lower: tension * e + half,
        on_upper: -tension * e + half,
        dir: e,
        len,
        v_app,
        drag_len,
    }
}

/// Walk the tether from the winch to the kite: `f(i, lower, upper)` for
/// link i, whose ends are (position, velocity) of node i - 1 (the winch, at
/// rest at the origin, for i = 0) and node i (the bridle for the last
/// link). `x`, `v` are the tether nodes' states, the kite's CM last.
#[inline(always)]
pub fn for_each_link(
    x: &[[f64; 3]],
    v: &[[f64; 3]],
    bridle: (Vector3<f64>, Vector3<f64>),
    mut f: impl FnMut(usize, (&Vector3<f64>, &Vector3<f64>), (&Vector3<f64>, &Vector3<f64>)),
) {
    let n = x.len();
    let mut lower = (Vector3::zeros(), Vector3::zeros());
    for i in 0..n {
        let upper = if i + 1 == n {
            bridle
        } else {
            (vec3(&x[i]), vec3(&v[i]))
        };
        f(i, (&lower.0, &lower.1), (&upper.0, &upper.1));
        lower = upper;
    }
}

/// The link forces on the nodes, link i (0-based) in the flow at its
/// midpoint (query point `Link(i + 1)`): those on the interior nodes into `forces` (the kite
/// body's entry is left alone), the one on the bridle returned (ground).
/// `each(i, load)` sees every link's load.
#[inline(always)]
pub fn node_forces(
    lc: &LinkConstants,
    (x, v): (&[[f64; 3]], &[[f64; 3]]),
    bridle: (Vector3<f64>, Vector3<f64>),
    flow: &[Vector3<f64>; N_QUERY],
    forces: &mut [[f64; 3]],
    mut each: impl FnMut(usize, &LinkLoad),
) -> Vector3<f64> {
    let n = x.len();
    let mut on_bridle = Vector3::zeros();
    for_each_link(x, v, bridle, |i, lower, upper| {
        let l = link_load(lc, lower, upper, &flow[QueryPoint::Link(i + 1).index()]);
        if i > 0 {
            forces[i - 1] = arr3(&(vec3(&forces[i - 1]) + l.on_lower));
        }
        if i + 1 < n {
            forces[i] = arr3(&l.on_upper);
        } else {
            on_bridle = l.on_upper;
        }
        each(i, &l);
    });
    on_bridle
}

/// Position and velocity (ground) of the bridle, the tether's attachment
/// point `r_att` (body), of a kite at attitude `r`, CM `xk`, CM velocity
/// `vk` and body rates `w`.
pub fn bridle(
    r: &Matrix3<f64>,
    xk: &Vector3<f64>,
    vk: &Vector3<f64>,
    w: &Vector3<f64>,
    r_att: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    (xk + r * r_att, vk + r * w.cross(r_att))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lc() -> LinkConstants {
        LinkConstants::new(&TetherParams::default(), (125.0, 0.0), 945.35, 1000.0, 9.81)
    }

    #[test]
    fn reference_whole_tether_constants() {
        // docs/REFERENCE_KITE.md: k = 65,144 N/m, c = 11,771 N s/m at L = 125 m.
        let t = TetherParams {
            links: 1,
            ..Default::default()
        };
        let c = LinkConstants::new(&t, (125.0, 0.0), 945.35, 1000.0, 9.81);
        assert!((c.k - 65_144.0).abs() < 1.0, "{}", c.k);
        assert!((c.c - 11_771.0).abs() < 1.0, "{}", c.c);
    }

    #[test]
    fn never_pushes() {
        let c = lc();
        let z = Vector3::zeros();
        let xb = Vector3::new(0.9 * c.rest, 0.0, 0.0);
        let l = link_load(&c, (&z, &z), (&xb, &Vector3::new(-5.0, 0.0, 0.0)), &z);
        assert_eq!(l.tension, 0.0);
        // Stretched but closing fast: the damper cannot make it push.
        let xb = Vector3::new(1.0001 * c.rest, 0.0, 0.0);
        let l = link_load(&c, (&z, &z), (&xb, &Vector3::new(-50.0, 0.0, 0.0)), &z);
        assert_eq!(l.tension, 0.0);
        let l = link_load(&c, (&z, &z), (&xb, &z), &z);
        assert!((l.tension - c.k * 0.0001 * c.rest).abs() < 1e-6 * l.tension);
        assert!(
            l.on_lower.x > 0.0 && l.on_upper.x < 0.0,
            "pulls the ends together"
        );
    }
}

#[cfg(test)]
mod drag_and_damping {
    use super::*;

    fn constants(model: DragModel, spool: f64) -> LinkConstants {
        let t = TetherParams {
            links: 5,
            drag_model: model,
            ..Default::default()
        };
        LinkConstants::new(&t, (125.0, spool), 945.35, 1000.0, 9.81)
    }

    /// A link along x in a flow at 60 deg to it: |v| = 2, v_n = (0, sqrt 3).
    fn load(lc: &LinkConstants) -> LinkLoad {
        let z = Vector3::zeros();
        let xb = Vector3::new(lc.rest, 0.0, 0.0);
        let flow = Vector3::new(1.0, 3f64.sqrt(), 0.0);
        link_load(lc, (&z, &z), (&xb, &z), &flow)
    }

    #[test]
    fn crossflow_drag_is_normal_to_the_link() {
        let lc = constants(DragModel::Crossflow, 0.0);
        // 0.5 rho Cd d l |v_n| v_n = 0.5 1000 0.5 0.0144 25 * 3 in y.
        let f = 0.5 * 1000.0 * 0.5 * 0.0144 * 25.0 * 3.0;
        let l = load(&lc);
        let drag = l.on_lower + l.on_upper - Vector3::new(0.0, 0.0, lc.net_up);
        assert!(
            (drag - Vector3::new(0.0, f, 0.0)).norm() < 1e-9 * f,
            "{drag}"
        );
    }

    #[test]
    fn reference_drag_runs_along_the_flow() {
        let lc = constants(DragModel::Reference, 0.0);
        // The same magnitude factor |e x v| = sqrt 3, along v = (1, sqrt 3).
        let f = 0.5 * 1000.0 * 0.5 * 0.0144 * 25.0 * 3f64.sqrt();
        let l = load(&lc);
        let drag = l.on_lower + l.on_upper - Vector3::new(0.0, 0.0, lc.net_up);
        let want = f * Vector3::new(1.0, 3f64.sqrt(), 0.0);
        assert!((drag - want).norm() < 1e-9 * f, "{drag}");
    }

    #[test]
    fn drag_damping_is_the_derivative_of_the_drag() {
        for &model in DragModel::ALL {
            let lc = constants(model, 0.0);
            let l = load(&lc);
            let z = Vector3::zeros();
            let xb = Vector3::new(lc.rest, 0.0, 0.0);
            let flow = Vector3::new(1.0, 3f64.sqrt(), 0.0);
            let half_drag = |vb: Vector3<f64>| {
                let l = link_load(&lc, (&z, &z), (&xb, &vb), &flow);
                l.on_upper + l.tension * l.dir
            };
            let h = 1e-6;
            for k in 0..3 {
                let mut dv = Vector3::zeros();
                dv[k] = h;
                // d(half drag)/d(v_upper) = -drag_damping (upper node
                // velocity enters the apparent flow with weight 1/2).
                let fd = (half_drag(dv) - half_drag(-dv)) / (2.0 * h);
                let jac = -l.drag_damping(&lc).column(k);
                assert!(
                    (fd - jac).norm() < 1e-5 * (1.0 + jac.norm()),
                    "{model:?} {k}: {fd} {jac}"
                );
            }
        }
    }

    #[test]
    fn the_damper_sees_the_strain_rate_not_the_paid_out_length() {
        // Reeled out at 2 m/s with the link lengthening at L'/N: constant
        // strain, so the tension is the spring's alone.
        let lc = constants(DragModel::Crossflow, 2.0);
        let z = Vector3::zeros();
        let xb = Vector3::new(1.01 * lc.rest, 0.0, 0.0);
        let vb = Vector3::new(2.0 / 5.0, 0.0, 0.0);
        let l = link_load(&lc, (&z, &z), (&xb, &vb), &z);
        let spring = lc.k * 0.01 * lc.rest;
        assert!(
            (l.tension - spring).abs() < 1e-9 * spring,
            "{} {spring}",
            l.tension
        );
        // Held (no spooling), the same motion stretches the link: damped.
        let held = constants(DragModel::Crossflow, 0.0);
        let l = link_load(&held, (&z, &z), (&xb, &vb), &z);
        assert!((l.tension - spring - held.c * 0.4).abs() < 1e-9 * spring);
        // The reference form damps the paying out as well.
        let t = TetherParams {
            links: 5,
            damper: Damper::ElongationRate,
            ..Default::default()
        };
        let reference = LinkConstants::new(&t, (125.0, 2.0), 945.35, 1000.0, 9.81);
        let l = link_load(&reference, (&z, &z), (&xb, &vb), &z);
        assert!((l.tension - spring - reference.c * 0.4).abs() < 1e-9 * spring);
    }
}
