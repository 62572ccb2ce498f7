// Times a paper-protocol sweep in wasm under Node and reports steps/s.
// Run with: bash scripts/bench-wasm.sh (builds ../pkg-node), then
//   node bench/sweep.mjs [n] [periods] [lambda] [params.json] [out.json]
// params.json (optional): parameters to use instead of defaultParams() (the Params JSON form,
// e.g. written by `SWEEP_SAVE_PARAMS=params.json cargo run --release --example sweep`), so that
// timings and results can be compared on a fixed parameter set; out.json (optional): the
// sweep result. The package directory can be set with SWEEP_PKG (default ../pkg-node).
// SWEEP_PARALLEL=1 runs the up and the down sweep at the same time in two worker threads, each
// with its own wasm instance (as the page does with two Web Workers; the down sweep then starts
// from rest at Ω_max); the time includes starting the workers and instantiating the module.
import { createRequire } from 'node:module';
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { performance } from 'node:perf_hooks';
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';
import { joinSweeps } from '../www/sweep.js';
const require = createRequire(import.meta.url);
const pkg = process.env.SWEEP_PKG ? resolve(process.env.SWEEP_PKG) : resolve(new URL('.', import.meta.url).pathname, '../pkg-node');
const lib = require(`${pkg}/roller_battery.js`);

const sweepOptions = (n, periods, lambda, direction) => ({ omega: [0.30, 0.40], n, periods, stepsPerPeriod: 40, lambda, direction });

if (!isMainThread) {
  // one direction in this worker
  const { p, n, periods, lambda, direction } = workerData;
  try {
    parentPort.postMessage({ result: lib.timeSweep(p, sweepOptions(n, periods, lambda, direction)) });
  } catch (e) {
    parentPort.postMessage({ error: e.message });
  }
} else {
  const n = Number(process.argv[2] ?? 4);
  const periods = Number(process.argv[3] ?? 50);
  const lambda = Number(process.argv[4] ?? 8.27e-3);
  const p = process.argv[5] ? JSON.parse(readFileSync(process.argv[5], 'utf8')) : lib.defaultParams();
  const parallel = process.env.SWEEP_PARALLEL === '1';
  const t0 = performance.now();
  let r;
  try {
    if (parallel) {
      const run = (direction) => new Promise((res, rej) => {
        const w = new Worker(new URL(import.meta.url), { workerData: { p, n, periods, lambda, direction } });
        w.once('message', (m) => (m.error ? rej(new Error(m.error)) : res(m.result)));
        w.once('error', rej);
      });
      const [up, down] = await Promise.all([run('up'), run('down')]);
      r = joinSweeps(up, down);
    } else {
      r = lib.timeSweep(p, sweepOptions(n, periods, lambda, 'both'));
    }
  } catch (e) {
    console.log(`timeSweep failed: ${e.message}`);
    process.exit(0);
  }
  const s = (performance.now() - t0) / 1000;
  console.log(`timeSweep wasm${parallel ? ' (up and down in two worker threads)' : ''}: ${n} up + ${n} down, ${periods} periods, ${r.steps} steps in ${s.toFixed(2)} s: ` +
    `${Math.round(r.steps / s)} steps/s, ${(r.newtonIterations / r.steps).toFixed(2)} Newton it/step, ${r.refreshes} refreshes, ${r.substeps} half steps`);
  const full = 120 * 500 * 40;
  console.log(`extrapolated paper protocol (60 up + 60 down, 500 periods, T/40 = ${full} steps): ${(full / (r.steps / s)).toFixed(0)} s`);
  if (process.argv[6]) writeFileSync(process.argv[6], JSON.stringify(r));
}
