#!/usr/bin/env bash
# Builds the Python package users install: dist/maglev_bridge-<version>-py3-none-any.whl, with the
# FMUs of `fmu_build --platforms all` inside (FMI 2.0 and 3.0 MaglevBridge and GroundMotion) and the
# records of data/. Refuses to pack an FMU that lacks a platform's binary. `--no-build` packs
# target/fmu as it is (scripts/test.sh, which has just built it with --platforms all).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" != "--no-build" ]; then
    bash scripts/install-cross.sh
    cargo run --release -p fmu_build -- --platforms all
fi
source scripts/python-env.sh
# The package is assembled in a scratch copy of python/: the source tree never holds the FMUs.
staging=$(mktemp -d)
trap 'rm -rf "$staging"' EXIT
cp -r python/pyproject.toml python/maglev_tools "$staging/"
find "$staging" -name __pycache__ -prune -exec rm -rf {} +
package="$staging/maglev_tools"
rm -rf "$package/fmus/fmi2" "$package/fmus/fmi3" "$package/data"
mkdir -p "$package/fmus/fmi2" "$package/fmus/fmi3" "$package/data"
for model in MaglevBridge GroundMotion; do
    cp "target/fmu/$model.fmu" "$package/fmus/fmi2/"
    [ -d "target/fmu/$model.binaries" ] && cp -r "target/fmu/$model.binaries" "$package/fmus/fmi2/"
    cp "target/fmu/fmi3/$model.fmu" "$package/fmus/fmi3/"
done
cp data/*.AT2 data/*.DT2 data/PROVENANCE.md "$package/data/"
# Every FMU with every platform's binary, and the package's version the crates' (the FMUs' build).
python - "$package" <<'PY'
import importlib.util, os, re, sys
package = sys.argv[1]
spec = importlib.util.spec_from_file_location("fmus", os.path.join(package, "fmus", "__init__.py"))
fmus = importlib.util.module_from_spec(spec)
spec.loader.exec_module(fmus)
problems = fmus.check_folder(os.path.join(package, "fmus"))
if problems:
    sys.exit("wheel.sh: not packed, an FMU is incomplete (build with --platforms all):\n  " + "\n  ".join(problems))
with open("Cargo.toml", encoding="utf-8") as f:
    crates = re.search(r'\[workspace\.package\][^\[]*?version = "([^"]+)"', f.read()).group(1)
with open(os.path.join(package, "__init__.py"), encoding="utf-8") as f:
    package_version = re.search(r'^__version__ = "([^"]+)"', f.read(), re.M).group(1)
if crates != package_version:
    sys.exit(f"wheel.sh: maglev_tools.__version__ {package_version} is not the crates' version {crates}")
print(f"wheel.sh: {len(fmus.packaged_files())} FMUs, every platform's binary, version {crates}")
PY
mkdir -p dist
rm -f dist/maglev_bridge-*.whl
python -m pip wheel --quiet --disable-pip-version-check --no-deps --wheel-dir dist "$staging"
ls dist/maglev_bridge-*-py3-none-any.whl
