//! Shared support of the `reliability_*` tests for MaglevBridge: builds MaglevBridge.fmu and
//! GroundMotion.fmu with `fmu_build` (so the tested library is never stale), unpacks them and
//! drives their shared libraries through the C ABI with the FMI test harness
//! (`fmi_test_harness`: the loader, the C test logger, the instance wrapper); what is here is
//! what knows MaglevBridge (its variables by name, its scenarios).
#![allow(dead_code)]

pub use fmi2_export::ffi::*;
use fmi_test_harness::{file_uri, FmuLibrary, Instance, Instantiated, VariableTable};
// Each test binary uses some of these.
#[allow(unused_imports)]
pub use fmi_test_harness::{fix_checksum, resident_set_bytes, FUNCTION_NAMES};
use maglev_models::maglev_bridge::{interface, DEFAULT_SLOTS};
use std::ffi::CStr;
use std::ops::Deref;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

#[allow(unused_imports)]
pub use fmu_model::{Causality, VarType, Variability, Variable};

// ---------------------------------------------------------------------------------------------
// Building and loading

/// Builds the FMU once per test process into a folder of its own and unpacks it; returns the
/// unpacked folder (binaries/linux64/MaglevBridge.so, resources/, modelDescription.xml).
pub fn unpacked() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let base = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("reliability");
        // One folder per test binary: test binaries of one `cargo test` run one after the
        // other, but a folder per process keeps even parallel runs apart.
        let tag = std::env::current_exe().unwrap().file_name().unwrap().to_string_lossy().into_owned();
        let out = base.join(format!("{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&out);
        std::fs::create_dir_all(&out).unwrap();
        let status = Command::new(env!("CARGO_BIN_EXE_fmu_build")).arg("--out").arg(&out).status().unwrap();
        assert!(status.success(), "fmu_build failed");
        for (fmu, folder) in
            [("MaglevBridge.fmu", "unpacked"), ("GroundMotion.fmu", "unpacked-ground-motion")]
        {
            let status = Command::new("unzip")
                .arg("-q")
                .arg(out.join(fmu))
                .arg("-d")
                .arg(out.join(folder))
                .status()
                .expect("unzip must be installed");
            assert!(status.success());
        }
        out.join("unpacked")
    })
}

/// The unpacked GroundMotion.fmu, built by the same `fmu_build` run as [`unpacked`].
pub fn ground_motion_unpacked() -> PathBuf {
    unpacked().parent().unwrap().join("unpacked-ground-motion")
}

/// Loads an FMU library that fmu_build just built.
fn load(path: &Path) -> FmuLibrary {
    // SAFETY: the library is a freshly built FMU of this project, whose signatures are those of
    // the FMI 2.0 headers (fmi2_export/tests/abi_header.rs, tests/c_header.rs).
    unsafe { FmuLibrary::open(path) }.unwrap_or_else(|e| panic!("{e}"))
}

/// GroundMotion.fmu's library (once per process).
pub fn ground_motion_fmi() -> &'static FmuLibrary {
    static FMI: OnceLock<FmuLibrary> = OnceLock::new();
    FMI.get_or_init(|| load(&ground_motion_unpacked().join("binaries/linux64/GroundMotion.so")))
}

/// The FMU's shared library inside the unpacked FMU; a child process started by a test gets
/// the parent's library through `RELIABILITY_LIBRARY` (so it tests the very same binary).
pub fn library_path() -> PathBuf {
    match std::env::var_os("RELIABILITY_LIBRARY") {
        Some(path) => PathBuf::from(path),
        None => unpacked().join("binaries/linux64/MaglevBridge.so"),
    }
}

/// `file:` URI of the unpacked FMU's resources folder (next to the library's `binaries/`).
pub fn resource_uri() -> std::ffi::CString {
    let lib = library_path();
    let root = lib.parent().and_then(Path::parent).and_then(Path::parent).unwrap();
    file_uri(&root.join("resources"))
}

/// MaglevBridge.so's library (once per process).
pub fn fmi() -> &'static FmuLibrary {
    static FMI: OnceLock<FmuLibrary> = OnceLock::new();
    FMI.get_or_init(|| load(&library_path()))
}

// ---------------------------------------------------------------------------------------------
// Variables

/// The variable table of the standard build.
pub fn table() -> &'static VariableTable {
    static TABLE: OnceLock<VariableTable> = OnceLock::new();
    TABLE.get_or_init(|| VariableTable::new(&interface(DEFAULT_SLOTS).unwrap()))
}

/// Value reference of `name`.
pub fn vr(name: &str) -> u32 {
    table().vr(name)
}

/// A value reference that no variable has.
pub fn unknown_vr() -> u32 {
    table().unknown_vr()
}

/// Value references of all variables of type `t` (and, if given, causality `c`).
pub fn vrs_of(t: VarType, c: Option<Causality>) -> Vec<u32> {
    table().vrs_of(t, c)
}

