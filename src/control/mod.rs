//! The on-board controller's contract: the LQR gains (eqs. (11)-(20)), the rules of the rule
//! base (eq. (27)) and its limits (eqs. (26), (28)), and the plan that the predictive layer
//! hands to the corrector. The corrector that applies them, eq. (33), is
//! `simulation::corrector`; the layer that plans is `preview`. Both stand above this module and
//! neither sees the other: the corrector holds no predictive constant, the planner no corrector.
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
//! binds the mass moves with constant acceleration over the step (`simulation::corrector` says
//! why). Rule 4 cannot hold both targets (one degree of freedom); safety wins and the step is
//! counted as an acceleration exceedance. The PID state is never clamped, so there is no
//! integrator to wind up: after an episode the acceleration returns to the comfort target at
//! the jerk J and the LQR+PID loop takes over (rule 1).
//!
//! With the predictive layer the acceleration is the plan's, and the gap rule above stays as a
//! backstop with the authority the plan names (`Plan::Follow::backstop`), reached at once: it
//! binds only where the guideway strays from the layer's forecast so far that the gap would
//! otherwise leave the band within a few steps.

mod limits;
mod lqr;
mod plan;
mod rule;

pub use limits::{ConstraintLimits, GapForecast};
pub use lqr::lqr_gains;
pub use plan::Plan;
pub use rule::Rule;
