//! Ground displacement of the two towers: horizontal (section 6.4, eqs. (4)-(7)) and vertical
//! (docs/INTERPRETATION.md, "Ground motion"), each component a `TowerMotion` of its own.
//!
//! Inputs arrive once per communication interval as a value and a rate at its start
//! (first-order interpolation, as FMI's input derivatives give them): each interval is one
//! linear *piece* of the input, and the pieces of successive intervals together are the
//! piecewise-linear signal the model was fed. The integrator's grid does not follow the
//! communication points, but a grid step only needs the input at its end node, which always
//! lies in the current piece. The right tower either follows its own input or, with wave
//! passage, moves as the left one delayed by L / c: the delayed value is read from the stored
//! pieces of the left input. Before the first piece the ground is at rest at its first value.

use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// A delayed time within this fraction of the lag (or a few ulps) of a piece boundary is at it.
const BOUNDARY_TOLERANCE: f64 = 1e-9;

/// Which piece a time at the boundary between two pieces reads, within rounding.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Boundary {
    /// The earlier one's end: the value at a node where a communication interval ended.
    EarlierPiece,
    /// The later one's start: the value over the step from such a node.
    LaterPiece,
}

/// One tower's input over the current interval: d(t) = value + rate (t - start).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct LinearInput {
    /// Displacement at the start of the interval (m).
    pub value: f64,
    /// Its time derivative (m/s).
    pub rate: f64,
}

impl LinearInput {
    /// The displacement at `elapsed` seconds after the start of the interval (m).
    #[inline]
    pub fn at(&self, elapsed: f64) -> f64 {
        self.value + self.rate * elapsed
    }
}

/// What the towers are given over one communication interval: each tower's horizontal
/// displacement (eq. (4)) and its vertical one (upward), each linear from the interval's start.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct TowerInputs {
    /// Left tower, horizontal (m).
    pub left: LinearInput,
    /// Right tower, horizontal (m; unused with a lag).
    pub right: LinearInput,
    /// Left tower, vertical (m, upward).
    pub left_vertical: LinearInput,
    /// Right tower, vertical (m, upward; unused with a lag).
    pub right_vertical: LinearInput,
}

/// The inputs of one communication interval: both towers from `start` on.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct InputPiece {
    /// Start time of the interval (s).
    pub start: f64,
    /// Left tower input.
    pub left: LinearInput,
    /// Right tower input (unused with a lag).
    pub right: LinearInput,
    /// Since when each tower's input (left, right) has been at rest, None while it moves (s).
    pub rest_since: [Option<f64>; 2],
    /// Length of the last interval that ended (s; 0 before the first ended).
    pub last_interval: f64,
    /// Whether each tower's input (left, right) has had a rate: it is linear, not held.
    pub rates_given: [bool; 2],
}

/// The towers' horizontal displacements d_x0(t), d_xL(t), the support movements of eq. (4):
/// the current input piece and the left tower's earlier pieces.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TowerMotion {
    /// Delay L / c of the right tower, or None when it has its own input (s).
    lag: Option<f64>,
    /// Start time of the current interval (s).
    start: f64,
    /// Left tower input over the current interval.
    pub left: LinearInput,
    /// Right tower input over the current interval (unused with a lag).
    pub right: LinearInput,
    /// Earlier (start, left input) pieces, oldest first, covering at least the lag window;
    /// kept only with a lag.
    history: VecDeque<(f64, LinearInput)>,
    /// Since when each tower's input (left, right) has been at rest: no rate and the value it
    /// had; None while it moves (s).
    rest_since: [Option<f64>; 2],
    /// Length of the last communication interval that ended (s; 0 before the first ended).
    last_interval: f64,
    /// Whether each tower's input (left, right) has had a rate since the start: the importer
    /// sends linear inputs, not held ones (`hold_lag`).
    rates_given: [bool; 2],
}

impl TowerMotion {
    /// Ground at rest at zero; `lag` is L / c when the right tower follows the left one.
    pub fn new(lag: Option<f64>, start: f64) -> Self {
        let history = VecDeque::with_capacity(if lag.is_some() { 4096 } else { 0 });
        TowerMotion {
            lag,
            start,
            left: LinearInput::default(),
            right: LinearInput::default(),
            history,
            rest_since: [Some(start); 2],
            last_interval: 0.0,
            rates_given: [false; 2],
        }
    }

    /// Whether every number of the state (inputs, lag, history) is finite.
    pub fn is_finite(&self) -> bool {
        let inputs = [self.start, self.left.value, self.left.rate, self.right.value, self.right.rate];
        inputs.iter().all(|x| x.is_finite())
            && self.last_interval.is_finite()
            && self.lag.is_none_or(f64::is_finite)
            && self.history.iter().all(|(t, x)| t.is_finite() && x.value.is_finite() && x.rate.is_finite())
            && self.rest_since.iter().flatten().all(|t| t.is_finite())
    }

    /// Whether every input the towers had over the lag window is zero, value and rate: the
    /// current pieces and the left tower's earlier ones.
    pub fn is_zero(&self) -> bool {
        let zero = |input: &LinearInput| input.value == 0.0 && input.rate == 0.0;
        zero(&self.left) && zero(&self.right) && self.history.iter().all(|(_, input)| zero(input))
    }

