//! Hybrid controller: LQR gains (eqs. (11)-(20)) and the constraint rule base (eqs. (26)-(34)),
//! with the corrector that applies the rule base to a mass in each iteration.
//!
//! # The rule base as this project reads it (docs/INTERPRETATION.md, "Controller")
//! The Lagrange multipliers of eqs. (29)-(33) are realised as one constraint force F_c on the
//! mass (its reaction on the beam), f_k = g_k + F_c. Inside each Newmark step the mass
//! acceleration is what F_c controls directly, so each rule is a target for the end-of-step
//! acceleration a = y''(t + dt):
//! - comfort (rules 3, 4): a3 = sgn(a) min(|a|, a_max), through Newmark's kinematics like the
//!   free mass; applied alone it is exactly rule 3;
//! - safety (rules 2, 4): the gap stays in [h0 - dh, h0 + dh] and, while it closes on an edge
//!   at the rate w, can still be stopped there: its stopping distance w^2 / (2 B) + w T / 2, a
//!   relative deceleration B reached by a ramp of T = B / J, stays within the distance left.
//!   The gap rule acts only when the comfort-limited motion would cross that stopping curve at
//!   the end of the step (a violation really coming), not on motions that reverse by
//!   themselves before it.
//!
//! The authority is not a free constant: B = a_max + omega_1^2 dh / 2, the mass's own comfort
//! authority plus the relative deceleration with which a guideway oscillation at the bridge's
//! first natural frequency omega_1 that fills the band from its centre closes on an edge
//! (so that such an oscillation alone does not trigger the rule), and J = 2 omega_1 B (the ramp
//! to B takes 1 / (2 omega_1), a twelfth of the bridge's first period).
//! While the gap rule shapes the acceleration (an episode, and the ramp back to the comfort
//! target after it) the acceleration changes by at most J dt per internal step, unless the
//! stopping curve needs more: the curve wins. Where the state is past the curve (no stop is
//! possible in the band) the gap itself is clamped at the edge (eq. (33b)). While the curve
//! binds the mass moves with constant acceleration over the step (`correct_mass` says why).
//! Rule 4 cannot hold both targets (one degree of freedom); safety wins and the step is counted
//! as an acceleration exceedance. The PID state is never clamped, so there is no integrator to
//! wind up: after an episode the acceleration returns to the comfort target at the jerk J and
//! the LQR+PID loop takes over (rule 1).
//!
//! With the predictive layer (`preview`) the acceleration is the plan's, and the gap rule above
//! stays as a backstop with an authority of five times B (or the plan's peak), reached at once:
//! it binds only where the guideway strays from the layer's forecast so far that the gap would
//! otherwise leave the band within a few steps.

use crate::newmark::Kinematics;
use crate::parameters::ControlParameters;
use crate::preview::Plan;
use crate::vehicle::{apply_accelerations, GuidewayMotion, MaglevUnit, MassState};
use serde::{Deserialize, Serialize};

/// LQR feedback gains (rho1, rho2) of eq. (19) for mass M and weights (k_b, R).
///
/// rho1 = sqrt(k_b / R), rho2 = sqrt(M (2 sqrt(k_b / R) + 1 / R)); in SI units with
/// k_b = 1e5 N/m and R = 1e-5 m/N this is rho1 = 1e5 N/m, rho2 = 7.746e4 N s/m.
pub fn lqr_gains(mass: f64, state_weight: f64, control_weight: f64) -> (f64, f64) {
    let stiffness = (state_weight / control_weight).sqrt();
    let damping = (mass * (2.0 * stiffness + 1.0 / control_weight)).sqrt();
    (stiffness, damping)
}

/// The authority of the predictive layer's backstop, a multiple of the reactive rule's B: the
/// stopping curve it holds is met only in the last steps before the gap would leave the band,
/// where the guideway has strayed from the layer's forecast (BENCHMARKS.md section 8).
const BACKSTOP_AUTHORITY: f64 = 5.0;

/// Which rule of the rule base was active in the last step.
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

impl Rule {
    /// The rule of eq. (27) that a corrector pass applied: whether the gap constraint binds,
    /// whether the chosen acceleration differs from the free one, and whether it exceeds a_max.
    pub fn of(gap_binds: bool, constrained: bool, beyond_limit: bool) -> Rule {
        match (gap_binds, constrained, beyond_limit) {
            (true, _, true) => Rule::GapOverAcceleration,
            (true, _, false) => Rule::Gap,
            (false, true, _) => Rule::Acceleration,
            (false, false, _) => Rule::Free,
        }
    }
}

