//! What the predictive layer knows of the towers' motion (issue 26): each tower input is a
//! measurement, once per communication point, of a ground that moves as a Kanai-Tajimi process,
//! and a Kalman filter keeps the estimate of its displacement, velocity and filter state.
//!
//! The ground model: the bedrock's white noise w (intensity 2 pi S0) drives the soil filter
//! u'' + 2 zeta_g omega_g u' + omega_g^2 u = -w, and the ground's acceleration is
//! d'' = -(2 zeta_g omega_g u' + omega_g^2 u) (Kanai-Tajimi's absolute acceleration). The state
//! x = (d, d', u, u') moves as x' = A x + b w, and the tower input at a communication point is
//! d plus white measurement noise of the assumed `GroundModel::noise`. Only the values at the
//! communication points are measurements, not the rates an importer may send with them: held
//! and linear inputs (FMI's two kinds) then give the layer the same knowledge, and the internal
//! step, which never sees a measurement, cannot change it. The forecast is the estimate's
//! conditional mean, propagated without noise: the soil filter rings down at omega_g, and the
//! displacement goes on at the velocity the estimate gives it. Between samples nothing is
//! differentiated: noise on the samples is weighed against the ground model instead of being
//! amplified by differences.
//!
//! The ground's intensity is learnt from the samples (`IntensityLearning`): S0 is the most the
//! layer assumes, and each channel scales it by what its innovations say. Innovations of the
//! right model are white; a model louder than the ground chases the noise, and its innovations
//! alternate (their lag-one correlation is negative); a quieter one lags the ground, and they
//! correlate. So at every sample the scale's logarithm moves by `rate` times the recent lag-one
//! correlation, within [`floor`, 1], weighed down where the innovations are far below the noise
//! assumed (by their recent power over their predicted variance, where that is below 1); and
//! where they grow beyond what the prediction allows for (their recent normalised square above
//! `surprise_threshold`: the ground starts to move) the scale opens at once. Noiseless samples
//! correlate (0.99 on TAP017) and keep S0 as given; 0.1 mm of noise on TAP017's samples brings
//! it down to where their innovations are white, a twentieth of S0 during the crossing. The
//! scale is a continuous function of the samples, and the estimate stays one of them.

use crate::matrix_exponential::{exponential, Norm};
use crate::parameters::PreviewTuning;
use serde::{Deserialize, Serialize};

/// A state (d, d', u, u') of the ground model: m, m/s, m, m/s.
type Vector = [f64; 4];
/// A 4 x 4 matrix of the ground model (covariances, transitions).
type Matrix = [[f64; 4]; 4];

/// The prior variance of a tower's displacement before its first sample (m^2): a tower anywhere
/// within a metre of where the model started it.
const FIRST_VARIANCE: f64 = 1.0;
/// Communication steps are matched to a discretisation to this resolution (s): fmpy's
/// start + k h points differ from one another in their last bits, and a discretisation is
/// reused only for the same rounded step, so that its result never depends on which step came
/// first (a restored state computes the same bits).
const STEP_RESOLUTION: f64 = 1e-9;

/// The ground model and the measurement noise the estimator assumes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroundModel {
    /// omega_g (rad/s).
    pub frequency: f64,
    /// zeta_g (1), below 1.
    pub damping: f64,
    /// S0 of the bedrock's white noise ((m/s^2)^2 s/rad).
    pub intensity: f64,
    /// Standard deviation of the noise on a sample (m).
    pub noise: f64,
    /// How long the estimate remembers the ground's recent acceleration (s).
    pub memory: f64,
    /// How the channels learn the ground's intensity from their innovations.
    pub learning: IntensityLearning,
}

/// How a channel learns the ground's intensity from its innovations (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntensityLearning {
    /// The memory of the innovations' lag-one correlation (s).
    pub memory: f64,
    /// The change of the scale's logarithm per sample and unit correlation.
    pub rate: f64,
    /// The lowest scale of S0.
    pub floor: f64,
    /// The memory of the innovations' normalised square (s).
    pub surprise_memory: f64,
    /// The normalised square beyond which the scale opens at once, by its ratio to it.
    pub surprise_threshold: f64,
}

/// The model over one communication step: the transition exp(A h) and the process noise
/// covariance of the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Discretisation {
    /// The step h, rounded to `STEP_RESOLUTION` (s).
    step: f64,
    /// exp(A h).
    transition: Matrix,
    /// The covariance the noise adds over h.
    process: Matrix,
}

