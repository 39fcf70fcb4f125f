//! What the crossing shows: the outputs of the masses, of the beam at its stations and of the
//! cable at the communication time, and the running maxima over the crossing window, sampled
//! on the grid nodes.

use super::crossing::{CrossingMaxima, MassOutput, STATIONS};
use super::Simulation;
use crate::beam::SupportMotion;
use crate::dot_product::dot;
use crate::filters::Cascade;

impl Simulation {
    /// Runs the filters of the reported quantities over the grid node at t, then updates the
    /// crossing maxima with that node's state when t is inside the crossing window.
    pub(super) fn update_maxima(&mut self, t: f64, h: f64) {
        let n = self.beam.modes();
        let reporting = self.reporting;
        let f = &mut self.state.filters;
        let band = reporting.band_modes;
        for (j, row) in self.station_sines.chunks(n).enumerate() {
            let raw = dot(&row[..band], &self.state.qdd[..band]);
            let memory = &mut f.deck[j * Cascade::<2>::STATE..(j + 1) * Cascade::<2>::STATE];
            f.deck_acceleration[j] = reporting.deck.step(memory, raw);
        }
        for (k, s) in self.state.masses.iter().enumerate() {
            let memory = &mut f.comfort[k * Cascade::<4>::STATE..(k + 1) * Cascade::<4>::STATE];
            let weighted = reporting.comfort.step(memory, s.acceleration);
            f.weighted[k] = weighted;
            f.mean_square[k] += reporting.rms_weight * (weighted * weighted - f.mean_square[k]);
        }
        let (window_start, window_end) = self.parameters.crossing_window();
        if t < window_start || t > window_end {
            return;
        }
        let f = &mut self.state.filters;
        let mut largest_rms: f64 = 0.0;
        for (max, ms) in f.max_rms.iter_mut().zip(&f.mean_square) {
            let rms = ms.sqrt();
            *max = max.max(rms);
            largest_rms = largest_rms.max(rms);
        }
        let weight = self.unit.weight;
        let limit = self.parameters.control.max_acceleration * (1.0 + 1e-9);
        let mut sample = CrossingMaxima { started: true, min_gap: f64::MAX, ..CrossingMaxima::default() };
        for s in &self.state.masses {
            let g = self.unit.levitation_force(s);
            let f = self.unit.actuator_force(s);
            sample.max_acceleration = sample.max_acceleration.max(s.acceleration.abs());
            sample.min_gap = sample.min_gap.min(s.gap);
            sample.max_gap = sample.max_gap.max(s.gap);
            sample.max_control_effort = sample.max_control_effort.max(((g - weight + f) / weight).abs());
            sample.max_actuator_effort = sample.max_actuator_effort.max((f / weight).abs());
            sample.max_levitation_effort = sample.max_levitation_effort.max(((g - weight) / weight).abs());
            sample.max_constraint_force = sample.max_constraint_force.max(s.constraint_force.abs());
            if s.acceleration.abs() > limit {
                sample.exceedance_time += h;
            }
        }
        sample.max_comfort_rms = largest_rms;
        for (j, row) in self.station_sines.chunks(n).enumerate() {
            sample.max_beam_acceleration[j] = dot(row, &self.state.qdd).abs();
            let line =
                Line::Height.at(self.state.support, ((j + 1) as f64 / 20.0 * self.beam.span, self.beam.span));
            sample.max_beam_deflection[j] = with_line(dot(row, &self.state.q), line).abs();
            sample.max_deck_acceleration[j] = self.state.filters.deck_acceleration[j].abs();
        }
        self.state.maxima.merge(&sample);
    }

    /// Outputs of mass k (0-based).
    pub fn mass(&self, k: usize) -> MassOutput {
        let s = &self.outputs().masses[k];
        let p = &self.parameters;
        let position = p.train.speed * (self.state.time - p.train.entry_time) - self.offsets[k];
        let (g, f, weight) = (self.unit.levitation_force(s), self.unit.actuator_force(s), self.unit.weight);
        MassOutput {
            position,
            on_bridge: (0.0..=self.beam.span).contains(&position),
            gap: s.gap,
            displacement: s.displacement,
            velocity: s.velocity,
            acceleration: s.acceleration,
            levitation_force: g,
            actuator_force: f,
            constraint_force: s.constraint_force,
            control_effort: (g - weight + f) / weight,
            delta_f: f,
            delta_g: g - weight,
            current: self.unit.current(s),
            voltage: self.unit.voltage(s),
            rule: s.rule,
        }
    }

    /// Beam deflection u(x) (m, upward).
    pub fn deflection_at(&self, x: f64) -> f64 {
        let view = self.outputs();
        with_line(self.beam.evaluate(view.q, x), Line::Height.at(view.support, (x, self.beam.span)))
    }

    /// Beam velocity du/dt at x (m/s).
    pub fn velocity_at(&self, x: f64) -> f64 {
        let view = self.outputs();
        with_line(self.beam.evaluate(view.qd, x), Line::Rate.at(view.support, (x, self.beam.span)))
    }

