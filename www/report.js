// Printable report (issues 13, 22): page 1 a title block with the case's name, the danger
// verdict and the key numbers (and the comparison with a pinned baseline); then the FRC of the
// excited mode with its folds, the roller-load margins along it, the cable-speed map, Table 1,
// Table 2 and the parameters, laid out for A4 through the browser's print (print style sheet:
// only #report is printed, sections kept whole, no forced page break). Computed afresh from the
// library for the current inputs; the views' own results (2:1, exact, sweep) join the key
// numbers when they were computed.
import { el, fmt } from './util.js';
import { Plotly, COLORS, branchTraces, placeLegendAndAxes } from './plot.js';
import { FIELD_META, flatFields } from './params.js';
import { TABLE1 } from './modes.js';
import { TABLE2 } from './nonlinearity.js';
import { kmhFromOmega } from './units.js';
import { speedRows, speedMapFigure } from './speedmap.js';
import { LIFTOFF_COLOR, summaryText } from './rollers.js';
import { dangerSummary } from './danger.js';
import { validityWarnings, validitySummary } from './validity.js';

const PRINT_LAYOUT = { font: { family: 'system-ui, sans-serif', size: 10 }, margin: { l: 56, r: 12, t: 28, b: 40 }, paper_bgcolor: '#fff', plot_bgcolor: '#fff', legend: { orientation: 'h', y: -0.25, yanchor: 'top' } };
const FIG = { width: 680, height: 300 };

/**
 * Build the report into `box` for `state` ({ params, modal, exc, sigma }); resolves when every
 * figure is drawn. Returns the number of figures. Page 1: title block with the case's name, the
 * danger verdict at the operating speed, the key numbers (`extra`: more [label, text] rows, e.g.
 * the views' exact and sweep results), the comparison with a pinned `baseline`; then the
 * figures and tables, without a forced page break (the default report fits 3–4 A4 pages).
 */
