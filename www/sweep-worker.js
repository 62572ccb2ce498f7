// Module worker that owns its own wasm instance and runs timeSweep (the exact equations,
// generalized-α) off the main thread. Messages in: { type: 'run', id, params, options }.
// Messages out: { type: 'ready' } once, { type: 'progress', id, progress, elapsed },
// { type: 'done', id, result, elapsed }, { type: 'error', id, message, elapsed }.
// Cancelling is done by the page terminating this worker (it is busy inside one synchronous
// wasm call, so it cannot receive a message until the sweep ends).
import initWasm, { init, timeSweep } from './pkg/roller_battery.js';

const ready = initWasm().then(() => {
  init();
  self.postMessage({ type: 'ready' });
});

self.onmessage = async (e) => {
  const msg = e.data;
  if (!msg || msg.type !== 'run') return;
  await ready;
  const t0 = performance.now();
  try {
    const result = timeSweep(msg.params, msg.options, (progress) => {
      self.postMessage({ type: 'progress', id: msg.id, progress, elapsed: performance.now() - t0 });
      return true;
    });
    self.postMessage({ type: 'done', id: msg.id, result, elapsed: performance.now() - t0 });
  } catch (err) {
    self.postMessage({ type: 'error', id: msg.id, message: err && err.message ? err.message : String(err), elapsed: performance.now() - t0 });
  }
};
