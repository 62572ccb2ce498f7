// Cable-speed map: which cable speeds V_c [km/h] put the excitation Ω = 2π V_c t_c / L_per
// near each mode, near the 2:1 pairs, and inside the multistable band of the primary
// resonance at the chosen λ and ξ, the operator's question.
import { el, fmt, parseNumber } from './util.js';
import { PlotCard } from './plot.js';
import { textField } from './controls.js';
import { numberInput } from './url-state.js';
import { PAPER } from './excitation.js';
import { kmhFromOmega } from './units.js';
import { LIFTOFF_COLOR } from './rollers.js';
import { truncationNote } from './truncation.js';

const NMODES = 8;

export function createSpeedMapView(ctx) {
  const panel = el('section', { class: 'view', id: 'view-speedmap', role: 'tabpanel', 'aria-labelledby': 'tab-speedmap' });
  const controls = el('div', { class: 'controls' });
  const tol = textField(controls, { id: 'sm-tol', label: '“near”: |Ω/ω − 1| ≤', placeholder: 'library ratio tolerance', size: 8, onInput: ctx.schedule });
  ctx.url.add('sm.tol', numberInput(tol.input, { def: '', allowEmpty: true, min: 0 }));
  const summary = el('p', { class: 'hint', id: 'sm-summary' });
  const truncation = el('p', { class: 'hint', id: 'sm-truncation' });
  const table = el('table', { id: 'speed-table' });
  const grid = el('div', { class: 'grid' });
  panel.append(el('h2', { text: 'Cable-speed map' }),
    el('p', { class: 'hint', text: 'Ω = 2π Vc tc / Lper (paper §2): with the interwire distance Lper of the Excitation group, each band below is the range of cable speeds that puts Ω within the tolerance of a natural frequency, of a 2:1 pair, or inside the multistable band (between the folds of the primary-resonance FRC at the chosen λ and ξ).' }),
    controls, summary, truncation, grid, el('div', { class: 'table-wrap' }, [table]));
  // on a phone the service-range label goes one line up (beside the Vc label it would collide)
  const narrow = (layout) => ({ layout: { ...layout, margin: { ...layout.margin, t: 46 }, annotations: layout.annotations.map((a) => (a.name === 'service' ? { ...a, yshift: 18 } : a)) } });
  const card = new PlotCard(grid, { id: 'sm.map', title: 'Cable speeds that excite each mode, 2:1 pair and multistable band', height: 520, wide: true, narrow });

  function update(state) {
    const { lib } = ctx;
    const { params, modal, exc } = state;
    let t = modal.ratios.tolerance;
    if (tol.input.value.trim() !== '') {
      const v = parseNumber(tol.input.value);
      if (v === null || !(v > 0 && v < 1)) {
        tol.setError('sm.tol: must be a number in (0, 1)');
        throw new Error('sm.tol: must be a number in (0, 1)');
      }
      t = v;
    }
    tol.setError(null);
    const tc = modal.tc;
    const { rows, bands, single, liftoff, vmax } = speedRows(lib, state, t);
    const fig = speedMapFigure(rows, { vmax, vc: exc.vc, hz: modal.freqHz });
    card.setHeight(fig.height);
    card.render(fig.traces, fig.layout, {
      parameters: params,
      options: { lambda: exc.lambda, xi: exc.xi, lper: exc.lper, tolerance: t, tc },
      curves: rows.map((r) => ({ name: r.label, columns: { vcLow_kmh: [r.lo], vcHigh_kmh: [r.hi], vcCenter_kmh: [r.center] } })),
    });
    // the modes in the map: every mode with a row (at least the lowest eight)
    truncation.textContent = truncationNote(modal, Math.max(8, ...rows.map((r) => r.mode || 0)));
    const vPaper = kmhFromOmega(PAPER.maxOmega, exc.lper, tc);
    summary.textContent = `Lper = ${fmt(exc.lper, 4)} m, tc = ${fmt(tc * 1e3, 4)} ms: 1 km/h ↔ ΔΩ = ${fmt(PAPER.maxOmega / vPaper, 4)}. The paper's largest cable speed (nondimensional 2.8e−2, Ω = 7.5) is ${fmt(vPaper, 4)} km/h here; the map covers the service range up to ${fmt(vmax, 3)} km/h (Excitation group). Rope-passing excitations: strand passing f = Vc / ${fmt(exc.pitch, 3)} m, rope lay f = Vc / ${fmt(exc.lay, 3)} m (Excitation group); in the row of mode s the strand-passing lane is the speed Vc = f_s · pitch (every range in the table below). Lift-off on the stable FRC of mode(s): ${liftoff.length ? liftoff.join(', ') : 'none'} (Roller loads group: static and allowable loads). Multistable bands found for mode(s): ${bands.length ? bands.join(', ') : 'none'} (primary resonance, Γ in the full basis, folds searched in ω/2 < Ω < 3ω/2).${single.length ? ` ${single.join('; ')}.` : ''}`;
    table.replaceChildren(
      el('caption', { text: 'Cable-speed ranges' }),
      el('thead', {}, [el('tr', {}, ['what', 'Vc from [km/h]', 'to [km/h]', 'centre [km/h]', 'details'].map((x) => el('th', { scope: 'col', text: x })))]),
      el('tbody', {}, rows.map((r) => el('tr', {}, [el('td', { text: r.label }), el('td', { class: 'num', text: fmt(r.lo, 4) }), el('td', { class: 'num', text: fmt(r.hi, 4) }), el('td', { class: 'num', text: fmt(r.center, 4) }), el('td', { text: r.detail })]))),
    );
  }

  return { id: 'speedmap', title: 'Cable-speed map', panel, update, cards: [card] };
}

