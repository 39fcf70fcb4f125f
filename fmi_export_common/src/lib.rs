//! What the FMI export layers (`fmi2_export`, `fmi3_export`) do alike on the C side, written
//! once: checking pointers and lengths from the importer, reading and writing C strings,
//! recognising the objects the layer handed out as opaque pointers, keeping unwinding out of
//! C, the FMU-state functions, and the glue around them as macros that each layer expands with
//! its own names, statuses and C types (`instance_entries!`, `state_entries!`,
//! `value_entries!`, `forward_entries!`, `refused_entries!`, `debug_logging_entry!`,
//! `instance_methods!` for the call path, `state_machine!` and `api_table!` for the shape of
//! its tables, `state_host!`, `c_enum!`, `c_type_rendering!`), so that a fix in one standard's
//! call path cannot miss the other. Nothing here names an FMI version; each standard's state
//! machine, function table, statuses and C signatures stay in its layer. Safe, version-free
//! logic belongs in `fmu_model` instead.
#![warn(missing_docs)]

use std::panic::{catch_unwind, AssertUnwindSafe};

pub mod c_types;
pub mod call_path;
pub mod entries;
pub mod live;
pub mod pointers;
pub mod state_copy;
pub mod text;

/// Runs `body` and gives `fallback` if it panics: the last guard of a C entry point, since
/// unwinding into C is undefined behaviour. (Model code has its own guard, which turns a panic
/// into an error the importer hears about.)
pub fn contain_unwind<R>(fallback: R, body: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(body)).unwrap_or(fallback)
}
