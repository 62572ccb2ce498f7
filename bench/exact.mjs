// Benchmark of the exact answers in wasm under Node (issue 24): the default exact FRC
// (periodicResponse defaults: mode 1, Ω ∈ [0.30, 0.40], λ = 8.27e−3, H = 7, stability at every
// point) with and without stability, the instability tongue (instabilityTongue defaults) and
// the 2:1 exact force response the page's 2:1 view asks for by default (the options its exact
// overlay builds from internalResonance(defaultParams(), {}): www/internal-exact.js, curve
// "force", H = 7). Prints one line per case: "<case>: min <s> s, median <s> s over <n> runs".
// `node bench/exact.mjs [repeats=3] [pkg dir=../pkg-node]`; `node bench/exact.mjs --options`
// prints the 2:1 options as JSON (for the native example bench_exact).
import { createRequire } from 'node:module';
import { resolve } from 'node:path';
import { performance } from 'node:perf_hooks';
const require = createRequire(import.meta.url);
const args = process.argv.slice(2);
const onlyOptions = args[0] === '--options';
const reps = onlyOptions ? 0 : Number(args[0] ?? 3);
const pkg = resolve(args[onlyOptions ? 1 : 1] ?? new URL('../pkg-node', import.meta.url).pathname);
const lib = require(`${pkg}/roller_battery.js`);
const params = lib.defaultParams();

// the 2:1 exact force response of the page's default 2:1 view (www/internal-exact.js)
function internalForceOptions() {
  const r = lib.internalResonance(params, {});
  const ps = r.branches.flatMap((b) => Array.from(b.param));
  const wExc = r.excited === 'm' ? r.omegaM : r.omegaNModel;
  const l0 = Math.min(...ps);
  const l1 = Math.min(Math.max(...ps), 1e-2);
  return { mode: r.n, modes: [r.m, r.n], xi: r.xi, harmonics: 7, load: 'rollers', subharmonic: 2, compare: false, multipliers: false,
    continuation: 'lambda', bigOmega: wExc + r.fixed, lambdaRange: [l0, l1] };
}
const ir = internalForceOptions();
if (onlyOptions) {
  console.log(JSON.stringify(ir));
  process.exit(0);
}
function time(name, f) {
  const ts = [];
  let r;
  for (let k = 0; k < Math.max(1, reps); k++) {
    const t0 = performance.now();
    r = f();
    ts.push((performance.now() - t0) / 1000);
  }
  ts.sort((a, b) => a - b);
  console.log(`${name}: min ${ts[0].toFixed(3)} s, median ${ts[Math.floor(ts.length / 2)].toFixed(3)} s over ${ts.length} runs`);
  return r;
}
const frc = time('exact FRC with stability', () => lib.periodicResponse(params, {}));
time('exact FRC without stability', () => lib.periodicResponse(params, { stability: false }));
time('instability tongue', () => lib.instabilityTongue(params, {}));
const f21 = time('2:1 exact force response', () => lib.periodicResponse(params, ir));
const b = frc.branches[0];
console.log(`  (FRC: ${b.bigOmega.length} points, ${frc.specialPoints.map((s) => s.kind).join(' ')}; 2:1: ${f21.branches.map((x) => x.bigOmega.length).join('+')} points, ${f21.specialPoints.map((s) => s.kind).join(' ')})`);
