//! The ride of one mass over the preview horizon as a convex program (issue 26): the jerks of
//! the knots that give the least cost, its terms a smooth function of the data, so that the
//! first move is a continuous function of the forecast.
//!
//! The mass is a triple integrator, y''' = j, with the jerk j_i held over knot i (length dt,
//! K knots) from the state (y, v, a) now; its accelerations a_k and heights y_k at the knots'
//! ends and its rate at the horizon are affine in the jerks. Every term of the cost is a
//! weight times the squared distance of one such affine value from an interval,
//! w dist(r . j + c, [lo, hi])^2: the ride's comfort a_k^2 and its tracking of the band's middle
//! omega^4 (y_k - z_k)^2 (intervals of one point: an LQ follower of natural frequency omega),
//! a small jerk term, and heavy terms beyond |a| <= a_max, |j| <= J, the band at each knot and
//! the stoppable rates at the horizon. The cost is convex, piecewise quadratic and strongly
//! convex (the comfort and jerk terms), so its minimiser is unique and a Lipschitz function of
//! the data. It is found by Newton's method on the piecewise quadratic (the generalised Hessian
//! of the terms outside their intervals) with an exact line search (along a direction the cost
//! is piecewise quadratic, its slope piecewise linear), from the last plan: the iteration ends
//! when a full step keeps the set of terms outside their intervals, where the minimiser is
//! exact up to rounding. Nothing is allocated per solve.
//!
//! The Newton system is the Hessian B of the terms of one point (fixed by the knot, the weights
//! and omega, so inverted once, with B^-1 r kept for every interval term's row r) plus one
//! rank-one term per interval term outside its interval: it is solved by the Woodbury identity,
//! a system of the active set's size, while that set has at most K terms, and by a Cholesky
//! factor of the whole Hessian beyond.

use crate::dot_product::dot;

/// An affine value of the jerks.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Value {
    /// The acceleration at the end of knot k (0-based): a + dt sum_(i <= k) j_i.
    Acceleration(usize),
    /// The height at the end of knot k.
    Height(usize),
    /// The rate at the end of knot k.
    Rate(usize),
    /// The jerk of knot k.
    Jerk(usize),
}

/// What the program is asked for one mass: its state, the band ahead and the bounds.
#[derive(Clone, Copy, Debug)]
pub struct RideRequest<'a> {
    /// Height, rate and acceleration now (m, m/s, m/s^2).
    pub start: [f64; 3],
    /// The lowest and highest admissible height at the end of each knot (m).
    pub band: &'a [(f64, f64)],
    /// The height the ride rests at (m): the middle of what the band admits of a still mass.
    pub still: f64,
    /// The rates at the horizon from which the mass can still stop (m/s).
    pub final_rates: (f64, f64),
    /// a_max (m/s^2).
    pub max_acceleration: f64,
    /// J (m/s^3).
    pub max_jerk: f64,
    /// The half-width of the band (m): the scale of its violations.
    pub half_band: f64,
    /// omega (rad/s) of the tracking of the middle; 0 leaves only the band.
    pub ride_frequency: f64,
}

/// The weights of the program's terms, relative to the comfort term a^2 (1 per (m/s^2)^2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RideWeights {
    /// The jerk term (j dt)^2: a small regularisation.
    pub jerk: f64,
    /// Beyond a_max, per (m/s^2)^2 of excess.
    pub excess_acceleration: f64,
    /// Beyond J, per (m/s^2)^2 of excess jerk times the knot.
    pub excess_jerk: f64,
    /// Outside the band, per (a_max violation / half band)^2.
    pub band: f64,
    /// The rate term of the still-height tracking, a multiple of omega^2.
    pub rate: f64,
}

/// The program's result: the first knot's jerk and the plan's peak acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RidePlan {
    /// The jerk of the first knot (m/s^3).
    pub first_jerk: f64,
    /// The largest |a_k| of the plan (m/s^2).
    pub peak: f64,
    /// The plan's largest excursion beyond the band, a fraction of its half-width.
    pub band_excess: f64,
    /// Newton iterations taken.
    pub iterations: usize,
}

/// Newton iterations at most; the minimiser is exact once a full step keeps the active terms.
const MAX_ITERATIONS: usize = 40;

