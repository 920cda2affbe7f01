//! The kite's equations of motion with the added mass of its surfaces
//! (`hydro.added_mass`), `M_A` the strip-theory matrix of
//! [`kite_vehicle::added_mass`] (body frame, about the CM, in `(v, w)`):
//!
//! ```text
//! [m I + R A_vv R^T   R A_vw ] [a ]   [F                ]
//! [A_wv R^T           I + A_ww] [w'] = [M - w x (I w)    ]
//! ```
//!
//! `a` the ground-frame acceleration of the CM, `w'` the body angular
//! acceleration, `F` (ground) and `M` (body) the loads of the rigid-body
//! equations ([`super::rigid_body`]). This is Fossen's `M_A nu_r'` term
//! (*Handbook of Marine Craft Hydrodynamics and Motion Control*, 2011,
//! chapter 6; Newman, *Marine Hydrodynamics*, chapter 4) with the
//! translational part of the fluid's reaction on the acceleration seen from
//! the ground, `R A_vv R^T a`.
//!
//! Kept and left out:
//! - The added-mass Coriolis-centripetal terms `C_A(nu_r) nu_r` (Munk
//!   moment, the non-circulatory `U alpha'` lift) are left out: they are the
//!   potential-flow loads of the moving plate in a steady stream, which the
//!   quasi-steady lift, drag and pitch of the AVL table, evaluated in each
//!   surface's own apparent flow with the angular rates, already represent;
//!   keeping them next to the table would count the Munk moment twice (it
//!   is what moves the plate's potential lift to the quarter chord).
//! - The fluid's own acceleration (`(rho V + M_A) u'`, Froude-Krylov and
//!   the added mass on the flow's acceleration) is left out: the flow FMU
//!   delivers velocities held over each communication step, so their
//!   derivative is a train of jumps, and the turbulence of the standard
//!   scenarios (0.1-1 Hz, 10 % of 1.43 m/s, `u'` up to about 0.5 m/s^2)
//!   gives at most `9 t x 0.5 m/s^2` = 4.5 kN against a tether tension of
//!   about 250 kN. In a steady flow the relative and the ground
//!   acceleration are the same, and the model is exact in this respect.
//!
//! The 6x6 system is solved through the Schur complement of its constant
//! rotational block, so a right-hand side costs two 3x3 products and one
//! 3x3 inverse (the kite's translational mass changes with the tether
//! length: it carries half the last link).

use nalgebra::{Matrix3, Matrix6, Vector3};
use serde::{Deserialize, Serialize};

/// `M_A` and the products the equations of motion use, for one vehicle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AddedMass {
    /// `M_A`, body frame.
    body: Matrix6<f64>,
    /// `(I + A_ww)^-1`.
    rot_inv: Matrix3<f64>,
    /// `A_vw (I + A_ww)^-1`.
    vw_rot_inv: Matrix3<f64>,
    /// `A_vv - A_vw (I + A_ww)^-1 A_wv`: the Schur complement without the
    /// kite's own mass.
    schur: Matrix3<f64>,
}

/// Ground-frame blocks of the kite's 6x6 mass matrix (module doc) at one
/// attitude: translational `tt = m I + R A_vv R^T`, coupling `tr = R A_vw`
/// (its transpose the rotational rows' coupling) and rotational `rr = I +
/// A_ww`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct KiteMass {
    pub tt: Matrix3<f64>,
    pub tr: Matrix3<f64>,
    pub rr: Matrix3<f64>,
}

impl AddedMass {
    /// The products for `body` = `M_A` and the kite's inertia tensor.
    pub fn new(body: Matrix6<f64>, inertia: &Matrix3<f64>) -> Result<AddedMass, String> {
        let rot_inv = (inertia + block(&body, 3, 3))
            .try_inverse()
            .ok_or("inertia plus added inertia not invertible")?;
        let vw_rot_inv = block(&body, 0, 3) * rot_inv;
        let schur = block(&body, 0, 0) - vw_rot_inv * block(&body, 3, 0);
        Ok(AddedMass {
            body,
            rot_inv,
            vw_rot_inv,
            schur,
        })
    }

    /// `(a, w')` (ground, body) of the kite of translational mass `mass` at
    /// attitude `r` under `force` (ground) and `moment` (body, the
    /// gyroscopic `w x I w` included).
    #[inline]
    pub fn accelerations(
        &self,
        mass: f64,
        r: &Matrix3<f64>,
        force: &Vector3<f64>,
        moment: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let s = self.schur + Matrix3::from_diagonal_element(mass);
        // s = mass I + a positive semi-definite matrix: det >= mass^3 > 0.
        let s_inv = s.try_inverse().unwrap_or_else(Matrix3::zeros);
        let a_body = s_inv * (r.tr_mul(force) - self.vw_rot_inv * moment);
        let dw = self.rot_inv * (moment - block(&self.body, 3, 0) * a_body);
        (r * a_body, dw)
    }

    /// The ground-frame blocks at attitude `r` for translational mass
    /// `mass` and inertia `inertia`.
    pub fn ground_blocks(&self, mass: f64, inertia: &Matrix3<f64>, r: &Matrix3<f64>) -> KiteMass {
        let b = &self.body;
        KiteMass {
            tt: Matrix3::from_diagonal_element(mass) + r * block(b, 0, 0) * r.transpose(),
            tr: r * block(b, 0, 3),
            rr: inertia + block(b, 3, 3),
        }
    }
}

fn block(m: &Matrix6<f64>, i: usize, j: usize) -> Matrix3<f64> {
    m.fixed_view::<3, 3>(i, j).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;
    use kite_vehicle::{added_mass, Vehicle};
    use nalgebra::{Rotation3, Vector6};

    #[test]
    fn accelerations_solve_the_six_by_six_system() {
        let v = Vehicle::default();
        let am = AddedMass::new(added_mass(&v), &v.inertia).unwrap();
        let r = *Rotation3::from_euler_angles(0.3, -0.2, 1.1).matrix();
        let (mass, f, m) = (
            948.0,
            Vector3::new(1e3, -2e4, 5e4),
            Vector3::new(3e4, -1e3, 2e3),
        );
        let (a, dw) = am.accelerations(mass, &r, &f, &m);
        // The full matrix in body axes times (R^T a, w') gives back the loads.
        let mut full = added_mass(&v);
        for i in 0..3 {
            full[(i, i)] += mass;
        }
        let mut rot = full.fixed_view_mut::<3, 3>(3, 3);
        rot += v.inertia;
        let at = r.transpose() * a;
        let lhs = full * Vector6::new(at.x, at.y, at.z, dw.x, dw.y, dw.z);
        let rhs = Vector6::new(0.0, 0.0, 0.0, m.x, m.y, m.z);
        let ft = r.transpose() * f;
        let rhs = rhs + Vector6::new(ft.x, ft.y, ft.z, 0.0, 0.0, 0.0);
        assert!((lhs - rhs).amax() < 1e-9 * rhs.amax(), "{lhs} vs {rhs}");
    }
}
