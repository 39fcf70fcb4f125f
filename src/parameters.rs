//! Model parameters: the paper's Tables 1-3 in SI units, presets and validation.
//!
//! The paper mixes kN, t and SI; every value here is SI, converted once as
//! `docs/INTERPRETATION.md` ("Units") decides. Names in error messages are the FMU's
//! variable names, so a message reads the same from Rust and from an importer.

use crate::parameter_ranges as ranges;
pub use crate::parameter_ranges::{ParameterError, MAX_WAVELENGTH, MIN_TIME_STEP, MIN_WAVELENGTH};
use serde::{Deserialize, Serialize};

/// Standard gravity used throughout (docs/INTERPRETATION.md, "Units").
pub const GRAVITY: f64 = 9.81;

/// The suspended beam and its cable (Table 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BridgeParameters {
    /// Span L between the towers (m).
    pub span: f64,
    /// Flexural rigidity EI of the stiffening girder (N m^2).
    pub bending_stiffness: f64,
    /// Mass m of beam and cable per unit length (kg/m); its weight is the cable's dead load w.
    pub mass_per_length: f64,
    /// Viscous damping c per unit length (N s/m^2).
    pub damping: f64,
    /// Axial stiffness Ec Ac of the cable (N).
    pub cable_axial_stiffness: f64,
    /// Cable sag y0 at mid-span (m).
    pub cable_sag: f64,
    /// Whether the cable is present; false leaves a plain simply supported beam.
    pub cable: bool,
    /// Number N of Galerkin sine modes (eq. (35)).
    pub modes: usize,
}

/// How each moving mass is represented.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum LoadModel {
    /// The paper's controlled maglev mass (eqs. (8)-(34)).
    Maglev,
    /// A constant moving force p0 = M g: the classical verification load (Fryba).
    MovingForce,
}

/// The train of lumped maglev masses (Table 2, section 6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainParameters {
    /// Number of cars.
    pub cars: usize,
    /// Lumped masses per car: 2 (the paper) or 1 (a single moving load per car).
    pub masses_per_car: usize,
    /// Spacing d1 of the two masses of one car (m).
    pub intra_car_spacing: f64,
    /// Gap d2 between the rear mass of a car and the front mass of the next (m).
    pub inter_car_spacing: f64,
    /// Constant running speed v (m/s).
    pub speed: f64,
    /// Time t_g at which the first mass enters the bridge at x = 0 (s).
    pub entry_time: f64,
    /// Representation of each mass.
    pub load_model: LoadModel,
}

/// One lumped maglev mass and its magnet circuit (Table 2, eqs. (9), (10), (21)).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VehicleParameters {
    /// Lumped mass M = Mv + mw (kg).
    pub mass: f64,
    /// Nominal levitation gap h0 (m).
    pub nominal_gap: f64,
    /// Nominal control current i0 (A).
    pub nominal_current: f64,
    /// Circuit resistance R0 (ohm).
    pub resistance: f64,
    /// Factor in Gamma0 = 2 p0 (h0/i0)^2 x factor (docs/INTERPRETATION.md: 1e-3, p0 taken in kN).
    pub inductance_factor: f64,
}

/// The hybrid LQR + PID controller and its constraint rule base (eqs. (11)-(34), Table 3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControlParameters {
    /// LQR state weight k_b (N/m) of Q, eq. (17).
    pub lqr_state_weight: f64,
    /// LQR control weight R (m/N) of the cost, eq. (14).
    pub lqr_control_weight: f64,
    /// PID proportional gain Kp (V m/A).
    pub kp: f64,
    /// PID integral gain Ki (V m/(A s)).
    pub ki: f64,
    /// PID derivative gain Kd (V s m/A).
    pub kd: f64,
    /// Whether the constraint rule base (eqs. (26)-(34)) is active.
    pub constraints: bool,
    /// Acceleration limit a_max of rules 3 and 4 (m/s^2).
    pub max_acceleration: f64,
    /// Half-width dh of the gap band [h0 - dh, h0 + dh] (m).
    pub gap_band: f64,
    /// Preview horizon of the predictive constraint layer (s); 0 is the reactive rule base.
    pub preview_horizon: f64,
    /// Largest rate of change of a mass's acceleration under the predictive layer (m/s^3).
    pub max_jerk: f64,
    /// Natural frequency of the predictive layer's ride target (Hz): the mass approaches,
    /// critically damped, the height the band ahead admits with the least excursion; 0 is the
    /// LQR's comfort target (the paper's controller, clamped to a_max).
    pub ride_frequency: f64,
    /// The rest of the predictive layer's tuning.
    pub preview: PreviewTuning,
}

