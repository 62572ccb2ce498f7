#!/usr/bin/env bash
# Wasm benchmarks in Node on a release build (target nodejs, out dir pkg-node): modal,
# nonlinearity, primaryResonance (bench/modal.mjs), the 2:1 presets (bench/internal.mjs) and the
# time sweep (bench/sweep.mjs).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"

bash scripts/setup.sh
bash scripts/wasm-build.sh --release --target nodejs --out-dir pkg-node
node bench/modal.mjs "$@"
node bench/internal.mjs
exec node bench/sweep.mjs
