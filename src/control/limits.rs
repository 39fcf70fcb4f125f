//! The limits of the rule base for one mass (eqs. (26), (28)): the acceleration bound, the gap
//! band and the stopping curve of the gap rule (the module docs of `control` say how they are
//! read).

use crate::parameters::ControlParameters;

/// The limits of eq. (26) for one mass: |y''| <= a_max and the gap band [h_min, h_max].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstraintLimits {
    /// a_max (m/s^2).
    pub max_acceleration: f64,
    /// h_min = h0 - dh (m).
    pub min_gap: f64,
    /// h_max = h0 + dh (m).
    pub max_gap: f64,
    /// Authority B of the gap rule: the relative deceleration that stops the gap (m/s^2).
    pub braking: f64,
    /// Jerk J of the gap rule: its largest change of acceleration per second (m/s^3).
    pub jerk: f64,
}

/// The gap at the end of the step as an affine function of the end-of-step acceleration a.
///
/// h(a) = gap0 + gap_slope a and h'(a) = rate0 + rate_slope a, from the Newmark predictor
/// with the beam's current iterate (gap_slope = beta dt^2, rate_slope = gamma dt).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GapForecast {
    /// Gap for a = 0 (m).
    pub gap0: f64,
    /// d gap / d a (s^2).
    pub gap_slope: f64,
    /// Gap rate for a = 0 (m/s).
    pub rate0: f64,
    /// d rate / d a (s).
    pub rate_slope: f64,
}

impl GapForecast {
    /// (h(a), h'(a)): the end-of-step gap and gap rate for the end-of-step acceleration a.
    pub fn at(&self, acceleration: f64) -> (f64, f64) {
        (self.gap0 + self.gap_slope * acceleration, self.rate0 + self.rate_slope * acceleration)
    }
}

impl ConstraintLimits {
    /// The limits of the control parameters for a mass of nominal gap h0 on a bridge of first
    /// natural frequency `first_frequency` (Hz): B = a_max + omega_1^2 dh / 2, J = omega_1 B.
    pub fn new(control: &ControlParameters, nominal_gap: f64, first_frequency: f64) -> Self {
        let omega = 2.0 * std::f64::consts::PI * first_frequency;
        let braking = control.max_acceleration + 0.5 * omega * omega * control.gap_band;
        ConstraintLimits {
            max_acceleration: control.max_acceleration,
            min_gap: nominal_gap - control.gap_band,
            max_gap: nominal_gap + control.gap_band,
            braking,
            jerk: 2.0 * omega * braking,
        }
    }

    /// The backstop of the predictive layer: the gap rule with the authority `braking` that
    /// the plan names, reached at once (no ramp).
    pub fn backstop(&self, braking: f64) -> Self {
        ConstraintLimits { braking, jerk: f64::INFINITY, ..*self }
    }

    /// Time B / J of the ramp from no braking to the authority B (s).
    #[inline]
    fn ramp_time(&self) -> f64 {
        self.braking / self.jerk
    }

    /// The acceleration a held to [-a_max, a_max]: sgn(a) a_max beyond the limit, eq. (28).
    #[inline]
    pub fn comfortable(&self, acceleration: f64) -> f64 {
        acceleration.max(-self.max_acceleration).min(self.max_acceleration)
    }

    /// Whether a gap h closing at the rate w needs the gap rule: its stopping distance at the
    /// authority B, with the ramp's lag, w^2 / (2 B) + w T / 2 (T = B / J), reaches the edge.
    pub fn violation_coming(&self, h: f64, w: f64) -> bool {
        let lag = 0.5 * self.ramp_time();
        let distance = |w: f64| w * w / (2.0 * self.braking) + w * lag;
        (w > 0.0 && distance(w) >= self.max_gap - h) || (w < 0.0 && distance(-w) >= h - self.min_gap)
    }

    /// The acceleration bound of the gap rule for the comfort target `target`, gap h, gap rate
    /// w and guideway acceleration z'': while closing on an edge the mass follows the guideway
    /// with the relative deceleration w^2 / (2 s) that stops the gap in the distance s left, an
    /// acceleration-level law (no velocity is prescribed, so Newmark's kinematics apply).
    pub fn stopping_bound(&self, target: f64, h: f64, w: f64, guideway_acceleration: f64) -> f64 {
        let need = |distance: f64| if distance > 0.0 { w * w / (2.0 * distance) } else { f64::INFINITY };
        if w > 0.0 {
            target.min(guideway_acceleration - need(self.max_gap - h))
        } else if w < 0.0 {
            target.max(guideway_acceleration + need(h - self.min_gap))
        } else if h >= self.max_gap {
            target.min(guideway_acceleration)
        } else if h <= self.min_gap {
            target.max(guideway_acceleration)
        } else {
            target
        }
    }

    /// Interval of end-of-step accelerations that keep the gap viable (see module docs).
    pub fn safe_accelerations(&self, f: &GapForecast) -> (f64, f64) {
        let (upper, lower) = (self.upper_limit(f), self.lower_limit(f));
        if lower <= upper {
            (lower, upper)
        } else {
            // Not stoppable inside the band: clamp the gap itself (eq. (33b), h = epsilon).
            let at_min = (self.min_gap - f.gap0) / f.gap_slope;
            let at_max = (self.max_gap - f.gap0) / f.gap_slope;
            (at_min, at_max)
        }
    }

    /// Largest a with h(a) <= h_max and, while the gap closes (h'(a) = w > 0), a stopping
    /// distance w^2 / (2 B) + w T / 2 within h_max - h(a), T = B / J: the braking at B with its
    /// ramp at the jerk J (the ramp's lag w T / 2 bounds its extra distance from above).
    fn upper_limit(&self, f: &GapForecast) -> f64 {
        let at_edge = (self.max_gap - f.gap0) / f.gap_slope;
        let at_rest = -f.rate0 / f.rate_slope;
        if at_rest >= at_edge {
            return at_edge;
        }
        // (w0 + A a)^2 / (2 B) + (w0 + A a) T / 2 = s0 - G a: its larger root has w >= 0.
        let (b, lag) = (self.braking, 0.5 * self.ramp_time());
        let (w0, rate, s0, gap) = (f.rate0, f.rate_slope, self.max_gap - f.gap0, f.gap_slope);
        let a2 = rate * rate / (2.0 * b);
        let a1 = w0 * rate / b + rate * lag + gap;
        let a0 = w0 * w0 / (2.0 * b) + w0 * lag - s0;
        larger_root(a2, a1, a0).min(at_edge)
    }

    /// Smallest a with h(a) >= h_min and h'(a) >= -sqrt(2 braking (h(a) - h_min)).
    fn lower_limit(&self, f: &GapForecast) -> f64 {
        // With g = -h and b = -a the lower edge becomes an upper edge of the same form.
        let mirrored = GapForecast { gap0: -f.gap0, rate0: -f.rate0, ..*f };
        let limits = ConstraintLimits { max_gap: -self.min_gap, ..*self };
        -limits.upper_limit(&mirrored)
    }
}

/// Larger real root of a2 x^2 + a1 x + a0 (a2 > 0), numerically stable.
fn larger_root(a2: f64, a1: f64, a0: f64) -> f64 {
    let discriminant = (a1 * a1 - 4.0 * a2 * a0).max(0.0).sqrt();
    if a1 <= 0.0 {
        (-a1 + discriminant) / (2.0 * a2)
    } else {
        2.0 * a0 / (-a1 - discriminant)
    }
}
