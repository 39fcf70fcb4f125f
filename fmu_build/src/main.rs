//! Builds the project's FMUs into `target/fmu/`.
//!
//! `cargo run --release -p fmu_build` builds MaglevBridge.fmu with the default 8 vehicle slots.
//! `--help` lists the options (clap): `--slots N` (a build for longer trains, written as
//! MaglevBridge-N.fmu; only the models with slots are built),
//! `--out DIR`, `--model-description` to rewrite the committed
//! `modelDescription/modelDescription.xml` from the variable table, `--bench` to build the
//! benchmark FMUs too (NullOutputs.fmu), and `--platforms all` (or a comma list of platform
//! names, `linux64`/`x86_64-linux`, `win64`/`x86_64-windows`, `aarch64-linux`) to build the
//! libraries of other platforms too; without it only the host's is built.
//!
//! For each model the steps are the same: compile its cdylib crate in release mode for each
//! platform, generate the modelDescription.xml from the model's table, write
//! documentation/index.html from the same table, copy the resources, and zip it all. FMI 2.0
//! names no binaries folder for aarch64 Linux: that library is written beside the FMU, as
//! `<FMU name>.binaries/aarch64-linux/<model identifier>.so` (FMI 3.0's folder name).
//!
//! Each model with an FMI 3.0 cdylib is also packed as an FMI 3.0 FMU, `<out>/fmi3/<name>.fmu`,
//! from the same table (plus the independent variable `time` the FMI 3.0 layer adds), with
//! every platform's library under FMI 3.0's `binaries/<arch>-<os>/`, and `--model-description`
//! also rewrites its committed `modelDescription/fmi3/.../modelDescription.xml`.

mod archive;
mod documentation;

use clap::Parser;
use fmi2_export::model_description_xml;
use fmi2_export::package::{fmu_files_for_platforms, PlatformLibrary};
use fmu_build::platform::{unnamed_binaries_dir, Platform};
use fmu_model::Interface;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// One FMU the project ships.
struct Product {
    /// Model identifier (the .fmu's and the library's base name).
    identifier: &'static str,
    /// Cargo package of its cdylib.
    package: &'static str,
    /// Build-time environment variable that fixes the slot count, if the model has slots.
    slots_variable: Option<&'static str>,
    /// The interface for a slot count.
    interface: fn(usize) -> Result<Interface, fmu_model::TableError>,
    /// Model-specific documentation (HTML body fragment).
    documentation: fn() -> String,
    /// Files copied into resources/ (relative to the workspace root).
    resources: &'static [&'static str],
    /// Built only with `--bench` (FMUs for measuring importers, not for users).
    bench_only: bool,
    /// Where `--model-description` writes its committed modelDescription.xml, if anywhere.
    committed_description: Option<&'static str>,
    /// The FMI 3.0 build, if the model has one.
    fmi3: Option<Fmi3Product>,
}

/// The FMI 3.0 build of a product: same model, same resources, its own cdylib and XML.
struct Fmi3Product {
    /// Cargo package of its FMI 3.0 cdylib.
    package: &'static str,
    /// Where `--model-description` writes its committed FMI 3.0 modelDescription.xml.
    committed_description: &'static str,
}

const PRODUCTS: &[Product] = &[
    Product {
        identifier: "MaglevBridge",
        package: "maglev_bridge_fmu",
        slots_variable: Some("MAGLEV_BRIDGE_SLOTS"),
        interface: maglev_models::maglev_bridge::interface,
        documentation: documentation::maglev_bridge,
        resources: &["data/TAP017-E.AT2", "data/IELC180.AT2", "data/IELC180.DT2", "data/PROVENANCE.md"],
        bench_only: false,
        committed_description: Some("modelDescription/modelDescription.xml"),
        fmi3: Some(Fmi3Product {
            package: "maglev_bridge_fmi3_fmu",
            committed_description: "modelDescription/fmi3/MaglevBridge/modelDescription.xml",
        }),
    },
    Product {
        identifier: "GroundMotion",
        package: "ground_motion_fmu",
        slots_variable: None,
        interface: maglev_models::ground_motion::interface,
        documentation: documentation::ground_motion,
        resources: &[
            "data/TAP017-E.AT2",
            "data/IELC180.AT2",
            "data/IELC180.DT2",
            "data/RSN6_IMPVALL.I_I-ELC180.AT2",
            "data/RSN6_IMPVALL.I_I-ELC-UP.AT2",
            "data/PROVENANCE.md",
        ],
        bench_only: false,
        committed_description: Some("modelDescription/GroundMotion/modelDescription.xml"),
        fmi3: Some(Fmi3Product {
            package: "ground_motion_fmi3_fmu",
            committed_description: "modelDescription/fmi3/GroundMotion/modelDescription.xml",
        }),
    },
    Product {
        identifier: "NullOutputs",
        package: "null_outputs_fmu",
        slots_variable: None,
        interface: null_outputs_fmu::null_interface,
        documentation: documentation::null_outputs,
        resources: &[],
        bench_only: true,
        committed_description: None,
        fmi3: None,
    },
];

