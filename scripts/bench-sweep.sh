#!/usr/bin/env bash
# Benchmark of the paper-protocol time sweep (60 frequencies up and 60 down in Ω ∈ [0.30, 0.40],
# 500 periods each, Δt = T/40, λ = 8.27e−3 by default): native (release) and wasm under Node
# (release build in pkg-node), each serial (up, then down from the up sweep's final state) and
# with the two directions at once (two threads / two worker threads; the down sweep starts
# from rest). Prints the times, steps/s and the wasm/native ratios. Native and wasm run
# alternately, so that a change of machine load affects both.
# Usage: bash scripts/bench-sweep.sh [n=60] [periods=500] [lambda=8.27e-3]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="${CARGO_HOME:-${HOME:-/root}/.cargo}/bin:$PATH"
n="${1:-60}"
periods="${2:-500}"
lambda="${3:-8.27e-3}"

bash scripts/setup.sh
cargo build --release --example sweep
bash scripts/wasm-build.sh --release --target nodejs --out-dir pkg-node

# seconds from the first output line of each runner
native_s() { SWEEP_PARALLEL="$1" ./target/release/examples/sweep "$n" "$periods" 0 "$lambda" | awk "NR==1" | tee /dev/stderr | sed -E 's/.*, ([0-9.]+) s, .*/\1/'; }
wasm_s() { SWEEP_PARALLEL="$1" node bench/sweep.mjs "$n" "$periods" "$lambda" | awk "NR==1" | tee /dev/stderr | sed -E 's/.* in ([0-9.]+) s: .*/\1/'; }

ns=$(native_s 0)
ws=$(wasm_s 0)
np=$(native_s 1)
wp=$(wasm_s 1)
ratio() { python3 -c "print(f'{$1 / $2:.2f}')"; }
echo "paper protocol ($n + $n frequencies, $periods periods, T/40, lambda = $lambda):"
echo "  serial:               native ${ns} s, wasm ${ws} s, wasm/native $(ratio "$ws" "$ns")"
echo "  up and down at once:  native ${np} s, wasm ${wp} s, wasm/native $(ratio "$wp" "$np")"
echo "  targets: wasm <= 10 s, wasm/native <= 1.6"
