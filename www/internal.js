// 2:1 internal resonance view (paper §5.2, Figs. 8–12): force-response curves (log λ axis) and
// frequency-response curves of a_m and a_n with stability (solid / dashed) and the labelled
// special points, the ratio a_m/a_n (Fig. 9b) and the saturation values. Calls
// internalResonance(params, options); the paper's cases come from internalResonancePresets().
import { el, fmt, parseNumber } from './util.js';
import { PlotCard, branchTraces, plain } from './plot.js';
import { liftOffTrace, summaryText } from './rollers.js';
import { textField, selectField } from './controls.js';
import { numberInput, selectInput } from './url-state.js';
import { PAPER } from './excitation.js';
import { createInternalExact } from './internal-exact.js';
import { COMPARISON_WIDTH } from './exact.js';
import { validityWarnings, validitySummary } from './validity.js';

const BLACK = '#111';
const GREY = '#8c8c8c';

/**
 * Text positions of special-point labels: points sorted along x; a point close to the previous
 * one (within 4 % of the x span, on a log axis in decades) takes the next position of a cycle
 * around the marker, so that neighbouring labels do not overlap.
 */
export function labelPositions(xs, ys, logX) {
  const X = xs.map((x) => (logX ? Math.log10(Math.max(x, 1e-300)) : x));
  const span = Math.max(...X) - Math.min(...X) || 1;
  const Ymax = Math.max(...ys.map(Math.abs), 1e-300);
  const order = X.map((x, i) => i).sort((a, b) => X[a] - X[b]);
  const cycle = ['top center', 'bottom center', 'middle right', 'middle left', 'top right', 'bottom left', 'top left', 'bottom right'];
  const out = new Array(xs.length).fill('top center');
  let k = 0;
  for (let j = 0; j < order.length; j++) {
    const i = order[j];
    if (j > 0) {
      const prev = order[j - 1];
      const near = Math.abs(X[i] - X[prev]) < 0.04 * span && Math.abs(ys[i] - ys[prev]) < 0.15 * Ymax;
      k = near ? k + 1 : 0;
    }
    out[i] = cycle[k % cycle.length];
  }
  return out;
}

