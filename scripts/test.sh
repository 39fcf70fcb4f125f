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
python -m pytest -q tests/python
