//! The FMUs of `fmu_build --platforms all` on the three platforms, each library loaded for real
//! by a small C master (`tests/cross/fmudrive.c`) compiled for its platform: the native Linux
//! x86_64 library, the Windows DLL under wine and the Linux aarch64 library under qemu-user run
//! the same scenario (parameters set, inputs ramped, hundreds of steps) and must write the same
//! bits for every output after every step, for MaglevBridge and GroundMotion. An FMU state
//! serialized on any platform and restored on any other must continue exactly as the
//! uninterrupted native run does. The DLL must import system DLLs only, and no library may
//! import a C math function: the model's come from the `libm` crate.
//!
//! Needs the cross toolchains of `scripts/install-cross.sh`, hence ignored by a plain
//! `cargo test`; `scripts/test.sh` runs it with `--ignored`. Emulators, not real Windows or ARM
//! hardware: see the README's "Platforms".

use fmi_test_harness::FUNCTION_NAMES;
use fmu_build::platform::{cross_target_dir, unnamed_binaries_dir, Platform};
use fmu_model::{Causality, Interface, VarType};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// Steps after which the state is saved, as a fraction of a scenario's steps.
const SAVE_FRACTION: usize = 2;

/// The DLLs the Windows library may import: parts of Windows itself (Windows 10 and later for
/// bcryptprimitives.dll and the synchronization API set), nothing of MinGW's runtime.
const WINDOWS_SYSTEM_DLLS: &[&str] = &[
    "KERNEL32.dll",
    "msvcrt.dll",
    "ntdll.dll",
    "USERENV.dll",
    "WS2_32.dll",
    "bcryptprimitives.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
];

/// C math functions whose results may differ between C libraries; the model must call none.
const C_MATH_FUNCTIONS: &[&str] = &[
    "sin",
    "cos",
    "tan",
    "sincos",
    "asin",
    "acos",
    "atan",
    "atan2",
    "sinh",
    "cosh",
    "tanh",
    "exp",
    "exp2",
    "expm1",
    "log",
    "log2",
    "log10",
    "log1p",
    "pow",
    "cbrt",
    "hypot",
    "fmod",
    "remainder",
    "floor",
    "ceil",
    "round",
    "trunc",
    "rint",
    "nearbyint",
    "fma",
    "sqrt",
    "ldexp",
    "frexp",
    "modf",
    "_hypot",
];

/// One model's scenario: what the master sets, ramps and reads.
struct Scenario {
    identifier: &'static str,
    interface: Interface,
    step: f64,
    steps: usize,
    /// Parameters as master commands, e.g. `real 13 0.1`.
    parameters: Vec<String>,
    /// Real inputs ramped as (value reference, value at 0, rate).
    ramps: Vec<(u32, f64, f64)>,
}

impl Scenario {
    /// A train crossing with irregularity (atan, sin, cos, fmod, floor) and constraints on,
    /// both towers moving.
    fn maglev_bridge() -> Scenario {
        let interface = maglev_models::maglev_bridge::interface(maglev_models::maglev_bridge::DEFAULT_SLOTS)
            .expect("the default table is valid");
        let vr = |name: &str| vr(&interface, name);
        let parameters = vec![
            format!("real {} 0.1", vr("train.entryTime")),
            format!("boolean {} 1", vr("track.irregularity")),
            format!("integer {} 7", vr("track.seed")),
            format!("boolean {} 1", vr("control.constraints")),
        ];
        let ramps = vec![
            (vr("ground.displacementLeft"), 0.0, 0.004),
            (vr("ground.displacementRight"), 0.001, -0.003),
        ];
        Scenario { identifier: "MaglevBridge", interface, step: 0.005, steps: 600, parameters, ramps }
    }

