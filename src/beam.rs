//! Suspended beam by the linearised deflection theory in Galerkin sine modes
//! (eqs. (3)-(7), (35)-(39)), and its Newmark step.
//!
//! With u(x, t) = sum q_n(t) sin(n pi x / L) (eq. (35)) and the projection (2/L) int . sin dx,
//! the n-th generalised equation (eq. (36)) reads, per unit length and u positive upward,
//!
//! m q_n'' + c q_n' + s_n(t) q_n + C b_n sum_k b_k q_k = p_n(t) + (2 kappa / pi) b_n (d_xL - d_x0),
//!
//! with s_n = (n pi/L)^2 [(n pi/L)^2 EI + T + Delta T_s(t)], b_n = (1 - cos n pi) / n and the
//! cable coupling C = 2 alpha L / pi^2 (eq. (37), Pi_n = C b_n b.q). The coupling is rank one
//! and touches only the odd (symmetric) modes. The support-motion forcing (the kappa term)
//! enters with a plus sign: a tower separation tensions the cable and lifts the deck
//! (docs/INTERPRETATION.md).
//!
//! In a Newmark step the matrix of these equations is diagonal plus that rank-one term, so
//! `NewmarkBeam` solves them exactly by Sherman-Morrison in O(N).

use crate::cable::ParabolicCable;
use crate::dot_product::dot;
use crate::matrix_exponential::{exponential, Norm};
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

/// The towers' vertical displacements and rates at one time: the deck's ends follow them
/// (towers axially rigid), and the deck's quasi-static deflection is the straight line between
/// them (docs/INTERPRETATION.md, "Ground motion"); the sine modes carry the rest.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SupportMotion {
    /// Left tower: vertical displacement (m, upward) and its rate (m/s).
    pub left: (f64, f64),
    /// Right tower: vertical displacement (m, upward) and its rate (m/s).
    pub right: (f64, f64),
}

impl SupportMotion {
    /// Whether both towers are at zero and still: the deck's dynamic part is then its whole
    /// deflection, bit for bit.
    pub fn is_still(&self) -> bool {
        [self.left.0, self.left.1, self.right.0, self.right.1].iter().all(|x| *x == 0.0)
    }

    /// Whether every number is finite.
    pub fn is_finite(&self) -> bool {
        [self.left.0, self.left.1, self.right.0, self.right.1].iter().all(|x| x.is_finite())
    }

    /// The quasi-static height at x of a span `span` and its rate: the straight line between the
    /// ends on the span, the ground on its side off it (the approaches follow their tower) (m,
    /// m/s).
    pub fn line_at(&self, x: f64, span: f64) -> (f64, f64) {
        let s = (x / span).clamp(0.0, 1.0);
        let (left, right) = (self.left, self.right);
        (left.0 + s * (right.0 - left.0), left.1 + s * (right.1 - left.1))
    }

    /// The line's slope on the span, zero off it (1).
    pub fn slope_at(&self, x: f64, span: f64) -> f64 {
        if (0.0..=span).contains(&x) {
            (self.right.0 - self.left.0) / span
        } else {
            0.0
        }
    }
}

