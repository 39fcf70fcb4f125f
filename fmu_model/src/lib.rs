//! The model API, free of any one FMI version: the [`Model`] trait, the typed variable
//! [`Table`], SI units and the state codec.
//!
//! A model crate implements [`Model`] (equations, a variable table and [`ModelInfo`]); this
//! crate validates the table into an [`Interface`]. Each FMI layer (`fmi2_export`, ...) writes
//! its own model description, GUID or token and C ABI from that interface. The log categories
//! here carry the names both FMI 2.0 and FMI 3.0 recommend (`logEvents`, `logStatusError`, ...).
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod call;
pub mod fmu_files;
mod info;
mod interface;
mod model;
mod state;
pub mod state_frame;
mod table;
pub mod units;
mod variable;
pub mod xml;

pub use info::{Capabilities, DefaultExperiment, ModelInfo};
pub use interface::{check_structured_name, Interface, TableError};
pub use model::{Checkpoint, Experiment, LogCategory, Model, ModelError, Progress, StepError, StepInfo};
pub use state::{decode_state, encode_state};
pub use table::Table;
pub use units::{si, UnitDefinition};
pub use variable::{Causality, Initial, Value, VarType, Variability, Variable};