/// The limits of eq. (26) for one mass: |y''| <= a_max and the gap band [h_min, h_max].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstraintLimits {
    /// a_max (m/s^2).
    pub max_acceleration: f64,
    /// h_min = h0 - dh (m).
    pub min_gap: f64,
    /// h_max = h0 + dh (m).
    pub max_gap: f64,
    /// Authority B of the gap rule: the relative deceleration that stops the gap (m/s^2).
    pub braking: f64,
    /// Jerk J of the gap rule: its largest change of acceleration per second (m/s^3).
    pub jerk: f64,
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

impl GapForecast {
    /// (h(a), h'(a)): the end-of-step gap and gap rate for the end-of-step acceleration a.
    pub fn at(&self, acceleration: f64) -> (f64, f64) {
        (self.gap0 + self.gap_slope * acceleration, self.rate0 + self.rate_slope * acceleration)
    }
}

impl ConstraintLimits {
    /// The limits of the control parameters for a mass of nominal gap h0 on a bridge of first
    /// natural frequency `first_frequency` (Hz): B = a_max + omega_1^2 dh / 2, J = omega_1 B.
    pub fn new(control: &ControlParameters, nominal_gap: f64, first_frequency: f64) -> Self {
        let omega = 2.0 * std::f64::consts::PI * first_frequency;
        let braking = control.max_acceleration + 0.5 * omega * omega * control.gap_band;
        ConstraintLimits {
            max_acceleration: control.max_acceleration,
            min_gap: nominal_gap - control.gap_band,
            max_gap: nominal_gap + control.gap_band,
            braking,
            jerk: 2.0 * omega * braking,
        }
    }

    /// The backstop of the predictive layer for a plan of peak acceleration `peak`: the gap
    /// rule with the authority max(`peak`, `BACKSTOP_AUTHORITY` B), reached at once (no ramp).
    pub fn backstop(&self, peak: f64) -> Self {
        let braking = peak.max(BACKSTOP_AUTHORITY * self.braking);
        ConstraintLimits { braking, jerk: f64::INFINITY, ..*self }
    }

    /// Time B / J of the ramp from no braking to the authority B (s).
    #[inline]
    fn ramp_time(&self) -> f64 {
        self.braking / self.jerk
    }

    /// The acceleration a held to [-a_max, a_max]: sgn(a) a_max beyond the limit, eq. (28).
    #[inline]
    pub fn comfortable(&self, acceleration: f64) -> f64 {
        acceleration.max(-self.max_acceleration).min(self.max_acceleration)
    }

    /// Whether a gap h closing at the rate w needs the gap rule: its stopping distance at the
    /// authority B, with the ramp's lag, w^2 / (2 B) + w T / 2 (T = B / J), reaches the edge.
    pub fn violation_coming(&self, h: f64, w: f64) -> bool {
        let lag = 0.5 * self.ramp_time();
        let distance = |w: f64| w * w / (2.0 * self.braking) + w * lag;
        (w > 0.0 && distance(w) >= self.max_gap - h) || (w < 0.0 && distance(-w) >= h - self.min_gap)
    }

    /// The acceleration bound of the gap rule for the comfort target `target`, gap h, gap rate
    /// w and guideway acceleration z'': while closing on an edge the mass follows the guideway
    /// with the relative deceleration w^2 / (2 s) that stops the gap in the distance s left, an
    /// acceleration-level law (no velocity is prescribed, so Newmark's kinematics apply).
    pub fn stopping_bound(&self, target: f64, h: f64, w: f64, guideway_acceleration: f64) -> f64 {
        let need = |distance: f64| if distance > 0.0 { w * w / (2.0 * distance) } else { f64::INFINITY };
        if w > 0.0 {
            target.min(guideway_acceleration - need(self.max_gap - h))
        } else if w < 0.0 {
            target.max(guideway_acceleration + need(h - self.min_gap))
        } else if h >= self.max_gap {
            target.min(guideway_acceleration)
        } else if h <= self.min_gap {
            target.max(guideway_acceleration)
        } else {
            target
        }
    }

    /// Interval of end-of-step accelerations that keep the gap viable (see module docs).
    pub fn safe_accelerations(&self, f: &GapForecast) -> (f64, f64) {
        let (upper, lower) = (self.upper_limit(f), self.lower_limit(f));
        if lower <= upper {
            (lower, upper)
        } else {
            // Not stoppable inside the band: clamp the gap itself (eq. (33b), h = epsilon).
            let at_min = (self.min_gap - f.gap0) / f.gap_slope;
            let at_max = (self.max_gap - f.gap0) / f.gap_slope;
            (at_min, at_max)
        }
    }

