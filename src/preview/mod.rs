//! The predictive constraint layer (issues 13 and 26): at every internal step, the guideway
//! ahead of each mass is forecast over `control.previewHorizon` from the model's own state
//! (`guideway_forecast`, with the towers ahead from `tower_forecast`), and each mass's ride over
//! the horizon is the minimiser of a convex program (`ride_program`). The layer plans once per
//! sample of the towers' inputs (`PreviewTuning::sample_period`, on its own grid) and each mass
//! holds its plan's first jerk until the next (`control::Plan::Follow`): a sampled-data
//! controller, which the internal step does not change.
//!
//! What the layer knows of the towers: each tower input is a measurement, once per
//! communication point, of a ground that moves as a Kanai-Tajimi process, and a Kalman filter
//! keeps the estimate of its displacement, velocity and soil-filter state (`tower_estimate`).
//! Only the values at the communication points are measured, not the rates an importer may
//! send: held and linear inputs give the layer the same knowledge, and the internal step cannot
//! change it. A held input reaches the beam half an interval behind the ground on average, and
//! the forecast of what the beam will be given lags by as much (`TowerMotion::hold_lag`). The
//! right tower is known for L / c ahead by the wave passage (the left one's inputs
//! as given); beyond that, and for the left tower, the forecast is the estimate's conditional
//! mean, continued from the inputs as given now (the beam's state is their response).
//!
//! The ride program: the mass is a triple integrator driven by one jerk per knot (K =
//! `PreviewTuning::knots` over the horizon), from its state now. Its cost is a sum of weighted
//! squared distances of affine values of the jerks from intervals: comfort a^2, the tracking of
//! the still height (the middle of what the band ahead admits of a still mass: omega^4 (y -
//! still)^2 and a rate term, omega = 2 pi `control.rideFrequency`), a small jerk term, and heavy
//! terms beyond a_max, beyond `control.maxJerk`, outside the band at each knot and outside the
//! rates at the horizon from which the mass can still stop. The cost is strongly convex and piecewise quadratic: its minimiser is
//! unique and Lipschitz in the forecast, so a change of the data by round-off moves the first
//! move by round-off (no decision switches). Newton's method with an exact line search,
//! warm-started from the last plan moved on by a sample, ends where a full step keeps the
//! active set: there the minimiser is exact up to rounding.
//!
//! The band is shrunk ahead by the forecast's expected error: the unknown future of the ground
//! makes the forecast drift like an unknown constant acceleration of the guideway, so the
//! margin grows as tau^2 / 2 times `PreviewTuning::forecast_drift`, from `min_margin` of the
//! band up to `max_margin`, in proportion to the ground's recent activity (the estimated
//! velocity's recent r.m.s. over `moving_velocity`, remembered for `rest_fade`): a continuous
//! function of the samples, so that a bridge vibrating freely under still ground is met with
//! the whole band less `min_margin`. Where the forecast is wrong by more than its margins
//! (strong shaking at 1-2 Hz), a backstop holds the band in the corrector
//! (`ConstraintLimits::backstop`): the reactive gap rule at `backstop_authority` times its
//! authority, acting only in the last steps before the gap would leave the band. Every tuning
//! value is in `parameters::PreviewTuning`, each with the scenarios it was chosen on.
//!
//! The plan covers the approach and the exit within a horizon of the span's ends; past the
//! exit the mass returns to the LQR's target at the jerk bound. The layer reads the model
//! through one read-only view (`PreviewView`: beam, modal state, masses and loads, towers, the
//! layer's estimates, rail, control) and returns a `control::Plan` per mass; it knows nothing
//! of the simulation that calls it, nor of the corrector that applies the plans.

pub mod guideway_forecast;
mod layer;
pub mod ride_program;
pub mod tower_estimate;
pub mod tower_forecast;

pub use guideway_forecast::{GuidewayForecast, MovingLoad};
pub use layer::PreviewState;
pub(crate) use layer::{PreviewLayer, PreviewView};