/// The predictive layer's tuning (issue 26): every value it was tuned with, in one place. The
/// values a user sets are FMU parameters (`control.previewHorizon`, `control.maxJerk`,
/// `control.rideFrequency` in [`ControlParameters`], `control.inputNoise` here); the others are
/// set natively (`constraint_study` takes each by name). Each default says the scenarios it was
/// chosen on (BENCHMARKS.md section 8 gives the sweeps): "the section 6.5 rows" are MG-1 under
/// TAP017 EW at 150-350 km/h and c = 500 and 1000 m/s, the 0.1 m tower pulse at its placements
/// and the bridge vibrating freely.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PreviewTuning {
    /// Knots of a plan over the horizon (the section 6.5 rows).
    pub knots: usize,
    /// The unknown acceleration of the guideway the band's margin allows for (m/s^2): chosen on
    /// the TAP017 rows, c = 500 m/s and the pulse rows (0.1 / 0.12 / 0.15 / 0.2 / 0.25 / 0.35
    /// swept, BENCHMARKS.md section 8; El Centro moved by under 7 % across the sweep).
    pub forecast_drift: f64,
    /// The margin at every knot, a fraction of the band: the gap between knots and the first
    /// knot's forecast error (the pulse rows, 2-6 % swept).
    pub min_margin: f64,
    /// The largest margin, a fraction of the band: a band shrunk further only ties the mass
    /// closer to a forecast that may be wrong by more than the band (150 km/h and El Centro
    /// rows, 0.3-0.6 swept).
    pub max_margin: f64,
    /// The weight of the plan's jerk term (j dt)^2 against its comfort term a^2: a small
    /// regularisation that makes the program strongly convex (not tuned).
    pub jerk_weight: f64,
    /// The weight of the plan's acceleration beyond a_max against its comfort term: the peak
    /// above a_max costs this many times the comfort of the same acceleration (the section 6.5
    /// rows).
    pub excess_acceleration_weight: f64,
    /// The weight of the plan's jerk beyond `control.maxJerk`, as `jerk_weight` (the section
    /// 6.5 rows).
    pub excess_jerk_weight: f64,
    /// The leak of the plan's jerk past `control.maxJerk` that is cut at the bound, a fraction of
    /// it: the program holds the bound by a penalty; a plan that needs more keeps the need
    /// beyond this leak (the section 6.5 rows: 0.7 % leaked at a bound of 15 m/s^3; El Centro
    /// needs hundreds of m/s^3 and reached 4 000 m/s^2 with the jerk clamped at the bound).
    pub jerk_leakage: f64,
    /// The weight of the plan's excursion beyond the band: an excursion of the whole half
    /// band costs this many times a_max^2 of comfort (the section 6.5 rows).
    pub band_weight: f64,
    /// The weight of the plan's rate term v^2 in the ride's tracking of the still height, a
    /// multiple of omega^2 (2 is the critically damped LQ follower a^2 + 2 omega^2 v^2 +
    /// omega^4 y^2; more holds the mass still in space where the band lets it, a skyhook). 32
    /// on the section 6.5 rows with the default ride frequency (2-512 swept: 2 gives 0.85
    /// m/s^2 on TAP017 EW at 218 km/h, 32 gives 0.55).
    pub rate_weight: f64,
    /// How long the estimate of the ground's recent velocity remembers it (s): the margin
    /// against the ground's unknown future follows that velocity, so that it fades once the
    /// ground rests (the pulse placements).
    pub rest_fade: f64,
    /// The r.m.s. ground velocity from which the ground counts as wholly moving (m/s): below
    /// it the margin against the ground's unknown future shrinks in proportion (the pulse
    /// placements and the noisy rows).
    pub moving_velocity: f64,
    /// The authority of the backstop, a multiple of the reactive rule's B (the section 6.5 rows
    /// and El Centro 1940 rows).
    pub backstop_authority: f64,
    /// The predominant circular frequency omega_g (rad/s) of the tower estimator's Kanai-Tajimi
    /// ground model: the forecast's ground acceleration rings down at it (the section 6.5 rows,
    /// 2-15.6 swept: Kanai's firm-soil 15.6 rad/s forgets the acceleration of TAP017's long
    /// period motion in a tenth of a second and doubles a_v,max there).
    pub ground_frequency: f64,
    /// The ground model's damping ratio zeta_g (the section 6.5 rows, 0.3-0.9 swept; Kanai's 0.6).
    pub ground_damping: f64,
    /// The intensity S0 of the ground model's bedrock white noise ((m/s^2)^2 s/rad): with the
    /// input noise, how fast the estimate follows the samples (the section 6.5 rows and their
    /// noisy variants, 0.02-20 swept; 0.001-0.2 over four draws of the noise in BENCHMARKS.md
    /// section 8: none serves both the noisy and the noiseless rows, and the estimator scales
    /// it down by what the samples say, `intensity_rate`).
    pub ground_intensity: f64,
    /// The memory of the estimator's statistic of its innovations' whiteness (s; their lag-one
    /// correlation over it, from which it learns the ground's intensity): chosen on the TAP017
    /// rows with 0.1 mm of noise on the samples, four draws (0.25 / 0.5 / 1 s swept with the
    /// rate, BENCHMARKS.md section 8).
    pub intensity_memory: f64,
    /// The change of the logarithm of S0's scale per sample and unit lag-one correlation of the
    /// innovations (0: S0 as given): small enough that the scale does not wander with the
    /// statistic's own scatter (the TAP017 rows with noise, four draws; 0.02 / 0.05 / 0.1
    /// swept).
    pub intensity_rate: f64,
    /// The lowest scale of S0 (1: S0 as given at most and at least): a twentieth of S0 is where
    /// TAP017's noisy innovations are white during the crossing, the floor lies below it.
    pub intensity_floor: f64,
    /// The memory of the innovations' normalised square (s): a few samples, so that a ground
    /// that starts to move is seen within them.
    pub surprise_memory: f64,
    /// The normalised square of the innovations beyond which S0's scale opens at once, by the
    /// ratio: above the noise's own scatter over `surprise_memory` (the pulse from the entry
    /// after 20 s of noisy rest: 3.33 m/s^2 with it, 3.49 without).
    pub surprise_threshold: f64,
    /// The period of the estimator's samples of the tower inputs (s), on its own grid from the
    /// start: the value of the importer's input pieces there, whatever the communication and
    /// internal steps (the section 6.5 rows' communication step; more than 0.1 ms and less
    /// than 10 s).
    pub sample_period: f64,
    /// The standard deviation of the noise on each tower-input sample the estimator assumes (m;
    /// `control.inputNoise`): a measured tower displacement (the demo and pulse rows and their
    /// noisy variants).
    pub input_noise: f64,
}

