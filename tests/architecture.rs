//! The floors of the house, read from `cargo metadata`: the physics depends on no FMI or
//! model-API crate, the model API on no FMI layer, the models on no layer or packager.
use std::process::Command;

/// The workspace's path dependencies of `package` (normal and build, not dev), by name.
fn dependencies(metadata: &serde_json::Value, package: &str) -> Vec<String> {
    let packages = metadata["packages"].as_array().expect("packages");
    let found = packages.iter().find(|p| p["name"] == package).unwrap_or_else(|| panic!("{package}"));
    found["dependencies"]
        .as_array()
        .expect("dependencies")
        .iter()
        .filter(|d| d["kind"].is_null() || d["kind"] == "build")
        .map(|d| d["name"].as_str().unwrap().to_string())
        .collect()
}

#[test]
fn arrows_point_down_only() {
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--format-version", "1", "--no-deps", "--offline"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let metadata: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let layers = ["fmi2_export", "fmi3_export", "fmu_build", "fmi_test_harness"];
    let forbidden: [(&str, &[&str]); 3] = [
        ("maglev_bridge", &["fmu_model", "maglev_models", "fmi", "fmi-sys", "fmi-rs", "libc"]),
        ("fmu_model", &["maglev_bridge", "maglev_models"]),
        ("maglev_models", &[]),
    ];
    for (package, extra) in forbidden {
        let deps = dependencies(&metadata, package);
        for bad in layers.iter().chain(extra) {
            assert!(!deps.iter().any(|d| d == bad), "{package} depends on {bad}: {deps:?}");
        }
    }
    assert!(!dependencies(&metadata, "maglev_bridge").iter().any(|d| d.starts_with("fmi")));
}

/// The floors of the physics crate, bottom first: a file may use only files on floors below
/// its own (a folder's `mod.rs` stands above the files it gathers). Every file of `src/` is
/// named once, as its module path (`crate` is `lib.rs`).
const FLOORS: &[&[&str]] = &[
    // Algorithms and records that know nothing of the model.
    &[
        "dot_product",
        "filters",
        "matrix_exponential",
        "newmark",
        "parameter_ranges",
        "ground_motion",
        "splitmix64",
    ],
    // Algorithms on those: the ride program (its dot products).
    &["preview::ride_program"],
    // The parameters (Tables 1-3).
    &["parameters"],
    // What the parameters make: the cable, the rail, the controller's contract.
    &[
        "cable",
        "irregularity",
        "control::limits",
        "control::lqr",
        "control::plan",
        "control::rule",
        "preview::tower_estimate",
    ],
    &["beam", "control"],
    // The mass, the grid and its step, the towers' and the guideway's forecasts.
    &["vehicle", "time_grid", "preview::tower_forecast", "preview::guideway_forecast"],
    // The simulation's parts that are not the simulation, and the predictive layer.
    &["simulation::corrector", "simulation::crossing", "simulation::workspace", "preview::layer"],
    &["preview"],
    // The simulation: its struct and life cycle, then the stages of its step and its outputs.
    &["simulation"],
    &["simulation::outputs", "simulation::step"],
    &["crate"],
];

/// Every `.rs` file under `dir`, recursively.
fn rust_files(dir: &std::path::Path, found: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, found);
        } else if path.extension().is_some_and(|e| e == "rs") {
            found.push(path);
        }
    }
}

/// The module path of a file of `src/`: `crate`, `beam`, `simulation` (its `mod.rs`),
/// `simulation::step`.
fn module_of(relative: &std::path::Path) -> String {
    let parts: Vec<String> =
        relative.iter().map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string()).collect();
    match parts.as_slice() {
        [lib] if lib == "lib" => "crate".into(),
        [.., last] if last == "mod" => parts[..parts.len() - 1].join("::"),
        _ => parts.join("::"),
    }
}

/// The code of a file without its comments and its `#[cfg(test)]` module (at its end).
fn code_of(source: &str) -> Vec<String> {
    let code = source.find("#[cfg(test)]\nmod tests").map_or(source, |end| &source[..end]);
    code.lines().filter(|l| !l.trim_start().starts_with("//")).map(str::to_string).collect()
}

/// The modules a file's code refers to: `crate::` paths, `super::` paths, and paths into its
/// own child modules, each resolved to the longest prefix that is a module of the crate.
fn references(module: &str, code: &[String], modules: &[String]) -> std::collections::BTreeSet<String> {
    let parent = match module.rsplit_once("::") {
        Some((parent, _)) => parent.to_string(),
        None => "crate".to_string(),
    };
    let qualify = |path: &str| -> Option<String> {
        let mut segments: Vec<&str> = path.split("::").collect();
        let absolute = match segments.first()? {
            &"crate" => {
                segments.remove(0);
                String::new()
            }
            &"super" => {
                segments.remove(0);
                if parent == "crate" {
                    String::new()
                } else {
                    parent.clone()
                }
            }
            &"self" => {
                segments.remove(0);
                if module == "crate" {
                    String::new()
                } else {
                    module.to_string()
                }
            }
            first if modules.iter().any(|m| *m == format!("{module}::{first}")) && module != "crate" => {
                module.to_string()
            }
            first if module == "crate" && modules.iter().any(|m| m == first) => String::new(),
            _ => return None,
        };
        let mut best = if absolute.is_empty() { "crate".to_string() } else { absolute.clone() };
        let mut prefix = absolute;
        for segment in segments {
            prefix = if prefix.is_empty() { segment.to_string() } else { format!("{prefix}::{segment}") };
            if modules.contains(&prefix) {
                best = prefix.clone();
            } else {
                break;
            }
        }
        Some(best)
    };
    let mut found = std::collections::BTreeSet::new();
    for line in code {
        let trimmed = line.trim_start();
        let used =
            trimmed.strip_prefix("pub ").or_else(|| trimmed.strip_prefix("pub(crate) ")).unwrap_or(trimmed);
        let mut paths: Vec<String> = Vec::new();
        if let Some(rest) = used.strip_prefix("use ") {
            paths.push(rest.split(['{', ';', ' ']).next().unwrap_or("").trim_end_matches("::").to_string());
        }
        // Paths written inline: every `crate::` and `super::` in the line.
        for anchor in ["crate::", "super::"] {
            for (at, _) in line.match_indices(anchor) {
                let before = line[..at].chars().last();
                if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
                    continue;
                }
                let path: String = line[at..]
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
                    .collect();
                paths.push(path.trim_end_matches("::").to_string());
            }
        }
        for path in paths {
            if let Some(target) = qualify(&path) {
                if target != module {
                    found.insert(target);
                }
            }
        }
    }
    found
}