// ---------------------------------------------------------------------------------------------
// Instances

/// One MaglevBridge instance with its own log, freed on drop: the harness's instance with this
/// model's GUID, resources and variable names.
pub struct Inst(Instance<'static>);

impl Deref for Inst {
    type Target = Instance<'static>;

    fn deref(&self) -> &Instance<'static> {
        &self.0
    }
}

impl Inst {
    /// fmi2Instantiate with explicit arguments; `None` passes NULL.
    pub fn try_new(
        name: Option<&str>,
        fmu_type: fmi2Type,
        guid: Option<&str>,
        resources: Option<&CStr>,
        logging: bool,
    ) -> Instantiated<Inst> {
        Instance::try_new(fmi(), name, fmu_type, guid, resources, logging).map(Inst)
    }

    /// A new instance (state instantiated), logging off (errors are logged regardless).
    pub fn new(name: &str) -> Inst {
        Self::with_logging(name, false)
    }

    /// A new instance (state instantiated) with loggingOn as given.
    pub fn with_logging(name: &str, logging: bool) -> Inst {
        let uri = resource_uri();
        let r = Inst::try_new(Some(name), fmi2CoSimulation, Some(&table().guid), Some(&uri), logging);
        r.inst.unwrap_or_else(|| panic!("fmi2Instantiate failed: {:?}", r.log))
    }

    /// Instantiated, experiment from 0 (no stop time), initialized: ready for fmi2DoStep at 0.
    pub fn initialized(name: &str, setup: impl FnOnce(&Inst)) -> Inst {
        let i = Inst::new(name);
        i.ok(i.setup(0.0, None));
        setup(&i);
        i.ok(unsafe { (fmi().fmi2EnterInitializationMode)(i.c) });
        i.ok(unsafe { (fmi().fmi2ExitInitializationMode)(i.c) });
        i
    }

    /// fmi2GetReal of the variable `name`, asserting fmi2OK.
    #[track_caller]
    pub fn real(&self, name: &str) -> f64 {
        self.get_real(vr(name))
            .unwrap_or_else(|s| panic!("fmi2GetReal({name}) = {s:?}: {}", self.last_error()))
    }
}

// ---------------------------------------------------------------------------------------------
// Scenarios

/// Ground displacement of the left tower (m): a 0.9 Hz wave packet around 1.5 s, then a slow
/// 0.2 Hz sway, so long runs keep shaking.
pub fn ground(t: f64) -> f64 {
    0.05 * (-(t - 1.5f64).powi(2)).exp() * (2.0 * std::f64::consts::PI * 0.9 * t).sin()
        + 0.01 * (2.0 * std::f64::consts::PI * 0.2 * t).sin()
}

/// Rate of [`ground`] (m/s), by a central difference.
pub fn ground_rate(t: f64) -> f64 {
    (ground(t + 1e-6) - ground(t - 1e-6)) / 2e-6
}

/// Parameters of a run with ground motion and irregularity, varied by `k`: seed, speed and entry
/// time differ, so runs of different `k` have different outputs.
pub fn configure(i: &Inst, k: u32) {
    i.ok(i.set_real(vr("train.speed"), 60.0 + 2.5 * f64::from(k)));
    i.ok(i.set_real(vr("train.entryTime"), 0.2 + 0.05 * f64::from(k)));
    i.ok(i.set_boolean(vr("track.irregularity"), true));
    i.ok(i.set_boolean(vr("control.constraints"), k % 2 == 1));
    i.ok(i.set_integer(vr("track.seed"), 7 + k as i32));
}

/// Every Real and Integer output's bits after each of `steps` steps of `h` from step `from`,
/// with the ground input and its rate set before each step.
pub fn run(i: &Inst, from: usize, steps: usize, h: f64) -> Vec<u64> {
    run_inputs(i, from, steps, h, true)
}

/// As `run`, with the input's rate set before each step or not (`rates`).
pub fn run_inputs(i: &Inst, from: usize, steps: usize, h: f64, rates: bool) -> Vec<u64> {
    let reals = vrs_of(VarType::Real, Some(Causality::Output));
    let integers = vrs_of(VarType::Integer, Some(Causality::Output));
    let left = vr("ground.displacementLeft");
    let mut bits = Vec::with_capacity(steps * (reals.len() + integers.len()));
    for n in from..from + steps {
        let t = n as f64 * h;
        i.ok(i.set_real(left, ground(t)));
        if rates {
            i.ok(i.set_derivative(left, 1, ground_rate(t)));
        }
        i.ok(i.step(t, h));
        bits.extend(i.reals(&reals).into_iter().map(f64::to_bits));
        bits.extend(i.integers(&integers).into_iter().map(|x| x as u32 as u64));
    }
    bits
}
