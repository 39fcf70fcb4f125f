//! What the crossing shows, as data: the outputs of a mass, the state between grid nodes, the
//! running maxima over the crossing window and the filters of the reported quantities
//! (`outputs` computes them).

use crate::beam::{SupportMotion, SuspendedBeam};
use crate::control::Rule;
use crate::filters::{self, Cascade};
use crate::newmark::DenseOutput;
use crate::vehicle::{integrate_error, MassState};
use serde::{Deserialize, Serialize};

/// Number of beam output stations x/L = j/20, j = 1..19.
pub const STATIONS: usize = 19;

/// Outputs of one mass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassOutput {
    /// Position x_k along the bridge (m; negative before entry).
    pub position: f64,
    /// Whether the mass loads the beam (0 <= x_k <= L).
    pub on_bridge: bool,
    /// Levitation gap h (m).
    pub gap: f64,
    /// Vertical displacement y (m).
    pub displacement: f64,
    /// Vertical velocity (m/s).
    pub velocity: f64,
    /// Vertical acceleration (m/s^2).
    pub acceleration: f64,
    /// Levitation force G (N).
    pub levitation_force: f64,
    /// Actuator force f = g + F_c (N).
    pub actuator_force: f64,
    /// Constraint force F_c of the rule base, the Lagrange multiplier force of eqs. (29)-(34) (N).
    pub constraint_force: f64,
    /// Control effort (G - p0 + f) / p0.
    pub control_effort: f64,
    /// Delta F = f (N), Fig. 16.
    pub delta_f: f64,
    /// Delta G = G - p0 (N), Fig. 16.
    pub delta_g: f64,
    /// Control current i (A).
    pub current: f64,
    /// Control voltage V (V).
    pub voltage: f64,
    /// Active rule of the rule base.
    pub rule: Rule,
}

impl MassOutput {
    /// Whether every number of the outputs is finite.
    pub fn is_finite(&self) -> bool {
        [
            self.position,
            self.gap,
            self.displacement,
            self.velocity,
            self.acceleration,
            self.levitation_force,
            self.actuator_force,
            self.constraint_force,
            self.control_effort,
            self.delta_f,
            self.delta_g,
            self.current,
            self.voltage,
        ]
        .iter()
        .all(|x| x.is_finite())
    }
}

/// The beam's modal state and the masses at one time, borrowed.
#[derive(Clone, Copy, Debug)]
pub(crate) struct StateView<'a> {
    /// Modal displacements (m).
    pub q: &'a [f64],
    /// Modal velocities (m/s).
    pub qd: &'a [f64],
    /// Modal accelerations (m/s^2).
    pub qdd: &'a [f64],
    /// The masses.
    pub masses: &'a [MassState],
    /// The towers' vertical motion: the modal state is the deflection less its line.
    pub support: SupportMotion,
}

/// The state at a communication time between two grid nodes, interpolated in the grid step
/// that spans it.
#[derive(Clone, Debug)]
pub(crate) struct PointState {
    /// Whether the communication time lies between nodes (else the outputs are the node's).
    pub active: bool,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    masses: Vec<MassState>,
    support: SupportMotion,
}

impl PointState {
    /// Room for n modes and k masses.
    pub fn new(n: usize, k: usize) -> Self {
        PointState {
            active: false,
            q: vec![0.0; n],
            qd: vec![0.0; n],
            qdd: vec![0.0; n],
            masses: vec![MassState::default(); k],
            support: SupportMotion::default(),
        }
    }

