//! The predictive layer's tuning, in one place: each value is the best of a sweep on the
//! section 6.5 scenarios (TAP017 EW at 150-350 km/h and c = 500 m/s, the 0.1 m tower pulse and
//! its placements, a bridge vibrating freely), the backstop's authority and the margin cap also
//! on El Centro 1940 rows (BENCHMARKS.md section 8 gives the sweeps).

/// Knots of a plan over the horizon.
pub const PREVIEW_KNOTS: usize = 16;
/// The unknown acceleration (m/s^2) of the guideway the margin of the band allows for.
pub const FORECAST_DRIFT: f64 = 0.25;
/// The margin at every knot, a fraction of the band: the gap between knots and the first
/// knot's forecast error.
pub const MIN_MARGIN: f64 = 0.04;
/// The largest margin, a fraction of the band (reached at 0.24 s of lead under moving ground):
/// a band shrunk further only ties the mass closer to a forecast that may be wrong by more than
/// the band.
pub const MAX_MARGIN: f64 = 0.4;
/// How much more than the least peak a plan within the jerk bound may need (above a_max).
pub const JERK_PEAK_ALLOWANCE: f64 = 1.2;
/// The margin of the band, a fraction of it, that the jerk bound may not take (the gap between
/// knots): where the plan's moves are out of the bound's reach, only this one is kept.
pub const BAND_MARGIN: f64 = 0.02;
/// How fast the margin against the unknown ground motion fades once the inputs whose future is
/// unknown rest (s): margins follow the ground's recent activity, not only the lead time.
pub const REST_FADE: f64 = 0.1;
/// The floor of a plan's least peak under resting ground, a fraction of a_max, unless every
/// move within a_max is certified admissible: the forecast is then exact but for the loads, and
/// a mass that rides the edge of what a_max admits has nothing left when the horizon brings a
/// new swing of the guideway.
pub const REST_RESERVE: f64 = 0.2;
/// The highest peak acceleration a plan may use (m/s^2): beyond it the reactive law takes over.
pub const CEILING: f64 = 50.0;
/// The authority of the backstop, a multiple of the reactive rule's B: the stopping curve it
/// holds is met only in the last steps before the gap would leave the band, where the guideway
/// has strayed from the layer's forecast.
pub const BACKSTOP_AUTHORITY: f64 = 5.0;
/// How long the extrapolation of a tower holds on to the ground's present acceleration (s): it
/// fades as e^(-e / T). Ground motion does not keep an acceleration over a horizon of 0.4 s (a
/// 0.1 m pulse of 1 s, extrapolated at constant acceleration, put the guideway 0.08 m off at
/// 0.4 s).
pub const ACCELERATION_MEMORY: f64 = 0.5;
