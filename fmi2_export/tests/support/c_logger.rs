//! Test support shared by the C-ABI tests of this crate and of fmu_build (included with
//! `#[path]`): the C test logger (tests/test_logger.c, which formats the variadic call and
//! forwards it here) and the records it collects.
#![allow(dead_code)]

use fmi2_export::ffi::{fmi2CallbackFunctions, fmi2CallbackLogger};
use std::ffi::{c_char, c_int, c_void, CStr};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

/// One logger call.
#[derive(Debug, Clone)]
pub struct Record {
    pub instance: String,
    pub status: c_int,
    pub category: String,
    pub format: String,
    pub message: String,
}

type Sink =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, *const c_char);

/// The environment the C test logger forwards to (layout of `env_t` in test_logger.c).
#[repr(C)]
pub struct Env {
    sink: Sink,
    records: *const Mutex<Vec<Record>>,
}

unsafe extern "C" fn sink(
    ctx: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let records = unsafe { &*(ctx as *const Mutex<Vec<Record>>) };
    records.lock().unwrap().push(Record {
        instance: text(instance),
        status,
        category: text(category),
        format: text(format),
        message: text(message),
    });
}

/// Compiles tests/test_logger.c of fmi2_export into `out` with gcc -Wall -Werror.
pub fn compile_test_logger(out: &Path) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../fmi2_export/tests/test_logger.c");
    let status = Command::new("gcc")
        .args(["-std=c11", "-Wall", "-Werror", "-shared", "-fPIC", "-o"])
        .arg(out)
        .arg(&src)
        .status()
        .expect("gcc must be installed");
    assert!(status.success());
    out.to_path_buf()
}

/// Callback functions whose logger collects into `records` (keep both boxes alive as long as
/// the instance).
pub fn callbacks(
    records: &Mutex<Vec<Record>>,
    logger: fmi2CallbackLogger,
) -> (Box<Env>, Box<fmi2CallbackFunctions>) {
    let env = Box::new(Env { sink, records });
    let functions = Box::new(fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: &*env as *const Env as *mut c_void,
    });
    (env, functions)
}
