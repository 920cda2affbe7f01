//! The plant: the kite's equations of motion ([`crate::model`]) advanced
//! by the configured integrator ([`crate::integrate`]), and what the FMU
//! reads of its state.

use crate::integrate::{ImplicitEuler, Integrator, Rk4, Ros2, StepError, Stepper};
use crate::model::added_mass::AddedMass;
use crate::model::jacobian::Jacobian;
use crate::model::layout::{put3, split, v3, vec3, Layout};
use crate::model::rigid_body::rotation;
use crate::model::tether::{bridle, for_each_link, link_load};
use crate::model::{link_constants, Equations};
use crate::params::{Method, Params};
use kite_vehicle::{surface_axes, SurfaceAxes, SurfaceTable};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

pub use crate::model::Inputs;

/// Values computed from the state besides the state itself.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Diagnostics {
    /// Tension of the link at the winch, N.
    pub tension_winch: f64,
    /// Tension of the link at the kite, N.
    pub tension_kite: f64,
    /// Largest link strain (negative when all are slack).
    pub max_strain: f64,
}

/// The plant: parameters, surface table, state and the integrator's.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Plant {
    pub params: Params,
    table: SurfaceTable,
    inertia_inv: Matrix3<f64>,
    /// With `hydro.added_mass`.
    added_mass: Option<AddedMass>,
    axes: [SurfaceAxes; 4],
    y: Vec<f64>,
    jacobian: Jacobian,
    stepper: Stepper,
}

impl Plant {
    /// The plant at its initial state (INTERFACE.md): kite on the sphere of
    /// radius `L` at (elevation, azimuth), velocity `init.speed` along
    /// increasing azimuth, lift (body z) out along the tether, nose along
    /// the velocity (body x = -velocity direction), no angular rate; tether
    /// nodes evenly on the straight line from winch to bridle, moving with
    /// it as a rigid rod; spool at rest.
    pub fn new(params: Params, table: SurfaceTable) -> Result<Plant, String> {
        params.validate()?;
        let inertia_inv = params
            .vehicle
            .inertia
            .try_inverse()
            .ok_or("vehicle.Ixx/Iyy/Izz/Ixz: inertia not invertible")?;
        let added_mass = match params.hydro.added_mass {
            true => Some(AddedMass::new(
                kite_vehicle::added_mass(&params.vehicle),
                &params.vehicle.inertia,
            )?),
            false => None,
        };
        let lay = Layout {
            n: params.tether.links,
        };
        let axes = surface_axes(&params.vehicle);
        let mut y = vec![0.0; lay.size()];
        let ini = &params.init;
        let (se, ce) = ini.elevation.sin_cos();
        let (sa, ca) = ini.azimuth.sin_cos();
        let radial = Vector3::new(ce * ca, ce * sa, se);
        let east = Vector3::new(-sa, ca, 0.0);
        let x_aft = -east;
        let y_stbd = radial.cross(&x_aft);
        let r = Matrix3::from_columns(&[x_aft, y_stbd, radial]);
        let q = UnitQuaternion::from_matrix(&r);
        let attach = ini.tether_length * radial;
        let v_kite = ini.speed * east;
        let cm = attach - r * params.vehicle.tether_attachment;
        for j in 1..=lay.n {
            let f = j as f64 / lay.n as f64;
            put3(&mut y, lay.pos(j), &(f * attach));
            put3(&mut y, lay.vel(j), &(f * v_kite));
        }
        put3(&mut y, lay.pos(lay.n), &cm);
        let qi = lay.quat();
        y[qi..qi + 4].copy_from_slice(&[q.w, q.i, q.j, q.k]);
        y[lay.length()] = ini.tether_length;
        Ok(Plant {
            jacobian: Jacobian::new(lay.n),
            params,
            table,
            inertia_inv,
            added_mass,
            axes,
            y,
            stepper: Stepper::default(),
        })
    }

    fn layout(&self) -> Layout {
        Layout {
            n: self.params.tether.links,
        }
    }

    /// Check a plant decoded from an FMU state before it is used: valid
    /// parameters, a state vector and Jacobian blocks of the size its
    /// tether links need (the integrator indexes them by link), finite
    /// values.
    pub fn check_state(&self) -> Result<(), String> {
        self.params.validate()?;
        let size = self.layout().size();
        if self.y.len() != size {
            return Err(format!(
                "the plant state has {} components; tether.links = {} needs {size}",
                self.y.len(),
                self.links()
            ));
        }
        if let Some(i) = self.y.iter().position(|x| !x.is_finite()) {
            return Err(format!("plant state component {i} is {}", self.y[i]));
        }
        self.jacobian.check(self.links())?;
        self.stepper.check()
    }