impl GroundModel {
    /// The ground model of the layer's `tuning`.
    pub fn of(tuning: &PreviewTuning) -> Self {
        GroundModel {
            frequency: tuning.ground_frequency,
            damping: tuning.ground_damping,
            intensity: tuning.ground_intensity,
            noise: tuning.input_noise,
            memory: tuning.rest_fade,
            learning: IntensityLearning {
                memory: tuning.intensity_memory,
                rate: tuning.intensity_rate,
                floor: tuning.intensity_floor,
                surprise_memory: tuning.surprise_memory,
                surprise_threshold: tuning.surprise_threshold,
            },
        }
    }

    /// The generator A of x' = A x + b w.
    fn generator(&self) -> Matrix {
        let (w2, c) = (self.frequency * self.frequency, 2.0 * self.damping * self.frequency);
        [[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, -w2, -c], [0.0, 0.0, 0.0, 1.0], [0.0, 0.0, -w2, -c]]
    }

    /// The stationary variances of the soil filter's u and u' (m^2, m^2/s^2):
    /// pi S0 / (2 zeta omega^3) and pi S0 / (2 zeta omega).
    pub fn stationary_filter_variances(&self) -> (f64, f64) {
        let spread = std::f64::consts::PI * self.intensity / (2.0 * self.damping * self.frequency);
        (spread / (self.frequency * self.frequency), spread)
    }

    /// The model over a step of `step` seconds, by Van Loan's exponential of
    /// [[-A, b b^T 2 pi S0], [0, A^T]] h = [[., Phi^-1 Q], [0, Phi^T]].
    fn discretise(&self, step: f64) -> Discretisation {
        let a = self.generator();
        let mut m = [[0.0; 8]; 8];
        for i in 0..4 {
            for j in 0..4 {
                m[i][j] = -a[i][j] * step;
                m[4 + i][4 + j] = a[j][i] * step;
            }
        }
        m[3][7] = 2.0 * std::f64::consts::PI * self.intensity * step;
        let e = exponential(m, Norm::LargestRowSum, 20);
        let mut transition = [[0.0; 4]; 4];
        let mut inverse_times_process = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                transition[i][j] = e[4 + j][4 + i];
                inverse_times_process[i][j] = e[i][4 + j];
            }
        }
        let mut process = product(&transition, &inverse_times_process);
        symmetrise(&mut process);
        Discretisation { step, transition, process }
    }
}

/// The discretisations of the communication steps met so far: a cache, each entry a pure
/// function of its rounded step (a few distinct steps at most: fmpy's last, shorter step, a
/// master's variable step).
#[derive(Clone, Debug)]
pub struct Discretisations {
    /// The model they discretise.
    model: GroundModel,
    /// The cached ones, the oldest first.
    cache: Vec<Discretisation>,
    /// The last prediction and update of a covariance (`predict`, `update`).
    prediction: Option<Prediction>,
    update: Option<Update>,
}

/// A covariance predicted over a step: its inputs and results.
#[derive(Clone, Copy, Debug)]
struct Prediction {
    /// The time since the last sample (s), the covariance then and the scale of S0.
    step: f64,
    from: Matrix,
    scale: f64,
    /// exp(A h), the covariance predicted and the weights the recent means keep.
    transition: Matrix,
    covariance: Matrix,
    keeps: Keeps,
}

/// The weights the recent means keep over a step h, e^(-h / memory) with their memories: the
/// activity's, the innovations' correlation's, their normalised square's.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Keeps {
    activity: f64,
    correlation: f64,
    surprise: f64,
}

impl Keeps {
    /// Over no time: everything kept.
    const ALL: Keeps = Keeps { activity: 1.0, correlation: 1.0, surprise: 1.0 };
}

/// A covariance updated by a sample: the prior, the gain and the posterior.
#[derive(Clone, Copy, Debug)]
struct Update {
    prior: Matrix,
    gain: Vector,
    posterior: Matrix,
}

/// `step` rounded to `STEP_RESOLUTION` (s).
fn rounded(step: f64) -> f64 {
    libm::round(step / STEP_RESOLUTION) * STEP_RESOLUTION
}

/// Whether every entry of `next` is within rounding (1e-12 of itself) of `previous`'s.
fn converged(next: &Matrix, previous: &Matrix) -> bool {
    next.iter().flatten().zip(previous.iter().flatten()).all(|(a, b)| (a - b).abs() <= 1e-12 * b.abs())
}

