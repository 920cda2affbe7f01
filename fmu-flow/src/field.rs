//! The combined flow of eq. 2: `V_comb(y, z, t) = V(z, t) + V_turb(y, z, t)`.
//!
//! The low-frequency profile V gives the mean velocity at the point's depth
//! `origin_depth - z` and record time `profile.time_offset + t`. The
//! turbulence is generated once (at initialisation) from the reference mean
//! speeds `U_ref(z_j)` of the profile at the grid nodes' depths at record
//! time `profile.time_offset` (simulation time 0); those set the coherence
//! of eq. 9. Its amplitude follows the slow profile: at time t the
//! fluctuation at a point is `U(z, t)` times the generated field per unit
//! mean speed (`sigma_m / U`, eq. 7-8), so the turbulence intensity stays T
//! of the current local mean speed while the profile changes over hours.
//! The components u, v, w are along the local mean flow, across it
//! (`z x e`) and along ground z; with the default direction (all along +x)
//! these are ground x, y, z.
//!
//! The field does not depend on x (the paper's inlet-plane field is applied
//! at every x, with no advection).

use crate::grid::Cell;
use crate::profile::{Clamp, Profile, TimeSlice};
use crate::turbulence::Turbulence;
use serde::{Deserialize, Serialize};

/// The flow field, built from the parameters.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Field {
    pub profile: Profile,
    /// Depth of the ground-frame origin below the surface, m.
    pub origin_depth: f64,
    /// Record time of simulation time 0, s.
    pub time_offset: f64,
    pub turbulence: Option<Turbulence>,
}

/// What happened to out-of-range points (for logging).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Notes {
    pub above_surface: bool,
    pub above_data: bool,
    pub below_data: bool,
    pub outside_grid: bool,
}

impl Notes {
    fn add(&mut self, c: Clamp) {
        self.above_surface |= c.above_surface;
        self.above_data |= c.above_data;
        self.below_data |= c.below_data;
    }
}

/// Reusable work space of [`Field::evaluate`]: per-node values computed at
/// the current time, so that query points sharing a grid node pay once.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    phasors: Vec<f64>,
    stamp: Vec<u32>,
    values: Vec<[f64; 3]>,
    generation: u32,
}

impl Field {
    /// Mean speed `U_ref` of the profile at each grid node (for eq. 9).
    pub fn node_speeds(
        profile: &Profile,
        origin_depth: f64,
        time_offset: f64,
        nodes: impl Iterator<Item = f64>,
    ) -> Result<Vec<f64>, String> {
        nodes
            .map(|z| {
                let (v, _) = profile.velocity(origin_depth - z, time_offset)?;
                Ok(libm::hypot(v[0], v[1]))
            })
            .collect()
    }

    /// Check that simulation time `t` lies inside the profile data.
    pub fn check_time(&self, t: f64) -> Result<(), String> {
        match &self.profile {
            Profile::Constant(_) => Ok(()),
            Profile::Table(tab) => tab.slice(self.time_offset + t).map(drop),
        }
    }

    /// Flow velocity (ground frame) at simulation time `t` at each point.
    ///
    /// A point equal to the one before it or to the first point takes that
    /// point's value without a second evaluation (the plant repeats its
    /// centre of mass in every unused query slot).
    pub fn evaluate(
        &self,
        t: f64,
        points: &[[f64; 3]],
        out: &mut [[f64; 3]],
        scratch: &mut Scratch,
    ) -> Result<Notes, String> {
        let mut notes = Notes::default();
        let slice = match &self.profile {
            Profile::Table(tab) => Some(tab.slice(self.time_offset + t)?),
            Profile::Constant(_) => None,
        };
        if let Some(turb) = &self.turbulence {
            scratch.prepare(turb, t);
        }
        for (i, p) in points.iter().enumerate() {
            if let Some(same) = [i.wrapping_sub(1), 0]
                .into_iter()
                .find(|&k| k < i && points[k] == *p)
            {
                out[i] = out[same];
                continue;
            }
            let o = &mut out[i];
            let (mean, clamp) = self.mean(slice.as_ref(), p[2]);
            notes.add(clamp);
            *o = [mean[0], mean[1], 0.0];
            if let Some(turb) = &self.turbulence {
                let cell = turb.grid.cell(p[1], p[2]);
                notes.outside_grid |= cell.outside;
                let f = scratch.interpolate(turb, &cell);
                add_fluctuation(o, mean, f);
            }
        }
        Ok(notes)
    }

    fn mean(&self, slice: Option<&TimeSlice>, z: f64) -> ([f64; 2], Clamp) {
        let depth = self.origin_depth - z;
        match (&self.profile, slice) {
            (Profile::Table(tab), Some(s)) => tab.velocity_in(s, depth),
            (Profile::Constant(u), _) => (
                [*u, 0.0],
                Clamp {
                    above_surface: depth < 0.0,
                    ..Clamp::default()
                },
            ),
            (Profile::Table(_), None) => unreachable!("a table profile always has a time slice"),
        }
    }
}

/// `out += U (u' e + v' (z x e) + w' z)` with e the mean flow direction.
fn add_fluctuation(out: &mut [f64; 3], mean: [f64; 2], f: [f64; 3]) {
    // hypot(u, 0) is |u| exactly: skip the call for the usual mean along x.
    let speed = if mean[1] == 0.0 {
        mean[0].abs()
    } else {
        libm::hypot(mean[0], mean[1])
    };
    if speed == 0.0 {
        return;
    }
    let e = [mean[0] / speed, mean[1] / speed];
    out[0] += speed * (f[0] * e[0] - f[1] * e[1]);
    out[1] += speed * (f[0] * e[1] + f[1] * e[0]);
    out[2] += speed * f[2];
}

impl Scratch {
    fn prepare(&mut self, turb: &Turbulence, t: f64) {
        let n = turb.grid.len();
        if self.stamp.len() != n || self.phasors.len() != 2 * turb.lines() {
            self.phasors = vec![0.0; 2 * turb.lines()];
            self.stamp = vec![0; n];
            self.values = vec![[0.0; 3]; n];
            self.generation = 0;
        }
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.generation = 1;
        }
        turb.phasors(t, &mut self.phasors);
    }

    fn interpolate(&mut self, turb: &Turbulence, cell: &Cell) -> [f64; 3] {
        let mut f = [0.0; 3];
        for (&j, &w) in cell.nodes.iter().zip(&cell.weights) {
            if w == 0.0 {
                continue; // on a node or a cell edge: no need to sum this one
            }
            if self.stamp[j] != self.generation {
                self.values[j] = turb.node(j, &self.phasors);
                self.stamp[j] = self.generation;
            }
            for (fc, v) in f.iter_mut().zip(self.values[j]) {
                *fc += w * v;
            }
        }
        let norm = turb.cell_norm(cell);
        if norm != 1.0 {
            f.iter_mut().for_each(|fc| *fc /= norm);
        }
        f
    }
}
