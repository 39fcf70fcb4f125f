"""The FMUs that match this package: shipped inside it (package data, copied in by
scripts/wheel.sh), or in a source checkout the build's target/fmu/.

`fmu_path(model="MaglevBridge", fmi_version="2.0")` gives the file; `missing_binaries(path)`
names the platforms' libraries an FMU lacks (scripts/wheel.sh packs none that lacks any)."""

import os
import zipfile

MODELS = ("MaglevBridge", "GroundMotion")
# The package folder of each FMI version's FMUs, and the checkout's build folder beside it.
FOLDERS = {"2.0": "fmi2", "3.0": "fmi3"}
BUILD_FOLDERS = {"2.0": "", "3.0": "fmi3"}
# What `fmu_build --platforms all` gives: the libraries inside each FMU, by FMI version, and for
# FMI 2.0 (which names no folder for aarch64 Linux) the ones beside it in <name>.binaries/.
PLATFORMS = {"2.0": ("linux64", "win64"), "3.0": ("x86_64-linux", "x86_64-windows", "aarch64-linux")}
BESIDE = {"2.0": ("aarch64-linux",), "3.0": ()}
SUFFIXES = {"linux64": ".so", "win64": ".dll", "x86_64-linux": ".so", "x86_64-windows": ".dll",
            "aarch64-linux": ".so"}

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKOUT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))  # python/maglev_tools/fmus -> root


def _check(model: str, fmi_version: str) -> None:
    if model not in MODELS:
        raise ValueError(f"model {model!r}: the package has {', '.join(MODELS)}")
    if fmi_version not in FOLDERS:
        raise ValueError(f"fmi_version {fmi_version!r}: the package has {', '.join(FOLDERS)}")


def packaged_path(model: str = "MaglevBridge", fmi_version: str = "2.0") -> str:
    """Where the package keeps `model`'s FMU of `fmi_version` (whether or not it is there)."""
    _check(model, fmi_version)
    return os.path.join(HERE, FOLDERS[fmi_version], f"{model}.fmu")


def build_path(model: str = "MaglevBridge", fmi_version: str = "2.0") -> str:
    """Where a source checkout's `cargo run --release -p fmu_build` writes `model`'s FMU."""
    _check(model, fmi_version)
    return os.path.join(CHECKOUT, "target", "fmu", BUILD_FOLDERS[fmi_version], f"{model}.fmu")


def fmu_path(model: str = "MaglevBridge", fmi_version: str = "2.0", must_exist: bool = True) -> str:
    """The FMU of `model` ("MaglevBridge" or "GroundMotion") for `fmi_version` ("2.0" or
    "3.0"): the installed package's, else (a source checkout) target/fmu/. FileNotFoundError
    when neither exists, unless `must_exist` is False (then the package's path)."""
    for path in (packaged_path(model, fmi_version), build_path(model, fmi_version)):
        if os.path.exists(path):
            return path
    if must_exist:
        raise FileNotFoundError(f"no {model}.fmu (FMI {fmi_version}): the package has none at "
                                f"{packaged_path(model, fmi_version)} (install the wheel of scripts/wheel.sh) "
                                f"and there is no build at {build_path(model, fmi_version)}")
    return packaged_path(model, fmi_version)


def missing_binaries(path: str, fmi_version: str) -> list:
    """The platform libraries `fmu_build --platforms all` gives that the FMU at `path` lacks,
    as archive (or, beside an FMI 2.0 FMU, file) paths; empty when it has them all."""
    model = os.path.splitext(os.path.basename(path))[0]
    with zipfile.ZipFile(path) as archive:
        names = set(archive.namelist())
    missing = [f"binaries/{p}/{model}{SUFFIXES[p]}" for p in PLATFORMS[fmi_version]
               if f"binaries/{p}/{model}{SUFFIXES[p]}" not in names]
    beside = os.path.join(os.path.dirname(path), f"{model}.binaries")
    missing += [os.path.join(beside, p, f"{model}{SUFFIXES[p]}") for p in BESIDE[fmi_version]
                if not os.path.exists(os.path.join(beside, p, f"{model}{SUFFIXES[p]}"))]
    return missing


def packaged_files(folder: str = HERE) -> list:
    """Every (FMU path, FMI version) under `folder` laid out as the package keeps them."""
    return [(os.path.join(folder, FOLDERS[v], f"{m}.fmu"), v) for v in FOLDERS for m in MODELS]


def check_folder(folder: str = HERE) -> list:
    """What is missing under `folder` for a complete package: an FMU, or a platform's library
    in or beside one (scripts/wheel.sh refuses to pack when this is not empty)."""
    problems = []
    for path, version in packaged_files(folder):
        if not os.path.exists(path):
            problems.append(f"{path}: missing")
        else:
            problems += [f"{path}: no {m}" for m in missing_binaries(path, version)]
    return problems
