//! The admissible range of every real parameter, declared once: [`Parameters::validate`]
//! applies them, and the FMU's variable table publishes them as `min`/`max` (the FMI layer
//! refuses a value outside them when it is set). Each range is closed and physical: wide
//! enough for any bridge, train and controller this model describes, narrow enough that no
//! derived quantity (frequencies, positions, resonant speeds, the rail profile's grid) can
//! overflow. Rules that tie two parameters together (sag below span, band below gap) are in
//! [`Parameters::validate`].
//!
//! [`Parameters::validate`]: crate::Parameters::validate

use std::fmt;

/// A parameter outside its allowed range.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterError {
    /// FMU variable name of the parameter.
    pub name: &'static str,
    /// The value given.
    pub value: f64,
    /// The allowed range, in words.
    pub allowed: String,
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {} is outside the allowed range {}", self.name, self.value, self.allowed)
    }
}

impl std::error::Error for ParameterError {}

/// Shortest rail wavelength accepted (m): bounds the profile's memory.
pub const MIN_WAVELENGTH: f64 = 0.2;
/// Longest rail wavelength accepted (m): bounds the profile's memory.
pub const MAX_WAVELENGTH: f64 = 2000.0;
/// Smallest internal time step accepted (s): with `MAX_STEPS_PER_CALL` it bounds the work of
/// one call, 0.1 s of simulated time at this step.
///
/// [`MAX_STEPS_PER_CALL`]: crate::time_grid::MAX_STEPS_PER_CALL
pub const MIN_TIME_STEP: f64 = 1e-6;

/// A closed range `[min, max]` of one real parameter, with the parameter's FMU variable name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterRange {
    /// FMU variable name, e.g. `bridge.span`.
    pub name: &'static str,
    /// Smallest admissible value.
    pub min: f64,
    /// Largest admissible value.
    pub max: f64,
    /// Where `min` is 0 meaning "automatic": the smallest admissible positive value (the
    /// positive values below it are refused).
    pub smallest_positive: Option<f64>,
}

impl ParameterRange {
    const fn new(name: &'static str, min: f64, max: f64) -> Self {
        Self { name, min, max, smallest_positive: None }
    }

    /// 0 (automatic) or `[smallest_positive, max]`.
    const fn automatic_or(name: &'static str, smallest_positive: f64, max: f64) -> Self {
        Self { name, min: 0.0, max, smallest_positive: Some(smallest_positive) }
    }

    /// Whether `value` is finite and inside the range.
    pub fn contains(&self, value: f64) -> bool {
        let above_gap = self.smallest_positive.is_none_or(|m| value == 0.0 || value >= m);
        (self.min..=self.max).contains(&value) && above_gap
    }

    /// `Ok` if the range contains `value`, else the error that names parameter, value and range.
    pub fn check(&self, value: f64) -> Result<(), ParameterError> {
        if self.contains(value) {
            return Ok(());
        }
        let allowed = match self.smallest_positive {
            Some(m) => format!("0 (automatic) or [{m}, {}]", self.max),
            None => format!("[{}, {}]", self.min, self.max),
        };
        Err(ParameterError { name: self.name, value, allowed })
    }
}

/// Span L (m).
pub const SPAN: ParameterRange = ParameterRange::new("bridge.span", 1.0, 5000.0);
/// Flexural rigidity EI (N m^2).
pub const BENDING_STIFFNESS: ParameterRange = ParameterRange::new("bridge.bendingStiffness", 1e3, 1e14);
/// Mass per length m (kg/m).
pub const MASS_PER_LENGTH: ParameterRange = ParameterRange::new("bridge.massPerLength", 1.0, 1e6);
/// Viscous damping per length c (N s/m^2).
pub const DAMPING: ParameterRange = ParameterRange::new("bridge.damping", 0.0, 1e8);
/// Cable axial stiffness Ec Ac (N).
pub const CABLE_AXIAL_STIFFNESS: ParameterRange =
    ParameterRange::new("bridge.cableAxialStiffness", 1e3, 1e14);
