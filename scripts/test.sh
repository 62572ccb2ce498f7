#!/usr/bin/env bash
# Every test: native (cargo test --release) and WebAssembly in Node (wasm-pack test --node).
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

run native cargo test --release --no-fail-fast
# `-- --test web`: only tests/web.rs is run on wasm32 (the native integration tests and
# examples use native-only dev-dependencies).
run wasm-node wasm-pack test --node --release -- --test web
# Browser tests (to be added): headless Chromium driven by playwright-core, e.g.
run browser bash scripts/test-browser.sh

echo
if [ "${#failed[@]}" -gt 0 ]; then
  echo "FAILED suites: ${failed[*]}"
  exit 1
fi
echo "All test suites passed."
