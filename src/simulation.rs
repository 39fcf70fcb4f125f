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
//! # Failures and bounds
//! A call that would need more than `MAX_STEPS_PER_CALL` grid steps, or at a time that no
//! longer resolves the internal step, is refused with the state unchanged. A step that does
//! not converge, closes a gap or meets a non-finite value (every output is checked) leaves the
//! state at the last grid node that the call reached, or unchanged when it reached none.

use crate::beam::{mode_shapes, ExactModes, NewmarkBeam, SuspendedBeam};
use crate::controller::{correct_mass, ConstraintLimits, RuleInputs};
use crate::crossing::{FilterState, PointState, Reporting, StateView};
use crate::dot_product::{dot, dot_pair, project_and_load};
use crate::ground_motion::{InputPiece, LinearInput, TowerMotion};
use crate::irregularity::RailProfile;
use crate::newmark::{correct_from_displacement, DenseOutput, Kinematics, Predictor, StepFactors};
use crate::parameters::{LoadModel, ParameterError, Parameters};
use crate::preview::{Plan, PreviewLayer};
use crate::time_grid::{TimeGrid, MAX_STEPS_PER_CALL};
use crate::vehicle::{GuidewayMotion, MaglevUnit, MassState};
use serde::{Deserialize, Serialize};
use std::fmt;

pub use crate::crossing::{CrossingMaxima, MassOutput, STATIONS};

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
    /// Ground-motion inputs and history.
    pub ground: TowerMotion,
    /// Crossing maxima.
    pub maxima: CrossingMaxima,
    /// Convergence of the last interval.
    pub report: StepReport,
    /// Internal steps in which a mass exceeded a_max under the rule base (rule 4), per mass.
    pub exceedances: Vec<u64>,
    /// Memory of the recursive filters of the reported quantities (EN 1990 deck band,
    /// ISO 2631-1 W_k and running r.m.s.).
    pub filters: FilterState,
    /// Internal steps in which the predictive layer found no plan for a mass (the reactive
    /// rule base took that step), summed over the masses.
    pub preview_fallbacks: u64,
}

/// Parameters plus dynamic state: a complete, serialisable snapshot of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// The parameters the run was built from.
    pub parameters: Parameters,
    /// Its dynamic state.
    pub state: DynamicState,
}

/// The grid step solved ahead of a communication point between nodes: its result stays in
/// the workspace until the next step.
#[derive(Clone, Copy, Debug, PartialEq)]
struct StepAhead {
    /// The node it starts from.
    node: u64,
    /// The tower separation at its end node that it was solved for (m).
    separation: f64,
    /// Its iterations and residual.
    convergence: (usize, f64),
}

/// Preallocated buffers of the stepping loop (no allocation per step).
#[derive(Clone, Debug)]
struct Workspace {
    /// The Newmark factors of the current step.
    factors: StepFactors,
    sines: Vec<f64>,
    slopes: Vec<f64>,
    rails: Vec<(f64, f64)>,
    positions: Vec<f64>,
    on_bridge: Vec<bool>,
    forces: Vec<f64>,
    force_changes: Vec<f64>,
    previous_changes: Vec<f64>,
    next_masses: Vec<MassState>,
    predictors: Vec<(Predictor, Predictor)>,
    gap_locked: Vec<bool>,
    q_pred: Vec<f64>,
    v_pred: Vec<f64>,
    newmark: NewmarkBeam,
    base_rhs: Vec<f64>,
    rhs: Vec<f64>,
    predicted_motion: Vec<(f64, f64)>,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    unbalanced: Vec<f64>,
}

