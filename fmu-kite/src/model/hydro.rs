//! Hydrodynamic loads on the kite: each of the four surfaces in its own
//! apparent flow (the flow at its query point minus the velocity of its
//! aerodynamic centre), with the loads of crate `kite-vehicle`.

use crate::params::N_QUERY;
use kite_interface::QueryPoint;
use kite_vehicle::{surface_load, SurfaceAxes, SurfaceId, SurfaceTable, Vehicle};
use nalgebra::{Matrix3, Vector3};

/// What the hydrodynamic loads need besides the kite's motion.
#[derive(Clone, Copy)]
pub struct Hydro<'a> {
    pub vehicle: &'a Vehicle,
    pub table: &'a SurfaceTable,
    pub axes: &'a [SurfaceAxes; 4],
    /// Control increments of the held deflections (`control_increments`).
    pub incr: &'a [(f64, f64); 4],
    /// Flow at the query points (ground).
    pub flow: &'a [Vector3<f64>; N_QUERY],
}

impl Hydro<'_> {
    /// Force (ground) and moment (body) on the kite at attitude `r`, CM
    /// velocity `vk` (ground) and body rates `w`.
    pub fn loads(
        &self,
        r: &Matrix3<f64>,
        vk: &Vector3<f64>,
        w: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let veh = self.vehicle;
        let (mut f, mut m) = (Vector3::zeros(), Vector3::zeros());
        for (s, surface) in veh.surfaces.iter().enumerate() {
            let rs = surface.aero_centre;
            let at = QueryPoint::Surface(SurfaceId::ALL[s]).index();
            let v_app = r.tr_mul(&(self.flow[at] - vk)) - w.cross(&rs);
            let force = surface_load(veh, self.table, s, &self.axes[s], self.incr[s], &v_app).force;
            f += force;
            m += rs.cross(&force);
        }
        (r * f, m)
    }
}
