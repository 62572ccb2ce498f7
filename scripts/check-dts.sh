#!/usr/bin/env bash
# The package's TypeScript declarations are typed from the Rust structs (src/api/typescript.rs):
# type-check a small TypeScript file that uses the API (tests/ts/api-check.ts) against the built
# Node package with tsc --noEmit (typescript from npm, a devDependency). Builds pkg-node unless
# SKIP_WASM_BUILD=1.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"
if [ ! -x node_modules/.bin/tsc ]; then
  npm ci --no-audit --no-fund
fi
if [ "${SKIP_WASM_BUILD:-0}" != "1" ] || [ ! -f pkg-node/roller_battery.d.ts ]; then
  bash scripts/setup.sh
  bash scripts/wasm-build.sh --release --target nodejs --out-dir pkg-node
fi
node_modules/.bin/tsc --version
node_modules/.bin/tsc --noEmit -p tests/ts/tsconfig.json
echo "check-dts: tests/ts/api-check.ts type-checks against pkg-node/roller_battery.d.ts"
