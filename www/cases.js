// Cases view: pin the current case as a baseline and compare (Δ and Δ% of every frequency and
// of Γ, the baseline's FRC overlaid), save a case to a JSON file and load it back (validated
// with the library's rules, messages in the page's words, nothing applied on an error), and a
// sensitivity plot: the natural frequencies against one chosen parameter.
import { el, fmt, cap, errorMessage } from './util.js';
import { PlotCard, COLORS, branchTraces } from './plot.js';
import { textField, selectField } from './controls.js';
import { numberInput, selectInput } from './url-state.js';
import { download } from './export.js';
import { FIELD_META, fieldLabel, pageMessage, flatFields } from './params.js';
import { parseQuantity, kmhFromOmega } from './units.js';

/** The case file format (save → load). */
export const CASE_FORMAT = 'roller-battery-case';
export const CASE_VERSION = 1;
const EXC_KEYS = { mode: '', lambda: '', xi: '', omega: '', lper: 'm', vmax: 'km/h' };
const GAMMA_MODES = [1, 2, 3, 4];
const NMODES = 8;

/** Parameters a sensitivity plot can vary (arrays are scaled as a whole). */
const SENS_FIELDS = ['cableTension', 'cableMass', 'spanLeft', 'spanRight', 'beamEi', 'beamMass', 'beamLength', 'mTb', 'phiR', 'contactStiffness', 'mP', 'mA', 'mB', 'dP', 'hP'];

/**
 * Check a parsed case file; returns { params, excitation } or throws an Error whose message
 * names the field ("case file: excitation.lambda: must be a number").
 */
export function validateCase(obj, lib) {
  const fail = (m) => {
    throw new Error(cap(`case file: ${m}`));
  };
  if (!obj || typeof obj !== 'object' || Array.isArray(obj)) fail('must be a JSON object');
  const allowed = ['format', 'version', 'case', 'name', 'saved', 'params', 'excitation'];
  for (const k of Object.keys(obj)) if (!allowed.includes(k)) fail(`unknown field "${cap(k, 40)}" (expected one of: ${allowed.join(', ')})`);
  if (obj.format !== CASE_FORMAT) fail(`format: must be "${CASE_FORMAT}" (got ${cap(JSON.stringify(obj.format) ?? 'nothing', 40)})`);
  if (obj.version !== CASE_VERSION) fail(`version: must be ${CASE_VERSION} (got ${cap(JSON.stringify(obj.version) ?? 'nothing', 20)})`);
  if (!obj.params || typeof obj.params !== 'object') fail('params: must be an object of parameters (as defaultParams())');
  try {
    lib.modal(obj.params); // the library's checks: every field, unknown keys, ranges
  } catch (e) {
    fail(pageMessage(errorMessage(e)));
  }
  const exc = obj.excitation ?? {};
  if (typeof exc !== 'object' || Array.isArray(exc)) fail('excitation: must be an object');
  for (const k of Object.keys(exc)) if (!Object.hasOwn(EXC_KEYS, k)) fail(`excitation: unknown field "${cap(k, 40)}" (expected one of: ${Object.keys(EXC_KEYS).join(', ')})`);
  const out = {};
  for (const [k, unit] of Object.entries(EXC_KEYS)) {
    if (exc[k] === undefined) continue;
    const v = exc[k];
    if (typeof v !== 'number' && typeof v !== 'string') fail(`excitation.${k}: must be a number${unit ? ` (or a text with a unit of ${unit})` : ''}`);
    const r = parseQuantity(String(v), unit);
    if (r.error) fail(`excitation.${k}: ${r.error}`);
    if (!(r.value > 0)) fail(`excitation.${k}: must be > 0 (got ${fmt(r.value, 6)})`);
    if (k === 'mode' && !Number.isInteger(r.value)) fail(`excitation.mode: must be a mode number ≥ 1 (got ${fmt(r.value, 6)})`);
    out[k] = r.value;
  }
  if (obj.case !== undefined && typeof obj.case !== 'string') fail('case: must be a case-study id');
  return { params: obj.params, excitation: out, caseId: obj.case };
}

