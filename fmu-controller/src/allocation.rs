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
    hydro_loads, moment_linearization, SurfaceTable, Vehicle, AILERON, ELEVATOR, RUDDER,
};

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
    vehicle: &Vehicle,
    table: &SurfaceTable,
    v_app_body: &V3,
    m_des: &V3,
    elevator: f64,
    min_speed: f64,
) -> Allocation {
    let lim = vehicle.deflection_limit;
    let elevator = elevator.clamp(-lim[ELEVATOR], lim[ELEVATOR]);
    let unsolved = Allocation {
        deflections: [0.0, elevator, 0.0],
        saturated: [false; 3],
        solved: false,
    };
    if !(v_app_body.norm() >= min_speed) {
        return unsolved;
    }
    let flows = [*v_app_body; 4];
    let a = moment_linearization(vehicle, table, &flows).moment_per_rad;
    let m0 = hydro_loads(vehicle, table, &flows, [0.0, elevator, 0.0]).moment_body;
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

    fn table() -> SurfaceTable {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/kite/surfaces_avl.csv");
        SurfaceTable::from_csv_path(path).unwrap()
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
            let a = allocate(&v, &t, &v_app, &m_des, 23f64.to_radians(), 0.1);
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
        let v = Vehicle::default();
        let t = table();
        let v_app = V3::new(8.0, 0.0, 0.5);
        let zero = allocate(&v, &t, &v_app, &V3::zeros(), 0.0, 0.1);
        let roll = allocate(&v, &t, &v_app, &V3::new(1.0e5, 0.0, 0.0), 0.0, 0.1);
        let yaw = allocate(&v, &t, &v_app, &V3::new(0.0, 0.0, 1.0e5), 0.0, 0.1);
        assert!(roll.deflections[AILERON] > zero.deflections[AILERON]);
        assert!(yaw.deflections[RUDDER] > zero.deflections[RUDDER]);
    }

    #[test]
    fn huge_demands_saturate_and_slow_flow_gives_neutral_surfaces() {
        let v = Vehicle::default();
        let t = table();
        let a = allocate(
            &v,
            &t,
            &V3::new(8.0, 0.0, 0.0),
            &V3::new(1.0e9, 0.0, -1.0e9),
            0.0,
            0.1,
        );
        assert_eq!(a.saturated, [true, false, true]);
        assert_eq!(a.deflections[AILERON], v.deflection_limit[AILERON]);
        let s = allocate(
            &v,
            &t,
            &V3::new(0.01, 0.0, 0.0),
            &V3::new(1.0e5, 0.0, 0.0),
            0.1,
            0.1,
        );
        assert!(!s.solved && s.deflections == [0.0, 0.1, 0.0]);
        let n = allocate(
            &v,
            &t,
            &V3::new(f64::NAN, 0.0, 0.0),
            &V3::new(1.0e5, 0.0, 0.0),
            0.1,
            0.1,
        );
        assert!(!n.solved && n.deflections == [0.0, 0.1, 0.0]);
    }
}