    /// 20 s of the TAP017 record from resources/, scaled, and El Centro's vertical component, the
    /// right tower lagging in both.
    fn ground_motion() -> Scenario {
        let interface = maglev_models::ground_motion::interface(0).expect("the table is valid");
        let vr = |name: &str| vr(&interface, name);
        let parameters = vec![
            format!("integer {} 1", vr("record.number")),
            format!("real {} 1.7", vr("record.scale")),
            format!("integer {} {}", vr("record.verticalNumber"), maglev_models::ground_motion::EL_CENTRO_UP),
            format!("real {} -1.3", vr("record.verticalScale")),
            format!("real {} 0.35", vr("record.timeShift")),
            format!("real {} 310", vr("ground.waveSpeed")),
        ];
        Scenario { identifier: "GroundMotion", interface, step: 0.05, steps: 400, parameters, ramps: vec![] }
    }

    /// The master's scenario file for one run.
    fn text(&self, guid: &str, resources_uri: &str, state: StateFile) -> String {
        let mut text =
            format!("guid {guid}\nresources {resources_uri}\nstep {:?}\nsteps {}\n", self.step, self.steps);
        for parameter in &self.parameters {
            writeln!(text, "{parameter}").unwrap();
        }
        for (vr, start, rate) in &self.ramps {
            writeln!(text, "ramp {vr} {start:?} {rate:?}").unwrap();
        }
        for v in self.interface.variables() {
            if matches!(v.causality, Causality::Output | Causality::CalculatedParameter) {
                let kind = match v.var_type {
                    VarType::Real => "real",
                    VarType::Integer => "integer",
                    VarType::Boolean => "boolean",
                };
                writeln!(text, "output {kind} {}", v.value_reference).unwrap();
            }
        }
        match state {
            StateFile::Save(file) => writeln!(text, "save {} {file}", self.save_step()).unwrap(),
            StateFile::Restore(file) => writeln!(text, "restore {} {file}", self.save_step()).unwrap(),
        }
        text
    }

    fn save_step(&self) -> usize {
        self.steps / SAVE_FRACTION
    }
}

