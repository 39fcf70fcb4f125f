//! FMI 3.0 Co-Simulation export layer for any [`fmu_model::Model`], beside `fmi2_export`.
//!
//! A model's `cdylib` crate invokes [`export_fmi3!`] once; that exports all 75 FMI 3.0
//! functions (Co-Simulation implemented; Model Exchange, Scheduled Execution, clocks, event
//! and configuration mode refused with fmi3Error and a message) and nothing else. The layer
//! owns the C side: pointer and range checks, the FMI 3.0 state machine, causality/variability
//! rules for setters, min/max checks, the instantiation token check, logging through the
//! importer's callback, panic containment, FMU-state copies and their versioned, checksummed
//! serialization, and the independent variable `time` FMI 3.0 requires. With `fmi2_export`,
//! the only crates of the project with `unsafe`. What it does like the FMI 2.0 layer is written
//! once, in `fmu_model` (safe) and `fmi_export_common` (C side).
#![warn(missing_docs)]

#[doc(hidden)]
pub mod entry;
pub mod ffi;
mod fmu_state;
mod instance;
pub mod model_description;
pub mod package;

pub use fmu_model;
pub use model_description::{instantiation_token, interface_with_time, model_description_xml};

/// Exports all FMI 3.0 functions for the model type given, which implements
/// [`fmu_model::Model`]. Use it once, in the crate root of a `cdylib`:
///
/// ```ignore
/// fmi3_export::export_fmi3!(my_model::Oscillator);
/// ```
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        $crate::__fmi3_functions! { ($crate::__fmi3_define) $model }
    };
}

/// Defines one `#[no_mangle] extern "C"` function per table entry, forwarding to
/// `fmi3_export::entry`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_define {
    (($model:ty) $( $name:ident ( $( $arg:ident : $argty:ty ),* ) -> $ret:ty ; )*) => {
        $(
            #[doc = concat!("FMI 3.0 `", stringify!($name), "`.")]
            #[no_mangle]
            #[allow(non_snake_case, unused_unsafe, clippy::unused_unit, clippy::missing_safety_doc, clippy::too_many_arguments)]
            pub unsafe extern "C" fn $name( $( $arg : $argty ),* ) -> $ret {
                // SAFETY: the caller follows the FMI 3.0 contract for the arguments.
                unsafe { $crate::entry::$name::<$model>( $( $arg ),* ) }
            }
        )*
    };
}
