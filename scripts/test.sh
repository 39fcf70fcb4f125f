#!/usr/bin/env bash
# Every test of the project: formatting, lints, and the test suites, in release mode
# (the physics tests run full crossings). Installs nothing it cannot get from the registries.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo fmt --all --check
cargo clippy --workspace --all-targets --release -- -D warnings
cargo test --workspace --release
