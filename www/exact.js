// The "exact (harmonic balance)" overlay of the primary-resonance and 2:1 views: a control
// group (toggle, H, the view's own fields, Recompute, Cancel, progress), the runs in the
// harmonic-balance worker (periodic.js), the last complete result kept on screen while a new
// one runs, and the Plotly traces of a result: stable solid, unstable dashed (stability not
// computed: dotted), special points (LP, BP, PD, NS) as labelled markers, the Ω ranges where
// the asymptotic curve is off the exact one by more than the tolerance.
import { el, fmt, parseNumber } from './util.js';
import { textField, checkbox } from './controls.js';
import { numberInput, checkboxInput } from './url-state.js';
import { PeriodicPool } from './periodic.js';

export const EXACT_COLOR = '#8e44ad';
/** Legend ranks: the exact curves first (the headline), the asymptotic ones (Plotly's default
 * rank 1000) after them as the comparison. */
export const EXACT_RANK = 100;
/** The overlay's toggle when the URL does not set it (`pr.exact`, `ir.exact`). */
export const EXACT_DEFAULT_ON = true;
/** Line width of an asymptotic curve drawn as the comparison of an exact overlay. */
export const COMPARISON_WIDTH = 1.3;
export const EXACT_COLOR_2 = '#d68910';
/** The labels of the a_n special points: EXACT_COLOR_2 darkened to 4.9:1 on white (WCAG AA;
 * the line's orange is 2.8:1). */
export const EXACT_TEXT_2 = '#a65f00';
const BAND = 'rgba(214, 137, 16, 0.11)';
const MARK = 'rgba(214, 137, 16, 0.45)';
const SYMBOL = { LP: 'diamond', BP: 'circle-open', PD: 'square', NS: 'star', LiftOff: 'triangle-up-open', Landing: 'triangle-down-open', Touch: 'triangle-down', Release: 'triangle-up' };
/** Label words of the grazing points of the unilateral law (issue 23), followed by the roller. */
const GRAZING = { LiftOff: 'lift-off', Landing: 'landing', Touch: 'touch', Release: 'release' };
/** The label of a special point: its kind, or for a grazing point "lift-off P7" etc. */
export const specialLabel = (s) => (GRAZING[s.kind] ? `${GRAZING[s.kind]}${s.roller ? ` P${s.roller}` : ''}` : s.kind);
/** The note of `periodicResponse` when a branch ends because the rollers release the rope. */
export const LOST_ROPE = /the battery loses the rope here/;

/** Quiet time after an edit before the overlay's run starts [ms] (typing a number is one run). */
export const DEBOUNCE_MS = 200;

const fmtTime = (ms) => (ms < 1000 ? `${ms.toFixed(0)} ms` : `${(ms / 1000).toFixed(1)} s`);

/** Integer field value (the library checks its range), or throws a local error shown at the
 * field. */
export function intField(f, name, fallback) {
  const t = f.input.value.trim();
  const v = t === '' ? fallback : parseNumber(t);
  const m = v === null || v === undefined ? `${name}: "${t}" is not a number` : !Number.isInteger(v) ? `${name}: must be an integer` : null;
  f.setError(m);
  if (m) throw Object.assign(new Error(m), { local: true });
  return v;
}

/** Number field value (undefined when empty and allowed), or throws a local error. */
export function numField(f, name, { positive = false } = {}) {
  const t = f.input.value.trim();
  if (t === '') {
    f.setError(null);
    return undefined;
  }
  const v = parseNumber(t);
  const m = v === null ? `${name}: "${t}" is not a number` : positive && !(v > 0) ? `${name}: must be > 0` : null;
  f.setError(m);
  if (m) throw Object.assign(new Error(m), { local: true });
  return v;
}

/**
 * The overlay's controls and runs. `build(state, extra)` maps the view's state to
 * { options, key, meta } (throws { local: true } errors shown at a field); `onChange()` redraws
 * the view's figures; `fields(box)` adds the view's own inputs (returns { name: field }) and
 * `markError(message)` shows a library message at one of them (returns true if it did).
 */
