//! The plant's equations of motion and their integration.
//!
//! State (flat vector, ground frame unless said otherwise), with N links:
//! - translational bodies j = 1..=N: j < N the interior tether nodes, j = N
//!   the kite's centre of mass; positions at `3(j-1)`, velocities at
//!   `3N + 3(j-1)`;
//! - the kite's attitude quaternion (w, x, y, z), body to ground, at `6N`;
//! - the body angular rates (p, q, r) at `6N+4`;
//! - the unspooled tether length at `6N+7` and the spool speed at `6N+8`.
//!
//! Kite: `m a = R F_hydro + (B - m g) z + F_tether`, Euler's equations
//! `I w' = M - w x I w` with the full inertia tensor, `q' = q (0, w) / 2`.
//! The translational mass of the kite body carries half of the last link.

use crate::params::{Method, Params, N_QUERY};
use crate::tether::{link_load, LinkConstants};
use kite_vehicle::{control_increments, surface_axes, surface_load, SurfaceAxes, SurfaceTable};
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// Inputs, held over a communication step.
#[derive(Clone, Debug, PartialEq)]
pub struct Inputs {
    /// Flow velocity at each query point (ground frame), m/s.
    pub flow: [Vector3<f64>; N_QUERY],
    /// `[aileron, elevator, rudder]`, rad.
    pub deflections: [f64; 3],
    /// Commanded spool speed, m/s, + = out.
    pub winch_speed: f64,
}

impl Inputs {
    /// Uniform flow, zero deflections and winch command.
    pub fn uniform(flow: Vector3<f64>) -> Self {
        Inputs {
            flow: [flow; N_QUERY],
            deflections: [0.0; 3],
            winch_speed: 0.0,
        }
    }
}

/// Values computed along with the derivative.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Diagnostics {
    /// Tension of the link at the winch, N.
    pub tension_winch: f64,
    /// Tension of the link at the kite, N.
    pub tension_kite: f64,
    /// Largest link strain (negative when all are slack).
    pub max_strain: f64,
}

/// Stage vectors of the integrators (scratch, not part of the FMU state).
#[derive(Clone, Debug, Default)]
struct Stages {
    /// k1, k2, k3, k4, tmp and y0 (the state at the start of the step),
    /// each a state long, in one vector that `substep` moves out of `self`
    /// (so that `rhs` can borrow it) and back.
    buf: Vec<f64>,
    /// Absolute tolerance of each state component (`ATOL_*`).
    atol: Vec<f64>,
}

/// Index of the vectors in [`Stages::buf`].
const K4: usize = 3;
const Y0: usize = 5;

impl Stages {
    fn get(&self, i: usize) -> &[f64] {
        let size = self.atol.len();
        &self.buf[i * size..(i + 1) * size]
    }
}

/// Tether-link Jacobian blocks and the factorisation of W. Part of the FMU
/// state: W is reused over several steps, so a restored state must carry it
/// to reproduce the run bit for bit.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
struct Work {
    /// Link blocks S_i, D_i (i = 1..=N at index i-1).
    stiff: Vec<Matrix3<f64>>,
    damp: Vec<Matrix3<f64>>,
    /// Drag damping of each link (see `LinkLoad::drag_damping`).
    drag: Vec<Matrix3<f64>>,
    /// Hydrodynamic Jacobian of the kite (`kite_hydro_jacobian`) at the
    /// attitude of the last refresh: `-dF/dv` (ground), `dF/dw`
    /// (ground x body), `-dM/dv` (body x ground), `dM/dw` (body).
    kite_fv: Matrix3<f64>,
    kite_fw: Matrix3<f64>,
    kite_mv: Matrix3<f64>,
    kite_mw: Matrix3<f64>,
    /// `(I_kite - gh dM/dw)^-1` of the rotational rows.
    rot_z: Matrix3<f64>,
    /// Masses of an interior node and of the kite body in W.
    node_mass: f64,
    kite_mass: f64,
    /// Internal step W was built for (0 = no valid W) and its age, s.
    step: f64,
    age: f64,
    /// Block-tridiagonal factorisation: inverted pivots and off-diagonals.
    pivot_inv: Vec<Matrix3<f64>>,
    off: Vec<Matrix3<f64>>,
    /// `off[j] * pivot_inv[j]`, the forward-elimination multipliers.
    elim: Vec<Matrix3<f64>>,
    /// Products that `solve` applies to every right-hand side, built from
    /// the fields above for `products.gh` ([`Work::build_products`]); a cache,
    /// rebuilt after a restore.
    #[serde(skip)]
    products: Products,
}

/// See [`Work::build_products`].
#[derive(Clone, Debug, Default)]
struct Products {
    /// The `gh` they were built for; 0 = none.
    gh: f64,
    /// `gh S_i`.
    gh_stiff: Vec<Matrix3<f64>>,
    /// `gh dF/dw (I_kite - gh dM/dw)^-1 I`: the rotational rows' share of
    /// the kite's translational right-hand side.
    fw_rot: Matrix3<f64>,
    /// `(I_kite - gh dM/dw)^-1 I` and `gh (I_kite - gh dM/dw)^-1 (-dM/dv)`:
    /// the body-rate increment from its right-hand side and the kite's kv.
    rot_inertia: Matrix3<f64>,
    rot_mv: Matrix3<f64>,
}

