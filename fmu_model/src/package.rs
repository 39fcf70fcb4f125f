//! Packs an `.fmu` archive: modelDescription.xml, the shared library and resources, written
//! as an uncompressed (stored) ZIP with fixed timestamps so equal inputs give equal bytes.

use std::fs;
use std::io;
use std::path::Path;

use crate::interface::Interface;
use crate::model::Model;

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

/// The files of an FMU for `iface`: XML, optionally the library (under `binaries/<platform>/`)
/// and a resources folder (under `resources/`).
pub fn fmu_files(
    iface: &Interface,
    library: Option<&Path>,
    resources: Option<&Path>,
) -> io::Result<Vec<(String, Vec<u8>)>> {
    let mut files = vec![("modelDescription.xml".to_string(), iface.model_description_xml().into_bytes())];
    if let Some(lib) = library {
        let name = library_file_name(&iface.info().model_identifier);
        files.push((format!("binaries/{}/{name}", platform_folder()), fs::read(lib)?));
    }
    if let Some(dir) = resources {
        add_dir(&mut files, dir, "resources/")?;
    }
    Ok(files)
}

/// Writes the `.fmu` of model `M` to `out`.
pub fn write_fmu<M: Model>(library: Option<&Path>, resources: Option<&Path>, out: &Path) -> io::Result<()> {
    let iface = Interface::of::<M>().map_err(io::Error::other)?;
    write_zip(out, &fmu_files(&iface, library, resources)?)
}

fn crc32(data: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in data {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = (crc >> 1) ^ (0xEDB8_8320 & (!(crc & 1)).wrapping_add(1));
        }
    }
    !crc
}

/// Writes `files` (path, bytes) as a stored ZIP archive; paths use `/`.
pub fn write_zip(out: &Path, files: &[(String, Vec<u8>)]) -> io::Result<()> {
    let too_big = || io::Error::new(io::ErrorKind::InvalidInput, "archive exceeds 4 GiB (no ZIP64)");
    let u32_of = |n: usize| u32::try_from(n).map_err(|_| too_big());
    let mut zip = Vec::new();
    let mut central = Vec::new();
    for (name, data) in files {
        if name.contains('\\') || name.starts_with('/') {
            return Err(io::Error::new(io::ErrorKind::InvalidInput, format!("bad archive path {name}")));
        }
        let offset = u32_of(zip.len())?;
        let (crc, size) = (crc32(data), u32_of(data.len())?);
        let name_len = u16::try_from(name.len()).map_err(|_| too_big())?;
        // Shared part of the local and the central header: version needed 2.0, UTF-8 names,
        // method stored, time 00:00, date 1980-01-01.
        let mut common = Vec::with_capacity(26);
        for v in [20u16, 0x0800, 0, 0, 0x0021] {
            common.extend_from_slice(&v.to_le_bytes());
        }
        for v in [crc, size, size] {
            common.extend_from_slice(&v.to_le_bytes());
        }
        common.extend_from_slice(&name_len.to_le_bytes());
        common.extend_from_slice(&0u16.to_le_bytes()); // extra length

        zip.extend_from_slice(&0x0403_4b50u32.to_le_bytes());
        zip.extend_from_slice(&common);
        zip.extend_from_slice(name.as_bytes());
        zip.extend_from_slice(data);

        central.extend_from_slice(&0x0201_4b50u32.to_le_bytes());
        central.extend_from_slice(&0x031Eu16.to_le_bytes()); // made by: Unix, spec 3.0
        central.extend_from_slice(&common);
        for v in [0u16, 0, 0] {
            central.extend_from_slice(&v.to_le_bytes()); // comment, disk, internal attributes
        }
        central.extend_from_slice(&(0o100_644u32 << 16).to_le_bytes()); // -rw-r--r--
        central.extend_from_slice(&offset.to_le_bytes());
        central.extend_from_slice(name.as_bytes());
    }
    let count = u16::try_from(files.len()).map_err(|_| too_big())?;
    let (cd_offset, cd_size) = (u32_of(zip.len())?, u32_of(central.len())?);
    zip.extend_from_slice(&central);
    zip.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
    for v in [0u16, 0, count, count] {
        zip.extend_from_slice(&v.to_le_bytes());
    }
    zip.extend_from_slice(&cd_size.to_le_bytes());
    zip.extend_from_slice(&cd_offset.to_le_bytes());
    zip.extend_from_slice(&0u16.to_le_bytes());
    fs::write(out, zip)
}

#[cfg(test)]
mod tests {
    #[test]
    fn crc32_matches_the_standard_check_value() {
        assert_eq!(super::crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(super::crc32(b""), 0);
    }
}