export class ExactOverlay {
  constructor(ctx, { prefix, title, defaultH = 7, fields, build, onChange, markError, describe, parallel = 1 }) {
    this.ctx = ctx;
    this.prefix = prefix;
    this.build = build;
    this.onChange = onChange;
    this.describe = describe ?? (() => '');
    this.markErrorAt = markError ?? (() => false);
    this.shown = null; // { result, options, meta, key, elapsed, points }
    this.want = null; // { options, key, meta } of the current inputs
    this.stoppedKey = null; // inputs of a cancelled or failed run: not restarted until they change
    this.timer = null;
    const stats = (window.__rb.exact ??= {});
    // runs: finished; cancels: by the user; restarts: a run replaced by one for newer inputs
    this.stats = stats[prefix] = { runs: [], cancels: [], restarts: [], errors: [], progress: 0, starts: 0 };
    const s = () => ctx.schedule();
    const box = el('div', { class: 'controls exact-controls', id: `${prefix}-exact-controls`, role: 'group', 'aria-label': title });
    // on by default (issue 24): the exact curves are the answer, the asymptotic ones the comparison
    this.toggle = checkbox(box, { id: `${prefix}-exact`, label: 'exact (harmonic balance)', checked: EXACT_DEFAULT_ON, onChange: s });
    this.h = textField(box, { id: `${prefix}-exact-h`, label: 'harmonics H', value: String(defaultH), size: 4, onInput: s, hint: 'highest harmonic of Ω: 1 to 25 under the bilateral law (7: converged to 0.1 % on the case study), 1 to 40 under the unilateral one (7: not converged where the rope lifts off, README)' });
    this.fields = fields ? fields(box, s) : {};
    this.runBtn = el('button', { type: 'button', id: `${prefix}-exact-run`, text: 'Recompute', title: 'Run the harmonic balance again for the current inputs' });
    this.cancelBtn = el('button', { type: 'button', id: `${prefix}-exact-cancel`, text: 'Cancel', disabled: true });
    this.progress = el('progress', { id: `${prefix}-exact-progress`, max: '1', value: '0', 'aria-label': `${title}: progress` });
    this.status = el('span', { class: 'sweep-status', id: `${prefix}-exact-status`, role: 'status', text: EXACT_DEFAULT_ON ? 'Waiting for the inputs…' : 'Exact overlay off.' });
    box.append(this.runBtn, this.cancelBtn, this.progress, this.status);
    this.summary = el('p', { class: 'hint exact-summary', id: `${prefix}-exact-summary`, 'aria-live': 'polite', hidden: true });
    this.element = el('div', { class: 'exact-overlay' }, [box, this.summary]);
    // a link without the flag (also one written before the overlay was on by default) shows
    // the overlay; `…exact=0` turns it off
    ctx.url.add(`${prefix}.exact`, checkboxInput(this.toggle.box, EXACT_DEFAULT_ON));
    ctx.url.add(`${prefix}.exactH`, numberInput(this.h.input, { def: String(defaultH), integer: true, min: 1 }));
    // `parallel` workers: a build whose options are a list runs them at once (PeriodicPool)
    this.runner = new PeriodicPool((ev) => this.onEvent(ev), { name: `harmonic-balance-${prefix}`, size: parallel });
    this.runBtn.addEventListener('click', () => {
      this.stoppedKey = null;
      this.forced = true;
      s();
    });
    this.cancelBtn.addEventListener('click', () => this.runner.cancel());
  }

  get enabled() {
    return this.toggle.box.checked;
  }

  /** The result to draw (null when off or none yet) and whether it is for the current inputs. */
  visible() {
    if (!this.enabled || !this.shown) return null;
    return { ...this.shown, fresh: !!this.want && this.want.key === this.shown.key };
  }

  setStatus(text, error = false) {
    this.status.textContent = text;
    this.status.classList.toggle('field-error', error);
  }

