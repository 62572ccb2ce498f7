// Module worker that owns its own wasm instance and runs periodicResponse (harmonic balance of
// the exact equations: branches in Ω or λ, Floquet stability, special points) off the main
// thread. Messages in: { type: 'run', id, params, options }.
// Messages out: { type: 'ready' } once, { type: 'progress', id, progress, elapsed } (at most
// every 40 ms: { branch, points, bigOmega, lambda }), { type: 'done', id, result, elapsed },
// { type: 'error', id, message, elapsed, broken }. `broken: true`: this worker's instance
// trapped or never loaded; the page terminates it and starts a fresh one (periodic.js).
// Cancelling is done by the page terminating this worker (it is busy inside one synchronous
// wasm call, so it cannot receive a message until the run ends).
import initWasm, { init, periodicResponse } from './pkg/roller_battery.js';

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
  let lastPost = -Infinity;
  try {
    const result = periodicResponse(msg.params, msg.options, (progress) => {
      const t = performance.now();
      if (t - lastPost >= 40) {
        lastPost = t;
        self.postMessage({ type: 'progress', id: msg.id, progress, elapsed: t - t0 });
      }
      return true;
    });
    self.postMessage({ type: 'done', id: msg.id, result, elapsed: performance.now() - t0 });
  } catch (err) {
    if (err instanceof WebAssembly.RuntimeError) {
      broken = `the worker's WebAssembly instance failed earlier (${err.message})`;
      fail(`the worker's WebAssembly instance failed (${err.message}); a fresh worker runs the next computation`, true);
    } else fail(err && err.message ? err.message : String(err), false);
  }
};