/// Modal model of the suspended (or plain) beam: eq. (6) in Galerkin sine modes, its small
/// kappa u'' int u term dropped as the paper does.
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

    /// Rank-one cable coupling constant C = 2 alpha L / pi^2 of Pi_n, eq. (37) (N/m^2).
    pub fn cable_coupling(&self) -> f64 {
        self.cable.as_ref().map_or(0.0, |c| 2.0 * c.alpha * self.span / (PI * PI))
    }

    /// Tension increment Delta T_s due to a tower separation (N), zero without cable.
    pub fn support_tension(&self, separation: f64) -> f64 {
        self.cable.as_ref().map_or(0.0, |c| c.support_tension(separation))
    }

    /// Factor of b_n in the support forcing of eq. (36), 2 kappa / pi (N/m^3).
    pub fn support_forcing(&self) -> f64 {
        self.cable.as_ref().map_or(0.0, |c| 2.0 * c.kappa / PI)
    }

    /// Diagonal modal stiffness s_n = (n pi/L)^2 [(n pi/L)^2 EI + T + Delta T_s] (N/m^2).
    pub fn modal_stiffness(&self, n: usize, delta_tension: f64) -> f64 {
        let k2 = self.wavenumbers[n] * self.wavenumbers[n];
        k2 * (k2 * self.bending_stiffness + self.dead_tension() + delta_tension)
    }

    /// Area under the deflection, int_0^L u dx = (L/pi) sum b_n q_n (m^2).
    pub fn deflection_area(&self, q: &[f64]) -> f64 {
        self.span / PI * dot(&self.cable_vector, q)
    }

    /// Cable tension increment Delta T (N), zero without cable.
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

    /// Sine coefficients of the quasi-static line of `support` and of its rate: the line
    /// v0 (1 - x/L) + vL x/L projected on the modes, P_n = 2 (v0 - (-1)^n vL) / (n pi): the
    /// participation of each mode in the support motion (4 / (n pi) for odd n and none for even
    /// n when both ends move alike).
    pub fn line_coefficients(&self, support: &SupportMotion, values: &mut [f64], rates: &mut [f64]) {
        for (n, (value, rate)) in values.iter_mut().zip(rates.iter_mut()).enumerate() {
            let weight = 2.0 / ((n + 1) as f64 * PI);
            let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
            *value = weight * (support.left.0 + sign * support.right.0);
            *rate = weight * (support.left.1 + sign * support.right.1);
        }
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

    /// Deflection u(x) = sum q_n sin(n pi x / L), eq. (35).
    pub fn evaluate(&self, q: &[f64], x: f64) -> f64 {
        let theta = x / self.span * PI;
        let (mut previous, mut current) = (0.0, libm::sin(theta));
        let twice_cos = 2.0 * libm::cos(theta);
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
    mode_shapes_of(libm::sincos(theta), wavenumbers, sines, slopes);
}

/// [`mode_shapes`] of the angle whose sine and cosine are `(s1, c1)`.
pub(crate) fn mode_shapes_of(
    (s1, c1): (f64, f64),
    wavenumbers: &[f64],
    sines: &mut [f64],
    slopes: &mut [f64],
) {
    let n = sines.len().min(slopes.len()).min(wavenumbers.len());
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

/// The exact step of each sine mode over a step of h (eqs. (36)-(37)): the mode's own
/// equation m q'' + c q' + s_n q = f(t), s_n its dead-load stiffness, integrated exactly for a
/// force f linear over the step (first-order hold), f the mass loads, the support forcing and
/// the cable and tension-change terms. Over the step,
///
/// q1 = Phi_qq q0 + Phi_qv v0 + G0_q f0 + G1_q f1,  v1 = Phi_vq q0 + Phi_vv v0 + G0_v f0 + G1_v f1,
///
/// from the exponential of the mode's equations augmented by f and its rate. Unlike Newmark's
/// rule the free vibration has no period error at any step, so that the deck's response in the
/// EN 1990 band (up to 30 Hz and more) converges at steps that resolve the loads, not the modes.
#[derive(Clone, Debug)]
pub(crate) struct ExactModes {
    /// Per mode: [Phi_qq, Phi_qv, G0_q, G1_q, Phi_vq, Phi_vv, G0_v, G1_v].
    coefficients: Vec<[f64; 8]>,
    /// Dead-load modal stiffness s_n(0) (N/m^2).
    stiffness: Vec<f64>,
    /// m (kg/m) and c (N s/m^2).
    mass: f64,
    damping: f64,
}

impl ExactModes {
    /// The coefficients of every mode of `beam` for the step h (s).
    pub(crate) fn new(beam: &SuspendedBeam, h: f64) -> Self {
        let (m, c) = (beam.mass_per_length, beam.damping);
        let stiffness: Vec<f64> = (0..beam.modes()).map(|n| beam.modal_stiffness(n, 0.0)).collect();
        let coefficients = stiffness
            .iter()
            .map(|&s| {
                // In the balanced variables x = (omega q, v, f / (m omega), (f1 - f0) / (m omega))
                // and the time tau = omega t: x1' = x2, x2' = x3 - 2 zeta x2 - x1, x3' = x4 /
                // (omega h), x4' = 0, over tau = omega h.
                let omega = (s / m).sqrt();
                let (zeta, wh) = (c / (2.0 * m * omega), omega * h);
                let generator = [
                    [0.0, wh, 0.0, 0.0],
                    [-wh, -2.0 * zeta * wh, wh, 0.0],
                    [0.0, 0.0, 0.0, 1.0],
                    [0.0, 0.0, 0.0, 0.0],
                ];
                let e = exponential(generator, Norm::LargestRowSum, 20);
                let (to_q, to_f) = (1.0 / omega, 1.0 / (m * omega));
                // q1 = (e00 omega q0 + e01 v0 + e02 f0 / (m omega) + e03 (f1 - f0) / (m omega)) / omega.
                [
                    e[0][0],
                    e[0][1] * to_q,
                    (e[0][2] - e[0][3]) * to_f * to_q,
                    e[0][3] * to_f * to_q,
                    e[1][0] * omega,
                    e[1][1],
                    (e[1][2] - e[1][3]) * to_f,
                    e[1][3] * to_f,
                ]
            })
            .collect();
        ExactModes { coefficients, stiffness, mass: m, damping: c }
    }

    /// The mode's force f0 = m a0 + c v0 + s_n q0 at the start and its free step: (q1, v1) for
    /// f1 = 0.
    #[inline]
    pub(crate) fn free_step(&self, n: usize, q0: f64, v0: f64, a0: f64) -> (f64, f64) {
        let k = &self.coefficients[n];
        let f0 = self.mass * a0 + self.damping * v0 + self.stiffness[n] * q0;
        (k[0] * q0 + k[1] * v0 + k[2] * f0, k[4] * q0 + k[5] * v0 + k[6] * f0)
    }

    /// The end-of-step force's weight G1_q in the displacement.
    #[inline]
    pub(crate) fn load_weight(&self, n: usize) -> f64 {
        self.coefficients[n][3]
    }

    /// Velocity and acceleration at the end of the step from its displacement q1 and free step.
    #[inline]
    pub(crate) fn correct(&self, n: usize, q1: f64, (q_free, v_free): (f64, f64)) -> (f64, f64) {
        let k = &self.coefficients[n];
        let f1 = (q1 - q_free) / k[3];
        let v1 = v_free + k[7] * f1;
        (v1, (f1 - self.damping * v1 - self.stiffness[n] * q1) / self.mass)
    }
}

/// The beam's equations of one Newmark step, (D + C b b^T) q = r with D diagonal, factored.
#[derive(Clone, Debug)]
pub(crate) struct NewmarkBeam {
    /// 1 / D_n.
    inverse: Vec<f64>,
    /// D^-1 b.
    cable_solve: Vec<f64>,
    /// 1 + C b.D^-1 b.
    denominator: f64,
}

impl NewmarkBeam {
    /// Room for `modes` modes.
    pub(crate) fn new(modes: usize) -> Self {
        NewmarkBeam { inverse: vec![0.0; modes], cable_solve: vec![0.0; modes], denominator: 1.0 }
    }

    /// Factors the step of h: D_n = m / (beta h^2) + c gamma / (beta h) + s_n(Delta T_s).
    pub(crate) fn factor(&mut self, beam: &SuspendedBeam, delta_tension: f64, h: f64, beta: f64, gamma: f64) {
        let mass_factor = beam.mass_per_length / (beta * h * h);
        let damping_factor = beam.damping * gamma / (beta * h);
        for (i, (inverse, cable_solve)) in self.inverse.iter_mut().zip(&mut self.cable_solve).enumerate() {
            let diagonal = mass_factor + damping_factor + beam.modal_stiffness(i, delta_tension);
            *inverse = 1.0 / diagonal;
            *cable_solve = *inverse * beam.cable_vector[i];
        }
        self.denominator = 1.0 + beam.cable_coupling() * dot(&beam.cable_vector, &self.cable_solve);
    }

    /// Factors the exact step: D_n = 1 / G1_n + (n pi / L)^2 Delta T_s, the tension change and
    /// the cable's rank-one term taken at the end of the step.
    pub(crate) fn factor_exact(&mut self, beam: &SuspendedBeam, delta_tension: f64, exact: &ExactModes) {
        for (i, (inverse, cable_solve)) in self.inverse.iter_mut().zip(&mut self.cable_solve).enumerate() {
            let k2 = beam.wavenumbers[i] * beam.wavenumbers[i];
            *inverse = 1.0 / (1.0 / exact.load_weight(i) + k2 * delta_tension);
            *cable_solve = *inverse * beam.cable_vector[i];
        }
        self.denominator = 1.0 + beam.cable_coupling() * dot(&beam.cable_vector, &self.cable_solve);
    }

    /// Right side of the exact step before the mass loads: the support forcing plus the free
    /// step's displacement over G1.
    pub(crate) fn right_side_exact(
        beam: &SuspendedBeam,
        separation: f64,
        exact: &ExactModes,
        q_free: &[f64],
        rhs: &mut [f64],
    ) {
        let support = beam.support_forcing() * separation;
        for (i, ((r, b), q)) in rhs.iter_mut().zip(&beam.cable_vector).zip(q_free).enumerate() {
            *r = support * b + q / exact.load_weight(i);
        }
    }

    /// Right side of the step's equations for the predictors, before the mass loads: the
    /// support forcing plus the inertia and damping of the predicted motion.
    pub(crate) fn right_side(
        beam: &SuspendedBeam,
        separation: f64,
        (h, beta, gamma): (f64, f64, f64),
        q_pred: &[f64],
        v_pred: &[f64],
        rhs: &mut [f64],
    ) {
        let support = beam.support_forcing() * separation;
        let (c, mass_factor) = (beam.damping, beam.mass_per_length / (beta * h * h));
        for (((r, b), q), v) in rhs.iter_mut().zip(&beam.cable_vector).zip(q_pred).zip(v_pred) {
            *r = support * b + mass_factor * q - c * (v - gamma * q / (beta * h));
        }
    }

    /// Solves the Newmark equations of eq. (36) for the modal displacements q, by
    /// Sherman-Morrison: q = D^-1 r - (C b.D^-1 r / (1 + C b.D^-1 b)) D^-1 b.
    pub(crate) fn solve(&self, beam: &SuspendedBeam, rhs: &[f64], q: &mut [f64]) {
        for ((q, r), inverse) in q.iter_mut().zip(rhs).zip(&self.inverse) {
            *q = r * inverse;
        }
        let correction = beam.cable_coupling() * dot(&beam.cable_vector, q) / self.denominator;
        for (q, cable_solve) in q.iter_mut().zip(&self.cable_solve) {
            *q -= correction * cable_solve;
        }
    }
}

/// sin(n theta) for n = 1..N from `(sin theta, cos theta)` by the Chebyshev recurrence: the
/// sines of [`mode_shapes`] without their slopes.
pub(crate) fn sine_harmonics((s1, c1): (f64, f64), sines: &mut [f64]) {
    let twice = 2.0 * c1;
    let (mut previous, mut current) = (0.0, s1);
    for s in sines.iter_mut() {
        *s = current;
        (previous, current) = (current, twice * current - previous);
    }
}

#[cfg(test)]
mod tests {
    /// One mode in free vibration and under a ramp, against the closed-form solution.
    #[test]
    fn the_exact_step_of_a_mode_is_exact() {
        let bridge = crate::Parameters::mg1().bridge;
        let h = 0.0025;
        for n in [0, 3, 15, 31] {
            let beam = super::SuspendedBeam::new(&crate::parameters::BridgeParameters {
                modes: 32,
                ..bridge.clone()
            });
            let exact = super::ExactModes::new(&beam, h);
            let (m, c, s) = (beam.mass_per_length, beam.damping, beam.modal_stiffness(n, 0.0));
            let omega = (s / m).sqrt();
            let zeta = c / (2.0 * m * omega);
            let wd = omega * (1.0 - zeta * zeta).sqrt();
            // Free vibration from q0 = 1 mm over 400 steps.
            let (mut q, mut v) = (1e-3, 0.0);
            let mut a = -s / m * q;
            for _ in 0..400 {
                let free = exact.free_step(n, q, v, a);
                let q1 = free.0;
                (v, a) = exact.correct(n, q1, free);
                q = q1;
            }
            let t = 400.0 * h;
            let expected =
                1e-3 * (-zeta * omega * t).exp() * ((wd * t).cos() + zeta * omega / wd * (wd * t).sin());
            assert!((q - expected).abs() < 1e-9 * 1e-3 + 1e-12, "mode {n}: {q} {expected}");
            // A force ramp f = t from rest: the step's response equals the Duhamel integral's.
            let free = exact.free_step(n, 0.0, 0.0, 0.0);
            let q1 = free.0 + exact.load_weight(n) * h;
            let sub = 20_000;
            let (mut x, mut xd) = (0.0f64, 0.0f64);
            let dt = h / sub as f64;
            for i in 0..sub {
                // Midpoint rule, fine enough to check the closed form.
                let f = (i as f64 + 0.5) * dt;
                let xdd = (f - c * xd - s * x) / m;
                xd += xdd * dt;
                x += xd * dt;
            }
            assert!((q1 - x).abs() < 1e-3 * x.abs() + 1e-18, "mode {n}: {q1} {x}");
        }
    }

    #[test]
    fn mode_shapes_are_sines_and_slopes() {
        for modes in [1, 3, 4, 7, 16, 257] {
            let wavenumbers: Vec<f64> = (1..=modes).map(|n| n as f64 * 0.1).collect();
            let (mut s, mut c, mut harmonics) = (vec![0.0; modes], vec![0.0; modes], vec![0.0; modes]);
            for theta in [0.0, 0.3, 1.7, 3.1] {
                super::mode_shapes(theta, &wavenumbers, &mut s, &mut c);
                super::sine_harmonics(libm::sincos(theta), &mut harmonics);
                for n in 0..modes {
                    let angle = (n + 1) as f64 * theta;
                    assert!((s[n] - angle.sin()).abs() < 1e-12 * (n + 1) as f64, "{modes} {theta} {n}");
                    assert!(
                        (harmonics[n] - angle.sin()).abs() < 1e-12 * (n + 1) as f64,
                        "{modes} {theta} {n}"
                    );
                    assert!(
                        (c[n] - wavenumbers[n] * angle.cos()).abs() < 1e-12 * (n + 1) as f64 * wavenumbers[n]
                    );
                }
            }
        }
    }
}
