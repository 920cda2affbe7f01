//! The turbulence spectrum of the paper's eq. 3-8.
//!
//! Each velocity component m (u along x, v along y, w along z) has the
//! one-sided power spectral density (eq. 4)
//!
//! `G_m(f) = A_m f^(-5/3)` on `[f_min, f_max]`, zero outside,
//!
//! with `A_m` chosen so that the variance over the band is `sigma_m^2`:
//!
//! `sigma_m^2 = integral A_m f^(-5/3) df = (3/2) A_m (f_min^(-2/3) - f_max^(-2/3))`,
//!
//! hence `A_m = 2 sigma_m^2 / (3 (f_min^(-2/3) - f_max^(-2/3)))`.
//!
//! **Eq. 5 as printed has a typo**: its bracket reads
//! `f_min^(-5/3) - f_max^(-5/3)`, the exponent of the PSD itself; the
//! antiderivative of `f^(-5/3)` is `-(3/2) f^(-2/3)`, so the exponent must be
//! 2/3 (with 5/3 the variance of the band would not be `sigma_m^2`: for
//! 0.1-1 Hz it would be 12.5 times too small). The `U^2 T_m^2` of eq. 5 is
//! `sigma_m^2` by eq. 7.
//!
//! Eq. 8 as printed reads `sigma_u = T_u / sqrt(1 + P^2 + Q^2)`; a standard
//! deviation needs the mean speed, so it is read as
//! `sigma_u = T U / sqrt(1 + P^2 + Q^2)`, `sigma_v = P sigma_u`,
//! `sigma_w = Q sigma_u`, with T (`turbulence.intensity`) the intensity of the
//! whole fluctuation: `sqrt(sigma_u^2 + sigma_v^2 + sigma_w^2) = T U`.
//!
//! The band is discretised into N equal bins of width `df = (f_max - f_min) / N`
//! with one spectral line at each bin's midpoint (the authors' 4-bin setting
//! is N = 4 over 0.1-1 Hz: 0.2125, 0.4375, 0.6625, 0.8875 Hz). Line k carries
//! the variance `G(f_k) df` (the paper's `s^m(f) = G^m(f) df`).

use serde::{Deserialize, Serialize};

/// The discretised band.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Band {
    pub f_min: f64,
    pub f_max: f64,
    pub n: usize,
}

impl Band {
    /// Check the band's parameters.
    pub fn new(f_min: f64, f_max: f64, n: usize) -> Result<Self, String> {
        if !(f_min > 0.0 && f_max > f_min && f_max.is_finite()) {
            return Err(format!(
                "turbulence.f_min = {f_min} Hz and turbulence.f_max = {f_max} Hz: need 0 < f_min < f_max"
            ));
        }
        if n == 0 {
            return Err("turbulence.n_frequencies must be at least 1".into());
        }
        Ok(Band { f_min, f_max, n })
    }

    /// Bin width `df`.
    pub fn df(&self) -> f64 {
        (self.f_max - self.f_min) / self.n as f64
    }

    /// Line frequencies: the bin midpoints `f_min + (k + 1/2) df`, k = 0..N.
    pub fn frequencies(&self) -> Vec<f64> {
        let df = self.df();
        (0..self.n)
            .map(|k| self.f_min + (k as f64 + 0.5) * df)
            .collect()
    }

    /// `A` of eq. 5 (corrected) for the variance `sigma2` over the band.
    pub fn amplitude_constant(&self, sigma2: f64) -> f64 {
        let two_thirds = 2.0 / 3.0;
        2.0 * sigma2
            / (3.0 * (libm::pow(self.f_min, -two_thirds) - libm::pow(self.f_max, -two_thirds)))
    }

    /// One-sided PSD `G(f) = A f^(-5/3)` of eq. 4 for the band variance `sigma2`.
    pub fn psd(&self, f: f64, sigma2: f64) -> f64 {
        if f < self.f_min || f > self.f_max {
            return 0.0;
        }
        self.amplitude_constant(sigma2) * libm::pow(f, -5.0 / 3.0)
    }

    /// Variance of each line, `G(f_k) df`, for unit band variance.
    pub fn line_variances(&self) -> Vec<f64> {
        let df = self.df();
        self.frequencies()
            .iter()
            .map(|&f| self.psd(f, 1.0) * df)
            .collect()
    }
}

/// Standard deviations of u, v, w per unit mean speed (eq. 7-8, as read above).
pub fn sigma_per_speed(intensity: f64, p: f64, q: f64) -> [f64; 3] {
    let su = intensity / (1.0 + p * p + q * q).sqrt();
    [su, p * su, q * su]
}
