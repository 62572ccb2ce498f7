// Main-thread side of the time-sweep worker: start, progress with an estimate of time left,
// cancel (terminates the worker: immediate, a fresh worker is started for the next run).
export class SweepRunner {
  constructor(onEvent) {
    this.onEvent = onEvent;
    this.worker = null;
    this.id = 0;
    this.running = null;
  }

  spawn() {
    const w = new Worker(new URL('./sweep-worker.js', import.meta.url), { type: 'module', name: 'time-sweep' });
    w.onmessage = (e) => this.handle(e.data);
    w.onerror = (e) => {
      e.preventDefault();
      const run = this.running;
      this.running = null;
      this.onEvent({ type: 'error', message: `worker failed: ${e.message || 'cannot start the module worker'}`, run });
    };
    this.worker = w;
  }

  start(params, options) {
    if (this.running) this.cancel();
    if (!this.worker) this.spawn();
    const id = ++this.id;
    const spp = options.stepsPerPeriod;
    const periods = options.periods;
    this.running = { id, params, options, t0: performance.now(), done: 0, total: null, chunks: 0, stepsPerFreq: periods * spp, points: [] };
    this.worker.postMessage({ type: 'run', id, params, options });
    this.onEvent({ type: 'start', run: this.running });
  }

  /** Stop now: the worker is terminated; returns the time it took (ms). */
  cancel() {
    if (!this.running) return 0;
    const t0 = performance.now();
    this.worker.terminate();
    this.worker = null;
    const run = this.running;
    this.running = null;
    const latency = performance.now() - t0;
    this.onEvent({ type: 'cancelled', run, latency });
    return latency;
  }

  handle(m) {
    if (m.type === 'ready') return;
    const run = this.running;
    if (!run || m.id !== run.id) return;
    if (m.type === 'progress') {
      const p = m.progress;
      run.total = p.total;
      if (p.point) {
        run.done = p.done;
        run.chunks = 0;
        run.points.push({ ...p.point, direction: p.direction });
      } else run.chunks += 1;
      // partial frequency: progress comes about every 5000 steps
      const partial = run.stepsPerFreq > 0 ? Math.min(0.95, (run.chunks * 5000) / run.stepsPerFreq) : 0;
      const frac = (run.done + (p.point ? 0 : partial)) / p.total;
      const elapsed = performance.now() - run.t0;
      const left = frac > 0 ? (elapsed * (1 - frac)) / frac : null;
      this.onEvent({ type: 'progress', run, progress: p, fraction: frac, elapsed, left, point: p.point ? { ...p.point, direction: p.direction } : null });
    } else if (m.type === 'done') {
      this.running = null;
      this.onEvent({ type: 'done', run, result: m.result, elapsed: m.elapsed });
    } else if (m.type === 'error') {
      this.running = null;
      this.onEvent({ type: 'error', run, message: m.message, elapsed: m.elapsed });
    }
  }
}
