//! Range checks for `#[var(check = ..)]`. The layer has refused NaN and
//! infinite Reals at fmi2SetReal already, so a check says only what the
//! model needs beyond that (and catches a NaN start value of its own).

/// `x > 0`.
pub fn positive(x: f64) -> Result<(), String> {
    match x > 0.0 {
        true => Ok(()),
        false => Err("must be > 0".into()),
    }
}

/// `x >= 0`.
pub fn non_negative(x: f64) -> Result<(), String> {
    match x >= 0.0 {
        true => Ok(()),
        false => Err("must be >= 0".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_and_the_wrong_sign_are_refused() {
        assert!(positive(1e-300).is_ok() && non_negative(0.0).is_ok());
        for x in [0.0, -1.0, f64::NAN] {
            assert_eq!(positive(x).unwrap_err(), "must be > 0");
        }
        for x in [-1e-300, f64::NAN] {
            assert_eq!(non_negative(x).unwrap_err(), "must be >= 0");
        }
    }
}
