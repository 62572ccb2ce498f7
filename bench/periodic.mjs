// Benchmark of the exact periodic responses in wasm under Node (issue 16): one exact FRC of
// mode 1 over Ω ∈ [0.30, 0.40] at λ = 8.27e−3 with stability (periodicResponse defaults, H = 7),
// then, in the same run, the converged time sweep (T/320, 2000 periods per frequency) on
// SWEEP_POINTS frequencies per direction (default 8) in two worker threads, timed, and its cost
// scaled to as many frequencies as the exact FRC has points.
// Run with: bash scripts/bench-periodic.sh (builds ../pkg-node and runs the native benchmark too),
//   or node bench/periodic.mjs [repeats=3]
import { createRequire } from 'node:module';
import { resolve } from 'node:path';
import { performance } from 'node:perf_hooks';
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';
const require = createRequire(import.meta.url);
const pkg = process.env.SWEEP_PKG ? resolve(process.env.SWEEP_PKG) : resolve(new URL('.', import.meta.url).pathname, '../pkg-node');
const lib = require(`${pkg}/roller_battery.js`);

if (!isMainThread) {
  const { n, direction } = workerData;
  const r = lib.timeSweep(lib.defaultParams(), { omega: [0.30, 0.40], n, periods: 2000, stepsPerPeriod: 320, lambda: 8.27e-3, direction });
  parentPort.postMessage({ steps: r.steps, points: direction === 'up' ? r.up : r.down });
} else {
  const reps = Number(process.argv[2] ?? 3);
  const p = lib.defaultParams();
  const times = [];
  let r;
  for (let k = 0; k < reps; k++) {
    const t0 = performance.now();
    r = lib.periodicResponse(p, {});
    times.push((performance.now() - t0) / 1000);
  }
  times.sort((a, b) => a - b);
  const b = r.branches[0];
  const npts = b.bigOmega.length;
  console.log(`exact FRC wasm (H = ${r.harmonics}, ${npts} points, stability at every point, ${r.specialPoints.length} special points, ${b.jacobians} Jacobians): ` +
    `min ${times[0].toFixed(3)} s, median ${times[Math.floor(times.length / 2)].toFixed(3)} s over ${times.length} runs`);
  const ns = Number(process.env.SWEEP_POINTS ?? 8);
  const t0 = performance.now();
  const run = (direction) => new Promise((res, rej) => {
    const w = new Worker(new URL(import.meta.url), { workerData: { n: ns, direction } });
    w.once('message', res);
    w.once('error', rej);
  });
  const [up, down] = await Promise.all([run('up'), run('down')]);
  const ts = (performance.now() - t0) / 1000;
  const scaled = ts * npts / ns;
  console.log(`converged sweep wasm (${ns} + ${ns} frequencies, 2000 periods, T/320, two worker threads): ${ts.toFixed(1)} s, ${up.steps + down.steps} steps; ` +
    `scaled to ${npts} + ${npts} frequencies: ${scaled.toFixed(0)} s; speed-up ${(scaled / times[0]).toFixed(0)}x`);
}
