//! The predictive constraint layer (issue 13): at every internal step, the guideway ahead of
//! each mass is forecast over `control.previewHorizon` from the model's own state
//! (`forecast`), and the accelerations the mass may take now, so that a motion of the smallest
//! peak acceleration (at least a_max, below it under resting ground) keeps its gap in the band
//! to the horizon, are found as an interval (`viability`). The plan's moves stay within the
//! reach of the jerk bound `control.maxJerk` (`viability::Reach`) unless that needs more than
//! 1.2 times the least peak of an unbounded plan. The corrector then takes the ride target, moved by at most
//! `control.maxJerk` dt from the last acceleration, and clamped to that interval (the interval
//! wins: it is the gap's safety). Where a new forecast moves the plan's moves out of the jerk
//! bound's reach, the margins against forecast error yield for the step: the interval becomes
//! what the bound reaches of the moves that keep the band less `BAND_MARGIN` at the same peak
//! (or the nearest of them). A mass for which no plan exists up to the ceiling peak falls back
//! to the reactive rule base for the step, and the step is counted. The forecast can be wrong by
//! more than its margins (strong shaking at 1-2 Hz, which no extrapolation of the towers sees
//! coming): a backstop then holds the band in the corrector (`ConstraintLimits::backstop`), the
//! reactive gap rule at several times its authority, which acts only in the last steps before
//! the gap would leave the band.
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
//! (`REST_RESERVE`), so that the horizon's next swing finds a reserve. The constants are the best of a sweep on the section 6.5 scenarios
//! (BENCHMARKS.md section 8).

use crate::forecast::{GuidewayForecast, MovingLoad};
use crate::simulation::Simulation;
use crate::viability::{Corridor, Reach, ViabilityKernel, ANY_MOVE};

/// Knots of a plan over the horizon.
pub const PREVIEW_KNOTS: usize = 16;
/// The unknown acceleration (m/s^2) of the guideway the margin of the band allows for.
const FORECAST_DRIFT: f64 = 0.25;
/// The margin at every knot, a fraction of the band: the gap between knots and the first
/// knot's forecast error.
const MIN_MARGIN: f64 = 0.04;
/// The largest margin, a fraction of the band (reached at 0.24 s of lead under moving ground):
/// a band shrunk further only ties the mass closer to a forecast that may be wrong by more than
/// the band.
const MAX_MARGIN: f64 = 0.4;
/// How much more than the least peak a plan within the jerk bound may need (above a_max).
const JERK_PEAK_ALLOWANCE: f64 = 1.2;
/// The margin of the band, a fraction of it, that the jerk bound may not take (the gap between
/// knots): where the plan's moves are out of the bound's reach, only this one is kept.
const BAND_MARGIN: f64 = 0.02;
/// How fast the margin against the unknown ground motion fades once the inputs whose future is
/// unknown rest (s): margins follow the ground's recent activity, not only the lead time.
const REST_FADE: f64 = 0.1;
/// The floor of a plan's least peak under resting ground, a fraction of a_max, unless every
/// move within a_max is certified admissible: the forecast is then exact but for the loads, and
/// a mass that rides the edge of what a_max admits has nothing left when the horizon brings a
/// new swing of the guideway.
const REST_RESERVE: f64 = 0.2;
/// The highest peak acceleration a plan may use (m/s^2): beyond it the reactive law takes over.
const CEILING: f64 = 50.0;

/// What the layer says for one mass in a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Plan {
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
        /// The plan's peak acceleration (m/s^2): the backstop's authority where it is larger.
        peak: f64,
    },
    /// Past the bridge and its horizon: the LQR's comfort target, reached at the jerk bound.
    Release,
    /// No plan up to the ceiling: the reactive rule base applies, and the step is counted.
    Failed,
}

/// The layer's forecast, kernel and per-step buffers.
#[derive(Clone, Debug)]
pub(crate) struct PreviewLayer {
    forecast: GuidewayForecast,
    kernel: ViabilityKernel,
    loads: Vec<MovingLoad>,
    tube: Vec<Corridor>,
    /// The half-band left at each knot this step (m).
    half_bands: Vec<f64>,
    /// Where each mass's two least-peak searches (within the jerk reach, any moves) ended last
    /// step: where they start (their results do not depend on it).
    hints: Vec<[Option<u32>; 2]>,
    /// This step's plan of each mass.
    pub plans: Vec<Plan>,
}

impl PreviewLayer {
    /// The layer for `sim`'s beam and masses with a horizon of `horizon` seconds.
    pub fn new(sim: &Simulation, horizon: f64) -> Self {
        let knot = horizon / PREVIEW_KNOTS as f64;
        let k = sim.offsets.len();
        let band = sim.parameters.control.gap_band;
        PreviewLayer {
            half_bands: vec![band; PREVIEW_KNOTS],
            forecast: GuidewayForecast::new(&sim.beam, knot, PREVIEW_KNOTS, k),
            kernel: ViabilityKernel::new(knot, PREVIEW_KNOTS),
            loads: vec![MovingLoad { position: 0.0, load: 0.0 }; k],
            tube: vec![Corridor::default(); PREVIEW_KNOTS],
            hints: vec![[None; 2]; k],
            plans: vec![Plan::Reactive; k],
        }
    }
}

