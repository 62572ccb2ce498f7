// The page's module worker for the long computations: it owns its own wasm instance and runs
// one job of the table below off the main thread (sweep.js: timeSweep, the exact equations by
// generalized-α; periodic.js: periodicResponse, harmonic balance with Floquet stability).
// Messages in: { type: 'run', id, job, params, options, inject }.
// Messages out: { type: 'ready' } once, { type: 'progress', id, progress, elapsed },
// { type: 'done', id, result, elapsed }, { type: 'error', id, message, elapsed, broken }.
// `broken: true` means this worker's wasm instance trapped (or never loaded): the page then
// terminates it and starts a fresh one for the next run (jobs.js). Cancelling is done by the
// page terminating this worker (it is busy inside one synchronous wasm call, so it cannot
// receive a message until the run ends).
// `inject: 'trap'` (tests only) fails the run as a trap of the instance would.
import initWasm, { init, timeSweep, periodicResponse } from './pkg/roller_battery.js';

/**
 * job name → the library function (params, options, onProgress) and the least time between two
 * progress messages [ms]: every report of a sweep (each carries a finished frequency's point),
 * at most one per 40 ms of a harmonic-balance run (reports per continuation step); `noun`
 * names a run in messages.
 */
const JOBS = {
  timeSweep: { run: timeSweep, everyMs: 0, noun: 'sweep' },
  periodicResponse: { run: periodicResponse, everyMs: 40, noun: 'computation' },
};

let broken = null; // why this worker cannot run any more
const ready = initWasm()
  .then(() => {
    init();
    self.postMessage({ type: 'ready' });
  })
  .catch((err) => {
    broken = `the worker could not load the WebAssembly module: ${err && err.message ? err.message : String(err)}`;
  });

self.onmessage = async (e) => {
  const msg = e.data;
  if (!msg || msg.type !== 'run') return;
  await ready;
  const t0 = performance.now();
  const fail = (message, isBroken) => self.postMessage({ type: 'error', id: msg.id, message, broken: isBroken, elapsed: performance.now() - t0 });
  if (broken) return fail(broken, true);
  const job = Object.hasOwn(JOBS, msg.job) ? JOBS[msg.job] : null;
  if (!job) return fail(`unknown job "${String(msg.job).slice(0, 40)}" (one of ${Object.keys(JOBS).join(', ')})`, false);
  let lastPost = -Infinity;
  try {
    if (msg.inject === 'trap') throw new WebAssembly.RuntimeError('unreachable (injected failure)');
    const result = job.run(msg.params, msg.options, (progress) => {
      const t = performance.now();
      if (t - lastPost >= job.everyMs) {
        lastPost = t;
        self.postMessage({ type: 'progress', id: msg.id, progress, elapsed: t - t0 });
      }
      return true;
    });
    self.postMessage({ type: 'done', id: msg.id, result, elapsed: performance.now() - t0 });
  } catch (err) {
    if (err instanceof WebAssembly.RuntimeError) {
      // the instance's state is undefined after a trap: never run on it again
      broken = `the worker's WebAssembly instance failed earlier (${err.message})`;
      fail(`the worker's WebAssembly instance failed (${err.message}); a fresh worker runs the next ${job.noun}`, true);
    } else fail(err && err.message ? err.message : String(err), false);
  }
};
