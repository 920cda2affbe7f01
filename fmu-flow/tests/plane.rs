//! The Fig. 3 CSV of one instant on the y-z plane.
use fmu_flow::plane::{plane_csv, Plane};
use fmu_flow::{build_field, default_turbulence, Params};

#[test]
fn plane_csv_samples_the_field_row_by_row() {
    let mut p = Params::with_profile("constant");
    p.turbulence = Some(default_turbulence());
    let field = build_field(&p, None).unwrap();
    let plane = Plane {
        y: (-10.0, 10.0),
        z: (20.0, 30.0),
        step: 5.0,
    };
    let csv = plane_csv(&field, 3.0, &plane, &["test".into()]).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows[0], "# test");
    assert_eq!(rows[1], "y_m,z_m,u_mps,v_mps,w_mps");
    assert_eq!(rows.len(), 2 + 5 * 3);
    assert!(
        rows[2].starts_with("-10,20,") && rows[16].starts_with("10,30,"),
        "{csv}"
    );
    // Each row is the field at that point (to the 6 decimals written).
    let mut scratch = fmu_flow::field::Scratch::default();
    let mut v = [[0.0; 3]];
    field
        .evaluate(3.0, &[[0.0, 5.0, 25.0]], &mut v, &mut scratch)
        .unwrap();
    let row: Vec<f64> = rows[2 + 5 + 3]
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(&row[..2], &[5.0, 25.0]);
    for c in 0..3 {
        assert!((row[2 + c] - v[0][c]).abs() <= 5e-7, "{row:?} {v:?}");
    }
    assert!(plane_csv(&field, 0.0, &Plane { step: 0.0, ..plane }, &[]).is_err());
}
