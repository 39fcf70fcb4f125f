//! What the predictive layer says for one mass in a step: the contract between the planner
//! (`preview`) and the corrector (`simulation::corrector`).

/// The predictive layer's word for one mass in one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Plan {
    /// No plan this step (the bridge is not yet within the horizon): the reactive rule base
    /// applies.
    Reactive,
    /// The accelerations (m/s^2) the mass may take, and the ride target (m/s^2; None: the
    /// LQR's comfort target).
    Moves {
        /// Lowest admissible acceleration (m/s^2).
        low: f64,
        /// Highest admissible acceleration (m/s^2).
        high: f64,
        /// The ride target (m/s^2), None with `control.rideFrequency` = 0.
        ride: Option<f64>,
        /// The authority of the backstop that holds the band where the forecast fails
        /// (`ConstraintLimits::backstop`, m/s^2).
        backstop: f64,
    },
    /// Past the bridge and its horizon: the LQR's comfort target, reached at the jerk bound,
    /// under the backstop of this authority (m/s^2).
    Release {
        /// The backstop's authority (m/s^2).
        backstop: f64,
    },
    /// No plan up to the ceiling: the reactive rule base applies, and the step is counted.
    Failed,
}