/// The state of the mass at the end of a knot.
#[derive(Clone, Copy, Debug, Default)]
struct KnotEnd {
    height: f64,
    rate: f64,
    acceleration: f64,
}

/// The triple integrator from `start` through `jerks` into `path`, knot by knot in closed form.
fn integrate(knot: f64, start: [f64; 3], jerks: &[f64], path: &mut [KnotEnd]) {
    let [mut y, mut v, mut a] = start;
    let (h2, h3) = (knot * knot / 2.0, knot * knot * knot / 6.0);
    for (end, j) in path.iter_mut().zip(jerks) {
        y += v * knot + a * h2 + j * h3;
        v += a * knot + j * h2;
        a += j * knot;
        *end = KnotEnd { height: y, rate: v, acceleration: a };
    }
}

/// The weights of the terms of one point at every knot (always active): comfort a^2, the jerk
/// term, the tracking of the still height and its rate term.
#[derive(Clone, Copy, Debug)]
struct PointWeights {
    comfort: f64,
    jerk: f64,
    height: f64,
    rate: f64,
}

/// The weights of the interval terms: beyond a_max and J and outside the band at every knot,
/// outside the stoppable rates at the horizon.
#[derive(Clone, Copy, Debug)]
struct IntervalWeights {
    acceleration: f64,
    jerk: f64,
    band: f64,
    final_rate: f64,
}

/// The program's buffers for K knots of dt seconds.
///
/// The interval terms, 3 K + 1 of them, are indexed: k the acceleration beyond a_max at knot k,
/// K + k the jerk beyond J, 2 K + k the height outside the band, 3 K the rate at the horizon.
#[derive(Clone, Debug)]
pub struct RideProgram {
    knot: f64,
    knots: usize,
    weights: RideWeights,
    /// d value / d jerks of every interval term, row-major (3 K + 1) x K.
    rows: Vec<f64>,
    /// The Hessian B of the terms of one point, lower triangle, row-major K x K; its Cholesky
    /// factor; B^-1 r of every interval term's row (as `rows`); the tracking frequency they
    /// were made for.
    point_hessian: Vec<f64>,
    point_factor: Vec<f64>,
    /// B^-1, row-major K x K.
    point_inverse: Vec<f64>,
    responses: Vec<f64>,
    point_frequency: Option<f64>,
    /// The trajectories of the iterate and of the Newton direction from rest, and d cost / d (height, rate,
    /// acceleration) at each knot's end for the adjoint.
    iterate: Vec<KnotEnd>,
    step_path: Vec<KnotEnd>,
    sensitivity: Vec<KnotEnd>,
    /// Which interval terms lie outside their interval at the iterate and at a point of the
    /// line search.
    active: Vec<bool>,
    trial_active: Vec<bool>,
    /// The indices of the active terms.
    selected: Vec<usize>,
    gradient: Vec<f64>,
    direction: Vec<f64>,
    /// The Woodbury system's solution.
    coefficients: Vec<f64>,
    /// The Woodbury system's right-hand side and matrix (m x m, at most K x K), or the whole
    /// Hessian's factor (K x K).
    projected: Vec<f64>,
    system: Vec<f64>,
}

impl RideProgram {
    /// Buffers for `knots` knots of `knot` seconds, with `weights`.
    pub fn new(knot: f64, knots: usize, weights: RideWeights) -> Self {
        let terms = 3 * knots + 1;
        let mut program = RideProgram {
            knot,
            knots,
            weights,
            rows: vec![0.0; terms * knots],
            point_hessian: vec![0.0; knots * knots],
            point_factor: vec![0.0; knots * knots],
            point_inverse: vec![0.0; knots * knots],
            responses: vec![0.0; terms * knots],
            point_frequency: None,
            iterate: vec![KnotEnd::default(); knots],
            step_path: vec![KnotEnd::default(); knots],
            sensitivity: vec![KnotEnd::default(); knots],
            active: vec![false; terms],
            trial_active: vec![false; terms],
            selected: Vec::with_capacity(terms),
            gradient: vec![0.0; knots],
            direction: vec![0.0; knots],
            coefficients: vec![0.0; knots],
            projected: vec![0.0; knots],
            system: vec![0.0; knots * knots],
        };
        let mut rows = std::mem::take(&mut program.rows);
        for (n, row) in rows.chunks_exact_mut(knots).enumerate() {
            program.row_of(program.interval_value(n), row);
        }
        program.rows = rows;
        program
    }

