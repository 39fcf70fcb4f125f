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
//! of the terms outside their intervals) with a backtracking line search, from the last step's
//! plan: the iteration ends when a full step keeps the set of terms outside their intervals,
//! where the minimiser is exact up to rounding. Nothing is allocated per solve.

/// One term of the cost: `weight` dist(row . j + offset, [lower, upper])^2.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Term {
    /// Which affine value of the jerks it measures.
    value: Value,
    /// The interval's ends.
    lower: f64,
    upper: f64,
    /// Its weight.
    weight: f64,
}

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

/// The heights, rates and accelerations at the knots' ends of one set of jerks.
#[derive(Clone, Debug, Default)]
struct Trajectory {
    height: Vec<f64>,
    rate: Vec<f64>,
    acceleration: Vec<f64>,
}

impl Trajectory {
    /// The triple integrator from `start` through `jerks`, knot by knot in closed form.
    fn run(&mut self, knot: f64, start: [f64; 3], jerks: &[f64]) {
        let [mut y, mut v, mut a] = start;
        let (h2, h3) = (knot * knot / 2.0, knot * knot * knot / 6.0);
        for (k, j) in jerks.iter().enumerate() {
            y += v * knot + a * h2 + j * h3;
            v += a * knot + j * h2;
            a += j * knot;
            (self.height[k], self.rate[k], self.acceleration[k]) = (y, v, a);
        }
    }

    /// The affine value `value` along the trajectory of `jerks`.
    fn value(&self, value: Value, jerks: &[f64]) -> f64 {
        match value {
            Value::Acceleration(k) => self.acceleration[k],
            Value::Height(k) => self.height[k],
            Value::Rate(k) => self.rate[k],
            Value::Jerk(k) => jerks[k],
        }
    }
}

/// A Cholesky factor of the Hessian of one mass's last active set, kept for the next solve.
#[derive(Clone, Debug, Default)]
struct Factor {
    /// Which terms were active.
    active: Vec<bool>,
    /// The lower triangle of L, row-major K x K.
    lower: Vec<f64>,
}

/// The program's buffers for K knots of dt seconds.
#[derive(Clone, Debug)]
pub struct RideProgram {
    knot: f64,
    knots: usize,
    weights: RideWeights,
    terms: Vec<Term>,
    /// The trajectories of the iterate and of the trial point.
    iterate: Trajectory,
    trial_path: Trajectory,
    /// Which terms lie outside their interval at the iterate.
    active: Vec<bool>,
    /// d cost / d (height, rate, acceleration) at each knot's end, for the adjoint.
    sensitivity: Trajectory,
    gradient: Vec<f64>,
    hessian: Vec<f64>,
    row: Vec<f64>,
    direction: Vec<f64>,
    trial: Vec<f64>,
    /// The last factor of each mass (the active set changes seldom from step to step).
    factors: Vec<Factor>,
    /// The Hessian of the terms of one point (always active: comfort, jerk, tracking), lower
    /// triangle, and the tracking frequency it was made for.
    base_hessian: Vec<f64>,
    base_frequency: Option<f64>,
}

impl RideProgram {
    /// Buffers for `knots` knots of `knot` seconds, with `weights`, for `masses` masses.
    pub fn new(knot: f64, knots: usize, weights: RideWeights, masses: usize) -> Self {
        let path = || Trajectory {
            height: vec![0.0; knots],
            rate: vec![0.0; knots],
            acceleration: vec![0.0; knots],
        };
        let terms = 7 * knots + 1;
        RideProgram {
            knot,
            knots,
            weights,
            terms: Vec::with_capacity(terms),
            iterate: path(),
            trial_path: path(),
            active: Vec::with_capacity(terms),
            sensitivity: path(),
            gradient: vec![0.0; knots],
            hessian: vec![0.0; knots * knots],
            row: vec![0.0; knots],
            direction: vec![0.0; knots],
            trial: vec![0.0; knots],
            factors: (0..masses)
                .map(|_| Factor { active: Vec::with_capacity(terms), lower: vec![0.0; knots * knots] })
                .collect(),
            base_hessian: vec![0.0; knots * knots],
            base_frequency: None,
        }
    }

    /// Knot length dt (s).
    pub fn knot(&self) -> f64 {
        self.knot
    }

