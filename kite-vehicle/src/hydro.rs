//! Hydrodynamic loads: each surface's lift and drag from its own apparent
//! flow (crate doc), summed into a force and a moment about the CM, and
//! their linearisation in the deflections (paper eq. 21).

use crate::angle::atan2;
use crate::table::SurfaceTable;
use crate::vehicle::{DynamicPressure, SurfaceId, Vehicle};
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Apparent speeds below this (m/s) give no force: the flow angles are
/// undefined and the force is below 1e-9 N anyway.
const MIN_SPEED: f64 = 1e-6;

/// Net hydrodynamic load on the kite, body frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Loads {
    /// N.
    pub force_body: Vector3<f64>,
    /// About the CM, N m.
    pub moment_body: Vector3<f64>,
}

/// Load on one surface, body frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceLoad {
    /// Angle of attack in the surface's plane, rad, before clipping to the
    /// table range.
    pub alpha: f64,
    /// Coefficients including the control increment.
    pub cl: f64,
    pub cd: f64,
    /// Dynamic pressure `0.5 rho |v|^2` of the loading flow, Pa.
    pub dynamic_pressure: f64,
    /// Unit lift direction (normal to the flow and to the span axis) and
    /// unit drag direction (along the flow); zero vectors without flow.
    pub lift_dir: Vector3<f64>,
    pub drag_dir: Vector3<f64>,
    /// N, at the surface's aerodynamic centre.
    pub force: Vector3<f64>,
}

impl SurfaceLoad {
    /// The load without flow: nothing.
    const NONE: SurfaceLoad = SurfaceLoad {
        alpha: 0.0,
        cl: 0.0,
        cd: 0.0,
        dynamic_pressure: 0.0,
        lift_dir: Vector3::new(0.0, 0.0, 0.0),
        drag_dir: Vector3::new(0.0, 0.0, 0.0),
        force: Vector3::new(0.0, 0.0, 0.0),
    };
}

/// `M_net = M_o + A delta` at the given apparent flows (paper eq. 21),
/// linearised about zero deflection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearization {
    /// Loads at zero deflection.
    pub loads0: Loads,
    /// `d moment / d [aileron, elevator, rudder]`, N m per rad, columns in
    /// that order.
    pub moment_per_rad: Matrix3<f64>,
    /// `d force / d deflection`, N per rad.
    pub force_per_rad: Matrix3<f64>,
}

/// `(alpha, beta)` of an apparent flow in body axes (crate doc):
/// `alpha = atan2(v_z, v_x)`, `beta = asin(v_y / |v|)`; `(0, 0)` without
/// flow.
pub fn flow_angles(v_app_body: &Vector3<f64>) -> (f64, f64) {
    let speed = v_app_body.norm();
    if speed.is_nan() || speed <= MIN_SPEED {
        return (0.0, 0.0);
    }
    (
        atan2(v_app_body.z, v_app_body.x),
        (v_app_body.y / speed).clamp(-1.0, 1.0).asin(),
    )
}

/// Geometry of one surface's flow: angle of attack, the flow that loads
/// it (`Vehicle::dynamic_pressure`) with its speed and dynamic pressure,
/// and the lift direction `lift / |lift|` (zero when the flow runs along
/// the span) as the vector and the factor.
struct FlowGeometry {
    alpha: f64,
    v_load: Vector3<f64>,
    speed: f64,
    q: f64,
    lift: Vector3<f64>,
    inv_lift_norm: f64,
}

/// Span axis and normal of a surface in body axes (`Surface::span_axis`,
/// `Surface::normal`), precomputed for [`surface_loads_with_axes`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SurfaceAxes {
    pub span: Vector3<f64>,
    pub normal: Vector3<f64>,
}

/// The axes of the four surfaces.
pub fn surface_axes(v: &Vehicle) -> [SurfaceAxes; 4] {
    [0, 1, 2, 3].map(|i| SurfaceAxes {
        span: v.surfaces[i].span_axis(),
        normal: v.surfaces[i].normal(),
    })
}

#[inline]
fn flow_geometry(v: &Vehicle, ax: &SurfaceAxes, v_app: &Vector3<f64>) -> Option<FlowGeometry> {
    let v_load = match v.dynamic_pressure {
        DynamicPressure::Total => *v_app,
        DynamicPressure::Crossflow => v_app - v_app.dot(&ax.span) * ax.span,
    };
    let speed2 = v_load.norm_squared();
    if speed2.is_nan() || speed2 <= MIN_SPEED * MIN_SPEED {
        return None;
    }
    // The speed, the lift direction and alpha are computed independently
    // of each other (the square roots, divisions and atan2 overlap).
    let speed = speed2.sqrt();
    let (span, normal) = (ax.span, ax.normal);
    let lift = v_app.cross(&span);
    let lift_norm = lift.norm();
    Some(FlowGeometry {
        alpha: atan2(v_app.dot(&normal), v_app.x),
        v_load,
        speed,
        q: 0.5 * v.fluid_density * speed2,
        lift,
        inv_lift_norm: if lift_norm > 1e-12 * speed {
            1.0 / lift_norm
        } else {
            0.0
        },
    })
}

/// Control-surface increments `(dCL, dCD)` of each surface (in
/// [`SurfaceId`] order) at `deflections` = `[aileron, elevator, rudder]`,
/// rad, clipped to the vehicle's limits. They depend on the deflections
/// only, so a caller that evaluates the loads many times with the same
/// deflections computes them once ([`surface_loads_at`]).
pub fn control_increments(v: &Vehicle, deflections: [f64; 3]) -> [(f64, f64); 4] {
    let d = v.clip_deflections(deflections);
    SurfaceId::ALL.map(|id| {
        let (ctrl, sign) = id.control();
        v.controls[ctrl].at(sign * d[ctrl].to_degrees())
    })
}

