//! The generated rail profile against the FRA class-6 PSD of section 6.
use maglev_bridge::irregularity::{spectral_density, RailProfile};
use maglev_bridge::Parameters;
use std::f64::consts::PI;

#[test]
fn same_seed_same_profile_other_seed_other_profile() {
    let track = Parameters::mg1().track;
    let a = RailProfile::generate(&track);
    let b = RailProfile::generate(&track);
    let c = RailProfile::generate(&maglev_bridge::parameters::TrackParameters { seed: 2, ..track.clone() });
    let xs: Vec<f64> = (0..500).map(|i| i as f64 * 0.37).collect();
    assert!(xs.iter().all(|&x| a.at(x) == b.at(x)));
    assert!(xs.iter().any(|&x| (a.at(x).0 - c.at(x).0).abs() > 1e-4));
}

#[test]
fn variance_is_the_integral_of_the_psd_over_the_band() {
    let track = Parameters::mg1().track;
    let profile = RailProfile::generate(&track);
    let samples = 1 << 16;
    let period = profile.period();
    let mean_square: f64 =
        (0..samples).map(|i| profile.at(i as f64 * period / samples as f64).0.powi(2)).sum::<f64>()
            / samples as f64;
    // Midpoint rule on a fine grid: independent of the closed-form band power.
    let (low, high) = (2.0 * PI / track.max_wavelength, 2.0 * PI / track.min_wavelength);
    let steps = 400_000;
    let h = (high - low) / steps as f64;
    let integral: f64 = (0..steps).map(|i| spectral_density(&track, low + (i as f64 + 0.5) * h) * h).sum();
    println!("rms {:.5e} m, sqrt(int S) {:.5e} m", mean_square.sqrt(), integral.sqrt());
    assert!((mean_square / integral - 1.0).abs() < 1e-3, "{mean_square} vs {integral}");
}

#[test]
fn periodogram_of_the_whole_profile_is_the_psd() {
    let track = Parameters::mg1().track;
    let profile = RailProfile::generate(&track);
    let period = profile.period();
    let points = 8192;
    let dx = period / points as f64;
    let r: Vec<f64> = (0..points).map(|i| profile.at(i as f64 * dx).0).collect();
    let d_omega = 2.0 * PI / period;
    let (low, high) = (2.0 * PI / track.max_wavelength, 2.0 * PI / track.min_wavelength);
    let (mut worst_in, mut largest_out): (f64, f64) = (0.0, 0.0);
    for j in 1..points / 2 {
        let omega = j as f64 * d_omega;
        let (mut re, mut im) = (0.0, 0.0);
        for (i, v) in r.iter().enumerate() {
            let (s, c) = (2.0 * PI * ((i * j) % points) as f64 / points as f64).sin_cos();
            re += v * c;
            im -= v * s;
        }
        // One-sided estimate 2 |X_j|^2 / (M^2 d_omega).
        let estimate = 2.0 * (re * re + im * im) / (points as f64).powi(2) / d_omega;
        let exact = spectral_density(&track, omega);
        if omega - 0.5 * d_omega >= low && omega + 0.5 * d_omega <= high {
            worst_in = worst_in.max((estimate / exact - 1.0).abs());
        } else if omega + 0.5 * d_omega < low || omega - 0.5 * d_omega > high {
            largest_out = largest_out.max(estimate / exact);
        }
    }
    println!("in band: worst |estimate / S - 1| = {worst_in:.2e}; out of band: largest estimate / S = {largest_out:.2e}");
    // The estimate is S averaged over a line's cell; S bends by < 1 % across any cell here.
    assert!(worst_in < 0.01, "{worst_in}");
    assert!(largest_out < 1e-12, "{largest_out}");
}

#[test]
fn slope_is_the_derivative_of_the_height() {
    let track = Parameters::mg1().track;
    let profile = RailProfile::generate(&track);
    for i in 0..200 {
        let x = 3.1 * i as f64 + 0.123;
        let h = 1e-4;
        let numeric = (profile.at(x + h).0 - profile.at(x - h).0) / (2.0 * h);
        assert!((numeric - profile.at(x).1).abs() < 1e-5 * profile.at(x).1.abs().max(1e-3), "at {x}");
    }
}