/// Whether two matrices are the same bits.
fn same(a: &Matrix, b: &Matrix) -> bool {
    a.as_flattened().iter().zip(b.as_flattened()).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// Discretisations kept at most.
const CACHED_STEPS: usize = 4;

impl Discretisations {
    /// An empty cache for `model`.
    pub fn new(model: GroundModel) -> Self {
        Discretisations { model, cache: Vec::with_capacity(CACHED_STEPS), prediction: None, update: None }
    }

    /// The model.
    pub fn model(&self) -> &GroundModel {
        &self.model
    }

    /// The model over a step of `step` seconds, from the cache if it holds its rounded step.
    pub fn of(&mut self, step: f64) -> Discretisation {
        let rounded = rounded(step);
        if let Some(&cached) = self.cache.iter().find(|d| d.step == rounded) {
            return cached;
        }
        if self.cache.len() == CACHED_STEPS {
            self.cache.remove(0);
        }
        let d = self.model.discretise(rounded);
        self.cache.push(d);
        d
    }

    /// The prediction over `step` seconds of a state of covariance `from` under S0 scaled by
    /// `scale`: exp(A h), the predicted covariance and the weights the recent means keep. A
    /// pure function of its inputs, kept for the next call: every channel sampled at the same
    /// times under the same scale has the same covariances, and a steady filter repeats them
    /// to the bit.
    fn predict(&mut self, step: f64, from: &Matrix, scale: f64) -> (Matrix, Matrix, Keeps) {
        let step = rounded(step);
        let kept = |p: &&Prediction| p.step == step && p.scale == scale && same(&p.from, from);
        if let Some(p) = self.prediction.as_ref().filter(kept) {
            return (p.transition, p.covariance, p.keeps);
        }
        let (model, learning) = (&self.model, &self.model.learning);
        let keeps = Keeps {
            activity: libm::exp(-step / model.memory),
            correlation: libm::exp(-step / learning.memory),
            surprise: libm::exp(-step / learning.surprise_memory),
        };
        let d = self.of(step);
        let mut covariance = product(&product(&d.transition, from), &transpose(&d.transition));
        for (row, noise) in covariance.iter_mut().zip(&d.process) {
            for (c, q) in row.iter_mut().zip(noise) {
                *c += scale * q;
            }
        }
        symmetrise(&mut covariance);
        let transition = d.transition;
        self.prediction = Some(Prediction { step, from: *from, scale, transition, covariance, keeps });
        (transition, covariance, keeps)
    }

    /// The update of the covariance `prior` by a displacement's sample: the gain
    /// k = P e1 / (P_11 + sigma^2) and the posterior covariance; kept as `predict`'s.
    fn update(&mut self, prior: &Matrix) -> (Vector, Matrix) {
        if let Some(u) = self.update.as_ref().filter(|u| same(&u.prior, prior)) {
            return (u.gain, u.posterior);
        }
        let innovation_variance = prior[0][0] + self.model.noise * self.model.noise;
        let gain = prior.map(|row| row[0] / innovation_variance);
        let mut posterior =
            std::array::from_fn(|i| std::array::from_fn(|j| prior[i][j] - gain[i] * prior[0][j]));
        symmetrise(&mut posterior);
        self.update = Some(Update { prior: *prior, gain, posterior });
        (gain, posterior)
    }
}

/// One tower input's estimate: the mean and covariance of the state at the last sample.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChannelEstimate {
    /// When the last sample was taken (s).
    time: f64,
    /// The state's conditional mean then.
    mean: Vector,
    /// Its covariance.
    covariance: Matrix,
    /// The mean square of the ground's estimated velocity over the recent `memory` (m^2/s^2):
    /// how strongly the ground has been moving, a continuous function of the samples.
    activity: f64,
    /// What the innovations so far say of the ground's intensity.
    innovations: Innovations,
    /// The prediction at `time` before its sample: a sample given again at the same time (an
    /// interval repeated) replaces the last one instead of counting twice.
    prior: Prior,
    /// The (rounded) step over which the last sample, zero, left the estimate as it was but
    /// for its time: the next zero sample over the same step would leave it so again.
    resting: Option<f64>,
}

/// The prediction of a channel at a sample's time, before the sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Prior {
    /// The state's mean.
    mean: Vector,
    /// Its covariance.
    covariance: Matrix,
    /// The activity before the sample.
    activity: f64,
    /// The innovations' statistics before the sample.
    innovations: Innovations,
    /// The weights the recent means before keep over the step since then.
    keeps: Keeps,
}

