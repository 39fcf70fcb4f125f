//! The predictive constraint layer (issue 13): at every internal step, the guideway ahead of each
//! mass is forecast over `control.previewHorizon` from the model's own state (`guideway_forecast`,
//! with the towers ahead from `tower_forecast`), and the accelerations the mass may take now, so
//! that a motion of the smallest peak acceleration (at least a_max, below it under resting ground)
//! keeps its gap in the band to the horizon, are found as an interval (`viability`). The plan's
//! moves stay within the reach of the jerk bound `control.maxJerk` (`viability::Reach`) unless that
//! needs more than 1.2 times the least peak of an unbounded plan. The corrector then takes the ride
//! target, moved by at most `control.maxJerk` dt from the last acceleration, and clamped to that
//! interval (the interval wins: it is the gap's safety). Where a new forecast moves the plan's
//! moves out of the jerk bound's reach, the margins against forecast error yield for the step: the
//! interval becomes what the bound reaches of the moves that keep the band less `BAND_MARGIN` at
//! the same peak (or the nearest of them). A mass for which no plan exists up to the ceiling peak
//! falls back to the reactive rule base for the step, and the step is counted. The forecast can be
//! wrong by more than its margins (strong shaking at 1-2 Hz, which no extrapolation of the towers
//! sees coming): a backstop then holds the band in the corrector (`ConstraintLimits::backstop`, its
//! authority in the plan), the reactive gap rule at several times its authority, which acts only in
//! the last steps before the gap would leave the band.
//!
//! The ride target is a comfort objective over the horizon: rest at the height the band ahead
//! admits with the least excursion (`ride_target`), approached critically damped at
//! `control.rideFrequency`. The LQR's own target, the nominal gap, follows the guideway, and
//! where the guideway swings nearly the band's width (a bridge vibrating under the train) a
//! mass that follows it spends its acceleration on motion the band did not ask for; the bound
//! of section 6.5 rides nearly still through it. `control.rideFrequency` = 0 takes the LQR's
//! comfort target (clamped to a_max) instead. The plan covers the approach and the exit within
//! a horizon of the span's ends; past the exit the mass returns to the LQR's target at the
//! jerk bound.
//!
//! The band is shrunk ahead by the forecast's expected error: the unknown future of the ground
//! motion makes the forecast drift like an unknown constant acceleration of the guideway, so the
//! margin grows as tau^2 / 2 times `FORECAST_DRIFT`, from 4 % of the band (between knots) up to
//! 40 % of it (`margin`). That part follows the ground's recent activity: once the inputs whose
//! future is unknown rest (`TowerMotion::at_rest_for`), it fades in `REST_FADE`, so that a
//! bridge vibrating freely under still ground is met with the whole band less 4 %. The floor of
//! the least peak follows it too: under resting ground, unless every move within a_max is
//! certified admissible, the plan is the one of least peak from a fifth of a_max
//! (`REST_RESERVE`), so that the horizon's next swing finds a reserve. The constants are in
//! `tuning`, each the best of a sweep on the section 6.5 scenarios (BENCHMARKS.md section 8).
//!
//! The layer reads the model through one read-only view (`PreviewView`: beam, modal state,
//! masses and loads, towers, rail, control) and returns a `control::Plan` per mass; it knows
//! nothing of the simulation that calls it, nor of the corrector that applies the plans.

pub mod guideway_forecast;
mod layer;
pub mod tower_forecast;
pub mod tuning;
pub mod viability;

pub use guideway_forecast::{GuidewayForecast, MovingLoad};
pub(crate) use layer::{PreviewLayer, PreviewView};