export function createInternalView(ctx) {
  const { lib } = ctx;
  const available = typeof lib.internalResonance === 'function';
  const presets = available && typeof lib.internalResonancePresets === 'function' ? lib.internalResonancePresets() : [];
  const panel = el('section', { class: 'view', id: 'view-internal', role: 'tabpanel', 'aria-labelledby': 'tab-internal' });
  const s = ctx.schedule;
  const controls = el('div', { class: 'controls' });
  const f = {
    m: textField(controls, { id: 'ir-m', label: 'mode m', placeholder: 'default', size: 4, onInput: s }),
    n: textField(controls, { id: 'ir-n', label: 'mode n ≈ 2m', placeholder: 'default', size: 4, onInput: s }),
    sigma2: textField(controls, { id: 'ir-sigma2', label: 'σ2 = ω_n − 2ω_m', placeholder: "model's", size: 8, onInput: s }),
    xi: textField(controls, { id: 'ir-xi', label: 'ξ', placeholder: 'default', size: 5, onInput: s }),
    sigma1: textField(controls, { id: 'ir-sigma1', label: 'force response at σ1', placeholder: 'default', size: 7, onInput: s }),
    lmin: textField(controls, { id: 'ir-lmin', label: 'λ min', placeholder: 'default', size: 7, onInput: s }),
    lmax: textField(controls, { id: 'ir-lmax', label: 'λ max', placeholder: 'default', size: 7, onInput: s }),
    lambda: textField(controls, { id: 'ir-lambda', label: 'frequency response at λ', placeholder: 'excitation λ', size: 8, onInput: s }),
    lrel: textField(controls, { id: 'ir-lrel', label: '… or at λ/λ*', placeholder: '—', size: 6, onInput: s, hint: "the load as a multiple of this model's saturation threshold λ* (the paper's λ* differs)" }),
    smin: textField(controls, { id: 'ir-smin', label: 'σ1 min', placeholder: 'default', size: 7, onInput: s }),
    smax: textField(controls, { id: 'ir-smax', label: 'σ1 max', placeholder: 'default', size: 7, onInput: s }),
  };
  const excited = selectField(controls, { id: 'ir-excited', label: 'excited mode', options: [['n', 'Ω ≈ ω_n (n excited)'], ['m', 'Ω ≈ ω_m (m excited)']], value: 'n', onChange: s });
  const yScale = selectField(controls, { id: 'ir-yscale', label: 'amplitude axis', options: [['auto', 'auto (log when the stable amplitudes span 3 decades or the exact overlay is drawn)'], ['linear', 'linear, scaled to the stable branches'], ['log', 'log']], value: 'auto', onChange: s });
  const presetSel = selectField(controls, { id: 'ir-preset', label: 'paper case', options: [['', '—'], ...presets.map((p) => [p.id, p.title])], value: '' });
  for (const [k, fld] of Object.entries(f)) ctx.url.add(`ir.${k}`, numberInput(fld.input, { def: '', allowEmpty: true, integer: k === 'm' || k === 'n' }));
  ctx.url.add('ir.excited', selectInput(excited.select, 'n'));
  ctx.url.add('ir.case', selectInput(presetSel.select, ''));
  ctx.url.add('ir.yscale', selectInput(yScale.select, 'auto'));
  for (const p of presets) ctx.internalPresets.push([`view=internal&ir.case=${p.id}&${presetFragment(p.options)}`, `${p.title} (2:1)`]);
  presetSel.select.addEventListener('change', () => {
    const p = presets.find((q) => q.id === presetSel.select.value);
    if (p) applyPreset(p.options);
    s();
  });

  function presetFragment(o) {
    const parts = [];
    if (o.m !== undefined) parts.push(`ir.m=${o.m}`);
    if (o.n !== undefined) parts.push(`ir.n=${o.n}`);
    if (o.excited) parts.push(`ir.excited=${o.excited}`);
    if (o.sigma2 !== undefined && o.sigma2 !== null) parts.push(`ir.sigma2=${o.sigma2}`);
    if (o.xi !== undefined) parts.push(`ir.xi=${o.xi}`);
    if (o.sigma1 !== undefined && o.sigma1 !== null) parts.push(`ir.sigma1=${o.sigma1}`);
    if (o.lambdaRange) parts.push(`ir.lmin=${o.lambdaRange[0]}`, `ir.lmax=${o.lambdaRange[1]}`);
    if (o.lambda !== undefined && o.lambda !== null) parts.push(`ir.lambda=${o.lambda}`);
    if (o.sigma1Range) parts.push(`ir.smin=${o.sigma1Range[0]}`, `ir.smax=${o.sigma1Range[1]}`);
    return parts.join('&');
  }
  function applyPreset(o) {
    for (const fld of Object.values(f)) fld.input.value = '';
    const set = (fld, v) => (fld.input.value = v === undefined || v === null ? '' : String(v));
    set(f.m, o.m);
    set(f.n, o.n);
    excited.select.value = o.excited ?? 'n';
    set(f.sigma2, o.sigma2);
    set(f.xi, o.xi);
    set(f.sigma1, o.sigma1);
    set(f.lambda, o.lambda);
    if (o.lambdaRange) {
      set(f.lmin, o.lambdaRange[0]);
      set(f.lmax, o.lambdaRange[1]);
    }
    if (o.sigma1Range) {
      set(f.smin, o.sigma1Range[0]);
      set(f.smax, o.sigma1Range[1]);
    }
  }

  const msg = el('p', { class: 'unavailable', id: 'ir-unavailable', hidden: available, text: 'internalResonance is not available in this build of the wasm package: rebuild it (scripts/serve.sh) with a library version that has it.' });
  const summary = el('p', { class: 'hint', id: 'ir-summary', 'aria-live': 'polite' });
  const grid = el('div', { class: 'grid' });
  // exact periodic responses (harmonic balance) in a worker; a result recomputes the view
  const exact = createInternalExact(ctx, { redraw: () => ctx.schedule() });
  panel.append(el('h2', { text: '2:1 internal resonance (paper §5.2)' }), msg, controls, summary, exact.element, grid);
  const force = new PlotCard(grid, { id: 'ir.force', title: 'Force response: a_m (black), a_n (grey) against λ (Figs. 8a, 9a, 10a, 11a, 12a)', height: 340, units: { xaxis: 'lambda' } });
  const freq = new PlotCard(grid, { id: 'ir.frequency', title: 'Frequency response: a_m (black), a_n (grey) against σ1 (Figs. 8b, 10b, 11b–c, 12b)', height: 340 });
  const ratio = new PlotCard(grid, { id: 'ir.ratio', title: 'Ratio a_m / a_n against λ (Fig. 9b)', height: 300, units: { xaxis: 'lambda' } });
  if (!available) for (const c of [force, freq, ratio]) c.setNote('Not available in this build.');

  function opt(fld, name, integer = false) {
    const t = fld.input.value.trim();
    if (t === '') {
      fld.setError(null);
      return undefined;
    }
    const v = parseNumber(t);
    const m = v === null ? `${name}: "${t}" is not a number` : integer && !Number.isInteger(v) ? `${name}: must be an integer` : null;
    fld.setError(m);
    if (m) throw Object.assign(new Error(m), { local: true });
    return v;
  }

  /** Library option errors name the option: show them at the matching field. */
  function markOption(message, kind) {
    const m = /^options\.([A-Za-z0-9]+)/.exec(message);
    const map = { m: f.m, n: f.n, sigma2: f.sigma2, xi: f.xi, sigma1: f.sigma1, lambda: f.lambda, lambdaRange: f.lmin, sigma1Range: f.smin, maxSteps: kind === 'force' ? f.lmax : f.smax };
    const fld = m && map[m[1]];
    if (fld) fld.setError(message);
    return !!fld;
  }

  /** `compared`: the exact overlay is drawn on this figure (the asymptotic curves thinner, as its comparison). */
  function curveTraces(r, xKey, compared = false, logY = false) {
    const tr = [];
    const curves = [];
    const width = compared ? COMPARISON_WIDTH : 2;
    r.branches.forEach((b, i) => {
      const x = xKey === 'param' ? b.param : b.bigOmega;
      const kind = plain(b.kind);
      tr.push(...branchTraces(x, b.am, b.stable, { name: 'a_m', hover: `a_m, ${kind} branch ${b.index}`, color: BLACK, legendgroup: 'am', showlegend: i === 0, width }));
      tr.push(...branchTraces(x, b.an, b.stable, { name: 'a_n', hover: `a_n, ${kind} branch ${b.index}`, color: GREY, legendgroup: 'an', showlegend: i === 0, width }));
      curves.push({ name: `branch ${b.index} (${b.kind})`, columns: { [r.parameter]: b.param, bigOmega: b.bigOmega, am: b.am, an: b.an, stable: b.stable, ...(b.rollers ? { liftOffMargin: b.rollers.margin, withinModel: b.rollers.valid } : {}) } });
    });
    // points where a roller's force reaches zero (first-order states): outside the model
    const lx = [];
    const ly = [];
    const lv = [];
    for (const b of r.branches) {
      if (!b.rollers) continue;
      const x = xKey === 'param' ? b.param : b.bigOmega;
      for (const [y] of [[b.am], [b.an]]) {
        lx.push(...x);
        ly.push(...y);
        lv.push(...b.rollers.valid);
      }
    }
    const lt = liftOffTrace(lx, ly, lv);
    if (lt) tr.push(lt);
    const sp = r.specialPoints ?? [];
    if (sp.length) {
      const label = (p) => plain(p.paperLabel ? `${p.label} (${p.paperLabel})` : p.label);
      // one label per point (on a_m; the a_n marker has the same name in its hover), placed
      // around the point in turn so that labels of neighbouring points do not overlap
      const positions = labelPositions(sp.map((p) => (xKey === 'param' ? p.param : p.bigOmega)), sp.map((p) => p.am), xKey === 'param' && r.parameter === 'lambda');
      // on a log axis a point with a_m = 0 (the single-mode branch) has no a_m marker: its
      // label goes on the a_n marker
      const on = sp.map((p) => (logY && !(p.am > 0) ? 'an' : 'am'));
      for (const [key, color] of [['am', BLACK], ['an', GREY]]) {
        tr.push({
          type: 'scatter', mode: key === 'am' || on.includes('an') ? 'markers+text' : 'markers', name: key === 'am' ? 'special points' : 'special points (a_n)', showlegend: key === 'am',
          x: sp.map((p) => (xKey === 'param' ? p.param : p.bigOmega)), y: sp.map((p) => p[key]),
          text: sp.map((p, i) => (on[i] === key ? label(p) : '')), customdata: sp.map(label), textposition: positions, textfont: { size: 10, color: '#c0392b' }, cliponaxis: false,
          marker: { symbol: sp.map((p) => (p.kind === 'LP' ? 'x' : p.kind === 'HB' ? 'star' : 'diamond')), size: 9, color: '#c0392b', line: { width: 1, color } },
          hovertemplate: '%{customdata}: %{x:.5g}, %{y:.4g}<extra></extra>',
        });
      }
      curves.push({ name: 'special points', columns: { kind: sp.map((p) => p.kind), label: sp.map((p) => p.label), paperLabel: sp.map((p) => p.paperLabel ?? ''), [r.parameter]: sp.map((p) => p.param), bigOmega: sp.map((p) => p.bigOmega), am: sp.map((p) => p.am), an: sp.map((p) => p.an) } });
    }
    return { tr, curves };
  }

  /**
   * The amplitude axis. Log: everything. Linear: scaled to the stable branches and the special
   * points (the unstable single-mode a_n grows to 1e3–1e4 at λ = 1–10 and would flatten the
   * saturation plateau, the growth of a_m and the special points onto the axis); what lies
   * above is clipped, and the figure's note says so.
   */
  const yAxis = (r, exactShown = false) => {
    let top = 0;
    let all = 0;
    let low = Infinity;
    for (const b of r.branches) {
      for (let j = 0; j < b.am.length; j++) {
        const v = Math.max(b.am[j], b.an[j]);
        all = Math.max(all, v);
        if (b.stable[j]) {
          top = Math.max(top, v);
          for (const w of [b.am[j], b.an[j]]) if (w > 1e-12) low = Math.min(low, w);
        }
      }
    }
    // with the exact overlay (at most λ = 1e−2, amplitudes ≤ ~1) a linear axis scaled to the
    // asymptotic branches up to λ = 10 pressed the exact curves and their labels onto the axis
    const mode = yScale.select.value === 'auto' ? ((top > 0 && top / low > 1e3) || exactShown ? 'log' : 'linear') : yScale.select.value;
    if (mode === 'log') return { axis: { type: 'log', title: { text: 'modal amplitude (log)' }, exponentformat: 'e' }, clipped: false };
    for (const p of r.specialPoints ?? []) top = Math.max(top, p.am, p.an);
    if (!(top > 0) || all <= 1.3 * top) return { axis: { title: { text: 'modal amplitude' }, rangemode: 'tozero' }, clipped: false };
    return { axis: { title: { text: 'modal amplitude' }, range: [0, 1.25 * top] }, clipped: true, top: 1.25 * top, all };
  };
  const clipNote = (y) => (y.clipped ? ` Amplitude axis scaled to the stable branches and special points (up to ${fmt(y.top, 3)}); unstable branches reach ${fmt(y.all, 3)} above it (log axis: all).` : '');

  function update(state) {
    if (!available) return;
    const { params, exc } = state;
    const base = {};
    const put = (k, v) => v !== undefined && (base[k] = v);
    put('m', opt(f.m, 'ir.m', true));
    put('n', opt(f.n, 'ir.n', true));
    put('sigma2', opt(f.sigma2, 'ir.sigma2'));
    put('xi', opt(f.xi, 'ir.xi'));
    base.excited = excited.select.value;
    const sigma1 = opt(f.sigma1, 'ir.sigma1');
    const lr = [opt(f.lmin, 'ir.lmin'), opt(f.lmax, 'ir.lmax')];
    const lam = opt(f.lambda, 'ir.lambda') ?? exc.lambda;
    const sr = [opt(f.smin, 'ir.smin'), opt(f.smax, 'ir.smax')];
    const pair = (a, fa, fb, name) => {
      if ((a[0] === undefined) !== (a[1] === undefined)) {
        (a[0] === undefined ? fa : fb).setError(`${name}: give both ends or neither`);
        throw new Error(`${name}: give both ends or neither`);
      }
      return a[0] === undefined ? undefined : a;
    };
    const fo = { ...base, sigma1: sigma1 ?? 0 };
    if (sigma1 === undefined) delete fo.sigma1;
    const lrange = pair(lr, f.lmin, f.lmax, 'ir.lambdaRange');
    if (lrange) fo.lambdaRange = lrange;
    const qo = { ...base, lambda: lam };
    const srange = pair(sr, f.smin, f.smax, 'ir.sigma1Range');
    if (srange) qo.sigma1Range = srange;
    let rf;
    let rq;
    const notes = [];
    let extended = null;
    try {
      rf = lib.internalResonance(params, fo);
      // The paper's λ ranges (presets, the default [1e-4, 1]) were set for the paper's λ*; this
      // model's λ* can lie below them, and then only unstable single-mode branches would be
      // drawn. Unless λ min was typed, the range is extended down to λ*/5 so that the
      // saturation and the two-mode branch show; the note gives the paper's range and λ/λ*.
      const lstar = rf.saturation?.lambdaStar;
      const lo = (fo.lambdaRange ?? rf.lambdaRange ?? [1e-4, 1])[0];
      const hi = (fo.lambdaRange ?? rf.lambdaRange ?? [1e-4, 1])[1];
      if (lstar > 0 && lstar < lo) {
        const typed = f.lmin.input.value.trim() !== '' && !presetSel.select.value;
        if (!typed) {
          const lo2 = Number((lstar / 5).toPrecision(1));
          const r2 = lib.internalResonance(params, { ...fo, lambdaRange: [lo2, hi] });
          extended = { from: lo, to: lo2, lstar };
          rf = r2;
        } else notes.push(`λ* = ${fmt(lstar, 3)} lies below λ min = ${fmt(lo, 3)}: lower λ min to see the saturation.`);
      }
    } catch (e) {
      if (!markOption(e.message, 'force')) throw e;
      notes.push(e.message);
    }
    // the frequency response's load as a multiple of λ* (presets keep the paper's λ; the note
    // says what that is in units of this model's λ*, and λ/λ* gives the equivalent load)
    const lrel = opt(f.lrel, 'ir.lrel');
    const lstarF = rf?.saturation?.lambdaStar;
    if (lrel !== undefined) {
      const m = f.lambda.input.value.trim() !== '' ? '… or at λ/λ*: give λ or λ/λ*, not both' : !(lrel > 0) ? '… or at λ/λ*: must be > 0' : !(lstarF > 0) ? '… or at λ/λ*: no saturation threshold λ* for these options (force response)' : null;
      f.lrel.setError(m);
      if (m) throw Object.assign(new Error(m), { local: true });
      qo.lambda = lrel * lstarF;
    }
    try {
      rq = lib.internalResonance(params, qo);
    } catch (e) {
      if (!markOption(e.message, 'frequency')) throw e;
      notes.push(e.message);
    }
    const r0 = rf ?? rq;
    if (r0) {
      const c = r0.coefficients ?? {};
      summary.textContent = `Modes ${r0.m} and ${r0.n}: ω_m = ${fmt(r0.omegaM, 5)}, ω_n = ${fmt(r0.omegaNModel, 5)}, σ2 used ${fmt(r0.sigma2, 4)} (model ${fmt(r0.sigma2Model, 4)}), ξ = ${fmt(r0.xi, 3)}, Λ_m = ${fmt(c.lambdaM, 4)}, Λ_n = ${fmt(c.lambdaN, 4)}, modal forces per λ ${fmt(r0.forcePerLambda?.[0], 4)}, ${fmt(r0.forcePerLambda?.[1], 4)}.` +
        (rf && rf.saturation ? ` Saturation: λ* = ${fmt(rf.saturation.lambdaStar, 4)} (F* = λ* fc = ${fmt((rf.saturation.lambdaStar * state.modal.forceScale) / 1e3, 4)} kN per roller), a_n* = ${fmt(rf.saturation.anSaturated, 4)}.` : '') +
        (rf && rf.rollerLoads ? ` ${summaryText(rf.rollerLoads, { what: 'Roller loads along the force response (first-order states)' })}` : '') +
        (rq && rq.rollerLoads ? ` ${summaryText(rq.rollerLoads, { what: 'Roller loads along the frequency response' })}` : '') +
        ((rf && rf.rollerLoads.invalidPoints) || (rq && rq.rollerLoads.invalidPoints) ? ' Orange ×: a roller’s force reaches zero there — the rope lifts off, outside the model.' : '') +
        (notes.length ? `\n${notes.join('\n')}` : '');
    } else summary.textContent = notes.join('\n');
    const wf = rf ? validityWarnings({ kind: 'internal', result: rf, state }) : [];
    const wq = rq ? validityWarnings({ kind: 'internal', result: rq, state, lambda: qo.lambda }) : [];
    force.setWarnings(wf);
    ratio.setWarnings(wf, { box: false }); // the force response's, said above it once
    freq.setWarnings(wq);
    ctx.rb.validity = { ...(ctx.rb.validity ?? {}), internalForce: wf, internalFrequency: wq };
    for (const [w, what] of [[wf, 'Force response'], [wq, 'Frequency response']]) if (w.length) summary.appendChild(el('span', { class: 'summary-warning', text: `⚠ ${what} ${validitySummary(w)}` }));
    exact.overlay.sync(state, { fo, rf, qo, rq });
    if (rf) {
      const ex = exact.traces('force');
      const yf = yAxis(rf, ex.tr.length > 0);
      const { tr, curves } = curveTraces(rf, 'param', ex.tr.length > 0, yf.axis.type === 'log');
      tr.push(...ex.tr);
      curves.push(...ex.curves);
      const shapes = [];
      const ann = [];
      if (rf.saturation) {
        shapes.push({ type: 'line', xref: 'x', yref: 'paper', x0: rf.saturation.lambdaStar, x1: rf.saturation.lambdaStar, y0: 0, y1: 1, line: { color: '#2e8b57', dash: 'dot', width: 1 } });
        ann.push({ x: Math.log10(rf.saturation.lambdaStar), xref: 'x', yref: 'paper', y: 1, yanchor: 'bottom', text: 'λ*', showarrow: false, font: { color: '#1e6b41', size: 10 } });
      }
      const ext = extended ? ` λ range extended from ${fmt(extended.from, 3)} (the paper's) down to ${fmt(extended.to, 3)}: this model's λ* = ${fmt(extended.lstar, 3)}; the paper's λ = 8.27e−3 and 0.21 are ${fmt(8.27e-3 / extended.lstar, 3)} and ${fmt(0.21 / extended.lstar, 3)} λ* here.` : '';
      force.setNote(`σ1 = ${fmt(rf.fixed, 4)}, excited: ${rf.excited}.${ext}${clipNote(yf)} ${exact.note('force')}`.trim());
      ctx.rb.internalExtended = extended;
      force.setHeight(ex.tr.length ? 440 : 340); // room for the exact legend
      force.render(tr, { xaxis: { type: 'log', title: { text: 'λ' }, exponentformat: 'e' }, yaxis: yf.axis, shapes, annotations: ann, legend: { orientation: 'h', y: -0.3, yanchor: 'top', font: { size: 10 } } },
        { parameters: params, options: { ...fo, exact: exact.exportInfo('force') }, curves });
      // Fig. 9b
      const rt = [];
      const rc = [];
      rf.branches.forEach((b, i) => {
        const x = [];
        const y = [];
        const st = [];
        b.param.forEach((p, j) => {
          const v = b.an[j] > 0 ? b.am[j] / b.an[j] : null;
          if (v !== null && Number.isFinite(v) && v > 0) {
            x.push(p);
            y.push(v);
            st.push(b.stable[j]);
          }
        });
        if (x.length) rt.push(...branchTraces(x, y, st, { name: 'a_m/a_n', hover: `a_m/a_n, ${plain(b.kind)} branch ${b.index}`, color: BLACK, legendgroup: 'r', showlegend: rt.length === 0 }));
        rc.push({ name: `branch ${b.index}`, columns: { lambda: x, ratio: y, stable: st } });
      });
      ratio.setNote(rt.length ? '' : 'No branch with both a_m and a_n nonzero in this range.');
      ratio.render(rt, {
        xaxis: { type: 'log', title: { text: 'λ' }, exponentformat: 'e' }, yaxis: { type: 'log', title: { text: 'a_m / a_n' }, exponentformat: 'e' },
        shapes: [{ type: 'line', xref: 'x', yref: 'paper', x0: PAPER.lambda, x1: PAPER.lambda, y0: 0, y1: 1, line: { color: '#555', dash: 'dash', width: 1 } }],
        annotations: [{ x: Math.log10(PAPER.lambda), xref: 'x', yref: 'paper', y: 1, yanchor: 'bottom', text: 'λ = 8.27×10⁻³ (§5.1)', showarrow: false, font: { size: 10 } }],
      }, { parameters: params, options: fo, curves: rc });
    }
    if (rq) {
      const ex = exact.traces('frequency');
      const yq = yAxis(rq, ex.tr.length > 0);
      const { tr, curves } = curveTraces(rq, 'param', ex.tr.length > 0, yq.axis.type === 'log');
      tr.push(...ex.tr);
      curves.push(...ex.curves);
      const rel = lstarF > 0 ? ` = ${fmt(rq.fixed / lstarF, 4)} λ* (this model's λ* = ${fmt(lstarF, 3)}; enter λ/λ* for an equivalent load)` : '';
      freq.setNote(`λ = ${fmt(rq.fixed, 4)}${rel}, excited: ${rq.excited}; Ω = ω_${rq.excited} + σ1.${clipNote(yq)} ${exact.note('frequency')}`.trim());
      freq.setHeight(ex.tr.length ? 440 : 340); // room for the exact legend
      freq.render(tr, { xaxis: { title: { text: 'σ1 = Ω − ω_excited' } }, yaxis: yq.axis, legend: { orientation: 'h', y: -0.3, yanchor: 'top', font: { size: 10 } } },
        { parameters: params, options: { ...qo, exact: exact.exportInfo('frequency') }, curves });
    }
  }

  return { id: 'internal', title: '2:1 internal resonance', panel, update, cards: [force, freq, ratio] };
}
