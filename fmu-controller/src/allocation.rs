//! Level 4, control allocation (paper eq. 21).
//!
//! `M_net = M_o + A delta`: the hydrodynamic moment about the CM is
//! linearised in the deflections at the current apparent flow with the
//! kite-vehicle surface model (the plant's own geometry and AVL table).
//! As in the paper the angular velocity is neglected, and the controller
//! only knows the flow at the CM, so every surface sees the same apparent
//! flow `v_app = flow(CM) - v_kite`.
//!
//! The elevator is not free: the spooling mode prescribes it
//! ([`crate::spool`]), so `M_o` is evaluated with the aileron and rudder at
//! zero and the elevator at its commanded value (exact for the elevator,
//! whose surface no other control touches), and the roll and yaw rows are
//! solved for the aileron and the rudder:
//! `[A_xa A_xr; A_za A_zr] [d_a; d_r] = [M_des,x - M_o,x; M_des,z - M_o,z]`.
//! Each deflection is then clipped to its limit.

use crate::geometry::V3;
use kite_vehicle::{
    control_increments, surface_axes, surface_loads_at, SurfaceAxes, SurfaceId, SurfaceTable,
    Vehicle, AILERON, ELEVATOR, RUDDER,
};
use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

/// The kite's surfaces as the allocation sees them: the vehicle parameters,
/// the AVL table and the surface axes (which depend on the geometry only,
/// so they are computed once).
#[derive(Clone, Serialize, Deserialize)]
pub struct SurfaceModel {
    vehicle: Vehicle,
    table: SurfaceTable,
    axes: [SurfaceAxes; 4],
}

impl SurfaceModel {
    /// Check a surface model decoded from an FMU state before it is used:
    /// the allocation clamps to the vehicle's deflection limits, which must
    /// be valid (non-negative, finite) as when it was built.
    pub fn check(&self) -> Result<(), String> {
        self.vehicle
            .validate()
            .map_err(|e| format!("the state's vehicle: {e}"))
    }

    /// The vehicle the model was made from.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// The surface table the model was made from.
    pub fn table(&self) -> &SurfaceTable {
        &self.table
    }

    pub fn new(vehicle: Vehicle, table: SurfaceTable) -> SurfaceModel {
        let axes = surface_axes(&vehicle);
        SurfaceModel {
            vehicle,
            table,
            axes,
        }
    }

    /// `M_o` at the deflections `[0, elevator, 0]` and
    /// `A = dM/d[aileron, elevator, rudder]` at zero deflection (N m per
    /// rad), with the apparent flow `v_app` (body frame) on every surface.
    /// One evaluation of the surface loads gives both: the flow geometry of
    /// a surface (lift and drag directions, dynamic pressure) does not
    /// depend on the deflections, and the control increments are linear in
    /// them with the slopes at zero. The same numbers as
    /// `kite_vehicle::moment_linearization` and `hydro_loads` (tested).
    pub fn linearize(&self, v_app: &V3, elevator: f64) -> (V3, Matrix3<f64>) {
        let v = &self.vehicle;
        let incr = control_increments(v, [0.0, elevator, 0.0]);
        let per = surface_loads_at(v, &self.table, &self.axes, &incr, &[*v_app; 4]);
        let mut m0 = V3::zeros();
        let mut a = Matrix3::zeros();
        for id in SurfaceId::ALL {
            let (s, l) = (&v.surfaces[id as usize], &per[id as usize]);
            m0 += s.aero_centre.cross(&l.force);
            let (ctrl, sign) = id.control();
            let (dcl, dcd) = v.controls[ctrl].slope(0.0);
            let qa = l.dynamic_pressure * s.area;
            // d/d(delta rad) = sign * (180/pi) * d/d(delta deg)
            let df =
                sign * 180.0 / std::f64::consts::PI * qa * (dcl * l.lift_dir + dcd * l.drag_dir);
            a.set_column(ctrl, &(a.column(ctrl) + s.aero_centre.cross(&df)));
        }
        (m0, a)
    }
}

/// The deflections and what they should achieve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// `[aileron, elevator, rudder]`, rad, within the limits.
    pub deflections: [f64; 3],
    /// Which deflection was clipped.
    pub saturated: [bool; 3],
    /// False when the flow is too slow (or the matrix singular) for a
    /// solution: aileron and rudder are then 0.
    pub solved: bool,
}

