//! The predictive layer behind one call: [`PreviewLayer::plan`] reads a view of the model at a
//! grid node and says for every mass what it may do in the next step (the module docs of
//! `preview` say how).

use super::guideway_forecast::{GuidewayForecast, MovingLoad};
use super::tower_forecast::{separation_forecast, vertical_forecast};
use super::tuning::{
    BACKSTOP_AUTHORITY, BAND_MARGIN, CEILING, FORECAST_DRIFT, JERK_PEAK_ALLOWANCE, MAX_MARGIN, MIN_MARGIN,
    PREVIEW_KNOTS, REST_FADE, REST_RESERVE,
};
use super::viability::{Corridor, Reach, ViabilityKernel, ANY_MOVE};
use crate::beam::{SupportMotion, SuspendedBeam};
use crate::control::{ConstraintLimits, Plan};
use crate::ground_motion::TowerMotion;
use crate::irregularity::RailProfile;
use crate::parameters::ControlParameters;
use crate::vehicle::MassState;

/// What the layer reads of the model at a grid node: the beam and its modal state, the masses
/// and their loads, the towers' inputs, the rail, the train's motion and the control.
pub(crate) struct PreviewView<'a> {
    /// The node's time t (s).
    pub time: f64,
    /// The beam.
    pub beam: &'a SuspendedBeam,
    /// Modal displacements and velocities at t.
    pub modal: (&'a [f64], &'a [f64]),
    /// The masses at t.
    pub masses: &'a [MassState],
    /// The load G + f of a mass on the beam (N).
    pub beam_load: &'a dyn Fn(&MassState) -> f64,
    /// Each mass's distance behind the first (m).
    pub offsets: &'a [f64],
    /// The first mass's position at t (m).
    pub front: f64,
    /// The train's speed (m/s).
    pub speed: f64,
    /// The towers' inputs so far, horizontal.
    pub ground: &'a TowerMotion,
    /// The towers' inputs so far, vertical.
    pub vertical: &'a TowerMotion,
    /// The towers' vertical motion the modal state is measured from.
    pub support: SupportMotion,
    /// The rail profile.
    pub profile: &'a RailProfile,
    /// The control parameters.
    pub control: &'a ControlParameters,
    /// The rule base's limits (the backstop's authority is a multiple of its B).
    pub limits: &'a ConstraintLimits,
    /// The internal step (s).
    pub step: f64,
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
    plans: Vec<Plan>,
}

/// One mass's situation for its plan: its state, what the forecast gives under it, the limits.
#[derive(Clone, Copy, Debug)]
struct MassOutlook<'a> {
    /// The mass now.
    state: &'a MassState,
    /// The guideway rate forecast under it at the horizon (m/s).
    final_rate: f64,
    /// The half-band left at the horizon (m).
    final_half: f64,
    /// The floor of the least peak (m/s^2).
    floor: f64,
    /// What the jerk bound lets it reach.
    reach: Reach,
}

impl PreviewLayer {
    /// The layer for `beam` and `masses` masses with a gap band of half-width `band` (m) and a
    /// horizon of `horizon` seconds.
    pub fn new(beam: &SuspendedBeam, masses: usize, band: f64, horizon: f64) -> Self {
        let knot = horizon / PREVIEW_KNOTS as f64;
        PreviewLayer {
            half_bands: vec![band; PREVIEW_KNOTS],
            forecast: GuidewayForecast::new(beam, knot, PREVIEW_KNOTS, masses),
            kernel: ViabilityKernel::new(knot, PREVIEW_KNOTS),
            loads: vec![MovingLoad { position: 0.0, load: 0.0 }; masses],
            tube: vec![Corridor::default(); PREVIEW_KNOTS],
            hints: vec![[None; 2]; masses],
            plans: vec![Plan::Reactive; masses],
        }
    }

    /// The last step's plan of each mass.
    pub fn plans(&self) -> &[Plan] {
        &self.plans
    }

    /// Plans every mass's first move from the model at the node of `view` (see the module
    /// docs of `preview`).
    pub fn plan(&mut self, view: &PreviewView<'_>) {
        let (speed, span) = (view.speed, view.beam.span);
        let horizon = self.forecast.knot() * PREVIEW_KNOTS as f64;
        // A mass on the span or within the horizon of its ends has a plan; one that has left
        // them behind returns to the LQR's comfort target at the jerk bound.
        let planned = |x: f64| x + speed * horizon >= 0.0 && x <= span + speed * horizon;
        let limits = view.limits;
        let release =
            Plan::Release { backstop: limits.max_acceleration.max(BACKSTOP_AUTHORITY * limits.braking) };
        let unplanned = |x: f64| if x > span { release } else { Plan::Reactive };
        if !view.offsets.iter().any(|offset| planned(view.front - offset)) {
            for (plan, offset) in self.plans.iter_mut().zip(view.offsets) {
                *plan = unplanned(view.front - offset);
            }
            return;
        }
        let activity = self.forecast_guideway(view);
        // Under resting ground a plan that a_max does not certify starts from a reserve.
        let reserve = REST_RESERVE + (1.0 - REST_RESERVE) * activity;
        for k in 0..view.offsets.len() {
            let x = self.loads[k].position;
            self.plans[k] = if planned(x) { self.plan_mass(k, view, reserve) } else { unplanned(x) };
        }
    }