    /// Beam acceleration d2u/dt2 at x (m/s^2).
    pub fn acceleration_at(&self, x: f64) -> f64 {
        self.beam.evaluate(self.outputs().qdd, x)
    }

    /// Deflection at the stations x/L = j/20, j = 1..19 (m).
    pub fn station_deflections(&self) -> [f64; STATIONS] {
        self.stations(self.outputs().q, Line::Height)
    }

    /// Velocity at the stations x/L = j/20, j = 1..19 (m/s).
    pub fn station_velocities(&self) -> [f64; STATIONS] {
        self.stations(self.outputs().qd, Line::Rate)
    }

    /// Acceleration at the stations x/L = j/20, j = 1..19 (m/s^2).
    pub fn station_accelerations(&self) -> [f64; STATIONS] {
        self.stations(self.outputs().qdd, Line::Neither)
    }

    /// Deflection at station x/L = (j + 1)/20 (m).
    pub fn station_deflection(&self, j: usize) -> f64 {
        self.station(j, self.outputs().q, Line::Height)
    }

    /// Velocity at station x/L = (j + 1)/20 (m/s).
    pub fn station_velocity(&self, j: usize) -> f64 {
        self.station(j, self.outputs().qd, Line::Rate)
    }

    /// Acceleration at station x/L = (j + 1)/20 (m/s^2).
    pub fn station_acceleration(&self, j: usize) -> f64 {
        self.station(j, self.outputs().qdd, Line::Neither)
    }

    /// Modal values summed at station j, with the `line`'s part of the support motion.
    fn station(&self, j: usize, values: &[f64], line: Line) -> f64 {
        let n = self.beam.modes();
        let x = (j + 1) as f64 / 20.0 * self.beam.span;
        with_line(
            dot(&self.station_sines[j * n..(j + 1) * n], values),
            line.at(self.outputs().support, (x, self.beam.span)),
        )
    }

    /// Modal values summed at every station.
    fn stations(&self, values: &[f64], line: Line) -> [f64; STATIONS] {
        let mut out = [0.0; STATIONS];
        let support = self.outputs().support;
        for (j, (o, row)) in out.iter_mut().zip(self.station_sines.chunks(self.beam.modes())).enumerate() {
            *o = with_line(
                dot(row, values),
                line.at(support, ((j + 1) as f64 / 20.0 * self.beam.span, self.beam.span)),
            );
        }
        out
    }

    /// Cable tension increment Delta T (N).
    pub fn cable_tension_increment(&self) -> f64 {
        let s = &self.state;
        self.beam.tension_increment(s.ground.separation_at(s.time), self.outputs().q)
    }

    /// Upper end of the EN 1990 A2.4.4.2.1 deck-acceleration band in use (Hz).
    pub fn deck_band(&self) -> f64 {
        self.reporting.deck_band
    }

    /// Largest band-limited deck acceleration over the stations and the crossing (m/s^2).
    pub fn max_deck_acceleration(&self) -> f64 {
        self.state.maxima.max_deck_acceleration.iter().fold(0.0, |m, &a| m.max(a))
    }

    /// ISO 2631-1 W_k running r.m.s. of mass k at the last grid node (m/s^2).
    pub fn comfort_rms(&self, k: usize) -> f64 {
        self.state.filters.mean_square[k].sqrt()
    }

    /// Largest W_k running r.m.s. of mass k over the crossing (m/s^2).
    pub fn max_comfort_rms(&self, k: usize) -> f64 {
        self.state.filters.max_rms[k]
    }

    /// Left and right tower displacements now (m).
    pub fn tower_displacements(&self) -> (f64, f64) {
        let s = &self.state;
        (s.ground.left_at(s.time), s.ground.right_at(s.time))
    }

    /// Left and right tower vertical displacements now (m, upward).
    pub fn tower_vertical_displacements(&self) -> (f64, f64) {
        let s = &self.state;
        (s.vertical.left_at(s.time), s.vertical.right_at(s.time))
    }
}

/// Which part of the quasi-static line an output adds to its modal sum.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Line {
    /// Its height (deflections).
    Height,
    /// Its rate (velocities).
    Rate,
    /// None (accelerations: the line's is zero between the inputs' pieces).
    Neither,
}

impl Line {
    /// This part of the line of `support` at x on a span `span`, None while the towers do not
    /// move vertically.
    fn at(self, support: SupportMotion, (x, span): (f64, f64)) -> Option<f64> {
        if support.is_still() {
            return None;
        }
        let (height, rate) = support.line_at(x, span);
        match self {
            Line::Height => Some(height),
            Line::Rate => Some(rate),
            Line::Neither => None,
        }
    }
}

/// A modal sum with the line's part added where there is one (unchanged, bit for bit, where not).
fn with_line(sum: f64, line: Option<f64>) -> f64 {
    line.map_or(sum, |line| line + sum)
}
