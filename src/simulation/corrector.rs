//! The corrector of eq. (33): one pass of a maglev mass under the rule base, as
//! `control`'s module docs read it, reactive or under the predictive layer's plan.

use crate::control::{ConstraintLimits, GapForecast, Plan, Rule};
use crate::newmark::Kinematics;
use crate::vehicle::{apply_accelerations, GuidewayMotion, MaglevUnit, MassState};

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

/// One mass's step as the rules see it, after the free Newton step.
#[derive(Clone, Copy, Debug)]
struct MassStep<'a> {
    /// The mass at the start of the step.
    start: &'a MassState,
    /// Its Newmark kinematics over the step.
    mass: Kinematics,
    /// The guideway under it at the end of the step.
    guideway: GuidewayMotion,
    /// Its nominal gap h0 (m).
    nominal_gap: f64,
    /// The end-of-step acceleration without the rule base (m/s^2).
    free_acceleration: f64,
}

/// The rule base's choice for a step: the kinematics the mass moves with, and the acceleration
/// it prescribes with the rule that set it (None: the free acceleration).
type Choice = (Kinematics, Option<(f64, Rule)>);

/// One corrector pass of a maglev mass under the rule base, eq. (33); returns its unbalanced
/// force for beta_tot (N).
///
/// The Newton step of the two rows of eq. (24) gives the free accelerations (rule 1, eq. (33a)).
/// With `rules`, the comfort limit gives the target a3 (rule 3), reached with Newmark's
/// kinematics; in an episode (the step starts under rule 2 or 4) the acceleration moves toward
/// it by at most J dt. When that motion would end the step past the stopping curve (`control`'s
/// module docs), the curve binds: it is a position-velocity constraint, and imposed through
/// Newmark's average-acceleration relation it would make the acceleration alternate from step
/// to step (a_n+1 + a_n fixed by the target, a mode the rule does not damp). While it binds,
/// the mass therefore moves with constant acceleration over the step, x = x_n + h v_n + h^2 a / 2
/// and v = v_n + h a, and a is stored as the end-of-step acceleration: the next step starts from
/// it with no jump. Once the curve has bound in an iteration, the step keeps that kinematics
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
    let nominal_gap = unit.nominal_gap;
    let free_acceleration = free_newton_step(unit, s, (mass, error), guideway);
    let step = MassStep { start, mass, guideway, nominal_gap, free_acceleration };
    let (kinematics, prescribed) = match rules {
        Some(rules @ RuleInputs { plan: Some(Plan::Follow { jerk, backstop, .. }), .. }) => {
            predictive(&rules, (start.acceleration + jerk * rules.step, backstop), &step, gap_locked)
        }
        Some(rules @ RuleInputs { plan: Some(Plan::Release { backstop }), .. }) => {
            // The LQR's comfort target, reached at the jerk bound.
            let (now, change) = (start.acceleration, rules.max_jerk * rules.step);
            let target = rules.limits.comfortable(free_acceleration).clamp(now - change, now + change);
            predictive(&rules, (target, backstop), &step, gap_locked)
        }
        Some(rules) => reactive(&rules, &step, gap_locked),
        None => (mass, None),
    };
    let constrained = prescribed.is_some();
    if let Some((chosen, rule)) = prescribed {
        s.rule = rule;
        // Newton step of the circuit row alone with the acceleration prescribed.
        s.acceleration = chosen;
        apply_accelerations(s, kinematics, error, guideway, nominal_gap);
        let lin = unit.linearise(s, kinematics.factors, error.factors);
        s.error_acceleration -= lin.circuit_residual / lin.jacobian[1][1];
    }
    apply_accelerations(s, kinematics, error, guideway, nominal_gap);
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