    /// Solves the program of mass `slot` (below the `masses` of `new`) for `request` from the jerks `plan` (the last step's,
    /// or zeros) and leaves the minimiser there.
    pub fn solve(&mut self, slot: usize, request: &RideRequest<'_>, plan: &mut [f64]) -> RidePlan {
        self.set_terms(request);
        let mut iterations = 0;
        let mut cost = self.evaluate(request, plan);
        while iterations < MAX_ITERATIONS {
            iterations += 1;
            self.newton_direction(slot);
            // The full step, backtracked until the cost decreases enough (Armijo).
            let slope: f64 = self.gradient.iter().zip(&self.direction).map(|(g, d)| g * d).sum();
            if slope >= 0.0 {
                break;
            }
            let mut t = 1.0;
            let mut accepted = None;
            for _ in 0..30 {
                for ((x, p), d) in self.trial.iter_mut().zip(plan.iter()).zip(&self.direction) {
                    *x = p + t * d;
                }
                let trial_cost = self.trial_cost(request);
                if trial_cost <= cost + 1e-4 * t * slope {
                    accepted = Some(trial_cost);
                    break;
                }
                t *= 0.5;
            }
            if accepted.is_none() {
                break;
            }
            let unchanged = t == 1.0 && self.same_active_set();
            plan.copy_from_slice(&self.trial);
            cost = self.evaluate(request, plan);
            if unchanged {
                break;
            }
        }
        let peak = self.iterate.acceleration.iter().fold(request.start[2].abs(), |p, a| p.max(a.abs()));
        let band_excess = self
            .iterate
            .height
            .iter()
            .zip(request.band)
            .map(|(&y, &(lower, upper))| excess(y, lower, upper).abs() / request.half_band)
            .fold(0.0, f64::max);
        RidePlan { first_jerk: plan[0], peak, band_excess, iterations }
    }

    /// The terms of `request`.
    fn set_terms(&mut self, r: &RideRequest<'_>) {
        let (dt, k) = (self.knot, self.knots);
        let w = self.weights;
        let (a_max, jerk) = (r.max_acceleration, r.max_jerk);
        // Each knot's share of the horizon: the terms are integrals over it.
        let share = dt;
        let band_scale = a_max / r.half_band;
        let omega2 = r.ride_frequency * r.ride_frequency;
        self.terms.clear();
        for i in 0..k {
            let (lower, upper) = r.band[i];
            self.terms.extend_from_slice(&[
                Term { value: Value::Acceleration(i), lower: 0.0, upper: 0.0, weight: share },
                Term {
                    value: Value::Acceleration(i),
                    lower: -a_max,
                    upper: a_max,
                    weight: share * w.excess_acceleration,
                },
                Term { value: Value::Jerk(i), lower: 0.0, upper: 0.0, weight: share * w.jerk * dt * dt },
                Term {
                    value: Value::Jerk(i),
                    lower: -jerk,
                    upper: jerk,
                    weight: share * w.excess_jerk * dt * dt,
                },
                Term {
                    value: Value::Height(i),
                    lower,
                    upper,
                    weight: share * w.band * band_scale * band_scale,
                },
            ]);
            if omega2 > 0.0 {
                // Rest at the still height: the LQ cost a^2 + rate omega^2 v^2 + omega^4 (y -
                // still)^2 (rate 2: critically damped at omega).
                self.terms.extend_from_slice(&[
                    Term {
                        value: Value::Height(i),
                        lower: r.still,
                        upper: r.still,
                        weight: share * omega2 * omega2,
                    },
                    Term { value: Value::Rate(i), lower: 0.0, upper: 0.0, weight: share * w.rate * omega2 },
                ]);
            }
        }
        let rate_scale = a_max / r.half_band * (dt * k as f64);
        let (lower, upper) = r.final_rates;
        self.terms.push(Term {
            value: Value::Rate(k - 1),
            lower,
            upper,
            weight: share * w.band * rate_scale * rate_scale,
        });
        self.active.resize(self.terms.len(), false);
        if self.base_frequency != Some(r.ride_frequency) {
            self.set_base_hessian(r.ride_frequency);
        }
    }

    /// The Hessian of the terms of one point (always active), for the tracking at `frequency`.
    fn set_base_hessian(&mut self, frequency: f64) {
        let mut base = std::mem::take(&mut self.base_hessian);
        base.iter_mut().for_each(|h| *h = 0.0);
        for n in 0..self.terms.len() {
            let term = self.terms[n];
            if term.lower == term.upper {
                self.add_outer(term, &mut base);
            }
        }
        self.base_hessian = base;
        self.base_frequency = Some(frequency);
    }