    /// Forecasts the guideway under every mass and shrinks the band ahead by the forecast's
    /// margins; returns the ground's activity (1 while the inputs move, fading once they rest).
    fn forecast_guideway(&mut self, view: &PreviewView<'_>) -> f64 {
        for (load, (offset, s)) in self.loads.iter_mut().zip(view.offsets.iter().zip(view.masses)) {
            load.position = view.front - offset;
            load.load = (view.beam_load)(s);
        }
        let (t, ground, vertical, profile) = (view.time, view.ground, view.vertical, view.profile);
        let support = view.support;
        self.forecast.run(
            view.beam,
            view.modal,
            &self.loads,
            view.speed,
            (
                |ahead| separation_forecast(ground, t, ahead),
                |ahead| if ahead > 0.0 { vertical_forecast(vertical, t, ahead) } else { support },
            ),
            |x| profile.at(x),
        );
        let band = view.control.gap_band;
        // The inputs whose future is unknown rest once both components do.
        let rest = ground.at_rest_for(t).min(vertical.at_rest_for(t));
        let activity = libm::exp(-rest / REST_FADE);
        let knot = self.forecast.knot();
        for (j, half) in self.half_bands.iter_mut().enumerate() {
            *half = band - margin(band, (j + 1) as f64 * knot, activity);
        }
        activity
    }

    /// The plan of mass k: the moves of least peak that keep its band ahead, within the jerk
    /// bound unless that costs more than `JERK_PEAK_ALLOWANCE` times the least peak, and its
    /// ride target; with a floor of `reserve` a_max where a_max does not certify every move.
    fn plan_mass(&mut self, k: usize, view: &PreviewView<'_>, reserve: f64) -> Plan {
        fill_tube(&mut self.tube, self.forecast.heights(k), &self.half_bands);
        let control = view.control;
        let a_max = control.max_acceleration;
        let s = &view.masses[k];
        // A plan within the jerk bound: its first move within max_jerk dt of the acceleration
        // now, its later ones within max_jerk t.
        let reach = Reach { now: s.acceleration, jerk: control.max_jerk, first: view.step };
        let mut outlook = MassOutlook {
            state: s,
            final_rate: self.forecast.final_rate(k),
            final_half: self.half_bands[PREVIEW_KNOTS - 1],
            floor: a_max,
            reach,
        };
        let start = [s.displacement, s.velocity];
        let rates = |peak: f64| stoppable_rates(outlook.final_rate, peak, outlook.final_half);
        if reserve < 1.0 && !self.kernel.every_move_admissible(start, &self.tube, rates(a_max), a_max, reach)
        {
            outlook.floor = reserve * a_max;
        }
        let Some((peak, (low, high))) = self.least_peak_moves(k, &outlook, a_max) else {
            return Plan::Failed;
        };
        let ride = (control.ride_frequency > 0.0)
            .then(|| ride_target(&self.tube, (s.displacement, s.velocity), control.ride_frequency, a_max));
        let backstop = peak.max(BACKSTOP_AUTHORITY * view.limits.braking);
        let change = reach.jerk * view.step;
        let (near_low, near_high) = (reach.now - change, reach.now + change);
        if high >= near_low && low <= near_high {
            return Plan::Moves { low, high, ride, backstop };
        }
        let (low, high) =
            self.moves_in_reach(k, &outlook, peak, (near_low, near_high), (low, high), control.gap_band);
        Plan::Moves { low, high, ride, backstop }
    }

    /// The least peak and its first moves for mass k within the jerk bound; if a plan of any
    /// moves needs less than its peak over `JERK_PEAK_ALLOWANCE` (above a_max), the gap's
    /// safety wins over the jerk bound and that plan of the least peak is taken.
    fn least_peak_moves(
        &mut self,
        k: usize,
        outlook: &MassOutlook<'_>,
        a_max: f64,
    ) -> Option<(f64, (f64, f64))> {
        let s = outlook.state;
        let start = [s.displacement, s.velocity];
        let rates = |peak: f64| stoppable_rates(outlook.final_rate, peak, outlook.final_half);
        let (kernel, tube) = (&mut self.kernel, &self.tube);
        let [smooth_hint, any_hint] = &mut self.hints[k];
        let peaks = (outlook.floor, CEILING);
        let smooth = kernel.least_peak(start, tube, rates, peaks, outlook.reach, smooth_hint);
        let cheaper = |kernel: &mut ViabilityKernel, peak: f64| {
            let below = peak / JERK_PEAK_ALLOWANCE;
            below > a_max && kernel.first_moves(start, tube, rates(below), below, ANY_MOVE).is_some()
        };
        match smooth {
            Some((peak, moves)) if peak <= a_max || !cheaper(kernel, peak) => Some((peak, moves)),
            _ => kernel.least_peak(start, tube, rates, peaks, ANY_MOVE, any_hint),
        }
    }

    /// The plan's moves (`low`, `high`) are out of the jerk bound's reach `near` (a new forecast
    /// moved them): the margins against forecast error may yield for the step, the band itself
    /// may not. The moves that keep the band less `BAND_MARGIN` at the plan's `peak` contain the
    /// plan's; the jerk bound takes what it reaches of them, or their nearest move.
    fn moves_in_reach(
        &mut self,
        k: usize,
        outlook: &MassOutlook<'_>,
        peak: f64,
        (near_low, near_high): (f64, f64),
        (low, high): (f64, f64),
        band: f64,
    ) -> (f64, f64) {
        let s = outlook.state;
        let half = band * (1.0 - BAND_MARGIN);
        fill_tube(&mut self.tube, self.forecast.heights(k), &[half; PREVIEW_KNOTS]);
        let band_rates = stoppable_rates(outlook.final_rate, peak, half);
        match self.kernel.first_moves([s.displacement, s.velocity], &self.tube, band_rates, peak, ANY_MOVE) {
            Some((wide_low, wide_high)) => {
                (near_low.clamp(wide_low, wide_high), near_high.clamp(wide_low, wide_high))
            }
            None => (low, high),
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
