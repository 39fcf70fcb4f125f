//! The files of an FMI 3.0 FMU and their places in the archive: modelDescription.xml, the
//! shared library under `binaries/<FMI 3.0 platform tuple>/`, and the resources. Writing the
//! archive itself is `fmu_build`'s.

use std::io;
use std::path::Path;

use fmu_model::Interface;

use crate::model_description::model_description_xml;

pub use fmu_model::fmu_files::PlatformLibrary;

/// FMI 3.0 binaries folder of the platform this crate is compiled for (`<arch>-<os>`).
pub fn platform_folder() -> String {
    let os = match std::env::consts::OS {
        "macos" => "darwin",
        os => os,
    };
    format!("{}-{os}", std::env::consts::ARCH)
}

/// The files of an FMI 3.0 FMU for `iface` (an interface made by
/// [`crate::interface_with_time`]) with a library for each platform (each under
/// `binaries/<folder>/<modelIdentifier><suffix>`, in the given order) and optionally a
/// resources folder.
pub fn fmu_files_for_platforms(
    iface: &Interface,
    libraries: &[PlatformLibrary],
    resources: Option<&Path>,
) -> io::Result<Vec<(String, Vec<u8>)>> {
    let xml = model_description_xml(iface);
    fmu_model::fmu_files::fmu_files(xml, &iface.info().model_identifier, libraries, resources)
}
