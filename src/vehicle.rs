//! Controlled maglev mass: motion (eq. (8)), levitation force (eqs. (9)-(10)), LQR feedback
//! (eqs. (11)-(20)) and the PID-regulated magnet circuit in error form (eqs. (21)-(25)).
//!
//! With gamma = i/h and the control error e = gamma0 - gamma, the two rows of eq. (24) are
//! written in their exact nonlinear form:
//!
//! - mass: M y'' + rho2 y' + rho1 y = K0 (gamma0 - e)^2 - p0 + F_c, which expands to the first
//!   row of eq. (25), its (2 p0 / gamma0) e and p0 e^2 / gamma0^2 terms;
//! - circuit, eq. (21) with the PID voltage of eq. (22) differentiated once (eq. (23)):
//!   (Gamma0 + Kd) e'' + (Kp + R0 h) e' + Ki e = R0 h' (gamma0 - e),
//!   keeping the R0 h' terms, with the total gap rate
//!   h' = y' - (du/dt + v du/dx) + v dr/dx along the path (docs/INTERPRETATION.md).
//!
//! The voltage is V = V0 + Kd e' + Kp e + Ki int e, where the bias V0 = R0 i(0) is the steady
//! state of eq. (21) that the differentiated form leaves implicit.

use crate::control::{lqr_gains, Rule};
use crate::newmark::{Kinematics, StepFactors};
use crate::parameters::Parameters;
use serde::{Deserialize, Serialize};

/// Constants of one controlled maglev mass, derived from the parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct MaglevUnit {
    /// Mass M (kg).
    pub mass: f64,
    /// Static weight p0 = M g (N).
    pub weight: f64,
    /// Nominal gap h0 (m).
    pub nominal_gap: f64,
    /// gamma0 = i0 / h0 (A/m).
    pub nominal_ratio: f64,
    /// Coupling factor K0 = p0 (h0/i0)^2 (N m^2/A^2).
    pub coupling: f64,
    /// Inductance Gamma0 = 2 K0 x factor of the circuit (V s m/A).
    pub inductance: f64,
    /// Resistance R0 (ohm).
    pub resistance: f64,
    /// PID gains (Kp, Ki, Kd).
    pub pid: (f64, f64, f64),
    /// LQR stiffness rho1 (N/m).
    pub lqr_stiffness: f64,
    /// LQR damping rho2 (N s/m).
    pub lqr_damping: f64,
}

/// Dynamic state of one mass.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct MassState {
    /// Vertical displacement y, upward (m).
    pub displacement: f64,
    /// Vertical velocity (m/s).
    pub velocity: f64,
    /// Vertical acceleration (m/s^2).
    pub acceleration: f64,
    /// Control error e = gamma0 - i/h (A/m).
    pub error: f64,
    /// de/dt (A/(m s)).
    pub error_rate: f64,
    /// d2e/dt2 (A/(m s^2)).
    pub error_acceleration: f64,
    /// int e dt (A s/m).
    pub error_integral: f64,
    /// Steady-state voltage bias V0 (V).
    pub voltage_bias: f64,
    /// Constraint force F_c on the mass (N).
    pub constraint_force: f64,
    /// Rule of the rule base active in the last step.
    pub rule: Rule,
    /// Levitation gap h (m).
    pub gap: f64,
    /// Gap rate dh/dt (m/s).
    pub gap_rate: f64,
    /// The height the LQR refers y to (m): the guideway's quasi-static height under the mass,
    /// 0 while the towers do not move vertically (docs/INTERPRETATION.md, "Ground motion").
    pub reference_height: f64,
    /// Its rate along the path (m/s).
    pub reference_rate: f64,
}

impl MassState {
    /// Whether every number of the state is finite.
    pub fn is_finite(&self) -> bool {
        [
            self.displacement,
            self.velocity,
            self.acceleration,
            self.error,
            self.error_rate,
            self.error_acceleration,
            self.error_integral,
            self.voltage_bias,
            self.constraint_force,
            self.gap,
            self.gap_rate,
            self.reference_height,
            self.reference_rate,
        ]
        .iter()
        .all(|x| x.is_finite())
    }
}

