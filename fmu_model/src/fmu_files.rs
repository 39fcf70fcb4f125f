//! The files of an FMU and their places in the archive, the same in FMI 2.0 and FMI 3.0:
//! modelDescription.xml at the root, one shared library per platform under
//! `binaries/<platform folder>/`, and the resources under `resources/`. The platform folder
//! names differ by standard; the FMI layers name them.

use std::fs;
use std::io;
use std::path::Path;

/// One platform's build of an FMU's shared library.
#[derive(Clone, Copy, Debug)]
pub struct PlatformLibrary<'a> {
    /// Binaries folder of the platform as the FMU's standard names it, e.g. `win64` (FMI 2.0)
    /// or `x86_64-windows` (FMI 3.0).
    pub folder: &'a str,
    /// Extension of the platform's shared libraries, with its dot, e.g. `.dll`.
    pub suffix: &'a str,
    /// The built library.
    pub path: &'a Path,
}

/// The files of an FMU, each as (path in the archive, content): `model_description` as
/// modelDescription.xml, a library for each platform (each under
/// `binaries/<folder>/<model_identifier><suffix>`, in the given order) and optionally a
/// resources folder, its files in name order so that the archive is reproducible.
pub fn fmu_files(
    model_description: String,
    model_identifier: &str,
    libraries: &[PlatformLibrary],
    resources: Option<&Path>,
) -> io::Result<Vec<(String, Vec<u8>)>> {
    let mut files = vec![("modelDescription.xml".to_string(), model_description.into_bytes())];
    for library in libraries {
        let name = format!("binaries/{}/{model_identifier}{}", library.folder, library.suffix);
        files.push((name, fs::read(library.path)?));
    }
    if let Some(dir) = resources {
        add_dir(&mut files, dir, "resources/")?;
    }
    Ok(files)
}

fn add_dir(files: &mut Vec<(String, Vec<u8>)>, dir: &Path, prefix: &str) -> io::Result<()> {
    let mut entries: Vec<_> = fs::read_dir(dir)?.collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.file_name());
    for e in entries {
        let name = e.file_name().into_string().map_err(|n| {
            io::Error::new(io::ErrorKind::InvalidData, format!("file name {n:?} is not UTF-8"))
        })?;
        let path = format!("{prefix}{name}");
        if e.file_type()?.is_dir() {
            add_dir(files, &e.path(), &format!("{path}/"))?;
        } else {
            files.push((path, fs::read(e.path())?));
        }
    }
    Ok(())
}

/// Defines a layer's `fmu_files_for_platforms(iface, libraries, resources)`: [`fmu_files`]
/// with the modelDescription.xml that the layer's `model_description_xml` (in scope) writes
/// for `iface`. `$doc` says which interface the layer expects.
#[macro_export]
macro_rules! fmu_files_for_platforms {
    ($doc:literal) => {
        #[doc = $doc]
        #[doc = ""]
        #[doc = "Each library goes under `binaries/<folder>/<modelIdentifier><suffix>`, in the given order,"]
        #[doc = "and the resources folder, if any, under `resources/`."]
        pub fn fmu_files_for_platforms(
            iface: &fmu_model::Interface,
            libraries: &[fmu_model::fmu_files::PlatformLibrary],
            resources: Option<&std::path::Path>,
        ) -> std::io::Result<Vec<(String, Vec<u8>)>> {
            let xml = model_description_xml(iface);
            fmu_model::fmu_files::fmu_files(xml, &iface.info().model_identifier, libraries, resources)
        }
    };
}
