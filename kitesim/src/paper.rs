//! The paper's Table 2 as data: `kitesim/data/table2_paper.csv` (its
//! header says where each number comes from), embedded in the binary.

use serde::Deserialize;
use std::sync::OnceLock;

/// One row of the paper's Table 2.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct PaperCase {
    /// The simulation set: `msr`, `const-msr`, `adcp`, `const-adcp`.
    pub case: String,
    /// Average tether length setpoint, m.
    pub tether_m: u32,
    /// The scenario file that runs the case.
    pub scenario: String,
    /// Mean flow speed at the kite's centre of mass, m/s.
    pub flow_mps: f64,
    /// Mean power output, kW.
    pub power_kw: f64,
}

const TABLE2: &str = include_str!("../data/table2_paper.csv");

fn parse(text: &str) -> Result<Vec<PaperCase>, String> {
    csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_reader(text.as_bytes())
        .deserialize()
        .collect::<Result<_, _>>()
        .map_err(|e| format!("kitesim/data/table2_paper.csv: {e}"))
}

/// The eight cases of Table 2, in the paper's order.
pub fn table2() -> &'static [PaperCase] {
    static CASES: OnceLock<Vec<PaperCase>> = OnceLock::new();
    // The file is part of the binary and read by a test: it parses.
    CASES.get_or_init(|| parse(TABLE2).unwrap_or_else(|e| panic!("{e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_the_papers() {
        let t = parse(TABLE2).unwrap();
        assert_eq!(t.len(), 8);
        assert_eq!(
            t[1],
            PaperCase {
                case: "msr".into(),
                tether_m: 125,
                scenario: "msr-125".into(),
                flow_mps: 1.43,
                power_kw: 23.9,
            }
        );
        let total: f64 = t.iter().map(|c| c.power_kw).sum();
        assert!((total - 161.7).abs() < 1e-9, "{total}");
    }
}
