#!/usr/bin/env bash
# Benchmark of the exact periodic responses (issue 16): the exact FRC of mode 1 with stability
# (periodicResponse defaults) and the converged time sweep of equal accuracy, natively
# (examples/bench_periodic.rs: the sweep on as many frequencies as the FRC has points) and in
# wasm under Node (bench/periodic.mjs: the sweep on SWEEP_POINTS frequencies, scaled); prints the
# times, the speed-ups and the wasm/native ratio of the exact FRC.
# Usage: bash scripts/bench-periodic.sh [repeats=3]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"
reps="${1:-3}"
bash scripts/setup.sh
cargo build --release --example bench_periodic
bash scripts/wasm-build.sh --release --target nodejs --out-dir pkg-node
out="$(mktemp)"
./target/release/examples/bench_periodic "$reps" | tee "$out"
native=$(awk 'NR==1' "$out" | sed -E 's/.*min ([0-9.]+) s.*/\1/')
node bench/periodic.mjs "$reps" | tee "$out"
wasm=$(awk 'NR==1' "$out" | sed -E 's/.*min ([0-9.]+) s.*/\1/')
rm -f "$out"
python3 -c "print(f'exact FRC: native {$native} s, wasm {$wasm} s, wasm/native {$wasm / $native:.2f} (targets: wasm <= 1 s, ratio <= 1.6)')"
# The AFT transforms of harmonic balance, dense against FFT, per part at (H, N) = (7, 4H + 4),
# (21, 1024), (35, 1024), and the whole NLvib unilateral-spring FRC (examples/hb_bench_aft.rs).
cargo run --release --example hb_bench_aft -- 10
