#!/usr/bin/env bash
# wasm-pack build, then load the package in Node (scripts/check-pkg.mjs) so that a broken
# package never goes unnoticed. wasm-opt is disabled in Cargo.toml (Debian's binaryen 108
# rewrites the externref table export of wasm-bindgen 0.2.130 and the module fails to load).
# Usage: bash scripts/wasm-build.sh --release --target <web|nodejs> --out-dir <dir> [...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"

target=bundler
out_dir=pkg
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  case "${args[$i]}" in
    --target | -t) target="${args[$((i + 1))]}" ;;
    --target=*) target="${args[$i]#--target=}" ;;
    --out-dir | -d) out_dir="${args[$((i + 1))]}" ;;
    --out-dir=*) out_dir="${args[$i]#--out-dir=}" ;;
  esac
done

wasm-pack build "$@"
node scripts/check-pkg.mjs "$out_dir" "$target"