  /** Called by the view's update: start a run when the inputs changed (debounced). */
  sync(state, extra) {
    clearTimeout(this.timer);
    if (!this.enabled) {
      if (this.runner.busy) this.runner.cancel();
      this.want = null;
      this.summary.hidden = true;
      this.setStatus('Exact overlay off.');
      return;
    }
    let b;
    try {
      b = this.build(state, extra);
    } catch (e) {
      if (!e.local) throw e;
      this.want = null;
      this.setStatus(e.message, true);
      return;
    }
    const parts = Array.isArray(b.options) ? b.options.length : 1;
    this.runner.warm(parts);
    this.want = b;
    this.renderSummary();
    const forced = this.forced;
    this.forced = false;
    if (!forced) {
      if (this.shown && b.key === this.shown.key) {
        // back to the inputs on screen: a run for other inputs is not needed any more
        if (this.runner.busy) this.runner.cancel({ restart: true }), this.endRun(1);
        return this.idleStatus();
      }
      if (this.runner.running?.tag?.key === b.key) return;
      if (b.key === this.stoppedKey) {
        // the build cleared the fields' marks: a failed run's message goes back to its field
        if (this.stoppedError) this.markLibraryError(this.stoppedError);
        return;
      }
    }
    if (this.runner.busy) {
      // the run for the old inputs is of no use: stop it now, and a fresh worker loads its
      // wasm instance during the debounce (the next run starts on a warm worker)
      this.runner.cancel({ restart: true });
      this.runner.warm(parts);
      this.setStatus('Inputs changed: restarting…');
    }
    // `b.params`: per-run parameters of a list of runs (e.g. the bilateral comparison)
    this.timer = setTimeout(() => this.runner.start(b.params ?? state.params, b.options, b), forced ? 0 : DEBOUNCE_MS);
  }

  idleStatus() {
    if (!this.runner.busy && this.shown) this.setStatus(this.doneText(this.shown));
  }

  doneText(sh) {
    const rs = [sh.result].flat();
    const nb = rs.reduce((n, r) => n + r.branches.length, 0);
    const ns = rs.reduce((n, r) => n + r.specialPoints.length, 0);
    const par = rs.length > 1 ? ` (${rs.length} runs in parallel workers: ${sh.parts.map(fmtTime).join(', ')})` : '';
    return `Done: ${sh.points} points on ${nb} branch${nb === 1 ? '' : 'es'}, ${ns} special points, in ${fmtTime(sh.elapsed)} (worker)${par}.`;
  }

  /** The result of run `part` of a list of runs (the result itself for one run). */
  static part(v, i) {
    return Array.isArray(v.result) ? { ...v, result: v.result[i], options: v.options[i], meta: v.meta.parts?.[i] ?? v.meta } : v;
  }

