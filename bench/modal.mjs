// Times modal(defaultParams()) in Node on the release wasm build.
// Run with: bash scripts/bench-wasm.sh   (builds ../pkg-node first)
// Options: node bench/modal.mjs [calls=200] [warmup=20]
import { createRequire } from 'node:module';
import { performance } from 'node:perf_hooks';

const require = createRequire(import.meta.url);
const lib = require('../pkg-node/roller_battery.js'); // wasm-pack --target nodejs (CommonJS)

const calls = Number(process.argv[2] ?? 200);
const warmup = Number(process.argv[3] ?? 20);

lib.init();
const params = lib.defaultParams();

let sink = 0;
for (let i = 0; i < warmup; i++) sink += lib.modal(params).omega[0];

const times = new Float64Array(calls);
for (let i = 0; i < calls; i++) {
  const t0 = performance.now();
  const r = lib.modal(params);
  times[i] = performance.now() - t0;
  sink += r.omega[0];
}

const sorted = Float64Array.from(times).sort();
const mean = times.reduce((a, b) => a + b, 0) / calls;
const median = calls % 2 ? sorted[(calls - 1) / 2] : 0.5 * (sorted[calls / 2 - 1] + sorted[calls / 2]);
const r = lib.modal(params);
console.log(`modal(defaultParams()) in Node ${process.version}: ${r.omega.length} DOFs, ` +
  `${warmup} warm-up + ${calls} timed calls`);
console.log(`mean   ${mean.toFixed(3)} ms/call`);
console.log(`median ${median.toFixed(3)} ms/call`);
console.log(`min    ${sorted[0].toFixed(3)} ms, max ${sorted[calls - 1].toFixed(3)} ms`);

// nonlinearity(defaultParams(), { modes: [1, 2, 3, 4] }) and primaryResonance at the paper's values
for (const [name, fn] of [
  ['nonlinearity(defaultParams(), { modes: [1,2,3,4] })', () => lib.nonlinearity(params, { modes: [1, 2, 3, 4] }).modes[0].gammaFull],
  ['primaryResonance(defaultParams(), { lambda: 8.27e-3, n: 400 })', () => lib.primaryResonance(params, { lambda: 8.27e-3, n: 400 }).folds.length],
]) {
  for (let i = 0; i < 5; i++) sink += fn();
  const k = 50;
  const ts = new Float64Array(k);
  for (let i = 0; i < k; i++) {
    const t0 = performance.now();
    sink += fn();
    ts[i] = performance.now() - t0;
  }
  const s = Float64Array.from(ts).sort();
  console.log(`${name}: median ${s[k >> 1].toFixed(3)} ms, mean ${(ts.reduce((a, b) => a + b, 0) / k).toFixed(3)} ms`);
}
if (!Number.isFinite(sink)) process.exitCode = 1;
