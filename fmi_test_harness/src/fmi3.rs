//! The FMI 3.0 side of the harness: the functions of an FMI 3.0 FMU generated from
//! fmi3_export's one signature table (the table `export_fmi3!` expands and
//! `fmi3_export/tests/abi_header.rs` compiles against the official headers), the library
//! loader, a logMessage callback in Rust (FMI 3.0's is not variadic) and an instance wrapper.

use crate::LoadError;
use fmi3_export::ffi::*;
use libloading::Library;
use std::ffi::{c_void, CStr, CString};
use std::ops::Deref;
use std::path::Path;
use std::ptr;
use std::sync::Mutex;

#[path = "fmi3_sequence.rs"]
pub mod sequence;

macro_rules! define_functions {
    (() $( $name:ident ( $( $arg:ident : $argty:ty ),* ) -> $ret:ty ; )*) => {
        /// Every FMI 3.0 function of one FMU, resolved from its library or linked in.
        #[allow(non_snake_case)]
        #[derive(Clone, Copy)]
        pub struct Functions {
            $(
                #[doc = concat!("`", stringify!($name), "`.")]
                pub $name: unsafe extern "C" fn($($argty),*) -> $ret,
            )*
        }

        impl Functions {
            /// Resolves every FMI 3.0 function from `library`; a missing one is an error.
            ///
            /// # Safety
            /// The library's symbols of these names must have the FMI 3.0 signatures.
            pub unsafe fn resolve(library: &Library) -> Result<Functions, LoadError> {
                Ok(Functions {
                    $(
                        $name: *unsafe { library.get(concat!(stringify!($name), "\0").as_bytes()) }
                            .map_err(|source| LoadError::MissingSymbol { name: stringify!($name), source })?,
                    )*
                })
            }
        }

        /// Names of all FMI 3.0 functions, in the order of fmi3_export's table.
        pub const FUNCTION_NAMES: &[&str] = &[$(stringify!($name)),*];
    };
}
fmi3_export::__fmi3_functions!((define_functions));

/// The FMI 3.0 [`Functions`] of the FMU linked into the calling crate (a fuzz target whose
/// root has `fmi3_export::export_fmi3!(...)`): the FMU's own C functions, no library to load.
#[macro_export]
macro_rules! linked_functions_fmi3 {
    () => {
        $crate::fmi3_export::__fmi3_functions!(($crate::__fmi3_functions_of_exports))
    };
}

/// One `fmi3::Functions` field per table entry, each the export of that name in the caller's scope.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_functions_of_exports {
    (() $( $name:ident ( $( $arg:ident : $argty:ty ),* ) -> $ret:ty ; )*) => {
        $crate::fmi3::Functions { $( $name, )* }
    };
}

/// An FMI 3.0 FMU's shared library and its functions (dereferences to [`Functions`]).
pub struct FmuLibrary {
    functions: Functions,
    // Declared after `functions` and never read: it keeps the code behind the pointers mapped.
    _library: Library,
}

impl FmuLibrary {
    /// Loads the library at `path` and resolves all 75 FMI 3.0 functions.
    ///
    /// # Safety
    /// Loading runs the library's initializers, and its FMI 3.0 symbols must have the
    /// standard's signatures: pass a library built with `fmi3_export`.
    pub unsafe fn open(path: &Path) -> Result<FmuLibrary, LoadError> {
        let library = unsafe { Library::new(path) }
            .map_err(|source| LoadError::Open { path: path.to_path_buf(), source })?;
        let functions = unsafe { Functions::resolve(&library) }?;
        Ok(FmuLibrary { functions, _library: library })
    }

    /// The functions, to copy out (they are valid while this library is loaded).
    pub fn functions(&self) -> Functions {
        self.functions
    }
}

impl Deref for FmuLibrary {
    type Target = Functions;

    fn deref(&self) -> &Functions {
        &self.functions
    }
}

/// One logMessage call.
#[derive(Debug, Clone)]
pub struct Record {
    /// The fmi3Status passed, as its integer.
    pub status: i32,
    /// The log category.
    pub category: String,
    /// The message.
    pub message: String,
}

/// The records of one instance, behind the environment pointer the FMU passes back.
#[derive(Default)]
pub struct Log {
    records: Box<Mutex<Vec<Record>>>,
}

/// The logMessage callback: appends a record to the `Mutex<Vec<Record>>` at `env`.
unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let text = |p: fmi3String| {
        // SAFETY: the FMU passes NUL-terminated strings (or NULL, shown as "<NULL>").
        if p.is_null() {
            "<NULL>".to_string()
        } else {
            unsafe { CStr::from_ptr(p.cast()) }.to_string_lossy().into_owned()
        }
    };
    let record = Record { status: status.0, category: text(category), message: text(message) };
    // SAFETY: `env` is the `Mutex` of a live `Log` (the instance is freed before its log).
    let records = unsafe { &*env.cast::<Mutex<Vec<Record>>>() };
    records.lock().unwrap_or_else(|e| e.into_inner()).push(record);
}