impl Default for PreviewTuning {
    fn default() -> Self {
        PreviewTuning {
            knots: 16,
            forecast_drift: 0.15,
            min_margin: 0.04,
            max_margin: 0.4,
            jerk_weight: 0.01,
            excess_acceleration_weight: 100.0,
            excess_jerk_weight: 100.0,
            jerk_leakage: 0.25,
            band_weight: 1e6,
            rate_weight: 32.0,
            rest_fade: 0.1,
            moving_velocity: 0.05,
            backstop_authority: 5.0,
            ground_frequency: 3.0,
            ground_damping: 0.6,
            ground_intensity: 0.2,
            intensity_memory: 1.0,
            intensity_rate: 0.02,
            intensity_floor: 0.01,
            surprise_memory: 0.025,
            surprise_threshold: 4.0,
            sample_period: 0.005,
            input_noise: INPUT_NOISE,
        }
    }
}

impl PreviewTuning {
    /// Checks each value against its range: the input noise against the FMU's, the others
    /// against what the layer's design admits.
    pub fn validate(&self) -> Result<(), ParameterError> {
        ranges::INPUT_NOISE.check(self.input_noise)?;
        count("control.preview.knots", self.knots, 2, 256)?;
        // Each value in an open interval (low, high).
        let values = [
            ("control.preview.minMargin", self.min_margin, 0.0, 1.0),
            ("control.preview.maxMargin", self.max_margin, 0.0, 1.0),
            ("control.preview.groundDamping", self.ground_damping, 0.0, 1.0),
            ("control.preview.jerkWeight", self.jerk_weight, 0.0, 1e6),
            ("control.preview.excessAccelerationWeight", self.excess_acceleration_weight, 0.0, 1e12),
            ("control.preview.excessJerkWeight", self.excess_jerk_weight, 0.0, 1e12),
            ("control.preview.bandWeight", self.band_weight, 0.0, 1e15),
            ("control.preview.jerkLeakage", self.jerk_leakage, -1e-300, 1e6),
            ("control.preview.rateWeight", self.rate_weight, 0.0, 1e12),
            ("control.preview.forecastDrift", self.forecast_drift, 0.0, 1e6),
            ("control.preview.restFade", self.rest_fade, 0.0, 1e6),
            ("control.preview.movingVelocity", self.moving_velocity, 0.0, 1e6),
            ("control.preview.backstopAuthority", self.backstop_authority, 0.0, 1e6),
            ("control.preview.groundFrequency", self.ground_frequency, 0.0, 1e6),
            ("control.preview.groundIntensity", self.ground_intensity, 0.0, 1e6),
            ("control.preview.intensityMemory", self.intensity_memory, 0.0, 1e6),
            ("control.preview.intensityRate", self.intensity_rate, -1e-300, 1e3),
            ("control.preview.intensityFloor", self.intensity_floor, 0.0, 1.0 + 1e-12),
            ("control.preview.surpriseMemory", self.surprise_memory, 0.0, 1e6),
            ("control.preview.surpriseThreshold", self.surprise_threshold, 0.0, 1e12),
            // Each internal step takes every sample due in it: not too many.
            ("control.preview.samplePeriod", self.sample_period, 1e-4, 10.0),
        ];
        for (name, value, low, high) in values {
            if !(value > low && value < high) {
                return Err(ParameterError { name, value, allowed: format!("({low}, {high})") });
            }
        }
        Ok(())
    }
}