  onEvent(ev) {
    const run = ev.run;
    if (ev.type === 'start') {
      this.stats.starts += 1;
      this.cancelBtn.disabled = false;
      this.runBtn.disabled = true;
      this.progress.value = 0;
      this.frac = 0;
      this.setStatus('Starting the harmonic-balance worker…');
      for (const f of [this.h, ...Object.values(this.fields)]) f.setError?.(null);
    } else if (ev.type === 'progress') {
      const p = ev.progress;
      const o = ev.options ?? run.options;
      const byLambda = o.continuation === 'lambda';
      if (p.branch === 0) {
        const r = byLambda ? (o.lambdaRange ?? [1e-4, 1e-1]) : (o.omega ?? [0.3, 0.4]);
        const f = byLambda ? Math.log(p.lambda / r[0]) / Math.log(r[1] / r[0]) : (p.bigOmega - r[0]) / (r[1] - r[0]);
        this.frac = Math.max(this.frac, Math.min(0.95, Math.max(0, f)));
        this.progress.value = this.frac;
      } else this.progress.removeAttribute('value'); // Ω/2 branches: length unknown
      const where = byLambda ? `λ = ${fmt(p.lambda, 4)}` : `Ω = ${fmt(p.bigOmega, 5)}`;
      this.setStatus(`${p.branch === 0 ? 'Ω-periodic branch' : `Ω/2 branch ${p.branch}`}: ${run.points} points, ${where}, ${fmtTime(ev.elapsed)}…`);
      this.stats.progress += 1;
      this.stats.lastProgress = { ...p, points: run.points, elapsed: ev.elapsed };
    } else if (ev.type === 'done') {
      this.shown = { result: ev.result, options: run.options, meta: run.tag.meta, key: run.tag.key, elapsed: ev.elapsed, points: run.points, parts: ev.parts ?? [ev.elapsed] };
      this.stoppedKey = null;
      this.endRun(1);
      const notes = [ev.result].flat().flatMap((r) => r.notes);
      this.setStatus(this.doneText(this.shown) + (notes.length ? ` Notes: ${notes.join('; ')}` : ''));
      this.stats.runs.push({ ms: ev.elapsed, points: run.points, branches: [ev.result].flat().reduce((n, r) => n + r.branches.length, 0), options: run.options, parts: this.shown.parts });
      this.renderSummary();
      this.onChange();
    } else if (ev.type === 'cancelled') {
      if (ev.restart) {
        // a run for newer inputs follows at once (or the inputs went back to those on screen)
        this.stats.restarts.push({ latency: ev.latency, points: run.points, options: run.options, at: performance.now() });
        return;
      }
      this.stoppedKey = run.tag.key;
      this.stoppedError = null;
      this.endRun(0);
      this.setStatus(`Cancelled after ${run.points} points (stopped in ${ev.latency.toFixed(1)} ms).${this.shown ? ' The overlay shows the last complete result.' : ''} Recompute runs it again.`);
      this.stats.cancels.push({ latency: ev.latency, points: run.points, at: performance.now() });
    } else if (ev.type === 'error') {
      this.stoppedKey = run.tag.key;
      this.stoppedError = ev.message;
      this.endRun(0);
      const marked = this.markLibraryError(ev.message);
      this.setStatus(`Harmonic balance stopped: ${ev.message}${this.shown ? ' (the overlay shows the last complete result)' : ''}`, true);
      this.stats.errors.push({ message: ev.message, marked });
      this.renderSummary();
      this.onChange();
    }
  }

  /** Show a library message at the field it names (H, or one of the view's); true if shown. */
  markLibraryError(message) {
    if (/^options\.harmonics/.test(message)) {
      this.h.setError(message);
      return true;
    }
    return this.markErrorAt(message);
  }

  endRun(value) {
    this.cancelBtn.disabled = true;
    this.runBtn.disabled = false;
    this.progress.value = value;
  }

  renderSummary() {
    const v = this.visible();
    const text = v ? this.describe(v) : '';
    this.summary.textContent = text;
    this.summary.hidden = !text;
  }

  /** For the figures' CSV/JSON exports: the options and the result's scalar parts. */
  exportInfo(part = 0) {
    const v0 = this.visible();
    if (!v0) return null;
    const v = ExactOverlay.part(v0, part);
    const r = v.result;
    return {
      method: 'periodicResponse (harmonic balance of the exact equations)',
      forCurrentInputs: v.fresh,
      options: v.options,
      elapsedMs: Math.round(v0.parts?.[part] ?? v.elapsed),
      harmonics: r.harmonics, samples: r.samples, mode: r.mode, modes: r.modes, omegaMode: r.omegaMode,
      convergence: r.convergence ?? null,
      comparison: r.comparison ? { tolerance: r.comparison.tolerance, maxAbsDifference: r.comparison.maxAbsDifference, exceeds: r.comparison.exceeds } : null,
      branches: r.branches.map((b) => ({ kind: b.kind, nu: b.nu, parent: b.parent ?? null, points: b.bigOmega.length, stop: b.stop, steps: b.steps, rejected: b.rejected })),
      specialPoints: r.specialPoints,
      notes: r.notes,
    };
  }
}

/**
 * Runs of equal stability (true / false / null) of one branch, skipping points whose y is not
 * a finite number; consecutive runs share their boundary point.
 */