impl Workspace {
    /// Buffers for n modes and k masses.
    fn new(n: usize, k: usize) -> Self {
        Workspace {
            factors: StepFactors { displacement: 0.0, velocity: 0.0 },
            sines: vec![0.0; k * n],
            slopes: vec![0.0; k * n],
            rails: vec![(0.0, 0.0); k],
            positions: vec![0.0; k],
            on_bridge: vec![false; k],
            forces: vec![0.0; k],
            force_changes: vec![0.0; k],
            previous_changes: vec![0.0; k],
            next_masses: vec![MassState::default(); k],
            predictors: vec![Default::default(); k],
            gap_locked: vec![false; k],
            q_pred: vec![0.0; n],
            v_pred: vec![0.0; n],
            newmark: NewmarkBeam::new(n),
            base_rhs: vec![0.0; n],
            rhs: vec![0.0; n],
            predicted_motion: vec![(0.0, 0.0); k],
            q: vec![0.0; n],
            qd: vec![0.0; n],
            qdd: vec![0.0; n],
            unbalanced: vec![0.0; n],
        }
    }

    /// Moves the beam loads toward the masses' new forces with Aitken's dynamic relaxation.
    ///
    /// A mass held by the gap constraint follows the beam rigidly, which makes plain
    /// Gauss-Seidel between beam and masses converge slowly or not at all; Aitken's factor
    /// (a secant update on the interface forces) restores fast convergence. The first
    /// iteration of each step takes the full update.
    fn relax_forces(&mut self, iteration: usize, previous: f64) -> f64 {
        let factor = if iteration == 1 {
            1.0
        } else {
            let (mut numerator, mut denominator) = (0.0, 0.0);
            for (r, r_old) in self.force_changes.iter().zip(&self.previous_changes) {
                numerator += r_old * (r - r_old);
                denominator += (r - r_old) * (r - r_old);
            }
            if denominator > 0.0 {
                -previous * numerator / denominator
            } else {
                previous
            }
        };
        for ((p, r), r_old) in
            self.forces.iter_mut().zip(&self.force_changes).zip(self.previous_changes.iter_mut())
        {
            *p += factor * r;
            *r_old = *r;
        }
        factor
    }
}