/// Guide-rail irregularity (section 6, FRA class 6 PSD).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackParameters {
    /// Whether the irregularity r(x) is applied.
    pub irregularity: bool,
    /// Seed of the random phases.
    pub seed: u64,
    /// Roughness coefficient A_v of the PSD (m^2 rad/m).
    pub roughness: f64,
    /// Low corner spatial frequency omega_r (rad/m).
    pub low_corner: f64,
    /// High corner spatial frequency omega_c (rad/m).
    pub high_corner: f64,
    /// Shortest wavelength generated (m).
    pub min_wavelength: f64,
    /// Longest wavelength generated (m).
    pub max_wavelength: f64,
}

/// Horizontal ground motion of the towers (section 6.4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GroundParameters {
    /// Apparent wave speed c along the span (m/s).
    pub wave_speed: f64,
    /// Whether the right tower moves as the left one delayed by L / c.
    pub right_from_lag: bool,
    /// Whether an input given without its derivative continues over the step at the rate of its
    /// last two values (a first-order hold) instead of being held; read by the FMU models.
    pub extrapolate_held_inputs: bool,
}

/// Newmark time stepping with the incremental-iterative procedure (section 5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolverParameters {
    /// Internal time step (s); 0 (the default) chooses it automatically
    /// ([`Parameters::internal_step`]).
    pub time_step: f64,
    /// Tolerance on the RMS unbalanced force beta_tot of eq. (40) (N).
    pub tolerance: f64,
    /// Iteration cap per internal step.
    pub max_iterations: usize,
    /// Newmark gamma (1/2: average acceleration).
    pub newmark_gamma: f64,
    /// Newmark beta (1/4: average acceleration).
    pub newmark_beta: f64,
    /// Whether the beam's modes are integrated exactly over each step for loads linear in the
    /// step (`beam::ExactModes`); false applies Newmark's rule to them as to the masses.
    pub exact_beam: bool,
}

