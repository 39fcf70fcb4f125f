//! The predictive layer behind one call: [`PreviewLayer::plan`] reads a view of the model at a
//! grid node and says for every mass what it may do in the next step (the module docs of
//! `preview` say how).

use super::guideway_forecast::{GuidewayForecast, MovingLoad};
use super::ride_program::{RidePlan, RideProgram, RideRequest, RideWeights};
use super::tower_estimate::{Discretisations, GroundEstimate, GroundModel};
use super::tower_forecast::TowerKnowledge;
use crate::beam::{SupportMotion, SuspendedBeam};
use crate::control::{ConstraintLimits, Plan};
use crate::ground_motion::TowerMotion;
use crate::irregularity::RailProfile;
use crate::parameters::{ControlParameters, PreviewTuning};
use crate::vehicle::MassState;
use serde::{Deserialize, Serialize};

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
    /// The layer's estimates of the tower inputs.
    pub estimate: &'a GroundEstimate,
    /// The towers' vertical motion the modal state is measured from.
    pub support: SupportMotion,
    /// The rail profile.
    pub profile: &'a RailProfile,
    /// The control parameters.
    pub control: &'a ControlParameters,
    /// The rule base's limits (the backstop's authority is a multiple of its B).
    pub limits: &'a ConstraintLimits,
}

/// What the layer carries from step to step in the model's state: its estimate of the towers'
/// motion, each mass's last plan (where the next program starts) and the word it holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PreviewState {
    /// The estimates of the tower inputs.
    pub ground: GroundEstimate,
    /// The jerks of each mass's last plan, K per mass (m/s^3).
    pub jerks: Vec<f64>,
    /// Each mass's word from the last plan, held until the next sample.
    pub plans: Vec<Plan>,
    /// The samples taken when the layer last planned (none yet: `None`).
    pub planned_at: Option<u64>,
}

impl PreviewState {
    /// Whether every number of the state is finite.
    pub fn is_finite(&self) -> bool {
        self.ground.is_finite() && self.jerks.iter().all(|j| j.is_finite())
    }
}

/// The layer's forecast, program and per-step buffers.
#[derive(Clone, Debug)]
pub(crate) struct PreviewLayer {
    tuning: PreviewTuning,
    /// The ground model of the tower estimates over the communication steps met so far.
    steps: Discretisations,
    forecast: GuidewayForecast,
    program: RideProgram,
    loads: Vec<MovingLoad>,
    /// The half-band left at each knot this step (m).
    half_bands: Vec<f64>,
    /// One mass's band at each knot (m).
    band: Vec<(f64, f64)>,
}

impl PreviewLayer {
    /// The layer of `control` for `beam` and `masses` masses.
    pub fn new(beam: &SuspendedBeam, masses: usize, control: &ControlParameters) -> Self {
        let tuning = control.preview.clone();
        let knots = tuning.knots;
        let knot = control.preview_horizon / knots as f64;
        let weights = RideWeights {
            jerk: tuning.jerk_weight,
            excess_acceleration: tuning.excess_acceleration_weight,
            excess_jerk: tuning.excess_jerk_weight,
            band: tuning.band_weight,
            rate: tuning.rate_weight,
        };
        PreviewLayer {
            steps: Discretisations::new(GroundModel::of(&tuning)),
            half_bands: vec![control.gap_band; knots],
            band: vec![(0.0, 0.0); knots],
            forecast: GuidewayForecast::new(beam, knot, knots, masses),
            program: RideProgram::new(knot, knots, weights),
            loads: vec![MovingLoad { position: 0.0, load: 0.0 }; masses],
            tuning,
        }
    }

    /// The layer's state at `time` for `masses` masses: the towers at rest, no plans yet.
    pub fn state_at_rest(&self, time: f64, masses: usize) -> PreviewState {
        PreviewState {
            ground: GroundEstimate::at_rest(self.steps.model(), time),
            jerks: vec![0.0; masses * self.tuning.knots],
            plans: vec![Plan::Reactive; masses],
            planned_at: None,
        }
    }

    /// Whether `state` is one of this layer for `masses` masses at the grid node `node_time` of
    /// steps of `step` seconds: also its next sample within a step and a period of the node, as
    /// `measure` leaves it (a state whose samples lag further would take them all at once).
    pub fn fits(&self, state: &PreviewState, masses: usize, node_time: f64, step: f64) -> bool {
        let slack = step + self.tuning.sample_period + SAMPLE_TOLERANCE;
        let next = state.ground.next_sample(self.tuning.sample_period);
        state.jerks.len() == masses * self.tuning.knots
            && state.plans.len() == masses
            && state.is_finite()
            && (next - node_time).abs() <= slack
    }

