//! Mean and 95 % confidence interval of a sample: Student's t-interval,
//! mean +- t(0.975, n-1) s / sqrt(n), s the sample standard deviation.
//! It assumes the runs' values are independent draws of a roughly normal
//! quantity (seeds of the turbulence: independent phases).

/// t(0.975, df) for df = 1..30 (two-sided 95 %), to 4 decimals.
const T975: [f64; 30] = [
    12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281, 2.2010,
    2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860, 2.0796, 2.0739, 2.0687,
    2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423,
];

/// The 0.975 quantile of Student's t with `df` degrees of freedom: the
/// table up to 30, then the Cornish-Fisher expansion about the normal
/// quantile (Abramowitz & Stegun 26.7.5), within 1e-4 there.
pub fn t975(df: usize) -> f64 {
    if df == 0 {
        return f64::NAN;
    }
    if df <= T975.len() {
        return T975[df - 1];
    }
    let z: f64 = 1.959_963_984_540_054;
    let n = df as f64;
    let g1 = (z.powi(3) + z) / 4.0;
    let g2 = (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / 96.0;
    let g3 = (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z) / 384.0;
    z + g1 / n + g2 / (n * n) + g3 / (n * n * n)
}

/// Mean and 95 % t-interval of a sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    pub n: usize,
    pub mean: f64,
    /// The interval (equal to the mean for one value).
    pub low: f64,
    pub high: f64,
}

/// The mean and 95 % interval of the finite values; None if there are
/// none.
pub fn interval(values: &[f64]) -> Option<Interval> {
    let v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    let n = v.len();
    if n == 0 {
        return None;
    }
    let mean = v.iter().sum::<f64>() / n as f64;
    if n == 1 {
        return Some(Interval {
            n,
            mean,
            low: mean,
            high: mean,
        });
    }
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    let half = t975(n - 1) * (var / n as f64).sqrt();
    Some(Interval {
        n,
        mean,
        low: mean - half,
        high: mean + half,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_expansion_continues_the_table() {
        // t(0.975, 30) = 2.0423, t(0.975, 40) = 2.0211, t(0.975, 120) = 1.9799.
        let expansion = |df: f64| {
            let z: f64 = 1.959_963_984_540_054;
            z + (z.powi(3) + z) / 4.0 / df
                + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / 96.0 / df / df
                + (3.0 * z.powi(7) + 19.0 * z.powi(5) + 17.0 * z.powi(3) - 15.0 * z)
                    / 384.0
                    / df.powi(3)
        };
        assert!(
            (expansion(30.0) - 2.0423).abs() < 2e-4,
            "{}",
            expansion(30.0)
        );
        assert!((t975(40) - 2.0211).abs() < 1e-4, "{}", t975(40));
        assert!((t975(120) - 1.9799).abs() < 1e-4, "{}", t975(120));
    }

    #[test]
    fn interval_of_a_known_sample() {
        // 1..=4: mean 2.5, s = 1.2910, s/sqrt(4) = 0.6455, t(3) = 3.1824.
        let i = interval(&[1.0, 2.0, f64::NAN, 3.0, 4.0]).unwrap();
        assert_eq!((i.n, i.mean), (4, 2.5));
        assert!((i.high - (2.5 + 3.1824 * 0.645_497)).abs() < 1e-5, "{i:?}");
        assert_eq!(interval(&[7.0]).unwrap().low, 7.0);
        assert_eq!(interval(&[f64::NAN]), None);
    }
}
