//! Forecast of the guideway height under each mass over the preview horizon, from the model's
//! own state (issue 13, the predictive constraint layer).
//!
//! The beam's modal equations (eq. (38)) with the cable's rank-one term, m q'' + c q' + K q = F,
//! are decoupled once by the eigenvectors of K / m (the undamped natural modes; the damping
//! c / m is the same for every mode, so it stays diagonal). The cable couples only the sines
//! its vector reaches (the odd ones); the others are natural modes as they are, so only that
//! block is transformed (a quarter of the products of the whole matrix). Each natural mode is
//! then advanced exactly over a knot under a force held at its value in the knot's middle: the
//! masses' present loads at their positions then (they move at the train speed; what the
//! controller will add is not known and is left out) and the support forcing of eq. (36) for
//! the tower separation then, as `tower_forecast` gives it. A mass's mode shapes at the next
//! half knot are those of its phase turned by one fixed angle: one sine and cosine per mass and
//! plan instead of one per mass and half knot. The cable's tension increment Delta T_s of the
//! present separation is left out of the stiffness (its share of the tension is below 1e-3 for
//! the paper's records). The guideway under a mass is u(x) - r(x) at its position at each knot.
//!
//! What the forecast knows (the beam's modal state, the tower inputs, the train's loads and
//! positions, the rail) is an idealisation: a vehicle would have to estimate it from
//! measurements and a model of the bridge. docs/INTERPRETATION.md says so.

use crate::beam::{mode_shapes_of, sine_harmonics, SupportMotion, SuspendedBeam};
use crate::dot_product::{dot, dot_pair};
use crate::matrix_exponential::{exponential, Norm};
use nalgebra::{DMatrix, SymmetricEigen};

/// A mass as the forecast sees it: where it is now and the load it puts on the beam.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MovingLoad {
    /// Position x_k from the left tower now (m); off the span before 0 and after L.
    pub position: f64,
    /// Its load G_k + f_k on the beam now (N).
    pub load: f64,
}

/// The natural modes of K / m in the sine basis: the sines the cable couples (`coupled`) mix
/// by the eigenvectors of their block, the others (`decoupled`) are natural modes themselves.
/// Natural mode m < C is the block's eigenvector m, mode C + d the sine `decoupled[d]`.
#[derive(Clone, Debug)]
struct NaturalModes {
    coupled: Vec<usize>,
    decoupled: Vec<usize>,
    /// The block's eigenvectors by rows: row m natural mode m over the coupled sines (C x C).
    to_modes: Vec<f64>,
    /// Their transpose: row i the coupled sine i of every coupled natural mode.
    to_sines: Vec<f64>,
    /// Per natural mode, omega^2 (1/s^2).
    squared_frequency: Vec<f64>,
    /// The coupled sine coefficients of an expansion.
    gathered: Vec<f64>,
}

impl NaturalModes {
    /// The natural modes of `beam`'s K / m.
    fn of(beam: &SuspendedBeam) -> Self {
        let coupling = beam.cable_coupling();
        let (coupled, decoupled): (Vec<usize>, Vec<usize>) =
            (0..beam.modes()).partition(|&i| coupling != 0.0 && beam.cable_vector[i] != 0.0);
        let c = coupled.len();
        let block = DMatrix::from_fn(c, c, |i, j| {
            let (i, j) = (coupled[i], coupled[j]);
            let diagonal = if i == j { beam.modal_stiffness(i, 0.0) } else { 0.0 };
            (diagonal + coupling * beam.cable_vector[i] * beam.cable_vector[j]) / beam.mass_per_length
        });
        // nalgebra refuses the decomposition of an empty block (a beam without a cable).
        let eigen = (c > 0).then(|| SymmetricEigen::new(block));
        let (values, vectors) = match &eigen {
            Some(eigen) => (eigen.eigenvalues.as_slice(), eigen.eigenvectors.clone()),
            None => (&[][..], DMatrix::zeros(0, 0)),
        };
        let squared_frequency = values
            .iter()
            .copied()
            .chain(decoupled.iter().map(|&i| beam.modal_stiffness(i, 0.0) / beam.mass_per_length))
            .map(|w2| w2.max(0.0))
            .collect();
        NaturalModes {
            // nalgebra stores by columns: the columns of V are the rows of V^T.
            to_modes: vectors.as_slice().to_vec(),
            to_sines: vectors.transpose().as_slice().to_vec(),
            squared_frequency,
            gathered: vec![0.0; c],
            coupled,
            decoupled,
        }
    }