    /// Its values.
    pub fn view(&self) -> StateView<'_> {
        StateView { q: &self.q, qd: &self.qd, qdd: &self.qdd, masses: &self.masses, support: self.support }
    }

    /// The state at `dense`'s place in the step from `start` to `end`: each displacement and
    /// velocity by the cubic of its values and rates at both ends, each acceleration linearly,
    /// the gap by its cubic and the gap rate as that cubic's rate, the rule of the step; the
    /// towers' vertical motion is `support`, theirs at that time.
    pub fn interpolate(
        &mut self,
        dense: &DenseOutput,
        (start, end): (StateView<'_>, StateView<'_>),
        support: SupportMotion,
    ) {
        self.support = support;
        for i in 0..self.q.len() {
            self.q[i] = dense.value((start.q[i], start.qd[i]), (end.q[i], end.qd[i]));
            self.qd[i] = dense.value((start.qd[i], start.qdd[i]), (end.qd[i], end.qdd[i]));
            self.qdd[i] = dense.linear(start.qdd[i], end.qdd[i]);
        }
        for ((m, a), b) in self.masses.iter_mut().zip(start.masses).zip(end.masses) {
            m.displacement = dense.value((a.displacement, a.velocity), (b.displacement, b.velocity));
            m.velocity = dense.value((a.velocity, a.acceleration), (b.velocity, b.acceleration));
            m.acceleration = dense.linear(a.acceleration, b.acceleration);
            m.error = dense.value((a.error, a.error_rate), (b.error, b.error_rate));
            m.error_rate =
                dense.value((a.error_rate, a.error_acceleration), (b.error_rate, b.error_acceleration));
            m.error_acceleration = dense.linear(a.error_acceleration, b.error_acceleration);
            let integral = integrate_error(a, b, dense.step());
            m.error_integral = dense.value((a.error_integral, a.error), (integral, b.error));
            m.voltage_bias = a.voltage_bias;
            m.constraint_force = dense.linear(a.constraint_force, b.constraint_force);
            m.rule = b.rule;
            m.gap = dense.value((a.gap, a.gap_rate), (b.gap, b.gap_rate));
            m.gap_rate = dense.rate((a.gap, a.gap_rate), (b.gap, b.gap_rate));
            m.reference_height = dense.linear(a.reference_height, b.reference_height);
            m.reference_rate = dense.linear(a.reference_rate, b.reference_rate);
        }
    }
}

/// Running maxima over the crossing window (first entry to last exit).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct CrossingMaxima {
    /// Whether any sample of the window has been taken.
    pub started: bool,
    /// Largest |y''| of any mass (m/s^2).
    pub max_acceleration: f64,
    /// Smallest gap of any mass (m).
    pub min_gap: f64,
    /// Largest gap of any mass (m).
    pub max_gap: f64,
    /// Largest |G - p0 + f| / p0 of any mass.
    pub max_control_effort: f64,
    /// Largest |f| / p0 (Fig. 16, Delta F).
    pub max_actuator_effort: f64,
    /// Largest |F_c| of any mass: the constraint force of the rule base (N).
    pub max_constraint_force: f64,
    /// Time with |y''| > a_max summed over the masses (mass-seconds), rule base on or off (s).
    pub exceedance_time: f64,
    /// Largest |G - p0| / p0 (Fig. 16, Delta G).
    pub max_levitation_effort: f64,
    /// Largest |u''| at each station x/L = j/20 (m/s^2).
    pub max_beam_acceleration: [f64; STATIONS],
    /// Largest |u| at each station (m).
    pub max_beam_deflection: [f64; STATIONS],
    /// Largest |u''| at each station in the EN 1990 A2.4.4.2.1 band (m/s^2).
    pub max_deck_acceleration: [f64; STATIONS],
    /// Largest ISO 2631-1 W_k running r.m.s. (tau = 1 s) of any mass (m/s^2).
    pub max_comfort_rms: f64,
}

impl CrossingMaxima {
    /// Whether every number of the maxima is finite.
    pub fn is_finite(&self) -> bool {
        let scalars = [
            self.max_acceleration,
            self.min_gap,
            self.max_gap,
            self.max_control_effort,
            self.max_actuator_effort,
            self.max_constraint_force,
            self.exceedance_time,
            self.max_levitation_effort,
            self.max_comfort_rms,
        ];
        scalars
            .iter()
            .chain(&self.max_beam_acceleration)
            .chain(&self.max_beam_deflection)
            .chain(&self.max_deck_acceleration)
            .all(|x| x.is_finite())
    }

    /// Takes in one sample: the first one of the window replaces the defaults.
    pub(super) fn merge(&mut self, sample: &CrossingMaxima) {
        if !self.started {
            self.clone_from(sample);
            return;
        }
        self.max_acceleration = self.max_acceleration.max(sample.max_acceleration);
        self.min_gap = self.min_gap.min(sample.min_gap);
        self.max_gap = self.max_gap.max(sample.max_gap);
        self.max_control_effort = self.max_control_effort.max(sample.max_control_effort);
        self.max_actuator_effort = self.max_actuator_effort.max(sample.max_actuator_effort);
        self.max_constraint_force = self.max_constraint_force.max(sample.max_constraint_force);
        self.exceedance_time += sample.exceedance_time;
        self.max_levitation_effort = self.max_levitation_effort.max(sample.max_levitation_effort);
        self.max_comfort_rms = self.max_comfort_rms.max(sample.max_comfort_rms);
        for j in 0..STATIONS {
            self.max_deck_acceleration[j] =
                self.max_deck_acceleration[j].max(sample.max_deck_acceleration[j]);
            self.max_beam_acceleration[j] =
                self.max_beam_acceleration[j].max(sample.max_beam_acceleration[j]);
            self.max_beam_deflection[j] = self.max_beam_deflection[j].max(sample.max_beam_deflection[j]);
        }
    }
}