/// Cable sag y0 (m); also below the span.
pub const CABLE_SAG: ParameterRange = ParameterRange::new("bridge.cableSag", 1e-3, 1000.0);
/// Spacing d1 of the two masses of a car (m).
pub const INTRA_CAR_SPACING: ParameterRange = ParameterRange::new("train.intraCarSpacing", 0.1, 200.0);
/// Spacing d2 between cars (m).
pub const INTER_CAR_SPACING: ParameterRange = ParameterRange::new("train.interCarSpacing", 0.1, 200.0);
/// Running speed v (m/s): up to 1080 km/h.
pub const SPEED: ParameterRange = ParameterRange::new("train.speed", 0.01, 300.0);
/// Entry time t_g of the first mass (s): about 115 days either way.
pub const ENTRY_TIME: ParameterRange = ParameterRange::new("train.entryTime", -1e7, 1e7);
/// Lumped mass M (kg).
pub const VEHICLE_MASS: ParameterRange = ParameterRange::new("vehicle.mass", 1.0, 1e6);
/// Nominal gap h0 (m).
pub const NOMINAL_GAP: ParameterRange = ParameterRange::new("vehicle.nominalGap", 1e-4, 1.0);
/// Nominal current i0 (A).
pub const NOMINAL_CURRENT: ParameterRange = ParameterRange::new("vehicle.nominalCurrent", 1e-3, 1e5);
/// Circuit resistance R0 (ohm).
pub const RESISTANCE: ParameterRange = ParameterRange::new("vehicle.resistance", 1e-6, 1e4);
/// Factor of the inductance Gamma0 (1).
pub const INDUCTANCE_FACTOR: ParameterRange = ParameterRange::new("vehicle.inductanceFactor", 1e-9, 1.0);
/// LQR state weight k_b (N/m).
pub const LQR_STATE_WEIGHT: ParameterRange = ParameterRange::new("control.lqrStateWeight", 1e-3, 1e12);
/// LQR control weight R (m/N).
pub const LQR_CONTROL_WEIGHT: ParameterRange = ParameterRange::new("control.lqrControlWeight", 1e-12, 1e3);
/// PID proportional gain (V m/A).
pub const KP: ParameterRange = ParameterRange::new("control.Kp", 0.0, 1e6);
/// PID integral gain (V m/(A s)).
pub const KI: ParameterRange = ParameterRange::new("control.Ki", 0.0, 1e6);
/// PID derivative gain (V s m/A).
pub const KD: ParameterRange = ParameterRange::new("control.Kd", 0.0, 1e6);
/// Acceleration limit a_max of rules 3 and 4 (m/s^2).
pub const MAX_ACCELERATION: ParameterRange = ParameterRange::new("control.maxAcceleration", 1e-3, 100.0);
/// Half-width of the gap band dh (m); also below h0.
pub const GAP_BAND: ParameterRange = ParameterRange::new("control.gapBand", 1e-5, 1.0);
/// Preview horizon of the predictive constraint layer (s): 0 is the reactive rule base.
pub const PREVIEW_HORIZON: ParameterRange = ParameterRange::new("control.previewHorizon", 0.0, 5.0);
/// Largest jerk of the predictive constraint layer (m/s^3).
pub const MAX_JERK: ParameterRange = ParameterRange::new("control.maxJerk", 1e-3, 1e6);
/// Natural frequency of the predictive layer's ride target (Hz): 0 is the LQR's comfort target.
pub const RIDE_FREQUENCY: ParameterRange = ParameterRange::new("control.rideFrequency", 0.0, 20.0);
/// Noise on each tower-input sample the predictive layer's estimator assumes (m).
pub const INPUT_NOISE: ParameterRange = ParameterRange::new("control.inputNoise", 1e-9, 1.0);
/// PSD coefficient A_v (m^2 rad/m).
pub const ROUGHNESS: ParameterRange = ParameterRange::new("track.roughness", 1e-15, 1e-2);
/// PSD corner omega_r (rad/m).
pub const LOW_CORNER: ParameterRange = ParameterRange::new("track.lowCorner", 1e-9, 100.0);
/// PSD corner omega_c (rad/m).
pub const HIGH_CORNER: ParameterRange = ParameterRange::new("track.highCorner", 1e-9, 100.0);
/// Shortest generated wavelength (m): bounds the profile's memory.
pub const MIN_WAVELENGTH_RANGE: ParameterRange =
    ParameterRange::new("track.minWavelength", MIN_WAVELENGTH, MAX_WAVELENGTH);
/// Longest generated wavelength (m); also above the shortest.
pub const MAX_WAVELENGTH_RANGE: ParameterRange =
    ParameterRange::new("track.maxWavelength", MIN_WAVELENGTH, MAX_WAVELENGTH);
/// Apparent wave speed c (m/s).
pub const WAVE_SPEED: ParameterRange = ParameterRange::new("ground.waveSpeed", 1.0, 1e5);
/// Internal Newmark step (s): 0 is automatic, a positive step is at least `MIN_TIME_STEP`.
pub const TIME_STEP: ParameterRange = ParameterRange::automatic_or("solver.timeStep", MIN_TIME_STEP, 1.0);
/// Tolerance on the unbalanced force of eq. (40) (N).
pub const TOLERANCE: ParameterRange = ParameterRange::new("solver.tolerance", 1e-12, 1e6);
/// Newmark gamma (1).
pub const NEWMARK_GAMMA: ParameterRange = ParameterRange::new("solver.newmarkGamma", 0.5, 1.0);
/// Newmark beta (1); also at least gamma / 2.
pub const NEWMARK_BETA: ParameterRange = ParameterRange::new("solver.newmarkBeta", 0.25, 1.0);
