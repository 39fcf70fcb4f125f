//! Suspended beam by the linearised deflection theory in Galerkin sine modes (eqs 3-7, 35-39).
//!
//! With u(x, t) = sum q_n(t) sin(n pi x / L) (eq. 35) and the projection (2/L) int . sin dx,
//! the n-th generalised equation (eq. 36) reads, per unit length and u positive upward,
//!
//! m q_n'' + c q_n' + s_n(t) q_n + C b_n sum_k b_k q_k = p_n(t) + (2 kappa / pi) b_n (d_xL - d_x0),
//!
//! with s_n = (n pi/L)^2 [(n pi/L)^2 EI + T + Delta T_s(t)], b_n = (1 - cos n pi) / n and the
//! cable coupling C = 2 alpha L / pi^2 (eq. 37, Pi_n = C b_n b.q). The coupling is rank one and
//! touches only the odd (symmetric) modes. The support-motion forcing (the kappa term) enters
//! with a plus sign: a tower separation tensions the cable and lifts the deck (INTERPRETATION.md).

use crate::cable::ParabolicCable;
use crate::parameters::BridgeParameters;
use nalgebra::{DMatrix, SymmetricEigen};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Symmetry of a mode shape about mid-span.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModeType {
    /// Symmetric about mid-span (odd sine terms only).
    Symmetric,
    /// Antisymmetric about mid-span (even sine terms only).
    Antisymmetric,
}

/// One natural mode of the coupled modal system.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NaturalMode {
    /// Natural frequency (Hz).
    pub frequency: f64,
    /// Symmetry of the mode shape.
    pub mode_type: ModeType,
}

/// Modal description of the suspended (or plain) beam.
#[derive(Clone, Debug, PartialEq)]
pub struct SuspendedBeam {
    /// Span L (m).
    pub span: f64,
    /// Mass per length m (kg/m).
    pub mass_per_length: f64,
    /// Damping per length c (N s/m^2).
    pub damping: f64,
    /// Flexural rigidity EI (N m^2).
    pub bending_stiffness: f64,
    /// The cable, or None for a plain simply supported beam.
    pub cable: Option<ParabolicCable>,
    /// Wavenumbers n pi / L (1/m).
    pub wavenumbers: Vec<f64>,
    /// b_n = (1 - cos n pi) / n: 2/n for odd n, 0 for even n.
    pub cable_vector: Vec<f64>,
}

impl SuspendedBeam {
    /// Builds the modal model with `bridge.modes` sine modes.
    pub fn new(bridge: &BridgeParameters) -> Self {
        let wavenumbers = (1..=bridge.modes).map(|n| n as f64 * PI / bridge.span).collect();
        let cable_vector =
            (1..=bridge.modes).map(|n| if n % 2 == 1 { 2.0 / n as f64 } else { 0.0 }).collect();
        SuspendedBeam {
            span: bridge.span,
            mass_per_length: bridge.mass_per_length,
            damping: bridge.damping,
            bending_stiffness: bridge.bending_stiffness,
            cable: bridge.cable.then(|| ParabolicCable::new(bridge)),
            wavenumbers,
            cable_vector,
        }
    }

    /// Number of modes N.
    pub fn modes(&self) -> usize {
        self.wavenumbers.len()
    }

    /// Dead-load cable tension T (N), zero without cable.
    pub fn dead_tension(&self) -> f64 {
        self.cable.as_ref().map_or(0.0, |c| c.tension)
    }

    /// Rank-one cable coupling constant C = 2 alpha L / pi^2 (N/m^2), eq. 37.
    pub fn cable_coupling(&self) -> f64 {
        self.cable.as_ref().map_or(0.0, |c| 2.0 * c.alpha * self.span / (PI * PI))
    }

    /// Tension increment Delta T_s due to a tower separation (N), eq. 7.
    pub fn support_tension(&self, separation: f64) -> f64 {
        self.cable.as_ref().map_or(0.0, |c| c.support_tension(separation))
    }

    /// Factor of b_n in the support forcing, 2 kappa / pi (N/m^3), eq. 36.
    pub fn support_forcing(&self) -> f64 {
        self.cable.as_ref().map_or(0.0, |c| 2.0 * c.kappa / PI)
    }

    /// Diagonal modal stiffness s_n for a support tension increment `delta_tension` (N/m^2).
    pub fn modal_stiffness(&self, n: usize, delta_tension: f64) -> f64 {
        let k2 = self.wavenumbers[n] * self.wavenumbers[n];
        k2 * (k2 * self.bending_stiffness + self.dead_tension() + delta_tension)
    }

