//! The files of an FMI 2.0 FMU and their places in the archive: modelDescription.xml, the
//! shared library under `binaries/<FMI 2.0 platform>/`, and the resources. Writing the archive
//! itself is `fmu_build`'s.

use std::io;
use std::path::Path;

use fmu_model::Interface;

use crate::model_description::model_description_xml;

/// FMI 2.0 binaries folder of the platform this crate is compiled for.
pub fn platform_folder() -> &'static str {
    match (std::env::consts::OS, cfg!(target_pointer_width = "64")) {
        ("windows", true) => "win64",
        ("windows", false) => "win32",
        ("macos", true) => "darwin64",
        ("macos", false) => "darwin32",
        (_, true) => "linux64",
        (_, false) => "linux32",
    }
}

/// File name of the shared library inside the FMU, e.g. `Oscillator.so`.
pub fn library_file_name(model_identifier: &str) -> String {
    format!("{model_identifier}{}", std::env::consts::DLL_SUFFIX)
}

/// The files of an FMU for `iface`: XML, optionally the library (under `binaries/<platform>/`)
/// and a resources folder (under `resources/`).
pub fn fmu_files(
    iface: &Interface,
    library: Option<&Path>,
    resources: Option<&Path>,
) -> io::Result<Vec<(String, Vec<u8>)>> {
    let host = library.map(|path| PlatformLibrary {
        folder: platform_folder(),
        suffix: std::env::consts::DLL_SUFFIX,
        path,
    });
    fmu_files_for_platforms(iface, host.as_slice(), resources)
}

pub use fmu_model::fmu_files::PlatformLibrary;

fmu_model::fmu_files_for_platforms!(
    "The files of an FMI 2.0 FMU for `iface` with a library for each of several platforms."
);
