// Times a reduced paper-protocol sweep in wasm under Node and reports steps/s.
// Run with: bash scripts/bench-wasm.sh (builds ../pkg-node), then node bench/sweep.mjs [n] [periods] [lambda]
import { createRequire } from 'node:module';
import { performance } from 'node:perf_hooks';
const require = createRequire(import.meta.url);
const lib = require('../pkg-node/roller_battery.js');
const n = Number(process.argv[2] ?? 4);
const periods = Number(process.argv[3] ?? 50);
const lambda = Number(process.argv[4] ?? 8.27e-3);
const p = lib.defaultParams();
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