/// The Newton step of both rows of eq. (24) without the rule base (rule 1, eq. (33a)): sets the
/// free accelerations and returns the mass's.
fn free_newton_step(
    unit: &MaglevUnit,
    s: &mut MassState,
    (mass, error): (Kinematics, Kinematics),
    guideway: GuidewayMotion,
) -> f64 {
    apply_accelerations(s, mass, error, guideway, unit.nominal_gap);
    let lin = unit.linearise(s, mass.factors, error.factors);
    let [[j11, j12], [j21, j22]] = lin.jacobian;
    let determinant = j11 * j22 - j12 * j21;
    let (r1, r2) = (lin.force_residual, lin.circuit_residual);
    let free_acceleration = s.acceleration + (-r1 * j22 + r2 * j12) / determinant;
    let free_error_acceleration = s.error_acceleration + (-r2 * j11 + r1 * j21) / determinant;
    s.rule = Rule::Free;
    s.acceleration = free_acceleration;
    s.error_acceleration = free_error_acceleration;
    free_acceleration
}

/// Under the predictive layer: the plan's acceleration `target`. The plan rests on a forecast:
/// where the guideway strays from it so far that the gap would end the step past the stopping
/// curve of the backstop (of authority `backstop`), the gap rule with that authority takes the
/// step, as the reactive rule does with its own.
fn predictive(
    rules: &RuleInputs<'_>,
    (target, backstop): (f64, f64),
    m: &MassStep<'_>,
    gap_locked: &mut bool,
) -> Choice {
    let limits = rules.limits;
    let mut chosen = target;
    let backstop = limits.backstop(backstop);
    let (h, w) = gap_forecast(&m.mass, m.guideway, m.nominal_gap).at(chosen);
    let outside = h > backstop.max_gap || h < backstop.min_gap;
    *gap_locked |= outside || backstop.violation_coming(h, w);
    let mut kinematics = m.mass;
    if *gap_locked {
        let (steady, (low, high), mean) = stopping_step(&backstop, m, (rules.step, rules.beta), chosen);
        kinematics = steady;
        chosen = mean.max(low).min(high);
    }
    // A plan beyond a_max is one the band asks for (its excess costs more than any comfort):
    // rule 4, as a stop of the gap rule beyond a_max.
    let beyond = chosen.abs() > limits.max_acceleration;
    let rule = Rule::of(*gap_locked || beyond, true, beyond);
    (kinematics, (chosen != m.free_acceleration).then_some((chosen, rule)))
}

/// The reactive rule base: the comfort target, and in an episode (the step starts under rule 2
/// or 4) the ramp back to it at the rule's jerk; the stopping curve binds where that motion
/// would cross it, and the jerk bound yields only to the curve.
fn reactive(rules: &RuleInputs<'_>, m: &MassStep<'_>, gap_locked: &mut bool) -> Choice {
    let limits = rules.limits;
    let comfortable = limits.comfortable(m.free_acceleration);
    let change = limits.jerk * rules.step;
    let now = m.start.acceleration;
    let ramp = |a: f64| a.max(now - change).min(now + change);
    let in_episode = matches!(m.start.rule, Rule::Gap | Rule::GapOverAcceleration);
    let candidate = if in_episode { ramp(comfortable) } else { comfortable };
    let (h, w) = gap_forecast(&m.mass, m.guideway, m.nominal_gap).at(candidate);
    *gap_locked |= limits.violation_coming(h, w);
    let mut chosen = candidate;
    let mut kinematics = m.mass;
    if *gap_locked {
        // The stopping curve binds: constant acceleration over the step (`correct_mass`).
        let (steady, (low, high), mean) = stopping_step(limits, m, (rules.step, rules.beta), candidate);
        kinematics = steady;
        chosen = ramp(mean.max(low).min(high)).max(low).min(high);
    }
    let gap_rule = *gap_locked || chosen != comfortable;
    let rule = Rule::of(gap_rule, true, chosen.abs() > limits.max_acceleration);
    (kinematics, (gap_rule || chosen != m.free_acceleration).then_some((chosen, rule)))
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
    m: &MassStep<'_>,
    (step, beta): (f64, f64),
    candidate: f64,
) -> (Kinematics, (f64, f64), f64) {
    let start = m.start;
    let kinematics = Kinematics::constant_acceleration(start.displacement, start.velocity, step);
    let safe = limits.safe_accelerations(&gap_forecast(&kinematics, m.guideway, m.nominal_gap));
    let mean = (1.0 - 2.0 * beta) * start.acceleration + 2.0 * beta * candidate;
    (kinematics, safe, mean)
}