impl Work {
    /// Build [`Products`] for `gh` (deterministic in the serialised
    /// fields, so that a restored state continues bit for bit).
    fn build_products(&mut self, gh: f64, inertia: &Matrix3<f64>) {
        let p = &mut self.products;
        p.gh_stiff.clear();
        p.gh_stiff.extend(self.stiff.iter().map(|s| gh * s));
        p.rot_inertia = self.rot_z * inertia;
        p.fw_rot = gh * self.kite_fw * p.rot_inertia;
        p.rot_mv = gh * self.rot_z * self.kite_mv;
        p.gh = gh;
    }
}

/// Positions, velocities (as 3-vectors of the N bodies) and the rest
/// (quaternion, body rates, length, spool speed) of a state-sized vector.
fn split(y: &[f64], n: usize) -> (&[[f64; 3]], &[[f64; 3]], &[f64]) {
    let (x, rest) = y.split_at(3 * n);
    let (v, rest) = rest.split_at(3 * n);
    (x.as_chunks().0, v.as_chunks().0, rest)
}

fn split_mut(y: &mut [f64], n: usize) -> (&mut [[f64; 3]], &mut [[f64; 3]], &mut [f64]) {
    let (x, rest) = y.split_at_mut(3 * n);
    let (v, rest) = rest.split_at_mut(3 * n);
    (x.as_chunks_mut().0, v.as_chunks_mut().0, rest)
}