    /// Adds 2 w r r^T of `term` (row r) to the lower triangle `hessian`.
    fn add_outer(&mut self, term: Term, hessian: &mut [f64]) {
        let k = self.knots;
        let mut row = std::mem::take(&mut self.row);
        self.row_of(term.value, &mut row);
        let w = 2.0 * term.weight;
        for i in 0..k {
            if row[i] != 0.0 {
                let wi = w * row[i];
                for j in 0..=i {
                    hessian[i * k + j] += wi * row[j];
                }
            }
        }
        self.row = row;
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

    /// The cost, gradient and active set at `plan`: the gradient by the integrator's adjoint.
    fn evaluate(&mut self, r: &RideRequest<'_>, plan: &[f64]) -> f64 {
        self.iterate.run(self.knot, r.start, plan);
        let k = self.knots;
        let sensitivity = &mut self.sensitivity;
        for buffer in [&mut sensitivity.height, &mut sensitivity.rate, &mut sensitivity.acceleration] {
            buffer.iter_mut().for_each(|x| *x = 0.0);
        }
        self.gradient.iter_mut().for_each(|g| *g = 0.0);
        let mut cost = 0.0;
        for (term, active) in self.terms.iter().zip(self.active.iter_mut()) {
            let excess = excess(self.iterate.value(term.value, plan), term.lower, term.upper);
            *active = term.lower == term.upper || excess != 0.0;
            if excess != 0.0 {
                cost += term.weight * excess * excess;
                let slope = 2.0 * term.weight * excess;
                match term.value {
                    Value::Height(i) => sensitivity.height[i] += slope,
                    Value::Rate(i) => sensitivity.rate[i] += slope,
                    Value::Acceleration(i) => sensitivity.acceleration[i] += slope,
                    Value::Jerk(i) => self.gradient[i] += slope,
                }
            }
        }
        // The adjoint of y' = y + v dt + a dt^2 / 2 + j dt^3 / 6, v' = v + a dt + j dt^2 / 2,
        // a' = a + j dt, backwards from the horizon.
        let dt = self.knot;
        let (h2, h3) = (dt * dt / 2.0, dt * dt * dt / 6.0);
        let (mut ly, mut lv, mut la) = (0.0, 0.0, 0.0);
        for i in (0..k).rev() {
            // The state's sensitivity at knot i's end: its own terms and what the next knot
            // carries of it.
            let (next_y, next_v, next_a) = (ly, lv, la);
            ly = sensitivity.height[i] + next_y;
            lv = sensitivity.rate[i] + dt * next_y + next_v;
            la = sensitivity.acceleration[i] + h2 * next_y + dt * next_v + next_a;
            self.gradient[i] += h3 * ly + h2 * lv + dt * la;
        }
        cost
    }

    /// The cost at the trial jerks, their trajectory kept in `trial_path`.
    fn trial_cost(&mut self, r: &RideRequest<'_>) -> f64 {
        self.trial_path.run(self.knot, r.start, &self.trial);
        self.terms
            .iter()
            .map(|term| {
                let e = excess(self.trial_path.value(term.value, &self.trial), term.lower, term.upper);
                term.weight * e * e
            })
            .sum()
    }

    /// Whether the terms outside their intervals at the trial point are those at the iterate.
    fn same_active_set(&self) -> bool {
        self.terms.iter().zip(&self.active).all(|(term, &active)| {
            let x = self.trial_path.value(term.value, &self.trial);
            (term.lower == term.upper || excess(x, term.lower, term.upper) != 0.0) == active
        })
    }

    /// The Newton direction -H^-1 g of the active terms (H = sum 2 w r r^T), by Cholesky; the
    /// factor is mass `slot`'s last one while its active set stays (every weight is fixed by the
    /// layer's tuning, the band and the knot, so the kept factor is exact).
    fn newton_direction(&mut self, slot: usize) {
        let k = self.knots;
        let mut factor = std::mem::take(&mut self.factors[slot]);
        if factor.active != self.active {
            let mut hessian = std::mem::take(&mut self.hessian);
            hessian.copy_from_slice(&self.base_hessian);
            for n in 0..self.terms.len() {
                let term = self.terms[n];
                if self.active[n] && term.lower != term.upper {
                    self.add_outer(term, &mut hessian);
                }
            }
            cholesky(&mut hessian, k);
            factor.active.clone_from(&self.active);
            factor.lower.clone_from(&hessian);
            self.hessian = hessian;
        }
        let lower = &factor.lower;
        for i in 0..k {
            let mut s = -self.gradient[i];
            for p in 0..i {
                s -= lower[i * k + p] * self.direction[p];
            }
            self.direction[i] = s / lower[i * k + i];
        }
        for i in (0..k).rev() {
            let mut s = self.direction[i];
            for p in i + 1..k {
                s -= lower[p * k + i] * self.direction[p];
            }
            self.direction[i] = s / lower[i * k + i];
        }
        self.factors[slot] = factor;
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

/// How far x lies outside [lower, upper] (signed: positive above, negative below).
#[inline]
fn excess(x: f64, lower: f64, upper: f64) -> f64 {
    if x > upper {
        x - upper
    } else if x < lower {
        x - lower
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let mut program = RideProgram::new(dt, k, WEIGHTS, 1);
        let mut plan = vec![0.0; k];
        let result = program.solve(0, &r, &mut plan);
        assert!(result.iterations < MAX_ITERATIONS, "{result:?}");
        let cost = program.evaluate(&r, &plan);
        let gradient = program.gradient.iter().map(|g| g.abs()).fold(0.0, f64::max);
        // Moving any jerk either way raises the cost.
        for i in 0..k {
            for delta in [1e-4, -1e-4] {
                let mut moved = plan.clone();
                moved[i] += delta;
                assert!(program.evaluate(&r, &moved) >= cost, "{i} {delta}");
            }
        }
        assert!(gradient < 1e-9 * cost.max(1.0), "{gradient} {cost}");
    }
}
