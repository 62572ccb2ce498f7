import { spawnWorker } from './jobs.js';

// Main-thread side of the harmonic-balance worker (worker.js, job periodicResponse): start, progress,
// cancel (terminates the worker: immediate; a fresh worker is started for the next run), and
// a broken worker (its wasm instance trapped or never loaded) is replaced. One run at a time:
// starting a run while one is going cancels it.
//
// Events (onEvent): { type: 'start', run }, { type: 'progress', run, progress, elapsed },
// { type: 'done', run, result, elapsed }, { type: 'cancelled', run, latency, restart },
// { type: 'error', run, message, elapsed }. `run` = { id, params, options, tag, t0, points,
// last } (`points`: progress reports' largest point count per branch, summed).

export class PeriodicRunner {
  constructor(onEvent, { name = 'harmonic-balance' } = {}) {
    this.onEvent = onEvent;
    this.name = name;
    this.worker = null;
    this.id = 0;
    this.running = null;
  }

  get busy() {
    return this.running !== null;
  }

  /** Start the worker (and its wasm instance) ahead of the first run. */
  warm() {
    if (!this.worker) this.spawn();
  }

  spawn() {
    const w = spawnWorker(this.name, (m, w) => this.handle(m, w), (message, w) => {
      this.drop(w);
      this.fail(message);
    });
    this.worker = w;
    return w;
  }

  start(params, options, tag = null) {
    if (this.running) this.cancel({ restart: true });
    const id = ++this.id;
    this.running = { id, params, options, tag, t0: performance.now(), points: 0, perBranch: [], last: null };
    (this.worker ?? this.spawn()).postMessage({ type: 'run', id, job: 'periodicResponse', params, options });
    this.onEvent({ type: 'start', run: this.running });
    return id;
  }

  /** Stop now: the worker is terminated; returns the time it took (ms). `restart`: a new run
   * replaces this one (reported in the 'cancelled' event). */
  cancel({ restart = false } = {}) {
    if (!this.running) return 0;
    const t0 = performance.now();
    this.worker?.terminate();
    this.worker = null;
    const run = this.running;
    this.running = null;
    const latency = performance.now() - t0;
    this.onEvent({ type: 'cancelled', run, latency, restart });
    return latency;
  }

  /** Terminate worker `w` (broken): the next run starts a fresh one. */
  drop(w) {
    w.terminate();
    if (this.worker === w) this.worker = null;
  }

  fail(message, elapsed) {
    const run = this.running;
    if (!run) return;
    this.running = null;
    this.onEvent({ type: 'error', run, message, elapsed: elapsed ?? performance.now() - run.t0 });
  }

  handle(m, w) {
    if (m.type === 'ready') return;
    if (m.type === 'error' && m.broken) this.drop(w);
    const run = this.running;
    if (!run || m.id !== run.id) return;
    if (m.type === 'progress') {
      const p = m.progress;
      run.perBranch[p.branch] = Math.max(run.perBranch[p.branch] ?? 0, p.points);
      run.points = run.perBranch.reduce((s, n) => s + (n ?? 0), 0);
      run.last = p;
      this.onEvent({ type: 'progress', run, progress: p, elapsed: m.elapsed });
    } else if (m.type === 'done') {
      this.running = null;
      run.points = m.result.branches.reduce((s, b) => s + b.bigOmega.length, 0);
      this.onEvent({ type: 'done', run, result: m.result, elapsed: m.elapsed });
    } else if (m.type === 'error') {
      this.fail(m.message, m.elapsed);
    }
  }
}
