//! The C prototypes cbindgen generates from the MaglevBridge cdylib (its `export_fmi2!` expanded)
//! compiled after the official `fmi2Functions.h` with `gcc -Wall -Wextra -Werror`: each
//! exported function redeclares the standard's prototype with the standard's type names, so a
//! parameter of another type, a missing `const`, or another count or order is a compile error.
//! (`fmi2_export/tests/abi_header.rs` checks the same functions at the level of C types and
//! struct layouts.)

use std::path::{Path, PathBuf};
use std::process::Command;

fn generate_prototypes() -> String {
    // cbindgen expands macros with `cargo rustc -- -Zunpretty=expanded`, a nightly flag: the
    // stable toolchain allows it with RUSTC_BOOTSTRAP (this test is the only one in its binary).
    std::env::set_var("RUSTC_BOOTSTRAP", "1");
    let mut config = cbindgen::Config {
        language: cbindgen::Language::C,
        style: cbindgen::Style::Type,
        usize_is_size_t: true,
        ..Default::default()
    };
    config.parse.parse_deps = true;
    config.parse.include = Some(vec!["fmi2_export".into()]);
    config.parse.expand.crates = vec!["maglev_bridge_fmu".into()];
    // The types come from the official header: only the functions are redeclared.
    config.export.item_types = vec![cbindgen::ItemType::Functions];
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fmus/maglev_bridge");
    let bindings = cbindgen::Builder::new()
        .with_crate(crate_dir)
        .with_config(config)
        .generate()
        .expect("cbindgen parses the expanded cdylib");
    let mut header = Vec::new();
    bindings.write(&mut header);
    String::from_utf8(header).unwrap()
}

#[test]
fn cbindgen_prototypes_compile_against_fmi2_functions_h() {
    let prototypes = generate_prototypes();
    let declared: Vec<&str> = prototypes
        .lines()
        .filter_map(|l| l.split_once('(').map(|(head, _)| head))
        .filter_map(|head| head.split_whitespace().last())
        .filter(|name| name.starts_with("fmi2"))
        .collect();
    assert_eq!(declared.len(), 44, "the 44 FMI 2.0 functions, and only those: {declared:?}");
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("c_header");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("MaglevBridge.h"), &prototypes).unwrap();
    std::fs::write(dir.join("check.c"), "#include \"fmi2Functions.h\"\n#include \"MaglevBridge.h\"\n")
        .unwrap();
    let official = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fmi2_export/headers");
    let out = Command::new("gcc")
        .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-fsyntax-only", "-I"])
        .arg(&official)
        .arg("-I")
        .arg(&dir)
        .arg(dir.join("check.c"))
        .output()
        .expect("gcc must be installed");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "cbindgen's prototypes differ from fmi2Functions.h:\n{stderr}\n{prototypes}"
    );
    assert!(prototypes.contains("fmi2Status fmi2DoStep(fmi2Component c,"), "{prototypes}");
}
