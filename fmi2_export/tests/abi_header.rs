//! The exported signatures (the table `export_fmi2!` expands) compiled against the official
//! FMI 2.0 headers with `gcc -Wall -Wextra -Werror`: every function is redeclared with the C
//! rendering of its Rust types (a redeclaration with different types is a hard error), and the
//! enum values and callback/event struct layouts are checked with static assertions.

use std::mem::{offset_of, size_of};
use std::path::{Path, PathBuf};
use std::process::Command;

use fmi2_export::ffi::*;

macro_rules! render {
    (() $( $name:ident ( $( $arg:ident : $ty:ty ),* ) -> $ret:ty ; )*) => {
        vec![$({
            let params: Vec<String> = vec![$(format!("{} {}", <$ty as CType>::c_type(), stringify!($arg))),*];
            let params = if params.is_empty() { "void".to_string() } else { params.join(", ") };
            (stringify!($name), format!("{} {}({});", <$ret as CType>::c_type(), stringify!($name), params))
        }),*]
    };
}

fn prototypes() -> Vec<(&'static str, String)> {
    fmi2_export::__fmi2_functions!((render))
}

fn layout_checks() -> String {
    let mut c = String::new();
    let mut assert =
        |cond: String| c.push_str(&format!("_Static_assert({cond}, \"{}\");\n", cond.replace('"', "'")));
    for (name, value) in [
        ("fmi2OK", fmi2OK.0),
        ("fmi2Warning", fmi2Warning.0),
        ("fmi2Discard", fmi2Discard.0),
        ("fmi2Error", fmi2Error.0),
        ("fmi2Fatal", fmi2Fatal.0),
        ("fmi2Pending", fmi2Pending.0),
        ("fmi2ModelExchange", fmi2ModelExchange.0),
        ("fmi2CoSimulation", fmi2CoSimulation.0),
        ("fmi2DoStepStatus", fmi2DoStepStatus.0),
        ("fmi2PendingStatus", fmi2PendingStatus.0),
        ("fmi2LastSuccessfulTime", fmi2LastSuccessfulTime.0),
        ("fmi2Terminated", fmi2Terminated.0),
        ("fmi2True", fmi2True),
        ("fmi2False", fmi2False),
    ] {
        assert(format!("{name} == {value}"));
    }
    for (name, size) in [
        ("fmi2Status", size_of::<fmi2Status>()),
        ("fmi2Type", size_of::<fmi2Type>()),
        ("fmi2StatusKind", size_of::<fmi2StatusKind>()),
        ("fmi2CallbackFunctions", size_of::<fmi2CallbackFunctions>()),
        ("fmi2EventInfo", size_of::<fmi2EventInfo>()),
    ] {
        assert(format!("sizeof({name}) == {size}"));
    }
    macro_rules! fields {
        ($s:ident: $($f:ident),*) => {$(
            assert(format!("offsetof({}, {}) == {}", stringify!($s), stringify!($f), offset_of!($s, $f)));
            let t = {
                fn ty<T: CType>(_: fn(&$s) -> &T) -> String { T::c_type() }
                ty(|s: &$s| &s.$f)
            };
            assert(format!(
                "__builtin_types_compatible_p(__typeof__((({}*)0)->{}), {t})",
                stringify!($s),
                stringify!($f)
            ));
        )*};
    }
    fields!(fmi2CallbackFunctions: logger, allocateMemory, freeMemory, stepFinished, componentEnvironment);
    fields!(fmi2EventInfo: newDiscreteStatesNeeded, terminateSimulation, nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged, nextEventTimeDefined, nextEventTime);
    c
}

fn compile(source: &str, name: &str) -> (bool, String) {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("abi_header");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(name);
    std::fs::write(&file, source).unwrap();
    let headers = Path::new(env!("CARGO_MANIFEST_DIR")).join("headers");
    let out = Command::new("gcc")
        .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-fsyntax-only", "-include", "stddef.h", "-I"])
        .arg(&headers)
        .arg(&file)
        .output()
        .expect("gcc must be installed");
    (out.status.success(), String::from_utf8_lossy(&out.stderr).into_owned())
}

fn source(protos: &[(&str, String)]) -> String {
    let mut c = String::from("#include \"fmi2Functions.h\"\n\n");
    for (_, p) in protos {
        c.push_str(p);
        c.push('\n');
    }
    c.push_str(&layout_checks());
    c
}

#[test]
fn exported_signatures_match_the_official_headers() {
    let protos = prototypes();
    assert_eq!(protos.len(), 44, "FMI 2.0 has 44 functions");
    let (ok, stderr) = compile(&source(&protos), "signatures.c");
    assert!(ok, "signatures differ from fmi2Functions.h:\n{stderr}\n{}", source(&protos));
    let get_real = protos.iter().find(|(n, _)| *n == "fmi2GetReal").unwrap();
    assert_eq!(
        get_real.1,
        "fmi2Status fmi2GetReal(void* c, unsigned int const* vr, size_t nvr, double* value);"
    );
}

#[test]
fn the_check_fails_when_a_signature_drifts() {
    let drifts: [(&str, &str, &str); 4] = [
        ("fmi2SetReal", "double const* value", "double* value"),
        (
            "fmi2DoStep",
            "int noSetFMUStatePriorToCurrentPoint",
            "unsigned int noSetFMUStatePriorToCurrentPoint",
        ),
        ("fmi2GetTypesPlatform", "char const*", "char*"),
        ("fmi2SerializedFMUstateSize", "size_t* size", "unsigned int* size"),
    ];
    for (func, from, to) in drifts {
        let mut protos = prototypes();
        let p = &mut protos.iter_mut().find(|(n, _)| *n == func).unwrap().1;
        assert!(p.contains(from), "{p}");
        *p = p.replace(from, to);
        let (ok, stderr) = compile(&source(&protos), "drift.c");
        assert!(!ok, "a drifted {func} ({to}) was not detected");
        assert!(stderr.contains("conflicting types"), "{stderr}");
    }
    let bad_layout = source(&prototypes()).replace(
        "offsetof(fmi2CallbackFunctions, componentEnvironment) == 32",
        "offsetof(fmi2CallbackFunctions, componentEnvironment) == 24",
    );
    assert!(!compile(&bad_layout, "layout.c").0);
}
