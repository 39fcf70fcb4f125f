//! Hybrid controller: LQR gains (eqs 11-20) and the constraint rule base (eqs 26-34).
//!
//! # The rule base as this project reads it (INTERPRETATION.md, "Controller")
//! The Lagrange multipliers of eqs 29-33 are realised as one constraint force F_c on the
//! mass (its reaction on the beam), f_k = g_k + F_c. Inside each Newmark step the mass
//! acceleration is what F_c controls directly, so each rule is an interval for the
//! end-of-step acceleration a = y''(t + dt):
//! - comfort (rules 3, 4): |a| <= a_max;
//! - safety (rules 2, 4): the gap stays in [h0 - dh, h0 + dh] and, while it moves toward an
//!   edge, can still be stopped there with a relative deceleration no larger than
//!   `gap_braking_acceleration`. This "braking" form starts the gap constraint before the
//!   edge is reached, so the edge is met with zero gap rate: there is no impulsive force
//!   from a hard clamp. Only when even that is impossible (a state that cannot be stopped in
//!   the band) does the rule fall back to clamping the gap itself at the edge (eq. 33b).
//!
//! The chosen acceleration is clamp(clamp(a_free, comfort), safety): rule 1 when a_free is
//! inside both, rule 3 when only comfort binds, rule 2 when safety binds within the comfort
//! limit and rule 4 when safety forces |a| > a_max. While safety binds, the mass moves with
//! constant acceleration over the step (`simulation::correct_mass` says why), and the safety
//! interval bounds that acceleration. Rule 4 cannot hold both targets (one degree of
//! freedom); safety wins and the step is counted as an acceleration exceedance.
//! The PID state is never clamped, so there is no integrator to wind up: after an episode
//! the constraint force vanishes continuously and the LQR+PID loop takes over.

use serde::{Deserialize, Serialize};

/// LQR feedback gains (rho1, rho2) of eq. 19 for mass M and weights (k_b, R).
///
/// rho1 = sqrt(k_b / R), rho2 = sqrt(M (2 sqrt(k_b / R) + 1 / R)); in SI units with
/// k_b = 1e5 N/m and R = 1e-5 m/N this is rho1 = 1e5 N/m, rho2 = 7.746e4 N s/m.
pub fn lqr_gains(mass: f64, state_weight: f64, control_weight: f64) -> (f64, f64) {
    let stiffness = (state_weight / control_weight).sqrt();
    let damping = (mass * (2.0 * stiffness + 1.0 / control_weight)).sqrt();
    (stiffness, damping)
}

/// Which rule of eq. 27 was active in the last step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Rule {
    /// Rule 1: gap and acceleration within limits, no constraint force.
    #[default]
    Free = 1,
    /// Rule 2: gap constraint active, acceleration within its limit.
    Gap = 2,
    /// Rule 3: acceleration constraint active.
    Acceleration = 3,
    /// Rule 4: gap constraint active and acceleration beyond its limit (gap wins).
    GapOverAcceleration = 4,
}

/// The limits of the rule base for one mass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstraintLimits {
    /// a_max (m/s^2).
    pub max_acceleration: f64,
    /// h_min = h0 - dh (m).
    pub min_gap: f64,
    /// h_max = h0 + dh (m).
    pub max_gap: f64,
    /// Largest relative deceleration used to stop the gap at an edge (m/s^2).
    pub braking: f64,
}

/// The gap at the end of the step as an affine function of the end-of-step acceleration a.
///
/// h(a) = gap0 + gap_slope a and h'(a) = rate0 + rate_slope a, from the Newmark predictor
/// with the beam's current iterate (gap_slope = beta dt^2, rate_slope = gamma dt).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GapForecast {
    /// Gap for a = 0 (m).
    pub gap0: f64,
    /// d gap / d a (s^2).
    pub gap_slope: f64,
    /// Gap rate for a = 0 (m/s).
    pub rate0: f64,
    /// d rate / d a (s).
    pub rate_slope: f64,
}

impl ConstraintLimits {
    /// Interval of end-of-step accelerations that keep the gap viable (see module docs).
    pub fn safe_accelerations(&self, f: &GapForecast) -> (f64, f64) {
        let (upper, lower) = (self.upper_limit(f), self.lower_limit(f));
        if lower <= upper {
            (lower, upper)
        } else {
            // Not stoppable inside the band: clamp the gap itself (eq. 33b, h = epsilon).
            let at_min = (self.min_gap - f.gap0) / f.gap_slope;
            let at_max = (self.max_gap - f.gap0) / f.gap_slope;
            (at_min, at_max)
        }
    }

    /// Largest a with h(a) <= h_max and h'(a) <= sqrt(2 braking (h_max - h(a))).
    fn upper_limit(&self, f: &GapForecast) -> f64 {
        let at_edge = (self.max_gap - f.gap0) / f.gap_slope;
        if f.rate0 + f.rate_slope * at_edge <= 0.0 {
            return at_edge;
        }
        // (rate0 + A a)^2 = 2 b (s0 - B a): larger root, where the rate is positive.
        let (a2, b) = (f.rate_slope * f.rate_slope, self.braking);
        let a1 = 2.0 * f.rate0 * f.rate_slope + 2.0 * b * f.gap_slope;
        let a0 = f.rate0 * f.rate0 - 2.0 * b * (self.max_gap - f.gap0);
        larger_root(a2, a1, a0).min(at_edge)
    }

    /// Smallest a with h(a) >= h_min and h'(a) >= -sqrt(2 braking (h(a) - h_min)).
    fn lower_limit(&self, f: &GapForecast) -> f64 {
        // With g = -h and b = -a the lower edge becomes an upper edge of the same form.
        let mirrored = GapForecast { gap0: -f.gap0, rate0: -f.rate0, ..*f };
        let limits = ConstraintLimits { max_gap: -self.min_gap, ..*self };
        -limits.upper_limit(&mirrored)
    }
}

/// Larger real root of a2 x^2 + a1 x + a0 (a2 > 0), numerically stable.
fn larger_root(a2: f64, a1: f64, a0: f64) -> f64 {
    let discriminant = (a1 * a1 - 4.0 * a2 * a0).max(0.0).sqrt();
    if a1 <= 0.0 {
        (-a1 + discriminant) / (2.0 * a2)
    } else {
        2.0 * a0 / (-a1 - discriminant)
    }
}
