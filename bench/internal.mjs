// Times internalResonance(defaultParams(), preset.options) for every paper preset
// (internalResonancePresets(): Figs. 8-12) in Node on the release wasm build.
// Run with: bash scripts/bench-wasm.sh   (or node bench/internal.mjs [calls=20] after building pkg-node)
import { createRequire } from 'node:module';
import { performance } from 'node:perf_hooks';

const require = createRequire(import.meta.url);
const lib = require('../pkg-node/roller_battery.js');

const calls = Number(process.argv[2] ?? 20);
lib.init();
const params = lib.defaultParams();
console.log(`internalResonance per paper preset, Node ${process.version}, 3 warm-up + ${calls} timed calls (target: 50 ms each)`);
let worst = 0;
for (const pr of lib.internalResonancePresets()) {
  for (let i = 0; i < 3; i++) lib.internalResonance(params, pr.options);
  const ts = new Float64Array(calls);
  let r;
  for (let i = 0; i < calls; i++) {
    const t0 = performance.now();
    r = lib.internalResonance(params, pr.options);
    ts[i] = performance.now() - t0;
  }
  const s = Float64Array.from(ts).sort();
  const median = s[Math.floor(calls / 2)];
  worst = Math.max(worst, median);
  const pts = r.branches.reduce((a, b) => a + b.param.length, 0);
  const labels = r.specialPoints.map((p) => p.paperLabel ?? p.label).join(' ');
  console.log(`${pr.id.padEnd(7)} median ${median.toFixed(2).padStart(6)} ms, max ${s[calls - 1].toFixed(2).padStart(6)} ms; ` +
    `${r.branches.length} branches, ${pts} points; special: ${labels}`);
}
console.log(`slowest preset median: ${worst.toFixed(2)} ms`);
