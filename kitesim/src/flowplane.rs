//! Fig. 3: the flow's x component on a y-z plane at one instant, sampled
//! through the flow FMU itself (a second instance with the run's
//! parameters, stepped to the instant, then queried point by point through
//! its `query[i].x/y/z` inputs and `flow[i].u` outputs).

use fmi_master::fmu::CallError;
use fmi_master::md::ModelDescription;
use fmi_master::run::Prepared;
use fmi_master::scenario::Value;
use fmi_master::unit::{Source, Unit};
use std::path::Path;

const NY: usize = 61;
const NZ: usize = 41;

/// The flow's u at every point of the y-z plane (x = 0) at time `t`,
/// `u[iz][iy]`, from a fresh instance of `fmu` with `parameters`; None for
/// an FMU without the standard query interface.
pub fn sample<S: Source>(
    fmu: &S,
    parameters: &[(usize, Value)],
    t: f64,
    ys: &[f64],
    zs: &[f64],
) -> Result<Option<Vec<Vec<f64>>>, String> {
    let md = fmu.md();
    let vr = |n: &str| md.variable(n).map(|v| v.vr);
    let mut k = 0;
    while vr(&format!("query[{}].x", k + 1)).is_some() {
        k += 1;
    }
    if k == 0 || vr("flow[1].u").is_none() {
        return Ok(None);
    }
    let mut inst = fmu.instantiate("flow-plane")?;
    let fail = |e: CallError| format!("Fig. 3 flow plane: {}", e.message);
    inst.setup_experiment(0.0, None).map_err(fail)?;
    for (var, v) in parameters {
        let r = [md.variables[*var].vr];
        match v {
            Value::Real(x) => inst.set_real(&r, &[*x]),
            Value::Integer(i) => inst.set_integer(&r, &[*i]),
            Value::Boolean(b) => inst.set_boolean(&r, &[*b as i32]),
            Value::String(s) => inst.set_string(&r, std::slice::from_ref(s)),
        }
        .map_err(fail)?;
    }
    inst.enter_initialization_mode().map_err(fail)?;
    inst.exit_initialization_mode().map_err(fail)?;
    if t > 0.0 {
        inst.do_step(0.0, t).map_err(fail)?;
    }
    let points: Vec<(f64, f64)> = zs
        .iter()
        .flat_map(|&z| ys.iter().map(move |&y| (y, z)))
        .collect();
    let (qx, qy, qz, fu) = (
        vrs_named(md, k, "query", "x")?,
        vrs_named(md, k, "query", "y")?,
        vrs_named(md, k, "query", "z")?,
        vrs_named(md, k, "flow", "u")?,
    );
    let mut u = Vec::with_capacity(points.len());
    let mut out = vec![0.0; k];
    for chunk in points.chunks(k) {
        // Unused query slots repeat the last point (a valid position).
        let pick = |i: usize| chunk[i.min(chunk.len() - 1)];
        inst.set_real(&qx, &vec![0.0; k]).map_err(fail)?;
        inst.set_real(&qy, &(0..k).map(|i| pick(i).0).collect::<Vec<_>>())
            .map_err(fail)?;
        inst.set_real(&qz, &(0..k).map(|i| pick(i).1).collect::<Vec<_>>())
            .map_err(fail)?;
        inst.get_real(&fu, &mut out).map_err(fail)?;
        u.extend_from_slice(&out[..chunk.len()]);
    }
    Ok(Some(u.chunks(ys.len()).map(|r| r.to_vec()).collect()))
}

/// The value references of `{array}[1..=k].{field}`.
fn vrs_named(
    md: &ModelDescription,
    k: usize,
    array: &str,
    field: &str,
) -> Result<Vec<u32>, String> {
    (1..=k)
        .map(|i| md.variable(&format!("{array}[{i}].{field}")).map(|v| v.vr))
        .collect::<Option<_>>()
        .ok_or(format!("flow FMU lacks {array}[i].{field}"))
}

/// Fig. 3 of the run `p` at time `t`, through its `flow` FMU (nothing for
/// a run without one).
pub fn fig3(dir: &Path, p: &Prepared, t: f64) -> Result<(), String> {
    let Some(m) = p.fmus.iter().position(|(r, _)| r == "flow") else {
        return Ok(());
    };
    let par = |n: &str, d: f64| p.real_parameter("flow", n).unwrap_or(d);
    let (y0, y1) = (
        par("turbulence.y_min", -150.0),
        par("turbulence.y_max", 150.0),
    );
    let (z0, z1) = (
        par("turbulence.z_min", -200.0),
        par("turbulence.z_max", 0.0),
    );
    let ys: Vec<f64> = (0..NY)
        .map(|i| y0 + (y1 - y0) * i as f64 / (NY - 1) as f64)
        .collect();
    let zs: Vec<f64> = (0..NZ)
        .map(|i| z0 + (z1 - z0) * i as f64 / (NZ - 1) as f64)
        .collect();
    let Some(grid) = sample(&*p.fmus[m].1, &p.parameters[m], t, &ys, &zs)? else {
        return Ok(());
    };
    let title = format!(
        "Flow u on the y-z plane (x = 0) at t = {t:.0} s, {}",
        p.scenario.name
    );
    crate::chart::heatmap(dir, "fig3_flow_plane", &title, &ys, &zs, &grid)
}
