//! The coupled beam + train system, advanced by Newmark's method with the
//! incremental-iterative procedure of section 5 (Fig. 3).
//!
//! Each internal step from t to t + dt:
//! 1. **Predictor** (`predict`): Newmark predictors of every coordinate; the mass forces on the
//!    beam start from their values at t extrapolated with their rate at t (exact from the
//!    state), which brings most steps to convergence in two passes.
//! 2. **Corrector**, repeated: the beam's Newmark equations are solved exactly for the current
//!    mass forces (`solve_beam`: diagonal plus the rank-one cable term, by Sherman-Morrison,
//!    O(N)); then every mass takes one Newton step of its two nonlinear rows against the new
//!    beam motion, with the constraint rule base applied to its acceleration (`correct_masses`).
//! 3. **Equilibrium check** (`check_equilibrium`, eq. (40)): beta_tot is the RMS of the
//!    unbalanced forces: each mass row (N), each circuit row as the levitation-force error it
//!    stands for (N), and each modal row as the generalised force (N) of the change of the mass
//!    forces since the beam was solved. The step is accepted when beta_tot <= tolerance, else it
//!    fails after `max_iterations`.
//!
//! # Internal steps and communication points
//! The internal steps lie on a fixed grid t0 + k dt anchored at the start time
//! (`time_grid`), whatever the communication steps: a call commits the grid steps up to the
//! last node at or before its end. An end between two nodes is served by the next grid step
//! solved ahead and interpolated (`newmark::DenseOutput`) at the end, never committed: every
//! solve is a full step of dt, so nothing is conditioned by a short remainder (Newmark's
//! 1/(beta h^2), the rule base's forecasts over h, the Aitken relaxation), and the outputs are
//! continuous in the end time and exact at the nodes. The next call takes that grid step again
//! with its own input at the node, or keeps the solved step when that input is the same. The
//! crossing maxima and the exceedance counts are sampled on grid nodes only, so a run's
//! partition into communication steps changes nothing but round-off. The model's time is the
//! sum of the communication steps; the grid nodes' times are computed, never summed.
//!
//! # Where it is
//! This folder is the simulation, and `impl Simulation` stands only here: the struct, its life
//! cycle and the communication steps (this file); the stages of one internal step (`step`); the
//! corrector of eq. (33) (`corrector`); the stepping buffers (`workspace`); the outputs and the
//! crossing maxima (`crossing` their data, `outputs` their values). The predictive layer
//! (`preview`) is called through one read-only view and knows nothing of this folder.
//!
//! # Failures and bounds
//! A call that would need more than `MAX_STEPS_PER_CALL` grid steps, or at a time that no
//! longer resolves the internal step, is refused with the state unchanged. A step that does
//! not converge, closes a gap or meets a non-finite value (every output is checked) leaves the
//! state at the last grid node that the call reached, or unchanged when it reached none.

mod corrector;
pub mod crossing;
mod outputs;
mod step;
mod workspace;

use crate::beam::{ExactModes, SupportMotion, SuspendedBeam};
use crate::control::ConstraintLimits;
use crate::dot_product::dot;
use crate::ground_motion::{InputPiece, LinearInput, TowerInputs, TowerMotion};
use crate::irregularity::RailProfile;
use crate::parameters::{ParameterError, Parameters};
use crate::preview::tower_estimate::GroundEstimate;
use crate::preview::{PreviewLayer, PreviewState};
use crate::time_grid::{internal_step, TimeGrid, MAX_STEPS_PER_CALL};
use crate::vehicle::{MaglevUnit, MassState};
use crossing::{FilterState, PointState, Reporting, StateView};
use serde::{Deserialize, Serialize};
use std::fmt;
use workspace::{StepAhead, Workspace};

pub use crossing::{CrossingMaxima, MassOutput, STATIONS};

