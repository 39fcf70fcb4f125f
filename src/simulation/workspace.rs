//! The preallocated buffers of the stepping loop, and the grid step solved ahead of a
//! communication point.

use crate::beam::{NewmarkBeam, SupportMotion};
use crate::newmark::{Predictor, StepFactors};
use crate::vehicle::MassState;

/// The grid step solved ahead of a communication point between nodes: its result stays in
/// the workspace until the next step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct StepAhead {
    /// The node it starts from.
    pub node: u64,
    /// The inputs it was solved for.
    pub inputs: StepInputs,
    /// Its iterations and residual.
    pub convergence: (usize, f64),
}

/// What the towers give one grid step: the separation (m) and their vertical motion just
/// after its start node (a held input's new value there) and at its end node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct StepInputs {
    /// The separation just after the start node.
    pub start_separation: f64,
    /// The towers' vertical motion just after the start node.
    pub start_support: SupportMotion,
    /// The separation at the end node.
    pub separation: f64,
    /// The towers' vertical motion at the end node.
    pub support: SupportMotion,
}

impl StepInputs {
    /// Whether `other` is the same to the bit.
    pub fn same_as(&self, other: &StepInputs) -> bool {
        self.start_separation.to_bits() == other.start_separation.to_bits()
            && self.start_support == other.start_support
            && self.separation.to_bits() == other.separation.to_bits()
            && self.support == other.support
    }
}

/// Preallocated buffers of the stepping loop (no allocation per step).
#[derive(Clone, Debug)]
pub(super) struct Workspace {
    /// The Newmark factors of the current step.
    pub factors: StepFactors,
    /// sin(n pi x_k / L) of each mass k on the span, k n + i.
    pub sines: Vec<f64>,
    /// Their slopes d/dx, same layout (1/m).
    pub slopes: Vec<f64>,
    /// Rail height and slope under each mass (m, 1).
    pub rails: Vec<(f64, f64)>,
    /// Each mass's position x_k (m).
    pub positions: Vec<f64>,
    /// Whether each mass is on the span.
    pub on_bridge: Vec<bool>,
    /// Each mass's load on the beam as the beam was last solved for (N).
    pub forces: Vec<f64>,
    /// Their change in the last corrector pass (N).
    pub force_changes: Vec<f64>,
    /// The change of the pass before (N), for Aitken's factor.
    pub previous_changes: Vec<f64>,
    /// The masses at the end of the step being solved.
    pub next_masses: Vec<MassState>,
    /// Each mass's Newmark predictors (displacement, control error).
    pub predictors: Vec<(Predictor, Predictor)>,
    /// Whether the stopping curve has bound a mass in this step.
    pub gap_locked: Vec<bool>,
    /// Predicted modal displacements (m).
    pub q_pred: Vec<f64>,
    /// Predicted modal velocities (m/s).
    pub v_pred: Vec<f64>,
    /// The beam's step equations, factored.
    pub newmark: NewmarkBeam,
    /// Their right side without the mass loads.
    pub base_rhs: Vec<f64>,
    /// Their right side with the loads.
    pub rhs: Vec<f64>,
    /// The predictor's beam height and rate under each mass (m, m/s).
    pub predicted_motion: Vec<(f64, f64)>,
    /// Modal displacements of the current iterate (m).
    pub q: Vec<f64>,
    /// Modal velocities (m/s).
    pub qd: Vec<f64>,
    /// Modal accelerations (m/s^2).
    pub qdd: Vec<f64>,
    /// The modal accelerations the step starts from (`Simulation::start_accelerations`).
    pub start_qdd: Vec<f64>,
    /// Unbalanced generalised forces of the last pass (N).
    pub unbalanced: Vec<f64>,
    /// The towers' vertical motion at the end of the step.
    pub support_end: SupportMotion,
    /// Whether the towers move vertically over the step (else the line terms are skipped).
    pub support_moves: bool,
    /// The line's sine coefficients at the start of the step and their rates (m, m/s).
    pub line_start: (Vec<f64>, Vec<f64>),
    /// The same at its end (m, m/s).
    pub line_end: (Vec<f64>, Vec<f64>),
    /// The sine coefficients of the line's change at the start node and of its rate's, where
    /// the towers' vertical inputs take new values there.
    pub line_change: (Vec<f64>, Vec<f64>),
    /// The exact step's force of the line at the end, c P v' + s_n P v (N/m).
    pub line_force: Vec<f64>,
}

impl Workspace {
    /// Buffers for n modes and k masses.
    pub fn new(n: usize, k: usize) -> Self {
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
            start_qdd: vec![0.0; n],
            unbalanced: vec![0.0; n],
            support_end: SupportMotion::default(),
            support_moves: false,
            line_start: (vec![0.0; n], vec![0.0; n]),
            line_end: (vec![0.0; n], vec![0.0; n]),
            line_change: (vec![0.0; n], vec![0.0; n]),
            line_force: vec![0.0; n],
        }
    }

    /// Moves the beam loads toward the masses' new forces with Aitken's dynamic relaxation.
    ///
    /// A mass held by the gap constraint follows the beam rigidly, which makes plain
    /// Gauss-Seidel between beam and masses converge slowly or not at all; Aitken's factor
    /// (a secant update on the interface forces) restores fast convergence. The first
    /// iteration of each step takes the full update.
    pub fn relax_forces(&mut self, iteration: usize, previous: f64) -> f64 {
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