/// The band-limited deck acceleration sums the sine modes up to this multiple of the band's top.
pub const BAND_MODE_FACTOR: f64 = 3.0;

/// The filters of the reported quantities, designed for one internal step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Reporting {
    /// Upper end of the EN 1990 A2.4.4.2.1 deck band, max(30 Hz, 1.5 f1, f3) (Hz).
    pub deck_band: f64,
    /// Low-pass of the deck accelerations to that band.
    pub deck: Cascade<2>,
    /// Sine modes in the band-limited deck acceleration: those up to `BAND_MODE_FACTOR` times
    /// the band's top (a prefix, the frequencies rising with n). The modes above cannot be
    /// sampled on the grid without aliasing into the band, and the filter would take out
    /// all but 1/81 of them.
    pub band_modes: usize,
    /// ISO 2631-1 W_k weighting of the masses' accelerations.
    pub comfort: Cascade<4>,
    /// Weight of the newest square in the running mean square, 1 - exp(-h / tau).
    pub rms_weight: f64,
}

impl Reporting {
    /// The filters of `beam` for the internal step h (s).
    pub fn new(beam: &SuspendedBeam, h: f64) -> Self {
        let frequencies: Vec<f64> = beam.natural_modes().iter().map(|m| m.frequency).collect();
        let deck_band = filters::deck_band(&frequencies);
        let sine_frequency = |n: usize| {
            (beam.modal_stiffness(n, 0.0) / beam.mass_per_length).sqrt() / (2.0 * std::f64::consts::PI)
        };
        let band_modes = (0..beam.modes())
            .take_while(|&n| sine_frequency(n) <= BAND_MODE_FACTOR * deck_band)
            .count()
            .max(1);
        Reporting {
            deck_band,
            band_modes,
            deck: filters::butterworth_low_pass(deck_band, h),
            comfort: filters::iso2631_wk(h),
            rms_weight: filters::running_rms_weight(h),
        }
    }
}

/// Memory of the recursive filters, part of the dynamic state (no histories are stored).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct FilterState {
    /// The deck low-pass, 4 numbers per station.
    pub deck: Vec<f64>,
    /// The deck acceleration in the EN 1990 band at each station at the last node (m/s^2).
    pub deck_acceleration: Vec<f64>,
    /// The W_k filter, 8 numbers per mass.
    pub comfort: Vec<f64>,
    /// W_k-weighted vertical acceleration of each mass at the last node (m/s^2).
    pub weighted: Vec<f64>,
    /// Running mean square of it, ISO 2631-1 eq. (3) with tau = 1 s (m^2/s^4).
    pub mean_square: Vec<f64>,
    /// Largest running r.m.s. of each mass over the crossing window (m/s^2).
    pub max_rms: Vec<f64>,
}

impl FilterState {
    /// At rest, for k masses.
    pub fn new(k: usize) -> Self {
        FilterState {
            deck: vec![0.0; STATIONS * Cascade::<2>::STATE],
            deck_acceleration: vec![0.0; STATIONS],
            comfort: vec![0.0; k * Cascade::<4>::STATE],
            weighted: vec![0.0; k],
            mean_square: vec![0.0; k],
            max_rms: vec![0.0; k],
        }
    }

    /// Whether it is a finite memory for k masses.
    pub fn fits(&self, k: usize) -> bool {
        let sizes = self.deck.len() == STATIONS * Cascade::<2>::STATE
            && self.deck_acceleration.len() == STATIONS
            && self.comfort.len() == k * Cascade::<4>::STATE
            && self.weighted.len() == k
            && self.mean_square.len() == k
            && self.max_rms.len() == k;
        let all = [&self.deck, &self.deck_acceleration, &self.comfort, &self.weighted, &self.mean_square];
        sizes
            && all.iter().all(|v| v.iter().all(|x| x.is_finite()))
            && self.max_rms.iter().all(|x| x.is_finite())
    }
}