/// Load of every surface. `v_app_body[i]`: apparent flow (flow velocity
/// minus the point's velocity) at surface `i`'s aerodynamic centre, body
/// frame, m/s; `deflections`: `[aileron, elevator, rudder]`, rad, clipped
/// to the vehicle's limits here.
pub fn surface_loads(
    v: &Vehicle,
    table: &SurfaceTable,
    v_app_body: &[Vector3<f64>; 4],
    deflections: [f64; 3],
) -> [SurfaceLoad; 4] {
    surface_loads_with_axes(v, table, &surface_axes(v), v_app_body, deflections)
}

/// [`surface_loads`] with the surface axes computed once by the caller
/// (`axes = surface_axes(v)`; saves the trigonometry in inner loops).
#[inline]
pub fn surface_loads_with_axes(
    v: &Vehicle,
    table: &SurfaceTable,
    axes: &[SurfaceAxes; 4],
    v_app_body: &[Vector3<f64>; 4],
    deflections: [f64; 3],
) -> [SurfaceLoad; 4] {
    let incr = control_increments(v, deflections);
    surface_loads_at(v, table, axes, &incr, v_app_body)
}

/// [`surface_loads_with_axes`] with the control increments computed once
/// by the caller (`incr = control_increments(v, deflections)`).
#[inline]
pub fn surface_loads_at(
    v: &Vehicle,
    table: &SurfaceTable,
    axes: &[SurfaceAxes; 4],
    incr: &[(f64, f64); 4],
    v_app_body: &[Vector3<f64>; 4],
) -> [SurfaceLoad; 4] {
    let mut out = [SurfaceLoad::NONE; 4];
    for (s, o) in out.iter_mut().enumerate() {
        *o = surface_load(v, table, s, &axes[s], incr[s], &v_app_body[s]);
    }
    out
}

/// Load of surface `s` (index in [`SurfaceId`] order, `ax = axes[s]`) in
/// the apparent flow `v_app` (body frame) with its control increment
/// `(dCL, dCD)` (`control_increments(..)[s]`). Always inlined: a caller
/// that needs only the force lets the compiler drop the rest.
#[inline(always)]
pub fn surface_load(
    v: &Vehicle,
    table: &SurfaceTable,
    s: usize,
    ax: &SurfaceAxes,
    (dcl, dcd): (f64, f64),
    v_app: &Vector3<f64>,
) -> SurfaceLoad {
    let Some(g) = flow_geometry(v, ax, v_app) else {
        return SurfaceLoad::NONE;
    };
    let c = table.lookup(s, g.alpha);
    let (cl, cd) = (c.cl + dcl, c.cd + dcd);
    let qa = g.q * v.surfaces[s].area;
    // q A (CL lift_dir + CD v/|v|) of the loading flow v, with q / |v| =
    // rho |v| / 2: the drag needs no division (a caller that uses only the
    // force skips the directions). The lift direction v_app x span is that
    // of the crossflow too (the spanwise part drops out of the product).
    let half_rho_area = 0.5 * v.fluid_density * v.surfaces[s].area;
    let force = (qa * cl * g.inv_lift_norm) * g.lift + (half_rho_area * cd * g.speed) * g.v_load;
    SurfaceLoad {
        alpha: g.alpha,
        cl,
        cd,
        dynamic_pressure: g.q,
        lift_dir: g.inv_lift_norm * g.lift,
        drag_dir: g.v_load * (1.0 / g.speed),
        force,
    }
}

/// Net hydrodynamic force and moment about the CM (body frame) from the
/// apparent flow at each surface's AC and the deflections (see
/// [`surface_loads`]).
pub fn hydro_loads(
    v: &Vehicle,
    table: &SurfaceTable,
    v_app_body: &[Vector3<f64>; 4],
    deflections: [f64; 3],
) -> Loads {
    let per = surface_loads(v, table, v_app_body, deflections);
    let mut loads = Loads {
        force_body: Vector3::zeros(),
        moment_body: Vector3::zeros(),
    };
    for (s, l) in v.surfaces.iter().zip(per.iter()) {
        loads.force_body += l.force;
        loads.moment_body += s.aero_centre.cross(&l.force);
    }
    loads
}

/// Linearisation of the loads in the deflections about zero deflection at
/// the given apparent flows (paper eq. 21; the paper builds the flows
/// without the angular-rate term, which is the caller's choice here).
pub fn moment_linearization(
    v: &Vehicle,
    table: &SurfaceTable,
    v_app_body: &[Vector3<f64>; 4],
) -> Linearization {
    let loads0 = hydro_loads(v, table, v_app_body, [0.0; 3]);
    let per = surface_loads(v, table, v_app_body, [0.0; 3]);
    let mut moment_per_rad = Matrix3::zeros();
    let mut force_per_rad = Matrix3::zeros();
    for id in SurfaceId::ALL {
        let (ctrl, sign) = id.control();
        let l = &per[id as usize];
        let (dcl, dcd) = v.controls[ctrl].slope(0.0);
        let qa = l.dynamic_pressure * v.surfaces[id as usize].area;
        // d/d(delta rad) = sign * (180/pi) * d/d(delta deg)
        let df = sign * 180.0 / std::f64::consts::PI * qa * (dcl * l.lift_dir + dcd * l.drag_dir);
        let dm = v.surfaces[id as usize].aero_centre.cross(&df);
        force_per_rad.set_column(ctrl, &(force_per_rad.column(ctrl) + df));
        moment_per_rad.set_column(ctrl, &(moment_per_rad.column(ctrl) + dm));
    }
    Linearization {
        loads0,
        moment_per_rad,
        force_per_rad,
    }
}
