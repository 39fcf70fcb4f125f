#!/usr/bin/env bash
# Builds MaglevBridge.fmu and runs the main demo through fmpy; results in out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --release -p fmu_build
source scripts/python-env.sh
python examples/demo.py target/fmu/MaglevBridge.fmu out/demo
