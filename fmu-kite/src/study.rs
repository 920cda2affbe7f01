//! The open-loop flight used by the convergence and integrator studies
//! (`cargo run --release -p fmu-kite --example study`) and by the
//! convergence test: uniform flow along +x, fixed deflections, constant
//! reel-out. With these inputs the reference kite flies steady loops
//! (circles) in the cross-current plane; a lap is one full turn of its
//! course angle (direction of the velocity in the local tangent plane).

use crate::{Inputs, Params, Plant};
use kite_vehicle::SurfaceTable;
use nalgebra::Vector3;

/// Settings of one open-loop run.
#[derive(Clone, Debug)]
pub struct OpenLoop {
    pub params: Params,
    /// m/s along +x.
    pub flow_speed: f64,
    /// `[aileron, elevator, rudder]`, rad.
    pub deflections: [f64; 3],
    /// m/s.
    pub winch_speed: f64,
    /// Communication step, s.
    pub comm_step: f64,
    /// Laps flown before the averaging starts (initial transient).
    pub skip_laps: usize,
    /// Laps averaged.
    pub laps: usize,
    /// Give up after this simulated time, s.
    pub max_time: f64,
}

impl Default for OpenLoop {
    fn default() -> Self {
        OpenLoop {
            params: Params::default(),
            flow_speed: 1.43,
            // A small positive aileron fixes the direction of the loops
            // (the zero-deflection kite circles too, in a direction set by
            // its weakly unstable spiral mode).
            deflections: [0.02, 0.0, 0.0],
            // The paper's reel-out speed U/3.
            winch_speed: 1.43 / 3.0,
            comm_step: crate::DEFAULT_COMM_STEP,
            skip_laps: 2,
            laps: 10,
            max_time: 400.0,
        }
    }
}

/// Lap-averaged results.
#[derive(Clone, Debug)]
pub struct LapMeans {
    pub power: f64,
    pub tension: f64,
    pub lap_time: f64,
    /// Simulated time at the end of the last averaged lap, s.
    pub end_time: f64,
    /// Internal steps taken.
    pub substeps: usize,
    /// Smallest tension at the winch over the averaged laps, N.
    pub min_tension: f64,
}

/// The reference surface table of the workspace.
pub fn reference_table() -> SurfaceTable {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/kite/surfaces_avl.csv");
    SurfaceTable::from_csv_path(path).expect("data/kite/surfaces_avl.csv parses")
}

/// Course angle of the kite velocity in the tangent plane at its position.
fn course(plant: &Plant) -> f64 {
    let x = plant.kite_position();
    let v = plant.kite_velocity();
    let radial = x.normalize();
    let east = Vector3::z().cross(&radial).normalize();
    let north = radial.cross(&east);
    v.dot(&north).atan2(v.dot(&east))
}

impl OpenLoop {
    /// Fly until `skip_laps + laps` laps are done; means over the last
    /// `laps` (time-weighted, trapezoidal over communication points).
    pub fn run(&self) -> Result<LapMeans, String> {
        let mut plant = Plant::new(self.params.clone(), reference_table())?;
        let mut u = Inputs::uniform(Vector3::new(self.flow_speed, 0.0, 0.0));
        u.deflections = self.deflections;
        u.winch_speed = self.winch_speed;
        let h = self.comm_step;
        let n_sub = crate::integrate::substeps(h, self.params.solver.max_step);
        let tau = std::f64::consts::TAU;
        let (start, end) = (
            self.skip_laps as f64 * tau,
            (self.skip_laps + self.laps) as f64 * tau,
        );
        let (mut t, mut turned, mut last) = (0.0, 0.0, course(&plant));
        let (mut energy, mut impulse, mut t_start) = (0.0, 0.0, 0.0);
        let d = plant.diagnostics();
        let mut prev = (d.tension_winch * plant.spool_speed(), d.tension_winch);
        let mut steps = 0;
        let mut min_tension = f64::INFINITY;
        while t < self.max_time {
            plant.advance(&u, h)?;
            steps += n_sub;
            let d = plant.diagnostics();
            let now = (d.tension_winch * plant.spool_speed(), d.tension_winch);
            let c = course(&plant);
            let dc = (c - last) - tau * ((c - last) / tau).round();
            let (a0, a1) = (turned, turned + dc.abs());
            // Part of this step inside [start, end] of turned angle, with
            // the crossing times interpolated linearly in the angle.
            let f0 = ((start - a0) / (a1 - a0)).clamp(0.0, 1.0);
            let f1 = ((end - a0) / (a1 - a0)).clamp(0.0, 1.0);
            if f1 > f0 {
                let lerp = |a: f64, b: f64, f: f64| a + f * (b - a);
                let mean = |k: usize| {
                    let (p, q) = if k == 0 {
                        (prev.0, now.0)
                    } else {
                        (prev.1, now.1)
                    };
                    0.5 * (lerp(p, q, f0) + lerp(p, q, f1))
                };
                energy += (f1 - f0) * h * mean(0);
                impulse += (f1 - f0) * h * mean(1);
                if a0 < start {
                    t_start = t + f0 * h;
                }
                min_tension = min_tension.min(d.tension_winch);
            }
            if a1 >= end {
                let t_end = t + f1 * h;
                let span = t_end - t_start;
                return Ok(LapMeans {
                    power: energy / span,
                    tension: impulse / span,
                    lap_time: span / self.laps as f64,
                    end_time: t + h,
                    substeps: steps,
                    min_tension,
                });
            }
            turned = a1;
            last = c;
            prev = now;
            t += h;
        }
        Err(format!(
            "only {:.2} laps in {} s",
            turned.abs() / std::f64::consts::TAU,
            self.max_time
        ))
    }
}
