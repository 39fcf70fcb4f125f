//! Table 1 and 2 of the paper from the library: frequencies, mode types, resonant speeds.
use maglev_bridge::{Parameters, SuspendedBeam};

fn main() {
    let p = Parameters::mg1();
    let modes = SuspendedBeam::new(&p.bridge).natural_modes();
    let d = p.train.intra_car_spacing + p.train.inter_car_spacing;
    println!("mode | frequency (Hz) | type | v = f d (km/h)");
    for (i, m) in modes.iter().take(6).enumerate() {
        println!("{:4} | {:14.4} | {:?} | {:.1}", i + 1, m.frequency, m.mode_type, m.frequency * d * 3.6);
    }
    println!("paper: f1 = 2.42 Hz, f2 = 2.72 Hz; 218 and 245 km/h");
    assert!((modes[0].frequency / 2.42 - 1.0).abs() < 0.005);
    assert!((modes[1].frequency / 2.72 - 1.0).abs() < 0.005);
}
