// Times a reduced paper-protocol sweep in wasm under Node and reports steps/s.
// Run with: bash scripts/bench-wasm.sh (builds ../pkg-node), then
//   node bench/sweep.mjs [n] [periods] [lambda] [params.json] [out.json]
// params.json (optional): parameters to use instead of defaultParams() (the Params JSON form,
// e.g. written by `SWEEP_SAVE_PARAMS=params.json cargo run --release --example sweep`), so that
// timings and results can be compared on a fixed parameter set; out.json (optional): the
// sweep result. The package directory can be set with SWEEP_PKG (default ../pkg-node).
import { createRequire } from 'node:module';
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { performance } from 'node:perf_hooks';
const require = createRequire(import.meta.url);
const pkg = process.env.SWEEP_PKG ? resolve(process.env.SWEEP_PKG) : '../pkg-node';
const lib = require(`${pkg}/roller_battery.js`);
const n = Number(process.argv[2] ?? 4);
const periods = Number(process.argv[3] ?? 50);
const lambda = Number(process.argv[4] ?? 8.27e-3);
const p = process.argv[5] ? JSON.parse(readFileSync(process.argv[5], 'utf8')) : lib.defaultParams();
const t0 = performance.now();
let r;
try {
  r = lib.timeSweep(p, { omega: [0.30, 0.40], n, periods, stepsPerPeriod: 40, lambda, direction: 'both' });
} catch (e) {
  console.log(`timeSweep failed: ${e.message}`);
  process.exit(0);
}
const s = (performance.now() - t0) / 1000;
console.log(`timeSweep wasm: ${n} up + ${n} down, ${periods} periods, ${r.steps} steps in ${s.toFixed(2)} s: ` +
  `${Math.round(r.steps / s)} steps/s, ${(r.newtonIterations / r.steps).toFixed(2)} Newton it/step, ${r.refreshes} refreshes`);
const full = 120 * 500 * 40;
console.log(`extrapolated paper protocol (60 up + 60 down, 500 periods, T/40 = ${full} steps): ${(full / (r.steps / s)).toFixed(0)} s`);
if (process.argv[6]) writeFileSync(process.argv[6], JSON.stringify(r));