/// Guideway motion seen by a mass at the end of the step.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct GuidewayMotion {
    /// Guideway surface height z = u(x_k) - r(x_k) (m).
    pub height: f64,
    /// Its total rate dz/dt along the path (m/s).
    pub rate: f64,
    /// Its quasi-static part under vertical support motion, height and rate (m, m/s): what the
    /// LQR refers the mass's displacement to.
    pub reference: (f64, f64),
}

/// Residuals and Jacobian of the two rows at an iterate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearisation {
    /// Mass row without the constraint force (N).
    pub force_residual: f64,
    /// Circuit row (V/s).
    pub circuit_residual: f64,
    /// Jacobian [[d R1/d y'', d R1/d e''], [d R2/d y'', d R2/d e'']].
    pub jacobian: [[f64; 2]; 2],
}

impl MaglevUnit {
    /// The constants of a mass, with the coupling factor K0 = p0 (h0/i0)^2 of eq. (10).
    pub fn new(p: &Parameters) -> Self {
        let v = &p.vehicle;
        let weight = p.static_weight();
        let coupling = weight * (v.nominal_gap / v.nominal_current).powi(2);
        let (lqr_stiffness, lqr_damping) =
            lqr_gains(v.mass, p.control.lqr_state_weight, p.control.lqr_control_weight);
        MaglevUnit {
            mass: v.mass,
            weight,
            nominal_gap: v.nominal_gap,
            nominal_ratio: v.nominal_current / v.nominal_gap,
            coupling,
            inductance: 2.0 * coupling * v.inductance_factor,
            resistance: v.resistance,
            pid: (p.control.kp, p.control.ki, p.control.kd),
            lqr_stiffness,
            lqr_damping,
        }
    }

    /// A mass at rest in equilibrium, its circuit in the steady state of eq. (21): V0 = R0 i0.
    pub fn rest_state(&self, guideway: GuidewayMotion) -> MassState {
        let gap = self.nominal_gap - guideway.height;
        let gap_rate = -guideway.rate;
        let mut state = MassState {
            gap,
            gap_rate,
            reference_height: guideway.reference.0,
            reference_rate: guideway.reference.1,
            voltage_bias: self.resistance * self.nominal_ratio * gap,
            ..MassState::default()
        };
        state.error_acceleration = self.circuit_rhs(&state) / (self.inductance + self.pid.2);
        state
    }

    /// Levitation force G = K0 (i/h)^2 = K0 (gamma0 - e)^2, eq. (9) (N).
    pub fn levitation_force(&self, s: &MassState) -> f64 {
        let ratio = self.nominal_ratio - s.error;
        self.coupling * ratio * ratio
    }

    /// LQR force g = -rho1 y - rho2 y' with the gains of eq. (19) (N), y measured from the
    /// guideway's quasi-static height (`MassState::reference_height`).
    pub fn lqr_force(&self, s: &MassState) -> f64 {
        -self.lqr_stiffness * (s.displacement - s.reference_height)
            - self.lqr_damping * (s.velocity - s.reference_rate)
    }

    /// Actuator force f = g + F_c on the mass, eq. (34) as docs/INTERPRETATION.md reads it (N).
    pub fn actuator_force(&self, s: &MassState) -> f64 {
        self.lqr_force(s) + s.constraint_force
    }

    /// Whether the state and every output derived from it (forces, control effort, current,
    /// voltage) are finite, by one sum: it is finite only if every term is (a sum that
    /// overflows, of terms near f64::MAX, counts as non-finite too).
    #[inline]
    pub fn outputs_are_finite(&self, s: &MassState) -> bool {
        // G carries e; the voltage e', int e and V0; f the constraint force.
        let outputs = self.levitation_force(s) + self.actuator_force(s) + self.current(s) + self.voltage(s);
        let motion = s.displacement + s.velocity + s.acceleration + s.gap + s.gap_rate + s.error_acceleration;
        (outputs + motion).is_finite()
    }

    /// Control current i = gamma h (A).
    pub fn current(&self, s: &MassState) -> f64 {
        (self.nominal_ratio - s.error) * s.gap
    }

