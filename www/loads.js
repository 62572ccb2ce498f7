// Roller loads view (issue 13): per-roller contact forces N_i = N_i,static + K_i f_c Δ_i against
// the static and the allowable load at the excitation Ω, the lift-off margin min N_i / N_i,static
// and the load ratio max N_i / N_allow along the FRC of the excited mode (against Ω and cable
// speed), for the asymptotic states (x1 + x2), the exact periodic responses (harmonic balance,
// when the Primary view's exact overlay has been computed) and the time-sweep points.
import { el, fmt } from './util.js';
import { PlotCard, COLORS, branchTraces } from './plot.js';
import { kmhFromOmega } from './units.js';
import { EXACT_COLOR, exactTraces } from './exact.js';
import { sweepPointLoads, summaryText, LIFTOFF_COLOR, LIFTOFF_TEXT } from './rollers.js';

const ROLLERS = ['P1', 'P2', 'P3', 'P4', 'P5', 'P6', 'P7', 'P8'];
const kN = (v) => v / 1e3;

export function createLoadsView(ctx) {
  const panel = el('section', { class: 'view', id: 'view-loads', role: 'tabpanel', 'aria-labelledby': 'tab-loads' });
  const summary = el('div', { class: 'hint', id: 'rl-summary', 'aria-live': 'polite' });
  const grid = el('div', { class: 'grid' });
  panel.append(
    el('h2', { text: 'Roller loads and lift-off' }),
    el('p', { class: 'hint', text: 'Contact force of roller i: N_i(t) = N_i,static + k_i (u_Pi·e2 − w_i), the model’s contact spring (exact kinematics) on top of the static load from the rope’s deflection (Roller loads group of the parameters). Lift-off margin = min_t N_i / N_i,static: at or below 0 the rope leaves the roller, a state the model’s bilateral springs cannot represent (outside the model). Load ratio = max_t N_i / allowable roller load. Excited mode, λ, ξ and Ω from the Excitation group; the exact curves appear after “Compute exact” in the Primary view, the sweep points after a sweep there.' }),
    summary, grid,
  );
  const bars = new PlotCard(grid, { id: 'rl.bars', title: 'Contact force of each roller over a period at the excitation Ω [kN]', height: 360 });
  const margin = new PlotCard(grid, { id: 'rl.margin', title: 'Lift-off margin min N / N_static along the FRC', height: 360 });
  const ratio = new PlotCard(grid, { id: 'rl.ratio', title: 'Load ratio max N / allowable along the FRC', height: 320 });

  function update(state) {
    const { lib } = ctx;
    const { params, exc, modal } = state;
    const kmh = (w) => kmhFromOmega(w, exc.lper, modal.tc);
    const opts = { mode: exc.mode, lambda: exc.lambda, xi: exc.xi };
    const r = lib.primaryResonance(params, { ...opts, sigma: state.sigma(exc.mode) });
    const pc = lib.primaryConfigurations(params, { ...opts, bigOmega: exc.omega, samples: 4 });
    const law = r.rollerLoads;
    const primary = ctx.primary;
    const key = JSON.stringify([params, exc.mode, exc.lambda, exc.xi]);
    const ex = primary?.exact?.();
    const exact = ex && ex.fresh ? ex.result : null;
    const sw = primary?.sweep?.(key) ?? null;

    // (a) per-roller min–max bars at Ω
    const tr = [];
    const cols = [];
    pc.states.forEach((s, k) => {
      const name = `asymptotic a = ${fmt(s.a, 3)} (${s.stable ? 'stable' : 'unstable'})`;
      tr.push({
        type: 'bar', name, x: ROLLERS, base: s.rollers.min.map(kN), y: s.rollers.max.map((v, i) => kN(v - s.rollers.min[i])),
        marker: { color: COLORS[k % COLORS.length], opacity: s.stable ? 0.85 : 0.35, pattern: s.stable ? undefined : { shape: '/' } },
        customdata: s.rollers.min.map((v, i) => [kN(v), kN(s.rollers.max[i]), s.rollers.margin[i]]),
        hovertemplate: '%{x}: %{customdata[0]:.4g} … %{customdata[1]:.4g} kN, margin %{customdata[2]:.3g}<extra>' + name + '</extra>',
      });
      cols.push({ name, columns: { roller: ROLLERS, minKN: s.rollers.min.map(kN), maxKN: s.rollers.max.map(kN), margin: s.rollers.margin, loadRatio: s.rollers.loadRatio } });
    });
    const exStates = exact && ex.options.framesAt === exc.omega ? exact.states : [];
    exStates.forEach((s) => {
      const name = `exact a = ${fmt(s.amplitude, 3)} (${s.stable === false ? 'unstable' : 'stable'})`;
      tr.push({
        type: 'bar', name, x: ROLLERS, base: s.rollers.min.map(kN), y: s.rollers.max.map((v, i) => kN(v - s.rollers.min[i])),
        marker: { color: EXACT_COLOR, opacity: s.stable === false ? 0.35 : 0.85 },
        hovertemplate: '%{x}: %{base:.4g} … %{y:.4g} kN (span)<extra>' + name + '</extra>',
      });
      cols.push({ name, columns: { roller: ROLLERS, minKN: s.rollers.min.map(kN), maxKN: s.rollers.max.map(kN), margin: s.rollers.margin } });
    });
    const statics = law.staticLoads.map(kN);
    tr.push({ type: 'scatter', mode: 'markers', name: 'static load', x: ROLLERS, y: statics, marker: { symbol: 'line-ew-open', size: 22, color: '#000', line: { width: 2 } }, hovertemplate: '%{x}: static %{y:.4g} kN<extra></extra>' });
    const hline = (y, color, dash) => ({ type: 'line', xref: 'paper', x0: 0, x1: 1, yref: 'y', y0: y, y1: y, line: { color, width: 1.5, dash } });
    bars.render(tr, {
      barmode: 'group', xaxis: { title: { text: 'roller' } }, yaxis: { title: { text: 'contact force N [kN]' }, zeroline: false },
      shapes: [hline(0, LIFTOFF_COLOR, 'solid'), hline(kN(law.allowableLoad), '#c0392b', 'dash')],
      annotations: [
        { xref: 'paper', x: 1, y: 0, yref: 'y', xanchor: 'right', yanchor: 'top', text: 'N = 0: lift-off', showarrow: false, font: { color: LIFTOFF_TEXT, size: 11 } },
        { xref: 'paper', x: 1, y: kN(law.allowableLoad), yref: 'y', xanchor: 'right', yanchor: 'bottom', text: `allowable ${fmt(kN(law.allowableLoad), 4)} kN`, showarrow: false, font: { color: '#c0392b', size: 11 } },
      ],
    }, { parameters: params, options: { ...opts, bigOmega: exc.omega, staticLoadsKN: statics, allowableKN: kN(law.allowableLoad) }, curves: cols });

    // (b), (c) margin and load ratio along the FRC, Ω below and cable speed above
    const along = (field) => {
      const t = [];
      const c = [];
      r.branches.forEach((b, i) => {
        if (!b.rollers) return;
        const y = Array.from(b.rollers[field]);
        t.push(...branchTraces(b.bigOmega, y, b.stable, { name: `asymptotic branch ${b.index + 1}`, color: COLORS[i % 2 === 0 ? 0 : 1] }));
        c.push({ name: `asymptotic branch ${b.index + 1}`, columns: { bigOmega: b.bigOmega, vc_kmh: Array.from(b.bigOmega, kmh), [field]: y, stable: b.stable, criticalRoller: b.rollers.criticalRoller } });
      });
      if (exact) {
        const b0 = exact.branches.filter((b) => b.kind === 'periodic');
        t.push(...exactTraces({ ...exact, branches: b0 }, { x: (b) => b.bigOmega, y: (b) => b.rollers[field], name: `exact, H = ${exact.harmonics}`, color: EXACT_COLOR }));
        b0.forEach((b, i) => c.push({ name: `exact branch ${i}`, columns: { bigOmega: b.bigOmega, vc_kmh: Array.from(b.bigOmega, kmh), [field]: b.rollers[field], stable: b.stable } }));
      }
      if (sw && sw.points.length) {
        for (const [d, sym] of [['up', 'triangle-up'], ['down', 'triangle-down']]) {
          const pts = sw.points.filter((p) => p.direction === d).map((p) => [p.bigOmega, sweepPointLoads(law, p)]).filter(([, q]) => q);
          if (!pts.length) continue;
          t.push({ type: 'scatter', mode: 'markers', name: `time integration ${d} (λ = ${fmt(sw.lambda, 3)})`, x: pts.map((p) => p[0]), y: pts.map((p) => p[1][field]), marker: { symbol: sym, size: 7, color: '#444' } });
          c.push({ name: `time integration ${d}`, columns: { bigOmega: pts.map((p) => p[0]), vc_kmh: pts.map((p) => kmh(p[0])), [field]: pts.map((p) => p[1][field]) } });
        }
      }
      const ws = r.branches.flatMap((b) => Array.from(b.bigOmega));
      const [w0, w1] = [Math.min(...ws), Math.max(...ws)];
      // an invisible trace on the top axis gives it the cable-speed range
      t.push({ type: 'scatter', mode: 'lines', x: [kmh(w0), kmh(w1)], y: [null, null], xaxis: 'x2', showlegend: false, hoverinfo: 'skip' });
      return { t, c, range: [w0, w1] };
    };
    const layoutOf = (ytitle, level, levelText, range) => ({
      xaxis: { title: { text: 'Ω' }, range },
      xaxis2: { title: { text: 'cable speed Vc [km/h]', standoff: 4 }, overlaying: 'x', side: 'top', range: range.map(kmh) },
      yaxis: { title: { text: ytitle } },
      margin: { l: 60, r: 10, t: 56, b: 44 },
      shapes: [
        { type: 'line', xref: 'paper', x0: 0, x1: 1, yref: 'y', y0: level, y1: level, line: { color: LIFTOFF_COLOR, width: 1.5 } },
        { type: 'line', xref: 'x', x0: exc.omega, x1: exc.omega, yref: 'paper', y0: 0, y1: 1, line: { color: '#2e8b57', width: 1.5, dash: 'dot' } },
      ],
      annotations: [{ xref: 'paper', x: 0.01, y: level, yref: 'y', xanchor: 'left', yanchor: 'top', text: levelText, showarrow: false, font: { color: LIFTOFF_TEXT, size: 11 } }],
    });
    const m = along('margin');
    margin.render(m.t, layoutOf('min N / N_static', 0, 'lift-off (outside the model below)', m.range), { parameters: params, options: { ...opts, lper: exc.lper, tc: modal.tc }, curves: m.c });
    const q = along('loadRatio');
    ratio.render(q.t, layoutOf('max N / N_allow', 1, 'allowable load', q.range), { parameters: params, options: { ...opts, lper: exc.lper, tc: modal.tc }, curves: q.c });

    // summary
    const lines = [
      `Static loads ${statics.map((v) => fmt(v, 4)).join(', ')} kN (P1…P8; ${params.staticLoads.perRoller ? 'given per roller' : `β = ${fmt(params.staticLoads.deflectionAngle, 4)} rad, ${params.staticLoads.shares} shares, N0 = ${fmt(kN(params.cableTension), 4)} kN`}); allowable ${fmt(kN(law.allowableLoad), 4)} kN; the load λ = ${fmt(exc.lambda, 3)} is ${fmt(kN(exc.lambda * modal.forceScale), 4)} kN per roller.`,
      summaryText(law, { what: `Asymptotic FRC of mode ${exc.mode} (x1 + x2)`, kmh }),
      exact ? summaryText(exact.rollerLoads, { what: `Exact periodic responses (harmonic balance, ${ex.options.load === 'mode' ? 'load on mode m only' : 'load at the rollers'})`, kmh }) : 'Exact periodic responses: not computed (Primary view, “Compute exact”).',
    ];
    if (params.contact === 'unilateral') {
      // separation gap and landing force per roller (issue 23): the exact periodic responses'
      // per-point `contact` (the definitions of the time sweep's `events`) and the time sweep's
      const ev = (sw?.points ?? []).map((p) => p.events).filter((e) => e && e.maxGapMm && e.landingForceKn);
      const per = (k) => Array.from({ length: 8 }, (_, i) => Math.max(...ev.map((e) => e[k][i])));
      const xc = (exact?.branches ?? []).filter((b) => b.kind === 'periodic' && b.contact?.maxGapMm?.length);
      if (xc.length) {
        const rows = (k) => xc.flatMap((b) => Array.from(b.contact[k], (row) => Array.from(row)));
        const top = (k) => Array.from({ length: 8 }, (_, i) => Math.max(...rows(k).map((row) => row[i])));
        const least = Array.from({ length: 8 }, (_, i) => Math.min(...rows('contactFraction').map((row) => row[i])));
        const lifted = rows('contactFraction').filter((row) => row.some((f) => f < 1)).length;
        lines.push(`Unilateral contact, exact periodic responses (H = ${exact.harmonics}, ${lifted} of ${rows('contactFraction').length} points with a roller off the rope): largest separation gap per roller P1…P8 ${top('maxGapMm').map((v) => fmt(v, 3)).join(', ')} mm; largest landing force ${top('landingForceKn').map((v) => fmt(v, 3)).join(', ')} kN; smallest contact fraction of the period ${least.map((v) => fmt(v, 3)).join(', ')}.`);
      }
      lines.push(ev.length
        ? `Unilateral contact, time sweep (λ = ${fmt(sw.lambda, 3)}, ${ev.length} point${ev.length === 1 ? '' : 's'}): largest separation gap per roller P1…P8 ${per('maxGapMm').map((v) => fmt(v, 3)).join(', ')} mm; largest landing force ${per('landingForceKn').map((v) => fmt(v, 3)).join(', ')} kN.`
        : `Unilateral contact: the time sweep's separation gap and landing force per roller come from a time sweep (Primary view)${xc.length ? '' : '; the exact periodic responses give them once computed (Primary view, “Compute exact”)'}.`);
    }
    if (sw && sw.points.length) {
      const loads = sw.points.map((p) => sweepPointLoads(law, p)).filter(Boolean);
      const worst = loads.reduce((b, l, i) => (b === null || l.margin < loads[b].margin ? i : b), null);
      const bad = loads.filter((l) => !l.valid).length;
      if (worst !== null) lines.push(`Time sweep (λ = ${fmt(sw.lambda, 3)}, ${loads.length} points): smallest margin ${fmt(loads[worst].margin, 3)} at Ω = ${fmt(sw.points[worst].bigOmega, 5)} (${fmt(kmh(sw.points[worst].bigOmega), 4)} km/h), P${loads[worst].criticalRoller}; ${bad} points with lift-off.`);
    }
    const atOmega = pc.states.map((s) => `a = ${fmt(s.a, 3)} (${s.stable ? 'stable' : 'unstable'}): margin ${fmt(s.rollers.minMargin, 3)} at P${s.rollers.criticalRoller}, largest force ${fmt(kN(Math.max(...s.rollers.max)), 4)} kN${s.rollers.liftsOff ? ' — LIFT-OFF, outside the model' : ''}`);
    lines.push(`At Ω = ${fmt(exc.omega, 5)} (${fmt(exc.vc, 4)} km/h): ${atOmega.join('; ') || 'no asymptotic state'}.`);
    summary.replaceChildren(...lines.map((t) => el('p', { text: t })));
    const bad = pc.states.some((s) => s.rollers.liftsOff);
    bars.setNote(bad ? 'Warning: at this Ω a roller force reaches zero: the rope lifts off and the response is outside the model (bilateral contact springs).' : '');
  }

  return { id: 'loads', title: 'Roller loads', panel, update, cards: [bars, margin, ratio] };
}
