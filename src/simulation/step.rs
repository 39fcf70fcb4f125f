//! One internal step of section 5 (Fig. 3) as named stages: the predictor (`predict`, with
//! the predictive layer's plans), the corrector's beam solve (`solve_beam`) and mass correction
//! (`correct_masses`, eq. (33) in `corrector`), the equilibrium check of eq. (40)
//! (`check_equilibrium`), the relaxation of the loads, and the commit of an accepted step; and
//! the grid steps a communication interval takes (`grid_step`, `step_past`).

use super::corrector::{correct_mass, RuleInputs};
use super::crossing::StateView;
use super::workspace::{StepAhead, StepInputs};
use super::{Simulation, SolverError};
use crate::beam::{mode_shapes, NewmarkBeam, SupportMotion};
use crate::control::Plan;
use crate::dot_product::{dot, dot_pair, project_and_load};
use crate::newmark::{correct_from_displacement, DenseOutput, Kinematics, Predictor, StepFactors};
use crate::parameters::LoadModel;
use crate::preview::PreviewView;
use crate::vehicle::{integrate_error, GuidewayMotion, MassState};

impl Simulation {
    /// The grid step from the last node to the next with the inputs over it, into the
    /// workspace: solved, or the step solved ahead when those inputs are the same.
    fn solve_next(&mut self) -> Result<StepAhead, SolverError> {
        let node = self.state.node;
        let grid = self.grid();
        let (t0, t1) = (grid.node_time(node), grid.node_time(node + 1));
        let (ground, vertical) = (&self.state.ground, &self.state.vertical);
        let inputs = StepInputs {
            start_separation: ground.separation_after(t0).unwrap_or(self.state.balanced_separation),
            start_support: vertical
                .motion_after(t0)
                .map_or(self.state.support, |(left, right)| SupportMotion { left, right }),
            separation: ground.separation_at(t1),
            support: self.support_at(t1),
        };
        match self.ahead.take() {
            Some(ahead) if ahead.node == node && ahead.inputs.same_as(&inputs) => Ok(ahead),
            _ => {
                let convergence = self.solve_step(self.step, t1, inputs)?;
                Ok(StepAhead { node, inputs, convergence })
            }
        }
    }

    /// The grid step from the last node to the next, checked and committed.
    pub(super) fn grid_step(&mut self) -> Result<(usize, f64), SolverError> {
        let step = self.solve_next()?;
        let (h, t1) = (self.step, self.grid().node_time(step.node + 1));
        let w = &self.work;
        self.check_gaps(&w.next_masses, t1)?;
        let view =
            StateView { q: &w.q, qd: &w.qd, qdd: &w.qdd, masses: &w.next_masses, support: w.support_end };
        self.check_finite(t1, view)?;
        self.commit(t1, h, step.inputs.separation);
        Ok(step.convergence)
    }

    /// The outputs at `end`, between the last node and the next: the grid step past it,
    /// interpolated at `end` and kept in the workspace, not committed.
    pub(super) fn step_past(&mut self, end: f64) -> Result<(usize, f64), SolverError> {
        let step = self.solve_next()?;
        self.ahead = Some(step);
        let (h, grid) = (self.step, self.grid());
        let dense = DenseOutput::new(((end - grid.node_time(step.node)) / h).clamp(0.0, 1.0), h);
        let (s, w) = (&self.state, &self.work);
        let start = StateView { q: &s.q, qd: &s.qd, qdd: &s.qdd, masses: &s.masses, support: s.support };
        let stop =
            StateView { q: &w.q, qd: &w.qd, qdd: &w.qdd, masses: &w.next_masses, support: w.support_end };
        self.next_point.interpolate(&dense, (start, stop), self.support_at(end));
        let view = self.next_point.view();
        self.check_gaps(view.masses, end)?;
        self.check_finite(end, view)?;
        std::mem::swap(&mut self.point, &mut self.next_point);
        self.point.active = true;
        Ok(step.convergence)
    }

    /// Recomputes the outputs between nodes from the state (after a restore or a change).
    pub(super) fn refresh_outputs(&mut self) -> Result<(), SolverError> {
        if self.grid().locate(self.state.time).on_node {
            self.point.active = false;
            return Ok(());
        }
        self.step_past(self.state.time).map(|_| ())
    }

    /// The towers' vertical motion at t (the right one lagged with wave passage).
    pub(super) fn support_at(&self, t: f64) -> SupportMotion {
        let (left, right) = self.state.vertical.motion_at(t);
        SupportMotion { left, right }
    }

    /// One Newmark step of length h ending at t1 with the towers' `inputs` over it: predictor,
    /// then beam solve, mass correction and equilibrium check until the unbalanced forces
    /// vanish. The result stays in the workspace.
    fn solve_step(&mut self, h: f64, t1: f64, inputs: StepInputs) -> Result<(usize, f64), SolverError> {
        let (tolerance, max_iterations) =
            (self.parameters.solver.tolerance, self.parameters.solver.max_iterations);
        self.predict(h, t1, inputs);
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
        let vertical = view.support;
        let finite = bounded(view.q)
            && bounded(view.qd)
            && bounded(view.qdd)
            && (cable + left + right + front).is_finite()
            && vertical.is_finite()
            && view.masses.iter().all(|s| self.unit.outputs_are_finite(s));
        if finite {
            Ok(())
        } else {
            Err(SolverError::NonFinite { time: t })
        }
    }

