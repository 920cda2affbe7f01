//! One time instant of the flow on the y-z plane (like the paper's Fig. 3),
//! as CSV for plotting: `y_m,z_m,u_mps,v_mps,w_mps`, rows with y varying
//! fastest. The example `fig3` writes it from the command line.

use crate::field::{Field, Scratch};
use std::fmt::Write;

/// The plane `[y0, y1] x [z0, z1]` sampled every `step` metres.
#[derive(Clone, Copy, Debug)]
pub struct Plane {
    pub y: (f64, f64),
    pub z: (f64, f64),
    pub step: f64,
}

impl Plane {
    fn axis(range: (f64, f64), step: f64) -> Vec<f64> {
        let n = ((range.1 - range.0) / step).floor() as usize + 1;
        (0..n).map(|i| range.0 + i as f64 * step).collect()
    }
}

/// CSV of the flow at simulation time `t` on `plane` (x = 0); `header`
/// lines are written first as `#` comments.
pub fn plane_csv(
    field: &Field,
    t: f64,
    plane: &Plane,
    header: &[String],
) -> Result<String, String> {
    if !(plane.step > 0.0 && plane.y.1 >= plane.y.0 && plane.z.1 >= plane.z.0) {
        return Err(format!(
            "bad plane {plane:?}: need step > 0 and ordered ranges"
        ));
    }
    let (ys, zs) = (
        Plane::axis(plane.y, plane.step),
        Plane::axis(plane.z, plane.step),
    );
    let mut out = String::new();
    for h in header {
        writeln!(out, "# {h}").unwrap();
    }
    out.push_str("y_m,z_m,u_mps,v_mps,w_mps\n");
    let mut scratch = Scratch::default();
    for &z in &zs {
        let pts: Vec<[f64; 3]> = ys.iter().map(|&y| [0.0, y, z]).collect();
        let mut v = vec![[0.0; 3]; pts.len()];
        field.evaluate(t, &pts, &mut v, &mut scratch)?;
        for (p, v) in pts.iter().zip(&v) {
            writeln!(out, "{},{},{:.6},{:.6},{:.6}", p[1], p[2], v[0], v[1], v[2]).unwrap();
        }
    }
    Ok(out)
}
