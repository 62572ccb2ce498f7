// Nonlinearity view: coefficients of eq. (24) per mode (Fig. 5), Γ per mode with the Table 2
// split beside the paper, backbones in both bases (Fig. 4a), nonlinear mode shapes (Fig. 4b–c).
import { el, fmt, parseList, parseNumber } from './util.js';
import { PlotCard, COLORS } from './plot.js';
import { textField, selectField } from './controls.js';
import { numberInput, selectInput } from './url-state.js';
import { span, batteryGeometry, configuration, maxDisplacement, amplifyConf } from './geometry.js';
import { DrawingCard } from './drawing.js';

/** Paper Table 2 (SPEC §4): Γ1..Γ4, all / inertia / velocity / stiffness (one-mode projection). */
export const TABLE2 = [
  [-8.58e-3, -2.12e-4, 7.0e-5, -8.44e-3],
  [-6.19e-2, -1.52e-3, 5.04e-4, -6.09e-2],
  [-1.08e-1, -1.36e-3, 4.52e-4, -1.07e-1],
  [-8.46e-1, -2.29e-2, 7.55e-3, -8.31e-1],
];
const COEFFS = ['ci2', 'cd2', 'ck2', 'ci3', 'cd3', 'ck3'];

export function createNonlinearityView(ctx) {
  const panel = el('section', { class: 'view', id: 'view-nonlinearity', role: 'tabpanel', 'aria-labelledby': 'tab-nonlinearity' });
  const controls = el('div', { class: 'controls' });
  const modesF = textField(controls, { id: 'nl-modes', label: 'Modes', value: '1,2,3,4', size: 12, onInput: ctx.schedule, hint: 'comma-separated mode numbers' });
  const shapesF = textField(controls, { id: 'nl-shapes', label: 'Shapes of modes', value: '1,2', size: 8, onInput: ctx.schedule });
  const sigmaF = textField(controls, { id: 'nl-sigma', label: 'Shape at σ', value: '-0.01', size: 8, onInput: ctx.schedule, hint: 'paper Fig. 4b–c: σ = −0.01' });
  const scaleF = selectField(controls, { id: 'nl-scale', label: 'Fig. 5 axis', options: [['log', 'log |c| (negative hatched)'], ['linear', 'linear']], value: 'log', onChange: ctx.schedule });
  ctx.url.add('nl.modes', numberInput(modesF.input, { def: '1,2,3,4', count: 'any', integer: true, min: 1 }));
  ctx.url.add('nl.shapes', numberInput(shapesF.input, { def: '1,2', count: 'any', integer: true, min: 1 }));
  ctx.url.add('nl.sigma', numberInput(sigmaF.input, { def: '-0.01' }));
  ctx.url.add('nl.scale', selectInput(scaleF.select, 'log'));

  const table = el('table', { id: 'gamma-table' });
  const grid = el('div', { class: 'grid' });
  const shapeGrid = el('div', { class: 'grid' });
  panel.append(el('h2', { text: 'Nonlinearity (paper §4)' }), controls,
    el('h3', { text: 'Γ per mode and the Table 2 split' }), el('div', { class: 'table-wrap' }, [table]),
    el('p', { class: 'hint', text: 'Γ full: full modal basis (eqs. 9–22), the one the exact equations follow. Γ one-mode: eq. (27) and its split into inertia, velocity and stiffness terms (Table 2 “All”, …). Paper values are shown beside ours; the defaults are a joint fit of Table 1 and Table 2 (README: each Γ within a factor 2, Table 1 within 1.82 %).' }),
    grid, el('h3', { text: 'Nonlinear mode shapes (Fig. 4b–c)' }), shapeGrid);
  const coeffCard = new PlotCard(grid, { id: 'nl.coeffs', title: 'Coefficients of eq. (24) per mode (Fig. 5)', height: 330 });
  const backCard = new PlotCard(grid, { id: 'nl.backbones', title: 'Backbones a(σ), full basis solid, one-mode dashed (Fig. 4a)', height: 330 });
  const shapeCards = [];
  const addShapeCard = () => shapeCards.push(new DrawingCard(shapeGrid, { id: `nl.shape${shapeCards.length + 1}`, title: `Nonlinear mode shape ${shapeCards.length + 1}`, height: 240 }));
  addShapeCard();
  addShapeCard();
  const err = el('p', { class: 'error', role: 'alert', hidden: true });
  panel.insertBefore(err, table.parentElement);

  function readList(f, name, nmax) {
    const v = parseList(f.input.value);
    if (!v || v.length === 0 || v.some((m) => !Number.isInteger(m) || m < 1 || m > nmax)) {
      const m = `${name}: must list mode numbers in [1, ${nmax}] separated by commas`;
      f.setError(m);
      throw Object.assign(new Error(m), { local: true });
    }
    f.setError(null);
    return v;
  }

  function update(state) {
    const { lib, schedule } = ctx;
    const { params, modal } = state;
    const n = modal.omega.length;
    let modes;
    let shapeModes;
    let sigma;
    try {
      modes = readList(modesF, 'nl.modes', n);
      shapeModes = readList(shapesF, 'nl.shapes', n);
      sigma = parseNumber(sigmaF.input.value);
      if (sigma === null || sigma === 0) {
        sigmaF.setError('nl.sigma: must be a nonzero number');
        throw new Error('nl.sigma: must be a nonzero number');
      }
      sigmaF.setError(null);
    } catch (e) {
      throw e;
    }
    const nl = lib.nonlinearity(params, { modes });
    // Γ table
    const head = ['Mode', 'ω', 'Γ full basis', 'Γ one-mode (all)', 'paper', 'inertia', 'paper', 'velocity', 'paper', 'stiffness', 'paper', 'small divisor'];
    table.replaceChildren(
      el('caption', { text: 'Effective nonlinearity coefficients Γ_m (σ = Γ a², eq. 22)' }),
      el('thead', {}, [el('tr', {}, head.map((t) => el('th', { scope: 'col', text: t })))]),
      el('tbody', {}, nl.modes.map((m) => {
        const p = TABLE2[m.mode - 1];
        const ref = (i) => el('td', { class: 'num paper', text: p ? fmt(p[i], 3) : '—' });
        return el('tr', { 'data-mode': m.mode }, [
          el('td', { text: String(m.mode) }),
          el('td', { class: 'num', text: fmt(m.omega, 5) }),
          el('td', { class: 'num gamma-full', text: fmt(m.gammaFull, 4) }),
          el('td', { class: 'num', text: fmt(m.gammaOneMode, 4) }), ref(0),
          el('td', { class: 'num', text: fmt(m.gammaInertia, 4) }), ref(1),
          el('td', { class: 'num', text: fmt(m.gammaVelocity, 4) }), ref(2),
          el('td', { class: 'num', text: fmt(m.gammaStiffness, 4) }), ref(3),
          el('td', { class: 'num', text: `mode ${m.smallDivisorMode}: ${fmt(m.smallDivisor, 3)}` }),
        ]);
      })),
    );
    // Fig. 5
    const log = scaleF.select.value === 'log';
    const traces = nl.modes.map((m, i) => ({
      type: 'bar',
      name: `mode ${m.mode}`,
      x: COEFFS,
      y: COEFFS.map((c) => (log ? Math.abs(m.coeffs[c]) : m.coeffs[c])),
      customdata: COEFFS.map((c) => m.coeffs[c]),
      marker: { color: COLORS[i % COLORS.length], pattern: { shape: COEFFS.map((c) => (m.coeffs[c] < 0 ? '/' : '')) } },
      hovertemplate: `mode ${m.mode} %{x} = %{customdata:.4g}<extra></extra>`,
    }));
    coeffCard.render(traces, {
      barmode: 'group',
      yaxis: { type: log ? 'log' : 'linear', title: { text: log ? '|c| (hatched: c < 0)' : 'c' }, exponentformat: 'e' },
    }, {
      parameters: params,
      options: { modes },
      curves: nl.modes.map((m) => ({ name: `mode ${m.mode}`, columns: { coefficient: COEFFS, value: COEFFS.map((c) => m.coeffs[c]) } })),
    });
    // Fig. 4a: backbones, both bases
    const btr = [];
    const bcurves = [];
    nl.modes.forEach((m, i) => {
      for (const basis of ['full', 'oneMode']) {
        const b = lib.backbone(params, { mode: m.mode, basis });
        btr.push({
          type: 'scatter', mode: 'lines', x: Array.from(b.sigma), y: Array.from(b.a),
          name: `mode ${m.mode} ${basis === 'full' ? 'full basis' : 'one-mode'} (Γ = ${fmt(b.gamma, 3)})`,
          line: { color: COLORS[i % COLORS.length], dash: basis === 'full' ? 'solid' : 'dash', width: 2 },
        });
        bcurves.push({ name: `mode ${m.mode} ${basis}`, columns: { sigma: b.sigma, a: b.a, omegaNl: b.omegaNl } });
      }
    });
    backCard.render(btr, {
      xaxis: { title: { text: 'σ = ω_nl − ω' }, zeroline: true },
      yaxis: { title: { text: 'modal amplitude a' }, rangemode: 'tozero' },
      legend: { orientation: 'v', x: 1.02, y: 1, font: { size: 10 } },
      margin: { l: 64, r: 8, t: 20, b: 48 },
    }, { parameters: params, options: { modes, bases: ['full', 'oneMode'] }, curves: bcurves });
    // Fig. 4b–c: the library's x = aψ + a²/2 X21 + a²/4 X22 drawn through the exact kinematics
    while (shapeCards.length < shapeModes.length) addShapeCard();
    shapeCards.forEach((c, i) => (c.card.hidden = i >= shapeModes.length));
    const geo = batteryGeometry(params);
    const ref = configuration(geo, new Float64Array(modal.dofs.length), 0);
    shapeModes.forEach((mode, i) => {
      const card = shapeCards[i];
      card.setTitle(`Mode ${mode} at σ = ${fmt(sigma, 3)} (Fig. 4${'bcdefghij'[i] ?? ''}): full basis solid, one-mode dashed`);
      const full = lib.backbone(params, { mode, basis: 'full', shapeSigma: sigma });
      const one = lib.backbone(params, { mode, basis: 'oneMode', shapeSigma: sigma });
      const confs = [full, one].map((b) => (b.shape ? configuration(geo, b.shape.x, 1) : null));
      const dmax = Math.max(0, ...confs.filter(Boolean).map((c) => maxDisplacement(geo, c)));
      const k = dmax > 0 ? Math.max(1, (0.12 * span(geo)) / dmax) : 1;
      const layers = [{ ...ref, color: '#b0b7bf', dash: 'dot', label: 'reference' }];
      const notes = [];
      const curves = [];
      [[full, confs[0], 'solid', 'full basis', COLORS[0]], [one, confs[1], 'dash', 'one-mode', COLORS[1]]].forEach(([b, c, dash, label, color]) => {
        if (c) {
          layers.push({ ...amplifyConf(ref, c, k), color, dash, label: `${label}, a = ${fmt(b.shape.a, 3)}` });
          curves.push({ name: `${label} points P1..P8,A1..A4,B1,B2,C (m, not amplified)`, columns: { e1_m: b.shape.points.map((r) => r[0]), e2_m: b.shape.points.map((r) => r[1]) } });
          curves.push({ name: `${label} DOFs x`, columns: { dof: modal.dofs, x: b.shape.x } });
        } else notes.push(`${label}: no shape at σ = ${fmt(sigma, 3)} (Γ = ${fmt(b.gamma, 3)} has the other sign).`);
      });
      card.setNote(notes.join(' '));
      card.render(layers, { info: [`displacements ×${fmt(k, 3)}`], data: { parameters: params, options: { mode, shapeSigma: sigma, amplification: k }, curves } });
    });
  }

  return { id: 'nonlinearity', title: 'Nonlinearity', panel, update, get cards() { return [coeffCard, backCard, ...shapeCards]; } };
}
