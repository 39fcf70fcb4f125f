//! What the predictive layer says for one mass in a step: the contract between the planner
//! (`preview`) and the corrector (`simulation::corrector`).

use serde::{Deserialize, Serialize};

/// The predictive layer's word for one mass, from one of its samples to the next.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Plan {
    /// No plan this step (the bridge is not yet within the horizon): the reactive rule base
    /// applies.
    Reactive,
    /// The jerk (m/s^3) of the mass's plan, held until the layer plans again.
    Follow {
        /// The plan's first jerk (m/s^3): the step ends at the step's start acceleration plus
        /// this times the step.
        jerk: f64,
        /// The authority of the backstop that holds the band where the forecast fails
        /// (`ConstraintLimits::backstop`, m/s^2).
        backstop: f64,
        /// Whether the plan itself leaves the band ahead (by more than its least margin): no
        /// ride within the bounds keeps it, and the backstop holds the band alone.
        leaves_band: bool,
    },
    /// Past the bridge and its horizon: the LQR's comfort target, reached at the jerk bound,
    /// under the backstop of this authority (m/s^2).
    Release {
        /// The backstop's authority (m/s^2).
        backstop: f64,
    },
}