/// A step that could not be completed.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverError {
    /// The unbalanced forces did not fall below the tolerance.
    NotConverged {
        /// Time of the end of the failed step (s).
        time: f64,
        /// Iterations done.
        iterations: usize,
        /// Last beta_tot (N).
        residual: f64,
    },
    /// A magnet touched the guideway (gap <= 0).
    GapClosed {
        /// Time of the end of the failed step (s).
        time: f64,
        /// Index of the mass (0-based).
        mass: usize,
        /// The gap reached (m).
        gap: f64,
    },
    /// A value became NaN or infinite.
    NonFinite {
        /// Time of the end of the failed step (s).
        time: f64,
    },
    /// The time no longer advances by the step in floating point (t + step == t).
    TimeStalled {
        /// The time (s).
        time: f64,
        /// The step that does not advance it (s).
        step: f64,
    },
    /// The interval needs more internal steps than one call may take.
    TooManySteps {
        /// Time of the start of the interval (s).
        time: f64,
        /// Internal steps it needs.
        steps: f64,
        /// `MAX_STEPS_PER_CALL`.
        limit: u64,
    },
    /// The call itself was invalid (non-positive interval, non-finite input).
    InvalidInput(String),
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::NotConverged { time, iterations, residual } => write!(
                f,
                "no equilibrium at t = {time} s: unbalanced force {residual:.3e} N after {iterations} iterations"
            ),
            SolverError::GapClosed { time, mass, gap } => {
                write!(f, "mass {} touched the guideway at t = {time} s (gap {gap:.4e} m)", mass + 1)
            }
            SolverError::NonFinite { time } => {
                write!(f, "the solution became non-finite at t = {time} s (are the ground inputs or their rates huge?)")
            }
            SolverError::TimeStalled { time, step } => write!(
                f,
                "the time {time} s no longer advances by a step of {step} s in double precision"
            ),
            SolverError::TooManySteps { time, steps, limit } => write!(
                f,
                "the step from t = {time} s needs {steps} internal steps, more than the {limit} one call may take"
            ),
            SolverError::InvalidInput(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for SolverError {}

/// How the last internal step converged.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct StepReport {
    /// Iterations of the last internal step.
    pub iterations: usize,
    /// beta_tot of the last internal step (N).
    pub residual: f64,
    /// Most iterations of any internal step of the last interval.
    pub max_iterations: usize,
    /// Internal steps of the last interval: the grid steps it committed, plus the step past its
    /// end when the end lies between grid nodes.
    pub steps: usize,
}

impl StepReport {
    /// Counts one internal step that took `iterations` to reach `residual`.
    fn add(&mut self, (iterations, residual): (usize, f64)) {
        self.iterations = iterations;
        self.residual = residual;
        self.max_iterations = self.max_iterations.max(iterations);
        self.steps += 1;
    }
}

/// Everything that changes in time; with the parameters it restores a run bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DynamicState {
    /// Simulation time (s): the model's one clock, the sum of the communication steps.
    pub time: f64,
    /// Start t0 of the internal grid t0 + k dt (s).
    pub grid_start: f64,
    /// Index k of the last committed grid node, at or before `time`.
    pub node: u64,
    /// Modal displacements q_n at that node (m).
    pub q: Vec<f64>,
    /// Modal velocities (m/s).
    pub qd: Vec<f64>,
    /// Modal accelerations (m/s^2).
    pub qdd: Vec<f64>,
    /// The masses at that node.
    pub masses: Vec<MassState>,
    /// Ground-motion inputs and history, horizontal.
    pub ground: TowerMotion,
    /// Ground-motion inputs and history, vertical (upward).
    pub vertical: TowerMotion,
    /// The towers' vertical motion at the last node: the beam's modal state there is the
    /// deflection less the straight line between its ends (docs/INTERPRETATION.md).
    pub support: SupportMotion,
    /// The tower separation the beam's accelerations at the last node balance (m): where a
    /// held input takes a new value at the node, the next step starts from the force of the
    /// new one (`Simulation::start_accelerations`).
    pub balanced_separation: f64,
    /// Crossing maxima.
    pub maxima: CrossingMaxima,
    /// Convergence of the last interval.
    pub report: StepReport,
    /// Internal steps in which a mass exceeded a_max under the rule base (rule 4), per mass.
    pub exceedances: Vec<u64>,
    /// Memory of the recursive filters of the reported quantities (EN 1990 deck band,
    /// ISO 2631-1 W_k and running r.m.s.).
    pub filters: FilterState,
    /// Internal steps in which a mass's plan left the band ahead (no ride within the layer's
    /// bounds kept it, and the backstop held the band alone), summed over the masses.
    pub preview_fallbacks: u64,
    /// The predictive layer's estimate of the towers' motion and its last plans (None without
    /// the layer); boxed, as the step takes it out and puts it back.
    pub preview: Option<Box<PreviewState>>,
}

