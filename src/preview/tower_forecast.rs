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

/// The forecast from one time t: what it needs of the inputs and estimates then, once.
#[derive(Clone, Copy, Debug)]
pub struct TowerForecast<'a> {
    knowledge: TowerKnowledge<'a>,
    t: f64,
    /// Per tower, its input at t less its estimate's forecast there (m): each forecast is its
    /// change from now added to the input now, as the beam's state is the response to the
    /// inputs as given.
    offsets: [f64; 2],
    /// Whether every input and estimate is zero, and so the whole forecast.
    still: bool,
}

impl<'a> TowerKnowledge<'a> {
    /// The forecast from `t`.
    pub fn from(self, t: f64) -> TowerForecast<'a> {
        let ((left_now, _), (right_now, _)) = self.inputs.motion_at(t);
        let offset = |channel: &ChannelEstimate, now: f64| now - channel.forecast(self.model, t, 0.0).0;
        let estimated = if self.inputs.lag().is_some() { 1 } else { 2 };
        TowerForecast {
            knowledge: self,
            t,
            offsets: [offset(&self.estimate[0], left_now), offset(&self.estimate[1], right_now)],
            still: self.inputs.is_zero() && self.estimate[..estimated].iter().all(ChannelEstimate::is_zero),
        }
    }
}

impl TowerForecast<'_> {
    /// Both towers' displacement and rate `ahead` seconds after t (m, m/s).
    pub fn motion_ahead(&self, ahead: f64) -> SupportMotion {
        if self.still {
            return SupportMotion::default();
        }
        let TowerKnowledge { inputs, estimate, model } = self.knowledge;
        // What the beam will be given: a held input lags the ground (`hold_lag`).
        let from = |tower: usize, ahead: f64| {
            let (d, v) = estimate[tower].forecast(model, self.t, (ahead - inputs.hold_lag(tower)).max(0.0));
            (self.offsets[tower] + d, v)
        };
        let right = match inputs.lag() {
            Some(lag) if ahead <= lag => inputs.motion_at(self.t + ahead).1,
            Some(lag) => from(0, ahead - lag),
            None => from(1, ahead),
        };
        SupportMotion { left: from(0, ahead), right }
    }

    /// The tower separation `ahead` seconds after t (m).
    pub fn separation_ahead(&self, ahead: f64) -> f64 {
        let motion = self.motion_ahead(ahead);
        motion.right.0 - motion.left.0
    }
}
