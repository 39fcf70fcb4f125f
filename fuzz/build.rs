//! Compiles the layer tests' C logger (variadic, so it cannot be written in stable Rust).
fn main() {
    println!("cargo:rerun-if-changed=../fmi2_export/tests/test_logger.c");
    cc::Build::new().file("../fmi2_export/tests/test_logger.c").compile("test_logger");
}
