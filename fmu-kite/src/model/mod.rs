//! The plant's equations of motion, one concept per module: the state
//! vector ([`layout`]), the hydrodynamic loads ([`hydro`]), the tether
//! ([`tether`]), the rigid body ([`rigid_body`]) and its added mass
//! ([`added_mass`]), the winch ([`winch`]) and
//! the Jacobian of the linearly implicit integrators ([`jacobian`]);
//! [`Equations`] assembles them into the right-hand side the integrators
//! advance.

pub mod added_mass;
pub mod hydro;
pub mod jacobian;
pub mod layout;
pub mod rigid_body;
pub mod tether;
pub mod winch;

use crate::integrate::System;
use crate::params::{Params, N_QUERY};
use added_mass::AddedMass;
use hydro::Hydro;
use jacobian::Jacobian;
use kite_vehicle::{control_increments, SurfaceAxes, SurfaceTable};
use layout::{split, split_mut, vec3, Layout};
use nalgebra::{Matrix3, Vector3};
use tether::{bridle, node_forces, LinkConstants};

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

/// Link constants of `params` at the unspooled length and spool speed
/// `(length, spool)`.
pub fn link_constants(params: &Params, length_spool: (f64, f64)) -> LinkConstants {
    let v = &params.vehicle;
    LinkConstants::new(
        &params.tether,
        length_spool,
        v.mass,
        v.fluid_density,
        v.gravity,
    )
}

/// The equations of motion with the inputs `u` held: the [`System`] the
/// integrators advance.
pub struct Equations<'a> {
    pub params: &'a Params,
    pub table: &'a SurfaceTable,
    pub axes: &'a [SurfaceAxes; 4],
    pub inertia_inv: &'a Matrix3<f64>,
    /// With `hydro.added_mass`.
    pub added_mass: Option<&'a AddedMass>,
    pub u: &'a Inputs,
    pub jacobian: &'a mut Jacobian,
}

impl System for Equations<'_> {
    /// Kite: `m a = R F_hydro + (B - m g) z + F_tether` and Euler's
    /// equations ([`rigid_body`]), coupled by the added mass with
    /// `hydro.added_mass` ([`added_mass`]); tether nodes: the link loads
    /// ([`tether`]); spool: [`winch`].
    #[inline]
    fn rhs(&mut self, y: &[f64], dy: &mut [f64], jac: bool) {
        let n = self.params.tether.links;
        let veh = &self.params.vehicle;
        let (x, v, rest) = split(y, n);
        let r = rigid_body::rotation(rest, 0);
        let w = Vector3::new(rest[4], rest[5], rest[6]);
        let vk = vec3(&v[n - 1]);
        let lc = link_constants(self.params, (rest[7], rest[8]));
        let masses = rigid_body::body_masses(veh, &lc);

        let incr = control_increments(veh, self.u.deflections);
        let hydro = Hydro {
            vehicle: veh,
            table: self.table,
            axes: self.axes,
            incr: &incr,
            flow: &self.u.flow,
        };
        let (f_hydro, mut m_kite) = hydro.loads(&r, &vk, &w);
        if jac {
            self.jacobian
                .record_hydro(hydro, &r, &vk, &w, (&f_hydro, &m_kite));
            self.jacobian.record_masses(masses);
            let blocks = self
                .added_mass
                .map(|a| a.ground_blocks(masses.1, &veh.inertia, &r));
            self.jacobian.record_added_mass(blocks);
        }
        let (f_static, m_buoyancy) = rigid_body::weight_and_buoyancy(veh, &r);
        let mut f_kite = f_hydro + f_static;
        m_kite += m_buoyancy;

        // Node forces accumulate in the velocity slots of dy.
        let r_att = veh.tether_attachment;
        let bridle = bridle(&r, &vec3(&x[n - 1]), &vk, &w, &r_att);
        let (dx, dv, drest) = split_mut(dy, n);
        let jacobian = &mut *self.jacobian;
        let f_tether = node_forces(&lc, (x, v), bridle, &self.u.flow, dv, |i, l| {
            if jac {
                jacobian.record_link(i, l, &lc);
            }
        });
        f_kite += f_tether;
        m_kite += r_att.cross(&r.tr_mul(&f_tether));
        rigid_body::translation(dx, dv, v, masses, &f_kite);

        rigid_body::quaternion_rate(&rest[..4], &w, &mut drest[..4]);
        let dw = match self.added_mass {
            None => rigid_body::angular_acceleration(&veh.inertia, self.inertia_inv, &m_kite, &w),
            Some(am) => {
                let moment = m_kite - w.cross(&(veh.inertia * w));
                let (a, dw) = am.accelerations(masses.1, &r, &f_kite, &moment);
                dv[n - 1] = layout::arr3(&a);
                dw
            }
        };
        drest[4..7].copy_from_slice(dw.as_slice());

        (drest[7], drest[8]) = winch::spool_rates(&self.params.winch, self.u.winch_speed, rest[8]);
    }

    #[inline]
    fn factor(&mut self, gh: f64) -> Result<(), String> {
        self.jacobian.factor(gh, &self.params.vehicle.inertia)
    }

    #[inline]
    fn solve(&mut self, gh: f64, r: &[f64], k: &mut [f64]) {
        self.jacobian.solve(gh, &self.params.vehicle.inertia, r, k)
    }

    fn project(&self, y: &mut [f64]) {
        let i = self.layout().quat();
        rigid_body::normalize_quaternion(&mut y[i..i + 4]);
    }

    fn abs_tolerance(&self, i: usize) -> f64 {
        self.layout().atol(i)
    }
}

impl Equations<'_> {
    fn layout(&self) -> Layout {
        Layout {
            n: self.params.tether.links,
        }
    }
}
