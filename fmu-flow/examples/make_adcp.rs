//! Write the synthetic ADCP record `data/flow/adcp_synthetic_hatteras.csv`
//! (see `fmu_flow::adcp` for how it is made):
//! `cargo run -p fmu-flow --example make_adcp`.
fn main() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../data/flow")
        .join(fmu_flow::ADCP_FILE);
    if let Err(e) = std::fs::write(&path, fmu_flow::adcp::synthetic_csv()) {
        eprintln!("{}: {e}", path.display());
        std::process::exit(1);
    }
    println!("wrote {}", path.display());
}
