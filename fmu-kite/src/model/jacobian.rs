//! The approximate Jacobian J of the equations of motion and the
//! factorisation of `W = I - gh J` for the linearly implicit methods.
//!
//! J holds the forces' dependence on the translational bodies' positions
//! and velocities (tether springs, dampers and drag: block tridiagonal
//! along the tether) and the kite's hydrodynamic damping in velocity and
//! body rates; the quaternion, length and spool rows are the identity.
//! Eliminating the positions (`kx = rx + gh kv`) and the body rates leaves
//! the block-tridiagonal, symmetric `A = M - gh C - gh^2 K` in the
//! velocities (C, K the velocity and position Jacobians of the forces).
//!
//! With added mass the kite's translational and rotational rows share the
//! 6x6 mass matrix of [`super::added_mass`] (its ground-frame blocks at the
//! attitude of the last refresh): `W` is multiplied by it, so that the
//! kite's rows read `M_6 (k - r) = gh (dG/dy) k` with G the loads.

use super::added_mass::KiteMass;
use super::hydro::Hydro;
use super::layout::{arr3, split, split_mut, vec3};
use super::tether::{LinkConstants, LinkLoad};
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Jacobian blocks and the factorisation of W. Part of the FMU state: W is
/// reused over several steps, so a restored state must carry it to
/// reproduce the run bit for bit.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Jacobian {
    /// Link blocks S_i, D_i (i = 1..=N at index i-1).
    stiff: Vec<Matrix3<f64>>,
    damp: Vec<Matrix3<f64>>,
    /// Drag damping of each link (see `LinkLoad::drag_damping`).
    drag: Vec<Matrix3<f64>>,
    /// Hydrodynamic Jacobian of the kite (`hydro_jacobian`) at the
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
    /// The kite's mass matrix with added mass (`hydro.added_mass`); the
    /// scalar `kite_mass` and the inertia without.
    added: Option<KiteMass>,
    /// Block-tridiagonal factorisation: inverted pivots and off-diagonals.
    pivot_inv: Vec<Matrix3<f64>>,
    off: Vec<Matrix3<f64>>,
    /// `off[j] * pivot_inv[j]`, the forward-elimination multipliers.
    elim: Vec<Matrix3<f64>>,
    /// Products that `solve` applies to every right-hand side, built from
    /// the fields above for `products.gh` ([`Jacobian::build_products`]); a
    /// cache, rebuilt after a restore.
    #[serde(skip)]
    products: Products,
}

/// See [`Jacobian::build_products`].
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
    /// With added mass: the kite's translational side is `kite_rv rv + ..`
    /// instead of `m rv + ..`, and its body-rate increment gets `rot_rv
    /// rv`.
    kite_rv: Matrix3<f64>,
    rot_rv: Matrix3<f64>,
}

impl Jacobian {
    /// Empty blocks for `n` links.
    pub fn new(n: usize) -> Self {
        let zero = vec![Matrix3::zeros(); n];
        Jacobian {
            stiff: zero.clone(),
            damp: zero.clone(),
            drag: zero.clone(),
            pivot_inv: zero.clone(),
            off: zero.clone(),
            elim: zero,
            ..Default::default()
        }
    }

    /// Whether a decoded Jacobian fits `n` links: the solves index its
    /// blocks by link, so a changed FMU state must not reach them with
    /// other lengths.
    pub fn check(&self, n: usize) -> Result<(), String> {
        let blocks = [
            ("stiff", &self.stiff),
            ("damp", &self.damp),
            ("drag", &self.drag),
            ("pivot_inv", &self.pivot_inv),
            ("off", &self.off),
            ("elim", &self.elim),
        ];
        for (name, b) in blocks {
            if b.len() != n {
                return Err(format!(
                    "the plant's {name} blocks are {}; tether.links = {n} needs {n}",
                    b.len()
                ));
            }
        }
        match self.node_mass.is_finite() && self.kite_mass.is_finite() {
            true => Ok(()),
            false => Err("the plant's iteration matrix masses are not finite".into()),
        }
    }

    /// The translational masses (`rigid_body::body_masses`).
    pub fn record_masses(&mut self, (node, kite): (f64, f64)) {
        (self.node_mass, self.kite_mass) = (node, kite);
    }