/// Solve eq. 21 for aileron and rudder at apparent flow `v_app_body` (body
/// frame, m/s) with the elevator fixed at `elevator` (rad). Below
/// `min_speed` (m/s) the surfaces have no authority and the answer is 0.
pub fn allocate(
    model: &SurfaceModel,
    v_app_body: &V3,
    m_des: &V3,
    elevator: f64,
    min_speed: f64,
) -> Allocation {
    let lim = model.vehicle.deflection_limit;
    let elevator = elevator.clamp(-lim[ELEVATOR], lim[ELEVATOR]);
    let unsolved = Allocation {
        deflections: [0.0, elevator, 0.0],
        saturated: [false; 3],
        solved: false,
    };
    if !(v_app_body.norm() >= min_speed) {
        return unsolved;
    }
    let (m0, a) = model.linearize(v_app_body, elevator);
    let (a11, a12, a21, a22) = (
        a[(0, AILERON)],
        a[(0, RUDDER)],
        a[(2, AILERON)],
        a[(2, RUDDER)],
    );
    let det = a11 * a22 - a12 * a21;
    // Singular (or NaN): no unique aileron/rudder pair.
    if !(det.abs() > 1e-9 * (a11 * a22).abs()) {
        return unsolved;
    }
    let (r1, r2) = (m_des.x - m0.x, m_des.z - m0.z);
    let da = (r1 * a22 - a12 * r2) / det;
    let dr = (a11 * r2 - a21 * r1) / det;
    let clip = |d: f64, l: f64| (d.clamp(-l, l), d.abs() > l);
    let (da, sa) = clip(da, lim[AILERON]);
    let (dr, sr) = clip(dr, lim[RUDDER]);
    Allocation {
        deflections: [da, elevator, dr],
        saturated: [sa, false, sr],
        solved: true,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kite_vehicle::{hydro_loads, moment_linearization};

    fn table() -> SurfaceTable {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/kite/surfaces_avl.csv");
        SurfaceTable::from_csv_path(path).unwrap()
    }

    fn model() -> SurfaceModel {
        SurfaceModel::new(Vehicle::default(), table())
    }

    #[test]
    fn one_evaluation_gives_the_vehicle_crates_linearisation() {
        let (v, t, m) = (Vehicle::default(), table(), model());
        for (v_app, elevator) in [
            (V3::new(8.0, 0.3, 0.6), 0.0),
            (V3::new(6.0, -0.5, -0.2), 23f64.to_radians()),
            (V3::new(0.5, 0.1, 0.4), -0.1),
        ] {
            let (m0, a) = m.linearize(&v_app, elevator);
            let flows = [v_app; 4];
            assert_eq!(a, moment_linearization(&v, &t, &flows).moment_per_rad);
            assert_eq!(
                m0,
                hydro_loads(&v, &t, &flows, [0.0, elevator, 0.0]).moment_body
            );
        }
    }

    /// Largest second-order term the linearisation leaves out at these
    /// deflections: sum over surfaces of |r_ac| q S (|a2_CL| + |a2_CD|) d^2
    /// (d in degrees), the bound on |M(d) - M_o - A d|.
    fn quadratic_bound(v: &Vehicle, q: f64, d: [f64; 3]) -> f64 {
        let r = |i: usize| v.surfaces[i].aero_centre.norm() * v.surfaces[i].area;
        let c = |k: usize| v.controls[k].dcl[0].abs() + v.controls[k].dcd[0].abs();
        let deg = |k: usize| d[k].to_degrees().powi(2);
        q * ((r(0) + r(1)) * c(AILERON) * deg(AILERON) + r(3) * c(RUDDER) * deg(RUDDER))
    }

    #[test]
    fn deflections_reproduce_the_desired_moment_to_linearisation_accuracy() {
        let v = Vehicle::default();
        let t = table();
        // Cross-current flight at ~8 m/s, 4 deg angle of attack, 3 deg
        // side-slip; elevator at the reel-in value.
        let speed = 8.0;
        let (al, be) = (4f64.to_radians(), 3f64.to_radians());
        let v_app = speed * V3::new(al.cos() * be.cos(), be.sin(), al.sin() * be.cos());
        let q = 0.5 * v.fluid_density * speed * speed;
        for (mx, mz) in [(2.0e5, -5.0e4), (-3.0e5, 1.0e5), (0.0, 0.0), (5.0e4, 2.0e5)] {
            let m_des = V3::new(mx, 0.0, mz);
            let a = allocate(&model(), &v_app, &m_des, 23f64.to_radians(), 0.1);
            assert!(a.solved && a.saturated == [false; 3], "{a:?}");
            let m = hydro_loads(&v, &t, &[v_app; 4], a.deflections).moment_body;
            let bound = quadratic_bound(&v, q, a.deflections) + 1e-6;
            assert!(
                (m.x - mx).abs() <= bound && (m.z - mz).abs() <= bound,
                "M = {m:?} for {m_des:?}, bound {bound}"
            );
        }
    }

    #[test]
    fn aileron_rolls_and_rudder_yaws_with_the_documented_signs() {
        let v_app = V3::new(8.0, 0.0, 0.5);
        let m = model();
        let zero = allocate(&m, &v_app, &V3::zeros(), 0.0, 0.1);
        let roll = allocate(&m, &v_app, &V3::new(1.0e5, 0.0, 0.0), 0.0, 0.1);
        let yaw = allocate(&m, &v_app, &V3::new(0.0, 0.0, 1.0e5), 0.0, 0.1);
        assert!(roll.deflections[AILERON] > zero.deflections[AILERON]);
        assert!(yaw.deflections[RUDDER] > zero.deflections[RUDDER]);
    }

    #[test]
    fn huge_demands_saturate_and_slow_flow_gives_neutral_surfaces() {
        let (v, m) = (Vehicle::default(), model());
        let a = allocate(
            &m,
            &V3::new(8.0, 0.0, 0.0),
            &V3::new(1.0e9, 0.0, -1.0e9),
            0.0,
            0.1,
        );
        assert_eq!(a.saturated, [true, false, true]);
        assert_eq!(a.deflections[AILERON], v.deflection_limit[AILERON]);
        let s = allocate(
            &m,
            &V3::new(0.01, 0.0, 0.0),
            &V3::new(1.0e5, 0.0, 0.0),
            0.1,
            0.1,
        );
        assert!(!s.solved && s.deflections == [0.0, 0.1, 0.0]);
        let n = allocate(
            &m,
            &V3::new(f64::NAN, 0.0, 0.0),
            &V3::new(1.0e5, 0.0, 0.0),
            0.1,
            0.1,
        );
        assert!(!n.solved && n.deflections == [0.0, 0.1, 0.0]);
    }
}
