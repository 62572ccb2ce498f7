#!/usr/bin/env bash
# The fuzz suite of the wasm package (tests/fuzz/run.mjs): builds the Node package (release,
# pkg-node) and runs it. Default: the CI budget (5,000 cases and a storm of 10,000 calls whose
# inputs throw while read, about a minute on 2 cores); `--mode long` runs 120,000 cases.
# Other options: --calls N --seed S --jobs J --timeout MS --case I (replay one case).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"

if [ "${SKIP_WASM_BUILD:-0}" != "1" ]; then
  bash scripts/setup.sh
  bash scripts/wasm-build.sh --release --target nodejs --out-dir pkg-node
fi
exec node tests/fuzz/run.mjs "$@"