impl DynamicState {
    /// At time `start` with the beam at rest for n modes and k masses (their states are set by
    /// the simulation), the right tower lagging by `lag` when it follows the left one.
    fn at_rest(n: usize, k: usize, lag: Option<f64>, start: f64, nominal_gap: f64) -> Self {
        DynamicState {
            time: start,
            grid_start: start,
            node: 0,
            q: vec![0.0; n],
            qd: vec![0.0; n],
            qdd: vec![0.0; n],
            masses: vec![MassState::default(); k],
            ground: TowerMotion::new(lag, start),
            vertical: TowerMotion::new(lag, start),
            support: SupportMotion::default(),
            balanced_separation: 0.0,
            // Before the crossing window the gap extremes are the nominal gap, not 0.
            maxima: CrossingMaxima { min_gap: nominal_gap, max_gap: nominal_gap, ..Default::default() },
            report: StepReport::default(),
            exceedances: vec![0; k],
            filters: FilterState::new(k),
            preview_fallbacks: 0,
            preview: None,
        }
    }
}

/// Parameters plus dynamic state: a complete, serialisable snapshot of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// The parameters the run was built from.
    pub parameters: Parameters,
    /// Its dynamic state.
    pub state: DynamicState,
}

/// The coupled maglev-train / suspended-beam / ground-motion model.
#[derive(Clone, Debug)]
pub struct Simulation {
    parameters: Parameters,
    beam: SuspendedBeam,
    unit: MaglevUnit,
    profile: RailProfile,
    offsets: Vec<f64>,
    station_sines: Vec<f64>,
    /// The rule base's limits (eq. (26)) and its stopping curve's authority.
    limits: ConstraintLimits,
    state: DynamicState,
    /// The outputs at `state.time` when it lies between grid nodes.
    point: PointState,
    /// Where the next such outputs are built before they are accepted.
    next_point: PointState,
    work: Workspace,
    ahead: Option<StepAhead>,
    /// The internal step in use (s): `solver.timeStep`, or the automatic one when it is 0.
    step: f64,
    /// The designed filters of the reported quantities.
    reporting: Reporting,
    /// The exact step of the beam's modes, or None for Newmark's rule.
    exact: Option<ExactModes>,
    /// The predictive constraint layer, when the rule base is on with a preview horizon;
    /// boxed, as the step takes it out and puts it back.
    preview: Option<Box<PreviewLayer>>,
}

impl Simulation {
    /// Builds the model at t = 0 with the beam at rest and the masses in equilibrium.
    pub fn new(parameters: Parameters) -> Result<Self, ParameterError> {
        Self::starting_at(parameters, 0.0)
    }

    /// Builds the model at time `start`, where its internal grid starts.
    pub fn starting_at(parameters: Parameters, start: f64) -> Result<Self, ParameterError> {
        parameters.validate()?;
        if !start.is_finite() {
            return Err(ParameterError { name: "startTime", value: start, allowed: "finite".into() });
        }
        let beam = SuspendedBeam::new(&parameters.bridge);
        let unit = MaglevUnit::new(&parameters);
        let profile = if parameters.track.irregularity {
            RailProfile::generate(&parameters.track)
        } else {
            RailProfile::smooth()
        };
        let (n, k) = (beam.modes(), parameters.mass_count());
        let offsets = (0..k).map(|i| parameters.mass_offset(i)).collect();
        let mut station_sines = vec![0.0; STATIONS * n];
        let mut scratch = vec![0.0; n];
        for (j, row) in station_sines.chunks_mut(n).enumerate() {
            beam.mode_shapes((j + 1) as f64 / 20.0 * beam.span, row, &mut scratch);
        }
        let lag =
            parameters.ground.right_from_lag.then(|| parameters.bridge.span / parameters.ground.wave_speed);
        let state = DynamicState::at_rest(n, k, lag, start, unit.nominal_gap);
        let step = internal_step(&parameters, &beam);
        let reporting = Reporting::new(&beam, step);
        let exact = parameters.solver.exact_beam.then(|| ExactModes::new(&beam, step));
        let (point, next_point, work) = (PointState::new(n, k), PointState::new(n, k), Workspace::new(n, k));
        let first_frequency = beam.natural_modes().first().map_or(1.0, |m| m.frequency);
        let limits = ConstraintLimits::new(&parameters.control, unit.nominal_gap, first_frequency);
        let mut sim = Simulation {
            parameters,
            beam,
            unit,
            profile,
            offsets,
            station_sines,
            limits,
            state,
            point,
            next_point,
            work,
            ahead: None,
            step,
            reporting,
            exact,
            preview: None,
        };
        let control = &sim.parameters.control;
        if control.constraints && control.preview_horizon > 0.0 {
            let layer = PreviewLayer::new(&sim.beam, k, control);
            sim.state.preview = Some(Box::new(layer.state_at_rest(start, k)));
            sim.preview = Some(Box::new(layer));
        }
        sim.place_masses(start);
        for i in 0..k {
            let guideway = sim.guideway_motion(i, (&sim.state.q, &sim.state.qd), sim.state.support);
            sim.state.masses[i] = sim.unit.rest_state(guideway);
        }
        sim.settle_beam_accelerations();
        Ok(sim)
    }

