//! The towers' motion ahead as the predictive layer forecasts it (`TowerKnowledge`): the left
//! tower (and the right one without a lag) from its estimate (`tower_estimate`), the right one,
//! with wave passage, the left one's inputs for the first L / c of the horizon, as they were
//! given (that part of the future is known); a held input's forecast lags the ground's by half
//! an interval, as the beam will be given it.

use super::tower_estimate::{ChannelEstimate, GroundModel};
use crate::beam::SupportMotion;
use crate::ground_motion::TowerMotion;

/// What the layer knows of one component of the towers' motion (horizontal or vertical).
#[derive(Clone, Copy, Debug)]
pub struct TowerKnowledge<'a> {
    /// The inputs given so far.
    pub inputs: &'a TowerMotion,
    /// The estimates of the left and right inputs (the right one unused with a lag).
    pub estimate: &'a [ChannelEstimate; 2],
    /// The ground model of the estimates.
    pub model: &'a GroundModel,
}

impl TowerKnowledge<'_> {
    /// Both towers' displacement and rate `ahead` seconds after t (m, m/s).
    pub fn motion_ahead(&self, t: f64, ahead: f64) -> SupportMotion {
        // Each estimate's forecast is its change from now added to the input now: the beam's
        // state is the response to the inputs as given, so the forecast continues from them.
        let ((left_now, _), (right_now, _)) = self.inputs.motion_at(t);
        let from = |channel: &ChannelEstimate, now: f64, ahead: f64| {
            let (d, v) = channel.forecast(self.model, t, ahead);
            (now + d - channel.forecast(self.model, t, 0.0).0, v)
        };
        // What the beam will be given: a held input lags the ground (`hold_lag`).
        let lagged = |tower: usize, ahead: f64| (ahead - self.inputs.hold_lag(tower)).max(0.0);
        let left = |ahead: f64| from(&self.estimate[0], left_now, lagged(0, ahead));
        let right = match self.inputs.lag() {
            Some(lag) if ahead <= lag => self.inputs.motion_at(t + ahead).1,
            Some(lag) => left(ahead - lag),
            None => from(&self.estimate[1], right_now, lagged(1, ahead)),
        };
        SupportMotion { left: left(ahead), right }
    }

    /// The tower separation `ahead` seconds after t (m).
    pub fn separation_ahead(&self, t: f64, ahead: f64) -> f64 {
        let motion = self.motion_ahead(t, ahead);
        motion.right.0 - motion.left.0
    }
}