    /// Predictor of the step of h ending at t1 with the towers' `inputs` over it: the beam's
    /// Newmark equations factored with their right side, the masses placed at t1 with their
    /// predictors, and the predicted loads.
    fn predict(&mut self, h: f64, t1: f64, inputs: StepInputs) {
        let (beta, gamma) = (self.parameters.solver.newmark_beta, self.parameters.solver.newmark_gamma);
        self.work.factors = StepFactors::new(h, beta, gamma);
        self.plan_preview(self.grid().node_time(self.state.node));
        self.predict_beam(h, inputs);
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

    /// The beam's predictor and its factored equations for the step of h. Under vertical support
    /// motion the modal state is the deflection less the line between the ends: the step takes
    /// the whole deflection's coefficients z = q + P v from the start (continuous, whatever the
    /// inputs do at a node), and measures its predictor from the line at the end, so that the
    /// equations of q stay as they are; the exact step, whose own stiffness acts on z, adds the
    /// line's force c P v' + s_n P v at the end (`line_force`).
    ///
    /// The step's force is linear from its start to its end. Where a held input takes a new
    /// value at the start node, the step starts from the force of the new value, not from the
    /// accelerations the node balanced with the old one (`start_accelerations`): a stair
    /// entered as a ramp over the first step came a half step late, and the response to held
    /// inputs converged at first order in the step.
    fn predict_beam(&mut self, h: f64, inputs: StepInputs) {
        let (beta, gamma) = (self.parameters.solver.newmark_beta, self.parameters.solver.newmark_gamma);
        let StepInputs { separation, support, .. } = inputs;
        self.start_accelerations(inputs);
        let w = &mut self.work;
        let s = &self.state;
        w.support_end = support;
        w.support_moves = !(support.is_still() && s.support.is_still());
        if w.support_moves {
            self.beam.line_coefficients(&s.support, &mut w.line_start.0, &mut w.line_start.1);
            self.beam.line_coefficients(&support, &mut w.line_end.0, &mut w.line_end.1);
        }
        // The start of the whole deflection, z = q + P v and its rate.
        let start = |i: usize| match w.support_moves {
            true => (s.q[i] + w.line_start.0[i], s.qd[i] + w.line_start.1[i]),
            false => (s.q[i], s.qd[i]),
        };
        let delta_tension = self.beam.support_tension(separation);
        for i in 0..s.q.len() {
            let (q0, v0) = start(i);
            let a0 = w.start_qdd[i];
            (w.q_pred[i], w.v_pred[i]) = match &self.exact {
                Some(exact) => exact.free_step(i, q0, v0, a0),
                None => {
                    let predictor = Predictor::new(q0, v0, a0, h, beta, gamma);
                    (predictor.displacement, predictor.velocity)
                }
            };
            if w.support_moves {
                w.q_pred[i] -= w.line_end.0[i];
                w.v_pred[i] -= w.line_end.1[i];
            }
        }
        if let Some(exact) = &self.exact {
            w.newmark.factor_exact(&self.beam, delta_tension, exact);
            NewmarkBeam::right_side_exact(&self.beam, separation, exact, &w.q_pred, &mut w.base_rhs);
            if w.support_moves {
                for i in 0..s.q.len() {
                    let stiffness = self.beam.modal_stiffness(i, 0.0);
                    w.line_force[i] = self.beam.damping * w.line_end.1[i] + stiffness * w.line_end.0[i];
                    w.base_rhs[i] += w.line_force[i];
                }
            }
        } else {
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

    /// The beam's accelerations the step starts from, into the workspace: the node's, plus
    /// the change of the forces of eq. (36) where the inputs just after the node differ from
    /// those the node balanced. A new separation changes the support forcing and the tension's
    /// stiffness; a new vertical position of the towers, the deflection continuous, moves the
    /// modal state q = z - P v by the line's change, which its stiffness, the cable's and the
    /// damping (with the line's rate) feel at once.
    fn start_accelerations(&mut self, inputs: StepInputs) {
        let (s, w, beam) = (&self.state, &mut self.work, &self.beam);
        w.start_qdd.copy_from_slice(&s.qdd);
        let jump = inputs.start_separation - s.balanced_separation;
        let support_jump = inputs.start_support != s.support;
        if jump == 0.0 && !support_jump {
            return;
        }
        let tension = beam.support_tension(inputs.start_separation);
        let tension_change = tension - beam.support_tension(s.balanced_separation);
        let forcing = beam.support_forcing() * jump;
        let horizontal = |i: usize| {
            let k2 = beam.wavenumbers[i] * beam.wavenumbers[i];
            forcing * beam.cable_vector[i] - k2 * tension_change * s.q[i]
        };
        if !support_jump {
            for (i, a) in w.start_qdd.iter_mut().enumerate() {
                *a += horizontal(i) / beam.mass_per_length;
            }
            return;
        }
        let (start, node) = (inputs.start_support, s.support);
        let change = SupportMotion {
            left: (start.left.0 - node.left.0, start.left.1 - node.left.1),
            right: (start.right.0 - node.right.0, start.right.1 - node.right.1),
        };
        let (line, line_rate) = (&mut w.line_change.0, &mut w.line_change.1);
        beam.line_coefficients(&change, line, line_rate);
        let cable = beam.cable_coupling() * dot(&beam.cable_vector, line);
        for (i, a) in w.start_qdd.iter_mut().enumerate() {
            let vertical = beam.modal_stiffness(i, tension) * line[i]
                + cable * beam.cable_vector[i]
                + beam.damping * line_rate[i];
            *a += (horizontal(i) + vertical) / beam.mass_per_length;
        }
    }

    /// The predictive layer's plans for the step from the node at t, from a view of the model.
    fn plan_preview(&mut self, t: f64) {
        let (Some(mut layer), Some(mut memory)) = (self.preview.take(), self.state.preview.take()) else {
            return;
        };
        layer.measure(&mut memory.ground, t, &self.state.ground, &self.state.vertical);
        // The layer plans once per sample and its word holds until the next: a sampled-data
        // controller, whatever the internal step.
        if memory.planned_at == Some(memory.ground.samples) {
            self.preview = Some(layer);
            self.state.preview = Some(memory);
            return;
        }
        let train = &self.parameters.train;
        let view = PreviewView {
            time: t,
            beam: &self.beam,
            modal: (&self.state.q, &self.state.qd),
            masses: &self.state.masses,
            beam_load: &|s| self.beam_load(s),
            offsets: &self.offsets,
            front: train.speed * (t - train.entry_time),
            speed: train.speed,
            ground: &self.state.ground,
            vertical: &self.state.vertical,
            estimate: &memory.ground,
            support: self.state.support,
            profile: &self.profile,
            control: &self.parameters.control,
            limits: &self.limits,
        };
        layer.plan(&view, &mut memory.jerks, &mut memory.plans);
        memory.planned_at = Some(memory.ground.samples);
        self.preview = Some(layer);
        self.state.preview = Some(memory);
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
                if w.support_moves {
                    // The exact step's force includes the line's, which moves z, not q.
                    w.qdd[i] -= w.line_force[i] / self.beam.mass_per_length;
                }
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
                let plan = self.state.preview.as_ref().map(|memory| memory.plans[k]);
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
    fn commit(&mut self, t1: f64, h: f64, separation: f64) {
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
        s.support = w.support_end;
        s.balanced_separation = separation;
        s.ground.forget_before(t1);
        s.vertical.forget_before(t1);
        if let Some(memory) = &s.preview {
            let leaving = |plan: &&Plan| matches!(plan, Plan::Follow { leaves_band: true, .. });
            s.preview_fallbacks += memory.plans.iter().filter(leaving).count() as u64;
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
    pub(super) fn place_masses(&mut self, t: f64) {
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

    /// Guideway height and rate under mass k for given modal displacements and velocities,
    /// measured from the line of `support`.
    pub(super) fn guideway_motion(
        &self,
        k: usize,
        (q, qd): (&[f64], &[f64]),
        support: SupportMotion,
    ) -> GuidewayMotion {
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
        self.on_line(
            k,
            GuidewayMotion { height: u - rail, rate: u_t + v * u_x - v * rail_slope, reference: (0.0, 0.0) },
            support,
        )
    }

    /// The guideway motion `relative` (to the line between the deck's ends) under mass k, put
    /// on the line of `support`: on the span the line, off it the ground on its side; the line
    /// is what the LQR refers to. Unchanged, bit for bit, while the towers do not move vertically.
    fn on_line(&self, k: usize, relative: GuidewayMotion, support: SupportMotion) -> GuidewayMotion {
        if support.is_still() {
            return relative;
        }
        let (x, span) = (self.work.positions[k], self.beam.span);
        let (line, line_rate) = support.line_at(x, span);
        let path_rate = line_rate + self.parameters.train.speed * support.slope_at(x, span);
        GuidewayMotion {
            height: line + relative.height,
            rate: path_rate + relative.rate,
            reference: (line, path_rate),
        }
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
        let relative =
            GuidewayMotion { height: u - rail, rate: u_t + v * u_x - v * rail_slope, reference: (0.0, 0.0) };
        self.on_line(k, relative, w.support_end)
    }

    /// Force G_k + f_k of a mass on the beam, the moving load of eq. (3) (N); the constant weight
    /// for a moving force.
    fn beam_load(&self, s: &MassState) -> f64 {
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
                    - u.lqr_stiffness * (s.velocity - s.reference_rate)
                    - u.lqr_damping * s.acceleration
            }
            LoadModel::MovingForce => 0.0,
        }
    }

    /// Beam accelerations consistent with the current loads (Newmark needs them at the start).
    pub(super) fn settle_beam_accelerations(&mut self) {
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
        self.state.balanced_separation = separation;
    }
}