fn vec3(a: &[f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

fn arr3(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// Largest age of the W matrix of the implicit methods, s.
pub const W_REFRESH: f64 = 0.1;

/// Halvings of a rejected ROS2 sub-step before the step fails: 10/3 ms
/// becomes 0.2 ms, 1/30 of the kite's fastest rotational time scales
/// (Ixx / |dM/dp| = 6 ms in roll; 6 ms for the stalled-tail pitch mode).
pub const MAX_HALVINGS: u32 = 4;

/// Tolerances of ROS2's local error estimate per sub-step: absolute (by
/// unit) and relative. A divergence guard, not an accuracy control: a
/// local error of 1 m/s or 1 rad/s in 3 ms means the step does not follow
/// the dynamics. Resolved flight stays below 0.15 of them in the launch
/// transient and below 0.012 after it (adcp-125, msr-125, 300 s), so that
/// ordinary runs are not changed by a bit; the diverging step of the
/// stalled tail reached 8e3 to 1e6.
const ATOL_POSITION: f64 = 0.1; // m
const ATOL_VELOCITY: f64 = 1.0; // m/s
const ATOL_QUATERNION: f64 = 0.1;
const ATOL_RATE: f64 = 1.0; // rad/s
const RTOL: f64 = 0.1;

/// ROS2's gamma = 1 + 1/sqrt(2) (L-stable).
const ROS2_GAMMA: f64 = 1.0 + std::f64::consts::FRAC_1_SQRT_2;

/// The plant: parameters, surface table and state.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Plant {
    pub params: Params,
    table: SurfaceTable,
    inertia_inv: Matrix3<f64>,
    axes: [SurfaceAxes; 4],
    y: Vec<f64>,
    work: Work,
    #[serde(skip)]
    stages: Stages,
}

/// Index helpers of the state layout.
#[derive(Clone, Copy)]
struct Layout {
    n: usize,
}

impl Layout {
    fn pos(self, j: usize) -> usize {
        3 * (j - 1)
    }
    fn vel(self, j: usize) -> usize {
        3 * self.n + 3 * (j - 1)
    }
    fn quat(self) -> usize {
        6 * self.n
    }
    fn omega(self) -> usize {
        6 * self.n + 4
    }
    fn length(self) -> usize {
        6 * self.n + 7
    }
    fn spool(self) -> usize {
        6 * self.n + 8
    }
    fn size(self) -> usize {
        6 * self.n + 9
    }
    /// Absolute tolerance of state component `i` (`ATOL_*`).
    fn atol(self, i: usize) -> f64 {
        if i < self.vel(1) {
            ATOL_POSITION
        } else if i < self.quat() {
            ATOL_VELOCITY
        } else if i < self.omega() {
            ATOL_QUATERNION
        } else if i < self.length() {
            ATOL_RATE
        } else if i == self.length() {
            ATOL_POSITION
        } else {
            ATOL_VELOCITY
        }
    }
}

fn v3(y: &[f64], i: usize) -> Vector3<f64> {
    Vector3::new(y[i], y[i + 1], y[i + 2])
}

fn put3(y: &mut [f64], i: usize, v: &Vector3<f64>) {
    let t = &mut y[i..i + 3];
    (t[0], t[1], t[2]) = (v.x, v.y, v.z);
}

/// `out = y + h * k`, element-wise.
fn axpy(out: &mut [f64], y: &[f64], h: f64, k: &[f64]) {
    for ((o, y), k) in out.iter_mut().zip(y).zip(k) {
        *o = y + h * k;
    }
}

fn rotation(y: &[f64], i: usize) -> Matrix3<f64> {
    let q = Quaternion::new(y[i], y[i + 1], y[i + 2], y[i + 3]);
    UnitQuaternion::new_unchecked(q)
        .to_rotation_matrix()
        .into_inner()
}

impl Plant {
    /// The plant at its initial state (INTERFACE.md): kite on the sphere of
    /// radius `L` at (elevation, azimuth), velocity `init.speed` along
    /// increasing azimuth, lift (body z) out along the tether, nose along
    /// the velocity (body x = -velocity direction), no angular rate; tether
    /// nodes evenly on the straight line from winch to bridle, moving with
    /// it as a rigid rod; spool at rest.
    pub fn new(params: Params, table: SurfaceTable) -> Result<Plant, String> {
        params.validate()?;
        let inertia_inv = params
            .vehicle
            .inertia
            .try_inverse()
            .ok_or("vehicle.Ixx/Iyy/Izz/Ixz: inertia not invertible")?;
        let lay = Layout {
            n: params.tether.links,
        };
        let axes = surface_axes(&params.vehicle);
        let mut y = vec![0.0; lay.size()];
        let ini = &params.init;
        let (se, ce) = ini.elevation.sin_cos();
        let (sa, ca) = ini.azimuth.sin_cos();
        let radial = Vector3::new(ce * ca, ce * sa, se);
        let east = Vector3::new(-sa, ca, 0.0);
        let x_aft = -east;
        let y_stbd = radial.cross(&x_aft);
        let r = Matrix3::from_columns(&[x_aft, y_stbd, radial]);
        let q = UnitQuaternion::from_matrix(&r);
        let attach = ini.tether_length * radial;
        let v_kite = ini.speed * east;
        let cm = attach - r * params.vehicle.tether_attachment;
        for j in 1..=lay.n {
            let f = j as f64 / lay.n as f64;
            put3(&mut y, lay.pos(j), &(f * attach));
            put3(&mut y, lay.vel(j), &(f * v_kite));
        }
        put3(&mut y, lay.pos(lay.n), &cm);
        let qi = lay.quat();
        y[qi..qi + 4].copy_from_slice(&[q.w, q.i, q.j, q.k]);
        y[lay.length()] = ini.tether_length;
        Ok(Plant {
            params,
            table,
            inertia_inv,
            axes,
            y,
            work: Work::default(),
            stages: Stages::default(),
        })
    }

    fn layout(&self) -> Layout {
        Layout {
            n: self.params.tether.links,
        }
    }

    pub fn links(&self) -> usize {
        self.params.tether.links
    }
    pub fn state(&self) -> &[f64] {
        &self.y
    }
    /// Overwrite the state (tests); its length must match.
    pub fn set_state(&mut self, y: &[f64]) {
        self.y.copy_from_slice(y);
    }
    pub fn kite_position(&self) -> Vector3<f64> {
        v3(&self.y, self.layout().pos(self.links()))
    }
    pub fn kite_velocity(&self) -> Vector3<f64> {
        v3(&self.y, self.layout().vel(self.links()))
    }
    /// Body to ground rotation.
    pub fn attitude(&self) -> Matrix3<f64> {
        rotation(&self.y, self.layout().quat())
    }
    pub fn quaternion(&self) -> [f64; 4] {
        let i = self.layout().quat();
        [self.y[i], self.y[i + 1], self.y[i + 2], self.y[i + 3]]
    }
    /// Body rates (p, q, r), rad/s.
    pub fn omega(&self) -> Vector3<f64> {
        v3(&self.y, self.layout().omega())
    }
    pub fn tether_length(&self) -> f64 {
        self.y[self.layout().length()]
    }
    pub fn spool_speed(&self) -> f64 {
        self.y[self.layout().spool()]
    }
    /// Node `j` (0 = winch, N = bridle), ground frame.
    pub fn node(&self, j: usize) -> Vector3<f64> {
        let n = self.links();
        if j == 0 {
            Vector3::zeros()
        } else if j == n {
            self.kite_position() + self.attitude() * self.params.vehicle.tether_attachment
        } else {
            v3(&self.y, self.layout().pos(j))
        }
    }
    pub fn surface_table(&self) -> &SurfaceTable {
        &self.table
    }

    /// Total mass of the translational body `j` (interior node or kite).
    fn body_mass(&self, j: usize, lc: &LinkConstants) -> f64 {
        if j == self.links() {
            self.params.vehicle.mass + 0.5 * lc.mass
        } else {
            lc.mass
        }
    }

    fn link_constants(&self, length: f64) -> LinkConstants {
        let v = &self.params.vehicle;
        LinkConstants::new(
            &self.params.tether,
            length,
            v.mass,
            v.fluid_density,
            v.gravity,
        )
    }

    /// Right-hand side `dy = f(y)`; fills the link blocks when `jac`.
    fn rhs(&mut self, y: &[f64], u: &Inputs, dy: &mut [f64], jac: bool) -> Diagnostics {
        let n = self.links();
        let veh = &self.params.vehicle;
        let (x, v, rest) = split(y, n);
        let r = rotation(rest, 0);
        let w = Vector3::new(rest[4], rest[5], rest[6]);
        let vk = vec3(&v[n - 1]);
        let lc = self.link_constants(rest[7]);

        // Hydrodynamics of the four surfaces, each in its own flow.
        let incr = control_increments(veh, u.deflections);
        let hydro = (veh, &self.table, &self.axes, &incr);
        let (f_hydro, mut m_kite) = kite_hydro(hydro, u, &r, &vk, &w);
        if jac {
            let base = (&f_hydro, &m_kite);
            let [fv, fw, mv, mw] = kite_hydro_jacobian(hydro, u, &r, &vk, &w, base);
            let wk = &mut self.work;
            (wk.kite_fv, wk.kite_fw, wk.kite_mv, wk.kite_mw) = (fv, fw, mv, mw);
        }
        let veh = &self.params.vehicle;
        let up_body = r.row(2).transpose();
        let buoy = veh.buoyancy();
        let mut f_kite = f_hydro + Vector3::new(0.0, 0.0, buoy - veh.weight());
        m_kite += veh.buoyancy_centre.cross(&(buoy * up_body));

        // Tether: link i+1 joins body i (the winch for i = 0) and body i+1;
        // node forces accumulate in the velocity slots of dy.
        let r_att = veh.tether_attachment;
        let bridle = bridle(&r, &vec3(&x[n - 1]), &vk, &w, &r_att);
        let (dx, dv, drest) = split_mut(dy, n);
        let mut diag = Diagnostics {
            max_strain: f64::NEG_INFINITY,
            ..Default::default()
        };
        for_each_link(x, v, bridle, |i, lower, upper| {
            let l = link_load(&lc, lower, upper, &u.flow[5 + i]);
            if i > 0 {
                dv[i - 1] = arr3(&(vec3(&dv[i - 1]) + l.on_lower));
            }
            if i + 1 < n {
                dv[i] = arr3(&l.on_upper);
            } else {
                f_kite += l.on_upper;
                m_kite += r_att.cross(&r.tr_mul(&l.on_upper));
                diag.tension_kite = l.tension;
            }
            if i == 0 {
                diag.tension_winch = l.tension;
            }
            diag.max_strain = diag.max_strain.max(l.strain);
            if jac {
                self.work.stiff[i] = l.stiffness(&lc);
                self.work.damp[i] = l.damping(&lc);
                self.work.drag[i] = l.drag_damping();
            }
        });
        let veh = &self.params.vehicle;
        let inv_node = 1.0 / lc.mass;
        for f in &mut dv[..n - 1] {
            *f = f.map(|c| c * inv_node);
        }
        dv[n - 1] = arr3(&(f_kite * (1.0 / self.body_mass(n, &lc))));
        for (d, v) in dx.iter_mut().zip(v) {
            *d = *v;
        }

        // Rigid-body rotation.
        let (qw, qx, qy, qz) = (rest[0], rest[1], rest[2], rest[3]);
        drest[0] = 0.5 * (-qx * w.x - qy * w.y - qz * w.z);
        drest[1] = 0.5 * (qw * w.x + qy * w.z - qz * w.y);
        drest[2] = 0.5 * (qw * w.y + qz * w.x - qx * w.z);
        drest[3] = 0.5 * (qw * w.z + qx * w.y - qy * w.x);
        let iw = veh.inertia * w;
        let dw = self.inertia_inv * (m_kite - w.cross(&iw));
        drest[4..7].copy_from_slice(dw.as_slice());

        // Spool: L' = u, u' = (u_cmd - u)/tau with the optional limits.
        let wp = &self.params.winch;
        let mut cmd = u.winch_speed;
        if wp.max_speed > 0.0 {
            cmd = cmd.clamp(-wp.max_speed, wp.max_speed);
        }
        let spool = rest[8];
        let mut acc = (cmd - spool) / wp.time_constant;
        if wp.max_accel > 0.0 {
            acc = acc.clamp(-wp.max_accel, wp.max_accel);
        }
        drest[7] = spool;
        drest[8] = acc;
        diag
    }

    /// Diagnostics at the current state.
    pub fn diagnostics(&self) -> Diagnostics {
        let n = self.links();
        let lc = self.link_constants(self.tether_length());
        let (x, v, rest) = split(&self.y, n);
        let r = rotation(rest, 0);
        let w = Vector3::new(rest[4], rest[5], rest[6]);
        let r_att = self.params.vehicle.tether_attachment;
        let bridle = bridle(&r, &vec3(&x[n - 1]), &vec3(&v[n - 1]), &w, &r_att);
        let mut d = Diagnostics {
            max_strain: f64::NEG_INFINITY,
            ..Default::default()
        };
        // Tension and strain do not depend on the flow (only the drag does).
        for_each_link(x, v, bridle, |i, lower, upper| {
            let l = link_load(&lc, lower, upper, &Vector3::zeros());
            if i == 0 {
                d.tension_winch = l.tension;
            }
            d.tension_kite = l.tension;
            d.max_strain = d.max_strain.max(l.strain);
        });
        d
    }

    /// Derivative at the current state (tests).
    pub fn derivative(&mut self, u: &Inputs) -> Vec<f64> {
        let y = self.y.clone();
        let mut dy = vec![0.0; y.len()];
        self.rhs(&y, u, &mut dy, false);
        dy
    }

    fn ensure_work(&mut self) {
        let (size, n, lay) = (self.y.len(), self.links(), self.layout());
        let s = &mut self.stages;
        if s.atol.len() != size {
            s.buf = vec![0.0; 6 * size];
            s.atol = (0..size).map(|i| lay.atol(i)).collect();
        }
        let w = &mut self.work;
        if w.stiff.len() != n {
            for m in [
                &mut w.stiff,
                &mut w.damp,
                &mut w.drag,
                &mut w.pivot_inv,
                &mut w.off,
                &mut w.elim,
            ] {
                *m = vec![Matrix3::zeros(); n];
            }
        }
    }

    /// Factor `A = M - gh C - gh^2 K` (block tridiagonal, symmetric; C, K
    /// the velocity and position Jacobians of the forces: link springs,
    /// dampers and drag, and the kite's hydrodynamic damping) from the
    /// blocks of the last `rhs(.., jac = true)`, and the rotational rows.
    fn factor(&mut self, gh: f64) -> Result<(), String> {
        let n = self.links();
        let lc = self.link_constants(self.y[self.layout().length()]);
        self.work.node_mass = lc.mass;
        self.work.kite_mass = self.body_mass(n, &lc);
        let id = Matrix3::identity();
        for j in 1..=n {
            let mut a = id * self.body_mass(j, &lc);
            for i in [j, j + 1] {
                if i <= n {
                    let w = &self.work;
                    a += gh * (w.damp[i - 1] + w.drag[i - 1]) + gh * gh * w.stiff[i - 1];
                }
            }
            if j == n {
                // Rotation eliminated: its rows are
                // (I - gh dM/dw) kw + gh (-dM/dv) kv = I rw.
                let inertia = self.params.vehicle.inertia;
                let w = &mut self.work;
                w.rot_z = (inertia - gh * w.kite_mw)
                    .try_inverse()
                    .ok_or("singular rotational matrix")?;
                a += gh * w.kite_fv + gh * gh * w.kite_fw * w.rot_z * w.kite_mv;
            }
            // off[j-1] couples bodies j and j+1 through link j+1.
            if j < n {
                let w = &self.work;
                // Lower and upper blocks are equal (not transposed), as the
                // block-tridiagonal elimination below assumes.
                self.work.off[j - 1] = -(gh * (w.damp[j] - w.drag[j]) + gh * gh * w.stiff[j]);
            }
            if j > 1 {
                let b = self.work.off[j - 2];
                a -= b * self.work.pivot_inv[j - 2] * b;
            }
            self.work.pivot_inv[j - 1] = a
                .try_inverse()
                .ok_or_else(|| format!("singular tether matrix at node {j}"))?;
            if j < n {
                self.work.elim[j - 1] = self.work.off[j - 1] * self.work.pivot_inv[j - 1];
            }
        }
        self.work.build_products(gh, &self.params.vehicle.inertia);
        Ok(())
    }

    /// `k = W^-1 r` with `W = I - gh J`, J the approximate Jacobian of
    /// `factor`: the translational rows couple along the tether, the body
    /// rates through the rotational damping; the others are copied.
    fn solve(&mut self, gh: f64, r: &[f64], k: &mut [f64]) {
        let n = self.links();
        if self.work.products.gh != gh {
            self.work.build_products(gh, &self.params.vehicle.inertia);
        }
        let w = &self.work;
        let p = &w.products;
        let (rx, rv, r_rest) = split(r, n);
        let (kx, kv, k_rest) = split_mut(k, n);
        // Quaternion, length and spool speed (fixed-size copies: no memcpy
        // call for nine numbers).
        k_rest[..4].copy_from_slice(&r_rest[..4]);
        k_rest[7..9].copy_from_slice(&r_rest[7..9]);
        let rw = Vector3::new(r_rest[4], r_rest[5], r_rest[6]);
        // Body j (1-based) has the right-hand side m_j rv_j - (t_j -
        // t_{j+1}), t_i = gh S_i (rx_i - rx_{i-1}) the spring term of link
        // i; forward elimination leaves the modified sides in kv.
        let mut t_lower = p.gh_stiff[0] * vec3(&rx[0]);
        for j in 0..n {
            let kite = j + 1 == n;
            let t_upper = if kite {
                Vector3::zeros()
            } else {
                p.gh_stiff[j + 1] * (vec3(&rx[j + 1]) - vec3(&rx[j]))
            };
            let m = if kite { w.kite_mass } else { w.node_mass };
            let mut b = m * vec3(&rv[j]) - t_lower + t_upper;
            if kite {
                b += p.fw_rot * rw;
            }
            if j > 0 {
                b -= w.elim[j - 1] * vec3(&kv[j - 1]);
            }
            kv[j] = arr3(&b);
            t_lower = t_upper;
        }
        let mut next = Vector3::zeros();
        for j in (0..n).rev() {
            let mut b = vec3(&kv[j]);
            if j + 1 < n {
                b -= w.off[j] * next;
            }
            next = w.pivot_inv[j] * b;
            kv[j] = arr3(&next);
            kx[j] = arr3(&(vec3(&rx[j]) + gh * next));
        }
        // `next` is now the kite's kv.
        let kw = p.rot_inertia * rw - p.rot_mv * next;
        k_rest[4..7].copy_from_slice(kw.as_slice());
    }

    /// One internal step of length `h` with the configured method; the
    /// implicit methods rebuild their matrix W when `refresh` (else they
    /// reuse the last one, built for the same `h`).
    ///
    /// Returns whether the step is accepted: the new state is finite and,
    /// for ROS2, its local error estimate is within the tolerances (see
    /// `Plant::error_estimate`).
    pub fn substep(&mut self, u: &Inputs, h: f64, refresh: bool) -> Result<bool, String> {
        self.ensure_work();
        let size = self.y.len();
        let mut buf = std::mem::take(&mut self.stages.buf);
        let (k1, rest) = buf.split_at_mut(size);
        let (k2, rest) = rest.split_at_mut(size);
        let (k3, rest) = rest.split_at_mut(size);
        let (k4, rest) = rest.split_at_mut(size);
        let (tmp, y) = rest.split_at_mut(size);
        y.copy_from_slice(&self.y);
        let method = self.params.solver.method;
        match method {
            Method::Ros2 => {
                let gh = ROS2_GAMMA * h;
                self.rhs(y, u, tmp, refresh);
                if refresh {
                    self.factor(gh)?;
                }
                self.solve(gh, tmp, k1);
                axpy(k3, y, h, k1);
                self.rhs(k3, u, tmp, false);
                for i in 0..size {
                    tmp[i] -= 2.0 * k1[i];
                }
                self.solve(gh, tmp, k2);
                // Embedded first-order solution y0 + h k1: the difference
                // h (k1 + k2) / 2 estimates the local error; filtered by
                // W^-1 (Shampine), which damps the estimate in the stiff,
                // L-stably damped tether modes and amplifies it in a mode
                // near W's singularity.
                let o = &mut self.y[..size];
                for i in 0..size {
                    o[i] = y[i] + h * (1.5 * k1[i] + 0.5 * k2[i]);
                    tmp[i] = 0.5 * h * (k1[i] + k2[i]);
                }
                self.solve(gh, tmp, k4);
            }
            Method::ImplicitEuler => {
                self.rhs(y, u, tmp, refresh);
                if refresh {
                    self.factor(h)?;
                }
                self.solve(h, tmp, k1);
                axpy(&mut self.y, y, h, k1);
            }
            Method::Rk4 => {
                self.rhs(y, u, k1, false);
                axpy(tmp, y, 0.5 * h, k1);
                self.rhs(tmp, u, k2, false);
                axpy(tmp, y, 0.5 * h, k2);
                self.rhs(tmp, u, k3, false);
                axpy(tmp, y, h, k3);
                self.rhs(tmp, u, k4, false);
                for i in 0..size {
                    let k = k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i];
                    self.y[i] = y[i] + h / 6.0 * k;
                }
            }
        }
        self.stages.buf = buf;
        let ros2 = method == Method::Ros2;
        self.normalize_quaternion();
        Ok(self.state_is_finite() && (!ros2 || self.error_within_tolerance()))
    }

    fn state_is_finite(&self) -> bool {
        self.y.iter().fold(true, |ok, v| ok & v.is_finite())
    }

    /// Whether every ratio of [`Plant::error_estimate`] is <= 1 (false
    /// for NaN), without dividing: the test of every sub-step.
    fn error_within_tolerance(&self) -> bool {
        let s = &self.stages;
        let (e, y0, atol) = (s.get(K4), s.get(Y0), &s.atol[..]);
        let size = atol.len();
        let (e, y0) = (&e[..size], &y0[..size]);
        let mut ok = true;
        for i in 0..size {
            ok &= e[i].abs() <= atol[i] + RTOL * y0[i].abs();
        }
        ok
    }

    /// Largest `|err_i| / (atol_i + RTOL |y_i|)` of the last ROS2 step and
    /// the index of that component. The bound is a divergence guard, not an
    /// accuracy control: ROS2's stability function has a pole at
    /// `h lambda = 1/gamma`, so a mode with a positive real eigenvalue near
    /// `1/(gamma h)` (e.g. the pitch damping reversed by a stalled tail,
    /// `dM/dq > 0`) is amplified by orders of magnitude in one step while
    /// the state stays finite. In resolved flight the estimate is far below
    /// these tolerances (see `ATOL_*`).
    fn error_estimate(&self) -> (f64, usize) {
        let s = &self.stages;
        let mut worst = (0.0, 0);
        for (i, ((e, y), atol)) in s.get(K4).iter().zip(s.get(Y0)).zip(&s.atol).enumerate() {
            let r = e.abs() / (atol + RTOL * y.abs());
            if r > worst.0 || r.is_nan() {
                worst = (r, i);
            }
        }
        worst
    }

    /// Name of state component `i` (error messages).
    fn component_name(&self, i: usize) -> String {
        let lay = self.layout();
        let n = lay.n;
        let axis = |k: usize| ["x", "y", "z"][k % 3];
        let body = |j: usize| {
            if j == n {
                "kite".to_string()
            } else {
                format!("tether node {j}")
            }
        };
        if i < lay.vel(1) {
            format!("{} position {}", body(i / 3 + 1), axis(i))
        } else if i < lay.quat() {
            let k = i - lay.vel(1);
            format!("{} velocity v{}", body(k / 3 + 1), axis(k))
        } else if i < lay.omega() {
            format!("kite attitude quaternion[{}]", i - lay.quat())
        } else if i < lay.length() {
            format!("kite body rate {}", ["p", "q", "r"][i - lay.omega()])
        } else if i == lay.length() {
            "tether length".into()
        } else {
            "spool speed".into()
        }
    }

    fn normalize_quaternion(&mut self) {
        let i = self.layout().quat();
        let norm = self.y[i..i + 4].iter().map(|v| v * v).sum::<f64>().sqrt();
        for v in &mut self.y[i..i + 4] {
            *v /= norm;
        }
    }

    /// Advance by `h` with the inputs held, in equal sub-steps no longer
    /// than `solver.max_step`. The implicit methods rebuild W when the
    /// sub-step length changes and otherwise every [`W_REFRESH`] s: a
    /// W-method keeps its order with an outdated matrix, and in 100 ms the
    /// kite turns by less than 0.1 rad (mean power changes by 0.004 % against
    /// a refresh every 10 ms).
    ///
    /// A ROS2 sub-step whose local error estimate exceeds the tolerances is
    /// rejected and redone as two halves, down to [`MAX_HALVINGS`] halvings;
    /// beyond that the step fails with an error naming the diverging state
    /// component, instead of passing on a finite but absurd state.
    pub fn advance(&mut self, u: &Inputs, h: f64) -> Result<(), String> {
        let n = bounded_substeps(h, self.params.solver.max_step)?;
        let dt = h / n as f64;
        for _ in 0..n {
            self.checked_substep(u, dt, 0)?;
        }
        Ok(())
    }

    fn checked_substep(&mut self, u: &Inputs, dt: f64, halvings: u32) -> Result<(), String> {
        let w = &mut self.work;
        // A master's h_k = t_{k+1} - t_k differs from h in the last bits; a W
        // matrix built for a sub-step within 1e-9 of dt is as good (a W-method
        // keeps its order with an approximate matrix), so rounding does not
        // force a rebuild every step.
        let refresh = (w.step - dt).abs() > 1e-9 * dt || w.age >= W_REFRESH - 1e-12;
        if refresh {
            (w.step, w.age) = (dt, 0.0);
        }
        w.age += dt;
        if self.substep(u, dt, refresh)? {
            return Ok(());
        }
        if halvings == MAX_HALVINGS {
            return Err(self.divergence_message(u, dt));
        }
        self.y.copy_from_slice(self.stages.get(Y0));
        for _ in 0..2 {
            self.checked_substep(u, 0.5 * dt, halvings + 1)?;
        }
        Ok(())
    }

    /// What diverged, and the state before the failed sub-step.
    fn divergence_message(&self, u: &Inputs, dt: f64) -> String {
        let (err, i) = self.error_estimate();
        let y0 = self.stages.get(Y0);
        let lay = self.layout();
        let n = lay.n;
        let what = if self.state_is_finite() && err.is_finite() {
            format!(
                "{}: local error estimate {:.3e} times its tolerance",
                self.component_name(i),
                err
            )
        } else {
            "the state became non-finite".into()
        };
        format!(
            "integration diverged at internal step {dt:.3e} s (after {MAX_HALVINGS} halvings): \
             {what}; state before the step: kite speed {:.3} m/s, body rates {:.3?} rad/s, \
             deflections {:.3?} rad",
            v3(y0, lay.vel(n)).norm(),
            v3(y0, lay.omega()).as_slice(),
            u.deflections,
        )
    }
}

/// What the hydrodynamic loads need besides the state: the vehicle, its
/// table and surface axes, and the control increments of the held
/// deflections (`control_increments`).
type Hydro<'a> = (
    &'a kite_vehicle::Vehicle,
    &'a SurfaceTable,
    &'a [SurfaceAxes; 4],
    &'a [(f64, f64); 4],
);