/// What a run does with the FMU state: save it after the middle step, or start from it there.
#[derive(Clone, Copy)]
enum StateFile<'a> {
    Save(&'a str),
    Restore(&'a str),
}

fn vr(interface: &Interface, name: &str) -> u32 {
    interface
        .variables()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// How the test compiles and runs a master on a platform, and reads its binaries.
struct Runner {
    platform: Platform,
    /// The master, compiled for the platform.
    master: PathBuf,
}

impl Runner {
    /// The emulator prefix of the platform's programs (none for the host).
    fn command(&self, wine_prefix: &Path) -> Command {
        match self.platform {
            Platform::Linux64 => Command::new(&self.master),
            Platform::Win64 => {
                let mut command = Command::new("wine");
                command
                    .arg(&self.master)
                    .env("WINEPREFIX", wine_prefix)
                    .env("WINEDEBUG", "-all")
                    // No Mono or Gecko installer dialogs: the master needs neither.
                    .env("WINEDLLOVERRIDES", "mscoree,mshtml=");
                command
            }
            Platform::Aarch64Linux => {
                let mut command = Command::new("qemu-aarch64-static");
                command.arg(&self.master).env("QEMU_LD_PREFIX", "/usr/aarch64-linux-gnu");
                command
            }
        }
    }

    /// The URI of a local folder as the platform's FMU sees it: wine maps `/` to drive Z:.
    fn file_uri(&self, folder: &Path) -> String {
        match self.platform {
            Platform::Win64 => format!("file:///Z:{}", folder.display()),
            _ => format!("file://{}", folder.display()),
        }
    }
}

/// The binutils objdump that reads the platform's binaries.
fn objdump(platform: Platform) -> &'static str {
    match platform {
        Platform::Linux64 => "x86_64-linux-gnu-objdump",
        Platform::Win64 => "x86_64-w64-mingw32-objdump",
        Platform::Aarch64Linux => "aarch64-linux-gnu-objdump",
    }
}

fn run(command: &mut Command, what: &str) -> String {
    let output =
        command.output().unwrap_or_else(|e| panic!("{what}: cannot start: {e} (scripts/install-cross.sh)"));
    assert!(
        output.status.success(),
        "{what} failed ({}):\n{}{}",
        output.status,
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).expect("tool output is UTF-8")
}

/// Builds the FMUs and the platform-less libraries beside them into `out` (incremental: the
/// cross builds share `target/cross` with `scripts/test.sh`'s run of fmu_build).
fn build_fmus(out: &Path) {
    let started = Instant::now();
    let mut command = Command::new(env!("CARGO_BIN_EXE_fmu_build"));
    command.args(["--platforms", "all", "--out"]).arg(out);
    run(&mut command, "fmu_build --platforms all");
    println!("fmu_build --platforms all: {:.1?}", started.elapsed());
}

/// Compiles the master for each platform, and the wine shim for bcryptprimitives.dll beside
/// the Windows one (where the loader looks first for the DLL's dependencies).
fn compile_masters(bin: &Path) -> Vec<Runner> {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let source = manifest.join("tests/cross/fmudrive.c");
    let headers = manifest.join("../fmi2_export/headers");
    let strict = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-pedantic"];
    let runners: Vec<Runner> = Platform::ALL
        .into_iter()
        .map(|platform| {
            let suffix = if platform == Platform::Win64 { ".exe" } else { "" };
            let master = bin.join(format!("fmudrive-{}{suffix}", platform.fmi3_folder()));
            let mut command = Command::new(platform.cross_gcc());
            command.args(strict).arg("-I").arg(&headers).arg("-o").arg(&master).arg(&source);
            if platform != Platform::Win64 {
                command.arg("-ldl");
            }
            run(&mut command, &format!("{} fmudrive.c", platform.cross_gcc()));
            Runner { platform, master }
        })
        .collect();
    let mut shim = Command::new(Platform::Win64.cross_gcc());
    shim.args(strict)
        .args(["-shared", "-o"])
        .arg(bin.join("bcryptprimitives.dll"))
        .arg(manifest.join("tests/cross/bcryptprimitives_shim.c"))
        .arg("-ladvapi32");
    run(&mut shim, "the bcryptprimitives.dll shim");
    runners
}

/// Unpacks `<identifier>.fmu` into `folder` and adds the aarch64 library from beside it; returns
/// the GUID of its modelDescription.xml, checked against the model's table.
fn unpack(out: &Path, scenario: &Scenario, folder: &Path) -> String {
    let file = std::fs::File::open(out.join(format!("{}.fmu", scenario.identifier))).unwrap();
    zip::ZipArchive::new(file).unwrap().extract(folder).unwrap();
    let beside = unnamed_binaries_dir(out, scenario.identifier);
    for platform in Platform::ALL.into_iter().filter(|p| p.fmi2_folder().is_none()) {
        let name = platform.fmu_library_file_name(scenario.identifier);
        let to = folder.join("binaries").join(platform.fmi3_folder());
        std::fs::create_dir_all(&to).unwrap();
        std::fs::copy(beside.join(platform.fmi3_folder()).join(&name), to.join(&name)).unwrap();
    }
    let xml = std::fs::read_to_string(folder.join("modelDescription.xml")).unwrap();
    let guid = xml.split("guid=\"").nth(1).and_then(|rest| rest.split('"').next()).expect("a guid attribute");
    assert_eq!(guid, fmi2_export::guid(&scenario.interface), "{}: the FMU's GUID", scenario.identifier);
    guid.to_string()
}

/// The library of `platform` inside an unpacked FMU, relative to its folder.
fn library(platform: Platform, identifier: &str) -> String {
    let folder = platform.fmi2_folder().unwrap_or(platform.fmi3_folder());
    format!("binaries/{folder}/{}", platform.fmu_library_file_name(identifier))
}

/// Runs the master of `runner` on its platform's library of the unpacked FMU in `folder`; returns
/// the lines it wrote.
fn drive(
    runner: &Runner,
    scenario: &Scenario,
    folder: &Path,
    guid: &str,
    state: StateFile,
    wine: &Path,
) -> Vec<String> {
    let name = runner.platform.fmi3_folder();
    let tag = match state {
        StateFile::Save(_) => format!("{name}-full"),
        StateFile::Restore(file) => format!("{name}-from-{file}"),
    };
    let scenario_file = format!("{tag}.scenario");
    let output_file = format!("{tag}.out");
    let text = scenario.text(guid, &runner.file_uri(&folder.join("resources")), state);
    std::fs::write(folder.join(&scenario_file), text).unwrap();
    let mut command = runner.command(wine);
    command
        .current_dir(folder)
        .arg(library(runner.platform, scenario.identifier))
        .arg(&scenario_file)
        .arg(&output_file);
    run(&mut command, &format!("{} on {name} ({tag})", scenario.identifier));
    let written = std::fs::read_to_string(folder.join(&output_file)).unwrap();
    assert!(!written.contains('\r'), "{tag}: the master writes LF only");
    written.lines().map(str::to_string).collect()
}

/// The step number a master's output line starts with.
fn step_of(line: &str) -> usize {
    line.split(' ').next().and_then(|s| s.parse().ok()).expect("a line starts with its step")
}

/// The first difference between two runs' lines, for the failure message.
fn first_difference(expected: &[String], actual: &[String]) -> String {
    match expected.iter().zip(actual).find(|(e, a)| e != a) {
        Some((e, a)) => format!("expected `{e}`, got `{a}`"),
        None => format!("{} lines against {}", expected.len(), actual.len()),
    }
}

fn check_model(scenario: &Scenario, runners: &[Runner], out: &Path, work: &Path, wine: &Path) {
    let folder = work.join(scenario.identifier);
    let guid = unpack(out, scenario, &folder);
    let state_file = |p: Platform| format!("{}.state", p.fmi3_folder());
    let mut full = Vec::new();
    for runner in runners {
        let saved = state_file(runner.platform);
        full.push(drive(runner, scenario, &folder, &guid, StateFile::Save(&saved), wine));
    }
    let native = &full[0];
    let outputs = native.iter().filter(|line| step_of(line) == 0).count();
    assert_eq!(
        native.len(),
        outputs * (scenario.steps + 1),
        "{}: one line per output and step",
        scenario.identifier
    );
    for (runner, lines) in runners.iter().zip(&full).skip(1) {
        assert!(
            lines == native,
            "{} on {} differs from linux x86_64: {}",
            scenario.identifier,
            runner.platform.fmi3_folder(),
            first_difference(native, lines)
        );
    }
    let continuation: Vec<String> =
        native.iter().filter(|line| step_of(line) > scenario.save_step()).cloned().collect();
    let native_state = std::fs::read(folder.join(state_file(Platform::Linux64))).unwrap();
    for from in runners {
        let saved = state_file(from.platform);
        let same_bytes = std::fs::read(folder.join(&saved)).unwrap() == native_state;
        println!(
            "{}: state saved on {}: {} bytes equal to the native state's: {same_bytes}",
            scenario.identifier,
            from.platform.fmi3_folder(),
            native_state.len()
        );
        for to in runners.iter().filter(|to| to.platform != from.platform) {
            let lines = drive(to, scenario, &folder, &guid, StateFile::Restore(&saved), wine);
            assert!(
                lines == continuation,
                "{}: state of {} restored on {} goes on differently from the native run: {}",
                scenario.identifier,
                from.platform.fmi3_folder(),
                to.platform.fmi3_folder(),
                first_difference(&continuation, &lines)
            );
        }
    }
    println!(
        "{}: {} outputs x {} steps of {} s bit-identical on {}; state round trips across all pairs from step {}",
        scenario.identifier,
        outputs,
        scenario.steps,
        scenario.step,
        runners.iter().map(|r| r.platform.fmi3_folder()).collect::<Vec<_>>().join(", "),
        scenario.save_step()
    );
}

/// Names of the DLLs the PE file imports, and the functions it imports from msvcrt.dll.
fn windows_imports(dll: &Path) -> (Vec<String>, Vec<String>) {
    let dump = run(Command::new(objdump(Platform::Win64)).arg("-p").arg(dll), "objdump -p");
    let (mut dlls, mut msvcrt) = (Vec::new(), Vec::new());
    let mut current = String::new();
    for line in dump.lines() {
        if let Some(name) = line.trim().strip_prefix("DLL Name: ") {
            current = name.to_string();
            dlls.push(current.clone());
        } else if line.trim().is_empty() {
            current.clear();
        } else if current.eq_ignore_ascii_case("msvcrt.dll") {
            // Import lines read "<vma in hex> <hint> <name>"; the table's header line does not.
            let fields: Vec<&str> = line.split_whitespace().collect();
            if let [vma, hint, name] = fields[..] {
                if u64::from_str_radix(vma, 16).is_ok() && hint.parse::<u32>().is_ok() {
                    msvcrt.push(name.to_string());
                }
            }
        }
    }
    (dlls, msvcrt)
}

/// The DLL's exported function names.
fn windows_exports(dll: &Path) -> Vec<String> {
    let dump = run(Command::new(objdump(Platform::Win64)).arg("-p").arg(dll), "objdump -p");
    let table = dump.split("[Ordinal/Name Pointer] Table").nth(1).expect("an export table");
    table
        .lines()
        .skip(1)
        .map_while(|line| line.split(']').nth(1).map(|name| name.trim().to_string()))
        .collect()
}

/// Undefined dynamic symbols of an ELF library (what it imports), without version suffixes.
fn elf_imports(platform: Platform, library: &Path) -> Vec<String> {
    let dump = run(Command::new(objdump(platform)).arg("-T").arg(library), "objdump -T");
    dump.lines()
        .filter(|line| line.contains("*UND*"))
        .filter_map(|line| line.split_whitespace().last())
        .map(|name| name.split('@').next().unwrap_or(name).to_string())
        .collect()
}

fn check_binaries(scenario: &Scenario, work: &Path) {
    let folder = work.join(scenario.identifier);
    let dll = folder.join(library(Platform::Win64, scenario.identifier));
    let (dlls, msvcrt) = windows_imports(&dll);
    println!("{}: {} imports {}", scenario.identifier, dll.display(), dlls.join(", "));
    println!("{}: from msvcrt.dll: {}", scenario.identifier, msvcrt.join(" "));
    assert!(!msvcrt.is_empty(), "the import table was read");
    for name in &dlls {
        assert!(
            WINDOWS_SYSTEM_DLLS.iter().any(|system| system.eq_ignore_ascii_case(name)),
            "{}: imports {name}, which is not a Windows system DLL",
            scenario.identifier
        );
    }
    for function in &msvcrt {
        assert!(
            !C_MATH_FUNCTIONS.contains(&function.as_str()),
            "{}: imports {function} from msvcrt.dll",
            scenario.identifier
        );
    }
    let exports = windows_exports(&dll);
    for function in FUNCTION_NAMES {
        assert!(
            exports.iter().any(|e| e == function),
            "{}: the DLL does not export {function}",
            scenario.identifier
        );
    }
    for platform in [Platform::Linux64, Platform::Aarch64Linux] {
        let imports = elf_imports(platform, &folder.join(library(platform, scenario.identifier)));
        assert!(imports.iter().any(|name| name == "malloc"), "the dynamic symbol table was read");
        for name in &imports {
            assert!(
                !C_MATH_FUNCTIONS.contains(&name.as_str()),
                "{}: {} imports {name}",
                scenario.identifier,
                platform.fmi3_folder()
            );
        }
    }
}

/// The FMI 3.0 FMU of the same fmu_build run: every platform's library inside, under FMI 3.0's
/// folder names; each exports the 75 FMI 3.0 functions, the DLL imports system DLLs only, and
/// no library imports a C math function. (These libraries are not run under wine or qemu here:
/// the C master is an FMI 2.0 master; the FMI 3.0 layer is the same Rust on the same model code.)
fn check_fmi3_binaries(scenario: &Scenario, out: &Path, work: &Path) {
    let folder = work.join(format!("fmi3-{}", scenario.identifier));
    let file = std::fs::File::open(out.join("fmi3").join(format!("{}.fmu", scenario.identifier))).unwrap();
    zip::ZipArchive::new(file).unwrap().extract(&folder).unwrap();
    let path = |platform: Platform| {
        folder
            .join("binaries")
            .join(platform.fmi3_folder())
            .join(platform.fmu_library_file_name(scenario.identifier))
    };
    let dll = path(Platform::Win64);
    let (dlls, msvcrt) = windows_imports(&dll);
    assert!(!msvcrt.is_empty(), "the import table was read");
    for name in &dlls {
        assert!(
            WINDOWS_SYSTEM_DLLS.iter().any(|system| system.eq_ignore_ascii_case(name)),
            "{} (FMI 3.0): imports {name}",
            scenario.identifier
        );
    }
    assert!(!msvcrt.iter().any(|f| C_MATH_FUNCTIONS.contains(&f.as_str())), "{msvcrt:?}");
    let exports = windows_exports(&dll);
    for function in fmi_test_harness::fmi3::FUNCTION_NAMES {
        assert!(
            exports.iter().any(|e| e == function),
            "{} (FMI 3.0): the DLL lacks {function}",
            scenario.identifier
        );
    }
    for platform in [Platform::Linux64, Platform::Aarch64Linux] {
        let imports = elf_imports(platform, &path(platform));
        assert!(imports.iter().any(|name| name == "malloc"), "the dynamic symbol table was read");
        assert!(!imports.iter().any(|name| C_MATH_FUNCTIONS.contains(&name.as_str())), "{imports:?}");
    }
    println!("{} (FMI 3.0): {} binaries checked", scenario.identifier, Platform::ALL.len());
}

#[test]
#[ignore = "needs the cross toolchains of scripts/install-cross.sh; scripts/test.sh runs it"]
fn every_platform_computes_the_same_bits() {
    let started = Instant::now();
    let target = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("tmp lies in the target folder")
        .to_path_buf();
    let work = cross_target_dir(&target).join("test");
    let _ = std::fs::remove_dir_all(&work);
    let (out, bin, wine) = (work.join("fmu"), work.join("bin"), work.join("wineprefix"));
    std::fs::create_dir_all(&bin).unwrap();
    build_fmus(&out);
    let runners = compile_masters(&bin);
    let booted = Instant::now();
    let mut wineboot = Command::new("wine");
    wineboot
        .args(["wineboot", "-i"])
        .env("WINEPREFIX", &wine)
        .env("WINEDEBUG", "-all")
        .env("WINEDLLOVERRIDES", "mscoree,mshtml=");
    run(&mut wineboot, "wineboot");
    println!("wine prefix made in {:.1?}", booted.elapsed());
    for scenario in [Scenario::maglev_bridge(), Scenario::ground_motion()] {
        let checked = Instant::now();
        check_model(&scenario, &runners, &out, &work, &wine);
        check_binaries(&scenario, &work);
        check_fmi3_binaries(&scenario, &out, &work);
        println!("{} checked in {:.1?}", scenario.identifier, checked.elapsed());
    }
    // The wine server of this prefix outlives the runs by a few seconds; end it now.
    let _ = Command::new("wineserver").arg("-k").env("WINEPREFIX", &wine).status();
    println!("cross-platform test: {:.1?}", started.elapsed());
}