/// Every parameter of the coupled model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    /// Suspended beam and cable.
    pub bridge: BridgeParameters,
    /// Train geometry and speed.
    pub train: TrainParameters,
    /// One maglev mass.
    pub vehicle: VehicleParameters,
    /// Hybrid controller.
    pub control: ControlParameters,
    /// Guide-rail irregularity.
    pub track: TrackParameters,
    /// Ground motion.
    pub ground: GroundParameters,
    /// Time integration.
    pub solver: SolverParameters,
}

/// The default preview horizon of the predictive constraint layer (s).
pub const PREVIEW_HORIZON: f64 = 0.4;
/// The default natural frequency of the predictive layer's ride target (Hz).
pub const RIDE_FREQUENCY: f64 = 0.8;
/// The default noise on each tower-input sample the predictive layer's estimator assumes (m).
pub const INPUT_NOISE: f64 = 1e-4;
/// Largest number of Galerkin modes accepted.
pub const MAX_MODES: usize = 1024;
/// Largest number of moving masses accepted.
pub const MAX_MASSES: usize = 4096;
/// The automatic internal step is this step halved until it resolves the deck band (s): the
/// paper's step (section 5), so that its communication steps stay on the grid.
pub const AUTOMATIC_BASE_STEP: f64 = 0.005;
/// Largest 2 pi f_c h of the automatic step at the top f_c of the EN 1990 deck band: there the
/// average-acceleration rule's relative period error (omega h)^2 / 12 stays near 2 %.
pub const AUTOMATIC_PHASE_PER_STEP: f64 = 0.5;
/// Largest iteration cap per internal step accepted.
pub const MAX_ITERATIONS: usize = 10_000;

impl Default for Parameters {
    /// The paper's MG-1 case (h0 = 0.15 m) at its first resonant speed, smooth rail.
    fn default() -> Self {
        Self::mg1()
    }
}

impl Parameters {
    /// MG-1: Tables 1-3 with h0 = 0.15 m, at 218 km/h.
    pub fn mg1() -> Self {
        Parameters {
            bridge: BridgeParameters {
                span: 80.0,
                bending_stiffness: 2.96e10,
                mass_per_length: 5000.0,
                damping: 1880.0,
                cable_axial_stiffness: 1.6e10,
                cable_sag: 8.8,
                cable: true,
                modes: 16,
            },
            train: TrainParameters {
                cars: 4,
                masses_per_car: 2,
                intra_car_spacing: 20.0,
                inter_car_spacing: 5.0,
                speed: 218.0 / 3.6,
                entry_time: 0.0,
                load_model: LoadModel::Maglev,
            },
            vehicle: VehicleParameters {
                mass: 20000.0,
                nominal_gap: 0.15,
                nominal_current: 25.0,
                resistance: 1.0,
                inductance_factor: 1e-3,
            },
            control: ControlParameters {
                lqr_state_weight: 1e5,
                lqr_control_weight: 1e-5,
                kp: 0.72,
                ki: 4.65,
                kd: 0.047,
                constraints: false,
                max_acceleration: 0.5,
                gap_band: 0.02,
                preview_horizon: PREVIEW_HORIZON,
                max_jerk: 40.0,
                ride_frequency: RIDE_FREQUENCY,
                preview: PreviewTuning::default(),
            },
            track: TrackParameters {
                irregularity: false,
                seed: 1,
                roughness: 1.5e-7,
                low_corner: 2.06e-6,
                high_corner: 0.825,
                min_wavelength: 1.0,
                max_wavelength: 100.0,
            },
            ground: GroundParameters {
                wave_speed: 1000.0,
                right_from_lag: true,
                extrapolate_held_inputs: false,
            },
            solver: SolverParameters {
                time_step: 0.0,
                tolerance: 1e-3,
                max_iterations: 50,
                newmark_gamma: 0.5,
                newmark_beta: 0.25,
                exact_beam: true,
            },
        }
    }

