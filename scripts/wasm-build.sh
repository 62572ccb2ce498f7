#!/usr/bin/env bash
# wasm-pack build, then (release builds) wasm-opt from the npm package `binaryen` (a current
# binaryen, version in package-lock.json; wasm-pack's own wasm-opt step stays off in Cargo.toml
# because Debian's binaryen 108 rewrites the externref table export of wasm-bindgen and the
# module fails to load), then load the package in Node (scripts/check-pkg.mjs) so that a broken
# package never goes unnoticed. WASM_OPT=0 skips the optimization.
# Usage: bash scripts/wasm-build.sh --release --target <web|nodejs> --out-dir <dir> [...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"

target=bundler
out_dir=pkg
release=0
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  case "${args[$i]}" in
    --release) release=1 ;;
    --target | -t) target="${args[$((i + 1))]}" ;;
    --target=*) target="${args[$i]#--target=}" ;;
    --out-dir | -d) out_dir="${args[$((i + 1))]}" ;;
    --out-dir=*) out_dir="${args[$i]#--out-dir=}" ;;
  esac
done

wasm-pack build "$@"
wasm="$out_dir/roller_battery_bg.wasm"
if [ "$release" = 1 ] && [ "${WASM_OPT:-1}" != 0 ]; then
  if [ ! -x node_modules/.bin/wasm-opt ]; then
    npm ci --no-audit --no-fund
  fi
  before=$(wc -c < "$wasm")
  # -O3 (speed, the numerics are the point); the features wasm-bindgen's output uses:
  # reference types (the externref table), bulk memory, sign extension, non-trapping float to
  # int, mutable globals, multi-value. Debug info and the producers section are dropped.
  node_modules/.bin/wasm-opt -O3 --enable-reference-types --enable-bulk-memory --enable-sign-ext \
    --enable-nontrapping-float-to-int --enable-mutable-globals --enable-multivalue \
    --strip-debug --strip-producers "$wasm" -o "$wasm.opt"
  mv "$wasm.opt" "$wasm"
  echo "[wasm-build] wasm-opt $(node_modules/.bin/wasm-opt --version | awk '{print $3}'): $wasm $before -> $(wc -c < "$wasm") bytes"
fi
# wasm-bindgen 0.2.130 indents the declarations that follow non-ASCII text in the TypeScript
# section (the parameter docs' "B1–B2", "…") by hundreds of spaces: whitespace only, but
# unreadable; strip runs of 40 or more leading spaces.
sed -i -E 's/^ {40,}//' "$out_dir/roller_battery.d.ts"
# Options and progress callbacks may be omitted (an absent options object is `{}`), which
# wasm-bindgen's unchecked_param_type cannot say: mark them optional in the declarations.
sed -i -E -e 's/, options: (Partial<[A-Za-z]+>)/, options?: \1/' \
  -e 's/, on_progress: \(\((progress: [A-Za-z]+)\) => unknown\) \| undefined\)/, onProgress?: (\1) => unknown)/' \
  "$out_dir/roller_battery.d.ts"
node scripts/check-pkg.mjs "$out_dir" "$target"