    /// Knot length dt (s).
    pub fn knot(&self) -> f64 {
        self.knot
    }

    /// Solves the program for `request` from the jerks `plan` (the mass's last plan, or zeros)
    /// and leaves the minimiser there.
    pub fn solve(&mut self, request: &RideRequest<'_>, plan: &mut [f64]) -> RidePlan {
        let point = self.point_weights(request.ride_frequency);
        let interval = self.interval_weights(request);
        if self.point_frequency != Some(request.ride_frequency) {
            self.factor_point_hessian(point, request.ride_frequency);
        }
        let weights = (point, interval);
        let mut iterations = 0;
        self.evaluate(request, weights, plan);
        while iterations < MAX_ITERATIONS {
            iterations += 1;
            self.newton_direction(interval);
            let slope = dot(&self.gradient, &self.direction);
            if slope >= 0.0 || slope.is_nan() {
                break;
            }
            // The trajectory of the direction alone, from rest: the iterate's moves along it.
            integrate(self.knot, [0.0; 3], &self.direction, &mut self.step_path);
            let (t, exact) = self.line_minimum(request, weights, plan);
            for (p, d) in plan.iter_mut().zip(&self.direction) {
                *p += t * d;
            }
            if exact {
                // The minimiser: its trajectory is all that is left to read.
                integrate(self.knot, request.start, plan, &mut self.iterate);
                break;
            }
            self.evaluate(request, weights, plan);
        }
        let peak = self.iterate.iter().fold(request.start[2].abs(), |p, end| p.max(end.acceleration.abs()));
        let band_excess = self
            .iterate
            .iter()
            .zip(request.band)
            .map(|(end, &(lower, upper))| excess(end.height, lower, upper).abs() / request.half_band)
            .fold(0.0, f64::max);
        RidePlan { first_jerk: plan[0], peak, band_excess, iterations }
    }

    /// The weights of the terms of one point for tracking at `frequency` (rad/s): each term is
    /// an integral over its knot.
    fn point_weights(&self, frequency: f64) -> PointWeights {
        let (dt, w) = (self.knot, self.weights);
        let omega2 = frequency * frequency;
        // Rest at the still height: the LQ cost a^2 + rate omega^2 v^2 + omega^4 (y - still)^2
        // (rate 2: critically damped at omega).
        PointWeights {
            comfort: dt,
            jerk: dt * w.jerk * dt * dt,
            height: dt * omega2 * omega2,
            rate: dt * w.rate * omega2,
        }
    }

    /// The weights of the interval terms of `request`: the band's violations scaled to a_max.
    fn interval_weights(&self, r: &RideRequest<'_>) -> IntervalWeights {
        let (dt, w) = (self.knot, self.weights);
        let band_scale = r.max_acceleration / r.half_band;
        let rate_scale = band_scale * (dt * self.knots as f64);
        IntervalWeights {
            acceleration: dt * w.excess_acceleration,
            jerk: dt * w.excess_jerk * dt * dt,
            band: dt * w.band * band_scale * band_scale,
            final_rate: dt * w.band * rate_scale * rate_scale,
        }
    }

    /// The affine value interval term `n` measures.
    fn interval_value(&self, n: usize) -> Value {
        let k = self.knots;
        match n / k {
            0 => Value::Acceleration(n),
            1 => Value::Jerk(n - k),
            2 => Value::Height(n - 2 * k),
            _ => Value::Rate(k - 1),
        }
    }

    /// The weight of interval term `n`.
    fn interval_weight(&self, n: usize, weights: IntervalWeights) -> f64 {
        [weights.acceleration, weights.jerk, weights.band, weights.final_rate][(n / self.knots).min(3)]
    }

