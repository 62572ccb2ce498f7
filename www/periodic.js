import { spawnWorker } from './jobs.js';

// Main-thread side of the harmonic-balance worker (worker.js, job periodicResponse): start, progress,
// cancel (terminates the worker: immediate; a fresh worker is started for the next run), and
// a broken worker (its wasm instance trapped or never loaded) is replaced. One run at a time
// per runner: starting a run while one is going cancels it; PeriodicPool (below) runs a list
// of independent runs on several runners at once.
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

/**
 * Independent runs in parallel (issue 24): the same interface as PeriodicRunner, but `start`
 * takes a list of options and runs each on a PeriodicRunner of its own (its own module worker
 * and wasm instance; no SharedArrayBuffer, so no special headers). One 'start' event; the
 * sub-runs' 'progress' events (with `options` of the sub-run and `part` its index); one 'done'
 * when all are done, `result` the list of results in the order of the options, `elapsed` the
 * longest; the first error cancels the others and is reported once; a cancel stops all.
 * With a single options object it is one PeriodicRunner. `params` is one object for every run,
 * or a list of the same length as the options (each run its own parameters).
 */
export class PeriodicPool {
  constructor(onEvent, { name = 'harmonic-balance', size = 2 } = {}) {
    this.onEvent = onEvent;
    this.runners = Array.from({ length: size }, (_, i) => new PeriodicRunner((ev) => this.handle(i, ev), { name: `${name}-${i + 1}` }));
    this.running = null;
    this.id = 0;
  }

  get busy() {
    return this.running !== null;
  }

  /** Start the workers a list of runs needs (one for a single run). */
  warm(n = 1) {
    this.runners.slice(0, Math.max(1, n)).forEach((r) => r.warm());
  }

  start(params, options, tag = null) {
    if (this.running) this.cancel({ restart: true });
    const list = Array.isArray(options) ? options : [options];
    if (list.length > this.runners.length) throw new Error(`PeriodicPool: ${list.length} runs for ${this.runners.length} workers`);
    const run = { id: ++this.id, params, options, tag, t0: performance.now(), points: 0, parts: list.map(() => ({ points: 0, result: null, elapsed: 0 })), multi: Array.isArray(options) };
    this.running = run;
    this.onEvent({ type: 'start', run });
    // `params` may be a list too (one per run: the same inputs under another contact law)
    list.forEach((o, i) => this.runners[i].start(Array.isArray(params) ? params[i] : params, o, { part: i, id: run.id }));
    return run.id;
  }

  cancel({ restart = false } = {}) {
    const run = this.running;
    if (!run) return 0;
    this.running = null; // the sub-runs' 'cancelled' events are not passed on
    const t0 = performance.now();
    for (const r of this.runners) if (r.busy) r.cancel({ restart: true });
    const latency = performance.now() - t0;
    this.onEvent({ type: 'cancelled', run, latency, restart });
    return latency;
  }

  handle(i, ev) {
    const run = this.running;
    if (!run || ev.run?.tag?.id !== run.id) return;
    const part = run.parts[i];
    if (ev.type === 'progress') {
      part.points = ev.run.points;
      run.points = run.parts.reduce((s, p) => s + p.points, 0);
      this.onEvent({ type: 'progress', run, progress: ev.progress, elapsed: ev.elapsed, options: ev.run.options, part: i });
    } else if (ev.type === 'done') {
      Object.assign(part, { points: ev.run.points, result: ev.result, elapsed: ev.elapsed });
      run.points = run.parts.reduce((s, p) => s + p.points, 0);
      if (run.parts.every((p) => p.result)) {
        this.running = null;
        const elapsed = Math.max(...run.parts.map((p) => p.elapsed));
        this.onEvent({ type: 'done', run, result: run.multi ? run.parts.map((p) => p.result) : part.result, elapsed, parts: run.parts.map((p) => p.elapsed) });
      }
    } else if (ev.type === 'error') {
      this.running = null;
      for (const r of this.runners) if (r.busy) r.cancel({ restart: true });
      this.onEvent({ type: 'error', run, message: ev.message, elapsed: ev.elapsed, part: i });
    }
  }
}