    /// The natural coordinates of the sine coefficients `sines` into `natural`.
    fn project(&mut self, sines: &[f64], natural: &mut [f64]) {
        let c = self.coupled.len();
        for (f, &i) in self.gathered.iter_mut().zip(&self.coupled) {
            *f = sines[i];
        }
        // eta = V^T f: the sum of V's rows scaled by f.
        let (coupled, rest) = natural.split_at_mut(c);
        sum_of_rows(&self.gathered, &self.to_sines, coupled);
        for (eta, &i) in rest.iter_mut().zip(&self.decoupled) {
            *eta = sines[i];
        }
    }

    /// The sine coefficients of the natural coordinates `natural` into `sines`.
    fn expand(&mut self, natural: &[f64], sines: &mut [f64]) {
        let c = self.coupled.len();
        // q = V eta: the sum of V's columns scaled by eta.
        sum_of_rows(&natural[..c], &self.to_modes, &mut self.gathered);
        for (&q, &i) in self.gathered.iter().zip(&self.coupled) {
            sines[i] = q;
        }
        for (eta, &i) in natural[c..].iter().zip(&self.decoupled) {
            sines[i] = *eta;
        }
    }
}

/// The guideway ahead of every mass: heights at the knots and the rate at the last one.
#[derive(Clone, Debug)]
pub struct GuidewayForecast {
    /// Knot length (s).
    knot: f64,
    /// Number of knots K.
    knots: usize,
    modes: NaturalModes,
    /// Per natural mode, the exact step over a knot of (eta - eta_static, eta') (row-major 2x2).
    transition: Vec<[f64; 4]>,
    eta: Vec<f64>,
    eta_rate: Vec<f64>,
    /// The natural modes' forces.
    natural_force: Vec<f64>,
    force: Vec<f64>,
    q: Vec<f64>,
    sines: Vec<f64>,
    slopes: Vec<f64>,
    /// Per mass, sin and cos of pi x / L at its position at the next half knot: the positions
    /// advance by the same angle every half knot, so the phases turn by one rotation.
    phases: Vec<(f64, f64)>,
    /// Sine coefficients of the vertical support line and of its rate (m, m/s).
    line: (Vec<f64>, Vec<f64>),
    /// Heights under mass k at knot j (m), index k K + j (knot j at t + (j + 1) dt).
    heights: Vec<f64>,
    /// Guideway rate under each mass at the last knot (m/s).
    final_rates: Vec<f64>,
}

impl GuidewayForecast {
    /// The forecast of `knots` knots of `knot` seconds for `beam` and `masses` masses.
    pub fn new(beam: &SuspendedBeam, knot: f64, knots: usize, masses: usize) -> Self {
        let n = beam.modes();
        let modes = NaturalModes::of(beam);
        let damping = beam.damping / beam.mass_per_length;
        let transition =
            modes.squared_frequency.iter().map(|&w2| oscillator_step(w2, damping, knot)).collect();
        GuidewayForecast {
            knot,
            knots,
            modes,
            transition,
            eta: vec![0.0; n],
            eta_rate: vec![0.0; n],
            natural_force: vec![0.0; n],
            force: vec![0.0; n],
            q: vec![0.0; n],
            sines: vec![0.0; n],
            slopes: vec![0.0; n],
            phases: vec![(0.0, 1.0); masses],
            line: (vec![0.0; n], vec![0.0; n]),
            heights: vec![0.0; masses * knots],
            final_rates: vec![0.0; masses],
        }
    }

    /// Knot length (s).
    pub fn knot(&self) -> f64 {
        self.knot
    }

    /// The heights forecast under mass k at the knots 1..K (m).
    pub fn heights(&self, k: usize) -> &[f64] {
        &self.heights[k * self.knots..(k + 1) * self.knots]
    }

    /// The guideway rate forecast under mass k at the last knot (m/s).
    pub fn final_rate(&self, k: usize) -> f64 {
        self.final_rates[k]
    }

    /// Forecasts from the modal state (q, q') now: `towers` gives the tower separation (m) and
    /// the towers' vertical motion tau seconds ahead, `rail(x)` the rail's height and slope at
    /// x, `speed` is the train's. Under vertical support motion the modal state is the
    /// deflection less the line between the deck's ends (`SupportMotion`, its value now is the
    /// one the state is measured from): the natural modes then carry the whole deflection
    /// z = q + P v, loaded by the line's stiffness and damping forces, and the guideway is the
    /// line plus what z has above it.
    pub fn run(
        &mut self,
        beam: &SuspendedBeam,
        (q, qd): (&[f64], &[f64]),
        masses: &[MovingLoad],
        speed: f64,
        (separation, vertical): (impl Fn(f64) -> f64, impl Fn(f64) -> SupportMotion),
        rail: impl Fn(f64) -> (f64, f64),
    ) {
        let half = 0.5 * self.knot;
        let moving = (0..=2 * self.knots).any(|i| !vertical(i as f64 * half).is_still());
        let line = |tau: f64| moving.then(|| vertical(tau));
        self.start(beam, (q, qd), line(0.0));
        let theta = std::f64::consts::PI / beam.span;
        for (phase, load) in self.phases.iter_mut().zip(masses) {
            *phase = libm::sincos((load.position + speed * half) * theta);
        }
        let rotation = libm::sincos(speed * half * theta);
        for j in 0..self.knots {
            let middle = (j as f64 + 0.5) * self.knot;
            self.knot_forces(beam, masses, speed, (separation(middle), line(middle)), middle);
            self.turn(rotation);
            self.advance_knot();
            let end = (j + 1) as f64 * self.knot;
            self.knot_heights(beam, (masses, speed), j, line(end), &rail);
            self.turn(rotation);
        }
    }