    /// Rebuilds a run from a snapshot; it continues bit-identically.
    pub fn restore(snapshot: Snapshot) -> Result<Self, ParameterError> {
        let mut sim = Self::new(snapshot.parameters)?;
        let (n, k) = (sim.beam.modes(), sim.offsets.len());
        let s = &snapshot.state;
        let node_time = TimeGrid { start: s.grid_start, step: sim.step }.node_time(s.node);
        let consistent = s.q.len() == n
            && s.qd.len() == n
            && s.qdd.len() == n
            && s.masses.len() == k
            && s.exceedances.len() == k
            && s.filters.fits(k)
            && s.time.is_finite()
            && s.grid_start.is_finite()
            && s.q.iter().chain(&s.qd).chain(&s.qdd).all(|x| x.is_finite())
            && s.masses.iter().all(MassState::is_finite)
            && s.ground.is_finite()
            && s.vertical.is_finite()
            && s.support.is_finite()
            && s.maxima.is_finite()
            && match (&sim.preview, &s.preview) {
                (Some(layer), Some(state)) => layer.fits(state, k, node_time, sim.step),
                (None, None) => true,
                _ => false,
            };
        let refused = || ParameterError {
            name: "state",
            value: f64::NAN,
            allowed: "a finite state of these parameters, its time at or after its grid node".into(),
        };
        let grid = TimeGrid { start: s.grid_start, step: sim.step };
        if !consistent || grid.locate(s.time).node != s.node as f64 {
            return Err(refused());
        }
        sim.state = snapshot.state;
        // The outputs between nodes are not stored: the same step past the time gives them again.
        sim.refresh_outputs().map_err(|_| refused())?;
        Ok(sim)
    }