    /// The kite's mass matrix with added mass, `None` without.
    pub fn record_added_mass(&mut self, blocks: Option<KiteMass>) {
        self.added = blocks;
    }

    /// The blocks of link `i` (0-based) from its load.
    #[inline]
    pub fn record_link(&mut self, i: usize, l: &LinkLoad, lc: &LinkConstants) {
        self.stiff[i] = l.stiffness(lc);
        self.damp[i] = l.damping(lc);
        self.drag[i] = l.drag_damping(lc);
    }

    /// The kite's hydrodynamic blocks at attitude `r`, CM velocity `vk` and
    /// body rates `w`, where the loads are `(f0, m0)`.
    pub fn record_hydro(
        &mut self,
        hydro: Hydro,
        r: &Matrix3<f64>,
        vk: &Vector3<f64>,
        w: &Vector3<f64>,
        loads: (&Vector3<f64>, &Vector3<f64>),
    ) {
        let [fv, fw, mv, mw] = hydro_jacobian(hydro, r, vk, w, loads);
        (self.kite_fv, self.kite_fw, self.kite_mv, self.kite_mw) = (fv, fw, mv, mw);
    }

    /// Build [`Products`] for `gh` (deterministic in the serialised
    /// fields, so that a restored state continues bit for bit).
    fn build_products(&mut self, gh: f64, inertia: &Matrix3<f64>) {
        let coupling = self.added.as_ref().map(|k| self.coupling(gh, k));
        let p = &mut self.products;
        p.gh_stiff.clear();
        p.gh_stiff.extend(self.stiff.iter().map(|s| gh * s));
        match (&self.added, coupling) {
            (Some(k), Some((fw, mv))) => {
                // Kite rows (ground translation, body rotation):
                // (tt + gh fv) kv - fw' kw = tt rv + tr rw + (tether),
                // mv' kv + (rr - gh mw) kw = tr^T rv + rr rw, with
                // fw' = gh dF/dw - tr and mv' = gh (-dM/dv) + tr^T.
                p.rot_inertia = self.rot_z * k.rr;
                p.fw_rot = k.tr + fw * p.rot_inertia;
                p.rot_mv = self.rot_z * mv;
                p.rot_rv = self.rot_z * k.tr.transpose();
                p.kite_rv = k.tt + fw * p.rot_rv;
            }
            _ => {
                p.rot_inertia = self.rot_z * inertia;
                p.fw_rot = gh * self.kite_fw * p.rot_inertia;
                p.rot_mv = gh * self.rot_z * self.kite_mv;
            }
        }
        p.gh = gh;
    }

    /// `(gh dF/dw - tr, gh (-dM/dv) + tr^T)`: the kite's couplings of
    /// translation and rotation in W with added mass.
    fn coupling(&self, gh: f64, k: &KiteMass) -> (Matrix3<f64>, Matrix3<f64>) {
        (
            gh * self.kite_fw - k.tr,
            gh * self.kite_mv + k.tr.transpose(),
        )
    }

    /// Factor `A = M - gh C - gh^2 K` (block tridiagonal, symmetric) from
    /// the recorded blocks, and the rotational rows; `inertia` the kite's.
    pub fn factor(&mut self, gh: f64, inertia: &Matrix3<f64>) -> Result<(), String> {
        let n = self.stiff.len();
        let id = Matrix3::identity();
        for j in 1..=n {
            let mass = if j == n {
                self.kite_mass
            } else {
                self.node_mass
            };
            let mut a = match (&self.added, j == n) {
                (Some(k), true) => k.tt,
                _ => id * mass,
            };
            for i in [j, j + 1] {
                if i <= n {
                    a += gh * (self.damp[i - 1] + self.drag[i - 1]) + gh * gh * self.stiff[i - 1];
                }
            }
            if j == n {
                a += self.eliminate_rotation(gh, inertia)?;
            }
            // off[j-1] couples bodies j and j+1 through link j+1.
            if j < n {
                // Lower and upper blocks are equal (not transposed), as the
                // block-tridiagonal elimination below assumes.
                self.off[j - 1] = -(gh * (self.damp[j] - self.drag[j]) + gh * gh * self.stiff[j]);
            }
            if j > 1 {
                let b = self.off[j - 2];
                a -= b * self.pivot_inv[j - 2] * b;
            }
            self.pivot_inv[j - 1] = a
                .try_inverse()
                .ok_or_else(|| format!("singular tether matrix at node {j}"))?;
            if j < n {
                self.elim[j - 1] = self.off[j - 1] * self.pivot_inv[j - 1];
            }
        }
        self.build_products(gh, inertia);
        Ok(())
    }