    /// B, the Hessian of the terms of one point, its factor and B^-1 r of every interval row.
    fn factor_point_hessian(&mut self, point: PointWeights, frequency: f64) {
        let k = self.knots;
        let mut hessian = std::mem::take(&mut self.point_hessian);
        let mut row = std::mem::take(&mut self.projected);
        hessian.fill(0.0);
        for i in 0..k {
            let values = [
                (Value::Acceleration(i), point.comfort),
                (Value::Jerk(i), point.jerk),
                (Value::Height(i), point.height),
                (Value::Rate(i), point.rate),
            ];
            for (value, weight) in values {
                self.row_of(value, &mut row);
                add_outer(&mut hessian, k, 2.0 * weight, &row);
            }
        }
        self.point_factor.copy_from_slice(&hessian);
        cholesky(&mut self.point_factor, k);
        for (response, r) in self.responses.chunks_exact_mut(k).zip(self.rows.chunks_exact(k)) {
            cholesky_solve(&self.point_factor, k, r, response);
        }
        // B is symmetric: the solution for the unit vector e_i is row i of B^-1.
        for (i, inverse_row) in self.point_inverse.chunks_exact_mut(k).enumerate() {
            row.fill(0.0);
            row[i] = 1.0;
            cholesky_solve(&self.point_factor, k, &row, inverse_row);
        }
        self.point_hessian = hessian;
        self.projected = row;
        self.point_frequency = Some(frequency);
    }

    /// The row of `value`, d value / d j_i, into `out`.
    fn row_of(&self, value: Value, out: &mut [f64]) {
        let dt = self.knot;
        out.iter_mut().for_each(|o| *o = 0.0);
        match value {
            Value::Acceleration(k) => out[..=k].iter_mut().for_each(|o| *o = dt),
            Value::Height(k) => {
                // A jerk j over knot i adds, s after its end, j (dt^3 / 6 + dt^2 s / 2 + dt s^2 / 2)
                // to the height.
                for (i, o) in out[..=k].iter_mut().enumerate() {
                    let s = (k - i) as f64 * dt;
                    *o = dt * dt * dt / 6.0 + 0.5 * dt * dt * s + 0.5 * dt * s * s;
                }
            }
            Value::Rate(k) => {
                for (i, o) in out[..=k].iter_mut().enumerate() {
                    *o = 0.5 * dt * dt + dt * (k - i) as f64 * dt;
                }
            }
            Value::Jerk(k) => out[k] = 1.0,
        }
    }

    /// The gradient and the active set at `plan`, the gradient by the integrator's adjoint.
    fn evaluate(
        &mut self,
        r: &RideRequest<'_>,
        (point, interval): (PointWeights, IntervalWeights),
        plan: &[f64],
    ) {
        integrate(self.knot, r.start, plan, &mut self.iterate);
        let k = self.knots;
        let (path, band, plan) = (&self.iterate[..k], &r.band[..k], &plan[..k]);
        let (sensitivity, gradient) = (&mut self.sensitivity[..k], &mut self.gradient[..k]);
        let (accelerations, rest) = self.active.split_at_mut(k);
        let (jerks, rest) = rest.split_at_mut(k);
        let (bands, rate_flag) = rest.split_at_mut(k);
        for i in 0..k {
            let [acceleration, jerk, height] = knot_excesses(path[i], plan[i], band[i], r);
            (accelerations[i], jerks[i], bands[i]) = (acceleration != 0.0, jerk != 0.0, height != 0.0);
            sensitivity[i] = KnotEnd {
                height: 2.0 * (point.height * (path[i].height - r.still) + interval.band * height),
                rate: 2.0 * point.rate * path[i].rate,
                acceleration: 2.0
                    * (point.comfort * path[i].acceleration + interval.acceleration * acceleration),
            };
            gradient[i] = 2.0 * (point.jerk * plan[i] + interval.jerk * jerk);
        }
        let (lower, upper) = r.final_rates;
        let rate = excess(path[k - 1].rate, lower, upper);
        rate_flag[0] = rate != 0.0;
        sensitivity[k - 1].rate += 2.0 * interval.final_rate * rate;
        // The adjoint of y' = y + v dt + a dt^2 / 2 + j dt^3 / 6, v' = v + a dt + j dt^2 / 2,
        // a' = a + j dt, backwards from the horizon.
        let dt = self.knot;
        let (h2, h3) = (dt * dt / 2.0, dt * dt * dt / 6.0);
        let (mut ly, mut lv, mut la) = (0.0, 0.0, 0.0);
        for (own, g) in sensitivity.iter().zip(gradient.iter_mut()).rev() {
            // The state's sensitivity at knot i's end: its own terms and what the next knot
            // carries of it.
            la += own.acceleration + h2 * ly + dt * lv;
            lv += own.rate + dt * ly;
            ly += own.height;
            *g += h3 * ly + h2 * lv + dt * la;
        }
    }