    /// A snapshot of parameters and dynamic state.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot { parameters: self.parameters.clone(), state: self.state.clone() }
    }

    /// The parameters.
    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    /// The modal beam model.
    pub fn beam(&self) -> &SuspendedBeam {
        &self.beam
    }

    /// The derived constants of one maglev mass.
    pub fn unit(&self) -> &MaglevUnit {
        &self.unit
    }

    /// The rail profile in use (smooth when the irregularity is off).
    pub fn profile(&self) -> &RailProfile {
        &self.profile
    }

    /// The dynamic state.
    pub fn state(&self) -> &DynamicState {
        &self.state
    }

    /// Current time (s).
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Number of masses.
    pub fn mass_count(&self) -> usize {
        self.offsets.len()
    }

    /// The internal step in use (s): `solver.timeStep`, or the automatic step when that is 0
    /// (`Parameters::internal_step`).
    pub fn internal_step(&self) -> f64 {
        self.step
    }

    /// The internal grid t0 + k dt.
    pub fn grid(&self) -> TimeGrid {
        TimeGrid { start: self.state.grid_start, step: self.step }
    }

    /// Sets the beam's modal displacements and velocities at the last grid node (free-vibration
    /// studies, at the start); between nodes the outputs follow from them by a new step.
    pub fn set_beam_state(&mut self, q: &[f64], qd: &[f64]) {
        let n = self.beam.modes();
        self.state.q.copy_from_slice(&q[..n]);
        self.state.qd.copy_from_slice(&qd[..n]);
        self.settle_beam_accelerations();
        self.ahead = None;
        if self.refresh_outputs().is_err() {
            // No solution past the node: show the node.
            self.point.active = false;
        }
    }

    /// Mechanical energy of the beam, kinetic plus strain plus cable (J).
    pub fn beam_energy(&self) -> f64 {
        let view = self.outputs();
        let delta_tension = self.beam.support_tension(self.state.ground.separation_at(self.state.time));
        let kinetic: f64 = view.qd.iter().map(|v| v * v).sum::<f64>() * self.beam.mass_per_length;
        let strain: f64 = (0..self.beam.modes())
            .map(|n| self.beam.modal_stiffness(n, delta_tension) * view.q[n] * view.q[n])
            .sum::<f64>()
            + self.beam.cable_coupling() * dot(&self.beam.cable_vector, view.q).powi(2);
        // The modal rows are the physical equations times 2/L.
        0.25 * self.beam.span * (kinetic + strain)
    }

    /// The beam and the masses at `time()`: the last grid node's state, or the step past it
    /// interpolated when the time lies between nodes.
    pub(super) fn outputs(&self) -> StateView<'_> {
        if self.point.active {
            self.point.view()
        } else {
            StateView {
                q: &self.state.q,
                qd: &self.state.qd,
                qdd: &self.state.qdd,
                masses: &self.state.masses,
                support: self.state.support,
            }
        }
    }

    /// Advances by `duration` with ground inputs linear over the interval; the new time is
    /// `time() + duration` exactly. The module documentation says how and what an error leaves.
    pub fn advance(
        &mut self,
        duration: f64,
        left: LinearInput,
        right: LinearInput,
    ) -> Result<StepReport, SolverError> {
        if !(duration.is_finite() && duration > 0.0) {
            return Err(SolverError::InvalidInput(format!(
                "communication step {duration} s is not positive"
            )));
        }
        let end = self.state.time + duration;
        if end == self.state.time {
            return Err(SolverError::TimeStalled { time: self.state.time, step: duration });
        }
        self.advance_to(end, left, right)
    }

    /// Advances to the time `end` (after `time()`), which becomes the new time exactly: for a
    /// master whose own clock is the reference. The towers do not move vertically.
    pub fn advance_to(
        &mut self,
        end: f64,
        left: LinearInput,
        right: LinearInput,
    ) -> Result<StepReport, SolverError> {
        self.advance_ground_to(end, TowerInputs { left, right, ..TowerInputs::default() })
    }

    /// Advances to the time `end` as [`Self::advance_to`], the towers moving horizontally and
    /// vertically as `inputs` say.
    pub fn advance_ground_to(&mut self, end: f64, inputs: TowerInputs) -> Result<StepReport, SolverError> {
        let TowerInputs { left, right, left_vertical, right_vertical } = inputs;
        if !(end.is_finite() && end > self.state.time) {
            return Err(SolverError::InvalidInput(format!(
                "communication point {end} s is not after the time {} s",
                self.state.time
            )));
        }
        let horizontal = [left.value, left.rate, right.value, right.rate];
        if horizontal.iter().any(|v| !v.is_finite()) {
            return Err(SolverError::InvalidInput(format!("ground input {horizontal:?} is not finite")));
        }
        let vertical = [left_vertical.value, left_vertical.rate, right_vertical.value, right_vertical.rate];
        if vertical.iter().any(|v| !v.is_finite()) {
            return Err(SolverError::InvalidInput(format!(
                "vertical ground input {vertical:?} is not finite"
            )));
        }
        let (grid, first) = (self.grid(), self.state.node);
        let target = grid.locate(end);
        if target.node - first as f64 > MAX_STEPS_PER_CALL as f64 {
            let steps = target.node - first as f64;
            return Err(SolverError::TooManySteps {
                time: self.state.time,
                steps,
                limit: MAX_STEPS_PER_CALL,
            });
        }
        let last = target.node as u64;
        if let Some(&k) = [first, last].iter().find(|&&k| !grid.resolves(k)) {
            return Err(SolverError::TimeStalled { time: grid.node_time(k), step: grid.step });
        }
        let estimate = self.state.preview.as_ref().map(|p| p.ground.clone());
        let before = (self.state.ground.piece(), self.state.vertical.piece(), estimate);
        self.state.ground.set_inputs(self.state.time, left, right);
        self.state.vertical.set_inputs(self.state.time, left_vertical, right_vertical);
        let mut report = StepReport::default();
        while self.state.node < last {
            match self.grid_step() {
                Ok(convergence) => report.add(convergence),
                Err(error) => return Err(self.fail(error, first, before, report)),
            }
        }
        if target.on_node {
            self.point.active = false;
        } else {
            match self.step_past(end) {
                Ok(convergence) => report.add(convergence),
                Err(error) => return Err(self.fail(error, first, before, report)),
            }
        }
        self.state.time = end;
        self.state.report = report;
        Ok(report)
    }

    /// Leaves the state at the last grid node reached since node `first`, or as it was before
    /// the call (`before` its input pieces, horizontal and vertical) when none was.
    fn fail(
        &mut self,
        error: SolverError,
        first: u64,
        before: (InputPiece, InputPiece, Option<GroundEstimate>),
        report: StepReport,
    ) -> SolverError {
        self.ahead = None;
        if self.state.node > first {
            self.state.time = self.grid().node_time(self.state.node);
            self.point.active = false;
            self.state.report = report;
        } else {
            self.state.ground.revert_to(before.0);
            self.state.vertical.revert_to(before.1);
            if let (Some(state), Some(estimate)) = (&mut self.state.preview, before.2) {
                state.ground = estimate;
            }
        }
        error
    }
}
