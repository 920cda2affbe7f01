//! `atan2` for the angle of attack of every surface at every integrator
//! stage of the plant (8 per internal step) and the angles the plant
//! reports every communication step: the platform's libm spends
//! about 140 instructions on it (it rounds correctly, with a slow path),
//! this one about 40 and a division, at most a few units in the last place
//! off (test below against `f64::atan2`), far below anything the linear
//! table interpolation can resolve.
//!
//! The algorithm and coefficients are fdlibm's `s_atan.c` (Copyright (C)
//! 1993 by Sun Microsystems, Inc. "Developed at SunSoft, a Sun Microsystems,
//! Inc. business. Permission to use, copy, modify, and distribute this
//! software is freely granted, provided that this notice is preserved.").

// The coefficients are quoted with fdlibm's digits.
#![allow(clippy::excessive_precision)]

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// atan(0.5) and atan(1), split into a double and its remainder.
const ATAN_HI: [f64; 2] = [4.636_476_090_008_060_935_15e-1, FRAC_PI_4];
const ATAN_LO: [f64; 2] = [
    2.269_877_745_296_168_709_24e-17,
    3.061_616_997_868_383_017_93e-17,
];

/// Minimax coefficients of `(atan(x) - x) / x^3` in `x^2` on [0, 7/16].
const AT: [f64; 11] = [
    3.333_333_333_333_293_180_27e-1,
    -1.999_999_999_987_648_324_76e-1,
    1.428_571_427_250_346_637_11e-1,
    -1.111_111_040_546_235_578_80e-1,
    9.090_887_133_436_506_561_96e-2,
    -7.691_876_205_044_829_994_95e-2,
    6.661_073_137_387_531_206_69e-2,
    -5.833_570_133_790_573_486_45e-2,
    4.976_877_994_615_932_360_17e-2,
    -3.653_157_274_421_691_552_70e-2,
    1.628_582_011_536_578_236_23e-2,
];

/// `atan(t)` for `t` in [0, 1] (fdlibm's reduction to |x| <= 7/16).
#[inline]
fn atan_unit(t: f64) -> f64 {
    let (x, id) = if t < 0.4375 {
        (t, None)
    } else if t < 0.6875 {
        ((2.0 * t - 1.0) / (2.0 + t), Some(0))
    } else {
        ((t - 1.0) / (t + 1.0), Some(1))
    };
    let z = x * x;
    let w = z * z;
    // Odd and even coefficients as two independent Horner chains.
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    match id {
        None => x - x * (s1 + s2),
        Some(i) => ATAN_HI[i] - ((x * (s1 + s2) - ATAN_LO[i]) - x),
    }
}

/// `y.atan2(x)`, within a few ulp; the signed-zero and non-finite cases
/// are `f64::atan2`'s.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let (num, den) = if ay > ax { (ax, ay) } else { (ay, ax) };
    // Also false for NaN and for infinite den.
    if !(den > 0.0 && den < f64::INFINITY) {
        return y.atan2(x);
    }
    let mut a = atan_unit(num / den);
    if ay > ax {
        a = FRAC_PI_2 - a;
    }
    if x < 0.0 {
        a = PI - a;
    }
    a.copysign(y)
}

#[cfg(test)]
mod tests {
    /// Distance in units of the last place of `b`.
    fn ulps(a: f64, b: f64) -> f64 {
        let ulp = f64::EPSILON * b.abs().max(f64::MIN_POSITIVE);
        (a - b).abs() / ulp
    }

    #[test]
    fn matches_the_libm_atan2() {
        let mut worst: (f64, f64, f64) = (0.0, 0.0, 0.0);
        // Every direction on a fine circle and a spread of magnitudes.
        for k in 0..200_000 {
            let phi =
                -std::f64::consts::PI + (k as f64 + 0.37) * (std::f64::consts::TAU / 200_000.0);
            for r in [1e-300, 1e-6, 0.3, 1.0, 7.5, 1e5, 1e300] {
                let (y, x) = (r * phi.sin(), r * phi.cos());
                let e = ulps(super::atan2(y, x), y.atan2(x));
                if e > worst.0 {
                    worst = (e, y, x);
                }
            }
        }
        assert!(worst.0 <= 2.0, "{worst:?}");
        // Ratios near the reduction boundaries 7/16, 11/16 and 1.
        for t in [0.4375, 0.6875, 1.0] {
            for d in [-1e-15, 0.0, 1e-15] {
                let (y, x) = (t + d, 1.0);
                assert!(ulps(super::atan2(y, x), y.atan2(x)) <= 4.0, "{y}");
            }
        }
    }

    #[test]
    fn special_cases_are_those_of_libm() {
        let cases = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        for y in cases {
            for x in cases {
                let (a, b) = (super::atan2(y, x), y.atan2(x));
                let same = a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
                assert!(same || ulps(a, b) <= 4.0, "atan2({y}, {x}) = {a}, libm {b}");
            }
        }
    }
}
