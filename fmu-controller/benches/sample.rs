//! Cost of one communication step of the controller FMU through the FMI
//! layer: the committed sample and the preview of the held commands (each
//! all four levels, spooling and allocation).
//!
//! cargo bench -p fmu-controller

use criterion::{criterion_group, criterion_main, Criterion};
use fmi_export::local::Local;
use fmu_controller::controller::Inputs;
use fmu_controller::path::Lemniscate;
use fmu_controller::KiteController;
use kite_vehicle::Vector3;
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap()
}

/// A kite on the default path at s = 0.1, flying along it at 8 m/s.
fn on_path() -> Inputs {
    let shape = Lemniscate {
        a: 0.8,
        b: 1.6,
        mean_elevation: 0.3,
        mean_azimuth: 0.0,
    };
    let x = shape.point(0.1, 125.0);
    let t = shape.tangent(0.1, 125.0).normalize();
    let (z, xa) = (x.normalize(), -t);
    let y = z.cross(&xa);
    Inputs {
        position: x,
        velocity: 8.0 * t,
        euler: [y.z.atan2(z.z), (-xa.z).asin(), xa.y.atan2(xa.x)],
        rates: Vector3::zeros(),
        beta: 0.01,
        flow: Vector3::new(1.43, 0.0, 0.0),
        tether_length: 125.0,
    }
}

fn bench(c: &mut Criterion) {
    let mut local = Local::<KiteController>::new("bench", Some(&root().join("data/kite")));
    local.init(0.0).unwrap();
    let names = [
        "kite.x",
        "kite.y",
        "kite.z",
        "kite.vx",
        "kite.vy",
        "kite.vz",
        "kite.flow_u",
    ];
    let i = on_path();
    let vals = [
        i.position.x,
        i.position.y,
        i.position.z,
        i.velocity.x,
        i.velocity.y,
        i.velocity.z,
        1.43,
    ];
    let vrs: Vec<u32> = names
        .iter()
        .map(|n| local.vr(n, fmi_export::Kind::Real).unwrap())
        .collect();
    local.set_reals(&vrs, &vals).unwrap();
    let mut t = 0.0;
    c.bench_function("fmi2DoStep (10 ms)", |b| {
        b.iter(|| {
            local.step(t, 0.01).unwrap();
            t += 0.01;
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