/// The command line (clap): `fmu_build --help` prints it.
#[derive(Parser)]
#[command(
    name = "fmu_build",
    version,
    about = "Builds the project's FMUs (FMI 2.0 and FMI 3.0) into target/fmu/",
    long_about = "Builds the project's FMUs (FMI 2.0 and FMI 3.0) into target/fmu/: MaglevBridge.fmu and \
                  GroundMotion.fmu, and their FMI 3.0 builds in target/fmu/fmi3/. Without options, every \
                  model with the host's library only."
)]
struct Cli {
    /// Vehicle slots of MaglevBridge (at least 2): builds only the models with slots, written as
    /// MaglevBridge-N.fmu (MaglevBridge.fmu for the default 8); the other FMUs are left as they are
    #[arg(long, value_name = "N", value_parser = parse_slots)]
    slots: Option<usize>,
    /// Output folder [default: target/fmu in the workspace]
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Also rewrite the committed modelDescription/**/modelDescription.xml from the variable tables
    #[arg(long)]
    model_description: bool,
    /// Also build the benchmark FMUs (NullOutputs.fmu)
    #[arg(long)]
    bench: bool,
    /// Platforms to build the libraries for: `all`, or a comma list of linux64/x86_64-linux,
    /// win64/x86_64-windows, aarch64-linux [default: the host's]
    #[arg(long, value_name = "LIST", value_parser = parse_platforms)]
    platforms: Option<PlatformList>,
}

/// A parsed `--platforms` list (a newtype, so that clap takes it as one value).
#[derive(Clone)]
struct PlatformList(Vec<Platform>);

fn parse_platforms(list: &str) -> Result<PlatformList, String> {
    Platform::parse_list(list).map(PlatformList)
}

fn parse_slots(value: &str) -> Result<usize, String> {
    let slots: usize = value.parse().map_err(|_| format!("{value}: not a number"))?;
    let max = maglev_models::maglev_bridge::MAX_SLOTS;
    if !(2..=max).contains(&slots) {
        return Err(format!("{slots}: must be in [2, {max}]"));
    }
    Ok(slots)
}

/// What one run builds, resolved from the command line.
struct Options {
    slots: usize,
    /// `--slots` was given: only the models with slots are built.
    slots_only: bool,
    out: PathBuf,
    model_description: bool,
    bench: bool,
    platforms: Vec<Platform>,
}

fn options(cli: Cli, root: &Path) -> Result<Options, String> {
    let platforms = match cli.platforms {
        Some(PlatformList(platforms)) => platforms,
        None => {
            vec![Platform::host().ok_or("this host is none of the platforms; name them with --platforms")?]
        }
    };
    Ok(Options {
        slots: cli.slots.unwrap_or(maglev_models::maglev_bridge::DEFAULT_SLOTS),
        slots_only: cli.slots.is_some(),
        out: cli.out.unwrap_or_else(|| root.join("target").join("fmu")),
        model_description: cli.model_description,
        bench: cli.bench,
        platforms,
    })
}

impl Options {
    /// Whether this run builds `product`: `--bench` adds the benchmark FMUs, `--slots` keeps
    /// only the models with slots (so a longer train's build leaves GroundMotion.fmu alone).
    fn builds(&self, product: &Product) -> bool {
        (self.bench || !product.bench_only) && (!self.slots_only || product.slots_variable.is_some())
    }
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("fmu_build lives in the workspace").to_path_buf()
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"))
}