/// The margin (m) at `ahead` seconds for a band of half-width `band`, the part against the
/// ground's unknown future weighted by `activity` (1 while the ground moves).
fn margin(band: f64, ahead: f64, activity: f64) -> f64 {
    (MIN_MARGIN * band + activity * 0.5 * FORECAST_DRIFT * ahead * ahead).min(MAX_MARGIN * band)
}

/// The band around the forecast heights with the half-width of each knot.
fn fill_tube(tube: &mut [Corridor], heights: &[f64], halves: &[f64]) {
    for ((corridor, &z), &half) in tube.iter_mut().zip(heights).zip(halves) {
        *corridor = Corridor { lower: z - half, upper: z + half };
    }
}

/// The rates at the horizon from which a mass can still stop, with `peak` inside what is left
/// of the band there (`half`), relative to a guideway that goes on at its `final_rate` or one
/// that stops: beyond the horizon the gap must stay in the band too, and a bridge's guideway,
/// bounded, turns (it does not keep the rate it has at the horizon).
fn stoppable_rates(final_rate: f64, peak: f64, half: f64) -> (f64, f64) {
    let spare = (peak * half).sqrt();
    (final_rate.min(0.0) - spare, final_rate.max(0.0) + spare)
}

/// The ride target (m/s^2) of a mass at `(height, rate)`: a critically damped approach, at
/// `frequency` (Hz), of rest at the height the `tube` admits with the least excursion, the
/// middle of [highest lower edge, lowest upper edge] (inside every knot's band if the band ahead
/// admits a still mass; else the height that leaves it least); clamped to +-`a_max`.
fn ride_target(tube: &[Corridor], (height, rate): (f64, f64), frequency: f64, a_max: f64) -> f64 {
    let (lowest, highest) = tube
        .iter()
        .fold((f64::NEG_INFINITY, f64::INFINITY), |(lo, hi), c| (lo.max(c.lower), hi.min(c.upper)));
    let still = 0.5 * (lowest + highest);
    let omega = 2.0 * std::f64::consts::PI * frequency;
    (-omega * omega * (height - still) - 2.0 * omega * rate).clamp(-a_max, a_max)
}