/** What each kind of row means, its colour (one hue per kind, the orange of lift-off as on the
 * FRCs, nothing else orange) and its lane within a mode's row. */
export const SPEED_KINDS = [
  ['mode', 'near the natural frequency', '#1f5fbf'],
  ['pair', 'near a 2:1 pair (Ω ≈ this ω)', '#d6336c'],
  ['multi', 'multistable band (two stable states)', '#8e44ad'],
  ['liftoff', 'rope lifts off a roller', LIFTOFF_COLOR],
  ['overload', 'roller overloaded', '#111111'],
  ['strand', 'strand passing frequency = f_s', '#27ae60'],
  ['lay', 'rope lay frequency = f_s', '#a0a0a0'],
];

/**
 * The cable-speed map as a figure (the view's and the report's): one row per mode, every row
 * labelled ("mode s · f Hz"), in it one lane per kind (SPEED_KINDS) with the speed ranges that
 * excite that mode; the operating speed Vc and the service range drawn and labelled inside the
 * axes. `rows` from speedRows. Returns { traces, layout, height } (height for ~18 px per mode).
 */
export function speedMapFigure(rows, { vmax, vc, hz = null }) {
  const top = Math.max(vmax, vc) * 1.05;
  const shown = rows.filter((r) => r.lo < top);
  const modes = [...new Set(shown.map((r) => r.mode))].sort((a, b) => a - b);
  const label = (m) => `mode ${m}${hz && hz[m - 1] ? ` · ${fmt(hz[m - 1], 3)} Hz` : ''}`;
  const traces = SPEED_KINDS.filter(([k]) => shown.some((r) => r.kind === k)).map(([k, name, color]) => {
    const rs = shown.filter((r) => r.kind === k);
    return {
      type: 'bar', orientation: 'h', name,
      y: rs.map((r) => label(r.mode)), x: rs.map((r) => Math.max(r.hi - r.lo, top * 2e-3)), base: rs.map((r) => r.lo),
      customdata: rs.map((r) => [r.lo, r.hi, r.label]), marker: { color },
      hovertemplate: '%{customdata[2]}: %{customdata[0]:.3g}–%{customdata[1]:.3g} km/h<extra></extra>',
    };
  });
  const order = modes.map(label);
  const layout = {
    barmode: 'group', bargap: 0.18, bargroupgap: 0,
    xaxis: { title: { text: 'cable speed Vc [km/h]' }, range: [0, top] },
    yaxis: { autorange: 'reversed', categoryorder: 'array', categoryarray: order, tickmode: 'array', tickvals: order, ticktext: order, tickfont: { size: 11 } },
    shapes: [
      { type: 'rect', xref: 'x', yref: 'paper', x0: 0, x1: vmax, y0: 0, y1: 1, fillcolor: 'rgba(46,139,87,0.06)', line: { width: 0 }, layer: 'below' },
      { type: 'line', xref: 'x', yref: 'paper', x0: vmax, x1: vmax, y0: 0, y1: 1, line: { color: '#2e8b57', width: 1, dash: 'dash' } },
      { type: 'line', xref: 'x', yref: 'paper', x0: vc, x1: vc, y0: 0, y1: 1, line: { color: '#1e6b41', width: 2 } },
    ],
    // both labels inside the axes, right-aligned to their line (never cut at the figure's edge)
    annotations: [
      { name: 'vc', x: vc, xref: 'x', yref: 'paper', y: 1, yanchor: 'bottom', xanchor: vc > 0.7 * top ? 'right' : 'left', text: `Vc = ${fmt(vc, 4)} km/h`, showarrow: false, font: { color: '#1e6b41', size: 11 } },
      { name: 'service', x: vmax, xref: 'x', yref: 'paper', y: 1, yanchor: 'bottom', xanchor: 'right', xshift: -2, text: `service range to ${fmt(vmax, 3)} km/h`, showarrow: false, font: { color: '#1e6b41', size: 10 }, visible: Math.abs(vmax - vc) > 0.25 * top },
    ],
    margin: { l: 8, r: 12, t: 26, b: 44 },
    legend: { orientation: 'h', y: -0.15, yanchor: 'top', font: { size: 10 } },
  };
  return { traces, layout, height: Math.max(360, 22 * modes.length + 150), modes: modes.length };
}

