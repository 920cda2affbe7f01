//! One instant of the flow on the y-z plane, like the paper's Fig. 3, as CSV.
//!
//! `cargo run --release -p fmu-flow --example fig3 -- [--profile adcp]
//!  [--time 0] [--seed 1] [--step 2] [--no-turbulence] [--out fig3.csv]`
//!
//! Defaults: the `adcp` profile (synthetic, as Fig. 3 used ADCP data) with
//! the paper's turbulence on the default grid (y -150..150 m, z 0..100 m
//! above the 200 m seabed), sampled every 2 m; CSV on stdout unless --out.
use fmu_flow::plane::{plane_csv, Plane};
use fmu_flow::{build_field, default_turbulence, Params};
use std::path::Path;

fn main() {
    if let Err(e) = run() {
        eprintln!("fig3: {e}");
        std::process::exit(2);
    }
}

fn run() -> Result<(), String> {
    let mut profile = "adcp".to_string();
    let (mut time, mut seed, mut step) = (0.0, 1, 2.0);
    let (mut turbulence, mut out) = (true, None::<String>);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--profile" => profile = value()?,
            "--time" => time = value()?.parse().map_err(|e| format!("--time: {e}"))?,
            "--seed" => seed = value()?.parse().map_err(|e| format!("--seed: {e}"))?,
            "--step" => step = value()?.parse().map_err(|e| format!("--step: {e}"))?,
            "--out" => out = Some(value()?),
            "--no-turbulence" => turbulence = false,
            _ => return Err(format!("unknown argument `{a}`")),
        }
    }
    let mut p = Params::with_profile(&profile);
    let mut s = default_turbulence();
    s.seed = seed;
    let plane = Plane {
        y: (s.grid.y.min, s.grid.y.node(s.grid.y.n - 1)),
        z: (s.grid.z.min, s.grid.z.node(s.grid.z.n - 1)),
        step,
    };
    p.turbulence = turbulence.then_some(s);
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/flow");
    let field = build_field(&p, Some(&data))?;
    let header = vec![
        format!(
            "OceanFlow field at t = {time} s on the y-z plane (x = 0), ground frame, m and m/s"
        ),
        format!(
            "profile = {profile}, origin_depth = {} m, turbulence = {turbulence}, seed = {seed}",
            p.origin_depth
        ),
    ];
    let csv = plane_csv(&field, time, &plane, &header)?;
    match out {
        Some(path) => std::fs::write(&path, csv).map_err(|e| format!("{path}: {e}")),
        None => {
            print!("{csv}");
            Ok(())
        }
    }
}
