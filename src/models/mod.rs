//! The FMU models: each a variable table and an adapter from FMI values to the physics.
//!
//! Safe Rust only; the C ABI is the `fmi2_export` crate's, which any model reuses.

pub mod maglev_bridge;

pub use maglev_bridge::MaglevBridge;
