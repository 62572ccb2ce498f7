import { spawnWorker } from './jobs.js';

// Main-thread side of the time-sweep workers (worker.js, job timeSweep): start, progress with an estimate of time left,
// cancel (terminates the workers: immediate, fresh workers are started for the next run).
// Direction 'parallel' runs the up and the down sweep at the same time in two workers (each
// its own wasm instance; the down sweep starts from rest at Ω_max instead of the up sweep's
// final state); the events and the final result look like one 'both' sweep.
/** One 'both'-like result from an up and a down timeSweep result: their points, counters summed
 * (as SweepResult::join in src/integrator/sweep.rs). Also used by bench/sweep.mjs. */
export function joinSweeps(up, down) {
  return {
    up: up.up, down: down.down,
    ...Object.fromEntries(['steps', 'newtonIterations', 'refreshes', 'substeps'].map((k) => [k, up[k] + down[k]])),
  };
}

export class SweepRunner {
  constructor(onEvent) {
    this.onEvent = onEvent;
    this.workers = [];
    this.id = 0;
    this.running = null;
  }

  spawn(slot) {
    const w = spawnWorker(`time-sweep-${slot}`, (m, w) => this.handle(slot, m, w), (message, w) => {
      this.drop(slot, w);
      this.fail(message);
    });
    this.workers[slot] = w;
    return w;
  }

  start(params, options) {
    if (this.running) this.cancel();
    const id = ++this.id;
    const spp = options.stepsPerPeriod;
    const periods = options.periods;
    const parts = options.direction === 'parallel' ? ['up', 'down'] : [options.direction];
    this.running = {
      id, params, options, t0: performance.now(), total: null, stepsPerFreq: periods * spp, points: [],
      parts: parts.map((direction) => ({ direction, done: 0, total: null, partial: 0, result: null })),
    };
    // test hook: fail this run as a trap of the worker's instance would (window.__rb.inject)
    const inject = globalThis.window?.__rb?.inject;
    const trap = inject?.workerTrap ? 'trap' : undefined;
    if (inject) inject.workerTrap = false;
    parts.forEach((direction, slot) => {
      const w = this.workers[slot] ?? this.spawn(slot);
      w.postMessage({ type: 'run', id, job: 'timeSweep', params, options: parts.length > 1 ? { ...options, direction } : options, inject: trap });
    });
    this.onEvent({ type: 'start', run: this.running });
  }

  /** Stop now: the workers are terminated; returns the time it took (ms). */
  cancel() {
    if (!this.running) return 0;
    const t0 = performance.now();
    this.stopWorkers();
    const run = this.running;
    this.running = null;
    const latency = performance.now() - t0;
    this.onEvent({ type: 'cancelled', run, latency });
    return latency;
  }

  stopWorkers() {
    for (const w of this.workers) w?.terminate();
    this.workers = [];
  }

  /** Terminate worker `w` of `slot` (its instance is broken): the next run starts a fresh one. */
  drop(slot, w) {
    w.terminate();
    if (this.workers[slot] === w) this.workers[slot] = undefined;
  }

  fail(message, elapsed) {
    const run = this.running;
    if (!run) return;
    // the other part (if any) is stopped: its result alone would be half a sweep
    if (run.parts.length > 1) this.stopWorkers();
    this.running = null;
    this.onEvent({ type: 'error', run, message, elapsed: elapsed ?? performance.now() - run.t0 });
  }

  handle(slot, m, w) {
    if (m.type === 'ready') return;
    // a broken instance is replaced whatever run it belonged to
    if (m.type === 'error' && m.broken) this.drop(slot, w);
    const run = this.running;
    if (!run || m.id !== run.id) return;
    const part = run.parts[slot];
    if (m.type === 'progress') {
      const p = m.progress;
      part.total = p.total;
      if (p.point) {
        part.done = p.done;
        part.partial = 0;
        run.points.push({ ...p.point, direction: p.direction });
      } else part.partial = p.stepsPlanned > 0 ? Math.min(0.95, p.stepsDone / p.stepsPlanned) : 0;
      // the frequency in progress counts with the share of its steps done
      const partial = (q) => (q.total !== null && q.done < q.total ? q.partial : 0);
      const known = run.parts.every((q) => q.total !== null);
      const total = run.parts.reduce((s, q) => s + (q.total ?? p.total), 0);
      const done = run.parts.reduce((s, q) => s + q.done, 0);
      const frac = (done + run.parts.reduce((s, q) => s + partial(q), 0)) / total;
      const elapsed = performance.now() - run.t0;
      const left = frac > 0 && known ? (elapsed * (1 - frac)) / frac : null;
      run.total = total;
      this.onEvent({
        type: 'progress', run, progress: { ...p, done, total }, fraction: frac, elapsed, left,
        point: p.point ? { ...p.point, direction: p.direction } : null,
      });
    } else if (m.type === 'done') {
      part.result = m.result;
      if (run.parts.some((q) => !q.result)) return;
      this.running = null;
      const rs = run.parts.map((q) => q.result);
      const result = rs.length === 1 ? rs[0] : joinSweeps(rs[0], rs[1]);
      this.onEvent({ type: 'done', run, result, elapsed: performance.now() - run.t0 });
    } else if (m.type === 'error') {
      this.fail(m.message, m.elapsed);
    }
  }
}
