#!/usr/bin/env bash
# Every test of the project: formatting, lints, the Rust suites (library, FMI 2.0 and 3.0 layers, the
# packaged FMU through the `fmi` crate), the FMUs of every platform compared bit for bit
# (Windows under wine, aarch64 Linux under qemu) and the fmpy suite. Installs what it needs:
# Debian's libclang-dev (the `fmi` crate's bindgen), the cross toolchains
# (scripts/install-cross.sh) and a pinned Python virtual environment in .venv; the fmpy suite runs
# against the wheel of scripts/wheel.sh installed in a new virtual environment.
set -euo pipefail
cd "$(dirname "$0")/.."
# The `fmi` crate's bindgen loads libclang.so, which only the -dev package provides (a machine
# may have libclang-cpp14, whose library name matches a loose pattern but is not it): check the
# package itself, not a name pattern.
bash scripts/install-debian.sh libclang-dev
bash scripts/install-cross.sh
source scripts/python-env.sh
cargo fmt --all --check
cargo clippy --workspace --all-targets --release -- -D warnings
cargo test --workspace --release
# The FMUs users get: linux64 and win64 in each, the aarch64 libraries beside them; the
# validators read what is shipped.
cargo run --release -p fmu_build -- --platforms all
for fmu in target/fmu/MaglevBridge.fmu target/fmu/GroundMotion.fmu; do
    fmpy validate "$fmu"
    fmutool -input "$fmu" -check
done
# The FMI 3.0 builds of the same models (x86_64-linux, x86_64-windows, aarch64-linux inside).
for fmu in target/fmu/fmi3/MaglevBridge.fmu target/fmu/fmi3/GroundMotion.fmu; do
    fmpy validate "$fmu"
    fmutool -input "$fmu" -check
done
# The Python package users install, with these FMUs inside (packed, not built again).
bash scripts/wheel.sh --no-build
# fmuCheck has no package and needs the internet to build: run when a built one is named
# (tools/fmucheck/README.md).
if [ -n "${FMUCHECK:-}" ]; then
    bash tools/fmucheck/check.sh target/fmu/MaglevBridge.fmu target/fmu/GroundMotion.fmu
fi
# Each platform's library run for real: native, under wine, under qemu (needs the FMUs' cross
# builds above, which it repeats incrementally into a folder of its own).
cargo test --release -p fmu_build --test cross_platforms -- --ignored --nocapture
cargo run --release -p fmu_build -- --slots 16   # MaglevBridge-16.fmu, for tests/python/test_fmu.py
# A bounded fuzz pass of the C ABI of each FMU (docs/RELIABILITY.md): libFuzzer with
# AddressSanitizer, seeded by the committed corpus, with a fixed seed and number of runs so that
# a failure reproduces with the same command. New inputs go to a scratch folder, not into the
# repository; on a finding the log's report and the input (base64) are printed.
command -v cargo-fuzz >/dev/null || cargo install --quiet --locked cargo-fuzz@0.13.2
# The FMI 3.0 target gets fewer runs: its budget in CI time is a third of an FMI 2.0 pass.
for target_runs in call_sequence:2000 ground_motion_sequence:2000 fmi3_sequence:300; do
    target=${target_runs%%:*}
    runs=${target_runs##*:}
    scratch=$(mktemp -d)
    mkdir "$scratch/new" "$scratch/findings"
    if ! (cd fuzz && RUSTC_BOOTSTRAP=1 cargo fuzz run --release "$target" "$scratch/new" "corpus/$target" -- \
        -seed=20261213 -runs="$runs" -timeout=20 -max_len=4096 -print_final_stats=1 \
        -artifact_prefix="$scratch/findings/" >"$scratch/log" 2>&1); then
        tail -n 40 "$scratch/log"
        echo "fuzz pass of $target failed; its report:"
        grep -A1 'panicked at' "$scratch/log" || true
        grep 'ERROR\|SUMMARY\|^error' "$scratch/log" || true
        for finding in "$scratch"/findings/*; do
            [ -e "$finding" ] && echo "finding $(basename "$finding") (base64):" && base64 -w0 "$finding" && echo
        done
        exit 1
    fi
    echo "fuzz pass of $target:"
    grep -v '^#[0-9]\|^\s*NEW_FUNC' "$scratch/log" | tail -n 7
    rm -rf "$scratch"
done
# The fmpy suite against the installed wheel, in a new virtual environment outside the checkout,
# so that a file missing from the package fails it. Its other packages are .venv's (the pins of
# requirements.txt, through a .pth file: nothing is installed twice); --no-index proves that the
# wheel's dependency ranges admit those pins.
root=$(pwd)
suite=$(mktemp -d)
python -m venv "$suite/venv"
purelib() { "$1" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])'; }
purelib python > "$(purelib "$suite/venv/bin/python")/maglev-bridge-pins.pth"
"$suite/venv/bin/pip" install --quiet --disable-pip-version-check --no-index dist/maglev_bridge-*-py3-none-any.whl
(cd "$suite" && MAGLEV_INSTALLED=1 PATH="$suite/venv/bin:$PATH" "$suite/venv/bin/python" -m pytest -q \
    -c "$root/pytest.ini" --rootdir "$root" "$root/tests/python")
rm -rf "$suite"
