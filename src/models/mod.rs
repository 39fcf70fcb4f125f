//! The FMU models: each a variable table and an adapter from FMI values to the physics.
//!
//! Safe Rust only; the C ABI is the `fmi2_export` crate's, which any model reuses.

pub mod ground_motion;
pub mod maglev_bridge;

pub use ground_motion::GroundMotion;
pub use maglev_bridge::MaglevBridge;
