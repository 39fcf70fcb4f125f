//! The towers' motion ahead as the predictive layer forecasts it from the inputs given so far
//! (`TowerMotion`): the left tower extrapolated to second order from its last input pieces, its
//! acceleration fading; the right one, with wave passage, the left one's known past for the
//! first L / c of the horizon.

use super::tuning::ACCELERATION_MEMORY;
use crate::beam::SupportMotion;
use crate::ground_motion::TowerMotion;

/// The left tower's displacement `ahead` seconds after t extrapolated to second order from what
/// the inputs have given up to t (m): d + d' e + d'' T (e - T (1 - e^(-e / T))) from the start
/// of the current piece (e the time since), the acceleration d'' (the change of rate between
/// the last two pieces) fading in T = `ACCELERATION_MEMORY` (d'' e^2 / 2 while e << T). A held
/// input (rate 0) has its rate and d'' from the differences of its last three values, so that a
/// forecast does not depend on how the importer feeds the input. Without a lag there is no
/// history and the extrapolation is the current piece.
pub fn left_extrapolated(ground: &TowerMotion, t: f64, ahead: f64) -> f64 {
    left_extrapolated_motion(ground, t, ahead).0
}

/// [`left_extrapolated`] and its rate (m, m/s).
fn left_extrapolated_motion(ground: &TowerMotion, t: f64, ahead: f64) -> (f64, f64) {
    let piece = ground.piece();
    let (start, left) = (piece.start, piece.left);
    let elapsed = t + ahead - start;
    let (rate, acceleration) = match (ground.earlier_left(1), ground.earlier_left(2), left.rate) {
        (Some((previous_start, previous)), _, rate) if rate != 0.0 && start > previous_start => {
            (rate, (rate - previous.rate) / (start - previous_start))
        }
        (Some((previous_start, previous)), Some((before_start, before)), _) if start > previous_start => {
            let recent = start - previous_start;
            let slope = (left.value - previous.value) / recent;
            if previous_start > before_start {
                let older = previous_start - before_start;
                let earlier_slope = (previous.value - before.value) / older;
                let acceleration = (slope - earlier_slope) / (0.5 * (recent + older));
                (slope + 0.5 * recent * acceleration, acceleration)
            } else {
                (slope, 0.0)
            }
        }
        (_, _, rate) => (rate, 0.0),
    };
    let memory = ACCELERATION_MEMORY;
    let fading = 1.0 - libm::exp(-elapsed / memory);
    let faded = memory * (elapsed - memory * fading);
    (left.value + rate * elapsed + acceleration * faded, rate + acceleration * memory * fading)
}

/// The tower separation `ahead` seconds after t as far as it is known at t (m): the right
/// tower's lagged past exactly, the left tower (and the right beyond the lag) extrapolated as
/// [`left_extrapolated`].
pub fn separation_forecast(ground: &TowerMotion, t: f64, ahead: f64) -> f64 {
    let right = match ground.lag() {
        Some(lag) if ahead <= lag => ground.right_at(t + ahead),
        Some(lag) => left_extrapolated(ground, t, ahead - lag),
        None => ground.right_at(t + ahead),
    };
    right - left_extrapolated(ground, t, ahead)
}

/// The towers' vertical motion `ahead` seconds after t as far as it is known at t, as
/// [`separation_forecast`] knows the horizontal: the right tower's lagged past exactly, the
/// left one (and the right beyond the lag) extrapolated.
pub fn vertical_forecast(vertical: &TowerMotion, t: f64, ahead: f64) -> SupportMotion {
    let right = match vertical.lag() {
        Some(lag) if ahead <= lag => vertical.motion_at(t + ahead).1,
        Some(lag) => left_extrapolated_motion(vertical, t, ahead - lag),
        None => vertical.motion_at(t + ahead).1,
    };
    SupportMotion { left: left_extrapolated_motion(vertical, t, ahead), right }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ground_motion::LinearInput;

    /// A ramp is extrapolated exactly; a constant acceleration as a parabola over short leads,
    /// and with its part fading at longer ones: at a lead of T, e^-1 T^2 d'' against T^2 d'' / 2.
    #[test]
    fn the_extrapolation_keeps_the_rate_and_lets_the_acceleration_fade() {
        let (h, memory) = (0.005, ACCELERATION_MEMORY);
        let mut ramp = TowerMotion::new(Some(0.08), 0.0);
        let mut parabola = TowerMotion::new(Some(0.08), 0.0);
        let d = |t: f64| 0.5 * 2.0 * t * t;
        for k in 0..100u64 {
            let t = k as f64 * h;
            ramp.set_inputs(t, LinearInput { value: 0.3 * t, rate: 0.3 }, LinearInput::default());
            let rate = (d(t + h) - d(t)) / h;
            parabola.set_inputs(t, LinearInput { value: d(t), rate }, LinearInput::default());
        }
        let t = 99.0 * h;
        for ahead in [0.0, 0.1, 0.4] {
            assert!((left_extrapolated(&ramp, t, ahead) - 0.3 * (t + ahead)).abs() < 1e-14);
        }
        // The pieces' rates are the chords' (2 t + h): the parabola of the pieces, d + d' e + e^2.
        let along = |e: f64| d(t) + (2.0 * t + h) * e;
        let short = left_extrapolated(&parabola, t, 0.001) - along(0.001);
        assert!((short - 0.001f64 * 0.001).abs() < 1e-3 * 0.001 * 0.001, "{short}");
        let long = left_extrapolated(&parabola, t, memory) - along(memory);
        assert!((long - 2.0 * memory * memory * libm::exp(-1.0)).abs() < 1e-12, "{long}");
    }
}