    /// The cost's minimiser along the direction from `plan`, t > 0, and whether it is the full
    /// step with the active set kept (the Newton step was exact: `plan` + direction is the
    /// program's minimiser). The cost's slope in t is piecewise linear and increasing; Newton's
    /// method on it, kept within the bracket it has found, ends where a step keeps the active
    /// set, at the exact root up to rounding.
    fn line_minimum(
        &mut self,
        r: &RideRequest<'_>,
        (point, interval): (PointWeights, IntervalWeights),
        plan: &[f64],
    ) -> (f64, bool) {
        // The terms of one point add a + b t to the slope.
        let (mut a, mut b) = (0.0, 0.0);
        for (((end, step), j), d) in self.iterate.iter().zip(&self.step_path).zip(plan).zip(&self.direction) {
            a += point.comfort * end.acceleration * step.acceleration
                + point.jerk * j * d
                + point.height * (end.height - r.still) * step.height
                + point.rate * end.rate * step.rate;
            b += point.comfort * step.acceleration * step.acceleration
                + point.jerk * d * d
                + point.height * step.height * step.height
                + point.rate * step.rate * step.rate;
        }
        let (a, b) = (2.0 * a, 2.0 * b);
        let (mut lower, mut upper) = (0.0, f64::INFINITY);
        let mut t = 1.0;
        let mut slope = self.line_slope(t, r, interval, plan, (a, b));
        if self.trial_active == self.active {
            return (t, true);
        }
        for _ in 0..MAX_ITERATIONS {
            if slope > 0.0 {
                upper = t;
            } else if slope < 0.0 {
                lower = t;
            } else {
                break;
            }
            let curvature = b + self.line_curvature(interval);
            let newton = t - slope / curvature;
            let next = if newton > lower && newton < upper {
                newton
            } else if upper.is_finite() {
                0.5 * (lower + upper)
            } else {
                2.0 * t
            };
            if next == t {
                break;
            }
            std::mem::swap(&mut self.active, &mut self.trial_active);
            let was_newton = next == newton;
            t = next;
            slope = self.line_slope(t, r, interval, plan, (a, b));
            // The slope is linear between the changes of the active set: a Newton step that
            // keeps it has reached the root.
            let kept = self.trial_active == self.active;
            if was_newton && kept {
                break;
            }
        }
        (t, false)
    }

    /// The cost's slope in t at `plan` + t direction, the terms of one point's share being
    /// `a + b t`; which interval terms are active there into `trial_active`.
    fn line_slope(
        &mut self,
        t: f64,
        r: &RideRequest<'_>,
        interval: IntervalWeights,
        plan: &[f64],
        (a, b): (f64, f64),
    ) -> f64 {
        let k = self.knots;
        let (a_max, j_max) = (r.max_acceleration, r.max_jerk);
        let (path, step, band) = (&self.iterate[..k], &self.step_path[..k], &r.band[..k]);
        let (plan, direction) = (&plan[..k], &self.direction[..k]);
        let (accelerations, rest) = self.trial_active.split_at_mut(k);
        let (jerks, rest) = rest.split_at_mut(k);
        let (bands, rate_flag) = rest.split_at_mut(k);
        let mut slope = a + b * t;
        for i in 0..k {
            let (lower, upper) = band[i];
            let acceleration = excess(path[i].acceleration + t * step[i].acceleration, -a_max, a_max);
            let jerk = excess(plan[i] + t * direction[i], -j_max, j_max);
            let height = excess(path[i].height + t * step[i].height, lower, upper);
            slope += 2.0
                * (interval.acceleration * acceleration * step[i].acceleration
                    + interval.jerk * jerk * direction[i]
                    + interval.band * height * step[i].height);
            (accelerations[i], jerks[i], bands[i]) = (acceleration != 0.0, jerk != 0.0, height != 0.0);
        }
        let (lower, upper) = r.final_rates;
        let rate = excess(path[k - 1].rate + t * step[k - 1].rate, lower, upper);
        rate_flag[0] = rate != 0.0;
        slope + 2.0 * interval.final_rate * rate * step[k - 1].rate
    }