/// A channel's recent innovations and the scale of S0 they give (`IntensityLearning`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Innovations {
    /// The scale of S0 (1: as given).
    scale: f64,
    /// The recent mean square of the innovations (m^2).
    power: f64,
    /// The recent mean product of each innovation with the one before (m^2).
    lag_product: f64,
    /// The last innovation (m).
    last: f64,
    /// The recent mean of the innovations' squares over their predicted variances.
    surprise: f64,
}

impl Innovations {
    /// None yet: S0 as given.
    const NONE: Innovations =
        Innovations { scale: 1.0, power: 0.0, lag_product: 0.0, last: 0.0, surprise: 0.0 };

    /// The bits of every statistic.
    fn bits(&self) -> [u64; 5] {
        [self.scale, self.power, self.lag_product, self.last, self.surprise].map(f64::to_bits)
    }

    /// After the innovation `innovation` of predicted variance `variance`, the recent means
    /// keeping `keeps` of what they were.
    fn after(self, innovation: f64, variance: f64, keeps: Keeps, learning: &IntensityLearning) -> Self {
        let power = recent(keeps.correlation, self.power, innovation * innovation);
        let lag_product = recent(keeps.correlation, self.lag_product, innovation * self.last);
        let surprise = recent(keeps.surprise, self.surprise, innovation * innovation / variance);
        let mut scale = self.scale;
        // A channel whose samples were all zero (a tower at rest, the vertical inputs) has had
        // no innovations to learn from.
        if power > 0.0 {
            // The lag-one correlation, weighed down where the innovations are far below what
            // the prediction allows for: samples more exact than assumed say nothing of the
            // noise, and the update goes to zero with them (a continuous function of the
            // samples, 1e-12 m of noise on samples at rest included).
            let whiteness = learning.rate * lag_product / power.max(variance);
            let excess = surprise / learning.surprise_threshold;
            let alarm = if excess > 1.0 { libm::log(excess) } else { 0.0 };
            // At its top the scale stays there while the innovations ask for more.
            if scale < 1.0 || whiteness + alarm < 0.0 {
                scale = (scale * libm::exp(whiteness + alarm)).clamp(learning.floor, 1.0);
            }
        }
        Innovations { scale, power, lag_product, last: innovation, surprise }
    }
}

impl ChannelEstimate {
    /// A ground at rest at `time`, at zero but for the first sample's correction, its soil
    /// filter in its stationary spread.
    pub fn at_rest(model: &GroundModel, time: f64) -> Self {
        let (u, rate) = model.stationary_filter_variances();
        let mut covariance = [[0.0; 4]; 4];
        (covariance[0][0], covariance[2][2], covariance[3][3]) = (FIRST_VARIANCE, u, rate);
        let innovations = Innovations::NONE;
        let prior = Prior { mean: [0.0; 4], covariance, activity: 0.0, innovations, keeps: Keeps::ALL };
        ChannelEstimate { time, mean: [0.0; 4], covariance, activity: 0.0, innovations, prior, resting: None }
    }

    /// Whether the estimate's mean is zero: its forecast is then zero at every time.
    pub fn is_zero(&self) -> bool {
        self.mean == [0.0; 4]
    }

    /// Whether every number of the estimate is finite.
    pub fn is_finite(&self) -> bool {
        let numbers = |v: &Vector, m: &Matrix| v.iter().chain(m.iter().flatten()).all(|x| x.is_finite());
        let statistics = |i: &Innovations| [i.scale, i.power, i.lag_product, i.last, i.surprise];
        let Keeps { activity, correlation, surprise } = self.prior.keeps;
        self.time.is_finite()
            && self.resting.is_none_or(f64::is_finite)
            && numbers(&self.mean, &self.covariance)
            && numbers(&self.prior.mean, &self.prior.covariance)
            && [self.activity, self.prior.activity, activity, correlation, surprise]
                .into_iter()
                .chain(statistics(&self.innovations))
                .chain(statistics(&self.prior.innovations))
                .all(f64::is_finite)
    }

    /// The scale of S0 the innovations so far give (1: the ground model as given).
    pub fn intensity_scale(&self) -> f64 {
        self.innovations.scale
    }

