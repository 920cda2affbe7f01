//! Added mass of the kite: the 6x6 body-frame matrix `M_A` of the fluid
//! the lifting surfaces accelerate, from strip theory with the flat-plate
//! potential-flow coefficient of each strip.
//!
//! A flat plate of chord `c` accelerated normal to its plane carries the
//! fluid mass `rho pi (c/2)^2` per unit span (Newman, *Marine
//! Hydrodynamics*, 1977, chapter 4, the added-mass table of two-dimensional
//! sections: the ellipse of half-axes `a = c/2`, `b -> 0`); along its plane and along its span it carries
//! none. Rotating about its mid-chord it adds `rho pi (c/2)^4 / 8` per unit
//! span (same table). Strip theory sums the strips along the span, so a
//! surface `s` of chord `c_s` and span `b_s` (the chord taken uniform: at
//! the same mean chord the reference wing's 0.8 taper raises the integral
//! of `c^2` by 0.4 %, within the method's accuracy) contributes,
//! with its normal `n`, span axis `e` and the strip centroid
//! `r = aero_centre + (c_s/4) x_body` (mid-chord: the quarter-chord
//! aerodynamic centre plus a quarter chord aft, where the plate's
//! non-circulatory pressure acts):
//!
//! ```text
//! m_s = rho pi c_s^2 b_s / 4,   g = [n; r x n],   h = [0; e x n]
//! M_A += m_s (g g^T + (b_s^2 / 12) h h^T) + [0 0; 0 (rho pi c_s^4 b_s / 128) e e^T]
//! ```
//!
//! in the generalised velocity `(v, w)` (body frame, about the CM): a strip
//! at `r + eta e` moves normal to its plane at `n . v + w . ((r + eta e) x
//! n)`, and integrating `(g + eta h)(g + eta h)^T` over the span gives the
//! two terms (the first moment vanishes at the centroid). The second term
//! is the roll inertia of a wing about the CM: for the reference wing pair
//! (1 m chord, 2 x 5 m) `M_A[z z]` = 7,854 kg and `M_A[p p]` = 65,450
//! kg m^2, against 945 kg and Ixx = 6,303 kg m^2 of the kite.
//!
//! What the plant does with `M_A` (and which of Fossen's terms it keeps)
//! is in `fmu-kite`'s `model::added_mass`.

use crate::vehicle::Vehicle;
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Strip-theory added mass of `v` (module doc): symmetric positive
/// semi-definite, body frame about the CM, rows and columns `(v_x, v_y, v_z,
/// p, q, r)`, kg, kg m and kg m^2.
pub fn added_mass(v: &Vehicle) -> Matrix6<f64> {
    let rho_pi = v.fluid_density * std::f64::consts::PI;
    let mut m = Matrix6::zeros();
    for s in &v.surfaces {
        let (c, b) = (s.chord, s.span);
        let (n, e) = (s.normal(), s.span_axis());
        let r = s.aero_centre + Vector3::new(0.25 * c, 0.0, 0.0);
        let mass = 0.25 * rho_pi * c * c * b;
        let g = stack(&n, &r.cross(&n));
        let h = stack(&Vector3::zeros(), &e.cross(&n));
        m += mass * (g * g.transpose() + (b * b / 12.0) * h * h.transpose());
        let pitch: Matrix3<f64> = (rho_pi * c.powi(4) * b / 128.0) * e * e.transpose();
        let mut rot = m.fixed_view_mut::<3, 3>(3, 3);
        rot += pitch;
    }
    m
}

fn stack(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn reference_kite_matches_the_hand_computation() {
        let v = Vehicle::default();
        let m = added_mass(&v);
        // One half-wing: rho pi c^2 b / 4 = 1000 pi 1 5 / 4 = 3927.0 kg,
        // normal tilted by the 2 deg dihedral.
        let half_wing = 1000.0 * PI * 5.0 / 4.0;
        let (sd, cd) = 2f64.to_radians().sin_cos();
        // Horizontal stabilizer: 1000 pi 0.25 4 / 4 = 785.4 kg; fin 565.5 kg.
        let hstab = 1000.0 * PI * 0.25 * 4.0 / 4.0;
        let fin = 1000.0 * PI * 0.36 * 2.0 / 4.0;
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1.0);
        assert!(
            close(m[(2, 2)], 2.0 * half_wing * cd * cd + hstab),
            "{}",
            m[(2, 2)]
        );
        assert!(
            close(m[(1, 1)], 2.0 * half_wing * sd * sd + fin),
            "{}",
            m[(1, 1)]
        );
        assert_eq!(m[(0, 0)], 0.0);
        // Roll: each half-wing's strips from y = 0 to 5 m, lever of the
        // centroid 2.5 cos(d) + 0.0873 sin(d) plus the spread b^2/12 =
        // 25/12 m^2 (65,450 kg m^2 for the pair without dihedral); the
        // horizontal stabilizer only its spread 16/12 m^2; the fin (centroid
        // 1 m above the CM) the lever 1 m plus 4/12 m^2.
        let lever = 2.5 * cd + 0.08730 * sd;
        let wings = 2.0 * half_wing * (lever * lever + 25.0 / 12.0);
        let roll = wings + hstab * 16.0 / 12.0 + fin * (1.0 + 4.0 / 12.0);
        assert!(close(m[(3, 3)], roll), "{} vs {roll}", m[(3, 3)]);
        assert!(wings > 65_450.0 && wings < 65_550.0, "{wings}");
        assert_eq!(m, m.transpose()); // built from outer products
        assert!(m.symmetric_eigenvalues().min() > -1e-9 * m.amax());
    }
}
