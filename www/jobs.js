// Main-thread side of the page's worker (worker.js), shared by sweep.js and periodic.js: one
// module worker per slot with its own wasm instance; a run is a { type: 'run', id, job, … }
// message; a worker whose instance broke (or that failed to start) is terminated and the next
// run starts a fresh one; cancelling terminates the worker (immediate).

/**
 * A fresh worker named `name`; `onMessage(data, worker)` gets its messages, `onFail(message,
 * worker)` a failure to start or run it (the worker is terminated first).
 */
export function spawnWorker(name, onMessage, onFail) {
  const w = new Worker(new URL('./worker.js', import.meta.url), { type: 'module', name });
  w.onmessage = (e) => onMessage(e.data, w);
  w.onerror = (e) => {
    e.preventDefault();
    w.terminate();
    onFail(`worker failed: ${e.message || 'cannot start the module worker'}`, w);
  };
  return w;
}
