//! The LQR feedback of the maglev mass (eqs. (11)-(20)) in closed form.

/// LQR feedback gains (rho1, rho2) of eq. (19) for mass M and weights (k_b, R).
///
/// rho1 = sqrt(k_b / R), rho2 = sqrt(M (2 sqrt(k_b / R) + 1 / R)); in SI units with
/// k_b = 1e5 N/m and R = 1e-5 m/N this is rho1 = 1e5 N/m, rho2 = 7.746e4 N s/m.
pub fn lqr_gains(mass: f64, state_weight: f64, control_weight: f64) -> (f64, f64) {
    let stiffness = (state_weight / control_weight).sqrt();
    let damping = (mass * (2.0 * stiffness + 1.0 / control_weight)).sqrt();
    (stiffness, damping)
}
