// Cancellation latency of timeSweep in wasm (Node, package pkg-node): a cancel is requested at
// a random time after the sweep started; the callback sees it at its next call and returns
// false; the latency is from the request to the moment timeSweep has returned. Also the time to
// the first progress call (the set-up: modal analysis and the first iteration matrix) and the
// gaps between calls. Default: the large size, ne = 400, nb = 10, 10,000 steps per
// period.
//   node bench/cancel.mjs [ne=400] [nb=10] [stepsPerPeriod=10000] [requests=5] [pkg=pkg-node]
import { createRequire } from 'node:module';
import { resolve } from 'node:path';

const [ne = 400, nb = 10, spp = 10000, requests = 5] = process.argv.slice(2, 6).map(Number);
const pkg = resolve(process.argv[6] ?? 'pkg-node');
const api = createRequire(import.meta.url)(`${pkg}/roller_battery.js`);
const p = { ...api.defaultParams(), ne, nb };
const lat = [];
const firsts = [];
const gaps = [];
for (let k = 0; k < requests; k++) {
  const t0 = performance.now();
  const at = t0 + 1000 + 2000 * Math.random(); // the request, 1–3 s after the start
  let last = null;
  let seen = null;
  try {
    api.timeSweep(p, { n: 4, periods: 100, stepsPerPeriod: spp, omega: [0.36, 0.37] }, () => {
      const now = performance.now();
      if (last === null) firsts.push(now - t0);
      else gaps.push(now - last);
      last = now;
      if (now >= at) {
        seen = now;
        return false;
      }
      return true;
    });
  } catch (e) {
    if (!/cancelled/.test(e.message)) throw e;
  }
  const end = performance.now();
  if (seen !== null) lat.push(end - at); // (a sweep that ended before the request has none)
}
gaps.sort((a, b) => a - b);
const q = (f) => gaps[Math.min(gaps.length - 1, Math.floor(f * gaps.length))];
const f1 = (x) => x.toFixed(1);
console.log(`timeSweep at ne = ${ne}, nb = ${nb}, ${spp} steps per period (${requests} cancels at random times 1–3 s after the start):`);
console.log(`  first progress call after ${firsts.map(f1).join(', ')} ms (set-up)`);
console.log(`  gaps between progress calls: median ${f1(q(0.5))} ms, 99th percentile ${f1(q(0.99))} ms, largest ${f1(gaps[gaps.length - 1])} ms (${gaps.length} gaps)`);
console.log(lat.length ? `  cancel latency (request to return): ${lat.map(f1).join(', ')} ms; largest ${f1(Math.max(...lat))} ms` : '  (every sweep ended before its cancel request)');