    /// Control voltage V of eq. (22) with its steady-state bias (V).
    pub fn voltage(&self, s: &MassState) -> f64 {
        let (kp, ki, kd) = self.pid;
        s.voltage_bias + kd * s.error_rate + kp * s.error + ki * s.error_integral
    }

    /// Right side of the circuit row minus its stiffness and damping terms.
    fn circuit_rhs(&self, s: &MassState) -> f64 {
        let (kp, ki, _) = self.pid;
        self.resistance * s.gap_rate * (self.nominal_ratio - s.error)
            - (kp + self.resistance * s.gap) * s.error_rate
            - ki * s.error
    }

    /// Unbalanced force of the mass row without F_c: eq. (8) with f = g, which is eq. (11) and,
    /// with g of eq. (19), eq. (20): M y'' + rho2 y' + rho1 y - (G - p0) (N).
    pub fn force_residual(&self, s: &MassState) -> f64 {
        let ratio = self.nominal_ratio - s.error;
        self.mass * s.acceleration
            + self.lqr_damping * (s.velocity - s.reference_rate)
            + self.lqr_stiffness * (s.displacement - s.reference_height)
            - (self.coupling * ratio * ratio - self.weight)
    }

    /// Unbalanced circuit row, eq. (23) (V/s):
    /// (Gamma0 + Kd) e'' + (Kp + R0 h) e' + Ki e - R0 h' (gamma0 - e).
    pub fn circuit_residual(&self, s: &MassState) -> f64 {
        (self.inductance + self.pid.2) * s.error_acceleration - self.circuit_rhs(s)
    }

    /// Residuals of the two rows of eq. (24) with the matrices of eq. (25) and their Jacobian in
    /// the end-of-step accelerations, for the Newmark factors of the mass coordinate (`mass`)
    /// and of the control error (`error`).
    pub fn linearise(&self, s: &MassState, mass: StepFactors, error: StepFactors) -> Linearisation {
        let (kp, ki, kd) = self.pid;
        let ratio = self.nominal_ratio - s.error;
        let force_residual = self.force_residual(s);
        let inertia = self.inductance + kd;
        let circuit_residual = self.circuit_residual(s);
        let (b, g) = (mass.displacement, mass.velocity);
        let (be, ge) = (error.displacement, error.velocity);
        let r0 = self.resistance;
        let jacobian = [
            [self.mass + self.lqr_damping * g + self.lqr_stiffness * b, 2.0 * self.coupling * ratio * be],
            [
                r0 * b * s.error_rate - r0 * g * ratio,
                inertia + (kp + r0 * s.gap) * ge + ki * be + r0 * s.gap_rate * be,
            ],
        ];
        Linearisation { force_residual, circuit_residual, jacobian }
    }

    /// The levitation-force error that a circuit residual stands for (N), in beta_tot.
    pub fn circuit_force_equivalent(&self, s: &MassState, lin: &Linearisation, factors: StepFactors) -> f64 {
        let de = factors.displacement * lin.circuit_residual / lin.jacobian[1][1];
        2.0 * self.coupling * (self.nominal_ratio - s.error) * de
    }
}

/// Sets the end-of-step kinematics of the mass and the control error from their accelerations.
pub fn apply_accelerations(
    s: &mut MassState,
    mass: Kinematics,
    error: Kinematics,
    guideway: GuidewayMotion,
    nominal_gap: f64,
) {
    s.displacement = mass.displacement(s.acceleration);
    s.velocity = mass.velocity(s.acceleration);
    s.error = error.displacement(s.error_acceleration);
    s.error_rate = error.velocity(s.error_acceleration);
    s.gap = nominal_gap + s.displacement - guideway.height;
    s.gap_rate = s.velocity - guideway.rate;
    (s.reference_height, s.reference_rate) = guideway.reference;
}

/// int e dt at the end of a step of h by the trapezoidal rule (A s/m).
#[inline]
pub(crate) fn integrate_error(start: &MassState, end: &MassState, h: f64) -> f64 {
    start.error_integral + 0.5 * h * (start.error + end.error)
}
