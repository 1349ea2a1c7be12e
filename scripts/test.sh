#!/usr/bin/env bash
# The whole test suite: formatting, lints, Rust unit/validation/FMU-master tests, the FMU
# package, and the Python tests with fmpy and libcosimpy. `.ci/run` calls exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

echo "== cargo fmt --check"
cargo fmt --check
echo "== cargo clippy --all-targets -- -D warnings"
cargo clippy --all-targets -- -D warnings
echo "== cargo test --release"
cargo test --release
echo "== package the FMU"
cargo build --release
target/release/flexarm package --out fmu/FlexibleArm.fmu
if [ -d tests/python ]; then
    echo "== pytest tests/python"
    .venv/bin/python -m pytest -q tests/python
fi
echo "== fault injection: a panic in any FMI function is fmi2Error, not an abort"
bash scripts/fault_injection.sh