    /// Takes the samples due up to `time` into `estimate`, each the value there of the towers'
    /// current input pieces (`horizontal`, `vertical`; the right ones only when the right tower
    /// has inputs of its own). The samples are taken every `PreviewTuning::sample_period` on the
    /// layer's own grid, at the first node at or after each: neither the internal step nor how
    /// an importer cuts a piece into communication steps changes what the layer knows.
    pub fn measure(
        &mut self,
        estimate: &mut GroundEstimate,
        time: f64,
        horizontal: &TowerMotion,
        vertical: &TowerMotion,
    ) {
        let period = self.tuning.sample_period;
        let lagged = horizontal.lag().is_some();
        loop {
            let due = estimate.next_sample(period);
            if due > time + SAMPLE_TOLERANCE {
                return;
            }
            let [left, right] = &mut estimate.horizontal;
            let [left_vertical, right_vertical] = &mut estimate.vertical;
            left.measure(&mut self.steps, due, horizontal.left_at(due));
            left_vertical.measure(&mut self.steps, due, vertical.left_at(due));
            if !lagged {
                right.measure(&mut self.steps, due, horizontal.right_at(due));
                right_vertical.measure(&mut self.steps, due, vertical.right_at(due));
            }
            estimate.samples += 1;
        }
    }

    /// Plans every mass's moves until the next sample from the model at the node of `view` into
    /// `plans`, each program starting from the mass's last plan in `jerks` (see the module docs
    /// of `preview`).
    pub fn plan(&mut self, view: &PreviewView<'_>, jerks: &mut [f64], plans: &mut [Plan]) {
        let (speed, span) = (view.speed, view.beam.span);
        let knots = self.tuning.knots;
        let horizon = self.forecast.knot() * knots as f64;
        // A mass on the span or within the horizon of its ends has a plan; one that has left
        // them behind returns to the LQR's comfort target at the jerk bound.
        let planned = |x: f64| x + speed * horizon >= 0.0 && x <= span + speed * horizon;
        let limits = view.limits;
        let authority = self.tuning.backstop_authority;
        let release = Plan::Release { backstop: limits.max_acceleration.max(authority * limits.braking) };
        let unplanned = |x: f64| if x > span { release } else { Plan::Reactive };
        if !view.offsets.iter().any(|offset| planned(view.front - offset)) {
            for (plan, offset) in plans.iter_mut().zip(view.offsets) {
                *plan = unplanned(view.front - offset);
            }
            return;
        }
        self.forecast_guideway(view);
        for (k, plan) in jerks.chunks_exact_mut(knots).enumerate() {
            let x = self.loads[k].position;
            plans[k] = if planned(x) {
                self.plan_mass(k, view, plan)
            } else {
                // A mass out of reach starts its next plan afresh.
                plan.fill(0.0);
                unplanned(x)
            };
        }
    }

    /// Forecasts the guideway under every mass and shrinks the band ahead by the forecast's
    /// margins.
    fn forecast_guideway(&mut self, view: &PreviewView<'_>) {
        for (load, (offset, s)) in self.loads.iter_mut().zip(view.offsets.iter().zip(view.masses)) {
            load.position = view.front - offset;
            load.load = (view.beam_load)(s);
        }
        let (t, profile, support) = (view.time, view.profile, view.support);
        let model = self.steps.model();
        let horizontal =
            TowerKnowledge { inputs: view.ground, estimate: &view.estimate.horizontal, model }.from(t);
        let vertical =
            TowerKnowledge { inputs: view.vertical, estimate: &view.estimate.vertical, model }.from(t);
        self.forecast.run(
            view.beam,
            view.modal,
            &self.loads,
            view.speed,
            (
                |ahead| horizontal.separation_ahead(ahead),
                |ahead| if ahead > 0.0 { vertical.motion_ahead(ahead) } else { support },
            ),
            |x| profile.at(x),
        );
        let band = view.control.gap_band;
        let activity = self.activity(view);
        let knot = self.forecast.knot();
        for (j, half) in self.half_bands.iter_mut().enumerate() {
            *half = band - margin(&self.tuning, band, (j + 1) as f64 * knot, activity);
        }
    }

    /// The ground's activity: the recent r.m.s. of the estimated velocity of the inputs whose
    /// future is unknown (the left ones, and the right ones without a lag) over
    /// `moving_velocity`, at most 1; a continuous function of the samples.
    fn activity(&self, view: &PreviewView<'_>) -> f64 {
        let estimate = view.estimate;
        let inputs = if view.ground.lag().is_some() { 1 } else { 2 };
        let recent = estimate.horizontal[..inputs]
            .iter()
            .chain(&estimate.vertical[..inputs])
            .map(|channel| channel.recent_velocity())
            .fold(0.0, f64::max);
        (recent / self.tuning.moving_velocity).min(1.0)
    }

