//! Dev-only test support for FMUs built with `fmi2_export`, shared by the layer's own tests,
//! fmu_build's reliability tests and the fuzz crate: the FMI 2.0 functions of an FMU (loaded
//! with libloading, or linked in) generated from the layer's one signature table, the C test
//! logger and the records it collects, an instance wrapper, a by-name variable table, the
//! random call-sequence interpreter and small helpers. Nothing here knows a particular model.
//!
//! The FMI 3.0 counterparts (functions from fmi3_export's table, loader, logger, instance) are
//! in [`fmi3`].
//!
//! Used only as a dev-dependency; it depends on nothing but `fmi2_export`, `fmi3_export`, `libloading`, `zip`
//! (packing an `.fmu` for fmpy) and, to compile the C logger, `cc`. See README.md.
#![warn(missing_docs)]

mod archive;
mod cdylib;
mod empty_model;
pub mod fmi3;
mod functions;
mod instance;
mod library;
mod logger;
pub mod sequence;
mod state_bytes;
mod variables;

use std::ffi::CString;
use std::path::Path;

pub use archive::write_fmu;
pub use cdylib::{build_cdylib, BuildError};
pub use empty_model::EmptyModel;
pub use fmi2_export;
pub use fmi3_export;
pub use functions::{Functions, FUNCTION_NAMES};
pub use instance::{Instance, Instantiated};
pub use library::{FmuLibrary, LoadError};
pub use logger::{Log, Record};
pub use state_bytes::{assert_forgeries_refused, fix_checksum, layer_fields_at, Forgery};
pub use variables::VariableTable;

/// `file:` URI of a local folder, as fmi2Instantiate takes its resource location.
pub fn file_uri(folder: &Path) -> CString {
    CString::new(format!("file://{}", folder.display())).expect("a path has no NUL byte")
}

/// Resident set size of this process in bytes (second field of /proc/self/statm).
pub fn resident_set_bytes() -> u64 {
    let text = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm is readable");
    let pages: u64 =
        text.split_whitespace().nth(1).and_then(|p| p.parse().ok()).expect("statm has a resident field");
    pages * 4096
}
