// Module worker that owns its own wasm instance and runs timeSweep (the exact equations,
// generalized-α) off the main thread. Messages in: { type: 'run', id, params, options, inject }.
// Messages out: { type: 'ready' } once, { type: 'progress', id, progress, elapsed },
// { type: 'done', id, result, elapsed }, { type: 'error', id, message, elapsed, broken }.
// `broken: true` means this worker's wasm instance trapped (or never loaded): the page then
// terminates it and starts a fresh one for the next run (sweep.js). Cancelling is done by the
// page terminating this worker (it is busy inside one synchronous wasm call).
// `inject: 'trap'` (tests only) fails the run as a trap of the instance would.
import initWasm, { init, timeSweep } from './pkg/roller_battery.js';

let broken = null; // why this worker cannot run sweeps any more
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
  if (broken) {
    fail(broken, true);
    return;
  }
  try {
    if (msg.inject === 'trap') throw new WebAssembly.RuntimeError('unreachable (injected failure)');
    const result = timeSweep(msg.params, msg.options, (progress) => {
      self.postMessage({ type: 'progress', id: msg.id, progress, elapsed: performance.now() - t0 });
      return true;
    });
    self.postMessage({ type: 'done', id: msg.id, result, elapsed: performance.now() - t0 });
  } catch (err) {
    if (err instanceof WebAssembly.RuntimeError) {
      // the instance's state is undefined after a trap: never run on it again
      broken = `the worker's WebAssembly instance failed earlier (${err.message})`;
      fail(`the worker's WebAssembly instance failed (${err.message}); a fresh worker runs the next sweep`, true);
    } else fail(err && err.message ? err.message : String(err), false);
  }
};
