//! The `vehicle.*` parameter block: the kite's data as FMU parameters, and
//! the rule that finds `vehicle.surface_file`.

use fmi_export::{Context, Variables};
use kite_vehicle::{DynamicPressure, SurfaceId, SurfaceTable, Vehicle, CONTROL_NAMES};
use nalgebra::Vector3;

/// The surface table shipped in the FMUs' resources.
pub const SURFACE_FILE: &str = "surfaces_avl.csv";

/// One lifting surface (`vehicle.<surface>.*`).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct SurfaceParams {
    /// {label} aerodynamic centre, body x
    #[var(name = "ac_x", unit = "m")]
    pub ac_x: f64,
    /// {label} aerodynamic centre, body y
    #[var(name = "ac_y", unit = "m")]
    pub ac_y: f64,
    /// {label} aerodynamic centre, body z
    #[var(name = "ac_z", unit = "m")]
    pub ac_z: f64,
    /// {label} surface frame rotation about body x (dihedral; -pi/2 for the fin)
    #[var(name = "roll", unit = "rad")]
    pub roll: f64,
    /// {label} reference area of its coefficients (> 0)
    #[var(name = "area", unit = "m2")]
    pub area: f64,
}

/// One control surface (`vehicle.<control>.*`).
#[derive(Clone, Debug, PartialEq, Variables)]
pub struct ControlParams {
    /// {label} deflection limit (symmetric)
    #[var(name = "limit", unit = "rad")]
    pub limit: f64,
    /// {label} lift increment a2 of a2*d^2 + a1*d, d in degrees
    #[var(name = "dCL_a2", unit = "1")]
    pub dcl_a2: f64,
    /// {label} lift increment a1 (per degree)
    #[var(name = "dCL_a1", unit = "1")]
    pub dcl_a1: f64,
    /// {label} drag increment a2 (per degree^2)
    #[var(name = "dCD_a2", unit = "1")]
    pub dcd_a2: f64,
    /// {label} drag increment a1 (per degree)
    #[var(name = "dCD_a1", unit = "1")]
    pub dcd_a1: f64,
}

/// Every `vehicle.*` parameter; the defaults are `Vehicle::default()`, the
/// reference kite.
#[derive(Clone, Debug, PartialEq, Variables)]
#[vars(custom_default)]
pub struct VehicleParams {
    /// kite mass
    #[var(name = "mass", unit = "kg")]
    pub mass: f64,
    /// moment of inertia about body x (aft), about the CM
    #[var(name = "Ixx", unit = "kg.m2")]
    pub ixx: f64,
    /// moment of inertia about body y (starboard)
    #[var(name = "Iyy", unit = "kg.m2")]
    pub iyy: f64,
    /// moment of inertia about body z (up)
    #[var(name = "Izz", unit = "kg.m2")]
    pub izz: f64,
    /// product of inertia sum(m x z); the tensor holds -Ixz off the diagonal
    /// (Ixy = Iyz = 0)
    #[var(name = "Ixz", unit = "kg.m2")]
    pub ixz: f64,
    /// water density (kite, buoyancy and tether)
    #[var(name = "fluid_density", unit = "kg/m3")]
    pub fluid_density: f64,
    /// buoyancy / weight (1 = neutrally buoyant)
    #[var(name = "buoyancy_factor", unit = "1")]
    pub buoyancy_factor: f64,
    /// centre of buoyancy, body x
    #[var(name = "buoyancy_centre_x", unit = "m")]
    pub buoyancy_centre_x: f64,
    /// centre of buoyancy, body y
    #[var(name = "buoyancy_centre_y", unit = "m")]
    pub buoyancy_centre_y: f64,
    /// centre of buoyancy, body z
    #[var(name = "buoyancy_centre_z", unit = "m")]
    pub buoyancy_centre_z: f64,
    /// gravitational acceleration
    #[var(name = "gravity", unit = "m/s2")]
    pub gravity: f64,
    /// bridle point, body x
    #[var(name = "tether_attachment_x", unit = "m")]
    pub tether_attachment_x: f64,
    /// bridle point, body y
    #[var(name = "tether_attachment_y", unit = "m")]
    pub tether_attachment_y: f64,
    /// bridle point, body z
    #[var(name = "tether_attachment_z", unit = "m")]
    pub tether_attachment_z: f64,
    #[var(nested, names = SurfaceId::NAMES)]
    pub surfaces: [SurfaceParams; 4],
    #[var(nested, names = CONTROL_NAMES)]
    pub controls: [ControlParams; 3],
    /// lift/drag table of the four surfaces (CSV, format of
    /// data/kite/surfaces_avl.csv): a file name in the FMU's resources, or a
    /// path
    #[var(name = "surface_file")]
    pub surface_file: String,
    /// flow whose dynamic pressure loads a surface: `crossflow` (the flow
    /// normal to its span; the tables are for zero side-slip) or `total`
    /// (the whole apparent flow, the reference code's form)
    #[var(name = "dynamic_pressure", check = dynamic_pressure_known)]
    pub dynamic_pressure: String,
}

