// Modes view: Table 1 beside the paper, dimensional Hz, the battery drawn for the lowest eight
// mode shapes (Fig. 2, animated on request) and the frequency-ratio bars (Fig. 3).
import { el, fmt } from './util.js';
import { PlotCard, COLORS } from './plot.js';
import { DrawingCard } from './drawing.js';
import { batteryGeometry, configuration, maxDisplacement, span } from './geometry.js';
import { truncationNote } from './truncation.js';

/** Paper Table 1, ω1..ω8. */
export const TABLE1 = [0.376, 0.581, 0.734, 0.96, 1.02, 1.109, 1.163, 1.757];
const NSHOW = 8;

export function createModesView(ctx) {
  const panel = el('section', { class: 'view', id: 'view-modes', role: 'tabpanel', 'aria-labelledby': 'tab-modes' });
  const table = el('table', { id: 'modes-table' }, [
    el('caption', { text: 'Natural frequencies (Table 1): ω nondimensional (time unit tc), f = ω/(2π tc)' }),
    el('thead', {}, [el('tr', {}, ['Mode', 'ω (model)', 'ω (paper, Table 1)', 'rel. error', 'f [Hz]', 'symmetry', 'ζ (ψᵀCψ/2ω)', 'ψᵀf0', 'ζ exact', 'ζ radiation', 'S = d ln ω/d ln L'].map((t) => el('th', { scope: 'col', text: t })))]),
    el('tbody'),
  ]);
  const scales = el('p', { class: 'hint', id: 'modes-scales' });
  const truncation = el('p', { class: 'hint', id: 'modes-truncation' });
  const shapesGrid = el('div', { class: 'grid shapes' });
  const ratiosGrid = el('div', { class: 'grid' });
  panel.append(el('h2', { text: 'Linear modes' }), scales, el('div', { class: 'table-wrap' }, [table]), truncation,
    el('p', { class: 'hint', text: 'ζ (ψᵀCψ/2ω): the modal projection of the damping (what the asymptotic solutions take; exact only for proportional damping). ζ exact: from the complex eigenvalue of the damped linear system assigned to the mode. ζ radiation: the part of the projection from the end dashpots of radiating cable ends. S: how the frequency moves with the side spans L1, L2 (0: a mode of the battery, −1: a mode of the free cable).' }),
    el('h3', { text: 'Mode shapes (Fig. 2)' }),
    el('p', { class: 'hint', text: 'Battery frame (e1 along the cable, metres); grey dotted: reference; blue: the mode shape through the exact kinematics, scaled so that the largest displacement is 12 % of the battery span. The hoisting beam (brown) runs horizontally to its clamp; the cable is drawn through its mesh nodes.' }),
    shapesGrid, el('h3', { text: 'Frequency ratios (Fig. 3)' }), ratiosGrid);

  const cards = [];
  for (let s = 0; s < NSHOW; s++) {
    const card = new DrawingCard(shapesGrid, { id: `modes.shape${s + 1}`, title: `Mode ${s + 1}`, height: 210 });
    const btn = el('button', { type: 'button', class: 'small animate', 'aria-pressed': 'false', text: 'Animate', 'aria-label': `Animate mode ${s + 1}` });
    btn.addEventListener('click', () => toggleAnimation(s));
    card.tools.prepend(btn);
    cards.push({ card, btn });
  }
  const ratio1 = new PlotCard(ratiosGrid, { id: 'modes.ratios1', title: 'ω_s / ω1 (Fig. 3a)', height: 280 });
  const ratio2 = new PlotCard(ratiosGrid, { id: 'modes.ratios2', title: 'ω_s / ω2 (Fig. 3b)', height: 280 });

  let last = null;
  let anim = null; // { s, raf }

  const layer = (c, color, dash, label) => ({ points: c.points, cable: c.cable, beam: c.beam, color, dash, label });

  function toggleAnimation(s) {
    const running = anim && anim.s === s;
    stopAnimation();
    if (running || !last) return;
    const { card, btn } = cards[s];
    btn.setAttribute('aria-pressed', 'true');
    btn.textContent = 'Stop';
    const period = 1500; // ms per displayed cycle
    const t0 = performance.now();
    const tick = (t) => {
      if (!anim || anim.s !== s || !last) return;
      const c = configuration(last.geo, last.shapes[s], last.amp[s] * Math.cos((2 * Math.PI * (t - t0)) / period));
      card.move(1, layer(c, COLORS[1], 'solid'));
      anim.raf = requestAnimationFrame(tick);
    };
    anim = { s, raf: requestAnimationFrame(tick) };
    window.__rb.animating = s + 1;
  }

  function stopAnimation() {
    if (!anim) return;
    cancelAnimationFrame(anim.raf);
    const { btn } = cards[anim.s];
    btn.setAttribute('aria-pressed', 'false');
    btn.textContent = 'Animate';
    const s = anim.s;
    anim = null;
    window.__rb.animating = 0;
    if (last) renderShape(s);
  }

  function renderShape(s) {
    const { modal, geo } = last;
    const c = configuration(geo, last.shapes[s], last.amp[s]);
    const cm = configuration(geo, last.shapes[s], -last.amp[s]);
    const ref = configuration(geo, new Float64Array(last.shapes[s].length), 0);
    const card = cards[s].card;
    card.setTitle(`Mode ${s + 1}: ω = ${fmt(modal.omega[s], 5)}, ${fmt(modal.freqHz[s], 4)} Hz, ${modal.symmetry[s]}`);
    const k = last.amp[s];
    const bounds = card.boundsOf([...ref.points, ...c.points, ...cm.points, ...c.cable, ...cm.cable]);
    card.render([layer(ref, '#b0b7bf', 'dot', 'reference'), layer(c, COLORS[1], 'solid', 'mode shape')], {
      bounds,
      info: [`x = ${fmt(k, 3)} ψ`],
      data: {
        parameters: last.params,
        options: { mode: s + 1, modalAmplitude: k, note: 'x = k ψ (mass-normalized ψ), k chosen so that the largest displacement is 12% of the battery span; positions in m, battery frame, relative to C' },
        curves: [
          { name: 'reference points P1..P8,A1..A4,B1,B2,C', columns: { e1_m: ref.points.map((r) => r[0]), e2_m: ref.points.map((r) => r[1]) } },
          { name: 'mode points P1..P8,A1..A4,B1,B2,C', columns: { e1_m: c.points.map((r) => r[0]), e2_m: c.points.map((r) => r[1]) } },
          { name: 'cable nodes', columns: { e1_m: c.cable.map((r) => r[0]), e2_m: c.cable.map((r) => r[1]) } },
          { name: 'DOFs (unit shape)', columns: { dof: modal.dofs, psi: Array.from(modal.shapes[s]) } },
        ],
      },
    });
  }

  function renderRatios(modal, params) {
    const r = modal.ratios;
    const colorFor = (m, n) => {
      const pr = r.pairs.find((p) => p.m === m && p.n === n);
      return pr ? (pr.order === 2 ? '#c0392b' : '#1f5fbf') : '#9aa4af';
    };
    const lines = (n0) => [2, 3].map((k) => ({ type: 'line', xref: 'paper', x0: 0, x1: 1, y0: k, y1: k, line: { color: k === 2 ? '#c0392b' : '#1f5fbf', dash: 'dash', width: 1.5 } }));
    const mk = (card, vals, m, from) => {
      const xs = [];
      const ys = [];
      const cs = [];
      for (let s = from; s < vals.length; s++) {
        xs.push(`ω${s + 1}/ω${m}`);
        ys.push(vals[s]);
        cs.push(colorFor(m, s + 1));
      }
      card.render(
        [{ type: 'bar', x: xs, y: ys, marker: { color: cs }, hovertemplate: '%{x} = %{y:.4f}<extra></extra>', name: `ratio to ω${m}` }],
        {
          yaxis: { title: { text: `ω_s / ω${m}` }, range: [0, Math.max(3.3, ...ys) * 1.05] },
          shapes: lines(),
          showlegend: false,
          annotations: [
            { xref: 'paper', x: 0, y: 2, yanchor: 'bottom', xanchor: 'left', text: '2:1', showarrow: false, font: { color: '#c0392b', size: 10 } },
            { xref: 'paper', x: 0, y: 3, yanchor: 'bottom', xanchor: 'left', text: '3:1', showarrow: false, font: { color: '#1f5fbf', size: 10 } },
          ],
        },
        {
          parameters: params,
          options: { tolerance: r.tolerance, pairs: r.pairs },
          curves: [{ name: `omega_s/omega_${m}`, columns: { mode: xs.map((_, i) => from + i + 1), ratio: ys, flagged: cs.map((c) => c !== '#9aa4af') } }],
        },
      );
    };
    mk(ratio1, r.toFirst, 1, 1);
    mk(ratio2, r.toSecond, 2, 2);
    const pairs = r.pairs.map((p) => `${p.order}:1 (${p.m}, ${p.n}): ω${p.n}/ω${p.m} = ${fmt(p.ratio, 5)}, σ = ω${p.n} − ${p.order}ω${p.m} = ${fmt(p.detuning, 4)}`);
    ratio1.setNote(pairs.length ? `Flagged within ${fmt(100 * r.tolerance, 3)} %: ${pairs.join('; ')}` : 'No 2:1 or 3:1 pair within the tolerance.');
  }

  function update(state) {
    const { modal, params } = state;
    const body = table.tBodies[0];
    body.replaceChildren();
    modal.omega.slice(0, Math.max(NSHOW, 0)).forEach((w, s) => {
      const paper = TABLE1[s];
      const rel = paper === undefined ? null : (w - paper) / paper;
      const tr = el('tr', { 'data-mode': s + 1 }, [
        el('td', { text: String(s + 1) }),
        el('td', { class: 'num omega', text: w.toFixed(6) }),
        el('td', { class: 'num', text: paper === undefined ? '—' : String(paper) }),
        el('td', { class: rel === null ? 'num' : Math.abs(rel) <= 0.01 ? 'num ok' : 'num off', text: rel === null ? '—' : `${(100 * rel).toFixed(3)} %` }),
        el('td', { class: 'num', text: modal.freqHz[s].toFixed(3) }),
        el('td', { text: modal.symmetry[s] }),
        el('td', { class: 'num', text: `${(100 * modal.dampingRatio[s]).toFixed(3)} %` }),
        el('td', { class: 'num', text: fmt(modal.modalForce[s], 4) }),
        el('td', { class: 'num zeta-exact', text: modal.dampingRatioExact[s] === null ? '—' : `${(100 * modal.dampingRatioExact[s]).toFixed(3)} %` }),
        el('td', { class: 'num zeta-rad', text: `${(100 * modal.radiationDampingRatio[s]).toFixed(3)} %` }),
        el('td', { class: modal.truncationDependent[s] ? 'num span off' : 'num span', text: modal.spanSensitivity[s].toFixed(3) }),
      ]);
      body.appendChild(tr);
    });
    truncation.textContent = truncationNote(modal, 16);
    scales.textContent = `tc = ${fmt(modal.tc * 1e3, 5)} ms, Lhb = ${fmt(modal.lengthScale, 5)} m, Lhb/tc = ${fmt(modal.lengthScale / modal.tc, 5)} m/s, fc = ${fmt(modal.forceScale, 4)} N, ${modal.dofs.length} DOFs; the table shows the lowest ${NSHOW} of ${modal.omega.length} modes.`;
    const geo = batteryGeometry(params);
    const target = 0.12 * span(geo);
    const amp = [];
    for (let s = 0; s < NSHOW; s++) {
      // exact kinematics are nonlinear in θ: find the scale by the linear size, then draw exactly
      const small = 1e-6;
      const d = maxDisplacement(geo, configuration(geo, modal.shapes[s], small)) / small;
      amp.push(d > 0 ? target / d : 0);
    }
    last = { geo, shapes: modal.shapes, amp, modal, params };
    const animating = anim ? anim.s : null;
    if (anim) { cancelAnimationFrame(anim.raf); anim = null; }
    for (let s = 0; s < NSHOW; s++) renderShape(s);
    if (animating !== null) toggleAnimation(animating);
    renderRatios(modal, params);
  }

  return { id: 'modes', title: 'Modes', panel, update, stop: stopAnimation, cards: [...cards.map((c) => c.card), ratio1, ratio2] };
}