    /// MG-2: as MG-1 with h0 = 0.10 m.
    pub fn mg2() -> Self {
        let mut p = Self::mg1();
        p.vehicle.nominal_gap = 0.10;
        p
    }

    /// The TR06 verification case of section 6.1 (EI read as 2.456e10 N m^2, docs/INTERPRETATION.md).
    ///
    /// The paper gives no damping, cable, LQR weights or gap band for it: the girder is a
    /// plain undamped simply supported beam, the LQR weights are those of section 6.2 and the
    /// gap band is h0 / 4.
    pub fn tr06() -> Self {
        let mut p = Self::mg1();
        p.bridge.span = 24.854;
        p.bridge.bending_stiffness = 2.456e10;
        p.bridge.mass_per_length = 3760.0;
        p.bridge.damping = 0.0;
        p.bridge.cable = false;
        p.train.intra_car_spacing = 3.0;
        p.train.inter_car_spacing = 3.0;
        p.train.speed = 400.0 / 3.6;
        p.vehicle.mass = 7600.0;
        p.vehicle.nominal_gap = 0.008;
        p.vehicle.nominal_current = 37.0;
        p.vehicle.resistance = 1.1;
        p.control.kp = 0.015;
        p.control.ki = 20.0;
        p.control.kd = 0.027;
        // Not given for TR06; the MG band of 0.02 m would exceed h0 = 8 mm.
        p.control.gap_band = 0.002;
        p
    }

    /// Number of moving masses K.
    pub fn mass_count(&self) -> usize {
        self.train.cars * self.train.masses_per_car
    }

    /// Static weight p0 = M g of one mass (N).
    pub fn static_weight(&self) -> f64 {
        self.vehicle.mass * GRAVITY
    }

    /// Distance of mass k behind the first one (m): offsets 0, d1, d1+d2, 2 d1 + d2, ...
    pub fn mass_offset(&self, k: usize) -> f64 {
        let car = (k / self.train.masses_per_car) as f64;
        let within = (k % self.train.masses_per_car) as f64;
        let pitch = if self.train.masses_per_car == 2 {
            self.train.intra_car_spacing + self.train.inter_car_spacing
        } else {
            self.train.inter_car_spacing
        };
        car * pitch + within * self.train.intra_car_spacing
    }

    /// The crossing window (s): from the first mass's entry to the last mass's exit of the span.
    /// The one definition of the window over which the crossing maxima are taken.
    pub fn crossing_window(&self) -> (f64, f64) {
        let train_length = self.mass_offset(self.mass_count() - 1);
        let entry = self.train.entry_time;
        (entry, entry + (train_length + self.bridge.span) / self.train.speed)
    }

