//! The state vector (ground frame unless said otherwise), with N links:
//! - translational bodies j = 1..=N: j < N the interior tether nodes, j = N
//!   the kite's centre of mass; positions at `3(j-1)`, velocities at
//!   `3N + 3(j-1)`;
//! - the kite's attitude quaternion (w, x, y, z), body to ground, at `6N`;
//! - the body angular rates (p, q, r) at `6N+4`;
//! - the unspooled tether length at `6N+7` and the spool speed at `6N+8`.

use nalgebra::Vector3;

/// Absolute tolerances of the divergence guard's local error estimate per
/// sub-step, by unit (`integrate::Stepper`): a local error of 1 m/s or
/// 1 rad/s in 3 ms means the step does not follow the dynamics.
const ATOL_POSITION: f64 = 0.1; // m
const ATOL_VELOCITY: f64 = 1.0; // m/s
const ATOL_QUATERNION: f64 = 0.1;
const ATOL_RATE: f64 = 1.0; // rad/s

/// Index helpers of the state layout.
#[derive(Clone, Copy)]
pub struct Layout {
    /// Number of links N.
    pub n: usize,
}

impl Layout {
    pub fn pos(self, j: usize) -> usize {
        3 * (j - 1)
    }
    pub fn vel(self, j: usize) -> usize {
        3 * self.n + 3 * (j - 1)
    }
    pub fn quat(self) -> usize {
        6 * self.n
    }
    pub fn omega(self) -> usize {
        6 * self.n + 4
    }
    pub fn length(self) -> usize {
        6 * self.n + 7
    }
    pub fn spool(self) -> usize {
        6 * self.n + 8
    }
    pub fn size(self) -> usize {
        6 * self.n + 9
    }

    /// Absolute tolerance of state component `i` (`ATOL_*`).
    pub fn atol(self, i: usize) -> f64 {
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

    /// Name of state component `i` (error messages).
    pub fn component_name(self, i: usize) -> String {
        let n = self.n;
        let axis = |k: usize| ["x", "y", "z"][k % 3];
        let body = |j: usize| {
            if j == n {
                "kite".to_string()
            } else {
                format!("tether node {j}")
            }
        };
        if i < self.vel(1) {
            format!("{} position {}", body(i / 3 + 1), axis(i))
        } else if i < self.quat() {
            let k = i - self.vel(1);
            format!("{} velocity v{}", body(k / 3 + 1), axis(k))
        } else if i < self.omega() {
            format!("kite attitude quaternion[{}]", i - self.quat())
        } else if i < self.length() {
            format!("kite body rate {}", ["p", "q", "r"][i - self.omega()])
        } else if i == self.length() {
            "tether length".into()
        } else {
            "spool speed".into()
        }
    }
}

/// Positions, velocities (as 3-vectors of the N bodies) and the rest
/// (quaternion, body rates, length, spool speed) of a state-sized vector.
pub fn split(y: &[f64], n: usize) -> (&[[f64; 3]], &[[f64; 3]], &[f64]) {
    let (x, rest) = y.split_at(3 * n);
    let (v, rest) = rest.split_at(3 * n);
    (x.as_chunks().0, v.as_chunks().0, rest)
}

pub fn split_mut(y: &mut [f64], n: usize) -> (&mut [[f64; 3]], &mut [[f64; 3]], &mut [f64]) {
    let (x, rest) = y.split_at_mut(3 * n);
    let (v, rest) = rest.split_at_mut(3 * n);
    (x.as_chunks_mut().0, v.as_chunks_mut().0, rest)
}

pub fn vec3(a: &[f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

pub fn arr3(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// The 3-vector at `y[i..i + 3]`.
pub fn v3(y: &[f64], i: usize) -> Vector3<f64> {
    Vector3::new(y[i], y[i + 1], y[i + 2])
}

pub fn put3(y: &mut [f64], i: usize, v: &Vector3<f64>) {
    let t = &mut y[i..i + 3];
    (t[0], t[1], t[2]) = (v.x, v.y, v.z);
}