fn build(product: &Product, options: &Options, root: &Path) -> Result<PathBuf, String> {
    let interface = (product.interface)(options.slots).map_err(|e| format!("{}: {e}", product.identifier))?;
    let default_slots = options.slots == maglev_models::maglev_bridge::DEFAULT_SLOTS;
    if let Some(committed) =
        product.committed_description.filter(|_| options.model_description && default_slots)
    {
        let path = root.join(committed);
        std::fs::create_dir_all(path.parent().unwrap()).map_err(|e| e.to_string())?;
        std::fs::write(&path, model_description_xml(&interface)).map_err(|e| e.to_string())?;
        println!("wrote {}", path.display());
    }
    let libraries: Vec<(Platform, PathBuf)> = options
        .platforms
        .iter()
        .map(|&platform| Ok((platform, compile(product, product.package, platform, options, root)?)))
        .collect::<Result<_, String>>()?;
    let stem = if default_slots || product.slots_variable.is_none() {
        product.identifier.to_string()
    } else {
        format!("{}-{}", product.identifier, options.slots)
    };
    let beside = unnamed_binaries_dir(&options.out, &stem);
    let _ = std::fs::remove_dir_all(&beside);
    for (platform, library) in libraries.iter().filter(|(p, _)| p.fmi2_folder().is_none()) {
        let folder = beside.join(platform.fmi3_folder());
        std::fs::create_dir_all(&folder).map_err(|e| e.to_string())?;
        let path = folder.join(platform.fmu_library_file_name(product.identifier));
        std::fs::copy(library, &path).map_err(|e| format!("{}: {e}", path.display()))?;
        println!(
            "{}: FMI 2.0 names no binaries folder for this platform; wrote {}",
            platform.fmi3_folder(),
            path.display()
        );
    }
    let staging = stage_resources(product, &options.out, root)?;
    let packed: Vec<PlatformLibrary> = libraries
        .iter()
        .filter_map(|(platform, path)| {
            let folder = platform.fmi2_folder()?;
            Some(PlatformLibrary { folder, suffix: platform.library_suffix(), path })
        })
        .collect();
    let mut files =
        fmu_files_for_platforms(&interface, &packed, Some(&staging)).map_err(|e| e.to_string())?;
    let html = documentation::page(&interface, &(product.documentation)());
    files.push(("documentation/index.html".into(), html.into_bytes()));
    let _ = std::fs::remove_dir_all(&staging);
    let path = options.out.join(format!("{stem}.fmu"));
    archive::write_fmu(&path, &files).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// Copies the product's resources into a staging folder (removed by the caller after packing).
fn stage_resources(product: &Product, out: &Path, root: &Path) -> Result<PathBuf, String> {
    let staging = out.join(format!("{}.resources", product.identifier));
    let _ = std::fs::remove_dir_all(&staging);
    std::fs::create_dir_all(&staging).map_err(|e| e.to_string())?;
    for file in product.resources {
        let source = root.join(file);
        let name = source.file_name().unwrap();
        std::fs::copy(&source, staging.join(name)).map_err(|e| format!("{}: {e}", source.display()))?;
    }
    Ok(staging)
}

/// Builds the FMI 3.0 FMU of `product`, `<out>/fmi3/<stem>.fmu`: every platform's library
/// under FMI 3.0's `binaries/<arch>-<os>/` (FMI 3.0 names all of them), same resources.
fn build_fmi3(
    product: &Product,
    fmi3: &Fmi3Product,
    options: &Options,
    root: &Path,
) -> Result<PathBuf, String> {
    let model = (product.interface)(options.slots).map_err(|e| format!("{}: {e}", product.identifier))?;
    let interface =
        fmi3_export::interface_with_time(&model).map_err(|e| format!("{}: {e}", product.identifier))?;
    let default_slots = options.slots == maglev_models::maglev_bridge::DEFAULT_SLOTS;
    if options.model_description && default_slots {
        let path = root.join(fmi3.committed_description);
        std::fs::create_dir_all(path.parent().unwrap()).map_err(|e| e.to_string())?;
        std::fs::write(&path, fmi3_export::model_description_xml(&interface)).map_err(|e| e.to_string())?;
        println!("wrote {}", path.display());
    }
    let libraries: Vec<(Platform, PathBuf)> = options
        .platforms
        .iter()
        .map(|&platform| Ok((platform, compile(product, fmi3.package, platform, options, root)?)))
        .collect::<Result<_, String>>()?;
    let stem = if default_slots || product.slots_variable.is_none() {
        product.identifier.to_string()
    } else {
        format!("{}-{}", product.identifier, options.slots)
    };
    let out = options.out.join("fmi3");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let staging = stage_resources(product, &out, root)?;
    let packed: Vec<fmi3_export::package::PlatformLibrary> = libraries
        .iter()
        .map(|(platform, path)| fmi3_export::package::PlatformLibrary {
            folder: platform.fmi3_folder(),
            suffix: platform.library_suffix(),
            path,
        })
        .collect();
    let mut files = fmi3_export::package::fmu_files_for_platforms(&interface, &packed, Some(&staging))
        .map_err(|e| e.to_string())?;
    let html = documentation::page_fmi3(&interface, &(product.documentation)());
    files.push(("documentation/index.html".into(), html.into_bytes()));
    let _ = std::fs::remove_dir_all(&staging);
    let path = out.join(format!("{stem}.fmu"));
    archive::write_fmu(&path, &files).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// Compiles the cdylib of `product` for `platform` and returns the library's path.
fn compile(
    product: &Product,
    package: &str,
    platform: Platform,
    options: &Options,
    root: &Path,
) -> Result<PathBuf, String> {
    let target_dir = target_dir(root);
    let mut command = platform.cargo_build(package, root, &target_dir);
    if let Some(variable) = product.slots_variable {
        command.env(variable, options.slots.to_string());
    }
    let started = Instant::now();
    let status = command.status().map_err(|e| {
        let program = command.get_program().to_string_lossy().into_owned();
        format!("cannot run {program}: {e} (cross builds need scripts/install-cross.sh)")
    })?;
    if !status.success() {
        return Err(format!("cargo build -p {package} for {} failed", platform.rust_target()));
    }
    if Some(platform) != Platform::host() {
        println!("built {package} for {} in {:.0?}", platform.rust_target(), started.elapsed());
    }
    Ok(platform.release_dir(&target_dir).join(platform.cargo_library_file_name(package)))
}

fn main() -> ExitCode {
    let root = workspace_root();
    let options = match options(Cli::parse(), &root) {
        Ok(options) => options,
        Err(message) => {
            eprintln!("fmu_build: {message}");
            return ExitCode::from(2);
        }
    };
    for product in PRODUCTS.iter().filter(|p| options.builds(p)) {
        let fmi3 = product.fmi3.as_ref().map(|fmi3| build_fmi3(product, fmi3, &options, &root));
        for result in std::iter::once(build(product, &options, &root)).chain(fmi3) {
            match result {
                Ok(path) => println!("wrote {}", path.display()),
                Err(message) => {
                    eprintln!("fmu_build: {message}");
                    return ExitCode::FAILURE;
                }
            }
        }
    }
    ExitCode::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::error::ErrorKind;

    fn parsed(args: &[&str]) -> Result<Options, clap::Error> {
        let cli = Cli::try_parse_from(std::iter::once("fmu_build").chain(args.iter().copied()))?;
        Ok(options(cli, Path::new("/workspace")).expect("the host is a known platform"))
    }

    #[test]
    fn help_and_a_wrong_option_show_the_usage() {
        let help = parsed(&["--help"]).err().expect("--help stops with the help text");
        assert_eq!(help.kind(), ErrorKind::DisplayHelp);
        assert!(help.to_string().contains("Usage: fmu_build [OPTIONS]"));
        assert!(help.to_string().contains("--platforms <LIST>"));
        let wrong = parsed(&["--bogus"]).err().expect("an unknown option is refused");
        assert_eq!((wrong.kind(), wrong.exit_code()), (ErrorKind::UnknownArgument, 2));
        let text = wrong.render().to_string();
        assert!(text.contains("'--bogus'") && text.contains("Usage: fmu_build [OPTIONS]"), "{text}");
        let typo = parsed(&["--slot", "16"]).err().expect("a misspelt option is refused");
        assert!(typo.render().to_string().contains("a similar argument exists: '--slots'"));
        let small = parsed(&["--slots", "1"]).err().expect("one slot is too few");
        assert_eq!(small.kind(), ErrorKind::ValueValidation);
    }

    #[test]
    fn a_slots_build_writes_only_the_models_with_slots() {
        let products =
            |o: &Options| PRODUCTS.iter().filter(|p| o.builds(p)).map(|p| p.identifier).collect::<Vec<_>>();
        let default = parsed(&[]).unwrap();
        assert_eq!(products(&default), ["MaglevBridge", "GroundMotion"]);
        assert_eq!(default.out, Path::new("/workspace/target/fmu"));
        let slots = parsed(&["--slots", "16"]).unwrap();
        assert_eq!((products(&slots), slots.slots), (vec!["MaglevBridge"], 16));
        let bench = parsed(&["--bench", "--platforms", "linux64,aarch64-linux", "--out", "x"]).unwrap();
        assert_eq!(products(&bench), ["MaglevBridge", "GroundMotion", "NullOutputs"]);
        assert_eq!(bench.platforms.len(), 2);
        assert_eq!(bench.out, Path::new("x"));
    }
}
