#!/usr/bin/env bash
# Benchmark of the exact answers (issues 16, 24), old and new in ONE run: the default exact FRC
# with stability (periodicResponse defaults) and without, the instability tongue (defaults) and
# the 2:1 exact force response of the page's default 2:1 view, natively (examples/bench_exact.rs)
# and in wasm under Node (bench/exact.mjs, the pkg-node build), then the per-part breakdown
# (examples/hb_bench_parts.rs). "old" is a worktree of OLD_REV (default 5fcd30c, main before
# issue 24) at $OLD_DIR (created if absent; its target dir seeded from ours), with this
# worktree's benchmark files copied in. Takes ~5-8 min on 2 busy cores (old build included).
# The converged time sweep of equal accuracy (issue 16) is examples/bench_periodic.rs and
# bench/periodic.mjs (minutes; not run here).
# Usage: bash scripts/bench-periodic.sh [repeats=3]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"
reps="${1:-3}"
new="$PWD"
old_rev="${OLD_REV:-5fcd30c}"
old="${OLD_DIR:-/tmp/bench-old-$old_rev}"
bash scripts/setup.sh
if [ ! -d "$old" ]; then
  git worktree add --detach "$old" "$old_rev"
  [ -d "$old/target" ] || cp -a target "$old/target"
fi
cp examples/bench_exact.rs examples/hb_bench_parts.rs "$old/examples/"
cp bench/exact.mjs "$old/bench/"
build() {
  (cd "$1" && cargo build --release --example bench_exact --example hb_bench_parts &&
    bash scripts/wasm-build.sh --release --target nodejs --out-dir pkg-node >/dev/null)
}
build "$old"
build "$new"
ir="$(node bench/exact.mjs --options "$new/pkg-node")"
echo "2:1 options: $ir"
for side in old new; do
  dir="$old"; [ "$side" = new ] && dir="$new"
  echo "== $side native ($(git -C "$dir" rev-parse --short HEAD))"
  "$dir/target/release/examples/bench_exact" "$reps" "$ir" | tee "/tmp/bench-$side-native.txt"
  echo "== $side wasm (Node $(node --version))"
  node bench/exact.mjs "$reps" "$dir/pkg-node" | tee "/tmp/bench-$side-wasm.txt"
done
echo "== summary (min over $reps runs, seconds)"
python3 - <<'PY'
import re
def read(f):
    return {m.group(1): float(m.group(2)) for m in (re.match(r'(.+): min ([0-9.]+) s', l) for l in open(f)) if m}
d = {k: read(f'/tmp/bench-{k}.txt') for k in ['old-native', 'old-wasm', 'new-native', 'new-wasm']}
print(f"{'case':32} {'old nat':>8} {'new nat':>8} {'old wasm':>9} {'new wasm':>9} {'wasm/nat':>9} {'speed-up wasm':>14}")
for c in d['new-native']:
    on, nn, ow, nw = (d[k].get(c, float('nan')) for k in ['old-native', 'new-native', 'old-wasm', 'new-wasm'])
    print(f"{c:32} {on:8.3f} {nn:8.3f} {ow:9.3f} {nw:9.3f} {nw / nn:9.2f} {ow / nw:13.1f}x")
PY
for side in old new; do
  dir="$old"; [ "$side" = new ] && dir="$new"
  echo "== per part, $side (native, one point at H = 7)"
  "$dir/target/release/examples/hb_bench_parts"
done
# The AFT transforms of harmonic balance, dense against FFT, per part at (H, N) = (7, 4H + 4),
# (21, 1024), (35, 1024), and the whole NLvib unilateral-spring FRC (examples/hb_bench_aft.rs);
# BENCH_AFT=0 skips it.
if [ "${BENCH_AFT:-1}" != 0 ]; then
  cargo run --release --example hb_bench_aft -- 10
fi
