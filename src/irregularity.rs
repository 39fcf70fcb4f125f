//! Guide-rail irregularity r(x) from the FRA class-6 PSD of section 6.
//!
//! S(omega) = A_v omega_c^2 / ((omega^2 + omega_r^2)(omega^2 + omega_c^2)), read as a one-sided
//! PSD in m^2/(rad/m): the variance of r is the integral of S over the generated band.
//! The profile is the spectral representation (Shinozuka)
//!
//! r(x) = sum_j a_j cos(omega_j x + phi_j),  a_j^2 / 2 = int of S over [omega_j -+ d_omega / 2],
//!
//! i.e. a_j = sqrt(2 S(omega_j) d_omega) with S averaged over the line's cell (exactly, in
//! closed form), so the variance equals the integral of S over the band even where S is steep.
//! omega_j = j d_omega covers the band 2 pi / max_wavelength <= omega <= 2 pi / min_wavelength
//! and phases phi_j uniform in [0, 2 pi) from a SplitMix64 stream seeded by `seed`, so a seed
//! always gives the same profile on every platform. d_omega = 2 pi / P makes the profile
//! periodic with period P >= 8 max_wavelength (at least 1000 m): it covers the whole line
//! (approach, bridge and beyond) without a seam. r and dr/dx are synthesised exactly on a
//! grid of spacing <= min_wavelength / 8 by FFT and interpolated by cubic Hermite polynomials.

use crate::parameters::TrackParameters;
use crate::splitmix64::SplitMix64;
use std::f64::consts::PI;

/// A generated, periodic rail profile.
#[derive(Clone, Debug, PartialEq)]
pub struct RailProfile {
    period: f64,
    spacing: f64,
    heights: Vec<f64>,
    slopes: Vec<f64>,
}

/// The PSD S(omega) of section 6 (m^2 per rad/m).
pub fn spectral_density(track: &TrackParameters, omega: f64) -> f64 {
    let (wr, wc) = (track.low_corner, track.high_corner);
    track.roughness * wc * wc / ((omega * omega + wr * wr) * (omega * omega + wc * wc))
}

/// Integral of S(omega) from `from` to `to` in closed form (m^2).
///
/// Partial fractions: S = A wc^2 / (wc^2 - wr^2) [1/(w^2 + wr^2) - 1/(w^2 + wc^2)]; each arctan
/// difference is taken as one arctan so that the tiny omega_r loses no digits.
pub fn band_power(track: &TrackParameters, from: f64, to: f64) -> f64 {
    let (wr, wc) = (track.low_corner, track.high_corner);
    let arctan_difference =
        |corner: f64| libm::atan((to - from) * corner / (corner * corner + from * to)) / corner;
    track.roughness * wc * wc / (wc * wc - wr * wr) * (arctan_difference(wr) - arctan_difference(wc))
}

impl RailProfile {
    /// Generates the profile of `track` (its `irregularity` switch is not consulted here).
    pub fn generate(track: &TrackParameters) -> Self {
        let period = (8.0 * track.max_wavelength).max(1000.0);
        let points = libm::ceil(period / (track.min_wavelength / 8.0)).max(2.0) as usize;
        let points = points.next_power_of_two();
        let spacing = period / points as f64;
        let step = 2.0 * PI / period;
        let (low, high) = (2.0 * PI / track.max_wavelength, 2.0 * PI / track.min_wavelength);
        let mut random = SplitMix64::new(track.seed);
        let mut heights = vec![(0.0, 0.0); points];
        let mut slopes = vec![(0.0, 0.0); points];
        for j in 1..points / 2 {
            let omega = j as f64 * step;
            // Draw every phase, in or out of band, so the band edges do not reshuffle phases.
            let phase = 2.0 * PI * random.next_unit();
            let (from, to) = ((omega - 0.5 * step).max(low), (omega + 0.5 * step).min(high));
            if from >= to {
                continue;
            }
            let amplitude = (2.0 * band_power(track, from, to)).sqrt();
            let (s, c) = libm::sincos(phase);
            heights[j] = (amplitude * c, amplitude * s);
            slopes[j] = (-omega * amplitude * s, omega * amplitude * c);
        }
        inverse_fft(&mut heights);
        inverse_fft(&mut slopes);
        RailProfile {
            period,
            spacing,
            heights: heights.into_iter().map(|z| z.0).collect(),
            slopes: slopes.into_iter().map(|z| z.0).collect(),
        }
    }

    /// A perfectly smooth rail (r = 0).
    pub fn smooth() -> Self {
        RailProfile { period: 1.0, spacing: 1.0, heights: vec![0.0], slopes: vec![0.0] }
    }

    /// Period P of the profile (m).
    pub fn period(&self) -> f64 {
        self.period
    }

    /// Height r(x) and slope dr/dx at x (m, -).
    pub fn at(&self, x: f64) -> (f64, f64) {
        let n = self.heights.len();
        if n == 1 {
            return (self.heights[0], self.slopes[0]);
        }
        let s = rem_euclid(x, self.period) / self.spacing;
        let i = (libm::floor(s) as usize).min(n - 1);
        let t = s - i as f64;
        let j = (i + 1) % n;
        let (r0, r1) = (self.heights[i], self.heights[j]);
        let (m0, m1) = (self.slopes[i] * self.spacing, self.slopes[j] * self.spacing);
        let (t2, t3) = (t * t, t * t * t);
        let height = (2.0 * t3 - 3.0 * t2 + 1.0) * r0
            + (t3 - 2.0 * t2 + t) * m0
            + (-2.0 * t3 + 3.0 * t2) * r1
            + (t3 - t2) * m1;
        let slope = ((6.0 * t2 - 6.0 * t) * r0
            + (3.0 * t2 - 4.0 * t + 1.0) * m0
            + (-6.0 * t2 + 6.0 * t) * r1
            + (3.0 * t2 - 2.0 * t) * m1)
            / self.spacing;
        (height, slope)
    }
}

/// In-place unnormalised inverse DFT, x_m = sum_j X_j exp(+2 pi i j m / n), n a power of two.
fn inverse_fft(data: &mut [(f64, f64)]) {
    let n = data.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            data.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let angle = 2.0 * PI / len as f64;
        for start in (0..n).step_by(len) {
            for k in 0..len / 2 {
                let (s, c) = libm::sincos(angle * k as f64);
                let (a, b) = (data[start + k], data[start + k + len / 2]);
                let t = (b.0 * c - b.1 * s, b.0 * s + b.1 * c);
                data[start + k] = (a.0 + t.0, a.1 + t.1);
                data[start + k + len / 2] = (a.0 - t.0, a.1 - t.1);
            }
        }
        len <<= 1;
    }
}

/// `x.rem_euclid(period)` with the `libm` crate's fmod in place of the platform's (what `%` calls).
fn rem_euclid(x: f64, period: f64) -> f64 {
    let r = libm::fmod(x, period);
    if r < 0.0 {
        r + period.abs()
    } else {
        r
    }
}
