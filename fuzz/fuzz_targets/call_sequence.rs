//! libFuzzer target: random FMI 2.0 call sequences through the C ABI of MaglevBridge.
//!
//! The target links the model and the export layer and expands the same one-line export as the
//! FMU's cdylib (`fmus/maglev_bridge/src/lib.rs`), so the fuzzed functions are the FMU's C
//! functions, instrumented for coverage. The bytes are interpreted by the sequence interpreter
//! that the seeded CI test `fmu_build/tests/reliability_random.rs` uses too.
#![no_main]

use libfuzzer_sys::fuzz_target;
use maglev_bridge::models::maglev_bridge::{interface, MaglevBridge, DEFAULT_SLOTS};
use std::ffi::CString;
use std::sync::OnceLock;

fmi2_export::export_fmi2!(MaglevBridge<DEFAULT_SLOTS>);

#[path = "../../fmu_build/tests/reliability_common/sequence.rs"]
mod sequence;

extern "C" {
    fn test_logger(
        env: *mut std::ffi::c_void,
        instance: *const std::ffi::c_char,
        status: fmi2_export::ffi::fmi2Status,
        category: *const std::ffi::c_char,
        format: *const std::ffi::c_char,
        ...
    );
}

macro_rules! linked {
    (() $( $name:ident ( $( $arg:ident : $argty:ty ),* ) -> $ret:ty ; )*) => {
        sequence::Functions { $( $name, )* }
    };
}

struct Setup {
    functions: sequence::Functions,
    model: sequence::Model,
}

fn setup() -> &'static Setup {
    static SETUP: OnceLock<Setup> = OnceLock::new();
    SETUP.get_or_init(|| {
        let functions: sequence::Functions = fmi2_export::__fmi2_functions!((linked));
        let resources = CString::new(concat!("file://", env!("CARGO_MANIFEST_DIR"), "/../data")).unwrap();
        let model = sequence::Model::from_interface(&interface(DEFAULT_SLOTS).unwrap(), resources);
        Setup { functions, model }
    })
}

fuzz_target!(|data: &[u8]| {
    let s = setup();
    unsafe { sequence::run(&s.functions, test_logger, &s.model, data) };
});
