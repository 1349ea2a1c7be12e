#!/usr/bin/env bash
# Proves through the loaded cdylib that a panic inside any FMI entry point becomes fmi2Error
# (or NULL from fmi2Instantiate), never an abort of the master: builds the library with the
# test-only cargo feature `fault-injection` in its own target directory (so it never replaces
# the library the FMU is packaged from) and runs tests/fmi_panic.rs.
set -euo pipefail
cd "$(dirname "$0")/.."
export RUST_BACKTRACE=0
cargo test --release --features fault-injection --target-dir target/fault --test fmi_panic
