#!/usr/bin/env bash
# Constant memory over a long run through the C ABI: 1e7 internal Newmark steps
# (internal_step = 1e-5 s over 100 s in 1 ms doSteps), RSS sampled every 10 s of simulated
# time (tests/fmi_longrun.rs, also part of the normal suite; this prints the samples).
# FLEXARM_SOAK_STEPS=<doSteps> changes the length (default 100000).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --release --test fmi_longrun -- --nocapture