impl Log {
    /// The environment pointer for fmi3InstantiateCoSimulation.
    pub fn environment(&self) -> fmi3InstanceEnvironment {
        (&*self.records as *const Mutex<Vec<Record>>).cast_mut().cast::<c_void>()
    }

    /// The callback for fmi3InstantiateCoSimulation.
    pub fn callback() -> Option<fmi3LogMessageCallback> {
        Some(log_message)
    }

    /// Every record so far.
    pub fn records(&self) -> Vec<Record> {
        self.records.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }

    /// The records so far, removed from the log.
    pub fn take(&self) -> Vec<Record> {
        std::mem::take(&mut *self.records.lock().unwrap_or_else(|e| e.into_inner()))
    }
}

/// fmi3SetDebugLogging turning on the categories of fmi3Error and fmi3Fatal only: what an
/// importer does that instantiated with loggingOn = false (which silences every category, FMI 3.0
/// section 2.3.1) but wants to hear why a call fails.
///
/// # Safety
/// `c` must be a live instance of the FMU whose functions are `f`.
pub unsafe fn log_errors_only(f: &Functions, c: fmi3Instance) -> fmi3Status {
    let categories = [c"logStatusError".as_ptr(), c"logStatusFatal".as_ptr()];
    // SAFETY: two NUL-terminated category names.
    unsafe { (f.fmi3SetDebugLogging)(c, true, categories.len(), categories.as_ptr().cast()) }
}

/// One FMI 3.0 Co-Simulation instance with its own log, freed on drop.
pub struct Instance<'lib> {
    /// The instance handle, for calls the wrapper does not cover.
    pub c: fmi3Instance,
    fmu: &'lib Functions,
    // Referenced by the instance through its environment until fmi3FreeInstance.
    log: Log,
}

// SAFETY: an instance is used by one thread at a time (FMI 3.0 allows that); its log is behind
// a Mutex, and the functions are plain C function pointers.
unsafe impl Send for Instance<'_> {}