export function stabilityRuns3(x, y, stable) {
  const runs = [];
  let cur = null;
  for (let i = 0; i < x.length; i++) {
    const ok = Number.isFinite(x[i]) && Number.isFinite(y[i]);
    if (!ok) {
      cur = null;
      continue;
    }
    const s = stable[i] ?? null;
    if (!cur || cur.stable !== s) {
      const prev = cur;
      cur = { stable: s, x: [], y: [] };
      if (prev) cur.x.push(prev.x[prev.x.length - 1]), cur.y.push(prev.y[prev.y.length - 1]);
      runs.push(cur);
    }
    cur.x.push(x[i]);
    cur.y.push(y[i]);
  }
  return runs;
}

const STATE = (s) => (s === true ? 'stable' : s === false ? 'unstable' : 'stability not computed');

/**
 * Traces of every branch of a result: `x(b)`, `y(b)` give the arrays (y null: branch skipped).
 * One legend entry per stability state shown (stable, or stability not computed).
 */
export function exactTraces(result, { x, y, name, color = EXACT_COLOR, width = 2.2, legendgroup = 'exact', showlegend = true, hover, xa, ya }) {
  // one legend entry per stability state, the unstable one only when nothing is stable (the
  // legend's title says solid stable, dashed unstable)
  const anyStable = result.branches.some((b) => y(b) && Array.from(b.stable ?? []).some((v) => v === true));
  const shown = new Set(anyStable ? ['unstable'] : []);
  const out = [];
  result.branches.forEach((b, bi) => {
    const ys = y(b);
    if (!ys) return;
    for (const r of stabilityRuns3(x(b), ys, b.stable)) {
      const st = STATE(r.stable);
      const t = {
        type: 'scatter', mode: 'lines', x: r.x, y: r.y,
        name: `${name} (${st})`, legendgroup, showlegend: showlegend && !shown.has(st), legendrank: EXACT_RANK,
        line: { color, width, dash: r.stable === true ? 'solid' : r.stable === false ? 'dash' : 'dot' },
        hovertemplate: `${hover ?? name}, ${b.kind === 'subharmonic' ? `Ω/2 branch ${bi}` : 'Ω-periodic branch'}<br>%{x:.5g}, %{y:.5g}<extra>${st}</extra>`,
      };
      if (xa) t.xaxis = xa;
      if (ya) t.yaxis = ya;
      shown.add(st);
      out.push(t);
    }
  });
  return out;
}

/** Labelled markers of the special points: `x(b, i)`, `y(b, i)` of point i of branch b. NS
 * points (often many along a quasi-periodic stretch) are labelled only when there are few. */
export function exactSpecialTraces(result, { x, y, name = 'exact: special points', color = EXACT_COLOR, textColor = color, showlegend = true, legendgroup = 'exact-sp', xa, ya, textposition = 'top left' }) {
  const pts = result.specialPoints.map((s) => {
    const b = result.branches[s.branch];
    return { s, x: x(b, s.index), y: y(b, s.index) };
  }).filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y));
  if (!pts.length) return [];
  const manyNs = pts.filter((p) => p.s.kind === 'NS').length > 4;
  const t = {
    type: 'scatter', mode: 'markers+text', name, legendgroup, showlegend, legendrank: EXACT_RANK + 1,
    x: pts.map((p) => p.x), y: pts.map((p) => p.y), text: pts.map((p) => (manyNs && p.s.kind === 'NS' ? '' : specialLabel(p.s))), customdata: pts.map((p) => specialLabel(p.s)),
    textposition, textfont: { size: 10, color: textColor }, cliponaxis: false,
    marker: { symbol: pts.map((p) => SYMBOL[p.s.kind] ?? 'circle'), size: pts.map((p) => (p.s.kind === 'NS' ? 7 : 9)), color, line: { width: 1, color: '#fff' } },
    hovertemplate: `exact %{customdata}: %{x:.5g}, %{y:.4g}<extra></extra>`,
  };
  if (xa) t.xaxis = xa;
  if (ya) t.yaxis = ya;
  return [t];
}