    /// The current piece.
    pub fn piece(&self) -> InputPiece {
        InputPiece {
            start: self.start,
            left: self.left,
            right: self.right,
            rest_since: self.rest_since,
            last_interval: self.last_interval,
            rates_given: self.rates_given,
        }
    }

    /// Starts the piece of the interval from `start`; the current one joins the history. A
    /// piece with the same start replaces the current one (an interval given again).
    pub fn set_inputs(&mut self, start: f64, left: LinearInput, right: LinearInput) {
        if self.lag.is_some() && start > self.start {
            self.history.push_back((self.start, self.left));
        }
        // An input rests from the first piece that holds the value the one before ended at; a
        // rate or a jump (a held input taking a new value) is motion.
        let elapsed = start - self.start;
        for ((since, new), old) in self.rest_since.iter_mut().zip([left, right]).zip([self.left, self.right])
        {
            *since = match *since {
                _ if new.rate != 0.0 || new.value != old.at(elapsed) => None,
                Some(earlier) => Some(earlier),
                None => Some(start),
            };
        }
        for (given, new) in self.rates_given.iter_mut().zip([left, right]) {
            *given |= new.rate != 0.0;
        }
        if elapsed > 0.0 {
            self.last_interval = elapsed;
        }
        self.start = start;
        self.left = left;
        self.right = right;
    }

    /// Takes back the last `set_inputs`: `before` is the piece that was current then.
    pub fn revert_to(&mut self, before: InputPiece) {
        if self.start > before.start && self.history.back().is_some_and(|&(start, _)| start == before.start) {
            self.history.pop_back();
        }
        (self.start, self.left, self.right) = (before.start, before.left, before.right);
        self.rest_since = before.rest_since;
        self.last_interval = before.last_interval;
        self.rates_given = before.rates_given;
    }

    /// How far a tower's input (0 left, 1 right) lags the ground it samples, on average (s):
    /// half the last interval while the input has never had a rate, as an importer that holds
    /// its samples gives it (fmpy's `simulate_fmu`, every FMI 3.0 importer), else 0. A held
    /// input keeps each sample's value over its interval. The kind is the importer's, not the
    /// data's: a decision on each piece (a rate of 0, a jump) would switch on round-off.
    pub fn hold_lag(&self, tower: usize) -> f64 {
        if self.rates_given[tower] {
            0.0
        } else {
            0.5 * self.last_interval
        }
    }

    /// Forgets the pieces that no time from `t` on reaches back to (t - lag and later).
    pub fn forget_before(&mut self, t: f64) {
        let horizon = t - self.lag.unwrap_or(0.0);
        // A piece that ends at the horizon, within rounding, is still read there (left_history).
        let horizon = horizon - self.boundary_rounding(horizon);
        while !self.history.is_empty() {
            let successor = self.history.get(1).map_or(self.start, |&(start, _)| start);
            if successor >= horizon {
                break;
            }
            self.history.pop_front();
        }
    }

    /// How long the inputs whose future the forecast does not know have been at rest at t (s):
    /// the left tower's with a lag (the right one then follows it), else the shorter of the
    /// two; 0 while one moves.
    pub fn at_rest_for(&self, t: f64) -> f64 {
        let rest = |since: Option<f64>| since.map_or(0.0, |since| (t - since).max(0.0));
        match self.lag {
            Some(_) => rest(self.rest_since[0]),
            None => rest(self.rest_since[0]).min(rest(self.rest_since[1])),
        }
    }

    /// Delay L / c of the right tower, or None when it has its own input (s).
    pub fn lag(&self) -> Option<f64> {
        self.lag
    }

    /// Left tower displacement d_x0(t) (m).
    pub fn left_at(&self, t: f64) -> f64 {
        self.left.at(t - self.start)
    }

    /// Right tower displacement d_xL(t) (m).
    pub fn right_at(&self, t: f64) -> f64 {
        match self.lag {
            None => self.right.at(t - self.start),
            Some(lag) => self.left_history(t - lag),
        }
    }

    /// Tower separation d_xL - d_x0 (m).
    pub fn separation_at(&self, t: f64) -> f64 {
        self.right_at(t) - self.left_at(t)
    }

    /// Both towers' displacements and rates just after t (m, m/s), from the pieces that cover
    /// the time after it: where a held input takes a new value at t, the new one. None when
    /// the current piece starts after t (a communication point inside the step from t), which
    /// leaves the motion before it.
    pub fn motion_after(&self, t: f64) -> Option<((f64, f64), (f64, f64))> {
        if self.start > t + self.boundary_rounding(t) {
            return None;
        }
        let right = match self.lag {
            None => (self.right.at(t - self.start), self.right.rate),
            Some(lag) => self.left_history_motion(t - lag, Boundary::LaterPiece),
        };
        Some(((self.left_at(t), self.left.rate), right))
    }