/// The types a file's code defines (`struct`, `enum`, `trait`) and those it has `impl` blocks
/// for.
fn types_of(code: &[String]) -> (Vec<String>, Vec<String>) {
    let name_after = |line: &str, keyword: &str| -> Option<String> {
        let rest = line.split_once(keyword)?.1;
        Some(rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect())
    };
    let mut defined = Vec::new();
    let mut implemented = Vec::new();
    for line in code {
        let trimmed = line.trim_start();
        let item = trimmed
            .trim_start_matches("pub(crate) ")
            .trim_start_matches("pub(super) ")
            .trim_start_matches("pub ");
        for keyword in ["struct ", "enum ", "trait "] {
            if item.starts_with(keyword) {
                defined.extend(name_after(item, keyword));
            }
        }
        if let Some(rest) = trimmed.strip_prefix("impl") {
            // `impl<T> Name`, `impl Trait for Name`: the type is the last word before the brace.
            let header = rest.split('{').next().unwrap_or("");
            let target = header.rsplit(" for ").next().unwrap_or(header);
            let target = target.split('<').next().unwrap_or("").trim().rsplit("::").next().unwrap_or("");
            let target = target.split_whitespace().last().unwrap_or("");
            if !target.is_empty() {
                implemented.push(target.to_string());
            }
        }
    }
    (defined, implemented)
}

/// The files of `src/` as (module, code).
fn physics_files() -> Vec<(String, Vec<String>)> {
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    files
        .iter()
        .map(|path| {
            let source = std::fs::read_to_string(path).unwrap();
            (module_of(path.strip_prefix(&src).unwrap()), code_of(&source))
        })
        .collect()
}

#[test]
fn the_files_of_the_physics_crate_use_only_the_floors_below_them() {
    let files = physics_files();
    let modules: Vec<String> = files.iter().map(|(m, _)| m.clone()).collect();
    let floor_of = |module: &str| FLOORS.iter().position(|floor| floor.contains(&module));
    for module in &modules {
        assert!(floor_of(module).is_some(), "src module {module} stands on no floor of FLOORS");
    }
    for floor in FLOORS {
        for module in *floor {
            assert!(modules.iter().any(|m| m == module), "FLOORS names {module}, which is no file of src/");
        }
    }
    // Where each type is defined, for the arrows that impl blocks draw.
    let mut owner = std::collections::BTreeMap::new();
    for (module, code) in &files {
        for name in types_of(code).0 {
            owner.insert(name, module.clone());
        }
    }
    let mut wrong = Vec::new();
    for (module, code) in &files {
        let mut targets = references(module, code, &modules);
        for name in types_of(code).1 {
            if let Some(defining) = owner.get(&name).filter(|m| *m != module) {
                targets.insert(defining.clone());
            }
        }
        for target in targets {
            if floor_of(&target) >= floor_of(module) {
                wrong.push(format!(
                    "{module} (floor {:?}) uses {target} (floor {:?})",
                    floor_of(module),
                    floor_of(&target)
                ));
            }
        }
    }
    assert!(wrong.is_empty(), "arrows that do not point down:\n{}", wrong.join("\n"));
}

#[test]
fn the_simulation_is_implemented_only_in_its_folder() {
    for (module, code) in physics_files() {
        if types_of(&code).1.iter().any(|name| name == "Simulation") {
            assert!(
                module == "simulation" || module.starts_with("simulation::"),
                "impl Simulation in {module}"
            );
        }
    }
}

/// Longest function of the physics crate, in lines from `fn` to its closing brace.
const MAX_FUNCTION_LINES: usize = 80;

#[test]
fn no_function_of_the_physics_crate_is_longer_than_80_lines() {
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut long = Vec::new();
    for path in files {
        let source = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = source.lines().collect();
        for (start, line) in lines.iter().enumerate() {
            let trimmed = line.trim_start();
            let indent = line.len() - trimmed.len();
            let item = trimmed
                .trim_start_matches("pub(crate) ")
                .trim_start_matches("pub(super) ")
                .trim_start_matches("pub ");
            let item = item.trim_start_matches("const ").trim_start_matches("unsafe ");
            if !item.starts_with("fn ") || line.trim_end().ends_with(';') || line.trim_end().ends_with('}') {
                continue;
            }
            // rustfmt closes a function's body at its own indentation.
            let closing = " ".repeat(indent) + "}";
            let end = lines[start..].iter().position(|l| *l == closing).expect("a closing brace");
            if end + 1 > MAX_FUNCTION_LINES {
                long.push(format!("{}:{} {} lines", path.display(), start + 1, end + 1));
            }
        }
    }
    assert!(long.is_empty(), "functions over {MAX_FUNCTION_LINES} lines:\n{}", long.join("\n"));
}