    /// Set `rot_z` and return the kite's share of its pivot from the
    /// eliminated rotation. Its rows are (I - gh dM/dw) kw + gh (-dM/dv) kv
    /// = I rw; with added mass, [`Jacobian::build_products`].
    fn eliminate_rotation(
        &mut self,
        gh: f64,
        inertia: &Matrix3<f64>,
    ) -> Result<Matrix3<f64>, String> {
        let rotational = self.added.as_ref().map_or(*inertia, |k| k.rr);
        self.rot_z = (rotational - gh * self.kite_mw)
            .try_inverse()
            .ok_or("singular rotational matrix")?;
        Ok(match &self.added {
            None => gh * self.kite_fv + gh * gh * self.kite_fw * self.rot_z * self.kite_mv,
            Some(k) => {
                let (fw, mv) = self.coupling(gh, k);
                gh * self.kite_fv + fw * self.rot_z * mv
            }
        })
    }

    /// `k = W^-1 r`: the translational rows couple along the tether, the
    /// body rates through the rotational damping; the others are copied.
    #[inline]
    pub fn solve(&mut self, gh: f64, inertia: &Matrix3<f64>, r: &[f64], k: &mut [f64]) {
        let n = self.stiff.len();
        if self.products.gh != gh {
            self.build_products(gh, inertia);
        }
        let p = &self.products;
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
            let mut b = match (kite, &self.added) {
                (true, Some(_)) => p.kite_rv * vec3(&rv[j]),
                (true, None) => self.kite_mass * vec3(&rv[j]),
                (false, _) => self.node_mass * vec3(&rv[j]),
            } - t_lower
                + t_upper;
            if kite {
                b += p.fw_rot * rw;
            }
            if j > 0 {
                b -= self.elim[j - 1] * vec3(&kv[j - 1]);
            }
            kv[j] = arr3(&b);
            t_lower = t_upper;
        }
        let mut next = Vector3::zeros();
        for j in (0..n).rev() {
            let mut b = vec3(&kv[j]);
            if j + 1 < n {
                b -= self.off[j] * next;
            }
            next = self.pivot_inv[j] * b;
            kv[j] = arr3(&next);
            kx[j] = arr3(&(vec3(&rx[j]) + gh * next));
        }
        // The body rates pair with the kite's kv (the last body's; `next`
        // is the first body's after the back substitution).
        let kv_kite = vec3(&kv[n - 1]);
        let kw = match self.added {
            None => p.rot_inertia * rw - p.rot_mv * kv_kite,
            // With added mass the rates also see the kite's rv directly.
            Some(_) => p.rot_inertia * rw - p.rot_mv * kv_kite + p.rot_rv * vec3(&rv[n - 1]),
        };
        k_rest[4..7].copy_from_slice(kw.as_slice());
    }
}