impl Simulation {
    /// Plans every mass's first move from the state at node time t (see the module docs).
    pub(crate) fn plan_preview(&mut self, t: f64) {
        let Some(mut layer) = self.preview.take() else { return };
        let p = &self.parameters;
        let (speed, span) = (p.train.speed, self.beam.span);
        let horizon = layer.forecast.knot() * PREVIEW_KNOTS as f64;
        let front = p.train.speed * (t - p.train.entry_time);
        // A mass on the span or within the horizon of its ends has a plan; one that has left
        // them behind returns to the LQR's comfort target at the jerk bound.
        let planned = |x: f64| x + speed * horizon >= 0.0 && x <= span + speed * horizon;
        let unplanned = |x: f64| if x > span { Plan::Release } else { Plan::Reactive };
        if !self.offsets.iter().any(|offset| planned(front - offset)) {
            for (plan, offset) in layer.plans.iter_mut().zip(&self.offsets) {
                *plan = unplanned(front - offset);
            }
            self.preview = Some(layer);
            return;
        }
        for (load, (offset, s)) in layer.loads.iter_mut().zip(self.offsets.iter().zip(&self.state.masses)) {
            load.position = front - offset;
            load.load = self.beam_load(s);
        }
        let ground = &self.state.ground;
        let profile = &self.profile;
        layer.forecast.run(
            &self.beam,
            (&self.state.q, &self.state.qd),
            &layer.loads,
            speed,
            |ahead| ground.separation_forecast(t, ahead),
            |x| profile.at(x),
        );
        let (a_max, band) = (p.control.max_acceleration, p.control.gap_band);
        let ride_frequency = p.control.ride_frequency;
        let activity = libm::exp(-ground.at_rest_for(t) / REST_FADE);
        // Under resting ground a plan that a_max does not certify starts from a reserve.
        let reserve = REST_RESERVE + (1.0 - REST_RESERVE) * activity;
        let knot = layer.forecast.knot();
        for (j, half) in layer.half_bands.iter_mut().enumerate() {
            *half = band - margin(band, (j + 1) as f64 * knot, activity);
        }
        let final_half = layer.half_bands[PREVIEW_KNOTS - 1];
        for k in 0..self.offsets.len() {
            let x = layer.loads[k].position;
            if !planned(x) {
                layer.plans[k] = unplanned(x);
                continue;
            }
            fill_tube(&mut layer.tube, layer.forecast.heights(k), &layer.half_bands);
            let final_rate = layer.forecast.final_rate(k);
            let rates = |peak: f64| stoppable_rates(final_rate, peak, final_half);
            let s = &self.state.masses[k];
            let start = [s.displacement, s.velocity];
            // First a plan within the jerk bound (its first move within max_jerk dt of the
            // acceleration now, its later ones within max_jerk t); if a plan of any moves needs
            // less than its peak over `JERK_PEAK_ALLOWANCE` (above a_max), the gap's safety wins
            // over the jerk bound and that plan of the least peak is taken.
            let reach = Reach { now: s.acceleration, jerk: p.control.max_jerk, first: self.step };
            let kernel = &mut layer.kernel;
            let [smooth_hint, any_hint] = &mut layer.hints[k];
            let certified = |kernel: &ViabilityKernel| {
                kernel.every_move_admissible(start, &layer.tube, rates(a_max), a_max, reach)
            };
            let floor = if reserve < 1.0 && !certified(kernel) { reserve * a_max } else { a_max };
            let smooth = kernel.least_peak(start, &layer.tube, rates, (floor, CEILING), reach, smooth_hint);
            let cheaper = |kernel: &mut ViabilityKernel, peak: f64| {
                let below = peak / JERK_PEAK_ALLOWANCE;
                below > a_max
                    && kernel.first_moves(start, &layer.tube, rates(below), below, ANY_MOVE).is_some()
            };
            let plan = match smooth {
                Some((peak, moves)) if peak <= a_max || !cheaper(kernel, peak) => Some((peak, moves)),
                _ => kernel.least_peak(start, &layer.tube, rates, (floor, CEILING), ANY_MOVE, any_hint),
            };
            let Some((peak, (low, high))) = plan else {
                layer.plans[k] = Plan::Failed;
                continue;
            };
            let ride = (ride_frequency > 0.0)
                .then(|| ride_target(&layer.tube, (s.displacement, s.velocity), ride_frequency, a_max));
            let change = reach.jerk * self.step;
            let (near_low, near_high) = (reach.now - change, reach.now + change);
            if high >= near_low && low <= near_high {
                layer.plans[k] = Plan::Moves { low, high, ride, peak };
                continue;
            }
            // The plan's moves are out of the jerk bound's reach (a new forecast moved them): the
            // margins against forecast error may yield for the step, the band itself may not.
            // The moves that keep the band less `BAND_MARGIN` at the plan's peak contain the
            // plan's; the jerk bound takes what it reaches of them, or their nearest move.
            let half = band * (1.0 - BAND_MARGIN);
            fill_tube(&mut layer.tube, layer.forecast.heights(k), &[half; PREVIEW_KNOTS]);
            let band_rates = stoppable_rates(final_rate, peak, half);
            let (low, high) = match kernel.first_moves(start, &layer.tube, band_rates, peak, ANY_MOVE) {
                Some((wide_low, wide_high)) => {
                    (near_low.clamp(wide_low, wide_high), near_high.clamp(wide_low, wide_high))
                }
                None => (low, high),
            };
            layer.plans[k] = Plan::Moves { low, high, ride, peak };
        }
        self.preview = Some(layer);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tube(bands: &[(f64, f64)]) -> Vec<Corridor> {
        bands.iter().map(|&(lower, upper)| Corridor { lower, upper }).collect()
    }

    #[test]
    fn the_ride_target_rests_where_every_knot_of_the_band_admits_a_still_mass() {
        // The band swings from [-0.03, 0.01] to [-0.01, 0.03]: a still mass fits in [-0.01, 0.01]
        // and its middle, 0, is where the target rests; above it the target pulls down by
        // omega^2 times the offset, and a rate is damped at 2 omega.
        let band = tube(&[(-0.03, 0.01), (-0.02, 0.02), (-0.01, 0.03), (-0.02, 0.02)]);
        let omega = 2.0 * std::f64::consts::PI * 0.8;
        assert_eq!(ride_target(&band, (0.0, 0.0), 0.8, 0.5), 0.0);
        let above = ride_target(&band, (0.004, 0.0), 0.8, 0.5);
        assert!((above + omega * omega * 0.004).abs() < 1e-12, "{above}");
        let rising = ride_target(&band, (0.0, 0.01), 0.8, 0.5);
        assert!((rising + 2.0 * omega * 0.01).abs() < 1e-12, "{rising}");
        assert_eq!(ride_target(&band, (0.2, 0.0), 0.8, 0.5), -0.5, "clamped to a_max");
    }

    #[test]
    fn where_the_band_swings_wider_than_itself_the_ride_target_rests_in_the_middle_of_the_swing() {
        // Highest lower edge 0.01, lowest upper edge -0.01: no still mass keeps the band, and the
        // height that leaves it least is their middle, 0.
        let band = tube(&[(-0.03, -0.01), (0.01, 0.05)]);
        assert_eq!(ride_target(&band, (0.0, 0.0), 1.0, 0.5), 0.0);
        assert!(ride_target(&band, (-0.001, 0.0), 1.0, 0.5) > 0.0);
    }

    #[test]
    fn the_horizon_may_end_at_the_guideway_rate_or_at_rest() {
        let spare = (0.5f64 * 0.01).sqrt();
        assert_eq!(stoppable_rates(0.3, 0.5, 0.01), (-spare, 0.3 + spare));
        assert_eq!(stoppable_rates(-0.3, 0.5, 0.01), (-0.3 - spare, spare));
    }
}