    /// Checks every value against its range in [`ranges`] and the rules that tie parameters
    /// together; returns the first violation.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let (b, t, v, c, r, s) =
            (&self.bridge, &self.train, &self.vehicle, &self.control, &self.track, &self.solver);
        let reals = [
            (ranges::SPAN, b.span),
            (ranges::BENDING_STIFFNESS, b.bending_stiffness),
            (ranges::MASS_PER_LENGTH, b.mass_per_length),
            (ranges::DAMPING, b.damping),
            (ranges::CABLE_AXIAL_STIFFNESS, b.cable_axial_stiffness),
            (ranges::CABLE_SAG, b.cable_sag),
            (ranges::INTRA_CAR_SPACING, t.intra_car_spacing),
            (ranges::INTER_CAR_SPACING, t.inter_car_spacing),
            (ranges::SPEED, t.speed),
            (ranges::ENTRY_TIME, t.entry_time),
            (ranges::VEHICLE_MASS, v.mass),
            (ranges::NOMINAL_GAP, v.nominal_gap),
            (ranges::NOMINAL_CURRENT, v.nominal_current),
            (ranges::RESISTANCE, v.resistance),
            (ranges::INDUCTANCE_FACTOR, v.inductance_factor),
            (ranges::LQR_STATE_WEIGHT, c.lqr_state_weight),
            (ranges::LQR_CONTROL_WEIGHT, c.lqr_control_weight),
            (ranges::KP, c.kp),
            (ranges::KI, c.ki),
            (ranges::KD, c.kd),
            (ranges::MAX_ACCELERATION, c.max_acceleration),
            (ranges::GAP_BAND, c.gap_band),
            (ranges::PREVIEW_HORIZON, c.preview_horizon),
            (ranges::MAX_JERK, c.max_jerk),
            (ranges::RIDE_FREQUENCY, c.ride_frequency),
            (ranges::ROUGHNESS, r.roughness),
            (ranges::LOW_CORNER, r.low_corner),
            (ranges::HIGH_CORNER, r.high_corner),
            (ranges::MIN_WAVELENGTH_RANGE, r.min_wavelength),
            (ranges::MAX_WAVELENGTH_RANGE, r.max_wavelength),
            (ranges::WAVE_SPEED, self.ground.wave_speed),
            (ranges::TIME_STEP, s.time_step),
            (ranges::TOLERANCE, s.tolerance),
            (ranges::NEWMARK_GAMMA, s.newmark_gamma),
            (ranges::NEWMARK_BETA, s.newmark_beta),
        ];
        for (range, value) in reals {
            range.check(value)?;
        }
        c.preview.validate()?;
        count("bridge.modes", b.modes, 1, MAX_MODES)?;
        count("train.cars", t.cars, 1, MAX_MASSES / 2)?;
        count("train.massesPerCar", t.masses_per_car, 1, 2)?;
        count("solver.maxIterations", s.max_iterations, 1, MAX_ITERATIONS)?;
        // Rules between parameters.
        below("bridge.cableSag", b.cable_sag, "bridge.span", b.span)?;
        below("control.gapBand", c.gap_band, "vehicle.nominalGap", v.nominal_gap)?;
        // The profile has about 64 max(8 maxWavelength, 1000 m) / minWavelength grid points:
        // the wavelength ranges keep it under 2^20 points (the default, 1 to 100 m, needs 2^13).
        if r.max_wavelength <= r.min_wavelength {
            return Err(ParameterError {
                name: "track.maxWavelength",
                value: r.max_wavelength,
                allowed: format!("(track.minWavelength = {}, {MAX_WAVELENGTH}]", r.min_wavelength),
            });
        }
        // Unconditional stability of Newmark needs 2 beta >= gamma >= 1/2.
        if 2.0 * s.newmark_beta < s.newmark_gamma {
            return Err(ParameterError {
                name: "solver.newmarkBeta",
                value: s.newmark_beta,
                allowed: format!("[solver.newmarkGamma / 2 = {}, 1]", s.newmark_gamma / 2.0),
            });
        }
        Ok(())
    }
}

/// A range check of a count; the counts are published by the variable table with the same limits.
fn count(name: &'static str, value: usize, min: usize, max: usize) -> Result<(), ParameterError> {
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(ParameterError { name, value: value as f64, allowed: format!("[{min}, {max}]") })
    }
}

/// `value < limit`, a rule between two parameters.
fn below(name: &'static str, value: f64, limit_name: &str, limit: f64) -> Result<(), ParameterError> {
    if value < limit {
        Ok(())
    } else {
        Err(ParameterError { name, value, allowed: format!("below {limit_name} = {limit}") })
    }
}