    /// The plan of mass k: the program's ride from its state through the band ahead, from its
    /// last plan `jerks`; the move is the plan's acceleration at the end of the step.
    fn plan_mass(&mut self, k: usize, view: &PreviewView<'_>, jerks: &mut [f64]) -> Plan {
        let control = view.control;
        let heights = self.forecast.heights(k);
        for ((band, &z), &half) in self.band.iter_mut().zip(heights).zip(&self.half_bands) {
            *band = (z - half, z + half);
        }
        let a_max = control.max_acceleration;
        let s = &view.masses[k];
        let last_half = self.half_bands[self.tuning.knots - 1];
        let (lowest, highest) = self
            .band
            .iter()
            .fold((f64::NEG_INFINITY, f64::INFINITY), |(lo, hi), b| (lo.max(b.0), hi.min(b.1)));
        let request = RideRequest {
            start: [s.displacement, s.velocity, s.acceleration],
            band: &self.band,
            still: 0.5 * (lowest + highest),
            final_rates: stoppable_rates(self.forecast.final_rate(k), a_max, last_half),
            max_acceleration: a_max,
            max_jerk: control.max_jerk,
            half_band: control.gap_band,
            ride_frequency: 2.0 * std::f64::consts::PI * control.ride_frequency,
        };
        shift_plan(jerks, self.tuning.sample_period / self.forecast.knot());
        let RidePlan { first_jerk, peak, band_excess, .. } = self.program.solve(&request, jerks);
        Plan::Follow {
            jerk: held_jerk(first_jerk, control.max_jerk, self.tuning.jerk_leakage),
            backstop: peak.max(self.tuning.backstop_authority * view.limits.braking),
            leaves_band: band_excess > self.tuning.min_margin,
        }
    }
}

/// A sample due this close after a node (s) is taken there: importers' communication points
/// and the grid's nodes differ from the sample grid in their last bits.
const SAMPLE_TOLERANCE: f64 = 1e-9;

/// The margin (m) at `ahead` seconds for a band of half-width `band`, the part against the
/// ground's unknown future weighted by `activity` (1 while the ground moves).
fn margin(tuning: &PreviewTuning, band: f64, ahead: f64, activity: f64) -> f64 {
    let drift = activity * 0.5 * tuning.forecast_drift * ahead * ahead;
    (tuning.min_margin * band + drift).min(tuning.max_margin * band)
}

/// The jerk a mass takes of its plan's first jerk `planned` under the bound `bound`: the program
/// holds the bound by a penalty, which leaks; a leak up to `leakage` times the bound is cut at
/// the bound, and a plan that needs more (the band asks for it) keeps what it needs beyond that,
/// so that the jerk taken is a continuous, monotone function of the plan's.
fn held_jerk(planned: f64, bound: f64, leakage: f64) -> f64 {
    let size = planned.abs();
    let taken = if size <= bound { size } else { bound + (size - (1.0 + leakage) * bound).max(0.0) };
    taken.copysign(planned)
}

/// The last plan's jerks, one per knot, as seen `shift` knots later: the start of the
/// next program, which its minimiser does not depend on, nearer to it than the plan unmoved.
fn shift_plan(jerks: &mut [f64], shift: f64) {
    let last = jerks.len() - 1;
    for i in 0..=last {
        let at = i as f64 + shift;
        // libm's floor, not the platform's: the same bits on every platform.
        let whole = libm::floor(at);
        let (whole, part) = (whole as usize, at - whole);
        let (here, next) = (jerks[whole.min(last)], jerks[(whole + 1).min(last)]);
        jerks[i] = here + part * (next - here);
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_leak_past_the_jerk_bound_is_cut_and_a_larger_need_kept_continuously() {
        assert_eq!(held_jerk(-30.0, 40.0, 0.25), -30.0);
        assert_eq!(held_jerk(45.0, 40.0, 0.25), 40.0);
        assert_eq!(held_jerk(-50.0, 40.0, 0.25), -40.0);
        assert_eq!(held_jerk(60.0, 40.0, 0.25), 50.0);
        let near = |j: f64| held_jerk(j, 40.0, 0.25);
        assert!(
            (near(50.0 + 1e-12) - near(50.0)).abs() <= 2e-12 && (near(40.0 + 1e-12) - 40.0).abs() < 1e-11
        );
    }

    #[test]
    fn the_horizon_may_end_at_the_guideway_rate_or_at_rest() {
        let spare = (0.5f64 * 0.01).sqrt();
        assert_eq!(stoppable_rates(0.3, 0.5, 0.01), (-spare, 0.3 + spare));
        assert_eq!(stoppable_rates(-0.3, 0.5, 0.01), (-0.3 - spare, spare));
    }
}