/// Jacobian of [`Hydro::loads`] in (vk, w): `(-dF/dv, dF/dw, -dM/dv,
/// dM/dw)`, once per W refresh. Forward differences from the computed
/// `(f0, m0)` in v_x, v_z and q, which keep a kite that is symmetric about
/// the ground x-z plane symmetric; central differences in v_y, p and r, so
/// that such a state gets an exactly mirror-symmetric W (forward
/// differences leave O(d) asymmetric entries).
fn hydro_jacobian(
    hydro: Hydro,
    r: &Matrix3<f64>,
    vk: &Vector3<f64>,
    w: &Vector3<f64>,
    (f0, m0): (&Vector3<f64>, &Vector3<f64>),
) -> [Matrix3<f64>; 4] {
    let mut out = [Matrix3::zeros(); 4];
    // sqrt(machine epsilon) relative to the speeds involved.
    let d = 1.5e-8 * (1.0 + vk.norm() + (hydro.flow[0] - vk).norm());
    let eval = |k: usize, e: Vector3<f64>| {
        if k < 3 {
            hydro.loads(r, &(vk + e), w)
        } else {
            hydro.loads(r, vk, &(w + e))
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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    fn mat(seed: f64) -> Matrix3<f64> {
        Matrix3::from_fn(|i, j| ((i * 3 + j) as f64 * 0.7 + seed).sin())
    }

    /// One link: W's solve against the dense system of the kite's rows
    /// (`M (k - r) = gh (dG/dy) k`, positions `kx = rx + gh kv`).
    #[test]
    fn solve_with_added_mass_matches_the_dense_system() {
        let mut jac = Jacobian::new(1);
        let spd = |m: Matrix3<f64>, d: f64| m * m.transpose() + Matrix3::identity() * d;
        jac.stiff[0] = spd(mat(0.1), 1.0) * 1e3;
        jac.damp[0] = spd(mat(0.2), 1.0) * 1e2;
        jac.drag[0] = spd(mat(0.3), 1.0) * 10.0;
        (jac.kite_fv, jac.kite_fw, jac.kite_mv, jac.kite_mw) = (
            mat(0.4) * 50.0,
            mat(0.5) * 30.0,
            mat(0.6) * 20.0,
            mat(0.7) * 40.0,
        );
        jac.kite_mass = 950.0;
        let inertia = spd(mat(0.8), 2000.0);
        let k = KiteMass {
            tt: spd(mat(0.9), 950.0) * 3.0,
            tr: mat(1.0) * 400.0,
            rr: inertia + spd(mat(1.1), 100.0) * 5.0,
        };
        jac.added = Some(k);
        let gh = 0.004;
        jac.factor(gh, &inertia).unwrap();
        let r: Vec<f64> = (0..15).map(|i| (i as f64 * 1.3).cos()).collect();
        let mut out = vec![0.0; 15];
        jac.solve(gh, &inertia, &r, &mut out);
        // Unknowns (kx, kv, kw) = 9; rows: kx - gh kv = rx;
        // tt (kv - rv) + tr (kw - rw) = gh (-S kx - (D + drag + fv) kv + fw kw);
        // tr^T (kv - rv) + rr (kw - rw) = gh (-mv kv + mw kw).
        let mut a = DMatrix::<f64>::zeros(9, 9);
        let mut b = DVector::<f64>::zeros(9);
        let set = |a: &mut DMatrix<f64>, i: usize, j: usize, m: &Matrix3<f64>| {
            let mut v = a.view_mut((i, j), (3, 3));
            v += m;
        };
        let id = Matrix3::identity();
        let rx = Vector3::new(r[0], r[1], r[2]);
        let rv = Vector3::new(r[3], r[4], r[5]);
        let rw = Vector3::new(r[10], r[11], r[12]);
        set(&mut a, 0, 0, &id);
        set(&mut a, 0, 3, &(-gh * id));
        b.rows_mut(0, 3).copy_from(&rx);
        set(&mut a, 3, 0, &(gh * jac.stiff[0]));
        set(
            &mut a,
            3,
            3,
            &(k.tt + gh * (jac.damp[0] + jac.drag[0] + jac.kite_fv)),
        );
        set(&mut a, 3, 6, &(k.tr - gh * jac.kite_fw));
        b.rows_mut(3, 3).copy_from(&(k.tt * rv + k.tr * rw));
        set(&mut a, 6, 3, &(k.tr.transpose() + gh * jac.kite_mv));
        set(&mut a, 6, 6, &(k.rr - gh * jac.kite_mw));
        b.rows_mut(6, 3)
            .copy_from(&(k.tr.transpose() * rv + k.rr * rw));
        let x = a.lu().solve(&b).unwrap();
        let got = [&out[0..3], &out[3..6], &out[10..13]].concat();
        for (i, (g, e)) in got.iter().zip(x.iter()).enumerate() {
            assert!((g - e).abs() <= 1e-10 * (1.0 + e.abs()), "{i}: {g} vs {e}");
        }
        assert_eq!(&out[6..10], &r[6..10]);
        assert_eq!(&out[13..15], &r[13..15]);
    }
}
