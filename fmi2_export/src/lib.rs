//! FMI 2.0 Co-Simulation export layer for any [`fmu_model::Model`].
//!
//! A model's `cdylib` crate invokes [`export_fmi2!`] once; that exports every FMI 2.0 function
//! (Co-Simulation implemented, Model Exchange refused with fmi2Error) and nothing else. The
//! layer owns the C side: pointer and range checks, the calling-sequence state machine,
//! causality/variability rules for setters, min/max checks, the GUID check, logging through
//! the importer's logger (always as `"%s"`), panic containment, FMU-state copies and their
//! versioned, checksummed serialization. What it does like the FMI 3.0 layer is written once: the
//! safe parts in `fmu_model` (`call`, `xml`, `state_frame`, `fmu_files`), the C-side parts in
//! `fmi_export_common`. With those and `fmi3_export`, the only crates of the project with `unsafe`.
#![warn(missing_docs)]

#[doc(hidden)]
pub mod entry;
pub mod ffi;
mod fmu_state;
mod instance;
pub mod model_description;
pub mod package;
mod uri;

pub use fmu_model;
pub use model_description::{guid, model_description_xml};

/// Exports all FMI 2.0 functions for the model type given, which implements
/// [`fmu_model::Model`]. Use it once, in the crate root of a `cdylib`:
///
/// ```ignore
/// fmi2_export::export_fmi2!(my_model::Oscillator);
/// ```
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        $crate::__fmi2_functions! { ($crate::__fmi2_define) $model }
    };
}

/// Defines one `#[no_mangle] extern "C"` function per table entry, forwarding to
/// `fmi2_export::entry`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_define {
    (($model:ty) $( $name:ident ( $( $arg:ident : $argty:ty ),* ) -> $ret:ty ; )*) => {
        $(
            #[doc = concat!("FMI 2.0 `", stringify!($name), "`.")]
            #[no_mangle]
            #[allow(non_snake_case, unused_unsafe, clippy::unused_unit, clippy::missing_safety_doc)]
            pub unsafe extern "C" fn $name( $( $arg : $argty ),* ) -> $ret {
                // SAFETY: the caller follows the FMI 2.0 contract for the arguments.
                unsafe { $crate::entry::$name::<$model>( $( $arg ),* ) }
            }
        )*
    };
}