export function createCasesView(ctx) {
  const { lib } = ctx;
  const panel = el('section', { class: 'view', id: 'view-cases', role: 'tabpanel', 'aria-labelledby': 'tab-cases' });
  const s = ctx.schedule;
  const actions = el('div', { class: 'controls' });
  const pinBtn = el('button', { type: 'button', id: 'pin-baseline', text: 'Pin the current case as baseline' });
  const clearBtn = el('button', { type: 'button', id: 'clear-baseline', text: 'Clear baseline', disabled: true });
  const saveBtn = el('button', { type: 'button', id: 'save-case', text: 'Save case (JSON)' });
  const fileInput = el('input', { type: 'file', id: 'load-case', accept: '.json,application/json' });
  const loadLabel = el('label', { for: 'load-case', class: 'ctl', text: 'Load a case file' });
  loadLabel.appendChild(fileInput);
  actions.append(pinBtn, clearBtn, saveBtn, loadLabel);
  const message = el('p', { class: 'error', id: 'case-message', role: 'alert', hidden: true });
  const status = el('p', { class: 'hint', id: 'baseline-status', 'aria-live': 'polite', text: 'No baseline pinned: pin the current case, change parameters, and this view shows what changed.' });
  const diff = el('ul', { class: 'hint', id: 'baseline-diff', hidden: true });
  const flags = el('p', { class: 'field-note', id: 'baseline-flags', hidden: true });
  const table = el('table', { id: 'compare-table' });
  const sens = el('div', { class: 'controls' });
  const sensField = selectField(sens, { id: 'sens-field', label: 'sensitivity of ω1..ω8 to', options: SENS_FIELDS.filter((k) => FIELD_META[k]).map((k) => [k, fieldLabel(k)]), value: 'cableTension', onChange: s });
  const sensRange = textField(sens, { id: 'sens-range', label: '± range', unit: '%', value: '50', size: 5, onInput: s });
  ctx.url.add('cs.field', selectInput(sensField.select, 'cableTension'));
  ctx.url.add('cs.range', numberInput(sensRange.input, { def: '50', min: 0 }));
  const grid = el('div', { class: 'grid' });
  panel.append(el('h2', { text: 'Cases: baseline, save and load, sensitivity' }), actions, message, status, diff, el('div', { class: 'table-wrap' }, [table]), flags, sens, grid);
  const frcCard = new PlotCard(grid, { id: 'cs.frc', title: 'FRC of the excited mode: current (colour) and baseline (grey)', height: 330, units: { xaxis: 'omega' } });
  const sensCard = new PlotCard(grid, { id: 'cs.sensitivity', title: 'Natural frequencies against one parameter', height: 360, units: { yaxis: 'hz' } });

  let baseline = null; // { label, params, exc, modal, gamma, frc }
  let last = null;

  function snapshot(state) {
    const { params, modal, exc } = state;
    const nl = lib.nonlinearity(params, { modes: GAMMA_MODES.filter((m) => m <= modal.omega.length) });
    let frc = null;
    try {
      frc = lib.primaryResonance(params, { mode: exc.mode, lambda: exc.lambda, xi: exc.xi, sigma: state.sigma(exc.mode) }); // (with the outputs: the roller loads)
    } catch {
      frc = null; // no modal force on this mode: the table still compares
    }
    return { params: structuredClone(params), exc: { ...exc }, tc: modal.tc, pairs: modal.ratios.pairs.filter((q) => q.order === 2).map((q) => ({ m: q.m, n: q.n, ratio: q.ratio })), omega: Array.from(modal.omega.slice(0, NMODES)), hz: Array.from(modal.freqHz.slice(0, NMODES)), gamma: nl.modes.map((m) => ({ mode: m.mode, one: m.gammaOneMode, full: m.gammaFull })), frc, label: ctx.caseLabel?.() ?? 'case' };
  }

  pinBtn.addEventListener('click', () => {
    const st = ctx.state();
    if (!st) return;
    baseline = snapshot(st);
    baseline.at = new Date().toISOString().slice(11, 19);
    clearBtn.disabled = false;
    ctx.baseline = baseline;
    ctx.rb.baseline = { label: baseline.label };
    s();
  });
  clearBtn.addEventListener('click', () => {
    baseline = null;
    ctx.baseline = null;
    clearBtn.disabled = true;
    ctx.rb.baseline = null;
    s();
  });
  saveBtn.addEventListener('click', () => {
    const st = ctx.state();
    if (!st) return;
    const x = st.exc;
    const file = { format: CASE_FORMAT, version: CASE_VERSION, case: ctx.caseName?.() ?? 'case', name: ctx.caseLabel?.() ?? '', saved: new Date().toISOString(), params: st.params, excitation: { mode: x.mode, lambda: x.lambda, xi: x.xi, omega: x.omega, lper: x.lper, vmax: x.vmax } };
    download(`roller-battery-${String(file.case).replace(/[^a-z0-9]+/gi, '-')}.case.json`, 'application/json', JSON.stringify(file, null, 1));
  });
  fileInput.addEventListener('change', async () => {
    const f = fileInput.files?.[0];
    if (!f) return;
    let text;
    try {
      if (f.size > 2e6) throw new Error(`case file: too large (${fmt(f.size / 1e6, 3)} MB; a case is a few kB)`);
      text = await f.text();
      let obj;
      try {
        obj = JSON.parse(text);
      } catch (e) {
        throw new Error(`case file: not JSON (${cap(e.message, 120)})`);
      }
      const c = validateCase(obj, lib);
      ctx.loadCase(c);
      message.hidden = true;
      message.textContent = '';
      ctx.rb.loadedCase = { ok: true, name: f.name };
    } catch (e) {
      message.textContent = `${cap(errorMessage(e))}\n(Nothing was changed.)`;
      message.hidden = false;
      ctx.rb.loadedCase = { ok: false, message: message.textContent };
    } finally {
      fileInput.value = '';
    }
  });

  const pct = (a, b) => (b !== 0 ? `${((100 * (a - b)) / Math.abs(b)).toFixed(3)} %` : '—');
  function drawTable(cur) {
    const rows = [];
    const head = baseline ? ['quantity', 'baseline', 'current', 'Δ', 'Δ%'] : ['quantity', 'current'];
    cur.omega.forEach((w, i) => {
      const b = baseline?.omega[i];
      rows.push([`ω${i + 1}`, b, w]);
      rows.push([`f${i + 1} [Hz]`, baseline?.hz[i], cur.hz[i]]);
    });
    cur.gamma.forEach((g, i) => {
      const b = baseline?.gamma.find((x) => x.mode === g.mode);
      rows.push([`Γ${g.mode} one-mode`, b?.one, g.one]);
      rows.push([`Γ${g.mode} full basis`, b?.full, g.full]);
    });
    const aMax = (r) => (r && r.aMax !== null && r.aMax !== undefined ? r.aMax : null);
    if (cur.frc || baseline?.frc) rows.push([`peak a of mode ${cur.exc.mode} (F/(ωC))`, aMax(baseline?.frc), aMax(cur.frc)]);
    // where it matters on the line: the folds, the first lift-off and overload as cable speeds
    const speed = (c, w) => (c && w !== null && w !== undefined ? kmhFromOmega(w, c.exc.lper, c.tc) : null);
    const folds = (c) => (c?.frc ? c.frc.folds.map((f) => f.bigOmega).sort((a, b) => a - b) : []);
    for (const i of [0, 1]) if (folds(cur)[i] !== undefined || folds(baseline)[i] !== undefined) rows.push([`fold ${i + 1}: Vc [km/h]`, speed(baseline, folds(baseline)[i]), speed(cur, folds(cur)[i])]);
    const first = (c, k) => c?.frc?.rollerLoads?.[k]?.param ?? null;
    for (const [k, what] of [['firstLiftOff', 'first lift-off'], ['firstOverload', 'first overload']]) {
      if (first(cur, k) !== null || first(baseline, k) !== null) rows.push([`${what}: Vc [km/h]`, speed(baseline, first(baseline, k)), speed(cur, first(cur, k))]);
    }
    table.replaceChildren(
      el('caption', { text: baseline ? `Current case against the baseline “${baseline.label}” pinned at ${baseline.at}` : 'Current case (pin a baseline to compare)' }),
      el('thead', {}, [el('tr', {}, head.map((h) => el('th', { scope: 'col', text: h })))]),
      el('tbody', {}, rows.map(([q, b, c]) => el('tr', {}, baseline
        ? [el('td', { text: q }), el('td', { class: 'num', text: fmt(b, 6) }), el('td', { class: 'num', text: fmt(c, 6) }), el('td', { class: 'num delta', text: b === undefined || b === null || c === null ? '—' : fmt(c - b, 4) }), el('td', { class: 'num delta-pct', text: b === undefined || b === null || c === null ? '—' : pct(c, b) })]
        : [el('td', { text: q }), el('td', { class: 'num', text: fmt(c, 6) })]))),
    );
  }

  /** What differs from the baseline (every parameter and excitation value), and a flag on a Γ
   * that changes by more than half when a near-2:1 pair involves its mode (the near-resonant
   * denominator ω_n − 2ω_m of the quadratic terms then drives Γ). */
  function drawDiff(cur) {
    diff.hidden = !baseline;
    flags.hidden = true;
    if (!baseline) return;
    const b = new Map(flatFields(baseline.params));
    const items = [];
    for (const [path, v] of flatFields(cur.params)) {
      const w = b.get(path);
      const vs = [].concat(v);
      const ws = [].concat(w);
      const changed = vs.map((x, i) => (x !== ws[i] ? i : -1)).filter((i) => i >= 0);
      if (!changed.length) continue;
      const num = (x) => (typeof x === 'number' ? String(Number(x.toPrecision(6))) : String(x));
      const one = (i) => `${num(ws[i])} → ${num(vs[i])}${typeof ws[i] === 'number' && ws[i] !== 0 && typeof vs[i] === 'number' ? ` (${pct(vs[i], ws[i])})` : ''}`;
      // an array scaled as a whole (to the 6 digits the inputs show) is said once
      items.push(Array.isArray(v) && changed.length === vs.length && vs.every((x, i) => typeof x === 'number' && ws[i] !== 0 && Math.abs(x / ws[i] / (vs[0] / ws[0]) - 1) < 1e-5)
        ? `${fieldLabel(path)}: every value ×${fmt(vs[0] / ws[0], 5)}`
        : `${Array.isArray(v) ? changed.map((i) => `${fieldLabel(path, i)}: ${one(i)}`).join('; ') : `${fieldLabel(path)}: ${one(0)}`}`);
    }
    for (const k of ['mode', 'lambda', 'xi', 'omega', 'lper']) if (cur.exc[k] !== baseline.exc[k]) items.push(`excitation ${k}: ${String(Number(baseline.exc[k].toPrecision(6)))} → ${String(Number(cur.exc[k].toPrecision(6)))}`);
    diff.replaceChildren(el('li', { text: items.length ? `What differs from the baseline (${items.length}):` : 'Nothing differs from the baseline.' }), ...items.slice(0, 40).map((t) => el('li', { text: t })));
    const big = cur.gamma.flatMap((g) => {
      const x = baseline.gamma.find((y) => y.mode === g.mode);
      return x ? [['full', 'full basis'], ['one', 'one-mode']].filter(([k]) => x[k] && Math.abs(g[k] / x[k] - 1) > 0.5).map(([k, basis]) => ({ mode: g.mode, basis, now: g[k], was: x[k] })) : [];
    });
    const why = big.map((g) => {
      const pair = cur.pairs.find((q) => q.m === g.mode || q.n === g.mode);
      return `Γ${g.mode} (${g.basis}) changes by ${pct(g.now, g.was)}${pair ? `: mode ${g.mode} is in the near-2:1 pair (${pair.m}, ${pair.n}) (ω${pair.n}/ω${pair.m} = ${fmt(pair.ratio, 4)}), likely what drives it: the pair's near-resonant denominator ω${pair.n} − 2ω${pair.m} in the quadratic terms turns a small change of the frequencies into a large one of Γ` : ''}`;
    });
    flags.textContent = why.length ? `⚑ ${why.join('. ')}.` : '';
    flags.hidden = !why.length;
  }

  function drawFrc(cur) {
    const tr = [];
    const curves = [];
    const add = (r, name, color, dash) => {
      if (!r) return;
      r.branches.forEach((b, j) => {
        const t = branchTraces(b.bigOmega, b.a, b.stable, { name, color, legendgroup: name, showlegend: j === 0 });
        if (dash) t.forEach((x) => (x.line.dash = x.line.dash === 'solid' ? 'dot' : 'dashdot'));
        tr.push(...t);
        curves.push({ name: `${name} branch ${b.index + 1}`, columns: { bigOmega: b.bigOmega, a: b.a, stable: b.stable } });
      });
    };
    if (baseline) add(baseline.frc, 'baseline', '#8c8c8c', true);
    add(cur.frc, 'current', COLORS[1], false);
    frcCard.setNote(cur.frc ? '' : `Mode ${cur.exc.mode} has no modal force: no FRC.`);
    frcCard.render(tr, { xaxis: { title: { text: 'Ω' } }, yaxis: { title: { text: 'modal amplitude a' }, rangemode: 'tozero' } }, { parameters: cur.params, options: { baseline: baseline ? { parameters: baseline.params, excitation: baseline.exc } : null, excitation: cur.exc }, curves });
  }

  function drawSensitivity(state) {
    const key = sensField.select.value;
    const r = parseQuantity(sensRange.input.value, '');
    const range = r.error ? null : r.value;
    if (range === null || !(range > 0 && range < 100)) {
      sensRange.setError('± range: must be a number in (0, 100) %');
      throw Object.assign(new Error('± range: must be a number in (0, 100) %'), { local: true });
    }
    sensRange.setError(null);
    const base = state.params[key];
    const n = 21;
    const xs = [];
    const ws = Array.from({ length: NMODES }, () => []);
    let skipped = 0;
    let firstError = null;
    for (let i = 0; i < n; i++) {
      const f = 1 - range / 100 + (2 * range * i) / (100 * (n - 1));
      const p = structuredClone(state.params);
      p[key] = Array.isArray(base) ? base.map((v) => v * f) : base * f;
      try {
        const m = lib.modal(p);
        xs.push(Array.isArray(base) ? f : base * f);
        for (let s2 = 0; s2 < NMODES; s2++) ws[s2].push(m.omega[s2]);
      } catch (e) {
        skipped += 1;
        firstError = firstError ?? pageMessage(errorMessage(e));
      }
    }
    const tr = ws.map((y, s2) => ({ type: 'scatter', mode: 'lines+markers', name: `ω${s2 + 1}`, x: xs, y, line: { color: COLORS[s2 % COLORS.length], width: 2 }, marker: { size: 4 } }));
    const unit = FIELD_META[key]?.unit ?? '';
    const xTitle = Array.isArray(base) ? `${fieldLabel(key)}: factor on every element` : `${fieldLabel(key)} [${unit}]`;
    const x0 = Array.isArray(base) ? 1 : base;
    sensCard.setNote(`${fieldLabel(key)} varied by ±${fmt(range, 3)} % about the current value (${Array.isArray(base) ? 'every element scaled' : fmt(base, 6)}; grey line), 21 points, linear modes.${skipped ? ` ${skipped} point(s) outside the parameter's range were left out (${firstError}).` : ''}`);
    sensCard.render(tr, { xaxis: { title: { text: xTitle } }, yaxis: { title: { text: 'ω (nondimensional)' } }, shapes: [{ type: 'line', xref: 'x', yref: 'paper', x0, x1: x0, y0: 0, y1: 1, line: { color: '#999', dash: 'dot', width: 1 } }] },
      { parameters: state.params, options: { field: key, rangePercent: range }, curves: [{ name: 'sensitivity', columns: { [key]: xs, ...Object.fromEntries(ws.map((y, s2) => [`omega${s2 + 1}`, y])) } }] });
  }

  function update(state) {
    const cur = snapshot(state);
    last = cur;
    status.textContent = baseline ? `Baseline: ${baseline.label} (pinned at ${baseline.at}). Current: ${cur.label}.` : 'No baseline pinned: pin the current case, change parameters, and this view shows what changed.';
    drawTable(cur);
    drawDiff(cur);
    drawFrc(cur);
    drawSensitivity(state);
  }

  return { id: 'cases', title: 'Cases', panel, update, cards: [frcCard, sensCard], last: () => last };
}
