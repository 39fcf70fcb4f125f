// The part of a fuzz target that does not depend on the model: included (`include!`) by each
// target after its `export_fmi2!` line and its `model_interface()`. It links the exported C
// functions, the C test logger (fuzz/build.rs) and the sequence interpreter of
// `fmu_build/tests/reliability_common/sequence.rs` (with the logger records of
// `fmi2_export/tests/support/c_logger.rs`), and hands every input to that interpreter.

use libfuzzer_sys::fuzz_target;
use std::ffi::CString;
use std::sync::OnceLock;

#[path = "../../fmi2_export/tests/support/c_logger.rs"]
mod c_logger;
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
        // The records of data/ are what fmu_build copies into the FMUs' resources/.
        let resources = CString::new(concat!("file://", env!("CARGO_MANIFEST_DIR"), "/../data")).unwrap();
        let model = sequence::Model::from_interface(&model_interface(), resources);
        Setup { functions, model }
    })
}

fuzz_target!(|data: &[u8]| {
    let s = setup();
    unsafe { sequence::run(&s.functions, test_logger, &s.model, data) };
});
