//! The inlet-plane grid of section 3.2: `ny` x `nz` nodes over
//! `[y_min, y_max] x [z_min, z_max]` (ground frame), and the bilinear
//! interpolation between its nodes.
//!
//! Node `j = iz * ny + iy` sits at `y_min + iy dy`, `z_min + iz dz` with
//! `dy = (y_max - y_min) / (ny - 1)`; an axis with a single node puts it at
//! the middle of its range. The field is interpolated bilinearly inside a
//! cell and divided by the interpolation's own standard deviation
//! ([`crate::turbulence::Turbulence::cell_norm`]), so that every point has
//! a node's variance; it is continuous everywhere (also across cell
//! boundaries, where both cells reduce to the same edge); a
//! point outside the grid takes the value at the nearest point of the grid's
//! edge (reported by [`Cell::outside`] so the caller can log it).

use serde::{Deserialize, Serialize};

/// One axis of the grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    pub min: f64,
    pub step: f64,
    pub n: usize,
}

impl Axis {
    /// Axis `name` (for messages) of `n` nodes over `[min, max]`.
    pub fn new(name: &str, min: f64, max: f64, n: usize) -> Result<Self, String> {
        if n == 0 {
            return Err(format!("turbulence.n{name} must be at least 1"));
        }
        if n > 1 && max <= min {
            return Err(format!(
                "turbulence.{name}_min = {min} m must be below turbulence.{name}_max = {max} m \
                 when turbulence.n{name} = {n} > 1"
            ));
        }
        if n == 1 {
            return Ok(Axis {
                min: 0.5 * (min + max),
                step: 0.0,
                n,
            });
        }
        Ok(Axis {
            min,
            step: (max - min) / (n - 1) as f64,
            n,
        })
    }

    /// Coordinate of node `i`.
    pub fn node(&self, i: usize) -> f64 {
        self.min + i as f64 * self.step
    }

    /// Lower node index and weight of the upper node for coordinate `x`,
    /// and whether `x` was outside the axis.
    fn locate(&self, x: f64) -> (usize, f64, bool) {
        if self.n == 1 {
            return (0, 0.0, x != self.min);
        }
        let u = (x - self.min) / self.step;
        let last = (self.n - 1) as f64;
        let outside = !(0.0..=last).contains(&u);
        let u = u.clamp(0.0, last);
        let i = (u.floor() as usize).min(self.n - 2);
        (i, u - i as f64, outside)
    }
}

/// The grid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    pub y: Axis,
    pub z: Axis,
}

/// The four nodes around a point and their bilinear weights.
#[derive(Clone, Copy, Debug)]
pub struct Cell {
    pub nodes: [usize; 4],
    pub weights: [f64; 4],
    /// The point was outside the grid and moved onto its edge.
    pub outside: bool,
}

impl Grid {
    pub fn len(&self) -> usize {
        self.y.n * self.z.n
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// (y, z) of node `j`.
    pub fn node(&self, j: usize) -> (f64, f64) {
        (self.y.node(j % self.y.n), self.z.node(j / self.y.n))
    }

    /// Distance between nodes `i` and `j`.
    pub fn distance(&self, i: usize, j: usize) -> f64 {
        let (a, b) = (self.node(i), self.node(j));
        libm::hypot(a.0 - b.0, a.1 - b.1)
    }

    /// The cell holding (y, z). Along an axis with one node, both "corners"
    /// are that node.
    pub fn cell(&self, y: f64, z: f64) -> Cell {
        let (iy, wy, oy) = self.y.locate(y);
        let (iz, wz, oz) = self.z.locate(z);
        let ny = self.y.n;
        let iy1 = (iy + 1).min(ny - 1);
        let iz1 = (iz + 1).min(self.z.n - 1);
        Cell {
            nodes: [iz * ny + iy, iz * ny + iy1, iz1 * ny + iy, iz1 * ny + iy1],
            weights: [
                (1.0 - wy) * (1.0 - wz),
                wy * (1.0 - wz),
                (1.0 - wy) * wz,
                wy * wz,
            ],
            outside: oy || oz,
        }
    }
}
