// Primary resonance view (paper §5.1): FRCs of the modal amplitude and of the e2 displacements
// of P8, A2, B1, C (Fig. 6a–d) with stable branches solid, unstable dashed, folds marked and the
// time-integration sweep overlaid as it arrives; the two configurations in the multistable
// range (Fig. 6e–f); the unstable regions and the fold loci against ξ (Fig. 7).
import { el, fmt, parseNumber, parseList, plainMessage } from './util.js';
import { PlotCard, COLORS, branchTraces } from './plot.js';
import { engineering } from './units.js';
import { validityWarnings, validitySummary } from './validity.js';
import { textField, selectField } from './controls.js';
import { numberInput, selectInput } from './url-state.js';
import { batteryGeometry, configuration, maxDisplacement, span } from './geometry.js';
import { DrawingCard } from './drawing.js';
import { SweepRunner } from './sweep.js';
import { PAPER } from './excitation.js';
import { createPrimaryExact, lostRope } from './primary-exact.js';
import { EXACT_COLOR, COMPARISON_WIDTH } from './exact.js';
import { liftOffTrace, sweepPointLoads } from './rollers.js';

// colour-blind safe (Okabe–Ito and Tol colours, in the order that keeps them apart under deuteranopia,
// protanopia and tritanopia), each ≥ 3:1 against white; each ξ also has its own dash (xiStyle)
const XI_COLORS = ['#0072B2', '#D55E00', '#000000', '#882255', '#332288', '#999933', '#CC79A7', '#009E73'];

const OUTPUTS = [['p8', 'P8', 'a'], ['a2', 'A2', 'b'], ['b1', 'B1', 'c'], ['c', 'C', 'd']];

/** Where the branches cross Ω: [{ a, stable, branch, index }], by linear interpolation. */
export function crossings(branches, omega) {
  const out = [];
  for (const b of branches) {
    const W = b.bigOmega;
    for (let i = 0; i + 1 < W.length; i++) {
      const d0 = W[i] - omega;
      const d1 = W[i + 1] - omega;
      if (d0 === 0 || d0 * d1 < 0) {
        const t = d0 === d1 ? 0 : d0 / (d0 - d1);
        out.push({ a: b.a[i] + t * (b.a[i + 1] - b.a[i]), stable: b.stable[i] && b.stable[i + 1], branch: b.index, index: i });
      }
    }
  }
  return out.sort((x, y) => x.a - y.a);
}