    /// The interval terms' share of the cost's curvature in t where `trial_active` says they
    /// are active.
    fn line_curvature(&self, interval: IntervalWeights) -> f64 {
        let k = self.knots;
        let mut curvature = 0.0;
        for i in 0..k {
            let (step, d) = (self.step_path[i], self.direction[i]);
            let weight = |n: usize, weight: f64| active_weight(self.trial_active[n], weight);
            curvature += weight(i, interval.acceleration) * step.acceleration * step.acceleration
                + weight(k + i, interval.jerk) * d * d
                + weight(2 * k + i, interval.band) * step.height * step.height;
        }
        let rate = self.step_path[k - 1].rate;
        2.0 * (curvature + active_weight(self.trial_active[3 * k], interval.final_rate) * rate * rate)
    }

    /// The Newton direction -H^-1 g, H = B + sum 2 w r r^T over the active interval terms: by
    /// the Woodbury identity on B's factor while they are at most K, else by a Cholesky factor
    /// of H.
    fn newton_direction(&mut self, weights: IntervalWeights) {
        self.selected.clear();
        for n in 0..self.active.len() {
            if self.active[n] && self.interval_weight(n, weights) > 0.0 {
                self.selected.push(n);
            }
        }
        if self.selected.len() <= self.knots {
            self.woodbury_direction(weights);
        } else {
            self.hessian_direction(weights);
        }
    }

    /// H^-1 = B^-1 - Z (W^-1 + R Z)^-1 Z^T with R the active rows, Z = B^-1 R^T and W their
    /// weights 2 w: d = -B^-1 g + Z (W^-1 + R Z)^-1 Z^T g, an m x m system.
    fn woodbury_direction(&mut self, weights: IntervalWeights) {
        let (k, m) = (self.knots, self.selected.len());
        for (d, inverse_row) in self.direction.iter_mut().zip(self.point_inverse.chunks_exact(k)) {
            *d = -dot(inverse_row, &self.gradient);
        }
        if m == 0 {
            return;
        }
        for (a, &term) in self.selected.iter().enumerate() {
            let response = &self.responses[term * k..(term + 1) * k];
            self.projected[a] = dot(response, &self.gradient);
            for (b, &other) in self.selected[..=a].iter().enumerate() {
                let coupling =
                    dot(&self.rows[term * k..(term + 1) * k], &self.responses[other * k..(other + 1) * k]);
                let inverse_weight = if a == b { 0.5 / self.interval_weight(term, weights) } else { 0.0 };
                self.system[a * m + b] = coupling + inverse_weight;
            }
        }
        cholesky(&mut self.system[..m * m], m);
        let mut coefficients = std::mem::take(&mut self.coefficients);
        cholesky_solve(&self.system[..m * m], m, &self.projected[..m], &mut coefficients[..m]);
        for (&term, c) in self.selected.iter().zip(&coefficients[..m]) {
            for (d, z) in self.direction.iter_mut().zip(&self.responses[term * k..(term + 1) * k]) {
                *d += c * z;
            }
        }
        self.coefficients = coefficients;
    }

    /// d = -H^-1 g by a Cholesky factor of H built from B and the active rows.
    fn hessian_direction(&mut self, weights: IntervalWeights) {
        let k = self.knots;
        self.system.copy_from_slice(&self.point_hessian);
        for &term in &self.selected {
            let weight = 2.0 * self.interval_weight(term, weights);
            add_outer(&mut self.system, k, weight, &self.rows[term * k..(term + 1) * k]);
        }
        cholesky(&mut self.system, k);
        cholesky_solve(&self.system, k, &self.gradient, &mut self.direction);
        for d in self.direction.iter_mut() {
            *d = -*d;
        }
    }
}

