#!/usr/bin/env bash
# Every test: the import layers (scripts/check-imports.mjs), native (cargo test --release),
# WebAssembly in Node (wasm-pack test --node), the fuzz suite of the Node package
# (scripts/fuzz.sh, CI budget), the TypeScript declarations (scripts/check-dts.sh) and the
# browser tests.
# Exits non-zero if any suite fails; all suites run even if an earlier one fails.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"

bash scripts/setup.sh

failed=()
run() {
  local name="$1"
  shift
  echo
  echo "=== ${name}: $*"
  if "$@"; then
    echo "=== ${name}: passed"
  else
    echo "=== ${name}: FAILED (exit $?)"
    failed+=("$name")
  fi
}

# Import layers (scripts/check-imports.mjs): no circle of imports between the Rust files, no
# import from the numerical core into the API or the wasm binding, no circle between the
# page's modules (`--www-strict`).
run layers node scripts/check-imports.mjs --www-strict
run native cargo test --release --no-fail-fast
# `-- --test web`: only tests/web.rs is run on wasm32 (the native integration tests and
# examples use native-only dev-dependencies).
run wasm-node wasm-pack test --node --release -- --test web
# Fuzz suite (tests/fuzz/): 5,000 random hostile calls of every export and a storm of 10,000
# calls whose inputs throw while read, about a minute; `bash scripts/fuzz.sh --mode long` runs
# 120,000.
run fuzz bash scripts/fuzz.sh
# TypeScript declarations (typed from the Rust structs): tsc --noEmit on a file using the API,
# against the pkg-node the fuzz suite built.
run dts env SKIP_WASM_BUILD=1 bash scripts/check-dts.sh
# Browser tests: headless Chromium driven by playwright-core.
run browser bash scripts/test-browser.sh

echo
if [ "${#failed[@]}" -gt 0 ]; then
  echo "FAILED suites: ${failed[*]}"
  exit 1
fi
echo "All test suites passed."