/**
 * The rows of the cable-speed map for tolerance t: near each mode, near each 2:1 pair, the
 * multistable band of each mode's primary resonance (folds at λ, ξ), the speeds where a roller
 * lifts off or is overloaded on the stable asymptotic FRC of each mode, and the speeds at which
 * the strand-passing (Vc / strand pitch) or rope-lay (Vc / lay length) frequency meets a natural
 * frequency f_s (Vc = f_s · length). Returns { rows: [{ label, mode, lo, hi, kind, center, detail }],
 * bands, single, liftoff, vmax }.
 */
export function speedRows(lib, state, t) {
  const { params, modal, exc } = state;
  const tc = modal.tc;
  const kmh = (w) => kmhFromOmega(w, exc.lper, tc);
    const rows = []; // { label, lo, hi, kind, detail }
    // every mode up to the top of the service range (at least the lowest eight)
    const vmax = exc.vmax ?? 30;
    const nm = Math.min(modal.omega.length, Math.max(NMODES, modal.omega.filter((w) => kmh(w * (1 - t)) <= vmax).length));
    for (let s = 0; s < nm; s++) {
      const w = modal.omega[s];
      rows.push({ label: `mode ${s + 1}`, mode: s + 1, kind: 'mode', lo: kmh(w * (1 - t)), hi: kmh(w * (1 + t)), center: kmh(w), detail: `ω${s + 1} = ${fmt(w, 5)} (${fmt(modal.freqHz[s], 4)} Hz)` });
    }
    for (const p of modal.ratios.pairs.filter((q) => q.order === 2)) {
      for (const [s, role] of [[p.m, 'Ω ≈ ω_m'], [p.n, 'Ω ≈ ω_n']]) {
        const w = modal.omega[s - 1];
        rows.push({ label: `2:1 (${p.m},${p.n}), ${role}`, mode: s, kind: 'pair', lo: kmh(w * (1 - t)), hi: kmh(w * (1 + t)), center: kmh(w), detail: `ω${p.n}/ω${p.m} = ${fmt(p.ratio, 5)}, σ2 = ${fmt(p.detuning, 4)}; excites mode ${s}` });
      }
    }
    const bands = [];
    const fracs = [];
    const single = [];
    for (let s = 0; s < nm; s++) {
      const w = modal.omega[s];
      let r;
      try {
        r = lib.primaryResonance(params, { mode: s + 1, lambda: exc.lambda, xi: exc.xi, sigma: [-0.5 * w, 0.5 * w], outputs: true, n: 200 });
        fracs.push([s, r]);
      } catch (e) {
        if (/^options\.mode/.test(e.message)) continue; // no load on this mode
        throw e;
      }
      const folds = r.folds.map((f) => f.bigOmega).sort((a, b) => a - b);
      if (folds.length >= 2) {
        const lo = folds[0];
        const hi = folds[folds.length - 1];
        rows.push({ label: `multistable, mode ${s + 1}`, mode: s + 1, kind: 'multi', lo: kmh(lo), hi: kmh(hi), center: kmh(0.5 * (lo + hi)), detail: `folds at Ω = ${fmt(lo, 5)} and ${fmt(hi, 5)} (λ = ${fmt(exc.lambda, 3)}, ξ = ${fmt(exc.xi, 3)})` });
        bands.push(s + 1);
      } else if (folds.length === 1) {
        single.push(`mode ${s + 1}: one fold at Ω = ${fmt(folds[0], 5)} (${fmt(kmh(folds[0]), 4)} km/h), the other outside ω/2 < Ω < 3ω/2`);
      }
    }
  // lift-off / overload bands: Ω intervals of stable FRC points beyond the limits, as speeds
  const liftoff = [];
  for (const [s, r] of fracs) {
    for (const [kind, bad, what] of [['liftoff', (b, i) => !b.rollers.valid[i], 'lift-off'], ['overload', (b, i) => b.rollers.loadRatio[i] > 1, 'overload']]) {
      const iv = [];
      for (const b of r.branches) {
        if (!b.rollers) continue;
        let lo = null;
        let hi = null;
        b.bigOmega.forEach((w, i) => {
          if (b.stable[i] && bad(b, i)) {
            lo = lo === null ? w : Math.min(lo, w);
            hi = hi === null ? w : Math.max(hi, w);
          }
        });
        if (lo !== null) iv.push([lo, hi]);
      }
      if (!iv.length) continue;
      const lo = Math.min(...iv.map((v) => v[0]));
      const hi = Math.max(...iv.map((v) => v[1]));
      rows.push({ label: `${what}, mode ${s + 1}`, mode: s + 1, kind, lo: kmh(lo), hi: kmh(hi), center: kmh(0.5 * (lo + hi)), detail: `stable asymptotic states with ${kind === 'liftoff' ? 'a roller force ≤ 0 (outside the model)' : 'a roller force above the allowable load'} for Ω in [${fmt(lo, 5)}, ${fmt(hi, 5)}] (λ = ${fmt(exc.lambda, 3)}, ξ = ${fmt(exc.xi, 3)})` });
      if (kind === 'liftoff') liftoff.push(s + 1);
    }
  }
  // rope-passing excitations: Vc = f_s · length puts f = Vc / length on f_s
  for (const [len, what, kind] of [[exc.pitch, 'strand passing', 'strand'], [exc.lay, 'rope lay', 'lay']]) {
    if (!(len > 0)) continue;
    for (let s = 0; s < nm; s++) {
      const f = modal.freqHz[s];
      const v = f * len * 3.6;
      rows.push({ label: `${what} = f${s + 1}`, mode: s + 1, kind, lo: v * (1 - t), hi: v * (1 + t), center: v, detail: `Vc / ${fmt(len, 3)} m = f${s + 1} = ${fmt(f, 4)} Hz at Vc = ${fmt(v, 4)} km/h` });
    }
  }
  return { rows, bands, single, liftoff, vmax };
}
