//! The files of an FMI 3.0 FMU and their places in the archive: modelDescription.xml, the
//! shared library under `binaries/<FMI 3.0 platform tuple>/`, and the resources. Writing the
//! archive itself is `fmu_build`'s.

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

fmu_model::fmu_files_for_platforms!(
    "The files of an FMI 3.0 FMU for `iface` (made by `interface_with_time`), a library for each platform."
);
