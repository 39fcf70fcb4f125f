//! The four rules of the constraint rule base (eq. (27)).

use serde::{Deserialize, Serialize};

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