    /// Largest a with h(a) <= h_max and, while the gap closes (h'(a) = w > 0), a stopping
    /// distance w^2 / (2 B) + w T / 2 within h_max - h(a), T = B / J: the braking at B with its
    /// ramp at the jerk J (the ramp's lag w T / 2 bounds its extra distance from above).
    fn upper_limit(&self, f: &GapForecast) -> f64 {
        let at_edge = (self.max_gap - f.gap0) / f.gap_slope;
        let at_rest = -f.rate0 / f.rate_slope;
        if at_rest >= at_edge {
            return at_edge;
        }
        // (w0 + A a)^2 / (2 B) + (w0 + A a) T / 2 = s0 - G a: its larger root has w >= 0.
        let (b, lag) = (self.braking, 0.5 * self.ramp_time());
        let (w0, rate, s0, gap) = (f.rate0, f.rate_slope, self.max_gap - f.gap0, f.gap_slope);
        let a2 = rate * rate / (2.0 * b);
        let a1 = w0 * rate / b + rate * lag + gap;
        let a0 = w0 * w0 / (2.0 * b) + w0 * lag - s0;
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

/// The end-of-step gap of a mass of nominal gap `nominal` moving with `kinematics` over the
/// guideway `guideway`.
fn gap_forecast(kinematics: &Kinematics, guideway: GuidewayMotion, nominal: f64) -> GapForecast {
    GapForecast {
        gap0: nominal + kinematics.predictor.displacement - guideway.height,
        gap_slope: kinematics.factors.displacement,
        rate0: kinematics.predictor.velocity - guideway.rate,
        rate_slope: kinematics.factors.velocity,
    }
}

/// A step on which the stopping curve of `limits` binds, for the end-of-step target `candidate`:
/// the constant-acceleration kinematics it takes (`correct_mass` says why), the accelerations the
/// curve admits, and the step's mean acceleration under Newmark, as the displacement sees it.
fn stopping_step(
    limits: &ConstraintLimits,
    start: &MassState,
    (step, beta): (f64, f64),
    guideway: GuidewayMotion,
    nominal: f64,
    candidate: f64,
) -> (Kinematics, (f64, f64), f64) {
    let kinematics = Kinematics::constant_acceleration(start.displacement, start.velocity, step);
    let safe = limits.safe_accelerations(&gap_forecast(&kinematics, guideway, nominal));
    let mean = (1.0 - 2.0 * beta) * start.acceleration + 2.0 * beta * candidate;
    (kinematics, safe, mean)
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

/// The rule base's part of one corrector pass: how the end-of-step acceleration is chosen.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RuleInputs<'a> {
    /// The limits.
    pub limits: &'a ConstraintLimits,
    /// Step length (s).
    pub step: f64,
    /// Newmark beta.
    pub beta: f64,
    /// Largest jerk of the predictive layer (m/s^3).
    pub max_jerk: f64,
    /// This step's plan of the predictive layer for the mass, None without the layer.
    pub plan: Option<Plan>,
}

/// One corrector pass of a maglev mass under the rule base, eq. (33); returns its unbalanced
/// force for beta_tot (N).
///
/// The Newton step of the two rows of eq. (24) gives the free accelerations (rule 1, eq. (33a)).
/// With `rules`, the comfort limit gives the target a3 (rule 3), reached with Newmark's
/// kinematics; in an episode (the step starts under rule 2 or 4) the acceleration moves toward
/// it by at most J dt. When that motion would end the step past the stopping curve (module
/// docs), the curve binds: it is a position-velocity constraint, and imposed through Newmark's
/// average-acceleration relation it would make the acceleration alternate from step to step
/// (a_n+1 + a_n fixed by the target, a mode the rule does not damp). While it binds, the mass
/// therefore moves with constant acceleration over the step, x = x_n + h v_n + h^2 a / 2 and
/// v = v_n + h a, and a is stored as the end-of-step acceleration: the next step starts from it
/// with no jump. Once the curve has bound in an iteration, the step keeps that kinematics
/// (`gap_locked`) so that the iteration sees a continuous map and converges.
pub(crate) fn correct_mass(
    unit: &MaglevUnit,
    s: &mut MassState,
    start: &MassState,
    gap_locked: &mut bool,
    (mass, error): (Kinematics, Kinematics),
    guideway: GuidewayMotion,
    rules: Option<RuleInputs<'_>>,
) -> f64 {
    let gap = unit.nominal_gap;
    apply_accelerations(s, mass, error, guideway, gap);
    let lin = unit.linearise(s, mass.factors, error.factors);
    let [[j11, j12], [j21, j22]] = lin.jacobian;
    let determinant = j11 * j22 - j12 * j21;
    let (r1, r2) = (lin.force_residual, lin.circuit_residual);
    let free_acceleration = s.acceleration + (-r1 * j22 + r2 * j12) / determinant;
    let free_error_acceleration = s.error_acceleration + (-r2 * j11 + r1 * j21) / determinant;
    let mut kinematics = mass;
    s.rule = Rule::Free;
    s.acceleration = free_acceleration;
    s.error_acceleration = free_error_acceleration;
    // The acceleration the rule base prescribes, if any, and whether the gap rule set it.
    let prescribed = match rules {
        Some(RuleInputs {
            limits,
            step,
            plan: Some(plan @ (Plan::Moves { .. } | Plan::Release)),
            max_jerk,
            beta,
        }) => {
            // The predictive layer: the ride target (or the LQR's comfort target), reached at no
            // more than the jerk bound, inside the plan's admissible moves (which win over the
            // jerk bound: they are the gap's safety). Past the bridge, the comfort target alone.
            let (low, high, ride, peak) = match plan {
                Plan::Moves { low, high, ride, peak } => (low, high, ride, peak),
                _ => (f64::NEG_INFINITY, f64::INFINITY, None, limits.max_acceleration),
            };
            let comfortable = limits.comfortable(free_acceleration);
            let target = ride.unwrap_or(comfortable);
            let change = max_jerk * step;
            let smooth = target.max(start.acceleration - change).min(start.acceleration + change);
            let mut chosen = smooth.max(low).min(high);
            // The plan rests on a forecast. Where the guideway strays from it so far that the gap
            // would end the step past the backstop's stopping curve, the gap rule with the
            // backstop's authority takes the step (as the reactive rule does with its own).
            let backstop = limits.backstop(peak);
            let (h, w) = gap_forecast(&mass, guideway, gap).at(chosen);
            let outside = h > backstop.max_gap || h < backstop.min_gap;
            *gap_locked |= outside || backstop.violation_coming(h, w);
            let mut gap_rule = chosen != target;
            if *gap_locked {
                let (steady, (low, high), mean) =
                    stopping_step(&backstop, start, (step, beta), guideway, gap, chosen);
                kinematics = steady;
                chosen = mean.max(low).min(high);
                gap_rule = true;
            }
            (chosen != free_acceleration).then_some((limits, chosen, gap_rule))
        }
        Some(RuleInputs { limits, step, beta, .. }) => {
            let comfortable = limits.comfortable(free_acceleration);
            let change = limits.jerk * step;
            let ramp = |a: f64| a.max(start.acceleration - change).min(start.acceleration + change);
            // In an episode (the step starts under rule 2 or 4) the acceleration returns to the
            // comfort target at the rule's jerk.
            let in_episode = matches!(start.rule, Rule::Gap | Rule::GapOverAcceleration);
            let candidate = if in_episode { ramp(comfortable) } else { comfortable };
            let (h, w) = gap_forecast(&mass, guideway, gap).at(candidate);
            *gap_locked |= limits.violation_coming(h, w);
            let mut chosen = candidate;
            if *gap_locked {
                // The stopping curve binds: constant acceleration over the step (see above).
                let (steady, (low, high), mean) =
                    stopping_step(limits, start, (step, beta), guideway, gap, candidate);
                kinematics = steady;
                // The jerk bound yields only to the stopping curve.
                chosen = ramp(mean.max(low).min(high)).max(low).min(high);
            }
            let gap_rule = *gap_locked || chosen != comfortable;
            (gap_rule || chosen != free_acceleration).then_some((limits, chosen, gap_rule))
        }
        None => None,
    };
    let constrained = prescribed.is_some();
    if let Some((limits, chosen, gap_rule)) = prescribed {
        s.rule = Rule::of(gap_rule, true, chosen.abs() > limits.max_acceleration);
        // Newton step of the circuit row alone with the acceleration prescribed.
        s.acceleration = chosen;
        apply_accelerations(s, kinematics, error, guideway, gap);
        let lin = unit.linearise(s, kinematics.factors, error.factors);
        s.error_acceleration -= lin.circuit_residual / lin.jacobian[1][1];
    }
    apply_accelerations(s, kinematics, error, guideway, gap);
    let lin = unit.linearise(s, kinematics.factors, error.factors);
    let mass_unbalance = if constrained {
        // The constraint force is the Lagrange multiplier that satisfies the mass row.
        s.constraint_force = lin.force_residual;
        0.0
    } else {
        s.constraint_force = 0.0;
        lin.force_residual
    };
    let circuit_unbalance = unit.circuit_force_equivalent(s, &lin, error.factors);
    (mass_unbalance * mass_unbalance + circuit_unbalance * circuit_unbalance).sqrt()
}