/// Hydrodynamic force (ground) and moment (body) on the kite at attitude
/// `r`, CM velocity `vk` (ground) and body rates `w`.
fn kite_hydro(
    (veh, table, axes, incr): Hydro,
    u: &Inputs,
    r: &Matrix3<f64>,
    vk: &Vector3<f64>,
    w: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    let (mut f, mut m) = (Vector3::zeros(), Vector3::zeros());
    for (s, surface) in veh.surfaces.iter().enumerate() {
        let rs = surface.aero_centre;
        let v_app = r.tr_mul(&(u.flow[1 + s] - vk)) - w.cross(&rs);
        let force = surface_load(veh, table, s, &axes[s], incr[s], &v_app).force;
        f += force;
        m += rs.cross(&force);
    }
    (r * f, m)
}

/// Walk the tether from the winch to the kite: `f(i, lower, upper)` for
/// link i, whose ends are (position, velocity) of node i - 1 (the winch, at
/// rest at the origin, for i = 0) and node i (the bridle for the last
/// link). `x`, `v` are the tether nodes' states, the kite's CM last.
#[inline(always)]
fn for_each_link(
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

/// Position and velocity (ground) of the bridle, the tether's attachment
/// point `r_att` (body), of a kite at attitude `r`, CM `xk`, CM velocity
/// `vk` and body rates `w`.
fn bridle(
    r: &Matrix3<f64>,
    xk: &Vector3<f64>,
    vk: &Vector3<f64>,
    w: &Vector3<f64>,
    r_att: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    (xk + r * r_att, vk + r * w.cross(r_att))
}

/// Jacobian of [`kite_hydro`] in (vk, w): `(-dF/dv, dF/dw, -dM/dv,
/// dM/dw)`, once per W refresh. Forward differences from the computed
/// `(f0, m0)` in v_x, v_z and q, which keep a kite that is symmetric about
/// the ground x-z plane symmetric; central differences in v_y, p and r, so
/// that such a state gets an exactly mirror-symmetric W (forward
/// differences leave O(d) asymmetric entries).
#[allow(clippy::too_many_arguments)]
fn kite_hydro_jacobian(
    hydro: Hydro,
    u: &Inputs,
    r: &Matrix3<f64>,
    vk: &Vector3<f64>,
    w: &Vector3<f64>,
    (f0, m0): (&Vector3<f64>, &Vector3<f64>),
) -> [Matrix3<f64>; 4] {
    let mut out = [Matrix3::zeros(); 4];
    // sqrt(machine epsilon) relative to the speeds involved.
    let d = 1.5e-8 * (1.0 + vk.norm() + (u.flow[0] - vk).norm());
    let eval = |k: usize, e: Vector3<f64>| {
        if k < 3 {
            kite_hydro(hydro, u, r, &(vk + e), w)
        } else {
            kite_hydro(hydro, u, r, vk, &(w + e))
        }
    };
    for k in 0..6 {
        let mut e = Vector3::zeros();
        e[k % 3] = d;
        let (f, m) = eval(k, e);
        let (df, dm) = if matches!(k, 1 | 3 | 5) {
            let (fm, mm) = eval(k, -e);
            ((f - fm) / (2.0 * d), (m - mm) / (2.0 * d))
        } else {
            ((f - f0) / d, (m - m0) / d)
        };
        if k < 3 {
            out[0].set_column(k, &-df);
            out[2].set_column(k, &-dm);
        } else {
            out[1].set_column(k - 3, &df);
            out[3].set_column(k - 3, &dm);
        }
    }
    out
}

impl Plant {
    /// Check a plant decoded from an FMU state before it is used: valid
    /// parameters, a state vector and link blocks of the size its tether
    /// links need (the integrator indexes them by link), finite values.
    pub fn check_state(&self) -> Result<(), String> {
        self.params.validate()?;
        let n = self.params.tether.links;
        let size = Layout { n }.size();
        if self.y.len() != size {
            return Err(format!(
                "the plant state has {} components; tether.links = {n} needs {size}",
                self.y.len()
            ));
        }
        if let Some(i) = self.y.iter().position(|x| !x.is_finite()) {
            return Err(format!("plant state component {i} is {}", self.y[i]));
        }
        let w = &self.work;
        for (name, blocks) in [
            ("stiff", &w.stiff),
            ("damp", &w.damp),
            ("drag", &w.drag),
            ("pivot_inv", &w.pivot_inv),
            ("off", &w.off),
            ("elim", &w.elim),
        ] {
            if blocks.len() != n {
                return Err(format!(
                    "the plant's {name} blocks are {}; tether.links = {n} needs {n}",
                    blocks.len()
                ));
            }
        }
        if ![w.node_mass, w.kite_mass, w.step, w.age]
            .iter()
            .all(|x| x.is_finite())
        {
            return Err("the plant's iteration matrix data is not finite".into());
        }
        Ok(())
    }
}

/// Number of equal sub-steps of at most `max_step` in a communication step
/// `h`. A ratio within 1e-9 above a whole number counts as that number: masters
/// form h_k = t_{k+1} - t_k, which lands a few ulps above or below h, and the
/// sub-step count must not flip between 3 and 4 on such rounding.
pub(crate) fn substeps(h: f64, max_step: f64) -> usize {
    ((h / max_step) * (1.0 - 1e-9)).ceil().max(1.0) as usize
}

/// Most sub-steps one communication step may take: a DoStep must return
/// in bounded time, and a sub-step costs 1-10 us (1 to [`crate::MAX_LINKS`]
/// links, BENCHMARKS.md), so this is at most a few seconds of CPU.
pub const MAX_SUBSTEPS: f64 = 1e6;

/// [`substeps`], or an error naming `solver.max_step` when `h / max_step`
/// exceeds [`MAX_SUBSTEPS`] (checked in floating point, before the count
/// could saturate to a loop that never ends).
pub(crate) fn bounded_substeps(h: f64, max_step: f64) -> Result<usize, String> {
    let ratio = h / max_step;
    if ratio.is_nan() || ratio > MAX_SUBSTEPS {
        return Err(format!(
            "a communication step of {h:e} s needs {:e} sub-steps of solver.max_step = {max_step:e} s, \
             more than the {MAX_SUBSTEPS:e} one step may take: use shorter communication steps or a \
             larger solver.max_step",
            ratio
        ));
    }
    Ok(substeps(h, max_step))
}

#[cfg(test)]
mod substep_tests {
    #[test]
    fn rounding_of_the_master_step_does_not_change_the_count() {
        let m = crate::DEFAULT_INTERNAL_STEP;
        for h in [0.01, 0.00999999999999801, 0.010000000000002] {
            assert_eq!(super::substeps(h, m), 3, "h = {h:e}");
        }
        assert_eq!(super::substeps(0.0101, m), 4);
        assert_eq!(super::substeps(1e-4, m), 1);
    }

    #[test]
    fn a_step_beyond_the_sub_step_budget_is_an_error_not_an_endless_loop() {
        let m = crate::DEFAULT_INTERNAL_STEP;
        assert_eq!(super::bounded_substeps(0.01, m), Ok(3));
        for (h, max_step) in [(0.01, 1e-300), (1e9, m), (1e308, m), (f64::INFINITY, m)] {
            let e = super::bounded_substeps(h, max_step).unwrap_err();
            assert!(e.contains("solver.max_step"), "{e}");
        }
    }
}