    /// Area under the deflection, int_0^L u dx = (L/pi) sum b_n q_n (m^2).
    pub fn deflection_area(&self, q: &[f64]) -> f64 {
        self.span / PI * dot(&self.cable_vector, q)
    }

    /// Cable tension increment Delta T of eq. 5 (N), zero without cable.
    pub fn tension_increment(&self, separation: f64, q: &[f64]) -> f64 {
        self.cable.as_ref().map_or(0.0, |c| c.tension_increment(separation, self.deflection_area(q)))
    }

    /// Full modal stiffness matrix (diagonal plus rank-one cable term), N/m^2.
    pub fn stiffness_matrix(&self) -> DMatrix<f64> {
        let n = self.modes();
        let coupling = self.cable_coupling();
        DMatrix::from_fn(n, n, |i, j| {
            let diagonal = if i == j { self.modal_stiffness(i, 0.0) } else { 0.0 };
            diagonal + coupling * self.cable_vector[i] * self.cable_vector[j]
        })
    }

    /// Natural modes of the undamped coupled system, ascending in frequency.
    pub fn natural_modes(&self) -> Vec<NaturalMode> {
        let eigen = SymmetricEigen::new(self.stiffness_matrix() / self.mass_per_length);
        let mut modes: Vec<NaturalMode> = (0..self.modes())
            .map(|i| {
                let shape = eigen.eigenvectors.column(i);
                // Odd sine terms (index 0, 2, ...) are symmetric about mid-span.
                let symmetric: f64 = shape.iter().step_by(2).map(|a| a * a).sum();
                let mode_type = if symmetric > 0.5 { ModeType::Symmetric } else { ModeType::Antisymmetric };
                NaturalMode { frequency: eigen.eigenvalues[i].max(0.0).sqrt() / (2.0 * PI), mode_type }
            })
            .collect();
        modes.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
        modes
    }

    /// Resonant speeds v_i = f_i d of the natural modes for a load spacing d (m/s), ascending.
    pub fn resonant_speeds(&self, spacing: f64) -> Vec<f64> {
        self.natural_modes().iter().map(|m| m.frequency * spacing).collect()
    }

    /// Fills `sines[n] = sin((n+1) pi x / L)` and `slopes[n]` = its x-derivative.
    pub fn mode_shapes(&self, x: f64, sines: &mut [f64], slopes: &mut [f64]) {
        mode_shapes(x / self.span * PI, &self.wavenumbers, sines, slopes);
    }

    /// Deflection sum q_n sin(n pi x / L) at x.
    pub fn evaluate(&self, q: &[f64], x: f64) -> f64 {
        let theta = x / self.span * PI;
        let (mut previous, mut current) = (0.0, theta.sin());
        let twice_cos = 2.0 * theta.cos();
        let mut sum = 0.0;
        for &qn in q {
            sum += qn * current;
            (previous, current) = (current, twice_cos * current - previous);
        }
        sum
    }
}

/// sin(n theta) and (n pi / L) cos(n theta) for n = 1..N by the Chebyshev recurrence.
///
/// One sine and one cosine per call instead of 2N: this is the inner loop of every step. The
/// recurrence runs as four interleaved chains of step 4 theta, x_(n+4) = 2 cos(4 theta) x_n -
/// x_(n-4), so that the four lanes are independent and the loop vectorises.
pub(crate) fn mode_shapes(theta: f64, wavenumbers: &[f64], sines: &mut [f64], slopes: &mut [f64]) {
    let n = sines.len().min(slopes.len()).min(wavenumbers.len());
    let (s1, c1) = theta.sin_cos();
    let (mut s, mut c) = ([0.0, s1, 0.0, 0.0, 0.0], [1.0, c1, 0.0, 0.0, 0.0]);
    for m in 2..=4 {
        s[m] = 2.0 * c1 * s[m - 1] - s[m - 2];
        c[m] = 2.0 * c1 * c[m - 1] - c[m - 2];
    }
    let twice = 2.0 * c[4];
    // Lane j holds n = j + 1 (current) and n = j - 3 (previous): sin(-x) = -sin x, cos(-x) = cos x.
    let (mut sine, mut sine_prev) = ([s[1], s[2], s[3], s[4]], [-s[3], -s[2], -s[1], -s[0]]);
    let (mut cosine, mut cosine_prev) = ([c[1], c[2], c[3], c[4]], [c[3], c[2], c[1], c[0]]);
    let blocks = n / 4 * 4;
    for ((out_s, out_c), k) in sines[..blocks]
        .chunks_exact_mut(4)
        .zip(slopes[..blocks].chunks_exact_mut(4))
        .zip(wavenumbers[..blocks].chunks_exact(4))
    {
        for i in 0..4 {
            out_s[i] = sine[i];
            out_c[i] = k[i] * cosine[i];
            let next_s = twice * sine[i] - sine_prev[i];
            let next_c = twice * cosine[i] - cosine_prev[i];
            (sine_prev[i], sine[i]) = (sine[i], next_s);
            (cosine_prev[i], cosine[i]) = (cosine[i], next_c);
        }
    }
    for i in blocks..n {
        sines[i] = sine[i - blocks];
        slopes[i] = wavenumbers[i] * cosine[i - blocks];
    }
}