export async function buildReport(lib, state, box, { url = location.href, caseLabel = 'case study', baseline = null, extra = null } = {}) {
  const { params, modal, exc } = state;
  const kmh = (w) => kmhFromOmega(w, exc.lper, modal.tc);
  const figs = [];
  const section = (title, ...children) => el('section', { class: 'report-section' }, [el('h2', { text: title }), ...children]);
  const figure = (id, caption) => {
    const d = el('div', { class: 'report-figure', id, style: undefined });
    figs.push(d);
    return el('figure', {}, [d, el('figcaption', { text: caption })]);
  };
  const table = (head, rows, caption) => el('table', { class: 'report-table' }, [
    el('caption', { text: caption }),
    el('thead', {}, [el('tr', {}, head.map((h) => el('th', { scope: 'col', text: h })))]),
    el('tbody', {}, rows.map((r) => el('tr', {}, r.map((c) => el('td', { text: c }))))),
  ]);
  const version = typeof lib.version === 'function' ? lib.version() : '?';
  // parameters
  const prows = flatFields(params).map(([path, v]) => {
    const m = FIELD_META[path] ?? { label: path, unit: '' };
    const text = v === null ? '— (from β)' : Array.isArray(v) ? v.map((x) => fmt(x, 6)).join(', ') : typeof v === 'number' ? fmt(v, 6) : String(v);
    return [m.label, m.unit, text];
  });
  const erows = [['mode m', '–', String(exc.mode)], ['λ (load per roller / fc)', '–', `${fmt(exc.lambda, 4)} (${fmt(exc.lambda * modal.forceScale / 1e3, 4)} kN)`], ['ξ (damping scale)', '–', fmt(exc.xi, 4)],
    ['Ω', '–', `${fmt(exc.omega, 5)} (${fmt(exc.vc, 4)} km/h)`], ['Lper (interwire distance)', 'm', fmt(exc.lper, 5)], ['strand pitch / lay length', 'm', `${fmt(exc.pitch, 4)} / ${fmt(exc.lay, 4)}`]];
  // Table 1 and Table 2
  const t1 = TABLE1.map((w, i) => [String(i + 1), fmt(modal.omega[i], 5), fmt(w, 4), `${fmt(100 * (modal.omega[i] - w) / w, 3)} %`, fmt(modal.freqHz[i], 4)]);
  const nl = lib.nonlinearity(params, { modes: [1, 2, 3, 4] });
  const t2 = nl.modes.map((m, i) => [String(m.mode), fmt(m.gammaFull, 4), fmt(m.gammaOneMode, 4), fmt(TABLE2[i][0], 3), fmt(m.gammaOneMode / TABLE2[i][0], 3)]);
  // FRC with folds and roller loads
  const r = lib.primaryResonance(params, { mode: exc.mode, lambda: exc.lambda, xi: exc.xi, sigma: state.sigma(exc.mode) });
  const rl = r.rollerLoads;
  const { rows, vmax } = speedRows(lib, state, modal.ratios.tolerance);
  // page 1: title block, the danger verdict and the key numbers
  const d = dangerSummary(lib, state, vmax);
  const warns = validityWarnings({ kind: 'primary', result: r, state, lambda: exc.lambda });
  const folds = r.folds.map((f) => f.bigOmega).sort((a, b) => a - b);
  const md = r.modulation;
  let p8 = null; // largest stable P8 displacement on the FRC
  for (const b of r.branches) b.outputs?.p8?.forEach((u, j) => { if (b.stable[j] && (!p8 || u > p8.u)) p8 = { u, w: b.bigOmega[j] }; });
  const pairs = modal.ratios.pairs.filter((q) => q.order === 2);
  const hz = (w) => w / (2 * Math.PI * modal.tc);
  const key = [
    ['Excitation', `mode ${exc.mode}, Ω = ${fmt(exc.omega, 5)} (Vc = ${fmt(exc.vc, 4)} km/h, ${fmt(hz(exc.omega), 4)} Hz), λ = ${fmt(exc.lambda, 4)} (F = ${fmt((exc.lambda * modal.forceScale) / 1e3, 4)} kN per roller), ξ = ${fmt(exc.xi, 3)}`],
    ['Natural frequencies f1–f8', `${Array.from(modal.freqHz.slice(0, 8), (f) => fmt(f, 4)).join(', ')} Hz`],
    [`Mode ${exc.mode}`, `ω = ${fmt(md.omega, 5)} (${fmt(hz(md.omega), 4)} Hz, Vc = ${fmt(kmh(md.omega), 4)} km/h), Γ = ${fmt(md.gamma, 4)} (${md.gamma < 0 ? 'softening' : 'hardening'}), peak a = ${fmt(r.aMax, 4)}`],
    ['Folds / multistable band', folds.length >= 2 ? `Ω = ${folds.map((w) => `${fmt(w, 5)} (${fmt(kmh(w), 4)} km/h)`).join(', ')}: two stable states between` : folds.length ? `one fold at Ω = ${fmt(folds[0], 5)}` : 'no fold in the window: no multistability'],
    ['Largest stable P8 displacement', p8 ? `${fmt(p8.u * modal.lengthScale * 1e3, 4)} mm at Vc = ${fmt(kmh(p8.w), 4)} km/h` : '—'],
    ['Roller loads', summaryText(rl, { what: 'asymptotic FRC', kmh })],
    ['2:1 internal resonance pairs', pairs.length ? pairs.map((q) => `(${q.m}, ${q.n}): ω${q.n}/ω${q.m} = ${fmt(q.ratio, 4)}, σ2 = ${fmt(q.detuning, 3)}, at Vc ≈ ${fmt(kmh(modal.omega[q.m - 1]), 3)} / ${fmt(kmh(modal.omega[q.n - 1]), 3)} km/h`).join('; ') : 'none within the ratio tolerance'],
    ['Service range', `0–${fmt(vmax, 3)} km/h crosses ${d.crossed.length} natural frequencies`],
    ['Validity', warns.length ? validitySummary(warns) : 'within the model (no validity warning on the FRC)'],
    ...(extra ?? []),
  ];
  const verdict = el('div', { class: 'report-verdict', 'data-level': d.level }, [
    el('strong', { text: `${{ danger: 'DANGER', warn: 'CAUTION', ok: 'CLEAR' }[d.level]} at the operating speed Vc = ${fmt(d.vc, 4)} km/h` }),
    ...d.lines.map((l) => el('span', { class: 'danger-line', text: l })),
  ]);
  // the pinned baseline (Cases view): what changed
  const pct = (a, b) => (b ? `${fmt((100 * (a - b)) / b, 3)} %` : '—');
  const cmp = baseline ? table(['quantity', `baseline (${baseline.label})`, 'this case', 'Δ%'], [
    ...baseline.hz.map((f, i) => [`f${i + 1} [Hz]`, fmt(f, 5), fmt(modal.freqHz[i], 5), pct(modal.freqHz[i], f)]),
    ...baseline.gamma.map((g, i) => [`Γ${g.mode} full`, fmt(g.full, 4), fmt(nl.modes[i]?.gammaFull, 4), pct(nl.modes[i]?.gammaFull, g.full)]),
  ], 'Against the pinned baseline') : null;
  const half = Math.ceil(prows.length / 2);
  const ptab = (part, i) => table(['parameter', 'unit', 'value'], part, i ? 'Model parameters (SI, continued)' : 'Model parameters (SI)');
  box.replaceChildren(
    el('header', { class: 'report-head' }, [
      el('h1', { text: 'Roller battery dynamics: design review report' }),
      el('p', { class: 'report-case', text: `Case: ${caseLabel}` }),
      el('p', { class: 'report-meta', text: `roller-battery ${version}, ${new Date().toISOString().slice(0, 16).replace('T', ' ')} UTC. Model: 30-DOF Lagrangian model of the paper (Appl. Sci. 2021, 11, 9486); asymptotic results by multiple scales, roller loads N = N_static + k (u_P·e2 − w).` }),
    ]),
    verdict,
    table(['quantity', 'value'], key, 'Key numbers'),
    ...(cmp ? [cmp] : []),
    el('p', { class: 'report-url', text: `Page state: ${url.length > 600 ? `${url.slice(0, 600)}…` : url}` }),
    section(`Primary resonance of mode ${exc.mode}`, figure('report-frc', `FRC (eq. 33) at λ = ${fmt(exc.lambda, 4)}, ξ = ${fmt(exc.xi, 3)}: stable solid, unstable dashed, folds ×, orange × where the rope lifts off a roller (outside the model).`),
      el('p', { text: folds.length ? `Folds at Ω = ${folds.map((w) => `${fmt(w, 5)} (${fmt(kmh(w), 4)} km/h)`).join(', ')}.` : 'No fold in the window.' })),
    section('Roller loads', figure('report-margin', 'Lift-off margin min N / N_static along the FRC (≤ 0: the rope leaves a roller).'),
      el('p', { text: `Static loads ${rl.staticLoads.map((v) => fmt(v / 1e3, 4)).join(', ')} kN; allowable ${fmt(rl.allowableLoad / 1e3, 4)} kN. ${summaryText(rl, { what: 'Asymptotic FRC', kmh })}` })),
    section('Cable-speed map', figure('report-speed', `Cable speeds that excite each mode (one row per mode, one lane per kind, as on the page), the operating speed Vc and the service range (Lper = ${fmt(exc.lper, 4)} m).`)),
    section('Modes and nonlinearity', el('div', { class: 'report-row' }, [
      table(['mode', 'ω (model)', 'ω (paper Table 1)', 'difference', 'f [Hz]'], t1, `Natural frequencies, tc = ${fmt(modal.tc * 1e3, 5)} ms`),
      table(['mode', 'Γ full basis', 'Γ one-mode', 'Γ paper (Table 2)', 'ratio'], t2, 'Nonlinearity coefficients Γ (eq. 27)')])),
    section('Parameters', el('div', { class: 'report-row' }, [ptab(prows.slice(0, half), 0), ptab(prows.slice(half), 1)]), table(['excitation', 'unit', 'value'], erows, 'Excitation')),
  );
  const frcTr = [];
  r.branches.forEach((b, i) => frcTr.push(...branchTraces(b.bigOmega, b.a, b.stable, { name: `branch ${b.index + 1}`, color: COLORS[i % 2 === 0 ? 0 : 1] })));
  const lo = r.branches.flatMap((b) => Array.from(b.bigOmega).map((w, i) => [w, b.a[i], b.rollers?.valid[i]])).filter((p) => p[2] === false);
  if (lo.length) frcTr.push({ type: 'scatter', mode: 'markers', name: 'lift-off', x: lo.map((p) => p[0]), y: lo.map((p) => p[1]), marker: { symbol: 'x-thin-open', size: 3, opacity: 0.5, color: LIFTOFF_COLOR } });
  if (r.folds.length) frcTr.push({ type: 'scatter', mode: 'markers', name: 'folds', x: r.folds.map((f) => f.bigOmega), y: r.folds.map((f) => f.a), marker: { symbol: 'x', size: 9, color: '#000' } });
  const mTr = [];
  r.branches.forEach((b, i) => b.rollers && mTr.push(...branchTraces(b.bigOmega, Array.from(b.rollers.margin), b.stable, { name: `branch ${b.index + 1}`, color: COLORS[i % 2 === 0 ? 0 : 1] })));
  // the view's figure (speedmap.js): the same rows, colours, labels and operating-speed line
  const sm = speedMapFigure(rows, { vmax, vc: exc.vc, hz: modal.freqHz });
  const draw = (div, traces, layout, size = FIG) => Plotly.newPlot(div, traces, { ...PRINT_LAYOUT, ...size, ...layout }, { staticPlot: true, displayModeBar: false });
  await Promise.all([
    draw(figs[0], frcTr, { xaxis: { title: { text: 'Ω' } }, yaxis: { title: { text: 'modal amplitude a' }, rangemode: 'tozero' } }),
    draw(figs[1], mTr, { xaxis: { title: { text: 'Ω' } }, yaxis: { title: { text: 'min N / N_static' } }, shapes: [{ type: 'line', xref: 'paper', x0: 0, x1: 1, yref: 'y', y0: 0, y1: 0, line: { color: LIFTOFF_COLOR } }] }),
    draw(figs[2], sm.traces, placeLegendAndAxes({ ...sm.layout, font: PRINT_LAYOUT.font }), { width: 680, height: Math.min(sm.height, 520) }),
  ]);
  return figs.length;
}