    /// Takes the sample `value` at `time` (not before the last one): the prediction over the
    /// time since the last sample under the intensity learnt so far, then the update; the
    /// activity weighs in the estimated velocity, the innovation in what is learnt.
    pub fn measure(&mut self, steps: &mut Discretisations, time: f64, value: f64) {
        // A ground at rest sampled at rest: the estimate stays at its fixed point (a tower
        // without vertical input, the ground before a record) and only its time moves on.
        let step = rounded(time - self.time);
        let zero = value.to_bits() == 0;
        if zero && self.resting == Some(step) {
            self.time = time;
            return;
        }
        let was = (self.mean, self.activity, self.innovations);
        let before = self.covariance;
        let advanced = time > self.time;
        if advanced {
            let (transition, covariance, keeps) =
                steps.predict(time - self.time, &self.covariance, self.innovations.scale);
            let mean = apply(&transition, &self.mean);
            self.time = time;
            let (activity, innovations) = (self.activity, self.innovations);
            self.prior = Prior { mean, covariance, activity, innovations, keeps };
        }
        let Prior { mean, covariance, activity, innovations, keeps } = self.prior;
        let (gain, mut posterior) = steps.update(&covariance);
        // The covariance does not depend on the samples, only on the steps: over equal steps it
        // converges, and in floating point then cycles in its last bits. Once a step maps it
        // onto itself within rounding it is kept as it is, so that the next equal step finds
        // its prediction and update already made (`predict`, `update`).
        if advanced && converged(&posterior, &before) {
            posterior = before;
        }
        let innovation = value - mean[0];
        self.mean = std::array::from_fn(|i| mean[i] + gain[i] * innovation);
        self.covariance = posterior;
        let velocity = self.mean[1];
        self.activity = recent(keeps.activity, activity, velocity * velocity);
        let model = steps.model();
        let variance = covariance[0][0] + model.noise * model.noise;
        self.innovations = innovations.after(innovation, variance, keeps, &model.learning);
        let unchanged = bits(&was.0) == bits(&self.mean)
            && was.1.to_bits() == self.activity.to_bits()
            && was.2.bits() == self.innovations.bits()
            && before
                .iter()
                .flatten()
                .zip(self.covariance.iter().flatten())
                .all(|(a, b)| a.to_bits() == b.to_bits());
        self.resting = (advanced && zero && unchanged).then_some(step);
    }

    /// The r.m.s. of the ground's estimated velocity over the recent memory (m/s).
    pub fn recent_velocity(&self) -> f64 {
        self.activity.sqrt()
    }

    /// The forecast displacement and velocity `ahead` seconds after t (m, m/s), t at or after
    /// the last sample: the conditional mean, the soil filter ringing down in closed form.
    pub fn forecast(&self, model: &GroundModel, t: f64, ahead: f64) -> (f64, f64) {
        let [d, v, u, rate] = self.mean;
        if u == 0.0 && rate == 0.0 {
            let tau = t + ahead - self.time;
            return (d + v * tau, v);
        }
        let tau = t + ahead - self.time;
        let (w, zeta) = (model.frequency, model.damping);
        let damped = w * (1.0 - zeta * zeta).sqrt();
        let decay = libm::exp(-zeta * w * tau);
        let (sin, cos) = (libm::sin(damped * tau), libm::cos(damped * tau));
        let u_then = decay * (u * cos + (rate + zeta * w * u) / damped * sin);
        let rate_then = decay * (rate * cos - (w * w * u + zeta * w * rate) / damped * sin);
        // d'' = u'' along the mean: d' = v + u' - u'(0) and d = d(0) + (v - u'(0)) tau + u - u(0).
        (d + (v - rate) * tau + u_then - u, v + rate_then - rate)
    }
}

/// The estimates of the four tower inputs: horizontal and vertical, left and right (the right
/// ones unused when the right tower follows the left one with a lag).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GroundEstimate {
    /// Left and right tower, horizontal.
    pub horizontal: [ChannelEstimate; 2],
    /// Left and right tower, vertical.
    pub vertical: [ChannelEstimate; 2],
    /// The time of the first sample (s): the samples are taken at `start` + k `period`.
    pub start: f64,
    /// How many samples were taken.
    pub samples: u64,
}

impl GroundEstimate {
    /// The ground at rest at `time` in every input, its first sample due then.
    pub fn at_rest(model: &GroundModel, time: f64) -> Self {
        let channel = ChannelEstimate::at_rest(model, time);
        GroundEstimate {
            horizontal: [channel.clone(), channel.clone()],
            vertical: [channel.clone(), channel],
            start: time,
            samples: 0,
        }
    }

    /// The time of the next sample (s) for samples every `period` seconds.
    pub fn next_sample(&self, period: f64) -> f64 {
        self.start + self.samples as f64 * period
    }

    /// Whether every number of the estimates is finite.
    pub fn is_finite(&self) -> bool {
        self.horizontal.iter().chain(&self.vertical).all(ChannelEstimate::is_finite) && self.start.is_finite()
    }
}