/// The three interval terms' excesses at a knot's `end` with jerk `jerk` and band `band`:
/// acceleration beyond a_max, jerk beyond J, height outside the band.
#[inline(always)]
fn knot_excesses(end: KnotEnd, jerk: f64, (lower, upper): (f64, f64), r: &RideRequest<'_>) -> [f64; 3] {
    let (a_max, j_max) = (r.max_acceleration, r.max_jerk);
    [excess(end.acceleration, -a_max, a_max), excess(jerk, -j_max, j_max), excess(end.height, lower, upper)]
}

/// `weight` where `active`, else 0.
fn active_weight(active: bool, weight: f64) -> f64 {
    if active {
        weight
    } else {
        0.0
    }
}

/// Adds `weight` r r^T to the lower triangle of the K x K `matrix` (row-major).
fn add_outer(matrix: &mut [f64], k: usize, weight: f64, row: &[f64]) {
    for i in 0..k {
        if row[i] != 0.0 {
            let wi = weight * row[i];
            for j in 0..=i {
                matrix[i * k + j] += wi * row[j];
            }
        }
    }
}

/// x = (L L^T)^-1 b for the Cholesky factor L (lower triangle of `lower`, row-major K x K).
fn cholesky_solve(lower: &[f64], k: usize, b: &[f64], x: &mut [f64]) {
    for i in 0..k {
        let mut s = b[i];
        for p in 0..i {
            s -= lower[i * k + p] * x[p];
        }
        x[i] = s / lower[i * k + i];
    }
    for i in (0..k).rev() {
        let mut s = x[i];
        for p in i + 1..k {
            s -= lower[p * k + i] * x[p];
        }
        x[i] = s / lower[i * k + i];
    }
}

/// The Cholesky factor L of the symmetric positive definite K x K matrix whose lower triangle
/// `a` holds (row-major), in place.
fn cholesky(a: &mut [f64], k: usize) {
    for j in 0..k {
        let mut d = a[j * k + j];
        for p in 0..j {
            d -= a[j * k + p] * a[j * k + p];
        }
        let d = d.max(f64::MIN_POSITIVE).sqrt();
        a[j * k + j] = d;
        for i in j + 1..k {
            let mut s = a[i * k + j];
            for p in 0..j {
                s -= a[i * k + p] * a[j * k + p];
            }
            a[i * k + j] = s / d;
        }
    }
}