    pub fn links(&self) -> usize {
        self.params.tether.links
    }
    pub fn state(&self) -> &[f64] {
        &self.y
    }
    /// Overwrite the state (tests); its length must match.
    pub fn set_state(&mut self, y: &[f64]) {
        self.y.copy_from_slice(y);
    }
    pub fn kite_position(&self) -> Vector3<f64> {
        v3(&self.y, self.layout().pos(self.links()))
    }
    pub fn kite_velocity(&self) -> Vector3<f64> {
        v3(&self.y, self.layout().vel(self.links()))
    }
    /// Body to ground rotation.
    pub fn attitude(&self) -> Matrix3<f64> {
        rotation(&self.y, self.layout().quat())
    }
    pub fn quaternion(&self) -> [f64; 4] {
        let i = self.layout().quat();
        [self.y[i], self.y[i + 1], self.y[i + 2], self.y[i + 3]]
    }
    /// Body rates (p, q, r), rad/s.
    pub fn omega(&self) -> Vector3<f64> {
        v3(&self.y, self.layout().omega())
    }
    pub fn tether_length(&self) -> f64 {
        self.y[self.layout().length()]
    }
    pub fn spool_speed(&self) -> f64 {
        self.y[self.layout().spool()]
    }
    /// Node `j` (0 = winch, N = bridle), ground frame.
    pub fn node(&self, j: usize) -> Vector3<f64> {
        let n = self.links();
        if j == 0 {
            Vector3::zeros()
        } else if j == n {
            self.kite_position() + self.attitude() * self.params.vehicle.tether_attachment
        } else {
            v3(&self.y, self.layout().pos(j))
        }
    }

    /// Diagnostics at the current state.
    pub fn diagnostics(&self) -> Diagnostics {
        let n = self.links();
        let lc = link_constants(&self.params, (self.tether_length(), self.spool_speed()));
        let (x, v, rest) = split(&self.y, n);
        let r = rotation(rest, 0);
        let w = Vector3::new(rest[4], rest[5], rest[6]);
        let r_att = self.params.vehicle.tether_attachment;
        let bridle = bridle(&r, &vec3(&x[n - 1]), &vec3(&v[n - 1]), &w, &r_att);
        let mut d = Diagnostics {
            max_strain: f64::NEG_INFINITY,
            ..Default::default()
        };
        // Tension and strain do not depend on the flow (only the drag does).
        for_each_link(x, v, bridle, |i, lower, upper| {
            let l = link_load(&lc, lower, upper, &Vector3::zeros());
            if i == 0 {
                d.tension_winch = l.tension;
            }
            d.tension_kite = l.tension;
            d.max_strain = d.max_strain.max(l.strain);
        });
        d
    }

    /// Advance by `h` with the inputs held, with the configured method
    /// (see [`Stepper::advance`]: sub-steps, reuse of W, divergence guard).
    pub fn advance(&mut self, u: &Inputs, h: f64) -> Result<(), String> {
        match self.params.solver.method {
            Method::Ros2 => self.advance_with::<Ros2>(u, h),
            Method::Rk4 => self.advance_with::<Rk4>(u, h),
            Method::ImplicitEuler => self.advance_with::<ImplicitEuler>(u, h),
        }
    }

    fn advance_with<I: Integrator>(&mut self, u: &Inputs, h: f64) -> Result<(), String> {
        let mut equations = Equations {
            params: &self.params,
            table: &self.table,
            axes: &self.axes,
            inertia_inv: &self.inertia_inv,
            added_mass: self.added_mass.as_ref(),
            u,
            jacobian: &mut self.jacobian,
        };
        let max_step = self.params.solver.max_step;
        crate::integrate::bounded_substeps(h, max_step).map_err(|e| {
            format!("{e}: use shorter communication steps or a larger solver.max_step")
        })?;
        let done = self
            .stepper
            .advance::<I, _>(&mut equations, &mut self.y, h, max_step);
        done.map_err(|e| match e {
            StepError::Failed(msg) => msg,
            StepError::Diverged(d) => {
                let lay = self.layout();
                let y0 = self.stepper.start();
                format!(
                    "{}; state before the step: kite speed {:.3} m/s, body rates {:.3?} rad/s, \
                     deflections {:.3?} rad",
                    d.describe(|i| lay.component_name(i)),
                    v3(y0, lay.vel(lay.n)).norm(),
                    v3(y0, lay.omega()).as_slice(),
                    u.deflections,
                )
            }
        })
    }
}