/** CSV/JSON curves of a result: per branch the `columns(b)` and the special points. */
export function exactCurves(result, prefix, columns, special) {
  const curves = result.branches.map((b, i) => ({ name: `${prefix} exact branch ${i} (${b.kind})`, columns: { ...columns(b), stable: b.stable, maxMultiplier: b.maxMultiplier } }));
  if (result.specialPoints.length) {
    const sp = result.specialPoints;
    curves.push({ name: `${prefix} exact special points`, columns: { kind: sp.map((s) => s.kind), branch: sp.map((s) => s.branch), index: sp.map((s) => s.index), bigOmega: sp.map((s) => s.bigOmega), lambda: sp.map((s) => s.lambda), ...(special ? special(sp) : {}) } });
  }
  return curves;
}

/**
 * The comparison's Ω ranges as shaded bands (Plotly shapes) on the x axis `xref` of a subplot
 * whose y domain is `yref` ('paper' for a single plot); a range of zero width (one point) is
 * drawn `minWidth` wide.
 */
export function comparisonBands(comparison, { xref = 'x', yref = 'paper', minWidth = 6e-4, legend = false } = {}) {
  if (!comparison) return [];
  return comparison.exceeds.map(([a, b], i) => {
    const w = Math.max(0, minWidth - (b - a)) / 2;
    const sh = { type: 'rect', xref, yref, x0: a - w, x1: b + w, y0: 0, y1: 1, fillcolor: BAND, line: { width: 0 }, layer: 'below' };
    if (legend && i === 0) Object.assign(sh, { showlegend: true, name: `asymptotic off by > ${fmt(100 * comparison.tolerance, 3)} % (Ω ranges)`, legendgroup: 'exact-cmp' });
    return sh;
  });
}

/**
 * A thick translucent line over the asymptotic curve at the exact stable points where it is
 * off by more than the tolerance (gaps elsewhere).
 */
export function comparisonMarks(comparison, { showlegend = true } = {}) {
  if (!comparison || !comparison.bigOmega.length) return [];
  const tol = comparison.tolerance;
  const bad = comparison.relativeDifference.map((r) => r !== null && Math.abs(r) > tol);
  const y = comparison.asymptotic.map((a, i) => (bad[i] && a !== null ? a : null));
  if (!y.some((v) => v !== null)) return [];
  return [{
    type: 'scatter', mode: 'lines', name: `asymptotic off the exact stable branch by > ${fmt(100 * tol, 3)} %`, legendgroup: 'exact-cmp', showlegend,
    x: Array.from(comparison.bigOmega), y, connectgaps: false,
    line: { color: MARK, width: 9 }, hoverinfo: 'skip',
  }];
}

/** The comparison's Ω ranges sorted and merged where they overlap or touch: [[a, b], …]. */
export function mergedRanges(exceeds) {
  const out = [];
  for (const [a0, b0] of exceeds.map(([a, b]) => [Math.min(a, b), Math.max(a, b)]).sort((x, y) => x[0] - y[0])) {
    const last = out[out.length - 1];
    if (last && a0 <= last[1]) last[1] = Math.max(last[1], b0);
    else out.push([a0, b0]);
  }
  return out;
}

/**
 * "0.3000–0.3361, 0.3491" for the summary line: sorted, overlapping ranges merged; with `kmh`
 * (Ω → cable speed, engineering units) each range also in km/h.
 */
export function rangesText(exceeds, d = 4, kmh = null) {
  const one = (a, b, f, k) => (a === b ? fmt(f(a), k) : `${fmt(f(a), k)}–${fmt(f(b), k)}`);
  return mergedRanges(exceeds).map(([a, b]) => `${one(a, b, (x) => x, d)}${kmh ? ` (${one(a, b, kmh, 4)} km/h)` : ''}`).join(', ');
}

/** Where the comparison's largest |relative difference| is: { value, bigOmega } or null. */
export function largestDifference(comparison) {
  let best = null;
  comparison.relativeDifference.forEach((r, i) => {
    if (r !== null && Number.isFinite(r) && (!best || Math.abs(r) > Math.abs(best.value))) best = { value: r, bigOmega: comparison.bigOmega[i] };
  });
  return best;
}
