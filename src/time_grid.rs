//! The integrator's fixed time grid t_k = t0 + k dt: anchored at the start time, independent
//! of the communication points, so that any partition of a run into communication steps takes
//! the same internal steps; and the internal step itself, automatic from the beam's modes
//! unless the solver names one.

use crate::beam::SuspendedBeam;
use crate::filters::deck_band;
use crate::parameters::{Parameters, AUTOMATIC_BASE_STEP, AUTOMATIC_PHASE_PER_STEP, MIN_TIME_STEP};

/// Most internal steps that one `Simulation::advance` call may take: 500 s of simulated time
/// at the paper's 5 ms, 0.1 s at the smallest internal step `MIN_TIME_STEP`, about 0.15 s of
/// computing for the paper case. A call that would need more is refused, state unchanged.
///
/// [`MIN_TIME_STEP`]: crate::parameters::MIN_TIME_STEP
pub const MAX_STEPS_PER_CALL: u64 = 100_000;

/// A time within this fraction of dt of a grid node is that node. It absorbs the round-off
/// of a master's sums of communication steps, so that steps of dt stay on the grid: summing
/// 5 ms drifts from n dt by 1.6e-9 dt at 44 s and 4.4e-8 dt at 200 s (a tolerance of 1e-9 let
/// the summed communication points of a TAP017 crossing fall off the grid, each then costing a
/// partial step). A node time is then at most 1e-6 dt from the master's time.
pub const NODE_TOLERANCE: f64 = 1e-6;

/// Where a time falls on the grid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridPoint {
    /// Index of the last node at or before the time (a node within tolerance after it counts);
    /// a float, as a far time may lie beyond any integer index.
    pub node: f64,
    /// Whether the time is that node.
    pub on_node: bool,
}

/// The grid t_k = start + k step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeGrid {
    /// t0 (s).
    pub start: f64,
    /// dt (s).
    pub step: f64,
}

impl TimeGrid {
    /// Time of node k (s): computed, never summed, so it does not drift.
    #[inline]
    pub fn node_time(&self, k: u64) -> f64 {
        self.start + k as f64 * self.step
    }

    /// The node at or before `t` and whether `t` is that node.
    pub fn locate(&self, t: f64) -> GridPoint {
        let position = (t - self.start) / self.step;
        let node = libm::floor(position + NODE_TOLERANCE).max(0.0);
        GridPoint { node, on_node: position - node <= NODE_TOLERANCE }
    }

    /// Whether the time still advances from node k to node k + 1 in floating point.
    pub fn resolves(&self, k: u64) -> bool {
        self.node_time(k + 1) > self.node_time(k)
    }
}

/// The internal step of `parameters` for their beam `beam` (s): `solver.timeStep` when
/// positive; when it is 0, the largest `AUTOMATIC_BASE_STEP / 2^j` with
/// 2 pi f_c h <= `AUTOMATIC_PHASE_PER_STEP`, f_c = max(30 Hz, 1.5 f1, f3) the top of the
/// EN 1990 A2.4.4.2.1 deck band (`filters::deck_band`), at least `MIN_TIME_STEP`.
pub fn internal_step(parameters: &Parameters, beam: &SuspendedBeam) -> f64 {
    if parameters.solver.time_step > 0.0 {
        return parameters.solver.time_step;
    }
    let frequencies: Vec<f64> = beam.natural_modes().iter().map(|m| m.frequency).collect();
    let band = deck_band(&frequencies);
    let mut h = AUTOMATIC_BASE_STEP;
    while 2.0 * std::f64::consts::PI * band * h > AUTOMATIC_PHASE_PER_STEP && h / 2.0 >= MIN_TIME_STEP {
        h /= 2.0;
    }
    h
}

#[cfg(test)]
mod tests {
    use super::TimeGrid;

    #[test]
    fn sums_of_the_step_stay_on_the_grid_and_remainders_do_not() {
        let grid = TimeGrid { start: 0.0, step: 0.005 };
        let mut t = 0.0;
        for k in 1..=40_000u64 {
            t += 0.005;
            let point = grid.locate(t);
            assert!(point.on_node && point.node == k as f64, "{t} {point:?}");
        }
        let after = grid.locate(0.1 + 1e-7);
        assert!(!after.on_node && after.node == 20.0);
        let before = grid.locate(0.1 - 1e-7);
        assert!(!before.on_node && before.node == 19.0);
        assert!(grid.locate(0.1 + 1e-13).on_node && grid.locate(0.1 - 1e-13).node == 20.0);
        assert!(!TimeGrid { start: 1e14, step: 0.005 }.resolves(0));
    }
}
