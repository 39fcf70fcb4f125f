//! What the crossing shows: the outputs of the masses, of the beam at its stations and of the
//! cable at the communication time, and the running maxima over the crossing window, sampled
//! on the grid nodes.

use super::crossing::{CrossingMaxima, MassOutput, STATIONS};
use super::Simulation;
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
            sample.max_beam_deflection[j] = dot(row, &self.state.q).abs();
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
        self.beam.evaluate(self.outputs().q, x)
    }

    /// Beam velocity du/dt at x (m/s).
    pub fn velocity_at(&self, x: f64) -> f64 {
        self.beam.evaluate(self.outputs().qd, x)
    }

    /// Beam acceleration d2u/dt2 at x (m/s^2).
    pub fn acceleration_at(&self, x: f64) -> f64 {
        self.beam.evaluate(self.outputs().qdd, x)
    }

    /// Deflection at the stations x/L = j/20, j = 1..19 (m).
    pub fn station_deflections(&self) -> [f64; STATIONS] {
        self.stations(self.outputs().q)
    }

    /// Velocity at the stations x/L = j/20, j = 1..19 (m/s).
    pub fn station_velocities(&self) -> [f64; STATIONS] {
        self.stations(self.outputs().qd)
    }

    /// Acceleration at the stations x/L = j/20, j = 1..19 (m/s^2).
    pub fn station_accelerations(&self) -> [f64; STATIONS] {
        self.stations(self.outputs().qdd)
    }

    /// Deflection at station x/L = (j + 1)/20 (m).
    pub fn station_deflection(&self, j: usize) -> f64 {
        self.station(j, self.outputs().q)
    }

    /// Velocity at station x/L = (j + 1)/20 (m/s).
    pub fn station_velocity(&self, j: usize) -> f64 {
        self.station(j, self.outputs().qd)
    }

    /// Acceleration at station x/L = (j + 1)/20 (m/s^2).
    pub fn station_acceleration(&self, j: usize) -> f64 {
        self.station(j, self.outputs().qdd)
    }

    /// Modal values summed at station j.
    fn station(&self, j: usize, values: &[f64]) -> f64 {
        let n = self.beam.modes();
        dot(&self.station_sines[j * n..(j + 1) * n], values)
    }

    /// Modal values summed at every station.
    fn stations(&self, values: &[f64]) -> [f64; STATIONS] {
        let mut out = [0.0; STATIONS];
        for (o, row) in out.iter_mut().zip(self.station_sines.chunks(self.beam.modes())) {
            *o = dot(row, values);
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
}