/// The coupled maglev-train / suspended-beam / ground-motion model.
#[derive(Clone, Debug)]
pub struct Simulation {
    pub(crate) parameters: Parameters,
    pub(crate) beam: SuspendedBeam,
    pub(crate) unit: MaglevUnit,
    pub(crate) profile: RailProfile,
    pub(crate) offsets: Vec<f64>,
    pub(crate) station_sines: Vec<f64>,
    /// The rule base's limits (eq. (26)) and its stopping curve's authority.
    limits: ConstraintLimits,
    pub(crate) state: DynamicState,
    /// The outputs at `state.time` when it lies between grid nodes.
    pub(crate) point: PointState,
    /// Where the next such outputs are built before they are accepted.
    next_point: PointState,
    work: Workspace,
    ahead: Option<StepAhead>,
    /// The internal step in use (s): `solver.timeStep`, or the automatic one when it is 0.
    pub(crate) step: f64,
    /// The designed filters of the reported quantities.
    pub(crate) reporting: Reporting,
    /// The exact step of the beam's modes, or None for Newmark's rule.
    exact: Option<ExactModes>,
    /// The predictive constraint layer, when the rule base is on with a preview horizon.
    pub(crate) preview: Option<PreviewLayer>,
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
        let state = DynamicState {
            time: start,
            grid_start: start,
            node: 0,
            q: vec![0.0; n],
            qd: vec![0.0; n],
            qdd: vec![0.0; n],
            masses: vec![MassState::default(); k],
            ground: TowerMotion::new(lag, start),
            // Before the crossing window the gap extremes are the nominal gap, not 0.
            maxima: CrossingMaxima {
                min_gap: unit.nominal_gap,
                max_gap: unit.nominal_gap,
                ..Default::default()
            },
            report: StepReport::default(),
            exceedances: vec![0; k],
            filters: FilterState::new(k),
            preview_fallbacks: 0,
        };
        let step = parameters.internal_step(&beam);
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
            sim.preview = Some(PreviewLayer::new(&sim, control.preview_horizon));
        }
        sim.place_masses(start);
        for i in 0..k {
            let guideway = sim.guideway_motion(i, &sim.state.q, &sim.state.qd);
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
            && s.maxima.is_finite();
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
    pub(crate) fn outputs(&self) -> StateView<'_> {
        if self.point.active {
            self.point.view()
        } else {
            StateView {
                q: &self.state.q,
                qd: &self.state.qd,
                qdd: &self.state.qdd,
                masses: &self.state.masses,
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
    /// master whose own clock is the reference.
    pub fn advance_to(
        &mut self,
        end: f64,
        left: LinearInput,
        right: LinearInput,
    ) -> Result<StepReport, SolverError> {
        if !(end.is_finite() && end > self.state.time) {
            return Err(SolverError::InvalidInput(format!(
                "communication point {end} s is not after the time {} s",
                self.state.time
            )));
        }
        let inputs = [left.value, left.rate, right.value, right.rate];
        if inputs.iter().any(|v| !v.is_finite()) {
            return Err(SolverError::InvalidInput(format!("ground input {inputs:?} is not finite")));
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
        let before = self.state.ground.piece();
        self.state.ground.set_inputs(self.state.time, left, right);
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
    /// the call (`before` its input piece) when none was.
    fn fail(
        &mut self,
        error: SolverError,
        first: u64,
        before: InputPiece,
        report: StepReport,
    ) -> SolverError {
        self.ahead = None;
        if self.state.node > first {
            self.state.time = self.grid().node_time(self.state.node);
            self.point.active = false;
            self.state.report = report;
        } else {
            self.state.ground.revert_to(before);
        }
        error
    }

    /// The grid step from the last node to the next with the input at that node, into the
    /// workspace: solved, or the step solved ahead when that input is the same.
    fn solve_next(&mut self) -> Result<StepAhead, SolverError> {
        let node = self.state.node;
        let t1 = self.grid().node_time(node + 1);
        let separation = self.state.ground.separation_at(t1);
        match self.ahead.take() {
            Some(ahead) if ahead.node == node && ahead.separation.to_bits() == separation.to_bits() => {
                Ok(ahead)
            }
            _ => {
                let convergence = self.solve_step(self.step, t1, separation)?;
                Ok(StepAhead { node, separation, convergence })
            }
        }
    }

    /// The grid step from the last node to the next, checked and committed.
    fn grid_step(&mut self) -> Result<(usize, f64), SolverError> {
        let step = self.solve_next()?;
        let (h, t1) = (self.step, self.grid().node_time(step.node + 1));
        let w = &self.work;
        self.check_gaps(&w.next_masses, t1)?;
        self.check_finite(t1, StateView { q: &w.q, qd: &w.qd, qdd: &w.qdd, masses: &w.next_masses })?;
        self.commit(t1, h);
        Ok(step.convergence)
    }

    /// The outputs at `end`, between the last node and the next: the grid step past it,
    /// interpolated at `end` and kept in the workspace, not committed.
    fn step_past(&mut self, end: f64) -> Result<(usize, f64), SolverError> {
        let step = self.solve_next()?;
        self.ahead = Some(step);
        let (h, grid) = (self.step, self.grid());
        let dense = DenseOutput::new(((end - grid.node_time(step.node)) / h).clamp(0.0, 1.0), h);
        let (s, w) = (&self.state, &self.work);
        let start = StateView { q: &s.q, qd: &s.qd, qdd: &s.qdd, masses: &s.masses };
        let stop = StateView { q: &w.q, qd: &w.qd, qdd: &w.qdd, masses: &w.next_masses };
        self.next_point.interpolate(&dense, start, stop);
        let view = self.next_point.view();
        self.check_gaps(view.masses, end)?;
        self.check_finite(end, view)?;
        std::mem::swap(&mut self.point, &mut self.next_point);
        self.point.active = true;
        Ok(step.convergence)
    }

    /// Recomputes the outputs between nodes from the state (after a restore or a change).
    fn refresh_outputs(&mut self) -> Result<(), SolverError> {
        if self.grid().locate(self.state.time).on_node {
            self.point.active = false;
            return Ok(());
        }
        self.step_past(self.state.time).map(|_| ())
    }

    /// One Newmark step of length h ending at t1 with the tower separation `separation` there:
    /// predictor, then beam solve, mass correction and equilibrium check until the unbalanced
    /// forces vanish. The result stays in the workspace.
    fn solve_step(&mut self, h: f64, t1: f64, separation: f64) -> Result<(usize, f64), SolverError> {
        let (tolerance, max_iterations) =
            (self.parameters.solver.tolerance, self.parameters.solver.max_iterations);
        self.predict(h, t1, separation);
        let mut residual = f64::INFINITY;
        let mut iterations = 0;
        let mut relaxation = 1.0;
        while iterations < max_iterations {
            iterations += 1;
            let beam_sum = self.solve_beam();
            let mass_unbalance = self.correct_masses(h);
            residual = self.check_equilibrium(mass_unbalance);
            relaxation = self.relax_loads(iterations, relaxation);
            // The residual does not see the beam when no mass is on it, so huge ground inputs
            // need the beam's own check.
            if !(residual.is_finite() && beam_sum.is_finite()) {
                return Err(SolverError::NonFinite { time: t1 });
            }
            if residual <= tolerance {
                return Ok((iterations, residual));
            }
        }
        Err(SolverError::NotConverged { time: t1, iterations, residual })
    }

    /// A magnet that touched the guideway at time t.
    fn check_gaps(&self, masses: &[MassState], t: f64) -> Result<(), SolverError> {
        if self.parameters.train.load_model != LoadModel::Maglev {
            return Ok(());
        }
        match masses.iter().position(|s| s.gap <= 0.0) {
            Some(mass) => Err(SolverError::GapClosed { time: t, mass, gap: masses[mass].gap }),
            None => Ok(()),
        }
    }

    /// Whether every output at time t would be finite for this beam and these masses: the
    /// modal sums bound every station value (|sin| <= 1), then the masses' outputs, the cable
    /// force and the towers (their sum is finite only if each is).
    fn check_finite(&self, t: f64, view: StateView<'_>) -> Result<(), SolverError> {
        let bounded = |values: &[f64]| values.iter().map(|x| x.abs()).sum::<f64>().is_finite();
        let ground = &self.state.ground;
        let (left, right) = (ground.left_at(t), ground.right_at(t));
        let cable =
            self.beam.tension_increment(right - left, view.q) + self.beam.support_tension(right - left);
        let train = &self.parameters.train;
        let front = train.speed * (t - train.entry_time);
        let finite = bounded(view.q)
            && bounded(view.qd)
            && bounded(view.qdd)
            && (cable + left + right + front).is_finite()
            && view.masses.iter().all(|s| self.unit.outputs_are_finite(s));
        if finite {
            Ok(())
        } else {
            Err(SolverError::NonFinite { time: t })
        }
    }

    /// Predictor of the step of h ending at t1 (tower separation `separation` there): the beam's
    /// Newmark equations factored with their right side, the masses placed at t1 with their
    /// predictors, and the predicted loads.
    fn predict(&mut self, h: f64, t1: f64, separation: f64) {
        let (beta, gamma) = (self.parameters.solver.newmark_beta, self.parameters.solver.newmark_gamma);
        self.work.factors = StepFactors::new(h, beta, gamma);
        self.plan_preview(self.grid().node_time(self.state.node));
        {
            let w = &mut self.work;
            let s = &self.state;
            let delta_tension = self.beam.support_tension(separation);
            if let Some(exact) = &self.exact {
                for i in 0..s.q.len() {
                    (w.q_pred[i], w.v_pred[i]) = exact.free_step(i, s.q[i], s.qd[i], s.qdd[i]);
                }
                w.newmark.factor_exact(&self.beam, delta_tension, exact);
                NewmarkBeam::right_side_exact(&self.beam, separation, exact, &w.q_pred, &mut w.base_rhs);
            } else {
                for i in 0..s.q.len() {
                    let predictor = Predictor::new(s.q[i], s.qd[i], s.qdd[i], h, beta, gamma);
                    (w.q_pred[i], w.v_pred[i]) = (predictor.displacement, predictor.velocity);
                }
                w.newmark.factor(&self.beam, delta_tension, h, beta, gamma);
                NewmarkBeam::right_side(
                    &self.beam,
                    separation,
                    (h, beta, gamma),
                    &w.q_pred,
                    &w.v_pred,
                    &mut w.base_rhs,
                );
            }
        }
        self.place_masses(t1);
        for k in 0..self.offsets.len() {
            let s = &self.state.masses[k];
            let mass = Predictor::new(s.displacement, s.velocity, s.acceleration, h, beta, gamma);
            let error = Predictor::new(s.error, s.error_rate, s.error_acceleration, h, beta, gamma);
            self.work.predictors[k] = (mass, error);
            self.work.gap_locked[k] = false;
            // Predictor of the load: its value at t plus h times its rate, which the state gives.
            self.work.forces[k] = self.beam_load(s) + h * self.beam_load_rate(s);
        }
        self.predict_loads();
        self.work.next_masses.clone_from(&self.state.masses);
    }

    /// Generalised loads p_n = -(2/L) sum_k (G_k + f_k) psi_n of eq. (38) for the predicted
    /// mass forces, taken in one pass per mass with the predictor's motion under it.
    fn predict_loads(&mut self) {
        let n = self.beam.modes();
        let scale = 2.0 / self.beam.span;
        let w = &mut self.work;
        w.rhs.copy_from_slice(&w.base_rhs);
        for k in 0..self.offsets.len() {
            if w.on_bridge[k] {
                let sines = &w.sines[k * n..(k + 1) * n];
                let load = scale * w.forces[k];
                w.predicted_motion[k] = project_and_load(sines, &w.q_pred, &w.v_pred, &mut w.rhs, load);
            }
        }
    }

    /// Corrector, beam: solves its Newmark equations for the current loads and recovers its
    /// velocities and accelerations; returns the sum of the modal displacements, non-finite
    /// when any of them is.
    fn solve_beam(&mut self) -> f64 {
        let w = &mut self.work;
        w.newmark.solve(&self.beam, &w.rhs, &mut w.q);
        let mut beam_sum = 0.0;
        if let Some(exact) = &self.exact {
            for i in 0..w.q.len() {
                (w.qd[i], w.qdd[i]) = exact.correct(i, w.q[i], (w.q_pred[i], w.v_pred[i]));
                beam_sum += w.q[i];
            }
        } else {
            for i in 0..w.q.len() {
                let predictor = Predictor { displacement: w.q_pred[i], velocity: w.v_pred[i] };
                (w.qdd[i], w.qd[i]) = correct_from_displacement(w.q[i], predictor, w.factors);
                beam_sum += w.q[i];
            }
        }
        beam_sum
    }

    /// Corrector, masses: one Newton step each against the new beam motion, under the rule
    /// base; collects the change of each mass's load on the beam as unbalanced modal forces.
    /// Returns the masses' squared unbalanced forces (N^2).
    fn correct_masses(&mut self, h: f64) -> f64 {
        let n = self.beam.modes();
        let factors = self.work.factors;
        let rules = self.parameters.control.constraints.then_some(RuleInputs {
            limits: &self.limits,
            step: h,
            beta: self.parameters.solver.newmark_beta,
            max_jerk: self.parameters.control.max_jerk,
            plan: None,
        });
        let mut unbalanced_squared = 0.0;
        self.work.unbalanced.iter_mut().for_each(|u| *u = 0.0);
        for k in 0..self.offsets.len() {
            let guideway = self.guideway_from_work(k, factors.velocity / factors.displacement);
            let (mass_predictor, error_predictor) = self.work.predictors[k];
            if self.parameters.train.load_model == LoadModel::Maglev {
                let newmark = |predictor| Kinematics { predictor, factors };
                let plan = self.preview.as_ref().map(|layer| layer.plans[k]);
                let rules = rules.map(|r| RuleInputs { plan, ..r });
                let r = correct_mass(
                    &self.unit,
                    &mut self.work.next_masses[k],
                    &self.state.masses[k],
                    &mut self.work.gap_locked[k],
                    (newmark(mass_predictor), newmark(error_predictor)),
                    guideway,
                    rules,
                );
                unbalanced_squared += r * r;
            } else {
                let s = &mut self.work.next_masses[k];
                s.gap = self.unit.nominal_gap;
                s.displacement = guideway.height;
                s.velocity = guideway.rate;
            }
            let load = self.beam_load(&self.work.next_masses[k]);
            let w = &mut self.work;
            w.force_changes[k] = if w.on_bridge[k] { load - w.forces[k] } else { 0.0 };
            for (u, s) in w.unbalanced.iter_mut().zip(&w.sines[k * n..(k + 1) * n]) {
                *u += w.force_changes[k] * s;
            }
        }
        unbalanced_squared
    }

    /// beta_tot of eq. (40): the RMS of the masses' unbalanced forces (`mass_unbalance`, their
    /// sum of squares) and of the unbalanced modal forces (N).
    fn check_equilibrium(&self, mass_unbalance: f64) -> f64 {
        (mass_unbalance + self.work.unbalanced.iter().map(|u| u * u).sum::<f64>()).sqrt()
    }

    /// Moves the loads by Aitken's relaxation of their changes, and the beam's right side with
    /// them (from the unbalanced modal forces: no pass over the masses); returns the factor.
    fn relax_loads(&mut self, iteration: usize, previous: f64) -> f64 {
        let scale = 2.0 / self.beam.span;
        let relaxation = self.work.relax_forces(iteration, previous);
        let w = &mut self.work;
        for (r, u) in w.rhs.iter_mut().zip(&w.unbalanced) {
            *r -= scale * relaxation * u;
        }
        relaxation
    }

    /// Accepts the grid step to node t1: copies the work buffers into the state and updates the
    /// maxima.
    fn commit(&mut self, t1: f64, h: f64) {
        let w = &mut self.work;
        let s = &mut self.state;
        s.q.copy_from_slice(&w.q);
        s.qd.copy_from_slice(&w.qd);
        s.qdd.copy_from_slice(&w.qdd);
        for (old, new) in s.masses.iter().zip(w.next_masses.iter_mut()) {
            new.error_integral = integrate_error(old, new, h);
        }
        std::mem::swap(&mut s.masses, &mut w.next_masses);
        s.node += 1;
        s.ground.forget_before(t1);
        if let Some(layer) = &self.preview {
            s.preview_fallbacks += layer.plans.iter().filter(|p| **p == Plan::Failed).count() as u64;
        }
        if self.parameters.control.constraints {
            let limit = self.parameters.control.max_acceleration * (1.0 + 1e-9);
            for (count, m) in s.exceedances.iter_mut().zip(&s.masses) {
                if m.acceleration.abs() > limit {
                    *count += 1;
                }
            }
        }
        self.update_maxima(t1, h);
    }

    /// The masses at time t, eq. (39): positions x_k = v (t - t_g) - offset_k, whether each is on
    /// the span (the Heaviside window), and its mode shapes sin(n pi x_k / L) and rail.
    fn place_masses(&mut self, t: f64) {
        let n = self.beam.modes();
        let p = &self.parameters;
        let w = &mut self.work;
        for (k, offset) in self.offsets.iter().enumerate() {
            let x = p.train.speed * (t - p.train.entry_time) - offset;
            w.positions[k] = x;
            w.on_bridge[k] = (0.0..=self.beam.span).contains(&x);
            if w.on_bridge[k] {
                mode_shapes(
                    x / self.beam.span * std::f64::consts::PI,
                    &self.beam.wavenumbers,
                    &mut w.sines[k * n..(k + 1) * n],
                    &mut w.slopes[k * n..(k + 1) * n],
                );
            }
            w.rails[k] = self.profile.at(x);
        }
    }

    /// Guideway height and rate under mass k for given modal displacements and velocities.
    fn guideway_motion(&self, k: usize, q: &[f64], qd: &[f64]) -> GuidewayMotion {
        let n = self.beam.modes();
        let w = &self.work;
        let v = self.parameters.train.speed;
        let (rail, rail_slope) = w.rails[k];
        let (u, u_x, u_t) = if w.on_bridge[k] {
            let sines = &w.sines[k * n..(k + 1) * n];
            (dot(sines, q), dot(&w.slopes[k * n..(k + 1) * n], q), dot(sines, qd))
        } else {
            (0.0, 0.0, 0.0)
        };
        GuidewayMotion { height: u - rail, rate: u_t + v * u_x - v * rail_slope }
    }

    /// Guideway motion under mass k for the current beam iterate. Under Newmark's rule the beam
    /// velocity at the mass follows from its relation, S.v = S.v_pred + gamma/(beta dt) (S.q -
    /// S.q_pred), with both predictor products taken once per step: two passes over the modes,
    /// not three. The exact step relates each mode's velocity to its displacement by its own
    /// factor, so there it is the third product S.v.
    fn guideway_from_work(&self, k: usize, velocity_factor: f64) -> GuidewayMotion {
        let n = self.beam.modes();
        let w = &self.work;
        let v = self.parameters.train.speed;
        let (rail, rail_slope) = w.rails[k];
        let (u, u_x, u_t) = if w.on_bridge[k] {
            let (u, u_x) = dot_pair(&w.sines[k * n..(k + 1) * n], &w.slopes[k * n..(k + 1) * n], &w.q);
            let rate = if self.exact.is_some() {
                dot(&w.sines[k * n..(k + 1) * n], &w.qd)
            } else {
                let (u_pred, v_pred) = w.predicted_motion[k];
                v_pred + velocity_factor * (u - u_pred)
            };
            (u, u_x, rate)
        } else {
            (0.0, 0.0, 0.0)
        };
        GuidewayMotion { height: u - rail, rate: u_t + v * u_x - v * rail_slope }
    }

    /// Force G_k + f_k of a mass on the beam, the moving load of eq. (3) (N); the constant weight
    /// for a moving force.
    pub(crate) fn beam_load(&self, s: &MassState) -> f64 {
        match self.parameters.train.load_model {
            LoadModel::Maglev => self.unit.levitation_force(s) + self.unit.actuator_force(s),
            LoadModel::MovingForce => self.unit.weight,
        }
    }

    /// Time derivative of `beam_load` from the state (the constraint force's rate unknown: 0).
    fn beam_load_rate(&self, s: &MassState) -> f64 {
        match self.parameters.train.load_model {
            LoadModel::Maglev => {
                let u = &self.unit;
                -2.0 * u.coupling * (u.nominal_ratio - s.error) * s.error_rate
                    - u.lqr_stiffness * s.velocity
                    - u.lqr_damping * s.acceleration
            }
            LoadModel::MovingForce => 0.0,
        }
    }

    /// Beam accelerations consistent with the current loads (Newmark needs them at the start).
    fn settle_beam_accelerations(&mut self) {
        let n = self.beam.modes();
        let t = self.grid().node_time(self.state.node);
        self.place_masses(t);
        let separation = self.state.ground.separation_at(t);
        let delta_tension = self.beam.support_tension(separation);
        let scale = 2.0 / self.beam.span;
        let cable = self.beam.cable_coupling() * dot(&self.beam.cable_vector, &self.state.q);
        for i in 0..n {
            let mut force = self.beam.support_forcing() * separation * self.beam.cable_vector[i]
                - self.beam.modal_stiffness(i, delta_tension) * self.state.q[i]
                - cable * self.beam.cable_vector[i]
                - self.beam.damping * self.state.qd[i];
            for k in 0..self.offsets.len() {
                if self.work.on_bridge[k] {
                    force -= scale * self.beam_load(&self.state.masses[k]) * self.work.sines[k * n + i];
                }
            }
            self.state.qdd[i] = force / self.beam.mass_per_length;
        }
    }
}

/// int e dt at the end of a step of h by the trapezoidal rule (A s/m).
#[inline]
pub(crate) fn integrate_error(start: &MassState, end: &MassState, h: f64) -> f64 {
    start.error_integral + 0.5 * h * (start.error + end.error)
}
