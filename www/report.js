// Printable report (issue 13): the case's parameters, Table 1, Table 2, the FRC of the excited
// mode with its folds, the roller-load margins along it and the cable-speed map, with the
// version and the page link, laid out for A4 through the browser's print (print style sheet:
// only #report is printed, one section per page where it fits). Computed afresh from the
// library for the current inputs, so it does not depend on which views were opened.
import { el, fmt } from './util.js';
import { Plotly, COLORS, branchTraces, placeLegendAndAxes } from './plot.js';
import { FIELD_META, flatFields } from './params.js';
import { TABLE1 } from './modes.js';
import { TABLE2 } from './nonlinearity.js';
import { kmhFromOmega } from './units.js';
import { speedRows, speedMapFigure } from './speedmap.js';
import { LIFTOFF_COLOR, summaryText } from './rollers.js';

const PRINT_LAYOUT = { font: { family: 'system-ui, sans-serif', size: 10 }, margin: { l: 56, r: 12, t: 28, b: 40 }, paper_bgcolor: '#fff', plot_bgcolor: '#fff', legend: { orientation: 'h', y: -0.25, yanchor: 'top' } };
const FIG = { width: 680, height: 300 };

/** Build the report into `box` for `state` ({ params, modal, exc }); resolves when every figure
 * is drawn. Returns the number of figures. */
export async function buildReport(lib, state, box, { url = location.href } = {}) {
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
  box.replaceChildren(
    el('header', { class: 'report-head' }, [
      el('h1', { text: 'Roller battery dynamics: case report' }),
      el('p', { text: `roller-battery ${version}, ${new Date().toISOString().slice(0, 16).replace('T', ' ')} UTC. Model: 30-DOF Lagrangian model of the paper (Appl. Sci. 2021, 11, 9486); asymptotic results by multiple scales, roller loads N = N_static + k (u_P·e2 − w).` }),
      el('p', { class: 'report-url', text: `Page state: ${url.length > 600 ? `${url.slice(0, 600)}…` : url}` }),
    ]),
    section('Parameters', table(['parameter', 'unit', 'value'], prows, 'Model parameters (SI)'), table(['excitation', 'unit', 'value'], erows, 'Excitation')),
    section('Modes and nonlinearity',
      table(['mode', 'ω (model)', 'ω (paper Table 1)', 'difference', 'f [Hz]'], t1, `Natural frequencies, tc = ${fmt(modal.tc * 1e3, 5)} ms`),
      table(['mode', 'Γ full basis', 'Γ one-mode', 'Γ paper (Table 2)', 'ratio'], t2, 'Nonlinearity coefficients Γ (eq. 27)')),
    section(`Primary resonance of mode ${exc.mode}`, figure('report-frc', `FRC (eq. 33) at λ = ${fmt(exc.lambda, 4)}, ξ = ${fmt(exc.xi, 3)}: stable solid, unstable dashed, folds ×, orange × where the rope lifts off a roller (outside the model).`),
      el('p', { text: r.folds.length ? `Folds at Ω = ${r.folds.map((f) => `${fmt(f.bigOmega, 5)} (${fmt(kmh(f.bigOmega), 4)} km/h)`).join(', ')}.` : 'No fold in the window.' })),
    section('Roller loads', figure('report-margin', 'Lift-off margin min N / N_static along the FRC (≤ 0: the rope leaves a roller).'),
      el('p', { text: `Static loads ${rl.staticLoads.map((v) => fmt(v / 1e3, 4)).join(', ')} kN; allowable ${fmt(rl.allowableLoad / 1e3, 4)} kN. ${summaryText(rl, { what: 'Asymptotic FRC', kmh })}` })),
    section('Cable-speed map', figure('report-speed', `Cable speeds that excite the modes, the 2:1 pairs, the multistable bands, lift-off and overload, and the rope-passing frequencies (Lper = ${fmt(exc.lper, 4)} m).`)),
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

