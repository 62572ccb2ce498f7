// The page's handle on the wasm package: the same functions as the package's exports, each
// forwarding to the current instance. If a call ever traps (a WebAssembly.RuntimeError: a bug
// in the module, or an instance broken earlier), that instance is dropped and a fresh one is
// loaded in the background (a second import of the package under another URL: a new module
// record, a new wasm instance); until it is ready, calls throw an Error saying so, and when it
// is, `onRestart` is called (the page recomputes). So one failure never leaves the page stuck.
//
// Test hook: `window.__rb.inject.libraryTrap = true` makes the next call fail as a trap would.

const PKG = './pkg/roller_battery.js';

async function instantiate(generation) {
  const m = await import(generation === 0 ? PKG : `${PKG}?instance=${generation}`);
  await m.default();
  m.init();
  return m;
}

/** A trap of the wasm instance (its state is undefined afterwards), not an Error it threw. */
export function isTrap(err) {
  return err instanceof WebAssembly.RuntimeError;
}

/**
 * Load the package; returns the handle: its exports plus `restarts` (count), `ready` (false
 * while a fresh instance loads) and `whenReady()`.
 */
export async function loadLibrary({ onRestart = () => {}, onBroken = () => {} } = {}) {
  let generation = 0;
  let current = await instantiate(generation);
  let loading = null;
  const handle = { restarts: 0, ready: true, whenReady: () => loading ?? Promise.resolve() };
  const restart = (err) => {
    if (loading) return;
    current = null;
    handle.ready = false;
    onBroken(err);
    generation += 1;
    loading = instantiate(generation)
      .then((m) => {
        current = m;
        handle.restarts += 1;
        handle.ready = true;
        loading = null;
        onRestart(handle.restarts);
      })
      .catch((e) => {
        loading = null;
        onBroken(e);
      });
  };
  for (const name of Object.keys(current)) {
    if (name === 'default' || typeof current[name] !== 'function') continue;
    handle[name] = (...args) => {
      if (!current) throw new Error('The calculator is restarting its WebAssembly instance after a failure; the results are recomputed when it is ready.');
      const inject = globalThis.window?.__rb?.inject;
      try {
        if (inject?.libraryTrap) {
          inject.libraryTrap = false;
          throw new WebAssembly.RuntimeError('unreachable (injected failure)');
        }
        return current[name](...args);
      } catch (err) {
        if (isTrap(err)) {
          restart(err);
          throw new Error(`The calculator's WebAssembly instance failed (${err.message}) and is restarting; the results are recomputed when it is ready.`);
        }
        throw err;
      }
    };
  }
  return handle;
}