impl<'lib> Instance<'lib> {
    /// fmi3InstantiateCoSimulation (no event mode, no early return, no intermediate
    /// variables): the instance, or NULL with what was logged. With `logging` = false the
    /// instance is then switched to log errors only ([`log_errors_only`]); a refused
    /// instantiation logs nothing then.
    pub fn try_new(
        fmu: &'lib Functions,
        name: &str,
        token: &str,
        resources: Option<&Path>,
        logging: bool,
    ) -> Result<Instance<'lib>, Vec<Record>> {
        let log = Log::default();
        let name = CString::new(name).unwrap();
        let token = CString::new(token).unwrap();
        let resources = resources.map(|p| CString::new(format!("{}/", p.display())).unwrap());
        // SAFETY: every pointer is NULL or a NUL-terminated string alive across the call, and
        // the environment lives in `log`, which the instance owns until it is freed.
        let c = unsafe {
            (fmu.fmi3InstantiateCoSimulation)(
                name.as_ptr().cast(),
                token.as_ptr().cast(),
                resources.as_ref().map_or(ptr::null(), |r| r.as_ptr().cast()),
                false,
                logging,
                false,
                false,
                ptr::null(),
                0,
                log.environment(),
                Log::callback(),
                None,
            )
        };
        if c.is_null() {
            return Err(log.records());
        }
        // SAFETY: `c` is the live instance just created by `fmu`.
        if !logging && unsafe { log_errors_only(fmu, c) } != fmi3OK {
            unsafe { (fmu.fmi3FreeInstance)(c) };
            return Err(log.records());
        }
        Ok(Instance { c, fmu, log })
    }

    /// Every record logged so far.
    pub fn log(&self) -> Vec<Record> {
        self.log.records()
    }

    /// The records logged since the last take, removed from the log.
    pub fn take_log(&self) -> Vec<Record> {
        self.log.take()
    }

    /// The last message logged with status fmi3Error or worse ("" if none).
    pub fn last_error(&self) -> String {
        self.log()
            .iter()
            .rev()
            .find(|r| r.status >= fmi3Error.0)
            .map(|r| r.message.clone())
            .unwrap_or_default()
    }

    /// Asserts fmi3OK, showing the last error otherwise.
    #[track_caller]
    pub fn ok(&self, status: fmi3Status) {
        assert_eq!(status, fmi3OK, "{}", self.last_error());
    }

    /// The functions of this instance's FMU.
    pub fn functions(&self) -> &'lib Functions {
        self.fmu
    }

    /// fmi3EnterInitializationMode without tolerance, from `start`, up to `stop` if given.
    pub fn enter_initialization(&self, start: f64, stop: Option<f64>) -> fmi3Status {
        // SAFETY: `c` is this live instance; the arguments are plain values.
        unsafe {
            (self.fmu.fmi3EnterInitializationMode)(
                self.c,
                false,
                0.0,
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        }
    }

    /// fmi3ExitInitializationMode.
    pub fn exit_initialization(&self) -> fmi3Status {
        // SAFETY: `c` is this live instance.
        unsafe { (self.fmu.fmi3ExitInitializationMode)(self.c) }
    }

    /// fmi3GetFloat64 of one variable: its value, or the status if not fmi3OK.
    pub fn get_float64(&self, r: u32) -> Result<f64, fmi3Status> {
        let mut x = f64::NAN;
        // SAFETY: one value reference in, one value out.
        let status = unsafe { (self.fmu.fmi3GetFloat64)(self.c, &r, 1, &mut x, 1) };
        if status == fmi3OK {
            Ok(x)
        } else {
            Err(status)
        }
    }

    /// fmi3GetFloat64 of `vrs` (asserting fmi3OK), in their order.
    #[track_caller]
    pub fn float64s(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: both arrays have `vrs.len()` elements.
        self.ok(unsafe {
            (self.fmu.fmi3GetFloat64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), vrs.len())
        });
        out
    }

    /// fmi3GetInt32 of `vrs` (asserting fmi3OK), in their order.
    #[track_caller]
    pub fn int32s(&self, vrs: &[u32]) -> Vec<i32> {
        let mut out = vec![0; vrs.len()];
        // SAFETY: both arrays have `vrs.len()` elements.
        self.ok(unsafe {
            (self.fmu.fmi3GetInt32)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), vrs.len())
        });
        out
    }

    /// fmi3SetFloat64 of one variable.
    pub fn set_float64(&self, r: u32, x: f64) -> fmi3Status {
        // SAFETY: one value reference, one value.
        unsafe { (self.fmu.fmi3SetFloat64)(self.c, &r, 1, &x, 1) }
    }

    /// fmi3SetInt32 of one variable.
    pub fn set_int32(&self, r: u32, x: i32) -> fmi3Status {
        // SAFETY: one value reference, one value.
        unsafe { (self.fmu.fmi3SetInt32)(self.c, &r, 1, &x, 1) }
    }

    /// fmi3SetBoolean of one variable.
    pub fn set_boolean(&self, r: u32, b: bool) -> fmi3Status {
        // SAFETY: one value reference, one value.
        unsafe { (self.fmu.fmi3SetBoolean)(self.c, &r, 1, &b, 1) }
    }

    /// fmi3DoStep from `t` by `h`: the status, terminateSimulation and lastSuccessfulTime.
    pub fn step(&self, t: f64, h: f64) -> (fmi3Status, bool, f64) {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: four writable out-parameters.
        let status = unsafe {
            (self.fmu.fmi3DoStep)(self.c, t, h, true, &mut event, &mut terminate, &mut early, &mut last)
        };
        if status == fmi3OK || status == fmi3Discard {
            assert!(!event && !early, "this layer never asks for event handling nor returns early");
        }
        (status, terminate, last)
    }

    /// fmi3Reset.
    pub fn reset(&self) -> fmi3Status {
        // SAFETY: `c` is this live instance.
        unsafe { (self.fmu.fmi3Reset)(self.c) }
    }

    /// fmi3Terminate.
    pub fn terminate(&self) -> fmi3Status {
        // SAFETY: `c` is this live instance.
        unsafe { (self.fmu.fmi3Terminate)(self.c) }
    }

    /// fmi3GetFMUState into a new copy (asserting fmi3OK).
    #[track_caller]
    pub fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = ptr::null_mut();
        // SAFETY: a NULL state pointer asks for a new copy.
        self.ok(unsafe { (self.fmu.fmi3GetFMUState)(self.c, &mut s) });
        s
    }

    /// fmi3SetFMUState: the status (the layer checks that `s` is one of its live states).
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&self, s: fmi3FMUState) -> fmi3Status {
        // SAFETY: the layer checks that `s` is a live FMU state.
        unsafe { (self.fmu.fmi3SetFMUState)(self.c, s) }
    }

    /// fmi3SerializedFMUStateSize and fmi3SerializeFMUState of `s` (asserting fmi3OK).
    #[track_caller]
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let mut n = 0usize;
        // SAFETY: the size goes to `n`; then the buffer has exactly `n` bytes.
        self.ok(unsafe { (self.fmu.fmi3SerializedFMUStateSize)(self.c, s, &mut n) });
        let mut bytes = vec![0u8; n];
        self.ok(unsafe { (self.fmu.fmi3SerializeFMUState)(self.c, s, bytes.as_mut_ptr(), n) });
        bytes
    }

    /// fmi3DeserializeFMUState of `bytes` into a new copy: the status and the copy (or NULL).
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi3Status, fmi3FMUState) {
        let mut s: fmi3FMUState = ptr::null_mut();
        // SAFETY: the buffer has `bytes.len()` bytes; a NULL state pointer asks for a new copy.
        let st = unsafe { (self.fmu.fmi3DeserializeFMUState)(self.c, bytes.as_ptr(), bytes.len(), &mut s) };
        (st, s)
    }

    /// fmi3FreeFMUState (asserting fmi3OK and that the pointer was set to NULL).
    #[track_caller]
    pub fn free_state(&self, mut s: fmi3FMUState) {
        // SAFETY: the layer checks that `s` is a live FMU state.
        self.ok(unsafe { (self.fmu.fmi3FreeFMUState)(self.c, &mut s) });
        assert!(s.is_null());
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: `c` is this instance, freed exactly once; the log outlives the call.
        unsafe { (self.fmu.fmi3FreeInstance)(self.c) };
    }
}