/// How far x lies outside [lower, upper] (signed: positive above, negative below); without
/// branches, which the active set would make unpredictable.
#[inline(always)]
fn excess(x: f64, lower: f64, upper: f64) -> f64 {
    (x - upper).max(0.0) + (x - lower).min(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The program's cost of `jerks` along their trajectory `path` (the solver needs only its
    /// gradient and slopes), and which interval terms lie outside their intervals (`active`).
    fn cost_at(
        path: &[KnotEnd],
        jerks: &[f64],
        r: &RideRequest<'_>,
        (point, interval): (PointWeights, IntervalWeights),
        active: &mut [bool],
    ) -> f64 {
        let k = jerks.len();
        let (path, band) = (&path[..k], &r.band[..k]);
        let (accelerations, rest) = active.split_at_mut(k);
        let (jerk_flags, rest) = rest.split_at_mut(k);
        let (band_flags, rate_flag) = rest.split_at_mut(k);
        let mut cost = 0.0;
        for i in 0..k {
            let (end, j) = (path[i], jerks[i]);
            let (a, y, v) = (end.acceleration, end.height - r.still, end.rate);
            cost += point.comfort * a * a + point.jerk * j * j + point.height * y * y + point.rate * v * v;
            let [acceleration, jerk, height] = knot_excesses(end, j, band[i], r);
            cost += interval.acceleration * acceleration * acceleration
                + interval.jerk * jerk * jerk
                + interval.band * height * height;
            (accelerations[i], jerk_flags[i], band_flags[i]) =
                (acceleration != 0.0, jerk != 0.0, height != 0.0);
        }
        let (lower, upper) = r.final_rates;
        let rate = excess(path[k - 1].rate, lower, upper);
        rate_flag[0] = rate != 0.0;
        cost + interval.final_rate * rate * rate
    }

    const WEIGHTS: RideWeights =
        RideWeights { jerk: 0.01, excess_acceleration: 100.0, excess_jerk: 100.0, band: 1e6, rate: 32.0 };

    /// A band that rises by 1.5 of its width over the horizon.
    fn rising(k: usize, dt: f64) -> (Vec<(f64, f64)>, Vec<f64>) {
        let middle: Vec<f64> = (1..=k).map(|i| 0.03 * ((i as f64 * dt) / (k as f64 * dt)).powi(2)).collect();
        (middle.iter().map(|z| (z - 0.01, z + 0.01)).collect(), middle)
    }

    fn request<'a>(band: &'a [(f64, f64)], _middle: &'a [f64]) -> RideRequest<'a> {
        RideRequest {
            start: [0.0, 0.0, 0.0],
            band,
            still: 0.01,
            final_rates: (-0.2, 0.4),
            max_acceleration: 0.5,
            max_jerk: 40.0,
            half_band: 0.01,
            ride_frequency: 2.0,
        }
    }

    #[test]
    fn newton_ends_at_the_minimiser() {
        let (k, dt) = (16, 0.025);
        let (band, middle) = rising(k, dt);
        let r = request(&band, &middle);
        let mut program = RideProgram::new(dt, k, WEIGHTS);
        let mut plan = vec![0.0; k];
        let result = program.solve(&r, &mut plan);
        let weights = (program.point_weights(r.ride_frequency), program.interval_weights(&r));
        assert!(result.iterations < MAX_ITERATIONS, "{result:?}");
        let mut active = vec![false; 3 * k + 1];
        let mut cost_of = |jerks: &[f64]| {
            let mut path = vec![KnotEnd::default(); k];
            integrate(dt, r.start, jerks, &mut path);
            cost_at(&path, jerks, &r, weights, &mut active)
        };
        let cost = cost_of(&plan);
        program.evaluate(&r, weights, &plan);
        let gradient = program.gradient.iter().map(|g| g.abs()).fold(0.0, f64::max);
        // Moving any jerk either way raises the cost.
        for i in 0..k {
            for delta in [1e-4, -1e-4] {
                let mut moved = plan.clone();
                moved[i] += delta;
                assert!(cost_of(&moved) >= cost, "{i} {delta}");
            }
        }
        assert!(gradient < 1e-9 * cost.max(1.0), "{gradient} {cost}");
    }

    #[test]
    fn the_woodbury_direction_is_the_whole_hessians() {
        let (k, dt) = (16, 0.025);
        let (band, middle) = rising(k, dt);
        let r = request(&band, &middle);
        let mut program = RideProgram::new(dt, k, WEIGHTS);
        let point = program.point_weights(r.ride_frequency);
        let interval = program.interval_weights(&r);
        program.factor_point_hessian(point, r.ride_frequency);
        let mut random = crate::splitmix64::SplitMix64::new(7);
        for set in 0..200 {
            program.gradient.iter_mut().for_each(|g| *g = random.next_normal());
            // Active sets of 0 to K terms, runs of neighbouring heights among them.
            let size = set % (k + 1);
            program.active.fill(false);
            let first = random.below(3 * k + 1 - size);
            for n in first..first + size {
                program.active[n] = true;
            }
            program.newton_direction(interval);
            assert!(program.selected.len() <= k);
            let woodbury = program.direction.clone();
            program.hessian_direction(interval);
            // Both solve H d = -g to the rounding of H's condition: compare their residuals.
            let whole = program.direction.clone();
            let residual = |d: &[f64]| {
                let mut h = program.point_hessian.clone();
                for &term in &program.selected {
                    let weight = 2.0 * program.interval_weight(term, interval);
                    add_outer(&mut h, k, weight, &program.rows[term * k..(term + 1) * k]);
                }
                let at = |i: usize, j: usize| if j <= i { h[i * k + j] } else { h[j * k + i] };
                let scale: f64 =
                    (0..k).map(|i| (0..k).map(|j| (at(i, j) * d[j]).abs()).sum::<f64>()).fold(0.0, f64::max);
                let worst = (0..k)
                    .map(|i| ((0..k).map(|j| at(i, j) * d[j]).sum::<f64>() + program.gradient[i]).abs())
                    .fold(0.0, f64::max);
                worst / scale
            };
            let (w, h) = (residual(&woodbury), residual(&whole));
            assert!(w <= 1e-12 && h <= 1e-12, "set {set}: {w:e} (whole {h:e})");
        }
    }
}
