//! The SI units FMUs of this project may declare, with their FMI 2.0
//! `BaseUnit` exponents (kg, m, s, A, K, mol, cd, rad).

/// Unit names known to the layer.
pub const KNOWN: &[&str] = &[
    "1", "m", "s", "m/s", "m/s2", "rad", "rad/s", "rad/s2", "N", "N.m", "N/m", "N.s/m", "W", "kg",
    "kg.m2", "kg/m3", "Pa", "Hz", "m2", "m3", // curvature
    "1/m",
];

/// Exponents of (kg, m, s, A, K, mol, cd, rad) of a known unit.
pub fn base_units(unit: &str) -> Option<[i32; 8]> {
    Some(match unit {
        "1" => [0, 0, 0, 0, 0, 0, 0, 0],
        "m" => [0, 1, 0, 0, 0, 0, 0, 0],
        "s" => [0, 0, 1, 0, 0, 0, 0, 0],
        "m/s" => [0, 1, -1, 0, 0, 0, 0, 0],
        "m/s2" => [0, 1, -2, 0, 0, 0, 0, 0],
        "rad" => [0, 0, 0, 0, 0, 0, 0, 1],
        "rad/s" => [0, 0, -1, 0, 0, 0, 0, 1],
        "rad/s2" => [0, 0, -2, 0, 0, 0, 0, 1],
        "N" => [1, 1, -2, 0, 0, 0, 0, 0],
        "N.m" => [1, 2, -2, 0, 0, 0, 0, 0],
        "N/m" => [1, 0, -2, 0, 0, 0, 0, 0],
        "N.s/m" => [1, 0, -1, 0, 0, 0, 0, 0],
        "W" => [1, 2, -3, 0, 0, 0, 0, 0],
        "kg" => [1, 0, 0, 0, 0, 0, 0, 0],
        "kg.m2" => [1, 2, 0, 0, 0, 0, 0, 0],
        "kg/m3" => [1, -3, 0, 0, 0, 0, 0, 0],
        "Pa" => [1, -1, -2, 0, 0, 0, 0, 0],
        "Hz" => [0, 0, -1, 0, 0, 0, 0, 0],
        "m2" => [0, 2, 0, 0, 0, 0, 0, 0],
        "m3" => [0, 3, 0, 0, 0, 0, 0, 0],
        "1/m" => [0, -1, 0, 0, 0, 0, 0, 0],
        _ => return None,
    })
}

/// Names of the base units in `BaseUnit` attribute order.
pub const BASE_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

#[cfg(test)]
mod tests {
    #[test]
    fn every_known_unit_has_exponents() {
        for u in super::KNOWN {
            assert!(super::base_units(u).is_some(), "{u}");
        }
        assert!(super::base_units("furlong").is_none());
    }
}
