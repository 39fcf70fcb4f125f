//! # maglev_bridge
//!
//! The coupled model of Yau's "Interaction response of maglev masses moving on a suspended
//! beam shaken by horizontal ground motion" as a plain, safe Rust library: a suspended beam
//! by the linearised deflection theory in Galerkin sine modes, a train of EDS maglev masses
//! with on-board hybrid LQR+PID control and a constraint rule base, guide-rail irregularity,
//! and ground motion at the two towers with wave passage, horizontal (the paper's) and vertical
//! (this project's), advanced by Newmark's method with the incremental-iterative procedure.
//!
//! Where the paper is ambiguous the library follows `docs/INTERPRETATION.md` (the project's
//! decisions); each module's documentation says which decision it implements, and the README's
//! equation index names the item that implements each equation of the paper.
//!
//! sin, cos, atan and pow (and floor, ceil and fmod, which would also be calls into the
//! platform's C library) come from the pure-Rust `libm` crate, so that the model computes the
//! same bits on every platform; `sqrt` and `powi(2)` stay, being exact operations everywhere.
//!
//! ```
//! use maglev_bridge::{Parameters, Simulation, LinearInput};
//! let mut sim = Simulation::new(Parameters::mg1()).unwrap();
//! let still = LinearInput::default();
//! sim.advance(0.1, still, still).unwrap();
//! assert!((sim.time() - 0.1).abs() < 1e-12);
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod beam;
pub mod cable;
pub mod control;
mod dot_product;
pub mod filters;
pub mod ground_motion;
pub mod irregularity;
mod matrix_exponential;
pub mod newmark;
pub mod parameter_ranges;
pub mod parameters;
pub mod preview;
pub mod simulation;
pub mod splitmix64;
pub mod time_grid;
pub mod vehicle;

pub use beam::{ModeType, NaturalMode, SuspendedBeam};
pub use control::{lqr_gains, Rule};
pub use ground_motion::{LinearInput, TowerMotion};
pub use parameters::{LoadModel, ParameterError, Parameters};
pub use simulation::{CrossingMaxima, MassOutput, Simulation, Snapshot, SolverError, StepReport, STATIONS};
pub use time_grid::MAX_STEPS_PER_CALL;
