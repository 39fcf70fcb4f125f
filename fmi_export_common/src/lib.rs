//! What the FMI export layers (`fmi2_export`, `fmi3_export`) do alike on the C side, written
//! once: checking pointers and lengths from the importer, reading and writing C strings,
//! recognising the objects the layer handed out as opaque pointers, and keeping unwinding out
//! of C. Nothing here names an FMI version; the statuses, state machines and C types of each
//! standard stay in its layer. Safe, version-free logic belongs in `fmu_model` instead.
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
