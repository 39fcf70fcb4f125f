//! The vehicle slot count is fixed per build: fmu_build sets MAGLEV_BRIDGE_SLOTS.
fn main() {
    println!("cargo:rerun-if-env-changed=MAGLEV_BRIDGE_SLOTS");
}