export function createPrimaryView(ctx) {
  const panel = el('section', { class: 'view', id: 'view-primary', role: 'tabpanel', 'aria-labelledby': 'tab-primary' });
  const controls = el('div', { class: 'controls' });
  const s = ctx.schedule;
  const smin = textField(controls, { id: 'pr-smin', label: 'σ min', placeholder: 'library default', onInput: s });
  const smax = textField(controls, { id: 'pr-smax', label: 'σ max', placeholder: 'library default', onInput: s });
  const basis = selectField(controls, { id: 'pr-basis', label: 'Γ basis', options: [['full', 'full modal basis'], ['oneMode', 'one-mode projection']], value: 'full', onChange: s });
  const xis = textField(controls, { id: 'pr-xis', label: 'Fig. 7a: ξ values', value: '1,0.5', size: 10, onInput: s });
  const xisLoci = textField(controls, { id: 'pr-xisloci', label: 'Fig. 7b: ξ values', placeholder: 'library default', size: 16, onInput: s });
  ctx.url.add('pr.smin', numberInput(smin.input, { def: '', allowEmpty: true }));
  ctx.url.add('pr.smax', numberInput(smax.input, { def: '', allowEmpty: true }));
  ctx.url.add('pr.basis', selectInput(basis.select, 'full'));
  ctx.url.add('pr.xis', numberInput(xis.input, { def: '1,0.5', count: 'any', min: 0 }));
  ctx.url.add('pr.xisloci', numberInput(xisLoci.input, { def: '', count: 'any', min: 0, allowEmpty: true }));
  const summary = el('p', { class: 'hint', id: 'pr-summary', 'aria-live': 'polite' });

  // time sweep panel
  const sweepBox = el('div', { class: 'controls', id: 'sweep-controls', role: 'group', 'aria-label': 'Time-integration sweep' });
  const sw = {
    wmin: textField(sweepBox, { id: 'sw-wmin', label: 'Ω min', placeholder: 'FRC window' }),
    wmax: textField(sweepBox, { id: 'sw-wmax', label: 'Ω max', placeholder: 'FRC window' }),
    n: textField(sweepBox, { id: 'sw-n', label: 'frequencies', placeholder: 'library default', size: 7 }),
    periods: textField(sweepBox, { id: 'sw-periods', label: 'periods each', value: '500', size: 7, hint: 'paper protocol: 500' }),
    spp: textField(sweepBox, { id: 'sw-spp', label: 'steps/period', value: '40', size: 6, hint: 'paper protocol: T/40 (12 % low next to the peak; 320 converges to 0.2 %)' }),
    lambda: textField(sweepBox, { id: 'sw-lambda', label: 'λ', placeholder: 'excitation λ', size: 8 }),
    early: textField(sweepBox, { id: 'sw-early', label: 'early stop tol.', placeholder: 'none (paper)', size: 8 }),
  };
  const dir = selectField(sweepBox, { id: 'sw-dir', label: 'direction', options: [['both', 'up then down'], ['parallel', 'up ∥ down (2 workers, down from rest)'], ['up', 'up'], ['down', 'down']], value: 'both' });
  const load = selectField(sweepBox, { id: 'sw-load', label: 'load', options: [['rollers', 'at the rollers (model)'], ['mode', 'on mode m only (single-mode theory)']], value: 'rollers' });
  const runBtn = el('button', { type: 'button', class: 'primary', id: 'sweep-run', text: 'Run sweep' });
  const cancelBtn = el('button', { type: 'button', id: 'sweep-cancel', text: 'Cancel', disabled: true });
  const clearBtn = el('button', { type: 'button', id: 'sweep-clear', text: 'Clear points' });
  sweepBox.append(runBtn, cancelBtn, clearBtn);
  for (const [k, f] of Object.entries(sw)) ctx.url.add(`sw.${k}`, numberInput(f.input, { def: f.input.value, allowEmpty: true, integer: ['n', 'periods', 'spp'].includes(k) }));
  ctx.url.add('sw.dir', selectInput(dir.select, 'both'));
  ctx.url.add('sw.load', selectInput(load.select, 'rollers'));
  load.select.addEventListener('change', () => ctx.writeUrl?.());
  for (const f of Object.values(sw)) f.input.addEventListener('input', () => ctx.writeUrl?.());
  dir.select.addEventListener('change', () => ctx.writeUrl?.());
  const progress = el('progress', { id: 'sweep-progress', max: '1', value: '0', 'aria-label': 'sweep progress' });
  const sweepStatus = el('span', { class: 'sweep-status', id: 'sweep-status', role: 'status', text: 'No sweep run yet.' });
  // exact periodic responses (harmonic balance) in a worker, drawn over the FRCs
  const exact = createPrimaryExact(ctx, { last: () => last, load: load.select, redraw: () => { drawFrcs(); redrawConfigurations(); ctx.invalidate?.('loads'); ctx.exactChanged?.(); } });

  const g1 = el('div', { class: 'grid' });
  const g2 = el('div', { class: 'grid' });
  const g3 = el('div', { class: 'grid' });
  panel.append(
    el('h2', { text: 'Primary resonance Ω ≈ ω_m (paper §5.1)' }), controls, summary, exact.element, g1,
    el('h3', { text: 'Time integration of the exact equations (runs in a Web Worker)' }),
    el('p', { class: 'hint', text: 'Sweep protocol of the paper: state carried to the next Ω, up then down (or both at once in two workers; the down sweep then starts from rest). Points appear on the curves above as each frequency ends; the states of the last period at the grid Ω nearest to the excitation Ω are drawn, dashed, on the configurations below. At the paper’s λ the sweeps show the jump and the hysteresis; the README reports how far they are from the single-mode FRC: the roller loads also drive modes 2 and 3, and the load “on mode m only” applies the single-mode theory’s forcing instead.' }),
    sweepBox, el('div', { class: 'controls' }, [progress, sweepStatus]),
    el('h3', { text: 'Configurations at the excitation Ω (Fig. 6e–f)' }), g2,
    el('h3', { text: 'Damping and unstable regions (Fig. 7)' }), g3,
  );
  // Fig. 6a–d over two grid columns on a wide screen (its four panels need the width), stacked below NARROW_PX
  const frc = new PlotCard(g1, { id: 'pr.frc', title: 'Modal amplitude a (FRC, eq. 33)', height: 330, units: { xaxis: 'omega' } });
  // on a phone the four panels are stacked (a 2×2 grid of 150 px panels overlaps itself)
  const stacked = (layout) => ({ layout: { ...layout, xaxis3: { ...layout.xaxis3, title: undefined }, grid: { ...layout.grid, rows: 4, columns: 1, ygap: 0.1 } }, height: 4 * 230 });
  const outputs = new PlotCard(g1, { id: 'pr.outputs', title: 'Peak e2 displacements of P8, A2, B1, C (Fig. 6a–d)', height: 440, narrow: stacked, span: 2, units: { xaxis: 'omega', xaxis2: 'omega', xaxis3: 'omega', xaxis4: 'omega', yaxis: 'length', yaxis2: 'length', yaxis3: 'length', yaxis4: 'length' } });
  const confLow = new DrawingCard(g2, { id: 'pr.confLow', title: 'Low-amplitude response (Fig. 6e)', height: 260 });
  const confHigh = new DrawingCard(g2, { id: 'pr.confHigh', title: 'High-amplitude response (Fig. 6f)', height: 260 });
  for (const c of [confLow, confHigh]) {
    c.animBtn = el('button', { type: 'button', class: 'small animate', 'aria-pressed': 'false', text: 'Animate', 'aria-label': `Animate over one period: ${c.title}` });
    c.animBtn.addEventListener('click', () => toggleConfAnimation());
    c.tools.prepend(c.animBtn);
  }
  const fig7a = new PlotCard(g3, { id: 'pr.fig7a', title: 'FRCs and unstable regions for the ξ values (Fig. 7a)', height: 330, units: { xaxis: 'omega' } });
  const fig7b = new PlotCard(g3, { id: 'pr.fig7b', title: 'Fold loci for the ξ values (Fig. 7b)', height: 330, units: { xaxis: 'omega' } });

  let last = null; // { state, result, renders: Map(card → [traces, layout, data]) }
  let sweep = { points: [], key: null };

  function num(f, name, { allowEmpty = true, integer = false, positive = false } = {}) {
    const t = f.input.value.trim();
    if (t === '' && allowEmpty) {
      f.setError(null);
      return undefined;
    }
    const v = parseNumber(t);
    let m = v === null ? `${name}: "${t}" is not a number` : integer && !Number.isInteger(v) ? `${name}: must be an integer` : positive && !(v > 0) ? `${name}: must be > 0` : null;
    f.setError(m);
    if (m) throw Object.assign(new Error(m), { local: true });
    return v;
  }

  // names of sweep results under the load on mode m only
  const modeLoadTag = (load, paren = true) => (load === 'mode' ? (paren ? ' (load on mode m only)' : ' load on mode m only') : '');

  function frcTraces(r, key, xa, ya, showlegend) {
    const tr = [];
    const curves = [];
    const ax = (t) => ({ ...t, xaxis: xa, yaxis: ya });
    // one legend entry for the asymptotic curve (its branches in one colour, the branch in the
    // hover): one entry per kind of curve, not per branch
    let asymShown = false;
    r.branches.forEach((b) => {
      const y = key === 'a' ? b.a : b.outputs ? b.outputs[key] : null;
      if (!y) return;
      // the comparison of the exact overlay when it is drawn: thinner, listed after it
      tr.push(...branchTraces(b.bigOmega, y, b.stable, { name: 'asymptotic (eq. 33)', hover: `asymptotic (eq. 33), branch ${b.index + 1}`, legendgroup: 'asymptotic', color: COLORS[0], showlegend: showlegend && !asymShown, width: exact.overlay.visible() ? COMPARISON_WIDTH : 2 }).map(ax));
      asymShown = true;
      curves.push({ name: `${key} branch ${b.index + 1}`, columns: { bigOmega: b.bigOmega, sigma: b.sigma, [key]: y, stable: b.stable, ...(b.rollers ? { liftOffMargin: b.rollers.margin, withinModel: b.rollers.valid } : {}) } });
    });
    // points where a roller's force reaches zero: outside the model, marked
    const lo = [];
    r.branches.forEach((b) => {
      const y = key === 'a' ? b.a : b.outputs ? b.outputs[key] : null;
      if (y && b.rollers) lo.push([b.bigOmega, y, b.rollers.valid]);
    });
    const ex0 = exact.visible();
    // under unilateral contact the exact curve is the model where a roller lifts off: no mark
    // on it (the asymptotic and bilateral curves keep theirs)
    if (ex0 && ex0.fresh) {
      for (const b of [...(ex0.meta.contact !== 'unilateral' ? ex0.result.branches : []), ...(ex0.bilateral?.branches ?? [])]) {
        const y = key === 'a' ? b.amplitude : b.outputs ? b.outputs[key] : null;
        if (y && b.rollers) lo.push([b.bigOmega, y, b.rollers.valid]);
      }
    }
    if (r.rollerLoads) {
      const pts = sweep.points.map((p) => [p, sweepPointLoads(r.rollerLoads, p)]).filter(([, q]) => q);
      if (pts.length) lo.push([pts.map(([p]) => p.bigOmega), pts.map(([p]) => (key === 'a' ? p.modalAmplitude : p[key])), pts.map(([, q]) => q.valid)]);
    }
    const flat = lo.reduce((acc, [x, y, v]) => { acc[0].push(...x); acc[1].push(...y); acc[2].push(...v); return acc; }, [[], [], []]);
    const lt = liftOffTrace(flat[0], flat[1], flat[2], { showlegend });
    if (lt) tr.push(ax(lt));
    if (key === 'a') {
      const bw = r.backboneSigma.map((x) => r.modulation.omega + x);
      tr.push(ax({ type: 'scatter', mode: 'lines', name: 'backbone', x: bw, y: r.backboneA, line: { color: '#555', dash: 'dot', width: 1.5 } }));
      curves.push({ name: 'backbone', columns: { bigOmega: bw, a: r.backboneA } });
    }
    const fx = [];
    const fy = [];
    for (const f of r.folds) {
      const b = r.branches.find((q) => q.index === f.branch);
      const y = key === 'a' ? f.a : b && b.outputs ? b.outputs[key][f.index] : null;
      if (y === null || y === undefined) continue;
      fx.push(f.bigOmega);
      fy.push(y);
    }
    if (fx.length) {
      tr.push(ax({ type: 'scatter', mode: 'markers+text', name: 'asymptotic folds', showlegend, x: fx, y: fy, text: fx.map((_, i) => `F${i + 1}`), textposition: 'middle right', marker: { symbol: 'x', size: 10, color: '#000' }, hovertemplate: 'fold Ω=%{x:.5g}, %{y:.4g}<extra></extra>' }));
      curves.push({ name: `${key} folds`, columns: { bigOmega: fx, [key]: fy } });
    }
    const ex = exact.traces(key, xa, ya, showlegend);
    tr.unshift(...ex.under);
    tr.push(...ex.tr);
    curves.push(...ex.curves);
    const annotations = ex.annotations ?? [];
    for (const [d, sym, color] of [['up', 'triangle-up', '#666'], ['down', 'triangle-down', '#111']]) {
      const pts = sweep.points.filter((p) => p.direction === d);
      if (!pts.length) continue;
      const ys = pts.map((p) => (key === 'a' ? p.modalAmplitude : p[key]));
      tr.push(ax({ type: 'scatter', mode: 'markers', name: `time integration, ${d}${modeLoadTag(sweep.load)}`, showlegend, x: pts.map((p) => p.bigOmega), y: ys, marker: { symbol: sym, size: 7, color, opacity: 0.8 }, hovertemplate: `sweep ${d}: Ω=%{x:.5g}, %{y:.4g}<extra></extra>` }));
      curves.push({ name: `${key} time integration ${d}${modeLoadTag(sweep.load, false)}`, columns: { bigOmega: pts.map((p) => p.bigOmega), [key]: ys } });
    }
    return { tr, curves, annotations };
  }

  function drawFrcs() {
    if (!last) return;
    const { r, state, opts } = last;
    const exc = state.exc;
    const lines = (xref) => [
      { type: 'line', xref, yref: 'paper', x0: PAPER.omegaMultistable, x1: PAPER.omegaMultistable, y0: 0, y1: 1, line: { color: '#aaa', width: 1, dash: 'dashdot' } },
      { type: 'line', xref, yref: 'paper', x0: exc.omega, x1: exc.omega, y0: 0, y1: 1, line: { color: '#2e8b57', width: 1.5, dash: 'dot' } },
    ];
    const sweepNote = sweep.points.length && sweep.key !== last.key ? 'Sweep points were computed for other parameters.' : '';
    const lineNote = `Green dotted: the excitation Ω = ${fmt(exc.omega, 5)}; grey dash-dot: the paper's Ω = 0.3623 (Fig. 6e–f).`;
    const a = frcTraces(r, 'a', 'x', 'y', true);
    // a pinned baseline (Cases view): its FRC under the current one, grey
    const bl = ctx.baseline?.frc;
    if (bl) {
      bl.branches.forEach((b, j) => {
        const t = branchTraces(b.bigOmega, b.a, b.stable, { name: `baseline (${ctx.baseline.label})`, color: '#9a9a9a', legendgroup: 'baseline', showlegend: j === 0, width: 1.5 });
        t.forEach((x) => (x.line.dash = x.line.dash === 'solid' ? 'dot' : 'dashdot'));
        a.tr.unshift(...t);
        a.curves.push({ name: `baseline branch ${b.index + 1}`, columns: { bigOmega: b.bigOmega, a: b.a, stable: b.stable } });
      });
    }
    frc.setNote([lineNote, sweepNote, exact.note()].filter(Boolean).join(' '));
    // taller with the exact overlay: its legend entries would squeeze the plot
    frc.setHeight(exact.overlay.visible() ? 450 : 330);
    frc.render(a.tr, {
      ...(exact.overlay.visible() ? { legend: { orientation: 'h', y: -0.2, yanchor: 'top', font: { size: 10 } } } : {}),
      xaxis: { title: { text: 'Ω' } }, yaxis: { title: { text: 'modal amplitude a' }, rangemode: 'tozero' },
      shapes: [...exact.shapes('x', 'paper'), ...lines('x')], annotations: a.annotations, margin: { l: 60, r: 10, t: 16, b: 44 },
    }, { parameters: state.params, options: { ...opts, exact: exact.exportInfo() }, curves: a.curves });
    // Fig. 6a–d: one figure, four panels
    const tr = [];
    const curves = [];
    const layout = { grid: { rows: 2, columns: 2, pattern: 'independent', xgap: 0.2, ygap: 0.22 }, margin: { l: 56, r: 10, t: 24, b: 44 }, annotations: [], shapes: [] };
    OUTPUTS.forEach(([k, name, fig], i) => {
      const sfx = i === 0 ? '' : String(i + 1);
      const t = frcTraces(r, k, `x${sfx}`, `y${sfx}`, i === 0);
      tr.push(...t.tr);
      curves.push(...t.curves);
      layout.annotations.push(...t.annotations);
      // the Ω title under the bottom row only: in the gap above a panel it would run into it
      layout[`xaxis${sfx}`] = i >= 2 ? { title: { text: 'Ω', standoff: 2 } } : {};
      layout[`yaxis${sfx}`] = { title: { text: `${name}: |u·e2| [Lhb]`, standoff: 2 }, rangemode: 'tozero', exponentformat: 'e' };
      layout.shapes.push(...exact.shapes(`x${sfx}`, `y${sfx} domain`), ...lines(`x${sfx}`));
      layout.annotations.push({ xref: `x${sfx} domain`, yref: `y${sfx} domain`, x: 0.98, y: 1.0, xanchor: 'right', yanchor: 'bottom', showarrow: false, text: `(${fig}) ${name}`, font: { size: 11 } });
    });
    outputs.setNote([sweepNote, exact.note(true)].filter(Boolean).join(' '));
    outputs.render(tr, layout, { parameters: state.params, options: { ...opts, exact: exact.exportInfo() }, curves });
  }

  /** In engineering units: the largest stable P8 displacement [mm], its acceleration [m/s²], where. */
  function engineeringLine(state, r) {
    if (!engineering()) return '';
    const { modal, exc } = state;
    let best = null;
    for (const b of r.branches) {
      const y = b.outputs?.p8;
      if (!y) continue;
      for (let j = 0; j < y.length; j++) if (b.stable[j] && (!best || y[j] > best.u)) best = { u: y[j], w: b.bigOmega[j] };
    }
    if (!best) return '';
    const mm = best.u * modal.lengthScale * 1e3;
    const acc = (best.w / modal.tc) ** 2 * best.u * modal.lengthScale;
    const kmh = (best.w * exc.lper * 3.6) / (2 * Math.PI * modal.tc);
    return ` Largest stable P8 displacement ${fmt(mm, 4)} mm (peak acceleration ${fmt(acc, 4)} m/s²) at Vc = ${fmt(kmh, 4)} km/h, ${fmt(best.w / (2 * Math.PI * modal.tc), 4)} Hz; F = ${fmt((exc.lambda * modal.forceScale) / 1e3, 4)} kN per roller.`;
  }

  function update(state) {
    const { lib } = ctx;
    const { params, exc } = state;
    const sig = [num(smin, 'pr.smin'), num(smax, 'pr.smax')];
    const xiList = parseList(xis.input.value);
    if (!xiList || xiList.some((x) => x < 0)) {
      xis.setError('pr.xis: must list numbers ≥ 0 separated by commas');
      throw Object.assign(new Error('pr.xis: must list numbers ≥ 0'), { local: true });
    }
    xis.setError(null);
    let lociXi;
    if (xisLoci.input.value.trim()) {
      lociXi = parseList(xisLoci.input.value);
      if (!lociXi) {
        xisLoci.setError('pr.xisloci: must list numbers separated by commas');
        throw new Error('pr.xisloci: must list numbers');
      }
    }
    xisLoci.setError(null);
    // the default window follows ω_m (sigma.js); the placeholders say which it is
    const sigma0 = state.sigma(exc.mode);
    smin.input.placeholder = `${fmt(sigma0[0], 3)} (default)`;
    smax.input.placeholder = `${fmt(sigma0[1], 3)} (default)`;
    const opts = { mode: exc.mode, lambda: exc.lambda, xi: exc.xi, basis: basis.select.value, sigma: sigma0 };
    if (sig[0] !== undefined || sig[1] !== undefined) {
      if (sig[0] === undefined || sig[1] === undefined) {
        const f = sig[0] === undefined ? smin : smax;
        const m = `${f === smin ? 'σ min' : 'σ max'}: give both σ min and σ max (or neither)`;
        f.setError(m);
        throw Object.assign(new Error(m), { local: true });
      }
      opts.sigma = sig;
    }
    let r;
    try {
      r = lib.primaryResonance(params, opts);
    } catch (e) {
      // the window's rule in the page's names, at the fields the user typed
      const m = /^options\.sigma(?:\[(\d)\])?:?\s*/.exec(e.message);
      if (m && opts.sigma === sig) {
        const f = m[1] === '1' ? smax : smin;
        const text = `${m[1] === undefined ? 'σ min, σ max' : f === smin ? 'σ min' : 'σ max'}: ${plainMessage(e.message.slice(m[0].length))}`;
        f.setError(text);
        throw Object.assign(new Error(text), { local: true });
      }
      throw e;
    }
    const key = JSON.stringify([params, exc.mode, exc.lambda, exc.xi]);
    last = { r, state, opts, key };
    exact.overlay.sync(state);
    const warns = validityWarnings({ kind: 'primary', result: r, state, lambda: exc.lambda });
    frc.setWarnings(warns);
    // said once per view (above the FRC); on the P8/A2/B1/C figure only its on-figure label
    outputs.setWarnings(warns, { box: false });
    ctx.rb && (ctx.rb.validity = { ...(ctx.rb.validity ?? {}), primary: warns });
    drawFrcs();
    // summary + configurations at Ω
    const md = r.modulation;
    const cr = crossings(r.branches, exc.omega);
    const stable = cr.filter((c) => c.stable);
    const folds = r.folds.map((f) => f.bigOmega).sort((a, b) => a - b);
    const band = folds.length >= 2 ? [folds[0], folds[folds.length - 1]] : null;
    summary.textContent = `Mode ${exc.mode}: ω = ${fmt(md.omega, 5)}, Γ = ${fmt(md.gamma, 4)} (${md.gamma < 0 ? 'softening' : 'hardening'}), C_m = ${fmt(md.damping, 4)}, F = λ|ψᵀf0| = ${fmt(md.force, 4)}, peak a = F/(ωC) = ${fmt(r.aMax, 4)}. ` +
      (band ? `Folds at Ω = ${folds.map((w) => fmt(w, 5)).join(', ')}: multistable for ${fmt(band[0], 5)} < Ω < ${fmt(band[1], 5)}. ` : 'No fold in the window: no multistability. ') +
      `At Ω = ${fmt(exc.omega, 5)}: ${cr.length} solution(s), ${stable.length} stable.` + engineeringLine(state, r);
    if (warns.length) summary.appendChild(el('span', { class: 'summary-warning', text: `⚠ The FRC is ${validitySummary(warns)}` }));
    drawConfigurations(state, r, stable, opts);
    drawFig7(state, r, xiList, lociXi, opts);
  }

  // Fig. 6e–f: the library's steady states at Ω with their configurations over a period
  // (primaryConfigurations); without it, x1 + x2 from backbone(shapeSigma = Γa²). After a time
  // sweep run with framesAt = the excitation Ω, the states of its last period there (one per
  // direction) are drawn on the card of the asymptotic state nearest in amplitude, dashed.
  let confAnim = null;
  // per card: the animated layers [{ layer: index in the card, frames, k: frame at rest }]
  const confState = { anim: [[], []], bounds: null };
  let lastConf = null;
  // (only a sweep at the excitation's λ: the cards compare states under the same load)
  function sweepStates(lib, params, lambda) {
    if (!sweep.frames || sweep.key !== last?.key) return [];
    return sweep.frames.filter((s) => s.lambda === lambda).map((s) => {
      const c = lib.configuration(params, { xs: s.xs });
      return { ...s, confs: c.frames.map((f) => ({ points: f.points, cable: f.cable })) };
    });
  }
  // again with the last asymptotic result (after a sweep's states arrive or are cleared)
  function redrawConfigurations() {
    if (lastConf) drawConfigurations(lastConf.state, lastConf.r, lastConf.stable, lastConf.opts);
  }
  function drawConfigurations(state, r, stable, opts) {
    const { lib } = ctx;
    const { params, exc, modal } = state;
    lastConf = { state, r, stable, opts };
    stopConfAnimation();
    const geo = batteryGeometry(params);
    const ref0 = configuration(geo, new Float64Array(modal.dofs.length), 0);
    let sols; // [{ a, stable, frames: [{points, cable}], kmax }]
    let ref = { points: ref0.points, cable: ref0.cable };
    let states = null;
    const largest = (frames) => {
      let kmax = 0;
      let dm = -1;
      frames.forEach((f, k) => {
        const d = Math.max(...f.points.map((q, j) => Math.hypot(q[0] - ref.points[j][0], q[1] - ref.points[j][1])));
        if (d > dm) { dm = d; kmax = k; }
      });
      return { kmax, dmax: dm };
    };
    if (typeof lib.primaryConfigurations === 'function') {
      const pc = lib.primaryConfigurations(params, { mode: exc.mode, lambda: exc.lambda, xi: exc.xi, bigOmega: exc.omega, basis: opts.basis, samples: 36 });
      ref = pc.reference;
      states = pc.states;
      const st = pc.states.filter((x) => x.stable);
      const pick = st.length >= 2 ? [st[0], st[st.length - 1]] : st.slice(0, 1);
      sols = pick.map((x) => ({ a: x.a, frames: x.frames, kmax: largest(x.frames).kmax, dmax: x.maxDisplacement }));
    } else {
      const two = stable.length >= 2 ? [stable[0], stable[stable.length - 1]] : stable.slice(0, 1);
      sols = two.map((c) => {
        const b = lib.backbone(params, { mode: exc.mode, basis: opts.basis, shapeSigma: r.modulation.gamma * c.a * c.a });
        const conf = b.shape ? configuration(geo, b.shape.x, 1) : null;
        return conf ? { a: c.a, frames: [conf], kmax: 0, dmax: maxDisplacement(geo, conf) } : null;
      }).filter(Boolean);
    }
    // time-sweep states and the exact (harmonic balance) stable states, each on the card whose
    // asymptotic a is nearest (log scale)
    const exactStates = exact.states(exc.omega).map((s) => ({ ...s, exact: true, a: s.amplitude, confs: lib.configuration(params, { xs: s.frames }).frames.map((f) => ({ points: f.points, cable: f.cable })) }));
    const sw = [...sweepStates(lib, params, exc.lambda), ...exactStates].map((s) => {
      const card = sols.length ? sols.reduce((best, x, i) => (Math.abs(Math.log(s.a / x.a)) < Math.abs(Math.log(s.a / sols[best].a)) ? i : best), 0) : s.direction === 'up' ? 0 : 1;
      return { ...s, card, ...largest(s.confs) };
    });
    const dmax = Math.max(0, ...sols.map((x) => x.dmax), ...sw.map((s) => s.dmax));
    const k = dmax > 0 ? Math.max(1, (0.12 * span(geo)) / dmax) : 1;
    const amp = (f) => ({
      points: f.points.map((q, j) => [ref.points[j][0] + k * (q[0] - ref.points[j][0]), ref.points[j][1] + k * (q[1] - ref.points[j][1])]),
      cable: f.cable.map((q, j) => [ref.cable[j][0] + k * (q[0] - ref.cable[j][0]), ref.cable[j][1] + k * (q[1] - ref.cable[j][1])]),
    });
    const allPts = [ref.points, ref.cable, ...[...sols.map((x) => x.frames), ...sw.map((s) => s.confs)].flatMap((fs) => fs.flatMap((f) => { const g = amp(f); return [g.points, g.cable]; }))].flat();
    const bounds = confLow.boundsOf(allPts);
    confState.bounds = bounds;
    const others = states ? states.filter((x) => !x.stable).map((x) => fmt(x.a, 4)) : [];
    [confLow, confHigh].forEach((card, i) => {
      const sh = i < sols.length ? sols[i] : null;
      const mine = sw.filter((s) => s.card === i);
      const anim = [];
      const layers = [{ ...ref, color: '#b0b7bf', dash: 'dot', label: 'reference' }];
      const curves = [];
      // shift: animation index = round(phase · count) + shift (mod count)
      const put = (frames, kmax, style, name, shift = 0) => {
        const fr = frames.map(amp);
        anim.push({ layer: layers.length, frames: fr, k: kmax, shift });
        layers.push({ ...fr[kmax], ...style });
        const f = frames[kmax];
        curves.push({ name: `${name}: points P1..P8,A1..A4,B1,B2,C at the largest displacement (m, not amplified)`, columns: { e1_m: f.points.map((q) => q[0]), e2_m: f.points.map((q) => q[1]) } });
        curves.push({ name: `${name}: cable nodes (m)`, columns: { e1_m: f.cable.map((q) => q[0]), e2_m: f.cable.map((q) => q[1]) } });
      };
      if (sh) put(sh.frames, sh.kmax, { color: i === 0 ? COLORS[1] : COLORS[0], label: `a = ${fmt(sh.a, 4)} (x1 + x2)` }, 'asymptotic');
      for (const s of mine) {
        // drawn at the frame nearest to the asymptotic state's drawn frame (same phase of the
        // cycle), and animated in step with it; alone, at its largest displacement
        const m = s.confs.length;
        let k = s.kmax;
        let shift = s.exact ? 0 : -1; // frame j is at phase (j + 1)/m of the sweep's last period (j/m exact)
        if (sh) {
          const target = sh.frames[sh.kmax].points;
          const dist = (f) => f.points.reduce((d, q, j) => d + (q[0] - target[j][0]) ** 2 + (q[1] - target[j][1]) ** 2, 0);
          k = s.confs.reduce((b, f, j) => (dist(f) < dist(s.confs[b]) ? j : b), 0);
          shift = k - Math.round((sh.kmax / sh.frames.length) * m);
        }
        if (s.exact) put(s.confs, k, { color: EXACT_COLOR, dash: 'dash', label: `exact (harmonic balance, H = ${s.harmonics}${s.load === 'mode' ? ', load on mode m' : ''}): a = ${fmt(s.a, 4)}` }, `exact harmonic balance state at Omega=${s.bigOmega}${modeLoadTag(s.load, false)}`, shift);
        else put(s.confs, k, { color: '#2e8b57', dash: 'dash', label: `time integration, ${s.direction} sweep${s.load === 'mode' ? ' (load on mode m)' : ''}: a = ${fmt(s.a, 4)}` }, `time integration ${s.direction} sweep at Omega=${s.bigOmega}${modeLoadTag(s.load, false)}`, shift);
      }
      if (curves.length) curves.push({ name: 'reference points (m)', columns: { e1_m: ref.points.map((q) => q[0]), e2_m: ref.points.map((q) => q[1]) } });
      confState.anim[i] = anim;
      card.animBtn.disabled = !anim.some((x) => x.frames.length > 1);
      const otherLambda = i === 0 && sweep.frames && sweep.key === last?.key && sweep.frames.some((s) => s.lambda !== exc.lambda);
      // the exact states (drawn) and a sweep at another λ (not drawn) are both said
      const swNote = (mine.length
        ? ` Dashed: the ${mine.map((s) => (s.exact ? `exact periodic state (harmonic balance, H = ${s.harmonics})` : `${s.direction} sweep's state at Ω = ${fmt(s.bigOmega, 5)}, last period`)).join('; ')}.`
        : '') + (otherLambda ? ` The last sweep ran at λ = ${fmt(sweep.frames[0].lambda, 4)}, not the excitation's: its states are not drawn.` : '');
      card.setNote(
        (sols.length >= 2
          ? `Stable response at Ω = ${fmt(exc.omega, 5)}, a = ${fmt(sh.a, 4)}, drawn at its largest displacement (x1 + x2)${others.length && i === 1 ? `; unstable: a = ${others.join(', ')}` : ''}.`
          : i === 0 && sh
            ? `Ω = ${fmt(exc.omega, 5)} is not in the multistable range: one stable response, a = ${fmt(sh.a, 4)}.`
            : `No ${i === 0 ? '' : 'second '}stable response at Ω = ${fmt(exc.omega, 5)}${i === 1 ? ': choose Ω between the folds (Excitation).' : '.'}`) + swNote,
      );
      card.render(layers, { bounds, info: [`displacements ×${fmt(k, 3)}`], data: { parameters: params, options: { ...opts, bigOmega: exc.omega, a: sh?.a ?? null, amplification: k, sweep: mine.filter((s) => !s.exact).map((s) => ({ direction: s.direction, bigOmega: s.bigOmega, a: s.a, lambda: s.lambda })), exact: mine.filter((s) => s.exact).map((s) => ({ bigOmega: s.bigOmega, a: s.a, lambda: s.lambda, harmonics: s.harmonics, load: s.load })) }, curves } });
    });
  }

  function toggleConfAnimation() {
    if (confAnim) return stopConfAnimation();
    const period = 1500;
    const t0 = performance.now();
    const tick = (t) => {
      if (!confAnim) return;
      const phase = ((((t - t0) / period) % 1) + 1) % 1;
      [confLow, confHigh].forEach((card, i) => {
        for (const x of confState.anim[i]) {
          if (x.frames.length < 2) continue;
          const m = x.frames.length;
          card.move(x.layer, x.frames[(((Math.round(phase * m) + x.shift) % m) + m) % m]);
        }
      });
      confAnim.raf = requestAnimationFrame(tick);
    };
    confAnim = { raf: requestAnimationFrame(tick) };
    for (const c of [confLow, confHigh]) { c.animBtn.textContent = 'Stop'; c.animBtn.setAttribute('aria-pressed', 'true'); }
  }
  function stopConfAnimation() {
    if (!confAnim) return;
    cancelAnimationFrame(confAnim.raf);
    confAnim = null;
    [confLow, confHigh].forEach((c, i) => {
      c.animBtn.textContent = 'Animate';
      c.animBtn.setAttribute('aria-pressed', 'false');
      for (const x of confState.anim[i]) c.move(x.layer, x.frames[x.k]);
    });
  }

  /** Colour, line width, dash and fill of the i-th of n ξ values (Figs. 7a–b). */
  function xiStyle(i, n) {
    const color = XI_COLORS[i % XI_COLORS.length];
    const width = n <= 1 ? 2 : Math.max(1.2, 5 - (3.8 * i) / (n - 1));
    const dash = ['solid', 'dash', 'dot', 'dashdot', 'longdash', 'longdashdot'][i % 6];
    const rgb = color.match(/\w\w/g).map((h) => parseInt(h, 16));
    return { color, width, dash, fill: `rgba(${rgb.join(',')},0.16)` };
  }

  function drawFig7(state, r0, xiList, lociXi, opts) {
    const { lib } = ctx;
    const { params } = state;
    const sigma = opts.sigma;
    const loci = lib.foldLoci(params, { mode: opts.mode, xi: xiList, basis: opts.basis, ...(sigma ? { sigma } : {}) });
    const tr = [];
    const curves = [];
    xiList.forEach((xi, i) => {
      // one colour, width and (for the loci) dash per ξ: the FRCs of nearby ξ nearly coincide
      // away from the peak, so the first is drawn widest and each next one narrower on top
      const { color, width, fill } = xiStyle(i, xiList.length);
      const l = loci.loci[i];
      if (l.bigOmega.length) {
        tr.push({
          type: 'scatter', mode: 'lines', fill: 'toself', name: `unstable region, ξ = ${fmt(xi, 3)}`, legendgroup: `xi${i}`,
          x: [...l.bigOmega, ...[...l.bigOmega].reverse()], y: [...l.aLow, ...[...l.aHigh].reverse()],
          line: { width: 0.5, color }, fillcolor: fill, opacity: 0.9, hoverinfo: 'skip',
        });
      }
      const r = lib.primaryResonance(params, { ...opts, xi, outputs: false });
      r.branches.forEach((b, j) => tr.push(...branchTraces(b.bigOmega, b.a, b.stable, { name: `FRC ξ = ${fmt(xi, 3)}`, color, width, legendgroup: `xi${i}`, showlegend: j === 0 })));
      r.branches.forEach((b) => curves.push({ name: `FRC xi=${xi} branch ${b.index + 1}`, columns: { bigOmega: b.bigOmega, a: b.a, stable: b.stable } }));
      curves.push({ name: `unstable region xi=${xi}`, columns: { bigOmega: l.bigOmega, aLow: l.aLow, aHigh: l.aHigh } });
    });
    const bw = r0.backboneSigma.map((x) => r0.modulation.omega + x);
    tr.push({ type: 'scatter', mode: 'lines', name: 'backbone', x: bw, y: r0.backboneA, line: { color: '#555', dash: 'dot', width: 1.5 } });
    fig7a.render(tr, { xaxis: { title: { text: 'Ω' } }, yaxis: { title: { text: 'modal amplitude a' }, rangemode: 'tozero' }, margin: { l: 60, r: 10, t: 20, b: 44 }, legend: { orientation: 'h', y: -0.3, yanchor: 'top', font: { size: 10 } } },
      { parameters: params, options: { ...opts, xi: xiList }, curves });
    // Fig. 7b
    const lb = lib.foldLoci(params, { mode: opts.mode, basis: opts.basis, ...(lociXi ? { xi: lociXi } : {}), ...(sigma ? { sigma } : {}) });
    const tb = [];
    const cb = [];
    lb.loci.forEach((l, i) => {
      const { color, width, dash } = xiStyle(i, lb.loci.length);
      if (!l.bigOmega.length) return;
      tb.push({ type: 'scatter', mode: 'lines', name: `ξ = ${fmt(l.xi, 3)}`, legendgroup: `l${i}`, x: Array.from(l.bigOmega), y: Array.from(l.aHigh), line: { color, width, dash } });
      tb.push({ type: 'scatter', mode: 'lines', name: `ξ = ${fmt(l.xi, 3)} (lower)`, legendgroup: `l${i}`, showlegend: false, x: Array.from(l.bigOmega), y: Array.from(l.aLow), line: { color, width, dash } });
      cb.push({ name: `fold locus xi=${l.xi}`, columns: { bigOmega: l.bigOmega, aLow: l.aLow, aHigh: l.aHigh } });
    });
    fig7b.setNote(`Cusps (σ_c = sign(Γ)(√3/2)C): ${lb.loci.map((l) => `ξ = ${fmt(l.xi, 2)}: Ω = ${fmt(lb.omega + l.cuspSigma, 5)}`).join(', ')}`);
    fig7b.render(tb, { xaxis: { title: { text: 'Ω' } }, yaxis: { title: { text: 'fold amplitude a' }, rangemode: 'tozero' }, margin: { l: 60, r: 10, t: 20, b: 44 }, legend: { orientation: 'h', y: -0.3, yanchor: 'top', font: { size: 10 } } },
      { parameters: params, options: { mode: opts.mode, basis: opts.basis, xi: lb.loci.map((l) => l.xi) }, curves: cb });
  }

  // ---- sweep
  const runner = new SweepRunner((ev) => onSweep(ev));
  let lastRedraw = 0;
  function onSweep(ev) {
    if (ev.type === 'start') {
      progress.value = 0;
      sweepStatus.textContent = 'Starting the worker…';
      runBtn.disabled = true;
      cancelBtn.disabled = false;
    } else if (ev.type === 'progress') {
      progress.value = ev.fraction;
      const left = ev.left === null ? 'estimating…' : `about ${fmtTime(ev.left)} left`;
      sweepStatus.textContent = `Ω = ${fmt(ev.progress.bigOmega, 5)} (${ev.progress.direction}), ${ev.progress.done}/${ev.progress.total} frequencies, ${fmtTime(ev.elapsed)} elapsed, ${left}`;
      if (ev.point) {
        sweep.points.push(ev.point);
        redrawSoon();
      }
    } else if (ev.type === 'done') {
      // the states of the last period at the excitation Ω, one per direction (Fig. 6e–f)
      const fr = [...ev.result.up.map((p) => ['up', p]), ...ev.result.down.map((p) => ['down', p])].filter(([, p]) => p.frames && p.frames.length);
      if (fr.length && sweep.key === last?.key) {
        sweep.frames = fr.map(([direction, p]) => ({ direction, bigOmega: p.bigOmega, a: p.modalAmplitude, lambda: ev.run.options.lambda, load: ev.run.options.load, xs: p.frames }));
        redrawConfigurations();
      }
      redrawSoon(true);
      ctx.invalidate?.('loads');
      progress.value = 1;
      sweepStatus.textContent = `Done: ${ev.result.up.length + ev.result.down.length} frequencies, ${ev.result.steps} steps in ${fmtTime(ev.elapsed)}.`;
      runBtn.disabled = false;
      cancelBtn.disabled = true;
    } else if (ev.type === 'cancelled') {
      sweepStatus.textContent = `Cancelled after ${ev.run.points.length} frequencies (stopped in ${ev.latency.toFixed(1)} ms).`;
      runBtn.disabled = false;
      cancelBtn.disabled = true;
      window.__rb.lastCancel = { latency: ev.latency, at: performance.now() };
    } else if (ev.type === 'error') {
      sweepStatus.textContent = `Sweep stopped: ${ev.message}`;
      runBtn.disabled = false;
      cancelBtn.disabled = true;
    }
  }
  // New sweep points are drawn at most once a second (a redraw of the FRC figures costs the main
  // thread tens of ms), and at once when the sweep ends.
  let lastSweepDraw = 0;
  let sweepTimer = null;
  function redrawSoon(now = false) {
    const wait = now ? 0 : Math.max(0, 1000 - (performance.now() - lastSweepDraw));
    if (sweepTimer !== null) {
      if (!now) return;
      clearTimeout(sweepTimer);
    }
    sweepTimer = setTimeout(() => {
      sweepTimer = null;
      lastSweepDraw = performance.now();
      drawFrcs();
    }, wait);
  }
  const fmtTime = (ms) => (ms < 1000 ? `${ms.toFixed(0)} ms` : ms < 120000 ? `${(ms / 1000).toFixed(1)} s` : `${(ms / 60000).toFixed(1)} min`);

  runBtn.addEventListener('click', () => {
    const state = ctx.state();
    if (!state || !last) return;
    let options;
    try {
      const ws = last.r.branches.flatMap((b) => Array.from(b.bigOmega));
      const w0 = num(sw.wmin, 'sw.wmin', { positive: true }) ?? Math.min(...ws);
      const w1 = num(sw.wmax, 'sw.wmax', { positive: true }) ?? Math.max(...ws);
      options = {
        omega: [w0, w1],
        direction: dir.select.value,
        periods: num(sw.periods, 'sw.periods', { allowEmpty: false, integer: true, positive: true }),
        stepsPerPeriod: num(sw.spp, 'sw.spp', { allowEmpty: false, integer: true, positive: true }),
        lambda: num(sw.lambda, 'sw.lambda') ?? state.exc.lambda,
        mode: state.exc.mode,
        load: load.select.value,
      };
      const n = num(sw.n, 'sw.n', { integer: true, positive: true });
      if (n !== undefined) options.n = n;
      const es = num(sw.early, 'sw.early', { positive: true });
      if (es !== undefined) options.earlyStop = es;
      // record the last period at the grid Ω nearest to the excitation Ω (Fig. 6e–f cards)
      if (state.exc.omega >= Math.min(w0, w1) && state.exc.omega <= Math.max(w0, w1)) options.framesAt = state.exc.omega;
    } catch (e) {
      sweepStatus.textContent = e.message;
      return;
    }
    sweep = { points: [], key: last.key, load: options.load, lambda: options.lambda };
    drawFrcs();
    redrawConfigurations();
    runner.start(state.params, options);
    ctx.writeUrl?.();
  });
  cancelBtn.addEventListener('click', () => runner.cancel());
  clearBtn.addEventListener('click', () => {
    sweep = { points: [], key: null };
    drawFrcs();
    redrawConfigurations();
  });

  // for the Roller loads view: the exact overlay's result and the sweep points of a key
  ctx.primary = {
    exact: () => exact.visible(),
    lostRope,
    sweep: (key) => (sweep.key === key && sweep.points.length ? { points: sweep.points, lambda: sweep.lambda } : null),
  };

  return {
    id: 'primary', title: 'Primary resonance', panel, update, stop: stopConfAnimation,
    cards: [frc, outputs, confLow, confHigh, fig7a, fig7b],
    runner,
  };
}