fn dynamic_pressure_known(name: String) -> Result<(), String> {
    match DynamicPressure::from_name(&name) {
        Some(_) => Ok(()),
        None => Err("must be `crossflow` or `total`".into()),
    }
}

impl Default for VehicleParams {
    fn default() -> Self {
        VehicleParams::of(&Vehicle::default())
    }
}

impl VehicleParams {
    /// The parameters of `v` (and the shipped surface table).
    pub fn of(v: &Vehicle) -> Self {
        let b = v.buoyancy_centre;
        let t = v.tether_attachment;
        VehicleParams {
            mass: v.mass,
            ixx: v.inertia[(0, 0)],
            iyy: v.inertia[(1, 1)],
            izz: v.inertia[(2, 2)],
            ixz: -v.inertia[(0, 2)],
            fluid_density: v.fluid_density,
            buoyancy_factor: v.buoyancy_factor,
            buoyancy_centre_x: b.x,
            buoyancy_centre_y: b.y,
            buoyancy_centre_z: b.z,
            gravity: v.gravity,
            tether_attachment_x: t.x,
            tether_attachment_y: t.y,
            tether_attachment_z: t.z,
            surfaces: v.surfaces.clone().map(|s| SurfaceParams {
                ac_x: s.aero_centre.x,
                ac_y: s.aero_centre.y,
                ac_z: s.aero_centre.z,
                roll: s.roll,
                area: s.area,
            }),
            controls: [0, 1, 2].map(|k| ControlParams {
                limit: v.deflection_limit[k],
                dcl_a2: v.controls[k].dcl[0],
                dcl_a1: v.controls[k].dcl[1],
                dcd_a2: v.controls[k].dcd[0],
                dcd_a1: v.controls[k].dcd[1],
            }),
            surface_file: SURFACE_FILE.to_string(),
            dynamic_pressure: v.dynamic_pressure.name().to_string(),
        }
    }

    /// The vehicle these parameters describe (not yet validated).
    pub fn vehicle(&self) -> Vehicle {
        let mut v = Vehicle {
            mass: self.mass,
            fluid_density: self.fluid_density,
            buoyancy_factor: self.buoyancy_factor,
            buoyancy_centre: Vector3::new(
                self.buoyancy_centre_x,
                self.buoyancy_centre_y,
                self.buoyancy_centre_z,
            ),
            gravity: self.gravity,
            // Checked by the field's check; the default for a bad value.
            dynamic_pressure: DynamicPressure::from_name(&self.dynamic_pressure)
                .unwrap_or(DynamicPressure::Crossflow),
            tether_attachment: Vector3::new(
                self.tether_attachment_x,
                self.tether_attachment_y,
                self.tether_attachment_z,
            ),
            ..Vehicle::default()
        };
        v.inertia[(0, 0)] = self.ixx;
        v.inertia[(1, 1)] = self.iyy;
        v.inertia[(2, 2)] = self.izz;
        v.inertia[(0, 2)] = -self.ixz;
        v.inertia[(2, 0)] = -self.ixz;
        for (s, p) in v.surfaces.iter_mut().zip(&self.surfaces) {
            s.aero_centre = Vector3::new(p.ac_x, p.ac_y, p.ac_z);
            s.roll = p.roll;
            s.area = p.area;
        }
        for (k, c) in self.controls.iter().enumerate() {
            v.deflection_limit[k] = c.limit;
            v.controls[k].dcl = [c.dcl_a2, c.dcl_a1];
            v.controls[k].dcd = [c.dcd_a2, c.dcd_a1];
        }
        v
    }
}

/// The surface table `vehicle.surface_file` names: a name without a
/// directory is a file of the FMU's resources, anything else a path
/// ([`crate::files::as_path`]).
pub fn load_surface_table(ctx: &Context, name: &str) -> Result<SurfaceTable, String> {
    let path = match crate::files::as_path(name) {
        Some(p) => p.to_path_buf(),
        None => ctx
            .resource(name)
            .map_err(|e| format!("vehicle.surface_file = `{name}`: {e}"))?,
    };
    SurfaceTable::from_csv_path(&path).map_err(|e| format!("vehicle.surface_file: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_round_trip_the_reference_kite() {
        let v = Vehicle::default();
        assert_eq!(VehicleParams::of(&v).vehicle(), v);
    }
}