/// The bits of a vector's entries.
fn bits(v: &Vector) -> [u64; 4] {
    v.map(f64::to_bits)
}

/// A recent mean that keeps `keep` of what it `was` and weighs in `now`.
fn recent(keep: f64, was: f64, now: f64) -> f64 {
    keep * was + (1.0 - keep) * now
}

/// x y of 4 x 4 matrices.
fn product(x: &Matrix, y: &Matrix) -> Matrix {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..4).map(|k| x[i][k] * y[k][j]).sum()))
}

/// x^T.
fn transpose(x: &Matrix) -> Matrix {
    std::array::from_fn(|i| std::array::from_fn(|j| x[j][i]))
}

/// M v.
fn apply(m: &Matrix, v: &Vector) -> Vector {
    std::array::from_fn(|i| (0..4).map(|k| m[i][k] * v[k]).sum())
}

/// (M + M^T) / 2, in place: a covariance stays symmetric in rounding.
fn symmetrise(m: &mut Matrix) {
    let pairs = (0..4).flat_map(|i| (0..i).map(move |j| (i, j)));
    for (i, j) in pairs {
        let mean = 0.5 * (m[i][j] + m[j][i]);
        (m[i][j], m[j][i]) = (mean, mean);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default ground model with S0 as given (nothing learnt): the filter of the textbook.
    const MODEL: GroundModel = GroundModel {
        frequency: 3.0,
        damping: 0.6,
        intensity: 0.2,
        noise: 1e-4,
        memory: 0.1,
        learning: IntensityLearning {
            memory: 1.0,
            rate: 0.0,
            floor: 0.01,
            surprise_memory: 0.025,
            surprise_threshold: 4.0,
        },
    };

    fn filter(samples: impl Iterator<Item = (f64, f64)>) -> ChannelEstimate {
        filter_with(MODEL, samples)
    }

    fn filter_with(model: GroundModel, samples: impl Iterator<Item = (f64, f64)>) -> ChannelEstimate {
        let (mut estimate, mut steps) = (ChannelEstimate::at_rest(&model, 0.0), Discretisations::new(model));
        for (t, value) in samples {
            estimate.measure(&mut steps, t, value);
        }
        estimate
    }

    /// The layer's own ground model, which learns S0's scale.
    fn learning() -> GroundModel {
        let model = GroundModel::of(&PreviewTuning::default());
        assert_eq!(GroundModel { learning: MODEL.learning, ..model }, MODEL);
        model
    }

    /// Samples every 5 ms of `signal` plus white noise of `sigma` (seed 5).
    fn sampled(signal: impl Fn(f64) -> f64, sigma: f64, count: usize) -> Vec<(f64, f64)> {
        let mut random = crate::splitmix64::SplitMix64::new(5);
        (1..=count).map(|k| k as f64 * 0.005).map(|t| (t, signal(t) + sigma * random.next_normal())).collect()
    }

    /// Noiseless samples correlate: S0 stays as given, to the bit, and so does the estimate.
    #[test]
    fn noiseless_samples_keep_the_intensity_as_given() {
        let samples = sampled(|t| 0.01 * libm::sin(7.0 * t) + 0.002 * libm::sin(23.0 * t), 0.0, 8000);
        let learnt = filter_with(learning(), samples.iter().copied());
        assert_eq!(learnt.intensity_scale(), 1.0);
        assert_eq!(learnt.mean, filter(samples.into_iter()).mean);
    }

    /// Zero samples of a ground at rest reach the estimate's fixed point, where a sample only
    /// moves its time: the estimate is the one every sample computed in full gives, to the bit,
    /// and a sample that is not zero leaves the fixed point.
    #[test]
    fn a_ground_sampled_at_rest_rests_at_the_fixed_point() {
        let rest = sampled(|t| if t > 10.0 { 1e-3 * libm::sin(5.0 * (t - 10.0)) } else { 0.0 }, 0.0, 2400);
        let (mut estimate, mut steps) =
            (ChannelEstimate::at_rest(&learning(), 0.0), Discretisations::new(learning()));
        let mut rested = 0;
        for &(t, value) in &rest {
            let mut computed = estimate.clone();
            computed.resting = None;
            computed.measure(&mut Discretisations::new(learning()), t, value);
            rested += usize::from(estimate.resting.is_some());
            estimate.measure(&mut steps, t, value);
            computed.resting = estimate.resting;
            assert_eq!(computed, estimate, "t = {t}");
        }
        let at_rest = rest.iter().filter(|(t, _)| *t <= 10.0).count();
        println!("samples at rest taken by the fixed point: {rested} of {at_rest}");
        // Measured: 733 of the 2000 samples of the first 10 s (the covariance settles within
        // rounding after 6.3 s).
        assert!(rested > at_rest / 4 && estimate.resting.is_none(), "{rested}");
    }

    /// Noise on a ground at rest: the louder model chases it, its innovations alternate, and
    /// the scale falls (measured: at the floor, 0.01, after 20 s); it stays a continuous
    /// function of the samples (1e-12 m on each moves it by round-off).
    #[test]
    fn noise_on_a_ground_at_rest_lowers_the_intensity() {
        let noisy = sampled(|_| 0.0, 1e-4, 4000);
        let learnt = filter_with(learning(), noisy.iter().copied());
        println!("S0's scale after 20 s of noise: {}", learnt.intensity_scale());
        assert!(learnt.intensity_scale() < 0.05, "{}", learnt.intensity_scale());
        let moved = noisy.iter().enumerate().map(|(k, &(t, v))| (t, v + 1e-12 * (k as f64).sin()));
        let scale = filter_with(learning(), moved).intensity_scale();
        assert!((scale - learnt.intensity_scale()).abs() <= 1e-6 * scale, "{scale}");
    }

    /// A ground that starts to move after noisy rest opens S0 at once: within the 0.1 m pulse's
    /// first 10 samples (50 ms, 2.4 mm) the scale is back from its floor to 1 (measured: at
    /// the 10th).
    #[test]
    fn a_ground_that_starts_to_move_opens_the_intensity_at_once() {
        let pulse = |t: f64| {
            let s = t - 20.0;
            if s > 0.0 {
                0.05 * (1.0 - libm::cos(2.0 * std::f64::consts::PI * s))
            } else {
                0.0
            }
        };
        let scale_after =
            |n: usize| filter_with(learning(), sampled(pulse, 1e-4, n).into_iter()).intensity_scale();
        let opened = (4000..=4010).find(|&n| scale_after(n) == 1.0).map(|n| n - 4000);
        println!("S0's scale {} before the pulse, 1 after {opened:?} of its samples", scale_after(4000));
        assert!(scale_after(4000) < 0.05, "{}", scale_after(4000));
        assert!(opened.is_some());
    }

    /// The kept covariance leaves the estimate where the textbook filter puts it, to rounding,
    /// and is kept: 8 000 samples of a noisy signal, every prediction and update made afresh.
    #[test]
    fn the_kept_covariance_is_the_filters_to_rounding() {
        let mut random = crate::splitmix64::SplitMix64::new(3);
        let samples: Vec<(f64, f64)> = (1..=8000)
            .map(|k| {
                let t = k as f64 * 0.005;
                (t, 0.01 * libm::sin(7.0 * t) + 1e-4 * random.next_normal())
            })
            .collect();
        let (mut estimate, mut steps) = (ChannelEstimate::at_rest(&MODEL, 0.0), Discretisations::new(MODEL));
        let (mut mean, mut covariance) = (estimate.mean, estimate.covariance);
        let d = MODEL.discretise(0.005);
        let (mut kept, mut worst) = (0, 0.0f64);
        for &(t, value) in &samples {
            let before = estimate.covariance;
            estimate.measure(&mut steps, t, value);
            kept += usize::from(same(&estimate.covariance, &before));
            mean = apply(&d.transition, &mean);
            covariance = product(&product(&d.transition, &covariance), &transpose(&d.transition));
            for (row, noise) in covariance.iter_mut().zip(&d.process) {
                for (c, q) in row.iter_mut().zip(noise) {
                    *c += q;
                }
            }
            let gain = covariance.map(|row| row[0] / (covariance[0][0] + MODEL.noise * MODEL.noise));
            let innovation = value - mean[0];
            mean = std::array::from_fn(|i| mean[i] + gain[i] * innovation);
            covariance = std::array::from_fn(|i| {
                std::array::from_fn(|j| covariance[i][j] - gain[i] * covariance[0][j])
            });
            for (a, b) in estimate.mean.iter().zip(&mean) {
                worst = worst.max((a - b).abs() / b.abs().max(1e-3 * mean[0].abs()));
            }
        }
        // The velocity and the soil filter's states are differences of samples: rounding grows.
        assert!(worst <= 1e-10 && kept > 4000, "worst {worst:e}, kept {kept} times");
    }

    /// The forecast is the transition of the mean: the closed form equals exp(A h) x.
    #[test]
    fn the_forecast_is_the_mean_moved_by_the_transition() {
        let mut estimate = ChannelEstimate::at_rest(&MODEL, 0.0);
        estimate.mean = [0.01, -0.02, 3e-4, 0.005];
        for ahead in [0.005, 0.1, 0.4, 1.3] {
            let moved = apply(&MODEL.discretise(ahead).transition, &estimate.mean);
            let (d, v) = estimate.forecast(&MODEL, 0.0, ahead);
            assert!(
                (d - moved[0]).abs() < 1e-14 && (v - moved[1]).abs() < 1e-13,
                "{ahead}: {d} {v} {moved:?}"
            );
        }
    }

    /// Without samples the soil filter's covariance grows to its stationary values.
    #[test]
    fn the_process_noise_spreads_the_filter_to_its_stationary_variances() {
        let mut covariance = [[0.0; 4]; 4];
        let d = MODEL.discretise(0.01);
        for _ in 0..2000 {
            covariance = product(&product(&d.transition, &covariance), &transpose(&d.transition));
            for (row, noise) in covariance.iter_mut().zip(&d.process) {
                row.iter_mut().zip(noise).for_each(|(c, q)| *c += q);
            }
        }
        let (u, rate) = MODEL.stationary_filter_variances();
        assert!((covariance[2][2] / u - 1.0).abs() < 1e-9, "{} {u}", covariance[2][2]);
        assert!((covariance[3][3] / rate - 1.0).abs() < 1e-9, "{} {rate}", covariance[3][3]);
    }

    /// A steady ramp is learnt from its samples: the forecast 0.4 s ahead is within a
    /// millimetre after three seconds of samples (0.12 mm measured), and the velocity within 1 %
    /// (a ramp that starts at once is an acceleration impulse the ground model finds unlikely:
    /// after one second the forecast is 17 mm short).
    #[test]
    fn a_ramp_is_forecast_from_its_samples() {
        let h = 0.005;
        let estimate = filter((0..=600).map(|k| (k as f64 * h, 0.3 * k as f64 * h)));
        let (d, v) = estimate.forecast(&MODEL, 3.0, 0.4);
        assert!((d - 0.3 * 3.4).abs() < 1e-3, "{d}");
        assert!((v - 0.3).abs() < 3e-3, "{v}");
    }

    /// The estimate is linear in the samples: a change of 1e-12 m in every sample moves the
    /// forecast by a bounded multiple of it (measured: 65 at 0.2 s ahead, the estimated velocity carried
    /// over the lead; 206 at 0.4 s), not by a decision.
    #[test]
    fn the_forecast_is_lipschitz_in_the_samples() {
        let h = 0.005;
        let signal = |t: f64| 0.05 * (1.0 - libm::cos(2.0 * std::f64::consts::PI * t));
        let clean = filter((0..=200).map(|k| (k as f64 * h, signal(k as f64 * h))));
        let moved =
            filter((0..=200).map(|k| (k as f64 * h, signal(k as f64 * h) + 1e-12 * (k as f64).sin())));
        for ahead in [0.0, 0.2, 0.4] {
            let (a, b) = (clean.forecast(&MODEL, 1.0, ahead).0, moved.forecast(&MODEL, 1.0, ahead).0);
            assert!((a - b).abs() < 1e-9, "{ahead}: {a} {b}");
        }
    }

    /// A sample given again at the same time replaces the last one.
    #[test]
    fn a_sample_given_again_replaces_the_last_one() {
        let h = 0.005;
        let mut once = filter((0..=10).map(|k| (k as f64 * h, 0.001 * k as f64)));
        let again = {
            let mut e = filter((0..=10).map(|k| (k as f64 * h, 0.001 * k as f64)));
            let mut steps = Discretisations::new(MODEL);
            e.measure(&mut steps, 10.0 * h, 0.5);
            e.measure(&mut steps, 10.0 * h, 0.01);
            e
        };
        once.measure(&mut Discretisations::new(MODEL), 10.0 * h, 0.01);
        assert_eq!(once, again);
    }

    /// Steps that differ in their last bits share one discretisation.
    #[test]
    fn steps_differing_in_their_last_bits_are_discretised_alike() {
        let (a, b) = (0.005, 3.0 * 0.005 - 2.0 * 0.005);
        assert_ne!(a, b);
        let mut steps = Discretisations::new(MODEL);
        let first = steps.of(a);
        assert_eq!(first, Discretisations::new(MODEL).of(b));
        assert_eq!(steps.of(b), first);
    }
}
