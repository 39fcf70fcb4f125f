#!/usr/bin/env bash
# Every test of the project: formatting, lints, the Rust suites (library, FMI layer, the
# packaged FMU through the `fmi` crate) and the fmpy suite. Installs what it needs: Debian's
# libclang-dev (the `fmi` crate's bindgen) and a pinned Python virtual environment in .venv.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! ldconfig -p | grep -q 'libclang.*\.so'; then
    apt-get update -qq && apt-get install -y -qq libclang-dev >/dev/null
fi
source scripts/python-env.sh
cargo fmt --all --check
cargo clippy --workspace --all-targets --release -- -D warnings
cargo test --workspace --release
cargo run --release -p fmu_build
# A short, bounded fuzz pass of the C ABI (docs/RELIABILITY.md): libFuzzer with AddressSanitizer,
# seeded by the committed corpus; new inputs go to a scratch folder, not into the repository.
command -v cargo-fuzz >/dev/null || cargo install --quiet --locked cargo-fuzz@0.13.2
scratch=$(mktemp -d)
(cd fuzz && RUSTC_BOOTSTRAP=1 cargo fuzz run --release call_sequence "$scratch" corpus/call_sequence -- \
    -max_total_time=30 -timeout=20 -max_len=4096 -print_final_stats=1 2>&1 | tail -n 12)
rm -rf "$scratch"
python -m pytest -q tests/python