    /// Every mass's phase half a knot on: the angle sum of sine and cosine.
    fn turn(&mut self, (sin, cos): (f64, f64)) {
        for (s, c) in self.phases.iter_mut() {
            (*s, *c) = (*s * cos + *c * sin, *c * cos - *s * sin);
        }
    }

    /// The natural coordinates now: of q, or of the whole deflection z = q + P v on the line
    /// `line`.
    fn start(&mut self, beam: &SuspendedBeam, (q, qd): (&[f64], &[f64]), line: Option<SupportMotion>) {
        let n = beam.modes();
        let (q, qd) = match line {
            None => (q, qd),
            Some(line) => {
                beam.line_coefficients(&line, &mut self.line.0, &mut self.line.1);
                for i in 0..n {
                    self.q[i] = q[i] + self.line.0[i];
                    self.force[i] = qd[i] + self.line.1[i];
                }
                (&self.q[..], &self.force[..])
            }
        };
        self.modes.project(q, &mut self.eta);
        self.modes.project(qd, &mut self.eta_rate);
    }

    /// The generalised forces of eq. (38) per unit mass in the knot's middle, `middle` seconds
    /// ahead, for the tower separation and the vertical `line` then: the support forcing, the
    /// masses' loads at their positions then and, under vertical support motion, the line's
    /// stiffness and damping forces K P v + c P v'.
    fn knot_forces(
        &mut self,
        beam: &SuspendedBeam,
        masses: &[MovingLoad],
        speed: f64,
        (separation, line): (f64, Option<SupportMotion>),
        middle: f64,
    ) {
        let scale = 2.0 / beam.span;
        let mass_per_length = beam.mass_per_length;
        let support = beam.support_forcing() * separation / mass_per_length;
        for (f, b) in self.force.iter_mut().zip(&beam.cable_vector) {
            *f = support * b;
        }
        for (load, &phase) in masses.iter().zip(&self.phases) {
            let x = load.position + speed * middle;
            if (0.0..=beam.span).contains(&x) {
                sine_harmonics(phase, &mut self.sines);
                let weight = scale * load.load / mass_per_length;
                for (f, s) in self.force.iter_mut().zip(&self.sines) {
                    *f -= weight * s;
                }
            }
        }
        if let Some(line) = line {
            beam.line_coefficients(&line, &mut self.line.0, &mut self.line.1);
            let cable = beam.cable_coupling() * dot(&beam.cable_vector, &self.line.0);
            for i in 0..beam.modes() {
                let stiffness = beam.modal_stiffness(i, 0.0) * self.line.0[i] + cable * beam.cable_vector[i];
                self.force[i] += (stiffness + beam.damping * self.line.1[i]) / mass_per_length;
            }
        }
    }

    /// Each natural mode over a knot, exactly, about its static response g / omega^2.
    fn advance_knot(&mut self) {
        self.modes.project(&self.force, &mut self.natural_force);
        for m in 0..self.eta.len() {
            let g = self.natural_force[m];
            let w2 = self.modes.squared_frequency[m];
            let resting = if w2 > 0.0 { g / w2 } else { 0.0 };
            let [a, b, c, d] = self.transition[m];
            let (x, v) = (self.eta[m] - resting, self.eta_rate[m]);
            self.eta[m] = resting + a * x + b * v;
            self.eta_rate[m] = c * x + d * v;
        }
    }