    /// The tower separation just after t (m), as [`Self::motion_after`].
    pub fn separation_after(&self, t: f64) -> Option<f64> {
        self.motion_after(t).map(|(left, right)| right.0 - left.0)
    }

    /// How close to a piece boundary a delayed time near `t` counts as at it (s).
    fn boundary_rounding(&self, t: f64) -> f64 {
        BOUNDARY_TOLERANCE * self.lag.unwrap_or(0.0) + 8.0 * f64::EPSILON * t.abs()
    }

    /// Left displacement at a past or current time, from the piece that covered it. A time at
    /// a boundary between two pieces, within rounding, is the end of the earlier one: that is
    /// the value the left tower itself had at a node where a communication interval ended.
    /// Without the tolerance the choice followed the last bit of the importer's time points,
    /// and with held inputs the two pieces differ by a whole input step.
    fn left_history(&self, t: f64) -> f64 {
        self.left_history_motion(t, Boundary::EarlierPiece).0
    }

    /// Left displacement and rate at a past or current time (m, m/s), from the piece that
    /// covered it; a time at a boundary between two pieces, within rounding, reads the piece
    /// `boundary` says.
    fn left_history_motion(&self, t: f64, boundary: Boundary) -> (f64, f64) {
        let rounding = self.boundary_rounding(t);
        let current = match boundary {
            Boundary::EarlierPiece => {
                t - rounding > self.start || (self.history.is_empty() && t >= self.start)
            }
            Boundary::LaterPiece => t + rounding >= self.start,
        };
        if current {
            return (self.left_at(t), self.left.rate);
        }
        let i = match boundary {
            Boundary::EarlierPiece => self.history.partition_point(|&(start, _)| start < t - rounding),
            Boundary::LaterPiece => self.history.partition_point(|&(start, _)| start <= t + rounding),
        };
        match i.checked_sub(1).map(|i| self.history[i]) {
            Some((start, input)) => (input.at(t - start), input.rate),
            // Before the first piece: at rest at its first value.
            None => (self.history.front().map_or(self.left.value, |(_, input)| input.value), 0.0),
        }
    }

    /// Both towers' displacements and rates at t (m, m/s): of the current piece, the right one
    /// with a lag from the left one's past.
    pub fn motion_at(&self, t: f64) -> ((f64, f64), (f64, f64)) {
        let right = match self.lag {
            None => (self.right.at(t - self.start), self.right.rate),
            Some(lag) => self.left_history_motion(t - lag, Boundary::EarlierPiece),
        };
        ((self.left_at(t), self.left.rate), right)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two importers' grids that differ in the last bit of the communication points (fmpy's
    /// k h, libcosim's integer nanoseconds) give the lagged tower the same values: a delayed
    /// time at a boundary is the end of the earlier piece in both, also after pruning.
    #[test]
    fn the_lagged_tower_does_not_follow_the_last_bit_of_the_boundaries() {
        let (h, lag) = (0.005, 80.0 / 1000.0);
        let mut product = TowerMotion::new(Some(lag), 0.0);
        let mut nanoseconds = TowerMotion::new(Some(lag), 0.0);
        let mut differing_boundaries = 0;
        for k in 0..400u64 {
            let held = LinearInput { value: (k as f64 * 0.37).sin(), rate: 0.0 };
            let (a, b) = (k as f64 * h, (k * 5_000_000) as f64 / 1e9);
            differing_boundaries += usize::from(a != b);
            product.set_inputs(a, held, LinearInput::default());
            nanoseconds.set_inputs(b, held, LinearInput::default());
            let node = (k + 1) as f64 * h;
            assert_eq!(product.right_at(node), nanoseconds.right_at(node), "node {node}");
            product.forget_before(node);
            nanoseconds.forget_before(node);
        }
        assert!(differing_boundaries > 10, "the grids must differ somewhere: {differing_boundaries}");
    }

    /// Held inputs lag the ground by half the last interval (none before the first has
    /// ended); one rate makes the input linear from then on; taking a piece back restores both.
    #[test]
    fn a_held_input_lags_by_half_an_interval() {
        let held = |value| LinearInput { value, rate: 0.0 };
        let mut motion = TowerMotion::new(Some(0.08), 0.0);
        motion.set_inputs(0.0, held(0.0), held(0.0));
        assert_eq!(motion.hold_lag(0), 0.0);
        motion.set_inputs(0.01, held(1e-3), held(0.0));
        assert_eq!(motion.hold_lag(0), 0.005);
        motion.set_inputs(0.02, held(1e-3), held(0.0));
        assert_eq!(motion.hold_lag(0), 0.005, "the same value again: still held");
        let before = motion.piece();
        motion.set_inputs(0.025, LinearInput { value: 2e-3, rate: 0.1 }, held(0.0));
        assert_eq!(motion.hold_lag(0), 0.0, "a linear input");
        motion.revert_to(before);
        assert_eq!(motion.hold_lag(0), 0.005);
        motion.set_inputs(0.025, LinearInput { value: 2e-3, rate: 0.1 }, held(0.0));
        motion.set_inputs(0.03, held(1e-3), held(0.0));
        assert_eq!(motion.hold_lag(0), 0.0, "linear once, linear since");
    }
}