/// The two dot products a.x and b.x in one pass over x (four partial sums each, for SIMD).
pub(crate) fn dot_pair(a: &[f64], b: &[f64], x: &[f64]) -> (f64, f64) {
    let n = a.len().min(b.len()).min(x.len());
    let (a, b, x) = (&a[..n], &b[..n], &x[..n]);
    let (mut pa, mut pb) = ([0.0; 4], [0.0; 4]);
    let blocks = n / 4 * 4;
    for ((ca, cb), cx) in
        a[..blocks].chunks_exact(4).zip(b[..blocks].chunks_exact(4)).zip(x[..blocks].chunks_exact(4))
    {
        for i in 0..4 {
            pa[i] += ca[i] * cx[i];
            pb[i] += cb[i] * cx[i];
        }
    }
    let (mut ta, mut tb) = (0.0, 0.0);
    for i in blocks..n {
        ta += a[i] * x[i];
        tb += b[i] * x[i];
    }
    ((pa[0] + pa[1]) + (pa[2] + pa[3]) + ta, (pb[0] + pb[1]) + (pb[2] + pb[3]) + tb)
}

/// One pass over a mass's mode shapes `s`: returns (s.a, s.b) and subtracts `load` s from `rhs`.
pub(crate) fn project_and_load(s: &[f64], a: &[f64], b: &[f64], rhs: &mut [f64], load: f64) -> (f64, f64) {
    let n = s.len().min(a.len()).min(b.len()).min(rhs.len());
    let (mut pa, mut pb) = ([0.0; 4], [0.0; 4]);
    let blocks = n / 4 * 4;
    for (((cs, ca), cb), cr) in s[..blocks]
        .chunks_exact(4)
        .zip(a[..blocks].chunks_exact(4))
        .zip(b[..blocks].chunks_exact(4))
        .zip(rhs[..blocks].chunks_exact_mut(4))
    {
        for i in 0..4 {
            pa[i] += cs[i] * ca[i];
            pb[i] += cs[i] * cb[i];
            cr[i] -= load * cs[i];
        }
    }
    let (mut ta, mut tb) = (0.0, 0.0);
    for i in blocks..n {
        ta += s[i] * a[i];
        tb += s[i] * b[i];
        rhs[i] -= load * s[i];
    }
    ((pa[0] + pa[1]) + (pa[2] + pa[3]) + ta, (pb[0] + pb[1]) + (pb[2] + pb[3]) + tb)
}

/// Dot product of two equal-length slices.
///
/// Four independent partial sums let the compiler use SIMD: a plain fold is one dependent
/// chain of additions. This is the inner loop of the coupling (mass x mode products).
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut partial = [0.0; 4];
    let (a_blocks, b_blocks) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = a_blocks.remainder().iter().zip(b_blocks.remainder()).map(|(x, y)| x * y).sum();
    for (x, y) in a_blocks.zip(b_blocks) {
        for i in 0..4 {
            partial[i] += x[i] * y[i];
        }
    }
    (partial[0] + partial[1]) + (partial[2] + partial[3]) + tail
}

#[cfg(test)]
mod tests {
    #[test]
    fn mode_shapes_are_sines_and_slopes() {
        for modes in [1, 3, 4, 7, 16, 257] {
            let wavenumbers: Vec<f64> = (1..=modes).map(|n| n as f64 * 0.1).collect();
            let (mut s, mut c) = (vec![0.0; modes], vec![0.0; modes]);
            for theta in [0.0, 0.3, 1.7, 3.1] {
                super::mode_shapes(theta, &wavenumbers, &mut s, &mut c);
                for n in 0..modes {
                    let angle = (n + 1) as f64 * theta;
                    assert!((s[n] - angle.sin()).abs() < 1e-12 * (n + 1) as f64, "{modes} {theta} {n}");
                    assert!(
                        (c[n] - wavenumbers[n] * angle.cos()).abs() < 1e-12 * (n + 1) as f64 * wavenumbers[n]
                    );
                }
            }
        }
    }
}
