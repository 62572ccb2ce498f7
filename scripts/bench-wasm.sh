#!/usr/bin/env bash
# Time modal(defaultParams()) in Node on a release wasm build (target nodejs, out dir pkg-node).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"

bash scripts/setup.sh
bash scripts/wasm-build.sh --release --target nodejs --out-dir pkg-node
node bench/modal.mjs "$@"
exec node bench/sweep.mjs