    /// The guideway under each mass at the end of knot j: q = V eta (less the `line`'s
    /// coefficients under vertical support motion), its height there plus the line's, and at
    /// the last knot its rate.
    fn knot_heights(
        &mut self,
        beam: &SuspendedBeam,
        (masses, speed): (&[MovingLoad], f64),
        j: usize,
        line: Option<SupportMotion>,
        rail: &impl Fn(f64) -> (f64, f64),
    ) {
        let n = beam.modes();
        self.modes.expand(&self.eta, &mut self.q);
        let last = j + 1 == self.knots;
        if last {
            // The modal velocities at the horizon, for the guideway rate there.
            self.modes.expand(&self.eta_rate, &mut self.force);
        }
        if let Some(line) = line {
            beam.line_coefficients(&line, &mut self.line.0, &mut self.line.1);
            for i in 0..n {
                self.q[i] -= self.line.0[i];
                self.force[i] -= self.line.1[i];
            }
        }
        let end = (j + 1) as f64 * self.knot;
        for (k, (load, &phase)) in masses.iter().zip(&self.phases).enumerate() {
            let x = load.position + speed * end;
            let (r, r_x) = rail(x);
            let (mut u, mut rate) = (0.0, 0.0);
            if (0.0..=beam.span).contains(&x) {
                if last {
                    mode_shapes_of(phase, &beam.wavenumbers, &mut self.sines, &mut self.slopes);
                    let (height, slope) = dot_pair(&self.sines, &self.slopes, &self.q);
                    u = height;
                    rate = dot(&self.sines, &self.force) + speed * slope;
                } else {
                    sine_harmonics(phase, &mut self.sines);
                    u = dot(&self.sines, &self.q);
                }
            }
            if let Some(line) = line {
                let (height, line_rate) = line.line_at(x, beam.span);
                u += height;
                rate += line_rate + speed * line.slope_at(x, beam.span);
            }
            self.heights[k * self.knots + j] = u - r;
            if last {
                self.final_rates[k] = rate - speed * r_x;
            }
        }
    }
}

/// sum_i scales[i] rows[i] into `out`, the rows of `out`'s length stored one after another:
/// four lanes at a time held in registers over all the rows (independent lanes, which
/// vectorise), each lane summed in the rows' order.
fn sum_of_rows(scales: &[f64], rows: &[f64], out: &mut [f64]) {
    // Without a cable `out` is empty, and no chunk of no width (which panics) is taken.
    let width = out.len();
    let blocks = width / 4 * 4;
    for start in (0..blocks).step_by(4) {
        let mut lanes = [0.0; 4];
        for (&scale, row) in scales.iter().zip(rows.chunks_exact(width)) {
            let row = &row[start..start + 4];
            for (lane, v) in lanes.iter_mut().zip(row) {
                *lane += scale * v;
            }
        }
        out[start..start + 4].copy_from_slice(&lanes);
    }
    for (m, o) in out.iter_mut().enumerate().skip(blocks) {
        *o = scales.iter().zip(rows.chunks_exact(width)).fold(0.0, |sum, (&scale, row)| sum + scale * row[m]);
    }
}

/// The exact step over `h` of x'' + c x' + w2 x = 0: (x, v) -> [a b; c d] (x, v), from the
/// matrix exponential of [[0, 1], [-w2, -c]] h.
fn oscillator_step(w2: f64, damping: f64, h: f64) -> [f64; 4] {
    let [[a, b], [c, d]] = exponential([[0.0, h], [-w2 * h, -damping * h]], Norm::LargestEntry, 16);
    [a, b, c, d]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_natural_modes_diagonalise_the_whole_stiffness() {
        use crate::parameters::Parameters;
        for parameters in [Parameters::mg1(), Parameters::tr06()] {
            let beam = SuspendedBeam::new(&parameters.bridge);
            let n = beam.modes();
            let stiffness = beam.stiffness_matrix() / beam.mass_per_length;
            let mut modes = NaturalModes::of(&beam);
            let (mut unit, mut shape, mut back) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            for m in 0..n {
                unit.fill(0.0);
                unit[m] = 1.0;
                modes.expand(&unit, &mut shape);
                let image = &stiffness * nalgebra::DVector::from_column_slice(&shape);
                let scale = stiffness.amax();
                for i in 0..n {
                    let residual = image[i] - modes.squared_frequency[m] * shape[i];
                    assert!(residual.abs() <= 1e-12 * scale, "mode {m} sine {i}: {residual:e}");
                }
                // The projection is the expansion's inverse.
                modes.project(&shape, &mut back);
                for (i, b) in back.iter().enumerate() {
                    assert!((b - unit[i]).abs() < 1e-14, "mode {m}: {back:?}");
                }
            }
        }
    }

    #[test]
    fn the_oscillator_step_is_the_closed_form() {
        let (w, zeta, h) = (15.0f64, 0.02, 0.03);
        let [a, b, c, d] = oscillator_step(w * w, 2.0 * zeta * w, h);
        let wd = w * (1.0 - zeta * zeta).sqrt();
        let decay = libm::exp(-zeta * w * h);
        let x = decay * (libm::cos(wd * h) + zeta * w / wd * libm::sin(wd * h));
        let v_from_v = decay * (libm::cos(wd * h) - zeta * w / wd * libm::sin(wd * h));
        assert!((a - x).abs() < 1e-13, "{a} {x}");
        assert!((b - decay * libm::sin(wd * h) / wd).abs() < 1e-13);
        assert!((c + w * w * decay * libm::sin(wd * h) / wd).abs() < 1e-12);
        assert!((d - v_from_v).abs() < 1e-13);
    }
}
